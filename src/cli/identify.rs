//! `zeta identify FILE`: ζ and ωn of a measured free decay, by the fit of a
//! damped sine and by the logarithmic decrement, as a report, a chart or JSON.

use std::fmt::Write as _;
use std::io::Read;
use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use serde_json::{Map, Value, json};
use textplots::{Chart, LabelBuilder, LabelFormat, Plot, Shape};
use unicode_width::UnicodeWidthStr;

use super::CliError;
use crate::bounded_read::{self, MAX_RECORD_BYTES};
use crate::format::{compact, number, with_unit};
use crate::identify::estimate::{Estimate, Known, Physical};
use crate::identify::table::{self, Column, Layout};
use crate::identify::{self, Identification, IdentifyError, Options, Record};
use crate::physics::{Params, Regime};

/// Chart size in textplots dots (2 a column, 4 a row): 80 columns, 20 rows.
const CHART_WIDTH: u32 = 158;
const CHART_HEIGHT: u32 = 76;
/// Points drawn along the fitted curve.
const CURVE_POINTS: usize = 1000;

/// ζ and ωn of a measured free decay.
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "FILE is a text table, one sample a row: comma, semicolon, tab or space \
separated, an optional header row, # comments; time in seconds.\n\n\
Examples:\n  zeta identify decay.csv\n  zeta identify phone.csv --time \"Time (s)\" --signal 3 --m 0.25\n  \
zeta identify samples.txt --rate 500 --plot\n  zeta identify - --json < decay.csv"
)]
pub struct IdentifyArgs {
    /// The record ('-' reads stdin)
    pub file: PathBuf,
    /// The time column, by name or number from 1 [default: 1]
    #[arg(long, value_name = "COLUMN", conflicts_with = "rate")]
    pub time: Option<String>,
    /// The signal column, by name or number from 1 [default: 2, or 1 with --rate]
    #[arg(long, value_name = "COLUMN")]
    pub signal: Option<String>,
    /// Sample rate in Hz, for a record without a time column
    #[arg(long, value_name = "HZ", allow_hyphen_values = true)]
    pub rate: Option<f64>,
    /// Start of the decay, in s (default: the release, found in the record)
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// End of the decay, in s (default: where it sinks into the noise)
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// The mass in kg: gives k, c and c_cr
    #[arg(
        long,
        value_name = "KG",
        conflicts_with = "k",
        allow_hyphen_values = true
    )]
    pub m: Option<f64>,
    /// The stiffness in N/m: gives m, c and c_cr
    #[arg(long, value_name = "N/M", allow_hyphen_values = true)]
    pub k: Option<f64>,
    /// The report to read (text) or one JSON object (json)
    #[arg(long, value_enum, default_value_t = IdentifyFormat::Text)]
    pub format: IdentifyFormat,
    /// The same as --format json
    #[arg(long, conflicts_with = "plot")]
    pub json: bool,
    /// Add a chart of the record with the fitted curve and its envelope
    #[arg(long)]
    pub plot: bool,
}

/// What `zeta identify` prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IdentifyFormat {
    Text,
    Json,
}

/// Runs the command on the file named, or on `stdin` for `-`.
pub fn run(args: &IdentifyArgs, stdin: &mut dyn Read) -> Result<String, CliError> {
    let json = args.json || args.format == IdentifyFormat::Json;
    if json && args.plot {
        return Err(CliError::option(
            "plot",
            "draws a chart beside the report: it cannot go with --format json",
        ));
    }
    let known = known(args)?;
    let layout = Layout {
        time: args.time.as_deref().map(Column::parse),
        signal: args.signal.as_deref().map(Column::parse),
        rate: args.rate,
    };
    let (record, source) = read_record(&args.file, stdin, &layout)?;
    let options = Options {
        from: args.from,
        to: args.to,
    };
    let found = identify::identify(&record, &options).map_err(|error| match error {
        IdentifyError::BadSpan(_) => CliError::input(error.to_string()),
        _ => CliError::input(format!("{source}: {error}")),
    })?;
    let physical = known.map(|known| (known, Physical::new(&found.fit, known)));
    if json {
        let given = physical.as_ref().map(|(_, p)| p);
        let mut text = serde_json::to_string_pretty(&to_json(&found, given))
            .map_err(|error| CliError::failure(error.to_string()))?;
        text.push('\n');
        return Ok(text);
    }
    let mut out = report(&found, physical.as_ref(), &source, &record);
    if args.plot {
        out.push('\n');
        out.push_str(&chart(&record, &found));
    }
    Ok(out)
}

