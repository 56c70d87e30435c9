//! An assignment: a TOML file a teacher writes (docs/assignments.md) naming
//! the exercises it counts, the seed every student's numbers are drawn
//! from and how many answers count. Read here from its text, checked
//! against the lessons it draws on (the built-in ones, or the teacher's
//! folder its `lessons` names, which the front end reads); every problem is
//! reported at its `file:line:column`.

pub mod drawn;

use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use crate::lesson::{Lesson, Problem, Source};

/// The most answers an exercise may count.
pub const MAX_ATTEMPTS: i64 = 100;

/// The longest seed, in characters.
pub const MAX_SEED: usize = 200;

/// An assignment file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AssignmentFile {
    pub id: Spanned<String>,
    pub title: Spanned<String>,
    pub seed: Option<Spanned<String>>,
    pub exercises: Spanned<Vec<Spanned<String>>>,
    pub attempts: Spanned<i64>,
    pub due: Option<String>,
    /// A folder of the teacher's own lessons, relative to the file.
    pub lessons: Option<Spanned<String>>,
}

/// A checked assignment.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Assignment {
    pub id: String,
    pub title: String,
    /// The teacher's phrase: with a student id, it draws that student's numbers.
    pub seed: String,
    /// The exercises it counts, as `lesson/exercise`, in the order written
    /// (a whole lesson: its exercises in step order).
    pub exercises: Vec<String>,
    /// How many answers count for each exercise (at least 1).
    pub attempts: u32,
    /// When it is due, as written (shown, not enforced).
    pub due: Option<String>,
}

impl Assignment {
    /// Whether one of the exercises it counts is in lesson `id`.
    pub fn counts_lesson(&self, id: &str) -> bool {
        self.exercises
            .iter()
            .any(|e| e.split_once('/').is_some_and(|(lesson, _)| lesson == id))
    }
}

/// The assignment file in `source`, or the first problem of its TOML
/// (syntax, an unknown or missing field, a value of the wrong type).
pub fn parse(source: &Source) -> Result<AssignmentFile, Problem> {
    toml::from_str::<AssignmentFile>(&source.text).map_err(|error| {
        let location = error.span().map(|span| source.location(span.start));
        source.problem(location, error.message().trim_end())
    })
}

/// `file` checked against `lessons` (those its `lessons` folder holds, or
/// the built-in ones): every problem, each where it is written.
pub fn check(
    source: &Source,
    file: &AssignmentFile,
    lessons: &[Lesson],
) -> Result<Assignment, Vec<Problem>> {
    let mut problems = Vec::new();
    let mut at = |span: Range<usize>, message: String| {
        problems.push(source.problem_at(span.start, message));
    };
    let id = file.id.get_ref();
    if id.is_empty()
        || !id
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
    {
        at(
            file.id.span(),
            format!(
                "the id '{id}' must be lowercase letters, digits and '-' (it names the hand-ins)"
            ),
        );
    }
    if file.title.get_ref().trim().is_empty() {
        at(file.title.span(), "the title is empty".to_string());
    }
    let seed = match &file.seed {
        None => {
            problems.push(source.problem_at(
                0,
                "the assignment has no seed: add seed = \"a phrase of your own\" (with each student's id it draws their numbers)",
            ));
            String::new()
        }
        Some(seed) => {
            let text = seed.get_ref();
            if text.trim().is_empty() {
                problems.push(source.problem_at(
                    seed.span().start,
                    "the seed is empty: write a phrase of your own",
                ));
            } else if text.chars().count() > MAX_SEED {
                problems.push(source.problem_at(
                    seed.span().start,
                    format!("the seed has at most {MAX_SEED} characters"),
                ));
            }
            text.clone()
        }
    };
    let attempts = *file.attempts.get_ref();
    if !(1..=MAX_ATTEMPTS).contains(&attempts) {
        problems.push(source.problem_at(
            file.attempts.span().start,
            format!("attempts must be from 1 to {MAX_ATTEMPTS}, got {attempts}"),
        ));
    }
    let exercises = exercises(source, &file.exercises, lessons, &mut problems);
    if !problems.is_empty() {
        return Err(problems);
    }
    Ok(Assignment {
        id: id.clone(),
        title: file.title.get_ref().clone(),
        seed,
        exercises,
        attempts: attempts as u32,
        due: file.due.clone(),
    })
}

