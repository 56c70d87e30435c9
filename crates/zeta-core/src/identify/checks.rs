//! The checks a careful experimenter makes before trusting a fit's
//! intervals: the residuals of a good fit look like the record's own noise
//! (as large, uncorrelated, changing sign as often as chance has it), and
//! the record is what the model assumes (not clipped, not frozen, released
//! once, sampled well above the Nyquist limit).
//!
//! A failed check is a [`Warning`]: a short sentence naming what was seen
//! and what to do. Correlated residuals also widen the intervals (see
//! [`Checks::widening`]).

use std::f64::consts::PI;
use std::fmt;

use super::fit::{Fit, FreeDecay};
use super::peaks::Extremum;
use crate::format::compact;

/// The residual RMS may be this many times the record's noise before the
/// fit is said not to describe the record.
const MISFIT_RATIO: f64 = 2.0;
/// Residuals correlated beyond this (lag 1), with a runs test below
/// [`RUNS_Z`], are reported: coloured noise or a model that misses something.
const CORRELATED: f64 = 0.3;
const RUNS_Z: f64 = -3.0;
/// Samples at the record's extreme value, with the fit beyond it by more
/// than [`CLIP_NOISE_FACTOR`] × the noise, that make a clipped record.
const CLIPPED_SAMPLES: usize = 3;
const CLIP_NOISE_FACTOR: f64 = 3.0;
/// The most samples at an extreme value looked at.
const CLIP_CANDIDATES: usize = 10_000;
/// A tail of equal samples this long (and this fraction of the record) at
/// a value away from the rest value is a frozen or dead logger …
const FROZEN_SAMPLES: usize = 10;
const FROZEN_FRACTION: f64 = 0.01;
/// … away by more than this many noise RMS.
const FROZEN_NOISE_FACTOR: f64 = 3.0;
/// A turning point this many times higher than the one before, and this
/// many noise RMS high, is a second release.
const GROWTH: f64 = 1.5;
const GROWTH_NOISE_FACTOR: f64 = 20.0;
/// Fewer samples a period than this is within a factor 3 of Nyquist (2).
const NYQUIST_MARGIN: f64 = 6.0;

/// A failed check: what was seen, and what to do about it.
#[derive(Debug, Clone, PartialEq)]
pub enum Warning {
    /// The residuals are much larger than the record's noise.
    Misfit { ratio: f64, noise: f64 },
    /// The residuals are correlated from sample to sample.
    Correlated {
        lag1: f64,
        runs_z: f64,
        widening: f64,
    },
    /// Samples sit at the record's extreme value where the fit goes beyond it.
    Clipped {
        level: f64,
        samples: usize,
        /// The first sample after the last clipped one.
        clear_from: f64,
    },
    /// The record ends in a run of one value away from the rest value.
    FrozenTail {
        value: f64,
        from: f64,
        samples: usize,
        /// The time of the last sample before the run.
        until: f64,
    },
    /// A turning point much higher than the one before.
    SecondRelease { after: f64, growth: f64 },
    /// Too few samples a period.
    NearNyquist { samples_per_period: f64 },
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Warning::Misfit { ratio, noise } => write!(
                f,
                "the residual RMS is {ratio:.1} times the record's own noise ({}, from its \
                 sample-to-sample differences): the damped sine does not describe the record \
                 (clipping, a knock, friction, drift or a second mode); look at it with --plot \
                 and fit its clean part with --from and --to",
                compact(noise)
            ),
            Warning::Correlated {
                lag1,
                runs_z,
                widening,
            } => write!(
                f,
                "the residuals are correlated from one sample to the next (lag-1 ρ = {lag1:.2}, \
                 runs test z = {runs_z:.1}): coloured noise, or motion the model misses; the \
                 intervals are widened ×{widening:.2} as for coloured noise, but look at the \
                 record with --plot"
            ),
            Warning::Clipped {
                level,
                samples,
                clear_from,
            } => write!(
                f,
                "the record is clipped: {samples} samples sit at its extreme value {} where \
                 the fit goes beyond it (a sensor or an ADC at the end of its range); fit the \
                 swings that stay inside the range with --from {}",
                compact(level),
                compact(clear_from)
            ),
            Warning::FrozenTail {
                value,
                from,
                samples,
                until,
            } => {
                let what = if value == 0.0 {
                    "all 0: a logger that stopped"
                } else {
                    "one value: a logger that froze on its last reading"
                };
                write!(
                    f,
                    "the record is frozen from t = {}: its last {samples} samples are {what}; \
                     the span ends before them (as --to {} would), but check the logger",
                    compact(from),
                    compact(until)
                )
            }
            Warning::SecondRelease { after, growth } => write!(
                f,
                "the swing grows again after t = {} (×{growth:.1} from one turning point to the \
                 next: a second release or a knock); the span ends there (as --to {} would), \
                 and --from fits the next decay",
                compact(after),
                compact(after)
            ),
            Warning::NearNyquist { samples_per_period } => write!(
                f,
                "{samples_per_period:.1} samples a period is within a factor 3 of the Nyquist \
                 limit (2 a period), where a faster oscillation's alias looks the same; record \
                 at a higher sample rate (20 or more samples a period)"
            ),
        }
    }
}

