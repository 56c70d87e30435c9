//! Peaks of a decaying oscillation, and the textbook estimate from them: the
//! logarithmic decrement δ = ln(x_k / x_(k+1)) between peaks one period
//! apart, ζ = δ/√(4π² + δ²), ωd = 2π/Td.

use std::f64::consts::PI;

use super::normal::NormalEquations;

/// A turning point of y = signal − offset, refined to sub-sample accuracy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    pub time: f64,
    /// y at the turning point: positive for a maximum, negative for a minimum.
    pub value: f64,
}

/// The turning points of `y` over `time`, one per excursion beyond ±`threshold`
/// (a hysteresis: noise smaller than the threshold makes no extra peak),
/// alternating in sign. An excursion whose largest sample is the first or
/// the last one is left out: its turning point may lie outside the record.
pub fn extrema(time: &[f64], y: &[f64], threshold: f64) -> Vec<Extremum> {
    extrema_about(time, y, 0.0, threshold)
}

/// [`extrema`] of y = x − `rest`, without a copy of the record.
pub fn extrema_about(time: &[f64], x: &[f64], rest: f64, threshold: f64) -> Vec<Extremum> {
    let y = Shifted { x, rest };
    let mut found = Vec::new();
    // The current excursion: its sign, first sample and largest sample.
    let mut current: Option<(bool, usize, usize)> = None;
    // Samples from one excursion's start to the next's: half a period.
    let mut spacing: Option<usize> = None;
    for i in 0..x.len() {
        let value = y.at(i);
        if value.abs() <= threshold {
            continue;
        }
        let above = value > 0.0;
        match current {
            Some((sign, first, best)) if sign == above => {
                if value.abs() > y.at(best).abs() {
                    current = Some((sign, first, i));
                }
            }
            previous => {
                if let Some((_, first, best)) = previous {
                    spacing = Some(i - first);
                    found.extend(refine(time, &y, reach(i - first), best));
                }
                current = Some((above, i, i));
            }
        }
    }
    if let Some((_, first, best)) = current
        && let Some(back) = (best + 1..x.len()).position(|i| y.at(i).abs() <= threshold)
    {
        // The last excursion has no next one to end it: it is as long as
        // the one before (the end of the record may be far away), or,
        // alone, twice its way back from the largest sample.
        let length = spacing.unwrap_or(2 * (best + 1 + back - first));
        found.extend(refine(time, &y, reach(length), best));
    }
    found
}

/// The record seen about its rest value.
struct Shifted<'a> {
    x: &'a [f64],
    rest: f64,
}

impl Shifted<'_> {
    fn at(&self, i: usize) -> f64 {
        self.x[i] - self.rest
    }
}

/// Samples on either side of the largest one that the parabola takes: a
/// quarter of the excursion's length (about an eighth of a period), at
/// least one.
fn reach(length: usize) -> usize {
    (length / 4).max(1)
}

/// The turning point near sample `best`: the vertex of the least-squares
/// parabola through the samples within `reach` of it. A window of about an
/// eighth of a period on either side averages the noise out of the height;
/// its small bias (the x⁴ term of the cosine) is the same fraction for
/// every peak, so it cancels in their ratios.
fn refine(time: &[f64], y: &Shifted<'_>, reach: usize, best: usize) -> Option<Extremum> {
    let len = y.x.len();
    if best == 0 || best + 1 >= len {
        return None;
    }
    let window = best.saturating_sub(reach)..(best + reach + 1).min(len);
    let t0 = time[best];
    let scale = (time[window.end - 1] - time[window.start]).max(f64::MIN_POSITIVE);
    let mut normal = NormalEquations::default();
    for i in window {
        let u = (time[i] - t0) / scale;
        normal.add([1.0, u, u * u], y.at(i));
    }
    let sample = Extremum {
        time: t0,
        value: y.at(best),
    };
    let Some([c0, c1, c2]) = normal.solve() else {
        return Some(sample);
    };
    let vertex = -c1 / (2.0 * c2);
    let curved_right_way = c2 * y.at(best) < 0.0;
    Some(if curved_right_way && vertex.abs() <= 0.5 {
        Extremum {
            time: t0 + vertex * scale,
            value: c0 - c1 * c1 / (4.0 * c2),
        }
    } else {
        sample
    })
}

/// ζ from the logarithmic decrement: δ/√(4π² + δ²).
pub fn zeta_from_decrement(delta: f64) -> f64 {
    delta / (4.0 * PI * PI + delta * delta).sqrt()
}

