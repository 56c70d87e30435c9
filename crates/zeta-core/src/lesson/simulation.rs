//! The worked examples' simulations as lesson functions: in a lesson whose
//! model is a spring-pendulum, `theta_nl(t)`, `omega_nl(t)`, `alpha_nl(t)`
//! and `env_nl(t)` of the nonlinear planar model; in a bicycle-suspension
//! lesson, `y_sim(t)`, `v_sim(t)` and `a_sim(t)` of the wheel (the tables
//! [`PENDULUM_SIMULATION`](super::scope::PENDULUM_SIMULATION) and
//! [`BICYCLE_SIMULATION`](super::scope::BICYCLE_SIMULATION)).
//!
//! The model is built from the setting's values by name
//! ([`SpringPendulum::from_values`], [`Bicycle::from_values`]) and each call
//! integrates it from t = 0 ([`Simulation::state_at`] at
//! [`DEFAULT_TOLERANCES`](crate::physics::examples::DEFAULT_TOLERANCES)),
//! within [`MAX_STEPS`] step attempts. The envelope is
//! [`design::envelope_through`] the simulated state, as
//! [`design::nonlinear_envelope`] defines it.

use crate::expr::{Arity, CallError};
use crate::format;
use crate::physics::examples::Example;
use crate::physics::examples::{Bicycle, Dynamics, ModelError, Simulation, SpringPendulum, design};

use super::scope::{NameInfo, simulation_functions};

/// Step attempts one call may take: the tutorial's pendulum needs a few
/// hundred over 4 s, so this reaches t ≈ 200 s there; a model made stiff by
/// its values fails fast with "gave up after 20000 steps" instead of
/// stalling every re-evaluation.
pub const MAX_STEPS: usize = 20_000;

/// What a simulation function gives, in the order of its kind's table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Probe {
    /// The coordinate q (θ or y), its rate q̇ or the model's acceleration q̈
    /// at the simulated state.
    Kinematic(Kinematic),
    /// The pendulum's nonlinear envelope through the simulated state.
    Envelope,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kinematic {
    Coordinate,
    Rate,
    Acceleration,
}

const PROBES: [Probe; 4] = [
    Probe::Kinematic(Kinematic::Coordinate),
    Probe::Kinematic(Kinematic::Rate),
    Probe::Kinematic(Kinematic::Acceleration),
    Probe::Envelope,
];

/// An example's model at one setting's values.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mechanism {
    Pendulum(SpringPendulum),
    Wheel(Bicycle),
}

/// The simulated model of an example lesson's setting.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulated {
    kind: Example,
    /// The model at the setting's values, validated, or why there is none
    /// ("c must be at least 0 N·s/m (a damper only dissipates), got -1").
    mechanism: Result<Mechanism, String>,
}

/// The model of `kind` at the values `value` gives by name, validated;
/// `None` when one of its parameters has no value.
fn mechanism(
    kind: Example,
    value: &impl Fn(&str) -> Option<f64>,
) -> Option<Result<Mechanism, ModelError>> {
    Some(match kind {
        Example::SpringPendulum => {
            let pendulum = SpringPendulum::from_values(value)?;
            pendulum.validate().map(|()| Mechanism::Pendulum(pendulum))
        }
        Example::BicycleSuspension => {
            let wheel = Bicycle::from_values(value)?;
            wheel.validate().map(|()| Mechanism::Wheel(wheel))
        }
    })
}

/// Why the values `value` gives make no model of `kind` (`c must be at
/// least 0 N·s/m (a damper only dissipates), got -5`), the rule `zeta
/// simulate` refuses them by; `None` when they make one, or when a
/// parameter of the model is missing (the lesson's check says so).
pub fn refusal(kind: Example, value: impl Fn(&str) -> Option<f64>) -> Option<ModelError> {
    mechanism(kind, &value)?.err()
}

