//! The command line: bare `zeta` opens the workbook; `zeta solve`,
//! `response`, `plot`, … are headless. Each subcommand is one file; this one
//! parses arguments and dispatches.
//!
//! Every failure is one line on stderr and exit status 2 for bad input (1
//! for anything else); nothing is written on stdout then.

pub mod assignment;
pub mod completions;
mod error;
pub mod example;
pub mod identify;
pub mod lessons;
pub mod man;
pub mod markdown;
pub mod output;
pub mod params;
pub mod plot;
pub mod render;
pub mod response;
pub mod simulate;
pub mod solve;
pub mod stdout;
pub mod workbook;

use std::ffi::OsString;
use std::io;
use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{Parser, Subcommand};

pub use error::CliError;
use stdout::{Reader, Stdout, print};

/// zeta: a terminal workbook on the free vibration of a damped spring-mass
/// system, m·ẍ + c·ẋ + k·x = 0.
#[derive(Debug, Parser)]
#[command(
    name = "zeta",
    version,
    about = "A terminal workbook on the free vibration of a damped spring-mass system",
    after_help = "Without a command, zeta opens the workbook in the terminal, where you left off\n\
                  (zeta --lesson ID: at that lesson; the keys are in docs/user-guide.md and behind ?).\n\n\
                  PARAMS (for solve, response, plot): --m --c --k --x0 --v0, each a number or an\n\
                  expression that may use the others, e.g. --c \"2*sqrt(k*m)\".\n\
                  Defaults: m = 0.1 kg, c = 0.5 N·s/m, k = 40 N/m, x0 = 0.1 m, v0 = 10 m/s.\n\n\
                  Examples:\n  zeta\n  zeta --lesson underdamped --ascii\n  zeta --student s123\n  zeta solve --c 4\n  zeta response --t-end 2 --samples 5\n  zeta plot --c 8\n  zeta plot --format svg --kind phase > phase.svg\n  zeta --export-dir ~/report   (then e in the workbook)"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Read the lessons of this folder (*.toml) instead of the built-in ones
    #[arg(long, global = true, value_name = "DIR")]
    pub lessons: Option<std::path::PathBuf>,
    /// Open the workbook at this lesson, step 1 (see `zeta lessons`)
    #[arg(long, value_name = "ID")]
    pub lesson: Option<String>,
    /// Draw the workbook with ASCII only: no Braille, no box drawing
    #[arg(long)]
    pub ascii: bool,
    /// Where the workbook's e writes the plot's SVG and CSV [default: the current folder]
    #[arg(long, value_name = "DIR")]
    pub export_dir: Option<std::path::PathBuf>,
    /// Open the lab lesson on your own record (a table of t and x, as zeta identify reads it)
    #[arg(long, value_name = "FILE")]
    pub data: Option<std::path::PathBuf>,
    /// Open the lab lesson on a mystery system: its hidden parameters drawn from this seed
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Every lesson on numbers of your own, drawn from this id (letters, digits, . _ - @ +)
    #[arg(long, value_name = "ID")]
    pub student: Option<String>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Derived quantities, regime, roots, closed form and figures of one system (text, JSON or Markdown)
    Solve(solve::SolveArgs),
    /// The response x, v, a sampled at N times, as CSV or JSON
    Response(response::ResponseArgs),
    /// A chart of x(t) in the terminal, or any theory plot as an SVG picture
    Plot(plot::PlotArgs),
    /// A worked example simulated (spring-pendulum, bicycle-suspension), as CSV or JSON
    Simulate(simulate::SimulateArgs),
    /// The worked examples (list), or one: its model, equivalent system and goals solved
    Example(example::ExampleArgs),
    /// One frame of the workbook as plain text
    Render(render::RenderArgs),
    /// ζ and ωn of a measured free decay (a table of t and x): fit and log decrement
    Identify(identify::IdentifyArgs),
    /// The lessons: id, number of steps, title
    Lessons(lessons::LessonsArgs),
    /// Validate lesson files (exit 2 listing every problem as file:line:column)
    CheckLessons(lessons::CheckLessonsArgs),
    /// Validate an assignment file (exit 2 listing every problem as file:line:column)
    CheckAssignment(assignment::CheckAssignmentArgs),
    /// An assignment's answer key for one student (--key --student ID)
    Grade(assignment::GradeArgs),
    /// A completion script for bash, zsh, fish or powershell
    Completions(completions::CompletionsArgs),
    /// The manual pages in roff: zeta(1), or one command's (zeta man | man -l -)
    Man(man::ManArgs),
}

