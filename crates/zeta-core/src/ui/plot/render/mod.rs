//! Draws any [`Figure`] into a rectangle of a buffer: the y-axis title and
//! the legend on top, the y ticks in a gutter on the left, the curves, guides
//! and markers, and the x ticks with the x-axis title along the bottom.
//!
//! ```text
//! x [m]  ⠒⠒⠒⠒ x(t)  ⠒⠒⠂⠀ ±A·e^(−ζ·ωn·t)
//!  0.5┤⢠⡀
//!    0┤⡇⢣   ⢀⡀⢀⠤⢄⣀⣀⣀⣀⣀
//! −0.5┤   ⠣⠃
//!     0      0.5      1      t [s]
//! ```
//!
//! Nothing is ever written outside the rectangle. Below [`MIN_WIDTH`] ×
//! [`MIN_HEIGHT`] a short centred message asks for more room instead.

mod canvas;
mod glyphs;
mod legend;
mod ticks;
mod viewport;

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};

pub use canvas::dots_per_cell;
use legend::width;
use viewport::Viewport;

use super::figure::{Figure, GuideLine, Range};
use crate::format;
use crate::ui::theme::{Role, Series, Theme};

/// The smallest area a plot is drawn in.
pub const MIN_WIDTH: u16 = 12;
pub const MIN_HEIGHT: u16 = 5;

/// Rows the curves keep, however long the legend.
const MIN_PLOT_ROWS: u16 = 3;

/// What a too small area shows: the longest that fits.
const TOO_SMALL: [&str; 3] = ["plot needs more room", "needs room", "room"];

/// Columns between two x tick labels.
const TICK_GAP: usize = 2;

/// A terminal cell is about twice as tall as it is wide.
const CELL_ASPECT: f64 = 2.0;

/// Draws `figure` inside `area` (clipped to the buffer); the axis lines take
/// the panel border's style, so they are bold when the panel has focus.
pub fn draw(figure: &Figure, theme: &Theme, focused: bool, area: Rect, buf: &mut Buffer) {
    let area = area.intersection(buf.area);
    if !fits(area) {
        too_small(area, theme, buf);
        return;
    }
    let y_title = theme.text(&figure.y_axis.title()).into_owned();
    let entries = legend::entries(figure, theme);
    let max_legend_lines = usize::from(area.height - 1 - MIN_PLOT_ROWS);
    let legend = legend::layout(
        &entries,
        width(&y_title),
        usize::from(area.width),
        max_legend_lines,
    );
    let header_rows = legend.len().max(1) as u16;
    let rows = area.height - header_rows - 1;

    let (x_range, y_range) = ranges(figure, area.width, rows);
    let y_ticks: Vec<(f64, String)> = ticks::ticks(y_range, y_tick_count(rows))
        .into_iter()
        .map(|tick| (tick, format::compact(tick)))
        .collect();
    let label_width = y_ticks
        .iter()
        .map(|(_, label)| width(label))
        .max()
        .unwrap_or(0);
    let gutter = (label_width as u16).min(area.width / 3) + 1;
    let plot = Rect::new(
        area.x + gutter,
        area.y + header_rows,
        area.width - gutter,
        rows,
    );
    let (per_column, per_row) = dots_per_cell(theme);
    let viewport = Viewport {
        x: x_range,
        y: y_range,
        width: usize::from(plot.width) * per_column,
        height: usize::from(plot.height) * per_row,
    };
    let grid = Grid {
        plot,
        viewport,
        per_column,
        per_row,
    };

    draw_y_axis(&grid, &y_ticks, area, theme, focused, buf);
    canvas::draw(figure, &viewport, theme, plot, buf);
    draw_guide_labels(figure, &grid, theme, buf);
    draw_markers(figure, &grid, theme, buf);
    draw_x_axis(figure, &grid, area, theme, buf);
    draw_header(&y_title, &legend, area, theme, buf);
}

/// Whether a plot is drawn in `area` (else [`too_small`] says so).
pub fn fits(area: Rect) -> bool {
    area.width >= MIN_WIDTH && area.height >= MIN_HEIGHT
}

