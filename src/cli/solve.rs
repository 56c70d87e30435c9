//! `zeta solve`: the derived quantities, regime, roots, closed form and
//! figures of one system, as a readable report or as JSON.

use std::fmt::Write as _;

use clap::{Args, ValueEnum};
use serde_json::{Value, json};

use super::CliError;
use super::markdown;
use super::params::ParamArgs;
use crate::format::{compact, complex, damping_ratio, number, quantity, with_unit};
use crate::physics::figures::{Extremum, TimeConstants};
use crate::physics::{Analysis, ClosedForm, Derived, Figures, Params, Regime};

/// Derived quantities, regime, roots, closed form and figures of one system.
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "Examples:\n  zeta solve\n  zeta solve --c 8\n  zeta solve --c \"2*sqrt(k*m)\" --json\n  zeta solve --c 8 --format markdown >> report.md"
)]
pub struct SolveArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    /// The report to read (text), one JSON object (json), or tables to paste into a report (markdown)
    #[arg(long, value_enum, default_value_t = SolveFormat::Text)]
    pub format: SolveFormat,
    /// The same as --format json
    #[arg(long, conflicts_with = "format")]
    pub json: bool,
}

/// `--format` values of `zeta solve`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SolveFormat {
    Text,
    Json,
    Markdown,
}

pub fn run(args: &SolveArgs) -> Result<String, CliError> {
    let params = args.params.resolve()?;
    let solution = Analysis::new(&params).map_err(|error| CliError::option(error.name(), error))?;
    let format = if args.json {
        SolveFormat::Json
    } else {
        args.format
    };
    Ok(match format {
        SolveFormat::Json => {
            let mut text = serde_json::to_string_pretty(&to_json(&solution))
                .map_err(|error| CliError::failure(error.to_string()))?;
            text.push('\n');
            text
        }
        SolveFormat::Markdown => markdown_report(&solution),
        SolveFormat::Text => report(&solution),
    })
}

/// What each regime means, in a phrase.
pub fn regime_meaning(regime: Regime) -> &'static str {
    match regime {
        Regime::Undamped => "c = 0: the mass oscillates at ωn forever",
        Regime::Underdamped => "0 < ζ < 1: the mass oscillates at ωd inside a decaying envelope",
        Regime::CriticallyDamped => "ζ = 1: the fastest return to rest without oscillating",
        Regime::Overdamped => "ζ > 1: a slow return to rest without oscillating",
        Regime::Unstable => "c < 0: negative damping feeds energy in and the motion grows",
    }
}

/// One quantity of the report: its symbol, its value as text, its unit
/// (empty for a pure number or none) and what it is.
struct Quantity {
    symbol: &'static str,
    value: String,
    unit: &'static str,
    meaning: &'static str,
}

fn quantity_row(
    symbol: &'static str,
    value: f64,
    unit: &'static str,
    meaning: &'static str,
) -> Quantity {
    Quantity {
        symbol,
        value: number(value),
        unit,
        meaning,
    }
}

/// m, c, k, x0, v0.
fn parameter_rows(p: &Params) -> Vec<Quantity> {
    vec![
        quantity_row("m", p.m, "kg", "mass"),
        quantity_row("c", p.c, "N·s/m", "damping coefficient"),
        quantity_row("k", p.k, "N/m", "stiffness"),
        quantity_row("x0", p.x0, "m", "initial displacement"),
        quantity_row("v0", p.v0, "m/s", "initial velocity"),
    ]
}

/// ωn, c_cr, ζ, ζωn, ωd (or none) and the two roots.
fn derived_rows(d: &Derived) -> Vec<Quantity> {
    let omega_d = match d.omega_d {
        Some(omega_d) => quantity_row(
            "ωd",
            omega_d,
            "rad/s",
            "damped natural frequency ωn√(1 − ζ²)",
        ),
        None => Quantity {
            symbol: "ωd",
            value: "none".to_string(),
            unit: "",
            meaning: "the motion does not oscillate",
        },
    };
    let root = |symbol, z| match d.double_root() {
        Some(double) => Quantity {
            symbol,
            value: number(double),
            unit: "1/s",
            meaning: "double root (within 1e-9 of critical)",
        },
        None => Quantity {
            symbol,
            value: complex(z),
            unit: "1/s",
            meaning: "root of m·λ² + c·λ + k = 0",
        },
    };
    vec![
        quantity_row("ωn", d.omega_n, "rad/s", "natural frequency √(k/m)"),
        quantity_row("c_cr", d.c_cr, "N·s/m", "critical damping 2√(km)"),
        Quantity {
            symbol: "ζ",
            value: damping_ratio(d.zeta),
            unit: "",
            meaning: "damping ratio c/c_cr",
        },
        quantity_row("ζωn", d.decay_rate, "1/s", "decay rate c/(2m)"),
        omega_d,
        root("λ1", d.roots[0]),
        root("λ2", d.roots[1]),
    ]
}