/// Parses `args` (the first is the program name) and runs the command.
pub fn run(args: impl IntoIterator<Item = OsString>) -> ExitCode {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(error) => return clap_error(error),
    };
    let Some(command) = &cli.command else {
        let args = workbook::WorkbookArgs {
            lesson: cli.lesson.as_deref(),
            ascii: cli.ascii,
            lessons_dir: cli.lessons.as_deref(),
            export_dir: cli.export_dir.as_deref(),
            data: cli.data.as_deref(),
            seed: cli.seed,
            student: cli.student.as_deref(),
        };
        return workbook::run(args).unwrap_or_else(|error| error.report());
    };
    let lab = cli.data.is_some() || cli.seed.is_some() || cli.student.is_some();
    if cli.lesson.is_some() || cli.ascii || cli.export_dir.is_some() || lab {
        let option = if cli.student.is_some() {
            "student"
        } else if cli.ascii {
            "ascii"
        } else if cli.lesson.is_some() {
            "lesson"
        } else if cli.data.is_some() {
            "data"
        } else if cli.seed.is_some() {
            "seed"
        } else {
            "export-dir"
        };
        return CliError::option(
            option,
            "opens the workbook: give it without a command (zeta render takes its own)",
        )
        .report();
    }
    let mut out = Stdout::lock();
    let result = match command {
        Command::Solve(args) => {
            let reader = match (args.json, args.format) {
                (true, _) | (_, solve::SolveFormat::Json) => Reader::Program,
                _ => Reader::Person,
            };
            solve::run(args).and_then(|text| print(text, reader))
        }
        Command::Response(args) => response::run(args, &mut out),
        Command::Plot(args) => {
            let reader = match args.format {
                plot::PlotFormat::Text => Reader::Person,
                plot::PlotFormat::Svg => Reader::Program,
            };
            plot::run(args).and_then(|text| print(text, reader))
        }
        Command::Simulate(args) => simulate::run(args, &mut out),
        Command::Example(args) => example::run(args, cli.lessons.as_deref())
            .and_then(|text| print(text, json_or_person(args.json))),
        Command::Render(args) => {
            render::run(args, cli.lessons.as_deref()).and_then(|text| print(text, Reader::Person))
        }
        Command::Identify(args) => identify::run(args, &mut io::stdin().lock())
            .and_then(|text| print(text, json_or_person(args.json))),
        Command::Lessons(args) => lessons::list(args, cli.lessons.as_deref())
            .and_then(|text| print(text, json_or_person(args.json))),
        Command::CheckLessons(args) => lessons::check(args, cli.lessons.as_deref())
            .and_then(|text| print(text, Reader::Person)),
        Command::CheckAssignment(args) => {
            assignment::check(args).and_then(|text| print(text, Reader::Person))
        }
        Command::Grade(args) => {
            assignment::grade(args).and_then(|text| print(text, json_or_person(args.json)))
        }
        Command::Completions(args) => {
            completions::run(args).and_then(|text| print(text, Reader::Program))
        }
        Command::Man(args) => man::run(args).and_then(|text| print(text, Reader::Program)),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => error.report(),
    }
}

/// A program reads `--json` output; a person reads the rest.
fn json_or_person(json: bool) -> Reader {
    if json {
        Reader::Program
    } else {
        Reader::Person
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
