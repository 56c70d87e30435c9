//! Parameter values a lesson sets: its starting parameters and its presets,
//! each value a number or an expression over m, c, k, x0, v0
//! (`c = "2*sqrt(k*m)"`); the values it leaves out keep theirs.

use crate::expr;
use crate::inputs::InputError;
use crate::physics::Params;

/// Some of m, c, k, x0, v0, as expression texts.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ParamValues {
    values: Vec<(&'static str, String)>,
}

impl ParamValues {
    /// The values; `name` is one of m, c, k, x0, v0.
    pub fn new(values: Vec<(&'static str, String)>) -> ParamValues {
        ParamValues { values }
    }

    /// The values set, with their names.
    pub fn values(&self) -> &[(&'static str, String)] {
        &self.values
    }

    /// `base` with these values applied; an expression sees the other
    /// values set here and the rest of `base`. Names the parameter at fault.
    pub fn apply(&self, base: &Params) -> Result<Params, InputError> {
        let resolved =
            expr::resolve(&self.values, &base.named()).map_err(InputError::Expression)?;
        let mut params = *base;
        for (name, value) in resolved {
            match name.as_str() {
                "m" => params.m = value,
                "c" => params.c = value,
                "k" => params.k = value,
                "x0" => params.x0 = value,
                "v0" => params.v0 = value,
                _ => {}
            }
        }
        params.validate().map_err(InputError::Physics)?;
        Ok(params)
    }
}

/// A named parameter set the student can switch to, e.g. `c = 4`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Preset {
    pub name: String,
    pub values: ParamValues,
}

impl Preset {
    /// The current parameters with the preset applied.
    pub fn apply(&self, current: &Params) -> Result<Params, InputError> {
        self.values.apply(current)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_change_only_what_they_set_and_may_refer_to_the_rest() {
        let critical = Preset {
            name: "critical".to_string(),
            values: ParamValues::new(vec![("c", "2*sqrt(k*m)".to_string())]),
        };
        let current = Params {
            k: 100.0,
            ..Params::REFERENCE
        };
        let applied = critical.apply(&current).unwrap();
        assert_eq!(applied.c, 2.0 * 10.0_f64.sqrt());
        assert_eq!(
            Params {
                c: current.c,
                ..applied
            },
            current
        );
    }

    #[test]
    fn tiny_current_values_are_no_obstacle() {
        let current = Params {
            c: 5e-324,
            ..Params::REFERENCE
        };
        let preset = ParamValues::new(vec![("x0", "c*1e300".to_string())]);
        assert_eq!(preset.apply(&current).unwrap().c, 5e-324);
    }

    #[test]
    fn errors_name_the_parameter() {
        let bad = ParamValues::new(vec![("k", "0".to_string())]);
        assert_eq!(bad.apply(&Params::REFERENCE).unwrap_err().name(), "k");
        let circular = ParamValues::new(vec![("c", "k".to_string()), ("k", "c".to_string())]);
        assert!(circular.apply(&Params::REFERENCE).is_err());
    }
}
