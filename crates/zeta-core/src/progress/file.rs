//! The text of a progress file: a JSON object with `format_version`,
//! `lesson`, `step` (from 1), `solved` and `revealed` (exercise keys,
//! opaque here).
//!
//! It is read leniently, so that nothing the student earned is lost to a
//! detail: a position that cannot be used is reported, not fatal; fields
//! this zeta does not know are kept and written back; only a file that is
//! not a progress object at all, or comes from a newer zeta, is refused.

use std::collections::BTreeSet;
use std::fmt;
use std::io;

use serde_json::{Map, Value};

use super::Progress;

/// The version of the file format this build reads and writes.
pub const FORMAT_VERSION: u64 = 1;

/// A progress file of this format, as far as it is usable.
#[derive(Debug, Clone, PartialEq)]
pub struct Saved {
    /// The lesson id and step (from 1), or why the file's cannot be used.
    pub position: Result<(String, usize), String>,
    /// The solved exercises: every string of `solved`.
    pub solved: BTreeSet<String>,
    /// The exercises whose answer was revealed: every string of `revealed`.
    pub revealed: BTreeSet<String>,
    /// The fields this zeta does not know, written back as they are.
    pub extra: Map<String, Value>,
    /// How many entries of `solved` and `revealed` are not strings (1 for
    /// each that is not a list): what a rewrite would drop.
    pub dropped: usize,
}

/// Why a progress file cannot be used.
#[derive(Debug)]
pub enum LoadError {
    Unreadable(io::Error),
    Empty,
    /// Not UTF-8, not JSON, truncated, not an object, or no usable
    /// `format_version`.
    Malformed(String),
    /// Written by a newer zeta: never rewritten by this one.
    Newer(u64),
}

impl LoadError {
    /// Whether the file is damaged: nothing in it can be used, so it is
    /// set aside (kept under another name) before being replaced.
    pub fn is_damaged(&self) -> bool {
        matches!(self, LoadError::Empty | LoadError::Malformed(_))
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Unreadable(error) => write!(f, "{error}"),
            LoadError::Empty => f.write_str("the file is empty"),
            LoadError::Malformed(detail) => write!(f, "{detail}"),
            LoadError::Newer(found) => write!(
                f,
                "it has format version {found}, from a newer zeta; this one reads version {FORMAT_VERSION}"
            ),
        }
    }
}

impl std::error::Error for LoadError {}

/// Parses the bytes of a progress file.
pub fn parse(bytes: &[u8]) -> Result<Saved, LoadError> {
    let text = std::str::from_utf8(bytes)
        .map_err(|_| LoadError::Malformed("the file is not UTF-8 text".into()))?;
    if text.trim().is_empty() {
        return Err(LoadError::Empty);
    }
    let value: Value =
        serde_json::from_str(text).map_err(|error| LoadError::Malformed(error.to_string()))?;
    let Value::Object(mut fields) = value else {
        return Err(LoadError::Malformed("the file is not a JSON object".into()));
    };
    match fields.remove("format_version") {
        None => return Err(LoadError::Malformed("no format_version".into())),
        Some(version) => match version.as_u64() {
            Some(FORMAT_VERSION) => {}
            Some(newer) if newer > FORMAT_VERSION => return Err(LoadError::Newer(newer)),
            _ => {
                return Err(LoadError::Malformed(format!(
                    "format_version {version} is not a version of zeta's"
                )));
            }
        },
    }
    let position = position(fields.remove("lesson"), fields.remove("step"));
    let (solved, dropped_solved) = keys(fields.remove("solved"));
    let (revealed, dropped_revealed) = keys(fields.remove("revealed"));
    Ok(Saved {
        position,
        solved,
        revealed,
        extra: fields,
        dropped: dropped_solved + dropped_revealed,
    })
}

/// The lesson (a string) and step (a whole number from 1), or why not.
fn position(lesson: Option<Value>, step: Option<Value>) -> Result<(String, usize), String> {
    let lesson = match lesson {
        Some(Value::String(id)) => id,
        Some(other) => return Err(format!("lesson {other} is not a lesson id")),
        None => return Err("no lesson is named".into()),
    };
    match step {
        Some(value) => match value.as_u64().map(usize::try_from) {
            Some(Ok(0)) => Err("step 0 does not exist".into()),
            Some(Ok(step)) => Ok((lesson, step)),
            _ => Err(format!("step {value} is not a step number")),
        },
        None => Err("no step is given".into()),
    }
}

/// The strings of a list of exercise keys, and how many entries were not strings.
fn keys(list: Option<Value>) -> (BTreeSet<String>, usize) {
    match list {
        None => (BTreeSet::new(), 0),
        Some(Value::Array(entries)) => {
            let total = entries.len();
            let keys: Vec<String> = entries
                .into_iter()
                .filter_map(|entry| match entry {
                    Value::String(key) => Some(key),
                    _ => None,
                })
                .collect();
            let dropped = total - keys.len();
            (keys.into_iter().collect(), dropped)
        }
        Some(_) => (BTreeSet::new(), 1),
    }
}

