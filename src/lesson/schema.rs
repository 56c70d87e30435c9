//! The lesson file format, version 1: what a `lessons/*.toml` file may say.
//!
//! Every field is documented in `docs/lesson-format.md`; this file is the
//! authority. Values that are numbers to the physics (parameters, answers)
//! are written as expressions, either TOML numbers or strings such as
//! `"2*sqrt(k*m)"`, and evaluated by [`crate::expr`].
//!
//! Fields that a problem can point at are wrapped in [`Spanned`], which
//! records where in the file they were written (the TOML itself is the same
//! with or without it). The checked, ready-to-use form is
//! [`Lesson`](super::Lesson).

use std::fmt;

use serde::Deserialize;
use serde::de::{self, Deserializer, Visitor};
use toml::Spanned;

/// The format this version of zeta reads.
pub const FORMAT_VERSION: u32 = 1;

/// One lesson file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LessonFile {
    /// Must equal [`FORMAT_VERSION`].
    pub format_version: Spanned<i64>,
    /// A unique, stable name (lowercase, digits and `-`): progress is kept by it.
    pub id: Spanned<String>,
    /// The title shown in the header and the lesson list.
    pub title: String,
    /// The lessons are listed by `order`, then by `id`.
    #[serde(default)]
    pub order: i64,
    /// One sentence for the lesson list.
    #[serde(default)]
    pub summary: String,
    /// The starting parameters; those left out take the defaults
    /// m = 0.1, c = 0.5, k = 40, x0 = 0.1, v0 = 10.
    #[serde(default)]
    pub params: ParamValues,
    /// The steps, in order (at least one); each spanned by its `[[steps]]` header.
    pub steps: Spanned<Vec<Spanned<Step>>>,
}

/// Values for some of m, c, k, x0, v0, each a number or an expression that
/// may refer to the others (`c = "2*sqrt(k*m)"`).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParamValues {
    pub m: Option<Spanned<Value>>,
    pub c: Option<Spanned<Value>>,
    pub k: Option<Spanned<Value>>,
    pub x0: Option<Spanned<Value>>,
    pub v0: Option<Spanned<Value>>,
}

impl ParamValues {
    /// The values given, with their parameter names, in the order m, c, k, x0, v0.
    pub fn given(&self) -> Vec<(&'static str, &Spanned<Value>)> {
        given([&self.m, &self.c, &self.k, &self.x0, &self.v0])
    }
}

/// The values present among those of m, c, k, x0, v0, with their names.
fn given(values: [&Option<Spanned<Value>>; 5]) -> Vec<(&'static str, &Spanned<Value>)> {
    ["m", "c", "k", "x0", "v0"]
        .into_iter()
        .zip(values)
        .filter_map(|(name, value)| Some((name, value.as_ref()?)))
        .collect()
}

/// A number, or an expression in a string.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Number(f64),
    Expression(String),
}

impl Value {
    /// The value as expression text: a number in a form that reads back
    /// exactly (`0.1`, `4e1`), an expression as written.
    pub fn text(&self) -> String {
        match self {
            Value::Number(x) => format!("{x:e}"),
            Value::Expression(text) => text.clone(),
        }
    }
}

/// Accepts a TOML integer, float or string, and says so when it gets
/// anything else.
impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Value, D::Error> {
        struct ValueVisitor;

        impl Visitor<'_> for ValueVisitor {
            type Value = Value;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number or an expression in quotes, e.g. 0.5 or \"2*sqrt(k*m)\"")
            }

            fn visit_i64<E: de::Error>(self, x: i64) -> Result<Value, E> {
                Ok(Value::Number(x as f64))
            }

            fn visit_u64<E: de::Error>(self, x: u64) -> Result<Value, E> {
                Ok(Value::Number(x as f64))
            }

            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Value, E> {
                Ok(Value::Number(x))
            }

            fn visit_str<E: de::Error>(self, text: &str) -> Result<Value, E> {
                Ok(Value::Expression(text.to_string()))
            }
        }

        deserializer.deserialize_any(ValueVisitor)
    }
}

