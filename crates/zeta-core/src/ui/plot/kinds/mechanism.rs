//! The worked example's mechanism, built from the lesson's values, and its
//! simulation within the view's budget of work.

use crate::physics::Params;
use crate::physics::examples::Example;
use crate::physics::examples::{Bicycle, Dynamics, Simulation, SpringPendulum};
use crate::physics::ode::OdeError;

use super::PlotInput;

/// Step attempts one integration may take in a view: enough for the
/// tutorial's models many times over (the pendulum over 4 s needs a few
/// hundred), few enough that a frame stays fast however stiff a student
/// makes the model.
pub const MAX_STEPS: usize = 5_000;

/// A worked example's model at the lesson's values, validated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mechanism {
    Pendulum(SpringPendulum),
    Wheel(Bicycle),
}

/// q(tᵢ) at tᵢ = i·span/(n − 1), as far as the integration got.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// (t, q) for every sample reached.
    pub points: Vec<(f64, f64)>,
    /// Why the samples end early, if they do.
    pub stopped: Option<OdeError>,
}

impl Mechanism {
    /// The mechanism of `model` from the values of `input`; the error says
    /// which value is missing or out of range.
    pub fn new(model: Example, input: &PlotInput) -> Result<Mechanism, String> {
        let missing = |names: &[&str]| {
            let name = names.iter().find(|n| input.value(n).is_none());
            format!("no value for {}", name.copied().unwrap_or("a parameter"))
        };
        let lookup = |name: &str| input.value(name);
        let mechanism = match model {
            Example::SpringPendulum => {
                let pendulum = SpringPendulum::from_values(lookup)
                    .ok_or_else(|| missing(&SpringPendulum::NAMES))?;
                pendulum.validate().map(|()| Mechanism::Pendulum(pendulum))
            }
            Example::BicycleSuspension => {
                let bicycle =
                    Bicycle::from_values(lookup).ok_or_else(|| missing(&Bicycle::NAMES))?;
                bicycle.validate().map(|()| Mechanism::Wheel(bicycle))
            }
        };
        mechanism.map_err(|error| error.to_string())
    }

    /// The model's own equivalent system: the pendulum linearised about
    /// θ = 0, the wheel's (m, 2·c1, 2·k1) (exact, the model is linear).
    pub fn equivalent(&self) -> Params {
        match self {
            Mechanism::Pendulum(pendulum) => pendulum.linearized(),
            Mechanism::Wheel(bicycle) => bicycle.equivalent(),
        }
    }

    /// The coordinate q at `samples` times evenly spaced on [0, `span`].
    pub fn trajectory(&self, span: f64, samples: usize) -> Trajectory {
        match *self {
            Mechanism::Pendulum(pendulum) => trajectory(pendulum, span, samples),
            Mechanism::Wheel(bicycle) => trajectory(bicycle, span, samples),
        }
    }

    /// [q, q̇] at time `t` ≥ 0.
    pub fn state_at(&self, t: f64) -> Result<[f64; 2], OdeError> {
        match *self {
            Mechanism::Pendulum(pendulum) => simulation(pendulum).state_at(t),
            Mechanism::Wheel(bicycle) => simulation(bicycle).state_at(t),
        }
    }
}

fn simulation<M: Dynamics>(model: M) -> Simulation<M> {
    Simulation::new(model).with_max_steps(MAX_STEPS)
}

fn trajectory<M: Dynamics>(model: M, span: f64, samples: usize) -> Trajectory {
    let simulation = simulation(model);
    let mut points = Vec::with_capacity(samples);
    let stream = match simulation.samples(span, samples) {
        Ok(stream) => stream,
        Err(error) => {
            return Trajectory {
                points,
                stopped: Some(error),
            };
        }
    };
    for sample in stream {
        match sample {
            Ok((t, [q, _], _)) => points.push((t, q)),
            Err(error) => {
                return Trajectory {
                    points,
                    stopped: Some(error),
                };
            }
        }
    }
    Trajectory {
        points,
        stopped: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::plot::kinds::lesson_values;

    fn input<'a>(values: &'a [(String, f64)]) -> PlotInput<'a> {
        PlotInput {
            values,
            ..PlotInput::theory(&Params::REFERENCE)
        }
    }

    #[test]
    fn the_tutorial_models_are_built_from_their_values() {
        let pendulum = lesson_values(&SpringPendulum::TUTORIAL.named());
        assert_eq!(
            Mechanism::new(Example::SpringPendulum, &input(&pendulum)),
            Ok(Mechanism::Pendulum(SpringPendulum::TUTORIAL))
        );
        let bicycle = lesson_values(&Bicycle::TUTORIAL.named());
        assert_eq!(
            Mechanism::new(Example::BicycleSuspension, &input(&bicycle)),
            Ok(Mechanism::Wheel(Bicycle::TUTORIAL))
        );
    }

    #[test]
    fn missing_or_invalid_values_are_named() {
        let theory = lesson_values(&Params::REFERENCE.named());
        let error = Mechanism::new(Example::SpringPendulum, &input(&theory)).unwrap_err();
        assert_eq!(error, "no value for l");
        let mut bad = SpringPendulum::TUTORIAL.named();
        bad[0].1 = -2.0;
        let error =
            Mechanism::new(Example::SpringPendulum, &input(&lesson_values(&bad))).unwrap_err();
        assert!(error.starts_with("m must be greater than 0 kg"), "{error}");
    }

    #[test]
    fn a_stiff_wheel_stops_within_the_budget() {
        // k1 = 1e12: 0.2 s need at least 4.8e4 stable steps, refused at once.
        let stiff = Bicycle {
            k1: 1e12,
            ..Bicycle::TUTORIAL
        };
        let refused = Mechanism::Wheel(stiff).trajectory(0.2, 100);
        assert!(matches!(
            refused.stopped,
            Some(OdeError::BeyondStepBudget {
                max_steps: MAX_STEPS,
                ..
            })
        ));
        assert!(refused.points.is_empty());
        // k1 = 1e9: the bound (1.5e3 steps) passes, the run (some 800
        // lightly damped periods) gives up at the budget.
        let lively = Bicycle {
            k1: 1e9,
            ..Bicycle::TUTORIAL
        };
        let trajectory = Mechanism::Wheel(lively).trajectory(0.2, 100);
        assert!(matches!(
            trajectory.stopped,
            Some(OdeError::MaxSteps { .. })
        ));
        assert!(trajectory.points.len() < 100);
        let full = Mechanism::Wheel(Bicycle::TUTORIAL).trajectory(0.2, 100);
        assert_eq!((full.points.len(), full.stopped), (100, None));
    }
}
