//! Where lessons come from: the files embedded in the binary at build time
//! (`build.rs` includes every `lessons/*.toml`) or a teacher's folder
//! (`--lessons DIR`). Loading reads every file, checks it ([`validate`]),
//! checks that ids are unique across files, and sorts by (order, id); it
//! fails with every problem found, each naming `file:line:column`.

use std::fs;
use std::io;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::Lesson;
use super::schema::LessonFile;
use super::source::{self, MAX_BYTES, Problem, Source};
use super::validate::{self, Compiled, Depth};
use crate::bounded_read::{self, ReadError};

include!(concat!(env!("OUT_DIR"), "/embedded_lessons.rs"));

/// The lessons embedded in the binary, named `lessons/<file>`.
pub fn embedded_sources() -> Vec<Source> {
    EMBEDDED
        .iter()
        .map(|(name, text)| Source {
            name: format!("lessons/{name}"),
            text: text.to_string(),
        })
        .collect()
}

/// The embedded record `name` (`data/lab-decay.csv`) when `source` is one
/// of the embedded lessons; a teacher's lessons read their own files.
pub fn embedded_record(source: &Source, name: &str) -> Option<&'static str> {
    let embedded = EMBEDDED
        .iter()
        .any(|(file, text)| source.name == format!("lessons/{file}") && source.text == *text);
    let (_, text) = EMBEDDED_DATA.iter().find(|(n, _)| *n == name)?;
    embedded.then_some(*text)
}

/// The `*.toml` files of `dir`, sorted by file name. A folder that cannot
/// be read, a folder without lesson files, and every `*.toml` entry that is
/// not a readable UTF-8 file of at most [`MAX_BYTES`] (a folder, a FIFO, a
/// symbolic link to nothing or in a loop) is a problem, never skipped.
pub fn read_dir(dir: &Path) -> Result<Vec<Source>, Vec<Problem>> {
    let whole = |file: String, message: String| Problem {
        file,
        location: None,
        message,
    };
    let folder = dir.display().to_string();
    let entries = fs::read_dir(dir).map_err(|e| {
        vec![whole(
            folder.clone(),
            format!("cannot read the folder: {e}"),
        )]
    })?;
    let mut problems = Vec::new();
    let mut paths = Vec::new();
    for entry in entries {
        match entry {
            Ok(entry) => paths.push(entry.path()),
            Err(e) => problems.push(whole(
                folder.clone(),
                format!("cannot read the folder: {e}"),
            )),
        }
    }
    paths.retain(|path| path.extension().is_some_and(|ext| ext == "toml"));
    paths.sort();
    if paths.is_empty() && problems.is_empty() {
        return Err(vec![whole(
            folder,
            "no lesson files (*.toml) in this folder".to_string(),
        )]);
    }
    let mut sources = Vec::new();
    for path in paths {
        match read_file(&path) {
            Ok(source) => sources.push(source),
            Err(problem) => problems.push(problem),
        }
    }
    if problems.is_empty() {
        Ok(sources)
    } else {
        Err(problems)
    }
}

/// The lesson file at `path`, if it is a regular file (or a link to one)
/// of UTF-8 text within the size cap, read by [`bounded_read`]: a FIFO or
/// a device is refused without waiting on it.
fn read_file(path: &Path) -> Result<Source, Problem> {
    let name = path.display().to_string();
    let problem = |message: String| Problem {
        file: name.clone(),
        location: None,
        message,
    };
    let bytes = bounded_read::regular_file(path, MAX_BYTES).map_err(|error| {
        problem(match error {
            ReadError::Folder => "is a folder, not a lesson file".into(),
            ReadError::TooLarge { .. } => {
                source::too_large(fs::metadata(path).map_or(MAX_BYTES + 1, |m| m.len()))
            }
            ReadError::NotRegular => error.to_string(),
            ReadError::NotFound => unfollowable(path, &io::ErrorKind::NotFound.into()),
            ReadError::Io(error) => unfollowable(path, &error),
        })
    })?;
    Source::from_bytes(name.clone(), bytes)
}

/// Why the entry at `path` cannot be followed to a file: `error`, said of
/// a symbolic link when it is one.
fn unfollowable(path: &Path, error: &io::Error) -> String {
    let is_link = fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    match (is_link, error.kind()) {
        (true, io::ErrorKind::NotFound) => {
            "is a symbolic link to nothing: its target does not exist".into()
        }
        (true, _) => format!("is a symbolic link that cannot be followed (a loop?): {error}"),
        (false, _) => format!("cannot read the file: {error}"),
    }
}

