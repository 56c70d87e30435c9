//! Where an open exercise's answer would be given away: numbers in a text
//! that show one of the hidden values to the precision written.
//!
//! A number shows a value v when its magnitude is within v's tolerance
//! (that of the exercise whose answer it is) of |v|, or rounds to it (|number − |v|| ≤ half a unit of its
//! last digit: `0.13` shows 0.125). Numbers of one significant digit
//! (`3`, `0.5`, `1e−9`) never count: they appear everywhere (step numbers,
//! preset keys, round parameters) and tell nothing by themselves. A digit
//! run that continues a name (`x0`, `λ1`) is not a number, nor is an
//! equation's number (`Eq. (12)`). An answer of 0 hides nothing: no
//! number tells it (rounding residuals such as `2e−17` would all match).

use std::ops::Range;

use super::slips::close;

/// The values open exercises hide, each with its exercise's tolerance and
/// the source it is hidden for (a number the caller gives, such as the
/// index of the exercise), so that what was masked can say why.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Giveaway {
    hidden: Vec<Hidden>,
}

/// One hidden value.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Hidden {
    value: f64,
    /// Relative, as the exercise's.
    tolerance: f64,
    source: usize,
}

/// The numbers of a text, read once, to be searched for many values.
#[derive(Debug, Clone)]
pub struct Numbers {
    found: Vec<Written>,
}

impl Numbers {
    /// The numbers `text` shows.
    pub fn of(text: &str) -> Numbers {
        Numbers {
            found: numbers(text),
        }
    }

    /// Whether the text shows no number at all.
    pub fn is_empty(&self) -> bool {
        self.found.is_empty()
    }
}

/// One number written in a text.
#[derive(Debug, Clone)]
struct Written {
    /// Bytes of the text.
    bytes: Range<usize>,
    /// Characters before it.
    column: usize,
    magnitude: f64,
    /// Half a unit of its last digit.
    half_unit: f64,
    significant: usize,
}

impl Giveaway {
    /// `values` hidden within `tolerance` (relative), for source 0.
    pub fn new(values: Vec<f64>, tolerance: f64) -> Giveaway {
        Giveaway::for_source(values, tolerance, 0)
    }

    /// `values` hidden within `tolerance` (relative), for `source`.
    pub fn for_source(values: Vec<f64>, tolerance: f64, source: usize) -> Giveaway {
        let hidden = values
            .into_iter()
            .map(|value| Hidden {
                value,
                tolerance,
                source,
            })
            .collect();
        Giveaway { hidden }
    }

    /// Hides the values of `other` too, each within its own tolerance.
    pub fn extend(&mut self, other: Giveaway) {
        self.hidden.extend(other.hidden);
    }

    /// Whether nothing is hidden.
    pub fn is_empty(&self) -> bool {
        self.hidden.is_empty()
    }

    /// The sources of the values `number` shows (none: it shows nothing).
    fn shown_by(&self, number: &Written) -> impl Iterator<Item = usize> + '_ {
        let significant = number.significant >= 2;
        let (magnitude, half_unit) = (number.magnitude, number.half_unit);
        self.hidden
            .iter()
            .filter(move |hidden| {
                let value = hidden.value.abs();
                significant
                    && value != 0.0
                    && (close(magnitude, value, hidden.tolerance)
                        || (magnitude - value).abs() <= half_unit * (1.0 + 1e-9))
            })
            .map(|hidden| hidden.source)
    }

    /// Whether `number` shows one of the values.
    fn shows(&self, number: &Written) -> bool {
        self.shown_by(number).next().is_some()
    }

    /// The character column of the first number of `text` that shows a value.
    pub fn find(&self, text: &str) -> Option<usize> {
        self.find_in(&Numbers::of(text))
    }

    /// [`Giveaway::find`] in a text whose numbers were read once.
    pub fn find_in(&self, numbers: &Numbers) -> Option<usize> {
        let number = numbers.found.iter().find(|n| self.shows(n))?;
        Some(number.column)
    }

    /// `text` with every number that shows a value replaced by `?`.
    pub fn mask(&self, text: &str) -> String {
        self.mask_noting(text, &mut |_| {})
    }

    /// [`Giveaway::mask`], telling `noted` the source of every value a
    /// masked number showed.
    pub fn mask_noting(&self, text: &str, noted: &mut dyn FnMut(usize)) -> String {
        let mut out = String::with_capacity(text.len());
        let mut from = 0;
        for number in numbers(text) {
            let mut shown = false;
            for source in self.shown_by(&number) {
                shown = true;
                noted(source);
            }
            if shown {
                out.push_str(&text[from..number.bytes.start]);
                out.push('?');
                from = number.bytes.end;
            }
        }
        out.push_str(&text[from..]);
        out
    }
}

