//! How zeta writes numbers for people, the one home of number → text:
//! fixed precision, so that the same value always looks the same (and
//! snapshots are stable), with the unit ([`number`], [`compact`],
//! [`quantity`]); in lesson text with a true minus sign ([`typeset_number`],
//! [`typeset_compact`], [`typeset_literal`]); to chosen significant digits
//! or to the precision of an interval ([`significant`], [`plus_minus`]);
//! a parameter's text that reads
//! back exactly ([`number_text`]); the roots of the characteristic equation
//! ([`complex`], [`root_pair`]).
//!
//! Machine-readable output (CSV, JSON) does not use this module: it prints
//! Rust's shortest round-trip form.

use nalgebra::Complex;

use crate::physics::Derived;

/// Decimals shown for values of ordinary size.
pub const DECIMALS: usize = 3;

/// `value` with [`DECIMALS`] decimals when 0.01 ≤ |value| < 1e5 (or 0),
/// otherwise in scientific notation with as many significant decimals:
/// `19.843`, `0.125`, `1.250e-4`, `-3.000e6`. Never prints `-0`.
///
/// ```
/// use zeta_core::format::number;
/// assert_eq!(number(19.84313483298443), "19.843");
/// assert_eq!(number(-0.000125), "-1.250e-4");
/// assert_eq!(number(-0.0), "0.000");
/// ```
pub fn number(value: f64) -> String {
    fixed(value, DECIMALS)
}

/// `value` with `decimals` decimals in the ordinary range, scientific outside it.
pub fn fixed(value: f64, decimals: usize) -> String {
    if !value.is_finite() {
        return non_finite(value);
    }
    let magnitude = value.abs();
    let text = if magnitude == 0.0 || (0.01..1e5).contains(&magnitude) {
        format!("{value:.decimals$}")
    } else {
        scientific(value, decimals)
    };
    strip_negative_zero(text)
}

/// `value` as short as it can be while keeping up to [`DECIMALS`] decimals:
/// `20`, `0.125`, `0.1`, `19.843`, `1.5e-5`; for formulas with numbers
/// substituted, where trailing zeros would only add noise.
///
/// ```
/// use zeta_core::format::compact;
/// assert_eq!(compact(20.0), "20");
/// assert_eq!(compact(0.1), "0.1");
/// assert_eq!(compact(19.84313483298443), "19.843");
/// assert_eq!(compact(0.000015), "1.5e-5");
/// ```
pub fn compact(value: f64) -> String {
    let text = fixed(value, DECIMALS);
    match text.split_once('e') {
        Some((mantissa, exponent)) => format!("{}e{exponent}", trim_zeros(mantissa)),
        None => strip_negative_zero(trim_zeros(&text).to_string()),
    }
}

/// `value` to `digits` significant digits (at least 1), trailing zeros
/// dropped: `6.2592`, `0.07989`, `21.082`, `1.2346e-7`.
///
/// ```
/// use zeta_core::format::significant;
/// assert_eq!(significant(6.259213, 5), "6.2592");
/// assert_eq!(significant(0.0798881, 4), "0.07989");
/// assert_eq!(significant(21.0, 5), "21");
/// assert_eq!(significant(1.23456e-7, 5), "1.2346e-7");
/// ```
pub fn significant(value: f64, digits: usize) -> String {
    let digits = digits.max(1);
    if !value.is_finite() {
        return non_finite(value);
    }
    let magnitude = value.abs();
    if magnitude == 0.0 {
        return "0".to_string();
    }
    if !(1e-4..1e15).contains(&magnitude) {
        let text = format!("{value:.*e}", digits - 1);
        return match text.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim_zeros(mantissa)),
            None => text,
        };
    }
    let exponent = magnitude.log10().floor() as i32;
    let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
    let text = format!("{value:.decimals$}");
    strip_negative_zero(trim_zeros(&text).to_string())
}

/// `0.079888 ± 0.000080`: an estimate to the decimal of its half-width's
/// second significant digit, as `zeta identify` reports a fit; a
/// half-width that is not a positive number leaves the value as
/// [`number`] writes it.
///
/// ```
/// use zeta_core::format::plus_minus;
/// assert_eq!(plus_minus(0.0798881, 7.962e-5), "0.079888 ± 0.000080");
/// assert_eq!(plus_minus(7.85398, 0.0012), "7.8540 ± 0.0012");
/// ```
pub fn plus_minus(value: f64, half_width: f64) -> String {
    if !(half_width > 0.0 && half_width.is_finite()) {
        return number(value);
    }
    let decimals = (1.0 - half_width.log10().floor()).clamp(0.0, 12.0) as usize;
    if value.abs() >= 1e6 || value.abs() < 1e-4 {
        return format!("{value:.2e} ± {half_width:.1e}");
    }
    format!("{value:.decimals$} ± {half_width:.decimals$}")
}

