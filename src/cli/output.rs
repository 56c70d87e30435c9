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
    let mut line = Vec::new();
    for row in rows {
        let (t, [a, b, c]) = finite(row?, columns)?;
        write_fields(out, &mut line, ["", ",", ",", ","], [t, a, b, c], "\n")?;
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
    let [first, second, third] = columns.map(|name| format!(",\"{name}\":"));
    let mut line = Vec::new();
    for (i, row) in rows.enumerate() {
        let (t, [a, b, c]) = finite(row?, columns)?;
        let start = if i == 0 { "\n{\"t\":" } else { ",\n{\"t\":" };
        // Numbers are written as Rust's `Display` writes them, never with an
        // exponent, so every finite value is a valid JSON number.
        let before = [start, &first, &second, &third];
        write_fields(out, &mut line, before, [t, a, b, c], "}")?;
    }
    out.write_all(b"\n]}\n")?;
    Ok(())
}

/// Writes each number after the text before it, then `end`, gathered in
/// `line` (reused from row to row) and written at once.
fn write_fields(
    out: &mut impl Write,
    line: &mut Vec<u8>,
    before: [&str; 4],
    numbers: [f64; 4],
    end: &str,
) -> io::Result<()> {
    line.clear();
    for (text, x) in before.into_iter().zip(numbers) {
        line.extend_from_slice(text.as_bytes());
        push_number(line, x);
    }
    line.extend_from_slice(end.as_bytes());
    out.write_all(line)
}

/// Appends `x` exactly as `format!("{x}")` writes it: the shortest digits
/// that read back as the same f64, the closest of them to `x`, never an
/// exponent (`1`, `-0`, `0.0000001`, `100000000000000000000`). The digits
/// come from `ryu`, several times faster than `Display`'s
/// search; its spelling (`1.0`, `1e-7`, `1.5e300`) is laid out again here.
/// The two agree on the digits except when `x` lies exactly halfway between
/// the two closest candidates: ryu then takes the even one, `Display` the
/// larger, and so does this function.
fn push_number(line: &mut Vec<u8>, x: f64) {
    if !x.is_finite() {
        return line.extend_from_slice(format!("{x}").as_bytes());
    }
    let mut buffer = ryu::Buffer::new();
    let text = buffer.format_finite(x).as_bytes();
    let (sign, unsigned) = match text.split_first() {
        Some((b'-', rest)) => (&text[..1], rest),
        _ => (&text[..0], text),
    };
    let (mantissa, written) = match unsigned.iter().position(|&b| b == b'e') {
        Some(e) => (&unsigned[..e], exponent(&unsigned[e + 1..])),
        None => (unsigned, 0),
    };
    // The digits before and after the point (without ryu's `.0`), and how
    // many of them stand before the point once the exponent is applied.
    let (whole, fraction) = match mantissa.iter().position(|&b| b == b'.') {
        Some(dot) if &mantissa[dot..] == b".0" => (&mantissa[..dot], &[][..]),
        Some(dot) => (&mantissa[..dot], &mantissa[dot + 1..]),
        None => (mantissa, &[][..]),
    };
    let point = whole.len() as i32 + written;
    // The power of ten of the last digit that is not 0.
    let last = match fraction.iter().rposition(|&d| d != b'0') {
        Some(i) => Some(written - i as i32 - 1),
        None => whole
            .iter()
            .rposition(|&d| d != b'0')
            .map(|i| point - i as i32 - 1),
    };
    // Unless x may be a tie (see `round_half_up`), the digits are
    // `Display`'s: copied as they stand (`0.5`, `12`) or behind `0.` and
    // zeros (`1.5e-7`).
    let tie = last == Some(binary(x).1 + 1);
    line.extend_from_slice(sign);
    match (tie, written) {
        (false, 0) => line.extend_from_slice(if fraction.is_empty() { whole } else { mantissa }),
        (false, _) if point <= 0 => {
            line.extend_from_slice(b"0.");
            line.resize(line.len() + point.unsigned_abs() as usize, b'0');
            line.extend_from_slice(whole);
            line.extend_from_slice(fraction);
        }
        _ => {
            let mut digits = [0u8; 32];
            let count = whole.len() + fraction.len();
            digits[..whole.len()].copy_from_slice(whole);
            digits[whole.len()..count].copy_from_slice(fraction);
            round_half_up(x, &mut digits[..count], point);
            push_positional(line, &digits[..count], point);
        }
    }
}

/// The exponent ryu writes after `e`: `-7`, `300` (digits only, after
/// an optional sign).
fn exponent(text: &[u8]) -> i32 {
    let (negative, digits) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        Some((b'+', rest)) => (false, rest),
        _ => (false, text),
    };
    let value = digits
        .iter()
        .fold(0i32, |e, &d| e * 10 + i32::from(d.wrapping_sub(b'0')));
    if negative { -value } else { value }
}

