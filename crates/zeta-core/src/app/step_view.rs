//! The current step's view, worked out once per change: its formulas
//! rendered, its assumption, targets, checks and time-plot options, its
//! exercise's expected answer and the frame's [`Mask`]. Every panel of
//! every frame reads it until the model changes again
//! ([`Model::view`](super::Model::view) keeps it, worked out at the first
//! read after a change), so a keystroke evaluates the step's formula
//! chain once at the live parameters: its final scope serves the
//! assumption, the targets, the plot options, the exercise (unless its
//! question fixes the lesson's starting parameters) and the mask's answer
//! for this step. The mask evaluates the chain of each other step with an
//! open value exercise once; only a broken assumption evaluates it again,
//! at each preset tried to restore it.

use crate::lesson::formula;
use crate::lesson::{CheckResult, RenderedFormula, TargetResult, TimePlot};

use super::mask::Mask;
use super::model::Model;

/// A step's assumption that the live parameters break.
#[derive(Debug, Clone, PartialEq)]
pub struct Broken {
    /// The assumption for people: `ζ = 1 (critically damped)`.
    pub assumed: String,
    /// The live value that breaks it: `ζ = 1.100`.
    pub yours: String,
    /// The first of the step's presets (index) that makes it hold again.
    pub restoring: Option<usize>,
}

/// What the frame shows of the current step at the current parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct StepView {
    /// The step's formulas rendered, in order.
    pub formulas: Vec<RenderedFormula>,
    /// The step's assumption, when the live parameters break it.
    pub broken: Option<Broken>,
    pub targets: Vec<TargetResult>,
    pub checks: Vec<CheckResult>,
    /// The step's options for its time plots.
    pub time_plot: TimePlot,
    /// The exercise's expected answer as shown once it is earned (or why
    /// it has no value), at the parameters it is graded at; `None` until
    /// it is answered right or revealed, and without an exercise.
    pub expected: Option<Result<String, String>>,
    /// What the frame must not show ([`Model::mask`]).
    pub mask: Mask,
}

impl StepView {
    /// The view of `model`'s current step.
    pub fn new(model: &Model) -> StepView {
        let step = model.step();
        let setting = model.setting();
        let mut formulas = Vec::with_capacity(step.formulas.len());
        let scope = formula::run(&step.formulas, setting, |formula, scope, value| {
            formulas.push(formula.render_value(scope, value));
        });
        let broken = step.assumes.as_ref().and_then(|assumption| {
            Some(Broken {
                yours: assumption.broken(&scope)?,
                assumed: assumption.describe(),
                restoring: step
                    .restoring_preset(&model.lesson().inputs, setting)
                    .map(|(number, _)| number - 1),
            })
        });
        let exercise = step.exercise.as_ref();
        // Graded at the live parameters: this scope's; at the lesson's
        // starting ones, the mask has it already and the text is needed
        // only once the answer is shown.
        let live = exercise.filter(|exercise| !exercise.at_start);
        let answer = live
            .filter(|exercise| !exercise.formula)
            .and_then(|exercise| exercise.expected(&scope).ok());
        let attempt = model.attempt();
        let expected =
            exercise
                .filter(|_| attempt.answer_shown())
                .and_then(|exercise| match live {
                    Some(_) => attempt.expected_text(exercise, &scope),
                    None => attempt.expected_text(exercise, &step.scope(&model.lesson().start)),
                });
        StepView {
            formulas,
            broken,
            targets: step.targets.iter().map(|t| t.evaluate(&scope)).collect(),
            checks: step.run_checks(setting),
            time_plot: step.plot_options.evaluate(&scope),
            expected,
            mask: model.build_mask(answer),
        }
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use crate::app::{Action, Focus, Model, update};
    use crate::lesson::formula::{Formula, probe};
    use crate::lesson::loader;
    use crate::ui::{render, theme::Theme};

    /// How many times each formula was evaluated since the last count.
    fn counted() -> BTreeMap<*const Formula, usize> {
        let mut counts = BTreeMap::new();
        for formula in probe::take() {
            *counts.entry(formula).or_insert(0) += 1;
        }
        counts
    }

    /// On every step of every built-in lesson, the lab's included: a
    /// keystroke (the selected parameter nudged up 1 %) and the frame after
    /// it evaluate each of the step's formulas once (and once more at each
    /// preset tried when the nudge breaks the step's assumption), and every
    /// other formula (an open exercise's step, for the mask) at most once;
    /// a second frame with nothing changed evaluates none.
    #[test]
    fn a_keystroke_and_its_frame_evaluate_each_formula_once() {
        let base = Model::new(loader::load_embedded().unwrap()).unwrap();
        let theme = Theme::new(true, false);
        let (mut steps, mut broken) = (0, 0);
        for (l, lesson) in base.lessons().iter().enumerate() {
            for s in 0..lesson.steps.len() {
                let mut model = base.clone();
                model.open(l, s);
                model.focus = Focus::Params;
                counted();
                update(&mut model, Action::Nudge(0.01));
                render::frame(&model, &theme, 120, 40);
                let counts = counted();
                let at = format!("{} step {}", lesson.id, s + 1);
                // A broken assumption: the chain again at each preset
                // tried, up to the first that restores it.
                let presets = model.step().presets.len();
                let tried = model.view().broken.as_ref().map_or(0, |broken| {
                    broken.restoring.map_or(presets, |index| index + 1)
                });
                let own = model.step().formulas.iter();
                for (f, formula) in own.clone().enumerate() {
                    let times = counts.get(&(formula as *const Formula)).copied();
                    assert_eq!(times, Some(1 + tried), "{at}, formula {}", f + 1);
                }
                let others = counts
                    .iter()
                    .filter(|(f, _)| !own.clone().any(|o| std::ptr::eq(o, **f)));
                assert!(others.clone().all(|(_, &n)| n == 1), "{at}: {counts:?}");
                broken += usize::from(tried > 0);
                render::frame(&model, &theme, 120, 40);
                assert!(counted().is_empty(), "{at}: a frame after no change");
                steps += 1;
            }
        }
        assert!(
            steps > 60 && broken < steps / 4,
            "{steps} steps, {broken} broken"
        );
    }

    /// The view is the one the model's current state gives: worked out
    /// afresh after a change, it equals the one kept.
    #[test]
    fn the_view_kept_is_the_one_the_model_gives_after_each_change() {
        let mut model = Model::new(loader::load_embedded().unwrap()).unwrap();
        let index = model
            .lessons()
            .iter()
            .position(|l| l.id == "underdamped")
            .unwrap();
        model.open(index, 2);
        model.focus = Focus::Params;
        let actions = [
            Action::Nudge(0.5),
            Action::NextStep,
            Action::Reveal,
            Action::Nudge(-0.2),
            Action::PrevStep,
            Action::ResetParams,
            Action::NextLesson,
        ];
        for action in actions {
            let before = model.view().clone();
            update(&mut model, action.clone());
            assert_eq!(model.view(), &super::StepView::new(&model), "{action:?}");
            if matches!(action, Action::Nudge(_)) {
                assert_ne!(model.view(), &before, "{action:?} changes the numbers");
            }
        }
    }
}