/// The lesson file in `source`, or the first problem its TOML has (syntax,
/// an unknown field, a missing field, a value of the wrong type). A file
/// written for another `format_version` is reported as such.
pub fn parse(source: &Source) -> Result<LessonFile, Problem> {
    toml::from_str::<LessonFile>(&source.text).map_err(|error| {
        if let Some(problem) = version_mismatch(source) {
            return problem;
        }
        let location = error.span().map(|span| source.location(span.start));
        source.problem(location, error.message().trim_end())
    })
}

/// A problem when the file declares a `format_version` other than ours.
fn version_mismatch(source: &Source) -> Option<Problem> {
    #[derive(Deserialize)]
    struct VersionOnly {
        format_version: Option<Spanned<i64>>,
    }
    let version = toml::from_str::<VersionOnly>(&source.text)
        .ok()?
        .format_version?;
    validate::check_version(source, &version)
}

/// Every lesson of `sources`, sorted by (order, id), or every problem, fully
/// checked (every preset evaluated, as `zeta check-lessons` does).
pub fn load(sources: &[Source]) -> Result<Vec<Lesson>, Vec<Problem>> {
    load_checked(sources, Depth::Full)
}

/// Every lesson of `sources`, checked as deeply as `depth` says.
pub fn load_checked(sources: &[Source], depth: Depth) -> Result<Vec<Lesson>, Vec<Problem>> {
    let mut compiled = Vec::with_capacity(sources.len());
    let mut problems = Vec::new();
    for source in sources {
        match parse(source) {
            Ok(file) => compiled.push(validate::compile(source, &file, depth)),
            Err(problem) => problems.push(problem),
        }
    }
    problems.extend(validate::duplicate_ids(&compiled));
    let mut lessons = Vec::with_capacity(compiled.len());
    for Compiled {
        lesson,
        problems: found,
        ..
    } in compiled
    {
        problems.extend(found);
        lessons.extend(lesson);
    }
    if !problems.is_empty() {
        let file_order = |file: &str| sources.iter().position(|s| s.name == file);
        problems.sort_by(|a, b| {
            (file_order(&a.file), a.location).cmp(&(file_order(&b.file), b.location))
        });
        return Err(problems);
    }
    lessons.sort_by(|a, b| (a.order, &a.id).cmp(&(b.order, &b.id)));
    Ok(lessons)
}

/// The lessons embedded in the binary.
pub fn load_embedded() -> Result<Vec<Lesson>, Vec<Problem>> {
    load(&embedded_sources())
}

/// The lessons of a teacher's folder.
pub fn load_dir(dir: &Path) -> Result<Vec<Lesson>, Vec<Problem>> {
    load(&read_dir(dir)?)
}

/// The lessons of `dir`, or the embedded ones when there is none (what
/// `--lessons DIR` selects), fully checked.
pub fn load_from(dir: Option<&Path>) -> Result<Vec<Lesson>, Vec<Problem>> {
    match dir {
        Some(dir) => load_dir(dir),
        None => load_embedded(),
    }
}

/// The lessons of `dir` or the embedded ones, checked at their starting
/// parameters only ([`Depth::AtStart`]): for opening the workbook quickly.
pub fn open_from(dir: Option<&Path>) -> Result<Vec<Lesson>, Vec<Problem>> {
    let sources = match dir {
        Some(dir) => read_dir(dir)?,
        None => embedded_sources(),
    };
    load_checked(&sources, Depth::AtStart)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn source(text: &str) -> Source {
        Source {
            name: "t.toml".to_string(),
            text: text.to_string(),
        }
    }

    #[test]
    fn toml_errors_carry_their_location() {
        let problem = parse(&source("format_version = 1\nid = \"a\"\nsteps = [\n")).unwrap_err();
        assert_eq!(
            problem.to_string(),
            "t.toml:3:10: unclosed array, expected `]`"
        );
    }

    #[test]
    fn another_format_version_is_named_as_such() {
        let problem =
            parse(&source("format_version = 2\nid = \"a\"\nnew_field = 1\n")).unwrap_err();
        assert_eq!(
            problem.to_string(),
            "t.toml:1:18: format_version 2 is not supported: this zeta reads format_version 1"
        );
    }

    #[test]
    fn embedded_lessons_are_the_lessons_folder() {
        let names: Vec<String> = embedded_sources().into_iter().map(|s| s.name).collect();
        let mut on_disk: Vec<String> =
            fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/lessons"))
                .map(|entries| {
                    entries
                        .filter_map(|e| e.ok())
                        .map(|e| e.file_name().to_string_lossy().into_owned())
                        .filter(|name| name.ends_with(".toml"))
                        .map(|name| format!("lessons/{name}"))
                        .collect()
                })
                .unwrap_or_default();
        on_disk.sort();
        assert_eq!(names, on_disk);
    }
}
