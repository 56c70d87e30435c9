//! `zeta simulate NAME`: a worked example's simulation (the nonlinear
//! pendulum, the wheel's linear equation) sampled at t_i = i·T/(N−1),
//! streamed as CSV or JSON (memory does not grow with N).

use std::io::Write;

use clap::Args;

use super::CliError;
use super::output::{Format, Row, stream, write_csv, write_json};
use super::params::positive_time;
use crate::expr::{self, DefinitionError, DefinitionErrorKind};
use crate::format::{compact, number_text};
use crate::physics::examples::{
    Bicycle, Dynamics, Example, ModelError, Simulation, SpringPendulum,
};
use crate::physics::ode::OdeError;

/// A worked example simulated over time.
#[derive(Debug, Clone, Args)]
#[command(
    override_usage = "zeta simulate <NAME> [OPTIONS]",
    after_help = "The spring-pendulum is the tutorial's multibody model: a massless rod pivoted at the\n\
                  origin, mass m at l, a spring-damper (k, c) from l/2 to the fixed point\n\
                  (-0.25, -0.25) m with natural length 0.25 m (neither moves with l), gravity g\n\
                  along -y, θ from the downward vertical. It is integrated without linearising. CSV columns\n\
                  t,theta,omega,alpha (s, rad, rad/s, rad/s²).\n\
                  The bicycle-suspension is the wheel on two parallel spring-dampers,\n\
                  m·ÿ + 2·c1·ẏ + 2·k1·y = 0 (y < 0 compresses). CSV columns t,y,v,a (s, m, m/s, m/s²).\n\n\
                  Each parameter is a number or an expression over the example's other names\n\
                  (m l k g c theta0 theta_dot0, or m k1 c1 y0 v0), e.g. --c \"0.28*75.25\".\n\n\
                  Examples:\n  zeta simulate spring-pendulum\n  zeta simulate spring-pendulum --theta0 1 --c 0 --t-end 10\n  zeta simulate spring-pendulum --c \"2*21.08\" --format json\n  zeta simulate bicycle-suspension --c1 100 --samples 2001"
)]
pub struct SimulateArgs {
    /// The example: spring-pendulum or bicycle-suspension
    // Optional to clap so that a missing NAME gets our one-line message.
    #[arg(value_name = "NAME")]
    pub name: Option<String>,
    /// Mass m in kg [default: 2 (pendulum), 3 (bicycle)]
    #[arg(long, value_name = "EXPR", allow_hyphen_values = true)]
    pub m: Option<String>,
    /// Rod length l in m [default: 0.5]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Spring-pendulum"
    )]
    pub l: Option<String>,
    /// Spring stiffness k in N/m [default: 20]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Spring-pendulum"
    )]
    pub k: Option<String>,
    /// Gravity g in m/s² [default: 9.81]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Spring-pendulum"
    )]
    pub g: Option<String>,
    /// Damping c in N·s/m [default: 21.08, the tutorial's design]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Spring-pendulum"
    )]
    pub c: Option<String>,
    /// Initial angle θ0 in rad [default: 0.175]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Spring-pendulum"
    )]
    pub theta0: Option<String>,
    /// Initial angular velocity θ̇0 in rad/s [default: 0]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Spring-pendulum"
    )]
    pub theta_dot0: Option<String>,
    /// Stiffness k1 of each spring in N/m [default: 50000]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Bicycle-suspension"
    )]
    pub k1: Option<String>,
    /// Damping c1 of each damper in N·s/m [default: 547.72, the tutorial's 100·√30 to 5 digits]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Bicycle-suspension"
    )]
    pub c1: Option<String>,
    /// Initial displacement y0 in m [default: 0]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Bicycle-suspension"
    )]
    pub y0: Option<String>,
    /// Initial velocity v0 in m/s, negative compresses [default: -1]
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        help_heading = "Bicycle-suspension"
    )]
    pub v0: Option<String>,
    /// End time T in s, a number or an expression over the example's names
    /// [default: 4 (pendulum), 0.2 (bicycle)]
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub t_end: Option<String>,
    /// Number of samples N ≥ 2, at t_i = i·T/(N−1)
    #[arg(
        long,
        value_name = "N",
        default_value_t = 401,
        allow_hyphen_values = true
    )]
    pub samples: usize,
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
}

