//! The student's progress: where they are (lesson id and step) and the
//! exercises they solved, kept as JSON in the user's state directory so that
//! `zeta` resumes where they left off.
//!
//! The file is replaced atomically (a temporary file in the same directory,
//! written and synced, then renamed over the old one, then the directory
//! synced), so a crash at any moment leaves either the old or the new file.
//! A file that cannot be used means a fresh start with a notice, never an
//! error: progress is a convenience, not a precondition.

use std::collections::BTreeSet;
use std::ffi::OsString;
use std::fmt;
use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::app::Model;

/// The version of the file format this build reads and writes.
pub const FORMAT_VERSION: u32 = 1;

/// The environment variable naming the state directory outright (tests use it).
pub const STATE_DIR_VAR: &str = "ZETA_STATE_DIR";

/// Where the student is, and what they solved.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Progress {
    /// The id of the open lesson.
    pub lesson: String,
    /// The open step, counting from 1 as the header does.
    pub step: usize,
    /// The exercises answered right, by [`Model::exercise_key`].
    pub solved: BTreeSet<String>,
}

impl Progress {
    /// The progress the model shows now.
    pub fn of(model: &Model) -> Progress {
        Progress {
            lesson: model.lesson().id.clone(),
            step: model.step_index() + 1,
            solved: model.solved().clone(),
        }
    }

    /// Opens the saved lesson and step (a step past the lesson's end opens
    /// its last: lessons may shrink) and restores the solved exercises.
    /// A lesson that is not among the model's changes nothing.
    pub fn restore_into(&self, model: &mut Model) -> Result<(), LoadError> {
        let index = model
            .lessons()
            .iter()
            .position(|l| l.id == self.lesson)
            .ok_or_else(|| LoadError::UnknownLesson(self.lesson.clone()))?;
        model.open(index, self.step - 1);
        model.restore_solved(self.solved.iter().cloned());
        Ok(())
    }
}

/// The file as stored.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ProgressFile {
    format_version: u32,
    lesson: String,
    step: usize,
    #[serde(default)]
    solved: BTreeSet<String>,
}

/// Just the version, read first so that a future format is reported as
/// such rather than as garbage.
#[derive(Deserialize)]
struct Version {
    format_version: u32,
}

/// Why a progress file cannot be used.
#[derive(Debug)]
pub enum LoadError {
    Unreadable(io::Error),
    Empty,
    /// Not JSON, truncated, or missing fields.
    Malformed(String),
    /// Written by another version of zeta.
    Version(u32),
    /// Steps count from 1.
    StepZero,
    /// The lesson is not among the lessons loaded.
    UnknownLesson(String),
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Unreadable(error) => write!(f, "{error}"),
            LoadError::Empty => f.write_str("the file is empty"),
            LoadError::Malformed(detail) => write!(f, "{detail}"),
            LoadError::Version(found) => write!(
                f,
                "format version {found}, this zeta reads version {FORMAT_VERSION}"
            ),
            LoadError::StepZero => f.write_str("step 0 does not exist"),
            LoadError::UnknownLesson(id) => write!(f, "there is no lesson '{id}' here"),
        }
    }
}

impl std::error::Error for LoadError {}

/// Parses the text of a progress file.
pub fn parse(text: &str) -> Result<Progress, LoadError> {
    if text.trim().is_empty() {
        return Err(LoadError::Empty);
    }
    let malformed = |error: serde_json::Error| LoadError::Malformed(error.to_string());
    let version: Version = serde_json::from_str(text).map_err(malformed)?;
    if version.format_version != FORMAT_VERSION {
        return Err(LoadError::Version(version.format_version));
    }
    let file: ProgressFile = serde_json::from_str(text).map_err(malformed)?;
    if file.step == 0 {
        return Err(LoadError::StepZero);
    }
    Ok(Progress {
        lesson: file.lesson,
        step: file.step,
        solved: file.solved,
    })
}

/// The text of a progress file, ending in a newline.
pub fn to_text(progress: &Progress) -> String {
    let file = ProgressFile {
        format_version: FORMAT_VERSION,
        lesson: progress.lesson.clone(),
        step: progress.step,
        solved: progress.solved.clone(),
    };
    // Serializing strings, numbers and a set of strings cannot fail.
    serde_json::to_string_pretty(&file).unwrap_or_default() + "\n"
}

/// The state directory: `$ZETA_STATE_DIR`, else `$XDG_STATE_HOME/zeta`, else
/// `$HOME/.local/state/zeta`, looked up with `var` (empty values count as
/// unset). `None` when none is set.
pub fn state_dir(var: impl Fn(&str) -> Option<OsString>) -> Option<PathBuf> {
    let set = |name: &str| var(name).filter(|v| !v.is_empty()).map(PathBuf::from);
    set(STATE_DIR_VAR)
        .or_else(|| set("XDG_STATE_HOME").map(|d| d.join("zeta")))
        .or_else(|| set("HOME").map(|d| d.join(".local/state/zeta")))
}

