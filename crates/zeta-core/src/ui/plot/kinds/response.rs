//! x(t) over the span the regime needs (or the step's), with the
//! ±A·e^(−ζωn·t) envelope when the motion is a decaying oscillation, a guide
//! at the 2 % settling time and the step's band and instant.

use crate::physics::{ClosedForm, Figures, Params, Response};
use crate::ui::plot::figure::{Curve, Figure, Guide, Stroke};
use crate::ui::theme::Series;

use super::over_time::{self, Coordinate};
use super::{PlotInput, graph};

/// The legend's name of the envelope.
pub const ENVELOPE_LABEL: &str = "±A·e^(−ζ·ωn·t)";

/// The label of the guide at the 2 % settling time.
pub const SETTLED_LABEL: &str = "ts 2%";

pub fn figure(input: &PlotInput, samples: usize) -> Figure {
    let params = input.params;
    let coordinate = Coordinate::of(input.model);
    let response = Response::new(params);
    let figures = Figures::new(&response);
    let span = over_time::span(&input.options, figures.natural_span);
    let position = graph(span, samples, |t| response.x(t));
    let mut curves = vec![Curve::new(
        &coordinate.of_time(),
        Series::Primary,
        Stroke::Solid,
        position,
    )];
    if let Some(envelope) = envelope(params, span, samples) {
        curves.push(envelope);
    }
    let settled = figures
        .settling_time
        .filter(|&t| t > 0.0 && t <= span)
        .map(|t| Guide::vertical(t).labelled(SETTLED_LABEL));
    over_time::figure(
        &input.options,
        span,
        coordinate.quantity(),
        curves,
        settled,
        String::new(),
    )
}

/// ±A·e^(−σt) as one curve of two pieces, when the roots are complex, c > 0
/// and the system is not at rest (A > 0).
fn envelope(params: &Params, span: f64, samples: usize) -> Option<Curve> {
    let ClosedForm::ComplexPair {
        amplitude,
        decay_rate,
        ..
    } = ClosedForm::new(params)
    else {
        return None;
    };
    if params.c <= 0.0 || amplitude == 0.0 {
        return None;
    }
    let half = graph(span, samples, |t| amplitude * (-decay_rate * t).exp());
    let lower = |(t, a): (f64, f64)| (t, -a);
    let points = half
        .iter()
        .copied()
        .chain([Curve::BREAK])
        .chain(half.iter().copied().map(lower))
        .collect();
    Some(Curve::new(
        ENVELOPE_LABEL,
        Series::Guide,
        Stroke::Dashed,
        points,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::TimePlot;
    use crate::physics::examples::Example;
    use crate::ui::plot::figure::GuideLine;

    fn figure(params: &Params, samples: usize) -> Figure {
        super::figure(&PlotInput::theory(params), samples)
    }

    #[test]
    fn reference_response_has_its_envelope_and_units() {
        let figure = figure(&Params::REFERENCE, 400);
        assert_eq!(figure.x_axis.title(), "t [s]");
        assert_eq!(figure.y_axis.title(), "x [m]");
        let labels: Vec<&str> = figure.curves.iter().map(|c| c.label.as_str()).collect();
        assert_eq!(labels, ["x(t)", ENVELOPE_LABEL]);
        let x = &figure.curves[0];
        assert_eq!(x.points.len(), 400);
        assert_eq!(x.points[0], (0.0, 0.1));
        let span = Figures::new(&Response::new(&Params::REFERENCE)).natural_span;
        assert_eq!(figure.x_axis.range.high, span);
        // The envelope bounds the curve at every sample.
        let envelope = &figure.curves[1];
        assert_eq!(envelope.points.len(), 2 * 400 + 1);
        for (i, &(t, x)) in x.points.iter().enumerate() {
            let (te, upper) = envelope.points[i];
            let (_, lower) = envelope.points[400 + 1 + i];
            assert_eq!(t, te);
            assert!(lower <= x && x <= upper * (1.0 + 1e-12), "t = {t}");
        }
    }

    #[test]
    fn the_settling_time_is_marked_inside_the_span() {
        let figure = figure(&Params::REFERENCE, 100);
        let settling = figure
            .guides
            .iter()
            .find_map(|g| match g.line {
                GuideLine::Vertical(t) => Some(t),
                GuideLine::Horizontal(_) => None,
            })
            .unwrap();
        // natural_span = 1.25 × the 2 % settling time.
        assert!((settling * 1.25 - figure.x_axis.range.high).abs() < 1e-12);
    }

    #[test]
    fn no_envelope_without_oscillation_or_without_damping() {
        for c in [4.0, 8.0, 0.0, -0.5] {
            let params = Params {
                c,
                ..Params::REFERENCE
            };
            let figure = figure(&params, 50);
            assert_eq!(figure.curves.len(), 1, "c = {c}");
        }
    }

    #[test]
    fn at_rest_the_range_is_symmetric_about_zero() {
        let params = Params {
            x0: 0.0,
            v0: 0.0,
            ..Params::REFERENCE
        };
        let figure = figure(&params, 50);
        assert_eq!(figure.curves.len(), 1, "no envelope of amplitude 0");
        assert_eq!(figure.y_axis.range.low, -figure.y_axis.range.high);
        assert!(figure.y_axis.range.high > 0.0);
    }

    #[test]
    fn the_steps_band_instant_and_span_are_drawn() {
        let params = Params {
            m: 0.5,
            c: 21.08 / 4.0,
            k: 20.0 / 4.0 + 2.0 * 9.81 * 0.5,
            x0: 0.175,
            v0: 0.0,
        };
        let input = PlotInput {
            options: TimePlot {
                band: Some(0.0035),
                at: Some(3.0),
                span: Some(4.0),
            },
            model: Some(Example::SpringPendulum),
            ..PlotInput::theory(&params)
        };
        let figure = super::figure(&input, 200);
        assert_eq!(figure.y_axis.title(), "θ [rad]");
        assert_eq!(figure.curves[0].label, "θ(t)");
        assert_eq!(figure.x_axis.range.high, 4.0);
        assert_eq!(figure.curves[0].points.last().unwrap().0, 4.0);
        assert!(
            figure
                .guides
                .contains(&Guide::horizontal(0.0035).labelled("±0.0035 rad"))
        );
        assert!(figure.guides.contains(&Guide::horizontal(-0.0035)));
        assert!(
            figure
                .guides
                .contains(&Guide::vertical(3.0).labelled("t = 3 s"))
        );
    }

    #[test]
    fn the_wheel_is_plotted_as_y_in_metres() {
        let input = PlotInput {
            model: Some(Example::BicycleSuspension),
            ..PlotInput::theory(&Params::REFERENCE)
        };
        assert_eq!(super::figure(&input, 20).y_axis.title(), "y [m]");
    }
}
