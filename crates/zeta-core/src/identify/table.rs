//! Reading a measured record: a text table with one sample a row.
//!
//! Cells are separated by tabs, semicolons, commas or runs of whitespace
//! (the first row decides which, counting only separators outside quotes);
//! cells may be quoted; `#` starts a comment line; an optional first row of
//! names (`time_s,accel`, `"Time (s)","Displacement (m)"`) is a header. Only
//! the two columns used are read, so other columns may hold anything. With
//! a sample rate the record has no time column: t_i = i / rate.
//!
//! The table is read as bytes, row by row from a stream, straight into the
//! two columns of numbers: nothing of the text is kept, and a cell's
//! `line:column` is worked out only for an error. UTF-8 (with or without a
//! byte-order mark) and UTF-16 (as Excel's "Unicode text" saves it) are
//! read; in any other 8-bit encoding the numbers are ASCII anyway, and a
//! header that is not UTF-8 is read as Windows-1252 (a German Excel export's
//! `Weg (µm)`).

use std::fmt;
use std::io::{self, BufRead, BufReader, Read};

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

/// The slowest and the fastest sample rate accepted, Hz: the limits `zeta
/// solve` puts on its parameters (1e-50 … 1e50), so that every time stamp
/// and every frequency found is a number.
pub const RATE_LIMITS: [f64; 2] = [1e-50, 1e50];

/// The longest line read, in bytes: a row of numbers is far shorter, and a
/// stream without line breaks is refused after this much.
pub const MAX_LINE_BYTES: usize = 16 << 20;

/// The most characters of a cell or a name that an error quotes.
pub const ECHO_CHARS: usize = 40;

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

/// `text` cut to [`ECHO_CHARS`] characters, saying how long it was: an
/// error quoting a megabyte cell or a 309-digit number stays one line.
pub fn echo(text: &str) -> String {
    let count = text.chars().count();
    if count <= ECHO_CHARS {
        return text.to_string();
    }
    let head: String = text.chars().take(ECHO_CHARS).collect();
    format!("{head}… ({count} characters)")
}

