//! The three regimes overlaid for the current m, k, x0 and v0: an
//! underdamped, a critically damped and an overdamped curve, one of which is
//! always the student's own (the other two take ζ = 0.125, 1 or 2), over
//! the span the slowest needs (or the step's), with the step's guides.

use crate::format;
use crate::physics::{Derived, Figures, Params, Regime, Response};
use crate::ui::plot::figure::{Curve, Figure, Stroke};
use crate::ui::theme::Series;

use super::over_time::{self, Coordinate};
use super::{PlotInput, graph};

/// The damping ratios shown when the student's own curve is another regime.
pub const UNDERDAMPED_ZETA: f64 = 0.125;
pub const CRITICAL_ZETA: f64 = 1.0;
pub const OVERDAMPED_ZETA: f64 = 2.0;

pub fn figure(input: &PlotInput, samples: usize) -> Figure {
    let coordinate = Coordinate::of(input.model);
    let regimes = regimes(input.params);
    let natural = regimes
        .iter()
        .map(|p| Figures::new(&Response::new(p)).natural_span)
        .fold(f64::NAN, f64::max);
    let span = over_time::span(&input.options, natural);
    let slots = [
        (Series::Underdamped, Stroke::Solid),
        (Series::Critical, Stroke::Dashed),
        (Series::Overdamped, Stroke::Dotted),
    ];
    let curves: Vec<Curve> = regimes
        .iter()
        .zip(slots)
        .map(|(p, (series, stroke))| {
            let response = Response::new(p);
            let points = graph(span, samples, |t| response.x(t));
            Curve::new(&label(p), series, stroke, points)
        })
        .collect();
    over_time::figure(
        &input.options,
        span,
        coordinate.quantity(),
        curves,
        [],
        String::new(),
    )
}

/// The parameters of the three curves, in the order under-, critically and
/// overdamped: the student's own in its slot, the others with c = ζ·c_cr.
/// Undamped and unstable motion take the underdamped slot.
pub fn regimes(params: &Params) -> [Params; 3] {
    let c_cr = Derived::new(params).c_cr;
    let with_zeta = |zeta: f64| Params {
        c: zeta * c_cr,
        ..*params
    };
    match Derived::new(params).regime {
        Regime::CriticallyDamped => [
            with_zeta(UNDERDAMPED_ZETA),
            *params,
            with_zeta(OVERDAMPED_ZETA),
        ],
        Regime::Overdamped => [
            with_zeta(UNDERDAMPED_ZETA),
            with_zeta(CRITICAL_ZETA),
            *params,
        ],
        Regime::Undamped | Regime::Underdamped | Regime::Unstable => [
            *params,
            with_zeta(CRITICAL_ZETA),
            with_zeta(OVERDAMPED_ZETA),
        ],
    }
}

/// `ζ=0.125 underdamped`: the damping ratio (with the decimals that tell it
/// from 1) and the regime's whole name, so that no curve is known by its
/// colour alone and a CSV of the curves names each series in full.
fn label(params: &Params) -> String {
    let d = Derived::new(params);
    let zeta = if format::number(d.zeta) == format::number(1.0) && d.zeta != 1.0 {
        format::damping_ratio(d.zeta)
    } else {
        format::compact(d.zeta)
    };
    format!("ζ={zeta} {}", d.regime)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::plot::kinds::curve;

    fn figure(params: &Params, samples: usize) -> Figure {
        super::figure(&PlotInput::theory(params), samples)
    }

    fn labels(figure: &Figure) -> Vec<&str> {
        figure.curves.iter().map(|c| c.label.as_str()).collect()
    }

    fn with_c(c: f64) -> Params {
        Params {
            c,
            ..Params::REFERENCE
        }
    }

    #[test]
    fn reference_overlay_names_each_regime_with_its_zeta() {
        let figure = figure(&Params::REFERENCE, 200);
        assert_eq!(
            labels(&figure),
            [
                "ζ=0.125 underdamped",
                "ζ=1 critically damped",
                "ζ=2 overdamped"
            ]
        );
        assert_eq!(figure.y_axis.title(), "x [m]");
        assert_eq!(figure.x_axis.title(), "t [s]");
        for curve in &figure.curves {
            assert_eq!(curve.points[0], (0.0, 0.1), "{}", curve.label);
        }
    }

    #[test]
    fn the_students_curve_is_always_among_the_three() {
        for (c, expected) in [
            (0.5, "ζ=0.125 underdamped"),
            (1.0, "ζ=0.25 underdamped"),
            (4.0, "ζ=1 critically damped"),
            (8.0, "ζ=2 overdamped"),
            (20.0, "ζ=5 overdamped"),
            (0.0, "ζ=0 undamped"),
            (-0.5, "ζ=-0.125 unstable"),
        ] {
            let params = with_c(c);
            let figure = figure(&params, 100);
            assert!(
                labels(&figure).contains(&expected),
                "c = {c}: {:?}",
                labels(&figure)
            );
            let own = Response::new(&params);
            for &(t, x) in curve(&figure, expected) {
                assert_eq!(x, own.x(t), "c = {c}, t = {t}");
            }
        }
    }

    #[test]
    fn a_ratio_next_to_one_is_not_rounded_to_one() {
        let c_cr = Derived::new(&Params::REFERENCE).c_cr;
        let figure = figure(&with_c(0.9999999 * c_cr), 10);
        let label = &figure.curves[0].label;
        assert!(
            label.starts_with("ζ=0.9999999") && label.ends_with(" underdamped"),
            "{label}"
        );
    }

    #[test]
    fn the_span_lets_every_curve_settle() {
        let figure = figure(&Params::REFERENCE, 10);
        let span = figure.x_axis.range.high;
        for p in regimes(&Params::REFERENCE) {
            let settling = Figures::new(&Response::new(&p)).settling_time.unwrap();
            assert!(settling < span);
        }
    }
}
