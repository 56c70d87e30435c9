//! User and lesson expressions → `f64`, with errors that say what is wrong
//! and where.
//!
//! A value is a number or an expression such as `2*sqrt(k*m)` or `2·√(k·m)`
//! over built-in constants and functions, variables and functions of a
//! [`Scope`] supplied by the caller, and definitions that refer to each
//! other ([`resolve`]). Parsing is done by the `meval` crate, and
//! `src/expr/parse.rs` is the only file of zeta that uses it: swapping the
//! parser means editing that one file.
//!
//! ```
//! use zeta_core::expr::{eval_str, Expr};
//!
//! let k_m = [("k", 40.0), ("m", 0.1)];
//! assert_eq!(eval_str("2·√(k·m)", &k_m), Ok(4.0));
//! let error = eval_str("2*sqrt(kk*m)", &k_m).unwrap_err();
//! assert_eq!(error.to_string(), "unknown name 'kk' at column 8");
//! assert_eq!(Expr::parse("c/(2*sqrt(k*m))").unwrap().variables(), ["c", "k", "m"]);
//! ```
//!
//! # Syntax
//!
//! Numbers (`40`, `0.1`, `1.`, `.5`, `2.5e-3`), names (letters,
//! digits and `_`, not starting with a digit), parentheses, calls `f(a, b)`
//! and, from loosest to tightest: `+ -`, then `* / %`, then unary `+ -`,
//! then `^` (right-associative): `-2^2` is −4 and `2^-1` is 0.5. There is no
//! implicit multiplication: `2x` is an error, write `2*x`.
//!
//! Built-in constants `pi`, `e` and functions `sqrt exp ln log10 abs sin cos
//! tan asin acos atan sinh cosh tanh asinh acosh atanh floor ceil round
//! signum` (one argument; `signum(0)` is 0), `atan2(y, x)`, `max` and `min`
//! (one or more) are always available and are looked up before the scope.
//!
//! # Unicode
//!
//! Input is trimmed, at most [`MAX_LEN`] characters long, and mapped to the
//! ASCII above:
//!
//! | typed | read as |
//! | --- | --- |
//! | `−` `–` `‐` `‑` `‒` | `-` |
//! | `×` `·` `⋅` `∙` `∗` | `*` |
//! | `÷` `∕` | `/` |
//! | `**` | `^` |
//! | `√(…)`, `√x`, `√2`, `√sin(x)` | `sqrt(…)`, `sqrt(x)`, `sqrt(2)`, `sqrt(sin(x))`: without `(`, `√` takes the number, name or call after it, so `√k/m` is `sqrt(k)/m` and `√x²` is `sqrt(x)^2` |
//! | `²` `³`, any superscript digits and signs | `^2`, `^3`; a run of several is grouped: `10⁻³` is `10^(-3)` |
//! | `₀` … `₉` | `0` … `9` (`x₀` is `x0`) |
//! | `ωn`, `ωₙ`, `ωd` | `omega_n`, `omega_d` (wherever `ω` is directly followed by `n`, `ₙ` or `d`) |
//! | `π` `ζ` `ω` `λ` `θ`/`ϑ` `φ`/`ϕ` `μ`/`µ` `τ` `δ` `ε`/`ϵ` … (all lowercase Greek but ι ο υ; `Δ`, `Ω`) | `pi` `zeta` `omega` `lambda` `theta` `phi` `mu` `tau` `delta` `epsilon` … `Delta` `Omega` |
//! | any whitespace | a space |
//!
//! A mapped name joins the letters next to it (`kζ` is the name `kzeta`),
//! so write `k·ζ`. [`symbol_for`] maps a name back to its symbol.
//!
//! # Errors
//!
//! Every failure is an [`ExprError`]: an [`ErrorKind`] to match on, a
//! one-line message for a student (`unknown name 'kk' at column 3`, `missing
//! ')' for '(' at column 5`, `division by zero at column 2`: columns count
//! characters from 1) and [`ExprError::position`], the 0-based character
//! column in the original, untrimmed input. Every step of an
//! evaluation must be finite: `1/0`, `exp(1000)`, `sqrt(-1)` are errors, not
//! ∞ or NaN. Nothing here panics, whatever the input.

