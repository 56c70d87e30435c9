//! The legend: one entry per curve, a sample of its line and its name,
//! packed into as few lines as the width allows.

use ratatui::style::Style;
use ratatui::text::Span;

use super::glyphs;
use crate::ui::plot::figure::Figure;
use crate::ui::theme::Theme;

/// Columns between two entries.
const GAP: usize = 2;

/// One legend entry, as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub sample: String,
    pub sample_style: Style,
    pub label: String,
}

impl Entry {
    /// `sample label`.
    pub fn width(&self) -> usize {
        width(&self.sample) + 1 + width(&self.label)
    }
}

/// The width of `text` in terminal columns.
pub fn width(text: &str) -> usize {
    Span::raw(text).width()
}

/// The entries of the curves that have a name, in the figure's order.
pub fn entries(figure: &Figure, theme: &Theme) -> Vec<Entry> {
    figure
        .curves
        .iter()
        .filter(|curve| !curve.label.is_empty())
        .map(|curve| Entry {
            sample: glyphs::sample(curve.series, curve.stroke, theme.ascii),
            sample_style: theme.series(curve.series),
            label: theme.text(&curve.label).into_owned(),
        })
        .collect()
}

/// The entries placed on at most `max_lines` lines of `width` columns, the
/// first line starting at column `indent`: each line lists (column, entry).
/// Entries that find no room go on the last line, where drawing clips them.
pub fn layout(
    entries: &[Entry],
    indent: usize,
    width: usize,
    max_lines: usize,
) -> Vec<Vec<(usize, &Entry)>> {
    let mut lines: Vec<Vec<(usize, &Entry)>> = vec![Vec::new()];
    let mut column = indent;
    for entry in entries {
        let start = if column == 0 { 0 } else { column + GAP };
        let fits = start + entry.width() <= width;
        let full = lines.len() >= max_lines.max(1);
        let start = if !fits && !full && column > 0 {
            lines.push(Vec::new());
            0
        } else {
            start
        };
        if let Some(line) = lines.last_mut() {
            line.push((start, entry));
        }
        column = start + entry.width();
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(label: &str) -> Entry {
        Entry {
            sample: "**".to_string(),
            sample_style: Style::default(),
            label: label.to_string(),
        }
    }

    fn columns(lines: &[Vec<(usize, &Entry)>]) -> Vec<Vec<usize>> {
        lines
            .iter()
            .map(|l| l.iter().map(|e| e.0).collect())
            .collect()
    }

    #[test]
    fn entries_share_a_line_while_they_fit() {
        let entries = [entry("aaaa"), entry("bbbb"), entry("cccc")];
        // Each entry is 7 columns wide.
        assert_eq!(columns(&layout(&entries, 5, 40, 3)), [vec![7, 16, 25]]);
        assert_eq!(columns(&layout(&entries, 5, 20, 3)), [vec![7], vec![0, 9]]);
        // Out of lines: the rest go on the last line, to be clipped.
        assert_eq!(columns(&layout(&entries, 5, 20, 1)), [vec![7, 16, 25]]);
    }
}
