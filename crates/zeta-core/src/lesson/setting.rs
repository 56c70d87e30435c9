//! One setting of a lesson's parameters, resolved: their values, the
//! equivalent system they give with everything the physics layer says about
//! it, and the lesson's design goals solved there. Every expression of a
//! lesson is evaluated in a setting.
//!
//! The names a setting binds, first match wins:
//!
//! 1. in an example lesson, the model's parameters (`m`, `l`, `c`, …);
//! 2. in an example lesson, the equivalent system's `m_eq`, `c_eq`, `k_eq`,
//!    `x0_eq`, `v0_eq` ([`EQUIVALENT`](super::scope::EQUIVALENT));
//! 3. the physics names of the equivalent system
//!    ([`VARIABLES`](super::scope::VARIABLES): `m`, `c`, `k`, `x0`, `v0`,
//!    `omega_n`, `zeta`, `c_cr`, …, and the functions `x(t)`, `env(t)`, …);
//! 4. the goals' names, each the goal solved at these values.
//!
//! A lesson whose model names a kind also has the functions of that kind's
//! simulation (`theta_nl(t)`, … or `y_sim(t)`, …: [`super::simulation`]).
//!
//! In a theory lesson the parameters are the system's own m, c, k, x0, v0,
//! so only 3 applies (a theory lesson has no goals).

use std::fmt;
use std::sync::Arc;

use crate::expr::{CallError, DefinitionError, ExprError};
use crate::format::number_text;
use crate::inputs::InputError;
use crate::physics::examples::{Example, ModelError};
use crate::physics::{ParamError, Params};

use super::eval_error::Cause;
use super::measured::MeasuredRecord;
use super::names::display_name;
use super::physics_scope::PhysicsScope;
use super::scope::{EQUIVALENT, Lookup};
use super::simulation::{self, Simulated};
use super::solved::{GoalError, Goals, Solved};

/// A lesson's parameters at one set of values, resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    values: Vec<(String, f64)>,
    physics: PhysicsScope,
    goals: Goals,
    /// Whether `values` are a model's, which makes the `_eq` names known.
    model: bool,
    /// The model's simulation when the lesson names its kind.
    simulated: Option<Simulated>,
    /// The texts (numbers or expressions) these values were resolved from.
    source: Vec<String>,
    /// The lesson's record, whose names ([`super::measured`]) come last.
    measured: Option<Arc<MeasuredRecord>>,
}

impl Setting {
    /// A theory lesson's setting: the parameters are the system m, c, k,
    /// x0, v0 itself, and there are no goals.
    pub fn theory(params: &Params) -> Result<Setting, ParamError> {
        Ok(Setting {
            values: params
                .named()
                .iter()
                .map(|&(name, value)| (name.to_string(), value))
                .collect(),
            physics: PhysicsScope::new(params)?,
            goals: Goals::none(),
            model: false,
            simulated: None,
            measured: None,
            source: params
                .named()
                .iter()
                .map(|&(_, v)| number_text(v))
                .collect(),
        })
    }

    /// An example lesson's setting before its goals are solved: the model's
    /// `values`, their equivalent system `params` and the model's `kind`.
    pub(super) fn model(
        values: Vec<(String, f64)>,
        params: &Params,
        kind: Option<Example>,
    ) -> Result<Setting, ParamError> {
        let physics = PhysicsScope::new(params)?;
        let simulated = kind.map(|kind| {
            Simulated::new(kind, |name| {
                values.iter().find(|(n, _)| n == name).map(|&(_, v)| v)
            })
        });
        Ok(Setting {
            values,
            physics,
            goals: Goals::none(),
            model: true,
            simulated,
            source: Vec::new(),
            measured: None,
        })
    }

    /// The same setting with its goals (solved when first asked for),
    /// resolved from `source`.
    pub(super) fn with_goals(self, goals: Goals, source: Vec<String>) -> Setting {
        Setting {
            goals,
            source,
            ..self
        }
    }

    /// The same setting with the names of the lesson's record bound, and
    /// the physics names those of the system identified from it
    /// ([`MeasuredRecord::system`]) when it is identified: a record
    /// lesson's `omega_d` is the record's, not its `[model.equivalent]`'s.
    pub(super) fn with_record(self, measured: Option<Arc<MeasuredRecord>>) -> Setting {
        let identified = measured
            .as_deref()
            .and_then(MeasuredRecord::system)
            .and_then(|system| PhysicsScope::new(&system).ok());
        Setting {
            physics: identified.unwrap_or(self.physics),
            measured,
            ..self
        }
    }

