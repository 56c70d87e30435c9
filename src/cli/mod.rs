//! The headless command line: `zeta solve`, `response`, `plot`, … Each
//! subcommand is one file; this one parses arguments and dispatches.
//!
//! Every failure is one line on stderr and exit status 2 for bad input (1
//! for anything else); nothing is written on stdout then.

mod error;
pub mod lessons;
pub mod params;
pub mod plot;
pub mod render;
pub mod response;
pub mod solve;

use std::ffi::OsString;
use std::io::{self, Write};
use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{Parser, Subcommand};

pub use error::CliError;

/// zeta: a terminal workbook on the free vibration of a damped spring-mass
/// system, m·ẍ + c·ẋ + k·x = 0.
#[derive(Debug, Parser)]
#[command(
    name = "zeta",
    version,
    about = "A terminal workbook on the free vibration of a damped spring-mass system",
    after_help = "PARAMS (for solve, response, plot): --m --c --k --x0 --v0, each a number or an\n\
                  expression that may use the others, e.g. --c \"2*sqrt(k*m)\".\n\
                  Defaults: m = 0.1 kg, c = 0.5 N·s/m, k = 40 N/m, x0 = 0.1 m, v0 = 10 m/s.\n\n\
                  Examples:\n  zeta solve --c 4\n  zeta response --t-end 2 --samples 5\n  zeta plot --c 8"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Read the lessons of this folder (*.toml) instead of the built-in ones
    #[arg(long, global = true, value_name = "DIR")]
    pub lessons: Option<std::path::PathBuf>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Derived quantities, regime, roots, closed form and figures of one system
    Solve(solve::SolveArgs),
    /// The response x, v, a sampled at N times, as CSV or JSON
    Response(response::ResponseArgs),
    /// A chart of x(t) in the terminal
    Plot(plot::PlotArgs),
    /// One frame of the workbook as plain text
    Render(render::RenderArgs),
    /// The lessons: id, number of steps, title
    Lessons(lessons::LessonsArgs),
    /// Validate lesson files (exit 2 listing every problem as file:line:column)
    CheckLessons(lessons::CheckLessonsArgs),
}

/// Parses `args` (the first is the program name) and runs the command.
pub fn run(args: impl IntoIterator<Item = OsString>) -> ExitCode {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(error) => return clap_error(error),
    };
    let stdout = io::stdout();
    let result = match &cli.command {
        None => print(usage()),
        Some(Command::Solve(args)) => solve::run(args).and_then(print),
        Some(Command::Response(args)) => response::run(args, &mut stdout.lock()),
        Some(Command::Plot(args)) => plot::run(args).and_then(print),
        Some(Command::Render(args)) => render::run(args, cli.lessons.as_deref()).and_then(print),
        Some(Command::Lessons(args)) => lessons::list(args, cli.lessons.as_deref()).and_then(print),
        Some(Command::CheckLessons(args)) => {
            lessons::check(args, cli.lessons.as_deref()).and_then(print)
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => error.report(),
    }
}

/// Help and version go to stdout with status 0; every other parse error is
/// bad input: its first line on stderr, status 2.
fn clap_error(error: clap::Error) -> ExitCode {
    match error.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = error.print();
            ExitCode::SUCCESS
        }
        _ => {
            let text = error.render().to_string();
            let first = text.lines().next().unwrap_or("invalid arguments");
            CliError::input(first.trim_start_matches("error: ")).report()
        }
    }
}

/// The short usage printed by a bare `zeta`.
fn usage() -> String {
    "zeta: a terminal workbook on the free vibration of a damped spring-mass system\n\n\
     usage: zeta <COMMAND> [OPTIONS]\n\n\
     commands:\n  \
       solve      derived quantities, regime, roots, closed form and figures\n  \
       response   the response x, v, a sampled at N times (CSV or JSON)\n  \
       plot       a chart of x(t) in the terminal\n  \
       lessons    the lessons: id, number of steps, title\n  \
       check-lessons  validate lesson files\n\n\
     Run `zeta <COMMAND> --help` for the options of each, or `zeta --help`.\n"
        .to_string()
}

/// Writes `text` to stdout; a closed pipe is not an error.
fn print(text: String) -> Result<(), CliError> {
    match io::stdout().lock().write_all(text.as_bytes()) {
        Ok(()) => Ok(()),
        Err(error) if error.kind() == io::ErrorKind::BrokenPipe => Ok(()),
        Err(error) => Err(CliError::failure(format!(
            "cannot write the output: {error}"
        ))),
    }
}
