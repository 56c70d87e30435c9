//! Exercises: a question whose answer is a number or an expression over
//! what the question gives, graded against the lesson's answer, with up to
//! two hints revealed in turn and feedback on a wrong answer.
//!
//! - A student's answer may use only the given names ([`Exercise::given`]:
//!   the lesson's parameters and those the exercise adds), numbers,
//!   constants and built-in functions. Any other name (ζ, c_cr, a goal…) is
//!   refused with the reason ([`given::refusal`]).
//! - A value is right when |answer − expected| ≤ tolerance·|expected|
//!   (≤ tolerance itself when the expected value is 0); it may end with the
//!   exercise's unit (`4 N·s/m`).
//! - A formula ([`Exercise::formula`]) is right when it is right at every
//!   point of [`sample::points`]: `2*sqrt(k*m)`, `sqrt(4*k*m)` and
//!   `2*m*sqrt(k/m)` are, `2*sqrt(k)*m` is not.
//! - A wrong answer is told its value, how far off it is and the
//!   tolerance, and which mistake it looks like: one the lesson names
//!   ([`Mistake`]) or a usual slip ([`slips`]).

use crate::expr::{Expr, Token};
use crate::format;

use super::given;
use super::pretty;
use super::sample;
use super::scope::{Cause, EvalError, StepScope};
use super::slips::{self, close};
use super::source::Location;
use super::units;

/// One exercise of a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Exercise {
    /// Stable and unique in the lesson; progress keeps the exercise by it.
    pub id: Option<String>,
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
    /// The names a student's answer may use: the lesson's parameters, then
    /// the exercise's own `given`.
    pub given: Vec<String>,
    /// Whether the answer is a formula, compared at several points.
    pub formula: bool,
    /// Wrong answers the lesson expects, tried in order.
    pub mistakes: Vec<Mistake>,
    /// Where the answer was written in the lesson file.
    pub at: Location,
}

/// A wrong answer the lesson names, and what to say to it.
#[derive(Debug, Clone, PartialEq)]
pub struct Mistake {
    pub answer: Expr,
    pub say: String,
}