    /// The lesson's record at these values (with their noise), if it has one.
    pub fn measured(&self) -> Option<&Arc<MeasuredRecord>> {
        self.measured.as_ref()
    }

    /// The texts (numbers or expressions) the values were resolved from,
    /// in the order of [`Setting::values`].
    pub fn source_texts(&self) -> &[String] {
        &self.source
    }

    /// The lesson's parameters with their values, in the panel's order
    /// (m, c, k, x0, v0 in a theory lesson; the model's in an example).
    pub fn values(&self) -> &[(String, f64)] {
        &self.values
    }

    /// The value of parameter `name`.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.values
            .iter()
            .find(|(n, _)| n == name)
            .map(|&(_, value)| value)
    }

    /// The values as texts that read back exactly (`40`, `0.1`, `1e-7`),
    /// in the order of [`Setting::values`].
    pub fn texts(&self) -> Vec<String> {
        self.values.iter().map(|&(_, v)| number_text(v)).collect()
    }

    /// The equivalent system (the parameters themselves in a theory lesson):
    /// what the readouts and theory plots show.
    pub fn params(&self) -> &Params {
        self.physics.params()
    }

    /// Everything the physics layer says about the equivalent system.
    pub fn physics(&self) -> &PhysicsScope {
        &self.physics
    }

    /// The goals solved at these values, in the lesson's order (solving
    /// now those not solved yet).
    pub fn goals(&self) -> &[Solved] {
        self.goals.all()
    }

    /// Goal `name` if it is solved already at these values (solving nothing).
    pub fn known_goal(&self, name: &str) -> Option<&Solved> {
        self.goals.known(name)
    }

    /// Whether this is an example lesson's setting (a model's parameters).
    pub fn is_model(&self) -> bool {
        self.model
    }

    /// The mechanism the lesson's model names, if any: its simulation
    /// functions are known here.
    pub fn kind(&self) -> Option<Example> {
        self.simulated.as_ref().map(Simulated::kind)
    }

    /// The value of lesson function `name` at `args`: a physics function
    /// (`x`, `env`, …; in a bicycle-suspension lesson also `y`, the wheel's
    /// exact response, which is x of its equivalent system) or one of the
    /// model's simulation (`theta_nl`, …); `None` for a function the lesson
    /// does not know.
    pub fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        let physics_name = match (name, self.kind()) {
            ("y", Some(Example::BicycleSuspension)) => "x",
            _ => name,
        };
        self.physics
            .function(physics_name, args)
            .or_else(|| self.simulated.as_ref()?.call(name, args))
    }

    /// Why lesson function `name` cannot be used here, if it cannot: it
    /// has no value at these parameters (`env(t)` when the motion does not
    /// oscillate, `theta_nl(t)` when the values make no model:
    /// [`Cause::UndefinedHere`]), or it belongs to another kind of model
    /// ("theta_nl(t) exists only in a spring-pendulum lesson …":
    /// [`Cause::Expression`]).
    pub(super) fn function_problem(&self, name: &str) -> Option<(String, Cause)> {
        let undefined = self
            .physics
            .function_undefined(name)
            .or_else(|| self.simulated.as_ref()?.undefined(name));
        match undefined {
            Some(message) => Some((message, Cause::UndefinedHere)),
            None => simulation::elsewhere(name, self.kind()).map(|m| (m, Cause::Expression)),
        }
    }

    /// What `name` stands for here (see the [module documentation](self)
    /// for the order); `None` for a name the lesson does not know.
    pub fn lookup(&self, name: &str) -> Option<Lookup> {
        if self.model {
            if let Some(value) = self.value(name) {
                return Some(Lookup::Value(value));
            }
            if let Some(index) = EQUIVALENT.iter().position(|info| info.name == name) {
                return Some(Lookup::Value(self.params().named()[index].1));
            }
        }
        let lookup = match (self.physics.lookup(name), self.kind()) {
            (Some(Lookup::Undefined(why)), Some(kind)) => {
                Some(Lookup::Undefined(in_coordinate(&why, kind)))
            }
            (lookup, _) => lookup,
        };
        let measured = || {
            let value = self.measured.as_ref()?.value(name)?;
            Some(value.map_or_else(Lookup::Undefined, Lookup::Value))
        };
        lookup.or_else(|| self.goal_lookup(name)).or_else(measured)
    }

    fn goal_lookup(&self, name: &str) -> Option<Lookup> {
        let goal = self.goals.get(name)?;
        Some(match &goal.value {
            Ok(value) => Lookup::Value(*value),
            Err(error) => Lookup::Undefined(undefined(name, error)),
        })
    }
}

