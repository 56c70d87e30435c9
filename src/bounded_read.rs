//! Reading a file or a stream a user names without letting it hang zeta or
//! fill the machine's memory: only regular files are read (a FIFO, socket
//! or device is refused after an open that cannot block), and never more
//! than a cap.
//!
//! Every read of user-named data goes through here: `zeta identify`'s
//! record (a file or stdin), `--data`, a lesson's `record`, and the
//! progress file.

use std::fmt;
use std::fs::{File, OpenOptions};
use std::io::{self, Read};
use std::path::Path;

/// The largest measured record zeta reads, from a file or from stdin, in
/// bytes (1 GiB): about 4·10⁷ samples of two columns, four times the
/// largest record the benchmarks time.
pub const MAX_RECORD_BYTES: u64 = 1 << 30;

/// Why a read was refused or failed.
#[derive(Debug)]
pub enum ReadError {
    /// Nothing is at the path.
    NotFound,
    /// The path names a folder.
    Folder,
    /// The path names a FIFO, socket or device, which could block forever
    /// or never end.
    NotRegular,
    /// More than `cap` bytes.
    TooLarge { cap: u64 },
    /// The operating system refused (permissions, a link loop…).
    Io(io::Error),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::NotFound => write!(f, "does not exist"),
            ReadError::Folder => write!(f, "is a folder, not a file"),
            ReadError::NotRegular => write!(
                f,
                "is not a regular file (a FIFO, socket or device), so it is not read"
            ),
            ReadError::TooLarge { cap } => {
                write!(
                    f,
                    "is larger than {}, the most zeta reads",
                    bytes_text(*cap)
                )
            }
            ReadError::Io(error) => write!(f, "cannot be read: {error}"),
        }
    }
}

impl std::error::Error for ReadError {}

impl From<io::Error> for ReadError {
    fn from(error: io::Error) -> Self {
        match error.kind() {
            io::ErrorKind::NotFound => ReadError::NotFound,
            _ => ReadError::Io(error),
        }
    }
}

/// The bytes of the regular file at `path` (a symbolic link to one is
/// followed), at most `cap` of them. The file is opened without blocking,
/// so a FIFO is refused instead of waiting for a writer.
pub fn regular_file(path: &Path, cap: u64) -> Result<Vec<u8>, ReadError> {
    let (file, length) = open_regular(path, cap)?;
    let capacity = usize::try_from(length).unwrap_or(0);
    capped(file, cap, capacity)
}

/// The regular file at `path`, opened as [`regular_file`] opens it, as a
/// reader for reading it piece by piece: a read past `cap` bytes fails with
/// an `io::Error` that carries [`ReadError::TooLarge`] (and
/// [`Capped::exceeded`] says so afterwards).
pub fn regular_file_reader(path: &Path, cap: u64) -> Result<Capped<File>, ReadError> {
    Ok(capped_reader(open_regular(path, cap)?.0, cap))
}

/// `reader` (stdin, say) for reading piece by piece, at most `cap` bytes:
/// a read past them fails as [`regular_file_reader`]'s does.
pub fn capped_reader<R: Read>(reader: R, cap: u64) -> Capped<R> {
    Capped {
        inner: reader.take(cap.saturating_add(1)),
        cap,
        given: 0,
    }
}

/// A reader that refuses to give more than its cap.
#[derive(Debug)]
pub struct Capped<R> {
    inner: io::Take<R>,
    cap: u64,
    given: u64,
}

impl<R> Capped<R> {
    /// Whether a read went past the cap (and so failed).
    pub fn exceeded(&self) -> bool {
        self.given > self.cap
    }

    /// [`ReadError::TooLarge`] for this reader's cap.
    pub fn too_large(&self) -> ReadError {
        ReadError::TooLarge { cap: self.cap }
    }
}

impl<R: Read> Read for Capped<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.given += n as u64;
        if self.given > self.cap {
            return Err(io::Error::other(self.too_large()));
        }
        Ok(n)
    }
}

/// The regular file at `path`, opened without blocking, and its length.
fn open_regular(path: &Path, cap: u64) -> Result<(File, u64), ReadError> {
    let file = open_nonblocking(path)?;
    let metadata = file.metadata()?;
    if metadata.is_dir() {
        return Err(ReadError::Folder);
    }
    if !metadata.is_file() {
        return Err(ReadError::NotRegular);
    }
    if metadata.len() > cap {
        return Err(ReadError::TooLarge { cap });
    }
    Ok((file, metadata.len()))
}

/// Everything `reader` gives (stdin, say), at most `cap` bytes: reading
/// stops one byte past the cap, so an endless stream is refused.
pub fn stream(reader: &mut dyn Read, cap: u64) -> Result<Vec<u8>, ReadError> {
    capped(reader, cap, 0)
}