/// `--m` or `--k`: positive numbers within the limits `zeta solve` puts on
/// m and k (1e-50 … 1e50), so that k, m, c and c_cr come out as numbers.
fn known(args: &IdentifyArgs) -> Result<Option<Known>, CliError> {
    let positive = |name: &str, what: &str, unit: &str, value: f64| {
        if !(value.is_finite() && value > 0.0) {
            Err(CliError::option(
                name,
                format!(
                    "the {what} must be a positive number of {unit}, not {}",
                    table::short_number(value)
                ),
            ))
        } else if !(1.0 / Params::LIMIT..=Params::LIMIT).contains(&value) {
            Err(CliError::option(
                name,
                format!(
                    "{value:e} {unit} is outside the {what}es zeta accepts, 1e-{exponent} to \
                     1e{exponent} {unit}",
                    exponent = Params::LIMIT.log10()
                ),
            ))
        } else {
            Ok(value)
        }
    };
    Ok(match (args.m, args.k) {
        (Some(m), _) => Some(Known::Mass(positive("m", "mass", "kg", m)?)),
        (None, Some(k)) => Some(Known::Stiffness(positive("k", "stiffness", "N/m", k)?)),
        (None, None) => None,
    })
}

/// How messages name the record at `path` (`-` is stdin).
fn source_name(path: &Path) -> String {
    if path.as_os_str() == "-" {
        "stdin".to_string()
    } else {
        path.display().to_string()
    }
}

/// The record at `path` (stdin for `-`), read a row at a time through
/// [`bounded_read`]: a regular file only, at most [`MAX_RECORD_BYTES`];
/// and its name for messages.
pub(super) fn read_record(
    path: &Path,
    stdin: &mut dyn Read,
    layout: &Layout,
) -> Result<(Record, String), CliError> {
    let source = source_name(path);
    let refused = |error: bounded_read::ReadError| CliError::input(format!("{source} {error}"));
    let record = if path.as_os_str() == "-" {
        read_capped(
            bounded_read::capped_reader(stdin, MAX_RECORD_BYTES),
            &source,
            layout,
        )
    } else {
        let reader = bounded_read::regular_file_reader(path, MAX_RECORD_BYTES).map_err(refused)?;
        read_capped(reader, &source, layout)
    };
    Ok((record?, source))
}

/// The table `reader` gives; past the cap, the refusal says so.
fn read_capped<R: Read>(
    mut reader: bounded_read::Capped<R>,
    source: &str,
    layout: &Layout,
) -> Result<Record, CliError> {
    table::read_from(&mut reader, source, layout).map_err(|error| {
        if reader.exceeded() {
            CliError::input(format!("{source} {}", reader.too_large()))
        } else {
            CliError::input(error.to_string())
        }
    })
}

/// `0.05000 ± 0.00031`: the value to the decimal of the half-width's second
/// significant digit.
fn plus_minus(estimate: &Estimate, unit: &str) -> String {
    let Estimate { value, half_width } = *estimate;
    if !(half_width > 0.0 && half_width.is_finite()) {
        return with_unit(number(value), unit);
    }
    let decimals = (1.0 - half_width.log10().floor()).clamp(0.0, 12.0) as usize;
    if value.abs() >= 1e6 || value.abs() < 1e-4 {
        return with_unit(format!("{value:.2e} ± {half_width:.1e}"), unit);
    }
    with_unit(
        format!("{value:.decimals$} ± {half_width:.decimals$}"),
        unit,
    )
}

/// `value` to four significant digits: `0.1226`, `0.02004`, `20.12`.
fn four_digits(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return number(value);
    }
    let decimals = (3.0 - value.abs().log10().floor()).clamp(0.0, 12.0) as usize;
    format!("{value:.decimals$}")
}

/// Rows of the report: symbol, value with unit, meaning (the symbol padded
/// by display width: `x̄` is two characters in one column).
fn rows(out: &mut String, rows: &[(&str, String, String)]) {
    for (symbol, value, meaning) in rows {
        let pad = " ".repeat(5usize.saturating_sub(symbol.width()));
        let _ = writeln!(out, "  {symbol}{pad} = {value:<26} {meaning}");
    }
}