/// The verdict on one answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Grade {
    Right,
    /// Not right; the feedback says its value, how far off, and why if known.
    Wrong(String),
    /// The answer is not graded; the message says why (with its column).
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
            .map(|value| self.shown(value))
            .map_err(|e| e.message().to_string())
    }

    /// Grades the student's `input`.
    pub fn grade(&self, input: &str, scope: &StepScope) -> Grade {
        let parsed =
            Expr::parse(self.without_unit(input)).or_else(|error| {
                match units::split_unit(input, &self.unit, |value| Expr::parse(value).is_ok()) {
                    Some(Ok(value)) => {
                        Expr::parse(value).map_err(|e| EvalError::from(e).to_string())
                    }
                    Some(Err(why)) => Err(why),
                    None => Err(EvalError::from(error).to_string()),
                }
            });
        let typed = match parsed {
            Ok(typed) => typed,
            Err(why) => return Grade::Invalid(why),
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
        let value = match scope.evaluate(&typed) {
            Err(error) if error.cause() == Cause::Expression => {
                return Grade::Invalid(error.to_string());
            }
            result => result,
        };
        if let Some(why) = self.refusal(&typed, expected, scope) {
            return Grade::Invalid(why);
        }
        let value = match value {
            Ok(value) => value,
            Err(error) => return Grade::Invalid(error.to_string()),
        };
        if self.formula {
            self.grade_formula(&typed, scope)
        } else if close(value, expected, self.tolerance) {
            Grade::Right
        } else {
            let mut parts = Vec::new();
            if !is_number(&typed) {
                parts.push(format!("= {}", self.shown(value)));
            }
            parts.push(self.off(value, expected));
            let mistake = self.mistakes.iter().find(|mistake| {
                scope
                    .evaluate(&mistake.answer)
                    .is_ok_and(|wrong| close(value, wrong, self.tolerance))
            });
            self.wrong(parts, mistake, &[(value, expected)])
        }
    }

    /// Why `typed` is not graded: it uses a name the question does not give.
    fn refusal(&self, typed: &Expr, expected: f64, scope: &StepScope) -> Option<String> {
        let name = given::not_given(typed, &self.given).into_iter().next()?;
        let asked = self.answer.rpn() == [Token::Var(name.clone())]
            || scope
                .evaluate_str(&name)
                .is_ok_and(|value| close(value, expected, self.tolerance));
        Some(given::refusal(&name, asked, &self.works_from()))
    }

    /// The given names the answer is worked out from: those the lesson's
    /// answer uses when it uses only given names, else all given names.
    fn works_from(&self) -> Vec<String> {
        let used = self.answer.variables();
        if given::not_given(&self.answer, &self.given).is_empty() && !used.is_empty() {
            self.given
                .iter()
                .filter(|name| used.contains(name))
                .cloned()
                .collect()
        } else {
            self.given.clone()
        }
    }

    /// The current values of the given names.
    fn given_values(&self, scope: &StepScope) -> Vec<(String, f64)> {
        self.given
            .iter()
            .filter_map(|name| Some((name.clone(), scope.evaluate_str(name).ok()?)))
            .collect()
    }

    /// A formula answer: right when it is right at every sample point
    /// where the expected formula has a value.
    fn grade_formula(&self, typed: &Expr, scope: &StepScope) -> Grade {
        let points = sample::points(&self.given_values(scope));
        let mut pairs = Vec::new();
        let mut everywhere = true;
        for point in &points {
            let point = point.as_slice();
            let Ok(expected) = self.answer.eval(&point) else {
                continue;
            };
            match typed.eval(&point) {
                Ok(value) => pairs.push((value, expected)),
                Err(_) => everywhere = false,
            }
        }
        let right_at = |&(value, expected): &(f64, f64)| close(value, expected, self.tolerance);
        let Some(&(here, expected)) = pairs.first() else {
            return Grade::Invalid("the expected formula has no value here".to_string());
        };
        if everywhere && pairs.iter().all(right_at) {
            return Grade::Right;
        }
        if right_at(&(here, expected)) {
            return Grade::Wrong(format!(
                "right for these values only: the question asks for a formula in {}, true for any values",
                given::listed(&self.works_from())
            ));
        }
        let parts = vec![
            format!("= {} here", self.shown(here)),
            self.off(here, expected),
        ];
        let mistake = self.mistakes.iter().find(|mistake| {
            points.iter().zip(&pairs).all(|(point, &(value, _))| {
                mistake
                    .answer
                    .eval(&point.as_slice())
                    .is_ok_and(|wrong| close(value, wrong, self.tolerance))
            })
        });
        self.wrong(parts, mistake, &pairs)
    }

    /// The feedback `parts`, then what the lesson says to the `mistake`
    /// matched or, failing one, the slip the (typed, expected) `pairs` show.
    fn wrong(
        &self,
        mut parts: Vec<String>,
        mistake: Option<&Mistake>,
        pairs: &[(f64, f64)],
    ) -> Grade {
        let why = match mistake {
            Some(mistake) => Some(mistake.say.as_str()),
            None => slips::find(pairs, self.tolerance),
        };
        parts.extend(why.map(str::to_string));
        Grade::Wrong(parts.join(" · "))
    }

    /// How far `value` is from `expected`, and the tolerance: "60 % too
    /// high (right within 0.5 %)", "8.0 times the answer (…)".
    fn off(&self, value: f64, expected: f64) -> String {
        let how = if expected == 0.0 {
            format!("{} from 0", self.shown(value.abs()))
        } else {
            let ratio = value / expected;
            if ratio > 0.5 && ratio < 2.0 {
                let percent = (ratio - 1.0) * 100.0;
                let direction = if percent > 0.0 { "high" } else { "low" };
                format!("{} % too {direction}", two_digits(percent.abs()))
            } else if ratio > 0.0 {
                format!("{} times the answer", two_digits(ratio))
            } else {
                format!(
                    "the wrong sign, {} times the answer's size",
                    two_digits(-ratio)
                )
            }
        };
        let tolerance = pretty::compact(self.tolerance * 100.0);
        format!("{how} (right within {tolerance} %)")
    }

    /// A value with the exercise's unit.
    fn shown(&self, value: f64) -> String {
        format::with_unit(pretty::value(value), &self.unit)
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

/// Whether `expr` is a plain number (`0.2`, `-3`).
fn is_number(expr: &Expr) -> bool {
    matches!(
        expr.rpn(),
        [Token::Number(_)] | [Token::Number(_), Token::Unary(_)]
    )
}

/// `x` (≥ 0) to two significant digits: `60`, `3.2`, `0.050`, `1.2e5`.
fn two_digits(x: f64) -> String {
    if x >= 1e4 || (x > 0.0 && x < 1e-4) {
        return pretty::value(x);
    }
    let decimals = if x > 0.0 {
        (1.0 - x.log10().floor()).max(0.0) as usize
    } else {
        0
    };
    format!("{x:.decimals$}")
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
            id: Some("c-cr".to_string()),
            given: ["m", "c", "k", "x0", "v0"].map(String::from).to_vec(),
            formula: false,
            mistakes: Vec::new(),
            at: Location { line: 1, column: 1 },
        }
    }

    #[test]
    fn grades_numbers_and_expressions_within_the_tolerance() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = critical_damping();
        assert_eq!(exercise.grade("4", &scope), Grade::Right);
        assert_eq!(exercise.grade("4.039", &scope), Grade::Right);
        assert_eq!(
            exercise.grade("4.05", &scope),
            Grade::Wrong("1.2 % too high (right within 1 %)".to_string())
        );
        assert_eq!(exercise.grade("2·√(k·m)", &scope), Grade::Right);
        assert_eq!(exercise.grade("4 N·s/m", &scope), Grade::Right);
        assert_eq!(exercise.grade("4 kg/s", &scope), Grade::Right);
        assert_eq!(
            exercise.grade("0.8 kg", &scope),
            Grade::Invalid("kg is not the unit of the answer (N·s/m)".to_string())
        );
        assert_eq!(
            exercise.grade("4 kk", &scope),
            Grade::Invalid("missing operator (such as *) before 'kk' at column 3".to_string())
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
    fn names_the_question_does_not_give_are_refused_with_the_reason() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = critical_damping();
        assert_eq!(
            exercise.grade("c_cr", &scope),
            Grade::Invalid(
                "c_cr is what the question asks for: work it out from m and k".to_string()
            )
        );
        assert_eq!(
            exercise.grade("2*m*omega_n", &scope),
            Grade::Invalid("ωn is not given by the question: work it out from m and k".to_string())
        );
        assert_eq!(
            exercise.grade("kk", &scope),
            Grade::Invalid("unknown name 'kk' at column 1".to_string())
        );
        let widened = Exercise {
            given: vec!["m".to_string(), "omega_n".to_string()],
            ..critical_damping()
        };
        assert_eq!(widened.grade("2*m*omega_n", &scope), Grade::Right);
    }

    #[test]
    fn a_formula_is_graded_at_several_points() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = Exercise {
            formula: true,
            mistakes: vec![Mistake {
                answer: Expr::parse("sqrt(k*m)").unwrap(),
                say: "c_cr has a factor 2".to_string(),
            }],
            ..critical_damping()
        };
        for right in ["2*sqrt(k*m)", "sqrt(4*k*m)", "2*m*sqrt(k/m)"] {
            assert_eq!(exercise.grade(right, &scope), Grade::Right, "{right}");
        }
        assert_eq!(
            exercise.grade("2*sqrt(k)*m", &scope),
            Grade::Wrong(
                "= 1.265 N·s/m here · 0.32 times the answer (right within 1 %)".to_string()
            )
        );
        // 4 and 40·m are right at k = 40, m = 0.1, but not at other points.
        for here_only in ["4", "40*m"] {
            assert_eq!(
                exercise.grade(here_only, &scope),
                Grade::Wrong(
                    "right for these values only: the question asks for a formula in m and k, true for any values"
                        .to_string()
                )
            );
        }
        assert_eq!(
            exercise.grade("sqrt(k*m)", &scope),
            Grade::Wrong(
                "= 2.000 N·s/m here · 0.50 times the answer (right within 1 %) · c_cr has a factor 2"
                    .to_string()
            )
        );
        let Grade::Wrong(why) = exercise.grade("4*sqrt(k*m)", &scope) else {
            panic!("graded right");
        };
        assert!(
            why.ends_with(
                "twice the answer: a factor 2 too many (is a ½ or a 2 where it belongs?)"
            ),
            "{why}"
        );
    }

    #[test]
    fn a_wrong_value_says_its_value_how_far_off_and_the_slip() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = critical_damping();
        assert_eq!(
            exercise.grade("4*1000", &scope),
            Grade::Wrong(
                "= 4000.000 N·s/m · 1000 times the answer (right within 1 %) · 1000 times the answer: a unit prefix off (ms for s, mm for m)"
                    .to_string()
            )
        );
        assert_eq!(
            exercise.grade("-4", &scope),
            Grade::Wrong(
                "the wrong sign, 1.0 times the answer's size (right within 1 %) · the right size with the wrong sign: check the sign of each term"
                    .to_string()
            )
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
        assert_eq!(
            exercise.grade("0.02", &scope),
            Grade::Wrong("0.020 N·s/m from 0 (right within 1 %)".to_string())
        );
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
        assert!(matches!(
            attempt.submit(&exercise, "5", &scope),
            Grade::Wrong(_)
        ));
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
