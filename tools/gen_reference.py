#!/usr/bin/env python3
"""Generate tests/fixtures/response_reference.json, the high-precision reference
that zeta's closed-form free response is tested against, and
tests/fixtures/roots_reference.json, the roots λ1,2 of every system in it
(tests/physics_reference.rs).

Regenerate (Python 3.11, mpmath 1.3), from the repository root:

    python3 tools/gen_reference.py

The output is deterministic: the same script gives the same bytes.

Each case is a system m·ẍ + c·ẋ + k·x = 0, x(0) = x0, ẋ(0) = v0 whose inputs are
f64 values, chosen the way a user would (c = ζ_target·2·√(km) in f64), and a list
of f64 sample times. Every f64 (m, c, k, x0, v0 and each t) is written as its
shortest round-trip decimal (Python's repr) in a JSON *string*: Rust's
`str::parse::<f64>` reads it back to the identical f64, whereas serde_json's
default number parser may be one ulp off for 17-digit values. The same f64 is
converted exactly into mpmath with mpf(float).

x(t) and v(t) are computed twice, by two different formulas at two precisions:
  * from the roots λ1,2 = (−c ± √(c² − 4km))/(2m) (complex when the discriminant
    is negative), x = a1·e^(λ1 t) + a2·e^(λ2 t), at 60 digits; when c² − 4km is
    exactly zero (checked with exact rationals), x = (x0 + (v0 + ωn x0)t)e^(−ωn t);
  * from the real form x = e^(−σt)[x0·C(t) + (v0 + σx0)·S(t)] with cos/sin or
    cosh/sinh, at 90 digits,
and the script stops unless both agree to 1e-40 relative to the case's max |x|
(and max |v|). The 60-digit values are written with 25 significant digits.

The roots λ1,2 = (−c ∓ √(c² − 4km))/(2m) of each distinct (m, c, k) are
computed at 60 and at 90 digits, must agree to 1e-40 of |λ|, and are written
with 25 significant digits: λ1 takes the minus sign (λ1 = −σ − jωd for a
complex pair, the smaller of two real roots).
"""

import json
import math
import sys
from fractions import Fraction
from pathlib import Path

from mpmath import mp, mpc, mpf

PRIMARY_DPS = 60
CHECK_DPS = 90
AGREEMENT = mpf("1e-40")
OUTPUT_DIGITS = 25

# Sample times, as fractions of the horizon H: 0, a few tiny ones, log-spaced
# from 1e-9·H to H (to resolve fast transients) and uniformly spaced up to H.
TINY_FRACTIONS = (1e-12, 1e-9, 1e-6)
LOG_POINTS = 40
UNIFORM_POINTS = 160

# Horizons, in units of the motion's own time scales.
UNDERDAMPED_PERIODS = 15
UNDAMPED_PERIODS = 20
DECAY_EXPONENT = 20  # decay until e^-20
GROWTH_EXPONENT = 15  # unstable motion: grow until e^15

TARGET_ZETAS = (
    ("0", 0.0),
    ("1e-3", 1e-3),
    ("0.01", 0.01),
    ("0.125", 0.125),
    ("0.5", 0.5),
    ("0.9", 0.9),
    ("1-1e-3", 1 - 1e-3),
    ("1-1e-6", 1 - 1e-6),
    ("1-1e-9", 1 - 1e-9),
    ("1-1e-12", 1 - 1e-12),
    ("1-1e-15", 1 - 1e-15),
    ("1", 1.0),
    ("1+1e-15", 1 + 1e-15),
    ("1+1e-12", 1 + 1e-12),
    ("1+1e-9", 1 + 1e-9),
    ("1+1e-6", 1 + 1e-6),
    ("1+1e-3", 1 + 1e-3),
    ("1.5", 1.5),
    ("2", 2.0),
    ("10", 10.0),
    ("100", 100.0),
    ("-0.01", -0.01),
    ("-0.125", -0.125),
    ("-0.9", -0.9),
    ("-2", -2.0),
)

