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
use serde::de::{self, Deserializer, MapAccess, Visitor};
use toml::Spanned;

use crate::format::number_text;
use crate::physics::Params;
use crate::physics::examples::Example;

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
    /// A theory lesson's starting parameters; those left out take the
    /// defaults m = 0.1, c = 0.5, k = 40, x0 = 0.1, v0 = 10. Not with `model`.
    pub params: Option<Spanned<ParamValues>>,
    /// An example lesson's physical model. Not with `params`.
    pub model: Option<Spanned<ModelTable>>,
    /// A measured record the `record` plot shows, as a path relative to the
    /// lesson file (`data/lab-decay.csv`): a table of time and signal.
    pub record: Option<Spanned<String>>,
    /// How each student's values are drawn: a range (or a formula over the
    /// drawn values) for each parameter that varies, `record = "mystery"`
    /// for a lesson whose record is drawn too.
    pub vary: Option<Spanned<VaryTable>>,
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
        let values = [&self.m, &self.c, &self.k, &self.x0, &self.v0];
        Params::NAMES
            .into_iter()
            .zip(values)
            .filter_map(|(name, value)| Some((name, value.as_ref()?)))
            .collect()
    }
}

/// A number, or an expression in a string.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Number(f64),
    Expression(String),
}

impl Value {
    /// The value as expression text: a number in its shortest form that
    /// reads back exactly (`0.1`, `40`, `1e-7`), an expression as written.
    pub fn text(&self) -> String {
        match self {
            Value::Number(x) => number_text(*x),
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

/// `[vary]`: for each parameter that varies between students, in the
/// order written, a [`VaryRule`]. (Read by hand, like [`Preset`], to keep
/// the order and the spans.)
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VaryTable {
    pub entries: Vec<(Spanned<String>, Spanned<VaryRule>)>,
}

/// How one parameter varies.
#[derive(Debug, Clone, PartialEq)]
pub enum VaryRule {
    /// `{ from = 0.05, to = 0.5, step = 0.01 }`: a value of the grid
    /// from, from + step, … up to `to`, each as likely.
    Range { from: f64, to: f64, step: f64 },
    /// `"2*sqrt(k*m)"`: computed from the drawn values (`record =
    /// "mystery"` draws a lesson's record).
    Follows(String),
}

impl<'de> Deserialize<'de> for VaryTable {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<VaryTable, D::Error> {
        struct TableVisitor;

        impl<'de> Visitor<'de> for TableVisitor {
            type Value = VaryTable;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(
                    "a table of parameters, e.g. m = { from = 0.05, to = 0.5, step = 0.01 }",
                )
            }

            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<VaryTable, A::Error> {
                let mut entries = Vec::new();
                while let Some(key) = map.next_key::<Spanned<String>>()? {
                    entries.push((key, map.next_value()?));
                }
                Ok(VaryTable { entries })
            }
        }

        deserializer.deserialize_map(TableVisitor)
    }
}

/// A range table with exactly `from`, `to` and `step`, or a string.
impl<'de> Deserialize<'de> for VaryRule {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<VaryRule, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Range {
            from: f64,
            to: f64,
            step: f64,
        }

        struct RuleVisitor;

        impl<'de> Visitor<'de> for RuleVisitor {
            type Value = VaryRule;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(
                    "{ from = …, to = …, step = … } or a formula over the drawn values in quotes",
                )
            }

            fn visit_str<E: de::Error>(self, text: &str) -> Result<VaryRule, E> {
                Ok(VaryRule::Follows(text.to_string()))
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<VaryRule, A::Error> {
                let range = Range::deserialize(de::value::MapAccessDeserializer::new(map))?;
                Ok(VaryRule::Range {
                    from: range.from,
                    to: range.to,
                    step: range.step,
                })
            }
        }

        deserializer.deserialize_any(RuleVisitor)
    }
}

/// An example lesson's physical model: its own parameters, the equivalent
/// single-degree-of-freedom system they give, and design goals solved for.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelTable {
    /// Names the nonlinear simulation and animation of the mechanism (one
    /// of the physics layer's worked examples, `spring-pendulum` or
    /// `bicycle-suspension`); the `simulation` and `animation` plots need it.
    pub kind: Option<Spanned<Example>>,
    /// The model's parameters, in the order the parameter panel shows them
    /// (at least one).
    pub params: Vec<ModelParam>,
    /// The equivalent m·ẍ + c·ẋ + k·x = 0, x(0) = x0, ẋ(0) = v0, as
    /// expressions over the model's parameters.
    pub equivalent: EquivalentTable,
    /// Values of one parameter that meet an equation, solved numerically.
    #[serde(default)]
    pub goals: Vec<Spanned<Goal>>,
}

