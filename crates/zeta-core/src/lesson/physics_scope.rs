//! The physics names of the lesson scope ([`VARIABLES`](super::scope::VARIABLES),
//! [`FUNCTIONS`](super::scope::FUNCTIONS))
//! with their values for one set of parameters, from the physics layer's
//! [`Analysis`].

use crate::expr::{Arity, CallError, Scope};
use crate::physics::closed_form::ClosedForm;
use crate::physics::figures::TimeConstants;
use crate::physics::response::{Kernel, discriminant};
use crate::physics::{Analysis, Derived, Figures, ParamError, Params, Regime, Response};

use super::names::display_name;
use super::scope::Lookup;

/// Everything the physics layer says about one set of parameters, by name.
#[derive(Debug, Clone, PartialEq)]
pub struct PhysicsScope {
    analysis: Analysis,
}

impl PhysicsScope {
    /// The scope of `params`, once they pass [`Params::validate`].
    pub fn new(params: &Params) -> Result<PhysicsScope, ParamError> {
        Ok(PhysicsScope {
            analysis: Analysis::new(params)?,
        })
    }

    /// Everything the physics layer computed for these parameters.
    pub fn analysis(&self) -> &Analysis {
        &self.analysis
    }

    pub fn params(&self) -> &Params {
        &self.analysis.params
    }

    pub fn derived(&self) -> &Derived {
        &self.analysis.derived
    }

    pub fn response(&self) -> &Response {
        &self.analysis.response
    }

    pub fn closed_form(&self) -> &ClosedForm {
        &self.analysis.closed_form
    }

    pub fn figures(&self) -> &Figures {
        &self.analysis.figures
    }

    pub fn regime(&self) -> Regime {
        self.derived().regime
    }

    /// What variable `name` (one of [`VARIABLES`](super::scope::VARIABLES))
    /// stands for here; `None` for a name the lessons do not know.
    pub fn lookup(&self, name: &str) -> Option<Lookup> {
        let p = self.params();
        let d = self.derived();
        let f = self.figures();
        let value = match name {
            "m" => Ok(p.m),
            "c" => Ok(p.c),
            "k" => Ok(p.k),
            "x0" => Ok(p.x0),
            "v0" => Ok(p.v0),
            "omega_n" => Ok(d.omega_n),
            "c_cr" => Ok(d.c_cr),
            "zeta" => Ok(d.zeta),
            "sigma" => Ok(d.decay_rate),
            "omega_d" => d.omega_d.ok_or_else(|| self.not_oscillating()),
            "mu" => self.real_roots().map(|_| match self.response().kernel() {
                Kernel::Real { mu, .. } => mu,
                Kernel::Oscillatory { .. } => 0.0,
            }),
            "lambda1" => self.real_roots().map(|_| d.roots[0].re),
            "lambda2" => self.real_roots().map(|_| d.roots[1].re),
            "lambda_re" => Ok(-d.decay_rate),
            "lambda_im" => Ok(match *self.closed_form() {
                ClosedForm::ComplexPair { omega_d, .. } => omega_d,
                _ => 0.0,
            }),
            "disc" => Ok(discriminant(p) * 4.0 * p.m * p.m),
            "A" => self.complex_pair().map(|(amplitude, _)| amplitude),
            "phi" => self.complex_pair().map(|(_, phase)| phase),
            "a1" => self.real_constants().map(|(a1, _)| a1),
            "a2" => self.real_constants().map(|(_, a2)| a2),
            "T_d" => f.damped_period.ok_or_else(|| self.not_oscillating()),
            "delta" => f.log_decrement.ok_or_else(|| self.not_oscillating()),
            "Q" => f.quality_factor.ok_or_else(no_damping),
            "tau" => match f.time_constants {
                TimeConstants::None => Err(no_damping()),
                _ => Ok(1.0 / d.decay_rate),
            },
            "tau1" | "tau2" => match f.time_constants {
                TimeConstants::TwoModes { fast, slow } => {
                    Ok(if name == "tau1" { fast } else { slow })
                }
                TimeConstants::None => Err(no_damping()),
                TimeConstants::Envelope { .. } => Err(format!(
                    "there are no two distinct real roots ({})",
                    zeta_range(d.zeta, "ζ ≤ 1", "ζ ≥ −1")
                )),
            },
            "t_p" => f.peak.map(|peak| peak.time).ok_or_else(|| self.no_peak()),
            "t_s" => f.settling_time.ok_or_else(no_damping),
            "overshoot" => f
                .overshoot
                .map(|overshoot| overshoot.fraction)
                .ok_or_else(|| self.no_overshoot()),
            "E0" => Ok(energy(p, p.x0, p.v0)),
            _ => return None,
        };
        Some(match value {
            Ok(value) => Lookup::Value(value),
            Err(reason) => {
                Lookup::Undefined(format!("{} is undefined: {reason}", display_name(name)))
            }
        })
    }

