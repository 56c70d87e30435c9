//! The one error type of the command line: one line for stderr, and the exit
//! status that goes with it.

use std::fmt;
use std::io::{self, Write};
use std::process::ExitCode;

use crate::expr::DefinitionErrorKind;
use crate::inputs::InputError;
use crate::sanitize;

/// Exit status for bad input of any kind.
pub const BAD_INPUT: u8 = 2;
/// Exit status for a failure that is not the input's fault.
pub const FAILURE: u8 = 1;

/// A failed command: what to tell the user, in one line, and how to exit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CliError {
    pub message: String,
    pub status: u8,
}

impl CliError {
    /// Bad input: exit status 2.
    pub fn input(message: impl Into<String>) -> CliError {
        CliError {
            message: message.into(),
            status: BAD_INPUT,
        }
    }

    /// A failure after the input was accepted: exit status 1.
    pub fn failure(message: impl Into<String>) -> CliError {
        CliError {
            message: message.into(),
            status: FAILURE,
        }
    }

    /// A problem with option `--name`: `--c: unknown name 'kk' at column 3`.
    pub fn option(name: &str, detail: impl fmt::Display) -> CliError {
        CliError::input(format!("--{name}: {detail}"))
    }

    /// Prints the message on stderr (one line) and gives the exit status,
    /// the same when stderr cannot be written.
    pub fn report(&self) -> ExitCode {
        let line = self.message.replace('\n', " ");
        to_stderr(&format!("zeta: {line}"));
        ExitCode::from(self.status)
    }
}

/// Writes `line` and a newline on stderr, on one line whatever it quotes
/// ([`sanitize::for_one_line`]: a control character from a file is shown,
/// never sent). A stderr that cannot be written (`2>/dev/full`, a closed
/// pipe) has no one to tell: the write is dropped, where `eprintln!` would
/// panic.
pub fn to_stderr(line: &str) {
    let _ = writeln!(io::stderr().lock(), "{}", sanitize::for_one_line(line));
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl From<InputError> for CliError {
    /// Names the option: `--k: k must be greater than 0 …`.
    fn from(error: InputError) -> CliError {
        let name = error.name().to_string();
        match &error {
            InputError::Expression(definition) => match definition.kind() {
                DefinitionErrorKind::Invalid(expr) => CliError::option(&name, expr),
                _ => CliError::option(&name, definition),
            },
            InputError::Physics(physics) => CliError::option(&name, physics),
        }
    }
}
