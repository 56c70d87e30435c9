//! The pendulum's design question, answered by root finding: the damping
//! for a given envelope at a given time, on the nonlinear model (or, with
//! [`envelope_damping`], on any envelope).

use std::fmt;

use crate::physics::ode::{OdeError, Tolerances};
use crate::physics::roots::{self, DEFAULT_MAX_ITERATIONS, RootError, Tolerance};
use crate::physics::{ClosedForm, Derived};

use super::simulation::Simulation;
use super::spring_pendulum::SpringPendulum;

/// How closely a design search locates its damping coefficient: relative 1e-12.
pub const DESIGN_TOLERANCE: Tolerance = Tolerance {
    relative: 1e-12,
    absolute: 0.0,
};

/// The integrator tolerances inside the nonlinear search: rtol = 1e-13,
/// atol = 1e-18 rad. A relative change of 1e-12 in c moves the tutorial's
/// envelope at 3 s (0.0035 rad) by only about 1.4e-14 rad, so the integration
/// error must be smaller still, or the search would locate integration
/// noise. At these tolerances the envelope moves by 5e-17 rad when rtol
/// goes down to 1e-14, and the designed c by less than 1e-12 relative
/// (`tests/examples_physics.rs`).
pub const SEARCH_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-13,
    atol: 1e-18,
};

/// "The swing's envelope falls to `amplitude` by `time`."
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvelopeGoal {
    /// rad
    pub amplitude: f64,
    /// s
    pub time: f64,
}

impl EnvelopeGoal {
    /// The tutorial's goal: 0.0035 rad (2 % of θ0) at t = 3 s.
    pub const TUTORIAL: EnvelopeGoal = EnvelopeGoal {
        amplitude: 0.0035,
        time: 3.0,
    };
}

/// Why a design search found no damping coefficient.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignError {
    /// The linearised pendulum does not oscillate (ζ ≥ 1), so it has no envelope.
    NoEnvelope { zeta: f64 },
    /// The damper's line passes through the pivot at θ = 0, so the damper
    /// does not act on the linearised swing.
    NoLever,
    /// No coefficient in [low, high] (N·s/m) reaches the goal: the
    /// quantity sought is `at_low` and `at_high` at the ends, both on the same
    /// side of `goal`.
    Unreachable {
        quantity: &'static str,
        goal: f64,
        low: f64,
        high: f64,
        at_low: f64,
        at_high: f64,
    },
    /// The simulation inside the search failed.
    Simulation(OdeError),
    /// The root finder failed otherwise.
    Root(RootError),
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DesignError::NoEnvelope { zeta } => write!(
                f,
                "the linearised pendulum does not oscillate (ζ = {zeta}), so its swing has no envelope"
            ),
            DesignError::NoLever => f.write_str(
                "the damper's line passes through the pivot at θ = 0: no damping coefficient changes the small swing",
            ),
            DesignError::Unreachable {
                quantity,
                goal,
                low,
                high,
                at_low,
                at_high,
            } => write!(
                f,
                "no damping coefficient between {low} and {high} N·s/m gives {quantity} = {goal}: \
                 it is {at_low} at {low} N·s/m and {at_high} at {high} N·s/m"
            ),
            DesignError::Simulation(error) => write!(f, "the simulation failed: {error}"),
            DesignError::Root(error) => write!(f, "the root finder failed: {error}"),
        }
    }
}

impl std::error::Error for DesignError {}

/// The envelope A·e^(−ζωn·t) of the linearised pendulum at time `t`, rad,
/// with A from the closed form ([`ClosedForm::ComplexPair`]); `None` when it
/// does not oscillate.
pub fn linear_envelope(pendulum: &SpringPendulum, t: f64) -> Option<f64> {
    match ClosedForm::new(&pendulum.linearized()) {
        ClosedForm::ComplexPair {
            amplitude,
            decay_rate,
            ..
        } => Some(amplitude * (-decay_rate * t).exp()),
        _ => None,
    }
}

/// The envelope of the nonlinear swing at time `t`, rad: the amplitude of the
/// linearised motion through the simulated state (θ, θ̇) at t,
///
/// ```text
/// env(t) = √(θ² + ((θ̇ + σ·θ)/ωd)²)    (σ = ζωn, ωd of the linearised system)
/// ```
///
/// For the linearised system itself, θ = A·e^(−σt)·sin(ωd·t + φ) and
/// θ̇ + σθ = A·e^(−σt)·ωd·cos(ωd·t + φ), so this is exactly A·e^(−σt) at every
/// t: the two envelopes differ only by what the nonlinearity did before t.
/// Unlike the height of the last peak before t it is continuous in c, which
/// the root finder needs. (The largest |θ| over [t, t + Td] would be another
/// choice, but it depends on where the next peak falls and lies below the
/// envelope even for linear motion: 2.7e-3 rad against 3.5e-3 rad at the
/// nonlinear design c, so it would not compare like with like.)
pub fn nonlinear_envelope(
    pendulum: &SpringPendulum,
    t: f64,
    tolerances: Tolerances,
) -> Result<f64, DesignError> {
    require_envelope(pendulum)?;
    let state = Simulation::with_tolerances(*pendulum, tolerances)
        .state_at(t)
        .map_err(DesignError::Simulation)?;
    envelope_through(pendulum, state)
}

