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
//! - A wrong answer is told its value, and which mistake it looks like:
//!   one the lesson names ([`Mistake`]) or a usual slip ([`slips`]);
//!   failing both, how far off it is in coarse bands and the tolerance.

use crate::expr::{Expr, Token};
use crate::format;

use super::eval_error::{Cause, EvalError};
use super::given;
use super::pretty;
use super::sample;
use super::slips::{self, close};
use super::source::Location;
use super::step_scope::StepScope;

use super::units;

/// How close (relative) a wrong value is told it is "close".
const CLOSE: f64 = 0.1;

/// How many tolerances a named mistake must lie from the answer to be
/// told apart from it: nearer, a student who makes it may be graded right
/// (and never hear its message), and a draw that puts it there is refused.
pub const MISTAKE_SEPARATION: f64 = 3.0;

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
    /// the exercise's own `given`, less [`Exercise::asks`].
    pub given: Vec<String>,
    /// The lesson's parameters: typed alone as a value answer, such a name
    /// is refused (its live value is only what the student set).
    pub parameters: Vec<String>,
    /// The name of the quantity asked for, if the lesson names it: never given.
    pub asks: Option<String>,
    /// Graded at the lesson's starting parameters, not the live ones: the
    /// question fixes the values.
    pub at_start: bool,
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
    /// Right, after the answer was revealed: not marked solved.
    RightRevealed,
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

    /// The expected value with its unit (`4.000 N·s/m`), or why there is
    /// none; for a formula exercise the formula asked for with its value,
    /// `2·√(k·m) (= 4.000 N·s/m here)` (or `(no value here: …)`).
    pub fn expected_text(&self, scope: &StepScope) -> Result<String, String> {
        let value = self
            .expected(scope)
            .map(|value| self.shown(value))
            .map_err(|e| e.message().to_string());
        if !self.formula {
            return value;
        }
        let formula = pretty::write(&self.answer, pretty::Style::Symbolic)
            .unwrap_or_else(|| self.answer.source().trim().to_string());
        Ok(match value {
            Ok(value) => format!("{formula} (= {value} here)"),
            Err(why) => format!("{formula} (no value here: {why})"),
        })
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
        match parsed {
            Ok(typed) => self.grade_expr(&typed, scope),
            Err(why) => Grade::Invalid(why),
        }
    }

    /// Whether `typed`, typed as the answer, is graded right here: a text
    /// that states the answer (a hint, a mistake's message, a formula on
    /// screen) is one a student can copy.
    pub fn answered_by(&self, typed: &Expr, scope: &StepScope) -> bool {
        self.grade_expr(typed, scope) == Grade::Right
    }

    /// The named mistakes (their indices) that lie within
    /// [`MISTAKE_SEPARATION`] tolerances of the answer here — for a formula,
    /// at every point it is graded at: typed, such a mistake may be graded
    /// right and its message is never told. A mistake with no value here
    /// is not near.
    pub fn mistakes_near_answer(&self, scope: &StepScope) -> Vec<usize> {
        let near =
            |wrong: f64, expected: f64| close(wrong, expected, MISTAKE_SEPARATION * self.tolerance);
        if self.formula {
            let points = sample::points(&self.given_values(scope));
            let at = |expr: &Expr, point: &[(String, f64)]| expr.eval(&point).ok();
            return (0..self.mistakes.len())
                .filter(|&i| {
                    let mut compared = points.iter().filter_map(|point| {
                        Some((
                            at(&self.mistakes[i].answer, point)?,
                            at(&self.answer, point)?,
                        ))
                    });
                    let first = compared.next();
                    first.is_some_and(|(w, e)| near(w, e)) && compared.all(|(w, e)| near(w, e))
                })
                .collect();
        }
        let Ok(expected) = self.expected(scope) else {
            return Vec::new();
        };
        self.mistakes
            .iter()
            .enumerate()
            .filter(|(_, mistake)| {
                scope
                    .evaluate(&mistake.answer)
                    .is_ok_and(|wrong| near(wrong, expected))
            })
            .map(|(i, _)| i)
            .collect()
    }

    /// Grades the student's answer, parsed.
    fn grade_expr(&self, typed: &Expr, scope: &StepScope) -> Grade {
        let expected = match self.expected(scope) {
            Ok(value) => value,
            Err(error) => {
                return Grade::Invalid(format!(
                    "the expected answer has no value here: {}",
                    error.message()
                ));
            }
        };
        let value = match scope.evaluate(typed) {
            Err(error) if error.cause() == Cause::Expression => {
                return Grade::Invalid(error.to_string());
            }
            result => result,
        };
        if let Some(why) = self.refusal(typed) {
            return Grade::Invalid(why);
        }
        let value = match value {
            Ok(value) => value,
            Err(error) => return Grade::Invalid(error.to_string()),
        };
        if self.formula {
            self.grade_formula(typed, scope)
        } else if close(value, expected, self.tolerance) {
            Grade::Right
        } else {
            let mut parts = Vec::new();
            if !is_number(typed) {
                parts.push(format!("= {}", self.shown(value)));
            }
            let mistake = self.mistakes.iter().find(|mistake| {
                scope
                    .evaluate(&mistake.answer)
                    .is_ok_and(|wrong| close(value, wrong, self.tolerance))
            });
            self.wrong(parts, mistake, &[(value, expected)])
        }
    }

    /// Why `typed` is not graded: it uses a name the question does not
    /// give. The reason is the same for every such name ("… is not given
    /// by the question: use only m, c and k"), so that trying names does
    /// not tell which one is the answer; only the lesson's own [`asks`]
    /// name, which the question says, is "what the question asks for".
    /// It lists what the question gives, never what the answer uses.
    ///
    /// [`asks`]: Exercise::asks
    ///
    /// A value answer that is only a parameter's name (`c`, `theta0`) is
    /// refused whether or not it is given: its live value is what the
    /// student set, so it shows nothing ("c is the value you set; type its
    /// number").
    fn refusal(&self, typed: &Expr) -> Option<String> {
        if !self.formula
            && let [Token::Var(name)] = typed.rpn()
            && self.parameters.contains(name)
        {
            return Some(given::bare_parameter(name));
        }
        let name = given::not_given(typed, &self.given).into_iter().next()?;
        let asked = self.asks.as_ref() == Some(&name);
        Some(given::refusal(&name, asked, &self.given))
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
                "right for these values only: the question asks for a formula, true whatever the values of {}",
                given::listed(&self.given)
            ));
        }
        // The typed formula's value, without a unit: it may be another
        // quantity than the answer (a force for an acceleration).
        let parts = vec![format!("= {} here", format::typeset_number(here))];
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
    /// matched or, failing one, the slip the (typed, expected) `pairs` show;
    /// failing both, how far off the first pair is ([`Exercise::off`]).
    fn wrong(
        &self,
        mut parts: Vec<String>,
        mistake: Option<&Mistake>,
        pairs: &[(f64, f64)],
    ) -> Grade {
        let why = match mistake {
            Some(mistake) => Some(mistake.say.as_str()),
            None => slips::find(pairs, self.tolerance, &self.unit),
        };
        match (why, pairs.first()) {
            (Some(why), _) => parts.push(why.to_string()),
            (None, Some(&(value, expected))) => parts.push(self.off(value, expected)),
            (None, None) => {}
        }
        Grade::Wrong(parts.join(" · "))
    }

    /// How far `value` is from `expected`, in coarse bands so that it helps
    /// find the mistake without giving the answer away (a precise ratio
    /// would: answer = typed ÷ ratio): "too high by more than a factor 2",
    /// "too low by more than 10 %", "close: within 10 %, but not within the
    /// 0.5 % tolerance" (no direction), "the wrong sign". A negative answer
    /// is spoken of by its size; a zero one says no direction at all.
    fn off(&self, value: f64, expected: f64) -> String {
        let tolerance = format::typeset_compact(self.tolerance * 100.0);
        if expected == 0.0 {
            let within = format::with_unit(format::typeset_compact(self.tolerance), &self.unit);
            return format!("not within {within} of the answer");
        }
        let ratio = value / expected;
        if ratio < 0.0 {
            return format!("the wrong sign (right within {tolerance} %)");
        }
        if (ratio - 1.0).abs() <= CLOSE {
            return format!("close: within 10 %, but not within the {tolerance} % tolerance");
        }
        let (high, low) = if expected > 0.0 {
            ("too high", "too low")
        } else {
            ("too large in size", "too small in size")
        };
        let direction = if ratio > 1.0 { high } else { low };
        let band = if !(0.5..=2.0).contains(&ratio) {
            "a factor 2"
        } else {
            "10 %"
        };
        format!("{direction} by more than {band} (right within {tolerance} %)")
    }

    /// A value with the exercise's unit.
    fn shown(&self, value: f64) -> String {
        format::with_unit(format::typeset_number(value), &self.unit)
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

/// A student's progress on one exercise: hints shown, solved or revealed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Attempt {
    hints_shown: usize,
    solved: bool,
    revealed: bool,
}

