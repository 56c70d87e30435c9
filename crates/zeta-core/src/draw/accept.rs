//! When a draw is kept: at the drawn starting values every step's
//! assumption holds, at the start and with each of its presets; every
//! exercise has an expected value there, no value answer is a guess (0, 1
//! or −1 typed would be graded right), every named mistake lies well
//! outside its exercise's tolerance ([`Exercise::mistakes_near_answer`]) at the
//! start and (for a question graded at the live values) with each preset;
//! every plot a step offers has finite figures (a mechanism's are by
//! construction). A design goal is solved only where one of these uses it
//! (the settings' goals are solved when first asked for).
//!
//! The checks are what a draw costs, so they are made cheap where that
//! changes no verdict: a preset's setting is first resolved without the
//! goals (a goal on the nonlinear model integrates it many times), and
//! solved only when an assumption fails without them or the exercise uses
//! a goal; a figure is built once per plot and time span.

use std::collections::BTreeSet;

use crate::lesson::exercise::MISTAKE_SEPARATION;
use crate::lesson::slips;
use crate::lesson::{Exercise, Lesson, PlotKind, Preset, Setting, SettingError, Step, TimePlot};
use crate::ui::plot::kinds::{self, PlotInput, RecordPlot, record_trace};

/// The answers a student could guess without working.
pub const GUESSES: [f64; 3] = [0.0, 1.0, -1.0];

/// Points along each curve when the figures are checked: the curves'
/// formulas are the same at any sampling, only their range matters.
const SAMPLES: usize = 48;

/// Why `lesson`, at its starting values, is not a draw to keep; `None`
/// when it is.
pub fn problem(lesson: &Lesson) -> Option<String> {
    let start = &lesson.start;
    let goals: BTreeSet<String> = lesson
        .inputs
        .goals()
        .iter()
        .map(|g| g.name.clone())
        .collect();
    let mut spans_checked: Vec<Option<f64>> = Vec::new();
    for (index, step) in lesson.steps.iter().enumerate() {
        let number = index + 1;
        if let Some((assumes, yours)) = step.broken_assumption(start) {
            return Some(format!(
                "step {number} assumes {assumes}; at the start {yours}"
            ));
        }
        let needs_goals = step
            .exercise
            .as_ref()
            .is_some_and(|e| uses_any(step, e, &goals));
        let mut settings = vec![start.clone()];
        // A step that assumes nothing and asks nothing has nothing to
        // check with its presets.
        let presets = if step.assumes.is_some() || step.exercise.is_some() {
            step.presets.as_slice()
        } else {
            &[]
        };
        for (p, preset) in presets.iter().enumerate() {
            let setting = preset_setting(lesson, step, preset, needs_goals)
                .map_err(|error| format!("step {number}, preset '{}': {error}", preset.name));
            match setting {
                Ok(Ok(setting)) => settings.push(setting),
                Ok(Err(yours)) => {
                    let assumes = step.assumes.as_ref().map(|a| a.describe());
                    return Some(format!(
                        "step {number} assumes {}; with preset {} {yours}",
                        assumes.unwrap_or_default(),
                        p + 1
                    ));
                }
                Err(why) => return Some(why),
            }
        }
        if let Some(exercise) = &step.exercise
            && let Some(why) = exercise_problem(exercise, step, start, &settings)
        {
            return Some(format!("step {number}: {why}"));
        }
        // The band and the instant are finite numbers or absent (a
        // TimePlot's own rule): only the span changes what the curves reach.
        let options = step.time_plot(start);
        if !spans_checked.contains(&options.span) {
            if let Some(kind) = unfinite_plot(lesson, step, start, options) {
                return Some(format!(
                    "step {number}: plot '{}' is not finite",
                    kind.name()
                ));
            }
            spans_checked.push(options.span);
        }
    }
    None
}

