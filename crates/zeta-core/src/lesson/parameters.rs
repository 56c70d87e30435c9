//! The parameters a lesson's student edits and what they resolve to.
//!
//! A theory lesson's parameters are m, c, k, x0, v0 themselves. An example
//! lesson's are its model's (for the pendulum m, l, k, g, c, θ0, θ̇0), mapped
//! to the equivalent single-degree-of-freedom system by expressions
//! (m_eq = m·l², …), with design goals solved at every setting.
//!
//! ```
//! use zeta_core::lesson::Inputs;
//!
//! let inputs = Inputs::theory(["0.1", "2*sqrt(k*m)", "40", "0.1", "10"].map(String::from));
//! let setting = inputs.resolve(&inputs.start_texts()).unwrap();
//! assert_eq!(setting.params().c, 4.0);
//! let error = inputs.resolve(&["0.1", "0.5", "0", "0.1", "10"].map(String::from)).unwrap_err();
//! assert_eq!(error.name(), "k");
//! ```

use std::sync::Arc;

use crate::expr::{self, Expr};
use crate::format;
use crate::inputs::ParamTexts;
use crate::physics::examples::Example;
use crate::physics::{ParamError, Params};

use super::goal::Goal;
use super::measured::{MeasuredRecord, NOISE};
use super::schema::PlotKind;
use super::scope::{EQUIVALENT, VARIABLES};
use super::setting::{Setting, SettingError};
use super::simulation;
use super::solved::{Goals, Solved, Solver};

/// One parameter as the panel shows it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParameterSpec {
    /// As written in expressions, e.g. `theta0`.
    pub name: String,
    /// E.g. `kg`; empty for a pure number.
    pub unit: String,
    /// What it is, e.g. `mass of the bob`.
    pub meaning: String,
    /// The starting text: a number or an expression over the other parameters.
    pub start: String,
}

/// The equivalent system's m, c, k, x0, v0 as expressions over a model's
/// parameters (m_eq = m·l², …), with their units where the lesson gives them.
#[derive(Debug, Clone, PartialEq)]
pub struct Equivalent {
    exprs: [Expr; 5],
    units: [Option<String>; 5],
}

impl Equivalent {
    /// The expressions for m_eq, c_eq, k_eq, x0_eq, v0_eq, in that order
    /// (their units unknown).
    pub fn new(exprs: [Expr; 5]) -> Equivalent {
        Equivalent {
            exprs,
            units: Default::default(),
        }
    }

    /// The same mapping with the units of m_eq … v0_eq, in that order.
    pub fn with_units(self, units: [Option<String>; 5]) -> Equivalent {
        Equivalent { units, ..self }
    }

    /// The expressions with the names they define (`m_eq`, …).
    pub fn exprs(&self) -> impl Iterator<Item = (&'static str, &Expr)> {
        EQUIVALENT.iter().map(|info| info.name).zip(&self.exprs)
    }

    /// The units of m_eq … v0_eq, in that order; `None` where the lesson
    /// gives none.
    pub fn units(&self) -> [Option<&str>; 5] {
        self.units.each_ref().map(Option::as_deref)
    }

    /// The equivalent system at the model's `values`, validated.
    pub fn params(&self, values: &[(String, f64)]) -> Result<Params, SettingError> {
        let mut numbers = [0.0; 5];
        for ((quantity, expr), number) in self.exprs().zip(&mut numbers) {
            *number = expr
                .eval(&values)
                .map_err(|error| SettingError::expression(quantity, &error))?;
        }
        let [m, c, k, x0, v0] = numbers;
        let params = Params { m, c, k, x0, v0 };
        params
            .validate()
            .map_err(|error| self.system_error(&error))?;
        Ok(params)
    }

