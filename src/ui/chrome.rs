//! The header (lesson, step k of n, progress) and the footer (the keys that
//! work now, from the keymap, and any notice).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use crate::app::Model;
use crate::keymap;

use super::theme::{Role, Theme};
use super::wrap::{truncate, width};

/// The header's right part, `step 2 of 7 ■■□□□□□ ✓`, and the column in it
/// where the step markers begin.
fn progress(model: &Model, theme: &Theme) -> (String, usize) {
    let steps = model.lesson().steps.len();
    let (done, todo) = if theme.ascii {
        ("#", ".")
    } else {
        ("■", "□")
    };
    let step = model.step_index() + 1;
    let bar = format!("{}{}", done.repeat(step), todo.repeat(steps - step));
    let solved = if model.is_solved() { " ✓" } else { "" };
    let lead = theme.text(&format!("step {step} of {steps} ")).into_owned();
    let right = format!("{lead}{}", theme.text(&format!("{bar}{solved}")));
    (right, width(&lead))
}

/// The step (0-based) whose marker is at column `x` of the header in `area`.
pub fn step_at(model: &Model, theme: &Theme, area: Rect, x: u16) -> Option<usize> {
    let (right, bar) = progress(model, theme);
    let right_width = width(&right) as u16;
    if right_width + 1 > area.width {
        return None;
    }
    let first = area.right() - right_width + bar as u16;
    let steps = model.lesson().steps.len() as u16;
    (first..first + steps)
        .contains(&x)
        .then(|| usize::from(x - first))
}

/// `zeta · 7 Underdamped motion …      step 2 of 7 ■■□□□□□`.
pub fn header(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let columns = area.width as usize;
    let (right, _) = progress(model, theme);
    let left = theme
        .text(&format!(
            "zeta{}{} {}",
            theme.separator(),
            model.lesson_index() + 1,
            model.lesson().title
        ))
        .into_owned();
    let room = columns.saturating_sub(width(&right) + 1);
    let left = truncate(&left, room, theme.ascii);
    let gap = columns.saturating_sub(width(&left) + width(&right));
    let line = if width(&right) + 1 > columns {
        Line::styled(
            truncate(&left, columns, theme.ascii),
            theme.style(Role::Title),
        )
    } else {
        Line::from(vec![
            Span::styled(left, theme.style(Role::Title)),
            Span::raw(" ".repeat(gap)),
            Span::styled(right, theme.style(Role::Muted)),
        ])
    };
    Paragraph::new(line).render(area, buf);
}

/// The notice, if any, then `n/p step · Tab focus · … · q quit`: the most
/// important hints that fit, whole, in the keymap's order.
pub fn footer(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let columns = area.width as usize;
    let sep = theme.separator();
    let mut spans = Vec::new();
    let mut room = columns;
    if let Some(notice) = &model.notice {
        let notice = truncate(&theme.text(notice), columns, theme.ascii);
        room = room.saturating_sub(width(&notice) + width(sep));
        spans.push(Span::styled(notice, theme.style(Role::Value)));
        spans.push(Span::styled(sep, theme.style(Role::Muted)));
    }
    let hints: Vec<(String, &str, usize)> = keymap::footer(model)
        .iter()
        .map(|h| (theme.text(h.keys).into_owned(), h.what, h.priority))
        .collect();
    // Most important first, each taken if it still fits with its separator.
    let mut by_priority: Vec<usize> = (0..hints.len()).collect();
    by_priority.sort_by_key(|&i| hints[i].2);
    let mut kept = vec![false; hints.len()];
    let mut used = 0;
    for i in by_priority {
        let (keys, what, _) = &hints[i];
        let cost = width(keys) + 1 + width(what) + if used > 0 { width(sep) } else { 0 };
        if used + cost <= room {
            used += cost;
            kept[i] = true;
        }
    }
    let shown = hints.iter().zip(&kept).filter(|(_, k)| **k);
    for (n, ((keys, what, _), _)) in shown.enumerate() {
        if n > 0 {
            spans.push(Span::styled(sep, theme.style(Role::Muted)));
        }
        spans.push(Span::styled(keys.clone(), theme.style(Role::Key)));
        spans.push(Span::styled(format!(" {what}"), theme.style(Role::Muted)));
    }
    Paragraph::new(Line::from(spans)).render(area, buf);
}
