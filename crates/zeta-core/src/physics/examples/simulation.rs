//! Simulating an example model: the time series (t, [q, q̇], q̈) at
//! t_i = i·T/(N−1), streamed from Dormand–Prince's dense output.

use crate::physics::ode::{self, Dopri5, OdeError, OdeSystem, Tolerances};
use crate::physics::{Derived, Params};

/// The dynamics of a worked example: one coordinate q, written as
/// y = (q, q̇) for the integrator.
///
/// The models are autonomous: f does not depend on t.
pub trait Dynamics: OdeSystem<2> {
    /// (q(0), q̇(0)).
    fn initial_state(&self) -> [f64; 2];

    /// The linear system m·q̈ + c·q̇ + k·q = 0 of small motions about q = 0,
    /// where the motion comes to rest: its fastest root bounds the stable
    /// steps of a long simulation ([`Simulation::samples`]).
    fn linear_model(&self) -> Params;

    /// q̈ at the state (q, q̇): the second component of f.
    fn acceleration(&self, state: &[f64; 2]) -> f64 {
        let mut derivatives = [0.0; 2];
        self.derivatives(0.0, state, &mut derivatives);
        derivatives[1]
    }
}

/// The integrator tolerances of a simulation unless told otherwise:
/// rtol = 1e-10, atol = 1e-12 (rad or m, and per s for the rates).
///
/// For the tutorial's pendulum over 4 s this keeps θ within 4.1e-12 rad
/// of a run at rtol = 1e-13, well inside the 1e-8 rad asked of it
/// (`tests/examples_physics.rs` measures it).
pub const DEFAULT_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-10,
    atol: 1e-12,
};

/// One sample of a simulation: (t, [q, q̇], q̈).
pub type Sample = (f64, [f64; 2], f64);

/// A model with the integrator that simulates it.
#[derive(Debug, Clone)]
pub struct Simulation<M> {
    integrator: Dopri5<M>,
}

impl<M: Dynamics> Simulation<M> {
    /// A simulation at [`DEFAULT_TOLERANCES`].
    pub fn new(model: M) -> Self {
        Simulation::with_tolerances(model, DEFAULT_TOLERANCES)
    }

    /// A simulation at the given tolerances (checked when it runs).
    pub fn with_tolerances(model: M, tolerances: Tolerances) -> Self {
        Simulation {
            integrator: Dopri5::new(model, tolerances),
        }
    }

    /// The same simulation, giving up after `max_steps` step attempts per
    /// run ([`OdeError::MaxSteps`]): a bound on the work, for callers that
    /// must stay fast whatever the parameters (a stiff model needs tiny steps).
    pub fn with_max_steps(self, max_steps: usize) -> Self {
        Simulation {
            integrator: self.integrator.with_max_steps(max_steps),
        }
    }

    /// The model simulated.
    pub fn model(&self) -> &M {
        self.integrator.system()
    }

    /// [q, q̇] at time `t` ≥ 0, integrated from the initial state.
    pub fn state_at(&self, t: f64) -> Result<[f64; 2], OdeError> {
        let model = self.model();
        self.integrator.integrate(model.initial_state(), 0.0, t)
    }

    /// The `samples` samples at tᵢ = i·T/(N − 1), T = `t_end` (see
    /// [`ode::sample_time`]), as a stream whose memory does not grow with N.
    /// Fails at once when N < 2, T is not finite and positive, the initial
    /// state is not finite, or T is beyond the step budget
    /// ([`Simulation::check_step_budget`]); a failure later ends the stream.
    pub fn samples(
        &self,
        t_end: f64,
        samples: usize,
    ) -> Result<SimulationSamples<'_, M>, OdeError> {
        let model = self.model();
        self.check_step_budget(t_end)?;
        Ok(SimulationSamples {
            model,
            stream: self
                .integrator
                .samples(model.initial_state(), t_end, samples)?,
        })
    }

    /// Refuses, before any step, a span that needs more stable steps than a
    /// run may take: T·|λ|/3.4 ([`ode::fewest_stable_steps`]) for the
    /// fastest root λ of [`Dynamics::linear_model`]. Exact for a linear
    /// model; for the pendulum it holds where the motion settles near θ = 0
    /// (measured: the integrator takes 1.0–1.5 times as many steps with l,
    /// k, c and θ0 varied, and a hundred times as many undamped).
    pub fn check_step_budget(&self, t_end: f64) -> Result<(), OdeError> {
        let rate = Derived::new(&self.model().linear_model()).fastest_rate();
        let steps = ode::fewest_stable_steps(rate, t_end);
        let max_steps = self.integrator.max_steps();
        if steps > max_steps as f64 {
            Err(OdeError::BeyondStepBudget {
                t_end,
                rate,
                steps,
                max_steps,
            })
        } else {
            Ok(())
        }
    }
}

