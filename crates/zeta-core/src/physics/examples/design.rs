//! The pendulum's envelope, the quantity its design question is about: of
//! the linearised swing in closed form, of the nonlinear swing through its
//! simulated state. (The lessons solve the design question with their goal
//! solver; the tests keep a root-finding search of their own as its oracle.)

use std::fmt;

use crate::physics::ode::{OdeError, Tolerances};
use crate::physics::{ClosedForm, Derived};

use super::simulation::Simulation;
use super::spring_pendulum::SpringPendulum;

/// Why the pendulum has no envelope here.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignError {
    /// The linearised pendulum does not oscillate (ζ ≥ 1), so it has no envelope.
    NoEnvelope { zeta: f64 },
    /// The simulation failed.
    Simulation(OdeError),
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DesignError::NoEnvelope { zeta } => write!(
                f,
                "the linearised pendulum does not oscillate (ζ = {zeta}), so its swing has no envelope"
            ),
            DesignError::Simulation(error) => write!(f, "the simulation failed: {error}"),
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
    fn an_overdamped_pendulum_has_no_envelope() {
        let heavy = SpringPendulum { c: 100.0, ..P };
        assert_eq!(linear_envelope(&heavy, 1.0), None);
        assert!(matches!(
            nonlinear_envelope(&heavy, 1.0, crate::physics::examples::DEFAULT_TOLERANCES),
            Err(DesignError::NoEnvelope { .. })
        ));
    }
}
