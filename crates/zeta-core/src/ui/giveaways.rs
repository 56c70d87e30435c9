//! What `zeta check-lessons` checks on the frames themselves: that no open
//! exercise's answer can be read off the screen. For every value exercise,
//! its answers (at the lesson's starting parameters and with each preset
//! of its step) are searched for in the frames of every step of its
//! lesson, each drawn at the starting parameters and with each of that
//! step's presets, with each plot `g` reaches, as the student would see
//! them (tall enough for the whole lesson pane): a number that shows one
//! ([`Giveaway`](crate::lesson::giveaway::Giveaway)) is a problem. What
//! the masking hides is `?` in these frames; what it cannot hide (a
//! parameter, a plot tick, an answer at other parameters) is reported. In
//! the lessons with the same parameters, where masking hides the answer
//! at the starting values, the parameter panel is searched (a plot's
//! ticks there are another lesson's scale, not this answer).
//!
//! A preset kept back while an exercise is open (it uses a goal that
//! exercise's answer uses) is drawn as the student can first reach it:
//! with those exercises solved, so it is not searched for their answers.
//! A formula exercise is not looked for: a number never answers it. A
//! preset that sets up the question's own "what if" (k four times larger)
//! shows the answer at the starting parameters, and is caught so.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

use crate::app::{Action, Model, update};
use crate::lesson::giveaway::{Giveaway, Numbers};
use crate::lesson::{Lesson, Problem};

use super::layout;
use super::plot;
use super::render;
use super::theme::Theme;

/// The frame checked: wide and tall, so the lesson pane needs no scrolling.
const WIDTH: u16 = 160;
const HEIGHT: u16 = 120;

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

/// Step `s` of lesson `l` in a model made from `base`, set up as `setup`;
/// the steps whose exercises had to be solved first for its preset to
/// apply (see [`Model::preset_blockers`]).
fn set_up(base: &Model, l: usize, s: usize, setup: &Setup) -> (Model, Vec<usize>) {
    let mut model = base.clone();
    update(&mut model, Action::OpenAt { lesson: l, step: s });
    let Some(index) = setup.preset else {
        return (model, Vec::new());
    };
    let blockers: Vec<usize> = model
        .preset_blockers(index)
        .into_iter()
        .map(|(step, _)| step)
        .collect();
    if !blockers.is_empty() {
        let keys = blockers.iter().map(|&b| model.key_of(l, b)).collect();
        update(&mut model, Action::RestoreSolved(keys));
    }
    update(&mut model, Action::Preset(index));
    (model, blockers)
}

/// One line of a frame, with its numbers read once.
struct FrameLine {
    text: String,
    numbers: Numbers,
}

/// A step drawn one way, with every plot `g` reaches (its own first).
struct Frame {
    step: usize,
    said: String,
    /// (the plot's name, the frame's lines with numbers)
    plots: Vec<(String, Vec<FrameLine>)>,
    /// The parameter panel's lines.
    params: Vec<FrameLine>,
    /// The steps of the lesson whose exercises were solved to draw it.
    solved: Vec<usize>,
}

/// The lines of `text` that hold a number.
fn lines_of(text: &str) -> Vec<FrameLine> {
    text.lines()
        .map(|line| FrameLine {
            text: line.to_string(),
            numbers: Numbers::of(line),
        })
        .filter(|line| !line.numbers.is_empty())
        .collect()
}

/// The text of `buf` inside `rect`, a line per row.
fn region(buf: &Buffer, rect: Rect) -> String {
    let mut inside = Buffer::empty(Rect::new(0, 0, rect.width, rect.height));
    for y in 0..rect.height {
        for x in 0..rect.width {
            inside[(x, y)] = buf[(rect.x + x, rect.y + y)].clone();
        }
    }
    render::text(&inside)
}

/// Every frame of lesson `l`.
fn frames(base: &Model, theme: &Theme, l: usize) -> Vec<Frame> {
    let lesson = &base.lessons()[l];
    let mut frames = Vec::new();
    for s in 0..lesson.steps.len() {
        for setup in setups(lesson, s) {
            let (mut model, solved) = set_up(base, l, s, &setup);
            let own = model.plot;
            let mut kinds = model.plots();
            kinds.sort_by_key(|&kind| kind != own);
            let area = Rect::new(0, 0, WIDTH, HEIGHT);
            let mut params = Vec::new();
            let mut plots = Vec::new();
            for kind in kinds {
                update(&mut model, Action::ShowPlot(kind));
                let (buf, _) = render::frame(&model, theme, WIDTH, HEIGHT);
                if plots.is_empty()
                    && let Some(rect) = layout::panes(&model, area).params
                {
                    params = lines_of(&region(&buf, rect));
                }
                let title = plot::title(kind, model.lesson().inputs.kind());
                plots.push((title, lines_of(&render::text(&buf))));
            }
            frames.push(Frame {
                step: s,
                said: setup.said,
                plots,
                params,
                solved,
            });
        }
    }
    frames
}