    /// The value of function `name` (one of [`FUNCTIONS`](super::scope::FUNCTIONS)) at `args`.
    pub(super) fn function(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        if !matches!(name, "x" | "v" | "a" | "env" | "E") {
            return None;
        }
        let &[t] = args else {
            return Some(Err(CallError::WrongArgCount(Arity::Exactly(1))));
        };
        let state = self.response().state(t);
        Some(match name {
            "x" => Ok(state.x),
            "v" => Ok(state.v),
            "a" => Ok(state.a),
            "E" => Ok(energy(self.params(), state.x, state.v)),
            _ => match self.complex_pair() {
                Ok((amplitude, _)) => Ok(amplitude * (-self.derived().decay_rate * t).exp()),
                Err(reason) => Err(CallError::Failed(reason)),
            },
        })
    }

    /// Why function `name` has no value here, if it is one of ours and has none.
    pub(super) fn function_undefined(&self, name: &str) -> Option<String> {
        match name {
            "env" => self
                .complex_pair()
                .err()
                .map(|reason| format!("env(t) is undefined: {reason}")),
            _ => None,
        }
    }

    /// (A, φ) when the roots are complex.
    fn complex_pair(&self) -> Result<(f64, f64), String> {
        match *self.closed_form() {
            ClosedForm::ComplexPair {
                amplitude, phase, ..
            } => Ok((amplitude, phase)),
            _ => Err(self.not_oscillating()),
        }
    }

    /// (a1, a2) when the roots are real.
    fn real_constants(&self) -> Result<(f64, f64), String> {
        match *self.closed_form() {
            ClosedForm::DoubleRoot { a1, a2, .. } | ClosedForm::RealPair { a1, a2, .. } => {
                Ok((a1, a2))
            }
            ClosedForm::ComplexPair { .. } => Err(self.complex_roots()),
        }
    }

    fn real_roots(&self) -> Result<(), String> {
        self.real_constants().map(|_| ())
    }

    fn not_oscillating(&self) -> String {
        let range = zeta_range(self.derived().zeta, "ζ ≥ 1", "ζ ≤ −1");
        format!("the motion does not oscillate ({range})")
    }

    fn complex_roots(&self) -> String {
        let range = zeta_range(self.derived().zeta, "ζ < 1", "|ζ| < 1");
        format!("the roots are complex ({range})")
    }

    fn no_peak(&self) -> String {
        if self.derived().regime == Regime::Unstable {
            growing()
        } else {
            "the system is at rest (x0 = v0 = 0)".to_string()
        }
    }

    fn no_overshoot(&self) -> String {
        if self.derived().regime == Regime::Unstable {
            growing()
        } else {
            "x never crosses 0".to_string()
        }
    }
}

/// `positive` when ζ ≥ 0, else `negative`.
fn zeta_range(zeta: f64, positive: &'static str, negative: &'static str) -> &'static str {
    if zeta >= 0.0 { positive } else { negative }
}

fn no_damping() -> String {
    "nothing decays without damping (c ≤ 0)".to_string()
}

fn growing() -> String {
    "the motion grows without bound (c < 0)".to_string()
}

/// ½·m·v² + ½·k·x², J.
fn energy(p: &Params, x: f64, v: f64) -> f64 {
    0.5 * p.m * v * v + 0.5 * p.k * x * x
}

impl Scope for PhysicsScope {
    fn var(&self, name: &str) -> Option<f64> {
        match self.lookup(name)? {
            Lookup::Value(value) => Some(value),
            Lookup::Undefined(_) | Lookup::Failed(_) => None,
        }
    }

    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        self.function(name, args)
    }
}
