//! What `zeta check-lessons` checks on the frames themselves: that no open
//! exercise's answer can be read off the screen. For every exercise, its
//! answers (at the lesson's starting parameters and with each preset of its
//! step) are searched for in the frames of its step and of every earlier
//! step of the lesson, each drawn at the starting parameters and with each
//! of that step's presets, with each plot `g` reaches, as the student would
//! see it (tall enough for the whole lesson pane): a number that shows one
//! ([`Giveaway`](crate::lesson::giveaway::Giveaway)) is a problem. A
//! formula exercise is not looked for: a number never answers it. A preset
//! that sets up the question's own "what if" (k four times larger) shows the
//! answer at the starting parameters, and is caught so.

use crate::app::{Action, Model, update};
use crate::lesson::giveaway::Giveaway;
use crate::lesson::{Lesson, Problem};

use super::plot;
use super::render;
use super::theme::Theme;

/// The frame checked: wide and tall, so the lesson pane needs no scrolling.
const WIDTH: u16 = 160;
const HEIGHT: u16 = 120;

/// A frame drawn with one plot: the plot's name and the frame's text.
type PlotFrame = (String, String);

/// One way a step is set up: its starting parameters or one of its presets.
struct Setup {
    /// "at the starting parameters", "with preset 'k = 160'".
    said: String,
    preset: Option<usize>,
}

/// The setups of step `s` of `lesson`.
fn setups(lesson: &Lesson, s: usize) -> Vec<Setup> {
    let presets = lesson.steps[s].presets.iter().enumerate();
    std::iter::once(Setup {
        said: "at the starting parameters".to_string(),
        preset: None,
    })
    .chain(presets.map(|(index, preset)| Setup {
        said: format!("with preset '{}'", preset.name),
        preset: Some(index),
    }))
    .collect()
}

/// Opens step `s` of lesson `l` in `model`, set up as `setup`.
fn set_up(model: &mut Model, l: usize, s: usize, setup: &Setup) {
    update(model, Action::OpenAt { lesson: l, step: s });
    if let Some(index) = setup.preset {
        update(model, Action::Preset(index));
    }
}

/// One problem per exercise and frame (step and setup) that shows its answer.
pub fn check(lessons: &[Lesson]) -> Vec<Problem> {
    let Some(mut model) = Model::new(lessons.to_vec()) else {
        return Vec::new();
    };
    let theme = Theme::new(false, false);
    let mut problems = Vec::new();
    for (l, lesson) in lessons.iter().enumerate() {
        // Each step's frames, drawn once: (step, setup said, the frame
        // with each plot `g` reaches, the step's own plot first).
        let mut frames: Vec<(usize, String, Vec<PlotFrame>)> = Vec::new();
        for s in 0..lesson.steps.len() {
            for setup in setups(lesson, s) {
                set_up(&mut model, l, s, &setup);
                let own = model.plot;
                let mut kinds = model.plots();
                kinds.sort_by_key(|&kind| kind != own);
                let plots = kinds
                    .into_iter()
                    .map(|kind| {
                        update(&mut model, Action::ShowPlot(kind));
                        let (buf, _) = render::frame(&model, &theme, WIDTH, HEIGHT);
                        (
                            plot::title(kind, model.lesson().inputs.kind()),
                            render::text(&buf),
                        )
                    })
                    .collect();
                frames.push((s, setup.said, plots));
            }
        }
        for (s, step) in lesson.steps.iter().enumerate() {
            // A formula exercise hides nothing (a number never answers it).
            let Some(exercise) = step.exercise.as_ref().filter(|e| !e.formula) else {
                continue;
            };
            let mut answers = Vec::new();
            for setup in setups(lesson, s) {
                set_up(&mut model, l, s, &setup);
                let scope = model.step().scope(model.graded_setting(model.step()));
                if let Ok(expected) = exercise.expected(&scope) {
                    answers.push((
                        setup.said,
                        Giveaway::new(vec![expected], exercise.tolerance),
                    ));
                }
            }
            let id = exercise.id.as_deref().unwrap_or(&step.title);
            for (t, said, plots) in frames.iter().filter(|(t, ..)| *t <= s) {
                let shown = answers.iter().find_map(|(answer_said, giveaway)| {
                    plots.iter().enumerate().find_map(|(p, (plot, frame))| {
                        frame.lines().find_map(|line| {
                            Some((answer_said, p, plot, line, giveaway.find(line)?))
                        })
                    })
                });
                let Some((answer_said, p, plot, line, column)) = shown else {
                    continue;
                };
                let excerpt: String = line
                    .chars()
                    .skip(column.saturating_sub(12))
                    .take(32)
                    .collect();
                let seen = if p == 0 {
                    said.clone()
                } else {
                    format!("{said}, plot '{plot}'")
                };
                let at = if *t == s {
                    seen
                } else {
                    format!("at step {} ({seen})", t + 1)
                };
                let whose = if answer_said == said {
                    String::new()
                } else {
                    format!(" {answer_said}")
                };
                problems.push(Problem {
                    file: lesson.file.clone(),
                    location: Some(exercise.at),
                    message: format!(
                        "{at}, the frame shows the answer of exercise '{id}'{whose} before it is earned: {}",
                        excerpt.trim()
                    ),
                });
            }
        }
    }
    problems
}