/// What the checks found.
#[derive(Debug, Clone, PartialEq)]
pub struct Checks {
    /// The record's own noise RMS, from its sample-to-sample differences
    /// ([`super::noise::rms`]).
    pub noise: f64,
    /// The fit's residual RMS over that noise (0 for a noiseless record).
    pub residual_to_noise: f64,
    /// The lag-1 autocorrelation of the residuals.
    pub lag1: f64,
    /// The runs test of their signs (z; about ±2 for noise).
    pub runs_z: f64,
    /// Samples a damped period (none when the fit does not oscillate).
    pub samples_per_period: Option<f64>,
    /// The factor the intervals' half-widths are multiplied by for
    /// correlated residuals (1 when they are not): √(S(ωd)/S_white), the
    /// spectrum at ωd of AR(1) noise with the residuals' lag-1 correlation
    /// ρ against white noise of the same variance, (1 − ρ²)/(1 − 2ρ·cos ωdΔt + ρ²)
    /// (at zero frequency, (1 + ρ)/(1 − ρ), for a decay that does not oscillate).
    pub widening: f64,
    pub warnings: Vec<Warning>,
}

impl Checks {
    /// Whether the fit passed every check (its intervals can be trusted).
    pub fn sound(&self) -> bool {
        self.warnings.is_empty()
    }
}

/// The samples a check looks at: the whole record and the span fitted.
pub struct Evidence<'a> {
    pub time: &'a [f64],
    pub signal: &'a [f64],
    pub start: usize,
    pub end: usize,
    /// The record's noise RMS from its differences.
    pub noise: f64,
    /// The turning points of the span about the fitted rest value.
    pub turning: &'a [Extremum],
    /// What was found before the fit (a second release, where the span was ended).
    pub before_fit: Vec<Warning>,
}

/// Every check of `fit` over `evidence`.
pub fn check(fit: &Fit, evidence: &Evidence<'_>) -> Checks {
    let model = &fit.model;
    let amplitude = model.amplitude();
    // A floor for noiseless records, whose noise estimate is rounding.
    let noise = evidence.noise.max(1e-9 * amplitude);
    let n = fit.samples as f64;
    let span = &evidence.time[evidence.start..evidence.end];
    let dt = (span[span.len() - 1] - span[0]) / (n - 1.0).max(1.0);
    let omega_d = model.omega_d();
    let samples_per_period = omega_d.map(|w| 2.0 * PI / (w * dt));
    let lag1 = fit.residuals.lag1();
    let runs_z = fit.residuals.runs_z();
    let widening = widening(lag1, omega_d.unwrap_or(0.0) * dt, n);
    let residual_to_noise = if evidence.noise > 0.0 {
        fit.residual_rms / evidence.noise
    } else {
        0.0
    };
    let mut warnings = evidence.before_fit.clone();
    if let Some(clipped) = clipped(model, evidence, noise) {
        warnings.push(clipped);
    }
    if let Some(frozen) = frozen_tail(model, evidence, noise) {
        warnings.push(frozen);
    }
    if let Some(second) = second_release(evidence.turning, noise)
        && evidence.before_fit.is_empty()
    {
        warnings.push(second);
    }
    if let Some(samples_per_period) = samples_per_period
        && samples_per_period < NYQUIST_MARGIN
    {
        warnings.push(Warning::NearNyquist { samples_per_period });
    }
    if lag1 > CORRELATED && runs_z < RUNS_Z {
        warnings.push(Warning::Correlated {
            lag1,
            runs_z,
            widening,
        });
    } else if fit.residual_rms > MISFIT_RATIO * noise {
        warnings.push(Warning::Misfit {
            ratio: fit.residual_rms / noise,
            noise: evidence.noise,
        });
    }
    Checks {
        noise: evidence.noise,
        residual_to_noise,
        lag1,
        runs_z,
        samples_per_period,
        widening,
        warnings,
    }
}

/// √((1 − ρ²)/(1 − 2ρ·cos θ + ρ²)) for θ = ωd·Δt, when ρ is positive and
/// beyond chance (3/√N); else 1.
fn widening(rho: f64, theta: f64, n: f64) -> f64 {
    if rho.is_nan() || rho <= 3.0 / n.sqrt() || rho >= 1.0 {
        return 1.0;
    }
    let ratio = (1.0 - rho * rho) / (1.0 - 2.0 * rho * theta.cos() + rho * rho);
    ratio.max(1.0).sqrt()
}

