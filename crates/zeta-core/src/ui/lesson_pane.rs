//! The lesson pane: the step's prose, its formulas shown three ways, its
//! checks, presets and exercise, wrapped to the pane and scrollable. While
//! exercises are open, numbers that would give an answer away show `?`
//! (hints and the feedback too), a formula that states an open formula
//! answer is hidden, and the pane's first line says which other step (or
//! lesson) holds what it hides.

use ratatui::text::{Line, Span};

use crate::app::Model;
use crate::app::mask::Place;
use crate::app::model::{EditTarget, Mode};
use crate::lesson::{Grade, RenderedFormula};

use super::masking::FrameMask;
use super::theme::{Role, Theme};
use super::wrap::{width, wrap};

/// Builds the pane's lines for `columns` of width.
pub struct LessonText<'a> {
    theme: &'a Theme,
    columns: usize,
    lines: Vec<Line<'static>>,
    /// Numbers that would give an open exercise's answer away become `?`;
    /// `None` for text shown as written (the question, the student's own).
    mask: Option<&'a FrameMask<'a>>,
}

impl<'a> LessonText<'a> {
    fn new(theme: &'a Theme, columns: usize, mask: &'a FrameMask<'a>) -> Self {
        LessonText {
            theme,
            columns: columns.max(1),
            lines: Vec::new(),
            mask: Some(mask),
        }
    }

    /// `text` in the theme's spelling, masked while the mask is on.
    fn shown(&self, text: &str) -> String {
        let text = self.theme.text(text);
        match self.mask {
            Some(mask) => mask.text(&text),
            None => text.into_owned(),
        }
    }

    /// [`LessonText::led`] with the mask off: the text as written.
    fn led_as_written(&mut self, lead: &str, lead_role: Role, text: &str, role: Role) {
        let mask = self.mask.take();
        self.led(lead, lead_role, text, role);
        self.mask = mask;
    }

    fn blank(&mut self) {
        if self.lines.last().is_some_and(|l| l.width() > 0) {
            self.lines.push(Line::default());
        }
    }

    /// `text` wrapped, continuation lines indented by `indent`, in `role`.
    fn wrapped(&mut self, text: &str, indent: &str, role: Role) {
        let text = self.shown(text);
        let style = self.theme.style(role);
        for line in wrap(&text, self.columns, indent) {
            self.lines.push(Line::styled(line, style));
        }
    }

    /// `lead` in `lead_role` followed by `text`, wrapped under the lead.
    fn led(&mut self, lead: &str, lead_role: Role, text: &str, role: Role) {
        let lead = self.theme.text(lead).into_owned();
        let indent = " ".repeat(width(&lead));
        let room = self.columns.saturating_sub(width(&lead)).max(1);
        let body = wrap(&self.shown(text), room, "");
        for (i, line) in body.into_iter().enumerate() {
            let head = if i == 0 { lead.clone() } else { indent.clone() };
            self.lines.push(Line::from(vec![
                Span::styled(head, self.theme.style(lead_role)),
                Span::styled(line, self.theme.style(role)),
            ]));
        }
    }

    /// Prose: blank lines separate paragraphs, `- ` starts a bullet.
    fn prose(&mut self, text: &str) {
        for paragraph in text.split("\n\n").map(str::trim).filter(|p| !p.is_empty()) {
            self.blank();
            for item in paragraph.lines() {
                let item = item.trim();
                match item.strip_prefix("- ") {
                    Some(bullet) => self.led("• ", Role::Muted, bullet, Role::Text),
                    None => self.wrapped(item, "", Role::Text),
                }
            }
        }
    }

    /// `ωd = ωn·√(1 − ζ²)`, then `   = 20·√(1 − 0.125²)`, then `   = 19.843 rad/s`;
    /// `hidden`, the formula states an open formula answer: `ẍ0 = ?` and its
    /// value, without its right side and the numbers substituted into it.
    fn formula(&mut self, formula: &RenderedFormula, hidden: bool) {
        self.blank();
        let named = formula.symbolic.find(" = ");
        let symbolic = match named {
            Some(at) if hidden => format!("{} = ?", &formula.symbolic[..at]),
            None if hidden => "?".to_string(),
            _ => formula.symbolic.clone(),
        };
        self.wrapped(&symbolic, "    ", Role::Symbolic);
        let indent = named.map_or(2, |at| width(&formula.symbolic[..at]) + 1);
        let pad = " ".repeat(indent.min(self.columns / 2));
        if let Some(substituted) = formula.substituted.as_ref().filter(|_| !hidden) {
            self.led(
                &format!("{pad}= "),
                Role::Muted,
                substituted,
                Role::Substituted,
            );
        }
        match &formula.value {
            Ok(value) => self.led(&format!("{pad}= "), Role::Muted, value, Role::Value),
            Err(why) => self.led(&format!("{pad}✗ "), Role::Bad, why, Role::Bad),
        }
        if !formula.note.is_empty() {
            self.led(&pad, Role::Muted, &formula.note, Role::Muted);
        }
    }
}

/// The pane's text: its lines, and the line the exercise's question
/// starts on, if the step has one.
pub struct Pane {
    pub lines: Vec<Line<'static>>,
    pub exercise: Option<usize>,
}

