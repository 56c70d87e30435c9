//! Lessons from a teacher's folder (`--lessons DIR`): the terminal reads
//! the files, with the records they name, and the core's loader
//! ([`zeta_core::lesson::loader`], re-exported here) checks them. The
//! embedded lessons need no file.

use std::fs;
use std::io::{self, Read};
use std::path::Path;

use serde::Deserialize;

pub use zeta_core::lesson::loader::*;

use zeta_core::lesson::Lesson;
use zeta_core::lesson::record;
use zeta_core::lesson::source::{self, Beside, MAX_BYTES, Problem, Source};
use zeta_core::lesson::validate::Depth;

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
/// of UTF-8 text within the size cap; anything else is never opened.
fn read_file(path: &Path) -> Result<Source, Problem> {
    let name = path.display().to_string();
    let problem = |message: String| Problem {
        file: name.clone(),
        location: None,
        message,
    };
    let metadata = fs::metadata(path).map_err(|e| problem(unfollowable(path, &e)))?;
    if metadata.is_dir() {
        return Err(problem("is a folder, not a lesson file".into()));
    }
    if !metadata.is_file() {
        return Err(problem(
            "is not a regular file (a FIFO, socket or device), so it is not read".into(),
        ));
    }
    if metadata.len() > MAX_BYTES {
        return Err(problem(source::too_large(metadata.len())));
    }
    let mut bytes = Vec::new();
    fs::File::open(path)
        .and_then(|file| file.take(MAX_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| problem(format!("cannot read the file: {e}")))?;
    let mut source = Source::from_bytes(name.clone(), bytes)?;
    source.beside = read_beside(path, &source.text);
    Ok(source)
}

/// The files beside the lesson file at `path` that its `text` names (its
/// `record`), each as read or why not; a name that leaves the folder is
/// never read (the core refuses it, naming the field).
fn read_beside(path: &Path, text: &str) -> Beside {
    #[derive(Deserialize)]
    struct RecordOnly {
        record: Option<String>,
    }
    let mut beside = Beside::new();
    let named = toml::from_str::<RecordOnly>(text)
        .ok()
        .and_then(|f| f.record);
    if let Some(name) = named.filter(|name| record::inside_the_folder(name)) {
        let folder = path.parent().unwrap_or(Path::new(""));
        let read = read_record(&folder.join(&name));
        beside.insert(name, read);
    }
    beside
}

/// The text of the record at `file`, within [`MAX_BYTES`].
fn read_record(file: &Path) -> Result<String, String> {
    let shown = file.display();
    let size = fs::metadata(file)
        .map_err(|e| match e.kind() {
            io::ErrorKind::NotFound => format!("the record {shown} does not exist"),
            _ => format!("cannot read the record {shown}: {e}"),
        })?
        .len();
    if size > MAX_BYTES {
        return Err(format!(
            "the record {shown} has {size} bytes, more than the {MAX_BYTES} a lesson's record may have"
        ));
    }
    fs::read_to_string(file).map_err(|e| format!("cannot read the record {shown}: {e}"))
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

    #[test]
    fn a_record_next_to_a_teachers_lesson_is_read_with_it() {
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
        fs::write(dir.path().join("data/mine.csv"), &rows).unwrap();
        let lesson = dir.path().join("lab.toml");
        fs::write(&lesson, "record = \"data/mine.csv\"\n").unwrap();
        let source = read_file(&lesson).unwrap();
        assert_eq!(source.beside.get("data/mine.csv"), Some(&Ok(rows)));
        let record = record::resolve(&source, "data/mine.csv").unwrap();
        assert_eq!(record.record.time.len(), 200);
        fs::write(&lesson, "record = \"data/none.csv\"\n").unwrap();
        let source = read_file(&lesson).unwrap();
        let missing = record::resolve(&source, "data/none.csv").unwrap_err();
        assert!(
            missing.ends_with("data/none.csv does not exist"),
            "{missing}"
        );
        fs::write(&lesson, "record = \"../x.csv\"\n").unwrap();
        assert!(read_file(&lesson).unwrap().beside.is_empty());
    }
}
