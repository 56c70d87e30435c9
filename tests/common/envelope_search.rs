//! The physics core's own design search on the nonlinear pendulum: the
//! oracle the lessons' goal solver and the search's accuracy are tested
//! against.

use zeta::physics::examples::SpringPendulum;
use zeta::physics::examples::design::{
    self, DesignError, EnvelopeGoal, SEARCH_TOLERANCES, nonlinear_envelope,
};

/// The damper coefficient c at which the nonlinear pendulum's envelope
/// (`nonlinear_envelope`, simulated at `SEARCH_TOLERANCES`) equals the goal.
///
/// For the tutorial's pendulum and goal this is 21.0994822 N·s/m, 8.2e-4
/// above the linear 21.0820942: away from θ = 0 the damper's lever arm is
/// shorter than l/2, so the large early swings are damped less.
pub fn nonlinear_envelope_damping(
    pendulum: &SpringPendulum,
    goal: EnvelopeGoal,
) -> Result<f64, DesignError> {
    design::envelope_damping(pendulum, goal, |candidate| {
        nonlinear_envelope(candidate, goal.time, SEARCH_TOLERANCES)
    })
}
