//! Turns what a student types (`√(k/m)`, `2·ζ·ωn`, `x²`) into the ASCII the
//! parser reads (`sqrt(k/m)`, `2*zeta*omega_n`, `x^2`), remembering for every
//! byte of the result the character column of the input it came from.

use std::ops::Range;

use super::MAX_LEN;
use super::error::{ErrorKind, ExprError};

/// Greek letters and the names they stand for. Where two letters share a
/// name, the first is the one [`symbol_for`] gives back.
const GREEK: &[(char, &str)] = &[
    ('α', "alpha"),
    ('β', "beta"),
    ('γ', "gamma"),
    ('δ', "delta"),
    ('ε', "epsilon"),
    ('ϵ', "epsilon"),
    ('ζ', "zeta"),
    ('η', "eta"),
    ('θ', "theta"),
    ('ϑ', "theta"),
    ('κ', "kappa"),
    ('λ', "lambda"),
    ('μ', "mu"),
    ('µ', "mu"),
    ('ν', "nu"),
    ('ξ', "xi"),
    ('π', "pi"),
    ('ρ', "rho"),
    ('σ', "sigma"),
    ('τ', "tau"),
    ('φ', "phi"),
    ('ϕ', "phi"),
    ('χ', "chi"),
    ('ψ', "psi"),
    ('ω', "omega"),
    ('Δ', "Delta"),
    ('Ω', "Omega"),
];

/// Two-character symbols with a name of their own, checked before [`GREEK`].
const SUBSCRIPTED: &[(char, char, &str, &str)] = &[
    ('ω', 'n', "omega_n", "ωn"),
    ('ω', 'ₙ', "omega_n", "ωn"),
    ('ω', 'd', "omega_d", "ωd"),
];

/// The symbol a canonical name is typed or shown as, e.g. `omega_n` → `ωn`,
/// `zeta` → `ζ`; `None` for names without one.
pub fn symbol_for(name: &str) -> Option<String> {
    if let Some(&(_, _, _, symbol)) = SUBSCRIPTED.iter().find(|entry| entry.2 == name) {
        return Some(symbol.to_string());
    }
    GREEK
        .iter()
        .find(|entry| entry.1 == name)
        .map(|entry| entry.0.to_string())
}

/// One character of the normalised text: where it came from, and whether it
/// is a parenthesis this module inserted (those are always balanced).
#[derive(Debug, Clone, Copy)]
struct Mapped {
    c: char,
    column: usize,
    synthetic: bool,
}

/// The normalised text and the way back to the input.
#[derive(Debug)]
pub(super) struct Normalized {
    text: String,
    /// Input column of each byte of `text`.
    columns: Vec<usize>,
    /// Whether each byte of `text` is an inserted parenthesis.
    synthetic: Vec<bool>,
    /// The trimmed input, and the column of its first character.
    original: Vec<char>,
    first: usize,
}

impl Normalized {
    pub(super) fn text(&self) -> &str {
        &self.text
    }

    /// The input column of byte `byte` of the text (the end of the input past the last byte).
    pub(super) fn column(&self, byte: usize) -> usize {
        self.columns
            .get(byte)
            .copied()
            .unwrap_or(self.first + self.original.len())
    }

    pub(super) fn is_synthetic(&self, byte: usize) -> bool {
        self.synthetic.get(byte).copied().unwrap_or(false)
    }

    /// The input columns that produced `text[start..end]`: from that of the
    /// first byte to just past that of the last.
    pub(super) fn columns(&self, start: usize, end: usize) -> Range<usize> {
        self.column(start)..self.column(end.saturating_sub(1)) + 1
    }

    /// The input as typed that produced `text[start..end]` (the normalised
    /// text itself if that is not a run of input characters).
    pub(super) fn quote(&self, start: usize, end: usize) -> String {
        let columns = self.columns(start, end);
        let from = columns.start.saturating_sub(self.first);
        let to = columns.end.saturating_sub(self.first);
        match self.original.get(from..to) {
            Some(chars) if !chars.is_empty() => chars.iter().collect(),
            _ => self.text.get(start..end).unwrap_or_default().to_string(),
        }
    }
}