/// `value` as `{}` writes it in the ordinary range, else with an exponent
/// (`1e300`, not 301 digits).
pub fn short_number(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude == 0.0 || (1e-6..1e15).contains(&magnitude) || !value.is_finite() {
        value.to_string()
    } else {
        format!("{value:e}")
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
    /// Tab, then semicolon, then comma, whichever the row has outside
    /// quotes first in that order; otherwise whitespace.
    fn of(row: &[u8]) -> Separator {
        let mut quoted = false;
        let mut seen = [false; 3];
        for &byte in row {
            match byte {
                b'"' => quoted = !quoted,
                b'\t' if !quoted => seen[0] = true,
                b';' if !quoted => seen[1] = true,
                b',' if !quoted => seen[2] = true,
                _ => {}
            }
        }
        [b'\t', b';', b',']
            .into_iter()
            .zip(seen)
            .find(|&(_, seen)| seen)
            .map_or(Separator::Whitespace, |(c, _)| Separator::Char(c))
    }

    fn is(self, byte: u8) -> bool {
        match self {
            Separator::Char(separator) => byte == separator,
            Separator::Whitespace => byte == b' ' || byte == b'\t',
        }
    }
}

/// The cells of `row` as byte ranges, surrounding blanks and quotes left
/// out; separators inside quotes do not split a cell. Stops after `needed`
/// cells (the rest of a row is not looked at).
fn cells(row: &[u8], separator: Separator, needed: usize, out: &mut Vec<(usize, usize)>) {
    out.clear();
    let (mut start, mut quoted) = (0, false);
    let push = |start: usize, end: usize, out: &mut Vec<(usize, usize)>| {
        let (start, end) = trimmed(row, start, end);
        if separator != Separator::Whitespace || start < end {
            out.push((start, end));
        }
    };
    for (i, &byte) in row.iter().enumerate() {
        if byte == b'"' {
            quoted = !quoted;
        } else if !quoted && separator.is(byte) {
            push(start, i, out);
            start = i + 1;
            if out.len() >= needed {
                return;
            }
        }
    }
    push(start, row.len(), out);
}

/// `start..end` of `row` without blanks around it and one pair of quotes.
fn trimmed(row: &[u8], mut start: usize, mut end: usize) -> (usize, usize) {
    let blank = |b: u8| b == b' ' || b == b'\t';
    for _ in 0..2 {
        while start < end && blank(row[start]) {
            start += 1;
        }
        while end > start && blank(row[end - 1]) {
            end -= 1;
        }
        if end - start >= 2 && row[start] == b'"' && row[end - 1] == b'"' {
            start += 1;
            end -= 1;
        } else {
            break;
        }
    }
    (start, end)
}

/// A cell as a number: a decimal comma is accepted when commas do not
/// separate cells (`9,81` in a semicolon-separated export).
fn number(cell: &[u8], separator: Separator) -> Option<f64> {
    if let Ok(value) = std::str::from_utf8(cell).ok()?.parse() {
        return Some(value);
    }
    let comma = cell.iter().position(|&b| b == b',')?;
    if separator == Separator::Char(b',') || cell.contains(&b'.') || cell.len() > 64 {
        return None;
    }
    let mut copy = [0u8; 64];
    copy[..cell.len()].copy_from_slice(cell);
    copy[comma] = b'.';
    std::str::from_utf8(&copy[..cell.len()]).ok()?.parse().ok()
}

/// A header cell or an echoed cell as text: UTF-8 if it is, else
/// Windows-1252 (what Excel writes on a German or French Windows).
fn text_of(bytes: &[u8]) -> String {
    match std::str::from_utf8(bytes) {
        Ok(text) => text.to_string(),
        Err(_) => bytes.iter().map(|&b| windows_1252(b)).collect(),
    }
}

/// The character of `byte` in Windows-1252 (Latin-1 but for 0x80–0x9F).
fn windows_1252(byte: u8) -> char {
    const HIGH: [char; 32] = [
        '€', '\u{81}', '‚', 'ƒ', '„', '…', '†', '‡', 'ˆ', '‰', 'Š', '‹', 'Œ', '\u{8d}', 'Ž',
        '\u{8f}', '\u{90}', '‘', '’', '“', '”', '•', '–', '—', '˜', '™', 'š', '›', 'œ', '\u{9d}',
        'ž', 'Ÿ',
    ];
    match byte {
        0x80..=0x9f => HIGH[usize::from(byte - 0x80)],
        _ => char::from(byte),
    }
}

/// Reads `text` (from `source`, a path or `stdin`, named in errors) as a
/// record of time and signal.
pub fn read(text: &str, source: &str, layout: &Layout) -> Result<Record, TableError> {
    read_from(text.as_bytes(), source, layout)
}

/// Reads the table that `reader` gives (from `source`, named in errors) as
/// a record of time and signal, a row at a time: memory holds the two
/// columns of numbers and one row of text.
pub fn read_from(reader: impl Read, source: &str, layout: &Layout) -> Result<Record, TableError> {
    let mut input = BufReader::with_capacity(1 << 16, reader);
    let head = input.fill_buf().map_err(|e| io_error(source, &e))?;
    match Encoding::of(head) {
        Encoding::Utf16 { big_endian } => {
            let decoded = Utf16::new(input, big_endian);
            Reader::new(BufReader::with_capacity(1 << 16, decoded), source, layout).read()
        }
        Encoding::Bytes => Reader::new(input, source, layout).read(),
    }
}

/// The message for a failed read (a cap, a device, an I/O error).
fn io_error(source: &str, error: &io::Error) -> TableError {
    let message = if error.kind() == io::ErrorKind::InvalidData {
        format!("{source}: {error}")
    } else {
        format!("{source}: cannot be read: {error}")
    };
    TableError {
        option: None,
        message,
    }
}

/// How the bytes of a table are to be read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Encoding {
    /// UTF-8 or an 8-bit code page: the numbers are ASCII either way.
    Bytes,
    Utf16 {
        big_endian: bool,
    },
}