/// `value` followed by its unit (nothing for a pure number): `19.843 rad/s`.
pub fn quantity(value: f64, unit: &str) -> String {
    with_unit(number(value), unit)
}

/// `text` followed by `unit`, separated by a space when the unit is not empty.
pub fn with_unit(text: String, unit: &str) -> String {
    if unit.is_empty() {
        text
    } else {
        format!("{text} {unit}")
    }
}

/// A damping ratio: like [`number`], but with enough decimals to tell a
/// value next to 1 from 1 itself (0.9999990, not 1.000).
///
/// ```
/// use zeta_core::format::damping_ratio;
/// assert_eq!(damping_ratio(0.125), "0.125");
/// assert_eq!(damping_ratio(1.0), "1.000");
/// assert_eq!(damping_ratio(0.999999), "0.9999990");
/// ```
pub fn damping_ratio(zeta: f64) -> String {
    let plain = number(zeta);
    let gap = (zeta - 1.0).abs();
    if gap == 0.0 || plain != number(1.0) {
        return plain;
    }
    let decimals = (-gap.log10()).ceil() as usize + 1;
    fixed(zeta, decimals.clamp(DECIMALS, 15))
}

/// `value` as it reads back exactly: plainly (`40`, `50000`, `0.1`), or in
/// exponent form when the plain form would be long and that is shorter
/// (`1e-12`, `5e-324`). The text a parameter field starts from.
pub fn number_text(value: f64) -> String {
    const LONG: usize = 10;
    let plain = value.to_string();
    let exponent = format!("{value:e}");
    if plain.len() > LONG && exponent.len() < plain.len() {
        exponent
    } else {
        plain
    }
}

/// The minus sign shown to the student in lesson text (U+2212), never a hyphen.
pub const MINUS: char = '−';

/// A computed value in lesson text: [`number`] with the minus sign
/// [`MINUS`] (`−2.500`, `1.250e−4`).
pub fn typeset_number(value: f64) -> String {
    typeset(number(value))
}

/// A substituted value in lesson text: [`compact`] with the minus sign [`MINUS`].
pub fn typeset_compact(value: f64) -> String {
    typeset(compact(value))
}

/// `value` to at least `digits` significant digits, typeset: [`compact`]'s
/// three decimals where they are as precise, else [`significant`]'s
/// digits (`0.5261` for 0.526141…, `19.843` for 19.843134… at 4).
///
/// ```
/// use zeta_core::format::typeset_at_least;
/// assert_eq!(typeset_at_least(0.5261419930260242, 4), "0.5261");
/// assert_eq!(typeset_at_least(19.84313483298443, 4), "19.843");
/// assert_eq!(typeset_at_least(-2.0, 6), "−2");
/// ```
pub fn typeset_at_least(value: f64, digits: usize) -> String {
    let three_decimals = compact(value);
    let digits = significant(value, digits);
    let error = |text: &str| {
        text.parse::<f64>()
            .map_or(f64::INFINITY, |v| (v - value).abs())
    };
    typeset(if error(&digits) < error(&three_decimals) {
        digits
    } else {
        three_decimals
    })
}

/// A number as a lesson wrote it, in full: `2`, `0.5`, `1e−7`.
pub fn typeset_literal(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude == 0.0 || (1e-4..1e15).contains(&magnitude) {
        typeset(format!("{value}"))
    } else {
        typeset(format!("{value:e}"))
    }
}

fn typeset(text: String) -> String {
    text.replace('-', &MINUS.to_string())
}

/// One root of the characteristic equation: `-0.625 + 4.661j`, or its real
/// part alone when it is real.
pub fn complex(z: Complex<f64>) -> String {
    if z.im == 0.0 {
        number(z.re)
    } else {
        let sign = if z.im < 0.0 { '-' } else { '+' };
        format!("{} {sign} {}j", number(z.re), number(z.im.abs()))
    }
}

/// The two roots of the characteristic equation of `d`: `-0.625 ± 4.661j`
/// for a complex pair, `-1.000, -4.000` for real roots, `-20.000 (double)`
/// within the critical tolerance ([`Derived::double_root`]).
pub fn root_pair(d: &Derived) -> String {
    let [first, second] = d.roots;
    if let Some(double) = d.double_root() {
        format!("{} (double)", number(double))
    } else if first.im == 0.0 {
        format!("{}, {}", number(first.re), number(second.re))
    } else {
        format!("{} ± {}j", number(first.re), number(first.im.abs()))
    }
}

