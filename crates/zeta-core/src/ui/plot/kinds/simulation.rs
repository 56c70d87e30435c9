//! The worked example simulated against its own linear equivalent: the
//! pendulum's nonlinear θ(t) against its linearisation about θ = 0 (the
//! lesson's equivalent system m·l², c·(l/2)², k·(l/2)² + m·g·l at the
//! tutorial's geometry, l = 0.5 m), the wheel's y(t) by Runge–Kutta
//! (Dormand–Prince) against the exact closed form, with the largest
//! difference between the two curves drawn as the readout.

use crate::physics::Response;
use crate::physics::examples::Example;
use crate::ui::plot::figure::{Curve, Figure, Stroke};
use crate::ui::theme::Series;

use super::mechanism::Mechanism;
use super::over_time::{self, Coordinate};
use super::{PlotInput, graph, nothing};

/// What the caption says without a model to simulate.
pub const NO_MODEL: &str = "no model to simulate";

pub fn figure(input: &PlotInput, samples: usize) -> Figure {
    let Some(model) = input.model else {
        return nothing(NO_MODEL.to_string());
    };
    let coordinate = Coordinate::of(Some(model));
    let span = over_time::span(&input.options, model.default_t_end());
    let mechanism = Mechanism::new(model, input);
    // Without a model that can be simulated, the lesson's equivalent system.
    let equivalent = mechanism
        .as_ref()
        .map_or(*input.params, Mechanism::equivalent);
    let response = Response::new(&equivalent);
    let reference = graph(span, samples, |t| response.x(t));
    let (simulated_label, reference_label) = labels(model);
    let mut curves = Vec::new();
    let caption = match mechanism {
        Ok(mechanism) => {
            let trajectory = mechanism.trajectory(span, samples);
            let mut caption = readout(coordinate, max_difference(&trajectory.points, &reference));
            if let Some(error) = trajectory.stopped {
                caption.push_str(&format!("  (simulation stopped: {error})"));
            }
            curves.push(Curve::new(
                simulated_label,
                Series::Primary,
                Stroke::Solid,
                trajectory.points,
            ));
            caption
        }
        Err(why) => format!("cannot simulate: {why}"),
    };
    curves.push(Curve::new(
        reference_label,
        Series::Secondary,
        Stroke::Dashed,
        reference,
    ));
    over_time::figure(
        &input.options,
        span,
        coordinate.quantity(),
        curves,
        [],
        caption,
    )
}

/// The legend's names of the simulated and of the reference curve.
fn labels(model: Example) -> (&'static str, &'static str) {
    match model {
        Example::SpringPendulum => ("nonlinear", "linear"),
        Example::BicycleSuspension => ("Runge–Kutta", "exact"),
    }
}

/// max |a − b| over the samples at the same times (both finite); `None`
/// when there are none.
pub fn max_difference(a: &[(f64, f64)], b: &[(f64, f64)]) -> Option<f64> {
    a.iter()
        .zip(b)
        .filter(|(p, q)| p.0 == q.0)
        .map(|(p, q)| (p.1 - q.1).abs())
        .filter(|d| d.is_finite())
        .reduce(f64::max)
}

