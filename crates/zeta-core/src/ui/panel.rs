//! The bordered block every panel sits in: title, focus mark, border style.

use ratatui::text::{Line, Span};
use ratatui::widgets::Block;

use super::theme::{Role, Theme};

/// A panel's block: a thick (ASCII: `#`) bold border and a `▸` before the
/// title when focused, so focus never depends on colour.
pub fn block<'a>(theme: &Theme, title: &str, focused: bool) -> Block<'a> {
    let mark = if focused {
        format!(" {} ", theme.pointer())
    } else {
        " ".to_string()
    };
    let title = Line::from(vec![
        Span::styled(mark, theme.border(true)),
        Span::styled(format!("{} ", theme.text(title)), theme.style(Role::Title)),
    ]);
    Block::bordered()
        .border_set(theme.border_set(focused))
        .border_style(theme.border(focused))
        .title(title)
}
