//! One progress file on disk, shared safely by every workbook that opens it.
//!
//! A save is read–merge–write under an advisory lock on a lock file beside
//! it (`.progress.json.lock`): the solved exercises, and the revealed ones,
//! become the union of the file's and the saver's, the position is the
//! saver's, unknown fields stay.
//! The write is atomic: a temporary file (`.progress.json.<pid>.tmp`) is
//! written and synced, renamed over the file, and the directory synced, so a
//! crash at any moment leaves the old file or the new one. Temporary files
//! left by a killed writer are removed when a workbook opens the store.
//!
//! A file is never destroyed: a damaged one (or one a rewrite would lose
//! something of) is first renamed to `progress.json.bak-<unix seconds>`; a
//! file from a newer zeta, or one that cannot be read, is never written.
//!
//! No symbolic link is followed where zeta creates a file: the lock file
//! is opened with `O_NOFOLLOW` (and without blocking, so a FIFO planted
//! there cannot stall a save), the temporary file is created with
//! `O_EXCL`. The progress file itself may be the student's own link (into
//! a synced folder, say): it is resolved first, and the lock, the
//! temporary file and the rename all happen beside its target, so the link
//! stays a link and the target is replaced atomically.
//!
//! The lock is waited for at most [`LOCK_WAIT`]: a workbook whose lock
//! another zeta holds goes on without saving (and says so), and tries
//! again at the next save.

use std::fs::{self, File, TryLockError};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::thread;
use std::time::{Duration, Instant, SystemTime};

use super::Progress;
use super::file::{self, LoadError, Saved};
use crate::bounded_read::{self, ReadError};

/// The largest progress file zeta reads (16 MiB): a file of this format
/// holds a place and exercise keys of some 30 bytes each, so this is half
/// a million of them; a larger file is left alone rather than read.
pub const MAX_BYTES: u64 = 16 << 20;

/// How long a save, or a workbook opening the store, waits for the lock
/// another zeta holds (its saves take milliseconds) before it goes on
/// without saving.
pub const LOCK_WAIT: Duration = Duration::from_secs(1);

/// How many symbolic links are followed to the progress file's target.
const MAX_LINKS: usize = 40;

/// A temporary file older than this is stale whoever wrote it: a save
/// takes milliseconds.
pub const STALE_AFTER: Duration = Duration::from_secs(10);

/// One progress file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Store {
    path: PathBuf,
}

/// The file as it is now, once anything a rewrite would lose is set aside.
#[derive(Debug)]
pub struct Current {
    /// What it holds; `None` when there is no file (or it was set aside
    /// as damaged).
    pub saved: Option<Saved>,
    /// Where the old file was kept, and why.
    pub set_aside: Option<SetAside>,
    /// Another zeta held the lock for [`LOCK_WAIT`]: the file was read
    /// without it, and nothing was removed or set aside.
    pub locked: bool,
}

/// A file kept under another name before it was replaced.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SetAside {
    pub backup: PathBuf,
    /// What was wrong with it.
    pub why: String,
}

/// Why the file was not written (and is left as it is).
#[derive(Debug)]
pub enum Refusal {
    /// It exists but cannot be read.
    Unreadable(ReadError),
    /// A newer zeta wrote it.
    Newer(u64),
    /// It is damaged, and renaming it to a backup failed.
    NotSetAside { why: String, error: io::Error },
    /// Another zeta held the lock for [`LOCK_WAIT`].
    Locked,
    /// Locking or writing failed.
    Io(io::Error),
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Refusal::Unreadable(error) => write!(f, "it {error}"),
            Refusal::Newer(version) => write!(f, "{}", LoadError::Newer(*version)),
            Refusal::NotSetAside { why, error } => {
                write!(
                    f,
                    "it is damaged ({why}) and could not be set aside: {error}"
                )
            }
            Refusal::Locked => f.write_str("progress is locked by another zeta"),
            Refusal::Io(error) => write!(f, "{error}"),
        }
    }
}

