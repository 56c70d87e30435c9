//! A lesson's `[vary]` and its templates checked: the ranges are grids, the
//! formulas parse and name only parameters, each parameter varies once,
//! `record = "mystery"` only in a lesson with a record; every template
//! parses and has a value at the starting parameters.

use std::ops::Range;

use toml::Spanned;

use crate::expr::Expr;

use super::super::Lesson;
use super::super::formula::{self, Formula};
use super::super::parameters::Inputs;
use super::super::schema::{self, LessonFile, VaryRule, VaryTable};
use super::super::setting::Setting;
use super::super::start;
use super::super::template::{Style, Template, is_template};
use super::super::vary::{Entry, Grid, MYSTERY, Rule, Vary};
use super::super::written::{Field, Written, WrittenError, WrittenStep};
use super::Checker;

impl Checker<'_> {
    /// The lesson's `[vary]`, checked against its parameters.
    pub(super) fn vary(&mut self, file: &LessonFile, inputs: Option<&Inputs>) -> Option<Vary> {
        let table: &Spanned<VaryTable> = file.vary.as_ref()?;
        let inputs = inputs?;
        let names = inputs.names();
        let mut entries: Vec<Entry> = Vec::new();
        let mut record = false;
        for (key, rule) in &table.get_ref().entries {
            let name = key.get_ref();
            let at = key.span().start;
            if name == "record" && !names.contains(&"record") {
                match rule.get_ref() {
                    VaryRule::Follows(text) if text == MYSTERY && file.record.is_some() => {
                        record = true
                    }
                    VaryRule::Follows(text) if text == MYSTERY => self.at(
                        at,
                        "record = \"mystery\" draws the lesson's record: the lesson has no record",
                    ),
                    _ => self.at(
                        rule.span().start,
                        "record in [vary] can only be \"mystery\" (the record drawn as a mystery system)",
                    ),
                }
                continue;
            }
            if !names.contains(&name.as_str()) {
                self.at(
                    at,
                    format!(
                        "[vary]: '{name}' is not a parameter of this lesson ({})",
                        names.join(", ")
                    ),
                );
                continue;
            }
            if entries.iter().any(|e| &e.name == name) {
                self.at(at, format!("[vary]: '{name}' is given twice"));
                continue;
            }
            if let Some(rule) = self.vary_rule(name, rule, &names) {
                entries.push(Entry {
                    name: name.clone(),
                    rule,
                });
            }
        }
        if table.get_ref().entries.is_empty() {
            self.at(
                table.span().start,
                "[vary] varies nothing: give a range for at least one parameter",
            );
        }
        let at = self.source.location(table.span().start);
        Some(Vary::new(entries, record, inputs, at))
    }

    fn vary_rule(
        &mut self,
        name: &str,
        rule: &Spanned<VaryRule>,
        parameters: &[&str],
    ) -> Option<Rule> {
        match rule.get_ref() {
            VaryRule::Range { from, to, step } => match Grid::new(*from, *to, *step) {
                Ok(grid) => Some(Rule::Grid(grid)),
                Err(why) => {
                    self.at(rule.span().start, format!("[vary] {name}: {why}"));
                    None
                }
            },
            VaryRule::Follows(text) => {
                let span: Range<usize> = rule.span();
                let expr = match Expr::parse(text) {
                    Ok(expr) => expr,
                    Err(e) => {
                        self.in_string(&span, e.position(), e.kind().to_string());
                        return None;
                    }
                };
                if let Some(other) = expr
                    .variables()
                    .into_iter()
                    .find(|v| !parameters.contains(&v.as_str()))
                {
                    self.in_string(
                        &span,
                        None,
                        format!(
                            "[vary] {name}: a formula may use only the lesson's parameters ({}), not '{other}'",
                            parameters.join(", ")
                        ),
                    );
                    return None;
                }
                Some(Rule::Follows(expr))
            }
        }
    }

    /// A preset's value `text` (written at `value`), rendered at the
    /// starting parameters when it is a template (`c = "{c}"`: the starting
    /// c, whatever the student has set); a problem if it cannot be.
    /// `None` (the problem reported) when it cannot be rendered.
    pub(super) fn preset_value(
        &mut self,
        text: String,
        value: &Spanned<schema::Value>,
        start: Option<&Setting>,
        formulas: &[Formula],
    ) -> Option<String> {
        if !is_template(&text) {
            return Some(text);
        }
        let template = match Template::parse(&text) {
            Ok(template) => template,
            Err(e) => {
                self.in_string(&value.span(), Some(e.column), e.message);
                return None;
            }
        };
        let scope = formula::run(formulas, start?, |_, _, _| {});
        match template.render(&scope, false, Style::Exact) {
            Ok(rendered) => Some(rendered),
            Err(message) => {
                self.in_string(&value.span(), None, message);
                None
            }
        }
    }

    /// Renders the lesson's templates at its starting parameters; every
    /// template that cannot be read or has no value there is a problem.
    /// (A preset's values were rendered, and their problems reported, as
    /// the preset was checked.)
    pub(super) fn written(&mut self, file: &LessonFile, lesson: &mut Lesson, written: &Written) {
        let mut errors = written.parse_errors();
        if errors.is_empty()
            && let Err(error) = start::render(lesson, false)
        {
            errors.push(error);
        }
        let reported = |e: &WrittenError| matches!(e.field, Field::PresetValue(..));
        for error in errors.iter().filter(|e| !reported(e)) {
            self.written_error(file, error);
        }
    }

    /// Reports `error` where its text was written: at the column of a hint
    /// or a preset's name, else at the header of its step or exercise.
    fn written_error(&mut self, file: &LessonFile, error: &WrittenError) {
        let steps = file.steps.get_ref();
        let step = |s: usize| steps.get(s).map(|step| step.get_ref());
        let header = |s: usize| {
            steps
                .get(s)
                .map_or(file.id.span().start, |st| st.span().start)
        };
        let exercise = |s: usize| step(s).and_then(|st| st.exercise.as_ref());
        let in_column = |what: &str| match error.column {
            Some(column) => format!("{what}, column {column}: {}", error.message),
            None => format!("{what}: {}", error.message),
        };
        match error.field {
            Field::Summary => self.at(file.id.span().start, in_column("summary")),
            Field::Text(s) => self.at(header(s), in_column("the step's text")),
            Field::After(s) => self.at(header(s), in_column("the step's after")),
            Field::Question(s) | Field::Explanation(s) => {
                let what = if matches!(error.field, Field::Question(_)) {
                    "the exercise's question"
                } else {
                    "the exercise's explanation"
                };
                let at = exercise(s).map_or(header(s), |e| e.span().start);
                self.at(at, in_column(what));
            }
            Field::Hint(s, i) => match exercise(s).and_then(|e| e.get_ref().hints.get(i)) {
                Some(hint) => self.in_string(&hint.span(), error.column, error.message.clone()),
                None => self.at(header(s), in_column("a hint")),
            },
            Field::Say(s, i) => {
                let mistake: Option<&schema::Mistake> =
                    exercise(s).and_then(|e| e.get_ref().mistakes.get(i));
                match mistake {
                    Some(m) => self.at(m.answer.span().start, in_column("the mistake's say")),
                    None => self.at(header(s), in_column("a mistake's say")),
                }
            }
            Field::PresetName(s, p) => match step(s).and_then(|st| st.presets.get(p)) {
                Some(preset) => {
                    self.in_string(&preset.name.span(), error.column, error.message.clone())
                }
                None => self.at(header(s), in_column("a preset's name")),
            },
            Field::PresetValue(s, p, v) => {
                match step(s)
                    .and_then(|st| st.presets.get(p))
                    .and_then(|pr| pr.values.get(v))
                {
                    Some((_, value)) => {
                        self.in_string(&value.span(), error.column, error.message.clone())
                    }
                    None => self.at(header(s), in_column("a preset's value")),
                }
            }
        }
    }
}

impl Written {
    /// The texts of `file`, as written.
    pub fn of_file(file: &LessonFile) -> Written {
        let steps = file.steps.get_ref().iter();
        Written::new(
            file.summary.clone(),
            steps.map(|step| written_step(step.get_ref())).collect(),
        )
    }
}

fn written_step(step: &schema::Step) -> WrittenStep {
    let exercise = step.exercise.as_ref().map(Spanned::get_ref);
    WrittenStep {
        text: step.text.clone(),
        after: step.after.clone(),
        question: exercise.map(|e| e.question.clone()).unwrap_or_default(),
        hints: exercise
            .map(|e| e.hints.iter().map(|h| h.get_ref().clone()).collect())
            .unwrap_or_default(),
        explanation: exercise.map(|e| e.explanation.clone()).unwrap_or_default(),
        says: exercise
            .map(|e| e.mistakes.iter().map(|m| m.say.clone()).collect())
            .unwrap_or_default(),
        presets: step
            .presets
            .iter()
            .map(|preset| {
                let values = preset
                    .values
                    .iter()
                    .map(|(key, value)| (key.get_ref().clone(), value.get_ref().text()))
                    .collect();
                (preset.name.get_ref().clone(), values)
            })
            .collect(),
    }
}
