//! The textbook closed forms and their constants (the reference's Eqs. 12–25).
//!
//! These are what the lessons show. They are exact in exact arithmetic but
//! not a safe way to evaluate x(t) in floating point (see [`super::response`]);
//! here they serve display, the lessons' checks and the tests.

use super::Params;
use super::derived::Derived;
use super::regime::CRITICAL_TOLERANCE;

/// The closed form of x(t) for one system, chosen by the kind of its roots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ClosedForm {
    /// Complex roots (|ζ| < 1): x = A·e^(−σt)·sin(ωd t + φ), Eq. (12), with
    /// A = √(x0² + ((v0 + σx0)/ωd)²) (Eq. 16) and φ = atan2(ωd·x0, v0 + σx0)
    /// (Eq. 17, with the quadrant kept).
    ComplexPair {
        amplitude: f64,
        phase: f64,
        omega_d: f64,
        decay_rate: f64,
    },
    /// A double root (ζ = 1): x = (a1 + a2·t)·e^(−σt), Eqs. (23–25), with
    /// a1 = x0 and a2 = v0 + σx0 (σ = ωn when ζ = 1).
    DoubleRoot { a1: f64, a2: f64, decay_rate: f64 },
    /// Two real roots (|ζ| > 1): x = a1·e^(λ1 t) + a2·e^(λ2 t), Eqs. (19–21),
    /// a1 = (λ2·x0 − v0)/(λ2 − λ1), a2 = (v0 − λ1·x0)/(λ2 − λ1).
    RealPair {
        a1: f64,
        a2: f64,
        lambda1: f64,
        lambda2: f64,
    },
}

impl ClosedForm {
    /// The closed form of `params`, which must satisfy [`Params::validate`].
    pub fn new(params: &Params) -> ClosedForm {
        let d = Derived::new(params);
        let Params { x0, v0, .. } = *params;
        let sigma = d.decay_rate;
        let distance_from_critical = d.zeta.abs() - 1.0;
        if distance_from_critical.abs() <= CRITICAL_TOLERANCE {
            ClosedForm::DoubleRoot {
                a1: x0,
                a2: v0 + sigma * x0,
                decay_rate: sigma,
            }
        } else if distance_from_critical < 0.0 {
            let omega_d = d.omega_n * (1.0 - d.zeta * d.zeta).sqrt();
            let b = v0 + sigma * x0;
            ClosedForm::ComplexPair {
                amplitude: x0.hypot(b / omega_d),
                phase: (omega_d * x0).atan2(b),
                omega_d,
                decay_rate: sigma,
            }
        } else {
            let (lambda1, lambda2) = (d.roots[0].re, d.roots[1].re);
            let gap = lambda2 - lambda1;
            ClosedForm::RealPair {
                a1: (lambda2 * x0 - v0) / gap,
                a2: (v0 - lambda1 * x0) / gap,
                lambda1,
                lambda2,
            }
        }
    }

    /// x(t) and v(t) straight from the textbook formula (for checks, not for plots).
    pub fn position_velocity(&self, t: f64) -> (f64, f64) {
        match *self {
            ClosedForm::ComplexPair {
                amplitude,
                phase,
                omega_d,
                decay_rate,
            } => {
                let envelope = amplitude * (-decay_rate * t).exp();
                let (sin, cos) = (omega_d * t + phase).sin_cos();
                (
                    envelope * sin,
                    envelope * (omega_d * cos - decay_rate * sin),
                )
            }
            ClosedForm::DoubleRoot { a1, a2, decay_rate } => {
                let decay = (-decay_rate * t).exp();
                let x = (a1 + a2 * t) * decay;
                (x, a2 * decay - decay_rate * x)
            }
            ClosedForm::RealPair {
                a1,
                a2,
                lambda1,
                lambda2,
            } => {
                let (e1, e2) = ((lambda1 * t).exp(), (lambda2 * t).exp());
                (a1 * e1 + a2 * e2, a1 * lambda1 * e1 + a2 * lambda2 * e2)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Response;

    #[test]
    fn constants_reproduce_the_initial_conditions() {
        for c in [0.0, 0.5, 3.9, 4.0, 8.0, 40.0, -0.5, -8.0] {
            let p = Params {
                c,
                ..Params::REFERENCE
            };
            let (x, v) = ClosedForm::new(&p).position_velocity(0.0);
            assert!((x - p.x0).abs() < 1e-14, "c = {c}: x(0) = {x}");
            assert!((v - p.v0).abs() < 1e-12, "c = {c}: v(0) = {v}");
        }
    }

    #[test]
    fn phase_keeps_its_quadrant_when_the_denominator_is_negative() {
        // v0 + σ·x0 < 0: tan⁻¹ of the ratio would land in the wrong half-plane.
        let p = Params {
            v0: -10.0,
            ..Params::REFERENCE
        };
        let ClosedForm::ComplexPair { phase, .. } = ClosedForm::new(&p) else {
            panic!("expected complex roots");
        };
        assert!(phase > std::f64::consts::FRAC_PI_2, "phase = {phase}");
        let (x, _) = ClosedForm::new(&p).position_velocity(0.0);
        assert!((x - p.x0).abs() < 1e-15);
    }

    #[test]
    fn agrees_with_the_exact_response_away_from_critical() {
        for c in [0.5, 8.0, 20.0] {
            let p = Params {
                c,
                ..Params::REFERENCE
            };
            let (form, exact) = (ClosedForm::new(&p), Response::new(&p));
            for i in 0..50 {
                let t = i as f64 * 0.01;
                let (x, v) = form.position_velocity(t);
                let s = exact.state(t);
                assert!(
                    (x - s.x).abs() < 1e-13 && (v - s.v).abs() < 1e-11,
                    "c = {c}, t = {t}"
                );
            }
        }
    }
}