/// The plot rectangle and its dots.
struct Grid {
    plot: Rect,
    viewport: Viewport,
    per_column: usize,
    per_row: usize,
}

impl Grid {
    /// The cell holding the point, if it is on the plot.
    fn cell(&self, point: (f64, f64)) -> Option<(u16, u16)> {
        let (x, y) = self.viewport.dot(point)?;
        Some((
            self.plot.x + (x / self.per_column) as u16,
            self.plot.y + (y / self.per_row) as u16,
        ))
    }
}

fn y_tick_count(rows: u16) -> usize {
    usize::from(rows / 3).clamp(2, 6)
}

fn x_tick_count(columns: u16) -> usize {
    usize::from(columns / 8).clamp(2, 10)
}

/// The ranges drawn: y rounded out to a step of about one row (finer than
/// the ticks, so that little height is lost), then for an equal aspect the
/// narrower axis widened about its middle, for a plot about `columns` wide.
fn ranges(figure: &Figure, columns: u16, rows: u16) -> (Range, Range) {
    let x = figure.x_axis.range;
    let y = ticks::rounded_out(figure.y_axis.range, usize::from(rows));
    if !figure.equal_aspect {
        return (x, y);
    }
    let width = f64::from(columns);
    let height = f64::from(rows) * CELL_ASPECT;
    let (x_per_unit, y_per_unit) = (x.span() / width, y.span() / height);
    let widen = |range: Range, span: f64| {
        let middle = range.low + range.span() / 2.0;
        Range::new(middle - span / 2.0, middle + span / 2.0)
    };
    if !(x_per_unit.is_finite() && y_per_unit.is_finite()) {
        (x, y)
    } else if x_per_unit > y_per_unit {
        (x, widen(y, x_per_unit * height))
    } else {
        (widen(x, y_per_unit * width), y)
    }
}

/// The axis line left of the plot, a tick mark on each tick's row and the
/// tick labels right-aligned in the gutter (a label too long is left out,
/// never cut).
fn draw_y_axis(
    grid: &Grid,
    ticks: &[(f64, String)],
    area: Rect,
    theme: &Theme,
    focused: bool,
    buf: &mut Buffer,
) {
    let plot = grid.plot;
    let (line, tick) = glyphs::axis(theme.ascii);
    let axis_style = theme.border(focused);
    let column = plot.x - 1;
    for row in plot.top()..plot.bottom() {
        buf[(column, row)].set_char(line).set_style(axis_style);
    }
    let room = usize::from(column - area.x);
    let mut last_row = None;
    for (value, label) in ticks {
        let Some((_, row)) = grid.cell((grid.viewport.x.low, *value)) else {
            continue;
        };
        if last_row == Some(row) {
            continue;
        }
        last_row = Some(row);
        buf[(column, row)].set_char(tick).set_style(axis_style);
        let label_width = width(label);
        if label_width <= room {
            let x = column - label_width as u16;
            buf.set_stringn(x, row, label, label_width, theme.style(Role::Muted));
        }
    }
}

fn draw_x_axis(figure: &Figure, grid: &Grid, area: Rect, theme: &Theme, buf: &mut Buffer) {
    let row = area.bottom() - 1;
    let title = theme.text(&figure.x_axis.title()).into_owned();
    let title_width = width(&title).min(usize::from(area.width));
    let title_x = area.right() - title_width as u16;
    buf.set_stringn(title_x, row, &title, title_width, theme.style(Role::Text));
    let range = grid.viewport.x;
    let limit = usize::from(title_x).saturating_sub(TICK_GAP);
    let mut free = usize::from(area.x);
    for value in ticks::ticks(range, x_tick_count(grid.plot.width)) {
        let Some((column, _)) = grid.cell((value, grid.viewport.y.low)) else {
            continue;
        };
        let label = format::compact(value);
        let label_width = width(&label);
        let start = usize::from(column)
            .saturating_sub(label_width / 2)
            .max(usize::from(area.x));
        if start < free || start + label_width > limit {
            continue;
        }
        buf.set_stringn(
            start as u16,
            row,
            &label,
            label_width,
            theme.style(Role::Muted),
        );
        free = start + label_width + TICK_GAP;
    }
}

