//! Lessons as data: `lessons/*.toml` files (format in
//! `docs/lesson-format.md`, schema in [`schema`]) read into [`Lesson`]s whose
//! formulas, checks, targets and exercises follow the current parameters live.
//!
//! - [`loader`]: the lessons embedded in the binary, or a teacher's folder;
//!   every problem reported as `file:line:column: message`.
//! - [`validate`]: what makes a lesson file correct, checked all at once.
//! - [`parameters`]: the parameters the student edits ([`Inputs`]): m, c,
//!   k, x0, v0 in a theory lesson, a model's in an example lesson, mapped to
//!   the equivalent system; [`Inputs::resolve`] gives a [`Setting`].
//! - [`setting`]: one resolved setting and the names it binds (the model's,
//!   the equivalent system's, the physics names, the goals').
//! - [`goal`]: design goals solved by Brent's method.
//! - [`simulation`]: the worked examples' simulations as lesson functions
//!   (`theta_nl(t)`, `y_sim(t)`, …), known only in a lesson of their kind.
//! - [`scope`]: the names an expression can use ([`scope::VARIABLES`],
//!   [`scope::FUNCTIONS`], [`scope::EQUIVALENT`]); [`physics_scope`] gives
//!   the physics names their values, [`step_scope`] adds a step's formulas;
//!   [`eval_error`] says why an expression has none.
//! - [`solved`]: a goal's value at one setting, or why it has none.
//!
//! The files import each other in one direction only (a test in
//! `tests/code_shape.rs` keeps it so): scope and eval_error →
//! physics_scope → simulation → setting (with solved) → step_scope → goal
//! → parameters → preset; the step's parts (formula, checks, target,
//! time_plot, exercise, assumption) use the scopes; validate and loader
//! build a [`Lesson`] from all of them.
//! - [`formula`]: one formula shown three ways (symbolic, substituted, value).
//! - [`checks`], [`target`], [`time_plot`], [`exercise`], [`preset`]: the rest of a step;
//!   [`exercise`] grades by what the question gives, with [`slips`] for the usual mistakes.
//!
//! Nothing here knows about the terminal: every result is plain text.
//!
//! ```
//! use zeta_core::lesson::loader;
//!
//! let lessons = loader::load_embedded().expect("the shipped lessons are valid");
//! let lesson = &lessons[0];
//! let step = &lesson.steps[0];
//! let shown = step.render(&lesson.start);
//! assert_eq!(shown.len(), step.formulas.len());
//! for formula in &shown {
//!     println!("{}  {:?}", formula.symbolic, formula.value);
//! }
//! let texts = lesson.inputs.start_texts();
//! let setting = lesson.inputs.resolve(&texts).unwrap();
//! assert_eq!(setting, lesson.start);
//! ```

pub mod assumption;
pub mod checks;
pub mod eval_error;
pub mod exercise;
pub mod formula;
pub mod giveaway;
mod given;
pub mod goal;
pub mod loader;
pub mod measured;
pub mod mystery;
mod names;
pub mod parameters;
pub mod physics_scope;
pub mod preset;
pub mod pretty;
pub mod record;
mod sample;
pub mod schema;
pub mod scope;
pub mod setting;
pub mod simulation;
pub mod slips;
pub mod solved;
pub mod source;
pub mod start;
pub mod step_scope;
pub mod target;
pub mod template;
pub mod time_plot;
mod units;
pub mod validate;
pub mod vary;
pub mod written;

use std::sync::Arc;

use crate::expr::Expr;

pub use assumption::Assumption;
pub use checks::CheckResult;
pub use eval_error::EvalError;
pub use exercise::{Attempt, Exercise, Grade, Mistake};
pub use formula::{Formula, RenderedFormula};
pub use goal::Goal;
pub use measured::MeasuredRecord;
pub use names::display_name;
pub use parameters::{Equivalent, Inputs, ParameterSpec};
pub use physics_scope::PhysicsScope;
pub use preset::Preset;
pub use schema::{CheckKind, PlotKind};
pub use setting::{Setting, SettingError};
pub use solved::{GoalError, Solved};
pub use source::{Location, Problem, Source};
pub use step_scope::StepScope;
pub use target::{Bound, Target, TargetResult};
pub use time_plot::{PlotOption, PlotOptions, TimePlot};
pub use vary::Vary;
pub use written::{StartError, Written};

/// A lesson, checked and ready to show.
#[derive(Debug, Clone, PartialEq)]
pub struct Lesson {
    /// Unique and stable: progress is kept by it.
    pub id: String,
    pub title: String,
    /// Lessons are listed by `order`, then `id`.
    pub order: i64,
    /// One sentence for the lesson list.
    pub summary: String,
    /// The parameters the student edits (m, c, k, x0, v0, or a model's)
    /// and how they become the equivalent system.
    pub inputs: Inputs,
    /// The setting of the starting texts (valid: it was checked when the
    /// lesson was loaded).
    pub start: Setting,
    /// At least one.
    pub steps: Vec<Step>,
    /// The file it was read from (a [`Source::name`]).
    pub file: String,
    /// The measured record the `record` plot shows, if the lesson names one.
    pub record: Option<Arc<MeasuredRecord>>,
    /// How each student's values are drawn (`[vary]`), if they vary.
    pub vary: Option<Vary>,
    /// Whether the starting values are a student's own (drawn), not the
    /// lesson's as written: its texts say so where they quote the lesson's.
    pub drawn: bool,
    /// The texts as written, to be shown again at other starting values.
    pub written: Arc<Written>,
}