# (m, k): the four corners of the parameter box and its centre are used with
# every ζ; the four edge midpoints with a subset.
CORNERS_AND_CENTRE = ((1e-3, 1e-2), (1e-3, 1e6), (1e3, 1e-2), (1e3, 1e6), (1.0, 40.0))
EDGES = ((1e-3, 40.0), (1e3, 40.0), (1.0, 1e-2), (1.0, 1e6))
EDGE_ZETAS = ("0", "0.125", "1-1e-9", "1", "1+1e-12", "2", "100", "-0.125")

# Systems with c² = 4km exactly (c/2 is an f64 whose square is k·m exactly):
# k = m·4^j or m = k/4^j, near the corners of the box.
EXACTLY_CRITICAL = (
    (1.0, 4.0, 4.0),
    (0.5, 8.0, 4.0),
    (1e-3, 0.016, 0.008),
    (1e-3, 65.536, 0.512),
    (1e-3, 1e-3 * 4.0**15, 1e-3 * 2.0 * 2.0**15),
    (1.0, 0.015625, 0.25),
    (1.0, 1e6, 2000.0),
    (1e3, 1e3 / 4.0**8, 2e3 / 2.0**8),
    (1e3, 1e3 * 4.0**5, 2e3 * 2.0**5),
)

TUTORIAL = (0.1, 40.0, 0.1, 10.0)  # m, k, x0, v0; c = 0.5 gives ζ = 0.125

# Systems a user types (seven significant digits) within the critical
# tolerance |ζ − 1| ≤ 1e-9 but not exactly critical: c = (1 + δ)·2√(km) in f64.
# There the roots are −σ(1 ± √(ζ² − 1)), up to 4.5e-5·σ apart, and a double
# root −σ printed for both is that far from either.
TYPED_SYSTEMS = ((123.9996, 0.3212781), (0.02871, 5613.5), (7.5, 0.0451), (2.0, 19.62))
TYPED_OFFSETS = (("-9.9e-10", -9.9e-10), ("-6e-10", -6e-10), ("-1e-10", -1e-10),
                 ("1e-10", 1e-10), ("6e-10", 6e-10), ("9.9e-10", 9.9e-10))


def initial_conditions(kind, m, k, zeta):
    """(x0, v0) of a named kind, in f64 arithmetic."""
    omega_n = math.sqrt(k / m)
    if kind == "tutorial":
        return 0.1, 10.0
    if kind == "unit_x":
        return 1.0, 0.0
    if kind == "unit_v":
        return 0.0, 1.0
    if kind == "neg_v":
        return 0.0, -1.0
    if kind == "minus_omega":
        return 1.0, -omega_n
    if kind == "cross":
        # Faster than the fast eigenvector, −ωn(ζ + √(ζ²−1)) > −2ζωn: an
        # overdamped motion that crosses zero once.
        return 1.0, -2.1 * max(zeta, 1.0) * omega_n
    if kind == "fast_eigen":
        # v0 = λ_fast·x0: the slow mode is (nearly) absent.
        root = math.sqrt(zeta * zeta - 1.0)
        return 1.0, -omega_n * (zeta + root)
    raise ValueError(kind)


IC_CYCLE = ("tutorial", "unit_x", "unit_v", "neg_v", "minus_omega", "cross")


def family_of(zeta):
    """The family a target ζ belongs to, for grouping the test's error summary."""
    if zeta < 0:
        return "negative"
    if zeta == 0:
        return "undamped"
    if abs(zeta - 1) < 2e-3:
        return "near_critical"
    if zeta >= 10:
        return "large_zeta"
    return "underdamped" if zeta < 1 else "overdamped"


def case(name, family, m, c, k, x0, v0):
    return {"name": name, "family": family, "m": m, "c": c, "k": k, "x0": x0, "v0": v0}


