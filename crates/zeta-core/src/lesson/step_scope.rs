//! The names of one step: a [`Setting`]'s and the step's formulas' own.

use crate::expr::{CallError, Expr, Scope, Token, builtin_constant, is_builtin_function};

use super::eval_error::{Cause, EvalError};
use super::scope::Lookup;
use super::setting::Setting;

/// The names of one step: those of a [`Setting`], and in front of them the
/// names defined by the step's formulas so far (a later definition shadows
/// an earlier one and every name of the setting).
#[derive(Debug, Clone)]
pub struct StepScope<'a> {
    setting: &'a Setting,
    locals: Vec<(String, Lookup)>,
}

impl<'a> StepScope<'a> {
    /// The names of `setting` only.
    pub fn new(setting: &'a Setting) -> StepScope<'a> {
        StepScope {
            setting,
            locals: Vec::new(),
        }
    }

    pub fn setting(&self) -> &'a Setting {
        self.setting
    }

    /// Defines `name` as the result of its formula.
    pub fn define(&mut self, name: &str, result: &Result<f64, EvalError>) {
        let lookup = match result {
            Ok(value) => Lookup::Value(*value),
            Err(error) => Lookup::Failed(error.message().to_string()),
        };
        self.locals.push((name.to_string(), lookup));
    }

    /// What `name` stands for: the latest local definition, else the setting's name.
    pub fn lookup(&self, name: &str) -> Option<Lookup> {
        match self.locals.iter().rev().find(|(n, _)| n == name) {
            Some((_, lookup)) => Some(lookup.clone()),
            None => self.setting.lookup(name),
        }
    }

    /// The value of `expr` here. A name or function that is known but has
    /// no value here gives its reason (the leftmost such use is reported);
    /// anything else that goes wrong gives the expression's error.
    pub fn evaluate(&self, expr: &Expr) -> Result<f64, EvalError> {
        let mut first: Option<EvalError> = None;
        for (index, token) in expr.rpn().iter().enumerate() {
            let position = expr.span(index).map(|span| span.start);
            let problem = match token {
                Token::Var(name) if builtin_constant(name).is_none() => match self.lookup(name) {
                    Some(Lookup::Undefined(message)) => Some((message, Cause::UndefinedHere)),
                    Some(Lookup::Failed(message)) => Some((message, Cause::EarlierFormula)),
                    _ => None,
                },
                Token::Func(name, _) if !is_builtin_function(name) => {
                    self.setting.function_problem(name)
                }
                _ => None,
            };
            if let Some((message, cause)) = problem
                && first.as_ref().is_none_or(|f| position < f.position())
            {
                first = Some(EvalError::new(message, position, cause));
            }
        }
        match first {
            Some(error) => Err(error),
            None => Ok(expr.eval(self)?),
        }
    }

    /// Parses and evaluates `text`.
    pub fn evaluate_str(&self, text: &str) -> Result<f64, EvalError> {
        self.evaluate(&Expr::parse(text)?)
    }
}

