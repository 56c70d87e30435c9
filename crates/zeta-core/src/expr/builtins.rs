//! The constants and functions every expression may use, whatever the scope.

use std::f64::consts;

use super::error::Arity;

/// The value of a built-in constant: `pi` (π) and `e`.
pub fn builtin_constant(name: &str) -> Option<f64> {
    match name {
        "pi" => Some(consts::PI),
        "e" => Some(consts::E),
        _ => None,
    }
}

/// Whether `name` is a built-in function (see the [module documentation](super)).
pub fn is_builtin_function(name: &str) -> bool {
    unary(name).is_some() || matches!(name, "atan2" | "max" | "min")
}

/// The sign of `x`: −1, 0 or 1 (`f64::signum` gives 1 for 0).
fn sign(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x.signum() }
}

fn unary(name: &str) -> Option<fn(f64) -> f64> {
    Some(match name {
        "sqrt" => f64::sqrt,
        "exp" => f64::exp,
        "ln" => f64::ln,
        "log10" => f64::log10,
        "abs" => f64::abs,
        "sin" => f64::sin,
        "cos" => f64::cos,
        "tan" => f64::tan,
        "asin" => f64::asin,
        "acos" => f64::acos,
        "atan" => f64::atan,
        "sinh" => f64::sinh,
        "cosh" => f64::cosh,
        "tanh" => f64::tanh,
        "asinh" => f64::asinh,
        "acosh" => f64::acosh,
        "atanh" => f64::atanh,
        "floor" => f64::floor,
        "ceil" => f64::ceil,
        "round" => f64::round,
        "signum" => sign,
        _ => return None,
    })
}

/// Calls the built-in `name`: `None` if there is none, `Err` with the arity
/// it expects if `args` do not fit.
pub(super) fn call(name: &str, args: &[f64]) -> Option<Result<f64, Arity>> {
    if let Some(f) = unary(name) {
        return Some(match args {
            [x] => Ok(f(*x)),
            _ => Err(Arity::Exactly(1)),
        });
    }
    let extreme = |pick: fn(f64, f64) -> f64| match args.split_first() {
        Some((&first, rest)) => Ok(rest.iter().copied().fold(first, pick)),
        None => Err(Arity::AtLeast(1)),
    };
    Some(match name {
        "atan2" => match args {
            [y, x] => Ok(y.atan2(*x)),
            _ => Err(Arity::Exactly(2)),
        },
        "max" => extreme(f64::max),
        "min" => extreme(f64::min),
        _ => return None,
    })
}
