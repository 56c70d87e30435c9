#!/usr/bin/env python3
"""The anchor `zeta identify` is timed against (docs/performance.md): the
usual lab script, pandas.read_csv, then scipy.optimize.curve_fit of
x(t) = e^(−στ)(a cos ωd τ + b sin ωd τ) + x̄ over the samples after a
release time given by hand, from a start near the answer (ωd within 1 %,
σ within 10 %: more than a lab script knows, so the anchor is not slowed by
a poor start).

    python3 tools/gen_long_decay.py /tmp/decay_1e6.csv
    python3 tools/identify_anchor.py /tmp/decay_1e6.csv 1.0

Prints ζ and ωn with the 95 % half-width of ζ from curve_fit's covariance.
"""

import sys

import numpy as np
import pandas as pd
from scipy.optimize import curve_fit


def model(t, sigma, omega_d, a, b, offset):
    return np.exp(-sigma * t) * (a * np.cos(omega_d * t) + b * np.sin(omega_d * t)) + offset


def main(path, release):
    data = pd.read_csv(path)
    t, x = data.iloc[:, 0].to_numpy(), data.iloc[:, 1].to_numpy()
    after = t >= release
    tau, x = t[after] - release, x[after]
    rest = np.median(x)
    start = (0.3, 31.0, x[0] - rest, 0.0, rest)
    p, cov = curve_fit(model, tau, x, p0=start)
    sigma, omega_d = p[0], p[1]
    omega_n = np.hypot(sigma, omega_d)
    zeta = sigma / omega_n
    # ∂ζ/∂σ = ωd²/ωn³, ∂ζ/∂ωd = −σ·ωd/ωn³.
    g = np.array([omega_d**2, -sigma * omega_d]) / omega_n**3
    half = 1.96 * np.sqrt(g @ cov[:2, :2] @ g)
    print(f"zeta = {zeta:.7f} ± {half:.1e}, omega_n = {omega_n:.5f} rad/s")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]))
