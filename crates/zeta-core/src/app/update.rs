//! `update(&mut Model, Action)`: the only place the workbook's state changes.

use std::path::{Path, PathBuf};

use crate::format::number_text;
use crate::lesson::Grade;
use crate::physics::Params;
use crate::progress::Progress;

use super::action::Action;
use super::editor::LineEditor;
use super::effect::Effect;
use super::model::{Animation, AnswerFeedback, EditTarget, Editing, Focus, Mode, Model, cycled};

/// Significant digits kept when a nudge rewrites a value, so that 0.5
/// nudged by 1 % reads 0.505, not 0.50500000000000001.
const NUDGE_DIGITS: usize = 12;

/// Applies one action and returns what the front end must do for it: save
/// the progress when it changed, write an export. A student's action clears
/// the last notice; the view's report of its scroll limit is not one, nor
/// is the mask's explanation being shown, so the notice stays.
pub fn update(model: &mut Model, action: Action) -> Vec<Effect> {
    if !matches!(
        action,
        Action::ScrollLimit(_) | Action::Tick(_) | Action::MaskExplained
    ) {
        model.notice = None;
    }
    let before = Progress::of(model);
    let mut effects = Vec::new();
    apply(model, action, &mut effects);
    let after = Progress::of(model);
    if after != before {
        effects.push(Effect::SaveProgress(after));
    }
    effects
}

