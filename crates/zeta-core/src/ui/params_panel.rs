//! The parameter panel: m, c, k, x0, v0 with their units; the selected row
//! marked `▸` and reversed; the one being edited shows the text and cursor.

use ratatui::buffer::Buffer;
use ratatui::layout::{Position, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use crate::app::model::{EditTarget, Mode};
use crate::app::{Focus, Model};
use crate::format::compact;
use crate::lesson::display_name;

use super::panel;
use super::theme::{Role, Theme};
use super::wrap::{truncate, width};

/// Draws the panel; returns where the text cursor goes when a value is being typed.
pub fn render(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) -> Option<Position> {
    let focused =
        model.focus == Focus::Params && model.mode == Mode::Browse || editing_row(model).is_some();
    let mut block = panel::block(theme, "Parameters", focused);
    if let Some(error) = entry_error(model) {
        // In the bottom border, where it cannot be scrolled or cut off.
        let room = area.width.saturating_sub(2) as usize;
        let error = truncate(&theme.text(&format!(" ✗ {error} ")), room, theme.ascii);
        block = block.title_bottom(Line::styled(error, theme.style(Role::Bad)));
    }
    let inner = block.inner(area);
    block.render(area, buf);
    let columns = inner.width as usize;
    let parameters = model.parameters();
    let symbols: Vec<String> = parameters
        .iter()
        .map(|p| theme.text(&display_name(&p.name)).into_owned())
        .collect();
    let name_width = symbols.iter().map(|s| width(s)).max().unwrap_or(0).max(3);
    let first = first_row(model, inner.height);
    let mut lines = Vec::new();
    let mut cursor = None;
    for (i, (parameter, symbol)) in parameters.iter().zip(&symbols).enumerate().skip(first) {
        let selected = i == model.selected;
        let pointer = if selected { theme.pointer() } else { " " };
        let unit = theme.text(&parameter.unit).into_owned();
        let pad = " ".repeat(name_width - width(symbol));
        let head = format!("{pointer} {symbol}{pad}");
        let room = columns.saturating_sub(width(&head) + width(&unit) + 2);
        let body = match editing_row(model) {
            Some((row, text, at)) if row == i => {
                let shown = truncate(&text, room, theme.ascii);
                let column = width(&head) + 1 + at.min(width(&shown));
                let line = (i - first) as u16;
                cursor = Some(Position::new(inner.x + column as u16, inner.y + line));
                shown
            }
            _ => {
                let text = &model.texts()[i];
                let value = model.setting().value(&parameter.name).unwrap_or(f64::NAN);
                let shown = if crate::expr::eval_str(text, &()).ok() == Some(value) {
                    text.clone()
                } else {
                    format!("{text} = {}", compact(value))
                };
                truncate(&theme.text(&shown), room, theme.ascii)
            }
        };
        let gap = columns.saturating_sub(width(&head) + 1 + width(&body) + width(&unit));
        let row_style = if selected {
            theme.style(Role::Selected)
        } else {
            theme.style(Role::Text)
        };
        lines.push(Line::from(vec![
            Span::styled(head, row_style),
            Span::styled(" ", row_style),
            Span::styled(body, row_style.patch(theme.style(Role::Value))),
            Span::styled(" ".repeat(gap), row_style),
            Span::styled(unit, row_style.patch(theme.style(Role::Muted))),
        ]));
    }
    Paragraph::new(lines).render(inner, buf);
    cursor.filter(|p| inner.contains(*p))
}

/// The first parameter shown in `rows` rows: the selected one stays in view.
fn first_row(model: &Model, rows: u16) -> usize {
    model
        .selected
        .saturating_sub(usize::from(rows.saturating_sub(1)))
}

/// The parameter on row `y` of the panel in `area`, if a row is there.
pub fn row_at(model: &Model, area: Rect, y: u16) -> Option<usize> {
    let inner = area.inner(ratatui::layout::Margin::new(1, 1));
    let row = y.checked_sub(inner.y).filter(|&row| row < inner.height)?;
    let index = first_row(model, inner.height) + usize::from(row);
    (index < model.parameters().len()).then_some(index)
}

/// Why the value being typed was refused, if it was.
fn entry_error(model: &Model) -> Option<&str> {
    match &model.mode {
        Mode::Editing(editing) if matches!(editing.target, EditTarget::Param(_)) => {
            editing.error.as_deref()
        }
        _ => None,
    }
}

/// The row being edited, its text and the cursor (in characters).
fn editing_row(model: &Model) -> Option<(usize, String, usize)> {
    match &model.mode {
        Mode::Editing(editing) => match editing.target {
            EditTarget::Param(row) => Some((row, editing.editor.text(), editing.editor.cursor())),
            EditTarget::Answer => None,
        },
        _ => None,
    }
}
