//! Where the energy goes: kinetic ½mv², potential ½kx², their total, and
//! the energy dissipated by the damper, E0 − total = ∫ c·v² dt, over the
//! natural span (or the step's), with the step's instant.

use crate::physics::{Figures, Params, Response};
use crate::ui::plot::figure::{Curve, Figure, Stroke};
use crate::ui::theme::Series;

use super::over_time::{self, Quantity};
use super::{PlotInput, times};

/// Energy in J; the step's band, in the coordinate's unit, is not drawn here.
const ENERGY: Quantity = Quantity {
    name: "E",
    unit: "J",
    band: false,
};

/// The energies at one instant, in J.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Energies {
    kinetic: f64,
    potential: f64,
    total: f64,
    dissipated: f64,
}

impl Energies {
    /// ½mv² and ½kx² at (x, v), with the total and what is missing from `initial`.
    fn at(params: &Params, x: f64, v: f64, initial: f64) -> Energies {
        let kinetic = 0.5 * params.m * v * v;
        let potential = 0.5 * params.k * x * x;
        let total = kinetic + potential;
        Energies {
            kinetic,
            potential,
            total,
            dissipated: initial - total,
        }
    }
}

pub fn figure(input: &PlotInput, samples: usize) -> Figure {
    let params = input.params;
    let response = Response::new(params);
    let span = over_time::span(&input.options, Figures::new(&response).natural_span);
    let initial = Energies::at(params, params.x0, params.v0, 0.0).total;
    let energies: Vec<(f64, Energies)> = times(span, samples)
        .map(|t| {
            let state = response.state(t);
            (t, Energies::at(params, state.x, state.v, initial))
        })
        .collect();
    let curve = |label: &str, series, stroke, pick: fn(&Energies) -> f64| {
        let points = energies.iter().map(|(t, e)| (*t, pick(e))).collect();
        Curve::new(label, series, stroke, points)
    };
    let curves = vec![
        curve("total", Series::Total, Stroke::Solid, |e| e.total),
        curve("kinetic", Series::Kinetic, Stroke::Dashed, |e| e.kinetic),
        curve("potential", Series::Potential, Stroke::Dotted, |e| {
            e.potential
        }),
        curve("dissipated", Series::Dissipated, Stroke::Sparse, |e| {
            e.dissipated
        }),
    ];
    over_time::figure(&input.options, span, ENERGY, curves, [], String::new())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::plot::kinds::curve;

    fn figure(params: &Params, samples: usize) -> Figure {
        super::figure(&PlotInput::theory(params), samples)
    }

    #[test]
    fn reference_energies_are_in_joules_and_start_at_e0() {
        let figure = figure(&Params::REFERENCE, 300);
        assert_eq!(figure.y_axis.title(), "E [J]");
        let labels: Vec<&str> = figure.curves.iter().map(|c| c.label.as_str()).collect();
        assert_eq!(labels, ["total", "kinetic", "potential", "dissipated"]);
        // E0 = ½·0.1·10² + ½·40·0.1² = 5.2 J, all of it in the system at t = 0.
        assert!((curve(&figure, "total")[0].1 - 5.2).abs() < 1e-12);
        assert!((curve(&figure, "kinetic")[0].1 - 5.0).abs() < 1e-12);
        assert!((curve(&figure, "potential")[0].1 - 0.2).abs() < 1e-12);
        assert_eq!(curve(&figure, "dissipated")[0].1, 0.0);
    }

    #[test]
    fn total_plus_dissipated_is_e0() {
        for c in [0.5, 4.0, 8.0, 0.0, -0.5] {
            let params = Params {
                c,
                ..Params::REFERENCE
            };
            let figure = figure(&params, 300);
            let total = curve(&figure, "total");
            let dissipated = curve(&figure, "dissipated");
            for (a, b) in total.iter().zip(dissipated) {
                assert!(
                    ((a.1 + b.1) - 5.2).abs() <= 1e-12 * 5.2,
                    "c = {c}, t = {}",
                    a.0
                );
            }
        }
    }

    #[test]
    fn dissipated_energy_is_the_work_of_the_damper() {
        // ∫0^t c·v² dt by Simpson's rule on a fine grid, against E0 − total.
        let params = Params::REFERENCE;
        let figure = figure(&params, 2001);
        let dissipated = curve(&figure, "dissipated");
        let response = Response::new(&params);
        let (t_end, expected) = *dissipated.last().unwrap();
        let n = 20_000;
        let h = t_end / n as f64;
        let power = |i: usize| {
            let v = response.state(i as f64 * h).v;
            params.c * v * v
        };
        let odd: f64 = (1..n).step_by(2).map(power).sum();
        let even: f64 = (2..n).step_by(2).map(power).sum();
        let work = h / 3.0 * (power(0) + 4.0 * odd + 2.0 * even + power(n));
        assert!((work - expected).abs() < 1e-9 * 5.2, "{work} vs {expected}");
    }

    #[test]
    fn nothing_is_dissipated_without_a_damper() {
        let params = Params {
            c: 0.0,
            ..Params::REFERENCE
        };
        let figure = figure(&params, 300);
        for &(_, d) in curve(&figure, "dissipated") {
            assert!(d.abs() < 1e-12 * 5.2);
        }
    }
}
