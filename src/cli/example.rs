//! `zeta example list` and `zeta example NAME`: the tutorial's worked
//! examples as their lessons define them. Each example is the lesson whose
//! `[model]` names it as its `kind`; the report is that lesson's starting
//! setting (or the one `--set NAME=EXPR` makes): the model's parameters, the
//! equivalent system they map to, its derived values and every design goal
//! solved there.

use std::fmt::Write as _;
use std::path::Path;

use clap::Args;
use serde_json::{Map, Value, json};
use unicode_width::UnicodeWidthStr;

use super::CliError;
use super::params::SetArgs;
use super::solve::regime_meaning;
use super::workbook;
use crate::format::{damping_ratio, quantity, root_pair};
use crate::lesson::goal::split_equation;
use crate::lesson::pretty::{self, Style};
use crate::lesson::scope::EQUIVALENT;
use crate::lesson::{Lesson, Setting, display_name};
use crate::physics::examples::Example;
use crate::sanitize::for_one_line;

/// The word that lists the examples instead of naming one.
const LIST: &str = "list";

/// The worked examples: their lessons, or one example's model solved.
#[derive(Debug, Clone, Args)]
#[command(
    override_usage = "zeta example list [--json]\n       zeta example <NAME> [--set NAME=EXPR]... [--json]",
    after_help = "NAME is spring-pendulum or bicycle-suspension. The example is the lesson whose model\n\
                  has that kind (the built-in lessons, or those of --lessons DIR); the report is its\n\
                  starting setting: the model's parameters, the equivalent system m_eq·ẍ + c_eq·ẋ + k_eq·x = 0\n\
                  they map to, its derived values and every design goal solved there.\n\
                  --set changes one model parameter (a number or an expression over the model's\n\
                  other parameters); the goals are solved again. --json gives every value in full precision.\n\n\
                  Examples:\n  zeta example list\n  zeta example spring-pendulum\n  zeta example spring-pendulum --set c=21.08 --json\n  zeta example bicycle-suspension --set \"c1=100*sqrt(30)\"\n  zeta --lessons my-lessons example list"
)]
pub struct ExampleArgs {
    /// `list`, or the example: spring-pendulum or bicycle-suspension
    // Optional to clap so that a missing NAME gets our one-line message.
    #[arg(value_name = "NAME")]
    pub name: Option<String>,
    #[command(flatten)]
    pub set: SetArgs,
    /// Print JSON instead of the report
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &ExampleArgs, lessons_dir: Option<&Path>) -> Result<String, CliError> {
    match args.name.as_deref() {
        None => Err(CliError::input(format!(
            "example: give {LIST} or an example's name ({})",
            example_names()
        ))),
        Some(LIST) => list(args, lessons_dir),
        Some(name) => show(name, args, lessons_dir),
    }
}

/// `zeta example list`: each example with its lesson.
fn list(args: &ExampleArgs, lessons_dir: Option<&Path>) -> Result<String, CliError> {
    if !args.set.set.is_empty() {
        return Err(CliError::option(
            "set",
            "sets a parameter of one example's model: zeta example NAME --set NAME=EXPR",
        ));
    }
    let lessons = workbook::load_lessons(lessons_dir)?;
    if args.json {
        json_text(&list_json(&lessons))
    } else {
        Ok(list_text(&lessons, lessons_dir))
    }
}

/// `zeta example NAME`: the example's lesson at its starting setting, or
/// the one `--set` makes.
fn show(name: &str, args: &ExampleArgs, lessons_dir: Option<&Path>) -> Result<String, CliError> {
    let example = Example::from_name(name).ok_or_else(|| {
        CliError::input(format!(
            "no example '{name}'; the examples are: {} (or {LIST})",
            example_names()
        ))
    })?;
    let lessons = workbook::load_lessons(lessons_dir)?;
    let lesson = lesson_of(&lessons, example).ok_or_else(|| no_lesson(example, lessons_dir))?;
    let texts = args
        .set
        .over(&lesson.inputs.names(), &lesson.inputs.start_texts())?;
    let setting = lesson
        .inputs
        .resolve(&texts)
        .map_err(|error| CliError::option("set", error))?;
    let report = Report {
        example,
        lesson,
        setting: &setting,
        texts: &texts,
        sets: &args.set.set,
    };
    if args.json {
        json_text(&report.json())
    } else {
        Ok(report.text())
    }
}

/// `spring-pendulum, bicycle-suspension`.
fn example_names() -> String {
    let names: Vec<&str> = Example::ALL.iter().map(|e| e.name()).collect();
    names.join(", ")
}