def build_cases():
    cases = []
    for j, (label, zeta) in enumerate(TARGET_ZETAS):
        pairs = list(CORNERS_AND_CENTRE)
        if label in EDGE_ZETAS:
            pairs += EDGES
        for p, (m, k) in enumerate(pairs):
            kind = IC_CYCLE[(j + p) % len(IC_CYCLE)]
            x0, v0 = initial_conditions(kind, m, k, zeta)
            c = zeta * (2.0 * math.sqrt(k * m))
            name = f"zeta={label} m={m!r} k={k!r} ic={kind}"
            cases.append(case(name, family_of(zeta), m, c, k, x0, v0))
    for m, k in CORNERS_AND_CENTRE:
        x0, v0 = initial_conditions("fast_eigen", m, k, 100.0)
        c = 100.0 * (2.0 * math.sqrt(k * m))
        cases.append(case(f"zeta=100 m={m!r} k={k!r} ic=fast_eigen", "large_zeta", m, c, k, x0, v0))
    for i, (m, k, c) in enumerate(EXACTLY_CRITICAL):
        kinds = IC_CYCLE if i == 0 else (IC_CYCLE[i % len(IC_CYCLE)],)
        for kind in kinds:
            x0, v0 = initial_conditions(kind, m, k, 1.0)
            cases.append(case(f"exactly critical m={m!r} k={k!r} c={c!r} ic={kind}", "critical_exact", m, c, k, x0, v0))
    m, k, x0, v0 = TUTORIAL
    for c in (0.5, 4.0, 8.0):
        cases.append(case(f"tutorial c={c!r}", "tutorial", m, c, k, x0, v0))
    for label, zeta in TARGET_ZETAS:
        if family_of(zeta) == "near_critical" and label != "1":
            c = zeta * (2.0 * math.sqrt(k * m))
            cases.append(case(f"tutorial zeta={label}", "near_critical", m, c, k, x0, v0))
    for i, (m, k) in enumerate(TYPED_SYSTEMS):
        for j, (label, offset) in enumerate(TYPED_OFFSETS):
            kind = IC_CYCLE[(i + j) % len(IC_CYCLE)]
            x0, v0 = initial_conditions(kind, m, k, 1.0)
            c = (1.0 + offset) * (2.0 * math.sqrt(k * m))
            name = f"typed zeta=1{label if label.startswith('-') else '+' + label} m={m!r} k={k!r} ic={kind}"
            cases.append(case(name, "near_critical", m, c, k, x0, v0))
    return cases


def exact_discriminant(m, c, k):
    """c² − 4km of the f64 inputs, in exact rational arithmetic."""
    return Fraction(c) ** 2 - 4 * Fraction(k) * Fraction(m)


def horizon(m, c, k):
    """How long to sample, by regime (ωn = √(k/m), ζ of the f64 inputs):
    growing (ζ < 0): until the fastest-growing mode has grown by e^15;
    undamped: 20 periods; underdamped: 15 damped periods or until the envelope
    has decayed to e^-20, whichever is shorter; critically or overdamped: until
    the slow mode, λ = −ωn/(ζ + √(ζ²−1)), has decayed to e^-20."""
    with mp.workdps(30):
        m_, c_, k_ = mpf(m), mpf(c), mpf(k)
        omega_n = mp.sqrt(k_ / m_)
        zeta = c_ / (2 * mp.sqrt(k_ * m_))
        if zeta < 0:
            rate = -zeta * omega_n if zeta > -1 else omega_n * (-zeta + mp.sqrt(zeta**2 - 1))
            h = GROWTH_EXPONENT / rate
        elif zeta == 0:
            h = UNDAMPED_PERIODS * 2 * mp.pi / omega_n
        elif zeta < 1:
            omega_d = omega_n * mp.sqrt(1 - zeta**2)
            h = min(UNDERDAMPED_PERIODS * 2 * mp.pi / omega_d, DECAY_EXPONENT / (zeta * omega_n))
        else:
            slow = omega_n / (zeta + mp.sqrt(zeta**2 - 1))
            h = DECAY_EXPONENT / slow
        return float(h)