/// Changes `model` by `action`, adding what the front end must do to `effects`.
fn apply(model: &mut Model, action: Action, effects: &mut Vec<Effect>) {
    match action {
        Action::NextStep => next_step(model),
        Action::PrevStep => prev_step(model),
        Action::NextLesson => {
            let next = (model.lesson_index() + 1).min(model.lessons().len() - 1);
            model.open(next, 0);
        }
        Action::PrevLesson => model.open(model.lesson_index().saturating_sub(1), 0),
        Action::OpenLessonList => {
            model.mode = Mode::LessonList {
                selected: model.lesson_index(),
            }
        }
        Action::ListMove(by) => {
            let last = model.lessons().len() as isize - 1;
            if let Mode::LessonList { selected } = &mut model.mode {
                *selected = (*selected as isize + by).clamp(0, last) as usize;
            }
        }
        Action::ListOpen => {
            if let Mode::LessonList { selected } = model.mode {
                model.mode = Mode::Browse;
                model.open(selected, 0);
            }
        }
        Action::OpenLesson(index) => {
            if matches!(model.mode, Mode::LessonList { .. }) {
                model.mode = Mode::Browse;
                model.open(index, 0);
            }
        }
        // The current step stays as it is (its scroll, its answer's verdict).
        Action::GoToStep(step) if step != model.step_index() => {
            model.open(model.lesson_index(), step)
        }
        Action::GoToStep(_) => {}
        Action::FocusOn(focus) => model.focus = focus,
        Action::PickParam(index) => {
            model.focus = Focus::Params;
            model.selected = index.min(model.parameters().len() - 1);
        }
        Action::ShowPlot(kind) => {
            if model.plots().contains(&kind) {
                model.plot = kind;
            }
        }
        Action::ToggleZoom => model.zoomed = !model.zoomed,
        Action::FocusNext => model.focus = model.focus.cycle(1),
        Action::FocusPrev => model.focus = model.focus.cycle(-1),
        Action::CyclePlot(by) => {
            let plots = model.plots();
            let index = plots.iter().position(|&p| p == model.plot).unwrap_or(0);
            model.plot = plots[cycled(index, by, plots.len())];
        }
        Action::Export => effects.extend(export(model)),
        Action::ToggleHelp => {
            model.help_scroll = 0;
            model.mode = match model.mode {
                Mode::Help => Mode::Browse,
                _ => Mode::Help,
            }
        }
        Action::Back => match model.mode {
            Mode::Browse => model.focus = Focus::Lesson,
            _ => model.mode = Mode::Browse,
        },
        Action::Quit => model.quit = true,
        Action::SelectParam(by) => {
            model.selected = cycled(model.selected, by, model.parameters().len());
        }
        Action::Scroll(by) if model.mode == Mode::Help => {
            model.help_scroll = scrolled(model.help_scroll, by, model.help_scroll_limit);
        }
        Action::Scroll(by) => {
            model.follow_end = false;
            model.scroll = scrolled(model.scroll, by, model.scroll_limit);
        }
        Action::ScrollLimit(limit) if model.mode == Mode::Help => {
            model.help_scroll_limit = limit;
            model.help_scroll = model.help_scroll.min(limit);
        }
        Action::ScrollLimit(limit) => {
            model.scroll_limit = limit;
            model.scroll = if model.follow_end {
                limit
            } else {
                model.scroll.min(limit)
            };
        }
        Action::EditParam => {
            let text = model.texts()[model.selected].clone();
            model.mode = editing(EditTarget::Param(model.selected), &text);
        }
        Action::Nudge(fraction) => nudge(model, fraction),
        Action::ResetParams => {
            model.reset_params();
            model.notice = Some("parameters reset to the lesson's values".to_string());
        }
        Action::Preset(index) => apply_preset(model, index),
        Action::StartAnswer => {
            if model.step().exercise.is_some() {
                show_exercise(model);
                let last = model
                    .feedback()
                    .map(|f| f.answer.clone())
                    .unwrap_or_default();
                model.mode = editing(EditTarget::Answer, &last);
            }
        }
        Action::Hint => hint(model),
        Action::Reveal => {
            if model.step().exercise.is_some() {
                show_exercise(model);
                model.reveal();
            }
        }
        Action::Editor(edit) => {
            if let Mode::Editing(editing) = &mut model.mode {
                editing.error = editing.editor.apply(&edit).err();
            }
        }
        Action::Commit => commit(model),
        Action::TogglePlay => model.animation.playing = !model.animation.playing,
        Action::StepFrame(frames) => {
            let animation = &mut model.animation;
            animation.playing = false;
            let step = frames as f64 * Animation::FRAME * animation.speed;
            animation.time = (animation.time + step).max(0.0);
        }
        Action::Speed(factor) => {
            let (slowest, fastest) = Animation::SPEEDS;
            let speed = (model.animation.speed * factor).clamp(slowest, fastest);
            model.animation.speed = speed;
            model.notice = Some(format!(
                "animation at {}× real time",
                crate::format::compact(speed)
            ));
        }
        Action::MoveCursor(by) => {
            if let Some(lab) = model.lab_mut() {
                lab.move_cursor(by);
            }
        }
        Action::TogglePick => {
            if let Some(lab) = model.lab_mut() {
                lab.toggle_pick();
            }
        }
        Action::Tick(seconds) => {
            if model.animation.playing && model.is_animating() {
                model.animation.time += seconds * model.animation.speed;
            }
        }
        Action::OpenAt { lesson, step } => {
            model.open(lesson, step);
            model.reset_params();
        }
        Action::SetTexts(texts) => {
            if let Err(error) = model.set_texts(texts) {
                model.notice = Some(format!("cannot set the parameters: {error}"));
            }
        }
        Action::RestoreSolved(keys) => model.restore_solved(keys),
        Action::RestoreRevealed(keys) => model.restore_revealed(keys),
        Action::Notice(message) => model.notice = Some(message),
        Action::ExportTo(dir) => model.export_dir = dir,
        Action::DrawFor(key) => drawn_for(model, key, false),
        Action::DrawAssignment(key) => drawn_for(model, key, true),
        Action::Redraw => {
            model.notice = Some(match model.redraw() {
                Ok(round) => format!(
                    "new numbers for this lesson (practice set {round}); what you solved stays solved"
                ),
                Err(why) => why,
            });
        }
        Action::Exported { dir, outcome } => model.notice = Some(exported(&dir, outcome)),
        Action::MaskExplained => model.mask_explained = true,
    }
}