/// The first lesson (in the lessons' order) whose model is `example`.
fn lesson_of(lessons: &[Lesson], example: Example) -> Option<&Lesson> {
    lessons.iter().find(|l| l.inputs.kind() == Some(example))
}

/// Where the lessons came from, for messages.
fn lessons_source(dir: Option<&Path>) -> String {
    dir.map_or_else(
        || "the built-in lessons".to_string(),
        |dir| format!("the lessons of {}", dir.display()),
    )
}

fn no_lesson(example: Example, dir: Option<&Path>) -> CliError {
    let name = example.name();
    CliError::input(format!(
        "no lesson has a model of kind '{name}' in {}: give a folder with one, zeta --lessons DIR example {name}",
        lessons_source(dir)
    ))
}

/// One line per example: its name, then its lesson's id and title (or why
/// there is none).
fn list_text(lessons: &[Lesson], dir: Option<&Path>) -> String {
    let width = Example::ALL
        .iter()
        .map(|e| e.name().len())
        .max()
        .unwrap_or(0);
    let mut text = String::new();
    for example in Example::ALL {
        let name = example.name();
        let lesson = match lesson_of(lessons, example) {
            Some(lesson) => format!(
                "{}  {}",
                for_one_line(&lesson.id),
                for_one_line(&lesson.title)
            ),
            None => format!(
                "(no lesson: none of {} has a model of kind '{name}'; zeta --lessons DIR reads another folder)",
                lessons_source(dir)
            ),
        };
        let _ = writeln!(text, "{name:<width$}  {lesson}");
    }
    text
}

/// `[{name, lesson, title}]`, lesson and title null for an example without a lesson.
fn list_json(lessons: &[Lesson]) -> Value {
    let examples: Vec<Value> = Example::ALL
        .into_iter()
        .map(|example| {
            let lesson = lesson_of(lessons, example);
            json!({
                "name": example.name(),
                "lesson": lesson.map(|l| l.id.as_str()),
                "title": lesson.map(|l| l.title.as_str()),
            })
        })
        .collect();
    Value::Array(examples)
}

fn json_text(value: &Value) -> Result<String, CliError> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|error| CliError::failure(error.to_string()))?;
    Ok(text + "\n")
}

/// One quantity of the equivalent system: `m_eq = m·l² = 0.5 kg·m²`.
struct Mapped {
    /// `m`, `c`, `k`, `x0`, `v0`.
    key: &'static str,
    /// `m_eq`, …
    name: &'static str,
    /// As the lesson writes it (`m*l^2`).
    expression: String,
    /// As shown (`m·l²`).
    symbolic: String,
    value: f64,
    /// `None` when the lesson gives none.
    unit: Option<String>,
}

/// One derived value of the equivalent system.
struct DerivedValue {
    /// The JSON key, as `zeta solve --json` names it.
    key: &'static str,
    symbol: &'static str,
    /// `None` where it does not exist here (ωd when the motion does not oscillate).
    value: Option<f64>,
    /// `None` when the lesson does not give the unit it depends on.
    unit: Option<String>,
    meaning: &'static str,
    /// Why there is no value.
    absent: &'static str,
}

/// One example's setting, ready to show.
struct Report<'a> {
    example: Example,
    lesson: &'a Lesson,
    setting: &'a Setting,
    texts: &'a [String],
    sets: &'a [String],
}