/// The stream made by [`Simulation::samples`].
#[derive(Debug)]
pub struct SimulationSamples<'a, M> {
    model: &'a M,
    stream: ode::Samples<'a, M, 2>,
}

impl<M: Dynamics> Iterator for SimulationSamples<'_, M> {
    type Item = Result<Sample, OdeError>;

    fn next(&mut self) -> Option<Self::Item> {
        Some(
            self.stream
                .next()?
                .map(|(t, state)| (t, state, self.model.acceleration(&state))),
        )
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.stream.size_hint()
    }
}

impl<M: Dynamics> std::iter::FusedIterator for SimulationSamples<'_, M> {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::examples::{Bicycle, SpringPendulum};

    #[test]
    fn samples_start_at_the_initial_state_with_its_acceleration() {
        let pendulum = SpringPendulum::TUTORIAL;
        let simulation = Simulation::new(pendulum);
        let first = simulation
            .samples(4.0, 401)
            .unwrap()
            .next()
            .unwrap()
            .unwrap();
        let alpha0 = pendulum.angular_acceleration(0.175, 0.0);
        assert_eq!(first, (0.0, [0.175, 0.0], alpha0));
    }

    #[test]
    fn the_last_sample_is_the_state_at_t_end() {
        let simulation = Simulation::new(SpringPendulum::TUTORIAL);
        let (t, state, _) = simulation
            .samples(2.5, 11)
            .unwrap()
            .last()
            .unwrap()
            .unwrap();
        assert_eq!((t, state), (2.5, simulation.state_at(2.5).unwrap()));
    }

    #[test]
    fn a_step_budget_ends_the_run_early() {
        // 4 s need at least 4·|λ|/3.4 = 5.5 stable steps, and in fact ~150.
        let simulation = Simulation::new(SpringPendulum::TUTORIAL).with_max_steps(10);
        assert!(matches!(
            simulation.state_at(4.0),
            Err(OdeError::MaxSteps { max_steps: 10, .. })
        ));
        let last = simulation.samples(4.0, 401).unwrap().last().unwrap();
        assert!(matches!(last, Err(OdeError::MaxSteps { .. })));
    }

    #[test]
    fn a_span_beyond_the_step_budget_is_refused_before_any_step() {
        let pendulum = Simulation::new(SpringPendulum::TUTORIAL);
        match pendulum.samples(1e9, 401).err() {
            Some(OdeError::BeyondStepBudget {
                steps, max_steps, ..
            }) => {
                assert_eq!(max_steps, ode::DEFAULT_MAX_STEPS);
                assert!((steps - 1e9 * 4.703190407 / 3.4).abs() < 1e-6 * steps);
            }
            other => panic!("{other:?}"),
        }
        assert!(pendulum.samples(5e5, 401).is_ok(), "6.9e5 steps may run");
        let stiff = Simulation::new(Bicycle {
            k1: 1e45,
            ..Bicycle::TUTORIAL
        });
        assert!(matches!(
            stiff.samples(0.2, 401).err(),
            Some(OdeError::BeyondStepBudget { .. })
        ));
    }

    /// The bound is a lower bound: a budget of exactly the bound's steps
    /// never reaches the end (the wheel is linear; the pendulum heavily
    /// damped, where stability alone sets the step, is the tightest case).
    #[test]
    fn no_run_reaches_the_end_in_fewer_steps_than_the_bound() {
        let budget = 2000;
        let heavy = SpringPendulum {
            c: 300.0,
            ..SpringPendulum::TUTORIAL
        };
        let rates = [
            Derived::new(&Bicycle::TUTORIAL.equivalent()).fastest_rate(),
            Derived::new(&heavy.linearized()).fastest_rate(),
            Derived::new(&SpringPendulum::TUTORIAL.linearized()).fastest_rate(),
        ];
        let spans = rates.map(|rate| budget as f64 * ode::STABILITY_RADIUS / rate);
        let runs = [
            Simulation::new(Bicycle::TUTORIAL)
                .with_max_steps(budget)
                .state_at(spans[0]),
            Simulation::new(heavy)
                .with_max_steps(budget)
                .state_at(spans[1]),
            Simulation::new(SpringPendulum::TUTORIAL)
                .with_max_steps(budget)
                .state_at(spans[2]),
        ];
        for (run, span) in runs.iter().zip(spans) {
            assert!(
                matches!(run, Err(OdeError::MaxSteps { .. })),
                "{span} s in {budget} steps: {run:?}"
            );
        }
    }

    #[test]
    fn bad_requests_fail_before_streaming() {
        let simulation = Simulation::new(SpringPendulum::TUTORIAL);
        assert_eq!(
            simulation.samples(1.0, 1).err(),
            Some(OdeError::TooFewSamples { samples: 1 })
        );
        assert!(matches!(
            simulation.samples(0.0, 10).err(),
            Some(OdeError::InvalidEndTime { .. })
        ));
    }
}