/// The name of the progress file for a set of lessons: `progress.json` for
/// the built-in lessons, `progress-<hash>.json` for a teacher's folder
/// (hash of its canonical path), so that working through a folder never
/// overwrites the place in the built-in course.
pub fn file_name(lessons_dir: Option<&Path>) -> String {
    match lessons_dir {
        None => "progress.json".to_string(),
        Some(dir) => {
            let dir = fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
            format!(
                "progress-{:016x}.json",
                fnv1a(dir.as_os_str().as_encoded_bytes())
            )
        }
    }
}

/// The 64-bit FNV-1a hash: stable across builds, unlike std's hasher.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &byte| {
        (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// One progress file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Store {
    path: PathBuf,
}

impl Store {
    /// The store at `path` (its directory is created on the first save).
    pub fn at(path: impl Into<PathBuf>) -> Store {
        Store { path: path.into() }
    }

    /// The store for a set of lessons in the user's state directory, from the
    /// process environment; `None` when no directory is known.
    pub fn locate(lessons_dir: Option<&Path>) -> Option<Store> {
        let dir = state_dir(|name| std::env::var_os(name))?;
        Some(Store::at(dir.join(file_name(lessons_dir))))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The saved progress; `Ok(None)` when nothing was saved yet.
    pub fn load(&self) -> Result<Option<Progress>, LoadError> {
        match fs::read(&self.path) {
            Ok(bytes) => {
                let text = String::from_utf8(bytes)
                    .map_err(|_| LoadError::Malformed("the file is not UTF-8 text".into()))?;
                parse(&text).map(Some)
            }
            Err(error) if error.kind() == io::ErrorKind::NotFound => Ok(None),
            Err(error) => Err(LoadError::Unreadable(error)),
        }
    }

    /// Replaces the file atomically: [`Store::write_temporary`], then
    /// [`Store::replace_with`]. On failure the old file is untouched.
    pub fn save(&self, progress: &Progress) -> io::Result<()> {
        let temporary = self.write_temporary(progress)?;
        self.replace_with(&temporary).inspect_err(|_| {
            let _ = fs::remove_file(&temporary);
        })
    }

    /// The temporary file a save writes first, next to the real one.
    pub fn temporary_path(&self) -> PathBuf {
        let name = self.path.file_name().unwrap_or_default().to_string_lossy();
        self.path
            .with_file_name(format!(".{name}.{}.tmp", std::process::id()))
    }

    /// First half of a save: creates the directory if missing, writes the
    /// progress to the temporary file and syncs it to disk.
    pub fn write_temporary(&self, progress: &Progress) -> io::Result<PathBuf> {
        if let Some(dir) = self.directory() {
            fs::create_dir_all(dir)?;
        }
        let temporary = self.temporary_path();
        let written = File::create(&temporary).and_then(|mut file| {
            file.write_all(to_text(progress).as_bytes())?;
            file.sync_all()
        });
        match written {
            Ok(()) => Ok(temporary),
            Err(error) => {
                let _ = fs::remove_file(&temporary);
                Err(error)
            }
        }
    }

    /// Second half: renames `temporary` over the file, then syncs the
    /// directory so that the rename itself is durable.
    pub fn replace_with(&self, temporary: &Path) -> io::Result<()> {
        fs::rename(temporary, &self.path)?;
        match self.directory() {
            Some(dir) => sync_directory(dir),
            None => Ok(()),
        }
    }

    fn directory(&self) -> Option<&Path> {
        self.path.parent().filter(|d| !d.as_os_str().is_empty())
    }
}

#[cfg(unix)]
fn sync_directory(dir: &Path) -> io::Result<()> {
    File::open(dir)?.sync_all()
}

/// Directories cannot be opened as files here; the rename is what there is.
#[cfg(not(unix))]
fn sync_directory(_dir: &Path) -> io::Result<()> {
    Ok(())
}

/// Keeps the progress file in step with the model: resumes from it at the
/// start, then saves after every update that changed the progress.
#[derive(Debug)]
pub struct Autosave {
    store: Option<Store>,
    /// The progress last saved (or loaded, or attempted): nothing is
    /// written while the model still shows it.
    last: Option<Progress>,
}

/// Where the workbook opens.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Place {
    /// Where the student left off (the first lesson on a first run).
    Resume,
    /// Wherever the model already is (e.g. a lesson asked for on the
    /// command line); only the solved exercises are restored.
    Keep,
}