/// Trims `input`, rejects empty and over-long input, and maps it to ASCII
/// (see the table in the [module documentation](super)).
pub(super) fn normalize(input: &str) -> Result<Normalized, ExprError> {
    let trimmed = input.trim();
    if trimmed.is_empty() {
        return Err(ExprError::new(ErrorKind::Empty, None));
    }
    let length = trimmed.chars().count();
    if length > MAX_LEN {
        return Err(ExprError::new(ErrorKind::TooLong { length }, None));
    }
    let first = input[..input.len() - input.trim_start().len()]
        .chars()
        .count();
    let original: Vec<char> = trimmed.chars().collect();
    let end = first + original.len();
    let mapped = expand_roots(map_symbols(&original, first), end)?;

    let mut text = String::with_capacity(mapped.len());
    let mut columns = Vec::with_capacity(mapped.len());
    let mut synthetic = Vec::with_capacity(mapped.len());
    for m in mapped {
        text.push(m.c);
        for _ in 0..m.c.len_utf8() {
            columns.push(m.column);
            synthetic.push(m.synthetic);
        }
    }
    Ok(Normalized {
        text,
        columns,
        synthetic,
        original,
        first,
    })
}

fn push_str(out: &mut Vec<Mapped>, s: &str, column: usize, synthetic: bool) {
    out.extend(s.chars().map(|c| Mapped {
        c,
        column,
        synthetic,
    }));
}

/// Superscript digits and signs as ASCII.
fn superscript(c: char) -> Option<char> {
    match c {
        '⁰' => Some('0'),
        '¹' => Some('1'),
        '²' => Some('2'),
        '³' => Some('3'),
        '⁴'..='⁹' => char::from_u32(c as u32 - '⁴' as u32 + '4' as u32),
        '⁺' => Some('+'),
        '⁻' => Some('-'),
        _ => None,
    }
}

/// The replacement of a single character, if it has one.
fn replacement(c: char) -> Option<&'static str> {
    const DIGITS: [&str; 10] = ["0", "1", "2", "3", "4", "5", "6", "7", "8", "9"];
    match c {
        c if c.is_whitespace() => Some(" "),
        '−' | '–' | '‐' | '‑' | '‒' => Some("-"),
        '×' | '·' | '⋅' | '∙' | '∗' => Some("*"),
        '÷' | '∕' => Some("/"),
        '₀'..='₉' => DIGITS.get(c as usize - '₀' as usize).copied(),
        _ => GREEK.iter().find(|entry| entry.0 == c).map(|entry| entry.1),
    }
}

/// Everything but `√`, which [`expand_roots`] handles once names are ASCII.
fn map_symbols(chars: &[char], first: usize) -> Vec<Mapped> {
    let mut out = Vec::with_capacity(chars.len());
    let mut i = 0;
    while let Some(&c) = chars.get(i) {
        let column = first + i;
        let next = chars.get(i + 1).copied();
        if let Some(entry) = SUBSCRIPTED
            .iter()
            .find(|entry| entry.0 == c && Some(entry.1) == next)
        {
            // The final letter (`n` of `omega_n`) comes from the second character.
            let (stem, last) = entry.2.split_at(entry.2.len() - 1);
            push_str(&mut out, stem, column, false);
            push_str(&mut out, last, column + 1, false);
            i += 2;
        } else if c == '*' && next == Some('*') {
            push_str(&mut out, "^", column, false);
            i += 2;
        } else if superscript(c).is_some() {
            let run: Vec<char> = chars[i..].iter().map_while(|&s| superscript(s)).collect();
            let after_run = first + i + run.len();
            let grouped = run.len() > 1;
            push_str(&mut out, "^", column, false);
            if grouped {
                push_str(&mut out, "(", column, true);
            }
            for (offset, &s) in run.iter().enumerate() {
                push_str(&mut out, s.encode_utf8(&mut [0; 4]), column + offset, false);
            }
            if grouped {
                push_str(&mut out, ")", after_run, true);
            }
            i += run.len();
        } else {
            if c == '.' && next.is_some_and(|d| d.is_ascii_digit()) && expects_value(&out) {
                // `.5` is 0.5, as `5.` is 5 (meval reads only the latter).
                push_str(&mut out, "0", column, true);
            }
            match replacement(c) {
                Some(s) => push_str(&mut out, s, column, false),
                None => push_str(&mut out, c.encode_utf8(&mut [0; 4]), column, false),
            }
            i += 1;
        }
    }
    out
}