impl Store {
    /// The store at `path` (its directory is created on the first save).
    pub fn at(path: impl Into<PathBuf>) -> Store {
        Store { path: path.into() }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The saved progress; `Ok(None)` when nothing was saved yet.
    pub fn load(&self) -> Result<Option<Saved>, LoadError> {
        match bounded_read::regular_file(&self.path, MAX_BYTES) {
            Ok(bytes) => file::parse(&bytes).map(Some),
            Err(ReadError::NotFound) => Ok(None),
            Err(ReadError::Io(error)) if nothing_there(&error) => Ok(None),
            Err(ReadError::Io(error)) => Err(LoadError::Unreadable(error)),
            Err(error) => Err(LoadError::Unreadable(io::Error::other(error))),
        }
    }

    /// What a workbook opening the store starts from: removes stale
    /// temporary files, then reads the file, setting a damaged one aside.
    /// Works without the lock where it cannot be taken (a read-only
    /// directory, or another zeta holding it past [`LOCK_WAIT`]), then
    /// removing and setting aside nothing.
    pub fn open(&self) -> Result<Current, Refusal> {
        let real = self.followed().map_err(Refusal::Io)?;
        let _lock = match real.lock() {
            Ok(lock) => lock,
            Err(Refusal::Locked) => {
                let held = io::Error::other("progress is locked by another zeta");
                let current = real.open_unlocked(held)?;
                return Ok(Current {
                    locked: true,
                    ..current
                });
            }
            Err(Refusal::Io(error)) => return real.open_unlocked(error),
            Err(refusal) => return Err(refusal),
        };
        real.remove_stale_temporaries();
        real.current()
    }

    /// [`Store::open`] when the lock could not be taken: `lock_error`.
    fn open_unlocked(&self, lock_error: io::Error) -> Result<Current, Refusal> {
        match self.load() {
            Ok(saved) => Ok(Current {
                saved,
                set_aside: None,
                locked: false,
            }),
            Err(error) if error.is_damaged() => Err(Refusal::NotSetAside {
                why: error.to_string(),
                error: lock_error,
            }),
            Err(error) => Err(refusal(error)),
        }
    }

    /// Saves `progress` merged with the file as it is now (see the module
    /// doc); says whether an old file had to be set aside first. On any
    /// failure the file is as it was.
    pub fn save(&self, progress: &Progress) -> Result<Option<SetAside>, Refusal> {
        let real = self.followed().map_err(Refusal::Io)?;
        if let Some(dir) = real.directory() {
            fs::create_dir_all(dir).map_err(Refusal::Io)?;
        }
        let _lock = real.lock()?;
        let current = real.current()?;
        let (merged, extra) = progress.merged_over(current.saved);
        let temporary = real
            .write_temporary(&file::to_text(&merged, &extra))
            .map_err(Refusal::Io)?;
        real.replace_with(&temporary)
            .inspect_err(|_| {
                let _ = fs::remove_file(&temporary);
            })
            .map_err(Refusal::Io)?;
        Ok(current.set_aside)
    }

    /// The store at the file the path leads to: the path itself, or the
    /// target of the symbolic link(s) it is (which need not exist yet).
    fn followed(&self) -> io::Result<Store> {
        let mut path = self.path.clone();
        for _ in 0..MAX_LINKS {
            match fs::symlink_metadata(&path) {
                Ok(metadata) if metadata.file_type().is_symlink() => {
                    let target = fs::read_link(&path)?;
                    path = match path.parent() {
                        Some(dir) => dir.join(target),
                        None => target,
                    };
                }
                Ok(_) => return Ok(Store::at(path)),
                Err(error) if nothing_there(&error) => return Ok(Store::at(path)),
                Err(error) => return Err(error),
            }
        }
        Err(io::Error::other(format!(
            "{} is a chain of more than {MAX_LINKS} symbolic links",
            self.path.display()
        )))
    }

    /// The file as it is now; a damaged one, or one with solved entries a
    /// rewrite would drop, is renamed to a backup first. Call under the lock.
    fn current(&self) -> Result<Current, Refusal> {
        let (saved, why) = match self.load() {
            Ok(Some(saved)) if saved.dropped > 0 => {
                let why = format!(
                    "{} solved or revealed entries are not exercise keys",
                    saved.dropped
                );
                (Some(saved), why)
            }
            Ok(saved) => {
                return Ok(Current {
                    saved,
                    set_aside: None,
                    locked: false,
                });
            }
            Err(error) if error.is_damaged() => (None, error.to_string()),
            Err(error) => return Err(refusal(error)),
        };
        match self.set_aside() {
            Ok(backup) => Ok(Current {
                saved,
                set_aside: Some(SetAside { backup, why }),
                locked: false,
            }),
            Err(error) => Err(Refusal::NotSetAside { why, error }),
        }
    }

    /// Renames the file to the first free `<name>.bak-<unix seconds>[-n]`.
    fn set_aside(&self) -> io::Result<PathBuf> {
        let seconds = SystemTime::now()
            .duration_since(SystemTime::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let stem = format!("{}.bak-{seconds}", self.file_name());
        let backup = (1..)
            .map(|n| match n {
                1 => self.path.with_file_name(&stem),
                n => self.path.with_file_name(format!("{stem}-{n}")),
            })
            .find(|candidate| !candidate.exists())
            .unwrap_or_else(|| self.path.with_file_name(&stem));
        fs::rename(&self.path, &backup)?;
        Ok(backup)
    }

    /// Takes the advisory lock on the lock file beside the progress file,
    /// waiting at most [`LOCK_WAIT`] for another workbook's save to finish;
    /// released when the returned file is dropped (or its process dies).
    /// The lock file is opened without following a symbolic link and
    /// without blocking, and must be a regular file.
    fn lock(&self) -> Result<File, Refusal> {
        let path = self.sibling(".", ".lock");
        let lock = open_lock_file(&path).map_err(|error| Refusal::Io(no_follow(&path, error)))?;
        if !lock.metadata().map_err(Refusal::Io)?.is_file() {
            return Err(Refusal::Io(io::Error::other(format!(
                "{} is not a regular file",
                path.display()
            ))));
        }
        let deadline = Instant::now() + LOCK_WAIT;
        loop {
            match lock.try_lock() {
                Ok(()) => return Ok(lock),
                Err(TryLockError::WouldBlock) if Instant::now() < deadline => {
                    thread::sleep(Duration::from_millis(10));
                }
                Err(TryLockError::WouldBlock) => return Err(Refusal::Locked),
                Err(TryLockError::Error(error)) => return Err(Refusal::Io(error)),
            }
        }
    }

    /// The temporary file this process's saves write first.
    pub fn temporary_path(&self) -> PathBuf {
        self.sibling(".", &format!(".{}.tmp", std::process::id()))
    }

    /// Writes `text` to a new temporary file and syncs it to disk. The
    /// file is created, never opened: whatever is at its name (a leftover
    /// of this pid, or a symbolic link planted there) is removed first, so
    /// a link's target is never written.
    fn write_temporary(&self, text: &str) -> io::Result<PathBuf> {
        let temporary = self.temporary_path();
        let create = || {
            File::options()
                .write(true)
                .create_new(true)
                .open(&temporary)
        };
        let created = match create() {
            Err(error) if error.kind() == io::ErrorKind::AlreadyExists => {
                fs::remove_file(&temporary)?;
                create()
            }
            created => created,
        };
        let written = created.and_then(|mut file| {
            file.write_all(text.as_bytes())?;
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

    /// Renames `temporary` over the file, then syncs the directory so that
    /// the rename itself is durable.
    fn replace_with(&self, temporary: &Path) -> io::Result<()> {
        fs::rename(temporary, &self.path)?;
        match self.directory() {
            Some(dir) => sync_directory(dir),
            None => Ok(()),
        }
    }

    /// Removes the temporary files of writers that died mid-save: those of
    /// a process that no longer runs, or older than [`STALE_AFTER`] (a
    /// process id may have been reused). Call under the lock, so that no
    /// writer that locks is between writing and renaming its own.
    fn remove_stale_temporaries(&self) {
        let Some(entries) = self.directory().and_then(|dir| fs::read_dir(dir).ok()) else {
            return;
        };
        let prefix = format!(".{}.", self.file_name());
        for entry in entries.flatten() {
            let name = entry.file_name();
            let Some(pid) = name
                .to_str()
                .and_then(|n| n.strip_prefix(&prefix))
                .and_then(|n| n.strip_suffix(".tmp"))
                .and_then(|pid| pid.parse::<u32>().ok())
            else {
                continue;
            };
            let old = entry
                .metadata()
                .and_then(|m| m.modified())
                .ok()
                .and_then(|modified| modified.elapsed().ok())
                .is_some_and(|age| age > STALE_AFTER);
            if old || !process_runs(pid) {
                let _ = fs::remove_file(entry.path());
            }
        }
    }

    /// `<before><file name><after>` in the file's directory.
    fn sibling(&self, before: &str, after: &str) -> PathBuf {
        self.path
            .with_file_name(format!("{before}{}{after}", self.file_name()))
    }

    fn file_name(&self) -> String {
        self.path
            .file_name()
            .unwrap_or_default()
            .to_string_lossy()
            .into_owned()
    }

    fn directory(&self) -> Option<&Path> {
        self.path.parent().filter(|d| !d.as_os_str().is_empty())
    }
}

/// Opens (creating it if need be) the lock file at `path` for writing,
/// without following a symbolic link and without blocking (a FIFO).
#[cfg(unix)]
fn open_lock_file(path: &Path) -> io::Result<File> {
    use rustix::fs::OFlags;
    use std::os::unix::fs::OpenOptionsExt;
    let flags = OFlags::NOFOLLOW | OFlags::NONBLOCK;
    File::options()
        .create(true)
        .truncate(false)
        .write(true)
        .custom_flags(flags.bits() as i32)
        .open(path)
}

#[cfg(not(unix))]
fn open_lock_file(path: &Path) -> io::Result<File> {
    File::options()
        .create(true)
        .truncate(false)
        .write(true)
        .open(path)
}

/// `error` from opening `path` without following links, said plainly when
/// the path is a symbolic link.
fn no_follow(path: &Path, error: io::Error) -> io::Error {
    let is_link = fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    if is_link {
        io::Error::other(format!(
            "{} is a symbolic link, and zeta follows none where it writes",
            path.display()
        ))
    } else {
        error
    }
}

/// A read error that means there is no file (not a file that is unusable):
/// it is missing, or a component of its path is not a directory.
fn nothing_there(error: &io::Error) -> bool {
    matches!(
        error.kind(),
        io::ErrorKind::NotFound | io::ErrorKind::NotADirectory
    )
}

/// The refusal for a file that is not damaged but cannot be used.
fn refusal(error: LoadError) -> Refusal {
    match error {
        LoadError::Newer(version) => Refusal::Newer(version),
        LoadError::Unreadable(error) => Refusal::Unreadable(read_error(error)),
        // Callers deal with damaged files first; one that came here would
        // be left alone, like an unreadable one.
        damaged => Refusal::Unreadable(ReadError::Io(io::Error::other(damaged.to_string()))),
    }
}

/// The [`ReadError`] `error` carries (see [`Store::load`]), or `error`
/// itself as the system's.
fn read_error(error: io::Error) -> ReadError {
    if !error.get_ref().is_some_and(|inner| inner.is::<ReadError>()) {
        return ReadError::Io(error);
    }
    match error
        .into_inner()
        .map(|inner| inner.downcast::<ReadError>())
    {
        Some(Ok(read)) => *read,
        Some(Err(other)) => ReadError::Io(io::Error::other(other)),
        None => ReadError::Io(io::Error::other("the file cannot be read")),
    }
}

/// Whether process `pid` is running (a process of another user counts).
#[cfg(unix)]
fn process_runs(pid: u32) -> bool {
    let Some(pid) = i32::try_from(pid)
        .ok()
        .and_then(rustix::process::Pid::from_raw)
    else {
        return false;
    };
    !matches!(
        rustix::process::test_kill_process(pid),
        Err(rustix::io::Errno::SRCH)
    )
}

/// Without a way to ask, every writer counts as running: only age decides.
#[cfg(not(unix))]
fn process_runs(_pid: u32) -> bool {
    true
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
