//! Where the free decay is in a record: from the release (the record may
//! start with the system held still, or at rest before a tap) to the point
//! where the decay sinks into the noise floor.

use super::fit::DampedSine;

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
    let mut head = signal[..signal.len().min(HELD_SAMPLES)].to_vec();
    let held = super::noise::median(&mut head);
    let largest = signal.iter().map(|x| (x - held).abs()).fold(0.0, f64::max);
    let threshold = (RELEASE_NOISE_FACTOR * noise_rms).max(RELEASE_RANGE_FRACTION * largest);
    let departs = |x: &f64| (x - held).abs() > threshold;
    signal
        .windows(RELEASE_RUN)
        .position(|run| run.iter().all(departs))
        .unwrap_or(0)
}

/// The index (exclusive) where `model`'s envelope falls to
/// [`NOISE_FLOOR_FRACTION`] of `noise_rms`, or the end of `time`.
pub fn decay_end(model: &DampedSine, noise_rms: f64, time: &[f64]) -> usize {
    let floor = NOISE_FLOOR_FRACTION * noise_rms;
    let amplitude = model.envelope(model.t0);
    if model.decay_rate <= 0.0 || floor <= 0.0 || amplitude <= floor {
        return time.len();
    }
    let t_end = model.t0 + (amplitude / floor).ln() / model.decay_rate;
    time.partition_point(|&t| t <= t_end)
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
        let model = DampedSine {
            t0: 1.0,
            decay_rate: 0.5,
            omega_d: 10.0,
            a: 3.0,
            b: 4.0,
            offset: 0.0,
        };
        let time: Vec<f64> = (0..2000).map(|i| f64::from(i) * 0.01).collect();
        // 5·e^(−0.5(t − 1)) = 0.25·0.02 → t = 1 + 2·ln(1000).
        let end = decay_end(&model, 0.02, &time);
        let t_end = 1.0 + 2.0 * 1000f64.ln();
        assert!(time[end - 1] <= t_end && time[end] > t_end);
        assert_eq!(decay_end(&model, 0.0, &time), time.len());
        assert_eq!(decay_end(&model, 100.0, &time), time.len());
    }
}
