//! The PI step-size controller of the code DOPRI5: the error-based step
//! choice of Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4, with the
//! stabilising "PI" term of *Solving ODEs II*, §IV.2 (β = 0.04).
//!
//! With err the scaled error norm of the current step (accept when err ≤ 1)
//! and err_old that of the previous accepted step, the next step is
//! h_new = h · s · err^(−α) · err_old^β, α = 1/5 − 0.75·β, s = 0.9,
//! the ratio h_new/h kept within [1/5, 10]. The β term damps the oscillation
//! of step sizes that a plain err^(−1/5) rule shows near the stability limit.

/// Safety factor s: aim a little below the largest acceptable step.
const SAFETY: f64 = 0.9;
/// The step shrinks at most by this factor at once…
const MIN_RATIO: f64 = 0.2;
/// …and grows at most by this one.
const MAX_RATIO: f64 = 10.0;
/// The PI gain β.
const BETA: f64 = 0.04;
/// The exponent α = 1/(q + 1) − 0.75·β for the error estimate of order q = 4.
const ALPHA: f64 = 0.2 - 0.75 * BETA;
/// err_old never drops below this, so one very accurate step cannot make the
/// next one explode.
const MIN_ERR_OLD: f64 = 1e-4;

/// What to do with a step whose error norm has been measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Verdict {
    /// Keep the step; try `h_next` next.
    Accept { h_next: f64 },
    /// Discard the step; retry from the same point with `h_next`.
    Reject { h_next: f64 },
}

/// The controller's memory: err_old and whether the last step was rejected.
#[derive(Debug, Clone, Copy)]
pub(super) struct PiController {
    err_old: f64,
    rejected_last: bool,
}

impl PiController {
    pub(super) fn new() -> Self {
        PiController {
            err_old: MIN_ERR_OLD,
            rejected_last: false,
        }
    }

    /// The verdict on a step of size `h > 0` with error norm `err ≥ 0` (finite).
    pub(super) fn judge(&mut self, h: f64, err: f64) -> Verdict {
        let i_part = err.powf(ALPHA);
        if err <= 1.0 {
            let ratio = (self.err_old.powf(BETA) / i_part * SAFETY).clamp(MIN_RATIO, MAX_RATIO);
            // Right after a rejection, do not grow again at once.
            let h_next = if self.rejected_last {
                (h * ratio).min(h)
            } else {
                h * ratio
            };
            self.err_old = err.max(MIN_ERR_OLD);
            self.rejected_last = false;
            Verdict::Accept { h_next }
        } else {
            self.rejected_last = true;
            Verdict::Reject {
                h_next: h * (SAFETY / i_part).max(MIN_RATIO),
            }
        }
    }

    /// The step to retry with after a step that produced NaN or infinity:
    /// the largest cut the controller ever makes.
    pub(super) fn reject_non_finite(&mut self, h: f64) -> f64 {
        self.rejected_last = true;
        h * MIN_RATIO
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn next(verdict: Verdict) -> f64 {
        match verdict {
            Verdict::Accept { h_next } | Verdict::Reject { h_next } => h_next,
        }
    }

    #[test]
    fn accepts_errors_up_to_one_and_rejects_above() {
        let mut controller = PiController::new();
        assert!(matches!(controller.judge(0.1, 1.0), Verdict::Accept { .. }));
        assert!(matches!(
            controller.judge(0.1, 1.0001),
            Verdict::Reject { .. }
        ));
    }

    #[test]
    fn a_rejected_step_shrinks_and_the_ratio_is_bounded() {
        let mut controller = PiController::new();
        let h_next = next(controller.judge(1.0, 2.0));
        assert!((MIN_RATIO..1.0).contains(&h_next));
        assert_eq!(next(controller.judge(1.0, 1e12)), MIN_RATIO);
        let mut fresh = PiController::new();
        assert_eq!(next(fresh.judge(1.0, 0.0)), MAX_RATIO);
    }

    #[test]
    fn no_growth_right_after_a_rejection() {
        let mut controller = PiController::new();
        controller.judge(1.0, 5.0);
        assert_eq!(next(controller.judge(0.5, 1e-8)), 0.5);
        // The step after that may grow again.
        assert!(next(controller.judge(0.5, 1e-8)) > 0.5);
    }

    #[test]
    fn the_new_step_follows_the_pi_formula() {
        let mut controller = PiController::new();
        controller.judge(1.0, 0.5);
        let expected = 0.2 * SAFETY * 0.5_f64.powf(BETA) / 0.3_f64.powf(ALPHA);
        assert!((next(controller.judge(0.2, 0.3)) - expected).abs() <= 1e-15);
    }
}
