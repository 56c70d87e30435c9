//! What makes a lesson file correct, checked all at once: a file is turned
//! into a [`Lesson`] while every problem is collected, each at
//! `file:line:column`.
//!
//! Beyond what the TOML schema enforces (syntax, known fields, known plot
//! and check names, types), a lesson must have:
//!
//! - `format_version` = [`FORMAT_VERSION`], an `id` of lowercase letters,
//!   digits and `-` (unique across files: [`duplicate_ids`]), a title, at
//!   least one step and at least one exercise;
//! - either `[params]` or `[model]`, not both; a model as [`model`] checks it;
//! - starting parameters and presets that give a valid system (m > 0, k > 0,
//!   for the equivalent system of a model too), presets that set only the
//!   lesson's parameters, and goals that are solved at the starting values;
//! - formulas of the form `name = expression` or `expression`, targets with
//!   exactly one of `at_most` and `at_least`, an exercise with a positive
//!   tolerance and at most [`MAX_HINTS`] hints, the `simulation` and
//!   `animation` plots only with a `model.kind`;
//! - every expression evaluating at the lesson's starting parameters, and
//!   every check passing there. Authors pick starting parameters where their
//!   formulas are defined;
//! - with each preset of a step applied, the step's expressions evaluating
//!   or being "undefined here" (a quantity that does not exist in that
//!   regime, such as ωd when the motion does not oscillate: the student is
//!   shown why). Any other error at a preset is a problem.
//!
//! Three passes, a file each: [`build`] turns the file's fields into a
//! [`Lesson`] (with [`model`] for a `[model]`), [`evaluate`] runs each
//! step that compiled at the starting parameters and its presets (and
//! refuses a named mistake too near its answer), and, for a lesson without
//! problems at [`Depth::Full`], [`leaks`] looks for texts that give an
//! answer away. This file holds what they share: the [`Checker`] that
//! collects problems and the spans that say where each expression was
//! written.

mod build;
mod evaluate;
mod leaks;
mod model;
mod vary;

use std::ops::Range;

use toml::Spanned;

use super::Lesson;
use super::parameters::Inputs;
use super::schema::{FORMAT_VERSION, LessonFile};
use super::source::{Location, Problem, Source};

/// One file checked: the lesson if it has no problems, and its id.
#[derive(Debug, Clone)]
pub struct Compiled {
    pub lesson: Option<Lesson>,
    pub file: String,
    pub id: String,
    pub id_location: Location,
    pub problems: Vec<Problem>,
}

/// A problem if `version` is not [`FORMAT_VERSION`].
pub fn check_version(source: &Source, version: &Spanned<i64>) -> Option<Problem> {
    let found = *version.get_ref();
    (found != i64::from(FORMAT_VERSION)).then(|| {
        source.problem_at(
            version.span().start,
            format!(
                "format_version {found} is not supported: this zeta reads format_version {FORMAT_VERSION}"
            ),
        )
    })
}

/// The problems of ids used by more than one file, at each later use.
pub fn duplicate_ids(compiled: &[Compiled]) -> Vec<Problem> {
    let mut problems = Vec::new();
    for (i, later) in compiled.iter().enumerate() {
        if let Some(first) = compiled[..i].iter().find(|c| c.id == later.id) {
            problems.push(Problem {
                file: later.file.clone(),
                location: Some(later.id_location),
                message: format!(
                    "duplicate id '{}': {}:{} uses it too",
                    later.id, first.file, first.id_location
                ),
            });
        }
    }
    problems
}

/// Checks `file`, read from `source`, and builds its lesson.
pub fn compile(source: &Source, file: &LessonFile, depth: Depth) -> Compiled {
    let mut checker = Checker {
        source,
        problems: Vec::new(),
        depth,
        not_finite: Vec::new(),
        exercise_ids: Vec::new(),
    };
    let lesson = checker.lesson(file);
    let problems = checker.problems;
    Compiled {
        lesson: lesson.filter(|_| problems.is_empty()),
        file: source.name.clone(),
        id: file.id.get_ref().clone(),
        id_location: source.location(file.id.span().start),
        problems,
    }
}

/// Where the values of a lesson's parameters (or a preset's) were written,
/// by the name a [`SettingError`](super::SettingError) gives, and where to report the rest.
struct ValueSpans {
    named: Vec<(String, Range<usize>)>,
    /// Where problems that belong to no value are reported.
    fallback: usize,
}

impl ValueSpans {
    fn of(&self, name: &str) -> Option<&Range<usize>> {
        self.named
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, span)| span)
    }
}

/// Where a goal's equation and bracket were written.
struct GoalSpans {
    equation: Range<usize>,
    bracket: Range<usize>,
}

/// A lesson's parameters, checked, and where they were written.
struct CheckedInputs {
    inputs: Inputs,
    values: ValueSpans,
    goals: Vec<GoalSpans>,
}

/// Where the expressions of one step were written, in the order
/// [`Checker::evaluate`] evaluates them.
struct StepSpans {
    /// Of `expr` and `plus_minus`, for each formula.
    formulas: Vec<(Range<usize>, Option<Range<usize>>)>,
    answer: Option<Range<usize>>,
    /// Of each mistake's answer (value exercises only evaluate them here).
    mistakes: Vec<Range<usize>>,
    targets: Vec<TargetSpans>,
    options: Vec<Range<usize>>,
    checks: Vec<Range<usize>>,
    assumes: Option<Range<usize>>,
}

/// Where a target's expression and limit were written.
struct TargetSpans {
    expr: Range<usize>,
    limit: Range<usize>,
}

struct Checker<'a> {
    source: &'a Source,
    problems: Vec<Problem>,
    depth: Depth,
    /// Where values that are not finite numbers start: reported once as
    /// such, not again when they fail to resolve.
    not_finite: Vec<usize>,
    /// The exercise ids of the lesson so far, with where each was written.
    exercise_ids: Vec<(String, usize)>,
}

/// How much of a lesson is evaluated while it is checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Depth {
    /// Everything, at the starting parameters and with every preset
    /// applied: what `zeta check-lessons` and the tests do.
    Full,
    /// Everything at the starting parameters only: what opening the
    /// workbook needs (a preset that fails says why when it is applied).
    /// Evaluating every preset of the worked examples re-solves their
    /// design goals, which would slow every start-up.
    AtStart,
}

impl Checker<'_> {
    fn at(&mut self, offset: usize, message: impl Into<String>) {
        self.problems.push(self.source.problem_at(offset, message));
    }

    /// A problem at character `column` of the value of the string at `span`.
    fn in_string(
        &mut self,
        span: &Range<usize>,
        column: Option<usize>,
        message: impl Into<String>,
    ) {
        let location = self.source.string_location(span.clone(), column);
        self.problems
            .push(self.source.problem(Some(location), message));
    }
}

/// Lowercase ASCII letters, digits and `-`, not empty.
fn is_valid_id(id: &str) -> bool {
    !id.is_empty()
        && id
            .chars()
            .all(|c| c.is_ascii_lowercase() || c == '-' || c.is_ascii_digit())
}
