//! `zeta response`: x, v and a sampled at t_i = i·T/(N−1), streamed as CSV
//! or JSON (memory does not grow with N).

use std::io::{self, Write};

use clap::{Args, ValueEnum};

use super::CliError;
use super::output::{Format, Row, stream, write_csv, write_json};
use super::params::{ParamArgs, positive_time, scope};
use crate::physics::sampling::SampleError;
use crate::physics::{Figures, Method, Params, Response, Sampler};

/// The sampled response x(t), v(t), a(t).
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "Examples:\n  zeta response --t-end 2 --samples 5\n  zeta response --c 8 --t-end 1 --method rk45 --format json"
)]
pub struct ResponseArgs {
    #[command(flatten)]
    pub motion: MotionArgs,
    /// Number of samples N ≥ 2, at t_i = i·T/(N−1)
    #[arg(
        long,
        value_name = "N",
        default_value_t = 1000,
        allow_hyphen_values = true
    )]
    pub samples: usize,
    /// How x(t) is computed: the closed form, the matrix exponential, or Runge–Kutta
    #[arg(long, value_enum, default_value_t = MethodArg::Exact)]
    pub method: MethodArg,
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
}

/// `--method` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    Exact,
    Expm,
    Rk45,
}

impl From<MethodArg> for Method {
    fn from(method: MethodArg) -> Method {
        match method {
            MethodArg::Exact => Method::Exact,
            MethodArg::Expm => Method::Expm,
            MethodArg::Rk45 => Method::Rk45,
        }
    }
}

/// PARAMS and `--t-end`: the system and how long its motion is followed
/// (response, plot).
#[derive(Debug, Clone, Default, Args)]
pub struct MotionArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    /// End time T in s, a number or an expression over m, c, k, x0, v0
    /// [default: a span that shows the motion settle]
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub t_end: Option<String>,
}

impl MotionArgs {
    /// The validated parameters and T: the time given, else the natural
    /// span of the motion; refused beyond the horizon the response is
    /// followed to ([`Response::check_horizon`]).
    pub fn resolve(&self) -> Result<(Params, f64), CliError> {
        let params = self.params.resolve()?;
        let t_end = match &self.t_end {
            Some(text) => positive_time("t-end", text, &scope(&params))?,
            None => Figures::new(&Response::new(&params)).natural_span,
        };
        Response::new(&params)
            .check_horizon(t_end)
            .map_err(|error| CliError::option("t-end", error))?;
        Ok((params, t_end))
    }
}

/// The columns after t.
const COLUMNS: [&str; 3] = ["x", "v", "a"];

pub fn run(args: &ResponseArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let (params, t_end) = args.motion.resolve()?;
    let method = Method::from(args.method);
    let sampler = Sampler::new(&params);
    let samples = sampler
        .samples(method, t_end, args.samples)
        .map_err(|error| match error {
            SampleError::TooFewSamples { .. } => CliError::option("samples", error),
            SampleError::InvalidEndTime { .. } => CliError::option("t-end", error),
            SampleError::Expm(_) | SampleError::TooStiffForRk45 { .. } => {
                CliError::option("method", error)
            }
            SampleError::Integrator(_) => CliError::failure(error.to_string()),
        })?;
    let rows = samples.map(|sample| -> Result<Row, CliError> {
        let (t, s) = sample.map_err(|error| CliError::failure(error.to_string()))?;
        Ok((t, [s.x, s.v, s.a]))
    });
    stream(out, |out| match args.format {
        Format::Csv => write_csv(out, COLUMNS, rows),
        Format::Json => {
            // `{"method": …, "params": {…}, "samples": […]}`.
            let params = serde_json::to_string(&params).map_err(io::Error::other)?;
            let head = format!("\"method\":\"{}\",\"params\":{params}", method.name());
            write_json(out, &head, COLUMNS, rows)
        }
    })
}
