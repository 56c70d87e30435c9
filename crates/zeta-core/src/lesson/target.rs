//! Design targets: a quantity that must stay at most (or at least) a
//! limit, shown met (✓) or not (✗) with both values, e.g.
//! "✓ envelope at 3 s: 3.390e−3 rad ≤ 3.500e−3 rad".
//!
//! A target is met within a relative [`SLACK`] of its limit, so that a value
//! the workbook solved for exactly (a goal) meets it despite rounding.

use crate::expr::Expr;
use crate::format;

use super::step_scope::StepScope;

/// How far past its limit, relative to the limit, a value still meets it.
pub const SLACK: f64 = 1e-9;

/// Which side of the limit meets the target.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    AtMost,
    AtLeast,
}

impl Bound {
    /// Whether `value` meets `limit` (within [`SLACK`]).
    pub fn holds(self, value: f64, limit: f64) -> bool {
        let slack = SLACK * limit.abs();
        match self {
            Bound::AtMost => value <= limit + slack,
            Bound::AtLeast => value >= limit - slack,
        }
    }

    /// The relation shown between value and limit: `≤` or `>`, `≥` or `<`.
    fn relation(self, met: bool) -> &'static str {
        match (self, met) {
            (Bound::AtMost, true) => "≤",
            (Bound::AtMost, false) => ">",
            (Bound::AtLeast, true) => "≥",
            (Bound::AtLeast, false) => "<",
        }
    }
}

/// One target of a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    /// What is measured, e.g. `envelope at 3 s`.
    pub label: String,
    /// The measured quantity.
    pub expr: Expr,
    pub bound: Bound,
    pub limit: Expr,
    /// The unit of the quantity and the limit.
    pub unit: String,
}

/// A quantity and its limit at the current parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    pub value: f64,
    pub limit: f64,
}

/// One target evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetResult {
    pub label: String,
    pub bound: Bound,
    pub unit: String,
    /// The two values, or why one of them has none.
    pub measured: Result<Measured, String>,
}

impl Target {
    /// The target evaluated in `scope` (the step's, after its formulas).
    pub fn evaluate(&self, scope: &StepScope) -> TargetResult {
        let measured = scope.evaluate(&self.expr).and_then(|value| {
            let limit = scope.evaluate(&self.limit)?;
            Ok(Measured { value, limit })
        });
        TargetResult {
            label: self.label.clone(),
            bound: self.bound,
            unit: self.unit.clone(),
            measured: measured.map_err(|e| e.message().to_string()),
        }
    }
}

impl TargetResult {
    /// Whether both values exist and the value meets the limit.
    pub fn met(&self) -> bool {
        self.measured
            .as_ref()
            .is_ok_and(|m| self.bound.holds(m.value, m.limit))
    }

    /// `✓` or `✗`.
    pub fn mark(&self) -> &'static str {
        if self.met() { "✓" } else { "✗" }
    }

    /// `✓ envelope at 3 s: 3.390e−3 rad ≤ 3.500e−3 rad`, or the reason
    /// there is no value: `✗ envelope at 3 s: env(t) is undefined: …`.
    pub fn summary(&self) -> String {
        let detail = match &self.measured {
            Ok(m) => format!(
                "{} {} {}",
                format::with_unit(format::typeset_number(m.value), &self.unit),
                self.bound.relation(self.met()),
                format::with_unit(format::typeset_number(m.limit), &self.unit)
            ),
            Err(reason) => reason.clone(),
        };
        format!("{} {}: {detail}", self.mark(), self.label)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::Setting;
    use crate::physics::Params;

    fn target(expr: &str, bound: Bound, limit: &str) -> Target {
        Target {
            label: "envelope at 0.5 s".to_string(),
            expr: Expr::parse(expr).unwrap(),
            bound,
            limit: Expr::parse(limit).unwrap(),
            unit: "m".to_string(),
        }
    }

    #[test]
    fn met_and_missed_targets_show_both_values_and_the_relation() {
        let setting = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&setting);
        let env = scope.evaluate_str("env(0.5)").unwrap();
        let met = target("env(0.5)", Bound::AtMost, "0.2").evaluate(&scope);
        assert!(met.met());
        assert_eq!(
            met.summary(),
            format!(
                "✓ envelope at 0.5 s: {} m ≤ 0.200 m",
                format::typeset_number(env)
            )
        );
        let missed = target("env(0.5)", Bound::AtLeast, "0.2").evaluate(&scope);
        assert!(!missed.met());
        assert!(
            missed.summary().starts_with("✗ envelope at 0.5 s: ")
                && missed.summary().contains(" m < 0.200 m")
        );
    }

    #[test]
    fn a_limit_met_to_rounding_counts_and_a_missing_value_does_not() {
        assert!(Bound::AtMost.holds(0.0035 * (1.0 + 1e-12), 0.0035));
        assert!(!Bound::AtMost.holds(0.0035 * (1.0 + 1e-6), 0.0035));
        assert!(Bound::AtLeast.holds(0.0, 0.0));
        let overdamped = Setting::theory(&Params {
            c: 8.0,
            ..Params::REFERENCE
        })
        .unwrap();
        let result = target("env(0.5)", Bound::AtMost, "1").evaluate(&StepScope::new(&overdamped));
        assert!(!result.met());
        assert_eq!(
            result.summary(),
            "✗ envelope at 0.5 s: env(t) is undefined: the motion does not oscillate (ζ ≥ 1)"
        );
    }
}
