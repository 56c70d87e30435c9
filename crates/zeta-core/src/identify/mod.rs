//! Identification of a measured free decay: ζ and ωn of a record of x(t)
//! (or of an acceleration, which decays the same way).
//!
//! The steps, one module each: read the table ([`table`]), estimate the
//! noise ([`noise`]), find the release and the end of the decay ([`span`]),
//! pick peaks and take the logarithmic decrement ([`peaks`]), fit the damped
//! sine ([`fit`]) and propagate its covariance ([`estimate`]). No UI or CLI
//! type is used here.

pub mod checks;
pub mod estimate;
pub mod fit;
pub mod noise;
pub mod normal;
pub mod outliers;
pub mod peaks;
pub mod picks;
pub mod span;
pub mod start;
pub mod table;

use std::borrow::Cow;
use std::fmt;

use checks::{Checks, Evidence};
use estimate::Modal;
use fit::{Fit, FitError, FreeDecay};
use outliers::Outlier;
use peaks::{Extremum, FromPeaks};

/// A measured record: increasing time stamps and the signal at each.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Record {
    pub time: Vec<f64>,
    pub signal: Vec<f64>,
    /// The signal's name in the header, if there was one.
    pub signal_name: Option<String>,
}

/// The fewest samples a decay span may have.
pub const MIN_SAMPLES: usize = 16;
/// Excursions of y = x − x̄ count as swings beyond ± this many noise RMS
/// (Gaussian noise passes 5 RMS once in 1.7 million samples) …
const HYSTERESIS_NOISE_FACTOR: f64 = 5.0;
/// … and beyond this fraction of the signal's range (for noiseless records).
const HYSTERESIS_RANGE_FRACTION: f64 = 0.01;
/// Times the end of the decay is moved and the thinned fit repeated.
const SPAN_ROUNDS: usize = 3;
/// The samples the fit's start and its rest value are taken from (every
/// k-th of a longer span).
const START_SAMPLES: usize = 100_000;
/// With fewer regular turning points than this the grid start is tried
/// too, and the better of the two kept.
const FEW_TURNING_POINTS: usize = 6;
/// The grid's start replaces the turning points' when its fit leaves a
/// residual RMS smaller by more than this fraction.
const CLEARLY_BETTER: f64 = 0.01;
/// The decay must stand this many residual RMS out of the noise.
const SIGNAL_NOISE_FACTOR: f64 = 5.0;
/// The samples of a thinned fit (see [`fit::thinned`]).
pub use fit::THINNED_SAMPLES;
/// The part of the record identified.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    /// Sample indices start..end.
    pub start: usize,
    pub end: usize,
    pub t_start: f64,
    pub t_end: f64,
    /// The start was found as the release (not given by --from).
    pub release_found: bool,
    /// The end is where the decay sank into the noise (not the record's end or --to).
    pub noise_floor_reached: bool,
}

/// Everything `zeta identify` reports.
#[derive(Debug, Clone, PartialEq)]
pub struct Identification {
    pub span: Span,
    pub fit: Fit,
    pub modal: Modal,
    pub from_peaks: FromPeaks,
    /// Single-sample spikes replaced by the mean of their neighbours before
    /// anything else (see [`outliers`]).
    pub outliers: Vec<Outlier>,
    /// The checks of the fit; with a warning its intervals are not to be trusted.
    pub checks: Checks,
}

/// A span chosen by hand, in the record's time unit.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Options {
    pub from: Option<f64>,
    pub to: Option<f64>,
}

/// Why a record cannot be identified.
#[derive(Debug, Clone, PartialEq)]
pub enum IdentifyError {
    TooFewSamples {
        found: usize,
    },
    ConstantSignal,
    /// The signal's range exceeds the largest f64: differences overflow.
    Overflow {
        low: f64,
        high: f64,
    },
    /// `--from`/`--to` outside the record or in the wrong order: the line names the option.
    BadSpan(String),
    /// The fitted decay is no larger than the noise around it.
    BuriedInNoise {
        amplitude: f64,
        noise: f64,
    },
    /// The noise leaves ζ undetermined: its interval reaches 0.
    Undetermined {
        zeta: f64,
        half_width: f64,
    },
    /// The fitted motion does not decay (a root at or right of 0).
    NotDecaying {
        decay_rate: f64,
    },
    Fit(FitError),
}