/// Samples at the span's largest (or smallest) value where the fit lies
/// beyond it by more than the noise allows.
fn clipped(model: &FreeDecay, evidence: &Evidence<'_>, noise: f64) -> Option<Warning> {
    let range = evidence.start..evidence.end;
    let x = &evidence.signal[range.clone()];
    let high = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let low = x.iter().copied().fold(f64::INFINITY, f64::min);
    let margin = CLIP_NOISE_FACTOR * noise;
    let mut best: Option<Warning> = None;
    for (level, beyond) in [(high, 1.0), (low, -1.0)] {
        let mut count = 0;
        let mut last = None;
        for i in range
            .clone()
            .filter(|&i| evidence.signal[i] == level)
            .take(CLIP_CANDIDATES)
        {
            if beyond * (model.value(evidence.time[i]) - level) > margin {
                count += 1;
                last = Some(i);
            }
        }
        let more = match &best {
            Some(Warning::Clipped { samples, .. }) => count > *samples,
            _ => true,
        };
        if let Some(last) = last
            && count >= CLIPPED_SAMPLES
            && more
        {
            let next = (last + 1).min(evidence.time.len() - 1);
            best = Some(Warning::Clipped {
                level,
                samples: count,
                clear_from: evidence.time[next],
            });
        }
    }
    best
}

/// The first sample of the run of one value that ends `signal`, when it is
/// long enough to be a logger that stopped or froze (a decay that has sunk
/// into a quantised rest value also ends so; the span may end before it
/// either way, as the run tells nothing of the decay).
pub fn frozen_run(signal: &[f64]) -> Option<usize> {
    let value = *signal.last()?;
    let run = signal.iter().rev().take_while(|&&v| v == value).count();
    let long = run >= FROZEN_SAMPLES && run as f64 >= FROZEN_FRACTION * signal.len() as f64;
    (long && run < signal.len()).then_some(signal.len() - run)
}

/// A frozen run at the end of the record away from the rest value.
fn frozen_tail(model: &FreeDecay, evidence: &Evidence<'_>, noise: f64) -> Option<Warning> {
    let first = frozen_run(evidence.signal)?;
    let value = evidence.signal[first];
    if (value - model.offset).abs() <= FROZEN_NOISE_FACTOR * noise {
        return None;
    }
    Some(Warning::FrozenTail {
        value,
        from: evidence.time[first],
        samples: evidence.signal.len() - first,
        until: evidence.time[first - 1],
    })
}

/// A turning point [`GROWTH`] times higher than the one before it (and
/// well above the noise): a second release or a knock.
pub fn second_release(turning: &[Extremum], noise: f64) -> Option<Warning> {
    turning.windows(2).find_map(|pair| {
        let (before, after) = (pair[0].value.abs(), pair[1].value.abs());
        (after > GROWTH * before && after > GROWTH_NOISE_FACTOR * noise).then_some(
            Warning::SecondRelease {
                after: pair[0].time,
                growth: after / before,
            },
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widening_follows_the_ar1_spectrum_at_the_oscillation() {
        // White residuals: nothing to widen.
        assert_eq!(widening(0.0, 0.1, 1e4), 1.0);
        assert_eq!(widening(0.01, 0.1, 1e4), 1.0);
        // ρ = 0.9 at 50 samples a period: (1 − 0.81)/(1 − 1.8·cos(2π/50) + 0.81).
        let theta = 2.0 * PI / 50.0;
        let expected = (0.19 / (1.81 - 1.8 * theta.cos())).sqrt();
        assert!((widening(0.9, theta, 1e4) - expected).abs() < 1e-12);
        assert!(expected > 2.5);
    }

    #[test]
    fn a_growing_turning_point_is_a_second_release() {
        let at = |time: f64, value: f64| Extremum { time, value };
        let decaying = [at(1.0, 1.0), at(1.5, -0.8), at(2.0, 0.64)];
        assert_eq!(second_release(&decaying, 0.001), None);
        let struck = [at(1.0, 1.0), at(1.5, -0.8), at(2.0, 2.0), at(2.5, -1.6)];
        assert_eq!(
            second_release(&struck, 0.001),
            Some(Warning::SecondRelease {
                after: 1.5,
                growth: 2.5
            })
        );
        // Noise lifting a tiny late peak is not a release.
        let tail = [at(1.0, 0.002), at(1.5, -0.005)];
        assert_eq!(second_release(&tail, 0.001), None);
    }
}
