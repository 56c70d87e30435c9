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
//! - starting parameters and presets that give a valid system (m > 0, k > 0);
//! - formulas of the form `name = expression` or `expression`, an exercise
//!   with a positive tolerance and at most [`MAX_HINTS`] hints;
//! - every expression evaluating at the lesson's starting parameters, and
//!   every check passing there. Authors pick starting parameters where their
//!   formulas are defined;
//! - with each preset of a step applied, the step's expressions evaluating
//!   or being "undefined here" (a quantity that does not exist in that
//!   regime, such as ωd when the motion does not oscillate: the student is
//!   shown why). Any other error at a preset is a problem.

use std::ops::Range;

use toml::Spanned;

use crate::expr::{DefinitionErrorKind, Expr};
use crate::inputs::InputError;
use crate::physics::Params;

use super::exercise::Exercise;
use super::formula::{self, Formula, Part};
use super::preset::{ParamValues, Preset};
use super::schema::{self, DEFAULT_TOLERANCE, FORMAT_VERSION, LessonFile, MAX_HINTS, Value};
use super::scope::{Cause, EvalError, PhysicsScope};
use super::source::{Location, Problem, Source};
use super::{Lesson, Step, checks};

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
pub fn compile(source: &Source, file: &LessonFile) -> Compiled {
    let mut checker = Checker {
        source,
        problems: Vec::new(),
    };
    let lesson = checker.lesson(file);
    let problems = checker.problems;
    Compiled {
        lesson: problems.is_empty().then_some(lesson),
        file: source.name.clone(),
        id: file.id.get_ref().clone(),
        id_location: source.location(file.id.span().start),
        problems,
    }
}

/// Where the expressions of one step were written.
struct StepSpans {
    /// Of `expr` and `plus_minus`, for each formula.
    formulas: Vec<(Range<usize>, Option<Range<usize>>)>,
    answer: Option<Range<usize>>,
    checks: Vec<Range<usize>>,
}

/// What failed when a step was evaluated at the starting parameters.
#[derive(Default)]
struct Failures {
    formulas: Vec<bool>,
    answer: bool,
}

/// The parameters a step is evaluated at.
enum At<'a> {
    Start,
    Preset {
        name: &'a str,
        failed_at_start: &'a Failures,
    },
}

