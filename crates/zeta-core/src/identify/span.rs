//! Where the free decay is in a record: from the release (the record may
//! start with the system held still, or at rest before a tap) to the point
//! where the decay sinks into the noise floor.

use super::fit::FreeDecay;

/// Samples at the start whose median is the level the system is held at.
const HELD_SAMPLES: usize = 5;
/// Consecutive samples that must all depart from it: a release moves the
/// signal away for a quarter period or more, a noise spike does not.
const RELEASE_RUN: usize = 3;
/// The release is the first sample that leaves the held level by more than
/// this many noise RMS …
const RELEASE_NOISE_FACTOR: f64 = 6.0;
/// … and by more than this fraction of the largest departure from it.
const RELEASE_RANGE_FRACTION: f64 = 0.02;
/// The decay has sunk into the noise when its envelope falls to this
/// fraction of the noise RMS: the samples beyond carry about 1 % of what the
/// record tells about the decay rate (its information ∝ τ²·e^(−2στ)).
pub const NOISE_FLOOR_FRACTION: f64 = 0.25;

/// The index of the first sample after the release: the first of
/// [`RELEASE_RUN`] in a row that depart from the starting level by more than
/// the noise could explain. Samples
/// before it are the system held still (or at rest); starting the fit a
/// little after the true release loses a fraction of a period, starting
/// before it would fit a model the held samples do not follow.
pub fn release(signal: &[f64], noise_rms: f64) -> usize {
    let (held, threshold) = held_level(signal, noise_rms);
    let departs = |x: &f64| (x - held).abs() > threshold;
    signal
        .windows(RELEASE_RUN)
        .position(|run| run.iter().all(departs))
        .unwrap_or(0)
}

/// A hold lasts at least this many samples …
const HOLD_SAMPLES: usize = 20;
/// … and this fraction of the samples after the first departure.
const HOLD_FRACTION: f64 = 0.02;
/// The motion after a hold spans at least this fraction of the record's range.
const HOLD_RELEASE_SPAN: f64 = 0.5;

/// The index of the first sample of the free decay: the [`release`], or,
/// when the record was at rest, then pulled and held away from rest
/// before the release (rest → pull → hold → release), the release from
/// that hold. A hold is a run of samples (at least [`HOLD_SAMPLES`] and
/// [`HOLD_FRACTION`] of the rest) within the release threshold of its level,
/// without drift beyond the noise's, at a level away from both the start's
/// and the end's, reached without going beyond it or through the end's
/// level (a decay swings about its rest, a pull does not), and left by a
/// motion that spans half the record's range at least.
pub fn start(signal: &[f64], noise_rms: f64) -> usize {
    let first = release(signal, noise_rms);
    hold_release(signal, first, noise_rms).unwrap_or(first)
}

/// The release from a hold after `first`, if the record has one.
fn hold_release(signal: &[f64], first: usize, noise_rms: f64) -> Option<usize> {
    let (held, band) = held_level(signal, noise_rms);
    let end_level =
        super::noise::median(&mut signal[signal.len().saturating_sub(HELD_SAMPLES)..].to_vec());
    let (low, high) = signal
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    let range = high - low;
    let shortest = HOLD_SAMPLES.max((HOLD_FRACTION * (signal.len() - first) as f64) as usize);
    let is_hold = |run: std::ops::Range<usize>| {
        let x = &signal[run.clone()];
        let n = x.len() as f64;
        let level = x.iter().sum::<f64>() / n;
        let away = (level - held).abs() > band && (level - end_level).abs() > band;
        // Neither beyond the hold's level nor through the end's on the way
        // there: the first half-swing of a decay from a held start crosses
        // the rest level to a turning point that may look still.
        let side = (held - level).signum();
        let beyond_rest = (level - end_level).signum();
        let uncrossed = signal[first..run.start]
            .iter()
            .all(|&v| side * (v - level) >= -band && beyond_rest * (v - end_level) >= -band);
        // The least-squares drift over the run (but its last tenth, where
        // the release may have begun) against what noise allows.
        let still = &x[..x.len() - (x.len() / 10).max(1)];
        let m = still.len() as f64;
        let mean = still.iter().sum::<f64>() / m;
        let middle = (m - 1.0) / 2.0;
        let (mut moment, mut spread) = (0.0, 0.0);
        for (i, &v) in still.iter().enumerate() {
            let d = i as f64 - middle;
            moment += d * (v - mean);
            spread += d * d;
        }
        let drift = (moment / spread * m).abs();
        let flat = drift <= 5.0 * noise_rms * (12.0 / m).sqrt() + 1e-9 * range;
        let after = signal[run.end..]
            .iter()
            .fold(0.0f64, |m, &v| m.max((v - level).abs()));
        away && uncrossed && flat && after >= HOLD_RELEASE_SPAN * range
    };
    let mut run_start = first;
    let (mut lo, mut hi) = (signal[first], signal[first]);
    for i in first + 1..signal.len() {
        let v = signal[i];
        if hi.max(v) - lo.min(v) <= 2.0 * band {
            (lo, hi) = (lo.min(v), hi.max(v));
            continue;
        }
        if i - run_start >= shortest && is_hold(run_start..i) {
            return Some(run_start + release(&signal[run_start..], noise_rms));
        }
        run_start = i;
        (lo, hi) = (v, v);
    }
    None
}