impl Attempt {
    /// Grades `input`; a right answer solves the exercise unless its
    /// answer was revealed first (then it is [`Grade::RightRevealed`]).
    pub fn submit(&mut self, exercise: &Exercise, input: &str, scope: &StepScope) -> Grade {
        match exercise.grade(input, scope) {
            Grade::Right if self.revealed => Grade::RightRevealed,
            Grade::Right => {
                self.solved = true;
                Grade::Right
            }
            grade => grade,
        }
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
            parameters: ["m", "c", "k", "x0", "v0"].map(String::from).to_vec(),
            asks: None,
            at_start: false,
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
            Grade::Wrong("close: within 10 %, but not within the 1 % tolerance".to_string())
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
    fn a_formula_exercise_expects_its_formula_with_the_value_here() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = Exercise {
            formula: true,
            ..critical_damping()
        };
        assert_eq!(
            exercise.expected_text(&scope),
            Ok("2·√(k·m) (= 4.000 N·s/m here)".to_string())
        );
        let undefined = Exercise {
            answer: Expr::parse("sqrt(-k*m)").unwrap(),
            ..exercise
        };
        let shown = undefined.expected_text(&scope).unwrap();
        assert!(shown.starts_with("√(−k·m) (no value here: "), "{shown}");
    }

    #[test]
    fn names_the_question_does_not_give_are_refused_with_the_reason() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let exercise = critical_damping();
        // The answer's own name is refused like any other: no oracle.
        assert_eq!(
            exercise.grade("c_cr", &scope),
            Grade::Invalid(
                "c_cr is not given by the question: use only m, c, k, x0 and v0".to_string()
            )
        );
        // The reason names what the question gives, not what the answer uses.
        assert_eq!(
            exercise.grade("2*m*omega_n", &scope),
            Grade::Invalid(
                "ωn is not given by the question: use only m, c, k, x0 and v0".to_string()
            )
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
    fn the_quantity_asked_for_is_never_given_even_when_it_is_a_parameter() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        // "Which c gives ζ = 0.125?" at c = 0.5: the live c is the answer.
        let which_c = Exercise {
            answer: Expr::parse("0.125*2*sqrt(k*m)").unwrap(),
            given: ["m", "k", "x0", "v0"].map(String::from).to_vec(),
            asks: Some("c".to_string()),
            ..critical_damping()
        };
        for typed in ["c*1", "2*c/2"] {
            assert_eq!(
                which_c.grade(typed, &scope),
                Grade::Invalid(
                    "c is what the question asks for: work it out from m, k, x0 and v0".to_string()
                ),
                "{typed}"
            );
        }
        assert_eq!(which_c.grade("0.125*2*sqrt(k*m)", &scope), Grade::Right);
        assert_eq!(which_c.grade("0.5", &scope), Grade::Right);
    }