/// `preset` applied to the lesson's start: `Ok(Ok(setting))` when the step's
/// assumption holds there, `Ok(Err(value))` with the value that breaks it.
/// Resolved without the goals first (unless `needs_goals`), and again
/// with them only when the assumption fails without.
fn preset_setting(
    lesson: &Lesson,
    step: &Step,
    preset: &Preset,
    needs_goals: bool,
) -> Result<Result<Setting, String>, SettingError> {
    let start = &lesson.start;
    if !needs_goals && !lesson.inputs.goals().is_empty() {
        let cheap = preset.apply_without_goals(&lesson.inputs, start)?;
        if step.broken_assumption(&cheap).is_none() {
            return Ok(Ok(cheap));
        }
    }
    let full = preset.apply(&lesson.inputs, start)?;
    Ok(match step.broken_assumption(&full) {
        None => Ok(full),
        Some((_, yours)) => Err(yours),
    })
}

/// Whether `exercise`'s answer or mistakes use one of `goals`, directly or
/// through the step's formulas.
fn uses_any(step: &Step, exercise: &Exercise, goals: &BTreeSet<String>) -> bool {
    if goals.is_empty() {
        return false;
    }
    let mut names: BTreeSet<String> = exercise.answer.variables().into_iter().collect();
    for mistake in &exercise.mistakes {
        names.extend(mistake.answer.variables());
    }
    // Through the formulas defining those names, later ones first.
    for formula in step.formulas.iter().rev() {
        if formula.defines().is_some_and(|name| names.contains(name)) {
            names.extend(formula.expr().variables());
            if let Some(term) = formula.plus_minus() {
                names.extend(term.variables());
            }
        }
    }
    names.iter().any(|name| goals.contains(name))
}

/// Why `exercise` fails a draw: no expected value, a guess, or a mistake
/// too close to the answer at one of `settings` (the start and the presets;
/// only the start for a question that fixes its values).
fn exercise_problem(
    exercise: &Exercise,
    step: &Step,
    start: &Setting,
    settings: &[Setting],
) -> Option<String> {
    let id = exercise.id.as_deref().unwrap_or("the exercise");
    let expected = match exercise.expected(&step.scope(start)) {
        Ok(value) => value,
        Err(error) => return Some(format!("{id} has no answer: {}", error.message())),
    };
    if exercise.formula {
        return None;
    }
    if let Some(guess) = GUESSES
        .into_iter()
        .find(|&g| slips::close(g, expected, exercise.tolerance))
    {
        return Some(format!("the answer of {id} would be the guess {guess}"));
    }
    let graded = if exercise.at_start {
        &settings[..1]
    } else {
        settings
    };
    for setting in graded {
        let scope = step.scope(setting);
        if let Some(&i) = exercise.mistakes_near_answer(&scope).first() {
            return Some(format!(
                "a named mistake of {id} ({}) lies within {MISTAKE_SEPARATION}× its tolerance of the answer",
                exercise.mistakes[i].answer.source().trim(),
            ));
        }
    }
    None
}

/// The first plot `step` offers whose figure at `setting`, with `options`,
/// is not finite.
fn unfinite_plot(
    lesson: &Lesson,
    step: &Step,
    setting: &Setting,
    options: TimePlot,
) -> Option<PlotKind> {
    let mut plots = lesson.plots();
    if !plots.contains(&step.plot) {
        plots.push(step.plot);
    }
    let trace = lesson
        .record
        .as_ref()
        .map(|measured| record_trace(&measured.record))
        .unwrap_or_default();
    let record = lesson.record.as_ref().map(|measured| RecordPlot {
        record: &measured.record,
        trace: &trace,
        rest: measured.rest(),
        cursor: 0,
        picks: &[],
    });
    let input = PlotInput {
        params: setting.params(),
        values: setting.values(),
        options,
        model: lesson.inputs.kind(),
        time: 0.0,
        record,
    };
    // A mechanism's trajectory ends at its first state that is not finite
    // (`kinds::mechanism`), so its figures are finite by construction, and
    // integrating the nonlinear model here would be most of a draw's cost.
    plots
        .into_iter()
        .filter(|kind| !kind.needs_model_kind())
        .find(|&kind| !kinds::figure(kind, &input, SAMPLES).is_finite())
}
