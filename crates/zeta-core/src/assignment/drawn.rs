//! One student's side of an assignment: the lessons drawn from the
//! assignment's seed and the student's id, each exercise found in them,
//! and the answer key (each exercise's parameters as drawn and its
//! expected answer there).

use crate::draw::{self, Key, Undrawable};
use crate::lesson::{Exercise, Lesson, Step};

use super::Assignment;

/// An exercise of the assignment in the student's drawn lesson.
#[derive(Debug, Clone, Copy)]
pub struct Found<'a> {
    pub lesson: &'a Lesson,
    /// The index of its step.
    pub step: usize,
    pub exercise: &'a Exercise,
}

impl Found<'_> {
    pub fn step(&self) -> &Step {
        &self.lesson.steps[self.step]
    }
}

/// What one exercise's key says.
#[derive(Debug, Clone, PartialEq)]
pub enum Answer {
    /// A value answer at the student's starting values, and its unit.
    Value { value: f64, unit: String },
    /// A formula answer, as the lesson writes it.
    Formula(String),
    /// No value at the student's starting values (a draw keeps none such,
    /// so only a lesson changed since could give it): why.
    Undefined(String),
}

/// One exercise of the key.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyEntry {
    /// `lesson/exercise`.
    pub id: String,
    /// The lesson's input parameters as drawn, in its panel's order.
    pub params: Vec<(String, f64)>,
    pub answer: Answer,
}

/// The lessons of `assignment` (those its exercises are in) drawn for
/// `student` from its seed.
pub fn lessons(
    assignment: &Assignment,
    lessons: &[Lesson],
    student: &str,
) -> Result<Vec<Lesson>, Undrawable> {
    let key = Key::assignment(&assignment.seed, student);
    lessons
        .iter()
        .filter(|lesson| assignment.counts_lesson(&lesson.id))
        .map(|lesson| draw::draw(lesson, &key, 0))
        .collect()
}

/// Exercise `id` (`lesson/exercise`) in `lessons`.
pub fn find<'a>(lessons: &'a [Lesson], id: &str) -> Option<Found<'a>> {
    let (lesson_id, exercise_id) = id.split_once('/')?;
    let lesson = lessons.iter().find(|l| l.id == lesson_id)?;
    lesson.steps.iter().enumerate().find_map(|(step, s)| {
        let exercise = s.exercise.as_ref()?;
        (exercise.id.as_deref() == Some(exercise_id)).then_some(Found {
            lesson,
            step,
            exercise,
        })
    })
}

/// The answer key of `assignment` for the student whose drawn lessons are
/// `drawn`, in the assignment's order.
pub fn key(assignment: &Assignment, drawn: &[Lesson]) -> Vec<KeyEntry> {
    assignment
        .exercises
        .iter()
        .filter_map(|id| {
            let found = find(drawn, id)?;
            let start = &found.lesson.start;
            let answer = if found.exercise.formula {
                Answer::Formula(found.exercise.answer.source().trim().to_string())
            } else {
                match found.exercise.expected(&found.step().scope(start)) {
                    Ok(value) => Answer::Value {
                        value,
                        unit: found.exercise.unit.clone(),
                    },
                    Err(error) => Answer::Undefined(error.message().to_string()),
                }
            };
            Some(KeyEntry {
                id: id.clone(),
                params: start.values().to_vec(),
                answer,
            })
        })
        .collect()
}