def sample_times(h):
    ts = {0.0}
    ts.update(h * f for f in TINY_FRACTIONS)
    ts.update(h * 10.0 ** (-9 + 9 * i / (LOG_POINTS - 1)) for i in range(LOG_POINTS))
    ts.update(h * j / UNIFORM_POINTS for j in range(1, UNIFORM_POINTS + 1))
    return sorted(ts)


def from_roots(m, c, k, x0, v0, ts, critical):
    """x, v from the roots of mλ² + cλ + k = 0 (the current mp precision)."""
    m, c, k, x0, v0 = (mpf(u) for u in (m, c, k, x0, v0))
    if critical:
        s = c / (2 * m)
        b = v0 + s * x0
        xs = [(x0 + b * mpf(t)) * mp.exp(-s * mpf(t)) for t in ts]
        vs = [(b - s * (x0 + b * mpf(t))) * mp.exp(-s * mpf(t)) for t in ts]
        return xs, vs
    root = mp.sqrt(mpc(c * c - 4 * k * m))
    l1, l2 = (-c + root) / (2 * m), (-c - root) / (2 * m)
    a1, a2 = (v0 - l2 * x0) / (l1 - l2), (l1 * x0 - v0) / (l1 - l2)
    xs, vs = [], []
    for t in ts:
        e1, e2 = a1 * mp.exp(l1 * mpf(t)), a2 * mp.exp(l2 * mpf(t))
        x, v = e1 + e2, l1 * e1 + l2 * e2
        for z in (x, v):
            assert abs(z.imag) <= mpf(10) ** (10 - mp.dps) * (abs(e1) + abs(e2)) * (1 + abs(l1)), z
        xs.append(x.real)
        vs.append(v.real)
    return xs, vs


def from_real_form(m, c, k, x0, v0, ts, discriminant):
    """x = e^(−σt)[x0·C + b·S], v = e^(−σt)[x0·q·S + b·C] − σx (current precision)."""
    m, c, k, x0, v0 = (mpf(u) for u in (m, c, k, x0, v0))
    s = c / (2 * m)
    q = (c * c - 4 * k * m) / (4 * m * m)
    b = v0 + s * x0
    xs, vs = [], []
    for t in (mpf(t) for t in ts):
        if discriminant > 0:
            mu = mp.sqrt(q)
            cc, ss = mp.cosh(mu * t), mp.sinh(mu * t) / mu
        elif discriminant < 0:
            wd = mp.sqrt(-q)
            cc, ss = mp.cos(wd * t), mp.sin(wd * t) / wd
        else:
            cc, ss = mpf(1), t
        e = mp.exp(-s * t)
        x = e * (x0 * cc + b * ss)
        xs.append(x)
        vs.append(e * (x0 * q * ss + b * cc) - s * x)
    return xs, vs


def roots(m, c, k):
    """λ1 = (−c − √(c² − 4km))/(2m), λ2 = (−c + √(c² − 4km))/(2m) (current precision)."""
    m, c, k = (mpf(u) for u in (m, c, k))
    root = mp.sqrt(mpc(c * c - 4 * k * m))
    return (-c - root) / (2 * m), (-c + root) / (2 * m)


def evaluate_roots(spec):
    m, c, k = (spec[u] for u in ("m", "c", "k"))
    with mp.workdps(CHECK_DPS):
        check = roots(m, c, k)
    with mp.workdps(PRIMARY_DPS):
        primary = roots(m, c, k)
        for p, q in zip(primary, check):
            if not abs(p - q) <= AGREEMENT * abs(q):
                sys.exit(f"{spec['name']}: the roots at two precisions differ by {mp.nstr(abs(p - q), 3)}")
        zeta = mpf(c) / (2 * mp.sqrt(mpf(k) * mpf(m)))
        return {
            "m": repr(m),
            "c": repr(c),
            "k": repr(k),
            "zeta_minus_1": mp.nstr(zeta - 1, 20),
            "lambda1": {"re": decimal(primary[0].real), "im": decimal(primary[0].imag)},
            "lambda2": {"re": decimal(primary[1].real), "im": decimal(primary[1].imag)},
        }


