//! Simulating an example model: the time series (t, [q, q̇], q̈) at
//! t_i = i·T/(N−1), streamed from Dormand–Prince's dense output.

use crate::physics::ode::{self, Dopri5, OdeError, OdeSystem, Tolerances};

/// The dynamics of a worked example: one coordinate q, written as
/// y = (q, q̇) for the integrator.
///
/// The models are autonomous: f does not depend on t.
pub trait Dynamics: OdeSystem<2> {
    /// (q(0), q̇(0)).
    fn initial_state(&self) -> [f64; 2];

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
    /// Fails at once when N < 2, T is not finite and positive, or the
    /// initial state is not finite; a failure later ends the stream.
    pub fn samples(
        &self,
        t_end: f64,
        samples: usize,
    ) -> Result<SimulationSamples<'_, M>, OdeError> {
        let model = self.model();
        Ok(SimulationSamples {
            model,
            stream: self
                .integrator
                .samples(model.initial_state(), t_end, samples)?,
        })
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
    use crate::physics::examples::SpringPendulum;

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
        let simulation = Simulation::new(SpringPendulum::TUTORIAL).with_max_steps(5);
        assert!(matches!(
            simulation.state_at(4.0),
            Err(OdeError::MaxSteps { max_steps: 5, .. })
        ));
        let last = simulation.samples(4.0, 401).unwrap().last().unwrap();
        assert!(matches!(last, Err(OdeError::MaxSteps { .. })));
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
