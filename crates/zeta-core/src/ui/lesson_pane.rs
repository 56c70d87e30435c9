//! The lesson pane: the step's prose, its formulas shown three ways, its
//! checks, presets and exercise, wrapped to the pane and scrollable. While
//! the exercise is open, numbers that would give its answer away show `?`.

use ratatui::text::{Line, Span};

use crate::app::Model;
use crate::app::model::{EditTarget, Mode};
use crate::lesson::giveaway::Giveaway;
use crate::lesson::{Grade, RenderedFormula};

use super::theme::{Role, Theme};
use super::wrap::{width, wrap};

/// Builds the pane's lines for `columns` of width.
pub struct LessonText<'a> {
    theme: &'a Theme,
    columns: usize,
    lines: Vec<Line<'static>>,
    /// Numbers that would give the open exercise's answer away become `?`.
    giveaway: Option<Giveaway>,
}

impl<'a> LessonText<'a> {
    fn new(theme: &'a Theme, columns: usize) -> Self {
        LessonText {
            theme,
            columns: columns.max(1),
            lines: Vec::new(),
            giveaway: None,
        }
    }

    /// `text` in the theme's spelling, masked while a giveaway is set.
    fn shown(&self, text: &str) -> String {
        let text = self.theme.text(text);
        match &self.giveaway {
            Some(giveaway) => giveaway.mask(&text),
            None => text.into_owned(),
        }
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

    /// `ωd = ωn·√(1 − ζ²)`, then `   = 20·√(1 − 0.125²)`, then `   = 19.843 rad/s`.
    fn formula(&mut self, formula: &RenderedFormula) {
        self.blank();
        self.wrapped(&formula.symbolic, "    ", Role::Symbolic);
        let indent = formula
            .symbolic
            .find(" = ")
            .map_or(2, |at| width(&formula.symbolic[..at]) + 1);
        let pad = " ".repeat(indent.min(self.columns / 2));
        if let Some(substituted) = &formula.substituted {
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

/// The lines of the current step at `columns` of width.
pub fn lines(model: &Model, theme: &Theme, columns: usize) -> Vec<Line<'static>> {
    let mut text = LessonText::new(theme, columns);
    text.giveaway = model.giveaway();
    let step = model.step();
    let setting = model.setting();
    let broken = step.broken_assumption(setting);
    if let Some((assumed, yours)) = &broken {
        // The lesson's starting values satisfy every assumption (check-lessons).
        let restore = match step.restoring_preset(&model.lesson().inputs, setting) {
            Some((number, preset)) => format!("press {number} for “{}”", preset.name),
            None => "r in Parameters resets the lesson's values".to_string(),
        };
        let banner = format!("This step assumes {assumed}; yours is {yours} · {restore}");
        text.wrapped(&banner, "  ", Role::Bad);
    }
    text.wrapped(&step.title, "", Role::Title);
    text.prose(&step.text);
    for mut formula in step.render(setting) {
        // A note holds under the step's assumption: not stated as a fact beyond it.
        if let Some((assumed, _)) = &broken
            && !formula.note.is_empty()
        {
            formula.note = format!("if {assumed}: {}", formula.note);
        }
        text.formula(&formula);
    }
    text.prose(&step.after);
    let targets = step.targets(setting);
    if !targets.is_empty() {
        text.blank();
        for target in targets {
            let role = if target.met() { Role::Good } else { Role::Bad };
            text.wrapped(&target.summary(), "  ", role);
        }
    }
    let checks = step.run_checks(setting);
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
    exercise(model, &mut text);
    text.lines
}

/// What a right answer typed after the answer was revealed is told.
pub const REVEALED_RIGHT: &str = "right — the answer was revealed, so it is not marked solved";

fn exercise(model: &Model, text: &mut LessonText<'_>) {
    let Some(exercise) = &model.step().exercise else {
        return;
    };
    let attempt = model.attempt();
    let scope = model.step().scope(model.graded_setting(model.step()));
    // The question, the student's own answer and the feedback are shown as written.
    text.giveaway = None;
    text.blank();
    let title = if model.is_solved() {
        "Exercise ✓ "
    } else {
        "Exercise: "
    };
    text.led(title, Role::Title, &exercise.question, Role::Text);
    for (i, hint) in attempt.hints(exercise).iter().enumerate() {
        text.led(&format!("hint {}: ", i + 1), Role::Muted, hint, Role::Text);
    }
    if let Mode::Editing(editing) = &model.mode
        && editing.target == EditTarget::Answer
    {
        text.led(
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
            Grade::Right => text.led("✓ right: ", Role::Good, &feedback.answer, Role::Good),
            Grade::RightRevealed => {
                text.led("right: ", Role::Muted, &feedback.answer, Role::Value);
                text.wrapped(REVEALED_RIGHT, "  ", Role::Muted);
            }
            Grade::Wrong(ref why) => {
                text.led("✗ not yet: ", Role::Bad, &feedback.answer, Role::Bad);
                text.wrapped(why, "  ", Role::Muted);
            }
            Grade::Invalid(ref why) => text.led("✗ ", Role::Bad, why, Role::Bad),
        }
    }
    if let Some(expected) = attempt.expected_text(exercise, &scope) {
        let shown = expected.unwrap_or_else(|why| format!("(no value here: {why})"));
        text.led("expected: ", Role::Muted, &shown, Role::Value);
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
}