mod builtins;
mod definitions;
mod error;
mod eval;
mod normalize;
mod parse;
mod scope;

use std::ops::Range;
use std::str::FromStr;

pub use builtins::{builtin_constant, is_builtin_function};
pub use definitions::{DefinitionError, DefinitionErrorKind, is_valid_name, resolve};
pub use error::{Arity, ErrorKind, ExprError, at_column};
pub use normalize::symbol_for;
pub use scope::{CallError, Scope};

/// The longest input accepted, in characters after trimming.
pub const MAX_LEN: usize = 256;

/// A binary operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Pow,
}

impl BinaryOp {
    /// Its ASCII symbol: `+ - * / % ^`.
    pub fn symbol(self) -> char {
        match self {
            BinaryOp::Add => '+',
            BinaryOp::Sub => '-',
            BinaryOp::Mul => '*',
            BinaryOp::Div => '/',
            BinaryOp::Rem => '%',
            BinaryOp::Pow => '^',
        }
    }

    /// How tightly it binds: 1 for `+ -`, 2 for `* / %`, 4 for `^`
    /// (unary operators bind at [`UnaryOp::PRECEDENCE`] = 3).
    pub fn precedence(self) -> u8 {
        match self {
            BinaryOp::Add | BinaryOp::Sub => 1,
            BinaryOp::Mul | BinaryOp::Div | BinaryOp::Rem => 2,
            BinaryOp::Pow => 4,
        }
    }

    fn apply(self, left: f64, right: f64) -> f64 {
        match self {
            BinaryOp::Add => left + right,
            BinaryOp::Sub => left - right,
            BinaryOp::Mul => left * right,
            BinaryOp::Div => left / right,
            BinaryOp::Rem => left % right,
            BinaryOp::Pow => left.powf(right),
        }
    }
}

/// A unary (prefix) operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnaryOp {
    Plus,
    Minus,
}

impl UnaryOp {
    /// How tightly unary operators bind (see [`BinaryOp::precedence`]).
    pub const PRECEDENCE: u8 = 3;

    /// Its ASCII symbol: `+ -`.
    pub fn symbol(self) -> char {
        match self {
            UnaryOp::Plus => '+',
            UnaryOp::Minus => '-',
        }
    }

    fn apply(self, x: f64) -> f64 {
        match self {
            UnaryOp::Plus => x,
            UnaryOp::Minus => -x,
        }
    }
}

/// A token of an expression in reverse Polish notation (operands before
/// their operator). Names are canonical ASCII (`omega_n`, not `ωn`).
#[derive(Debug, Clone, PartialEq)]
pub enum Token {
    Number(f64),
    Var(String),
    Binary(BinaryOp),
    Unary(UnaryOp),
    /// A call of the named function with this many arguments.
    Func(String, usize),
}

/// The value of `text` when it is a plain unsigned decimal number as
/// [`Expr::parse`] would read it (`40`, `0.125`, `2.5e-3`; no sign, no
/// spaces, no leading zero but the one before a point), found without the
/// tokenizer: most texts a lesson resolves are numbers.
fn plain_number(text: &str) -> Option<f64> {
    let bytes = text.as_bytes();
    let digits = |from: usize| {
        bytes[from..]
            .iter()
            .take_while(|b| b.is_ascii_digit())
            .count()
    };
    let whole = digits(0);
    if whole == 0 || (whole > 1 && bytes[0] == b'0') {
        return None;
    }
    let mut at = whole;
    if bytes.get(at) == Some(&b'.') {
        let fraction = digits(at + 1);
        if fraction == 0 {
            return None;
        }
        at += 1 + fraction;
    }
    if matches!(bytes.get(at), Some(b'e' | b'E')) {
        at += 1;
        if matches!(bytes.get(at), Some(b'+' | b'-')) {
            at += 1;
        }
        let exponent = digits(at);
        if exponent == 0 {
            return None;
        }
        at += exponent;
    }
    if at != bytes.len() {
        return None;
    }
    text.parse().ok().filter(|x: &f64| x.is_finite())
}