/// The equation and its initial conditions, the first line of every report.
const EQUATION: &str = "m·ẍ + c·ẋ + k·x = 0, x(0) = x0, ẋ(0) = v0";

fn report(s: &Analysis) -> String {
    let mut out = format!("{EQUATION}\n");
    for (heading, rows) in [
        ("parameters", parameter_rows(&s.params)),
        ("derived", derived_rows(&s.derived)),
    ] {
        let _ = writeln!(out, "\n{heading}");
        for q in rows {
            let value = with_unit(q.value, q.unit);
            let _ = writeln!(out, "  {:<5} = {value:<22} {}", q.symbol, q.meaning);
        }
    }
    let d = &s.derived;
    let _ = writeln!(out, "\nregime: {} ({})", d.regime, regime_meaning(d.regime));
    out.push_str("\nclosed form\n");
    for line in closed_form_lines(&s.closed_form) {
        let _ = writeln!(out, "  {line}");
    }
    out.push_str("\nfigures\n");
    for (label, value) in figure_rows(&s.params, &s.figures) {
        let _ = writeln!(out, "  {label:<24} {value}");
    }
    out
}

/// The report as Markdown: the quantities as a table (symbol, value, unit,
/// meaning), the regime, the closed form in a fenced block and the figures.
fn markdown_report(s: &Analysis) -> String {
    let d = &s.derived;
    let quantities: Vec<[String; 4]> = parameter_rows(&s.params)
        .into_iter()
        .chain(derived_rows(d))
        .map(|q| {
            [
                q.meaning.to_string(),
                q.symbol.to_string(),
                q.value,
                q.unit.to_string(),
            ]
        })
        .collect();
    let figures: Vec<[String; 2]> = figure_rows(&s.params, &s.figures)
        .into_iter()
        .map(|(label, value)| [label.to_string(), value])
        .collect();
    format!(
        "**{EQUATION}**\n\n{}\nRegime: **{}** ({}).\n\nClosed form:\n\n{}\n{}",
        markdown::table(["quantity", "symbol", "value", "unit"], &quantities),
        d.regime,
        regime_meaning(d.regime),
        markdown::fenced(&closed_form_lines(&s.closed_form)),
        markdown::table(["figure", "value"], &figures),
    )
}

/// The textbook form, the same with numbers, and its constants.
pub fn closed_form_lines(form: &ClosedForm) -> Vec<String> {
    match *form {
        ClosedForm::ComplexPair {
            amplitude,
            phase,
            omega_d,
            decay_rate,
        } => vec![
            "x(t) = A·e^(−ζωn·t)·sin(ωd·t + φ)   (Eqs. 12, 16, 17)".to_string(),
            format!(
                "     = {}·e^({}·t)·sin({}·t {}) m",
                compact(amplitude),
                compact(-decay_rate),
                compact(omega_d),
                signed(phase)
            ),
            format!(
                "A = √(x0² + ((v0 + ζωn·x0)/ωd)²) = {},  φ = atan2(ωd·x0, v0 + ζωn·x0) = {}",
                quantity(amplitude, "m"),
                quantity(phase, "rad")
            ),
        ],
        ClosedForm::DoubleRoot { a1, a2, decay_rate } => vec![
            "x(t) = (a1 + a2·t)·e^(−ωn·t)   (Eqs. 23–25)".to_string(),
            format!(
                "     = ({} {}·t)·e^({}·t) m",
                compact(a1),
                signed(a2),
                compact(-decay_rate)
            ),
            format!(
                "a1 = x0 = {},  a2 = v0 + ωn·x0 = {}",
                quantity(a1, "m"),
                quantity(a2, "m/s")
            ),
        ],
        ClosedForm::RealPair {
            a1,
            a2,
            lambda1,
            lambda2,
        } => vec![
            "x(t) = a1·e^(λ1·t) + a2·e^(λ2·t)   (Eqs. 19–21)".to_string(),
            format!(
                "     = {}·e^({}·t) {}·e^({}·t) m",
                compact(a1),
                compact(lambda1),
                signed(a2),
                compact(lambda2)
            ),
            format!("a1 = {},  a2 = {}", quantity(a1, "m"), quantity(a2, "m")),
        ],
    }
}

/// `+ 0.191` or `- 0.191`, for a term after the first.
fn signed(value: f64) -> String {
    if value < 0.0 {
        format!("- {}", compact(-value))
    } else {
        format!("+ {}", compact(value))
    }
}

fn optional(value: Option<f64>, unit: &str, absent: &str) -> String {
    value.map_or_else(|| absent.to_string(), |v| quantity(v, unit))
}

fn extremum(e: &Extremum) -> String {
    format!(
        "{} at t = {}",
        quantity(e.value, "m"),
        quantity(e.time, "s")
    )
}

