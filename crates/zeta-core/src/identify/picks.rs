//! The textbook estimate from peaks a student picks by hand: with the first
//! and last pick n periods apart, δ = (1/n)·ln(x_first/x_last),
//! ζ = δ/√(4π² + δ²), ωd = 2π/T_d with T_d = (t_last − t_first)/n, and
//! ωn = ωd/√(1 − ζ²). Heights x are measured from the record's rest value.

use std::f64::consts::PI;

use super::Record;
use super::peaks::{self, Extremum, FromPeaks, zeta_from_decrement};

/// Turning points count when they stand out by this fraction of the
/// record's largest |value| (ten times a lesson record's noise).
const TURNING_FRACTION: f64 = 0.01;

/// The sample indices nearest the turning points of the record about `rest`, in time order.
pub fn turning_points(record: &Record, rest: f64) -> Vec<usize> {
    turns(record, rest)
        .iter()
        .map(|turn| nearest_sample(&record.time, turn.time))
        .collect()
}

/// The turning points of the record's y = signal − `rest` beyond
/// [`TURNING_FRACTION`] of its largest |y|.
fn turns(record: &Record, rest: f64) -> Vec<Extremum> {
    let y: Vec<f64> = record.signal.iter().map(|x| x - rest).collect();
    let largest = y.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    peaks::extrema(&record.time, &y, TURNING_FRACTION * largest)
}

/// The index of the sample of `time` (increasing) nearest to `t`.
fn nearest_sample(time: &[f64], t: f64) -> usize {
    let after = time.partition_point(|&s| s < t).min(time.len() - 1);
    match after {
        0 => 0,
        i if t - time[i - 1] < time[i] - t => i - 1,
        i => i,
    }
}

/// The record's damped period T_d from its turning points about `rest`, s; `None`
/// when it has fewer than two.
pub fn period(record: &Record, rest: f64) -> Option<f64> {
    FromPeaks::new(turns(record, rest), 0.0)
        .decrement
        .map(|decrement| 2.0 * PI / decrement.omega_d)
}

/// What the picks give, as the textbook computes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Picked {
    /// Periods between the first and the last pick, to the nearest half.
    pub periods: f64,
    /// δ = (1/n)·ln(x_first/x_last).
    pub decrement: f64,
    /// ζ = δ/√(4π² + δ²).
    pub zeta: f64,
    /// ωd = 2π·n/(t_last − t_first), rad/s.
    pub omega_d: f64,
    /// ωn = ωd/√(1 − ζ²), rad/s.
    pub omega_n: f64,
}

/// The estimate from the samples `picks` of `record` (any order), heights
/// measured from `rest`, whose damped period is about `period`; `None` with
/// fewer than two picks, less than half a period between the first and the
/// last, or a pick at the rest value.
pub fn from_picks(record: &Record, rest: f64, picks: &[usize], period: f64) -> Option<Picked> {
    let first = *picks.iter().min()?;
    let last = *picks.iter().max()?;
    let x_first = record.signal.get(first)? - rest;
    let x_last = record.signal.get(last)? - rest;
    let span = record.time[last] - record.time[first];
    let periods = (2.0 * span / period).round() / 2.0;
    if periods < 0.5 || x_first == 0.0 || x_last == 0.0 {
        return None;
    }
    let decrement = (x_first / x_last).abs().ln() / periods;
    let zeta = zeta_from_decrement(decrement);
    let omega_d = 2.0 * PI * periods / span;
    Some(Picked {
        periods,
        decrement,
        zeta,
        omega_d,
        omega_n: omega_d / (1.0 - zeta * zeta).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x = e^(−σt)·cos(ωd t) at 50 samples a period, ζ = 0.05, ωn = 2π.
    fn decay() -> Record {
        let (zeta, omega_n) = (0.05_f64, 2.0 * PI);
        let omega_d = omega_n * (1.0 - zeta * zeta).sqrt();
        let time: Vec<f64> = (0..400)
            .map(|i| i as f64 * (2.0 * PI / omega_d) / 50.0)
            .collect();
        let signal = time
            .iter()
            .map(|&t| (-zeta * omega_n * t).exp() * (omega_d * t).cos())
            .collect();
        Record {
            time,
            signal,
            signal_name: None,
        }
    }

    #[test]
    fn turning_points_alternate_half_a_period_apart() {
        let record = decay();
        let turns = turning_points(&record, 0.0);
        assert_eq!(turns[..4], [25, 50, 75, 100]);
        assert!(record.signal[turns[0]] < 0.0 && record.signal[turns[1]] > 0.0);
        let period = period(&record, 0.0).unwrap();
        assert!(
            (period * 50.0 / (record.time[50]) - 50.0).abs() < 0.01,
            "{period}"
        );
    }

    #[test]
    fn picks_two_periods_apart_give_the_decrement_zeta_and_omega_n() {
        let record = decay();
        let period = period(&record, 0.0).unwrap();
        let picked = from_picks(&record, 0.0, &[150, 50], period).unwrap();
        assert_eq!(picked.periods, 2.0);
        let delta = 2.0 * PI * 0.05 / (1.0 - 0.05_f64.powi(2)).sqrt();
        assert!(
            (picked.decrement - delta).abs() < 1e-9,
            "{}",
            picked.decrement
        );
        assert!((picked.zeta - 0.05).abs() < 1e-9);
        assert!((picked.omega_n - 2.0 * PI).abs() < 1e-9);
        // A peak and the trough after it are half a period apart.
        let half = from_picks(&record, 0.0, &[50, 75], period).unwrap();
        assert_eq!(half.periods, 0.5);
        assert!((half.decrement - delta).abs() < 1e-9);
    }

    #[test]
    fn heights_are_measured_from_the_rest_value() {
        let mut record = decay();
        let period = period(&record, 0.0).unwrap();
        let about_zero = from_picks(&record, 0.0, &[50, 150], period).unwrap();
        record.signal.iter_mut().for_each(|x| *x += 12.5);
        assert_eq!(turning_points(&record, 12.5), turning_points(&decay(), 0.0));
        let about_rest = from_picks(&record, 12.5, &[50, 150], period).unwrap();
        assert!((about_rest.decrement - about_zero.decrement).abs() < 1e-12);
        let from_zero = from_picks(&record, 0.0, &[50, 150], period).unwrap();
        assert!(from_zero.decrement < 0.2 * about_zero.decrement);
    }

    #[test]
    fn fewer_than_two_picks_or_too_close_give_nothing() {
        let record = decay();
        assert_eq!(from_picks(&record, 0.0, &[], 1.0), None);
        assert_eq!(from_picks(&record, 0.0, &[50], 1.0), None);
        assert_eq!(from_picks(&record, 0.0, &[50, 52], 1.0), None);
    }
}
