//! The readouts: ζ first and prominent, the regime in words, ωn, ωd, c_cr
//! and the roots, each with its unit. While an exercise is open, a value
//! that gives its answer away shows `?`, and goals it is about are left out.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use crate::app::Model;
use crate::format::{damping_ratio, quantity, root_pair};
use crate::lesson::display_name;

use super::masking::FrameMask;
use super::panel;
use super::theme::{Role, Theme};
use super::wrap::truncate;

/// c_cr, in a model lesson the equivalent system's, with the unit the
/// lesson gives its equivalent damping (N·m·s for a pendulum).
fn critical_damping(
    model: &Model,
    c_cr: f64,
    row: &dyn Fn(&str, String) -> Line<'static>,
) -> Line<'static> {
    match model.lesson().inputs.equivalent() {
        None => row("c_cr", quantity(c_cr, "N·s/m")),
        Some(equivalent) => {
            let unit = equivalent.units()[1].unwrap_or("");
            row("c_cr", format!("{} (equivalent)", quantity(c_cr, unit)))
        }
    }
}

pub fn render(model: &Model, theme: &Theme, mask: &FrameMask<'_>, area: Rect, buf: &mut Buffer) {
    let block = panel::block(theme, "Readouts", false);
    let inner = block.inner(area);
    block.render(area, buf);
    let d = model.physics().derived();
    let columns = inner.width as usize;
    let masked = |text: String| mask.text(&text);
    let row = |symbol: &str, value: String| {
        let text = theme
            .text(&format!("{symbol:<5}{}", masked(value)))
            .into_owned();
        Line::styled(
            truncate(&text, columns, theme.ascii),
            theme.style(Role::Text),
        )
    };
    if let Some(lab) = model.lab() {
        Paragraph::new(super::lab_readouts::lines(lab, &row)).render(inner, buf);
        return;
    }
    let root_text = format!("{} 1/s", root_pair(d));
    let zeta = theme
        .text(&format!("ζ = {}", masked(damping_ratio(d.zeta))))
        .into_owned();
    let regime = format!("  {}", d.regime);
    let lines = vec![
        Line::from(vec![
            Span::styled(zeta, theme.style(Role::Zeta)),
            Span::styled(regime, theme.style(Role::Title)),
        ]),
        row("ωn", quantity(d.omega_n, "rad/s")),
        row(
            "ωd",
            d.omega_d.map_or_else(
                || "none (no oscillation)".to_string(),
                |w| quantity(w, "rad/s"),
            ),
        ),
        critical_damping(model, d.c_cr, &row),
    ];
    let lines = lines.into_iter().chain(
        model
            .lesson()
            .inputs
            .critical_damper(model.setting())
            .map(|(c_cr, unit)| row("", format!("{} (damper)", quantity(c_cr, unit)))),
    );
    let lines: Vec<Line> = lines.chain([row("λ1,2", root_text)]).collect();
    // A goal appears from the step that introduces it, unless an open
    // exercise's answer uses it.
    let lesson = model.lesson();
    let introduced = |name: &str| {
        lesson
            .introduces(name)
            .is_some_and(|s| s <= model.step_index())
    };
    let shown_goals = model.setting().goals().iter();
    let goals = shown_goals
        .filter(|g| introduced(&g.name) && !mask.hides_goal(&g.name))
        .map(|goal| {
            let value = match &goal.value {
                Ok(value) => quantity(*value, &goal.unit),
                Err(_) => "no solution here".to_string(),
            };
            row(&display_name(&goal.name), format!(" {value}"))
        });
    Paragraph::new(lines.into_iter().chain(goals).collect::<Vec<_>>()).render(inner, buf);
}