/// The cell of an absent peak or overshoot: none at rest; not defined for
/// c < 0, where the motion grows without bound; else none for `reason`.
fn no_swing(p: &Params, reason: &str) -> String {
    if p.x0 == 0.0 && p.v0 == 0.0 {
        "none (at rest: x0 = v0 = 0)".to_string()
    } else if p.c < 0.0 {
        "not defined (c < 0: the motion grows without bound)".to_string()
    } else {
        format!("none ({reason})")
    }
}

/// The figures as (label, value) rows, with "none" and a reason where one does not exist.
pub fn figure_rows(p: &Params, f: &Figures) -> Vec<(&'static str, String)> {
    let time_constants = match f.time_constants {
        TimeConstants::None => "none (nothing decays)".to_string(),
        TimeConstants::Envelope { tau } => format!("τ = 1/(ζωn) = {}", quantity(tau, "s")),
        TimeConstants::TwoModes { fast, slow } => format!(
            "τ1 = {} (fast), τ2 = {} (slow)",
            quantity(fast, "s"),
            quantity(slow, "s")
        ),
    };
    let overshoot = match &f.overshoot {
        Some(o) => format!(
            "{} ({} % of the swing before)",
            extremum(&o.extremum),
            compact(100.0 * o.fraction)
        ),
        None => no_swing(p, "x never crosses 0"),
    };
    let settling = match (f.settling_time, f.settling_rule_of_thumb) {
        (Some(ts), Some(rule)) => format!(
            "{}   (rule of thumb {} = {})",
            quantity(ts, "s"),
            rule.rule.formula(),
            quantity(rule.time, "s")
        ),
        _ => "never (the motion does not decay)".to_string(),
    };
    vec![
        (
            "damped period Td",
            optional(f.damped_period, "s", "none (no oscillation)"),
        ),
        (
            "log decrement δ",
            optional(f.log_decrement, "", "none (no oscillation)"),
        ),
        (
            "quality factor Q",
            optional(f.quality_factor, "", "none (c ≤ 0)"),
        ),
        ("time constants", time_constants),
        (
            "peak |x|",
            f.peak
                .as_ref()
                .map_or_else(|| no_swing(p, "x stays 0"), extremum),
        ),
        ("overshoot", overshoot),
        ("settling time (2 %)", settling),
    ]
}

fn to_json(s: &Analysis) -> Value {
    let (p, d, f) = (&s.params, &s.derived, &s.figures);
    let roots: Vec<Value> = d
        .roots
        .iter()
        .map(|r| json!({"re": r.re, "im": r.im}))
        .collect();
    let closed_form = match s.closed_form {
        ClosedForm::ComplexPair {
            amplitude, phase, ..
        } => json!({
            "form": "complex pair",
            "equation": "x(t) = A*exp(-zeta*omega_n*t)*sin(omega_d*t + phi)",
            "A": amplitude,
            "phi": phase,
        }),
        ClosedForm::DoubleRoot { a1, a2, .. } => json!({
            "form": "double root",
            "equation": "x(t) = (a1 + a2*t)*exp(-omega_n*t)",
            "a1": a1,
            "a2": a2,
        }),
        ClosedForm::RealPair {
            a1,
            a2,
            lambda1,
            lambda2,
        } => json!({
            "form": "real pair",
            "equation": "x(t) = a1*exp(lambda1*t) + a2*exp(lambda2*t)",
            "a1": a1,
            "a2": a2,
            "lambda1": lambda1,
            "lambda2": lambda2,
        }),
    };
    let time_constants = match f.time_constants {
        TimeConstants::None => Value::Null,
        TimeConstants::Envelope { tau } => json!({ "tau": tau }),
        TimeConstants::TwoModes { fast, slow } => json!({ "fast": fast, "slow": slow }),
    };
    let extremum = |e: &Extremum| json!({"time": e.time, "value": e.value});
    json!({
        "m": p.m,
        "c": p.c,
        "k": p.k,
        "x0": p.x0,
        "v0": p.v0,
        "omega_n": d.omega_n,
        "zeta": d.zeta,
        "c_cr": d.c_cr,
        "omega_d": d.omega_d,
        "decay_rate": d.decay_rate,
        "regime": d.regime.name(),
        "roots": roots,
        "closed_form": closed_form,
        "figures": {
            "damped_period": f.damped_period,
            "log_decrement": f.log_decrement,
            "quality_factor": f.quality_factor,
            "time_constants": time_constants,
            "peak": f.peak.as_ref().map(extremum),
            "overshoot": f.overshoot.as_ref().map(|o| json!({
                "time": o.extremum.time,
                "value": o.extremum.value,
                "fraction": o.fraction,
            })),
            "settling_time": f.settling_time,
            "settling_rule_of_thumb": f.settling_rule_of_thumb.map(|rule| rule.time),
            "settling_rule_of_thumb_formula": f.settling_rule_of_thumb.map(|rule| rule.rule.ascii()),
        },
    })
}
