//! The names every lesson expression can use, computed from the current
//! parameters by the physics layer, and the names a step's formulas define.
//!
//! A name can be known but undefined at the current parameters (ωd when the
//! motion does not oscillate); using it gives an error that says why, e.g.
//! "ωd is undefined: the motion does not oscillate (ζ ≥ 1)". The tables
//! [`VARIABLES`], [`FUNCTIONS`] and (for example lessons) [`EQUIVALENT`]
//! list every name; `docs/lesson-format.md` shows the same tables (a test
//! keeps them equal). A [`Setting`] adds a model's parameters and its
//! goals in front of and behind the physics names.

use std::fmt;

use crate::expr::{
    Arity, CallError, Expr, ExprError, Scope, Token, builtin_constant, is_builtin_function,
};
use crate::physics::closed_form::ClosedForm;
use crate::physics::figures::TimeConstants;
use crate::physics::response::{Kernel, discriminant};
use crate::physics::{Analysis, Derived, Figures, ParamError, Params, Regime, Response};

use super::names::display_name;
use super::schema::ModelKind;
use super::setting::Setting;

/// One name of the lesson scope, as the documentation lists it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NameInfo {
    /// As written in an expression; functions with their argument, `x(t)`.
    pub name: &'static str,
    pub meaning: &'static str,
    /// `—` for a pure number.
    pub unit: &'static str,
    /// When it has a value.
    pub defined: &'static str,
}

const fn name(
    name: &'static str,
    meaning: &'static str,
    unit: &'static str,
    defined: &'static str,
) -> NameInfo {
    NameInfo {
        name,
        meaning,
        unit,
        defined,
    }
}

const ALWAYS: &str = "always";
const OSCILLATES: &str = "the motion oscillates (−1 < ζ < 1)";
const REAL_ROOTS: &str = "the roots are real (ζ ≥ 1 or ζ ≤ −1)";
const DAMPED: &str = "c > 0";

/// The variables, in the order of the documentation.
pub const VARIABLES: &[NameInfo] = &[
    name("m", "mass", "kg", ALWAYS),
    name("c", "damping coefficient", "N·s/m", ALWAYS),
    name("k", "stiffness", "N/m", ALWAYS),
    name("x0", "initial displacement x(0)", "m", ALWAYS),
    name("v0", "initial velocity ẋ(0)", "m/s", ALWAYS),
    name("omega_n", "natural frequency ωn = √(k/m)", "rad/s", ALWAYS),
    name("c_cr", "critical damping 2√(km) = 2mωn", "N·s/m", ALWAYS),
    name("zeta", "damping ratio ζ = c/c_cr", "—", ALWAYS),
    name("sigma", "decay rate σ = ζωn = c/(2m)", "1/s", ALWAYS),
    name(
        "omega_d",
        "damped natural frequency ωn√(1 − ζ²)",
        "rad/s",
        OSCILLATES,
    ),
    name(
        "mu",
        "μ = ωn√(ζ² − 1) (0 for a double root)",
        "1/s",
        REAL_ROOTS,
    ),
    name(
        "lambda1",
        "the root −σ − μ (the smaller)",
        "1/s",
        REAL_ROOTS,
    ),
    name("lambda2", "the root −σ + μ (the larger)", "1/s", REAL_ROOTS),
    name(
        "lambda_re",
        "real part of complex roots, −σ (the midpoint of real ones)",
        "1/s",
        ALWAYS,
    ),
    name(
        "lambda_im",
        "size of the imaginary part of the roots: ωd, or 0 for real roots",
        "rad/s",
        ALWAYS,
    ),
    name("disc", "discriminant c² − 4km", "kg²/s²", ALWAYS),
    name(
        "A",
        "amplitude of x = A·e^(−σt)·sin(ωd t + φ)",
        "m",
        OSCILLATES,
    ),
    name(
        "phi",
        "phase φ = atan2(ωd·x0, v0 + σ·x0)",
        "rad",
        OSCILLATES,
    ),
    name(
        "a1",
        "constant a1 of x = a1·e^(λ1 t) + a2·e^(λ2 t), or of (a1 + a2·t)·e^(−σt)",
        "m",
        REAL_ROOTS,
    ),
    name("a2", "constant a2 (m/s for a double root)", "m", REAL_ROOTS),
    name("T_d", "damped period 2π/ωd", "s", OSCILLATES),
    name("delta", "logarithmic decrement σ·T_d", "—", OSCILLATES),
    name("Q", "quality factor 1/(2ζ)", "—", DAMPED),
    name("tau", "time constant of the decay 1/σ", "s", DAMPED),
    name(
        "tau1",
        "time constant −1/λ1 of the fast mode",
        "s",
        "two distinct real roots, c > 0",
    ),
    name(
        "tau2",
        "time constant −1/λ2 of the slow mode",
        "s",
        "two distinct real roots, c > 0",
    ),
    name(
        "t_p",
        "time of the largest swing, where abs(x) peaks",
        "s",
        "c ≥ 0 and not at rest",
    ),
    name(
        "t_s",
        "2 % settling time: after it abs(x) stays within 2 % of its peak",
        "s",
        DAMPED,
    ),
    name(
        "overshoot",
        "first swing past 0, as a fraction of the largest swing before it",
        "—",
        "c ≥ 0 and x crosses 0",
    ),
    name("E0", "initial energy ½·m·v0² + ½·k·x0²", "J", ALWAYS),
];