/// The reference system with damping `c` as a theory lesson's setting:
/// where the lesson layer's unit tests start.
#[cfg(test)]
pub(crate) fn reference_with_damping(c: f64) -> Setting {
    let params = Params {
        c,
        ..Params::REFERENCE
    };
    Setting::theory(&params).expect("the reference system is valid for any finite c")
}

/// `why` with the equivalent system's x named as the mechanism's own
/// coordinate: "y never crosses 0" for the wheel, "θ never crosses 0" for
/// the pendulum.
fn in_coordinate(why: &str, kind: Example) -> String {
    let coordinate = match kind {
        Example::SpringPendulum => "θ",
        Example::BicycleSuspension => "y",
    };
    why.replace("x never crosses", &format!("{coordinate} never crosses"))
}

/// "c_design is undefined: no c between 1 and 70 N·s/m makes …".
fn undefined(name: &str, error: &GoalError) -> String {
    format!("{} is undefined: {error}", display_name(name))
}

/// Why a lesson's parameter texts give no setting; [`SettingError::name`]
/// names the parameter (or equivalent quantity) at fault.
#[derive(Debug, Clone, PartialEq)]
pub enum SettingError {
    /// A text does not parse or evaluate, or the texts refer to each other in a circle.
    Expression(DefinitionError),
    /// A theory lesson's values describe no system (m ≤ 0, k ≤ 0, …).
    Physics(ParamError),
    /// An example lesson's equivalent quantity (`m_eq`, …) has no value,
    /// or none that makes a system (m_eq ≤ 0, k_eq ≤ 0, …).
    Equivalent {
        quantity: &'static str,
        /// One line, e.g. `k_eq: unknown name 'gg'`.
        message: String,
        /// The 0-based column in the quantity's expression, when known.
        position: Option<usize>,
    },
    /// A preset's value for parameter `name` uses a name that has no value
    /// at the current parameters; `message` says why.
    Undefined { name: String, message: String },
    /// A worked example's model refuses the values, as its simulation
    /// does (c < 0: a damper only dissipates).
    Model(ModelError),
    /// There is not one text per parameter.
    Count { expected: usize, found: usize },
}

impl SettingError {
    pub(super) fn expression(quantity: &'static str, error: &ExprError) -> SettingError {
        SettingError::Equivalent {
            quantity,
            message: format!("{quantity}: {}", error.kind()),
            position: error.position(),
        }
    }

    /// The parameter at fault (`m_eq` … for the equivalent system; empty
    /// for a wrong count).
    pub fn name(&self) -> &str {
        match self {
            SettingError::Expression(error) => error.name(),
            SettingError::Physics(error) => error.name(),
            SettingError::Equivalent { quantity, .. } => quantity,
            SettingError::Undefined { name, .. } => name,
            SettingError::Model(error) => error.name(),
            SettingError::Count { .. } => "",
        }
    }
}

impl fmt::Display for SettingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SettingError::Expression(error) => write!(f, "{error}"),
            SettingError::Physics(error) => write!(f, "{error}"),
            SettingError::Equivalent {
                message, position, ..
            } => {
                write!(f, "{message}{}", crate::expr::at_column(*position))
            }
            SettingError::Undefined { name, message } => write!(f, "{name}: {message}"),
            SettingError::Model(error) => write!(f, "{error}"),
            SettingError::Count { expected, found } => {
                write!(f, "expected {expected} parameter texts, got {found}")
            }
        }
    }
}

impl std::error::Error for SettingError {}

impl From<InputError> for SettingError {
    fn from(error: InputError) -> SettingError {
        match error {
            InputError::Expression(error) => SettingError::Expression(error),
            InputError::Physics(error) => SettingError::Physics(error),
        }
    }
}