/// The text of a progress file, ending in a newline: `progress` and the
/// fields of `extra` that are not this format's own.
pub fn to_text(progress: &Progress, extra: &Map<String, Value>) -> String {
    let mut fields = extra.clone();
    fields.insert("format_version".into(), FORMAT_VERSION.into());
    fields.insert("lesson".into(), progress.lesson.clone().into());
    fields.insert("step".into(), progress.step.into());
    fields.insert(
        "solved".into(),
        progress.solved.iter().cloned().collect::<Vec<_>>().into(),
    );
    fields.insert(
        "revealed".into(),
        progress.revealed.iter().cloned().collect::<Vec<_>>().into(),
    );
    // Serializing a JSON value cannot fail.
    serde_json::to_string_pretty(&Value::Object(fields)).unwrap_or_default() + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    fn progress() -> Progress {
        Progress {
            lesson: "underdamped".into(),
            step: 3,
            solved: ["underdamped/The envelope".to_string()].into(),
            revealed: ["underdamped/caption-zeta".to_string()].into(),
        }
    }

    #[test]
    fn text_round_trips_with_the_fields_it_does_not_know() {
        let mut extra = Map::new();
        extra.insert("theme".into(), "dark".into());
        let text = to_text(&progress(), &extra);
        assert!(text.contains("\"format_version\": 1"), "{text}");
        let saved = parse(text.as_bytes()).expect("it parses");
        assert_eq!(saved.position, Ok(("underdamped".into(), 3)));
        assert_eq!(saved.solved, progress().solved);
        assert_eq!(saved.revealed, progress().revealed);
        assert_eq!(saved.extra, extra);
        assert_eq!(saved.dropped, 0);
    }

    #[test]
    fn a_bad_position_loses_only_the_position() {
        let cases = [
            (r#""lesson": "x", "step": 0"#, "step 0 does not exist"),
            (
                r#""lesson": "x", "step": -1"#,
                "step -1 is not a step number",
            ),
            (
                r#""lesson": "x", "step": 1.5"#,
                "step 1.5 is not a step number",
            ),
            (
                r#""lesson": "x", "step": "2""#,
                r#"step "2" is not a step number"#,
            ),
            (r#""lesson": "x""#, "no step is given"),
            (r#""lesson": 5, "step": 1"#, "lesson 5 is not a lesson id"),
            (r#""step": 1"#, "no lesson is named"),
        ];
        for (fields, why) in cases {
            let text = format!(r#"{{"format_version": 1, {fields}, "solved": ["a/b"]}}"#);
            let saved = parse(text.as_bytes()).expect("it parses");
            assert_eq!(saved.position, Err(why.to_string()), "{text}");
            assert_eq!(saved.solved, ["a/b".to_string()].into(), "{text}");
        }
    }

    #[test]
    fn solved_entries_that_are_not_keys_are_counted() {
        let text =
            r#"{"format_version": 1, "lesson": "x", "step": 1, "solved": ["a", 3, null, "b"]}"#;
        let saved = parse(text.as_bytes()).expect("it parses");
        assert_eq!(saved.solved, ["a".to_string(), "b".to_string()].into());
        assert_eq!(saved.dropped, 2);
        let text = r#"{"format_version": 1, "lesson": "x", "step": 1, "solved": "a"}"#;
        assert_eq!(parse(text.as_bytes()).map(|s| s.dropped).ok(), Some(1));
    }

    #[test]
    fn unusable_files_say_why_and_which_are_damaged() {
        let cases: [(&[u8], &str, bool); 8] = [
            (b"", "the file is empty", true),
            (b"  \n", "the file is empty", true),
            (
                b"{\"format_version\": 1, \"lesson\": \"roots\"",
                "EOF",
                true,
            ),
            (b"not json", "expected", true),
            (b"\xff\x00", "not UTF-8", true),
            (b"[1, 2]", "not a JSON object", true),
            (
                b"{\"lesson\": \"x\", \"step\": 1}",
                "no format_version",
                true,
            ),
            (
                b"{\"format_version\": 2}",
                "format version 2, from a newer zeta",
                false,
            ),
        ];
        for (bytes, reason, damaged) in cases {
            match parse(bytes) {
                Ok(saved) => panic!("{bytes:?} parsed as {saved:?}"),
                Err(error) => {
                    assert!(
                        error.to_string().contains(reason),
                        "{bytes:?}: {error} should mention {reason:?}"
                    );
                    assert_eq!(error.is_damaged(), damaged, "{bytes:?}");
                }
            }
        }
        for version in ["0", "-1", "1.5", "\"1\""] {
            let text = format!("{{\"format_version\": {version}}}");
            assert!(
                matches!(parse(text.as_bytes()), Err(LoadError::Malformed(m)) if m.contains("not a version")),
                "{text}"
            );
        }
    }
}