/// The functions of one argument, the time t in s.
pub const FUNCTIONS: &[NameInfo] = &[
    name("x(t)", "displacement (the exact response)", "m", ALWAYS),
    name("v(t)", "velocity", "m/s", ALWAYS),
    name("a(t)", "acceleration", "m/s²", ALWAYS),
    name("env(t)", "envelope A·e^(−σt)", "m", OSCILLATES),
    name("E(t)", "total energy ½·m·v² + ½·k·x²", "J", ALWAYS),
];

const EXAMPLE: &str = "an example lesson";

/// The equivalent system of an example lesson, m_eq·ẍ + c_eq·ẋ + k_eq·x = 0
/// with x(0) = x0_eq and ẋ(0) = v0_eq: the model's mapping evaluated. (In
/// an example lesson the physics names `m`, `c`, `k`, `x0`, `v0`, when no
/// model parameter takes them, are these too.)
pub const EQUIVALENT: &[NameInfo] = &[
    name(
        "m_eq",
        "mass (or inertia) of the equivalent system",
        "kg or kg·m²",
        EXAMPLE,
    ),
    name(
        "c_eq",
        "damping coefficient of the equivalent system",
        "N·s/m or N·m·s/rad",
        EXAMPLE,
    ),
    name(
        "k_eq",
        "stiffness of the equivalent system",
        "N/m or N·m/rad",
        EXAMPLE,
    ),
    name(
        "x0_eq",
        "initial displacement of the equivalent system",
        "m or rad",
        EXAMPLE,
    ),
    name(
        "v0_eq",
        "initial velocity of the equivalent system",
        "m/s or rad/s",
        EXAMPLE,
    ),
];

const PENDULUM: &str = "a spring-pendulum lesson, t ≥ 0";
const BICYCLE: &str = "a bicycle-suspension lesson, t ≥ 0";

/// The functions of a spring-pendulum lesson: its nonlinear planar model at
/// the model's values, integrated from t = 0 by Dormand–Prince at the
/// examples' default tolerances (rtol 1e-10, atol 1e-12). In the order
/// coordinate, rate, acceleration, envelope.
pub const PENDULUM_SIMULATION: &[NameInfo] = &[
    name(
        "theta_nl(t)",
        "angle θ of the nonlinear model, simulated",
        "rad",
        PENDULUM,
    ),
    name(
        "omega_nl(t)",
        "angular speed θ̇ of the nonlinear model",
        "rad/s",
        PENDULUM,
    ),
    name(
        "alpha_nl(t)",
        "angular acceleration θ̈ of the nonlinear model",
        "rad/s²",
        PENDULUM,
    ),
    name(
        "env_nl(t)",
        "envelope of the nonlinear swing √(θ² + ((θ̇ + σθ)/ωd)²), σ and ωd of the model's linearisation",
        "rad",
        "a spring-pendulum lesson whose linearisation oscillates, t ≥ 0",
    ),
];