/// One parameter of a model, e.g. the length `l` of a pendulum.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelParam {
    /// A name for expressions: letters, digits and `_`, not starting with a digit.
    pub name: Spanned<String>,
    /// The starting value: a number, or an expression over the other
    /// parameters of the model.
    pub value: Spanned<Value>,
    /// Its unit, e.g. `kg`; empty for a pure number.
    #[serde(default)]
    pub unit: String,
    /// What it is, in a few words, for the parameter panel.
    #[serde(default)]
    pub meaning: String,
}

/// The equivalent system's m, c, k, x0 and v0 as expressions over the
/// model's parameters, e.g. `m = "m*l^2"` for a pendulum.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EquivalentTable {
    pub m: Spanned<Value>,
    pub c: Spanned<Value>,
    pub k: Spanned<Value>,
    pub x0: Spanned<Value>,
    pub v0: Spanned<Value>,
    /// The units of m_eq … v0_eq (e.g. `kg·m²` for a pendulum's inertia),
    /// for reports such as `zeta example`; each optional.
    #[serde(default)]
    pub units: EquivalentUnits,
}

impl EquivalentTable {
    /// The expressions in the order m, c, k, x0, v0 (m_eq … v0_eq).
    pub fn quantities(&self) -> [&Spanned<Value>; 5] {
        [&self.m, &self.c, &self.k, &self.x0, &self.v0]
    }
}

/// `units = { m = "kg·m²", c = "N·m·s", … }`: the units of the equivalent
/// system's quantities, those left out unknown.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EquivalentUnits {
    pub m: Option<Spanned<String>>,
    pub c: Option<Spanned<String>>,
    pub k: Option<Spanned<String>>,
    pub x0: Option<Spanned<String>>,
    pub v0: Option<Spanned<String>>,
}

impl EquivalentUnits {
    /// The units given, in the order m, c, k, x0, v0 (m_eq … v0_eq).
    pub fn quantities(&self) -> [Option<&Spanned<String>>; 5] {
        [&self.m, &self.c, &self.k, &self.x0, &self.v0].map(Option::as_ref)
    }
}

/// A design goal: the value of one model parameter that makes an
/// equation hold, e.g. the c for which `env(3) = 0.0035`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Goal {
    /// The name the solution gets in expressions, e.g. `c_design`.
    pub name: Spanned<String>,
    /// The model parameter solved for.
    pub unknown: Spanned<String>,
    /// `lhs = rhs`, both over the lesson's names (with the unknown varied).
    pub equation: Spanned<String>,
    /// `[low, high]`: the values of the unknown searched; the two sides
    /// must differ with opposite signs at the two ends.
    pub bracket: Spanned<Vec<f64>>,
    /// The unit of the solution.
    #[serde(default)]
    pub unit: String,
    /// What the solution means, in one line.
    #[serde(default)]
    pub description: String,
}

/// One step of a lesson: prose, live formulas, checks, targets, a plot,
/// presets and an exercise.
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
    /// Design targets, shown as met (✓) or not (✗) at the current parameters.
    #[serde(default)]
    pub targets: Vec<Spanned<Target>>,
    /// What the plot pane shows; `response` when left out.
    pub plot: Option<Spanned<PlotKind>>,
    /// Guides and the time span of the step's time plots.
    pub plot_options: Option<PlotOptions>,
    /// Named parameter sets the student can switch to: up to
    /// [`MAX_PRESETS`], one for each of the keys 1 to 9.
    #[serde(default)]
    pub presets: Vec<Preset>,
    /// A question to answer (optional).
    pub exercise: Option<Spanned<Exercise>>,
    /// The condition the prose assumes: a regime (`"critically damped"`)
    /// or a comparison over the lesson's names (`"zeta > 1"`). When the
    /// live parameters break it, the lesson pane says so at its top.
    pub assumes: Option<Spanned<String>>,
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
    /// Whether the `±` term is the half-width of an interval about the
    /// value (a fit's 95 %): both are shown to its precision.
    #[serde(default)]
    pub interval: bool,
    /// A short remark shown after the value.
    #[serde(default)]
    pub note: String,
}

/// A design target: an expression that must stay at most, or at least, a limit.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Target {
    /// What is measured, e.g. `envelope at 3 s`.
    pub label: String,
    /// The measured value, over the lesson's names and the step's formulas.
    pub expr: Spanned<String>,
    /// The largest value that meets the target (exactly one of `at_most`, `at_least`).
    pub at_most: Option<Spanned<Value>>,
    /// The smallest value that meets the target.
    pub at_least: Option<Spanned<Value>>,
    /// The unit of the value and the limit.
    #[serde(default)]
    pub unit: String,
}

/// What the time plots (x(t) and the others over t) of a step add; each a
/// number or an expression over the lesson's names and the step's formulas.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotOptions {
    /// ± horizontal guide lines at this value (> 0).
    pub band: Option<Spanned<Value>>,
    /// A vertical marker at this time, s (≥ 0).
    pub at: Option<Spanned<Value>>,
    /// The time span shown, s (> 0), instead of the natural span.
    pub span: Option<Spanned<Value>>,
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
    /// The model's nonlinear simulation against the linear equivalent
    /// system (needs `model.kind`).
    Simulation,
    /// The model's mechanism moving (needs `model.kind`).
    Animation,
    /// The lesson's measured record, with a cursor and the peaks picked
    /// on it (needs the lesson's `record`).
    Record,
}