impl Simulated {
    /// The model of `kind` at the values `value` gives by name.
    pub fn new(kind: Example, value: impl Fn(&str) -> Option<f64>) -> Simulated {
        let missing = |names: &[&str]| {
            let name = names.iter().find(|n| value(n).is_none());
            format!(
                "the model has no parameter '{}'",
                name.copied().unwrap_or("?")
            )
        };
        let mechanism = match mechanism(kind, &value) {
            Some(validated) => validated.map_err(text),
            None => Err(missing(match kind {
                Example::SpringPendulum => &SpringPendulum::NAMES,
                Example::BicycleSuspension => &Bicycle::NAMES,
            })),
        };
        Simulated { kind, mechanism }
    }

    pub fn kind(&self) -> Example {
        self.kind
    }

    /// The value of simulation function `name` at `args`; `None` when
    /// `name` is not one of this kind's.
    pub fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        let probe = self.probe(name)?;
        let &[t] = args else {
            return Some(Err(CallError::WrongArgCount(Arity::Exactly(1))));
        };
        Some(self.value(probe, t).map_err(CallError::Failed))
    }

    /// Why simulation function `name` has no value at any t here: the
    /// model's values make no model, or (for `env_nl`) its linearisation
    /// does not oscillate. `None` when it has, or is not one of this kind's.
    pub fn undefined(&self, name: &str) -> Option<String> {
        let probe = self.probe(name)?;
        let reason = match (&self.mechanism, probe) {
            (Err(reason), _) => reason.clone(),
            (Ok(Mechanism::Pendulum(pendulum)), Probe::Envelope) => {
                design::require_envelope(pendulum).err()?;
                "the model's linearisation does not oscillate (ζ ≥ 1)".to_string()
            }
            (Ok(_), _) => return None,
        };
        Some(format!("{name}(t) is undefined: {reason}"))
    }

    /// The probe `name` stands for in this kind's table.
    fn probe(&self, name: &str) -> Option<Probe> {
        let index = simulation_functions(self.kind)
            .iter()
            .position(|info| bare(info) == name)?;
        PROBES.get(index).copied()
    }

    fn value(&self, probe: Probe, t: f64) -> Result<f64, String> {
        if !(t.is_finite() && t >= 0.0) {
            return Err(format!(
                "the simulation runs from t = 0: t must be at least 0 s, got {}",
                format::typeset_compact(t)
            ));
        }
        let mechanism = self.mechanism.as_ref().map_err(Clone::clone)?;
        match (*mechanism, probe) {
            (Mechanism::Pendulum(pendulum), Probe::Envelope) => {
                design::envelope_through(&pendulum, state_at(pendulum, t)?).map_err(text)
            }
            (Mechanism::Pendulum(pendulum), Probe::Kinematic(quantity)) => {
                Ok(kinematic(&pendulum, quantity, state_at(pendulum, t)?))
            }
            (Mechanism::Wheel(bicycle), Probe::Kinematic(quantity)) => {
                Ok(kinematic(&bicycle, quantity, state_at(bicycle, t)?))
            }
            (Mechanism::Wheel(_), Probe::Envelope) => {
                Err("the wheel's simulation has no envelope".to_string())
            }
        }
    }
}

/// q, q̇ or q̈ of `model` at `state`.
fn kinematic(model: &impl Dynamics, quantity: Kinematic, state: [f64; 2]) -> f64 {
    match quantity {
        Kinematic::Coordinate => state[0],
        Kinematic::Rate => state[1],
        Kinematic::Acceleration => model.acceleration(&state),
    }
}

/// [q, q̇] of `model` at t, within [`MAX_STEPS`].
fn state_at<M: Dynamics>(model: M, t: f64) -> Result<[f64; 2], String> {
    Simulation::new(model)
        .with_max_steps(MAX_STEPS)
        .state_at(t)
        .map_err(|error| format!("the simulation failed: {error}"))
}

fn text(error: impl ToString) -> String {
    error.to_string()
}