/// The unit a column's header names, as data loggers and phone sensor apps
/// write it: `Displacement (mm)`, `accel [m/s²]` or `x_m` (the part after the
/// last underscore, when it is short and has no space).
fn unit_in_name(name: &str) -> Option<&str> {
    let name = name.trim();
    for (open, close) in [('(', ')'), ('[', ']')] {
        if let Some(inner) = name.strip_suffix(close)
            && let Some(start) = inner.rfind(open)
        {
            let unit = inner[start + open.len_utf8()..].trim();
            return (!unit.is_empty()).then_some(unit);
        }
    }
    let (_, unit) = name.rsplit_once('_')?;
    (!unit.is_empty() && unit.chars().count() <= 6 && !unit.contains(' ')).then_some(unit)
}

fn report(
    found: &Identification,
    physical: Option<&(Known, Physical)>,
    source: &str,
    record: &Record,
) -> String {
    let (span, fit, modal, peaks) = (&found.span, &found.fit, &found.modal, &found.from_peaks);
    let signal = record.signal_name.as_deref().unwrap_or("the signal");
    let signal_unit = record
        .signal_name
        .as_deref()
        .and_then(unit_in_name)
        .map_or_else(
            || " (the signal's unit)".to_string(),
            |unit| format!(" {unit}"),
        );
    let mut out = format!("free decay of {signal} in {source}\n");
    let begins = if span.release_found {
        "from the release"
    } else {
        "from --from"
    };
    let ends = if span.noise_floor_reached {
        "to where the decay sinks into the noise"
    } else if span.end == record.time.len() {
        "to the end of the record"
    } else {
        "to --to"
    };
    let _ = writeln!(
        out,
        "  span  t = {} … {} s, {} samples ({begins} {ends})",
        compact(span.t_start),
        compact(span.t_end),
        fit.samples,
    );
    let checks = &found.checks;
    if !checks.sound() {
        out.push_str(
            "\nwarnings: the fit failed these checks, so its ± intervals are NOT to be trusted\n",
        );
        for warning in &checks.warnings {
            let _ = writeln!(out, "  - {warning}");
        }
    }
    if !found.outliers.is_empty() {
        let listed: Vec<String> = found
            .outliers
            .iter()
            .map(|o| format!("t = {} s (x = {})", compact(o.time), compact(o.value)))
            .collect();
        let _ = writeln!(
            out,
            "  {} replaced by the mean of its neighbours, a spike the motion cannot make: {}",
            match listed.len() {
                1 => "1 sample is an outlier,".to_string(),
                n => format!("{n} samples are outliers, each"),
            },
            listed.join(", ")
        );
    }
    let trust = if checks.sound() {
        "± 95 % interval"
    } else {
        "± 95 % interval, not trustworthy: see the warnings"
    };
    let model = &fit.model;
    let form = if model.oscillates() {
        "e^(−σ·τ)·(a·cos ωd·τ + b·sin ωd·τ) + x̄"
    } else {
        "x̄ + A1·e^(−λ1·τ) + A2·e^(−λ2·τ), two real roots −λ1, −λ2"
    };
    let _ = writeln!(
        out,
        "\nfit of x(t) = {form}, τ = t − {} s ({trust})",
        compact(span.t_start)
    );
    if checks.widening > 1.0 {
        let _ = writeln!(
            out,
            "  (the ± are widened ×{:.2}: the residuals are correlated, lag-1 ρ = {:.2})",
            checks.widening, checks.lag1
        );
    }
    let regime = modal.regime();
    let zeta_meaning = match regime {
        Regime::CriticallyDamped => {
            "damping ratio σ/ωn: critically damped (ζ = 1 lies in the interval)".to_string()
        }
        _ => format!("damping ratio σ/ωn: {}", regime.name()),
    };
    let mut table = vec![
        ("ζ", plus_minus(&modal.zeta, ""), zeta_meaning),
        (
            "ωn",
            plus_minus(&modal.omega_n, "rad/s"),
            if model.oscillates() {
                "natural frequency √(σ² + ωd²)".into()
            } else {
                "natural frequency √(λ1·λ2)".into()
            },
        ),
    ];
    match (modal.omega_d, modal.log_decrement, modal.exponential_rates) {
        (Some(omega_d), Some(delta), _) => table.extend([
            (
                "ωd",
                plus_minus(&omega_d, "rad/s"),
                "damped natural frequency".to_string(),
            ),
            (
                "σ",
                plus_minus(&modal.decay_rate, "1/s"),
                "decay rate ζ·ωn".into(),
            ),
            (
                "δ",
                plus_minus(&delta, ""),
                "logarithmic decrement 2π·σ/ωd".into(),
            ),
        ]),
        (_, _, Some([slow, fast])) => table.extend([
            (
                "σ",
                plus_minus(&modal.decay_rate, "1/s"),
                "mean decay rate ζ·ωn (λ1 + λ2)/2".to_string(),
            ),
            (
                "λ1",
                plus_minus(&slow, "1/s"),
                format!(
                    "slow decay rate σ − √(σ² − ωn²): time constant {} s",
                    compact(1.0 / slow.value)
                ),
            ),
            (
                "λ2",
                plus_minus(&fast, "1/s"),
                format!(
                    "fast decay rate σ + √(σ² − ωn²): time constant {} s",
                    compact(1.0 / fast.value)
                ),
            ),
        ]),
        _ => table.push((
            "σ",
            plus_minus(&modal.decay_rate, "1/s"),
            "decay rate ζ·ωn (a double root −σ)".into(),
        )),
    }
    table.extend([
        (
            "x̄",
            format!("{}{signal_unit}", number(model.offset)),
            "offset: the rest value of the signal".into(),
        ),
        (
            "rms",
            format!("{}{signal_unit}", number(fit.residual_rms)),
            format!(
                "residual RMS ({} × the noise of the record's differences)",
                compact(checks.residual_to_noise)
            ),
        ),
    ]);
    rows(&mut out, &table);
    if !model.oscillates() {
        out.push_str("  (no ωd and no δ: the motion does not oscillate)\n");
    }
    let count = peaks.peaks.len();
    let Some(decrement) = peaks.decrement else {
        let _ = writeln!(
            out,
            "\nno log decrement (the textbook way): it needs a peak and a trough that stand \
             5 × rms clear of x̄, and this record has {}",
            match count {
                0 => "none".to_string(),
                1 => "one".to_string(),
                n => format!("{n} that do not follow each other half a period apart"),
            }
        );
        push_physical(&mut out, physical);
        return out;
    };
    let _ = writeln!(
        out,
        "\nlog decrement from {count} peaks and troughs over {} periods (the textbook way)",
        compact(peaks.periods())
    );
    if peaks.within_noise > 0 {
        let more = match peaks.within_noise {
            1 => "1 more turning point after it is".to_string(),
            n => format!("{n} more turning points after it are"),
        };
        let _ = writeln!(
            out,
            "  (the last used is x{count}: {more} within the noise, below 5 × rms from x̄, \
             where a ratio would measure the noise)"
        );
    }
    let halves = count - 1;
    rows(
        &mut out,
        &[
            (
                "δ",
                four_digits(decrement.first_last),
                format!("2·ln(|x1|/|x{count}|)/{halves}: first and last"),
            ),
            (
                "δ",
                four_digits(decrement.fitted),
                "from the line through ln|x_k| (weighted by x_k²)".into(),
            ),
            ("ζ", four_digits(decrement.zeta), "δ/√(4π² + δ²)".into()),
            (
                "ωd",
                with_unit(four_digits(decrement.omega_d), "rad/s"),
                format!("π·{halves}/(t{count} − t1)"),
            ),
        ],
    );
    push_physical(&mut out, physical);
    out
}