impl Lesson {
    /// The plots the student can cycle through: the record alone when the
    /// lesson has one (its theory plots would draw a system the student did
    /// not measure), else the theory plots, then the simulation and
    /// animation when the model names a kind.
    pub fn plots(&self) -> Vec<PlotKind> {
        match self.record {
            Some(_) => vec![PlotKind::Record],
            None => self.inputs.plots(),
        }
    }

    /// The first step (index) that speaks of `name`: in its prose, a
    /// formula, a target, a plot option, a preset or its exercise's answer.
    /// A goal appears in the readouts from there on.
    pub fn introduces(&self, name: &str) -> Option<usize> {
        self.steps.iter().position(|step| step.mentions(name))
    }
}

/// One step of a lesson.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    pub title: String,
    /// Prose: blank lines separate paragraphs, `- ` starts a bullet.
    pub text: String,
    pub formulas: Vec<Formula>,
    /// Prose after the formulas.
    pub after: String,
    pub checks: Vec<CheckKind>,
    pub targets: Vec<Target>,
    pub plot: PlotKind,
    pub plot_options: PlotOptions,
    pub presets: Vec<Preset>,
    pub exercise: Option<Exercise>,
    /// What the prose assumes of the live parameters.
    pub assumes: Option<Assumption>,
}

impl Step {
    /// Whether the step speaks of `name` (see [`Lesson::introduces`]).
    pub fn mentions(&self, name: &str) -> bool {
        let in_expr = |expr: &Expr| expr.variables().iter().any(|v| v == name);
        let in_prose = |text: &str| {
            text.match_indices(name).any(|(at, _)| {
                let word = |c: char| c.is_alphanumeric() || c == '_';
                let before = text[..at].chars().next_back();
                let after = text[at + name.len()..].chars().next();
                !before.is_some_and(word) && !after.is_some_and(word)
            })
        };
        in_prose(&self.text)
            || in_prose(&self.after)
            || self.formulas.iter().any(|f| {
                f.name() == Some(name) || in_expr(f.expr()) || f.plus_minus().is_some_and(in_expr)
            })
            || self
                .targets
                .iter()
                .any(|t| in_expr(&t.expr) || in_expr(&t.limit))
            || self.plot_options.options().iter().any(|(_, e)| in_expr(e))
            || self
                .presets
                .iter()
                .any(|p| p.uses().iter().any(|u| u == name))
            || self.exercise.as_ref().is_some_and(|e| in_expr(&e.answer))
    }

    /// The formulas rendered in `setting`, in order.
    pub fn render(&self, setting: &Setting) -> Vec<RenderedFormula> {
        formula::render_all(&self.formulas, setting)
    }

    /// The step's checks evaluated on the equivalent system of `setting`.
    pub fn run_checks(&self, setting: &Setting) -> Vec<CheckResult> {
        self.checks
            .iter()
            .map(|&kind| checks::run(kind, setting))
            .collect()
    }

    /// The names the exercise, targets and plot options see: those of
    /// `setting` and the step's formulas.
    pub fn scope<'a>(&self, setting: &'a Setting) -> StepScope<'a> {
        formula::run(&self.formulas, setting, |_, _, _| {})
    }

    /// The step's targets evaluated in `setting`, in order.
    pub fn targets(&self, setting: &Setting) -> Vec<TargetResult> {
        let scope = self.scope(setting);
        self.targets.iter().map(|t| t.evaluate(&scope)).collect()
    }

    /// `None` when the step's assumption holds in `setting` (or it has
    /// none); else the assumption and the live value that breaks it:
    /// (`ζ = 1 (critically damped)`, `ζ = 1.100`).
    pub fn broken_assumption(&self, setting: &Setting) -> Option<(String, String)> {
        let assumption = self.assumes.as_ref()?;
        let yours = assumption.broken(&self.scope(setting))?;
        Some((assumption.describe(), yours))
    }

    /// For a step whose assumption `setting` breaks: the first preset
    /// (numbered from 1) that, applied to `setting`, makes it hold; `None`
    /// when none does (a preset that sets only v0 cannot restore ζ).
    pub fn restoring_preset(&self, inputs: &Inputs, setting: &Setting) -> Option<(usize, &Preset)> {
        self.presets
            .iter()
            .enumerate()
            .find(|(_, preset)| {
                preset
                    .apply(inputs, setting)
                    .is_ok_and(|restored| self.broken_assumption(&restored).is_none())
            })
            .map(|(index, preset)| (index + 1, preset))
    }

    /// The step's options for its time plots, evaluated in `setting`.
    /// The step's formulas are evaluated only when an option uses a name
    /// they define (a probe of the nonlinear model integrates it).
    pub fn time_plot(&self, setting: &Setting) -> TimePlot {
        let options = self.plot_options.options();
        let uses_formulas = options.iter().any(|(_, expr)| {
            expr.variables()
                .iter()
                .any(|name| self.formulas.iter().any(|f| f.defines() == Some(name)))
        });
        if uses_formulas {
            self.plot_options.evaluate(&self.scope(setting))
        } else {
            self.plot_options.evaluate(&StepScope::new(setting))
        }
    }
}