    #[test]
    fn a_parameters_name_alone_is_never_graded_with_or_without_asks() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        // "Which c gives ζ = 0.125?" at c = 0.5, written without `asks`:
        // the live c is the answer, yet `c` alone is not graded.
        let which_c = Exercise {
            answer: Expr::parse("0.125*2*sqrt(k*m)").unwrap(),
            ..critical_damping()
        };
        let asked = Exercise {
            given: ["m", "k", "x0", "v0"].map(String::from).to_vec(),
            asks: Some("c".to_string()),
            ..which_c.clone()
        };
        for exercise in [&which_c, &asked] {
            for typed in ["c", " c ", "(c)"] {
                assert_eq!(
                    exercise.grade(typed, &scope),
                    Grade::Invalid("c is the value you set; type its number".to_string()),
                    "{typed:?}"
                );
            }
            assert_eq!(exercise.grade("0.5", &scope), Grade::Right);
        }
        // An expression of the parameters is graded as usual.
        assert_eq!(which_c.grade("c*1", &scope), Grade::Right);
        // A formula may be a single name.
        let formula = Exercise {
            answer: Expr::parse("k").unwrap(),
            formula: true,
            ..critical_damping()
        };
        assert_eq!(formula.grade("k", &scope), Grade::Right);
    }

    #[test]
    fn mistakes_near_the_answer_are_found_within_three_tolerances() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let mistake = |answer: &str| Mistake {
            answer: Expr::parse(answer).unwrap(),
            say: "a mistake".to_string(),
        };
        // c_cr = 4 within 1 %: 4.1 (2.5 %) is near, 4.2 (5 %) is not.
        let exercise = Exercise {
            mistakes: vec![mistake("4.1"), mistake("4.2"), mistake("sqrt(-k)")],
            ..critical_damping()
        };
        assert_eq!(exercise.mistakes_near_answer(&scope), [0]);
        // A formula's mistake is near only where it is near at every point.
        let formula = Exercise {
            formula: true,
            mistakes: vec![
                mistake("2*sqrt(k*m)*1.02"),
                mistake("2*sqrt(k*m) + 0.1*(k - 40)"),
                mistake("sqrt(k*m)"),
            ],
            ..critical_damping()
        };
        assert_eq!(formula.mistakes_near_answer(&scope), [0]);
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
                "= 1.265 here · too low by more than a factor 2 (right within 1 %)".to_string()
            )
        );
        // 4 and 40·m are right at k = 40, m = 0.1, but not at other points.
        for here_only in ["4", "40*m"] {
            assert_eq!(
                exercise.grade(here_only, &scope),
                Grade::Wrong(
                    "right for these values only: the question asks for a formula, true whatever the values of m, c, k, x0 and v0"
                        .to_string()
                )
            );
        }
        assert_eq!(
            exercise.grade("sqrt(k*m)", &scope),
            Grade::Wrong("= 2.000 here · c_cr has a factor 2".to_string())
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
                "= 4000.000 N·s/m · 1000 times the answer: a unit prefix off (ms for s, mm for m)"
                    .to_string()
            )
        );
        assert_eq!(
            exercise.grade("-4", &scope),
            Grade::Wrong(
                "the right size with the wrong sign: check the sign of each term".to_string()
            )
        );
    }

    #[test]
    fn how_far_off_is_told_in_bands_too_coarse_to_compute_the_answer() {
        let physics = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&physics);
        let wrong = |exercise: &Exercise, typed: &str| match exercise.grade(typed, &scope) {
            Grade::Wrong(why) => why,
            other => panic!("{typed}: {other:?}"),
        };
        // c_cr = 4 N·s/m.
        let exercise = critical_damping();
        let bands = [
            ("9", "too high by more than a factor 2 (right within 1 %)"),
            ("5", "too high by more than 10 % (right within 1 %)"),
            (
                "4.2",
                "close: within 10 %, but not within the 1 % tolerance",
            ),
            (
                "3.8",
                "close: within 10 %, but not within the 1 % tolerance",
            ),
            ("3", "too low by more than 10 % (right within 1 %)"),
            ("1", "too low by more than a factor 2 (right within 1 %)"),
            ("0", "too low by more than a factor 2 (right within 1 %)"),
            ("-3", "the wrong sign (right within 1 %)"),
        ];
        for (typed, said) in bands {
            assert_eq!(wrong(&exercise, typed), said, "{typed}");
        }
        // A negative answer is spoken of by its size.
        let negative = Exercise {
            answer: Expr::parse("-2*sqrt(k*m)").unwrap(),
            ..critical_damping()
        };
        assert_eq!(
            wrong(&negative, "-5"),
            "too large in size by more than 10 % (right within 1 %)"
        );
        assert_eq!(
            wrong(&negative, "-1"),
            "too small in size by more than a factor 2 (right within 1 %)"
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
            Grade::Wrong("not within 0.01 N·s/m of the answer".to_string())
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
        assert_eq!(
            given_up.submit(&exercise, "4", &scope),
            Grade::RightRevealed
        );
        assert!(
            !given_up.is_solved(),
            "a revealed answer typed back is not solved"
        );
    }
}