/// The functions of a bicycle-suspension lesson: the wheel at the model's
/// values, integrated by Runge–Kutta (Dormand–Prince) as for the pendulum.
/// In the order coordinate, rate, acceleration.
pub const BICYCLE_SIMULATION: &[NameInfo] = &[
    name(
        "y_sim(t)",
        "displacement y of the wheel, simulated",
        "m",
        BICYCLE,
    ),
    name("v_sim(t)", "velocity ẏ of the simulation", "m/s", BICYCLE),
    name(
        "a_sim(t)",
        "acceleration ÿ of the simulation",
        "m/s²",
        BICYCLE,
    ),
];

/// The simulation functions of a lesson whose model is of `kind`.
pub fn simulation_functions(kind: ModelKind) -> &'static [NameInfo] {
    match kind {
        ModelKind::SpringPendulum => PENDULUM_SIMULATION,
        ModelKind::BicycleSuspension => BICYCLE_SIMULATION,
    }
}

/// What a name stands for at the current parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum Binding {
    Value(f64),
    /// The quantity does not exist here; the message says why
    /// ("ωd is undefined: the motion does not oscillate (ζ ≥ 1)").
    Undefined(String),
    /// It was defined by an earlier formula that cannot be evaluated; the
    /// message is that formula's error.
    Failed(String),
}

/// Why an expression has no value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cause {
    /// The expression itself is wrong: an unknown name, a division by zero, …
    Expression,
    /// It uses a quantity that does not exist at these parameters.
    UndefinedHere,
    /// It uses a name whose formula, earlier in the step, failed.
    EarlierFormula,
}

/// An expression that cannot be evaluated here, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalError {
    message: String,
    position: Option<usize>,
    cause: Cause,
}

impl EvalError {
    pub fn new(message: impl Into<String>, position: Option<usize>, cause: Cause) -> EvalError {
        EvalError {
            message: message.into(),
            position,
            cause,
        }
    }

    /// The reason in one line, without a position.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The 0-based character column in the expression's text, when known.
    pub fn position(&self) -> Option<usize> {
        self.position
    }

    pub fn cause(&self) -> Cause {
        self.cause
    }

    /// The same error, `offset` characters further right (for an
    /// expression that is part of a longer text).
    pub fn shifted(self, offset: usize) -> EvalError {
        EvalError {
            position: self.position.map(|p| p + offset),
            ..self
        }
    }
}

impl From<ExprError> for EvalError {
    fn from(error: ExprError) -> EvalError {
        EvalError::new(
            error.kind().to_string(),
            error.position(),
            Cause::Expression,
        )
    }
}

/// The message, then ` at column N` when the position is known.
impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{}",
            self.message,
            crate::expr::at_column(self.position)
        )
    }
}

impl std::error::Error for EvalError {}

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

    /// The binding of variable `name` (one of [`VARIABLES`]); `None` for a
    /// name the lessons do not know.
    pub fn binding(&self, name: &str) -> Option<Binding> {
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
            Ok(value) => Binding::Value(value),
            Err(reason) => {
                Binding::Undefined(format!("{} is undefined: {reason}", display_name(name)))
            }
        })
    }

    /// The value of function `name` (one of [`FUNCTIONS`]) at `args`.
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
        match self.binding(name)? {
            Binding::Value(value) => Some(value),
            Binding::Undefined(_) | Binding::Failed(_) => None,
        }
    }

    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        self.function(name, args)
    }
}

