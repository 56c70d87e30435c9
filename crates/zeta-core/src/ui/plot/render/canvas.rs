//! The curves and guide lines, drawn with ratatui's `Canvas`: Braille dots
//! (2 × 4 a cell) coloured per curve, or in ASCII mode one glyph a cell,
//! a different glyph for each curve.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Color;
use ratatui::symbols::Marker;
use ratatui::widgets::Widget;
use ratatui::widgets::canvas::{Canvas, Context, Painter, Shape};

use super::glyphs;
use super::viewport::Viewport;
use crate::ui::plot::figure::{Figure, GuideLine, Stroke};
use crate::ui::theme::{Series, Theme};

/// Dots a cell holds across and down: Braille has 2 × 4, ASCII 1 × 1.
pub fn dots_per_cell(theme: &Theme) -> (usize, usize) {
    if theme.ascii { (1, 1) } else { (2, 4) }
}

/// Draws the guides, then the curves from the last to the first (so that
/// the first is on top), into `plot`, which `viewport` spans dot for dot.
pub fn draw(figure: &Figure, viewport: &Viewport, theme: &Theme, plot: Rect, buf: &mut Buffer) {
    let canvas = Canvas::default()
        .marker(Marker::Braille)
        .paint(|ctx| paint(figure, viewport, theme, ctx));
    canvas.render(plot, buf);
}

fn paint(figure: &Figure, viewport: &Viewport, theme: &Theme, ctx: &mut Context) {
    let (x, y) = (viewport.x, viewport.y);
    for guide in &figure.guides {
        let (points, glyph) = match guide.line {
            GuideLine::Horizontal(at) => ([(x.low, at), (x.high, at)], glyphs::ascii_guide(true)),
            GuideLine::Vertical(at) => ([(at, y.low), (at, y.high)], glyphs::ascii_guide(false)),
        };
        let trace = Trace::new(viewport, &points, Series::Guide, Stroke::Sparse, theme);
        draw_in(ctx, theme, glyph, &trace);
    }
    for curve in figure.curves.iter().rev() {
        let trace = Trace::new(viewport, &curve.points, curve.series, curve.stroke, theme);
        draw_in(ctx, theme, glyphs::ascii(curve.series), &trace);
    }
}

/// In ASCII mode each shape gets a layer of its own glyph (a later layer
/// covers an earlier one); Braille dots all share one layer, so that dots of
/// different curves in one cell combine.
fn draw_in(ctx: &mut Context, theme: &Theme, glyph: char, trace: &Trace) {
    if theme.ascii {
        ctx.marker(Marker::Custom(glyph));
    }
    ctx.draw(trace);
}

/// A polyline as a canvas shape.
struct Trace<'a> {
    viewport: &'a Viewport,
    points: &'a [(f64, f64)],
    stroke: Stroke,
    color: Color,
}

impl<'a> Trace<'a> {
    /// In ASCII mode the glyph tells curves apart and every stroke is solid.
    fn new(
        viewport: &'a Viewport,
        points: &'a [(f64, f64)],
        series: Series,
        stroke: Stroke,
        theme: &Theme,
    ) -> Trace<'a> {
        Trace {
            viewport,
            points,
            stroke: if theme.ascii { Stroke::Solid } else { stroke },
            color: theme.series(series).fg.unwrap_or(Color::Reset),
        }
    }
}

impl Shape for Trace<'_> {
    fn draw(&self, painter: &mut Painter) {
        self.viewport.trace(self.points, self.stroke, |x, y| {
            painter.paint(x, y, self.color)
        });
    }
}
