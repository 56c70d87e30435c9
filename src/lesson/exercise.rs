//! Exercises: a question whose answer is a number or an expression, graded
//! against the lesson's answer expression at the current parameters, with
//! up to two hints revealed in turn.
//!
//! A student's answer is right when |answer − expected| ≤ tolerance·|expected|
//! (≤ tolerance itself when the expected value is 0). It may be an expression
//! over the same names as the formulas (`2*sqrt(k*m)`, `c_cr`), and may end
//! with the exercise's unit (`4 N·s/m`).

use crate::expr::Expr;
use crate::format;

use super::pretty;
use super::scope::{EvalError, StepScope};

/// One exercise of a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Exercise {
    pub question: String,
    /// Evaluated in the step's scope (after its formulas).
    pub answer: Expr,
    /// Relative tolerance, > 0.
    pub tolerance: f64,
    /// The unit of the answer; empty for a pure number.
    pub unit: String,
    /// At most [`MAX_HINTS`](super::schema::MAX_HINTS).
    pub hints: Vec<String>,
    /// Shown once the answer is right or revealed.
    pub explanation: String,
}

/// The verdict on one answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Grade {
    Right,
    Wrong,
    /// The answer has no value; the message says why (with its column).
    Invalid(String),
}

impl Exercise {
    /// The expected value at the current parameters.
    pub fn expected(&self, scope: &StepScope) -> Result<f64, EvalError> {
        scope.evaluate(&self.answer)
    }

    /// The expected value with its unit (`4.000 N·s/m`), or why there is none.
    pub fn expected_text(&self, scope: &StepScope) -> Result<String, String> {
        self.expected(scope)
            .map(|value| format::with_unit(pretty::value(value), &self.unit))
            .map_err(|e| e.message().to_string())
    }

    /// Grades the student's `input`.
    pub fn grade(&self, input: &str, scope: &StepScope) -> Grade {
        let given = match scope.evaluate_str(self.without_unit(input)) {
            Ok(value) => value,
            Err(error) => return Grade::Invalid(error.to_string()),
        };
        let expected = match self.expected(scope) {
            Ok(value) => value,
            Err(error) => {
                return Grade::Invalid(format!(
                    "the expected answer has no value here: {}",
                    error.message()
                ));
            }
        };
        let allowed = if expected == 0.0 {
            self.tolerance
        } else {
            self.tolerance * expected.abs()
        };
        if (given - expected).abs() <= allowed {
            Grade::Right
        } else {
            Grade::Wrong
        }
    }

    /// `input` without a trailing copy of the unit.
    fn without_unit<'a>(&self, input: &'a str) -> &'a str {
        let trimmed = input.trim();
        match trimmed.strip_suffix(self.unit.as_str()) {
            Some(number) if !self.unit.is_empty() && !number.trim().is_empty() => number,
            _ => trimmed,
        }
    }
}

/// A student's progress on one exercise: hints shown, solved or revealed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Attempt {
    hints_shown: usize,
    solved: bool,
    revealed: bool,
}

impl Attempt {
    /// Grades `input`; a right answer solves the exercise.
    pub fn submit(&mut self, exercise: &Exercise, input: &str, scope: &StepScope) -> Grade {
        let grade = exercise.grade(input, scope);
        if grade == Grade::Right {
            self.solved = true;
        }
        grade
    }

    /// Shows the next hint and returns it; `None` when all are shown.
    pub fn next_hint<'a>(&mut self, exercise: &'a Exercise) -> Option<&'a str> {
        let hint = exercise.hints.get(self.hints_shown)?;
        self.hints_shown += 1;
        Some(hint)
    }

    /// The hints shown so far, in order.
    pub fn hints<'a>(&self, exercise: &'a Exercise) -> &'a [String] {
        &exercise.hints[..self.hints_shown.min(exercise.hints.len())]
    }

    /// Gives up: the expected answer is shown.
    pub fn reveal(&mut self) {
        self.revealed = true;
    }

    pub fn is_solved(&self) -> bool {
        self.solved
    }

    /// Whether the expected value and the explanation may be shown.
    pub fn answer_shown(&self) -> bool {
        self.solved || self.revealed
    }

    /// The expected value with its unit, once right or revealed.
    pub fn expected_text(
        &self,
        exercise: &Exercise,
        scope: &StepScope,
    ) -> Option<Result<String, String>> {
        self.answer_shown().then(|| exercise.expected_text(scope))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::Setting;
    use crate::physics::Params;

    fn critical_damping() -> Exercise {
        Exercise {
            question: "Critical damping?".to_string(),
            answer: Expr::parse("2*sqrt(k*m)").unwrap(),
            tolerance: 0.01,
            unit: "N·s/m".to_string(),
            hints: vec!["c_cr = 2√(km)".to_string(), "2·√(40·0.1)".to_string()],
            explanation: String::new(),
        }
    }

    #[test]
    fn grades_numbers_and_expressions_within_the_tolerance() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = critical_damping();
        assert_eq!(exercise.grade("4", &scope), Grade::Right);
        assert_eq!(exercise.grade("4.039", &scope), Grade::Right);
        assert_eq!(exercise.grade("4.05", &scope), Grade::Wrong);
        assert_eq!(exercise.grade("2·√(k·m)", &scope), Grade::Right);
        assert_eq!(exercise.grade("c_cr", &scope), Grade::Right);
        assert_eq!(exercise.grade("4 N·s/m", &scope), Grade::Right);
        assert_eq!(
            exercise.grade("4 kk", &scope),
            Grade::Invalid("missing operator (such as *) before 'kk' at column 2".to_string())
        );
        assert_eq!(
            exercise.grade("  ", &scope),
            Grade::Invalid("expected a number or expression, got nothing".to_string())
        );
        assert_eq!(
            exercise.expected_text(&scope),
            Ok("4.000 N·s/m".to_string())
        );
    }

    #[test]
    fn a_zero_answer_is_graded_with_an_absolute_tolerance() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = Exercise {
            answer: Expr::parse("x0 - 0.1").unwrap(),
            ..critical_damping()
        };
        assert_eq!(exercise.grade("0.005", &scope), Grade::Right);
        assert_eq!(exercise.grade("0.02", &scope), Grade::Wrong);
    }

    #[test]
    fn hints_in_turn_and_the_answer_once_solved_or_revealed() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = critical_damping();
        let mut attempt = Attempt::default();
        assert_eq!(attempt.expected_text(&exercise, &scope), None);
        assert_eq!(attempt.next_hint(&exercise), Some("c_cr = 2√(km)"));
        assert_eq!(attempt.hints(&exercise).len(), 1);
        assert_eq!(attempt.next_hint(&exercise), Some("2·√(40·0.1)"));
        assert_eq!(attempt.next_hint(&exercise), None);
        assert_eq!(attempt.submit(&exercise, "5", &scope), Grade::Wrong);
        assert!(!attempt.answer_shown());
        assert_eq!(attempt.submit(&exercise, "4", &scope), Grade::Right);
        assert_eq!(
            attempt.expected_text(&exercise, &scope),
            Some(Ok("4.000 N·s/m".to_string()))
        );
        let mut given_up = Attempt::default();
        given_up.reveal();
        assert!(given_up.answer_shown() && !given_up.is_solved());
    }
}
