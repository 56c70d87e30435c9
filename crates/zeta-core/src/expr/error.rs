//! What can go wrong with an expression, and where.

use std::fmt;

/// How many arguments a function takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arity {
    /// Exactly this many.
    Exactly(usize),
    /// This many or more.
    AtLeast(usize),
}

impl Arity {
    /// Whether a call with `count` arguments fits.
    pub fn accepts(self, count: usize) -> bool {
        match self {
            Arity::Exactly(n) => count == n,
            Arity::AtLeast(n) => count >= n,
        }
    }
}

impl fmt::Display for Arity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (prefix, n) = match *self {
            Arity::Exactly(n) => ("", n),
            Arity::AtLeast(n) => ("at least ", n),
        };
        let plural = if n == 1 { "" } else { "s" };
        write!(f, "{prefix}{n} argument{plural}")
    }
}

/// What is wrong with an expression. Names are the canonical (ASCII) names
/// that a [`Scope`](super::Scope) sees; `found`, `text` and `after` are
/// quoted from the input as the user typed it.
#[derive(Debug, Clone, PartialEq)]
pub enum ErrorKind {
    /// Nothing but whitespace.
    Empty,
    /// Longer than [`MAX_LEN`](super::MAX_LEN) characters after trimming.
    TooLong { length: usize },
    /// A character that has no meaning in an expression.
    UnexpectedChar { found: char },
    /// Something that starts like a number but is not one, e.g. `1e` or `.5`.
    MalformedNumber { text: String },
    /// Two values side by side, e.g. `2x` or `2 (3)`.
    MissingOperator { found: String },
    /// An operator, `)` or `,` where a value should start, e.g. `1+*2` or `f()`.
    ExpectedValue { found: String },
    /// The input ends where a value should follow, e.g. `1+`.
    MissingValue { after: String },
    /// A `)` without a `(`.
    UnmatchedClose,
    /// `count` closing parentheses are missing; the position is the innermost unclosed `(`.
    MissingClose { count: usize },
    /// A `,` outside the arguments of a function; `decimal` when it sits between digits.
    MisplacedComma { decimal: bool },
    /// A `√` not followed by a number, a name or `(`.
    DanglingRoot,
    /// A variable that neither the built-ins nor the scope know; `written`
    /// is how it was typed (`ζωn` for `zetaomega_n`).
    UnknownName { name: String, written: String },
    /// A function that neither the built-ins nor the scope know.
    UnknownFunction { name: String, written: String },
    /// A function called with the wrong number of arguments.
    WrongArgCount {
        name: String,
        expected: Arity,
        found: usize,
    },
    /// A function of the scope reported a failure of its own.
    FunctionFailed { name: String, message: String },
    /// `x/0` or `x%0`.
    DivisionByZero,
    /// A step of the evaluation gave ±∞; `what` shows it, e.g. `exp(1000)`.
    Infinite { what: String },
    /// A step of the evaluation gave NaN; `what` shows it, e.g. `sqrt(-1)`.
    NotANumber { what: String },
    /// The parser rejected the input for a reason this module did not foresee.
    Malformed { detail: String },
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ErrorKind::Empty => write!(f, "expected a number or expression, got nothing"),
            ErrorKind::TooLong { length } => write!(
                f,
                "the expression is too long ({length} characters; at most {})",
                super::MAX_LEN
            ),
            ErrorKind::UnexpectedChar { found } => {
                write!(f, "unexpected character '{}'", found.escape_debug())
            }
            ErrorKind::MalformedNumber { text } => write!(f, "malformed number '{text}'"),
            ErrorKind::MissingOperator { found } => {
                write!(f, "missing operator (such as *) before '{found}'")
            }
            ErrorKind::ExpectedValue { found } => {
                write!(f, "expected a number, a name or '(' before '{found}'")
            }
            ErrorKind::MissingValue { after } => write!(f, "expected a value after '{after}'"),
            ErrorKind::UnmatchedClose => write!(f, "')' without a matching '('"),
            ErrorKind::MissingClose { count: 1 } => write!(f, "missing ')' for '('"),
            ErrorKind::MissingClose { count } => {
                write!(f, "missing {count} ')', the innermost for '('")
            }
            ErrorKind::MisplacedComma { decimal: false } => {
                write!(f, "',' outside the arguments of a function")
            }
            ErrorKind::MisplacedComma { decimal: true } => write!(
                f,
                "',' outside the arguments of a function (write a decimal point as '.')"
            ),
            ErrorKind::DanglingRoot => write!(f, "'√' needs a number, a name or '(' after it"),
            ErrorKind::UnknownName { name, written } => {
                write!(f, "unknown name '{written}'")?;
                read_as(f, name, written)
            }
            ErrorKind::UnknownFunction { name, .. } if name == "log" => {
                write!(f, "unknown function 'log' (use ln or log10)")
            }
            ErrorKind::UnknownFunction { name, written } => {
                write!(f, "unknown function '{written}'")?;
                read_as(f, name, written)
            }
            ErrorKind::WrongArgCount {
                name,
                expected,
                found,
            } => write!(f, "'{name}' takes {expected}, got {found}"),
            ErrorKind::FunctionFailed { name, message } => write!(f, "'{name}': {message}"),
            ErrorKind::DivisionByZero => write!(f, "division by zero"),
            ErrorKind::Infinite { what } => write!(f, "{what} is infinite"),
            ErrorKind::NotANumber { what } => write!(f, "{what} is not a number"),
            ErrorKind::Malformed { detail } => write!(f, "malformed expression ({detail})"),
        }
    }
}

/// Says how a name typed with symbols was read, when that differs.
fn read_as(f: &mut fmt::Formatter<'_>, name: &str, written: &str) -> fmt::Result {
    if name == written {
        Ok(())
    } else {
        write!(f, " (read as '{name}')")
    }
}

/// An error with the 0-based character column, in the caller's original
/// input, of the place it concerns (when there is one).
#[derive(Debug, Clone, PartialEq)]
pub struct ExprError {
    kind: ErrorKind,
    position: Option<usize>,
}

impl ExprError {
    pub(super) fn new(kind: ErrorKind, position: Option<usize>) -> ExprError {
        ExprError { kind, position }
    }

    pub(super) fn at(kind: ErrorKind, position: usize) -> ExprError {
        ExprError::new(kind, Some(position))
    }

    /// What is wrong.
    pub fn kind(&self) -> &ErrorKind {
        &self.kind
    }

    /// The 0-based character column in the original input, when known.
    pub fn position(&self) -> Option<usize> {
        self.position
    }
}

/// ` at column N` for the 0-based character `position`, N counted from 1 as
/// editors and the docs count; nothing when the position is unknown.
pub fn at_column(position: Option<usize>) -> String {
    position.map_or_else(String::new, |column| format!(" at column {}", column + 1))
}

/// One line for a student, e.g. `unknown name 'kk' at column 4`.
impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", self.kind, at_column(self.position))
    }
}

impl std::error::Error for ExprError {}