impl fmt::Display for IdentifyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IdentifyError::TooFewSamples { found } => write!(
                f,
                "too few samples: {found} in the decay, at least {MIN_SAMPLES} are needed"
            ),
            IdentifyError::ConstantSignal => {
                f.write_str("the signal is constant: there is no decay to identify")
            }
            IdentifyError::Overflow { low, high } => write!(
                f,
                "the signal runs from {low:e} to {high:e}, a range beyond the largest number \
                 (1.8e308): its differences overflow; rescale the record (another unit)"
            ),
            IdentifyError::BadSpan(message) => f.write_str(message),
            IdentifyError::BuriedInNoise { amplitude, noise } => write!(
                f,
                "the decay does not stand out of the noise: the fitted swing, {amplitude:.3e}, \
                 is less than {SIGNAL_NOISE_FACTOR} × the residual RMS {noise:.3e}; a larger \
                 release, a quieter sensor or --from/--to around the decay may help"
            ),
            IdentifyError::Undetermined { zeta, half_width } => write!(
                f,
                "the noise leaves ζ undetermined: the fit gives {zeta:.3e} ± {half_width:.1e} \
                 (95 %), an interval that reaches 0; a larger release, a quieter sensor or a \
                 longer record is needed"
            ),
            IdentifyError::NotDecaying { decay_rate } => write!(
                f,
                "the motion does not decay over the span (slowest decay rate {decay_rate:.3e} \
                 1/s): a steady oscillation (mains hum, a forced vibration) or drift takes over; \
                 fit the decay before it with --to, and look at the record with --plot"
            ),
            IdentifyError::Fit(FitError::Degenerate) => {
                f.write_str("the fit is degenerate: the record does not determine the free decay")
            }
            IdentifyError::Fit(FitError::NotFinite) => {
                f.write_str("the fit diverged: no finite free decay matches the record")
            }
        }
    }
}

impl From<FitError> for IdentifyError {
    fn from(error: FitError) -> IdentifyError {
        IdentifyError::Fit(error)
    }
}