/// Whether the mapped text so far ends where a value must come: at the
/// start, or after an operator, `(` or `,` (spaces aside). After anything
/// else (`2 .5`, `x.5`) a leading `.` stays the error it is.
fn expects_value(mapped: &[Mapped]) -> bool {
    mapped
        .iter()
        .rev()
        .find(|m| m.c != ' ')
        .is_none_or(|m| "+-*/%^(,".contains(m.c))
}

/// The length in characters of the word at the start of `chars`: a name
/// (`omega_n`), or a number-like run (`2.5e-3`, also malformed ones like `1e`
/// or `.5x`); 0 if `chars` does not start with one.
pub(super) fn word_len(chars: &[char]) -> usize {
    let is_name_char = |c: char| c.is_ascii_alphanumeric() || c == '_';
    match chars.first() {
        Some(&c) if c.is_ascii_alphabetic() || c == '_' => {
            chars.iter().take_while(|&&c| is_name_char(c)).count()
        }
        Some(&c) if c.is_ascii_digit() || c == '.' => {
            let mut len = 1;
            while let Some(&c) = chars.get(len) {
                let signed_exponent = matches!(c, '+' | '-')
                    && matches!(chars.get(len - 1), Some('e' | 'E'))
                    && chars.get(len + 1).is_some_and(|d| d.is_ascii_digit());
                if is_name_char(c) || c == '.' || signed_exponent {
                    len += 1;
                } else {
                    break;
                }
            }
            len
        }
        _ => 0,
    }
}

/// Index just past the operand of a `√` that starts at `start`: a word, and
/// if the word is a name followed by `(`, the call up to its `)` (or to the
/// end of the input when that `)` is missing).
fn root_operand_end(chars: &[Mapped], start: usize) -> usize {
    let rest: Vec<char> = chars[start..].iter().map(|m| m.c).collect();
    let word = word_len(&rest);
    let is_name = rest
        .first()
        .is_some_and(|c| c.is_ascii_alphabetic() || *c == '_');
    let paren = word + rest[word..].iter().take_while(|&&c| c == ' ').count();
    if !is_name || rest.get(paren) != Some(&'(') {
        return start + word;
    }
    let mut depth = 0usize;
    for (offset, &c) in rest.iter().enumerate().skip(paren) {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    return start + offset + 1;
                }
            }
            _ => {}
        }
    }
    chars.len()
}