/// |x| as odd · 2^p: (odd, p); (0, -1074 + 64) for zero, whose digits have
/// no last nonzero one anyway.
fn binary(x: f64) -> (u64, i32) {
    let bits = x.to_bits();
    let (biased, stored) = ((bits >> 52) & 0x7ff, bits & ((1 << 52) - 1));
    let (mantissa, power) = match biased {
        0 => (stored, -1074),
        _ => (stored | 1 << 52, biased as i32 - 1075),
    };
    let zeros = mantissa.trailing_zeros();
    (
        mantissa.checked_shr(zeros).unwrap_or(0),
        power + zeros as i32,
    )
}

/// When |x| is exactly halfway between `digits` (the point after `point`
/// of them) and the next number of as many digits, moves to that one, as
/// `Display` does. With |x| = odd · 2^p and the digits D · 10^q, that is
/// odd · 2^(p+1) = (2·D + 1) · 5^q · 2^q: the powers of two and the odd
/// parts must agree. Ryu took the even one of the two, so the last digit
/// goes up without a carry.
fn round_half_up(x: f64, digits: &mut [u8], point: i32) {
    let Some(last) = digits.iter().rposition(|&d| d != b'0') else {
        return;
    };
    let q = point - last as i32 - 1;
    let (odd, power) = binary(x);
    if power + 1 != q {
        return;
    }
    let significant = digits[..=last]
        .iter()
        .fold(0u128, |d, &b| d * 10 + u128::from(b - b'0'));
    let (odd, middle) = (u128::from(odd), 2 * significant + 1);
    let halfway = match 5u128.checked_pow(q.unsigned_abs()) {
        None => false,
        Some(five) if q >= 0 => middle.checked_mul(five) == Some(odd),
        Some(five) => odd.checked_mul(five) == Some(middle),
    };
    if halfway {
        digits[last] += 1;
    }
}

/// Appends the digits with the point after `point` of them, without an
/// exponent, as `Display` does: `0.000123`, `1.5`, `1500`.
fn push_positional(line: &mut Vec<u8>, digits: &[u8], point: i32) {
    match usize::try_from(point) {
        Err(_) | Ok(0) => {
            line.extend_from_slice(b"0.");
            line.resize(line.len() + point.unsigned_abs() as usize, b'0');
            line.extend_from_slice(digits);
        }
        Ok(point) if point >= digits.len() => {
            line.extend_from_slice(digits);
            line.resize(line.len() + point - digits.len(), b'0');
        }
        Ok(point) => {
            line.extend_from_slice(&digits[..point]);
            line.push(b'.');
            line.extend_from_slice(&digits[point..]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn written(x: f64) -> String {
        let mut line = b"before ".to_vec();
        push_number(&mut line, x);
        String::from_utf8(line).unwrap()["before ".len()..].to_string()
    }

    /// The spelling is `Display`'s, and it reads back as the same bits.
    fn check(x: f64) -> Result<(), TestCaseError> {
        let text = written(x);
        prop_assert_eq!(&text, &format!("{x}"));
        if x.is_finite() {
            let back: f64 = text.parse().unwrap();
            prop_assert_eq!(back.to_bits(), x.to_bits(), "{}", text);
        }
        Ok(())
    }

    #[test]
    fn the_edges_are_written_as_display_writes_them() {
        let edges = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1 + 0.2,
            1e-5,
            1e-7,
            1e15,
            1e16,
            123_456_789_012_345_680.0,
            // Exactly halfway between …970.2 and …970.3, and 2^23 + 2^-10
            // between …6562 and …6563: Display takes the larger.
            -(2_019_792_812_533_970.0 + 0.25),
            8_388_608.0 + 1.0 / 1024.0,
            f64::MIN_POSITIVE,
            f64::from_bits(1),
            -f64::from_bits(1),
            f64::MAX,
            f64::MIN,
            f64::EPSILON,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for x in edges {
            check(x).unwrap();
        }
        assert_eq!(written(1e-7), "0.0000001");
        assert_eq!(written(-0.0), "-0");
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        #[test]
        fn every_bit_pattern_is_written_as_display_writes_it(bits: u64) {
            check(f64::from_bits(bits))?;
        }

        #[test]
        fn every_kind_of_f64_is_written_as_display_writes_it(x in proptest::num::f64::ANY) {
            check(x)?;
        }

        /// Where 17 digits are about the ulp, a tie is common (2^49 to 2^53).
        #[test]
        fn where_ties_are_common_they_are_written_as_display_writes_them(x in 5.6e14f64..9.1e15) {
            check(x)?;
            check(-x)?;
        }

        /// (2^k + 1)·2^-j lies halfway between two shortest candidates for
        /// many k and j, at every magnitude.
        #[test]
        fn binary_round_numbers_are_written_as_display_writes_them(k in 1i32..53, j in -60i32..60) {
            check((2f64.powi(k) + 1.0) * 2f64.powi(-j))?;
        }

        #[test]
        fn sampled_magnitudes_are_written_as_display_writes_them(m in -1.0f64..1.0, e in -330i32..310) {
            check(m * 10f64.powi(e))?;
        }
    }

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
