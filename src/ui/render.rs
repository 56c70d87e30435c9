//! A frame as plain text, for `zeta render`, docs, bug reports and tests:
//! the same drawing code as the terminal, into an in-memory buffer.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};

use crate::app::Model;

use super::theme::Theme;
use super::{ViewInfo, draw};

/// The frame of `model` at `width`×`height`.
pub fn frame(model: &Model, theme: &Theme, width: u16, height: u16) -> (Buffer, ViewInfo) {
    let area = Rect::new(0, 0, width, height);
    let mut buf = Buffer::empty(area);
    let (info, _) = draw(model, theme, area, &mut buf);
    (buf, info)
}

/// The buffer as `height` lines of text without trailing spaces or escape codes.
pub fn text(buf: &Buffer) -> String {
    let area = buf.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let mut line = String::new();
        let mut skip = 0;
        for x in area.left()..area.right() {
            let symbol = buf[(x, y)].symbol();
            if skip > 0 {
                skip -= 1;
                continue;
            }
            line.push_str(symbol);
            skip = unicode_width::UnicodeWidthStr::width(symbol).saturating_sub(1);
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// One line per distinct style with the number of cells drawn in it, so a
/// snapshot catches a change of colour or emphasis.
pub fn style_summary(buf: &Buffer) -> String {
    let mut counts: Vec<(String, usize)> = Vec::new();
    for cell in buf.content.iter().filter(|c| c.symbol() != " ") {
        let name = describe(cell.style());
        match counts.iter_mut().find(|(n, _)| *n == name) {
            Some((_, count)) => *count += 1,
            None => counts.push((name, 1)),
        }
    }
    counts.sort();
    counts
        .iter()
        .map(|(name, count)| format!("{name}: {count}\n"))
        .collect()
}

fn describe(style: Style) -> String {
    let mut parts = Vec::new();
    if let Some(fg) = style.fg {
        parts.push(format!("fg={fg}"));
    }
    if let Some(bg) = style.bg {
        parts.push(format!("bg={bg}"));
    }
    for (modifier, name) in [
        (Modifier::BOLD, "bold"),
        (Modifier::DIM, "dim"),
        (Modifier::ITALIC, "italic"),
        (Modifier::UNDERLINED, "underlined"),
        (Modifier::REVERSED, "reversed"),
    ] {
        if style.add_modifier.contains(modifier) {
            parts.push(name.to_string());
        }
    }
    if parts.is_empty() {
        "plain".to_string()
    } else {
        parts.join(" ")
    }
}