struct Checker<'a> {
    source: &'a Source,
    problems: Vec<Problem>,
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

    fn lesson(&mut self, file: &LessonFile) -> Lesson {
        if let Some(problem) = check_version(self.source, &file.format_version) {
            self.problems.push(problem);
        }
        let id = file.id.get_ref();
        if !is_valid_id(id) {
            self.at(
                file.id.span().start,
                format!("id '{id}' must be lowercase letters, digits and '-'"),
            );
        }
        if file.title.trim().is_empty() {
            self.at(file.id.span().start, "the lesson has no title");
        }
        let given = file.params.given();
        let values = self.param_values(&given);
        let params = self
            .apply(
                &values,
                &given,
                &Params::REFERENCE,
                file.id.span().start,
                "",
            )
            .unwrap_or(Params::REFERENCE);
        let steps_span = file.steps.span();
        if file.steps.get_ref().is_empty() {
            self.at(steps_span.start, "a lesson needs at least one step");
        }
        let steps: Vec<Step> = file
            .steps
            .get_ref()
            .iter()
            .map(|step| self.step(step, &params))
            .collect();
        if !steps.is_empty() && steps.iter().all(|s| s.exercise.is_none()) {
            self.at(
                file.id.span().start,
                format!("lesson '{id}' has no exercise: give at least one step a [steps.exercise]"),
            );
        }
        Lesson {
            id: id.clone(),
            title: file.title.clone(),
            order: file.order,
            summary: file.summary.clone(),
            params,
            steps,
            file: self.source.name.clone(),
        }
    }

    /// The texts of `given`; a number that is not finite is a problem.
    fn param_values(&mut self, given: &[(&'static str, &Spanned<Value>)]) -> ParamValues {
        let values = given
            .iter()
            .map(|&(name, value)| (name, self.value_text(value, name)))
            .collect();
        ParamValues::new(values)
    }

    fn value_text(&mut self, value: &Spanned<Value>, what: &str) -> String {
        if let Value::Number(x) = value.get_ref()
            && !x.is_finite()
        {
            self.at(
                value.span().start,
                format!("{what} must be a finite number"),
            );
        }
        value.get_ref().text()
    }

    /// `values` applied to `base`, or a problem at the value at fault
    /// (prefixed by `context`).
    fn apply(
        &mut self,
        values: &ParamValues,
        given: &[(&'static str, &Spanned<Value>)],
        base: &Params,
        fallback: usize,
        context: &str,
    ) -> Option<Params> {
        let error = match values.apply(base) {
            Ok(params) => return Some(params),
            Err(error) => error,
        };
        let (message, column) = match &error {
            InputError::Expression(e) => match e.kind() {
                DefinitionErrorKind::Invalid(expr) => {
                    (format!("{}: {}", e.name(), expr.kind()), e.position())
                }
                _ => (e.to_string(), e.position()),
            },
            InputError::Physics(e) => (e.to_string(), None),
        };
        let message = format!("{context}{message}");
        match given.iter().find(|(name, _)| *name == error.name()) {
            Some((_, value)) => self.in_string(&value.span(), column, message),
            None => self.at(fallback, message),
        }
        None
    }

    fn step(&mut self, spanned: &Spanned<schema::Step>, start: &Params) -> Step {
        let step = spanned.get_ref();
        let header = spanned.span().start;
        if step.title.trim().is_empty() {
            self.at(header, "the step has no title");
        }
        let mut complete = true;
        let mut formulas = Vec::new();
        let mut spans = StepSpans {
            formulas: Vec::new(),
            answer: None,
            checks: step.checks.iter().map(Spanned::span).collect(),
        };
        for f in &step.formulas {
            let plus_minus = f.plus_minus.as_ref().map(|t| t.get_ref().as_str());
            match Formula::parse(f.expr.get_ref(), plus_minus) {
                Ok(mut formula) => {
                    formula.imaginary = f.imaginary;
                    formula.unit = f.unit.clone();
                    formula.note = f.note.clone();
                    formulas.push(formula);
                    spans
                        .formulas
                        .push((f.expr.span(), f.plus_minus.as_ref().map(Spanned::span)));
                }
                Err(e) => {
                    complete = false;
                    let span = match (e.part, &f.plus_minus) {
                        (Part::PlusMinus, Some(term)) => term.span(),
                        _ => f.expr.span(),
                    };
                    self.in_string(&span, e.error.position(), e.error.message());
                }
            }
            if f.imaginary && f.plus_minus.is_none() {
                self.at(
                    f.expr.span().start,
                    "imaginary = true needs a plus_minus term",
                );
            }
        }
        let presets = self.presets(step, start);
        let exercise = step.exercise.as_ref().and_then(|e| {
            spans.answer = Some(e.get_ref().answer.span());
            let exercise = self.exercise(e);
            complete &= exercise.is_some();
            exercise
        });
        let compiled = Step {
            title: step.title.clone(),
            text: step.text.clone(),
            formulas,
            after: step.after.clone(),
            checks: step.checks.iter().map(|c| *c.get_ref()).collect(),
            plot: step.plot,
            presets,
            exercise,
        };
        if complete {
            self.evaluate_everywhere(&compiled, &spans, start);
        }
        compiled
    }

    fn presets(&mut self, step: &schema::Step, start: &Params) -> Vec<Preset> {
        let mut presets: Vec<Preset> = Vec::new();
        for preset in &step.presets {
            let name = preset.name.get_ref();
            let at = preset.name.span().start;
            if name.trim().is_empty() {
                self.at(at, "the preset has no name");
            } else if presets.iter().any(|p| &p.name == name) {
                self.at(at, format!("preset '{name}' appears twice in this step"));
            }
            let given = preset.given();
            if given.is_empty() {
                self.at(at, format!("preset '{name}' sets no parameter"));
            }
            let values = self.param_values(&given);
            let context = format!("preset '{name}': ");
            self.apply(&values, &given, start, at, &context);
            presets.push(Preset {
                name: name.clone(),
                values,
            });
        }
        presets
    }

    fn exercise(&mut self, spanned: &Spanned<schema::Exercise>) -> Option<Exercise> {
        let exercise = spanned.get_ref();
        let header = spanned.span().start;
        if exercise.question.trim().is_empty() {
            self.at(header, "the exercise has no question");
        }
        let tolerance = match &exercise.tolerance {
            Some(tolerance) => {
                let value = *tolerance.get_ref();
                if !(value.is_finite() && value > 0.0) {
                    self.at(
                        tolerance.span().start,
                        format!("tolerance must be greater than 0, got {value}"),
                    );
                }
                value
            }
            None => DEFAULT_TOLERANCE,
        };
        if let Some(extra) = exercise.hints.get(MAX_HINTS) {
            self.at(
                extra.span().start,
                format!(
                    "too many hints: at most {MAX_HINTS}, found {}",
                    exercise.hints.len()
                ),
            );
        }
        let text = self.value_text(&exercise.answer, "answer");
        let answer = match Expr::parse(&text) {
            Ok(answer) => answer,
            Err(e) => {
                self.in_string(&exercise.answer.span(), e.position(), e.kind().to_string());
                return None;
            }
        };
        Some(Exercise {
            question: exercise.question.clone(),
            answer,
            tolerance,
            unit: exercise.unit.clone(),
            hints: exercise.hints.iter().map(|h| h.get_ref().clone()).collect(),
            explanation: exercise.explanation.clone(),
        })
    }

    /// Evaluates the step at the starting parameters and at each preset.
    fn evaluate_everywhere(&mut self, step: &Step, spans: &StepSpans, start: &Params) {
        let Ok(physics) = PhysicsScope::new(start) else {
            return; // the starting parameters are already a problem
        };
        let failed_at_start = self.evaluate(step, spans, &physics, At::Start);
        for (kind, span) in step.checks.iter().zip(&spans.checks) {
            let result = checks::run(*kind, &physics);
            if !result.passed {
                self.at(
                    span.start,
                    format!(
                        "at the starting parameters: check '{}' fails (residual {:e} > {:e})",
                        result.label,
                        result.residual,
                        checks::THRESHOLD
                    ),
                );
            }
        }
        for preset in &step.presets {
            if let Some(physics) = preset
                .apply(start)
                .ok()
                .and_then(|p| PhysicsScope::new(&p).ok())
            {
                let at = At::Preset {
                    name: &preset.name,
                    failed_at_start: &failed_at_start,
                };
                self.evaluate(step, spans, &physics, at);
            }
        }
    }

    /// Evaluates the step's formulas and exercise answer at `physics`,
    /// reporting what `at` does not allow; returns what failed.
    fn evaluate(
        &mut self,
        step: &Step,
        spans: &StepSpans,
        physics: &PhysicsScope,
        at: At,
    ) -> Failures {
        let mut failures = Failures::default();
        let mut errors = Vec::new();
        let scope = formula::run(&step.formulas, physics, |_, _, value| {
            failures.formulas.push(value.is_err());
            errors.push(value.as_ref().err().cloned());
        });
        for (index, error) in errors.into_iter().enumerate() {
            let Some(error) = error else { continue };
            let (expr_span, term_span) = &spans.formulas[index];
            let span = match (error.part, term_span) {
                (Part::PlusMinus, Some(term)) => term,
                _ => expr_span,
            };
            let failed_before = match &at {
                At::Start => false,
                At::Preset {
                    failed_at_start, ..
                } => failed_at_start.formulas.get(index) == Some(&true),
            };
            if !failed_before {
                self.report(span, &error.error, &at);
            }
        }
        if let (Some(exercise), Some(span)) = (&step.exercise, &spans.answer)
            && let Err(error) = exercise.expected(&scope)
        {
            failures.answer = true;
            let failed_before = match &at {
                At::Start => false,
                At::Preset {
                    failed_at_start, ..
                } => failed_at_start.answer,
            };
            if !failed_before {
                self.report(span, &error, &at);
            }
        }
        failures
    }

    /// Reports `error` unless `at` allows it: at the starting parameters
    /// everything but a consequence of an earlier failure is a problem; at
    /// a preset only errors in the expression itself are.
    fn report(&mut self, span: &Range<usize>, error: &EvalError, at: &At) {
        let message = match (at, error.cause()) {
            (_, Cause::EarlierFormula) | (At::Preset { .. }, Cause::UndefinedHere) => return,
            (At::Start, Cause::UndefinedHere) => {
                format!("at the starting parameters: {}", error.message())
            }
            (At::Start, Cause::Expression) => error.message().to_string(),
            (At::Preset { name, .. }, Cause::Expression) => {
                format!("with preset '{name}': {}", error.message())
            }
        };
        self.in_string(span, error.position(), message);
    }
}

/// Lowercase ASCII letters, digits and `-`, not empty.
fn is_valid_id(id: &str) -> bool {
    !id.is_empty()
        && id
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
}
