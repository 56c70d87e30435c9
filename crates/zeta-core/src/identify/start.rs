//! Where the fit starts: from the turning points of an oscillating record,
//! or, for a record with few of them (heavily damped, critically or
//! overdamped, or buried in noise), from the best of a grid of damping
//! ratios and natural frequencies.

use std::f64::consts::PI;

use super::fit::{FreeDecay, Scaling};
use super::normal::NormalEquations;
use super::peaks::{self, Extremum};

/// Turning points used for the start follow each other half a period
/// apart, within this fraction of the first ones' median spacing.
pub const SPACING_TOLERANCE: f64 = 0.5;
/// The first spacings whose median gives the half period to follow.
const FIRST_SPACINGS: usize = 9;
/// Samples the grid is evaluated on (every k-th of a longer span).
const GRID_SAMPLES: usize = 600;
/// Natural frequencies on the coarse grid, log-spaced from a third of a
/// radian over the span to a quarter of the thinned samples' rate.
const GRID_FREQUENCIES: usize = 28;
/// Damping ratios on the coarse grid: oscillating, near critical, overdamped.
const GRID_ZETAS: [f64; 21] = [
    0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0, 1.05, 1.15, 1.3, 1.6, 2.0, 3.0,
    5.0, 8.0, 14.0,
];
/// The fine grid around the coarse one's best: steps of ωn and ζ, each way.
const FINE_STEPS: i32 = 4;

/// The start from the turning points: ωd from the median of their spacings
/// (half a period; a stray pair from noise does not move it), σ from the
/// weighted line through their ln|y|, and a, b, x̄ solved for those. All of
/// them are used when that median is a half period of the first ones;
/// when it is not (a steady oscillation that takes over later — mains hum —
/// sets it), only the [`regular_run`] from the first. `None` with fewer
/// than two regular ones.
pub fn from_turning_points(
    time: &[f64],
    x: &[f64],
    thin: &dyn Fn(&[f64]) -> Vec<f64>,
    turning: &[Extremum],
) -> Option<FreeDecay> {
    let regular = regular_run(turning);
    if regular.len() < 2 {
        return None;
    }
    let all = median_spacing(turning);
    let used = if is_half_period(all, first_half_period(turning)) {
        turning
    } else {
        regular
    };
    let omega_d = PI / median_spacing(used);
    let decay_rate = (-peaks::log_slope(used)).max(0.0);
    Some(FreeDecay::linear_start(
        &thin(time),
        &thin(x),
        time[0],
        decay_rate,
        omega_d * omega_d,
    ))
}

/// The median time between successive turning points.
fn median_spacing(turning: &[Extremum]) -> f64 {
    let mut spacings: Vec<f64> = turning.windows(2).map(|w| w[1].time - w[0].time).collect();
    super::noise::median(&mut spacings)
}

/// The median of the first [`FIRST_SPACINGS`] spacings.
fn first_half_period(turning: &[Extremum]) -> f64 {
    median_spacing(&turning[..turning.len().min(FIRST_SPACINGS + 1)])
}

/// Whether `spacing` is `half_period` within [`SPACING_TOLERANCE`].
fn is_half_period(spacing: f64, half_period: f64) -> bool {
    (spacing / half_period - 1.0).abs() <= SPACING_TOLERANCE
}

/// The turning points from the first for as long as each follows the one
/// before half a period apart (± [`SPACING_TOLERANCE`] of the median of the
/// first [`FIRST_SPACINGS`] spacings).
pub fn regular_run(turning: &[Extremum]) -> &[Extremum] {
    if turning.len() < 2 {
        return turning;
    }
    let half_period = first_half_period(turning);
    let regular = |w: &[Extremum]| is_half_period(w[1].time - w[0].time, half_period);
    let used = 1 + turning.windows(2).take_while(|w| regular(w)).count();
    &turning[..used]
}

/// The best model on a grid of (ωn, ζ), each with a, b and x̄ solved by
/// linear least squares, over every k-th sample (at most [`GRID_SAMPLES`]):
/// a coarse log grid, then a fine one around its best.
pub fn from_grid(time: &[f64], x: &[f64], scaling: Scaling) -> FreeDecay {
    let stride = (time.len() / GRID_SAMPLES).max(1);
    let t: Vec<f64> = time.iter().step_by(stride).copied().collect();
    let y: Vec<f64> = x
        .iter()
        .step_by(stride)
        .map(|&v| (v - scaling.center) * scaling.scale)
        .collect();
    let t0 = time[0];
    let length = (t[t.len() - 1] - t0).max(f64::MIN_POSITIVE);
    let (low, high) = (0.3 / length, 0.25 * t.len() as f64 / length);
    let ratio = (high / low).powf(1.0 / (GRID_FREQUENCIES - 1) as f64);
    let mut best = (f64::INFINITY, low, 1.0);
    for i in 0..GRID_FREQUENCIES {
        let omega_n = low * ratio.powi(i as i32);
        for zeta in GRID_ZETAS {
            best = better(best, &t, &y, t0, omega_n, zeta);
        }
    }
    let (_, omega_n, zeta) = best;
    for i in -FINE_STEPS..=FINE_STEPS {
        for j in -FINE_STEPS..=FINE_STEPS {
            let fine_omega = omega_n * ratio.powf(f64::from(i) / f64::from(FINE_STEPS + 1));
            let fine_zeta = zeta * 1.12f64.powi(j);
            best = better(best, &t, &y, t0, fine_omega, fine_zeta);
        }
    }
    let (_, omega_n, zeta) = best;
    let model = rates(t0, omega_n, zeta);
    // a, b, x̄ on every sample, in the record's units.
    FreeDecay::linear_start(
        &t,
        &x.iter().step_by(stride).copied().collect::<Vec<f64>>(),
        t0,
        model.decay_rate,
        model.q,
    )
}

/// σ = ζ·ωn and q = ωn²·(1 − ζ²).
fn rates(t0: f64, omega_n: f64, zeta: f64) -> FreeDecay {
    FreeDecay {
        t0,
        decay_rate: zeta * omega_n,
        q: omega_n * omega_n * (1.0 - zeta * zeta),
        a: 0.0,
        b: 0.0,
        offset: 0.0,
    }
}

/// `best` or (ωn, ζ), whichever leaves the smaller residual sum of squares.
fn better(
    best: (f64, f64, f64),
    t: &[f64],
    y: &[f64],
    t0: f64,
    omega_n: f64,
    zeta: f64,
) -> (f64, f64, f64) {
    let model = rates(t0, omega_n, zeta);
    let mut normal = NormalEquations::default();
    for (&time, &value) in t.iter().zip(y) {
        let g = model.value_and_gradient(time).1;
        normal.add([g[2], g[3], g[4]], value);
    }
    let rss = normal.solve().map_or(f64::INFINITY, |solution| {
        normal.residual_sum_of_squares(&solution)
    });
    if rss < best.0 {
        (rss, omega_n, zeta)
    } else {
        best
    }
}