def assert_agree(name, label, primary, check):
    scale = max(abs(u) for u in check)
    worst = max(abs(p - q) for p, q in zip(primary, check))
    if not worst <= AGREEMENT * scale:
        sys.exit(f"{name}: {label} from the roots and from the real form differ by {mp.nstr(worst, 3)} (scale {mp.nstr(scale, 3)})")


def decimal(u):
    return mp.nstr(u, OUTPUT_DIGITS, strip_zeros=False)


def evaluate(spec):
    m, c, k, x0, v0 = (spec[u] for u in ("m", "c", "k", "x0", "v0"))
    for u in (m, c, k, x0, v0):
        assert math.isfinite(u)
    disc = exact_discriminant(m, c, k)
    ts = sample_times(horizon(m, c, k))
    with mp.workdps(CHECK_DPS):
        check_x, check_v = from_real_form(m, c, k, x0, v0, ts, disc)
    with mp.workdps(PRIMARY_DPS):
        xs, vs = from_roots(m, c, k, x0, v0, ts, disc == 0)
        assert_agree(spec["name"], "x", xs, check_x)
        assert_agree(spec["name"], "v", vs, check_v)
        zeta = mpf(c) / (2 * mp.sqrt(mpf(k) * mpf(m)))
        return {
            "name": spec["name"],
            "family": spec["family"],
            "zeta": mp.nstr(zeta, 20),
            "zeta_minus_1": mp.nstr(zeta - 1, 20),
            "exactly_critical": disc == 0,
            "m": repr(m),
            "c": repr(c),
            "k": repr(k),
            "x0": repr(x0),
            "v0": repr(v0),
            "t": [repr(t) for t in ts],
            "x": [decimal(u) for u in xs],
            "v": [decimal(u) for u in vs],
        }


def write_fixture(out, header, records):
    """`header` and a "cases" array of `records`, one line each."""
    lines = [json.dumps(header)[:-1] + ', "cases": [']
    lines += [json.dumps(c, ensure_ascii=False) + ("," if i + 1 < len(records) else "") for i, c in enumerate(records)]
    lines.append("]}")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")


def main():
    fixtures = Path(__file__).resolve().parent.parent / "tests" / "fixtures"
    out = fixtures / "response_reference.json"
    specs = build_cases()
    cases = [evaluate(spec) for spec in specs]
    names = [c["name"] for c in cases]
    assert len(set(names)) == len(names), "case names must be unique"
    for c in cases:
        if c["family"] == "critical_exact":
            assert c["exactly_critical"], c["name"]
    header = {
        "format": "zeta-response-reference-1",
        "generator": "tools/gen_reference.py",
        "equation": "m*x'' + c*x' + k*x = 0, x(0) = x0, x'(0) = v0",
        "precision_digits": PRIMARY_DPS,
        "checked_against_digits": CHECK_DPS,
    }
    write_fixture(out, header, cases)
    print(f"wrote {len(cases)} cases, {sum(len(c['t']) for c in cases)} points to {out}")
    systems = {}
    for spec in specs:
        systems.setdefault((spec["m"], spec["c"], spec["k"]), spec)
    roots_out = fixtures / "roots_reference.json"
    roots_header = {
        "format": "zeta-roots-reference-1",
        "generator": "tools/gen_reference.py",
        "equation": "m*lambda^2 + c*lambda + k = 0; lambda1 takes the minus sign of the root",
        "precision_digits": PRIMARY_DPS,
        "checked_against_digits": CHECK_DPS,
    }
    write_fixture(roots_out, roots_header, [evaluate_roots(spec) for spec in systems.values()])
    print(f"wrote the roots of {len(systems)} systems to {roots_out}")


if __name__ == "__main__":
    main()