/// The names of one step: those of a [`Setting`], and in front of them the
/// names defined by the step's formulas so far (a later definition shadows
/// an earlier one and every name of the setting).
#[derive(Debug, Clone)]
pub struct StepScope<'a> {
    setting: &'a Setting,
    locals: Vec<(String, Binding)>,
}

impl<'a> StepScope<'a> {
    /// The names of `setting` only.
    pub fn new(setting: &'a Setting) -> StepScope<'a> {
        StepScope {
            setting,
            locals: Vec::new(),
        }
    }

    pub fn setting(&self) -> &'a Setting {
        self.setting
    }

    /// Defines `name` as the result of its formula.
    pub fn define(&mut self, name: &str, result: &Result<f64, EvalError>) {
        let binding = match result {
            Ok(value) => Binding::Value(*value),
            Err(error) => Binding::Failed(error.message().to_string()),
        };
        self.locals.push((name.to_string(), binding));
    }

    /// What `name` stands for: the latest local definition, else the setting's name.
    pub fn binding(&self, name: &str) -> Option<Binding> {
        match self.locals.iter().rev().find(|(n, _)| n == name) {
            Some((_, binding)) => Some(binding.clone()),
            None => self.setting.binding(name),
        }
    }

    /// The value of `expr` here. A name or function that is known but has
    /// no value here gives its reason (the leftmost such use is reported);
    /// anything else that goes wrong gives the expression's error.
    pub fn evaluate(&self, expr: &Expr) -> Result<f64, EvalError> {
        let mut first: Option<EvalError> = None;
        for (index, token) in expr.rpn().iter().enumerate() {
            let position = expr.span(index).map(|span| span.start);
            let problem = match token {
                Token::Var(name) if builtin_constant(name).is_none() => match self.binding(name) {
                    Some(Binding::Undefined(message)) => Some((message, Cause::UndefinedHere)),
                    Some(Binding::Failed(message)) => Some((message, Cause::EarlierFormula)),
                    _ => None,
                },
                Token::Func(name, _) if !is_builtin_function(name) => {
                    self.setting.function_problem(name)
                }
                _ => None,
            };
            if let Some((message, cause)) = problem
                && first.as_ref().is_none_or(|f| position < f.position)
            {
                first = Some(EvalError::new(message, position, cause));
            }
        }
        match first {
            Some(error) => Err(error),
            None => Ok(expr.eval(self)?),
        }
    }

    /// Parses and evaluates `text`.
    pub fn evaluate_str(&self, text: &str) -> Result<f64, EvalError> {
        self.evaluate(&Expr::parse(text)?)
    }
}

