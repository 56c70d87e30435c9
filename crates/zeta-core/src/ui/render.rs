//! A frame as plain text, for `zeta render`, docs, bug reports and tests:
//! the same drawing code as the terminal, into an in-memory buffer.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};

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

/// One line per row that holds styled cells: the runs of neighbouring cells
/// that share a style other than the default (fg and bg `Reset`, no
/// modifier), as `row y: x0-x1 style; …` with inclusive columns, so a
/// snapshot catches a change of colour or emphasis and a style that moves.
pub fn style_summary(buf: &Buffer) -> String {
    let area = buf.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let styles = (area.left()..area.right()).map(|x| (x, buf[(x, y)].style()));
        let runs: Vec<String> = style_runs(styles)
            .into_iter()
            .filter(|(_, _, style)| !is_default(*style))
            .map(|(first, last, style)| describe_run(first, last, style))
            .collect();
        if !runs.is_empty() {
            out.push_str(&format!("row {y}: {}\n", runs.join("; ")));
        }
    }
    out
}

/// Groups neighbouring columns of equal style into `(first, last, style)`.
fn style_runs(styles: impl Iterator<Item = (u16, Style)>) -> Vec<(u16, u16, Style)> {
    let mut runs: Vec<(u16, u16, Style)> = Vec::new();
    for (x, style) in styles {
        match runs.last_mut() {
            Some((_, last, run_style)) if *run_style == style && *last + 1 == x => *last = x,
            _ => runs.push((x, x, style)),
        }
    }
    runs
}

fn is_default(style: Style) -> bool {
    describe(style).is_empty()
}

fn describe_run(first: u16, last: u16, style: Style) -> String {
    let columns = if first == last {
        first.to_string()
    } else {
        format!("{first}-{last}")
    };
    format!("{columns} {}", describe(style))
}

/// The style's colours other than `Reset` and its modifiers, e.g. `fg=30 bold`;
/// empty for the default style.
fn describe(style: Style) -> String {
    let mut parts = Vec::new();
    for (name, colour) in [("fg", style.fg), ("bg", style.bg)] {
        if let Some(colour) = colour.filter(|c| *c != Color::Reset) {
            parts.push(format!("{name}={colour}"));
        }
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
    parts.join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 10×2 buffer with `width` bold cells from column `from` on row 1.
    fn bold_at(from: u16, width: u16) -> Buffer {
        let mut buf = Buffer::empty(Rect::new(0, 0, 10, 2));
        buf.set_style(
            Rect::new(from, 1, width, 1),
            Style::new().add_modifier(Modifier::BOLD),
        );
        buf
    }

    /// How many cells each style covers: what the summary used to record.
    fn style_counts(buf: &Buffer) -> Vec<(String, usize)> {
        let mut counts: Vec<(String, usize)> = Vec::new();
        for cell in &buf.content {
            let name = describe(cell.style());
            match counts.iter_mut().find(|(n, _)| *n == name) {
                Some((_, count)) => *count += 1,
                None => counts.push((name, 1)),
            }
        }
        counts.sort();
        counts
    }

    #[test]
    fn a_style_moved_by_one_column_changes_the_summary_not_the_counts() {
        let (before, after) = (bold_at(2, 3), bold_at(3, 3));
        assert_eq!(style_counts(&before), style_counts(&after));
        assert_eq!(style_summary(&before), "row 1: 2-4 bold\n");
        assert_eq!(style_summary(&after), "row 1: 3-5 bold\n");
    }

    #[test]
    fn default_cells_are_left_out_and_runs_split_where_the_style_changes() {
        let mut buf = Buffer::empty(Rect::new(0, 0, 8, 3));
        buf.set_style(Rect::new(0, 2, 3, 1), Style::new().fg(Color::Indexed(30)));
        buf.set_style(
            Rect::new(3, 2, 1, 1),
            Style::new().bg(Color::Red).add_modifier(Modifier::REVERSED),
        );
        buf.set_style(Rect::new(6, 2, 2, 1), Style::new().fg(Color::Indexed(30)));
        assert_eq!(
            style_summary(&buf),
            "row 2: 0-2 fg=30; 3 bg=Red reversed; 6-7 fg=30\n"
        );
    }
}
