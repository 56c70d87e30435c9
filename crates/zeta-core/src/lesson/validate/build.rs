//! The first pass: a lesson file's fields checked one by one and turned
//! into a [`Lesson`], every problem at `file:line:column`. A step whose
//! parts all compiled is then evaluated ([`super::evaluate`]).

use std::sync::Arc;

use toml::Spanned;

use crate::expr::{DefinitionErrorKind, Expr};
use crate::format::number_text;
use crate::physics::Params;
use crate::physics::examples::Example;

use super::super::exercise::{Exercise, Mistake};
use super::super::formula::{Formula, Part};
use super::super::given::not_given;
use super::super::parameters::Inputs;
use super::super::preset::Preset;
use super::super::record;
use super::super::schema::{
    self, DEFAULT_TOLERANCE, LessonFile, MAX_HINTS, MAX_PRESETS, ParamValues, PlotKind, Value,
};
use super::super::setting::{Setting, SettingError};
use super::super::solved::GoalError;
use super::super::target::{Bound, Target};
use super::super::time_plot::{PlotOption, PlotOptions};
use super::super::{Assumption, Lesson, MeasuredRecord, Step, Written};
use super::{
    CheckedInputs, Checker, Depth, StepSpans, TargetSpans, ValueSpans, check_version, is_valid_id,
};