/// The exercises named by `written` (`lesson/exercise` or a whole
/// `lesson`), each once, in order; a name that is no exercise, of a lesson
/// whose numbers do not vary, or given twice is a problem.
fn exercises(
    source: &Source,
    written: &Spanned<Vec<Spanned<String>>>,
    lessons: &[Lesson],
    problems: &mut Vec<Problem>,
) -> Vec<String> {
    let mut keys: Vec<String> = Vec::new();
    if written.get_ref().is_empty() {
        problems.push(source.problem_at(
            written.span().start,
            "exercises is empty: name at least one (\"underdamped/caption-zeta\", or a whole lesson \"underdamped\")",
        ));
    }
    for name in written.get_ref() {
        let text = name.get_ref();
        let start = name.span().start;
        let (lesson_id, exercise_id) = match text.split_once('/') {
            Some((lesson, exercise)) => (lesson, Some(exercise)),
            None => (text.as_str(), None),
        };
        let Some(lesson) = lessons.iter().find(|l| l.id == lesson_id) else {
            let known: Vec<&str> = lessons.iter().map(|l| l.id.as_str()).collect();
            problems.push(source.problem_at(
                start,
                format!(
                    "no lesson '{lesson_id}' (the lessons: {})",
                    known.join(", ")
                ),
            ));
            continue;
        };
        if lesson.vary.is_none() {
            problems.push(source.problem_at(
                start,
                format!("lesson '{lesson_id}' declares no [vary]: every student would have the same numbers"),
            ));
            continue;
        }
        let ids: Vec<&str> = lesson
            .steps
            .iter()
            .filter_map(|step| step.exercise.as_ref()?.id.as_deref())
            .collect();
        let named: Vec<&str> = match exercise_id {
            Some(exercise) if ids.contains(&exercise) => vec![exercise],
            Some(exercise) => {
                problems.push(source.problem_at(
                    start,
                    format!(
                        "lesson '{lesson_id}' has no exercise '{exercise}' (its exercises: {})",
                        ids.join(", ")
                    ),
                ));
                continue;
            }
            None => ids,
        };
        for exercise in named {
            let key = format!("{lesson_id}/{exercise}");
            if keys.contains(&key) {
                problems.push(source.problem_at(start, format!("{key} is named twice")));
            } else {
                keys.push(key);
            }
        }
    }
    keys
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::loader;

    fn checked(text: &str) -> Result<Assignment, Vec<String>> {
        let source = Source::new("hw.toml".to_string(), text.to_string());
        let file = parse(&source).map_err(|p| vec![p.to_string()])?;
        let lessons = loader::load_embedded().unwrap();
        check(&source, &file, &lessons).map_err(|ps| ps.iter().map(|p| p.to_string()).collect())
    }

    #[test]
    fn whole_lessons_expand_to_their_exercises_in_order() {
        let assignment = checked(
            "id = \"hw1\"\ntitle = \"Damping\"\nseed = \"autumn\"\nattempts = 2\nexercises = [\"underdamped/caption-zeta\", \"critical-damping\"]\n",
        )
        .unwrap();
        assert_eq!(assignment.exercises[0], "underdamped/caption-zeta");
        assert!(assignment.exercises.len() > 1);
        assert!(
            assignment.exercises[1..]
                .iter()
                .all(|e| e.starts_with("critical-damping/"))
        );
        assert_eq!(assignment.attempts, 2);
    }

    #[test]
    fn each_problem_is_named_where_it_is_written() {
        let problems = checked(
            "id = \"Hw 1\"\ntitle = \"x\"\nattempts = 0\nexercises = [\"nosuch/x\", \"underdamped/nosuch\", \"underdamped/caption-zeta\", \"underdamped/caption-zeta\"]\n",
        )
        .unwrap_err();
        assert_eq!(problems.len(), 6, "{problems:?}");
        assert!(problems[0].starts_with("hw.toml:1:6: the id 'Hw 1'"));
        assert!(problems[1].starts_with("hw.toml:1:1: the assignment has no seed"));
        assert_eq!(
            problems[2],
            "hw.toml:3:12: attempts must be from 1 to 100, got 0"
        );
        assert!(problems[3].starts_with("hw.toml:4:14: no lesson 'nosuch'"));
        assert!(
            problems[4].starts_with("hw.toml:4:26: lesson 'underdamped' has no exercise 'nosuch'")
        );
        assert_eq!(
            problems[5],
            "hw.toml:4:76: underdamped/caption-zeta is named twice"
        );
        let unknown = checked("id = \"a\"\ntitle = \"t\"\nseed = \"s\"\nattempts = 1\nexercises = [\"roots\"]\nmark = 3\n").unwrap_err();
        assert!(
            unknown[0].starts_with("hw.toml:6:1: unknown field `mark`"),
            "{unknown:?}"
        );
    }
}
