//! Boxes drawn over the frame: the help (generated from the keymap) and the
//! lesson list.

use ratatui::buffer::Buffer;
use ratatui::layout::{Margin, Position, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget};

use crate::app::Model;
use crate::keymap;

use super::panel;
use super::theme::{Role, Theme};
use super::wrap::{truncate, width, wrap};

/// A box of at most `columns`×`rows` centred in `area`.
fn centred(area: Rect, columns: u16, rows: u16) -> Rect {
    let w = columns.min(area.width);
    let h = rows.min(area.height);
    Rect::new(
        area.x + (area.width - w) / 2,
        area.y + (area.height - h) / 2,
        w,
        h,
    )
}

/// The bordered box `lines` are drawn in, centred in `area`.
fn box_for(lines: &[Line<'static>], area: Rect) -> Rect {
    let wanted_width = lines.iter().map(|l| l.width()).max().unwrap_or(0) as u16 + 4;
    centred(area, wanted_width.max(24), lines.len() as u16 + 2)
}

/// Draws `lines` in a bordered box titled `title`, centred in `area`.
fn boxed(theme: &Theme, title: &str, lines: Vec<Line<'static>>, area: Rect, buf: &mut Buffer) {
    let rect = box_for(&lines, area);
    Clear.render(rect, buf);
    let block = panel::block(theme, title, true);
    let inner = block.inner(rect);
    block.render(rect, buf);
    Paragraph::new(lines).render(inner, buf);
}

/// Draws the help scrolled by `scroll` lines; returns how far it can scroll.
pub fn help(scroll: usize, theme: &Theme, area: Rect, buf: &mut Buffer) -> usize {
    let columns = area.width.saturating_sub(4) as usize;
    let mut lines = Vec::new();
    for (context, rows) in keymap::help() {
        if !lines.is_empty() {
            lines.push(Line::default());
        }
        lines.push(Line::styled(
            context.heading().to_string(),
            theme.style(Role::Title),
        ));
        for (keys, what) in rows {
            let keys = format!("  {:<10} ", theme.text(keys));
            let what = truncate(
                &theme.text(what),
                columns.saturating_sub(width(&keys)),
                theme.ascii,
            );
            lines.push(Line::from(vec![
                Span::styled(keys, theme.style(Role::Key)),
                Span::styled(what, theme.style(Role::Text)),
            ]));
        }
    }
    let rows = area.height.saturating_sub(2) as usize;
    let limit = lines.len().saturating_sub(rows);
    let first = scroll.min(limit);
    let title = if limit > 0 {
        "Keys (↑↓ scroll)"
    } else {
        "Keys"
    };
    let shown: Vec<Line<'static>> = lines.into_iter().skip(first).take(rows).collect();
    boxed(theme, title, shown, area, buf);
    limit
}

/// The most lines the selected lesson's summary takes under the list.
const SUMMARY_LINES: usize = 3;

/// The list of lessons, the selected one marked, and under it the selected
/// lesson's summary (its numbers masked while its exercises are open).
pub fn lesson_list(model: &Model, selected: usize, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let (_, mut lines) = lesson_rows(model, selected, theme, area);
    lines.extend(summary_lines(model, selected, theme, area));
    boxed(theme, "Lessons (* current)", lines, area, buf);
}

/// The selected lesson's summary, wrapped to the box, after a blank line;
/// none when the list leaves no room.
fn summary_lines(model: &Model, selected: usize, theme: &Theme, area: Rect) -> Vec<Line<'static>> {
    let Some(lesson) = model.lessons().get(selected) else {
        return Vec::new();
    };
    if lesson.summary.trim().is_empty() {
        return Vec::new();
    }
    let columns = area.width.saturating_sub(4) as usize;
    let summary = model
        .start_giveaway(selected)
        .mask(&theme.text(&lesson.summary));
    let room = (area.height as usize).saturating_sub(2 + model.lessons().len() + 1);
    let wrapped = wrap(&summary, columns.max(24), "");
    let shown = wrapped.into_iter().take(room.min(SUMMARY_LINES));
    let mut lines: Vec<Line<'static>> = shown
        .map(|line| Line::styled(line, theme.style(Role::Muted)))
        .collect();
    if !lines.is_empty() {
        lines.insert(0, Line::default());
    }
    lines
}

/// The lesson on the list's row at `at`, when the list is open in `area`.
pub fn lesson_at(
    model: &Model,
    selected: usize,
    theme: &Theme,
    area: Rect,
    at: Position,
) -> Option<usize> {
    let (first, mut lines) = lesson_rows(model, selected, theme, area);
    let rows = lines.len();
    lines.extend(summary_lines(model, selected, theme, area));
    let inner = box_for(&lines, area).inner(Margin::new(1, 1));
    let row = usize::from(at.y.checked_sub(inner.y)?);
    (inner.contains(at) && row < rows).then_some(first + row)
}

/// The first lesson the list in `area` shows and its rows, the selected one in view.
fn lesson_rows(
    model: &Model,
    selected: usize,
    theme: &Theme,
    area: Rect,
) -> (usize, Vec<Line<'static>>) {
    let columns = area.width.saturating_sub(4) as usize;
    let rows = area.height.saturating_sub(2) as usize;
    let first = selected.saturating_sub(rows.saturating_sub(1));
    let lines = model
        .lessons()
        .iter()
        .enumerate()
        .skip(first)
        .take(rows)
        .map(|(i, lesson)| {
            let pointer = if i == selected { theme.pointer() } else { " " };
            let current = if i == model.lesson_index() { "*" } else { " " };
            let exercises = lesson.steps.iter().filter(|s| s.exercise.is_some()).count();
            let solved = model.solved_in(lesson);
            let text = format!(
                "{pointer}{current}{:>2} {} ({} steps, {solved}/{exercises} solved)",
                i + 1,
                theme.text(&lesson.title),
                lesson.steps.len()
            );
            let style = if i == selected {
                theme.style(Role::Selected)
            } else {
                theme.style(Role::Text)
            };
            Line::styled(truncate(&text, columns, theme.ascii), style)
        })
        .collect();
    (first, lines)
}
