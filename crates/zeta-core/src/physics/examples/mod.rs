//! The tutorial's two worked examples as models of their own: a damped
//! spring-pendulum (nonlinear, with its linearisation) and a bicycle's
//! wheel on two spring-dampers (linear), each with its equivalent
//! single-degree-of-freedom system, a simulation and its design question.
//!
//! ```
//! use zeta_core::physics::Derived;
//! use zeta_core::physics::examples::{Simulation, SpringPendulum};
//!
//! let pendulum = SpringPendulum::TUTORIAL;
//! let omega_n = Derived::new(&pendulum.linearized()).omega_n;
//! assert!((omega_n - 4.703190407).abs() < 1e-9);
//!
//! let simulation = Simulation::new(pendulum);
//! for sample in simulation.samples(4.0, 401)? {
//!     let (t, [theta, omega], alpha) = sample?;
//!     assert!(t <= 4.0 && theta.abs() <= 0.175 && omega.is_finite() && alpha.is_finite());
//! }
//! # Ok::<(), zeta_core::physics::ode::OdeError>(())
//! ```

pub mod bicycle;
pub mod design;
pub mod simulation;
pub mod spring_pendulum;
mod validation;

pub use bicycle::{Bicycle, BicycleGeometry};
pub use design::DesignError;
pub use simulation::{DEFAULT_TOLERANCES, Dynamics, Sample, Simulation, SimulationSamples};
pub use spring_pendulum::{PendulumGeometry, SpringPendulum};
pub use validation::ModelError;

/// One of the worked examples; a lesson's `model.kind` names one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Example {
    /// Example 1: the damped spring-pendulum ([`SpringPendulum`]).
    SpringPendulum,
    /// Example 2: the bicycle's front wheel assembly ([`Bicycle`]).
    BicycleSuspension,
}

impl Example {
    /// Every example, in the tutorial's order.
    pub const ALL: [Example; 2] = [Example::SpringPendulum, Example::BicycleSuspension];

    /// The name the command line and the lessons use.
    pub fn name(self) -> &'static str {
        match self {
            Example::SpringPendulum => "spring-pendulum",
            Example::BicycleSuspension => "bicycle-suspension",
        }
    }

    /// The example called `name` (exactly as [`Example::name`] spells it).
    pub fn from_name(name: &str) -> Option<Example> {
        Example::ALL
            .into_iter()
            .find(|example| example.name() == name)
    }

    /// The span a simulation shows unless told otherwise, s: the tutorial's
    /// 4 s for the pendulum; 0.2 s for the wheel, whose motion at the
    /// tutorial's damping is over within about 0.05 s (ωn ≈ 183 rad/s).
    pub fn default_t_end(self) -> f64 {
        match self {
            Example::SpringPendulum => 4.0,
            Example::BicycleSuspension => 0.2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_read_back() {
        for example in Example::ALL {
            assert_eq!(Example::from_name(example.name()), Some(example));
        }
        assert_eq!(Example::from_name("pendulum"), None);
        assert_eq!(Example::from_name("Spring-Pendulum"), None);
    }
}
