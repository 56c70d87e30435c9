//! Single samples that leave the record and come straight back: a glitch of
//! the sensor or the logger, not motion. One such spike, a hundred times the
//! swing, would set every threshold of the identification (the release, the
//! turning points' hysteresis, the fit's scale) to its size.
//!
//! A sample is an outlier when it stands beyond both neighbours, on the
//! same side, by more than [`SPIKE_FACTOR`] times the largest step the rest
//! of the record takes (the 99th percentile of |x_(i+1) − x_i|) and 10
//! noise RMS, while its neighbours agree with each other to within half of
//! that. A sampled oscillation, even at 4 samples a period, never steps
//! more than its own largest step; a tap from rest bends the record but
//! does not come back.

/// How many times the record's largest regular step a spike must stand out.
const SPIKE_FACTOR: f64 = 8.0;
/// … and how many noise RMS.
const SPIKE_NOISE_FACTOR: f64 = 10.0;
/// The quantile of the steps that stands for the largest regular one.
const STEP_QUANTILE: f64 = 0.99;
/// Steps looked at for it (every k-th of a longer record).
const STEP_SAMPLES: usize = 100_000;
/// The most outliers repaired: a record with more is not a clean decay
/// with a few glitches, and is left as it is for the checks to judge.
pub const MAX_OUTLIERS: usize = 10;

/// A sample found to be an outlier, as it was in the record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outlier {
    pub index: usize,
    pub time: f64,
    pub value: f64,
}

/// The isolated spikes of `signal` (at most [`MAX_OUTLIERS`]; none when
/// there are more), given its noise RMS.
pub fn spikes(time: &[f64], signal: &[f64], noise: f64) -> Vec<Outlier> {
    if signal.len() < 5 {
        return Vec::new();
    }
    let stride = (signal.len() / STEP_SAMPLES).max(1);
    let mut steps: Vec<f64> = (0..signal.len() - 1)
        .step_by(stride)
        .map(|i| (signal[i + 1] - signal[i]).abs())
        .collect();
    let rank = ((steps.len() - 1) as f64 * STEP_QUANTILE).round() as usize;
    let (_, &mut largest_step, _) = steps.select_nth_unstable_by(rank, f64::total_cmp);
    let threshold = (SPIKE_FACTOR * largest_step).max(SPIKE_NOISE_FACTOR * noise);
    if !(threshold > 0.0 && threshold.is_finite()) {
        return Vec::new();
    }
    let mut found = Vec::new();
    for i in 1..signal.len() - 1 {
        let (before, here, after) = (signal[i - 1], signal[i], signal[i + 1]);
        let up = (here - before).min(here - after);
        let down = (before - here).min(after - here);
        if up.max(down) > threshold && (after - before).abs() < 0.5 * up.max(down) {
            if found.len() == MAX_OUTLIERS {
                return Vec::new();
            }
            found.push(Outlier {
                index: i,
                time: time[i],
                value: here,
            });
        }
    }
    found
}

/// `signal` with each outlier replaced by the mean of its neighbours.
pub fn repaired(signal: &[f64], outliers: &[Outlier]) -> Vec<f64> {
    let mut repaired = signal.to_vec();
    for outlier in outliers {
        let i = outlier.index;
        repaired[i] = 0.5 * (signal[i - 1] + signal[i + 1]);
    }
    repaired
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine(per_period: f64, count: usize) -> (Vec<f64>, Vec<f64>) {
        let time: Vec<f64> = (0..count).map(|i| i as f64).collect();
        let x = time
            .iter()
            .map(|t| (std::f64::consts::TAU * t / per_period + 0.3).sin())
            .collect();
        (time, x)
    }

    #[test]
    fn a_spike_is_found_and_repaired() {
        let (time, mut x) = sine(50.0, 1000);
        x[400] += 30.0;
        let found = spikes(&time, &x, 0.0);
        assert_eq!(found.len(), 1);
        assert_eq!((found[0].index, found[0].value), (400, x[400]));
        let fixed = repaired(&x, &found);
        assert!((fixed[400] - (x[399] + x[401]) / 2.0).abs() < 1e-15);
        assert_eq!(fixed[399], x[399]);
    }

    #[test]
    fn coarse_sampling_and_a_tap_are_not_spikes() {
        // 4 samples a period steps by up to √2 of the amplitude.
        let (time, x) = sine(4.0, 400);
        assert!(spikes(&time, &x, 0.0).is_empty());
        // At rest, then tapped: a kink, no spike.
        let (time, mut x) = sine(30.0, 600);
        for v in &mut x[..300] {
            *v = 0.0;
        }
        assert!(spikes(&time, &x, 0.0).is_empty());
        // Many spikes are no glitch: left alone.
        let (time, mut x) = sine(50.0, 1000);
        for i in 0..20 {
            x[40 * i + 20] += 30.0;
        }
        assert!(spikes(&time, &x, 0.0).is_empty());
    }
}