/// `position + by`, kept within `0..=limit`.
fn scrolled(position: usize, by: isize, limit: usize) -> usize {
    (position as isize + by).clamp(0, limit as isize) as usize
}

/// Scrolls the lesson pane to its end, where the exercise is, and keeps it there.
fn show_exercise(model: &mut Model) {
    model.follow_end = true;
    model.scroll = model.scroll_limit;
}

fn editing(target: EditTarget, text: &str) -> Mode {
    Mode::Editing(Editing {
        target,
        editor: LineEditor::new(text),
        error: None,
    })
}

/// Next step; past the last step, the next lesson's first.
fn next_step(model: &mut Model) {
    let (lesson, step) = (model.lesson_index(), model.step_index());
    if step + 1 < model.lesson().steps.len() {
        model.open(lesson, step + 1);
    } else if lesson + 1 < model.lessons().len() {
        model.open(lesson + 1, 0);
    } else {
        model.notice = Some("this is the last step of the last lesson".to_string());
    }
}

/// Previous step; before the first, the previous lesson's last.
fn prev_step(model: &mut Model) {
    let (lesson, step) = (model.lesson_index(), model.step_index());
    if step > 0 {
        model.open(lesson, step - 1);
    } else if lesson > 0 {
        let last = model.lessons()[lesson - 1].steps.len() - 1;
        model.open(lesson - 1, last);
    }
}

fn commit(model: &mut Model) {
    let Mode::Editing(editing) = &model.mode else {
        return;
    };
    let text = editing.editor.text();
    let result = match editing.target {
        EditTarget::Param(index) => commit_param(model, index, &text),
        EditTarget::Answer => commit_answer(model, &text),
    };
    match result {
        Ok(()) => model.mode = Mode::Browse,
        Err(message) => {
            if let Mode::Editing(editing) = &mut model.mode {
                editing.error = Some(message);
            }
        }
    }
}

/// Sets parameter `index` to `text` if every parameter still resolves to a
/// valid system; otherwise the message names what is wrong.
fn commit_param(model: &mut Model, index: usize, text: &str) -> Result<(), String> {
    let mut texts = model.texts().to_vec();
    texts[index] = text.trim().to_string();
    model.set_texts(texts).map_err(|e| e.to_string())
}

/// Why an answer is not graded at parameters that make it trivial.
/// Why an answer is not graded at values that make it `guess` (0, 1 or −1).
pub fn trivial(guess: f64) -> String {
    format!(
        "your values make the answer {guess}, which shows nothing: change them first (r in Parameters resets the lesson's values)"
    )
}

fn commit_answer(model: &mut Model, text: &str) -> Result<(), String> {
    let Some(exercise) = model.step().exercise.clone() else {
        return Ok(());
    };
    if let Some(guess) = model.trivial_answer_here() {
        return Err(trivial(guess));
    }
    let scope = model.step().scope(model.graded_setting(model.step()));
    let mut attempt = model.attempt();
    let grade = attempt.submit(&exercise, text, &scope);
    drop(scope);
    *model.attempt_mut() = attempt;
    if let Grade::Invalid(message) = &grade {
        return Err(message.clone());
    }
    if grade == Grade::Right {
        model.mark_solved();
    }
    model.set_feedback(Some(AnswerFeedback {
        answer: text.trim().to_string(),
        grade,
    }));
    Ok(())
}

/// Changes the selected value by `fraction` of its size; a zero value moves
/// by that fraction of a scale natural to it: for a theory lesson's c, x0
/// and v0, c_cr and the amplitude scale; otherwise its value at the lesson's
/// start (or 1).
fn nudge(model: &mut Model, fraction: f64) {
    let index = model.selected;
    let name = model.selected_name().to_string();
    let Some(value) = model.setting().value(&name) else {
        return;
    };
    let size = if value != 0.0 {
        value.abs()
    } else {
        natural_scale(model, &name)
    };
    let nudged = round_to_digits(value + fraction * size, NUDGE_DIGITS);
    let result = commit_param(model, index, &number_text(nudged));
    if let Err(message) = result {
        model.notice = Some(format!("cannot nudge {name}: {message}"));
    }
}

