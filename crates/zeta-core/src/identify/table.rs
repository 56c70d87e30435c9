//! Reading a measured record: a text table with one sample a row.
//!
//! Cells are separated by tabs, semicolons, commas or runs of whitespace
//! (the first row decides which); cells may be quoted; `#` starts a comment
//! line; an optional first row of names (`time_s,accel`,
//! `"Time (s)","Displacement (m)"`) is a header. Only the two columns used
//! are read, so other columns may hold anything. With a sample rate the
//! record has no time column: t_i = i / rate.

use std::fmt;

use super::Record;

/// A column chosen by its 1-based number or by its name in the header.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Column {
    Number(usize),
    Name(String),
}

impl Column {
    /// `"2"` is column 2, anything else a name.
    pub fn parse(text: &str) -> Column {
        match text.trim().parse::<usize>() {
            Ok(number) => Column::Number(number),
            Err(_) => Column::Name(text.trim().to_string()),
        }
    }
}

/// Which columns hold time and signal, or the sample rate when there is no
/// time column.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Layout {
    /// Default: column 1 (not read with a rate).
    pub time: Option<Column>,
    /// Default: column 2, or column 1 with a rate.
    pub signal: Option<Column>,
    /// Samples a second: time stamps i / rate instead of a time column.
    pub rate: Option<f64>,
}

