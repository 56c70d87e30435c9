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

/// `zeta · 7 Underdamped motion …      step 2 of 7 ■■□□□□□`.
pub fn header(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let columns = area.width as usize;
    let steps = model.lesson().steps.len();
    let (done, todo) = if theme.ascii {
        ("#", ".")
    } else {
        ("■", "□")
    };
    let step = model.step_index() + 1;
    let bar = format!("{}{}", done.repeat(step), todo.repeat(steps - step));
    let solved = if model.is_solved() { " ✓" } else { "" };
    let right = theme
        .text(&format!("step {step} of {steps} {bar}{solved}"))
        .into_owned();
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

/// The notice, if any, then `n/p step · Tab focus · … · q quit`, cut to fit.
pub fn footer(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let columns = area.width as usize;
    let mut spans = Vec::new();
    let mut used = 0;
    if let Some(notice) = &model.notice {
        let notice = truncate(&theme.text(notice), columns, theme.ascii);
        used += width(&notice) + 3;
        spans.push(Span::styled(notice, theme.style(Role::Value)));
        spans.push(Span::styled(theme.separator(), theme.style(Role::Muted)));
    }
    for (i, (keys, what)) in keymap::footer(model).iter().enumerate() {
        let keys = theme.text(keys).into_owned();
        let sep = if i == 0 { "" } else { theme.separator() };
        let item = width(sep) + width(&keys) + 1 + width(what);
        if used + item > columns {
            break;
        }
        used += item;
        spans.push(Span::styled(sep, theme.style(Role::Muted)));
        spans.push(Span::styled(keys, theme.style(Role::Key)));
        spans.push(Span::styled(format!(" {what}"), theme.style(Role::Muted)));
    }
    Paragraph::new(Line::from(spans)).render(area, buf);
}
