//! The student's progress: where they are (lesson id and step) and the
//! exercises they solved, kept as JSON in the user's state directory so that
//! `zeta` resumes where they left off.
//!
//! Progress is a convenience, not a precondition, and it is the student's:
//! a file that cannot be used means a fresh start with a notice, never an
//! error, and never the loss of the file (see [`Store`] for how it is kept
//! safe from crashes, damage, newer versions and two workbooks at once).

mod saver;
mod store;

use std::ffi::OsString;
use std::fs;
use std::path::{Path, PathBuf};

pub use saver::{COALESCE, Flush, Save, Saver};
pub use store::{Current, LOCK_WAIT, MAX_BYTES, Refusal, STALE_AFTER, SetAside, Store};
use zeta_core::progress::file;
pub use zeta_core::progress::{Extra, FORMAT_VERSION, LoadError, Progress, Saved, parse, to_text};

use crate::app::{Action, Model, update};

/// The environment variable naming the state directory outright (tests use it).
pub const STATE_DIR_VAR: &str = "ZETA_STATE_DIR";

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

impl Store {
    /// The store for a set of lessons in the user's state directory, from the
    /// process environment; `None` when no directory is known.
    pub fn locate(lessons_dir: Option<&Path>) -> Option<Store> {
        let dir = state_dir(|name| std::env::var_os(name))?;
        Some(Store::at(dir.join(file_name(lessons_dir))))
    }
}

/// What the workbook says while another zeta holds the progress lock.
pub const LOCKED: &str = "progress is locked by another zeta; not saving";

/// Keeps the progress file in step with the model: resumes from it at the
/// start, then saves after every update that changed the progress.
#[derive(Debug)]
pub struct Autosave {
    /// `None` without a state directory, or when this session does not
    /// save (the notice said why).
    store: Option<Store>,
    /// The progress last saved (or loaded, or attempted): nothing is
    /// written while the model still shows it.
    last: Option<Progress>,
    /// The last save found the lock held by another zeta (said once).
    locked: bool,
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
    /// Restores the saved progress into `model`. Every solved exercise the
    /// file holds is restored; a position that cannot be used (a lesson
    /// that is gone, step 0) only opens the first lesson. A damaged file is
    /// kept as a backup and the workbook starts fresh; a file from a newer
    /// zeta, or one that cannot be read, is left alone and this session is
    /// not saved. Each of these is said in `model.notice`.
    pub fn start(model: &mut Model, store: Option<Store>, place: Place) -> Autosave {
        let Some(store) = store else {
            return Autosave {
                store: None,
                last: None,
                locked: false,
            };
        };
        let current = match store.open() {
            Ok(current) => current,
            Err(refusal) => {
                let message = format!(
                    "this session is not saved: {} is left as it is ({refusal})",
                    store.path().display()
                );
                update(model, Action::Notice(message));
                return Autosave {
                    store: None,
                    last: None,
                    locked: false,
                };
            }
        };
        let mut notes = Vec::new();
        if current.locked {
            notes.push(LOCKED.to_string());
        }
        if let Some(set_aside) = &current.set_aside {
            notes.push(set_aside_note(set_aside, current.saved.is_none()));
        }
        let resumed = match current.saved {
            Some(saved) => restore(model, saved, place).unwrap_or_else(|why| {
                notes.push(format!(
                    "your solved exercises are kept, not your place: {why}"
                ));
                false
            }),
            None => false,
        };
        if !notes.is_empty() {
            update(model, Action::Notice(notes.join("; ")));
        }
        let last = (resumed && current.set_aside.is_none()).then(|| Progress::of(model));
        Autosave {
            store: Some(store),
            last,
            locked: current.locked,
        }
    }

    /// Saves the model's progress if it changed since the last save (see
    /// [`Autosave::save`]); a notice goes into `model.notice`.
    pub fn after_update(&mut self, model: &mut Model) {
        if let Some(message) = self.save(&Progress::of(model)) {
            update(model, Action::Notice(message));
        }
    }

    /// Saves `progress` if it differs from the last save (merged with the
    /// file, see [`Store::save`]); the notice to show, if any. A failure is
    /// said once per change and the workbook goes on; a lock another zeta
    /// holds is said once while it lasts ([`LOCKED`]), and the same
    /// progress is tried again at the next save.
    pub fn save(&mut self, progress: &Progress) -> Option<String> {
        let store = self.store.as_ref()?;
        if self.last.as_ref() == Some(progress) {
            return None;
        }
        let result = store.save(progress);
        let was_locked =
            std::mem::replace(&mut self.locked, matches!(result, Err(Refusal::Locked)));
        let notice = match result {
            Ok(None) if was_locked => Some("progress is saved again".to_string()),
            Ok(None) => None,
            Ok(Some(set_aside)) => Some(set_aside_note(&set_aside, false)),
            Err(Refusal::Locked) => return (!was_locked).then(|| LOCKED.to_string()),
            Err(refusal) => Some(format!(
                "your progress could not be saved to {} ({refusal})",
                store.path().display()
            )),
        };
        self.last = Some(progress.clone());
        notice
    }
}

/// Restores `saved` into `model` ([`zeta_core::progress::restore`]),
/// opening its place for [`Place::Resume`].
fn restore(model: &mut Model, saved: Saved, place: Place) -> Result<bool, String> {
    zeta_core::progress::restore(model, saved, place == Place::Resume)
}

/// The notice for a file kept as a backup; `fresh` when nothing of it
/// could be used.
fn set_aside_note(set_aside: &SetAside, fresh: bool) -> String {
    let then = if fresh { "; starting fresh" } else { "" };
    format!(
        "your saved progress is damaged ({}); it is kept as {}{then}",
        set_aside.why,
        set_aside.backup.display()
    )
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
}
