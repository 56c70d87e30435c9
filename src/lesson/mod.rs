//! Lessons as data: `lessons/*.toml` files (format in
//! `docs/lesson-format.md`, schema in [`schema`]) read into [`Lesson`]s whose
//! formulas, checks and exercises follow the current parameters live.
//!
//! - [`loader`]: the lessons embedded in the binary, or a teacher's folder;
//!   every problem reported as `file:line:column: message`.
//! - [`validate`]: what makes a lesson file correct, checked all at once.
//! - [`scope`]: the names an expression can use ([`scope::VARIABLES`],
//!   [`scope::FUNCTIONS`]), computed by the physics layer.
//! - [`formula`]: one formula shown three ways (symbolic, substituted, value).
//! - [`checks`], [`exercise`], [`preset`]: the rest of a step.
//!
//! Nothing here knows about the terminal: every result is plain text.
//!
//! ```
//! use zeta::lesson::{PhysicsScope, loader};
//!
//! let lessons = loader::load_embedded().expect("the shipped lessons are valid");
//! let step = &lessons[0].steps[0];
//! let physics = PhysicsScope::new(&lessons[0].params).unwrap();
//! let shown = step.render(&physics);
//! assert_eq!(shown.len(), step.formulas.len());
//! for formula in &shown {
//!     println!("{}  {:?}", formula.symbolic, formula.value);
//! }
//! ```

pub mod checks;
pub mod exercise;
pub mod formula;
pub mod loader;
mod names;
pub mod preset;
pub mod pretty;
pub mod schema;
pub mod scope;
pub mod source;
pub mod validate;

pub use checks::CheckResult;
pub use exercise::{Attempt, Exercise, Grade};
pub use formula::{Formula, RenderedFormula};
pub use names::display_name;
pub use preset::{ParamValues, Preset};
pub use schema::{CheckKind, PlotKind};
pub use scope::{EvalError, PhysicsScope, StepScope};
pub use source::{Location, Problem, Source};

use crate::physics::Params;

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
    /// The starting parameters.
    pub params: Params,
    /// At least one.
    pub steps: Vec<Step>,
    /// The file it was read from (a [`Source::name`]).
    pub file: String,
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
    pub plot: PlotKind,
    pub presets: Vec<Preset>,
    pub exercise: Option<Exercise>,
}

impl Step {
    /// The formulas rendered at `physics`, in order.
    pub fn render(&self, physics: &PhysicsScope) -> Vec<RenderedFormula> {
        formula::render_all(&self.formulas, physics)
    }

    /// The step's checks evaluated at `physics`.
    pub fn run_checks(&self, physics: &PhysicsScope) -> Vec<CheckResult> {
        self.checks
            .iter()
            .map(|&kind| checks::run(kind, physics))
            .collect()
    }

    /// The names the exercise sees: the physics names and the step's formulas.
    pub fn scope<'a>(&self, physics: &'a PhysicsScope) -> StepScope<'a> {
        formula::run(&self.formulas, physics, |_, _, _| {})
    }
}
