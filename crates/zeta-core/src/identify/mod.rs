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
pub mod peaks;
pub mod picks;
pub mod span;
pub mod table;

use std::fmt;

use checks::{Checks, Evidence};
use estimate::Modal;
use fit::{DampedSine, Fit, FitError};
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
/// Turning points used for the log decrement follow each other half a
/// period apart, within this fraction of the median spacing.
const SPACING_TOLERANCE: f64 = 0.5;
/// Times the end of the decay is moved and the thinned fit repeated.
const SPAN_ROUNDS: usize = 3;
/// The samples the fit's start and its rest value are taken from (every
/// k-th of a longer span).
const START_SAMPLES: usize = 100_000;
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
    /// `--from`/`--to` outside the record or in the wrong order: the line names the option.
    BadSpan(String),
    /// The signal does not swing to both sides of its rest value.
    NoOscillation,
    TooFewPeaks {
        found: usize,
        threshold: f64,
    },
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
            IdentifyError::BadSpan(message) => f.write_str(message),
            IdentifyError::NoOscillation => f.write_str(
                "the signal does not swing to both sides of its rest value: if it is a free \
                 decay it is critically or overdamped (ζ ≥ 1), and zeta identify fits \
                 oscillating decays only",
            ),
            IdentifyError::TooFewPeaks { found, threshold } => write!(
                f,
                "too few peaks: {found} stand out of the noise (more than {threshold:.3e} from \
                 the rest value); the log decrement needs a peak and a trough at least (a record that \
                 hardly oscillates may be critically or overdamped, ζ ≥ 1)"
            ),
            IdentifyError::NotDecaying { decay_rate } => write!(
                f,
                "the oscillation does not decay over the record (σ = {decay_rate:.3e} 1/s)"
            ),
            IdentifyError::Fit(FitError::Degenerate) => {
                f.write_str("the fit is degenerate: the record does not determine the damped sine")
            }
            IdentifyError::Fit(FitError::NotFinite) => {
                f.write_str("the fit diverged: no finite damped sine matches the record")
            }
        }
    }
}

impl From<FitError> for IdentifyError {
    fn from(error: FitError) -> IdentifyError {
        IdentifyError::Fit(error)
    }
}

/// Identifies the free decay in `record`.
///
/// The passes over the whole record are bounded whatever its length: the
/// noise, the release, the turning points of the start and the end of the
/// decay come first (each one pass without a fit); the span's end is then
/// settled by fits on a thinned record (at most [`THINNED_SAMPLES`]); the
/// fit on every sample of the span polishes the last of those, and the
/// turning points of the textbook estimate take one pass more.
pub fn identify(record: &Record, options: &Options) -> Result<Identification, IdentifyError> {
    let (time, signal) = (&record.time[..], &record.signal[..]);
    if time.len() < MIN_SAMPLES {
        return Err(IdentifyError::TooFewSamples { found: time.len() });
    }
    if signal.iter().all(|&x| x == signal[0]) {
        return Err(IdentifyError::ConstantSignal);
    }
    let chosen = chosen_span(time, options)?;
    let noise = noise::rms(signal);
    // A frozen or dead logger's tail is no decay: the span ends before it.
    let frozen = checks::frozen_run(signal).filter(|&first| first >= MIN_SAMPLES);
    let mut limit = chosen.end.unwrap_or(frozen.unwrap_or(time.len()));
    let start = chosen
        .start
        .unwrap_or_else(|| span::release(&signal[..limit], noise));
    if limit - start < MIN_SAMPLES {
        return Err(IdentifyError::TooFewSamples {
            found: limit - start,
        });
    }
    let (first_guess, turning) = start_model(&time[start..limit], &signal[start..limit], noise)?;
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
    let scaling = fit::Scaling::of(&signal[start..limit]);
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
    if fit.model.decay_rate <= 0.0 {
        return Err(IdentifyError::NotDecaying {
            decay_rate: fit.model.decay_rate,
        });
    }
    let (turning, from_peaks) = peaks_above_noise(&time[start..end], &signal[start..end], &fit)?;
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
    Ok(Identification {
        span: Span {
            start,
            end,
            t_start: time[start],
            t_end: time[end - 1],
            release_found: chosen.start.is_none(),
            noise_floor_reached,
        },
        modal: Modal::new(&fit),
        fit,
        from_peaks,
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

/// The fit's starting point: ωd from the median spacing of the turning
/// points about the median (half a period apart; a stray pair from noise
/// does not move it), σ from the weighted line through their ln|y|, and a,
/// b, x̄ solved for those.
fn start_model(
    time: &[f64],
    x: &[f64],
    noise: f64,
) -> Result<(DampedSine, Vec<Extremum>), IdentifyError> {
    let stride = (x.len() / START_SAMPLES).max(1);
    let offset = noise::median(&mut x.iter().step_by(stride).copied().collect::<Vec<f64>>());
    let largest = x.iter().fold(0.0f64, |m, v| m.max((v - offset).abs()));
    let threshold = (HYSTERESIS_NOISE_FACTOR * noise).max(HYSTERESIS_RANGE_FRACTION * largest);
    let turning = peaks::extrema_about(time, x, offset, threshold);
    if turning.len() < 2 {
        return Err(IdentifyError::NoOscillation);
    }
    let omega_d = std::f64::consts::PI / median_spacing(&turning);
    let decay_rate = (-peaks::log_slope(&turning)).max(0.0);
    let thin = |v: &[f64]| v.iter().step_by(stride).copied().collect::<Vec<f64>>();
    let model = DampedSine::linear_start(&thin(time), &thin(x), time[0], decay_rate, omega_d);
    Ok((model, turning))
}

/// The median time between successive turning points.
fn median_spacing(turning: &[Extremum]) -> f64 {
    let mut spacings: Vec<f64> = turning.windows(2).map(|w| w[1].time - w[0].time).collect();
    noise::median(&mut spacings)
}

/// The turning points of x − x̄ (x̄ fitted) that stand
/// [`HYSTERESIS_NOISE_FACTOR`] × the residual RMS away from x̄, and the
/// textbook estimate from them, from the first for as long as they follow
/// each other half a period apart (a noise spike after the decay has sunk
/// would not).
fn peaks_above_noise(
    time: &[f64],
    x: &[f64],
    fit: &Fit,
) -> Result<(Vec<Extremum>, FromPeaks), IdentifyError> {
    let offset = fit.model.offset;
    let largest = x.iter().fold(0.0f64, |m, v| m.max((v - offset).abs()));
    let threshold =
        (HYSTERESIS_NOISE_FACTOR * fit.residual_rms).max(HYSTERESIS_RANGE_FRACTION * largest);
    let turning = peaks::extrema_about(time, x, offset, threshold);
    let half_period = std::f64::consts::PI / fit.model.omega_d;
    let regular =
        |w: &[Extremum]| ((w[1].time - w[0].time) / half_period - 1.0).abs() <= SPACING_TOLERANCE;
    let used = 1 + turning.windows(2).take_while(|w| regular(w)).count();
    let peaks: Vec<Extremum> = turning.iter().copied().take(used).collect();
    let floor = HYSTERESIS_NOISE_FACTOR * fit.residual_rms;
    let found = peaks.iter().take_while(|p| p.value.abs() >= floor).count();
    let from_peaks =
        FromPeaks::new(peaks, floor).ok_or(IdentifyError::TooFewPeaks { found, threshold })?;
    Ok((turning, from_peaks))
}
