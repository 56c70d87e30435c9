//! The unit a student types after an answer (`0.8 kg`, `800 mN·s/m`),
//! read so that a wrong unit is named as such instead of as a syntax error.
//!
//! A unit is a product of SI symbols with an optional prefix and a power,
//! `/` dividing by each factor after it: `kg`, `mN·s/m`, `rad/s²`, `kg^2/s^2`.
//! Its value is a scale and a dimension in mass, length, time and angle
//! (angle kept apart so that rad/s is not 1/s).

/// Mass, length, time, angle exponents.
type Dimension = [i32; 4];

/// A unit as a multiple of the coherent SI unit of its dimension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub scale: f64,
    pub dimension: Dimension,
}

/// The symbols read, with their scale and dimension.
const SYMBOLS: &[(&str, f64, Dimension)] = &[
    ("kg", 1.0, [1, 0, 0, 0]),
    ("g", 1e-3, [1, 0, 0, 0]),
    ("m", 1.0, [0, 1, 0, 0]),
    ("s", 1.0, [0, 0, 1, 0]),
    ("min", 60.0, [0, 0, 1, 0]),
    ("h", 3600.0, [0, 0, 1, 0]),
    ("N", 1.0, [1, 1, -2, 0]),
    ("J", 1.0, [1, 2, -2, 0]),
    ("W", 1.0, [1, 2, -3, 0]),
    ("Pa", 1.0, [1, -1, -2, 0]),
    ("Hz", 1.0, [0, 0, -1, 0]),
    ("rad", 1.0, [0, 0, 0, 1]),
    ("°", std::f64::consts::PI / 180.0, [0, 0, 0, 1]),
    ("1", 1.0, [0, 0, 0, 0]),
];

/// The prefixes read before a symbol.
const PREFIXES: &[(&str, f64)] = &[
    ("n", 1e-9),
    ("µ", 1e-6),
    ("μ", 1e-6),
    ("u", 1e-6),
    ("m", 1e-3),
    ("c", 1e-2),
    ("k", 1e3),
    ("M", 1e6),
];

impl Unit {
    /// The unit written as `text`, or None if it is not one; the empty text
    /// is the unit of a pure number.
    pub fn parse(text: &str) -> Option<Unit> {
        let text: String = text.chars().filter(|c| !c.is_whitespace()).collect();
        let mut unit = Unit {
            scale: 1.0,
            dimension: [0; 4],
        };
        if text.is_empty() {
            return Some(unit);
        }
        for (index, part) in text.split('/').enumerate() {
            let sign = if index == 0 { 1 } else { -1 };
            for factor in part.split(['·', '*', '⋅']) {
                let (symbol, power) = power_of(factor)?;
                let (scale, dimension) = symbol_value(symbol)?;
                unit.scale *= scale.powi(sign * power);
                for (total, d) in unit.dimension.iter_mut().zip(dimension) {
                    *total += sign * power * d;
                }
            }
        }
        Some(unit)
    }
}

/// A symbol and its power: `s²`, `s^-2`, `s⁻²`, `s` (power 1).
fn power_of(factor: &str) -> Option<(&str, i32)> {
    if let Some((symbol, power)) = factor.split_once('^') {
        return Some((symbol, power.parse().ok()?));
    }
    const SUPERSCRIPTS: &str = "⁰¹²³⁴⁵⁶⁷⁸⁹";
    let symbol = factor.trim_end_matches(|c| c == '⁻' || SUPERSCRIPTS.contains(c));
    let superscript = &factor[symbol.len()..];
    if superscript.is_empty() {
        return Some((symbol, 1));
    }
    let ascii: String = superscript
        .chars()
        .map(|c| match SUPERSCRIPTS.chars().position(|s| s == c) {
            Some(digit) => char::from(b'0' + digit as u8),
            None => '-',
        })
        .collect();
    Some((symbol, ascii.parse().ok()?))
}

/// The scale and dimension of `symbol`, itself or a prefix and a symbol.
fn symbol_value(symbol: &str) -> Option<(f64, Dimension)> {
    let bare = |s: &str| {
        SYMBOLS
            .iter()
            .find(|(name, ..)| *name == s)
            .map(|&(_, scale, dimension)| (scale, dimension))
    };
    bare(symbol).or_else(|| {
        PREFIXES.iter().find_map(|(prefix, factor)| {
            let (scale, dimension) = bare(symbol.strip_prefix(prefix)?)?;
            Some((factor * scale, dimension))
        })
    })
}