impl Report<'_> {
    fn mapped(&self) -> Vec<Mapped> {
        let Some(equivalent) = self.lesson.inputs.equivalent() else {
            return Vec::new();
        };
        let named = self.setting.params().named();
        equivalent
            .exprs()
            .zip(equivalent.units())
            .zip(named)
            .map(|(((name, expr), unit), (key, value))| Mapped {
                key,
                name,
                expression: expr.source().trim().to_string(),
                symbolic: pretty::write(expr, Style::Symbolic)
                    .unwrap_or_else(|| expr.source().trim().to_string()),
                value,
                unit: unit.map(str::to_string),
            })
            .collect()
    }

    /// The unit of the equivalent quantity `m_eq` … `v0_eq`, if given.
    fn unit_of(&self, quantity: &str) -> Option<String> {
        let equivalent = self.lesson.inputs.equivalent()?;
        let index = EQUIVALENT.iter().position(|info| info.name == quantity)?;
        equivalent.units()[index].map(str::to_string)
    }

    fn derived(&self) -> Vec<DerivedValue> {
        let physics = self.setting.physics();
        let (d, f) = (physics.derived(), physics.figures());
        let row = |key, symbol, value, unit: Option<&str>, meaning, absent| DerivedValue {
            key,
            symbol,
            value,
            unit: unit.map(str::to_string),
            meaning,
            absent,
        };
        let no_oscillation = "none: the motion does not oscillate";
        let damper = self.lesson.inputs.critical_damper(self.setting);
        let mut rows = vec![
            row(
                "omega_n",
                "ωn",
                Some(d.omega_n),
                Some("rad/s"),
                "natural frequency √(k_eq/m_eq)",
                "",
            ),
            row(
                "zeta",
                "ζ",
                Some(d.zeta),
                Some(""),
                "damping ratio c_eq/c_cr",
                "",
            ),
            row(
                "c_cr",
                "c_cr",
                Some(d.c_cr),
                self.unit_of("c_eq").as_deref(),
                "critical damping 2√(k_eq·m_eq), in the unit of c_eq",
                "",
            ),
            row(
                "c_cr_damper",
                "c_cr",
                damper.map(|(c_cr, _)| c_cr),
                damper.map(|(_, unit)| unit),
                "the damper's c for ζ = 1: c_cr in the unit of c",
                "",
            ),
            row(
                "decay_rate",
                "ζωn",
                Some(d.decay_rate),
                Some("1/s"),
                "decay rate c_eq/(2·m_eq)",
                "",
            ),
            row(
                "omega_d",
                "ωd",
                d.omega_d,
                Some("rad/s"),
                "damped natural frequency ωn√(1 − ζ²)",
                no_oscillation,
            ),
            row(
                "damped_period",
                "Td",
                f.damped_period,
                Some("s"),
                "damped period 2π/ωd",
                no_oscillation,
            ),
            row(
                "settling_time",
                "ts",
                f.settling_time,
                Some("s"),
                "2 % settling time: after it |x| stays within 2 % of its peak",
                "never: the motion does not decay",
            ),
        ];
        if damper.is_none() {
            rows.retain(|row| row.key != "c_cr_damper");
        }
        rows
    }

    fn text(&self) -> String {
        let mut out = format!(
            "{}, from the lesson '{}': {}\n",
            self.example.name(),
            for_one_line(&self.lesson.id),
            for_one_line(&self.lesson.title)
        );
        let _ = match self.sets {
            [] => writeln!(out, "at the lesson's starting parameters"),
            sets => writeln!(out, "with {}", for_one_line(&sets.join(", "))),
        };
        self.parameters_text(&mut out);
        let unknown_units = self.equivalent_text(&mut out);
        self.derived_text(&mut out);
        self.goals_text(&mut out);
        if unknown_units {
            out.push_str(
                "\nThe lesson gives no unit for some quantities of the equivalent system: they are in\nthe units of the model's coordinate (its [model.equivalent] units would name them).\n",
            );
        }
        out
    }

    fn parameters_text(&self, out: &mut String) {
        out.push_str("\nmodel parameters\n");
        let rows: Vec<[String; 3]> = self
            .lesson
            .inputs
            .parameters()
            .iter()
            .zip(self.setting.values())
            .map(|(spec, &(_, value))| {
                [
                    display_name(&spec.name),
                    format!("= {}", quantity(value, &spec.unit)),
                    spec.meaning.clone(),
                ]
            })
            .collect();
        table(out, &rows);
    }

    /// Writes the mapping; whether a unit was missing.
    fn equivalent_text(&self, out: &mut String) -> bool {
        out.push_str(
            "\nequivalent system: m_eq·ẍ + c_eq·ẋ + k_eq·x = 0, x(0) = x0_eq, ẋ(0) = v0_eq\n",
        );
        let mapped = self.mapped();
        let rows: Vec<[String; 3]> = mapped
            .iter()
            .map(|q| {
                [
                    q.name.to_string(),
                    format!("= {}", q.symbolic),
                    format!("= {}", quantity(q.value, q.unit.as_deref().unwrap_or(""))),
                ]
            })
            .collect();
        table(out, &rows);
        mapped.iter().any(|q| q.unit.is_none())
    }

    fn derived_text(&self, out: &mut String) {
        out.push_str("\nderived (of the equivalent system)\n");
        let mut rows: Vec<[String; 3]> = self
            .derived()
            .iter()
            .map(|d| {
                let unit = d.unit.as_deref().unwrap_or("");
                let value = match d.value {
                    Some(value) if d.key == "zeta" => damping_ratio(value),
                    Some(value) => quantity(value, unit),
                    None => d.absent.to_string(),
                };
                [
                    d.symbol.to_string(),
                    format!("= {value}"),
                    d.meaning.to_string(),
                ]
            })
            .collect();
        let physics = self.setting.physics();
        rows.push([
            "λ1,2".to_string(),
            format!("= {} 1/s", root_pair(physics.derived())),
            "roots of m_eq·λ² + c_eq·λ + k_eq = 0".to_string(),
        ]);
        table(out, &rows);
        let regime = physics.regime();
        let _ = writeln!(out, "  regime: {regime} ({})", regime_meaning(regime));
    }

    fn goals_text(&self, out: &mut String) {
        let goals = self.setting.goals();
        if goals.is_empty() {
            out.push_str("\ngoals: the lesson defines none\n");
            return;
        }
        out.push_str("\ngoals (solved at these parameters)\n");
        let rows: Vec<[String; 3]> = self
            .lesson
            .inputs
            .goals()
            .iter()
            .zip(goals)
            .map(|(goal, solved)| {
                let (value, meaning) = match &solved.value {
                    Ok(value) => (
                        format!("= {}", quantity(*value, &solved.unit)),
                        format!(
                            "{} ({}, solved for {})",
                            solved.description,
                            symbolic_equation(&goal.equation),
                            display_name(&goal.unknown)
                        ),
                    ),
                    Err(error) => ("has no value:".to_string(), error.to_string()),
                };
                [display_name(&solved.name), value, meaning]
            })
            .collect();
        table(out, &rows);
    }

    fn json(&self) -> Value {
        let parameters: Vec<Value> = self
            .lesson
            .inputs
            .parameters()
            .iter()
            .zip(self.setting.values())
            .zip(self.texts)
            .map(|((spec, &(_, value)), text)| {
                json!({
                    "name": spec.name,
                    "value": value,
                    "unit": spec.unit,
                    "meaning": spec.meaning,
                    "text": text,
                })
            })
            .collect();
        let equivalent: Map<String, Value> = self
            .mapped()
            .into_iter()
            .map(|q| {
                let entry = json!({
                    "name": q.name,
                    "expression": q.expression,
                    "symbolic": q.symbolic,
                    "value": q.value,
                    "unit": q.unit,
                });
                (q.key.to_string(), entry)
            })
            .collect();
        let mut derived = Map::new();
        let mut units = Map::new();
        for d in self.derived() {
            derived.insert(d.key.to_string(), json!(d.value));
            units.insert(d.key.to_string(), json!(d.unit));
        }
        let physics = self.setting.physics();
        let roots: Vec<Value> = physics
            .derived()
            .roots
            .iter()
            .map(|r| json!({"re": r.re, "im": r.im}))
            .collect();
        derived.insert("regime".to_string(), json!(physics.regime().name()));
        derived.insert("roots".to_string(), Value::Array(roots));
        units.insert("roots".to_string(), json!("1/s"));
        derived.insert("units".to_string(), Value::Object(units));
        let goals: Vec<Value> = self
            .lesson
            .inputs
            .goals()
            .iter()
            .zip(self.setting.goals())
            .map(|(goal, solved)| {
                let mut entry = json!({
                    "name": solved.name,
                    "description": solved.description,
                    "unknown": goal.unknown,
                    "equation": goal.equation.trim(),
                    "value": solved.value.as_ref().ok(),
                    "unit": solved.unit,
                });
                if let (Err(error), Value::Object(fields)) = (&solved.value, &mut entry) {
                    fields.insert("error".to_string(), json!(error.to_string()));
                }
                entry
            })
            .collect();
        json!({
            "example": self.example.name(),
            "lesson": {"id": self.lesson.id, "title": self.lesson.title},
            "parameters": parameters,
            "equivalent": equivalent,
            "derived": derived,
            "goals": goals,
        })
    }
}

