//! The time series that `zeta response` and `zeta simulate` stream: rows of
//! t and three values as CSV or JSON, written one at a time through a buffer
//! (memory does not grow with the number of rows).

use std::io::{self, BufWriter, Write};

use clap::ValueEnum;

use super::CliError;

/// `--format` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    Csv,
    Json,
}

/// One row: t and the values of the three columns after it.
pub type Row = (f64, [f64; 3]);

/// What can go wrong once output has started: writing, or computing a row
/// (the error says how).
pub enum Failure {
    Io(io::Error),
    Row(CliError),
}

impl From<io::Error> for Failure {
    fn from(error: io::Error) -> Failure {
        Failure::Io(error)
    }
}

impl From<CliError> for Failure {
    fn from(error: CliError) -> Failure {
        Failure::Row(error)
    }
}

/// Runs `write` on `out` through a buffer and flushes it. A closed pipe
/// (`zeta response | head`) is the reader's choice, not an error.
pub fn stream(
    out: &mut dyn Write,
    write: impl FnOnce(&mut BufWriter<&mut dyn Write>) -> Result<(), Failure>,
) -> Result<(), CliError> {
    let mut out = BufWriter::with_capacity(1 << 16, out);
    match write(&mut out).and_then(|()| out.flush().map_err(Failure::Io)) {
        Ok(()) => Ok(()),
        Err(Failure::Io(error)) if error.kind() == io::ErrorKind::BrokenPipe => Ok(()),
        Err(Failure::Io(error)) => Err(CliError::failure(format!(
            "cannot write the output: {error}"
        ))),
        Err(Failure::Row(error)) => Err(error),
    }
}

/// `t,<columns>`, then one line a row, in Rust's shortest round-trip form.
pub fn write_csv(
    out: &mut impl Write,
    columns: [&str; 3],
    rows: impl Iterator<Item = Result<Row, CliError>>,
) -> Result<(), Failure> {
    let [first, second, third] = columns;
    writeln!(out, "t,{first},{second},{third}")?;
    for row in rows {
        let (t, [a, b, c]) = row?;
        writeln!(out, "{t},{a},{b},{c}")?;
    }
    Ok(())
}

/// `{<head>,"samples":[{"t": …, "<column>": …, …}, …]}`, one sample a line;
/// `head` is the object's fields before the samples, as JSON text.
pub fn write_json(
    out: &mut impl Write,
    head: &str,
    columns: [&str; 3],
    rows: impl Iterator<Item = Result<Row, CliError>>,
) -> Result<(), Failure> {
    write!(out, "{{{head},\"samples\":[")?;
    let [first, second, third] = columns;
    for (i, row) in rows.enumerate() {
        let (t, [a, b, c]) = row?;
        let separator = if i == 0 { "" } else { "," };
        // Rust's `Display` is the shortest round-trip form and never uses
        // exponents, so every finite value is a valid JSON number.
        write!(
            out,
            "{separator}\n{{\"t\":{t},\"{first}\":{a},\"{second}\":{b},\"{third}\":{c}}}"
        )?;
    }
    out.write_all(b"\n]}\n")?;
    Ok(())
}
