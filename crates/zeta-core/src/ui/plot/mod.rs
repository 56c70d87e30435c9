//! The plot pane: x(t) with its envelope, the three regimes overlaid, the
//! phase portrait, the roots and their locus, the energies, and for a
//! worked example its simulation against the equivalent system and its
//! mechanism in motion.
//!
//! Each plot kind is one function in [`kinds`] that builds a plain
//! [`Figure`] (axes with units, curves, guides, markers, a caption) from a
//! [`PlotInput`]; [`render::draw`] draws any figure, in Braille or (in
//! ASCII mode) with one ASCII glyph per curve. A new plot is a new kind
//! function; the renderer stays as it is.

pub mod figure;
pub mod kinds;
pub mod render;

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

pub use figure::Figure;
pub use kinds::PlotInput;

use crate::lesson::{PlotKind, Setting, TimePlot};
use crate::physics::examples::Example;
use crate::ui::masking::FrameMask;
use crate::ui::theme::Theme;

/// The order in which `g` cycles through the plots.
pub const KINDS: [PlotKind; 5] = PlotKind::ALL;

/// Points sampled per dot across, enough for a smooth line.
pub const SAMPLES_PER_DOT: usize = 4;

/// The name of a plot, for the panel's title and the `g` hint, in the
/// coordinate of `model` (`x(t)`, `y(t)` for the wheel, `θ(t)` for the
/// pendulum; `phase (x, v)`).
pub fn title(kind: PlotKind, model: Option<Example>) -> String {
    let coordinate = kinds::Coordinate::of(model);
    match kind {
        PlotKind::Response => coordinate.of_time(),
        PlotKind::Overlay => "overlay".to_string(),
        PlotKind::Phase => format!("phase ({}, {})", coordinate.name, coordinate.rate),
        PlotKind::Roots => "roots".to_string(),
        PlotKind::Energy => "energy".to_string(),
        PlotKind::Simulation => "simulation".to_string(),
        PlotKind::Animation => "animation".to_string(),
        PlotKind::Record => "record".to_string(),
    }
}

/// One plot of the current setting. Draws inside the area it is given,
/// with no border of its own (the panel around it has the border and title).
pub struct PlotView<'a> {
    pub kind: PlotKind,
    /// The model's values and the equivalent system (`setting.params()`).
    pub setting: &'a Setting,
    /// The step's band (± guides), instant (a vertical guide) and span, s.
    pub options: TimePlot,
    /// Which mechanism, for the simulation and the animation; it also names
    /// the coordinate of the theory plots (θ [rad], y [m]).
    pub model: Option<Example>,
    /// The animation's clock, s (0 when not animating); it loops over the span.
    pub time: f64,
    pub theme: &'a Theme,
    /// The pane has focus: its axis lines take the focused border's style.
    pub focused: bool,
    /// What the figure's text must not show (an open exercise's answer).
    pub mask: Option<&'a FrameMask<'a>>,
    /// The lesson's record, cursor and picks, for the record plot.
    pub record: Option<kinds::RecordPlot<'a>>,
}

impl PlotView<'_> {
    /// What the figure is built from.
    pub fn input(&self) -> PlotInput<'_> {
        PlotInput {
            params: self.setting.params(),
            values: self.setting.values(),
            options: self.options,
            model: self.model,
            time: self.time,
            record: self.record,
        }
    }
}

impl Widget for &PlotView<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let area = area.intersection(buf.area);
        if !render::fits(area) {
            // No figure to build (nor a simulation to run) for a message.
            render::too_small(area, self.theme, buf);
            return;
        }
        let (dots_across, _) = render::dots_per_cell(self.theme);
        let samples = SAMPLES_PER_DOT * dots_across * usize::from(area.width);
        let mut figure = kinds::figure(self.kind, &self.input(), samples);
        if let Some(mask) = self.mask {
            figure = figure.masked_by(&|text| mask.text(text));
        }
        render::draw(&figure, self.theme, self.focused, area, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g_cycles_through_every_kind_once() {
        let mut titles: Vec<String> = KINDS.iter().map(|&k| title(k, None)).collect();
        assert_eq!(
            titles,
            ["x(t)", "overlay", "phase (x, v)", "roots", "energy"]
        );
        titles.dedup();
        assert_eq!(titles.len(), 5);
    }

    #[test]
    fn titles_name_the_models_coordinate() {
        let wheel = Some(Example::BicycleSuspension);
        assert_eq!(title(PlotKind::Response, wheel), "y(t)");
        assert_eq!(title(PlotKind::Phase, wheel), "phase (y, v)");
        let pendulum = Some(Example::SpringPendulum);
        assert_eq!(title(PlotKind::Response, pendulum), "θ(t)");
        assert_eq!(title(PlotKind::Phase, pendulum), "phase (θ, ω)");
    }
}
