//! `zeta response`: x, v and a sampled at t_i = i·T/(N−1), streamed as CSV
//! or JSON (memory does not grow with N).

use std::io::{self, Write};

use clap::{Args, ValueEnum};

use super::CliError;
use super::params::{ParamArgs, positive_time};
use crate::physics::sampling::{SampleError, Samples};
use crate::physics::{Figures, Method, Params, Response, Sampler, State};

/// The sampled response x(t), v(t), a(t).
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "Examples:\n  zeta response --t-end 2 --samples 5\n  zeta response --c 8 --t-end 1 --method rk45 --format json"
)]
pub struct ResponseArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    /// End time T in s, a number or an expression over m, c, k, x0, v0
    /// [default: a span that shows the motion settle]
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub t_end: Option<String>,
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

/// `--format` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    Csv,
    Json,
}

/// The end time given, or the natural span of the motion.
pub fn end_time(text: Option<&str>, params: &Params) -> Result<f64, CliError> {
    match text {
        Some(text) => positive_time("t-end", text, params),
        None => Ok(Figures::new(&Response::new(params)).natural_span),
    }
}

/// Growing motion can leave the range of an f64: refuse such a horizon up front.
pub fn check_representable(params: &Params, t_end: f64) -> Result<(), CliError> {
    let State { x, v, a } = Response::new(params).state(t_end);
    if x.is_finite() && v.is_finite() && a.is_finite() {
        Ok(())
    } else {
        Err(CliError::option(
            "t-end",
            format!(
                "the growing motion leaves the range of numbers zeta can represent (about 1.8e308) before t = {t_end} s; choose a shorter time"
            ),
        ))
    }
}

pub fn run(args: &ResponseArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let params = args.params.resolve()?;
    let t_end = end_time(args.t_end.as_deref(), &params)?;
    check_representable(&params, t_end)?;
    let method = Method::from(args.method);
    let sampler = Sampler::new(&params);
    let samples = sampler
        .samples(method, t_end, args.samples)
        .map_err(|error| match error {
            SampleError::TooFewSamples { .. } => CliError::option("samples", error),
            SampleError::InvalidEndTime { .. } => CliError::option("t-end", error),
            SampleError::Integrator(_) => CliError::failure(error.to_string()),
        })?;
    let mut out = io::BufWriter::with_capacity(1 << 16, out);
    let written = match args.format {
        Format::Csv => write_csv(&mut out, samples),
        Format::Json => write_json(&mut out, &params, method, samples),
    };
    finish(written.and_then(|()| out.flush().map_err(Failure::Io)))
}

/// What can go wrong once output has started.
enum Failure {
    Io(io::Error),
    Sampling(SampleError),
}

impl From<io::Error> for Failure {
    fn from(error: io::Error) -> Failure {
        Failure::Io(error)
    }
}

/// A closed pipe (`zeta response | head`) is the reader's choice, not an error.
fn finish(result: Result<(), Failure>) -> Result<(), CliError> {
    match result {
        Ok(()) => Ok(()),
        Err(Failure::Io(error)) if error.kind() == io::ErrorKind::BrokenPipe => Ok(()),
        Err(Failure::Io(error)) => Err(CliError::failure(format!(
            "cannot write the output: {error}"
        ))),
        Err(Failure::Sampling(error)) => Err(CliError::failure(error.to_string())),
    }
}

/// `t,x,v,a`, then one row a sample, in Rust's shortest round-trip form.
fn write_csv(out: &mut impl Write, samples: Samples<'_>) -> Result<(), Failure> {
    out.write_all(b"t,x,v,a\n")?;
    for sample in samples {
        let (t, s) = sample.map_err(Failure::Sampling)?;
        writeln!(out, "{t},{},{},{}", s.x, s.v, s.a)?;
    }
    Ok(())
}

/// `{"method": …, "params": {…}, "samples": [{"t": …, "x": …, "v": …, "a": …}, …]}`.
fn write_json(
    out: &mut impl Write,
    params: &Params,
    method: Method,
    samples: Samples<'_>,
) -> Result<(), Failure> {
    let params = serde_json::to_string(params).map_err(io::Error::other)?;
    write!(
        out,
        "{{\"method\":\"{}\",\"params\":{params},\"samples\":[",
        method.name()
    )?;
    for (i, sample) in samples.enumerate() {
        let (t, s) = sample.map_err(Failure::Sampling)?;
        let separator = if i == 0 { "" } else { "," };
        // Rust's `Display` is the shortest round-trip form and never uses
        // exponents, so every finite value is a valid JSON number.
        write!(
            out,
            "{separator}\n{{\"t\":{t},\"x\":{},\"v\":{},\"a\":{}}}",
            s.x, s.v, s.a
        )?;
    }
    out.write_all(b"\n]}\n")?;
    Ok(())
}
