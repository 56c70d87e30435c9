//! A formula written once (`omega_d = omega_n*sqrt(1 - zeta^2)`) and shown
//! three ways, live: symbolic (`ωd = ωn·√(1 − ζ²)`), with the current
//! numbers substituted (`20·√(1 − 0.125²)`) and as a value with its unit
//! (`19.843 rad/s`), or the reason there is none.
//!
//! ```
//! use zeta_core::lesson::{Formula, Setting, StepScope};
//! use zeta_core::physics::Params;
//!
//! let mut formula = Formula::parse("omega_d = omega_n*sqrt(1 - zeta^2)", None).unwrap();
//! formula.unit = "rad/s".to_string();
//! let setting = Setting::theory(&Params::REFERENCE).unwrap();
//! let shown = formula.render(&StepScope::new(&setting));
//! assert_eq!(shown.symbolic, "ωd = ωn·√(1 − ζ²)");
//! assert_eq!(shown.substituted.as_deref(), Some("20·√(1 − 0.125²)"));
//! assert_eq!(shown.value, Ok("19.843 rad/s".to_string()));
//! ```

use crate::expr::{Expr, builtin_constant};
use crate::format;

use super::eval_error::{Cause, EvalError};
use super::names::display_name;
use super::pretty::{self, Style};
use super::scope::Lookup;
use super::setting::Setting;
use super::step_scope::StepScope;

/// One live formula of a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    name: Option<String>,
    expr: Expr,
    /// Characters of the formula's text before `expr` (`name =`).
    expr_offset: usize,
    plus_minus: Option<Expr>,
    /// Whether the `±` term is imaginary (shown `± j·term`).
    pub imaginary: bool,
    /// Whether the `±` term is an interval's half-width about the value:
    /// both shown to its precision (`0.07989 ± 0.00008`).
    pub interval: bool,
    /// The unit of the value; empty for a pure number.
    pub unit: String,
    /// A remark shown after the value.
    pub note: String,
}

/// Which text of a formula an error is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// `expr`, the `name = expression` text; positions count from its start.
    Expr,
    /// The `plus_minus` term.
    PlusMinus,
}

/// A formula that does not parse or has no value here.
#[derive(Debug, Clone, PartialEq)]
pub struct FormulaError {
    pub part: Part,
    pub error: EvalError,
}

/// How far off its value a substituted line may come, relative, from the
/// rounding of the values substituted into it: a student checking by hand
/// agrees to about 3 digits.
const ROUNDING_SHOWN: f64 = 1e-3;

/// The value of a formula: its expression and its `±` term.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FormulaValue {
    pub center: f64,
    pub plus_minus: Option<f64>,
}

/// A formula as text for people; nothing here knows about terminals.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RenderedFormula {
    /// `ωd = ωn·√(1 − ζ²)`, or `λ1,2 = −ζ·ωn ± j·ωd`.
    pub symbolic: String,
    /// `20·√(1 − 0.125²)`: `None` when it would only repeat a number, or a
    /// name has no value here.
    pub substituted: Option<String>,
    /// `19.843 rad/s`, `−2.500 ± j19.843 1/s`, or why there is no value
    /// ("ωd is undefined: the motion does not oscillate (ζ ≥ 1)").
    pub value: Result<String, String>,
    pub note: String,
}

impl Formula {
    /// Reads `name = expression` (the name may be typed as its symbol, `ωd`)
    /// or a bare expression, and an optional `±` term.
    pub fn parse(text: &str, plus_minus: Option<&str>) -> Result<Formula, FormulaError> {
        let (name, expr_text, expr_offset) = match text.split_once('=') {
            Some((left, right)) => (Some(defined_name(left)?), right, left.chars().count() + 1),
            None => (None, text, 0),
        };
        let expr = Expr::parse(expr_text).map_err(|e| FormulaError {
            part: Part::Expr,
            error: EvalError::from(e).shifted(expr_offset),
        })?;
        let plus_minus = plus_minus
            .map(|term| {
                Expr::parse(term).map_err(|e| FormulaError {
                    part: Part::PlusMinus,
                    error: e.into(),
                })
            })
            .transpose()?;
        Ok(Formula {
            name,
            expr,
            expr_offset,
            plus_minus,
            imaginary: false,
            interval: false,
            unit: String::new(),
            note: String::new(),
        })
    }