/// The textbook estimate from successive turning points (peaks and
/// troughs alike, measured from the rest value, half a period apart): with
/// N of them over (N − 1)/2 periods.
#[derive(Debug, Clone, PartialEq)]
pub struct FromPeaks {
    /// The turning points used, in time order, alternating in sign (none or
    /// one when the record has no decrement to show).
    pub peaks: Vec<Extremum>,
    /// Turning points after the last one used whose heights are within the
    /// noise (below the floor [`FromPeaks::new`] was given): a ratio with
    /// one of them would measure the noise, not the decay.
    pub within_noise: usize,
    /// The decrement, from two turning points or more.
    pub decrement: Option<Decrement>,
}

/// The log decrement and what follows from it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decrement {
    /// δ = 2·ln(|x_1| / |x_N|) / (N − 1), from the first and the last.
    pub first_last: f64,
    /// δ = σ·Td from the least-squares line ln|x_k| = α − σ·t_k (weighted
    /// by x_k², as the noise on ln|x_k| is about noise/|x_k|).
    pub fitted: f64,
    /// ζ from the fitted δ.
    pub zeta: f64,
    /// ωd = π·(N − 1) / (t_N − t_1).
    pub omega_d: f64,
}

impl FromPeaks {
    /// The estimate from `peaks` (alternating turning points in time
    /// order) up to the first whose height is below `noise_floor`; without
    /// a decrement when fewer than two stand above it.
    pub fn new(mut peaks: Vec<Extremum>, noise_floor: f64) -> FromPeaks {
        let clear = peaks
            .iter()
            .take_while(|p| p.value.abs() >= noise_floor && p.value != 0.0)
            .count();
        let within_noise = peaks.len() - clear;
        peaks.truncate(clear);
        let decrement = match (peaks.first(), peaks.last()) {
            (Some(first), Some(last)) if peaks.len() >= 2 && last.time > first.time => {
                let halves = (peaks.len() - 1) as f64;
                let period = 2.0 * (last.time - first.time) / halves;
                let fitted = -log_slope(&peaks) * period;
                Some(Decrement {
                    first_last: 2.0 * (first.value / last.value).abs().ln() / halves,
                    fitted,
                    zeta: zeta_from_decrement(fitted),
                    omega_d: 2.0 * PI / period,
                })
            }
            _ => None,
        };
        FromPeaks {
            peaks,
            within_noise,
            decrement,
        }
    }

    /// The number of periods between the first and the last turning point.
    pub fn periods(&self) -> f64 {
        self.peaks.len().saturating_sub(1) as f64 / 2.0
    }
}