    /// The error of an equivalent system that is none, in `_eq` names.
    fn system_error(&self, error: &ParamError) -> SettingError {
        let index = Params::NAMES
            .iter()
            .position(|&n| n == error.name())
            .unwrap_or(0);
        let quantity = EQUIVALENT[index].name;
        let source = self.exprs[index].source().trim();
        let message = match error {
            ParamError::NotPositive { value, .. } => format!(
                "{quantity} = {source} must be greater than 0, got {}",
                format::typeset_compact(*value)
            ),
            ParamError::NotFinite { value, .. } | ParamError::OutOfRange { value, .. } => format!(
                "{quantity} = {source} is {value:e}, outside the range zeta computes with (|value| ≤ 1e50; m and k ≥ 1e-50)"
            ),
            ParamError::TooLightlyDamped { .. } => format!("{quantity} = {source}: {error}"),
        };
        SettingError::Equivalent {
            quantity,
            message,
            position: None,
        }
    }
}

/// An example lesson's model: the mapping, its kind and its goals.
#[derive(Debug, Clone, PartialEq)]
struct ExampleModel {
    kind: Option<Example>,
    equivalent: Equivalent,
    goals: Vec<Goal>,
}

/// The parameters of a lesson and how they become the equivalent system.
#[derive(Debug, Clone, PartialEq)]
pub struct Inputs {
    parameters: Vec<ParameterSpec>,
    model: Option<Arc<ExampleModel>>,
    /// The lesson's record, whose names every setting binds.
    measured: Option<Arc<MeasuredRecord>>,
}

impl Inputs {
    /// A theory lesson's parameters m, c, k, x0, v0 with the starting texts
    /// `starts`, in that order.
    pub fn theory(starts: [String; 5]) -> Inputs {
        let parameters = Params::NAMES
            .iter()
            .zip(starts)
            .map(|(&name, start)| {
                let info = VARIABLES.iter().find(|info| info.name == name);
                ParameterSpec {
                    name: name.to_string(),
                    unit: info.map_or("", |info| info.unit).to_string(),
                    meaning: info.map_or("", |info| info.meaning).to_string(),
                    start,
                }
            })
            .collect();
        Inputs {
            parameters,
            model: None,
            measured: None,
        }
    }

    /// An example lesson's model parameters, mapping, kind and goals.
    pub fn model(
        parameters: Vec<ParameterSpec>,
        equivalent: Equivalent,
        kind: Option<Example>,
        goals: Vec<Goal>,
    ) -> Inputs {
        Inputs {
            parameters,
            model: Some(Arc::new(ExampleModel {
                kind,
                equivalent,
                goals,
            })),
            measured: None,
        }
    }

    /// The same inputs, with the names of the lesson's record bound in every setting.
    pub fn with_record(self, measured: Option<Arc<MeasuredRecord>>) -> Inputs {
        Inputs { measured, ..self }
    }

    /// The parameters, in the panel's order.
    pub fn parameters(&self) -> &[ParameterSpec] {
        &self.parameters
    }

    /// The parameters' names, in the panel's order.
    pub fn names(&self) -> Vec<&str> {
        self.parameters.iter().map(|p| p.name.as_str()).collect()
    }

    /// The parameter `name`.
    pub fn parameter(&self, name: &str) -> Option<&ParameterSpec> {
        self.parameters.iter().find(|p| p.name == name)
    }

    /// The same inputs starting from `texts` (one per parameter, in the
    /// panel's order; missing ones keep theirs).
    pub fn with_starts(mut self, texts: Vec<String>) -> Inputs {
        for (parameter, text) in self.parameters.iter_mut().zip(texts) {
            parameter.start = text;
        }
        self
    }

    /// The starting texts, in the panel's order.
    pub fn start_texts(&self) -> Vec<String> {
        self.parameters.iter().map(|p| p.start.clone()).collect()
    }

    /// Whether these are a model's parameters (an example lesson).
    pub fn is_model(&self) -> bool {
        self.model.is_some()
    }

    /// The mechanism the model simulates and animates, if it names one.
    pub fn kind(&self) -> Option<Example> {
        self.model.as_ref()?.kind
    }

    /// The mapping to the equivalent system (none in a theory lesson: the
    /// parameters are the system).
    pub fn equivalent(&self) -> Option<&Equivalent> {
        Some(&self.model.as_ref()?.equivalent)
    }