fn draw_header(
    y_title: &str,
    legend: &[Vec<(usize, &legend::Entry)>],
    area: Rect,
    theme: &Theme,
    buf: &mut Buffer,
) {
    let right = usize::from(area.right());
    let put = |buf: &mut Buffer, column: usize, row: u16, text: &str, style: Style| {
        let x = usize::from(area.x) + column;
        if x < right {
            buf.set_stringn(x as u16, row, text, right - x, style);
        }
    };
    put(buf, 0, area.y, y_title, theme.style(Role::Text));
    for (line, row) in legend.iter().zip(area.y..area.bottom()) {
        for &(column, entry) in line {
            put(buf, column, row, &entry.sample, entry.sample_style);
            let label_column = column + entry.label_offset();
            put(buf, label_column, row, &entry.label, entry.label_style);
        }
    }
}

/// Labels of vertical guides at the top of the plot, of horizontal ones at
/// its right end, beside the line.
fn draw_guide_labels(figure: &Figure, grid: &Grid, theme: &Theme, buf: &mut Buffer) {
    let range = (grid.viewport.x, grid.viewport.y);
    for guide in &figure.guides {
        let Some(label) = &guide.label else { continue };
        let point = match guide.line {
            GuideLine::Vertical(x) => (x, range.1.high),
            GuideLine::Horizontal(y) => (range.0.high, y),
        };
        if let Some(cell) = grid.cell(point) {
            let text = theme.text(label);
            let placed = match guide.line {
                GuideLine::Vertical(_) => beside(grid.plot, cell, width(&text)),
                GuideLine::Horizontal(_) => left_of(grid.plot, cell, width(&text)),
            };
            if let Some(x) = placed {
                buf.set_stringn(x, cell.1, &text, width(&text), theme.style(Role::Muted));
            }
        }
    }
}

fn draw_markers(figure: &Figure, grid: &Grid, theme: &Theme, buf: &mut Buffer) {
    let style = theme.series(Series::Marker).add_modifier(Modifier::BOLD);
    let glyph = glyphs::marker(theme.ascii);
    for marker in &figure.markers {
        let Some(cell) = grid.cell((marker.x, marker.y)) else {
            continue;
        };
        buf[cell].set_char(glyph).set_style(style);
        let text = theme.text(&marker.label);
        let text_width = width(&text);
        let placed =
            beside(grid.plot, cell, text_width).or_else(|| left_of(grid.plot, cell, text_width));
        if let Some(x) = placed {
            buf.set_stringn(x, cell.1, &text, text_width, theme.style(Role::Text));
        }
    }
}

/// Where a label of `width` columns starts right of `cell` (one column
/// apart), if it ends inside `plot`.
fn beside(plot: Rect, cell: (u16, u16), width: usize) -> Option<u16> {
    let x = usize::from(cell.0) + 2;
    (x + width <= usize::from(plot.right())).then_some(x as u16)
}

/// Where a label of `width` columns starts so that it ends just left of `cell`.
fn left_of(plot: Rect, cell: (u16, u16), width: usize) -> Option<u16> {
    let end = usize::from(cell.0).checked_sub(1)?;
    let x = end.checked_sub(width)?;
    (x >= usize::from(plot.x)).then_some(x as u16)
}

/// The longest message of [`TOO_SMALL`] that fits, centred; nothing at all
/// in an area too narrow even for the shortest.
pub fn too_small(area: Rect, theme: &Theme, buf: &mut Buffer) {
    let Some(message) = TOO_SMALL
        .iter()
        .find(|m| width(m) <= usize::from(area.width))
    else {
        return;
    };
    if area.height == 0 {
        return;
    }
    let message_width = width(message) as u16;
    let x = area.x + (area.width - message_width) / 2;
    let y = area.y + area.height / 2;
    buf.set_stringn(
        x,
        y,
        message,
        usize::from(message_width),
        theme.style(Role::Muted),
    );
}
