//! The exact free response x(t), v(t), a(t), by one branch-free formula.
//!
//! With σ = c/(2m) (the decay rate ζωn), ωn² = k/m and q = σ² − ωn² = ωn²(ζ² − 1),
//! every solution of m·ẍ + c·ẋ + k·x = 0 is
//!
//! ```text
//! y(t) = y(0)·f(t) + (ẏ(0) + σ·y(0))·g(t),   f = e^(−σt)·C(t),  g = e^(−σt)·S(t)
//! C(t) = cos(ωd t),  S(t) = sin(ωd t)/ωd       when q < 0 (ωd = √−q)
//! C(t) = cosh(μt),   S(t) = sinh(μt)/μ         when q ≥ 0 (μ = √q, S → t as μ → 0)
//! ```
//!
//! and y can be x, v or a, because each satisfies the same equation. The
//! textbook forms (A·sin(ωd t + φ), a1·e^(λ1 t) + a2·e^(λ2 t), (a1 + a2 t)e^(−ωn t))
//! are shown in the lessons but never evaluated: near ζ = 1 their constants
//! carry 1/√(ζ² − 1) and cancel catastrophically, and for large ζωn·t the
//! product e^(−σt)·cosh(μt) is 0·∞. Here, for real roots, the exponents are
//! merged before exponentiating:
//!
//! ```text
//! f = e^(r t)·(1 + e^(−2μt))/2,   g = e^(r t)·(1 − e^(−2μt))/(2μ),   r = −σ + μ
//! ```
//!
//! with r, the larger root, computed as −ωn²/(σ + μ) when σ > 0 to avoid
//! cancellation, and (1 − e^(−2μt))/(2μ) as −expm1(−2μt)/(2μ), which tends
//! smoothly to t: the critically damped case is not a special case.

use std::fmt;

use super::Params;

/// The largest phase ωd·t (rad) at which an oscillation is followed: there
/// the rounding of t alone (ε·ωd·t) moves the phase by 2.2e-4 rad, and
/// beyond it the sampled x(t) would soon be noise (at 1e308 s the phase of
/// the tutorial's system overflows to ∞).
pub const MAX_PHASE: f64 = 1e12;

/// Why the response is not followed up to a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HorizonError {
    /// ωd·T > [`MAX_PHASE`].
    TooManyPeriods { t_end: f64, longest: f64 },
    /// The growing motion exceeds the largest f64 (about 1.8e308) before T.
    Overflows { t_end: f64, overflow_at: f64 },
}

impl fmt::Display for HorizonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HorizonError::TooManyPeriods { t_end, longest } => write!(
                f,
                "T = {t_end:.3e} s is longer than zeta follows this oscillation, {longest:.3e} s: 1e12 rad of phase ωd·t (1.6e11 periods), beyond which the rounding of t alone blurs the phase"
            ),
            HorizonError::Overflows { t_end, overflow_at } => write!(
                f,
                "the growing motion exceeds the largest number zeta can represent (about 1.8e308) near t = {overflow_at:.3e} s, before T = {t_end:.3e} s; choose a shorter time"
            ),
        }
    }
}

impl std::error::Error for HorizonError {}

/// Position, velocity and acceleration at one instant (m, m/s, m/s²).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    pub x: f64,
    pub v: f64,
    pub a: f64,
}

/// The shape of the fundamental solutions, fixed by the sign of q = σ² − ωn².
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kernel {
    /// q < 0: complex roots −σ ± jωd.
    Oscillatory { omega_d: f64 },
    /// q ≥ 0: real roots −σ ± μ; `larger_root` = −σ + μ (μ = 0: a double root).
    Real { mu: f64, larger_root: f64 },
}

/// The closed-form free response of one system, ready to evaluate at any t.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    params: Params,
    sigma: f64,
    omega_n_sq: f64,
    kernel: Kernel,
}

/// q = σ² − ωn² = (c² − 4km)/(4m²), with c² − 4km formed by error-free
/// products so that exactly critical inputs give exactly q = 0 and q keeps
/// its relative precision close to ζ = 1.
pub fn discriminant(params: &Params) -> f64 {
    let Params { m, c, k, .. } = *params;
    let cc = c * c;
    let cc_err = c.mul_add(c, -cc);
    let km = k * m;
    let km_err = k.mul_add(m, -km);
    let d = (cc - 4.0 * km) + (cc_err - 4.0 * km_err);
    d / (4.0 * m * m)
}