/// The slope of ln|value| against time by least squares weighted with
/// value² (the variance of ln|value| is about (noise/value)²).
pub fn log_slope(points: &[Extremum]) -> f64 {
    // Relative weights: heights of 1e300 square to ∞ otherwise.
    let largest = points.iter().fold(0.0f64, |m, p| m.max(p.value.abs()));
    let weight = |p: &Extremum| (p.value / largest).powi(2);
    let total: f64 = points.iter().map(weight).sum();
    let mean_t = points.iter().map(|p| weight(p) * p.time).sum::<f64>() / total;
    let mean_l = points
        .iter()
        .map(|p| weight(p) * p.value.abs().ln())
        .sum::<f64>()
        / total;
    let (mut covariance, mut variance) = (0.0, 0.0);
    for p in points {
        let dt = p.time - mean_t;
        covariance += weight(p) * dt * (p.value.abs().ln() - mean_l);
        variance += weight(p) * dt * dt;
    }
    covariance / variance
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y = e^(−σt)·cos(ωt) at `per_period` samples a period, starting at a
    /// phase so that no peak falls on a sample.
    fn decay(sigma: f64, omega: f64, per_period: usize, periods: usize) -> (Vec<f64>, Vec<f64>) {
        let dt = 2.0 * PI / omega / per_period as f64;
        let time: Vec<f64> = (0..per_period * periods)
            .map(|i| 0.3 * dt + i as f64 * dt)
            .collect();
        let y = time
            .iter()
            .map(|t| (-sigma * t).exp() * (omega * t).cos())
            .collect();
        (time, y)
    }

    #[test]
    fn turning_points_are_refined_between_samples() {
        let (sigma, omega) = (0.0, 2.0 * PI);
        let (time, y) = decay(sigma, omega, 16, 4);
        let found = extrema(&time, &y, 0.1);
        // Maxima at t = 1, 2, 3 (t = 0 and 4 lie outside), minima at 0.5 … 3.5.
        let expected = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5];
        assert_eq!(found.len(), expected.len(), "{found:?}");
        for (e, t) in found.iter().zip(expected) {
            assert!((e.time - t).abs() < 2e-3, "{e:?} vs {t}");
            // cos(2πt) is +1 at whole t, −1 at half.
            let sign = (2.0 * PI * t).cos();
            // The parabola over ±π/4 sits 0.3 % below a cosine's top.
            assert!((e.value / sign - 0.997).abs() < 1e-3, "{e:?}");
        }
    }

    #[test]
    fn the_last_turning_point_is_refined_over_its_own_swing() {
        // Two periods of a cosine, then a long flat tail: the last trough's
        // parabola must not reach into the tail (it used to span it all).
        let (time, mut y) = decay(0.0, 2.0 * PI, 40, 6);
        for (t, v) in time.iter().zip(y.iter_mut()) {
            if *t > 2.7 {
                *v = 0.0;
            }
        }
        let found = extrema(&time, &y, 0.1);
        let last = found.last().unwrap();
        assert!((last.time - 2.5).abs() < 2e-3, "{found:?}");
        assert!((last.value + 0.997).abs() < 2e-3, "{found:?}");
    }

    #[test]
    fn noise_below_the_threshold_makes_no_peak() {
        let time: Vec<f64> = (0..200).map(f64::from).collect();
        let y: Vec<f64> = (0..200)
            .map(|i| if i % 2 == 0 { 0.05 } else { -0.05 })
            .collect();
        assert!(extrema(&time, &y, 0.1).is_empty());
    }

    #[test]
    fn decrement_of_an_exact_decay() {
        let (sigma, omega) = (0.3, 2.0 * PI);
        let (time, y) = decay(sigma, omega, 400, 6);
        let estimate = FromPeaks::new(extrema(&time, &y, 1e-3), 0.0);
        let decrement = estimate.decrement.unwrap();
        // Turning points at 0.5, 1, …, 5.5 periods (the last is cut short).
        assert_eq!(estimate.periods(), 5.0);
        // Turning points of e^(−σt) cos(ωt) lie π/ω apart: δ = σ·2π/ω exactly.
        let delta = sigma * 2.0 * PI / omega;
        assert!((decrement.first_last - delta).abs() < 1e-6, "{estimate:?}");
        assert_eq!(estimate.within_noise, 0);
        // The last turning point below the floor is not used, and counted.
        let last = estimate.peaks.last().unwrap().value.abs();
        let floored = FromPeaks::new(estimate.peaks.clone(), 1.01 * last);
        assert_eq!(floored.peaks.len(), estimate.peaks.len() - 1);
        assert_eq!(floored.within_noise, 1);
        assert!((floored.decrement.unwrap().first_last - delta).abs() < 1e-6);
        assert!((decrement.fitted - delta).abs() < 1e-6, "{estimate:?}");
        assert!((decrement.omega_d - omega).abs() < 1e-6, "{estimate:?}");
        assert!((decrement.zeta - sigma / sigma.hypot(omega)).abs() < 1e-6);
        // Heights of 1e300 weigh as heights of 1 do.
        let huge: Vec<Extremum> = estimate
            .peaks
            .iter()
            .map(|p| Extremum {
                value: p.value * 1e300,
                ..*p
            })
            .collect();
        let huge = FromPeaks::new(huge, 0.0).decrement.unwrap();
        assert!((huge.fitted / decrement.fitted - 1.0).abs() < 1e-12);
    }

    #[test]
    fn zeta_from_decrement_inverts_the_definition() {
        for zeta in [0.001, 0.05, 0.5, 0.9] {
            let delta = 2.0 * PI * zeta / (1.0f64 - zeta * zeta).sqrt();
            assert!((zeta_from_decrement(delta) - zeta).abs() < 1e-14);
        }
    }

    #[test]
    fn one_peak_is_no_decrement() {
        let peak = Extremum {
            time: 1.0,
            value: 1.0,
        };
        let one = FromPeaks::new(vec![peak], 0.0);
        assert_eq!((one.peaks.len(), one.decrement), (1, None));
        assert_eq!(FromPeaks::new(vec![], 0.0).decrement, None);
        assert_eq!(FromPeaks::new(vec![], 0.0).periods(), 0.0);
    }
}