/// `theta_nl` of `theta_nl(t)`.
fn bare(info: &NameInfo) -> &'static str {
    info.name.strip_suffix("(t)").unwrap_or(info.name)
}

/// The kind whose simulation function is `name`, if any.
pub fn kind_of(name: &str) -> Option<Example> {
    Example::ALL.into_iter().find(|&kind| {
        simulation_functions(kind)
            .iter()
            .any(|info| bare(info) == name)
    })
}

/// "theta_nl(t) exists only in a spring-pendulum lesson" when `name` is a
/// simulation function of another kind than `kind` (or `kind` is none).
pub fn elsewhere(name: &str, kind: Option<Example>) -> Option<String> {
    let owner = kind_of(name).filter(|&owner| Some(owner) != kind)?;
    Some(format!(
        "{name}(t) exists only in a {} lesson (model.kind = \"{}\")",
        owner.name(),
        owner.name()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::eval_error::Cause;
    use crate::lesson::scope::{BICYCLE_SIMULATION, PENDULUM_SIMULATION};
    use crate::lesson::{Setting, StepScope};
    use crate::physics::examples::{DEFAULT_TOLERANCES, Example};

    const P: SpringPendulum = SpringPendulum::TUTORIAL;

    fn pendulum(p: SpringPendulum) -> Simulated {
        let named = p.named();
        Simulated::new(Example::SpringPendulum, |name| {
            named.iter().find(|(n, _)| *n == name).map(|&(_, v)| v)
        })
    }

    fn wheel(b: Bicycle) -> Simulated {
        let named = b.named();
        Simulated::new(Example::BicycleSuspension, |name| {
            named.iter().find(|(n, _)| *n == name).map(|&(_, v)| v)
        })
    }

    fn call(simulated: &Simulated, name: &str, t: f64) -> Result<f64, CallError> {
        simulated.call(name, &[t]).expect("a function of this kind")
    }

    fn failure(result: Result<f64, CallError>) -> String {
        match result {
            Err(CallError::Failed(message)) => message,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn every_table_entry_has_a_probe_and_one_kind() {
        for kind in Example::ALL {
            let functions = simulation_functions(kind);
            assert!(functions.len() <= PROBES.len());
            for info in functions {
                assert_eq!(kind_of(bare(info)), Some(kind), "{}", info.name);
            }
        }
        assert_eq!(PENDULUM_SIMULATION.len(), 4);
        assert_eq!(BICYCLE_SIMULATION.len(), 3);
        assert_eq!(kind_of("x"), None);
    }

    #[test]
    fn the_pendulums_probes_are_its_simulation_and_its_acceleration() {
        let simulated = pendulum(P);
        let simulation = Simulation::new(P);
        for t in [0.0, 0.5, 1.0, 2.7, 4.0] {
            let state = simulation.state_at(t).unwrap();
            assert_eq!(call(&simulated, "theta_nl", t), Ok(state[0]), "t = {t}");
            assert_eq!(call(&simulated, "omega_nl", t), Ok(state[1]), "t = {t}");
            assert_eq!(
                call(&simulated, "alpha_nl", t),
                Ok(P.acceleration(&state)),
                "t = {t}"
            );
            let envelope = design::nonlinear_envelope(&P, t, DEFAULT_TOLERANCES).unwrap();
            assert_eq!(call(&simulated, "env_nl", t), Ok(envelope), "t = {t}");
        }
        assert_eq!(call(&simulated, "theta_nl", 0.0), Ok(P.theta0));
        assert_eq!(simulated.call("y_sim", &[1.0]), None);
    }

    #[test]
    fn the_wheels_probes_are_its_simulation_and_its_acceleration() {
        let b = Bicycle {
            c1: 100.0,
            ..Bicycle::TUTORIAL
        };
        let simulated = wheel(b);
        let simulation = Simulation::new(b);
        for t in [0.0, 0.01, 0.05, 0.2] {
            let [y, v] = simulation.state_at(t).unwrap();
            assert_eq!(call(&simulated, "y_sim", t), Ok(y), "t = {t}");
            assert_eq!(call(&simulated, "v_sim", t), Ok(v), "t = {t}");
            assert_eq!(call(&simulated, "a_sim", t), Ok(b.acceleration_at(y, v)));
        }
        assert_eq!(simulated.call("theta_nl", &[1.0]), None);
        assert_eq!(simulated.undefined("y_sim"), None);
    }

    #[test]
    fn bad_times_and_argument_counts_are_errors_not_panics() {
        let simulated = pendulum(P);
        assert_eq!(
            failure(call(&simulated, "theta_nl", -1.0)),
            "the simulation runs from t = 0: t must be at least 0 s, got −1"
        );
        assert!(call(&simulated, "omega_nl", f64::NAN).is_err());
        assert_eq!(
            simulated.call("theta_nl", &[1.0, 2.0]),
            Some(Err(CallError::WrongArgCount(Arity::Exactly(1))))
        );
    }

    #[test]
    fn values_that_make_no_model_leave_the_functions_undefined() {
        let reversed = pendulum(SpringPendulum { c: -1.0, ..P });
        let expected = "theta_nl(t) is undefined: c must be at least 0 N·s/m (a damper only dissipates), got -1";
        assert_eq!(reversed.undefined("theta_nl").as_deref(), Some(expected));
        assert_eq!(
            failure(call(&reversed, "theta_nl", 1.0)),
            "c must be at least 0 N·s/m (a damper only dissipates), got -1"
        );
        let missing = Simulated::new(Example::SpringPendulum, |name| (name != "l").then_some(1.0));
        assert_eq!(
            missing.undefined("alpha_nl").as_deref(),
            Some("alpha_nl(t) is undefined: the model has no parameter 'l'")
        );
        let heavy = pendulum(SpringPendulum { c: 100.0, ..P });
        assert_eq!(
            heavy.undefined("env_nl").as_deref(),
            Some("env_nl(t) is undefined: the model's linearisation does not oscillate (ζ ≥ 1)")
        );
        assert_eq!(heavy.undefined("theta_nl"), None);
        assert!(call(&heavy, "env_nl", 1.0).is_err());
    }

    #[test]
    fn a_stiff_model_gives_up_within_the_step_budget() {
        let stiff = pendulum(SpringPendulum { k: 1e12, ..P });
        let message = failure(call(&stiff, "theta_nl", 4.0));
        assert!(
            message.starts_with(&format!(
                "the simulation failed: gave up after {MAX_STEPS} steps"
            )),
            "{message}"
        );
    }

    #[test]
    fn other_kinds_functions_say_where_they_exist() {
        let pendulum_only = "theta_nl(t) exists only in a spring-pendulum lesson (model.kind = \"spring-pendulum\")";
        assert_eq!(elsewhere("theta_nl", None).as_deref(), Some(pendulum_only));
        assert_eq!(
            elsewhere("theta_nl", Some(Example::BicycleSuspension)).as_deref(),
            Some(pendulum_only)
        );
        assert_eq!(elsewhere("theta_nl", Some(Example::SpringPendulum)), None);
        assert_eq!(
            elsewhere("a_sim", Some(Example::SpringPendulum)).as_deref(),
            Some(
                "a_sim(t) exists only in a bicycle-suspension lesson (model.kind = \"bicycle-suspension\")"
            )
        );
        assert_eq!(elsewhere("x", None), None);
        // In a theory lesson's setting the evaluation says so, at the call.
        let theory = Setting::theory(&crate::physics::Params::REFERENCE).unwrap();
        let error = StepScope::new(&theory)
            .evaluate_str("1 + theta_nl(1)")
            .unwrap_err();
        assert_eq!(error.message(), pendulum_only);
        assert_eq!(
            (error.position(), error.cause()),
            (Some(4), Cause::Expression)
        );
    }
}