impl Checker<'_> {
    pub(super) fn lesson(&mut self, file: &LessonFile) -> Option<Lesson> {
        if let Some(problem) = check_version(self.source, &file.format_version) {
            self.problems.push(problem);
        }
        let id = file.id.get_ref();
        let id_at = file.id.span().start;
        if !is_valid_id(id) {
            self.at(
                id_at,
                format!("id '{id}' must be lowercase letters, digits and '-'"),
            );
        }
        if file.title.trim().is_empty() {
            self.at(id_at, "the lesson has no title");
        }
        let checked = match (&file.params, &file.model) {
            (Some(_), Some(model)) => {
                self.at(
                    model.span().start,
                    "a lesson has either [params] (a theory lesson) or [model] (an example lesson), not both",
                );
                None
            }
            (_, Some(model)) => self.model(model),
            (params, None) => Some(self.theory(params.as_ref(), id_at)),
        };
        let record = self.record(file).map(Arc::new);
        let checked = checked.map(|c| CheckedInputs {
            inputs: c.inputs.with_record(record.clone()),
            ..c
        });
        let start = checked.as_ref().and_then(|c| self.start(c));
        // A theory lesson's steps are still checked at the reference system
        // when its own parameters are wrong; a broken model stops there.
        let evaluated_at = match (&start, &checked) {
            (Some(start), _) => Some(start.clone()),
            (None, Some(c)) if !c.inputs.is_model() => Setting::theory(&Params::REFERENCE).ok(),
            _ => None,
        };
        if file.steps.get_ref().is_empty() {
            self.at(file.steps.span().start, "a lesson needs at least one step");
        }
        let inputs = checked.as_ref().map(|c| &c.inputs);
        let steps: Vec<Step> = file
            .steps
            .get_ref()
            .iter()
            .map(|step| self.step(step, inputs, evaluated_at.as_ref()))
            .collect();
        let written = file.steps.get_ref();
        if !written.is_empty() && written.iter().all(|s| s.get_ref().exercise.is_none()) {
            self.at(
                id_at,
                format!("lesson '{id}' has no exercise: give at least one step a [steps.exercise]"),
            );
        }
        let vary = self.vary(file, inputs);
        let mut lesson = Lesson {
            id: id.clone(),
            title: file.title.clone(),
            order: file.order,
            summary: file.summary.clone(),
            inputs: checked?.inputs,
            start: start?,
            steps,
            file: self.source.name.clone(),
            record,
            vary,
            drawn: false,
            written: Arc::default(),
        };
        let written = Arc::new(Written::of_file(file));
        lesson.written = Arc::clone(&written);
        self.written(file, &mut lesson, &written);
        if self.depth == Depth::Full && self.problems.is_empty() {
            self.leaks(&lesson, file);
        }
        Some(lesson)
    }

    /// A theory lesson's parameters: those given in `[params]`, the
    /// reference values for the rest.
    fn theory(&mut self, params: Option<&Spanned<ParamValues>>, fallback: usize) -> CheckedInputs {
        let given = params.map(|p| p.get_ref().given()).unwrap_or_default();
        let starts = Params::NAMES.map(|name| match given.iter().find(|(n, _)| *n == name) {
            Some((_, value)) => self.value_text(value, name),
            None => Params::REFERENCE
                .named()
                .iter()
                .find(|(n, _)| *n == name)
                .map_or_else(String::new, |&(_, v)| number_text(v)),
        });
        let named = given
            .iter()
            .map(|(name, value)| (name.to_string(), value.span()))
            .collect();
        CheckedInputs {
            inputs: Inputs::theory(starts),
            values: ValueSpans { named, fallback },
            goals: Vec::new(),
        }
    }

    /// The setting of the starting texts, or the problems it has; a goal
    /// without a solution there is a problem too.
    fn start(&mut self, checked: &CheckedInputs) -> Option<Setting> {
        let setting = match checked.inputs.resolve(&checked.inputs.start_texts()) {
            Ok(setting) => setting,
            Err(error) => {
                self.setting_error(&error, &checked.values, "");
                return None;
            }
        };
        for (solved, spans) in setting.goals().iter().zip(&checked.goals) {
            let message = |error: &GoalError| format!("at the starting parameters: {error}");
            match &solved.value {
                Ok(_) => {}
                Err(error @ GoalError::NoSignChange(_)) => {
                    self.at(spans.bracket.start, message(error))
                }
                Err(error @ GoalError::Failed(_)) => self.at(spans.equation.start, message(error)),
            }
        }
        Some(setting)
    }

    /// The text of `value`; a number that is not finite is a problem.
    pub(super) fn value_text(&mut self, value: &Spanned<Value>, what: &str) -> String {
        if let Value::Number(x) = value.get_ref()
            && !x.is_finite()
        {
            self.at(
                value.span().start,
                format!("{what} must be a finite number"),
            );
            self.not_finite.push(value.span().start);
        }
        value.get_ref().text()
    }

    /// Reports `error` at the value it names (prefixed by `context`).
    fn setting_error(&mut self, error: &SettingError, spans: &ValueSpans, context: &str) {
        let (message, column) = match error {
            SettingError::Expression(e) => match e.kind() {
                DefinitionErrorKind::Invalid(expr) => {
                    (format!("{}: {}", e.name(), expr.kind()), e.position())
                }
                _ => (e.to_string(), e.position()),
            },
            SettingError::Equivalent {
                message, position, ..
            } => (message.clone(), *position),
            SettingError::Physics(_)
            | SettingError::Undefined { .. }
            | SettingError::Model(_)
            | SettingError::Count { .. } => (error.to_string(), None),
        };
        let message = format!("{context}{message}");
        match spans.of(error.name()) {
            Some(span) if self.not_finite.contains(&span.start) => {}
            Some(span) => self.in_string(span, column, message),
            None => self.at(spans.fallback, message),
        }
    }

    fn step(
        &mut self,
        spanned: &Spanned<schema::Step>,
        inputs: Option<&Inputs>,
        start: Option<&Setting>,
    ) -> Step {
        let step = spanned.get_ref();
        let header = spanned.span().start;
        if step.title.trim().is_empty() {
            self.at(header, "the step has no title");
        }
        let mut complete = true;
        let mut spans = StepSpans {
            formulas: Vec::new(),
            answer: None,
            mistakes: Vec::new(),
            targets: Vec::new(),
            options: Vec::new(),
            checks: step.checks.iter().map(Spanned::span).collect(),
            assumes: None,
        };
        let mut formulas = Vec::new();
        for f in &step.formulas {
            match self.formula(f) {
                Some(formula) => {
                    formulas.push(formula);
                    spans
                        .formulas
                        .push((f.expr.span(), f.plus_minus.as_ref().map(Spanned::span)));
                }
                None => complete = false,
            }
        }
        // A broken target or plot option is left out; the rest still
        // evaluate (unlike formulas, nothing depends on them).
        let mut targets = Vec::new();
        for t in &step.targets {
            if let Some((target, target_spans)) = self.target(t) {
                targets.push(target);
                spans.targets.push(target_spans);
            }
        }
        let mut options = Vec::new();
        if let Some(given) = &step.plot_options {
            let all = [
                (PlotOption::Band, &given.band),
                (PlotOption::At, &given.at),
                (PlotOption::Span, &given.span),
            ];
            for (option, value) in all {
                let Some(value) = value else { continue };
                let text = self.value_text(value, option.name());
                match Expr::parse(&text) {
                    Ok(expr) => {
                        options.push((option, expr));
                        spans.options.push(value.span());
                    }
                    Err(e) => self.in_string(&value.span(), e.position(), e.kind().to_string()),
                }
            }
        }
        let plot = self.plot(step.plot.as_ref(), inputs);
        let presets = self.presets(step, inputs, start, &formulas);
        let exercise = step.exercise.as_ref().and_then(|e| {
            spans.answer = Some(e.get_ref().answer.span());
            spans.mistakes = e
                .get_ref()
                .mistakes
                .iter()
                .map(|m| m.answer.span())
                .collect();
            let exercise = self.exercise(e, inputs);
            complete &= exercise.is_some();
            exercise
        });
        let assumes = step.assumes.as_ref().and_then(|text| {
            spans.assumes = Some(text.span());
            match Assumption::parse(text.get_ref()) {
                Ok(assumption) => Some(assumption),
                Err((message, column)) => {
                    self.in_string(&text.span(), column, message);
                    complete = false;
                    None
                }
            }
        });
        let compiled = Step {
            title: step.title.clone(),
            text: step.text.clone(),
            formulas,
            after: step.after.clone(),
            checks: step.checks.iter().map(|c| *c.get_ref()).collect(),
            targets,
            plot,
            plot_options: PlotOptions::new(options),
            presets,
            exercise,
            assumes,
        };
        if complete && let (Some(inputs), Some(start)) = (inputs, start) {
            self.evaluate_everywhere(&compiled, &spans, inputs, start);
        }
        compiled
    }

    fn formula(&mut self, f: &schema::Formula) -> Option<Formula> {
        if f.imaginary && f.plus_minus.is_none() {
            self.at(
                f.expr.span().start,
                "imaginary = true needs a plus_minus term",
            );
        }
        if f.interval && (f.plus_minus.is_none() || f.imaginary) {
            self.at(
                f.expr.span().start,
                "interval = true needs a plus_minus term that is not imaginary",
            );
        }
        let plus_minus = f.plus_minus.as_ref().map(|t| t.get_ref().as_str());
        match Formula::parse(f.expr.get_ref(), plus_minus) {
            Ok(mut formula) => {
                formula.imaginary = f.imaginary;
                formula.interval = f.interval;
                formula.unit = f.unit.clone();
                formula.note = f.note.clone();
                Some(formula)
            }
            Err(e) => {
                let span = match (e.part, &f.plus_minus) {
                    (Part::PlusMinus, Some(term)) => term.span(),
                    _ => f.expr.span(),
                };
                self.in_string(&span, e.error.position(), e.error.message());
                None
            }
        }
    }

    /// A target, and where its expressions were written.
    fn target(&mut self, spanned: &Spanned<schema::Target>) -> Option<(Target, TargetSpans)> {
        let target = spanned.get_ref();
        let header = spanned.span().start;
        if target.label.trim().is_empty() {
            self.at(header, "the target has no label");
        }
        let (bound, limit) = match (&target.at_most, &target.at_least) {
            (Some(limit), None) => (Bound::AtMost, limit),
            (None, Some(limit)) => (Bound::AtLeast, limit),
            (both, _) => {
                let found = if both.is_some() { "both" } else { "neither" };
                self.at(
                    header,
                    format!("a target needs exactly one of at_most and at_least, found {found}"),
                );
                return None;
            }
        };
        let expr = self.parse(&target.expr);
        let limit_text = self.value_text(limit, "the limit");
        let limit_expr = match Expr::parse(&limit_text) {
            Ok(expr) => Some(expr),
            Err(e) => {
                self.in_string(&limit.span(), e.position(), e.kind().to_string());
                None
            }
        };
        let compiled = Target {
            label: target.label.clone(),
            expr: expr?,
            bound,
            limit: limit_expr?,
            unit: target.unit.clone(),
        };
        let spans = TargetSpans {
            expr: target.expr.span(),
            limit: limit.span(),
        };
        Some((compiled, spans))
    }

    /// The expression of the string `text`, or a problem at its column.
    fn parse(&mut self, text: &Spanned<String>) -> Option<Expr> {
        match Expr::parse(text.get_ref()) {
            Ok(expr) => Some(expr),
            Err(e) => {
                self.in_string(&text.span(), e.position(), e.kind().to_string());
                None
            }
        }
    }

    /// The lesson's record, read; a `record` plot needs one.
    fn record(&mut self, file: &LessonFile) -> Option<MeasuredRecord> {
        let Some(name) = &file.record else {
            let plots = file
                .steps
                .get_ref()
                .iter()
                .filter_map(|s| s.get_ref().plot.as_ref());
            for plot in plots.filter(|p| *p.get_ref() == PlotKind::Record) {
                let message = "plot 'record' shows a measured record: the lesson needs record = \"data/….csv\"";
                self.at(plot.span().start, message);
            }
            return None;
        };
        let read = record::resolve(self.source, name.get_ref());
        read.map_err(|message| self.in_string(&name.span(), None, message))
            .ok()
    }

    /// The step's plot; a mechanism's plot needs a model with a kind.
    fn plot(&mut self, plot: Option<&Spanned<PlotKind>>, inputs: Option<&Inputs>) -> PlotKind {
        let Some(plot) = plot else {
            return PlotKind::default();
        };
        let kind = *plot.get_ref();
        if kind.needs_model_kind() && inputs.is_some_and(|i| i.kind().is_none()) {
            let kinds: Vec<String> = Example::ALL
                .iter()
                .map(|kind| format!("\"{}\"", kind.name()))
                .collect();
            self.at(
                plot.span().start,
                format!(
                    "plot '{}' shows a mechanism: it needs a [model] with kind = {}",
                    kind.name(),
                    kinds.join(" or ")
                ),
            );
        }
        kind
    }

    fn presets(
        &mut self,
        step: &schema::Step,
        inputs: Option<&Inputs>,
        start: Option<&Setting>,
        formulas: &[Formula],
    ) -> Vec<Preset> {
        let mut presets: Vec<Preset> = Vec::new();
        if let Some(extra) = step.presets.get(MAX_PRESETS) {
            self.at(
                extra.name.span().start,
                format!(
                    "too many presets: at most {MAX_PRESETS} (the keys 1 to 9 apply them), found {}",
                    step.presets.len()
                ),
            );
        }
        // Those past the keys are not checked further: the file must change.
        for preset in step.presets.iter().take(MAX_PRESETS) {
            let name = preset.name.get_ref();
            let at = preset.name.span().start;
            if name.trim().is_empty() {
                self.at(at, "the preset has no name");
            } else if presets.iter().any(|p| &p.name == name) {
                self.at(at, format!("preset '{name}' appears twice in this step"));
            }
            if preset.values.is_empty() {
                self.at(at, format!("preset '{name}' sets no parameter"));
            }
            let mut values = Vec::new();
            let mut named = Vec::new();
            let mut renderable = true;
            for (key, value) in &preset.values {
                let parameter = key.get_ref();
                if let Some(inputs) = inputs
                    && inputs.parameter(parameter).is_none()
                {
                    let known = inputs.names();
                    self.at(
                        key.span().start,
                        format!(
                            "preset '{name}': '{parameter}' is not a parameter of this lesson ({})",
                            known.join(", ")
                        ),
                    );
                    continue;
                }
                let text = self.value_text(value, parameter);
                let Some(text) = self.preset_value(text, value, start, formulas) else {
                    renderable = false;
                    continue;
                };
                values.push((parameter.clone(), text));
                named.push((parameter.clone(), value.span()));
            }
            let compiled = Preset::new(name.clone(), values);
            if self.depth == Depth::Full
                && renderable
                && let (Some(inputs), Some(start)) = (inputs, start)
                && let Err(error) = compiled.apply(inputs, start)
            {
                let spans = ValueSpans {
                    named,
                    fallback: at,
                };
                self.setting_error(&error, &spans, &format!("preset '{name}': "));
            }
            presets.push(compiled);
        }
        presets
    }

    fn exercise(
        &mut self,
        spanned: &Spanned<schema::Exercise>,
        inputs: Option<&Inputs>,
    ) -> Option<Exercise> {
        let exercise = spanned.get_ref();
        let header = spanned.span().start;
        if exercise.question.trim().is_empty() {
            self.at(header, "the exercise has no question");
        }
        if let Some(id) = &exercise.id {
            self.exercise_id(id);
        }
        let tolerance = match &exercise.tolerance {
            Some(tolerance) => {
                let value = *tolerance.get_ref();
                if !(value.is_finite() && value > 0.0) {
                    self.at(
                        tolerance.span().start,
                        format!("tolerance must be greater than 0, got {value}"),
                    );
                }
                value
            }
            None => DEFAULT_TOLERANCE,
        };
        if let Some(extra) = exercise.hints.get(MAX_HINTS) {
            self.at(
                extra.span().start,
                format!(
                    "too many hints: at most {MAX_HINTS}, found {}",
                    exercise.hints.len()
                ),
            );
        }
        let parameters: Vec<String> = inputs
            .map(|i| i.names().into_iter().map(String::from).collect())
            .unwrap_or_default();
        let mut given = parameters.clone();
        given.extend(exercise.given.iter().map(|name| name.get_ref().clone()));
        let asks = exercise.asks.as_ref().map(|name| name.get_ref().clone());
        given.retain(|name| Some(name) != asks.as_ref());
        let answer = self.exercise_expr(&exercise.answer, "answer", exercise.formula, &given);
        let mut mistakes = Vec::new();
        for mistake in &exercise.mistakes {
            let expr = self.exercise_expr(&mistake.answer, "mistake", exercise.formula, &given);
            if mistake.say.trim().is_empty() {
                self.at(mistake.answer.span().start, "the mistake has no `say`");
            }
            mistakes.push(Mistake {
                answer: expr?,
                say: mistake.say.clone(),
            });
        }
        Some(Exercise {
            id: exercise.id.as_ref().map(|id| id.get_ref().clone()),
            question: exercise.question.clone(),
            answer: answer?,
            tolerance,
            unit: exercise.unit.clone(),
            hints: exercise.hints.iter().map(|h| h.get_ref().clone()).collect(),
            explanation: exercise.explanation.clone(),
            given,
            parameters,
            asks,
            at_start: exercise.at_start,
            formula: exercise.formula,
            mistakes,
            at: self.source.location(exercise.answer.span().start),
        })
    }

    /// An exercise's id: valid, and not used by an earlier exercise of the lesson.
    fn exercise_id(&mut self, id: &Spanned<String>) {
        let text = id.get_ref();
        let at = id.span().start;
        if !is_valid_id(text) {
            self.at(
                at,
                format!("exercise id '{text}' must be lowercase letters, digits and '-'"),
            );
        } else if let Some(first) = self.exercise_ids.iter().find(|(seen, _)| seen == text) {
            let message = format!(
                "duplicate exercise id '{text}': {} uses it too",
                self.source.location(first.1)
            );
            self.at(at, message);
        } else {
            self.exercise_ids.push((text.clone(), at));
        }
    }

    /// The answer (or a mistake) of an exercise; in a formula exercise
    /// it may use only the given names.
    fn exercise_expr(
        &mut self,
        value: &Spanned<Value>,
        what: &str,
        formula: bool,
        given: &[String],
    ) -> Option<Expr> {
        let text = self.value_text(value, what);
        let expr = match Expr::parse(&text) {
            Ok(expr) => expr,
            Err(e) => {
                self.in_string(&value.span(), e.position(), e.kind().to_string());
                return None;
            }
        };
        if formula && let Some(name) = not_given(&expr, given).first() {
            self.in_string(
                &value.span(),
                None,
                format!(
                    "a formula exercise's {what} may use only the names the question gives ({}): '{name}' is not one; add it to `given` or write it out",
                    given.join(", ")
                ),
            );
            return None;
        }
        Some(expr)
    }
}