/// A parsed expression: its source text and its tokens in reverse Polish
/// notation, each with the characters of the source it was read from.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    source: String,
    rpn: Vec<Token>,
    spans: Vec<Range<usize>>,
}

impl Expr {
    /// Parses `input` (see the [module documentation](self) for the syntax).
    pub fn parse(input: &str) -> Result<Expr, ExprError> {
        if let Some(number) = plain_number(input) {
            return Ok(Expr {
                source: input.to_string(),
                rpn: vec![Token::Number(number)],
                spans: std::iter::once(0..input.len()).collect(),
            });
        }
        Expr::tokenized(input)
    }

    /// `input` read by the tokenizer and the parser, without the shortcut
    /// for a plain number (which must give the same expression).
    fn tokenized(input: &str) -> Result<Expr, ExprError> {
        let normalized = normalize::normalize(input)?;
        let (rpn, spans) = parse::parse(&normalized)?;
        Ok(Expr {
            source: input.to_string(),
            rpn,
            spans,
        })
    }

    /// The input as given to [`Expr::parse`]; columns refer to it.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The tokens in reverse Polish notation.
    pub fn rpn(&self) -> &[Token] {
        &self.rpn
    }

    /// The 0-based character columns in [`source`](Expr::source) of token
    /// `index` of [`rpn`](Expr::rpn) (for a function: of its name), e.g.
    /// `2..4` for `ωn` in `1+ωn`.
    pub fn span(&self, index: usize) -> Option<Range<usize>> {
        self.spans.get(index).cloned()
    }

    /// The variables the scope must supply (all but the built-in
    /// constants), once each, in order of first use.
    pub fn variables(&self) -> Vec<String> {
        self.names(|token| match token {
            Token::Var(name) if builtin_constant(name).is_none() => Some(name),
            _ => None,
        })
    }

    /// The functions the scope must supply (all but the built-ins), once
    /// each, in order of first use.
    pub fn functions(&self) -> Vec<String> {
        self.names(|token| match token {
            Token::Func(name, _) if !is_builtin_function(name) => Some(name),
            _ => None,
        })
    }

    fn names<'a>(&'a self, pick: impl Fn(&'a Token) -> Option<&'a String>) -> Vec<String> {
        let mut used: Vec<(usize, &String)> = self
            .rpn
            .iter()
            .zip(&self.spans)
            .filter_map(|(token, span)| Some((span.start, pick(token)?)))
            .collect();
        used.sort_by_key(|&(column, _)| column);
        let mut names: Vec<String> = Vec::with_capacity(used.len());
        for (_, name) in used {
            if !names.contains(name) {
                names.push(name.clone());
            }
        }
        names
    }

    /// The value, with built-ins and the variables and functions of `scope`;
    /// always finite.
    pub fn eval(&self, scope: &dyn Scope) -> Result<f64, ExprError> {
        eval::evaluate(self, scope)
    }
}

impl FromStr for Expr {
    type Err = ExprError;

    fn from_str(input: &str) -> Result<Expr, ExprError> {
        Expr::parse(input)
    }
}

/// Parses and evaluates `input` in one go.
pub fn eval_str(input: &str, scope: &dyn Scope) -> Result<f64, ExprError> {
    Expr::parse(input)?.eval(scope)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_numbers_parse_as_the_tokenizer_reads_them() {
        let numbers = [
            "0",
            "7",
            "40",
            "0.1",
            "0.125",
            "19.843",
            "50000",
            "2.5e-3",
            "1e-7",
            "1E5",
            "3e+2",
            "123456789012345678",
            "0.30000000000000004",
            "5e-324",
            "1.7976931348623157e308",
        ];
        for text in numbers {
            assert!(plain_number(text).is_some(), "{text}");
            assert_eq!(Expr::parse(text), Expr::tokenized(text), "{text}");
        }
        let others = [
            "", " 1", "1 ", "-1", "+1", ".5", "1.", "01", "00.5", "1e", "1e+", "1x", "inf", "NaN",
            "1_000", "1e400", "١", "2*3",
        ];
        for text in others {
            assert_eq!(plain_number(text), None, "{text}");
        }
    }
}