    /// The critical coefficient of a model's damper `c` and its unit, when
    /// the model has a parameter `c` to which the equivalent damping c_eq is
    /// proportional (c_eq = s·c): c_cr,damper = c_cr/s, the damper's c that
    /// makes ζ = 1 (the pendulum's 75.251 N·s/m, where s = (l/2)²).
    pub fn critical_damper(&self, setting: &Setting) -> Option<(f64, &str)> {
        let equivalent = self.equivalent()?;
        let damper = self.parameter("c")?;
        let c_eq = |c: f64| {
            let values: Vec<(String, f64)> = setting
                .values()
                .iter()
                .map(|(name, value)| (name.clone(), if name == "c" { c } else { *value }))
                .collect();
            equivalent.params(&values).ok().map(|p| p.c)
        };
        let scale = c_eq(1.0)?;
        let proportional = c_eq(0.0) == Some(0.0) && c_eq(2.0) == Some(2.0 * scale);
        (proportional && scale > 0.0).then(|| {
            (
                setting.physics().derived().c_cr / scale,
                damper.unit.as_str(),
            )
        })
    }

    /// The design goals, in the lesson's order.
    pub fn goals(&self) -> &[Goal] {
        self.model.as_ref().map_or(&[], |model| &model.goals)
    }

    /// The plots the student can cycle through: the theory plots
    /// ([`PlotKind::ALL`]), then [`PlotKind::MODEL`] when the model names a kind.
    pub fn plots(&self) -> Vec<PlotKind> {
        let mut plots = PlotKind::ALL.to_vec();
        if self.kind().is_some() {
            plots.extend(PlotKind::MODEL);
        }
        plots
    }

    /// The setting of `texts` (one per parameter, in the panel's order):
    /// the texts evaluated in dependency order, mapped to the equivalent
    /// system, validated, and the goals solved there. The error names the
    /// parameter at fault (or the `_eq` quantity).
    pub fn resolve(&self, texts: &[String]) -> Result<Setting, SettingError> {
        self.resolve_after(texts, None)
    }

    /// Like [`Inputs::resolve`], reusing the goals of `previous` whose
    /// solution cannot have changed: a goal's value depends only on the
    /// texts of the parameters other than its unknown, so nudging c does not
    /// solve "c such that …" again.
    pub fn resolve_after(
        &self,
        texts: &[String],
        previous: Option<&Setting>,
    ) -> Result<Setting, SettingError> {
        self.resolve_solving(texts, previous, true)
    }

    /// Like [`Inputs::resolve`], without solving the goals: their names are
    /// unknown in the setting. For checks that are known not to need them
    /// (solving a goal on the nonlinear model integrates it many times).
    pub fn resolve_without_goals(&self, texts: &[String]) -> Result<Setting, SettingError> {
        self.resolve_solving(texts, None, false)
    }

    fn resolve_solving(
        &self,
        texts: &[String],
        previous: Option<&Setting>,
        solve: bool,
    ) -> Result<Setting, SettingError> {
        if texts.len() != self.parameters.len() {
            return Err(SettingError::Count {
                expected: self.parameters.len(),
                found: texts.len(),
            });
        }
        let Some(model) = &self.model else {
            return theory_setting(texts).map(|s| s.with_record(self.measured.clone()));
        };
        let definitions: Vec<(&str, &str)> = self
            .parameters
            .iter()
            .zip(texts)
            .map(|(p, text)| (p.name.as_str(), text.as_str()))
            .collect();
        let values = expr::resolve(&definitions, &()).map_err(SettingError::Expression)?;
        let setting = model_setting(model, values)?;
        // The workbook and `zeta example` accept what `zeta simulate` does.
        if let Some(error) = model
            .kind
            .and_then(|kind| simulation::refusal(kind, |name| setting.value(name)))
        {
            return Err(SettingError::Model(error));
        }
        let solved: &[Goal] = if solve { &model.goals } else { &[] };
        let known = solved
            .iter()
            .map(|goal| previous.and_then(|p| self.unchanged(goal, texts, p)))
            .collect();
        let names = solved.iter().map(|goal| goal.name.clone()).collect();
        let solver = (!solved.is_empty()).then(|| self.solver(model, &definitions));
        let goals = Goals::lazy(names, known, solver);
        let noise = setting.value(NOISE).unwrap_or(0.0);
        if noise < 0.0 && self.measured.is_some() {
            return Err(SettingError::Undefined {
                name: NOISE.to_string(),
                message: format!("must be at least 0, got {}", format::number_text(noise)),
            });
        }
        let measured = self.measured.as_ref().map(|m| m.with_noise(noise));
        let setting = setting.with_goals(goals, texts.to_vec());
        Ok(setting.with_record(measured))
    }