impl Scope for StepScope<'_> {
    fn var(&self, name: &str) -> Option<f64> {
        match self.lookup(name)? {
            Lookup::Value(value) => Some(value),
            Lookup::Undefined(_) | Lookup::Failed(_) => None,
        }
    }

    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        self.setting.call(name, args)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::scope::{FUNCTIONS, VARIABLES};
    use crate::lesson::setting::reference_with_damping;

    fn eval(scope: &Setting, text: &str) -> Result<f64, EvalError> {
        StepScope::new(scope).evaluate_str(text)
    }

    #[test]
    fn reference_values() {
        let s = reference_with_damping(0.5);
        assert_eq!(eval(&s, "omega_n"), Ok(20.0));
        assert_eq!(eval(&s, "c_cr"), Ok(4.0));
        assert_eq!(eval(&s, "zeta"), Ok(0.125));
        assert_eq!(eval(&s, "sigma"), Ok(2.5));
        assert_eq!(eval(&s, "lambda_re"), Ok(-2.5));
        assert_eq!(eval(&s, "disc"), Ok(0.25 - 16.0));
        assert_eq!(eval(&s, "E0"), Ok(0.5 * 0.1 * 100.0 + 0.5 * 40.0 * 0.01));
        assert_eq!(eval(&s, "tau"), Ok(0.4));
        let omega_d = eval(&s, "omega_d").unwrap();
        assert!((omega_d - 19.843_134_832_984_43).abs() < 1e-12);
        assert_eq!(eval(&s, "lambda_im"), Ok(omega_d));
        assert_eq!(eval(&s, "x(0)"), Ok(0.1));
        assert_eq!(eval(&s, "v(0)"), Ok(10.0));
        let env0 = eval(&s, "env(0)").unwrap();
        assert!((env0 - eval(&s, "A").unwrap()).abs() < 1e-15);
    }

    #[test]
    fn every_listed_variable_is_known_in_every_regime() {
        for c in [0.0, 0.5, 4.0, 8.0, -0.5, -8.0] {
            let s = reference_with_damping(c);
            for info in VARIABLES {
                assert!(s.lookup(info.name).is_some(), "{} at c = {c}", info.name);
            }
            for info in FUNCTIONS {
                let call = info.name.replace("(t)", "(0.1)");
                let result = eval(&s, &call);
                assert!(
                    result.is_ok() || result.as_ref().unwrap_err().cause() == Cause::UndefinedHere,
                    "{call} at c = {c}: {result:?}"
                );
            }
        }
    }

    #[test]
    fn undefined_quantities_say_why() {
        let over = reference_with_damping(8.0);
        let error = eval(&over, "2*omega_d").unwrap_err();
        assert_eq!(
            error.message(),
            "ωd is undefined: the motion does not oscillate (ζ ≥ 1)"
        );
        assert_eq!(
            (error.position(), error.cause()),
            (Some(2), Cause::UndefinedHere)
        );
        assert_eq!(
            eval(&over, "env(1)").unwrap_err().message(),
            "env(t) is undefined: the motion does not oscillate (ζ ≥ 1)"
        );
        let under = reference_with_damping(0.5);
        assert_eq!(
            eval(&under, "a1").unwrap_err().message(),
            "a1 is undefined: the roots are complex (ζ < 1)"
        );
        assert_eq!(
            eval(&reference_with_damping(0.0), "Q")
                .unwrap_err()
                .message(),
            "Q is undefined: nothing decays without damping (c ≤ 0)"
        );
    }

    #[test]
    fn unknown_names_keep_the_expression_error() {
        let s = reference_with_damping(0.5);
        let error = eval(&s, "zetaa + 1").unwrap_err();
        assert_eq!(error.to_string(), "unknown name 'zetaa' at column 1");
        assert_eq!(error.cause(), Cause::Expression);
        assert_eq!(
            eval(&s, "x(1, 2)").unwrap_err().message(),
            "'x' takes 1 argument, got 2"
        );
    }

    #[test]
    fn real_roots_and_their_constants() {
        let s = reference_with_damping(8.0);
        let mu = 20.0 * 3.0_f64.sqrt();
        assert!((eval(&s, "mu").unwrap() - mu).abs() < 1e-12);
        assert!((eval(&s, "lambda1").unwrap() - (-40.0 - mu)).abs() < 1e-12);
        let x0 = eval(&s, "a1 + a2").unwrap();
        assert!((x0 - 0.1).abs() < 1e-14);
        assert!(eval(&s, "tau1").unwrap() < eval(&s, "tau2").unwrap());
        let critical = reference_with_damping(4.0);
        assert_eq!(eval(&critical, "mu"), Ok(0.0));
        assert_eq!(eval(&critical, "a2"), Ok(10.0 + 20.0 * 0.1));
    }

    #[test]
    fn local_definitions_shadow_and_failures_propagate() {
        let s = reference_with_damping(8.0);
        let mut step = StepScope::new(&s);
        step.define("omega_d", &Ok(3.0));
        assert_eq!(step.evaluate_str("omega_d*2"), Ok(6.0));
        let failure = EvalError::new("sqrt(-3) is not a number", Some(9), Cause::Expression);
        step.define("q", &Err(failure));
        let error = step.evaluate_str("1 + q").unwrap_err();
        assert_eq!(error.message(), "sqrt(-3) is not a number");
        assert_eq!(
            (error.position(), error.cause()),
            (Some(4), Cause::EarlierFormula)
        );
    }
}