/// The level at the start (the median of the first [`HELD_SAMPLES`]) and
/// the departure from it that counts as motion.
fn held_level(signal: &[f64], noise_rms: f64) -> (f64, f64) {
    let mut head = signal[..signal.len().min(HELD_SAMPLES)].to_vec();
    let held = super::noise::median(&mut head);
    let largest = signal.iter().map(|x| (x - held).abs()).fold(0.0, f64::max);
    (
        held,
        (RELEASE_NOISE_FACTOR * noise_rms).max(RELEASE_RANGE_FRACTION * largest),
    )
}

/// The index (exclusive) after which `model`'s bound on |x − x̄| stays
/// below [`NOISE_FLOOR_FRACTION`] of `noise_rms` (for a damped sine, where
/// its envelope falls to it), or the end of `time`.
pub fn decay_end(model: &FreeDecay, noise_rms: f64, time: &[f64]) -> usize {
    let floor = NOISE_FLOOR_FRACTION * noise_rms;
    if model.slowest_rate() <= 0.0 || floor <= 0.0 || model.amplitude() <= floor {
        return time.len();
    }
    // The bound only falls after `falling_from`: search there.
    let from = time.partition_point(|&t| t < model.falling_from());
    from + time[from..].partition_point(|&t| model.bound(t) >= floor)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_release_is_where_the_held_level_is_left() {
        // Held at 1 for 100 samples, then a cosine decay from there.
        let signal: Vec<f64> = (0..400)
            .map(|i| {
                if i < 100 {
                    1.0
                } else {
                    (f64::from(i - 100) * 0.2).cos()
                }
            })
            .collect();
        let start = release(&signal, 0.0);
        // cos(0.2·j) first falls 0.04 below 1 at j = 2 (1 − cos 0.4 = 0.079).
        assert_eq!(start, 102);
        // A record that starts moving starts within a few samples: the held
        // level is then cos(0.4), the median of the first five, and j = 2
        // sits on it; j = 3, 4, 5 are the first three in a row away from it.
        assert_eq!(release(&signal[100..], 0.0), 3);
    }

    #[test]
    fn a_pull_and_a_hold_before_the_release_are_passed_over() {
        // At rest (0) for 100 samples, pulled to 1 over 20, held for 200,
        // released into a decaying cosine about 0.
        let signal: Vec<f64> = (0..800)
            .map(|i| match i {
                0..100 => 0.0,
                100..120 => f64::from(i - 100) / 20.0,
                120..320 => 1.0,
                _ => (-0.01 * f64::from(i - 320)).exp() * (0.2 * f64::from(i - 320)).cos(),
            })
            .collect();
        assert_eq!(release(&signal, 0.0), 101);
        // As released from the hold: j = 2 is the first 2 % below 1.
        assert_eq!(start(&signal, 0.0), 322);
        // A record held from its start, and one tapped from rest, are as before.
        assert_eq!(start(&signal[120..], 0.0), release(&signal[120..], 0.0));
        // A slow, smooth return is no hold: overdamped from 1 to 0.
        let smooth: Vec<f64> = (0..800)
            .map(|i| {
                if i < 100 {
                    1.0
                } else {
                    (-0.005 * f64::from(i - 100)).exp()
                }
            })
            .collect();
        assert_eq!(start(&smooth, 0.0), release(&smooth, 0.0));
    }

    #[test]
    fn a_tap_from_rest_is_found_at_the_tap() {
        let signal: Vec<f64> = (0..300)
            .map(|i| {
                if i < 150 {
                    0.0
                } else {
                    (f64::from(i - 150) * 0.3).sin()
                }
            })
            .collect();
        assert_eq!(release(&signal, 0.0), 151);
        assert_eq!(start(&signal, 0.0), 151);
    }

    #[test]
    fn noise_raises_the_threshold() {
        let signal: Vec<f64> = (0..200)
            .map(|i| {
                if i < 100 {
                    if i % 2 == 0 { 0.05 } else { -0.05 }
                } else {
                    1.0
                }
            })
            .collect();
        assert_eq!(release(&signal, 0.05), 100);
    }

    #[test]
    fn the_decay_ends_where_the_envelope_meets_the_floor() {
        let model = FreeDecay::oscillating(1.0, 0.5, 10.0, 3.0, 40.0, 0.0);
        let time: Vec<f64> = (0..2000).map(|i| f64::from(i) * 0.01).collect();
        // 5·e^(−0.5(t − 1)) = 0.25·0.02 → t = 1 + 2·ln(1000).
        let end = decay_end(&model, 0.02, &time);
        let t_end = 1.0 + 2.0 * 1000f64.ln();
        assert!(time[end - 1] <= t_end && time[end] > t_end);
        assert_eq!(decay_end(&model, 0.0, &time), time.len());
        assert_eq!(decay_end(&model, 100.0, &time), time.len());
        // Overdamped, roots −0.5 and −2.5: the slow exponential's
        // 1·e^(−0.5(t − 1)) meets the floor (the fast one long gone).
        let over = FreeDecay {
            q: -1.0,
            decay_rate: 1.5,
            a: 1.0,
            b: 1.0,
            ..model
        };
        let end = decay_end(&over, 0.02, &time);
        let t_end = 1.0 + 2.0 * 200f64.ln();
        assert!((time[end - 1] - t_end).abs() < 0.02, "{}", time[end - 1]);
    }
}
