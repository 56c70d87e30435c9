//! The phase portrait: the trajectory (x(t), v(t)) from (x0, v0) over the
//! span the regime needs, spiralling into the origin when the motion decays.

use crate::format;
use crate::physics::{Figures, Response};
use crate::ui::plot::figure::{Axis, Bounds, Curve, Figure, Guide, Marker, Stroke};
use crate::ui::theme::Series;

use super::over_time::Coordinate;
use super::{PlotInput, times};

/// The label of the marker at (x0, v0).
pub const START_LABEL: &str = "start";

pub fn figure(input: &PlotInput, samples: usize) -> Figure {
    let params = input.params;
    let coordinate = Coordinate::of(input.model);
    let response = Response::new(params);
    let span = Figures::new(&response).natural_span;
    let points: Vec<(f64, f64)> = times(span, samples)
        .map(|t| {
            let state = response.state(t);
            (state.x, state.v)
        })
        .collect();
    let x = Bounds::default()
        .with(0.0)
        .with_all(points.iter().map(|p| p.0));
    let v = Bounds::default()
        .with(0.0)
        .with_all(points.iter().map(|p| p.1));
    let label = format!("t: 0 → {} s", format::compact(span));
    Figure {
        x_axis: Axis::new(coordinate.name, coordinate.unit, x.range()),
        y_axis: Axis::new(coordinate.rate, coordinate.rate_unit, v.range()),
        curves: vec![Curve::new(&label, Series::Primary, Stroke::Solid, points)],
        guides: vec![Guide::horizontal(0.0), Guide::vertical(0.0)],
        markers: vec![Marker::new(params.x0, params.v0, START_LABEL)],
        equal_aspect: false,
        caption: String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Params;

    fn figure(params: &Params, samples: usize) -> Figure {
        super::figure(&PlotInput::theory(params), samples)
    }

    #[test]
    fn reference_trajectory_starts_at_the_initial_state_and_spirals_in() {
        let figure = figure(&Params::REFERENCE, 500);
        assert_eq!(figure.x_axis.title(), "x [m]");
        assert_eq!(figure.y_axis.title(), "v [m/s]");
        let points = &figure.curves[0].points;
        assert_eq!(points[0], (0.1, 10.0));
        assert_eq!(figure.markers, [Marker::new(0.1, 10.0, START_LABEL)]);
        // At 1.25 × the 2 % settling time little of the energy is left.
        let energy = |(x, v): (f64, f64)| 0.5 * 0.1 * v * v + 0.5 * 40.0 * x * x;
        let left = energy(*points.last().unwrap()) / energy(points[0]);
        assert!(left < 1e-3, "{left}");
        assert!(figure.curves[0].label.starts_with("t: 0 → "));
        assert!(figure.curves[0].label.ends_with(" s"));
    }
}
