//! Each student's own numbers: a lesson's `[vary]` drawn as a pure
//! function of (seed, student id, lesson id, round), with the stable hash
//! and generator of [`random`], and kept only when it passes [`accept`];
//! otherwise drawn again, up to [`MAX_TRIES`] times, always in the same
//! order, so the same key gives the same numbers on any machine.
//!
//! The seed is an assignment's (its teacher's phrase) or, for practice,
//! empty; round 0 is a student's own numbers, rounds 1, 2, … the fresh
//! sets the practice key draws.

pub mod accept;
pub mod random;

use crate::lesson::mystery::Hidden;
use crate::lesson::record;
use crate::lesson::{Lesson, MeasuredRecord, Problem};

use random::Stream;

/// How many candidates a draw tries before the lesson counts as undrawable.
pub const MAX_TRIES: usize = 64;

/// The longest student id.
pub const MAX_STUDENT_ID: usize = 64;

/// Whose numbers: the teacher's seed (empty for practice) and the student.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Key {
    pub seed: String,
    pub student: String,
}

impl Key {
    /// The numbers of `student` for practice (`zeta --student ID`).
    pub fn practice(student: &str) -> Key {
        Key {
            seed: String::new(),
            student: student.to_string(),
        }
    }

    /// The numbers of `student` in an assignment seeded with `seed`.
    pub fn assignment(seed: &str, student: &str) -> Key {
        Key {
            seed: seed.to_string(),
            student: student.to_string(),
        }
    }

    /// The stream of `lesson`'s draw in `round`.
    pub fn stream(&self, lesson: &str, round: u32) -> Stream {
        Stream::new(&[&self.seed, &self.student, lesson, &round.to_string()])
    }
}

/// A student id as typed, checked: 1 to [`MAX_STUDENT_ID`] letters, digits
/// and `. _ - @ +` once the surrounding whitespace is trimmed. It names the
/// student's files, so nothing else is allowed.
pub fn student_id(text: &str) -> Result<String, String> {
    let id = text.trim();
    if id.is_empty() {
        return Err("a student id cannot be empty".to_string());
    }
    if id.chars().count() > MAX_STUDENT_ID {
        return Err(format!(
            "a student id has at most {MAX_STUDENT_ID} characters, got {}",
            id.chars().count()
        ));
    }
    if let Some(bad) = id
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || "._-@+".contains(*c)))
    {
        return Err(format!(
            "a student id has letters, digits and . _ - @ + only, not {:?}",
            bad
        ));
    }
    Ok(id.to_string())
}

/// Why a lesson could not be drawn.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Undrawable {
    pub lesson: String,
    /// Why the last candidate was refused.
    pub last: String,
}

impl std::fmt::Display for Undrawable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "lesson '{}' cannot be drawn: none of {MAX_TRIES} draws keeps it sound (the last: {})",
            self.lesson, self.last
        )
    }
}

impl std::error::Error for Undrawable {}

/// `lesson` at the numbers `key` draws for it in `round` (a lesson without
/// `[vary]` is returned as it is: the same for every student).
pub fn draw(lesson: &Lesson, key: &Key, round: u32) -> Result<Lesson, Undrawable> {
    let Some(vary) = &lesson.vary else {
        return Ok(lesson.clone());
    };
    let mut stream = key.stream(&lesson.id, round);
    let mut last = String::new();
    for _ in 0..MAX_TRIES {
        match candidate(lesson, vary, &mut stream) {
            Ok(drawn) => match accept::problem(&drawn) {
                None => return Ok(drawn),
                Some(why) => last = why,
            },
            Err(why) => last = why,
        }
    }
    Err(Undrawable {
        lesson: lesson.id.clone(),
        last,
    })
}

/// The next candidate of `stream`: the parameters' values, then the record
/// when it is drawn, then the lesson at them.
fn candidate(
    lesson: &Lesson,
    vary: &crate::lesson::Vary,
    stream: &mut Stream,
) -> Result<Lesson, String> {
    let texts = vary.texts(&lesson.inputs, stream)?;
    let mut base = lesson.clone();
    if vary.draws_record() {
        let hidden = Hidden::from_units(&mut || stream.unit());
        let measured = MeasuredRecord::identified(hidden.sampled(&mut || stream.unit()))?;
        record::replace(&mut base, measured)?;
    }
    base.started(texts, true).map_err(|e| e.to_string())
}

/// How many sample students `zeta check-lessons` draws each lesson for.
pub const CHECKED_STUDENTS: usize = 16;

/// The problems of `lessons` that cannot be drawn for one of
/// [`CHECKED_STUDENTS`] sample students (`check-1`, … with the practice
/// seed), each at the lesson's `[vary]`.
pub fn check(lessons: &[Lesson]) -> Vec<Problem> {
    lessons
        .iter()
        .filter_map(|lesson| {
            let vary = lesson.vary.as_ref()?;
            let undrawable = (1..=CHECKED_STUDENTS).find_map(|n| {
                let student = format!("check-{n}");
                draw(lesson, &Key::practice(&student), 0)
                    .err()
                    .map(|e| (student, e))
            })?;
            let (student, error) = undrawable;
            Some(Problem {
                file: lesson.file.clone(),
                location: Some(vary.at),
                message: format!(
                    "[vary]: no draw of the {MAX_TRIES} tried for student {student} keeps the lesson sound; the last: {}",
                    error.last
                ),
            })
        })
        .collect()
}

/// Every lesson of `lessons` drawn for `key` (round 0), or the first that
/// cannot be.
pub fn draw_all(lessons: &[Lesson], key: &Key) -> Result<Vec<Lesson>, Undrawable> {
    lessons.iter().map(|lesson| draw(lesson, key, 0)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn student_ids_are_trimmed_and_kept_to_safe_characters() {
        assert_eq!(student_id("  s123 ").unwrap(), "s123");
        assert_eq!(student_id("ana.lee@uni.edu").unwrap(), "ana.lee@uni.edu");
        assert!(student_id("").is_err());
        assert!(student_id("a/b").unwrap_err().contains("'/'"));
        assert!(student_id("a b").is_err());
        assert!(
            student_id(&"x".repeat(65))
                .unwrap_err()
                .contains("at most 64")
        );
    }
}
