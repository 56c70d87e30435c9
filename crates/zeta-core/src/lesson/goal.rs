//! Design goals: the value of one model parameter that makes an equation
//! hold, such as the c for which `env(3) = 0.0035`, found by Brent's method
//! over a bracket.
//!
//! With the unknown set to u and every other parameter recomputed from its
//! text, f(u) = lhs − rhs is evaluated over everything the lesson knows at
//! u (the equivalent system, ζ, env(t), …). The bracket's ends must give f
//! opposite signs; the root is located to a relative tolerance of
//! [`TOLERANCE`].

use crate::expr::Expr;
use crate::format;
use crate::physics::roots::{self, DEFAULT_MAX_ITERATIONS, RootError, Tolerance};

use super::eval_error::{Cause, EvalError};
use super::setting::{Setting, SettingError};
use super::solved::GoalError;
use super::step_scope::StepScope;

/// The relative tolerance a goal is solved to.
pub const TOLERANCE: f64 = 1e-12;

/// One goal of a model, checked and ready to solve.
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    /// The name the solution gets in expressions.
    pub name: String,
    /// The model parameter solved for.
    pub unknown: String,
    /// `lhs = rhs`, as written.
    pub equation: String,
    lhs: Expr,
    rhs: Expr,
    /// Characters of the equation before the right side.
    rhs_offset: usize,
    /// `[low, high]`, low < high, both finite.
    pub bracket: [f64; 2],
    /// The unit of the solution.
    pub unit: String,
    pub description: String,
}

/// The two sides of `lhs = rhs` and the column where the right one starts.
pub fn split_equation(equation: &str) -> Result<(Expr, Expr, usize), EvalError> {
    let equals: Vec<usize> = equation
        .chars()
        .enumerate()
        .filter(|&(_, c)| c == '=')
        .map(|(i, _)| i)
        .collect();
    let &[column] = equals.as_slice() else {
        let position = equals.get(1).copied().or(Some(0));
        return Err(EvalError::new(
            format!(
                "the equation needs exactly one '=' (lhs = rhs), found {}",
                equals.len()
            ),
            position,
            Cause::Expression,
        ));
    };
    let (lhs, rhs) = equation.split_at(equation.char_indices().nth(column).map_or(0, |(i, _)| i));
    let rhs = &rhs[1..];
    let lhs = Expr::parse(lhs).map_err(EvalError::from)?;
    let rhs = Expr::parse(rhs).map_err(|e| EvalError::from(e).shifted(column + 1))?;
    Ok((lhs, rhs, column + 1))
}

impl Goal {
    /// The goal of `equation` (`lhs = rhs`); an error names the column.
    pub fn new(
        name: &str,
        unknown: &str,
        equation: &str,
        bracket: [f64; 2],
        unit: &str,
        description: &str,
    ) -> Result<Goal, EvalError> {
        let (lhs, rhs, rhs_offset) = split_equation(equation)?;
        Ok(Goal {
            name: name.to_string(),
            unknown: unknown.to_string(),
            equation: equation.to_string(),
            lhs,
            rhs,
            rhs_offset,
            bracket,
            unit: unit.to_string(),
            description: description.to_string(),
        })
    }

    /// lhs − rhs at `setting`; an error's column counts in the equation.
    pub fn residual(&self, setting: &Setting) -> Result<f64, EvalError> {
        let scope = StepScope::new(setting);
        let lhs = scope.evaluate(&self.lhs)?;
        let rhs = scope
            .evaluate(&self.rhs)
            .map_err(|e| e.shifted(self.rhs_offset))?;
        Ok(lhs - rhs)
    }

    /// The unknown's value in the bracket where lhs = rhs, with the other
    /// parameters as `at(u)` gives them for the unknown at u; `unit` is the
    /// unknown's, for the messages.
    pub(super) fn solve(
        &self,
        at: impl Fn(f64) -> Result<Setting, SettingError>,
        unit: &str,
    ) -> Result<f64, GoalError> {
        let mut failure: Option<String> = None;
        let f = |u: f64| {
            let residual = at(u)
                .map_err(|e| e.to_string())
                .and_then(|setting| self.residual(&setting).map_err(|e| e.message().to_string()));
            residual.unwrap_or_else(|reason| {
                failure.get_or_insert_with(|| {
                    format!(
                        "at {} = {}, {reason}",
                        self.unknown,
                        format::typeset_compact(u)
                    )
                });
                f64::NAN
            })
        };
        let [low, high] = self.bracket;
        let range = format!(
            "{} between {} and {}",
            self.unknown,
            format::typeset_compact(low),
            format::with_unit(format::typeset_compact(high), unit)
        );
        let equation = self.equation.trim();
        match roots::brent(
            f,
            low,
            high,
            Tolerance::relative(TOLERANCE),
            DEFAULT_MAX_ITERATIONS,
        ) {
            Ok(root) => Ok(root.x),
            Err(RootError::NoBracket { fa, fb, .. }) => Err(GoalError::NoSignChange(format!(
                "no {range} makes {equation}: lhs − rhs is {} at {} = {} and {} at {} = {}, the same sign",
                format::typeset_number(fa),
                self.unknown,
                format::typeset_compact(low),
                format::typeset_number(fb),
                self.unknown,
                format::typeset_compact(high),
            ))),
            Err(RootError::NotFinite { .. }) => Err(GoalError::Failed(format!(
                "cannot solve {equation} for {range}: {}",
                failure.unwrap_or_else(|| "the equation has no value there".to_string())
            ))),
            Err(error) => Err(GoalError::Failed(format!(
                "cannot solve {equation} for {range}: {error}"
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_equation_has_exactly_one_equals_sign() {
        let (lhs, rhs, offset) = split_equation("env(3) = 0.0035").unwrap();
        assert_eq!(
            (lhs.source(), rhs.source(), offset),
            ("env(3) ", " 0.0035", 8)
        );
        let none = split_equation("env(3)").unwrap_err();
        assert_eq!(
            (none.message(), none.position()),
            (
                "the equation needs exactly one '=' (lhs = rhs), found 0",
                Some(0)
            )
        );
        let two = split_equation("a = b = c").unwrap_err();
        assert_eq!(two.position(), Some(6));
        let bad = split_equation("ζ = 1 +").unwrap_err();
        assert_eq!(bad.message(), "expected a value after '+'");
        assert_eq!(bad.position(), Some(6));
    }
}
