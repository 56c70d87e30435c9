//! What a frame must not show while exercises are open: the answer of every
//! open value exercise of the lesson (before and after the current step,
//! each at the live parameters in its own step's scope), the answers of the
//! open value exercises of the lessons that share the lesson's parameters
//! (each at its own lesson's starting values, where a student lands on
//! opening it), the goals those answers use, and the formulas of the step
//! that state an open formula exercise's answer.
//!
//! What does not change with the live parameters is worked out once, when
//! the workbook opens ([`Answers::new`]): the other lessons' answers at
//! their starting values and which formulas state which formula answers.
//! Per frame only the current lesson's open exercises are evaluated.

use crate::expr::Token;
use crate::lesson::giveaway::Giveaway;
use crate::lesson::{Exercise, Lesson, display_name};

/// An exercise: its lesson and step (indices).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Place {
    pub lesson: usize,
    pub step: usize,
}

/// One value exercise's answer at its lesson's starting values.
#[derive(Debug, Clone, PartialEq)]
struct StartAnswer {
    step: usize,
    value: f64,
    tolerance: f64,
}

/// A formula (step, index) that states the answer of the formula exercise
/// at step `exercise` of the same lesson.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct StatedFormula {
    step: usize,
    formula: usize,
    exercise: usize,
}

/// What masking needs that the live parameters do not change, per lesson.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Answers {
    /// The value answers at the lesson's starting values.
    at_start: Vec<Vec<StartAnswer>>,
    /// The formulas that state a formula exercise's answer.
    stated: Vec<Vec<StatedFormula>>,
    /// For each lesson, the other lessons with the same parameters (their
    /// names, in order, and the same record): the same numbers appear there.
    kin: Vec<Vec<usize>>,
}

impl Answers {
    /// Works out, for every lesson, its value answers at its starting
    /// values, the formulas that state its formula answers and its kin.
    pub fn new(lessons: &[Lesson]) -> Answers {
        let at_start = lessons.iter().map(start_answers).collect();
        let stated = lessons.iter().map(stated_formulas).collect();
        let same =
            |a: &Lesson, b: &Lesson| a.inputs.names() == b.inputs.names() && a.record == b.record;
        let kin = lessons
            .iter()
            .enumerate()
            .map(|(l, lesson)| {
                (0..lessons.len())
                    .filter(|&other| other != l && same(lesson, &lessons[other]))
                    .collect()
            })
            .collect();
        Answers {
            at_start,
            stated,
            kin,
        }
    }

    /// The lessons that share lesson `l`'s parameters.
    pub fn kin(&self, l: usize) -> &[usize] {
        self.kin.get(l).map_or(&[], Vec::as_slice)
    }

    /// The value answers of lesson `l` at its starting values, each with
    /// its step and tolerance: `(step, value, tolerance)`.
    pub fn at_start(&self, l: usize) -> impl Iterator<Item = (usize, f64, f64)> + '_ {
        self.at_start
            .get(l)
            .into_iter()
            .flatten()
            .map(|a| (a.step, a.value, a.tolerance))
    }

    /// The formulas (index) of step `s` of lesson `l` that state the
    /// answer of a formula exercise of the lesson, with that exercise's step.
    pub fn stated_at(&self, l: usize, s: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.stated
            .get(l)
            .into_iter()
            .flatten()
            .filter(move |f| f.step == s)
            .map(|f| (f.formula, f.exercise))
    }
}

/// Each value exercise's answer at `lesson`'s starting values (where it
/// has one).
fn start_answers(lesson: &Lesson) -> Vec<StartAnswer> {
    lesson
        .steps
        .iter()
        .enumerate()
        .filter_map(|(step, s)| {
            let exercise = s.exercise.as_ref().filter(|e| !e.formula)?;
            let value = exercise.expected(&s.scope(&lesson.start)).ok()?;
            Some(StartAnswer {
                step,
                value,
                tolerance: exercise.tolerance,
            })
        })
        .collect()
}