    /// The name it defines for later formulas: its left side, unless it has
    /// a `±` term (its value is then a pair).
    pub fn defines(&self) -> Option<&str> {
        match self.plus_minus {
            None => self.name.as_deref(),
            Some(_) => None,
        }
    }

    /// The left side, if any.
    pub fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }

    /// The right side.
    pub fn expr(&self) -> &Expr {
        &self.expr
    }

    pub fn plus_minus(&self) -> Option<&Expr> {
        self.plus_minus.as_ref()
    }

    /// The value in `scope`. A formula whose name is a quantity of the
    /// setting that does not exist here has that quantity's reason instead, whatever
    /// its expression gives (`omega_d = omega_n*sqrt(1 - zeta^2)` at ζ ≥ 1
    /// says the motion does not oscillate, not that it is 0 or that √(−3)
    /// is not a number).
    pub fn evaluate(&self, scope: &StepScope) -> Result<FormulaValue, FormulaError> {
        #[cfg(test)]
        probe::note(self);
        if let Some(Lookup::Undefined(reason)) = self
            .name
            .as_deref()
            .and_then(|name| scope.setting().lookup(name))
        {
            return Err(FormulaError {
                part: Part::Expr,
                error: EvalError::new(reason, None, Cause::UndefinedHere),
            });
        }
        let center = scope.evaluate(&self.expr).map_err(|e| FormulaError {
            part: Part::Expr,
            error: e.shifted(self.expr_offset),
        })?;
        let plus_minus = match &self.plus_minus {
            Some(term) => Some(scope.evaluate(term).map_err(|error| FormulaError {
                part: Part::PlusMinus,
                error,
            })?),
            None => None,
        };
        Ok(FormulaValue { center, plus_minus })
    }

    /// The three forms in `scope` (the names defined before this formula).
    pub fn render(&self, scope: &StepScope) -> RenderedFormula {
        self.render_value(scope, &self.evaluate(scope))
    }

    /// The three forms, given the formula's value in `scope` (as [`run`]
    /// visits it).
    pub fn render_value(
        &self,
        scope: &StepScope,
        value: &Result<FormulaValue, FormulaError>,
    ) -> RenderedFormula {
        let right = self
            .right_side(Style::Symbolic)
            .unwrap_or_else(|| self.expr.source().trim().to_string());
        let symbolic = match &self.name {
            Some(name) => format!("{} = {right}", display_name(name)),
            None => right,
        };
        let lookup = |name: &str| match scope.lookup(name) {
            Some(Lookup::Value(value)) => Some(value),
            _ => None,
        };
        let only_leaves =
            pretty::is_leaf(&self.expr) && self.plus_minus.as_ref().is_none_or(pretty::is_leaf);
        let has_variables = pretty::has_variables(&self.expr)
            || self.plus_minus.as_ref().is_some_and(pretty::has_variables);
        let substituted = if only_leaves || !has_variables {
            None
        } else {
            match self.digits_needed(value, &lookup) {
                Some(digits) => self.right_side(Style::Digits(&lookup, digits)),
                None => self.right_side(Style::Substituted(&lookup)),
            }
        };
        RenderedFormula {
            symbolic,
            substituted,
            value: match value {
                Ok(value) => Ok(self.value_text(value)),
                Err(e) => Err(e.error.message().to_string()),
            },
            note: self.note.clone(),
        }
    }

    /// How many significant digits the substituted values need, if their
    /// three decimals do not do: the fewest (from 4 to 17) with which the
    /// line gives a value within [`ROUNDING_SHOWN`] of the one shown
    /// (`1000·(0.294 − 0.25)` is 44.000, not 43.552; `0.526·sin(0.191)`
    /// is 0.0999, not 0.1): one rule for every line, so a difference that
    /// cancels gets the digits it needs and no line more than those.
    fn digits_needed(
        &self,
        value: &Result<FormulaValue, FormulaError>,
        lookup: &dyn Fn(&str) -> Option<f64>,
    ) -> Option<usize> {
        let Ok(FormulaValue {
            center,
            plus_minus: None,
        }) = value
        else {
            return None;
        };
        let names: Vec<String> = self
            .expr
            .variables()
            .into_iter()
            .filter(|name| crate::expr::builtin_constant(name).is_none())
            .collect();
        let from_line = |shown: &dyn Fn(f64) -> String| -> Option<f64> {
            let rounded: Option<Vec<(String, f64)>> = names
                .iter()
                .map(|name| Some((name.clone(), shown(lookup(name)?).parse().ok()?)))
                .collect();
            self.expr.eval(&rounded?.as_slice()).ok()
        };
        let agrees = |line: Option<f64>| {
            line.is_none_or(|line| (line - center).abs() <= ROUNDING_SHOWN * center.abs())
        };
        if agrees(from_line(&format::compact)) {
            return None;
        }
        (4..=17)
            .find(|&digits| agrees(from_line(&|v| format::significant(v, digits))))
            .or(Some(17))
    }

    fn right_side(&self, style: Style) -> Option<String> {
        match &self.plus_minus {
            Some(term) => pretty::plus_minus(&self.expr, term, self.imaginary, style),
            None => pretty::write(&self.expr, style),
        }
    }

    /// `19.843 rad/s`, `−2.500 ± j19.843 1/s`.
    fn value_text(&self, value: &FormulaValue) -> String {
        if let (true, Some(term)) = (self.interval, value.plus_minus) {
            let text = format::plus_minus(value.center, term.abs()).replace('-', "−");
            return format::with_unit(text, &self.unit);
        }
        let center = format::typeset_number(value.center);
        let text = match value.plus_minus {
            Some(term) => {
                let j = if self.imaginary { "j" } else { "" };
                format!("{center} ± {j}{}", format::typeset_number(term.abs()))
            }
            None => center,
        };
        format::with_unit(text, &self.unit)
    }
}