impl SimulateArgs {
    /// Every model option as (the name expressions use, the text given).
    fn given(&self) -> [(&'static str, Option<&str>); 11] {
        [
            ("m", self.m.as_deref()),
            ("l", self.l.as_deref()),
            ("k", self.k.as_deref()),
            ("g", self.g.as_deref()),
            ("c", self.c.as_deref()),
            ("theta0", self.theta0.as_deref()),
            ("theta_dot0", self.theta_dot0.as_deref()),
            ("k1", self.k1.as_deref()),
            ("c1", self.c1.as_deref()),
            ("y0", self.y0.as_deref()),
            ("v0", self.v0.as_deref()),
        ]
    }

    /// The example's parameters in the order of `defaults` (its names and
    /// tutorial values): the texts given, else the defaults, resolved in
    /// dependency order. An option of the other example is an error.
    fn resolve<const N: usize>(
        &self,
        example: Example,
        defaults: [(&'static str, f64); N],
    ) -> Result<[f64; N], CliError> {
        let given = self.given();
        let is_own = |name: &str| defaults.iter().any(|&(own, _)| own == name);
        for (name, text) in given {
            let owner = Example::ALL
                .into_iter()
                .find(|other| names(*other).contains(&name));
            if let (Some(_), Some(owner)) = (text, owner)
                && !is_own(name)
            {
                return Err(CliError::option(
                    &option_name(name),
                    format!(
                        "is a parameter of {}, not of {}",
                        owner.name(),
                        example.name()
                    ),
                ));
            }
        }
        let definitions = defaults.map(|(name, default)| {
            let text = given
                .iter()
                .find(|(given_name, _)| *given_name == name)
                .and_then(|(_, text)| *text);
            (
                name,
                text.map_or_else(|| number_text(default), str::to_string),
            )
        });
        let values = expr::resolve(&definitions, &()).map_err(definition_error)?;
        let values: Vec<f64> = values.into_iter().map(|(_, value)| value).collect();
        values.try_into().map_err(|_| {
            CliError::failure("the parameters resolved to a different number of values")
        })
    }
}

/// The CLI spelling of a model name: `theta_dot0` → `theta-dot0`.
fn option_name(name: &str) -> String {
    name.replace('_', "-")
}

/// The names of an example's parameters.
fn names(example: Example) -> &'static [&'static str] {
    match example {
        Example::SpringPendulum => &SpringPendulum::NAMES,
        Example::BicycleSuspension => &Bicycle::NAMES,
    }
}

/// The example called `name`; a missing or unknown name lists the examples.
fn example(name: Option<&str>) -> Result<Example, CliError> {
    let names: Vec<&str> = Example::ALL.iter().map(|example| example.name()).collect();
    let names = names.join(", ");
    let Some(name) = name else {
        return Err(CliError::input(format!(
            "NAME: which example? The examples are {names}"
        )));
    };
    Example::from_name(name).ok_or_else(|| {
        CliError::input(format!(
            "NAME: unknown example '{name}'; the examples are {names}"
        ))
    })
}

/// `--c: unknown name 'kk' at column 3`, naming the option.
fn definition_error(error: DefinitionError) -> CliError {
    let option = option_name(error.name());
    match error.kind() {
        DefinitionErrorKind::Invalid(expr) => CliError::option(&option, expr),
        _ => CliError::option(&option, &error),
    }
}

fn model_error(error: ModelError) -> CliError {
    CliError::option(&option_name(error.name()), error)
}

pub fn run(args: &SimulateArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let example = example(args.name.as_deref())?;
    match example {
        Example::SpringPendulum => {
            let [m, l, k, g, c, theta0, theta_dot0] =
                args.resolve(example, SpringPendulum::TUTORIAL.named())?;
            let pendulum = SpringPendulum {
                m,
                l,
                k,
                g,
                c,
                theta0,
                theta_dot0,
                ..SpringPendulum::TUTORIAL
            };
            pendulum.validate().map_err(model_error)?;
            let output = Output {
                example,
                params: &pendulum.named(),
                columns: ["theta", "omega", "alpha"],
            };
            simulate(pendulum, &output, args, out)
        }
        Example::BicycleSuspension => {
            let [m, k1, c1, y0, v0] = args.resolve(example, Bicycle::TUTORIAL.named())?;
            let bicycle = Bicycle {
                m,
                k1,
                c1,
                y0,
                v0,
                ..Bicycle::TUTORIAL
            };
            bicycle.validate().map_err(model_error)?;
            let output = Output {
                example,
                params: &bicycle.named(),
                columns: ["y", "v", "a"],
            };
            simulate(bicycle, &output, args, out)
        }
    }
}

/// What the output names: the example, its parameters, and the columns of
/// q, q̇, q̈.
struct Output<'a> {
    example: Example,
    params: &'a [(&'static str, f64)],
    columns: [&'static str; 3],
}

fn simulate<M: Dynamics>(
    model: M,
    output: &Output<'_>,
    args: &SimulateArgs,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let t_end = match &args.t_end {
        Some(text) => positive_time("t-end", text, &output.params)?,
        None => output.example.default_t_end(),
    };
    let simulation = Simulation::new(model);
    let unreachable = |error: OdeError| {
        CliError::option(
            "t-end",
            format!("the simulation cannot reach {} s: {error}", compact(t_end)),
        )
    };
    // Refused before a step when T is beyond the step budget.
    let samples = simulation
        .samples(t_end, args.samples)
        .map_err(|error| match error {
            OdeError::TooFewSamples { .. } => CliError::option("samples", error),
            _ => unreachable(error),
        })?;
    // One run without output first: if the integration cannot reach T, say
    // so before anything is written (the stream repeats the same steps).
    simulation.state_at(t_end).map_err(unreachable)?;
    let rows = samples.map(|sample| -> Result<Row, CliError> {
        let (t, [position, velocity], acceleration) =
            sample.map_err(|error| CliError::failure(format!("the simulation failed: {error}")))?;
        Ok((t, [position, velocity, acceleration]))
    });
    stream(out, |out| match args.format {
        Format::Csv => write_csv(out, output.columns, rows),
        Format::Json => write_json(out, &json_head(output), output.columns, rows),
    })
}

/// `"example": …, "params": {…}`: the JSON object's fields before the
/// samples, the parameters in the example's own order (`Display` numbers
/// are valid JSON, see [`write_json`]).
fn json_head(output: &Output<'_>) -> String {
    let params: Vec<String> = output
        .params
        .iter()
        .map(|(name, value)| format!("\"{name}\":{value}"))
        .collect();
    format!(
        "\"example\":\"{}\",\"params\":{{{}}}",
        output.example.name(),
        params.join(",")
    )
}
