//! The second pass: a compiled step's expressions evaluated at the
//! starting parameters and (at [`Depth::Full`]) with each preset applied,
//! and its checks and assumption tested there; what the parameters do not
//! allow is a problem.

use std::ops::Range;

use crate::format;

use super::super::eval_error::{Cause, EvalError};
use super::super::exercise::{Exercise, MISTAKE_SEPARATION};
use super::super::formula::{self, Part};
use super::super::parameters::Inputs;
use super::super::setting::Setting;
use super::super::step_scope::StepScope;
use super::super::{Step, checks};
use super::{Checker, Depth, StepSpans};

/// The parameters a step is evaluated at.
enum At<'a> {
    Start,
    Preset {
        name: &'a str,
        /// Which of the step's expressions failed at the start.
        failed_at_start: &'a [bool],
    },
}

impl Checker<'_> {
    /// Evaluates the step at the starting parameters and at each preset.
    pub(super) fn evaluate_everywhere(
        &mut self,
        step: &Step,
        spans: &StepSpans,
        inputs: &Inputs,
        start: &Setting,
    ) {
        let failed_at_start = self.evaluate(step, spans, start, At::Start);
        self.assumption_holds(step, spans, start, "at the starting parameters");
        for (kind, span) in step.checks.iter().zip(&spans.checks) {
            let result = checks::run(*kind, start);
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
        let presets = match self.depth {
            Depth::Full => step.presets.as_slice(),
            Depth::AtStart => &[],
        };
        for preset in presets {
            if let Ok(setting) = preset.apply(inputs, start) {
                let at = At::Preset {
                    name: &preset.name,
                    failed_at_start: &failed_at_start,
                };
                self.evaluate(step, spans, &setting, at);
                let at = format!("with preset '{}'", preset.name);
                self.assumption_holds(step, spans, &setting, &at);
            }
        }
    }

    /// A problem when the step's assumption does not hold in `setting`.
    fn assumption_holds(&mut self, step: &Step, spans: &StepSpans, setting: &Setting, at: &str) {
        if let (Some((assumed, yours)), Some(span)) =
            (step.broken_assumption(setting), &spans.assumes)
        {
            self.in_string(
                span,
                None,
                format!("{at}: the step assumes {assumed}, but {yours}"),
            );
        }
    }

    /// Evaluates the step's expressions (formulas, exercise answer,
    /// targets, plot options) in `setting`, reporting what `at` does not
    /// allow; returns which of them failed.
    fn evaluate(&mut self, step: &Step, spans: &StepSpans, setting: &Setting, at: At) -> Vec<bool> {
        let mut results: Vec<(Range<usize>, Option<EvalError>)> = Vec::new();
        let mut formula_errors = Vec::new();
        let scope = formula::run(&step.formulas, setting, |_, _, value| {
            formula_errors.push(value.as_ref().err().cloned());
        });
        for (error, (expr_span, term_span)) in formula_errors.into_iter().zip(&spans.formulas) {
            let span = match (&error, term_span) {
                (Some(e), Some(term)) if e.part == Part::PlusMinus => term,
                _ => expr_span,
            };
            results.push((span.clone(), error.map(|e| e.error)));
        }
        if let (Some(exercise), Some(span)) = (&step.exercise, &spans.answer) {
            results.push((span.clone(), exercise.expected(&scope).err()));
            for name in &exercise.given {
                let known = scope.evaluate_str(name);
                if known
                    .as_ref()
                    .is_err_and(|e| e.cause() == Cause::Expression)
                {
                    results.push((
                        span.clone(),
                        known.err().map(|e| {
                            EvalError::new(
                                format!("given name '{name}': {}", e.message()),
                                None,
                                Cause::Expression,
                            )
                        }),
                    ));
                }
            }
            if !exercise.formula {
                for (mistake, span) in exercise.mistakes.iter().zip(&spans.mistakes) {
                    results.push((span.clone(), scope.evaluate(&mistake.answer).err()));
                }
            }
        }
        if let Some(exercise) = &step.exercise {
            self.mistakes_told_apart(exercise, spans, &scope, &at);
        }
        for (target, at) in step.targets.iter().zip(&spans.targets) {
            results.push((at.expr.clone(), scope.evaluate(&target.expr).err()));
            results.push((at.limit.clone(), scope.evaluate(&target.limit).err()));
        }
        for ((option, expr), span) in step.plot_options.options().iter().zip(&spans.options) {
            results.push((span.clone(), option.evaluate(expr, &scope).err()));
        }
        drop(scope);
        let mut failed = Vec::with_capacity(results.len());
        for (index, (span, error)) in results.into_iter().enumerate() {
            failed.push(error.is_some());
            let Some(error) = error else { continue };
            let failed_before = match &at {
                At::Start => false,
                At::Preset {
                    failed_at_start, ..
                } => failed_at_start.get(index) == Some(&true),
            };
            if !failed_before {
                self.report(&span, &error, &at);
            }
        }
        failed
    }

    /// A problem for each named mistake that lies within
    /// [`MISTAKE_SEPARATION`] tolerances of the answer in `scope`: a
    /// student who makes it may be graded right and never hear its message.
    fn mistakes_told_apart(
        &mut self,
        exercise: &Exercise,
        spans: &StepSpans,
        scope: &StepScope,
        at: &At,
    ) {
        let at = match at {
            At::Start => "at the starting parameters".to_string(),
            At::Preset { name, .. } => format!("with preset '{name}'"),
        };
        let expected = exercise.expected(scope).ok();
        for index in exercise.mistakes_near_answer(scope) {
            let Some(span) = spans.mistakes.get(index) else {
                continue;
            };
            let mistake = &exercise.mistakes[index];
            let how_near = match (expected, scope.evaluate(&mistake.answer)) {
                (Some(expected), Ok(wrong)) if !exercise.formula && expected != 0.0 => {
                    format!(
                        " ({} against {}, {} % apart)",
                        format::significant(wrong, 5),
                        format::significant(expected, 5),
                        format::significant(100.0 * (wrong / expected - 1.0).abs(), 2)
                    )
                }
                _ => String::new(),
            };
            let tolerance = format::typeset_compact(100.0 * exercise.tolerance);
            self.in_string(
                span,
                None,
                format!(
                    "{at}: this mistake lies within {MISTAKE_SEPARATION} × the {tolerance} % tolerance of the answer{how_near}: typed, it may be graded right and its message never told; tighten the tolerance or choose values that tell them apart"
                ),
            );
        }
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
