//! The text of a progress file: a JSON object with `format_version`,
//! `lesson`, `step` (from 1), `solved` and `revealed` (exercise keys,
//! opaque here).
//!
//! It is read leniently, so that nothing the student earned is lost to a
//! detail: a position that cannot be used is reported, not fatal; fields
//! this zeta does not know are kept and written back; only a file that is
//! not a progress object at all, or comes from a newer zeta, is refused.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::io;

use serde_json::Value;
use serde_json::value::RawValue;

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
    pub extra: Extra,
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

/// Parses the bytes of a progress file. Only this format's own fields are
/// parsed into values; every other field is kept as the JSON text it is
/// (nested as deeply as it likes: serde_json's depth limit applies to
/// values, not to the raw text it skips), so no field zeta does not know
/// can make the file unusable.
pub fn parse(bytes: &[u8]) -> Result<Saved, LoadError> {
    let text = std::str::from_utf8(bytes)
        .map_err(|_| LoadError::Malformed("the file is not UTF-8 text".into()))?;
    if text.trim().is_empty() {
        return Err(LoadError::Empty);
    }
    if !text.trim_start().starts_with('{') {
        let why = match serde_json::from_str::<serde::de::IgnoredAny>(text) {
            Ok(_) => "the file is not a JSON object".into(),
            Err(error) => error.to_string(),
        };
        return Err(LoadError::Malformed(why));
    }
    let mut fields: BTreeMap<String, Box<RawValue>> =
        serde_json::from_str(text).map_err(|error| LoadError::Malformed(error.to_string()))?;
    let mut known = |name: &str| fields.remove(name).map(|raw| value(&raw));
    match known("format_version") {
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
    let position = position(known("lesson"), known("step"));
    let (solved, dropped_solved) = keys(known("solved"));
    let (revealed, dropped_revealed) = keys(known("revealed"));
    Ok(Saved {
        position,
        solved,
        revealed,
        extra: Extra(fields),
        dropped: dropped_solved + dropped_revealed,
    })
}

/// The value of one of this format's fields; a text nested too deeply
/// for a value is the string `"…"` (so it is no lesson id, no step and no
/// list of keys).
fn value(raw: &RawValue) -> Value {
    serde_json::from_str(raw.get()).unwrap_or_else(|_| Value::String("…".into()))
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
/// fields of `extra` that are not this format's own, as they were written.
pub fn to_text(progress: &Progress, extra: &Extra) -> String {
    let mut fields: BTreeMap<&str, Box<RawValue>> = extra
        .0
        .iter()
        .map(|(k, v)| (k.as_str(), v.clone()))
        .collect();
    let mut put = |name, value: Value| {
        // A value made of numbers, strings and lists always serializes.
        if let Ok(raw) = serde_json::value::to_raw_value(&value) {
            fields.insert(name, raw);
        }
    };
    put("format_version", FORMAT_VERSION.into());
    put("lesson", progress.lesson.clone().into());
    put("step", progress.step.into());
    put("solved", progress.solved.iter().cloned().collect());
    put("revealed", progress.revealed.iter().cloned().collect());
    serde_json::to_string_pretty(&fields).unwrap_or_default() + "\n"
}

/// The fields of a progress file this zeta does not know: each one's JSON
/// text, exactly as it was read, by name.
#[derive(Debug, Clone, Default)]
pub struct Extra(pub BTreeMap<String, Box<RawValue>>);

impl PartialEq for Extra {
    fn eq(&self, other: &Extra) -> bool {
        let texts = |extra: &Extra| -> Vec<(String, String)> {
            extra
                .0
                .iter()
                .map(|(k, v)| (k.clone(), v.get().to_string()))
                .collect()
        };
        texts(self) == texts(other)
    }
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
        let mut extra = Extra::default();
        let raw = RawValue::from_string(r#"{"mode": ["dark", 3]}"#.into()).unwrap();
        extra.0.insert("theme".into(), raw);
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
    fn an_unknown_field_nested_past_any_depth_limit_is_kept_as_it_is() {
        let deep = format!("{}1{}", "[".repeat(5000), "]".repeat(5000));
        let text = format!(
            r#"{{"format_version": 1, "lesson": "roots", "step": 2, "solved": ["roots/a"], "deep": {deep}}}"#
        );
        let saved = parse(text.as_bytes()).expect("it parses");
        assert_eq!(saved.position, Ok(("roots".into(), 2)));
        assert_eq!(saved.solved, ["roots/a".to_string()].into());
        assert_eq!(saved.extra.0["deep"].get(), deep);
        let again = to_text(&progress(), &saved.extra);
        assert_eq!(
            parse(again.as_bytes()).expect("it parses").extra,
            saved.extra
        );
        // Nested that deep inside a field of the format, only that field is lost.
        let text =
            format!(r#"{{"format_version": 1, "lesson": "roots", "step": 2, "solved": {deep}}}"#);
        let saved = parse(text.as_bytes()).expect("it parses");
        assert_eq!((saved.solved.len(), saved.dropped), (0, 1));
        assert_eq!(saved.position, Ok(("roots".into(), 2)));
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
