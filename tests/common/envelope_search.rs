//! The design search on the pendulum, kept with the tests because only
//! they use it: the damper coefficient for a given envelope at a given time,
//! by Brent's method over a bracket that holds the only root. The lessons
//! solve the same question with their own goal solver; this search is the
//! oracle it is tested against, on the linearised and the nonlinear model.

use std::fmt;

use zeta::physics::Derived;
use zeta::physics::examples::SpringPendulum;
use zeta::physics::examples::design::{DesignError, nonlinear_envelope};
use zeta::physics::ode::Tolerances;
use zeta::physics::roots::{self, DEFAULT_MAX_ITERATIONS, RootError, Tolerance};

/// How closely the search locates its damping coefficient: relative 1e-12.
pub const DESIGN_TOLERANCE: Tolerance = Tolerance {
    relative: 1e-12,
    absolute: 0.0,
};

/// The integrator tolerances inside the nonlinear search: rtol = 1e-13,
/// atol = 1e-18 rad. A relative change of 1e-12 in c moves the tutorial's
/// envelope at 3 s (0.0035 rad) by only about 1.4e-14 rad, so the integration
/// error must be smaller still, or the search would locate integration
/// noise (tests/examples_physics.rs proves the margin).
pub const SEARCH_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-13,
    atol: 1e-18,
};

/// "The swing's envelope falls to `amplitude` (rad) by `time` (s)."
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvelopeGoal {
    pub amplitude: f64,
    pub time: f64,
}

impl EnvelopeGoal {
    /// The tutorial's goal: 0.0035 rad (2 % of θ0) at t = 3 s.
    pub const TUTORIAL: EnvelopeGoal = EnvelopeGoal {
        amplitude: 0.0035,
        time: 3.0,
    };
}

/// Why the search found no damping coefficient.
#[derive(Debug, Clone, PartialEq)]
pub enum SearchError {
    /// The envelope itself could not be had (no oscillation, a failed simulation).
    Design(DesignError),
    /// The damper's line passes through the pivot at θ = 0, so the damper
    /// does not act on the linearised swing.
    NoLever,
    /// No coefficient in [low, high] (N·s/m) reaches the goal: the envelope
    /// is `at_low` and `at_high` at the ends, both on the same side of `goal`.
    Unreachable {
        goal: f64,
        low: f64,
        high: f64,
        at_low: f64,
        at_high: f64,
    },
    /// The root finder failed otherwise.
    Root(RootError),
}

impl From<DesignError> for SearchError {
    fn from(error: DesignError) -> SearchError {
        SearchError::Design(error)
    }
}

impl fmt::Display for SearchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SearchError::Design(error) => write!(f, "{error}"),
            SearchError::NoLever => f.write_str(
                "the damper's line passes through the pivot at θ = 0: no damping coefficient changes the small swing",
            ),
            SearchError::Unreachable {
                goal,
                low,
                high,
                at_low,
                at_high,
            } => write!(
                f,
                "no damping coefficient between {low} and {high} N·s/m gives the envelope at the goal time (rad) = {goal}: \
                 it is {at_low} at {low} N·s/m and {at_high} at {high} N·s/m"
            ),
            SearchError::Root(error) => write!(f, "the root finder failed: {error}"),
        }
    }
}

/// The interval of damper coefficients the search looks in: from 0 to the c
/// at which the linearised envelope of a release from rest is smallest at
/// the goal time. For θ̇0 = 0, A·e^(−σt) = θ0·e^(−ζωn·t)/√(1 − ζ²) has
/// d ln/dζ = ζ/(1 − ζ²) − ωn·t, which vanishes at
/// ζ* = (√(1 + 4(ωn·t)²) − 1)/(2ωn·t): below it the envelope falls with c,
/// so a root there is the only one. The damper's ζ is c·L′(0)²/c_cr, so the
/// end is ζ*·c_cr/L′(0)².
pub fn envelope_search_bracket(
    pendulum: &SpringPendulum,
    goal: EnvelopeGoal,
) -> Result<[f64; 2], SearchError> {
    let lever = pendulum.damper_lever();
    if lever == 0.0 {
        return Err(SearchError::NoLever);
    }
    let d = Derived::new(&pendulum.linearized());
    let wt = d.omega_n * goal.time;
    // (√(1 + 4w²) − 1)/(2w), written without the cancellation at small w.
    let zeta_star = 2.0 * wt / ((1.0 + 4.0 * wt * wt).sqrt() + 1.0);
    Ok([0.0, zeta_star * d.c_cr / (lever * lever)])
}

/// The damper coefficient c at which `envelope` of the pendulum with that c
/// equals the goal: Brent's method on envelope(c) − amplitude over
/// [`envelope_search_bracket`].
pub fn envelope_damping<E>(
    pendulum: &SpringPendulum,
    goal: EnvelopeGoal,
    envelope: E,
) -> Result<f64, SearchError>
where
    E: Fn(&SpringPendulum) -> Result<f64, SearchError>,
{
    let [low, high] = envelope_search_bracket(pendulum, goal)?;
    let at = |c: f64| envelope(&SpringPendulum { c, ..*pendulum });
    let (at_low, at_high) = (at(low)?, at(high)?);
    let miss = |value: f64| value - goal.amplitude;
    if miss(at_low).signum() == miss(at_high).signum() && miss(at_low) != 0.0 {
        return Err(SearchError::Unreachable {
            goal: goal.amplitude,
            low,
            high,
            at_low,
            at_high,
        });
    }
    // The root finder needs a plain function: an error inside is kept aside
    // and reported instead of its result.
    let mut failure = None;
    let root = roots::brent(
        |c| match at(c) {
            Ok(value) => miss(value),
            Err(error) => {
                failure.get_or_insert(error);
                f64::NAN
            }
        },
        low,
        high,
        DESIGN_TOLERANCE,
        DEFAULT_MAX_ITERATIONS,
    );
    match (failure, root) {
        (Some(error), _) => Err(error),
        (None, Ok(root)) => Ok(root.x),
        (None, Err(error)) => Err(SearchError::Root(error)),
    }
}

/// The damper coefficient c at which the nonlinear pendulum's envelope
/// (`nonlinear_envelope`, simulated at [`SEARCH_TOLERANCES`]) equals the goal.
///
/// For the tutorial's pendulum and goal this is 21.0994822 N·s/m, 8.2e-4
/// above the linear 21.0820942: away from θ = 0 the damper's lever arm is
/// shorter than l/2, so the large early swings are damped less.
pub fn nonlinear_envelope_damping(
    pendulum: &SpringPendulum,
    goal: EnvelopeGoal,
) -> Result<f64, SearchError> {
    envelope_damping(pendulum, goal, |candidate| {
        Ok(nonlinear_envelope(candidate, goal.time, SEARCH_TOLERANCES)?)
    })
}