/// The size a nudge of the zero value of parameter `name` is measured against.
fn natural_scale(model: &Model, name: &str) -> f64 {
    let start = model.lesson().start.value(name).unwrap_or(0.0).abs();
    let d = model.physics().derived();
    let Params { x0, v0, .. } = *model.params();
    let theory = !model.setting().is_model();
    let scale = match name {
        "c" if theory => d.c_cr,
        "x0" if theory => v0.abs() / d.omega_n,
        "v0" if theory => x0.abs() * d.omega_n,
        _ if start > 0.0 => start,
        _ => 1.0,
    };
    if scale > 0.0 { scale } else { 1.0 }
}

fn round_to_digits(value: f64, digits: usize) -> f64 {
    format!("{value:.*e}", digits - 1).parse().unwrap_or(value)
}

fn apply_preset(model: &mut Model, index: usize) {
    let Some(preset) = model.step().presets.get(index).cloned() else {
        return;
    };
    if let Some(why) = model.preset_refusal(index) {
        model.notice = Some(why);
        return;
    }
    match preset.apply(&model.lesson().inputs, model.setting()) {
        Ok(setting) => {
            model.set_setting(setting);
            model.notice = Some(format!("preset: {}", preset.name));
        }
        Err(error) => model.notice = Some(format!("preset {}: {error}", preset.name)),
    }
}

/// The plot's files for the front end to write, or (in the notice) why
/// there are none.
fn export(model: &mut Model) -> Option<Effect> {
    match super::export::export(model) {
        Ok(export) => Some(Effect::Export(export)),
        Err(message) => {
            model.notice = Some(message);
            None
        }
    }
}

/// The notice for an export written into `dir`: `exported a.svg and a.csv`,
/// the paths less a leading `./` (the footer is narrow), or why it failed.
fn exported(dir: &Path, outcome: Result<Vec<PathBuf>, String>) -> String {
    match outcome {
        Ok(paths) => {
            let names: Vec<String> = paths
                .iter()
                .map(|path| path.strip_prefix(".").unwrap_or(path).display().to_string())
                .collect();
            format!("exported {}", names.join(" and "))
        }
        Err(error) => format!("cannot export the plot to {}: {error}", dir.display()),
    }
}

fn hint(model: &mut Model) {
    let Some(exercise) = model.step().exercise.clone() else {
        return;
    };
    show_exercise(model);
    if model.attempt_mut().next_hint(&exercise).is_none() {
        model.notice = Some(if exercise.hints.is_empty() {
            "this exercise has no hints".to_string()
        } else {
            "no more hints".to_string()
        });
    }
}

