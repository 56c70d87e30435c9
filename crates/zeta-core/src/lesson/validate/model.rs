//! An example lesson's `[model]` checked: its parameters have names of
//! their own, the mapping to the equivalent system uses only them (and
//! its optional units are one line each), and
//! each goal names a parameter, has an equation `lhs = rhs` over the
//! lesson's names and a finite bracket `[low, high]`. Whether the values
//! make a system and the goals have solutions is checked at the starting
//! parameters ([`Checker::start`]).

use std::ops::Range;

use toml::Spanned;

use crate::expr::{Expr, Token, builtin_constant, is_builtin_function, is_valid_name};
use crate::physics::Params;

use super::super::goal::{Goal, split_equation};
use super::super::parameters::{Equivalent, Inputs, ParameterSpec};
use super::super::schema;
use super::super::scope::{EQUIVALENT, FUNCTIONS, VARIABLES};
use super::super::simulation;
use super::{CheckedInputs, Checker, GoalSpans, ValueSpans};

/// The names every lesson gets from the physics layer for the equivalent
/// system, which a model parameter cannot take: all but m, c, k, x0, v0.
fn is_computed(name: &str) -> bool {
    EQUIVALENT.iter().any(|info| info.name == name)
        || VARIABLES
            .iter()
            .any(|info| info.name == name && !Params::NAMES.contains(&name))
}

/// Whether `name(t)` is one of the lesson functions every lesson has (`x`, `env`, …).
fn is_lesson_function(name: &str) -> bool {
    FUNCTIONS
        .iter()
        .any(|info| info.name.strip_suffix("(t)") == Some(name))
}

/// A name an expression uses that is not known where it is used.
struct Unknown {
    name: String,
    column: usize,
    function: bool,
}

impl Unknown {
    /// `unknown name 'gg'` or `unknown function 'envv'`.
    fn message(&self) -> String {
        let what = if self.function { "function" } else { "name" };
        format!("unknown {what} '{}'", self.name)
    }
}

/// The leftmost variable or function of `expr` that `known_var` or
/// `known_function` does not know (built-ins are always known).
fn first_unknown(
    expr: &Expr,
    known_var: impl Fn(&str) -> bool,
    known_function: impl Fn(&str) -> bool,
) -> Option<Unknown> {
    expr.rpn()
        .iter()
        .enumerate()
        .filter_map(|(index, token)| {
            let unknown = match token {
                Token::Var(name) => builtin_constant(name).is_none() && !known_var(name),
                Token::Func(name, _) => !is_builtin_function(name) && !known_function(name),
                _ => false,
            };
            let (name, function) = match token {
                Token::Var(name) => (name, false),
                Token::Func(name, _) => (name, true),
                _ => return None,
            };
            unknown.then(|| Unknown {
                name: name.clone(),
                column: expr.span(index).map_or(0, |s| s.start),
                function,
            })
        })
        .min_by_key(|unknown| unknown.column)
}

