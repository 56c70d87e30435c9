//! The plot pane: x(t) with its envelope, the three regimes overlaid, the
//! phase portrait, the roots and their locus, the energies.
//!
//! Each plot kind is one function in [`kinds`] that builds a plain
//! [`Figure`] (axes with units, curves, guides, markers); [`render::draw`]
//! draws any figure, in Braille or (in ASCII mode) with one ASCII glyph per
//! curve. A new plot is a new kind function; the renderer stays as it is.

pub mod figure;
pub mod kinds;
pub mod render;

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

pub use figure::Figure;

use crate::lesson::schema::PlotKind;
use crate::physics::Params;
use crate::ui::theme::Theme;

/// The order in which `g` cycles through the plots.
pub const KINDS: [PlotKind; 5] = PlotKind::ALL;

/// Points sampled per dot across, enough for a smooth line.
pub const SAMPLES_PER_DOT: usize = 4;

/// The name of a plot, for the panel's title and the `g` hint.
pub fn title(kind: PlotKind) -> &'static str {
    match kind {
        PlotKind::Response => "x(t)",
        PlotKind::Overlay => "overlay",
        PlotKind::Phase => "phase (x, v)",
        PlotKind::Roots => "roots",
        PlotKind::Energy => "energy",
        PlotKind::Simulation => "simulation",
        PlotKind::Animation => "animation",
    }
}

/// One plot of the current parameters. Draws inside the area it is given,
/// with no border of its own (the panel around it has the border and title).
pub struct PlotView<'a> {
    pub kind: PlotKind,
    pub params: &'a Params,
    pub theme: &'a Theme,
    /// The pane has focus: its axis lines take the focused border's style.
    pub focused: bool,
}

impl Widget for &PlotView<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (dots_across, _) = render::dots_per_cell(self.theme);
        let samples = SAMPLES_PER_DOT * dots_across * usize::from(area.width);
        let figure = kinds::figure(self.kind, self.params, samples);
        render::draw(&figure, self.theme, self.focused, area, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g_cycles_through_every_kind_once() {
        let mut titles: Vec<&str> = KINDS.iter().map(|&k| title(k)).collect();
        assert_eq!(
            titles,
            ["x(t)", "overlay", "phase (x, v)", "roots", "energy"]
        );
        titles.dedup();
        assert_eq!(titles.len(), 5);
    }
}
