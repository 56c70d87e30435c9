//! Initial-value problems y′ = f(t, y), y(t0) = y0, for a state of `N` numbers.
//!
//! A model implements [`OdeSystem`] (it only has to say what f is); a method
//! such as [`Dopri5`] integrates it. Second-order equations are written as
//! first-order systems: m·ẍ + c·ẋ + k·x = 0 becomes y = (x, ẋ),
//! y′ = (ẋ, −(c·ẋ + k·x)/m).

mod butcher_tableau;
mod controller;
pub mod dopri5;

use std::fmt;

pub use dopri5::{DEFAULT_MAX_STEPS, Dopri5, STABILITY_RADIUS, Samples, fewest_stable_steps};

/// The right-hand side f of y′ = f(t, y).
///
/// `derivatives` writes f(t, y) into `dy`. It must not panic; where the model
/// is undefined it may write NaN, which the integrator reports as
/// [`OdeError::NonFinite`].
///
/// Closures of the form `|t, y, dy| …` implement the trait, so a small
/// system needs no type of its own.
pub trait OdeSystem<const N: usize> {
    /// dy ← f(t, y).
    fn derivatives(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]);
}

impl<F, const N: usize> OdeSystem<N> for F
where
    F: Fn(f64, &[f64; N], &mut [f64; N]),
{
    fn derivatives(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        self(t, y, dy)
    }
}

/// How large a local error an adaptive method accepts.
///
/// A step is accepted when its estimated local error e satisfies
/// √(Σᵢ (eᵢ / sᵢ)² / N) ≤ 1 with sᵢ = atol + rtol·max(|yᵢ(t)|, |yᵢ(t + h)|):
/// each component is held to `rtol` relative to its size, or to `atol` where
/// it is near zero. The global error (after many steps) is usually a small
/// multiple of that.
///
/// Valid values: `rtol ≥ 0`, `atol > 0`, both finite (a positive `atol`
/// keeps the scale sᵢ away from zero when a component vanishes).
/// The default is `rtol = 1e-10`, `atol = 1e-12`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, in the units of the state.
    pub atol: f64,
}

impl Tolerances {
    /// The tolerances checked: finite, `rtol ≥ 0`, `atol > 0`.
    pub fn validate(&self) -> Result<(), OdeError> {
        let valid =
            self.rtol.is_finite() && self.atol.is_finite() && self.rtol >= 0.0 && self.atol > 0.0;
        if valid {
            Ok(())
        } else {
            Err(OdeError::InvalidTolerances {
                rtol: self.rtol,
                atol: self.atol,
            })
        }
    }
}

impl Default for Tolerances {
    /// `rtol = 1e-10`, `atol = 1e-12`: about ten correct digits on states of
    /// order one, so a simulation can be compared with a closed form, at a
    /// cost of about 200 steps per period of an oscillation.
    fn default() -> Self {
        Tolerances {
            rtol: 1e-10,
            atol: 1e-12,
        }
    }
}

/// The time of sample `index` out of `samples` evenly spaced on [0, t_end]:
/// tᵢ = i·T/(N − 1), computed directly (never by adding up steps), and the
/// last one exactly `t_end` (the quotient could round away from it).
///
/// `samples` must be at least 2 for the spacing to be defined; callers check
/// that first (see [`OdeError::TooFewSamples`]).
pub fn sample_time(index: usize, samples: usize, t_end: f64) -> f64 {
    if index >= samples.saturating_sub(1) {
        t_end
    } else {
        index as f64 * t_end / (samples - 1) as f64
    }
}

/// Why an integration could not deliver a solution.
#[derive(Debug, Clone, PartialEq)]
pub enum OdeError {
    /// The tolerances are negative, zero where they must be positive, or not finite.
    InvalidTolerances { rtol: f64, atol: f64 },
    /// An interval [t0, t1] that is not finite or runs backwards (t1 < t0).
    InvalidInterval { t0: f64, t1: f64 },
    /// A sampling end time T that is not finite and positive.
    InvalidEndTime { t_end: f64 },
    /// Fewer than two samples: their spacing T/(N − 1) is undefined.
    TooFewSamples { samples: usize },
    /// A component of the initial state is NaN or infinite.
    NonFiniteInitialState { index: usize, value: f64 },
    /// The system produced NaN or infinity near time `t`, and no smaller
    /// step avoided it.
    NonFinite { t: f64 },
    /// The error control asked for a step too small to advance time at `t`
    /// (h ≤ 10·ε·|t|): the solution is probably singular there.
    StepSizeTooSmall { t: f64, h: f64 },
    /// `max_steps` step attempts did not reach the end; the last accepted time was `t`.
    MaxSteps { t: f64, max_steps: usize },
    /// Refused before integrating: reaching `t_end` takes at least `steps`
    /// stable steps ([`fewest_stable_steps`] for the fastest root, of
    /// modulus `rate`), more than the `max_steps` a run may take.
    BeyondStepBudget {
        t_end: f64,
        rate: f64,
        steps: f64,
        max_steps: usize,
    },
}

