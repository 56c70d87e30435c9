//! The damped oscillator as a first-order system for the ODE integrators.

use super::Params;
use super::ode::OdeSystem;

/// y = (x, ẋ), y′ = (ẋ, −(c·ẋ + k·x)/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillator {
    pub m: f64,
    pub c: f64,
    pub k: f64,
}

impl Oscillator {
    /// The oscillator of `params` (their initial conditions are not part of it).
    pub fn new(params: &Params) -> Oscillator {
        Oscillator {
            m: params.m,
            c: params.c,
            k: params.k,
        }
    }

    /// ẍ = −(c·ẋ + k·x)/m.
    pub fn acceleration(&self, x: f64, v: f64) -> f64 {
        -(self.c * v + self.k * x) / self.m
    }
}

impl OdeSystem<2> for Oscillator {
    fn derivatives(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = self.acceleration(y[0], y[1]);
    }
}
