//! A lesson's texts as its file writes them, templates and all
//! ([`super::template`]), kept beside the compiled lesson so that it can be
//! shown at other starting values: the student's own
//! ([`super::Lesson::with_start`], in [`super::start`]).

use super::exercise::Exercise;

use super::preset::Preset;
use super::setting::SettingError;
use super::step_scope::StepScope;
use super::template::{Style, Template, TemplateError, is_template};

/// Every text of a lesson that may be a template, as written.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Written {
    pub summary: String,
    pub steps: Vec<WrittenStep>,
    /// Whether any text is a template (else rendering changes nothing).
    pub templated: bool,
}

/// A step's texts, as written.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WrittenStep {
    pub text: String,
    pub after: String,
    pub question: String,
    pub hints: Vec<String>,
    pub explanation: String,
    /// Each mistake's `say`, in order.
    pub says: Vec<String>,
    /// Each preset's name and values (parameter, text), in order.
    pub presets: Vec<(String, Vec<(String, String)>)>,
}

/// Which text of a lesson a template problem is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    Summary,
    Text(usize),
    After(usize),
    Question(usize),
    Hint(usize, usize),
    Explanation(usize),
    Say(usize, usize),
    PresetName(usize, usize),
    PresetValue(usize, usize, usize),
}

/// A template that cannot be read, or has no value at the starting values.
#[derive(Debug, Clone, PartialEq)]
pub struct WrittenError {
    pub field: Field,
    /// The column in the text (from 1) when the template cannot be read.
    pub column: Option<usize>,
    pub message: String,
}

/// Why a lesson cannot be shown at other starting values.
#[derive(Debug, Clone, PartialEq)]
pub enum StartError {
    /// The starting texts give no setting.
    Setting(SettingError),
    /// A template has no value there.
    Written(WrittenError),
}

impl std::fmt::Display for StartError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StartError::Setting(error) => write!(f, "{error}"),
            StartError::Written(error) => write!(f, "{}", error.message),
        }
    }
}

impl Written {
    /// The texts of a lesson, as written.
    pub fn new(summary: String, steps: Vec<WrittenStep>) -> Written {
        let templated = is_template(&summary) || steps.iter().any(WrittenStep::has_templates);
        Written {
            summary,
            steps,
            templated,
        }
    }

    /// Every template that cannot be read, where it is.
    pub fn parse_errors(&self) -> Vec<WrittenError> {
        let mut errors = Vec::new();
        self.each(&mut |field, text, _| {
            if let Err(e) = Template::parse(text) {
                errors.push(WrittenError {
                    field,
                    column: Some(e.column),
                    message: e.message,
                });
            }
        });
        errors
    }

    /// Calls `f` with every text, where it is, and whether it is an expression.
    fn each(&self, f: &mut dyn FnMut(Field, &str, bool)) {
        f(Field::Summary, &self.summary, false);
        for (s, step) in self.steps.iter().enumerate() {
            f(Field::Text(s), &step.text, false);
            f(Field::After(s), &step.after, false);
            f(Field::Question(s), &step.question, false);
            f(Field::Explanation(s), &step.explanation, false);
            for (i, hint) in step.hints.iter().enumerate() {
                f(Field::Hint(s, i), hint, false);
            }
            for (i, say) in step.says.iter().enumerate() {
                f(Field::Say(s, i), say, false);
            }
            for (p, (name, values)) in step.presets.iter().enumerate() {
                f(Field::PresetName(s, p), name, false);
                for (v, (_, text)) in values.iter().enumerate() {
                    f(Field::PresetValue(s, p, v), text, true);
                }
            }
        }
    }

    /// The summary rendered in `scope` (the lesson's start without a step).
    pub fn summary_in(&self, scope: &StepScope, drawn: bool) -> Result<String, WrittenError> {
        render(&self.summary, scope, drawn, Style::Prose, Field::Summary)
    }
}

/// The texts of step `index` of a lesson, where they are rendered into.
pub struct StepTexts<'a> {
    pub text: &'a mut String,
    pub after: &'a mut String,
    pub presets: &'a mut Vec<Preset>,
    pub exercise: Option<&'a mut Exercise>,
}

impl WrittenStep {
    /// Renders the step's texts (it is step `s` of its lesson) in `scope`
    /// into `into`; the first template without a value there is the
    /// error (its text is left as written).
    pub fn render_into(
        &self,
        s: usize,
        scope: &StepScope,
        drawn: bool,
        into: StepTexts<'_>,
    ) -> Result<(), WrittenError> {
        let mut first = None;
        let mut keep = |result: Result<String, WrittenError>, written: &str| match result {
            Ok(text) => text,
            Err(error) => {
                first.get_or_insert(error);
                written.to_string()
            }
        };
        let prose = |text: &str, field| render(text, scope, drawn, Style::Prose, field);
        *into.text = keep(prose(&self.text, Field::Text(s)), &self.text);
        *into.after = keep(prose(&self.after, Field::After(s)), &self.after);
        *into.presets = self
            .presets
            .iter()
            .enumerate()
            .map(|(p, (name, values))| {
                let name = keep(prose(name, Field::PresetName(s, p)), name);
                let values = values
                    .iter()
                    .enumerate()
                    .map(|(v, (parameter, text))| {
                        let field = Field::PresetValue(s, p, v);
                        let value = render(text, scope, drawn, Style::Exact, field);
                        (parameter.clone(), keep(value, text))
                    })
                    .collect();
                Preset::new(name, values)
            })
            .collect();
        if let Some(exercise) = into.exercise {
            exercise.question = keep(prose(&self.question, Field::Question(s)), &self.question);
            exercise.explanation = keep(
                prose(&self.explanation, Field::Explanation(s)),
                &self.explanation,
            );
            for (i, (hint, text)) in exercise.hints.iter_mut().zip(&self.hints).enumerate() {
                *hint = keep(prose(text, Field::Hint(s, i)), text);
            }
            for (i, (mistake, text)) in exercise.mistakes.iter_mut().zip(&self.says).enumerate() {
                mistake.say = keep(prose(text, Field::Say(s, i)), text);
            }
        }
        match first {
            Some(error) => Err(error),
            None => Ok(()),
        }
    }

    fn has_templates(&self) -> bool {
        let texts = [&self.text, &self.after, &self.question, &self.explanation];
        texts.iter().any(|t| is_template(t))
            || self.hints.iter().chain(&self.says).any(|t| is_template(t))
            || self.presets.iter().any(|(name, values)| {
                is_template(name) || values.iter().any(|(_, t)| is_template(t))
            })
    }
}

/// `text` rendered in `scope` (as written when it is no template).
fn render(
    text: &str,
    scope: &StepScope,
    drawn: bool,
    style: Style,
    field: Field,
) -> Result<String, WrittenError> {
    if !is_template(text) {
        return Ok(text.to_string());
    }
    let template = Template::parse(text).map_err(|e: TemplateError| WrittenError {
        field,
        column: Some(e.column),
        message: e.message,
    })?;
    template
        .render(scope, drawn, style)
        .map_err(|message| WrittenError {
            field,
            column: None,
            message,
        })
}