/// Identifies the free decay in `record`, in any regime.
///
/// The passes over the whole record are bounded whatever its length: the
/// noise, the outliers, the release, the turning points of the start and
/// the end of the decay come first (each one pass without a fit); the
/// span's end is then settled by fits on a thinned record (at most
/// [`THINNED_SAMPLES`]); the fit on every sample of the span polishes the
/// last of those, and the turning points of the textbook estimate take one
/// pass more.
pub fn identify(record: &Record, options: &Options) -> Result<Identification, IdentifyError> {
    let time = &record.time[..];
    if time.len() < MIN_SAMPLES {
        return Err(IdentifyError::TooFewSamples { found: time.len() });
    }
    let raw = &record.signal[..];
    if raw.iter().all(|&x| x == raw[0]) {
        return Err(IdentifyError::ConstantSignal);
    }
    let (low, high) = raw
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    if !(high - low).is_finite() {
        return Err(IdentifyError::Overflow { low, high });
    }
    let chosen = chosen_span(time, options)?;
    let noise = noise::rms(raw);
    let outliers = outliers::spikes(time, raw, noise);
    let signal: Cow<[f64]> = if outliers.is_empty() {
        Cow::Borrowed(raw)
    } else {
        Cow::Owned(outliers::repaired(raw, &outliers))
    };
    let signal = &signal[..];
    // A frozen or dead logger's tail is no decay: the span ends before it.
    let frozen = checks::frozen_run(signal).filter(|&first| first >= MIN_SAMPLES);
    let mut limit = chosen.end.unwrap_or(frozen.unwrap_or(time.len()));
    let start = chosen
        .start
        .unwrap_or_else(|| span::start(&signal[..limit], noise));
    if limit - start < MIN_SAMPLES {
        return Err(IdentifyError::TooFewSamples {
            found: limit - start,
        });
    }
    let scaling = fit::Scaling::of(&signal[start..limit]);
    let (first_guess, turning) =
        start_model(&time[start..limit], &signal[start..limit], noise, scaling)?;
    // A swing that grows again is a second release: the span ends before it.
    let second = checks::second_release(&turning, noise).filter(|_| chosen.end.is_none());
    if let Some(checks::Warning::SecondRelease { after, .. }) = second {
        limit = time
            .partition_point(|&t| t <= after)
            .max(start + MIN_SAMPLES);
    }
    let mut end = match chosen.end {
        Some(end) => end,
        None => start + span::decay_end(&first_guess, noise, &time[start..limit]),
    }
    .clamp(start + MIN_SAMPLES, limit);
    let mut model = fit::thinned(&time[start..end], &signal[start..end], first_guess, scaling)?;
    let mut noise_floor_reached = false;
    for _ in 0..SPAN_ROUNDS {
        if chosen.end.is_some() {
            break;
        }
        let residual = model.residual_rms;
        let new_end = (start + span::decay_end(&model.model, residual, &time[start..limit]))
            .clamp(start + MIN_SAMPLES, limit);
        noise_floor_reached = new_end < time.len();
        // A move of a sample or a few changes nothing the fit could tell.
        if new_end.abs_diff(end) * 100 <= end - start {
            break;
        }
        end = new_end;
        model = fit::thinned(&time[start..end], &signal[start..end], model.model, scaling)?;
    }
    let mut fit = fit::fit_scaled(&time[start..end], &signal[start..end], model.model, scaling)?;
    let slowest = fit.model.slowest_rate();
    if !(slowest > 0.0 && fit.model.omega_n_squared() > 0.0) {
        return Err(IdentifyError::NotDecaying {
            decay_rate: slowest,
        });
    }
    if fit.model.amplitude() < SIGNAL_NOISE_FACTOR * fit.residual_rms {
        return Err(IdentifyError::BuriedInNoise {
            amplitude: fit.model.amplitude(),
            noise: fit.residual_rms,
        });
    }
    let (turning, from_peaks) = peaks_above_noise(&time[start..end], &signal[start..end], &fit);
    let checks = checks::check(
        &fit,
        &Evidence {
            time,
            signal,
            start,
            end,
            noise,
            turning: &turning,
            before_fit: second.into_iter().collect(),
        },
    );
    fit.covariance *= checks.widening * checks.widening;
    let modal = Modal::new(&fit);
    if modal.zeta.half_width >= modal.zeta.value {
        return Err(IdentifyError::Undetermined {
            zeta: modal.zeta.value,
            half_width: modal.zeta.half_width,
        });
    }
    Ok(Identification {
        span: Span {
            start,
            end,
            t_start: time[start],
            t_end: time[end - 1],
            release_found: chosen.start.is_none(),
            noise_floor_reached,
        },
        modal,
        fit,
        from_peaks,
        outliers,
        checks,
    })
}

/// Sample indices from `--from`/`--to`, where given.
struct Chosen {
    start: Option<usize>,
    end: Option<usize>,
}

fn chosen_span(time: &[f64], options: &Options) -> Result<Chosen, IdentifyError> {
    let (first, last) = (time[0], time[time.len() - 1]);
    let bad = |message| Err(IdentifyError::BadSpan(message));
    for (option, value) in [("from", options.from), ("to", options.to)] {
        match value {
            Some(t) if !t.is_finite() => return bad(format!("--{option}: {t} is not a time")),
            Some(t) if t < first || t > last => {
                return bad(format!(
                    "--{option}: {t} lies outside the record, which runs from {first} to {last}"
                ));
            }
            _ => {}
        }
    }
    if let (Some(from), Some(to)) = (options.from, options.to)
        && from >= to
    {
        return bad(format!("--to: {to} must come after --from {from}"));
    }
    Ok(Chosen {
        start: options.from.map(|t| time.partition_point(|&s| s < t)),
        end: options.to.map(|t| time.partition_point(|&s| s <= t)),
    })
}

