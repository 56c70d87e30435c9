//! The five inputs m, c, k, x0, v0 as the student types them (numbers or
//! expressions that may refer to each other) → validated [`Params`].

use std::fmt;

use crate::expr::{self, DefinitionError};
use crate::format::number_text;
use crate::physics::{ParamError, Params};

/// The unit of each parameter, in the order of [`Params::NAMES`].
pub const UNITS: [&str; 5] = ["kg", "N·s/m", "N/m", "m", "m/s"];

/// The texts of m, c, k, x0 and v0, e.g. `c = "2*sqrt(k*m)"`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParamTexts {
    pub texts: [String; 5],
}

impl ParamTexts {
    /// The texts of `params`, in Rust's shortest round-trip form (in
    /// exponent form when that is shorter, e.g. `1e-7`).
    pub fn from_params(params: &Params) -> ParamTexts {
        ParamTexts {
            texts: params.named().map(|(_, value)| number_text(value)),
        }
    }

    /// The text of parameter `name` (one of [`Params::NAMES`]).
    pub fn get(&self, name: &str) -> Option<&str> {
        let index = Params::NAMES.iter().position(|&n| n == name)?;
        Some(&self.texts[index])
    }

    /// Replaces the text of parameter `name`; `false` if there is no such parameter.
    pub fn set(&mut self, name: &str, text: impl Into<String>) -> bool {
        match Params::NAMES.iter().position(|&n| n == name) {
            Some(index) => {
                self.texts[index] = text.into();
                true
            }
            None => false,
        }
    }

    /// Evaluates the texts in dependency order and validates the result.
    pub fn resolve(&self) -> Result<Params, InputError> {
        let definitions: Vec<(&str, &str)> = Params::NAMES
            .iter()
            .zip(&self.texts)
            .map(|(&name, text)| (name, text.as_str()))
            .collect();
        let values = expr::resolve(&definitions, &()).map_err(InputError::Expression)?;
        let params = Params::from_array(std::array::from_fn(|i| values[i].1));
        params.validate().map_err(InputError::Physics)?;
        Ok(params)
    }
}

impl Default for ParamTexts {
    fn default() -> Self {
        ParamTexts::from_params(&Params::REFERENCE)
    }
}

/// Why the inputs give no system; names the parameter at fault.
#[derive(Debug, Clone, PartialEq)]
pub enum InputError {
    /// A text does not parse or evaluate, or the texts refer to each other in a circle.
    Expression(DefinitionError),
    /// The values describe no spring-mass system (m ≤ 0, k ≤ 0, …).
    Physics(ParamError),
}

impl InputError {
    /// The parameter at fault.
    pub fn name(&self) -> &str {
        match self {
            InputError::Expression(error) => error.name(),
            InputError::Physics(error) => error.name(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputError::Expression(error) => write!(f, "{error}"),
            InputError::Physics(error) => write!(f, "{error}"),
        }
    }
}

impl std::error::Error for InputError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_reference_system() {
        assert_eq!(ParamTexts::default().resolve(), Ok(Params::REFERENCE));
    }

    #[test]
    fn texts_may_refer_to_each_other() {
        let mut texts = ParamTexts::default();
        assert!(texts.set("c", "2*sqrt(k*m)"));
        assert_eq!(texts.resolve().unwrap().c, 4.0);
    }

    #[test]
    fn errors_name_the_parameter() {
        let mut texts = ParamTexts::default();
        texts.set("k", "0");
        let error = texts.resolve().unwrap_err();
        assert_eq!(error.name(), "k");
        texts.set("k", "40");
        texts.set("c", "kk*2");
        let error = texts.resolve().unwrap_err();
        assert_eq!(error.name(), "c");
        assert!(error.to_string().contains("unknown name 'kk'"), "{error}");
        assert!(!texts.set("q", "1"));
    }
}