impl Encoding {
    /// From the byte-order mark, or, without one, from the zero bytes that
    /// ASCII text in UTF-16 has at every other place.
    fn of(head: &[u8]) -> Encoding {
        match head {
            [0xff, 0xfe, ..] => Encoding::Utf16 { big_endian: false },
            [0xfe, 0xff, ..] => Encoding::Utf16 { big_endian: true },
            [a, 0, b, 0, ..] if *a != 0 && *b != 0 => Encoding::Utf16 { big_endian: false },
            [0, a, 0, b, ..] if *a != 0 && *b != 0 => Encoding::Utf16 { big_endian: true },
            _ => Encoding::Bytes,
        }
    }
}

/// UTF-16 turned into UTF-8 as it is read (a byte-order mark dropped).
struct Utf16<R> {
    inner: R,
    big_endian: bool,
    /// A high surrogate waiting for its low half.
    pending: Option<u16>,
    /// Decoded bytes not yet handed out.
    out: Vec<u8>,
    given: usize,
    started: bool,
}

impl<R: BufRead> Utf16<R> {
    fn new(inner: R, big_endian: bool) -> Utf16<R> {
        Utf16 {
            inner,
            big_endian,
            pending: None,
            out: Vec::new(),
            given: 0,
            started: false,
        }
    }

    /// Decodes the next chunk into `out`; false at the end.
    fn refill(&mut self) -> io::Result<bool> {
        self.out.clear();
        self.given = 0;
        let chunk = self.inner.fill_buf()?;
        if chunk.is_empty() {
            if self.pending.is_some() {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidData,
                    "not a text file (UTF-16 that ends inside a character)",
                ));
            }
            return Ok(false);
        }
        if chunk.len() == 1 {
            // One byte left, or a read that split a code unit: get the other.
            let first = chunk[0];
            self.inner.consume(1);
            let mut second = [0u8];
            if self.inner.read(&mut second)? == 0 {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidData,
                    "not a text file (UTF-16 with an odd number of bytes)",
                ));
            }
            self.push_unit([first, second[0]])?;
            return Ok(true);
        }
        let even = chunk.len() & !1;
        let units: Vec<[u8; 2]> = chunk[..even]
            .chunks_exact(2)
            .map(|p| [p[0], p[1]])
            .collect();
        self.inner.consume(even);
        for unit in units {
            self.push_unit(unit)?;
        }
        Ok(true)
    }

    fn push_unit(&mut self, bytes: [u8; 2]) -> io::Result<()> {
        let unit = if self.big_endian {
            u16::from_be_bytes(bytes)
        } else {
            u16::from_le_bytes(bytes)
        };
        if !self.started {
            self.started = true;
            if unit == 0xfeff {
                return Ok(());
            }
        }
        let decoded = match self.pending.take() {
            Some(high) if (0xdc00..0xe000).contains(&unit) => char::from_u32(
                0x10000 + ((u32::from(high) - 0xd800) << 10) + (u32::from(unit) - 0xdc00),
            ),
            Some(_) => None,
            None if (0xd800..0xdc00).contains(&unit) => {
                self.pending = Some(unit);
                return Ok(());
            }
            None => char::from_u32(u32::from(unit)),
        };
        let c = decoded.ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidData,
                "not a text file (invalid UTF-16)",
            )
        })?;
        let mut buffer = [0u8; 4];
        self.out
            .extend_from_slice(c.encode_utf8(&mut buffer).as_bytes());
        Ok(())
    }
}

impl<R: BufRead> Read for Utf16<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        while self.given == self.out.len() {
            if !self.refill()? {
                return Ok(0);
            }
        }
        let n = buf.len().min(self.out.len() - self.given);
        buf[..n].copy_from_slice(&self.out[self.given..self.given + n]);
        self.given += n;
        Ok(n)
    }
}

/// The table being read: its lines, what the first row decided, the record so far.
struct Reader<'a, R> {
    input: R,
    source: &'a str,
    layout: &'a Layout,
    /// The current line, without its line break.
    line: Vec<u8>,
    /// Its 1-based number.
    number: usize,
    /// Whether a `#` comment was skipped (a file of comments is not empty).
    comments: bool,
}