impl Response {
    /// The response of `params`, which must satisfy [`Params::validate`].
    pub fn new(params: &Params) -> Response {
        let sigma = params.c / (2.0 * params.m);
        let omega_n_sq = params.k / params.m;
        let q = discriminant(params);
        let kernel = if q < 0.0 {
            Kernel::Oscillatory {
                omega_d: (-q).sqrt(),
            }
        } else {
            let mu = q.sqrt();
            let larger_root = if sigma > 0.0 {
                -omega_n_sq / (sigma + mu)
            } else {
                mu - sigma
            };
            Kernel::Real { mu, larger_root }
        };
        Response {
            params: *params,
            sigma,
            omega_n_sq,
            kernel,
        }
    }

    /// The parameters this response was built from.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The decay rate σ = ζωn = c/(2m) in 1/s.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// ωn² = k/m in 1/s².
    pub fn omega_n_sq(&self) -> f64 {
        self.omega_n_sq
    }

    /// The kind of fundamental solutions.
    pub fn kernel(&self) -> Kernel {
        self.kernel
    }

    /// x, v and a at time t (any real t; finite whenever the true values fit in an f64).
    ///
    /// With real roots a is not combined from a0 and the jerk: when the
    /// damping is heavy a0 ≈ −2σ·v0 is huge and a(t) in the slow tail is its
    /// difference with an equally huge term (ζ = 1.6e26 gave −4e37 for
    /// +0.029). Instead a = λ1·p + λ2·v, where p = v − λ2·x is the fast
    /// mode alone, p(t) = (v0 − λ2·x0)·e^(λ1·t): each term keeps its own
    /// relative precision.
    pub fn state(&self, t: f64) -> State {
        let (f, g) = self.fundamentals(t);
        let Params { x0, v0, .. } = self.params;
        let a0 = self.acceleration_at(x0, v0);
        let v = combine(v0, a0, self.sigma, f, g);
        let a = match self.kernel {
            Kernel::Oscillatory { .. } => {
                let jerk0 = self.acceleration_at(v0, a0);
                combine(a0, jerk0, self.sigma, f, g)
            }
            Kernel::Real { larger_root, .. } => {
                let smaller_root = self.smaller_root(larger_root);
                let fast_mode = (v0 - larger_root * x0) * (smaller_root * t).exp();
                smaller_root * fast_mode + larger_root * v
            }
        };
        State {
            x: combine(x0, v0, self.sigma, f, g),
            v,
            a,
        }
    }

    /// Whether x, v and a are followed over [0, `t_end`] (T > 0): at most
    /// [`MAX_PHASE`] of an oscillation, and no growth beyond the f64 range
    /// (then the time where it overflows is located by bisection, 64 steps).
    pub fn check_horizon(&self, t_end: f64) -> Result<(), HorizonError> {
        if let Kernel::Oscillatory { omega_d } = self.kernel {
            let phase = omega_d * t_end;
            if phase > MAX_PHASE {
                return Err(HorizonError::TooManyPeriods {
                    t_end,
                    longest: MAX_PHASE / omega_d,
                });
            }
        }
        let finite = |t: f64| {
            let State { x, v, a } = self.state(t);
            x.is_finite() && v.is_finite() && a.is_finite()
        };
        if finite(t_end) {
            return Ok(());
        }
        let (mut below, mut beyond) = (0.0, t_end);
        for _ in 0..64 {
            let middle = 0.5 * (below + beyond);
            if finite(middle) {
                below = middle;
            } else {
                beyond = middle;
            }
        }
        Err(HorizonError::Overflows {
            t_end,
            overflow_at: beyond,
        })
    }

    /// λ1, the smaller real root, from the larger one λ2 = `larger_root`:
    /// −(σ + μ) when σ > 0, else ωn²/λ2 (the product of the roots is ωn²),
    /// both free of cancellation.
    pub fn smaller_root(&self, larger_root: f64) -> f64 {
        match self.kernel {
            Kernel::Real { mu, .. } if self.sigma > 0.0 => -(self.sigma + mu),
            _ => self.omega_n_sq / larger_root,
        }
    }

    /// x(t) in m.
    pub fn x(&self, t: f64) -> f64 {
        self.state(t).x
    }

    /// ÿ = −2σ·ẏ − ωn²·y: the next derivative of any solution y from y and ẏ.
    fn acceleration_at(&self, y: f64, y_dot: f64) -> f64 {
        -2.0 * self.sigma * y_dot - self.omega_n_sq * y
    }