    /// What solves goal `i` of `model` at the parameters' `definitions`
    /// (name, text), when it is first asked for.
    fn solver(&self, model: &Arc<ExampleModel>, definitions: &[(&str, &str)]) -> Arc<Solver> {
        let model = Arc::clone(model);
        let definitions: Vec<(String, String)> = definitions
            .iter()
            .map(|&(name, text)| (name.to_string(), text.to_string()))
            .collect();
        let units: Vec<String> = model
            .goals
            .iter()
            .map(|goal| {
                self.parameter(&goal.unknown)
                    .map_or_else(String::new, |p| p.unit.clone())
            })
            .collect();
        Arc::new(move |index: usize| {
            let goal = &model.goals[index];
            let definitions: Vec<(&str, &str)> = definitions
                .iter()
                .map(|(name, text)| (name.as_str(), text.as_str()))
                .collect();
            let at = |u| setting_at(&model, &definitions, &goal.unknown, u);
            Solved {
                name: goal.name.clone(),
                unit: goal.unit.clone(),
                description: goal.description.clone(),
                value: goal.solve(at, &units[index]),
            }
        })
    }

    /// `goal` as `previous` solved it, if every parameter but its unknown
    /// has the same text in `texts` as there (and `previous` solved it).
    fn unchanged(&self, goal: &Goal, texts: &[String], previous: &Setting) -> Option<Solved> {
        let previous_texts = previous.source_texts();
        let same = previous_texts.len() == texts.len()
            && self
                .parameters
                .iter()
                .zip(texts.iter().zip(previous_texts))
                .all(|(p, (now, before))| p.name == goal.unknown || now == before);
        if !same {
            return None;
        }
        previous.known_goal(&goal.name).cloned()
    }
}

/// A theory lesson's setting of the texts of m, c, k, x0, v0, resolved as
/// the command line's are ([`ParamTexts::resolve`]).
fn theory_setting(texts: &[String]) -> Result<Setting, SettingError> {
    let five = std::array::from_fn(|i| texts.get(i).cloned().unwrap_or_default());
    let params = ParamTexts { texts: five }.resolve()?;
    let setting = Setting::theory(&params).map_err(SettingError::Physics)?;
    Ok(setting.with_goals(Goals::none(), texts.to_vec()))
}

/// A model's setting of `values` (in the panel's order), without goals.
fn model_setting(
    model: &ExampleModel,
    values: Vec<(String, f64)>,
) -> Result<Setting, SettingError> {
    let params = model.equivalent.params(&values)?;
    Setting::model(values, &params, model.kind).map_err(|e| model.equivalent.system_error(&e))
}