impl Checker<'_> {
    /// The inputs of an example lesson, or `None` after reporting why not.
    pub(super) fn model(&mut self, spanned: &Spanned<schema::ModelTable>) -> Option<CheckedInputs> {
        let model = spanned.get_ref();
        let header = spanned.span().start;
        let problems_before = self.problems.len();
        if model.params.is_empty() {
            self.at(
                header,
                "the model needs at least one parameter: add a [[model.params]] table",
            );
        }
        let mut parameters: Vec<ParameterSpec> = Vec::new();
        let mut named = Vec::new();
        for param in &model.params {
            let name = param.name.get_ref();
            if let Some(problem) = self.name_problem(name, "a parameter") {
                self.at(param.name.span().start, problem);
            } else if parameters.iter().any(|p| &p.name == name) {
                self.at(
                    param.name.span().start,
                    format!("parameter '{name}' is declared twice"),
                );
            }
            parameters.push(ParameterSpec {
                name: name.clone(),
                unit: param.unit.clone(),
                meaning: param.meaning.clone(),
                start: self.value_text(&param.value, name),
            });
            named.push((name.clone(), param.value.span()));
        }
        let names: Vec<&str> = parameters.iter().map(|p| p.name.as_str()).collect();
        let equivalent = self.equivalent(&model.equivalent, &names, &mut named);
        let mut goals = Vec::new();
        let mut goal_spans = Vec::new();
        for goal in &model.goals {
            if let Some(compiled) = self.goal(goal, &names, &goals, model) {
                goal_spans.push(GoalSpans {
                    equation: goal.get_ref().equation.span(),
                    bracket: goal.get_ref().bracket.span(),
                });
                goals.push(compiled);
            }
        }
        if self.problems.len() > problems_before {
            return None;
        }
        let kind = model.kind.as_ref().map(|kind| *kind.get_ref());
        Some(CheckedInputs {
            inputs: Inputs::model(parameters, equivalent?, kind, goals),
            values: ValueSpans {
                named,
                fallback: header,
            },
            goals: goal_spans,
        })
    }

    /// Why `name` cannot name `what` (a parameter, a goal), if it cannot.
    fn name_problem(&self, name: &str, what: &str) -> Option<String> {
        if !is_valid_name(name) {
            Some(format!(
                "'{name}' is not a valid name (use letters, digits and _, not starting with a digit)"
            ))
        } else if builtin_constant(name).is_some() {
            Some(format!(
                "'{name}' is a built-in constant and cannot be {what}"
            ))
        } else if is_computed(name) {
            Some(format!(
                "'{name}' is a name zeta computes for the equivalent system and cannot be {what}"
            ))
        } else {
            None
        }
    }

    /// The mapping, each expression over the model's `names` only; adds
    /// the expressions' spans to `named` (as m_eq, …).
    fn equivalent(
        &mut self,
        equivalent: &schema::EquivalentTable,
        names: &[&str],
        named: &mut Vec<(String, Range<usize>)>,
    ) -> Option<Equivalent> {
        let mut exprs = Vec::new();
        for (info, value) in EQUIVALENT.iter().zip(equivalent.quantities()) {
            let quantity = info.name;
            named.push((quantity.to_string(), value.span()));
            let text = self.value_text(value, quantity);
            let expr = match Expr::parse(&text) {
                Ok(expr) => expr,
                Err(e) => {
                    let message = format!("{quantity}: {}", e.kind());
                    self.in_string(&value.span(), e.position(), message);
                    continue;
                }
            };
            if let Some(unknown) = first_unknown(&expr, |n| names.contains(&n), |_| false) {
                self.in_string(
                    &value.span(),
                    Some(unknown.column),
                    format!(
                        "{quantity}: {}: the mapping may use only the model's parameters ({})",
                        unknown.message(),
                        names.join(", ")
                    ),
                );
                continue;
            }
            exprs.push(expr);
        }
        let units = self.equivalent_units(&equivalent.units);
        let exprs: [Expr; 5] = exprs.try_into().ok()?;
        Some(Equivalent::new(exprs).with_units(units))
    }

    /// The units of m_eq … v0_eq given; each must be one line, not blank.
    fn equivalent_units(&mut self, units: &schema::EquivalentUnits) -> [Option<String>; 5] {
        let mut checked: [Option<String>; 5] = Default::default();
        for ((info, unit), slot) in EQUIVALENT.iter().zip(units.quantities()).zip(&mut checked) {
            let Some(unit) = unit else { continue };
            let text = unit.get_ref();
            if text.trim().is_empty() || text.chars().any(char::is_control) {
                self.at(
                    unit.span().start,
                    format!(
                        "the unit of {} must be one line of text, e.g. \"kg·m²\" (leave it out if it is not known)",
                        info.name
                    ),
                );
                continue;
            }
            *slot = Some(text.trim().to_string());
        }
        checked
    }

    /// One goal; `earlier` are the goals before it.
    fn goal(
        &mut self,
        spanned: &Spanned<schema::Goal>,
        names: &[&str],
        earlier: &[Goal],
        model: &schema::ModelTable,
    ) -> Option<Goal> {
        let goal = spanned.get_ref();
        let name = goal.name.get_ref();
        let mut valid = true;
        let mut problem = |checker: &mut Self, span: &Range<usize>, message: String| {
            valid = false;
            checker.at(span.start, message);
        };
        if let Some(message) = self.name_problem(name, "a goal") {
            problem(self, &goal.name.span(), message);
        } else if names.contains(&name.as_str()) {
            problem(
                self,
                &goal.name.span(),
                format!("'{name}' is a parameter of the model: a goal needs a name of its own"),
            );
        } else if earlier.iter().any(|g| &g.name == name) {
            problem(
                self,
                &goal.name.span(),
                format!("goal '{name}' is declared twice"),
            );
        }
        let unknown = goal.unknown.get_ref();
        if !names.contains(&unknown.as_str()) {
            problem(
                self,
                &goal.unknown.span(),
                format!(
                    "the unknown '{unknown}' is not a parameter of the model ({})",
                    names.join(", ")
                ),
            );
        }
        let bracket = match goal.bracket.get_ref().as_slice() {
            &[low, high] if !(low.is_finite() && high.is_finite()) => {
                problem(
                    self,
                    &goal.bracket.span(),
                    format!("the bracket's ends must be finite numbers, got [{low}, {high}]"),
                );
                None
            }
            &[low, high] if low >= high => {
                problem(
                    self,
                    &goal.bracket.span(),
                    format!("the bracket must be [low, high] with low < high, got [{low}, {high}]"),
                );
                None
            }
            &[low, high] => Some([low, high]),
            ends => {
                problem(
                    self,
                    &goal.bracket.span(),
                    format!(
                        "the bracket needs two numbers [low, high], got {}",
                        ends.len()
                    ),
                );
                None
            }
        };
        let equation = &goal.equation;
        let (lhs, rhs, rhs_offset) = match split_equation(equation.get_ref()) {
            Ok(sides) => sides,
            Err(error) => {
                self.in_string(&equation.span(), error.position(), error.message());
                return None;
            }
        };
        let is_goal = |n: &str| model.goals.iter().any(|g| g.get_ref().name.get_ref() == n);
        let known = |n: &str| {
            names.contains(&n)
                || EQUIVALENT
                    .iter()
                    .chain(VARIABLES)
                    .any(|info| info.name == n)
        };
        let kind = model.kind.as_ref().map(|kind| *kind.get_ref());
        let known_function = |n: &str| {
            is_lesson_function(n) || simulation::kind_of(n).is_some_and(|owner| Some(owner) == kind)
        };
        for (side, offset) in [(&lhs, 0), (&rhs, rhs_offset)] {
            if let Some(unknown) = first_unknown(side, known, known_function) {
                let elsewhere = unknown
                    .function
                    .then(|| simulation::elsewhere(&unknown.name, kind))
                    .flatten();
                let message = if !unknown.function && is_goal(&unknown.name) {
                    format!(
                        "'{}' is a goal: an equation cannot use the goals",
                        unknown.name
                    )
                } else {
                    elsewhere.unwrap_or_else(|| unknown.message())
                };
                self.in_string(&equation.span(), Some(offset + unknown.column), message);
                valid = false;
            }
        }
        let bracket = bracket.filter(|_| valid)?;
        let text = equation.get_ref();
        Goal::new(name, unknown, text, bracket, &goal.unit, &goal.description).ok()
    }
}