/// The numbers of `text`: digits, an optional `.` and digits, an optional
/// exponent (`e`, a sign `−`, `-` or `+`, digits), not continuing a name.
fn numbers(text: &str) -> Vec<Written> {
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let mut found = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let (start, c) = chars[i];
        let continues_name = i > 0 && {
            let before = chars[i - 1].1;
            before.is_alphanumeric() || before == '_' || before == '.'
        };
        let equation = ["Eq. (", "Eqs. ("]
            .iter()
            .any(|reference| text[..start].ends_with(reference));
        if !c.is_ascii_digit() || continues_name || equation {
            i += 1;
            continue;
        }
        let digits_from = |mut j: usize| {
            while j < chars.len() && chars[j].1.is_ascii_digit() {
                j += 1;
            }
            j
        };
        let mut end = digits_from(i);
        let mut decimals = 0;
        if end + 1 < chars.len() && chars[end].1 == '.' && chars[end + 1].1.is_ascii_digit() {
            let after = digits_from(end + 1);
            decimals = after - end - 1;
            end = after;
        }
        let mantissa: String = chars[i..end].iter().map(|&(_, c)| c).collect();
        let mut exponent = 0i32;
        if end < chars.len() && chars[end].1 == 'e' {
            let mut j = end + 1;
            let negative = j < chars.len() && matches!(chars[j].1, '−' | '-');
            if j < chars.len() && matches!(chars[j].1, '−' | '-' | '+') {
                j += 1;
            }
            let after = digits_from(j);
            if after > j {
                let digits: String = chars[j..after].iter().map(|&(_, c)| c).collect();
                exponent = digits.parse::<i32>().unwrap_or(0) * if negative { -1 } else { 1 };
                end = after;
            }
        }
        let scale = 10f64.powi(exponent);
        let significant = mantissa
            .chars()
            .filter(char::is_ascii_digit)
            .skip_while(|&d| d == '0')
            .count();
        if let Ok(value) = mantissa.parse::<f64>() {
            let bytes_end = chars.get(end).map_or(text.len(), |&(at, _)| at);
            found.push(Written {
                bytes: start..bytes_end,
                column: i,
                magnitude: value * scale,
                half_unit: 0.5 * 10f64.powi(-(decimals as i32)) * scale,
                significant,
            });
        }
        i = end;
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_that_show_the_value_to_their_precision_are_masked() {
        let zeta = Giveaway::new(vec![0.125], 0.005);
        assert_eq!(zeta.mask("ζ = 0.125  underdamped"), "ζ = ?  underdamped");
        assert_eq!(zeta.mask("= 20·√(1 − 0.13²)"), "= 20·√(1 − ?²)");
        assert_eq!(zeta.mask("−0.125 and 1.250e−1"), "−? and ?");
        assert_eq!(
            zeta.mask("0.126 0.5 x0.125 λ0125"),
            "0.126 0.5 x0.125 λ0125"
        );
        assert_eq!(zeta.find("step 2 of 6 · ζ = 0.125"), Some(18));
        assert_eq!(zeta.find("step 2 of 6"), None);
        let mut c_cr = Giveaway::new(vec![4.0], 0.01);
        assert_eq!(c_cr.mask("c_cr 4.000 N·s/m, 40, 4"), "c_cr ? N·s/m, 40, 4");
        // Each value within its own exercise's tolerance.
        c_cr.extend(Giveaway::new(vec![21.082], 0.01));
        assert_eq!(c_cr.mask("21.099 21.4 4.03 4.05"), "? 21.4 ? 4.05");
        let mut sources = Vec::new();
        let mut both = Giveaway::for_source(vec![0.125], 0.005, 3);
        both.extend(Giveaway::for_source(vec![4.0, 0.126], 0.01, 7));
        let masked = both.mask_noting("ζ = 0.125, c_cr = 4.000, 40", &mut |s| sources.push(s));
        assert_eq!(masked, "ζ = ?, c_cr = ?, 40");
        assert_eq!(sources, [3, 7, 7], "0.125 shows both 0.125 and 0.126");
        assert!(Giveaway::default().is_empty() && !both.is_empty());
        let periods = Giveaway::new(vec![12.43, 0.0], 0.005);
        assert_eq!(
            periods.mask("Eq. (12) and Eqs. (12): 12.4 in 12 s, residual 2.3e−17"),
            "Eq. (12) and Eqs. (12): ? in ? s, residual 2.3e−17"
        );
    }
}