/// `max |Δθ| = 1.8e-4 rad`: two significant digits, the coordinate's unit.
pub fn readout(coordinate: Coordinate, difference: Option<f64>) -> String {
    let name = coordinate.name;
    match difference {
        Some(0.0) => format!("max |Δ{name}| = 0 {}", coordinate.unit),
        Some(d) => format!("max |Δ{name}| = {d:.1e} {}", coordinate.unit),
        None => format!("max |Δ{name}|: no samples"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::TimePlot;
    use crate::physics::Params;
    use crate::physics::examples::{Bicycle, SpringPendulum};
    use crate::ui::plot::figure::Guide;
    use crate::ui::plot::kinds::{curve, lesson_values};

    /// The figure of `pendulum` in a lesson whose equivalent system is the
    /// tutorial's m·l², c·(l/2)², k·(l/2)² + m·g·l.
    fn pendulum_figure(pendulum: SpringPendulum, options: TimePlot) -> Figure {
        let values = lesson_values(&pendulum.named());
        let SpringPendulum { m, l, k, g, c, .. } = pendulum;
        let params = Params {
            m: m * l * l,
            c: c * l * l / 4.0,
            k: k * l * l / 4.0 + m * g * l,
            x0: pendulum.theta0,
            v0: pendulum.theta_dot0,
        };
        let input = PlotInput {
            params: &params,
            values: &values,
            options,
            model: Some(Example::SpringPendulum),
            time: 0.0,
            record: None,
        };
        figure(&input, 800)
    }

    fn difference(figure: &Figure) -> f64 {
        let (a, b) = (curve(figure, "nonlinear"), curve(figure, "linear"));
        a.iter()
            .zip(b)
            .map(|(p, q)| {
                assert_eq!(p.0, q.0);
                (p.1 - q.1).abs()
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_readout_is_the_largest_difference_of_the_curves_drawn() {
        let figure = pendulum_figure(SpringPendulum::TUTORIAL, TimePlot::default());
        assert_eq!(figure.y_axis.title(), "θ [rad]");
        assert_eq!(figure.x_axis.range.high, 4.0);
        let d = difference(&figure);
        let coordinate = Coordinate::of(Some(Example::SpringPendulum));
        assert_eq!(figure.caption, readout(coordinate, Some(d)));
        assert!(figure.caption.starts_with("max |Δθ| = ") && figure.caption.ends_with(" rad"));
        // Both curves start at θ0 and the linearisation is close at 10°.
        assert_eq!(curve(&figure, "nonlinear")[0], (0.0, 0.175));
        assert_eq!(curve(&figure, "linear")[0], (0.0, 0.175));
        assert!(d > 0.0 && d < 0.01 * 0.175, "{d}");
    }

    #[test]
    fn the_difference_grows_with_the_release_angle() {
        let at = |theta0: f64| {
            difference(&pendulum_figure(
                SpringPendulum {
                    theta0,
                    ..SpringPendulum::TUTORIAL
                },
                TimePlot::default(),
            ))
        };
        let (small, tutorial, large) = (at(0.05), at(0.175), at(0.6));
        assert!(
            small < tutorial && tutorial < large,
            "{small} {tutorial} {large}"
        );
        // The leading nonlinearity is cubic: the relative error grows like θ0².
        assert!(large / 0.6 > 5.0 * tutorial / 0.175);
    }

    #[test]
    fn the_steps_band_instant_and_span_are_drawn() {
        let options = TimePlot {
            band: Some(0.0035),
            at: Some(3.0),
            span: Some(3.5),
        };
        let figure = pendulum_figure(SpringPendulum::TUTORIAL, options);
        assert_eq!(figure.x_axis.range.high, 3.5);
        assert_eq!(curve(&figure, "nonlinear").last().unwrap().0, 3.5);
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
    fn the_linear_curve_is_the_models_own_linearisation() {
        let long = SpringPendulum {
            l: 0.8,
            ..SpringPendulum::TUTORIAL
        };
        let figure = pendulum_figure(long, TimePlot::default());
        // The fixed point stays at (−0.25, −0.25) m: at l = 0.8 m the spring
        // slants at θ = 0, and the tutorial's k_eq is not the model's.
        let tutorial_k = 20.0 * 0.16 + 2.0 * 9.81 * 0.8;
        assert!((long.linearized().k - tutorial_k).abs() > 1e-3);
        let linear = Response::new(&long.linearized());
        for &(t, theta) in curve(&figure, "linear") {
            assert_eq!(theta, linear.x(t));
        }
    }

    #[test]
    fn the_wheel_by_runge_kutta_agrees_with_the_closed_form() {
        let bicycle = Bicycle {
            c1: 100.0,
            ..Bicycle::TUTORIAL
        };
        let values = lesson_values(&bicycle.named());
        let params = bicycle.equivalent();
        let input = PlotInput {
            params: &params,
            values: &values,
            options: TimePlot::default(),
            model: Some(Example::BicycleSuspension),
            time: 0.0,
            record: None,
        };
        let figure = figure(&input, 400);
        assert_eq!(figure.y_axis.title(), "y [m]");
        let (a, b) = (curve(&figure, "Runge–Kutta"), curve(&figure, "exact"));
        let d = max_difference(a, b).unwrap();
        assert!(d < 1e-8, "{d}");
        assert_eq!(
            figure.caption,
            readout(Coordinate::of(input.model), Some(d))
        );
        assert!(figure.caption.ends_with(" m"));
    }

    #[test]
    fn without_a_valid_model_the_linear_curve_stays_and_the_caption_says_why() {
        let input = PlotInput {
            model: Some(Example::SpringPendulum),
            ..PlotInput::theory(&Params::REFERENCE)
        };
        let figure = figure(&input, 50);
        assert_eq!(figure.caption, "cannot simulate: no value for m");
        assert_eq!(figure.curves.len(), 1);
        let none = super::figure(&PlotInput::theory(&Params::REFERENCE), 50);
        assert_eq!(none.caption, NO_MODEL);
    }

    #[test]
    fn readouts_have_two_significant_digits_and_a_unit() {
        let theta = Coordinate::of(Some(Example::SpringPendulum));
        assert_eq!(readout(theta, Some(1.8e-4)), "max |Δθ| = 1.8e-4 rad");
        assert_eq!(readout(Coordinate::X, Some(0.0)), "max |Δx| = 0 m");
        assert_eq!(readout(Coordinate::X, None), "max |Δx|: no samples");
        let nan = [(0.0, f64::NAN)];
        assert_eq!(max_difference(&nan, &[(0.0, 1.0)]), None);
    }
}
