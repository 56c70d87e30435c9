//! What `zeta check-lessons` checks on the frames themselves: that no open
//! exercise's answer can be read off the screen. For every exercise, at
//! the lesson's starting parameters and with each preset of its step, the
//! step is drawn as the student would see it (tall enough for the whole
//! lesson pane) and searched for a number that shows the expected value
//! ([`Giveaway`](crate::lesson::giveaway::Giveaway)).

use crate::app::{Action, Model, update};
use crate::lesson::giveaway::Giveaway;
use crate::lesson::{Lesson, Problem};

use super::render;
use super::theme::Theme;

/// The frame checked: wide and tall, so the lesson pane needs no scrolling.
const WIDTH: u16 = 160;
const HEIGHT: u16 = 120;

/// One problem per exercise and setting whose frame shows its answer.
pub fn check(lessons: &[Lesson]) -> Vec<Problem> {
    let Some(mut model) = Model::new(lessons.to_vec()) else {
        return Vec::new();
    };
    let theme = Theme::new(false, false);
    let mut problems = Vec::new();
    for (l, lesson) in lessons.iter().enumerate() {
        for (s, step) in lesson.steps.iter().enumerate() {
            let Some(exercise) = &step.exercise else {
                continue;
            };
            let settings = std::iter::once(None).chain((0..step.presets.len()).map(Some));
            for preset in settings {
                update(&mut model, Action::OpenAt { lesson: l, step: s });
                let at = match preset {
                    None => "at the starting parameters".to_string(),
                    Some(index) => {
                        update(&mut model, Action::Preset(index));
                        format!("with preset '{}'", step.presets[index].name)
                    }
                };
                let scope = model.step().scope(model.setting());
                let Ok(expected) = exercise.expected(&scope) else {
                    continue;
                };
                let (buf, _) = render::frame(&model, &theme, WIDTH, HEIGHT);
                let frame = render::text(&buf);
                let giveaway = Giveaway::new(vec![expected], exercise.tolerance);
                let shown = frame
                    .lines()
                    .find_map(|line| Some((line, giveaway.find(line)?)));
                if let Some((line, column)) = shown {
                    let excerpt: String = line
                        .chars()
                        .skip(column.saturating_sub(12))
                        .take(32)
                        .collect();
                    problems.push(Problem {
                        file: lesson.file.clone(),
                        location: Some(exercise.at),
                        message: format!(
                            "{at}, the frame shows the answer of exercise '{}' before it is earned: {}",
                            exercise.id.as_deref().unwrap_or(&step.title),
                            excerpt.trim()
                        ),
                    });
                }
            }
        }
    }
    problems
}