fn capped(reader: impl Read, cap: u64, capacity: usize) -> Result<Vec<u8>, ReadError> {
    let mut bytes = Vec::with_capacity(capacity);
    reader.take(cap.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > cap {
        return Err(ReadError::TooLarge { cap });
    }
    Ok(bytes)
}

#[cfg(unix)]
fn open_nonblocking(path: &Path) -> io::Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    OpenOptions::new()
        .read(true)
        .custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32)
        .open(path)
}

#[cfg(not(unix))]
fn open_nonblocking(path: &Path) -> io::Result<File> {
    OpenOptions::new().read(true).open(path)
}

/// `1 GiB`, `1 MB`, `512 bytes`: a cap as people say it.
fn bytes_text(bytes: u64) -> String {
    const GIB: u64 = 1 << 30;
    const MIB: u64 = 1 << 20;
    match bytes {
        b if b >= GIB && b % GIB == 0 => format!("{} GiB", b / GIB),
        b if b >= MIB && b % MIB == 0 => format!("{} MiB", b / MIB),
        b if b >= 1_000_000 && b % 1_000_000 == 0 => format!("{} MB", b / 1_000_000),
        b => format!("{b} bytes"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[test]
    fn a_regular_file_is_read_whole() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.csv");
        std::fs::write(&path, "t,x\n0,1\n").unwrap();
        assert_eq!(regular_file(&path, 100).unwrap(), b"t,x\n0,1\n");
    }

    #[test]
    fn a_file_past_the_cap_is_refused_before_it_is_read() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("big.csv");
        std::fs::File::create(&path)
            .unwrap()
            .write_all(&[b'1'; 101])
            .unwrap();
        let error = regular_file(&path, 100).unwrap_err();
        assert!(
            matches!(error, ReadError::TooLarge { cap: 100 }),
            "{error:?}"
        );
        assert_eq!(
            error.to_string(),
            "is larger than 100 bytes, the most zeta reads"
        );
    }

    #[test]
    fn folders_and_missing_files_are_named_as_such() {
        let dir = tempfile::tempdir().unwrap();
        assert!(matches!(
            regular_file(dir.path(), 100),
            Err(ReadError::Folder)
        ));
        let missing = dir.path().join("nothing.csv");
        assert!(matches!(
            regular_file(&missing, 100),
            Err(ReadError::NotFound)
        ));
    }

    #[cfg(unix)]
    #[test]
    fn a_device_is_refused_without_reading_it() {
        let error = regular_file(Path::new("/dev/zero"), MAX_RECORD_BYTES).unwrap_err();
        assert!(matches!(error, ReadError::NotRegular), "{error:?}");
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_refused_without_waiting_for_a_writer() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(made.success());
        let error = regular_file(&fifo, 100).unwrap_err();
        assert!(matches!(error, ReadError::NotRegular), "{error:?}");
    }

    #[test]
    fn an_endless_stream_stops_one_byte_past_the_cap() {
        let mut zeros = io::repeat(0);
        let error = stream(&mut zeros, 1000).unwrap_err();
        assert!(matches!(error, ReadError::TooLarge { cap: 1000 }));
        let mut short: &[u8] = b"0,1\n";
        assert_eq!(stream(&mut short, 1000).unwrap(), b"0,1\n");
    }

    #[test]
    fn a_reader_fails_past_its_cap() {
        let mut zeros = capped_reader(io::repeat(0), 1000);
        assert!(io::copy(&mut zeros, &mut io::sink()).is_err());
        assert!(zeros.exceeded());
        assert_eq!(
            zeros.too_large().to_string(),
            "is larger than 1000 bytes, the most zeta reads"
        );
        let mut short = capped_reader(&b"0,1\n"[..], 4);
        let mut text = String::new();
        short.read_to_string(&mut text).unwrap();
        assert_eq!(text, "0,1\n");
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.csv");
        std::fs::write(&path, "t,x\n0,1\n").unwrap();
        let mut text = String::new();
        regular_file_reader(&path, 100)
            .unwrap()
            .read_to_string(&mut text)
            .unwrap();
        assert_eq!(text, "t,x\n0,1\n");
        assert!(matches!(
            regular_file_reader(Path::new("/dev/zero"), 100),
            Err(ReadError::NotRegular)
        ));
    }

    #[test]
    fn caps_read_as_people_say_them() {
        assert_eq!(bytes_text(MAX_RECORD_BYTES), "1 GiB");
        assert_eq!(bytes_text(1_000_000), "1 MB");
        assert_eq!(bytes_text(2 << 20), "2 MiB");
        assert_eq!(bytes_text(7), "7 bytes");
    }
}