/// The rows of m, k, c and c_cr, when the mass or the stiffness was given.
fn push_physical(out: &mut String, physical: Option<&(Known, Physical)>) {
    if let Some((known, p)) = physical {
        let (m, k) = match known {
            Known::Mass(_) => ("mass (given)", "stiffness m·ωn²"),
            Known::Stiffness(_) => ("mass k/ωn²", "stiffness (given)"),
        };
        out.push_str("\nwith the mass or the stiffness given\n");
        rows(
            out,
            &[
                ("m", plus_minus(&p.m, "kg"), m.into()),
                ("k", plus_minus(&p.k, "N/m"), k.into()),
                (
                    "c",
                    plus_minus(&p.c, "N·s/m"),
                    "damping coefficient 2m·σ".into(),
                ),
                (
                    "c_cr",
                    plus_minus(&p.c_cr, "N·s/m"),
                    "critical damping 2m·ωn".into(),
                ),
            ],
        );
    }
}

/// The record (the lowest and highest sample under each dot column), the
/// fitted curve and, when it oscillates, its envelope x̄ ± √(a² + b²)·e^(−σ·τ)
/// over the span.
fn chart(record: &Record, found: &Identification) -> String {
    let (time, signal) = (&record.time, &record.signal);
    let (t_first, t_last) = (time[0], time[time.len() - 1]);
    let columns = CHART_WIDTH as usize;
    let mut lowest = vec![f64::INFINITY; columns];
    let mut highest = vec![f64::NEG_INFINITY; columns];
    let mut dots: Vec<(f32, f32)> = Vec::new();
    for (&t, &x) in time.iter().zip(signal) {
        let column = (((t - t_first) / (t_last - t_first)) * (columns - 1) as f64) as usize;
        lowest[column] = lowest[column].min(x);
        highest[column] = highest[column].max(x);
    }
    for column in 0..columns {
        let t = t_first + (t_last - t_first) * column as f64 / (columns - 1) as f64;
        for x in [lowest[column], highest[column]] {
            if x.is_finite() {
                dots.push((t as f32, x as f32));
            }
        }
    }
    let model = &found.fit.model;
    let (t_start, t_end) = (found.span.t_start, found.span.t_end);
    let along = |f: &dyn Fn(f64) -> f64| -> Vec<(f32, f32)> {
        (0..=CURVE_POINTS)
            .map(|i| {
                let t = t_start + (t_end - t_start) * i as f64 / CURVE_POINTS as f64;
                (t as f32, f(t) as f32)
            })
            .collect()
    };
    let curve = along(&|t| model.value(t));
    let oscillates = model.oscillates();
    let envelope = |t: f64| model.envelope(t).unwrap_or(0.0);
    let upper = if oscillates {
        along(&|t| model.offset + envelope(t))
    } else {
        Vec::new()
    };
    let lower = if oscillates {
        along(&|t| model.offset - envelope(t))
    } else {
        Vec::new()
    };
    let low = signal.iter().copied().fold(f64::INFINITY, f64::min) as f32;
    let high = signal.iter().copied().fold(f64::NEG_INFINITY, f64::max) as f32;
    let margin = 0.05 * (high - low);
    let seconds = |v: f32| format!("{} s", compact(f64::from(v)));
    let values = |v: f32| compact(f64::from(v));
    let mut chart = Chart::new_with_y_range(
        CHART_WIDTH,
        CHART_HEIGHT,
        t_first as f32,
        t_last as f32,
        low - margin,
        high + margin,
    );
    let (data, fitted) = (Shape::Points(&dots), Shape::Lines(&curve));
    let (up, down) = (Shape::Lines(&upper), Shape::Lines(&lower));
    let chart = chart
        .x_label_format(LabelFormat::Custom(Box::new(seconds)))
        .y_label_format(LabelFormat::Custom(Box::new(values)))
        .lineplot(&data)
        .lineplot(&fitted)
        .lineplot(&up)
        .lineplot(&down);
    chart.axis();
    chart.figures();
    let envelope = if oscillates {
        " and its envelope x̄ ± √(a² + b²)·e^(−σ·τ)"
    } else {
        ""
    };
    format!(
        "the record (dots), the fit over t = {} … {} s{envelope}\n{chart}",
        compact(t_start),
        compact(t_end)
    )
}