/// A model's setting of `definitions` with parameter `unknown` set to `u`
/// and the others recomputed from their texts, without goals.
fn setting_at(
    model: &ExampleModel,
    definitions: &[(&str, &str)],
    unknown: &str,
    u: f64,
) -> Result<Setting, SettingError> {
    let others: Vec<(&str, &str)> = definitions
        .iter()
        .filter(|(name, _)| *name != unknown)
        .copied()
        .collect();
    let resolved = expr::resolve(&others, &[(unknown, u)]).map_err(SettingError::Expression)?;
    let values = definitions
        .iter()
        .map(|&(name, _)| {
            let value = resolved
                .iter()
                .find(|(n, _)| n == name)
                .map_or(u, |&(_, v)| v);
            (name.to_string(), value)
        })
        .collect();
    model_setting(model, values)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_theory_lesson_resolves_its_texts_as_the_command_line_does() {
        let texts = ["0.1", "2*sqrt(k*m)", "40", "x0", "10"].map(String::from);
        let inputs = Inputs::theory(texts.clone());
        let cli = ParamTexts {
            texts: texts.clone(),
        };
        let circular = inputs.resolve(&texts).unwrap_err();
        assert_eq!(circular, SettingError::from(cli.resolve().unwrap_err()));
        let mut texts = texts;
        texts[3] = "v0/100".to_string();
        let cli = ParamTexts {
            texts: texts.clone(),
        };
        let setting = inputs.resolve(&texts).unwrap();
        assert_eq!(Ok(*setting.params()), cli.resolve());
        assert_eq!(setting.source_texts(), texts.as_slice());
        texts[1] = "0.5".to_string();
        texts[2] = "-40".to_string();
        let cli = ParamTexts {
            texts: texts.clone(),
        };
        let error = inputs.resolve(&texts).unwrap_err();
        assert_eq!(error, SettingError::from(cli.resolve().unwrap_err()));
        assert_eq!(error.name(), "k");
    }
    use crate::lesson::GoalError;

    fn spec(name: &str, start: &str) -> ParameterSpec {
        ParameterSpec {
            name: name.to_string(),
            unit: String::new(),
            meaning: String::new(),
            start: start.to_string(),
        }
    }

    fn exprs(texts: [&str; 5]) -> Equivalent {
        Equivalent::new(texts.map(|text| Expr::parse(text).unwrap_or_else(|e| panic!("{e}"))))
    }

    /// A system whose damping follows its stiffness (c = 0.1·k), with the
    /// goal "k such that σ = c/(2m) = 1".
    fn proportional_damping() -> Inputs {
        let parameters = vec![
            spec("m", "1"),
            spec("k", "4"),
            spec("c", "0.1*k"),
            spec("x0", "1"),
            spec("v0", "0"),
        ];
        let goal = Goal::new("k_goal", "k", "sigma = 1", [1.0, 100.0], "N/m", "").unwrap();
        Inputs::model(
            parameters,
            exprs(["m", "c", "k", "x0", "v0"]),
            None,
            vec![goal],
        )
    }

    #[test]
    fn a_goal_recomputes_the_parameters_that_depend_on_its_unknown() {
        let inputs = proportional_damping();
        let setting = inputs.resolve(&inputs.start_texts()).unwrap();
        assert_eq!(setting.value("c"), Some(0.4));
        // σ = 0.1·k/2 = 1 at k = 20: c follows k while k is varied.
        let k = setting.goals()[0].value.clone().unwrap();
        assert!((k - 20.0).abs() <= 20.0 * 1e-12, "{k}");
        assert_eq!(inputs.plots(), PlotKind::ALL);
    }

    #[test]
    fn a_goal_whose_equation_has_no_value_in_the_bracket_says_where() {
        let parameters = vec![
            spec("m", "1"),
            spec("c", "0.5"),
            spec("k", "1"),
            spec("x0", "1"),
            spec("v0", "0"),
        ];
        let goal = Goal::new("c_slow", "c", "omega_d = 0.5", [0.1, 3.0], "N·s/m", "").unwrap();
        let inputs = Inputs::model(
            parameters,
            exprs(["m", "c", "k", "x0", "v0"]),
            None,
            vec![goal],
        );
        let setting = inputs.resolve(&inputs.start_texts()).unwrap();
        assert_eq!(
            setting.goals()[0].value,
            Err(GoalError::Failed(
                "cannot solve omega_d = 0.5 for c between 0.1 and 3: at c = 3, ωd is undefined: the motion does not oscillate (ζ ≥ 1)"
                    .to_string()
            ))
        );
    }

    #[test]
    fn equivalent_errors_name_the_quantity() {
        let inputs = Inputs::model(
            vec![spec("a", "1")],
            exprs(["a", "0", "a - 2", "0", "0"]),
            None,
            Vec::new(),
        );
        let error = inputs.resolve(&["1".to_string()]).unwrap_err();
        assert_eq!(error.name(), "k_eq");
        assert_eq!(
            error.to_string(),
            "k_eq = a - 2 must be greater than 0, got −1"
        );
        let unknown = Inputs::model(
            vec![spec("a", "1")],
            exprs(["a", "0", "b", "0", "0"]),
            None,
            Vec::new(),
        );
        let error = unknown.resolve(&["1".to_string()]).unwrap_err();
        assert_eq!(error.to_string(), "k_eq: unknown name 'b' at column 1");
    }
}