/// `lhs = rhs` as shown to the student (`zeta = 1` → `ζ = 1`); as written
/// if a side cannot be shown.
fn symbolic_equation(equation: &str) -> String {
    let shown = split_equation(equation).ok().and_then(|(lhs, rhs, _)| {
        let side = |expr| pretty::write(expr, Style::Symbolic);
        Some(format!("{} = {}", side(&lhs)?, side(&rhs)?))
    });
    shown.unwrap_or_else(|| equation.trim().to_string())
}

/// Rows of three columns, the first two padded to their widest cell; each
/// cell on one line as [`for_one_line`] shows it (names, units and
/// meanings come from a lesson file).
fn table(out: &mut String, rows: &[[String; 3]]) {
    let rows: Vec<[String; 3]> = rows
        .iter()
        .map(|row| row.clone().map(|cell| for_one_line(&cell).into_owned()))
        .collect();
    let width = |column: usize| {
        rows.iter()
            .map(|row| row[column].width())
            .max()
            .unwrap_or(0)
    };
    let (first, second) = (width(0), width(1));
    for [a, b, c] in &rows {
        let line = format!(
            "  {a}{}  {b}{}  {c}",
            " ".repeat(first - a.width()),
            " ".repeat(second - b.width())
        );
        let _ = writeln!(out, "{}", line.trim_end());
    }
}