/// Every lesson drawn for `key` (`fixed`: an assignment's numbers); the
/// lessons that cannot be drawn keep their own numbers, and the notice
/// names them.
fn drawn_for(model: &mut Model, key: crate::draw::Key, fixed: bool) {
    let undrawn = model.draw_for(key, fixed);
    if !undrawn.is_empty() {
        model.notice = Some(format!(
            "{} could not be drawn for you and show their own numbers",
            undrawn.join(", ")
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::loader;

    #[test]
    fn the_export_notice_names_both_files_without_a_leading_dot() {
        let here = vec![Path::new(".").join("a.svg"), Path::new(".").join("a.csv")];
        assert_eq!(
            exported(Path::new("."), Ok(here)),
            "exported a.svg and a.csv"
        );
        let there = vec![Path::new("/tmp/r").join("a.svg")];
        let there = exported(Path::new("/tmp/r"), Ok(there));
        assert_eq!(there, "exported /tmp/r/a.svg");
        let failed = exported(Path::new("/nope"), Err("no such folder".into()));
        assert_eq!(failed, "cannot export the plot to /nope: no such folder");
    }

    #[test]
    fn update_asks_for_a_save_only_when_the_progress_changed() {
        let mut model = Model::new(loader::load_embedded().unwrap()).unwrap();
        let saves = |effects: Vec<Effect>| {
            effects
                .into_iter()
                .filter(|e| matches!(e, Effect::SaveProgress(_)))
                .count()
        };
        assert_eq!(saves(update(&mut model, Action::FocusNext)), 0);
        let effects = update(&mut model, Action::NextStep);
        assert_eq!(
            effects,
            [Effect::SaveProgress(Progress::of(&model))],
            "a step forward is a new place"
        );
        assert_eq!(Progress::of(&model).step, 2);
    }

    #[test]
    fn an_export_is_asked_of_the_front_end_not_written() {
        let mut model = Model::new(loader::load_embedded().unwrap()).unwrap();
        let effects = update(&mut model, Action::Export);
        let [Effect::Export(export)] = &effects[..] else {
            panic!("one export: {effects:?}");
        };
        assert_eq!(export.dir, Path::new("."));
        assert!(export.stem.starts_with("zeta-"), "{}", export.stem);
        let extensions: Vec<&str> = export.files.iter().map(|(e, _)| *e).collect();
        assert_eq!(extensions, ["svg", "csv"]);
        assert!(
            export.files[0].1.starts_with("<svg"),
            "{}",
            export.files[0].1
        );
        assert_eq!(model.notice, None, "the notice waits for the outcome");
    }

    #[test]
    fn a_notice_outlives_the_views_scroll_report_but_not_the_next_action() {
        let lessons = loader::load_embedded().unwrap_or_default();
        let Some(mut model) = Model::new(lessons) else {
            panic!("the built-in lessons load");
        };
        model.notice = Some("saved".to_string());
        update(&mut model, Action::ScrollLimit(4));
        assert_eq!(model.notice.as_deref(), Some("saved"));
        update(&mut model, Action::Scroll(1));
        assert_eq!(model.notice, None);
    }

    #[test]
    fn setup_goes_through_actions_and_bad_texts_keep_the_last_good_ones() {
        let lessons = loader::load_embedded().unwrap_or_default();
        let Some(mut model) = Model::new(lessons) else {
            panic!("the built-in lessons load");
        };
        let last = model.lessons().len() - 1;
        update(
            &mut model,
            Action::OpenAt {
                lesson: last,
                step: 1,
            },
        );
        assert_eq!((model.lesson_index(), model.step_index()), (last, 1));
        let start = model.texts().to_vec();
        let mut nudged = start.clone();
        nudged[0] = format!("2*({})", start[0]);
        update(&mut model, Action::SetTexts(nudged.clone()));
        assert_eq!(model.texts(), nudged.as_slice());
        let mut broken = start.clone();
        broken[0] = "1/0".to_string();
        update(&mut model, Action::SetTexts(broken));
        assert_eq!(model.texts(), nudged.as_slice(), "the last good texts stay");
        let notice = model.notice.clone().unwrap_or_default();
        assert!(
            notice.starts_with("cannot set the parameters: "),
            "{notice}"
        );
        update(
            &mut model,
            Action::OpenAt {
                lesson: last,
                step: 99,
            },
        );
        let steps = model.lesson().steps.len();
        assert_eq!(model.step_index(), steps - 1, "the step is clamped");
        assert_eq!(
            model.texts(),
            start.as_slice(),
            "opened with the lesson's own"
        );
        let key = model.exercise_key();
        update(&mut model, Action::RestoreSolved(vec![key.clone()]));
        assert!(model.solved().contains(&key));
        update(&mut model, Action::Notice("saved".to_string()));
        assert_eq!(model.notice.as_deref(), Some("saved"));
        update(&mut model, Action::ExportTo("/tmp/report".into()));
        assert_eq!(model.export_dir, Path::new("/tmp/report"));
    }
}
