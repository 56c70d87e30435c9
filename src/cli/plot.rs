//! `zeta plot`: a textplots chart of x(t) on stdout, with the ±envelope when
//! the motion oscillates and a caption with ζ and the regime; or, with
//! `--format svg`, any theory plot of the workbook as an SVG picture.

use clap::{Args, ValueEnum};
use textplots::{Chart, LabelBuilder, LabelFormat, Plot, Shape};

use super::CliError;
use super::response::MotionArgs;
use crate::export::{self, svg};
use crate::format::{compact, damping_ratio};
use crate::lesson::{PlotKind, TimePlot};
use crate::physics::{ClosedForm, Derived, Params, Response};
use crate::ui::plot::{self as plots, PlotInput, kinds};

/// textplots draws with Braille: 2 dots a column, 4 dots a row.
const DOTS_PER_COLUMN: u32 = 2;
const DOTS_PER_ROW: u32 = 4;
/// textplots panics below 32 dots wide (17 columns: it draws one column and
/// one row more than its dots divide into) and below 3 dots high; sizes
/// outside these ranges are refused.
const MIN_COLUMNS: i64 = 17;
const MAX_COLUMNS: i64 = 1000;
const MIN_ROWS: i64 = 2;
const MAX_ROWS: i64 = 500;
/// Points sampled along x(t) per dot of width.
const SAMPLES_PER_DOT: u32 = 4;

/// A chart of x(t) in the terminal.
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "Examples:\n  zeta plot --t-end 2\n  zeta plot --c 8 --width 60 --height 15\n  zeta plot --format svg > response.svg\n  zeta plot --format svg --kind roots --c 8 > roots.svg"
)]
pub struct PlotArgs {
    #[command(flatten)]
    pub motion: MotionArgs,
    /// Width of the plot area in columns (17 to 1000)
    #[arg(
        long,
        value_name = "COLUMNS",
        default_value_t = 80,
        allow_hyphen_values = true,
        value_parser = clap::value_parser!(u32).range(MIN_COLUMNS..=MAX_COLUMNS)
    )]
    pub width: u32,
    /// Height of the plot area in rows (2 to 500)
    #[arg(
        long,
        value_name = "ROWS",
        default_value_t = 20,
        allow_hyphen_values = true,
        value_parser = clap::value_parser!(u32).range(MIN_ROWS..=MAX_ROWS)
    )]
    pub height: u32,
    /// A chart in the terminal (text), or an SVG picture for a report (svg)
    #[arg(long, value_enum, default_value_t = PlotFormat::Text)]
    pub format: PlotFormat,
    /// Which plot: the workbook's theory plots (all of them as svg; the text chart is x(t))
    #[arg(long, value_enum, default_value_t = KindArg::Response)]
    pub kind: KindArg,
}

/// `--format` values of `zeta plot`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlotFormat {
    Text,
    Svg,
}

/// `--kind` values: the plots of a theory lesson.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum KindArg {
    Response,
    Overlay,
    Phase,
    Roots,
    Energy,
}

impl From<KindArg> for PlotKind {
    fn from(kind: KindArg) -> PlotKind {
        match kind {
            KindArg::Response => PlotKind::Response,
            KindArg::Overlay => PlotKind::Overlay,
            KindArg::Phase => PlotKind::Phase,
            KindArg::Roots => PlotKind::Roots,
            KindArg::Energy => PlotKind::Energy,
        }
    }
}

pub fn run(args: &PlotArgs) -> Result<String, CliError> {
    let (params, t_end) = args.motion.resolve()?;
    let kind = PlotKind::from(args.kind);
    match args.format {
        PlotFormat::Svg => return picture(kind, &params, t_end),
        PlotFormat::Text if kind != PlotKind::Response => {
            return Err(CliError::option(
                "kind",
                format!(
                    "the text chart shows x(t) only; for the {} plot use --format svg",
                    kind.name()
                ),
            ));
        }
        PlotFormat::Text => {}
    }
    Ok(format!(
        "{}\n{}",
        caption(&params, t_end, args.width),
        chart(&params, t_end, args.width, args.height)
    ))
}

/// The chart's width in Braille dots for `columns` columns.
fn dots_wide(columns: u32) -> u32 {
    (columns - 1) * DOTS_PER_COLUMN
}

