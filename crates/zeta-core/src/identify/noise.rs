//! How large the measurement noise is, before anything is fitted.
//!
//! The fourth difference Δ⁴x_i = x_i − 4x_(i+1) + 6x_(i+2) − 4x_(i+3) + x_(i+4)
//! of white noise of RMS s has RMS √70·s, while a sine sampled n times a
//! period is scaled by (2·sin(π/n))⁴: 0.023 at 16 samples a period, so that
//! even coarsely sampled signal adds little. The estimate is the RMS of the
//! fourth differences in each of up to 32 windows, divided by √70, and the
//! 10th percentile of those: the quietest windows (before the release, in
//! the noise tail) tell the noise. (An RMS rather than a median absolute
//! deviation: quantised records have differences of a few discrete values,
//! whose median deviation can be far off.) It is a rough figure for
//! thresholds (choosing the quietest windows makes it some 10–20 % low, and
//! it errs high for a record of nearly noiseless, coarsely sampled signal);
//! the fit's residual gives the noise for everything after the fit.

const MAX_WINDOWS: usize = 32;
const MIN_WINDOW: usize = 64;
const QUANTILE: f64 = 0.1;

/// The estimated RMS of the noise on `signal` (0 for a noiseless record),
/// from its fourth differences in one pass (nothing is copied).
pub fn rms(signal: &[f64]) -> f64 {
    quietest(signal, |window| {
        let plain = fourth_difference_rms(window, 1.0);
        if plain.is_finite() && plain > 0.0 {
            return plain;
        }
        // Differences beyond 1e154 square to ∞, below 1e-162 to 0: again,
        // scaled by the window's largest sample.
        let largest = window.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if largest > 0.0 && largest.is_finite() {
            largest * fourth_difference_rms(window, 1.0 / largest)
        } else {
            plain
        }
    })
}

/// RMS(Δ⁴(scale·x))/√70 over `window`.
fn fourth_difference_rms(window: &[f64], scale: f64) -> f64 {
    let fourth = window
        .windows(5)
        .map(|w| scale * (w[0] - 4.0 * w[1] + 6.0 * w[2] - 4.0 * w[3] + w[4]));
    let (sum, count) = fourth.fold((0.0, 0usize), |(s, n), d| (s + d * d, n + 1));
    (sum / count.max(1) as f64 / 70.0).sqrt()
}

/// The [`QUANTILE`] of `measure` over up to [`MAX_WINDOWS`] windows of
/// `signal` (0 for fewer than 5 samples).
fn quietest(signal: &[f64], measure: impl Fn(&[f64]) -> f64) -> f64 {
    let usable = signal.len().saturating_sub(4);
    if usable == 0 {
        return 0.0;
    }
    let windows = (usable / MIN_WINDOW).clamp(1, MAX_WINDOWS);
    let size = usable.div_ceil(windows);
    let mut scales: Vec<f64> = (0..windows)
        .map(|w| w * size)
        .filter(|&first| first < usable)
        .map(|first| measure(&signal[first..(first + size + 4).min(signal.len())]))
        .collect();
    scales.sort_by(f64::total_cmp);
    scales[((scales.len() - 1) as f64 * QUANTILE).round() as usize]
}

/// The median of `values` (reordered); 0 for none.
pub fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let middle = values.len() / 2;
    let (_, &mut upper, _) = values.select_nth_unstable_by(middle, f64::total_cmp);
    if values.len() % 2 == 1 {
        upper
    } else {
        let lower = values[..middle].iter().copied().fold(f64::MIN, f64::max);
        (lower + upper) / 2.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn medians() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 3.0, 2.0]), 2.5);
        assert_eq!(median(&mut []), 0.0);
    }

    #[test]
    fn huge_and_tiny_signals_keep_their_noise() {
        let signal = noise(4000, 1.0);
        let one = rms(&signal);
        for scale in [1e300, 1e-300] {
            let scaled: Vec<f64> = signal.iter().map(|v| v * scale).collect();
            assert!((rms(&scaled) / (one * scale) - 1.0).abs() < 1e-9, "{scale}");
        }
    }

    #[test]
    fn a_smooth_signal_has_no_noise() {
        let signal: Vec<f64> = (0..2000).map(|i| (f64::from(i) * 0.01).sin()).collect();
        assert!(rms(&signal) < 1e-4);
        assert_eq!(rms(&[1.0, 2.0]), 0.0);
    }

    /// Nearly normal noise of RMS `rms`: the sum of 12 uniform numbers
    /// from a linear congruential generator, less 6.
    fn noise(count: usize, rms: f64) -> Vec<f64> {
        let mut state: u64 = 12345;
        let mut uniform = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..count)
            .map(|_| rms * ((0..12).map(|_| uniform()).sum::<f64>() - 6.0))
            .collect()
    }

    #[test]
    fn the_quiet_stretch_tells_the_noise() {
        let rms_true = 0.01;
        // Quiet for the first half, then a strong, coarsely sampled sine.
        let signal: Vec<f64> = noise(4000, rms_true)
            .into_iter()
            .enumerate()
            .map(|(i, e)| {
                e + if i >= 2000 {
                    (i as f64 * 0.4).sin()
                } else {
                    0.0
                }
            })
            .collect();
        let estimate = rms(&signal);
        assert!((0.75..1.05).contains(&(estimate / rms_true)), "{estimate}");
    }
}