/// `√(…)` → `sqrt(…)`; `√x`, `√2`, `√sin(x)` → `sqrt(x)`, `sqrt(2)`,
/// `sqrt(sin(x))`. Works from the right so that `√√x` nests.
fn expand_roots(mut chars: Vec<Mapped>, end: usize) -> Result<Vec<Mapped>, ExprError> {
    while let Some(root) = chars.iter().rposition(|m| m.c == '√') {
        let column = chars[root].column;
        let start = root + 1 + chars[root + 1..].iter().take_while(|m| m.c == ' ').count();
        let mut sqrt = Vec::with_capacity(5);
        push_str(&mut sqrt, "sqrt", column, false);
        match chars.get(start).map(|m| m.c) {
            Some('(') => {}
            Some(c) if c.is_ascii_alphanumeric() || c == '_' || c == '.' => {
                let operand_end = root_operand_end(&chars, start);
                let close_column = chars.get(operand_end).map_or(end, |m| m.column);
                chars.insert(
                    operand_end,
                    Mapped {
                        c: ')',
                        column: close_column,
                        synthetic: true,
                    },
                );
                push_str(&mut sqrt, "(", column, true);
            }
            _ => return Err(ExprError::at(ErrorKind::DanglingRoot, column)),
        }
        chars.splice(root..=root, sqrt);
    }
    Ok(chars)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(input: &str) -> String {
        match normalize(input) {
            Ok(n) => n.text,
            Err(e) => format!("error: {e}"),
        }
    }

    #[test]
    fn maps_operators_and_names() {
        assert_eq!(text("2 − 1"), "2 - 1");
        assert_eq!(text("2×3·4⋅5∙6∗7"), "2*3*4*5*6*7");
        assert_eq!(text("6÷3∕1"), "6/3/1");
        assert_eq!(text("2**3"), "2^3");
        assert_eq!(text("π"), "pi");
        assert_eq!(text("ζ·ωn·ωd·ω·λ"), "zeta*omega_n*omega_d*omega*lambda");
        assert_eq!(text("ωₙ"), "omega_n");
        assert_eq!(text("x₀+v₀"), "x0+v0");
        assert_eq!(text("x²+y³"), "x^2+y^3");
        assert_eq!(text("10⁻³"), "10^(-3)");
        assert_eq!(text("a\tb\u{a0}c"), "a b c");
    }

    #[test]
    fn expands_square_roots() {
        assert_eq!(text("√2"), "sqrt(2)");
        assert_eq!(text("√(k/m)"), "sqrt(k/m)");
        assert_eq!(text("√k/m"), "sqrt(k)/m");
        assert_eq!(text("√ωn"), "sqrt(omega_n)");
        assert_eq!(text("√2.5e-3*x"), "sqrt(2.5e-3)*x");
        assert_eq!(text("√√x"), "sqrt(sqrt(x))");
        assert_eq!(text("√sin(x)+1"), "sqrt(sin(x))+1");
        assert_eq!(text("√ x"), "sqrt( x)");
        assert_eq!(text("√x²"), "sqrt(x)^2");
        assert_eq!(
            text("√-1"),
            "error: '√' needs a number, a name or '(' after it at column 1"
        );
        assert_eq!(
            text("1+√"),
            "error: '√' needs a number, a name or '(' after it at column 3"
        );
    }

    #[test]
    fn columns_point_into_the_untrimmed_input() {
        let n = normalize("  √ωn+1").expect("valid");
        assert_eq!(n.text(), "sqrt(omega_n)+1");
        assert_eq!(n.column(0), 2); // s of sqrt ← √
        assert_eq!(n.column(5), 3); // o of omega_n ← ω
        assert_eq!(n.column(12), 5); // inserted ')' ← the '+' after the operand
        assert_eq!(n.column(13), 5); // '+'
        assert_eq!(n.column(15), 7); // past the end
        assert_eq!(n.quote(5, 12), "ωn");
        assert_eq!(n.quote(0, 4), "√");
        assert!(n.is_synthetic(4) && n.is_synthetic(12) && !n.is_synthetic(13));
    }

    #[test]
    fn words() {
        let len = |s: &str| word_len(&s.chars().collect::<Vec<_>>());
        assert_eq!(len("omega_n+1"), 7);
        assert_eq!(len("2.5e-3*x"), 6);
        assert_eq!(len("1e+"), 2);
        assert_eq!(len(".5x)"), 3);
        assert_eq!(len("+1"), 0);
    }

    #[test]
    fn symbols_for_names() {
        assert_eq!(symbol_for("omega_n").as_deref(), Some("ωn"));
        assert_eq!(symbol_for("zeta").as_deref(), Some("ζ"));
        assert_eq!(symbol_for("phi").as_deref(), Some("φ"));
        assert_eq!(symbol_for("k"), None);
    }
}