/// Rust's `{:e}` form: `1.250e-4`, `3.000e6`.
fn scientific(value: f64, decimals: usize) -> String {
    format!("{value:.decimals$e}")
}

fn trim_zeros(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

fn strip_negative_zero(text: String) -> String {
    let is_zero = text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    match text.strip_prefix('-') {
        Some(rest) if is_zero => rest.to_string(),
        _ => text,
    }
}

fn non_finite(value: f64) -> String {
    if value.is_nan() {
        "undefined".to_string()
    } else if value > 0.0 {
        "∞".to_string()
    } else {
        "-∞".to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Params;

    #[test]
    fn fixed_precision_in_the_ordinary_range() {
        assert_eq!(number(20.0), "20.000");
        assert_eq!(number(0.125), "0.125");
        assert_eq!(number(-2.5), "-2.500");
        assert_eq!(number(99999.0), "99999.000");
        assert_eq!(number(0.0), "0.000");
    }

    #[test]
    fn scientific_outside_it() {
        assert_eq!(number(1e5), "1.000e5");
        assert_eq!(number(0.001), "1.000e-3");
        assert_eq!(number(-2.5e-12), "-2.500e-12");
    }

    #[test]
    fn never_a_negative_zero() {
        assert_eq!(number(-0.0), "0.000");
        assert_eq!(compact(-0.0), "0");
        assert_eq!(number(-0.0004), "-4.000e-4");
    }

    #[test]
    fn compact_drops_trailing_zeros_only() {
        assert_eq!(compact(40.0), "40");
        assert_eq!(compact(-2.5), "-2.5");
        assert_eq!(compact(1e6), "1e6");
        assert_eq!(compact(547.7225575), "547.723");
    }

    #[test]
    fn quantities_carry_their_unit() {
        assert_eq!(quantity(19.843, "rad/s"), "19.843 rad/s");
        assert_eq!(quantity(0.125, ""), "0.125");
        assert_eq!(quantity(f64::NAN, "m"), "undefined m");
    }

    #[test]
    fn number_texts_are_short_and_exact() {
        assert_eq!(number_text(40.0), "40");
        assert_eq!(number_text(0.1), "0.1");
        assert_eq!(number_text(1e-12), "1e-12");
        assert_eq!(number_text(50000.0), "50000");
        assert_eq!(number_text(5e-324), "5e-324");
        assert_eq!(number_text(-2.5e20), "-2.5e20");
        for value in [5e-324, 1e-50, 0.1, 1e50, -3.0e-9] {
            assert_eq!(crate::expr::eval_str(&number_text(value), &()), Ok(value));
        }
    }

    #[test]
    fn lesson_text_has_true_minus_signs() {
        assert_eq!(typeset_number(-2.5), "−2.500");
        assert_eq!(typeset_number(-0.000125), "−1.250e−4");
        assert_eq!(typeset_compact(-0.5), "−0.5");
        assert_eq!(typeset_literal(-1e-7), "−1e−7");
        assert_eq!(typeset_literal(0.5), "0.5");
    }

    #[test]
    fn roots_one_at_a_time_and_as_a_pair() {
        let pair = [Complex::new(-0.625, 4.661), Complex::new(-0.625, -4.661)];
        assert_eq!(complex(pair[0]), "-0.625 + 4.661j");
        assert_eq!(complex(pair[1]), "-0.625 - 4.661j");
        let derived = |c: f64, k: f64| {
            Derived::new(&Params {
                m: 1.0,
                c,
                k,
                ..Params::REFERENCE
            })
        };
        assert_eq!(root_pair(&derived(1.25, 22.115525)), "-0.625 ± 4.661j");
        let real = [Complex::new(-1.0, 0.0), Complex::new(-4.0, 0.0)];
        assert_eq!(complex(real[0]), "-1.000");
        assert_eq!(root_pair(&derived(5.0, 4.0)), "-4.000, -1.000");
        assert_eq!(root_pair(&derived(2.0, 1.0)), "-1.000 (double)");
        // 2^-50 short of critical: exact roots −20 ± 1.5e-7j, shown as one.
        let tutorial = Derived::new(&Params {
            c: 4.0,
            ..Params::REFERENCE
        });
        assert_eq!(root_pair(&tutorial), "-20.000 (double)");
    }

    #[test]
    fn damping_ratio_shows_how_far_from_one() {
        assert_eq!(damping_ratio(1.0000001), "1.00000010");
        assert_eq!(damping_ratio(2.0), "2.000");
    }
}
