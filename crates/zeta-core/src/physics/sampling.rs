//! x, v and a sampled at t_i = i·T/(N−1), i = 0 … N−1, by one of three
//! independent methods, as a stream whose memory does not grow with N.

use std::fmt;

use super::ode::{self, DEFAULT_MAX_STEPS, Dopri5, OdeError, STABILITY_RADIUS, Tolerances};
use super::oscillator::Oscillator;
use super::state_space::ExpmRangeError;
use super::{Derived, Params, Response, State, StateSpace};

/// How the response is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The branch-free closed form ([`Response`]).
    Exact,
    /// The matrix exponential y(t) = exp(A·t)·y(0) ([`StateSpace`]).
    Expm,
    /// Dormand–Prince 5(4) with error control ([`Dopri5`]) at rtol 1e-10.
    Rk45,
}

impl Method {
    /// Every method, in the order of the CLI's `--method` values.
    pub const ALL: [Method; 3] = [Method::Exact, Method::Expm, Method::Rk45];

    /// The name the CLI uses.
    pub fn name(self) -> &'static str {
        match self {
            Method::Exact => "exact",
            Method::Expm => "expm",
            Method::Rk45 => "rk45",
        }
    }
}

/// The relative tolerance of [`Method::Rk45`].
pub const RK45_RTOL: f64 = 1e-10;

/// Why a sampling request cannot be met.
#[derive(Debug, Clone, PartialEq)]
pub enum SampleError {
    /// N < 2: the end points alone need two samples.
    TooFewSamples { samples: usize },
    /// T must be finite and > 0.
    InvalidEndTime { t_end: f64 },
    /// The matrix exponential is not offered for this system and span.
    Expm(ExpmRangeError),
    /// DOPRI5, an explicit method, is stable only for steps h ≤ 3.4/|λ|
    /// ([`ode::STABILITY_RADIUS`]): the span needs more steps than the
    /// integrator may take.
    TooStiffForRk45 {
        fastest_rate: f64,
        t_end: f64,
        steps: f64,
    },
    /// The integrator failed.
    Integrator(OdeError),
}

impl fmt::Display for SampleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SampleError::TooFewSamples { samples } => {
                write!(f, "samples must be at least 2, got {samples}")
            }
            SampleError::InvalidEndTime { t_end } => {
                write!(
                    f,
                    "t-end must be a finite time greater than 0 s, got {t_end}"
                )
            }
            SampleError::Expm(error) => error.fmt(f),
            SampleError::TooStiffForRk45 {
                fastest_rate,
                t_end,
                steps,
            } => write!(
                f,
                "rk45 is explicit: it stays stable only for steps below {STABILITY_RADIUS}/|λ| = {:.3e} s, so T = {t_end:.3e} s needs at least {steps:.1e} steps, more than the {DEFAULT_MAX_STEPS} it may take; use --method exact",
                STABILITY_RADIUS / fastest_rate
            ),
            SampleError::Integrator(error) => write!(f, "the integrator failed: {error}"),
        }
    }
}

impl std::error::Error for SampleError {}

/// The samples of one run; yields `(t_i, state)`.
pub enum Samples<'a> {
    Exact(ClosedFormSamples<Response>),
    Expm(ClosedFormSamples<StateSpace>),
    Rk45 {
        oscillator: Oscillator,
        stream: ode::Samples<'a, Oscillator, 2>,
    },
}

/// A method that gives the state at any t directly.
pub trait StateAt {
    fn state_at(&self, t: f64) -> State;
}

impl StateAt for Response {
    fn state_at(&self, t: f64) -> State {
        self.state(t)
    }
}

impl StateAt for StateSpace {
    fn state_at(&self, t: f64) -> State {
        self.state(t)
    }
}

/// Samples of a method without memory between samples.
pub struct ClosedFormSamples<M> {
    method: M,
    index: usize,
    samples: usize,
    t_end: f64,
}