/// The name on the left of `=`: a single name, not a built-in constant.
fn defined_name(left: &str) -> Result<String, FormulaError> {
    let invalid = |message: String| FormulaError {
        part: Part::Expr,
        error: EvalError::new(message, Some(0), Cause::Expression),
    };
    let parsed = Expr::parse(left).map_err(|_| {
        invalid(
            "the left side of '=' must be a name, e.g. omega_d = omega_n*sqrt(1 - zeta^2)"
                .to_string(),
        )
    })?;
    match parsed.rpn() {
        [crate::expr::Token::Var(name)] if builtin_constant(name).is_some() => Err(invalid(
            format!("'{name}' is a built-in constant and cannot be redefined"),
        )),
        [crate::expr::Token::Var(name)] => Ok(name.clone()),
        _ => Err(invalid(
            "the left side of '=' must be a name, e.g. omega_d = omega_n*sqrt(1 - zeta^2)"
                .to_string(),
        )),
    }
}

/// Evaluates `formulas` in order in `setting`, each seeing the names the
/// ones before it define, and calls `visit` with each formula, the scope it
/// was evaluated in and its value. Returns the scope after the last one
/// (for the step's exercise and targets).
pub fn run<'a>(
    formulas: &[Formula],
    setting: &'a Setting,
    mut visit: impl FnMut(&Formula, &StepScope, &Result<FormulaValue, FormulaError>),
) -> StepScope<'a> {
    let mut scope = StepScope::new(setting);
    for formula in formulas {
        let value = formula.evaluate(&scope);
        visit(formula, &scope, &value);
        if let Some(name) = formula.defines() {
            let center = value.map(|v| v.center).map_err(|e| e.error);
            scope.define(name, &center);
        }
    }
    scope
}

