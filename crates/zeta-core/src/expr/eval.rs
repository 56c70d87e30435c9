//! Evaluates the RPN on a stack, refusing every step whose value is not a
//! finite number and saying which step it was.

use super::builtins;
use super::error::{ErrorKind, ExprError};
use super::scope::{CallError, Scope};
use super::{BinaryOp, Expr, Token};

/// The value of `expr`.
pub(super) fn evaluate(expr: &Expr, scope: &dyn Scope) -> Result<f64, ExprError> {
    let mut stack: Vec<f64> = Vec::with_capacity(expr.rpn.len());
    for (token, span) in expr.rpn.iter().zip(&expr.spans) {
        let at = |kind| ExprError::at(kind, span.start);
        let written = || {
            expr.source
                .chars()
                .skip(span.start)
                .take(span.len())
                .collect()
        };
        let value = match token {
            Token::Number(x) => *x,
            Token::Var(name) => {
                let value = builtins::builtin_constant(name)
                    .or_else(|| scope.var(name))
                    .ok_or_else(|| {
                        at(ErrorKind::UnknownName {
                            name: name.clone(),
                            written: written(),
                        })
                    })?;
                finite(value, || name.clone()).map_err(at)?
            }
            Token::Unary(op) => op.apply(pop(&mut stack)?),
            Token::Binary(op) => {
                let right = pop(&mut stack)?;
                let left = pop(&mut stack)?;
                if matches!(op, BinaryOp::Div | BinaryOp::Rem) && right == 0.0 {
                    return Err(at(ErrorKind::DivisionByZero));
                }
                finite(op.apply(left, right), || {
                    format!("{}{}{}", operand(left), op.symbol(), operand(right))
                })
                .map_err(at)?
            }
            Token::Func(name, count) => {
                let first = stack.len().checked_sub(*count).ok_or_else(stack_error)?;
                let args = &stack[first..];
                let value = call(name, args, scope, written).map_err(at)?;
                let value = finite(value, || {
                    let shown: Vec<String> = args.iter().map(|&x| number(x)).collect();
                    format!("{name}({})", shown.join(", "))
                })
                .map_err(at)?;
                stack.truncate(first);
                value
            }
        };
        stack.push(value);
    }
    match stack.as_slice() {
        [value] => Ok(*value),
        _ => Err(stack_error()),
    }
}

fn stack_error() -> ExprError {
    ExprError::new(
        ErrorKind::Malformed {
            detail: "operand count".to_string(),
        },
        None,
    )
}

fn pop(stack: &mut Vec<f64>) -> Result<f64, ExprError> {
    stack.pop().ok_or_else(stack_error)
}

/// Calls a built-in or a function of `scope`; `written` is how its name was typed.
fn call(
    name: &str,
    args: &[f64],
    scope: &dyn Scope,
    written: impl FnOnce() -> String,
) -> Result<f64, ErrorKind> {
    let wrong_count = |expected| ErrorKind::WrongArgCount {
        name: name.to_string(),
        expected,
        found: args.len(),
    };
    if let Some(result) = builtins::call(name, args) {
        return result.map_err(wrong_count);
    }
    match scope.call(name, args) {
        None => Err(ErrorKind::UnknownFunction {
            name: name.to_string(),
            written: written(),
        }),
        Some(Ok(value)) => Ok(value),
        Some(Err(CallError::WrongArgCount(expected))) => Err(wrong_count(expected)),
        Some(Err(CallError::Failed(message))) => Err(ErrorKind::FunctionFailed {
            name: name.to_string(),
            message,
        }),
    }
}

/// `value` if it is finite, else the error naming `what` gave it.
fn finite(value: f64, what: impl FnOnce() -> String) -> Result<f64, ErrorKind> {
    if value.is_finite() {
        Ok(value)
    } else if value.is_nan() {
        Err(ErrorKind::NotANumber { what: what() })
    } else {
        Err(ErrorKind::Infinite { what: what() })
    }
}

/// A number as short as it reads unambiguously: `0.1`, `40`, `1e300`.
fn number(x: f64) -> String {
    let magnitude = x.abs();
    if magnitude != 0.0 && !(1e-6..1e16).contains(&magnitude) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A number as the operand of an operator, negative ones in parentheses.
fn operand(x: f64) -> String {
    if x < 0.0 {
        format!("({})", number(x))
    } else {
        number(x)
    }
}
