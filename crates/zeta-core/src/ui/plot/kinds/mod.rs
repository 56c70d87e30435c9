//! One function per plot kind, each turning a [`PlotInput`] into a
//! [`Figure`]. A new plot is one more file here and one more arm below.

mod animation;
mod energy;
mod mechanism;
mod over_time;
mod overlay;
mod phase;
mod record;
mod response;
mod roots;
mod simulation;

pub use over_time::Coordinate;
pub use record::{RecordPlot, record_trace};

use crate::lesson::{PlotKind, TimePlot};
use crate::physics::Params;
use crate::physics::examples::Example;

use super::figure::{Axis, Figure, Range};

/// The most samples one curve takes, whatever the width asked for.
pub const MAX_SAMPLES: usize = 1 << 14;

/// What a figure is drawn from: plain values, so that any of them (even
/// ones no lesson would accept) can be tried.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotInput<'a> {
    /// The equivalent system (the parameters themselves in a theory lesson):
    /// what the theory plots show.
    pub params: &'a Params,
    /// The lesson's parameters by name (a model's m, l, c, …): what the
    /// simulation and the animation build their mechanism from.
    pub values: &'a [(String, f64)],
    /// The step's band, instant and span for the plots over t.
    pub options: TimePlot,
    /// The mechanism, for the simulation and the animation (and the name of
    /// the coordinate the theory plots show).
    pub model: Option<Example>,
    /// The animation's clock, s.
    pub time: f64,
    /// The lesson's record, cursor and picks, for the record plot.
    pub record: Option<RecordPlot<'a>>,
}

impl<'a> PlotInput<'a> {
    /// A theory lesson's input: `params` alone, no step options, no model, t = 0.
    pub fn theory(params: &'a Params) -> PlotInput<'a> {
        PlotInput {
            params,
            values: &[],
            options: TimePlot::default(),
            model: None,
            time: 0.0,
            record: None,
        }
    }

    /// The value of the lesson's parameter `name`.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.values
            .iter()
            .find(|(n, _)| n == name)
            .map(|&(_, value)| value)
    }
}

/// The figure of `kind` for `input` (whose parameters should be valid;
/// other values give empty or partial curves, never a panic), with about
/// `samples` points along each curve.
pub fn figure(kind: PlotKind, input: &PlotInput, samples: usize) -> Figure {
    let samples = samples.clamp(2, MAX_SAMPLES);
    match kind {
        PlotKind::Response => response::figure(input, samples),
        PlotKind::Overlay => overlay::figure(input, samples),
        PlotKind::Phase => phase::figure(input, samples),
        PlotKind::Roots => roots::figure(input.params, samples),
        PlotKind::Energy => energy::figure(input, samples),
        PlotKind::Simulation => simulation::figure(input, samples),
        PlotKind::Animation => animation::figure(input),
        PlotKind::Record => record::figure(input),
    }
}

/// Empty axes with `caption` saying why there is nothing to draw.
fn nothing(caption: String) -> Figure {
    let range = Range::new(0.0, 1.0);
    Figure {
        x_axis: Axis::new("t", "s", range),
        y_axis: Axis::new("", "—", range),
        curves: Vec::new(),
        guides: Vec::new(),
        markers: Vec::new(),
        equal_aspect: false,
        caption,
    }
}

/// tᵢ = i·span/(n − 1) for i = 0 … n − 1, each computed directly (never
/// accumulated), so the last is exactly `span`; n ≥ 2.
fn times(span: f64, samples: usize) -> impl Iterator<Item = f64> {
    let last = samples.max(2) - 1;
    (0..=last).map(move |i| {
        if i == last {
            span
        } else {
            i as f64 * span / last as f64
        }
    })
}

/// The points (t, f(t)) at the [`times`] over `span`.
fn graph(span: f64, samples: usize, f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    times(span, samples).map(|t| (t, f(t))).collect()
}

/// The points of `figure`'s curve labelled `label` (a test without it fails).
#[cfg(test)]
fn curve<'a>(figure: &'a Figure, label: &str) -> &'a [(f64, f64)] {
    figure
        .curves
        .iter()
        .find(|c| c.label == label)
        .map(|c| c.points.as_slice())
        .unwrap_or_else(|| panic!("no curve {label:?}"))
}

/// A lesson's parameters by name, as [`PlotInput::values`] holds them (tests).
#[cfg(test)]
fn lesson_values(named: &[(&str, f64)]) -> Vec<(String, f64)> {
    named.iter().map(|&(n, v)| (n.to_string(), v)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_run_from_zero_to_the_span_exactly() {
        let t: Vec<f64> = times(0.3, 4).collect();
        assert_eq!(t.len(), 4);
        assert_eq!((t[0], t[3]), (0.0, 0.3));
        assert_eq!(t[1], 0.3 / 3.0);
        assert_eq!(times(1.0, 0).count(), 2);
    }

    #[test]
    fn values_are_found_by_name() {
        let values = vec![("c".to_string(), 21.08), ("l".to_string(), 0.5)];
        let input = PlotInput {
            values: &values,
            ..PlotInput::theory(&Params::REFERENCE)
        };
        assert_eq!(input.value("l"), Some(0.5));
        assert_eq!(input.value("m"), None);
    }
}