/// The fit's starting point, and the turning points about the median: from
/// the turning points when they show an oscillation; from the grid of
/// [`start::from_grid`] when they are too few to; with few, whichever of
/// the two leads the thinned fit to the clearly smaller residual (the start
/// itself is returned: the end of the decay is judged from it).
fn start_model(
    time: &[f64],
    x: &[f64],
    noise: f64,
    scaling: fit::Scaling,
) -> Result<(FreeDecay, Vec<Extremum>), IdentifyError> {
    let stride = (x.len() / START_SAMPLES).max(1);
    let thin = |v: &[f64]| v.iter().step_by(stride).copied().collect::<Vec<f64>>();
    let offset = noise::median(&mut thin(x));
    let largest = x.iter().fold(0.0f64, |m, v| m.max((v - offset).abs()));
    let threshold = (HYSTERESIS_NOISE_FACTOR * noise).max(HYSTERESIS_RANGE_FRACTION * largest);
    let turning = peaks::extrema_about(time, x, offset, threshold);
    let oscillating = start::from_turning_points(time, x, &thin, &turning);
    if start::regular_run(&turning).len() >= FEW_TURNING_POINTS
        && let Some(model) = oscillating
    {
        return Ok((model, turning));
    }
    let grid = start::from_grid(time, x, scaling);
    let candidates = oscillating.into_iter().chain([grid]);
    let fitted = candidates.filter_map(|c| Some((c, fit::thinned(time, x, c, scaling).ok()?)));
    // The same minimum reached from both starts leaves residuals equal to
    // rounding: the first (the turning points') is kept unless the grid's
    // leads to a clearly better fit.
    let (best, _) = fitted
        .reduce(|kept, other| {
            if other.1.residual_rms < (1.0 - CLEARLY_BETTER) * kept.1.residual_rms {
                other
            } else {
                kept
            }
        })
        .ok_or(IdentifyError::Fit(FitError::Degenerate))?;
    Ok((best, turning))
}

/// The turning points of x − x̄ (x̄ fitted) that stand
/// [`HYSTERESIS_NOISE_FACTOR`] × the residual RMS away from x̄, and the
/// textbook estimate from them, from the first for as long as they follow
/// each other half a period apart (a noise spike after the decay has sunk
/// would not); the estimate has no decrement when fewer than two do, or
/// when the fit does not oscillate.
fn peaks_above_noise(time: &[f64], x: &[f64], fit: &Fit) -> (Vec<Extremum>, FromPeaks) {
    let offset = fit.model.offset;
    let largest = x.iter().fold(0.0f64, |m, v| m.max((v - offset).abs()));
    let threshold =
        (HYSTERESIS_NOISE_FACTOR * fit.residual_rms).max(HYSTERESIS_RANGE_FRACTION * largest);
    let turning = peaks::extrema_about(time, x, offset, threshold);
    let used = match fit.model.omega_d() {
        Some(omega_d) => {
            let half_period = std::f64::consts::PI / omega_d;
            let regular = |w: &[Extremum]| {
                ((w[1].time - w[0].time) / half_period - 1.0).abs() <= start::SPACING_TOLERANCE
            };
            1 + turning.windows(2).take_while(|w| regular(w)).count()
        }
        None => 1,
    };
    let peaks: Vec<Extremum> = turning.iter().copied().take(used).collect();
    let floor = HYSTERESIS_NOISE_FACTOR * fit.residual_rms;
    (turning, FromPeaks::new(peaks, floor))
}
