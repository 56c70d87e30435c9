//! One function per plot kind, each turning the parameters into a
//! [`Figure`]. A new plot is one more file here and one more arm below.

mod energy;
mod overlay;
mod phase;
mod response;
mod roots;

use crate::lesson::schema::PlotKind;
use crate::physics::Params;

use super::figure::{Axis, Figure, Range};

/// The most samples one curve takes, whatever the width asked for.
pub const MAX_SAMPLES: usize = 1 << 14;

/// The figure of `kind` for `params` (which should satisfy
/// [`Params::validate`]; other values give empty or partial curves, never a
/// panic), with about `samples` points along each curve.
pub fn figure(kind: PlotKind, params: &Params, samples: usize) -> Figure {
    let samples = samples.clamp(2, MAX_SAMPLES);
    match kind {
        PlotKind::Response => response::figure(params, samples),
        PlotKind::Overlay => overlay::figure(params, samples),
        PlotKind::Phase => phase::figure(params, samples),
        PlotKind::Roots => roots::figure(params, samples),
        PlotKind::Energy => energy::figure(params, samples),
        PlotKind::Simulation | PlotKind::Animation => not_yet_drawn(),
    }
}

/// Empty axes for the mechanism plots, which are not drawn yet.
fn not_yet_drawn() -> Figure {
    let range = Range::new(0.0, 1.0);
    Figure {
        x_axis: Axis::new("not yet drawn", "—", range),
        y_axis: Axis::new("", "—", range),
        curves: Vec::new(),
        guides: Vec::new(),
        markers: Vec::new(),
        equal_aspect: false,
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
}