/// `input` split as a value and a unit: `Ok(value)` when the unit is
/// `expected` however written (`kg/s` for `N·s/m`), `Err(why)` when it is
/// another; None when `input` does not end in a unit after a value that
/// `parses` (or `expected` is not a unit), so the expression's own error stands.
pub fn split_unit<'a>(
    input: &'a str,
    expected: &str,
    parses: impl Fn(&str) -> bool,
) -> Option<Result<&'a str, String>> {
    let expected_unit = Unit::parse(expected)?;
    let input = input.trim();
    let starts = input.char_indices().filter(|&(i, c)| {
        let after_value = input[..i].chars().next_back().is_some_and(|before| {
            before.is_whitespace() || before.is_ascii_digit() || before == ')'
        });
        after_value && (c.is_alphabetic() || c == '°' || c == 'µ')
    });
    starts.map(|(i, _)| i).find_map(|i| {
        let (value, written) = (input[..i].trim(), input[i..].trim());
        let unit = Unit::parse(written).filter(|_| parses(value))?;
        Some(if expected.is_empty() {
            Err(format!("the answer is a pure number: leave out {written}"))
        } else if unit.dimension != expected_unit.dimension {
            Err(format!(
                "{written} is not the unit of the answer ({expected})"
            ))
        } else if (unit.scale / expected_unit.scale - 1.0).abs() > 1e-12 {
            Err(format!("give the answer in {expected}, not in {written}"))
        } else {
            Ok(value)
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parses(text: &str) -> bool {
        crate::expr::Expr::parse(text).is_ok()
    }

    #[test]
    fn units_read_as_scale_and_dimension() {
        let newton_second_per_metre = Unit::parse("N·s/m").unwrap();
        assert_eq!(newton_second_per_metre.dimension, [1, 0, -1, 0]);
        assert_eq!(Unit::parse("kg/s").unwrap(), newton_second_per_metre);
        assert_eq!(Unit::parse("kg²/s²").unwrap().dimension, [2, 0, -2, 0]);
        assert_eq!(Unit::parse("kg^2/s^2").unwrap().dimension, [2, 0, -2, 0]);
        assert_eq!(Unit::parse("mN·s/m").unwrap().scale, 1e-3);
        assert_eq!(Unit::parse("mm").unwrap().scale, 1e-3);
        assert_eq!(Unit::parse("rad/s").unwrap().dimension, [0, 0, -1, 1]);
        assert_eq!(Unit::parse("1/s").unwrap().dimension, [0, 0, -1, 0]);
        assert_eq!(Unit::parse("").unwrap().dimension, [0; 4]);
        assert_eq!(Unit::parse("kk"), None);
        assert_eq!(Unit::parse("sqrt(k"), None);
    }

    #[test]
    fn a_wrong_unit_is_named() {
        let wrong = |why: &str| Some(Err(why.to_string()));
        let cases = [
            (
                "0.8 kg",
                "N·s/m",
                wrong("kg is not the unit of the answer (N·s/m)"),
            ),
            (
                "0.8kg",
                "N·s/m",
                wrong("kg is not the unit of the answer (N·s/m)"),
            ),
            (
                "800 mN·s/m",
                "N·s/m",
                wrong("give the answer in N·s/m, not in mN·s/m"),
            ),
            (
                "2*sqrt(k*m) m/s",
                "N·s/m",
                wrong("m/s is not the unit of the answer (N·s/m)"),
            ),
            (
                "0.125 s",
                "",
                wrong("the answer is a pure number: leave out s"),
            ),
            ("0.8 kg/s", "N·s/m", Some(Ok("0.8"))),
            ("2*sqrt(k*m) N*s/m", "N·s/m", Some(Ok("2*sqrt(k*m)"))),
            ("4 kk", "N·s/m", None),
            ("2 k", "N·s/m", None),
            ("0.8 (kg", "N·s/m", None),
        ];
        for (input, expected, split) in cases {
            assert_eq!(split_unit(input, expected, parses), split, "{input}");
        }
    }
}