impl Autosave {
    /// Restores the saved progress into `model`; a file that cannot be used
    /// means a fresh start and a notice saying why. Without a store nothing
    /// is loaded or saved.
    pub fn start(model: &mut Model, store: Option<Store>, place: Place) -> Autosave {
        let loaded = store.as_ref().map(Store::load).transpose();
        let restored = match loaded {
            Ok(Some(Some(progress))) => match place {
                Place::Resume => progress.restore_into(model).map(|()| true),
                Place::Keep => {
                    model.restore_solved(progress.solved);
                    Ok(false)
                }
            },
            Ok(_) => Ok(false),
            Err(error) => Err(error),
        };
        let last = match restored {
            Ok(true) => Some(Progress::of(model)),
            Ok(false) => None,
            Err(error) => {
                model.notice = Some(format!(
                    "your saved progress could not be read ({error}); starting fresh"
                ));
                None
            }
        };
        Autosave { store, last }
    }

    /// Saves the model's progress if it changed since the last save; a
    /// failure is reported in `model.notice` (once per change) and the
    /// workbook goes on.
    pub fn after_update(&mut self, model: &mut Model) {
        let Some(store) = &self.store else {
            return;
        };
        let progress = Progress::of(model);
        if self.last.as_ref() == Some(&progress) {
            return;
        }
        if let Err(error) = store.save(&progress) {
            model.notice = Some(format!(
                "your progress could not be saved to {} ({error})",
                store.path().display()
            ));
        }
        self.last = Some(progress);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env(vars: &[(&str, &str)]) -> impl Fn(&str) -> Option<OsString> {
        let vars: Vec<(String, OsString)> = vars
            .iter()
            .map(|(k, v)| (k.to_string(), OsString::from(v)))
            .collect();
        move |name| vars.iter().find(|(k, _)| k == name).map(|(_, v)| v.clone())
    }

    #[test]
    fn the_state_dir_follows_the_environment_in_order() {
        let all = [
            ("ZETA_STATE_DIR", "/z"),
            ("XDG_STATE_HOME", "/x"),
            ("HOME", "/h"),
        ];
        assert_eq!(state_dir(env(&all)), Some(PathBuf::from("/z")));
        assert_eq!(state_dir(env(&all[1..])), Some(PathBuf::from("/x/zeta")));
        assert_eq!(
            state_dir(env(&[("XDG_STATE_HOME", ""), ("HOME", "/h")])),
            Some(PathBuf::from("/h/.local/state/zeta"))
        );
        assert_eq!(state_dir(env(&[])), None);
    }

    #[test]
    fn a_folder_of_lessons_has_its_own_file() {
        assert_eq!(file_name(None), "progress.json");
        let a = file_name(Some(Path::new("/no/such/dir/a")));
        let b = file_name(Some(Path::new("/no/such/dir/b")));
        assert!(a.starts_with("progress-") && a.ends_with(".json"), "{a}");
        assert_ne!(a, b);
        assert_eq!(a, file_name(Some(Path::new("/no/such/dir/a"))));
    }

    #[test]
    fn fnv1a_matches_its_published_test_vectors() {
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn text_round_trips() {
        let progress = Progress {
            lesson: "underdamped".into(),
            step: 3,
            solved: ["underdamped/The envelope".to_string()].into(),
        };
        let text = to_text(&progress);
        assert!(text.contains("\"format_version\": 1"), "{text}");
        assert_eq!(parse(&text).ok(), Some(progress));
    }

    #[test]
    fn bad_texts_say_why() {
        let cases = [
            ("", "the file is empty"),
            ("  \n", "the file is empty"),
            ("{\"format_version\": 1, \"lesson\": \"roots\"", "EOF"),
            ("not json", "expected"),
            (
                "{\"format_version\": 9, \"lesson\": \"x\", \"step\": 1}",
                "version 9",
            ),
            ("{\"lesson\": \"x\", \"step\": 1}", "format_version"),
            (
                "{\"format_version\": 1, \"lesson\": \"x\", \"step\": 0}",
                "step 0",
            ),
            (
                "{\"format_version\": 1, \"lesson\": \"x\", \"step\": -1}",
                "invalid value",
            ),
            (
                "{\"format_version\": 1, \"lesson\": 5, \"step\": 1}",
                "invalid type",
            ),
        ];
        for (text, reason) in cases {
            match parse(text) {
                Ok(progress) => panic!("{text:?} parsed as {progress:?}"),
                Err(error) => assert!(
                    error.to_string().contains(reason),
                    "{text:?}: {error} should mention {reason:?}"
                ),
            }
        }
    }
}
