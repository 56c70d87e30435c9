//! Expressions written for people, from the one parser's token stream: the
//! RPN of an [`Expr`] is rebuilt as a tree and printed with the fewest
//! parentheses its precedences allow.
//!
//! | written | shown |
//! | --- | --- |
//! | `a*b`, `a/b` | `a·b`, `a/b` |
//! | `a + b`, `a - b`, `-a` | `a + b`, `a − b`, `−a` |
//! | `x^2`, `x^3`, `x^n`, `x^(n+1)` | `x²`, `x³`, `x^n`, `x^(n + 1)` |
//! | `sqrt(k)`, `sqrt(k/m)` | `√k`, `√(k/m)` |
//! | `exp(u)`, `exp(-s*t)` | `e^u`, `e^(−s·t)` |
//! | `atan2(y, x)`, `x(t)` | `atan2(y, x)`, `x(t)` |
//! | `omega_n`, `zeta`, `pi` | `ωn`, `ζ`, `π` ([`display_name`]) |
//!
//! A signed operand is parenthesised after an operator (`a·(−b)`,
//! `a − (−b)`) and as a base (`(−0.5)²`); substituted values are signed
//! operands when negative.

use crate::expr::{BinaryOp, Expr, Token, UnaryOp};
use crate::format::{self, MINUS};

use super::names::display_name;

/// How tightly a piece of text binds: an atom (a number, a name, a call or
/// a parenthesised group) binds tightest.
const ATOM: u8 = 5;
const POWER: u8 = 4;
const PREFIX: u8 = 3;
const PRODUCT: u8 = 2;
const SUM: u8 = 1;

/// An expression as a tree.
#[derive(Debug, Clone, PartialEq)]
enum Node {
    Number(f64),
    Var(String),
    Unary(UnaryOp, Box<Node>),
    Binary(BinaryOp, Box<Node>, Box<Node>),
    Call(String, Vec<Node>),
}

impl Node {
    /// The tree of `expr`; `None` only if its RPN were malformed.
    fn from_expr(expr: &Expr) -> Option<Node> {
        let mut stack: Vec<Node> = Vec::new();
        for token in expr.rpn() {
            let node = match token {
                Token::Number(x) => Node::Number(*x),
                Token::Var(name) => Node::Var(name.clone()),
                Token::Unary(op) => Node::Unary(*op, Box::new(stack.pop()?)),
                Token::Binary(op) => {
                    let right = stack.pop()?;
                    let left = stack.pop()?;
                    Node::Binary(*op, Box::new(left), Box::new(right))
                }
                Token::Func(name, count) => {
                    let first = stack.len().checked_sub(*count)?;
                    Node::Call(name.clone(), stack.split_off(first))
                }
            };
            stack.push(node);
        }
        match (stack.pop(), stack.is_empty()) {
            (Some(node), true) => Some(node),
            _ => None,
        }
    }

    fn is_leaf(&self) -> bool {
        matches!(self, Node::Number(_) | Node::Var(_))
    }

    fn has_variables(&self) -> bool {
        match self {
            Node::Number(_) => false,
            Node::Var(name) => crate::expr::builtin_constant(name).is_none(),
            Node::Unary(_, operand) => operand.has_variables(),
            Node::Binary(_, left, right) => left.has_variables() || right.has_variables(),
            Node::Call(_, args) => args.iter().any(Node::has_variables),
        }
    }
}