/// An oscillation faster than a chart of `columns` resolves over [0, t_end]
/// (a period shorter than two dot columns, where the samples would alias
/// into slow false waves): its band ±A·e^(−σt) as (A, σ), and the number
/// of periods. `None` for motion the samples draw faithfully.
fn unresolved(params: &Params, t_end: f64, columns: u32) -> Option<(f64, f64, f64)> {
    match ClosedForm::new(params) {
        ClosedForm::ComplexPair {
            amplitude,
            decay_rate,
            omega_d,
            ..
        } => {
            let period = 2.0 * std::f64::consts::PI / omega_d;
            let dot = t_end / f64::from(dots_wide(columns));
            (period < 2.0 * dot).then_some((amplitude, decay_rate, t_end / period))
        }
        _ => None,
    }
}

/// The ±A·e^(−ζωn t) envelope, when the roots are complex and the motion decays.
fn envelope(params: &Params) -> Option<(f64, f64)> {
    match ClosedForm::new(params) {
        ClosedForm::ComplexPair {
            amplitude,
            decay_rate,
            ..
        } if params.c > 0.0 => Some((amplitude, decay_rate)),
        _ => None,
    }
}

fn caption(params: &Params, t_end: f64, columns: u32) -> String {
    let d = Derived::new(params);
    let mut caption = format!(
        "x(t) in m for t from 0 to {} s · ζ = {} · {}",
        compact(t_end),
        damping_ratio(d.zeta),
        d.regime
    );
    let band = if params.c == 0.0 {
        "±A"
    } else {
        "±A·e^(−ζωn·t)"
    };
    if let Some((_, _, periods)) = unresolved(params, t_end, columns) {
        caption.push_str(&format!(
            " · {} periods, too many to draw one by one: the band {band} they fill",
            compact(periods.round())
        ));
    } else if envelope(params).is_some() {
        caption.push_str(" · outer curves: the envelope ±A·e^(−ζωn·t)");
    }
    caption
}

fn chart(params: &Params, t_end: f64, columns: u32, rows: u32) -> String {
    let (width, height) = (dots_wide(columns), (rows - 1) * DOTS_PER_ROW);
    let band = unresolved(params, t_end, columns);
    let points: Vec<(f32, f32)> = match band {
        // Up and down the band at each dot column: the columns filled.
        Some((amplitude, decay_rate, _)) => (0..=width)
            .flat_map(|i| {
                let t = t_end * f64::from(i) / f64::from(width);
                let bound = (amplitude * (-decay_rate * t).exp()) as f32;
                let (first, second) = if i % 2 == 0 {
                    (bound, -bound)
                } else {
                    (-bound, bound)
                };
                [(t as f32, first), (t as f32, second)]
            })
            .collect(),
        None => {
            let response = Response::new(params);
            let count = width * SAMPLES_PER_DOT;
            (0..=count)
                .map(|i| {
                    let t = t_end * f64::from(i) / f64::from(count);
                    (t as f32, response.x(t) as f32)
                })
                .collect()
        }
    };
    let envelope = envelope(params).filter(|_| band.is_none());
    let bound =
        |t: f32| envelope.map_or(0.0, |(a, sigma)| a * (-sigma * f64::from(t)).exp()) as f32;
    let largest = points
        .iter()
        .map(|&(t, x)| x.abs().max(bound(t)))
        .fold(0.0f32, f32::max);
    let y_max = if largest > 0.0 && largest.is_finite() {
        largest * 1.05
    } else {
        1.0
    };
    let upper = Shape::Continuous(Box::new(bound));
    let lower = Shape::Continuous(Box::new(move |t| -bound(t)));
    let curve = Shape::Lines(&points);
    let seconds = |v: f32| format!("{} s", compact(f64::from(v)));
    let metres = |v: f32| format!("{} m", compact(f64::from(v)));
    let mut chart = Chart::new_with_y_range(width, height, 0.0, t_end as f32, -y_max, y_max);
    let labelled = chart
        .x_label_format(LabelFormat::Custom(Box::new(seconds)))
        .y_label_format(LabelFormat::Custom(Box::new(metres)));
    let chart = if envelope.is_some() {
        labelled.lineplot(&curve).lineplot(&upper).lineplot(&lower)
    } else {
        labelled.lineplot(&curve)
    };
    chart.axis();
    chart.figures();
    chart.to_string()
}

/// The workbook's figure of `kind` over [0, t_end] as an SVG document, with
/// the plot and the parameters in its title.
fn picture(kind: PlotKind, params: &Params, t_end: f64) -> Result<String, CliError> {
    let input = PlotInput {
        options: TimePlot {
            span: Some(t_end),
            ..TimePlot::default()
        },
        ..PlotInput::theory(params)
    };
    let figure = kinds::figure(kind, &input, export::SAMPLES);
    let title = [
        format!("{} of m·ẍ + c·ẋ + k·x = 0", plots::title(kind, None)),
        export::theory_parameters_line(params),
    ];
    svg::svg(&figure, &title).map_err(CliError::failure)
}
