//! What a step adds to its time plots (x(t) and the other plots over t):
//! ± guide lines at a band, a marker at an instant, and the time span.

use crate::expr::Expr;
use crate::format;

use super::eval_error::{Cause, EvalError};
use super::step_scope::StepScope;

/// One option of the time plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotOption {
    /// ± horizontal guide lines at this value (> 0).
    Band,
    /// A vertical marker at this time, s (≥ 0).
    At,
    /// The time span shown, s (> 0).
    Span,
}

impl PlotOption {
    /// As written in a lesson file: `band`, `at`, `span`.
    pub fn name(self) -> &'static str {
        match self {
            PlotOption::Band => "band",
            PlotOption::At => "at",
            PlotOption::Span => "span",
        }
    }

    /// The value of `expr` in `scope`, if it is in the option's range.
    pub fn evaluate(self, expr: &Expr, scope: &StepScope) -> Result<f64, EvalError> {
        let value = scope.evaluate(expr)?;
        let in_range = match self {
            PlotOption::At => value >= 0.0,
            PlotOption::Band | PlotOption::Span => value > 0.0,
        };
        if in_range {
            return Ok(value);
        }
        let bound = match self {
            PlotOption::At => "at least 0",
            PlotOption::Band | PlotOption::Span => "greater than 0",
        };
        Err(EvalError::new(
            format!(
                "{} must be {bound}, got {}",
                self.name(),
                format::typeset_compact(value)
            ),
            None,
            Cause::Expression,
        ))
    }
}

/// A step's time-plot options as expressions, in the order written.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlotOptions {
    options: Vec<(PlotOption, Expr)>,
}

/// The options evaluated; each `None` when not given or without a valid
/// value at the current parameters.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TimePlot {
    /// ± guide lines at this value, in the unit of the plotted quantity.
    pub band: Option<f64>,
    /// A vertical marker at this time, s.
    pub at: Option<f64>,
    /// The time span, s; `None` for the natural span.
    pub span: Option<f64>,
}

impl PlotOptions {
    pub fn new(options: Vec<(PlotOption, Expr)>) -> PlotOptions {
        PlotOptions { options }
    }

    pub fn options(&self) -> &[(PlotOption, Expr)] {
        &self.options
    }

    /// The options' values in `scope`.
    pub fn evaluate(&self, scope: &StepScope) -> TimePlot {
        let mut plot = TimePlot::default();
        for (option, expr) in &self.options {
            let value = option.evaluate(expr, scope).ok();
            match option {
                PlotOption::Band => plot.band = value,
                PlotOption::At => plot.at = value,
                PlotOption::Span => plot.span = value,
            }
        }
        plot
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::Setting;
    use crate::physics::Params;

    #[test]
    fn options_are_evaluated_and_checked_against_their_range() {
        let setting = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&setting);
        let options = PlotOptions::new(vec![
            (PlotOption::Band, Expr::parse("0.02*x0").unwrap()),
            (PlotOption::At, Expr::parse("T_d").unwrap()),
            (PlotOption::Span, Expr::parse("-1").unwrap()),
        ]);
        let plot = options.evaluate(&scope);
        assert_eq!(plot.band, Some(0.02 * 0.1));
        assert_eq!(plot.at, scope.evaluate_str("T_d").ok());
        assert_eq!(plot.span, None);
        let error = PlotOption::Span
            .evaluate(&Expr::parse("-1").unwrap(), &scope)
            .unwrap_err();
        assert_eq!(error.message(), "span must be greater than 0, got −1");
    }
}
