//! Standard output, the boundary every command's output crosses: text for
//! a person made harmless ([`sanitize::for_terminal`]), data for a program
//! (JSON, SVG, a completion script, a manual page) written as it is, and
//! a closed stdout (`zeta solve >&-`) reported like a full disk instead of
//! being taken for success, as Rust's std does with a closed descriptor.

use std::io::{self, Write};

use super::CliError;
use crate::sanitize;

/// Who reads what a command prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reader {
    /// A person at a terminal: control and bidirectional characters that
    /// came from a file are made visible.
    Person,
    /// A program: JSON (whose strings escape every control character
    /// below U+0020 themselves), SVG, a script or a manual page, as is.
    Program,
}

/// Writes `text` to stdout for `reader`; a closed pipe is not an error.
pub fn print(text: String, reader: Reader) -> Result<(), CliError> {
    let text = match reader {
        Reader::Person => sanitize::for_terminal(&text),
        Reader::Program => text.into(),
    };
    let mut out = Stdout::lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(error) if error.kind() == io::ErrorKind::BrokenPipe => Ok(()),
        Err(error) => Err(CliError::failure(format!(
            "cannot write the output: {error}"
        ))),
    }
}

/// Locked stdout that fails its first write when stdout is closed.
pub struct Stdout {
    inner: io::StdoutLock<'static>,
    checked: bool,
}

impl Stdout {
    pub fn lock() -> Stdout {
        Stdout {
            inner: io::stdout().lock(),
            checked: false,
        }
    }
}

impl Write for Stdout {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        if !self.checked {
            if is_closed() {
                return Err(io::Error::other("stdout is closed"));
            }
            self.checked = true;
        }
        self.inner.write(bytes)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

/// Whether the process was started without a stdout (`>&-`). Rust's
/// runtime opens /dev/null on a closed descriptor before `main`, so the
/// question is asked earlier still, by a constructor the loader runs
/// ([`record_stdout`] in `.init_array`, as std records the arguments).
#[cfg(target_os = "linux")]
fn is_closed() -> bool {
    STARTED_WITHOUT_STDOUT.load(std::sync::atomic::Ordering::Relaxed)
}

#[cfg(target_os = "linux")]
static STARTED_WITHOUT_STDOUT: std::sync::atomic::AtomicBool =
    std::sync::atomic::AtomicBool::new(false);

#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".init_array")]
static RECORD_STDOUT: extern "C" fn() = record_stdout;

/// Runs before `main`: records whether descriptor 1 is open.
#[cfg(target_os = "linux")]
extern "C" fn record_stdout() {
    let closed = matches!(
        rustix::io::fcntl_getfd(rustix::stdio::stdout()),
        Err(rustix::io::Errno::BADF)
    );
    STARTED_WITHOUT_STDOUT.store(closed, std::sync::atomic::Ordering::Relaxed);
}

#[cfg(not(target_os = "linux"))]
fn is_closed() -> bool {
    false
}
