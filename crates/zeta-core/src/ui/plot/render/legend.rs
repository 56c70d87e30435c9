//! The legend: the figure's caption, then one entry per curve, a sample of
//! its line and its name, packed into as few lines as the width allows.

use ratatui::style::Style;
use ratatui::text::Span;

use super::glyphs;
use crate::ui::plot::figure::Figure;
use crate::ui::theme::{Role, Theme};

/// Columns between two entries.
const GAP: usize = 2;

/// One legend entry, as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// Empty for the caption.
    pub sample: String,
    pub sample_style: Style,
    pub label: String,
    pub label_style: Style,
}

impl Entry {
    /// `sample label`, or the label alone without a sample.
    pub fn width(&self) -> usize {
        self.label_offset() + width(&self.label)
    }

    /// Where the label starts, counted from the entry's first column.
    pub fn label_offset(&self) -> usize {
        if self.sample.is_empty() {
            0
        } else {
            width(&self.sample) + 1
        }
    }
}

/// The width of `text` in terminal columns.
pub fn width(text: &str) -> usize {
    Span::raw(text).width()
}

/// The caption (if any), then the entries of the curves that have a name,
/// in the figure's order.
pub fn entries(figure: &Figure, theme: &Theme) -> Vec<Entry> {
    let caption = (!figure.caption.is_empty()).then(|| Entry {
        sample: String::new(),
        sample_style: Style::default(),
        label: theme.text(&figure.caption).into_owned(),
        label_style: theme.style(Role::Value),
    });
    let curves = figure
        .curves
        .iter()
        .filter(|curve| !curve.label.is_empty())
        .map(|curve| Entry {
            sample: glyphs::sample(curve.series, curve.stroke, theme.ascii),
            sample_style: theme.series(curve.series),
            label: theme.text(&curve.label).into_owned(),
            label_style: theme.style(Role::Text),
        });
    caption.into_iter().chain(curves).collect()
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
            label_style: Style::default(),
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

    #[test]
    fn the_caption_comes_first_without_a_sample() {
        use crate::ui::plot::figure::{Axis, Curve, Figure, Range, Stroke};
        use crate::ui::theme::Series;
        let range = Range::new(0.0, 1.0);
        let figure = Figure {
            x_axis: Axis::new("t", "s", range),
            y_axis: Axis::new("θ", "rad", range),
            curves: vec![Curve::new(
                "nonlinear",
                Series::Primary,
                Stroke::Solid,
                vec![],
            )],
            guides: vec![],
            markers: vec![],
            equal_aspect: false,
            caption: "max |Δθ| = 1.8e-4 rad".to_string(),
        };
        let theme = Theme::new(false, true);
        let entries = entries(&figure, &theme);
        assert_eq!(entries.len(), 2);
        assert_eq!(entries[0].label, "max |dtheta| = 1.8e-4 rad");
        assert_eq!((entries[0].label_offset(), entries[0].width()), (0, 25));
        assert_eq!(entries[1].label_offset(), 3);
    }
}