/// Every formula rendered in `setting`, in order.
pub fn render_all(formulas: &[Formula], setting: &Setting) -> Vec<RenderedFormula> {
    let mut rendered = Vec::with_capacity(formulas.len());
    run(formulas, setting, |formula, scope, value| {
        rendered.push(formula.render_value(scope, value));
    });
    rendered
}

/// A test probe: which formulas [`Formula::evaluate`] evaluated on this
/// thread, so a test can count the evaluations an action and a frame make.
#[cfg(test)]
pub mod probe {
    use std::cell::RefCell;

    use super::Formula;

    thread_local! {
        static EVALUATED: RefCell<Vec<*const Formula>> = const { RefCell::new(Vec::new()) };
    }

    pub(super) fn note(formula: &Formula) {
        EVALUATED.with(|evaluated| evaluated.borrow_mut().push(formula));
    }

    /// The formulas evaluated on this thread since the last call, one
    /// entry an evaluation.
    pub fn take() -> Vec<*const Formula> {
        EVALUATED.with(|evaluated| evaluated.take())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::setting::reference_with_damping;

    fn formula(text: &str, unit: &str) -> Formula {
        let mut f = Formula::parse(text, None).unwrap();
        f.unit = unit.to_string();
        f
    }

    fn render(f: &Formula, c: f64) -> RenderedFormula {
        let p = reference_with_damping(c);
        f.render(&StepScope::new(&p))
    }

    #[test]
    fn reference_damped_frequency_three_ways() {
        let shown = render(&formula("omega_d = omega_n*sqrt(1 - zeta^2)", "rad/s"), 0.5);
        assert_eq!(shown.symbolic, "ωd = ωn·√(1 − ζ²)");
        assert_eq!(shown.substituted.as_deref(), Some("20·√(1 − 0.125²)"));
        assert_eq!(shown.value, Ok("19.843 rad/s".to_string()));
    }

    #[test]
    fn a_line_gets_the_digits_its_value_needs_and_no_more() {
        // 3.483e−5 from a difference: ωd to 9 digits gives it within 0.1 %.
        let shown = render(&formula("omega_d - 19.8431", "rad/s"), 0.5);
        assert_eq!(shown.substituted.as_deref(), Some("19.8431348 − 19.8431"));
        // 0.526·sin(0.191) is 0.0999, not x0 = 0.1: four digits give it.
        let shown = render(&formula("A*sin(phi)", "m"), 0.5);
        assert_eq!(shown.substituted.as_deref(), Some("0.5261·sin(0.1912)"));
        let shown = render(&formula("1/omega_d", "s"), 0.5);
        assert_eq!(shown.substituted.as_deref(), Some("1/19.843"));
    }

    #[test]
    fn a_formula_for_a_quantity_that_does_not_exist_here_says_so() {
        // At ζ = 1 exactly the expression gives 0, but there is no ωd.
        let shown = render(&formula("omega_d = omega_n*sqrt(1 - zeta^2)", "rad/s"), 4.0);
        assert_eq!(
            shown.value,
            Err("ωd is undefined: the motion does not oscillate (ζ ≥ 1)".to_string())
        );
        let zero = render(&formula("w = omega_n*sqrt(1 - zeta^2)", "rad/s"), 4.0);
        assert_eq!(zero.value, Ok("0.000 rad/s".to_string()));
    }

    #[test]
    fn undefined_here_shows_the_physical_reason() {
        let shown = render(&formula("omega_d = omega_n*sqrt(1 - zeta^2)", "rad/s"), 8.0);
        assert_eq!(shown.substituted.as_deref(), Some("20·√(1 − 2²)"));
        assert_eq!(
            shown.value,
            Err("ωd is undefined: the motion does not oscillate (ζ ≥ 1)".to_string())
        );
        let period = render(&formula("T = 2*pi/omega_d", "s"), 8.0);
        assert_eq!(period.substituted, None);
        assert_eq!(
            period.value,
            Err("ωd is undefined: the motion does not oscillate (ζ ≥ 1)".to_string())
        );
    }

    #[test]
    fn an_interval_is_shown_to_the_precision_of_its_half_width() {
        // ζ = 0.125 at c = 0.5, its half-width 0.125/800 = 0.00015625.
        let mut fit = Formula::parse("zeta", Some("zeta/800")).unwrap();
        fit.interval = true;
        assert_eq!(render(&fit, 0.5).value, Ok("0.12500 ± 0.00016".to_string()));
        fit.interval = false;
        assert_ne!(render(&fit, 0.5).value, Ok("0.12500 ± 0.00016".to_string()));
    }

    #[test]
    fn roots_with_an_imaginary_plus_minus_term() {
        let mut roots = Formula::parse("lambda1_2 = -zeta*omega_n", Some("omega_d")).unwrap();
        roots.imaginary = true;
        roots.unit = "1/s".to_string();
        let shown = render(&roots, 0.5);
        assert_eq!(shown.symbolic, "λ1,2 = −ζ·ωn ± j·ωd");
        assert_eq!(shown.substituted.as_deref(), Some("−0.125·20 ± j·19.843"));
        assert_eq!(shown.value, Ok("−2.500 ± j19.843 1/s".to_string()));
        assert_eq!(roots.defines(), None);
    }

    #[test]
    fn negative_values_are_bracketed_when_substituted() {
        let shown = render(&formula("s = lambda_re^2", "1/s²"), 0.5);
        assert_eq!(shown.substituted.as_deref(), Some("(−2.5)²"));
        assert_eq!(shown.value, Ok("6.250 1/s²".to_string()));
    }

    #[test]
    fn no_substituted_form_for_a_lone_name_or_plain_numbers() {
        assert_eq!(render(&formula("z = zeta", ""), 0.5).substituted, None);
        assert_eq!(render(&formula("q = 2*pi", ""), 0.5).substituted, None);
        assert_eq!(
            render(&formula("q = 2*pi", ""), 0.5).value,
            Ok("6.283".to_string())
        );
        assert_eq!(render(&formula("c/c_cr", ""), 0.5).symbolic, "c/c_cr");
    }

    #[test]
    fn later_formulas_see_earlier_definitions() {
        let formulas = [formula("w = 3", "rad/s"), formula("T = 2*pi/w", "s")];
        let shown = render_all(&formulas, &reference_with_damping(8.0));
        assert_eq!(shown[1].substituted.as_deref(), Some("2·π/3"));
        assert_eq!(shown[1].value, Ok("2.094 s".to_string()));
    }

    #[test]
    fn errors_never_panic_and_keep_their_columns() {
        let error = Formula::parse("omega_d = omega_n*sqrt(1 - zetaa^2)", None).map(|f| {
            let p = reference_with_damping(0.5);
            f.evaluate(&StepScope::new(&p)).unwrap_err()
        });
        let error = error.unwrap();
        assert_eq!(error.part, Part::Expr);
        assert_eq!(error.error.message(), "unknown name 'zetaa'");
        assert_eq!(error.error.position(), Some(27));
        let unparsable = Formula::parse("x = 1 +", None).unwrap_err();
        assert_eq!(unparsable.error.message(), "expected a value after '+'");
        assert!(Formula::parse("2*x = 1", None).is_err());
        assert!(Formula::parse("pi = 3", None).is_err());
        assert_eq!(
            Formula::parse("ωd = 1", None).unwrap().name(),
            Some("omega_d")
        );
    }
}