/// The lines of the current step at `columns` of width.
pub fn lines(model: &Model, theme: &Theme, columns: usize, mask: &FrameMask<'_>) -> Pane {
    let mut text = LessonText::new(theme, columns, mask);
    let step = model.step();
    let view = model.view();
    let broken = view.broken.as_ref();
    if let Some(broken) = broken {
        // The lesson's starting values satisfy every assumption (check-lessons).
        let restore = match broken.restoring {
            Some(index) => format!("press {} for “{}”", index + 1, step.presets[index].name),
            None => "r in Parameters resets the lesson's values".to_string(),
        };
        let banner = format!(
            "This step assumes {}; yours is {} · {restore}",
            broken.assumed, broken.yours
        );
        text.wrapped(&banner, "  ", Role::Bad);
    }
    text.wrapped(&step.title, "", Role::Title);
    text.prose(&step.text);
    for (index, formula) in view.formulas.iter().enumerate() {
        // A note holds under the step's assumption: not stated as a fact beyond it.
        match broken.filter(|_| !formula.note.is_empty()) {
            Some(broken) => {
                let mut formula = formula.clone();
                formula.note = format!("if {}: {}", broken.assumed, formula.note);
                text.formula(&formula, mask.hides_formula(index));
            }
            None => text.formula(formula, mask.hides_formula(index)),
        }
    }
    text.prose(&step.after);
    let targets = &view.targets;
    if !targets.is_empty() {
        text.blank();
        for target in targets {
            let role = if target.met() { Role::Good } else { Role::Bad };
            text.wrapped(&target.summary(), "  ", role);
        }
    }
    let checks = &view.checks;
    if !checks.is_empty() {
        text.blank();
        for check in checks {
            let role = if check.passed { Role::Good } else { Role::Bad };
            text.wrapped(&check.summary(), "  ", role);
        }
    }
    if !step.presets.is_empty() {
        text.blank();
        text.wrapped("Presets (press the number):", "", Role::Muted);
        for (i, preset) in step.presets.iter().enumerate() {
            text.led(&format!("{} ", i + 1), Role::Key, &preset.name, Role::Text);
        }
    }
    let exercise = exercise(model, &mut text);
    let here = Place {
        lesson: model.lesson_index(),
        step: model.step_index(),
    };
    let Some(elsewhere) = mask.hidden_for_elsewhere(here) else {
        return Pane {
            lines: text.lines,
            exercise,
        };
    };
    // First, so that it shows before the pane is scrolled.
    let lines = std::mem::take(&mut text.lines);
    text.mask = None;
    text.wrapped(&model.why_hidden(elsewhere), "  ", Role::Muted);
    let notice = text.lines.len();
    text.lines.extend(lines);
    Pane {
        lines: text.lines,
        exercise: exercise.map(|line| line + notice),
    }
}

/// What a right answer typed after the answer was revealed is told.
pub const REVEALED_RIGHT: &str = "right — the answer was revealed, so it is not marked solved";

/// The exercise's lines; the line its question starts on.
fn exercise(model: &Model, text: &mut LessonText<'_>) -> Option<usize> {
    let exercise = model.step().exercise.as_ref()?;
    let attempt = model.attempt();
    // The question and the student's own answer are shown as written; the
    // hints and the feedback are masked like the rest.
    text.blank();
    let title = if model.is_solved() {
        "Exercise ✓ "
    } else {
        "Exercise: "
    };
    let question = text.lines.len();
    text.led_as_written(title, Role::Title, &exercise.question, Role::Text);
    for (i, hint) in attempt.hints(exercise).iter().enumerate() {
        text.led(&format!("hint {}: ", i + 1), Role::Muted, hint, Role::Text);
    }
    if let Mode::Editing(editing) = &model.mode
        && editing.target == EditTarget::Answer
    {
        text.led_as_written(
            "answer: ",
            Role::Key,
            &format!("{}▏", editing.editor.text()),
            Role::Value,
        );
        if let Some(error) = &editing.error {
            text.led("✗ ", Role::Bad, error, Role::Bad);
        }
    } else if let Some(feedback) = model.feedback() {
        match feedback.grade {
            Grade::Right => {
                text.led_as_written("✓ right: ", Role::Good, &feedback.answer, Role::Good)
            }
            Grade::RightRevealed => {
                text.led_as_written("right: ", Role::Muted, &feedback.answer, Role::Value);
                text.wrapped(REVEALED_RIGHT, "  ", Role::Muted);
            }
            Grade::Wrong(ref why) => {
                text.led_as_written("✗ not yet: ", Role::Bad, &feedback.answer, Role::Bad);
                text.wrapped(why, "  ", Role::Muted);
            }
            Grade::Invalid(ref why) => text.led("✗ ", Role::Bad, why, Role::Bad),
        }
    }
    if let Some(expected) = &model.view().expected {
        let shown = match expected {
            Ok(text) => text.clone(),
            Err(why) => format!("(no value here: {why})"),
        };
        // The answer earned is shown; the explanation is masked like the rest.
        text.led_as_written("expected: ", Role::Muted, &shown, Role::Value);
        if !exercise.explanation.is_empty() {
            text.wrapped(&exercise.explanation, "", Role::Muted);
        }
    }
    let mut keys = vec!["a answer"];
    if attempt.hints(exercise).len() < exercise.hints.len() {
        keys.push("t hint");
    }
    if !attempt.answer_shown() {
        keys.push("R reveal");
    }
    text.wrapped(&keys.join(" · "), "", Role::Muted);
    Some(question)
}