impl fmt::Display for OdeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OdeError::InvalidTolerances { rtol, atol } => write!(
                f,
                "tolerances must be finite with rtol >= 0 and atol > 0, got rtol = {rtol}, atol = {atol}"
            ),
            OdeError::InvalidInterval { t0, t1 } => write!(
                f,
                "the interval must be finite with t1 >= t0, got t0 = {t0}, t1 = {t1}"
            ),
            OdeError::InvalidEndTime { t_end } => {
                write!(
                    f,
                    "the end time must be a finite number greater than 0, got {t_end}"
                )
            }
            OdeError::TooFewSamples { samples } => {
                write!(f, "at least 2 samples are needed, got {samples}")
            }
            OdeError::NonFiniteInitialState { index, value } => {
                write!(
                    f,
                    "the initial state must be finite, got y0[{index}] = {value}"
                )
            }
            OdeError::NonFinite { t } => write!(
                f,
                "the system produced a non-finite value (NaN or infinity) at t = {}",
                Readable(*t)
            ),
            OdeError::StepSizeTooSmall { t, h } => write!(
                f,
                "the step size fell to {} at t = {}: the solution is probably singular there",
                Readable(*h),
                Readable(*t)
            ),
            OdeError::MaxSteps { t, max_steps } => write!(
                f,
                "gave up after {max_steps} steps at t = {} before reaching the end",
                Readable(*t)
            ),
            OdeError::BeyondStepBudget {
                rate,
                steps,
                max_steps,
                ..
            } => write!(
                f,
                "at least {steps:.1e} steps are needed, more than the {max_steps} the integrator may take (no stable step is longer than {STABILITY_RADIUS}/|λ| = {:.3e} s, |λ| = {rate:.3e} 1/s the fastest root)",
                STABILITY_RADIUS / rate,
            ),
        }
    }
}

impl std::error::Error for OdeError {}

/// A time in a message: Rust's shortest form from 1e-4 to 1e6, with an
/// exponent and 7 significant digits outside (never 300 digits).
struct Readable(f64);

impl fmt::Display for Readable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let value = self.0;
        if value == 0.0 || (1e-4..1e6).contains(&value.abs()) {
            write!(f, "{value}")
        } else {
            write!(f, "{value:.6e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_tolerances_are_valid() {
        assert_eq!(Tolerances::default().validate(), Ok(()));
    }

    #[test]
    fn rejects_negative_zero_or_non_finite_tolerances() {
        for (rtol, atol) in [
            (-1e-9, 1e-12),
            (1e-9, 0.0),
            (f64::NAN, 1e-12),
            (1e-9, f64::INFINITY),
        ] {
            let error = Tolerances { rtol, atol }.validate().unwrap_err();
            assert!(
                matches!(error, OdeError::InvalidTolerances { .. }),
                "{error}"
            );
        }
        assert_eq!(
            Tolerances {
                rtol: 0.0,
                atol: 1e-9
            }
            .validate(),
            Ok(())
        );
    }

    #[test]
    fn sample_times_are_computed_directly_and_end_exactly_at_t_end() {
        let t_end = 0.7;
        assert_eq!(sample_time(0, 8, t_end), 0.0);
        for i in 0..7 {
            assert_eq!(sample_time(i, 8, t_end), i as f64 * 0.7 / 7.0);
        }
        assert_eq!(sample_time(7, 8, t_end), t_end);
    }

    #[test]
    fn errors_name_their_values() {
        let message = OdeError::NonFinite { t: 0.5 }.to_string();
        assert!(message.contains("t = 0.5"), "{message}");
        let message = OdeError::TooFewSamples { samples: 1 }.to_string();
        assert!(message.contains("got 1"), "{message}");
        let message = OdeError::MaxSteps {
            t: 3.3056759331622315e-47,
            max_steps: 10,
        }
        .to_string();
        assert!(message.contains("t = 3.305676e-47 before"), "{message}");
    }
}