/// The answers of the value exercise at step `s` of lesson `l`, at each
/// setup of its step that its own answer does not keep back.
fn answers(base: &Model, l: usize, s: usize) -> Vec<(String, Giveaway)> {
    let lesson = &base.lessons()[l];
    let Some(exercise) = lesson.steps[s].exercise.as_ref().filter(|e| !e.formula) else {
        return Vec::new();
    };
    setups(lesson, s)
        .into_iter()
        .filter_map(|setup| {
            let (model, solved) = set_up(base, l, s, &setup);
            if solved.contains(&s) {
                return None;
            }
            let scope = model.step().scope(model.graded_setting(model.step()));
            let expected = exercise.expected(&scope).ok()?;
            Some((
                setup.said,
                Giveaway::new(vec![expected], exercise.tolerance),
            ))
        })
        .collect()
}

/// Where a frame shows one of `answers`: (the answer's setup, the plot's
/// index and name, the line, the column); only in the parameter panel
/// when `params_only`.
fn shown<'a>(
    frame: &'a Frame,
    answers: &'a [(String, Giveaway)],
    params_only: bool,
) -> Option<(&'a str, usize, &'a str, &'a str, usize)> {
    let panel: Vec<(&str, &[FrameLine])> = vec![("", frame.params.as_slice())];
    let plots: Vec<(&str, &[FrameLine])> = if params_only {
        panel
    } else {
        frame
            .plots
            .iter()
            .map(|(name, lines)| (name.as_str(), lines.as_slice()))
            .collect()
    };
    answers.iter().find_map(|(answer_said, giveaway)| {
        plots.iter().enumerate().find_map(|(p, (plot, lines))| {
            lines.iter().find_map(|line| {
                let column = giveaway.find_in(&line.numbers)?;
                Some((answer_said.as_str(), p, *plot, line.text.as_str(), column))
            })
        })
    })
}

/// One problem per exercise and frame (step and setup, of its lesson or a
/// lesson with the same parameters) that shows its answer.
pub fn check(lessons: &[Lesson]) -> Vec<Problem> {
    let Some(base) = Model::new(lessons.to_vec()) else {
        return Vec::new();
    };
    let theme = Theme::new(false, false);
    let all: Vec<Vec<Frame>> = (0..lessons.len())
        .map(|l| frames(&base, &theme, l))
        .collect();
    let mut problems = Vec::new();
    for (l, lesson) in lessons.iter().enumerate() {
        for (s, step) in lesson.steps.iter().enumerate() {
            let Some(exercise) = step.exercise.as_ref() else {
                continue;
            };
            let answers = answers(&base, l, s);
            let id = exercise.id.as_deref().unwrap_or(&step.title);
            let seen_in = std::iter::once(l).chain(base.kin(l).iter().copied());
            for shown_in in seen_in {
                for frame in &all[shown_in] {
                    if shown_in == l && frame.solved.contains(&s) {
                        continue;
                    }
                    let params_only = shown_in != l;
                    let Some((answer_said, p, plot, line, column)) =
                        shown(frame, &answers, params_only)
                    else {
                        continue;
                    };
                    let excerpt: String = line
                        .chars()
                        .skip(column.saturating_sub(12))
                        .take(32)
                        .collect();
                    let seen = if p == 0 {
                        frame.said.clone()
                    } else {
                        format!("{}, plot '{plot}'", frame.said)
                    };
                    let at = match (shown_in == l, frame.step == s) {
                        (true, true) => seen,
                        (true, false) => format!("at step {} ({seen})", frame.step + 1),
                        (false, _) => format!(
                            "in lesson '{}' at step {} ({seen})",
                            lessons[shown_in].id,
                            frame.step + 1
                        ),
                    };
                    let whose = if answer_said == frame.said {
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
    }
    problems
}
