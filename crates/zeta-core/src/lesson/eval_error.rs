//! Why a lesson expression has no value: [`EvalError`], with its position
//! and its [`Cause`].

use std::fmt;

use crate::expr::ExprError;

/// Why an expression has no value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cause {
    /// The expression itself is wrong: an unknown name, a division by zero, …
    Expression,
    /// It uses a quantity that does not exist at these parameters.
    UndefinedHere,
    /// It uses a name whose formula, earlier in the step, failed.
    EarlierFormula,
}

/// An expression that cannot be evaluated here, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalError {
    message: String,
    position: Option<usize>,
    cause: Cause,
}

impl EvalError {
    pub fn new(message: impl Into<String>, position: Option<usize>, cause: Cause) -> EvalError {
        EvalError {
            message: message.into(),
            position,
            cause,
        }
    }

    /// The reason in one line, without a position.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The 0-based character column in the expression's text, when known.
    pub fn position(&self) -> Option<usize> {
        self.position
    }

    pub fn cause(&self) -> Cause {
        self.cause
    }

    /// The same error, `offset` characters further right (for an
    /// expression that is part of a longer text).
    pub fn shifted(self, offset: usize) -> EvalError {
        EvalError {
            position: self.position.map(|p| p + offset),
            ..self
        }
    }
}

impl From<ExprError> for EvalError {
    fn from(error: ExprError) -> EvalError {
        EvalError::new(
            error.kind().to_string(),
            error.position(),
            Cause::Expression,
        )
    }
}

/// The message, then ` at column N` when the position is known.
impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{}",
            self.message,
            crate::expr::at_column(self.position)
        )
    }
}

impl std::error::Error for EvalError {}