/// How the variables of an expression are written.
#[derive(Clone, Copy)]
pub enum Style<'a> {
    /// As their symbols: `ωn·√(1 − ζ²)`.
    Symbolic,
    /// As their values, from the function (`None`: the variable has no
    /// value, so there is no substituted form): `20·√(1 − 0.125²)`.
    /// Built-in constants keep their symbols.
    Substituted(&'a dyn Fn(&str) -> Option<f64>),
    /// Like `Substituted`, but each value to at least this many significant
    /// digits (`0.5261` for 0.526141…, where three decimals give 0.526):
    /// for a line whose three-decimal values would not give the value
    /// shown beside it.
    Digits(&'a dyn Fn(&str) -> Option<f64>, usize),
}

/// `expr` written for people in `style`; `None` when a substituted
/// variable has no value (or the RPN were malformed).
pub fn write(expr: &Expr, style: Style) -> Option<String> {
    Some(write_node(&Node::from_expr(expr)?, style, true)?.text)
}

/// `center ± term`, or `center ± j·term` when `imaginary`.
pub fn plus_minus(center: &Expr, term: &Expr, imaginary: bool, style: Style) -> Option<String> {
    let center = write_node(&Node::from_expr(center)?, style, true)?.text;
    let term = Node::from_expr(term)?;
    let term = if imaginary {
        format!("j·{}", operand(&term, style, PRODUCT, false)?)
    } else {
        operand(&term, style, SUM, true)?
    };
    Some(format!("{center} ± {term}"))
}

/// Whether `expr` is a single number or name (its substituted form would
/// only repeat its value).
pub fn is_leaf(expr: &Expr) -> bool {
    Node::from_expr(expr).is_some_and(|node| node.is_leaf())
}

/// Whether `expr` uses any variable (not counting `pi` and `e`).
pub fn has_variables(expr: &Expr) -> bool {
    Node::from_expr(expr).is_some_and(|node| node.has_variables())
}

/// Text and how tightly it binds as an operand.
struct Written {
    text: String,
    precedence: u8,
}

impl Written {
    fn new(text: String, precedence: u8) -> Written {
        Written { text, precedence }
    }
}

/// How tightly `node` binds once written (a signed operand that does not
/// lead binds as an atom: it brackets itself).
fn precedence(node: &Node, style: Style) -> u8 {
    match node {
        Node::Number(_) => ATOM,
        Node::Var(name) => match substituted(name, style) {
            Some(text) if text.starts_with(MINUS) => PREFIX,
            _ => ATOM,
        },
        Node::Unary(..) => PREFIX,
        Node::Binary(op, ..) => op.precedence(),
        Node::Call(name, args) => match (name.as_str(), args.as_slice()) {
            ("sqrt", [arg]) if arg.is_leaf() && precedence(arg, style) == ATOM => PREFIX,
            ("exp", [_]) => POWER,
            _ => ATOM,
        },
    }
}

/// `node` as an operand that must bind at least as tightly as `needed`
/// (strictly tighter when `strict`), bracketed if it does not.
fn operand(node: &Node, style: Style, needed: u8, strict: bool) -> Option<String> {
    let own = precedence(node, style);
    let bracket = own < needed || (strict && own == needed);
    let text = write_node(node, style, bracket)?.text;
    Some(if bracket { format!("({text})") } else { text })
}

/// The text of a substituted variable, if `style` substitutes it.
fn substituted(name: &str, style: Style) -> Option<String> {
    match style {
        Style::Substituted(values) if crate::expr::builtin_constant(name).is_none() => {
            values(name).map(format::typeset_compact)
        }
        Style::Digits(values, digits) if crate::expr::builtin_constant(name).is_none() => {
            values(name).map(|value| format::typeset_at_least(value, digits))
        }
        _ => None,
    }
}

/// `node` written in `style`; `leading` when its text starts the whole
/// expression or a bracketed group (a sign there needs no brackets).
fn write_node(node: &Node, style: Style, leading: bool) -> Option<Written> {
    let written = match node {
        Node::Number(x) => Written::new(format::typeset_literal(*x), ATOM),
        Node::Var(name) => match style {
            Style::Substituted(_) | Style::Digits(..)
                if crate::expr::builtin_constant(name).is_none() =>
            {
                let text = substituted(name, style)?;
                let precedence = if text.starts_with(MINUS) {
                    PREFIX
                } else {
                    ATOM
                };
                Written::new(text, precedence)
            }
            _ => Written::new(display_name(name), ATOM),
        },
        Node::Unary(op, inner) => {
            let sign = match op {
                UnaryOp::Minus => MINUS,
                UnaryOp::Plus => '+',
            };
            let inner = operand(inner, style, PREFIX, false)?;
            Written::new(format!("{sign}{inner}"), PREFIX)
        }
        Node::Binary(BinaryOp::Pow, base, exponent) => power(base, exponent, style)?,
        Node::Binary(op, left, right) => {
            let own = op.precedence();
            let separator = match op {
                BinaryOp::Add => " + ".to_string(),
                BinaryOp::Sub => format!(" {MINUS} "),
                BinaryOp::Mul => "·".to_string(),
                BinaryOp::Div => "/".to_string(),
                BinaryOp::Rem | BinaryOp::Pow => op.symbol().to_string(),
            };
            let left = if precedence(left, style) < own {
                format!("({})", write_node(left, style, true)?.text)
            } else {
                write_node(left, style, leading)?.text
            };
            let right = operand(right, style, own, true)?;
            Written::new(format!("{left}{separator}{right}"), own)
        }
        Node::Call(name, args) => call(name, args, style)?,
    };
    // A sign that does not lead is bracketed: a·(−b), a − (−b), (−b)·c after +.
    let signed = written.text.starts_with(MINUS) || written.text.starts_with('+');
    Some(if signed && !leading && written.precedence == PREFIX {
        Written::new(format!("({})", written.text), ATOM)
    } else {
        written
    })
}

/// `base²`, `base³`, `base^x` or `base^(…)`.
fn power(base: &Node, exponent: &Node, style: Style) -> Option<Written> {
    let base = operand(base, style, POWER, true)?;
    let text = match exponent {
        Node::Number(2.0) => format!("{base}²"),
        Node::Number(3.0) => format!("{base}³"),
        _ => format!("{base}^{}", operand(exponent, style, ATOM, false)?),
    };
    Some(Written::new(text, POWER))
}

/// `√x`, `√(…)`, `e^u`, `e^(…)` or `name(args)`.
fn call(name: &str, args: &[Node], style: Style) -> Option<Written> {
    let simple = |arg: &Node| arg.is_leaf() && precedence(arg, style) == ATOM;
    Some(match (name, args) {
        ("sqrt", [arg]) if simple(arg) => {
            Written::new(format!("√{}", write_node(arg, style, true)?.text), PREFIX)
        }
        ("sqrt", [arg]) => Written::new(format!("√({})", write_node(arg, style, true)?.text), ATOM),
        ("exp", [arg]) => {
            let text = write_node(arg, style, true)?.text;
            let text = if simple(arg) {
                text
            } else {
                format!("({text})")
            };
            Written::new(format!("e^{text}"), POWER)
        }
        _ => {
            let texts: Vec<String> = args
                .iter()
                .map(|arg| Some(write_node(arg, style, true)?.text))
                .collect::<Option<_>>()?;
            Written::new(format!("{name}({})", texts.join(", ")), ATOM)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn symbolic(input: &str) -> String {
        write(&Expr::parse(input).unwrap(), Style::Symbolic).unwrap()
    }

    fn substituted(input: &str, values: &[(&str, f64)]) -> Option<String> {
        let lookup = |name: &str| {
            values
                .iter()
                .find(|(n, _)| *n == name)
                .map(|&(_, value)| value)
        };
        write(&Expr::parse(input).unwrap(), Style::Substituted(&lookup))
    }

    #[test]
    fn products_use_a_middle_dot_and_sums_spaced_minus_signs() {
        assert_eq!(symbolic("omega_n*sqrt(1 - zeta^2)"), "ωn·√(1 − ζ²)");
        assert_eq!(symbolic("a + b - c"), "a + b − c");
        assert_eq!(symbolic("c/(2*m)"), "c/(2·m)");
        assert_eq!(symbolic("-zeta*omega_n"), "−ζ·ωn");
    }

    #[test]
    fn parentheses_only_where_precedence_needs_them() {
        assert_eq!(symbolic("(a + b)*c"), "(a + b)·c");
        assert_eq!(symbolic("a + (b*c)"), "a + b·c");
        assert_eq!(symbolic("a - (b - c)"), "a − (b − c)");
        assert_eq!(symbolic("(a - b) - c"), "a − b − c");
        assert_eq!(symbolic("a/(b*c)"), "a/(b·c)");
        assert_eq!(symbolic("a*(b/c)"), "a·(b/c)");
        assert_eq!(symbolic("-(a + b)"), "−(a + b)");
        assert_eq!(symbolic("-x^2"), "−x²");
        assert_eq!(symbolic("(-x)^2"), "(−x)²");
        assert_eq!(symbolic("a*-b"), "a·(−b)");
        assert_eq!(symbolic("a - -b"), "a − (−b)");
        assert_eq!(symbolic("--a"), "−(−a)");
        assert_eq!(symbolic("a + -b*c"), "a + (−b)·c");
        assert_eq!(symbolic("-b*c + a"), "−b·c + a");
    }

    #[test]
    fn powers_squares_and_cubes() {
        assert_eq!(symbolic("x^2 + y^3"), "x² + y³");
        assert_eq!(symbolic("x^n"), "x^n");
        assert_eq!(symbolic("x^0.5"), "x^0.5");
        assert_eq!(symbolic("x^(n + 1)"), "x^(n + 1)");
        assert_eq!(symbolic("x^-1"), "x^(−1)");
        assert_eq!(symbolic("(a^b)^c"), "(a^b)^c");
        assert_eq!(symbolic("a^b^c"), "a^(b^c)");
        assert_eq!(symbolic("(a*b)^2"), "(a·b)²");
        assert_eq!(symbolic("x(t)^2"), "x(t)²");
    }

    #[test]
    fn roots_and_exponentials() {
        assert_eq!(symbolic("sqrt(k)"), "√k");
        assert_eq!(symbolic("sqrt(2)*sqrt(k/m)"), "√2·√(k/m)");
        assert_eq!(symbolic("sqrt(k)^2"), "(√k)²");
        assert_eq!(symbolic("sqrt(sin(x))"), "√(sin(x))");
        assert_eq!(symbolic("exp(u)"), "e^u");
        assert_eq!(symbolic("A*exp(-sigma*t)"), "A·e^(−σ·t)");
        assert_eq!(symbolic("exp(u)^2"), "(e^u)²");
    }

    #[test]
    fn calls_keep_their_names_and_arguments() {
        assert_eq!(
            symbolic("atan2(omega_d*x0, v0 + sigma*x0)"),
            "atan2(ωd·x0, v0 + σ·x0)"
        );
        assert_eq!(symbolic("x(t_p) + 2*pi"), "x(t_p) + 2·π");
        assert_eq!(symbolic("max(1, 2, 3)"), "max(1, 2, 3)");
    }

    #[test]
    fn substitution_uses_compact_values_and_brackets_negative_ones() {
        let values = [("omega_n", 20.0), ("zeta", 0.125), ("b", -0.5), ("a", 2.0)];
        assert_eq!(
            substituted("omega_n*sqrt(1 - zeta^2)", &values).unwrap(),
            "20·√(1 − 0.125²)"
        );
        assert_eq!(substituted("b^2", &values).unwrap(), "(−0.5)²");
        assert_eq!(substituted("a*b", &values).unwrap(), "2·(−0.5)");
        assert_eq!(substituted("b*a", &values).unwrap(), "−0.5·2");
        assert_eq!(substituted("a + b*a", &values).unwrap(), "2 + (−0.5)·2");
        assert_eq!(substituted("a - b/a", &values).unwrap(), "2 − (−0.5)/2");
        assert_eq!(substituted("a - b", &values).unwrap(), "2 − (−0.5)");
        assert_eq!(substituted("sqrt(b)", &values).unwrap(), "√(−0.5)");
        assert_eq!(substituted("a^b", &values).unwrap(), "2^(−0.5)");
        assert_eq!(substituted("2*pi*a", &values).unwrap(), "2·π·2");
        assert_eq!(substituted("a*unknown", &values), None);
    }

    #[test]
    fn numbers_as_written() {
        assert_eq!(symbolic("1e-7 + 0.5 + 40"), "1e−7 + 0.5 + 40");
    }

    #[test]
    fn plus_minus_terms() {
        let pm = |center: &str, term: &str, imaginary: bool| {
            let (center, term) = (Expr::parse(center).unwrap(), Expr::parse(term).unwrap());
            plus_minus(&center, &term, imaginary, Style::Symbolic).unwrap()
        };
        assert_eq!(pm("-zeta*omega_n", "omega_d", true), "−ζ·ωn ± j·ωd");
        assert_eq!(
            pm("-zeta*omega_n", "omega_n*sqrt(zeta^2 - 1)", false),
            "−ζ·ωn ± ωn·√(ζ² − 1)"
        );
        assert_eq!(
            pm("-zeta*omega_n", "omega_n*sqrt(1 - zeta^2)", true),
            "−ζ·ωn ± j·ωn·√(1 − ζ²)"
        );
        assert_eq!(pm("s", "a - b", true), "s ± j·(a − b)");
        assert_eq!(pm("s", "a - b", false), "s ± (a − b)");
        assert_eq!(pm("s", "-a", false), "s ± (−a)");
        let values = |_: &str| Some(-2.0);
        let (center, term) = (Expr::parse("s").unwrap(), Expr::parse("w").unwrap());
        assert_eq!(
            plus_minus(&center, &term, true, Style::Substituted(&values)),
            Some("−2 ± j·(−2)".to_string())
        );
    }
}