    /// The fundamental solutions (f, g) = (e^(−σt)·C(t), e^(−σt)·S(t)) at t:
    /// f(0) = 1, ḟ(0) = −σ; g(0) = 0, ġ(0) = 1.
    pub fn fundamentals(&self, t: f64) -> (f64, f64) {
        match self.kernel {
            Kernel::Oscillatory { omega_d } => {
                let decay = (-self.sigma * t).exp();
                if decay == 0.0 {
                    return (0.0, 0.0); // whatever the phase, even one too large to compute
                }
                let (sin, cos) = (omega_d * t).sin_cos();
                (decay * cos, decay * sin / omega_d)
            }
            Kernel::Real { mu, larger_root } => {
                let growth = (larger_root * t).exp();
                let y = 2.0 * mu * t;
                let sinh_part = if y.abs() < 1e-250 {
                    t
                } else {
                    -(-y).exp_m1() / (2.0 * mu)
                };
                let cosh_part = 1.0 + (-y).exp();
                (growth * cosh_part / 2.0, growth * sinh_part)
            }
        }
    }
}

/// y(t) = y0·f + (ẏ0 + σ·y0)·g.
fn combine(y0: f64, y0_dot: f64, sigma: f64, f: f64, g: f64) -> f64 {
    y0 * f + (y0_dot + sigma * y0) * g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_at_the_initial_conditions() {
        for c in [0.0, 0.5, 4.0, 8.0, -0.5, -9.0] {
            let p = Params {
                c,
                ..Params::REFERENCE
            };
            let s = Response::new(&p).state(0.0);
            assert_eq!((s.x, s.v), (p.x0, p.v0), "c = {c}");
            assert!((p.m * s.a + p.c * s.v + p.k * s.x).abs() < 1e-12);
        }
    }

    #[test]
    fn exactly_critical_inputs_give_a_double_root() {
        let p = Params {
            m: 0.5,
            c: 4.0,
            k: 8.0,
            x0: 1.0,
            v0: 0.0,
        };
        assert_eq!(discriminant(&p), 0.0);
        assert_eq!(
            Response::new(&p).kernel(),
            Kernel::Real {
                mu: 0.0,
                larger_root: -4.0
            }
        );
    }

    #[test]
    fn discriminant_keeps_its_precision_next_to_critical() {
        // 0.1 is not a dyadic number: 4·40·0.1 exceeds 16 by 8.88e-16 exactly,
        // so c = 4 is (very slightly) underdamped and q = −8.88e-16/(4·0.1²).
        let p = Params {
            c: 4.0,
            ..Params::REFERENCE
        };
        let exact = -8.881784197001252e-16 / (4.0 * 0.1 * 0.1);
        assert!((discriminant(&p) - exact).abs() <= 1e-15 * exact.abs());
    }

    #[test]
    fn critical_response_matches_the_textbook_form() {
        let p = Params {
            c: 4.0,
            ..Params::REFERENCE
        };
        let r = Response::new(&p);
        for t in [0.01_f64, 0.1, 0.5, 1.0] {
            let textbook = (0.1 + (10.0 + 20.0 * 0.1) * t) * (-20.0 * t).exp();
            assert!((r.x(t) - textbook).abs() < 1e-15, "t = {t}");
        }
    }

    #[test]
    fn heavy_damping_keeps_the_acceleration_of_the_slow_tail() {
        // ζ = 1.6e26: once the fast mode has gone, x = A·e^(λ2·t), v = λ2·x
        // and a = λ2²·x; the a0/jerk combination gave −4.25e37 at t = 1.22 s.
        // a is as precise as v, whose v0 term cancels in the tail (about 1e-14
        // here; docs/numerics.md, "Known limit").
        let p = Params {
            m: 1e-3,
            c: 1e50,
            k: 1e50,
            ..Params::REFERENCE
        };
        let r = Response::new(&p);
        let Kernel::Real { larger_root, .. } = r.kernel() else {
            panic!("expected real roots");
        };
        for t in [1e-40, 1.2225071891962955, 4.89] {
            let s = r.state(t);
            let a = larger_root * larger_root * s.x;
            assert!(
                (s.a - a).abs() <= 1e-12 * a.abs(),
                "t = {t}: a = {}, λ2²x = {a}",
                s.a
            );
        }
        // At t = 0 it is still a0 = −(c·v0 + k·x0)/m.
        let a0 = -(p.c * p.v0 + p.k * p.x0) / p.m;
        assert!((r.state(0.0).a - a0).abs() <= 1e-15 * a0.abs());
    }

    #[test]
    fn large_damping_long_times_stay_finite() {
        let p = Params {
            c: 200.0 * 4.0,
            ..Params::REFERENCE
        }; // ζ = 200
        let r = Response::new(&p);
        let s = r.state(500.0);
        assert!(s.x.is_finite() && s.v.is_finite() && s.a.is_finite());
        assert!(s.x > 0.0);
    }
}