/// What is wrong with a record, as one line that names where: the source,
/// and the line and column when the problem is in one cell.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TableError {
    /// The option at fault (`time`, `signal`, `rate`), when it is one.
    pub option: Option<&'static str>,
    pub message: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.option {
            Some(option) => write!(f, "--{option}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

/// How the cells of a row are separated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Separator {
    /// An ASCII character.
    Char(u8),
    /// Runs of ASCII blanks.
    Whitespace,
}

impl Separator {
    /// Tab, then semicolon, then comma, whichever the row has first in that
    /// order; otherwise whitespace.
    fn of(row: &str) -> Separator {
        [b'\t', b';', b',']
            .into_iter()
            .find(|&c| row.as_bytes().contains(&c))
            .map_or(Separator::Whitespace, Separator::Char)
    }

    fn is(self, byte: u8) -> bool {
        match self {
            Separator::Char(separator) => byte == separator,
            Separator::Whitespace => byte.is_ascii_whitespace(),
        }
    }
}

/// The cells of `row` as (byte offset of the cell in the row, its text
/// without surrounding blanks and quotes); separators inside quotes do not
/// split a cell.
fn cells(row: &str, separator: Separator) -> Vec<(usize, &str)> {
    // Separators and quotes are ASCII, which never occurs inside a UTF-8
    // sequence: scanning bytes finds them and slicing there is safe.
    let mut raw = Vec::with_capacity(4);
    let (mut start, mut quoted) = (0, false);
    for (i, &byte) in row.as_bytes().iter().enumerate() {
        if byte == b'"' {
            quoted = !quoted;
        } else if !quoted && separator.is(byte) {
            raw.push((start, &row[start..i]));
            start = i + 1;
        }
    }
    raw.push((start, &row[start..]));
    if separator == Separator::Whitespace {
        raw.retain(|(_, cell)| !cell.is_empty());
    }
    raw.into_iter()
        .map(|(offset, cell)| {
            let trimmed = cell.trim_start();
            let offset = offset + cell.len() - trimmed.len();
            let trimmed = trimmed.trim_end();
            let unquoted = trimmed
                .strip_prefix('"')
                .and_then(|inner| inner.strip_suffix('"'))
                .unwrap_or(trimmed);
            (offset, unquoted.trim())
        })
        .collect()
}

/// A cell as a number: a decimal comma is accepted when commas do not
/// separate cells (`9,81` in a semicolon-separated export).
fn number(cell: &str, separator: Separator) -> Option<f64> {
    cell.parse().ok().or_else(|| {
        let comma_decimal = separator != Separator::Char(b',') && !cell.contains('.');
        comma_decimal
            .then(|| cell.replacen(',', ".", 1).parse().ok())
            .flatten()
    })
}

/// The rows that carry data: (1-based line number, text); blank lines and
/// `#` comments left out, a byte-order mark removed.
fn rows(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.trim_start_matches('\u{feff}')
        .lines()
        .enumerate()
        .map(|(index, line)| (index + 1, line))
        .filter(|(_, line)| {
            let line = line.trim();
            !line.is_empty() && !line.starts_with('#')
        })
}

/// Reads `text` (from `source`, a path or `stdin`, named in errors) as a
/// record of time and signal.
pub fn read(text: &str, source: &str, layout: &Layout) -> Result<Record, TableError> {
    let plain = |message: String| TableError {
        option: None,
        message: format!("{source}: {message}"),
    };
    let at = |place: String, message: String| TableError {
        option: None,
        message: format!("{source}:{place}: {message}"),
    };
    if text.trim().is_empty() {
        return Err(plain("the file is empty".into()));
    }
    let mut rows = rows(text).peekable();
    let Some(&(_, first)) = rows.peek() else {
        return Err(plain("no rows of numbers, only comments".into()));
    };
    let separator = Separator::of(first);
    let first_cells = cells(first, separator);
    let header: Option<Vec<String>> = first_cells
        .iter()
        .all(|(_, cell)| number(cell, separator).is_none())
        .then(|| first_cells.iter().map(|(_, c)| c.to_string()).collect());
    if header.is_some() {
        rows.next();
    }
    let columns = Columns::choose(layout, header.as_deref(), first_cells.len())?;
    let mut record = Record::default();
    for (line, row) in rows {
        let cells = cells(row, separator);
        let value = |column: usize, name: &str| -> Result<f64, TableError> {
            let Some(&(offset, cell)) = cells.get(column) else {
                return Err(at(
                    line.to_string(),
                    format!(
                        "no cell in column {} ({name}); the row has {}",
                        column + 1,
                        cells.len()
                    ),
                ));
            };
            let place = format!("{line}:{}", row[..offset].chars().count() + 1);
            match number(cell, separator) {
                Some(value) if value.is_finite() => Ok(value),
                Some(_) => Err(at(
                    place,
                    format!("'{cell}' is not a finite number ({name})"),
                )),
                None => Err(at(place, format!("'{cell}' is not a number ({name})"))),
            }
        };
        let signal = value(columns.signal, "signal")?;
        let time = match columns.time {
            Some(column) => value(column, "time")?,
            None => record.time.len() as f64 / layout.rate.unwrap_or(1.0),
        };
        if let Some(&previous) = record.time.last()
            && time <= previous
        {
            return Err(at(
                line.to_string(),
                format!("time {time} does not increase (the row before has {previous})"),
            ));
        }
        record.time.push(time);
        record.signal.push(signal);
    }
    if record.time.is_empty() {
        return Err(plain("no rows of numbers, only a header".into()));
    }
    record.signal_name = header.map(|names| names[columns.signal].clone());
    Ok(record)
}

/// The 0-based columns read: time (none with a rate) and signal.
struct Columns {
    time: Option<usize>,
    signal: usize,
}

impl Columns {
    fn choose(
        layout: &Layout,
        header: Option<&[String]>,
        count: usize,
    ) -> Result<Columns, TableError> {
        let time = match layout.rate {
            Some(rate) if !(rate.is_finite() && rate > 0.0) => {
                return Err(TableError {
                    option: Some("rate"),
                    message: format!("the sample rate must be a positive number of Hz, not {rate}"),
                });
            }
            Some(_) => None,
            None if count == 1 && layout.time.is_none() && layout.signal.is_none() => {
                return Err(TableError {
                    option: Some("rate"),
                    message: "the file has one column: give the sample rate in Hz".into(),
                });
            }
            None => Some(resolve(layout.time.as_ref(), 1, "time", header, count)?),
        };
        let default_signal = if time.is_some() { 2 } else { 1 };
        let signal = resolve(
            layout.signal.as_ref(),
            default_signal,
            "signal",
            header,
            count,
        )?;
        if time == Some(signal) {
            return Err(TableError {
                option: Some("signal"),
                message: format!("column {} is already the time", signal + 1),
            });
        }
        Ok(Columns { time, signal })
    }
}

/// The 0-based index of `column` (or of the 1-based `default`).
fn resolve(
    column: Option<&Column>,
    default: usize,
    option: &'static str,
    header: Option<&[String]>,
    count: usize,
) -> Result<usize, TableError> {
    let error = |message: String| TableError {
        option: Some(option),
        message,
    };
    let number = match column {
        None => default,
        Some(Column::Number(0)) => return Err(error("columns are numbered from 1".into())),
        Some(Column::Number(number)) => *number,
        Some(Column::Name(name)) => {
            let Some(names) = header else {
                return Err(error(format!(
                    "no header row to find '{name}' in: give the column's number"
                )));
            };
            return names
                .iter()
                .position(|n| n.eq_ignore_ascii_case(name))
                .ok_or_else(|| {
                    error(format!(
                        "no column named '{name}'; the columns are {}",
                        names.join(", ")
                    ))
                });
        }
    };
    if number > count {
        return Err(error(format!(
            "there is no column {number}: the file has {count}"
        )));
    }
    Ok(number - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_default(text: &str) -> Result<Record, TableError> {
        read(text, "r.csv", &Layout::default())
    }

    #[test]
    fn every_separator_and_a_quoted_header() {
        for text in [
            "t,x\n0,1\n0.5,-2\n",
            "t;x\n0;1\n0.5;-2\n",
            "t\tx\n0\t1\n0.5\t-2\n",
            "  t   x\n 0  1\n0.5   -2  \n",
            "\"Time (s)\",\"Displacement (m)\"\n\"0\",\"1\"\n0.5,-2\n",
            "\"Time (s)\" \"x\"\n0 1\n0.5 -2\n",
        ] {
            let record = read_default(text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            assert_eq!(record.time, [0.0, 0.5], "{text:?}");
            assert_eq!(record.signal, [1.0, -2.0], "{text:?}");
        }
        let record = read_default("\"Time (s)\",\"Displacement (m)\"\n0,1\n").unwrap();
        assert_eq!(record.signal_name.as_deref(), Some("Displacement (m)"));
    }

    #[test]
    fn comments_blank_lines_crlf_and_a_byte_order_mark() {
        let text = "\u{feff}# logger v2\r\ntime,a\r\n\r\n# released\r\n1,2\r\n2,3\r\n";
        let record = read_default(text).unwrap();
        assert_eq!(record.time, [1.0, 2.0]);
        assert_eq!(record.signal, [2.0, 3.0]);
    }

    #[test]
    fn a_decimal_comma_when_commas_do_not_separate() {
        let record = read_default("t;x\n0,5;9,81\n1;-0,25\n").unwrap();
        assert_eq!(record.time, [0.5, 1.0]);
        assert_eq!(record.signal, [9.81, -0.25]);
    }

    #[test]
    fn columns_by_name_or_number_and_other_columns_ignored() {
        let text = "id,time_s,accel,note\n1,0.0,9.8,ok\n2,0.1,9.7,late\n";
        let layout = Layout {
            time: Some(Column::parse("TIME_S")),
            signal: Some(Column::parse("3")),
            rate: None,
        };
        let record = read(text, "r.csv", &layout).unwrap();
        assert_eq!(record.time, [0.0, 0.1]);
        assert_eq!(record.signal, [9.8, 9.7]);
    }

    #[test]
    fn a_rate_gives_the_time_stamps() {
        let layout = Layout {
            rate: Some(4.0),
            ..Layout::default()
        };
        let record = read("3\n4\n5\n", "r.txt", &layout).unwrap();
        assert_eq!(record.time, [0.0, 0.25, 0.5]);
        assert_eq!(record.signal, [3.0, 4.0, 5.0]);
    }

    #[test]
    fn bad_cells_are_named_by_line_and_column() {
        let error = read_default("t,x\n0,1\n0.1, abc\n").unwrap_err();
        assert_eq!(
            error.to_string(),
            "r.csv:3:6: 'abc' is not a number (signal)"
        );
        let error = read_default("t,x\n0,NaN\n").unwrap_err();
        assert_eq!(
            error.to_string(),
            "r.csv:2:3: 'NaN' is not a finite number (signal)"
        );
        let error = read_default("0,1\n0,2\n").unwrap_err();
        assert_eq!(
            error.to_string(),
            "r.csv:2: time 0 does not increase (the row before has 0)"
        );
        let error = read_default("0,1\n1\n").unwrap_err();
        assert!(
            error
                .to_string()
                .starts_with("r.csv:2: no cell in column 2"),
            "{error}"
        );
    }

    #[test]
    fn files_without_numbers() {
        assert_eq!(
            read_default(" \n").unwrap_err().to_string(),
            "r.csv: the file is empty"
        );
        assert!(
            read_default("# only\n")
                .unwrap_err()
                .to_string()
                .contains("no rows")
        );
        assert!(
            read_default("t,x\n")
                .unwrap_err()
                .to_string()
                .contains("no rows")
        );
    }

    #[test]
    fn columns_that_do_not_exist() {
        let by = |time: Option<&str>, signal: Option<&str>| Layout {
            time: time.map(Column::parse),
            signal: signal.map(Column::parse),
            rate: None,
        };
        let message =
            |text: &str, layout: Layout| read(text, "r", &layout).unwrap_err().to_string();
        assert_eq!(
            message("t,x\n0,1\n", by(None, Some("y"))),
            "--signal: no column named 'y'; the columns are t, x"
        );
        assert!(message("0,1\n", by(Some("t"), None)).starts_with("--time: no header row"));
        assert_eq!(
            message("0,1\n", by(None, Some("3"))),
            "--signal: there is no column 3: the file has 2"
        );
        assert_eq!(
            message("0,1\n", by(Some("0"), None)),
            "--time: columns are numbered from 1"
        );
        assert_eq!(
            message("0,1\n", by(None, Some("1"))),
            "--signal: column 1 is already the time"
        );
        assert!(
            message("1\n2\n", Layout::default()).starts_with("--rate: the file has one column")
        );
        let zero_rate = Layout {
            rate: Some(0.0),
            ..Layout::default()
        };
        assert_eq!(
            message("1\n", zero_rate),
            "--rate: the sample rate must be a positive number of Hz, not 0"
        );
    }
}