/// The envelope through one state (θ, θ̇) of the pendulum, rad:
/// √(θ² + ((θ̇ + σ·θ)/ωd)²) with σ and ωd of the linearised system, as in
/// [`nonlinear_envelope`] (which simulates the state first).
pub fn envelope_through(
    pendulum: &SpringPendulum,
    [theta, theta_dot]: [f64; 2],
) -> Result<f64, DesignError> {
    let d = Derived::new(&pendulum.linearized());
    let omega_d = d.omega_d.ok_or(DesignError::NoEnvelope { zeta: d.zeta })?;
    Ok(theta.hypot((theta_dot + d.decay_rate * theta) / omega_d))
}

/// [`DesignError::NoEnvelope`] when the linearised pendulum does not
/// oscillate: then no envelope exists, whatever the state.
pub fn require_envelope(pendulum: &SpringPendulum) -> Result<(), DesignError> {
    let d = Derived::new(&pendulum.linearized());
    match d.omega_d {
        Some(_) => Ok(()),
        None => Err(DesignError::NoEnvelope { zeta: d.zeta }),
    }
}

/// The interval of damper coefficients an envelope search looks in: from 0
/// to the c at which the linearised envelope of a release from rest is
/// smallest at the goal time. For θ̇0 = 0, A·e^(−σt) = θ0·e^(−ζωn·t)/√(1 − ζ²)
/// has d ln/dζ = ζ/(1 − ζ²) − ωn·t, which vanishes at
/// ζ* = (√(1 + 4(ωn·t)²) − 1)/(2ωn·t): below it the envelope falls with c,
/// so a root there is the only one. The damper's ζ is c·L′(0)²/c_cr, so
/// the end is ζ*·c_cr/L′(0)².
///
/// Fails when the damper's line passes through the pivot at θ = 0
/// (L′(0) = 0): then no c changes the linearised motion.
pub fn envelope_search_bracket(
    pendulum: &SpringPendulum,
    goal: EnvelopeGoal,
) -> Result<[f64; 2], DesignError> {
    let lever = pendulum.damper_lever();
    if lever == 0.0 {
        return Err(DesignError::NoLever);
    }
    let d = Derived::new(&pendulum.linearized());
    let wt = d.omega_n * goal.time;
    // (√(1 + 4w²) − 1)/(2w), written without the cancellation at small w.
    let zeta_star = 2.0 * wt / ((1.0 + 4.0 * wt * wt).sqrt() + 1.0);
    Ok([0.0, zeta_star * d.c_cr / (lever * lever)])
}

/// The damper coefficient c at which `envelope` of the pendulum with that c
/// equals the goal: Brent's method on envelope(c) − amplitude over
/// [`envelope_search_bracket`]. (The linearised design passes
/// [`linear_envelope`].)
pub fn envelope_damping<E>(
    pendulum: &SpringPendulum,
    goal: EnvelopeGoal,
    envelope: E,
) -> Result<f64, DesignError>
where
    E: Fn(&SpringPendulum) -> Result<f64, DesignError>,
{
    let [low, high] = envelope_search_bracket(pendulum, goal)?;
    let at = |c: f64| envelope(&SpringPendulum { c, ..*pendulum });
    let (at_low, at_high) = (at(low)?, at(high)?);
    let miss = |value: f64| value - goal.amplitude;
    if miss(at_low).signum() == miss(at_high).signum() && miss(at_low) != 0.0 {
        return Err(DesignError::Unreachable {
            quantity: "the envelope at the goal time (rad)",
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
        (None, Err(error)) => Err(DesignError::Root(error)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: SpringPendulum = SpringPendulum::TUTORIAL;

    #[test]
    fn the_nonlinear_envelope_of_the_linear_motion_is_its_envelope() {
        // At a tiny angle the model is linear to 1e-10: both envelopes agree.
        let small = SpringPendulum { theta0: 1e-5, ..P };
        let tight = Tolerances {
            rtol: 1e-13,
            atol: 1e-22,
        };
        for t in [0.3, 1.0, 2.2, 3.0] {
            let nonlinear = nonlinear_envelope(&small, t, tight).unwrap();
            let linear = linear_envelope(&small, t).unwrap();
            assert!(
                ((nonlinear - linear) / linear).abs() < 1e-9,
                "t = {t}: {nonlinear} vs {linear}"
            );
        }
    }

    #[test]
    fn the_bracket_ends_below_critical_damping() {
        let [low, high] = envelope_search_bracket(&P, EnvelopeGoal::TUTORIAL).unwrap();
        let critical = 75.251_046_51;
        assert_eq!(low, 0.0);
        assert!(high > 0.9 * critical && high < critical, "{high}");
    }

    #[test]
    fn an_overdamped_pendulum_has_no_envelope() {
        let heavy = SpringPendulum { c: 100.0, ..P };
        assert_eq!(linear_envelope(&heavy, 1.0), None);
        assert!(matches!(
            nonlinear_envelope(&heavy, 1.0, SEARCH_TOLERANCES),
            Err(DesignError::NoEnvelope { .. })
        ));
    }
}