/// One step of a lesson: prose, live formulas, checks, a plot, presets and
/// an exercise.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// A short title.
    pub title: String,
    /// The prose. Blank lines separate paragraphs; a line starting with
    /// `- ` is a bullet. `{formula N}` is not needed: formulas follow the text.
    pub text: String,
    /// Live formulas, shown after the text in order.
    #[serde(default)]
    pub formulas: Vec<Formula>,
    /// Text shown after the formulas (optional).
    #[serde(default)]
    pub after: String,
    /// Numeric checks proving the step's algebra at the current parameters.
    #[serde(default)]
    pub checks: Vec<Spanned<CheckKind>>,
    /// What the plot pane shows.
    #[serde(default)]
    pub plot: PlotKind,
    /// Named parameter sets the student can switch to.
    #[serde(default)]
    pub presets: Vec<Preset>,
    /// A question to answer (optional).
    pub exercise: Option<Spanned<Exercise>>,
}

/// A formula written once, shown three ways: symbolic, substituted, value.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Formula {
    /// `name = expression`, e.g. `omega_d = omega_n*sqrt(1 - zeta^2)`. The
    /// name is shown as its symbol (ωd); it becomes available to the
    /// formulas after it in the same step. Without `name =` the formula
    /// defines nothing.
    pub expr: Spanned<String>,
    /// The unit of the value, e.g. `rad/s`; empty for a pure number.
    #[serde(default)]
    pub unit: String,
    /// An optional second term shown as `± term`, e.g. `omega_d` for the
    /// roots −ζωn ± jωd. A formula with this term defines no name.
    pub plus_minus: Option<Spanned<String>>,
    /// Whether the `±` term is imaginary (multiplied by j).
    #[serde(default)]
    pub imaginary: bool,
    /// A short remark shown after the value.
    #[serde(default)]
    pub note: String,
}

/// The numeric checks a step can carry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CheckKind {
    /// Both roots satisfy m·λ² + c·λ + k = 0.
    CharacteristicEquation,
    /// The response satisfies m·ẍ + c·ẋ + k·x = 0 along the plotted span.
    EquationOfMotion,
    /// x(0) = x0 and ẋ(0) = v0.
    InitialConditions,
    /// The textbook constants (A and φ, or a1 and a2) reproduce x0 and v0.
    Constants,
}

/// What the plot pane shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlotKind {
    /// x(t), with the ±envelope when the motion oscillates.
    #[default]
    Response,
    /// The three regimes overlaid for the current m, k, x0, v0.
    Overlay,
    /// The phase portrait (x, v).
    Phase,
    /// The roots in the complex plane and their locus as c runs from 0 to 3·c_cr.
    Roots,
    /// Kinetic, potential, total and dissipated energy.
    Energy,
}

impl PlotKind {
    /// Every plot, in the order the student cycles through them.
    pub const ALL: [PlotKind; 5] = [
        PlotKind::Response,
        PlotKind::Overlay,
        PlotKind::Phase,
        PlotKind::Roots,
        PlotKind::Energy,
    ];
}

/// A named parameter set, e.g. the three damping coefficients of the tutorial.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    pub name: Spanned<String>,
    /// The values it sets; the others keep their current values. An
    /// expression may use all five names (`c = "2*sqrt(k*m)"`).
    pub m: Option<Spanned<Value>>,
    pub c: Option<Spanned<Value>>,
    pub k: Option<Spanned<Value>>,
    pub x0: Option<Spanned<Value>>,
    pub v0: Option<Spanned<Value>>,
}

impl Preset {
    /// The values given, with their parameter names, in the order m, c, k, x0, v0.
    pub fn given(&self) -> Vec<(&'static str, &Spanned<Value>)> {
        given([&self.m, &self.c, &self.k, &self.x0, &self.v0])
    }
}

/// A question whose answer is a number or an expression.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Exercise {
    pub question: String,
    /// The expected answer, an expression over the lesson's names at the
    /// current parameters (e.g. `2*sqrt(k*m)`).
    pub answer: Spanned<Value>,
    /// Relative tolerance of the grading (default [`DEFAULT_TOLERANCE`]);
    /// absolute when the expected value is 0.
    pub tolerance: Option<Spanned<f64>>,
    /// The unit of the answer, shown with the expected value.
    #[serde(default)]
    pub unit: String,
    /// Up to [`MAX_HINTS`] hints, revealed one at a time.
    #[serde(default)]
    pub hints: Vec<Spanned<String>>,
    /// Shown once the answer is right or revealed.
    #[serde(default)]
    pub explanation: String,
}

/// The relative tolerance of an exercise that gives none: 1 %.
pub const DEFAULT_TOLERANCE: f64 = 0.01;

/// The most hints an exercise may have.
pub const MAX_HINTS: usize = 2;
