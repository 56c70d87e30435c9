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

/// The row unchanged when every value is a number; else the failure naming
/// the first that is not, so that NaN or ∞ is never written (and JSON
/// always parses).
fn finite(row: Row, columns: [&str; 3]) -> Result<Row, CliError> {
    let (t, values) = row;
    let names = std::iter::once("t").chain(columns);
    let all = std::iter::once(t).chain(values);
    match names.zip(all).find(|(_, value)| !value.is_finite()) {
        None => Ok(row),
        Some((name, value)) => Err(CliError::failure(format!(
            "{name} at t = {t:e} came out as {value}, not a number; the output stops here"
        ))),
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
        let (t, [a, b, c]) = finite(row?, columns)?;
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
        let (t, [a, b, c]) = finite(row?, columns)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_that_is_not_a_number_is_never_written() {
        for json in [false, true] {
            let rows = vec![
                Ok((0.0, [1.0, 2.0, 3.0])),
                Ok((0.5, [0.1, f64::INFINITY, f64::NAN])),
            ];
            let mut out = Vec::new();
            let columns = ["x", "v", "a"];
            let result = if json {
                write_json(&mut out, "\"m\":1", columns, rows.into_iter())
            } else {
                write_csv(&mut out, columns, rows.into_iter())
            };
            let Err(Failure::Row(error)) = result else {
                panic!("json = {json}: the infinite v was accepted");
            };
            assert!(error.message.starts_with("v at t = 5e-1"), "{error}");
            let text = String::from_utf8(out).unwrap();
            assert!(!text.contains("inf") && !text.contains("NaN"), "{text}");
            assert!(text.contains('1'), "the good row is written: {text}");
        }
    }
}