impl Scope for StepScope<'_> {
    fn var(&self, name: &str) -> Option<f64> {
        match self.binding(name)? {
            Binding::Value(value) => Some(value),
            Binding::Undefined(_) | Binding::Failed(_) => None,
        }
    }

    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        self.setting.call(name, args)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scope_with_c(c: f64) -> Setting {
        Setting::theory(&Params {
            c,
            ..Params::REFERENCE
        })
        .unwrap()
    }

    fn eval(scope: &Setting, text: &str) -> Result<f64, EvalError> {
        StepScope::new(scope).evaluate_str(text)
    }

    #[test]
    fn reference_values() {
        let s = scope_with_c(0.5);
        assert_eq!(eval(&s, "omega_n"), Ok(20.0));
        assert_eq!(eval(&s, "c_cr"), Ok(4.0));
        assert_eq!(eval(&s, "zeta"), Ok(0.125));
        assert_eq!(eval(&s, "sigma"), Ok(2.5));
        assert_eq!(eval(&s, "lambda_re"), Ok(-2.5));
        assert_eq!(eval(&s, "disc"), Ok(0.25 - 16.0));
        assert_eq!(eval(&s, "E0"), Ok(0.5 * 0.1 * 100.0 + 0.5 * 40.0 * 0.01));
        assert_eq!(eval(&s, "tau"), Ok(0.4));
        let omega_d = eval(&s, "omega_d").unwrap();
        assert!((omega_d - 19.843_134_832_984_43).abs() < 1e-12);
        assert_eq!(eval(&s, "lambda_im"), Ok(omega_d));
        assert_eq!(eval(&s, "x(0)"), Ok(0.1));
        assert_eq!(eval(&s, "v(0)"), Ok(10.0));
        let env0 = eval(&s, "env(0)").unwrap();
        assert!((env0 - eval(&s, "A").unwrap()).abs() < 1e-15);
    }

    #[test]
    fn every_listed_variable_is_known_in_every_regime() {
        for c in [0.0, 0.5, 4.0, 8.0, -0.5, -8.0] {
            let s = scope_with_c(c);
            for info in VARIABLES {
                assert!(s.binding(info.name).is_some(), "{} at c = {c}", info.name);
            }
            for info in FUNCTIONS {
                let call = info.name.replace("(t)", "(0.1)");
                let result = eval(&s, &call);
                assert!(
                    result.is_ok() || result.as_ref().unwrap_err().cause() == Cause::UndefinedHere,
                    "{call} at c = {c}: {result:?}"
                );
            }
        }
    }

    #[test]
    fn undefined_quantities_say_why() {
        let over = scope_with_c(8.0);
        let error = eval(&over, "2*omega_d").unwrap_err();
        assert_eq!(
            error.message(),
            "ωd is undefined: the motion does not oscillate (ζ ≥ 1)"
        );
        assert_eq!(
            (error.position(), error.cause()),
            (Some(2), Cause::UndefinedHere)
        );
        assert_eq!(
            eval(&over, "env(1)").unwrap_err().message(),
            "env(t) is undefined: the motion does not oscillate (ζ ≥ 1)"
        );
        let under = scope_with_c(0.5);
        assert_eq!(
            eval(&under, "a1").unwrap_err().message(),
            "a1 is undefined: the roots are complex (ζ < 1)"
        );
        assert_eq!(
            eval(&scope_with_c(0.0), "Q").unwrap_err().message(),
            "Q is undefined: nothing decays without damping (c ≤ 0)"
        );
    }

    #[test]
    fn unknown_names_keep_the_expression_error() {
        let s = scope_with_c(0.5);
        let error = eval(&s, "zetaa + 1").unwrap_err();
        assert_eq!(error.to_string(), "unknown name 'zetaa' at column 1");
        assert_eq!(error.cause(), Cause::Expression);
        assert_eq!(
            eval(&s, "x(1, 2)").unwrap_err().message(),
            "'x' takes 1 argument, got 2"
        );
    }

    #[test]
    fn real_roots_and_their_constants() {
        let s = scope_with_c(8.0);
        let mu = 20.0 * 3.0_f64.sqrt();
        assert!((eval(&s, "mu").unwrap() - mu).abs() < 1e-12);
        assert!((eval(&s, "lambda1").unwrap() - (-40.0 - mu)).abs() < 1e-12);
        let x0 = eval(&s, "a1 + a2").unwrap();
        assert!((x0 - 0.1).abs() < 1e-14);
        assert!(eval(&s, "tau1").unwrap() < eval(&s, "tau2").unwrap());
        let critical = scope_with_c(4.0);
        assert_eq!(eval(&critical, "mu"), Ok(0.0));
        assert_eq!(eval(&critical, "a2"), Ok(10.0 + 20.0 * 0.1));
    }

    #[test]
    fn local_definitions_shadow_and_failures_propagate() {
        let s = scope_with_c(8.0);
        let mut step = StepScope::new(&s);
        step.define("omega_d", &Ok(3.0));
        assert_eq!(step.evaluate_str("omega_d*2"), Ok(6.0));
        let failure = EvalError::new("sqrt(-3) is not a number", Some(9), Cause::Expression);
        step.define("q", &Err(failure));
        let error = step.evaluate_str("1 + q").unwrap_err();
        assert_eq!(error.message(), "sqrt(-3) is not a number");
        assert_eq!(
            (error.position(), error.cause()),
            (Some(4), Cause::EarlierFormula)
        );
    }
}