/// Every formula of `lesson` whose right side, typed as the answer of one
/// of its formula exercises, would be graded right (at the starting
/// values, where it is written in the names the question gives).
fn stated_formulas(lesson: &Lesson) -> Vec<StatedFormula> {
    let mut stated = Vec::new();
    for (e, step) in lesson.steps.iter().enumerate() {
        let Some(exercise) = step.exercise.as_ref().filter(|e| e.formula) else {
            continue;
        };
        let scope = step.scope(&lesson.start);
        for (s, other) in lesson.steps.iter().enumerate() {
            for (f, formula) in other.formulas.iter().enumerate() {
                if formula.plus_minus().is_none() && exercise.answered_by(formula.expr(), &scope) {
                    stated.push(StatedFormula {
                        step: s,
                        formula: f,
                        exercise: e,
                    });
                }
            }
        }
    }
    stated
}

/// What one frame hides.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mask {
    /// The hidden values; each one's source is an index into `places`.
    pub giveaway: Giveaway,
    /// The open exercise each source is.
    pub places: Vec<Place>,
    /// The formulas (index) of the current step that state an open
    /// formula exercise's answer, with its source.
    pub formulas: Vec<(usize, usize)>,
    /// The goals the readouts leave out, each with the source of an open
    /// exercise whose answer uses it.
    pub goals: Vec<(String, usize)>,
}

impl Mask {
    /// The source of the exercise at `place`, added if new.
    pub fn source(&mut self, place: Place) -> usize {
        match self.places.iter().position(|&p| p == place) {
            Some(source) => source,
            None => {
                self.places.push(place);
                self.places.len() - 1
            }
        }
    }

    /// Whether nothing is hidden.
    pub fn is_empty(&self) -> bool {
        self.giveaway.is_empty() && self.formulas.is_empty() && self.goals.is_empty()
    }

    /// The source the goal `name` is left out for, if it is.
    pub fn hides_goal(&self, name: &str) -> Option<usize> {
        self.goals
            .iter()
            .find(|(goal, _)| goal == name)
            .map(|&(_, source)| source)
    }

    /// Whether formula `index` of the current step is hidden.
    pub fn hides_formula(&self, index: usize) -> Option<usize> {
        self.formulas
            .iter()
            .find(|(f, _)| *f == index)
            .map(|&(_, source)| source)
    }
}

/// The one line a step says when it hides what the exercise at `place`
/// gives, seen from lesson `here` (indices): "step 7's exercise gives
/// c_design: solve it or reveal it (R) to see it here", or, from another
/// lesson, "lesson 7's step 2 gives ζ: solve it or reveal it there to see
/// it here".
pub fn why_hidden(lessons: &[Lesson], here: usize, place: Place) -> String {
    let lesson = &lessons[place.lesson];
    let goals: Vec<&str> = lesson
        .inputs
        .goals()
        .iter()
        .map(|g| g.name.as_str())
        .collect();
    let gives = lesson.steps[place.step].exercise.as_ref().map_or_else(
        || "asks for what is shown as ?".to_string(),
        |e| gives(e, &goals),
    );
    if place.lesson == here {
        format!(
            "step {}'s exercise {gives}: solve it or reveal it (R) to see it here",
            place.step + 1
        )
    } else {
        format!(
            "lesson {}'s step {} {gives}: solve it or reveal it there to see it here",
            place.lesson + 1,
            place.step + 1
        )
    }
}

/// What an exercise gives away, in a few words: "gives c_design" when its
/// answer is one name, "uses c1_min" when it uses a goal of the lesson
/// (`goals`), "gives ζ" when it names what it asks for, else "asks for the
/// number shown as ?" (or "a formula").
fn gives(exercise: &Exercise, goals: &[&str]) -> String {
    if exercise.formula {
        return "asks for a formula shown as ?".to_string();
    }
    if let [Token::Var(name)] = exercise.answer.rpn() {
        return format!("gives {}", display_name(name));
    }
    let used = exercise.answer.variables();
    let goal = used.iter().find(|name| goals.contains(&name.as_str()));
    match (goal, &exercise.asks) {
        (Some(goal), _) => format!("uses {}", display_name(goal)),
        (None, Some(asked)) => format!("gives {}", display_name(asked)),
        (None, None) => "asks for the number shown as ?".to_string(),
    }
}
