//! Presets: named parameter sets the student can switch to, each value a
//! number or an expression (`c = "2*sqrt(k*m)"`, `c = "c_design"`); the
//! parameters a preset leaves out keep their current values.

use crate::expr::{self, Expr};
use crate::format::number_text;

use super::parameters::Inputs;
use super::scope::Lookup;
use super::setting::{Setting, SettingError};
use super::step_scope::StepScope;

/// A named parameter set, e.g. `c = 4`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Preset {
    pub name: String,
    values: Vec<(String, String)>,
}

impl Preset {
    /// The preset `name` setting each named parameter to its text.
    pub fn new(name: impl Into<String>, values: Vec<(String, String)>) -> Preset {
        Preset {
            name: name.into(),
            values,
        }
    }

    /// The parameters it sets, with their texts, in the order written.
    pub fn values(&self) -> &[(String, String)] {
        &self.values
    }

    /// The names its values use besides the parameters it sets (a goal
    /// such as `c_design`, `c_cr`, another parameter), in order.
    pub fn uses(&self) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for (_, text) in &self.values {
            let Ok(expr) = Expr::parse(text) else {
                continue;
            };
            for name in expr.variables() {
                let set_here = self.values.iter().any(|(n, _)| *n == name);
                if !set_here && !names.contains(&name) {
                    names.push(name);
                }
            }
        }
        names
    }

    /// `current` with the preset applied: each value is evaluated over the
    /// others it sets and every name of `current` (a name it sets means its
    /// new value, so `k = "2*k"` is circular; any other name, such as
    /// `c_cr` or a goal, has its current value); the parameters it does not
    /// set keep their current values. The error names the parameter at fault.
    pub fn apply(&self, inputs: &Inputs, current: &Setting) -> Result<Setting, SettingError> {
        let texts = self.texts(current)?;
        inputs.resolve_after(&texts, Some(current))
    }

    /// Like [`Preset::apply`], without solving the lesson's goals there
    /// ([`Inputs::resolve_without_goals`]).
    pub fn apply_without_goals(
        &self,
        inputs: &Inputs,
        current: &Setting,
    ) -> Result<Setting, SettingError> {
        inputs.resolve_without_goals(&self.texts(current)?)
    }

    /// The texts of every parameter with the preset applied to `current`.
    fn texts(&self, current: &Setting) -> Result<Vec<String>, SettingError> {
        self.check_defined(current)?;
        let resolved = expr::resolve(&self.values, &StepScope::new(current))
            .map_err(SettingError::Expression)?;
        let texts: Vec<String> = current
            .values()
            .iter()
            .map(|(name, value)| {
                let new = resolved.iter().find(|(n, _)| n == name).map(|&(_, v)| v);
                number_text(new.unwrap_or(*value))
            })
            .collect();
        Ok(texts)
    }

    /// An error for the first value that uses a name of `current` that has
    /// no value there (a goal without a solution, ωd when nothing oscillates).
    fn check_defined(&self, current: &Setting) -> Result<(), SettingError> {
        for (parameter, text) in &self.values {
            let Ok(expr) = Expr::parse(text) else {
                continue; // resolving reports it
            };
            for name in expr.variables() {
                if self.values.iter().any(|(n, _)| *n == name) {
                    continue;
                }
                if let Some(Lookup::Undefined(message)) = current.lookup(&name) {
                    return Err(SettingError::Undefined {
                        name: parameter.clone(),
                        message,
                    });
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Params;

    fn theory() -> Inputs {
        Inputs::theory(["0.1", "0.5", "40", "0.1", "10"].map(String::from))
    }

    fn preset(values: &[(&str, &str)]) -> Preset {
        let values = values
            .iter()
            .map(|&(name, text)| (name.to_string(), text.to_string()))
            .collect();
        Preset::new("p", values)
    }

    fn current(params: Params) -> Setting {
        Setting::theory(&params).unwrap()
    }

    #[test]
    fn presets_change_only_what_they_set_and_may_refer_to_the_rest() {
        let critical = preset(&[("c", "2*sqrt(k*m)")]);
        let now = current(Params {
            k: 100.0,
            ..Params::REFERENCE
        });
        let applied = critical.apply(&theory(), &now).unwrap();
        assert_eq!(applied.params().c, 2.0 * 10.0_f64.sqrt());
        assert_eq!(
            Params {
                c: now.params().c,
                ..*applied.params()
            },
            *now.params()
        );
    }

    #[test]
    fn tiny_current_values_are_no_obstacle() {
        let now = current(Params {
            x0: 5e-324,
            ..Params::REFERENCE
        });
        let applied = preset(&[("v0", "x0*1e300")])
            .apply(&theory(), &now)
            .unwrap();
        assert_eq!(applied.params().x0, 5e-324);
    }

    #[test]
    fn values_may_use_every_name_of_the_current_setting() {
        let now = current(Params {
            c: 8.0,
            ..Params::REFERENCE
        });
        let critical = preset(&[("c", "c_cr")]).apply(&theory(), &now).unwrap();
        assert_eq!(critical.params().c, 4.0);
        let undefined = preset(&[("c", "omega_d")])
            .apply(&theory(), &now)
            .unwrap_err();
        assert_eq!(
            undefined.to_string(),
            "c: ωd is undefined: the motion does not oscillate (ζ ≥ 1)"
        );
        assert_eq!(undefined.name(), "c");
    }

    #[test]
    fn errors_name_the_parameter() {
        let now = current(Params::REFERENCE);
        let bad = preset(&[("k", "0")]).apply(&theory(), &now).unwrap_err();
        assert_eq!(bad.name(), "k");
        let circular = preset(&[("c", "k"), ("k", "c")]).apply(&theory(), &now);
        assert!(circular.is_err());
    }
}