impl PlotKind {
    /// The theory plots, which every lesson offers, in the order the
    /// student cycles through them.
    pub const ALL: [PlotKind; 5] = [
        PlotKind::Response,
        PlotKind::Overlay,
        PlotKind::Phase,
        PlotKind::Roots,
        PlotKind::Energy,
    ];

    /// The plots of a mechanism, offered after [`PlotKind::ALL`] by a lesson
    /// whose model names a kind.
    pub const MODEL: [PlotKind; 2] = [PlotKind::Simulation, PlotKind::Animation];

    /// Whether the plot shows a mechanism, so that it needs `model.kind`.
    pub fn needs_model_kind(self) -> bool {
        PlotKind::MODEL.contains(&self)
    }

    /// As written in a lesson file: `response`, `simulation`, …
    pub fn name(self) -> &'static str {
        match self {
            PlotKind::Response => "response",
            PlotKind::Overlay => "overlay",
            PlotKind::Phase => "phase",
            PlotKind::Roots => "roots",
            PlotKind::Energy => "energy",
            PlotKind::Simulation => "simulation",
            PlotKind::Animation => "animation",
            PlotKind::Record => "record",
        }
    }
}

/// A named parameter set, e.g. the three damping coefficients of the
/// tutorial: `{ name = "critical", c = "2*sqrt(k*m)" }`. Every field but
/// `name` sets the parameter it names (checked against the lesson's
/// parameters when the lesson is validated).
#[derive(Debug, Clone, PartialEq)]
pub struct Preset {
    pub name: Spanned<String>,
    /// The values it sets, in the order written; the others keep their
    /// current values. An expression may use all the lesson's parameters.
    pub values: Vec<(Spanned<String>, Spanned<Value>)>,
}

/// A table with a `name` and any other keys, each a [`Value`]. (Written by
/// hand rather than with `#[serde(flatten)]`, which loses the spans.)
impl<'de> Deserialize<'de> for Preset {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Preset, D::Error> {
        struct PresetVisitor;

        impl<'de> Visitor<'de> for PresetVisitor {
            type Value = Preset;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(
                    "a preset: a name and the values it sets, e.g. { name = \"critical\", c = 4 }",
                )
            }

            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Preset, A::Error> {
                let mut name = None;
                let mut values = Vec::new();
                while let Some(key) = map.next_key::<Spanned<String>>()? {
                    if key.get_ref() == "name" {
                        name = Some(map.next_value()?);
                    } else {
                        values.push((key, map.next_value()?));
                    }
                }
                let name = name.ok_or_else(|| de::Error::missing_field("name"))?;
                Ok(Preset { name, values })
            }
        }

        deserializer.deserialize_map(PresetVisitor)
    }
}

/// A question whose answer is a number or an expression.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Exercise {
    /// A stable name, unique in the lesson (lowercase letters, digits and
    /// `-`): progress keeps the exercise by `lesson-id/exercise-id`, so the
    /// step can be retitled. Without it, by `lesson-id/step title`.
    pub id: Option<Spanned<String>>,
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
    /// Names the question gives besides the lesson's parameters (which
    /// are always given): a student's answer may use only these, numbers,
    /// constants and built-in functions.
    #[serde(default)]
    pub given: Vec<Spanned<String>>,
    /// The quantity asked for, when it is a name (such as a parameter in
    /// "which c gives ζ = 0.2?"): never given, even when it is a lesson
    /// parameter, so the answer may not simply be that name.
    pub asks: Option<Spanned<String>>,
    /// Whether the question fixes the values ("the tutorial's curve"): the
    /// answer is then graded at the lesson's starting parameters, whatever
    /// the student has set (c = 0 would make ζ = 0 right).
    #[serde(default)]
    pub at_start: bool,
    /// Whether the question asks for a formula: the answer is then
    /// compared with `answer` at several points of the given quantities,
    /// and `answer` may use only given names.
    #[serde(default)]
    pub formula: bool,
    /// Likely wrong answers and what to tell a student who gives one.
    #[serde(default)]
    pub mistakes: Vec<Mistake>,
}

/// A wrong answer the lesson expects, e.g. the tutorial's caption value.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mistake {
    /// The wrong answer: a value, or (in a formula exercise) a formula,
    /// over the same names as `answer`.
    pub answer: Spanned<Value>,
    /// What to tell the student, in one line.
    pub say: String,
}

/// The relative tolerance of an exercise that gives none: 1 %.
pub const DEFAULT_TOLERANCE: f64 = 0.01;

/// The most hints an exercise may have.
pub const MAX_HINTS: usize = 2;

/// The most presets a step may have: the keys 1 to 9 apply them.
pub const MAX_PRESETS: usize = 9;