fn estimate_pair(json: &mut Map<String, Value>, name: &str, estimate: &Estimate) {
    json.insert(name.into(), json!(estimate.value));
    json.insert(format!("{name}_ci95"), json!(estimate.interval()));
}

/// `name` and `name_ci95`, or two nulls.
fn optional_pair(json: &mut Map<String, Value>, name: &str, estimate: Option<&Estimate>) {
    match estimate {
        Some(estimate) => estimate_pair(json, name, estimate),
        None => {
            json.insert(name.into(), Value::Null);
            json.insert(format!("{name}_ci95"), Value::Null);
        }
    }
}

fn to_json(found: &Identification, physical: Option<&Physical>) -> Value {
    let (span, fit, modal, peaks) = (&found.span, &found.fit, &found.modal, &found.from_peaks);
    let mut json = Map::new();
    estimate_pair(&mut json, "zeta", &modal.zeta);
    estimate_pair(&mut json, "omega_n", &modal.omega_n);
    optional_pair(&mut json, "omega_d", modal.omega_d.as_ref());
    estimate_pair(&mut json, "decay_rate", &modal.decay_rate);
    optional_pair(&mut json, "log_decrement", modal.log_decrement.as_ref());
    let model = &fit.model;
    let sigma = model.decay_rate;
    // The roots as `zeta solve --json` writes them: −σ ∓ jωd, or −λ1, −λ2.
    let roots = match (modal.omega_d, modal.exponential_rates) {
        (Some(omega_d), _) => [(-sigma, -omega_d.value), (-sigma, omega_d.value)],
        (None, Some([slow, fast])) => [(-slow.value, 0.0), (-fast.value, 0.0)],
        (None, None) => [(-sigma, 0.0), (-sigma, 0.0)],
    };
    let rates = modal.exponential_rates.map(|[slow, fast]| {
        json!([
            {"rate": slow.value, "ci95": slow.interval()},
            {"rate": fast.value, "ci95": fast.interval()},
        ])
    });
    let decrement = peaks.decrement;
    json.extend([
        ("regime".into(), json!(modal.regime().name())),
        (
            "roots".into(),
            json!(roots.map(|(re, im)| json!({"re": re, "im": im}))),
        ),
        ("exponential_rates".into(), json!(rates)),
        ("offset".into(), json!(model.offset)),
        ("amplitude".into(), json!(model.amplitude())),
        ("t_start".into(), json!(span.t_start)),
        ("t_end".into(), json!(span.t_end)),
        ("release_found".into(), json!(span.release_found)),
        ("noise_floor_reached".into(), json!(span.noise_floor_reached)),
        ("samples_used".into(), json!(fit.samples)),
        ("residual_rms".into(), json!(fit.residual_rms)),
        (
            "outliers".into(),
            json!(found.outliers.iter().map(|o| json!({"t": o.time, "x": o.value})).collect::<Vec<_>>()),
        ),
        (
            "from_peaks".into(),
            json!({
                "log_decrement": decrement.map(|d| d.fitted),
                "log_decrement_first_last": decrement.map(|d| d.first_last),
                "zeta": decrement.map(|d| d.zeta),
                "omega_d": decrement.map(|d| d.omega_d),
                "periods": decrement.map(|_| peaks.periods()),
                "within_noise": peaks.within_noise,
                "peaks": peaks.peaks.iter().map(|p| json!({"t": p.time, "height": p.value})).collect::<Vec<_>>(),
            }),
        ),
    ]);
    let checks = &found.checks;
    let warnings: Vec<String> = checks.warnings.iter().map(ToString::to_string).collect();
    json.extend([
        ("warnings".into(), json!(warnings)),
        (
            "checks".into(),
            json!({
                "noise": checks.noise,
                "residual_to_noise": checks.residual_to_noise,
                "lag1_correlation": checks.lag1,
                "runs_z": checks.runs_z,
                "samples_per_period": checks.samples_per_period,
                "interval_widening": checks.widening,
            }),
        ),
    ]);
    if let Some(p) = physical {
        estimate_pair(&mut json, "m", &p.m);
        estimate_pair(&mut json, "k", &p.k);
        estimate_pair(&mut json, "c", &p.c);
        estimate_pair(&mut json, "c_cr", &p.c_cr);
    }
    Value::Object(json)
}

#[cfg(test)]
mod unit_tests {
    use super::unit_in_name;

    #[test]
    fn a_header_names_its_unit_in_brackets_or_after_an_underscore() {
        assert_eq!(unit_in_name("Displacement (mm)"), Some("mm"));
        assert_eq!(unit_in_name("accel [m/s²]"), Some("m/s²"));
        assert_eq!(unit_in_name("x_m"), Some("m"));
        assert_eq!(unit_in_name("accel"), None);
        assert_eq!(unit_in_name("x ()"), None);
        assert_eq!(unit_in_name("laser_distance sensor"), None);
    }
}
