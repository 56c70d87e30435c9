//! The PARAMS every physics subcommand takes: --m --c --k --x0 --v0.

use clap::{Arg, Args};

use super::CliError;
use crate::expr::{self, Scope};
use crate::inputs::ParamTexts;
use crate::physics::Params;

/// m, c, k, x0, v0: each a number or an expression, which may use the others
/// (e.g. --c "2*sqrt(k*m)").
#[derive(Debug, Clone, Default, Args)]
pub struct ParamArgs {
    /// Mass m in kg [default: 0.1]
    #[arg(long, value_name = "EXPR", allow_hyphen_values = true)]
    pub m: Option<String>,
    /// Damping coefficient c in N·s/m; negative damping is allowed [default: 0.5]
    #[arg(long, value_name = "EXPR", allow_hyphen_values = true)]
    pub c: Option<String>,
    /// Stiffness k in N/m [default: 40]
    #[arg(long, value_name = "EXPR", allow_hyphen_values = true)]
    pub k: Option<String>,
    /// Initial displacement x0 in m [default: 0.1]
    #[arg(long, value_name = "EXPR", allow_hyphen_values = true)]
    pub x0: Option<String>,
    /// Initial velocity v0 in m/s [default: 10]
    #[arg(long, value_name = "EXPR", allow_hyphen_values = true)]
    pub v0: Option<String>,
}

impl ParamArgs {
    /// The texts given, the defaults for the rest.
    pub fn texts(&self) -> ParamTexts {
        self.over(&ParamTexts::default())
    }

    /// `base` with the texts given replacing its own.
    pub fn over(&self, base: &ParamTexts) -> ParamTexts {
        let mut texts = base.clone();
        for (name, text) in self.given() {
            texts.set(name, text);
        }
        texts
    }

    /// `texts` of a lesson's parameters `names` with the options given
    /// replacing theirs; an option for a parameter the lesson does not have
    /// is an error naming it.
    pub fn given_over(&self, names: &[&str], texts: &[String]) -> Result<Vec<String>, CliError> {
        let mut texts = texts.to_vec();
        for (name, text) in self.given() {
            let Some(index) = names.iter().position(|&n| n == name) else {
                return Err(CliError::option(
                    name,
                    format!(
                        "this lesson has no parameter {name}; its parameters are {} (use --set NAME=EXPR)",
                        names.join(", ")
                    ),
                ));
            };
            texts[index] = text.to_string();
        }
        Ok(texts)
    }

    /// Whether `--name` was given.
    pub fn is_given(&self, name: &str) -> bool {
        self.given().iter().any(|(given, _)| *given == name)
    }

    /// The options given, by name.
    fn given(&self) -> Vec<(&'static str, &str)> {
        let texts = [&self.m, &self.c, &self.k, &self.x0, &self.v0];
        Params::NAMES
            .into_iter()
            .zip(texts)
            .filter_map(|(name, text)| text.as_deref().map(|t| (name, t)))
            .collect()
    }

    /// The validated parameters, or an error naming the option at fault.
    pub fn resolve(&self) -> Result<Params, CliError> {
        let texts = self.texts();
        for name in Params::NAMES {
            if let Some(text) = texts.get(name).filter(|text| underflows(text)) {
                return Err(CliError::option(
                    name,
                    format!(
                        "{name} = {} underflows to 0: no number closer to 0 than about 4.9e-324 can be represented",
                        text.trim()
                    ),
                ));
            }
        }
        Ok(texts.resolve()?)
    }
}

/// `arg` with the "[default: …]" of a parameter's help reading "[default:
/// the lesson's value]", for a command that starts from a lesson's values
/// (`zeta render`); other arguments unchanged.
pub fn lesson_default(arg: Arg) -> Arg {
    if !Params::NAMES.contains(&arg.get_id().as_str()) {
        return arg;
    }
    let help = arg.get_help().map(ToString::to_string).unwrap_or_default();
    match help.split_once(" [default: ") {
        Some((meaning, _)) => {
            let help = format!("{meaning} [default: the lesson's value]");
            arg.help(help)
        }
        None => arg,
    }
}

/// Whether `text` is a number literal that is not zero but rounds to 0,
/// such as `1e-400`.
fn underflows(text: &str) -> bool {
    let text = text.trim();
    let mantissa = text.split(['e', 'E']).next().unwrap_or("");
    let nonzero = mantissa.chars().any(|c| ('1'..='9').contains(&c));
    nonzero && text.parse::<f64>() == Ok(0.0)
}

/// The names m, c, k, x0, v0 with their values, for expressions such as --t-end.
pub fn scope(params: &Params) -> impl Scope {
    params.named()
}

/// A positive, finite time given as a number or an expression over the
/// names of `scope` (e.g. --t-end "20*pi*sqrt(m/k)").
pub fn positive_time(option: &str, text: &str, scope: &dyn Scope) -> Result<f64, CliError> {
    let value = expr::eval_str(text, scope).map_err(|error| CliError::option(option, error))?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(CliError::option(
            option,
            format!("must be a time greater than 0 s, got {value}"),
        ))
    }
}

/// `--set NAME=EXPR`, repeatable: values for any parameter of a lesson,
/// including a model's own (`--set l=0.6`, `--set c=c_design` is not
/// possible: only the lesson's parameters are in scope).
#[derive(Debug, Clone, Default, Args)]
pub struct SetArgs {
    /// Set a parameter of the lesson: NAME=EXPR (repeatable), e.g. --set l=0.6
    #[arg(long = "set", value_name = "NAME=EXPR", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

impl SetArgs {
    /// Refuses a `--set NAME=…` whose NAME is also given as `--NAME`: one
    /// parameter given twice, as `--c 1 --c 2` is.
    pub fn check_not_in(&self, params: &ParamArgs) -> Result<(), CliError> {
        let twice = self.set.iter().find_map(|assignment| {
            let name = assignment.split_once('=')?.0.trim();
            params.is_given(name).then_some(name)
        });
        match twice {
            Some(name) => Err(CliError::option(
                "set",
                format!("{name} is also given as --{name}; give each parameter once"),
            )),
            None => Ok(()),
        }
    }

    /// `texts` (one per name of `names`) with the `--set` values replacing
    /// theirs. A name set twice is refused, as clap refuses `--c 1 --c 2`.
    pub fn over(&self, names: &[&str], texts: &[String]) -> Result<Vec<String>, CliError> {
        let mut texts = texts.to_vec();
        let mut given: Vec<(&str, &str)> = Vec::new();
        for assignment in &self.set {
            let Some((name, text)) = assignment.split_once('=') else {
                return Err(CliError::option(
                    "set",
                    format!("expected NAME=EXPR, got '{assignment}'"),
                ));
            };
            let name = name.trim();
            let Some(index) = names.iter().position(|&n| n == name) else {
                return Err(CliError::option(
                    "set",
                    format!(
                        "no parameter '{name}' here; the parameters are {}",
                        names.join(", ")
                    ),
                ));
            };
            if let Some((_, first)) = given.iter().find(|(n, _)| *n == name) {
                return Err(CliError::option(
                    "set",
                    format!(
                        "{name} is set twice ({}, then {}); set each parameter once",
                        first.trim(),
                        assignment.trim()
                    ),
                ));
            }
            given.push((name, assignment));
            texts[index] = text.trim().to_string();
        }
        Ok(texts)
    }
}