/// What the first row decides.
struct Shape {
    separator: Separator,
    columns: Columns,
    /// Cells a data row must have split off: up to the last column read.
    needed: usize,
}

impl<'a, R: BufRead> Reader<'a, R> {
    fn new(input: R, source: &'a str, layout: &'a Layout) -> Reader<'a, R> {
        Reader {
            input,
            source,
            layout,
            line: Vec::with_capacity(256),
            number: 0,
            comments: false,
        }
    }

    fn plain(&self, message: String) -> TableError {
        TableError {
            option: None,
            message: format!("{}: {message}", self.source),
        }
    }

    /// The next line that carries data (blank lines and `#` comments
    /// skipped), in `self.line`; false at the end.
    fn next_row(&mut self) -> Result<bool, TableError> {
        loop {
            if !self.read_line()? {
                return Ok(false);
            }
            let first = self.line.iter().find(|b| !b.is_ascii_whitespace());
            match first {
                None => continue,
                Some(b'#') => self.comments = true,
                Some(_) => return Ok(true),
            }
        }
    }

    /// The next line into `self.line`, without its line break; false at
    /// the end. A line longer than [`MAX_LINE_BYTES`] (a binary file,
    /// /dev/zero on stdin) stops the reading.
    fn read_line(&mut self) -> Result<bool, TableError> {
        self.line.clear();
        let mut any = false;
        loop {
            let chunk = self
                .input
                .fill_buf()
                .map_err(|e| io_error(self.source, &e))?;
            if chunk.is_empty() {
                break;
            }
            any = true;
            let (take, done) = match chunk.iter().position(|&b| b == b'\n') {
                Some(at) => (at + 1, true),
                None => (chunk.len(), false),
            };
            let room = MAX_LINE_BYTES.saturating_sub(self.line.len());
            self.line.extend_from_slice(&chunk[..take.min(room)]);
            self.input.consume(take);
            if take > room {
                return Err(self.plain(format!(
                    "not a text file (line {} is longer than {} MiB)",
                    self.number + 1,
                    MAX_LINE_BYTES >> 20
                )));
            }
            if done {
                break;
            }
        }
        if !any {
            return Ok(false);
        }
        self.number += 1;
        while matches!(self.line.last(), Some(b'\n' | b'\r')) {
            self.line.pop();
        }
        if self.number == 1 && self.line.starts_with(b"\xef\xbb\xbf") {
            self.line.drain(..3);
        }
        Ok(true)
    }

    fn read(mut self) -> Result<Record, TableError> {
        let mut record = Record::default();
        if !self.next_row()? {
            let message = if self.comments {
                "no rows of numbers, only comments"
            } else {
                "the file is empty"
            };
            return Err(self.plain(message.into()));
        }
        if std::str::from_utf8(&self.line).is_err()
            && let Some(byte) = self
                .line
                .iter()
                .find(|&&b| b < 0x20 && !matches!(b, b'\t' | b'\r' | 0x1b))
        {
            return Err(self.plain(format!(
                "not a text file (control byte 0x{byte:02x} on line {})",
                self.number
            )));
        }
        let mut spans = Vec::with_capacity(8);
        let separator = Separator::of(&self.line);
        cells(&self.line, separator, usize::MAX, &mut spans);
        let header: Option<Vec<String>> = spans
            .iter()
            .all(|&(a, b)| number(&self.line[a..b], separator).is_none())
            .then(|| {
                spans
                    .iter()
                    .map(|&(a, b)| text_of(&self.line[a..b]))
                    .collect()
            });
        let columns = Columns::choose(self.layout, header.as_deref(), spans.len())?;
        let shape = Shape {
            separator,
            needed: columns.time.unwrap_or(0).max(columns.signal) + 1,
            columns,
        };
        let mut has_row = header.is_none() || self.next_row()?;
        while has_row {
            self.row(&shape, &mut spans, &mut record)?;
            has_row = self.next_row()?;
        }
        if record.time.is_empty() {
            return Err(self.plain("no rows of numbers, only a header".into()));
        }
        record.signal_name = header.map(|mut names| names.swap_remove(shape.columns.signal));
        Ok(record)
    }

    /// Reads the row in `self.line` into `record`.
    fn row(
        &self,
        shape: &Shape,
        spans: &mut Vec<(usize, usize)>,
        record: &mut Record,
    ) -> Result<(), TableError> {
        if let Some(at) = self.line.iter().position(|&b| b == 0) {
            return Err(self.plain(format!(
                "not a text file (a zero byte on line {} at byte {})",
                self.number,
                at + 1
            )));
        }
        cells(&self.line, shape.separator, shape.needed, spans);
        let signal = self.value(spans, shape, shape.columns.signal, "signal")?;
        let time = match shape.columns.time {
            Some(column) => self.value(spans, shape, column, "time")?,
            None => record.time.len() as f64 / self.layout.rate.unwrap_or(1.0),
        };
        if let Some(&previous) = record.time.last()
            && time <= previous
        {
            return Err(self.at_line(format!(
                "time {} does not increase (the row before has {})",
                short_number(time),
                short_number(previous)
            )));
        }
        record.time.push(time);
        record.signal.push(signal);
        Ok(())
    }

    /// The number in cell `column` of the current row.
    fn value(
        &self,
        spans: &[(usize, usize)],
        shape: &Shape,
        column: usize,
        name: &str,
    ) -> Result<f64, TableError> {
        let Some(&(start, end)) = spans.get(column) else {
            let mut all = Vec::new();
            cells(&self.line, shape.separator, usize::MAX, &mut all);
            return Err(self.at_line(format!(
                "no cell in column {} ({name}); the row has {}",
                column + 1,
                all.len()
            )));
        };
        let cell = &self.line[start..end];
        match number(cell, shape.separator) {
            Some(value) if value.is_finite() => Ok(value),
            found => {
                let what = if found.is_some() {
                    "is not a finite number"
                } else {
                    "is not a number"
                };
                let column_number = text_of(&self.line[..start]).chars().count() + 1;
                Err(self.plain_at(
                    &format!("{}:{column_number}", self.number),
                    format!("'{}' {what} ({name})", echo(&text_of(cell))),
                ))
            }
        }
    }

    fn at_line(&self, message: String) -> TableError {
        self.plain_at(&self.number.to_string(), message)
    }

    fn plain_at(&self, place: &str, message: String) -> TableError {
        TableError {
            option: None,
            message: format!("{}:{place}: {message}", self.source),
        }
    }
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
                    message: format!(
                        "the sample rate must be a positive number of Hz, not {}",
                        short_number(rate)
                    ),
                });
            }
            Some(rate) if !(RATE_LIMITS[0]..=RATE_LIMITS[1]).contains(&rate) => {
                return Err(TableError {
                    option: Some("rate"),
                    message: format!(
                        "{rate:e} Hz is outside the rates zeta accepts, {:e} to {:e} Hz",
                        RATE_LIMITS[0], RATE_LIMITS[1]
                    ),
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

/// The most header names an error lists.
const LISTED_NAMES: usize = 12;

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
                    "no header row to find '{}' in: give the column's number",
                    echo(name)
                )));
            };
            return names
                .iter()
                .position(|n| n.eq_ignore_ascii_case(name))
                .ok_or_else(|| {
                    let mut listed: Vec<String> =
                        names.iter().take(LISTED_NAMES).map(|n| echo(n)).collect();
                    if names.len() > LISTED_NAMES {
                        listed.push(format!("… ({} in all)", names.len()));
                    }
                    error(format!(
                        "no column named '{}'; the columns are {}",
                        echo(name),
                        listed.join(", ")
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
            "\"Time; s\",\"x\"\n0,1\n0.5,-2\n",
            "\"Time\ts\";\"x\"\n0;1\n0.5;-2\n",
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

    /// A German Excel export: `;`, decimal commas, `µ` in Windows-1252.
    const GERMAN: &[u8] = b"Zeit (s);Weg (\xb5m)\r\n0,000;12,5\r\n0,010;-3,25\r\n";

    #[test]
    fn a_windows_1252_export_is_read_and_its_header_decoded() {
        let record = read_from(GERMAN, "messung.csv", &Layout::default()).unwrap();
        assert_eq!(record.time, [0.0, 0.01]);
        assert_eq!(record.signal, [12.5, -3.25]);
        assert_eq!(record.signal_name.as_deref(), Some("Weg (µm)"));
    }

    #[test]
    fn utf16_with_or_without_a_byte_order_mark() {
        let text = "Zeit (s)\tWeg (µm)\r\n0,000\t12,5\r\n0,010\t-3,25\r\n";
        let units: Vec<u16> = text.encode_utf16().collect();
        let le: Vec<u8> = units.iter().flat_map(|u| u.to_le_bytes()).collect();
        let be: Vec<u8> = units.iter().flat_map(|u| u.to_be_bytes()).collect();
        for bytes in [
            [&[0xff, 0xfe][..], &le].concat(),
            [&[0xfe, 0xff][..], &be].concat(),
            le.clone(),
            be,
        ] {
            let record = read_from(&bytes[..], "unicode.txt", &Layout::default()).unwrap();
            assert_eq!(record.signal, [12.5, -3.25]);
            assert_eq!(record.signal_name.as_deref(), Some("Weg (µm)"));
        }
        let odd = [&[0xff, 0xfe][..], &le[..le.len() - 1]].concat();
        let error = read_from(&odd[..], "cut.txt", &Layout::default()).unwrap_err();
        assert!(error.to_string().contains("not a text file"), "{error}");
    }

    #[test]
    fn binary_is_not_a_text_file() {
        let error =
            read_from(&b"t,x\n0,1\n\x00\x01\x02"[..], "b.bin", &Layout::default()).unwrap_err();
        assert_eq!(
            error.to_string(),
            "b.bin: not a text file (a zero byte on line 3 at byte 1)"
        );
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
        let error = read_default("t,x\n0,1\n1,é\n").unwrap_err();
        assert_eq!(error.to_string(), "r.csv:3:3: 'é' is not a number (signal)");
    }

    #[test]
    fn echoes_are_cut_to_a_readable_length() {
        let huge = "7".repeat(1_000_064);
        let error = read_default(&format!("t,x\n0,1\n1,{huge}x\n")).unwrap_err();
        let message = error.to_string();
        assert!(message.len() < 200, "{} bytes", message.len());
        assert!(
            message.ends_with("… (1000065 characters)' is not a number (signal)"),
            "{message}"
        );
        let digits = format!("1{}", "0".repeat(308));
        let error = read_default(&format!("t,x\n0,1\n1,{digits}0\n")).unwrap_err();
        assert!(error.to_string().len() < 200, "{error}");
        assert!(error.to_string().contains("(310 characters)"), "{error}");
        let error = read_default(&format!("0,1\n{digits},2\n1,3\n")).unwrap_err();
        assert!(error.to_string().len() < 200, "{error}");
    }

    #[test]
    fn files_without_numbers() {
        assert_eq!(
            read_default(" \n").unwrap_err().to_string(),
            "r.csv: the file is empty"
        );
        assert_eq!(
            read_default("").unwrap_err().to_string(),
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
        let rate = |rate: f64| Layout {
            rate: Some(rate),
            ..Layout::default()
        };
        assert_eq!(
            message("1\n", rate(0.0)),
            "--rate: the sample rate must be a positive number of Hz, not 0"
        );
        assert_eq!(
            message("1\n", rate(1e-320)),
            "--rate: 1e-320 Hz is outside the rates zeta accepts, 1e-50 to 1e50 Hz"
        );
        let wide: String = (0..100).map(|i| format!("name{i},")).collect();
        let listed = message(&format!("{wide}\n"), by(None, Some("y")));
        assert!(listed.ends_with("… (101 in all)"), "{listed}");
    }
}
