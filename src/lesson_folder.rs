//! A teacher's folder of lessons (`--lessons DIR`), read from disk: every
//! `*.toml` file and the record each names, through [`bounded_read`] (so a
//! FIFO or a device is refused without waiting on it, and nothing is read
//! past its cap). The core checks and builds the lessons from what is read
//! here ([`loader::load`]); it never touches the file system itself.

use std::collections::BTreeMap;
use std::fs;
use std::io;
use std::path::Path;

use serde::Deserialize;

use crate::bounded_read::{self, ReadError};
use crate::lesson::source::{self, MAX_BYTES};
use crate::lesson::validate::Depth;
use crate::lesson::{Lesson, Problem, Source, loader, record};

/// The `*.toml` files of `dir`, sorted by file name, each with the record
/// it names. A folder that cannot be read, a folder without lesson files,
/// and every `*.toml` entry that is not a readable UTF-8 file of at most
/// [`MAX_BYTES`] (a folder, a FIFO, a symbolic link to nothing or in a
/// loop) is a problem, never skipped.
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

/// The lessons of a teacher's folder, fully checked (every preset
/// evaluated, as `zeta check-lessons` does).
pub fn load_dir(dir: &Path) -> Result<Vec<Lesson>, Vec<Problem>> {
    loader::load(&read_dir(dir)?)
}

/// The lessons of `dir`, or the embedded ones when there is none (what
/// `--lessons DIR` selects), fully checked.
pub fn load_from(dir: Option<&Path>) -> Result<Vec<Lesson>, Vec<Problem>> {
    match dir {
        Some(dir) => load_dir(dir),
        None => loader::load_embedded(),
    }
}

/// The lessons of `dir` or the embedded ones, checked at their starting
/// parameters only ([`Depth::AtStart`]): for opening the workbook quickly.
pub fn open_from(dir: Option<&Path>) -> Result<Vec<Lesson>, Vec<Problem>> {
    let sources = match dir {
        Some(dir) => read_dir(dir)?,
        None => loader::embedded_sources(),
    };
    loader::load_checked(&sources, Depth::AtStart)
}

/// The lesson file at `path`, if it is a regular file (or a link to one)
/// of UTF-8 text within the size cap, with the record it names.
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
    let mut source = Source::from_bytes(name.clone(), bytes)?;
    source.records = records_beside(&source);
    Ok(source)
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

/// The record the lesson in `source` names, read beside it, keyed by its
/// name; nothing when it names none, or none that stays in its folder (the
/// lesson's check says why).
fn records_beside(source: &Source) -> BTreeMap<String, Result<String, String>> {
    #[derive(Deserialize)]
    struct RecordOnly {
        record: Option<String>,
    }
    let name = toml::from_str::<RecordOnly>(&source.text)
        .ok()
        .and_then(|file| file.record);
    let mut records = BTreeMap::new();
    if let Some(name) = name
        && let Some(path) = record::relative_path(&name)
    {
        let read = read_record(source, path);
        records.insert(name, read);
    }
    records
}

/// The text of the record `path` in the folder of the lesson file `source`:
/// a regular file of at most [`MAX_BYTES`], in UTF-8. A record that
/// resolves outside the folder, through a symbolic link, is refused as one
/// written `../` would be.
fn read_record(source: &Source, path: &Path) -> Result<String, String> {
    let folder = Path::new(&source.name).parent().unwrap_or(Path::new(""));
    let file = folder.join(path);
    let shown = file.display();
    let error = |error: ReadError| match error {
        ReadError::TooLarge { .. } => format!(
            "the record {shown} has more than the {MAX_BYTES} bytes a lesson's record may have"
        ),
        error => format!("the record {shown} {error}"),
    };
    let inside = fs::canonicalize(&file)
        .and_then(|real| Ok((real, fs::canonicalize(anchor(folder))?)))
        .map_err(|e| error(e.into()))
        .map(|(real, folder)| real.starts_with(folder))?;
    if !inside {
        return Err(format!(
            "the record {shown} is a symbolic link that leads outside the lesson folder; copy the file into the folder"
        ));
    }
    let bytes = bounded_read::regular_file(&file, MAX_BYTES).map_err(error)?;
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "the record {shown} is not UTF-8 text (invalid at byte {}); save it as UTF-8",
            e.utf8_error().valid_up_to()
        )
    })
}

/// `folder`, or `.` for the empty path (a lesson file named without one).
fn anchor(folder: &Path) -> &Path {
    if folder.as_os_str().is_empty() {
        Path::new(".")
    } else {
        folder
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_next_to_a_teachers_lesson_is_read() {
        let dir = tempfile::tempdir().unwrap();
        fs::create_dir_all(dir.path().join("data")).unwrap();
        let rows: String = (0..200)
            .map(|i| {
                format!(
                    "{i},{}\n",
                    (-0.02 * i as f64).exp() * (0.5 * i as f64).cos()
                )
            })
            .collect();
        fs::write(dir.path().join("data/mine.csv"), rows).unwrap();
        let name = dir.path().join("lab.toml").display().to_string();
        let lesson = |record: &str| Source::new(name.clone(), format!("record = \"{record}\"\n"));
        let source = lesson("data/mine.csv");
        let records = records_beside(&source);
        let read = Source { records, ..source };
        let record = record::resolve(&read, "data/mine.csv").unwrap();
        assert_eq!(record.record.time.len(), 200);
        assert!((record.value("omega_d_fit").unwrap().unwrap() - 0.5).abs() < 1e-6);
        let source = lesson("data/none.csv");
        let missing = records_beside(&source).remove("data/none.csv").unwrap();
        let missing = missing.unwrap_err();
        assert!(
            missing.ends_with("data/none.csv does not exist"),
            "{missing}"
        );
        assert!(records_beside(&lesson("../up.csv")).is_empty());
    }
}
