//! Lesson files as text, and the places in them that problems point to:
//! `file:line:column`, both counted from 1, columns in characters.

use std::collections::BTreeMap;
use std::fmt;
use std::ops::Range;

/// The largest lesson file zeta reads, in bytes (1 MB): the longest
/// shipped lesson is under 10 kB, and checking a file costs time and
/// memory in proportion to its size.
pub const MAX_BYTES: u64 = 1_000_000;

/// One lesson file: the name problems are reported under, and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Source {
    /// E.g. `lessons/01-equation.toml`.
    pub name: String,
    pub text: String,
    /// The records the file names (`record = "data/x.csv"`), as whoever
    /// read the file read them beside it: the text, or why it could not be
    /// read. Empty for the embedded lessons, whose records are embedded.
    pub records: BTreeMap<String, Result<String, String>>,
}

/// A line and a column, both counted from 1; the column in characters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Location {
    pub line: usize,
    pub column: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

/// Something wrong with a lesson file, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// The [`Source::name`] (or the folder, for a folder that cannot be read).
    pub file: String,
    /// Where in the file; `None` for the file as a whole.
    pub location: Option<Location>,
    /// What is wrong, in one line.
    pub message: String,
}

/// `file:line:column: message`, or `file: message` without a location.
impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.location {
            Some(location) => write!(f, "{}:{location}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl Source {
    /// The file `name` holding `text`, with no records read beside it.
    pub fn new(name: String, text: String) -> Source {
        Source {
            name,
            text,
            records: BTreeMap::new(),
        }
    }

    /// The file `name` with the contents `bytes`, if they are UTF-8 text
    /// of at most [`MAX_BYTES`]; otherwise the problem, at the first byte
    /// that is not UTF-8.
    pub fn from_bytes(name: String, bytes: Vec<u8>) -> Result<Source, Problem> {
        if bytes.len() as u64 > MAX_BYTES {
            return Err(Problem {
                file: name,
                location: None,
                message: too_large(bytes.len() as u64),
            });
        }
        match String::from_utf8(bytes) {
            Ok(text) => Ok(Source::new(name, text)),
            Err(error) => {
                let bytes = error.as_bytes();
                let valid = error.utf8_error().valid_up_to();
                // The prefix before the first bad byte is UTF-8 by definition.
                let before = std::str::from_utf8(&bytes[..valid]).unwrap_or_default();
                Err(Problem {
                    file: name,
                    location: Some(location_in(before, valid)),
                    message: format!(
                        "the file is not UTF-8 text: byte 0x{:02X} here is not valid UTF-8 (save the file as UTF-8)",
                        bytes[valid]
                    ),
                })
            }
        }
    }

    /// The location of byte `offset` of the text (clamped to its end and
    /// moved back to a character boundary).
    pub fn location(&self, offset: usize) -> Location {
        location_in(&self.text, offset)
    }

    /// The location of character `column` (from 0) of the value of the TOML
    /// string at `span`. A one-line string without escapes maps exactly;
    /// anything else (escapes, multi-line strings) maps to the string itself.
    pub fn string_location(&self, span: Range<usize>, column: Option<usize>) -> Location {
        let raw = self.text.get(span.clone()).unwrap_or("");
        let inner_start = span.start + 1;
        let exact = match raw.chars().next() {
            Some('\'') => !raw.starts_with("'''"),
            Some('"') => !raw.starts_with("\"\"\"") && !raw.contains('\\'),
            _ => false,
        };
        match column {
            Some(column) if exact => {
                let inner = raw.get(1..raw.len().saturating_sub(1)).unwrap_or("");
                let byte = inner
                    .char_indices()
                    .nth(column)
                    .map_or(inner.len(), |(i, _)| i);
                self.location(inner_start + byte)
            }
            _ => self.location(span.start),
        }
    }

    /// A problem at byte `offset` of this file.
    pub fn problem_at(&self, offset: usize, message: impl Into<String>) -> Problem {
        self.problem(Some(self.location(offset)), message)
    }

    /// A problem at `location` (or the file as a whole) of this file.
    pub fn problem(&self, location: Option<Location>, message: impl Into<String>) -> Problem {
        Problem {
            file: self.name.clone(),
            location,
            message: message.into(),
        }
    }
}

/// The message for a file of `bytes` bytes, more than [`MAX_BYTES`].
pub fn too_large(bytes: u64) -> String {
    format!("the file is {bytes} bytes; a lesson file may be at most {MAX_BYTES} bytes (1 MB)")
}

/// The location of byte `offset` of `text` (clamped to its end and moved
/// back to a character boundary).
fn location_in(text: &str, offset: usize) -> Location {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    Location {
        line: before.matches('\n').count() + 1,
        column: before[line_start..].chars().count() + 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn source(text: &str) -> Source {
        Source::new("a.toml".to_string(), text.to_string())
    }

    #[test]
    fn lines_and_columns_count_from_one_in_characters() {
        let s = source("id = \"ζ\"\ntitle = \"x\"\n");
        assert_eq!(s.location(0), Location { line: 1, column: 1 });
        assert_eq!(s.location(5), Location { line: 1, column: 6 });
        // Byte 9 is the newline after the 8 characters of line 1 (ζ takes 2 bytes).
        assert_eq!(s.location(9), Location { line: 1, column: 9 });
        assert_eq!(s.location(10), Location { line: 2, column: 1 });
        assert_eq!(s.location(1000), Location { line: 3, column: 1 });
    }

    #[test]
    fn columns_inside_plain_strings_map_exactly() {
        let s = source("expr = \"ωd = ωn*q\"\n");
        let span = 7..20;
        assert_eq!(&s.text[span.clone()], "\"ωd = ωn*q\"");
        // Character 5 of the value is 'ω' of ωn, column 14 of the line.
        assert_eq!(
            s.string_location(span.clone(), Some(5)),
            Location {
                line: 1,
                column: 14
            }
        );
        assert_eq!(
            s.string_location(span, None),
            Location { line: 1, column: 8 }
        );
    }

    #[test]
    fn escaped_and_multiline_strings_map_to_their_start() {
        let s = source("a = \"x\\ty\"\nb = '''\nq'''\n");
        assert_eq!(
            s.string_location(4..10, Some(2)),
            Location { line: 1, column: 5 }
        );
        assert_eq!(
            s.string_location(15..25, Some(1)),
            Location { line: 2, column: 5 }
        );
    }

    #[test]
    fn a_byte_that_is_not_utf8_is_named_at_its_line_and_column() {
        let bytes = b"id = \"a\"\ntitle = \"\xce\xb6 \xff\"\n".to_vec();
        let problem = Source::from_bytes("a.toml".into(), bytes).unwrap_err();
        assert_eq!(
            problem.to_string(),
            "a.toml:2:12: the file is not UTF-8 text: byte 0xFF here is not valid UTF-8 (save the file as UTF-8)"
        );
    }

    #[test]
    fn a_file_past_the_size_cap_is_refused_whole() {
        let at_cap = vec![b'#'; MAX_BYTES as usize];
        assert!(Source::from_bytes("a.toml".into(), at_cap.clone()).is_ok());
        let mut over = at_cap;
        over.push(b'\n');
        let problem = Source::from_bytes("a.toml".into(), over).unwrap_err();
        assert_eq!(
            problem.to_string(),
            "a.toml: the file is 1000001 bytes; a lesson file may be at most 1000000 bytes (1 MB)"
        );
    }

    #[test]
    fn problems_read_file_line_column_message() {
        let s = source("x\ny = 1\n");
        assert_eq!(s.problem_at(4, "bad").to_string(), "a.toml:2:3: bad");
        assert_eq!(s.problem(None, "empty").to_string(), "a.toml: empty");
    }
}