impl<M> ClosedFormSamples<M> {
    fn new(method: M, samples: usize, t_end: f64) -> Self {
        ClosedFormSamples {
            method,
            index: 0,
            samples,
            t_end,
        }
    }
}

impl<M: StateAt> Iterator for ClosedFormSamples<M> {
    type Item = Result<(f64, State), SampleError>;

    fn next(&mut self) -> Option<Self::Item> {
        (self.index < self.samples).then(|| {
            let t = ode::sample_time(self.index, self.samples, self.t_end);
            self.index += 1;
            Ok((t, self.method.state_at(t)))
        })
    }
}

/// Holds the integrator that an [`Samples::Rk45`] stream borrows.
pub struct Sampler {
    params: Params,
    integrator: Dopri5<Oscillator>,
}

impl Sampler {
    /// A sampler for `params`, which must satisfy [`Params::validate`].
    pub fn new(params: &Params) -> Sampler {
        let scale = params.x0.abs().max(params.v0.abs()).max(f64::MIN_POSITIVE);
        let tolerances = Tolerances {
            rtol: RK45_RTOL,
            atol: 1e-3 * RK45_RTOL * scale,
        };
        Sampler {
            params: *params,
            integrator: Dopri5::new(Oscillator::new(params), tolerances),
        }
    }

    /// The N samples over [0, T] by `method`; checks N ≥ 2 and T > 0 first,
    /// and that the method can deliver: expm within its range
    /// ([`StateSpace::check_range`]), rk45 within its stability bound.
    pub fn samples(
        &self,
        method: Method,
        t_end: f64,
        samples: usize,
    ) -> Result<Samples<'_>, SampleError> {
        if samples < 2 {
            return Err(SampleError::TooFewSamples { samples });
        }
        if !(t_end.is_finite() && t_end > 0.0) {
            return Err(SampleError::InvalidEndTime { t_end });
        }
        if method == Method::Rk45 {
            self.check_rk45_stability(t_end)?;
        }
        Ok(match method {
            Method::Exact => Samples::Exact(ClosedFormSamples::new(
                Response::new(&self.params),
                samples,
                t_end,
            )),
            Method::Expm => {
                let state_space = StateSpace::new(&self.params);
                state_space.check_range(t_end).map_err(SampleError::Expm)?;
                Samples::Expm(ClosedFormSamples::new(state_space, samples, t_end))
            }
            Method::Rk45 => Samples::Rk45 {
                oscillator: Oscillator::new(&self.params),
                stream: self
                    .integrator
                    .samples([self.params.x0, self.params.v0], t_end, samples)
                    .map_err(SampleError::Integrator)?,
            },
        })
    }
}

impl Sampler {
    /// Refuses a span over which every stable step of DOPRI5 (h·|λ| ≤ 3.4
    /// for the fastest root λ) adds up to more than [`DEFAULT_MAX_STEPS`]:
    /// a lower bound on the work, so what it refuses could never finish.
    fn check_rk45_stability(&self, t_end: f64) -> Result<(), SampleError> {
        let fastest_rate = Derived::new(&self.params).fastest_rate();
        let steps = ode::fewest_stable_steps(fastest_rate, t_end);
        if steps > DEFAULT_MAX_STEPS as f64 {
            Err(SampleError::TooStiffForRk45 {
                fastest_rate,
                t_end,
                steps,
            })
        } else {
            Ok(())
        }
    }
}

impl Iterator for Samples<'_> {
    type Item = Result<(f64, State), SampleError>;

    fn next(&mut self) -> Option<Self::Item> {
        match self {
            Samples::Exact(samples) => samples.next(),
            Samples::Expm(samples) => samples.next(),
            Samples::Rk45 { oscillator, stream } => Some(match stream.next()? {
                Ok((t, [x, v])) => Ok((
                    t,
                    State {
                        x,
                        v,
                        a: oscillator.acceleration(x, v),
                    },
                )),
                Err(error) => Err(SampleError::Integrator(error)),
            }),
        }
    }
}
