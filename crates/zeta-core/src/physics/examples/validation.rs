//! The checks both example models apply to their parameters, and the error
//! that names the parameter at fault.

use std::fmt;

use crate::physics::{ParamError, Params};

/// Why a set of example parameters describes no model.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter breaks its rule: `m must be greater than 0 kg, got -1`.
    Parameter {
        name: &'static str,
        value: f64,
        requirement: &'static str,
    },
    /// Each parameter is valid but the equivalent single-degree-of-freedom
    /// system leaves the range zeta computes with ([`Params::validate`]);
    /// `name` is the model parameter that feeds the quantity at fault.
    Equivalent {
        name: &'static str,
        error: ParamError,
    },
}

impl ModelError {
    /// The parameter at fault, as the model names it (`m`, `theta0`, `k1`, …).
    pub fn name(&self) -> &'static str {
        match self {
            ModelError::Parameter { name, .. } | ModelError::Equivalent { name, .. } => name,
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parameter {
                name,
                value,
                requirement,
            } => write!(f, "{name} must be {requirement}, got {value}"),
            ModelError::Equivalent { error, .. } => write!(
                f,
                "the equivalent single-degree-of-freedom system is out of range: {error}"
            ),
        }
    }
}

impl std::error::Error for ModelError {}

/// What a parameter must satisfy besides being finite and at most
/// [`Params::LIMIT`] in magnitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Rule {
    /// Any value.
    Any,
    /// `value ≥ 0`; the text names the unit, e.g. "at least 0 N/m".
    NonNegative(&'static str),
    /// `value > 0`; the text names the unit, e.g. "greater than 0 kg".
    Positive(&'static str),
}

/// Checks `(name, value, rule)` in order and names the first offender.
pub(crate) fn check(parameters: &[(&'static str, f64, Rule)]) -> Result<(), ModelError> {
    for &(name, value, rule) in parameters {
        let broken = |requirement| {
            Err(ModelError::Parameter {
                name,
                value,
                requirement,
            })
        };
        if !value.is_finite() {
            return broken("a finite number");
        }
        if value.abs() > Params::LIMIT {
            return broken("at most 1e50 in magnitude");
        }
        match rule {
            Rule::Positive(requirement) if value <= 0.0 => return broken(requirement),
            Rule::NonNegative(requirement) if value < 0.0 => return broken(requirement),
            _ => {}
        }
    }
    Ok(())
}

/// Validates an equivalent system, naming the model parameter behind each of
/// its quantities: `names` maps m, c, k, x0, v0 (in that order) to the model.
pub(crate) fn check_equivalent(
    params: &Params,
    names: [&'static str; 5],
) -> Result<(), ModelError> {
    params.validate().map_err(|error| {
        let index = Params::NAMES
            .iter()
            .position(|&n| n == error.name())
            .unwrap_or(0);
        ModelError::Equivalent {
            name: names[index],
            error,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_first_offender_and_its_rule() {
        let error = check(&[
            ("m", 2.0, Rule::Positive("greater than 0 kg")),
            ("k", -1.0, Rule::NonNegative("at least 0 N/m")),
            ("c", f64::NAN, Rule::Any),
        ])
        .unwrap_err();
        assert_eq!(error.name(), "k");
        assert_eq!(error.to_string(), "k must be at least 0 N/m, got -1");
        let error = check(&[("theta0", f64::INFINITY, Rule::Any)]).unwrap_err();
        assert_eq!(error.to_string(), "theta0 must be a finite number, got inf");
        let error = check(&[("c", -1e51, Rule::Any)]).unwrap_err();
        assert!(error.to_string().contains("at most 1e50"), "{error}");
        assert_eq!(
            check(&[("m", 0.0, Rule::NonNegative("at least 0"))]),
            Ok(())
        );
    }

    #[test]
    fn an_equivalent_system_out_of_range_names_the_model_parameter() {
        let params = Params {
            m: 1e-60,
            ..Params::REFERENCE
        };
        let error = check_equivalent(&params, ["m", "c1", "k1", "y0", "v0"]).unwrap_err();
        assert_eq!(error.name(), "m");
        assert!(error.to_string().contains("equivalent"), "{error}");
        let params = Params {
            k: 1e51,
            ..Params::REFERENCE
        };
        let error = check_equivalent(&params, ["m", "c1", "k1", "y0", "v0"]).unwrap_err();
        assert_eq!(error.name(), "k1");
    }
}
