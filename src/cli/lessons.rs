//! `zeta lessons` and `zeta check-lessons`: the list of lessons, and a check
//! of lesson files that lists every problem, one per line, as
//! `file:line:column: message`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use serde_json::json;

use super::CliError;
use crate::lesson::{Lesson, Problem};
use crate::lesson_folder;
use crate::sanitize::for_one_line;

/// The lessons: id, number of steps, title.
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "Examples:\n  zeta lessons\n  zeta lessons --json\n  zeta --lessons my-lessons lessons"
)]
pub struct LessonsArgs {
    /// Print a JSON array of {id, title, steps, summary, order} instead of the list
    #[arg(long)]
    pub json: bool,
}

/// Validate lesson files; exit status 2 with every problem on stderr.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:\n  zeta check-lessons\n  zeta check-lessons my-lessons")]
pub struct CheckLessonsArgs {
    /// The folder of *.toml lesson files (default: the --lessons folder, else
    /// the lessons built into zeta)
    pub dir: Option<PathBuf>,
}

/// `zeta lessons`: the lessons of `dir` (`--lessons`), or the built-in ones.
pub fn list(args: &LessonsArgs, dir: Option<&Path>) -> Result<String, CliError> {
    let lessons = lesson_folder::open_from(dir).map_err(|problems| problems_error(&problems))?;
    if args.json {
        let array: Vec<_> = lessons
            .iter()
            .map(|l| {
                json!({
                    "id": l.id,
                    "title": l.title,
                    "steps": l.steps.len(),
                    "summary": l.summary,
                    "order": l.order,
                })
            })
            .collect();
        let text = serde_json::to_string_pretty(&array)
            .map_err(|error| CliError::failure(error.to_string()))?;
        return Ok(text + "\n");
    }
    Ok(table(&lessons))
}

/// `zeta check-lessons [DIR]`: `N lessons, M steps: no problems`, or every
/// problem on stderr and exit status 2.
pub fn check(args: &CheckLessonsArgs, dir: Option<&Path>) -> Result<String, CliError> {
    let lessons = lesson_folder::load_from(args.dir.as_deref().or(dir))
        .map_err(|problems| problems_error(&problems))?;
    let mut problems = crate::ui::giveaways::check(&lessons);
    problems.extend(crate::draw::check(&lessons));
    if !problems.is_empty() {
        return Err(problems_error(&problems));
    }
    let steps: usize = lessons.iter().map(|l| l.steps.len()).sum();
    Ok(format!(
        "{}, {}: no problems\n",
        counted(lessons.len(), "lesson"),
        counted(steps, "step")
    ))
}

/// One line per lesson: id, steps, title, in columns, each on one line as
/// [`for_one_line`] shows it (they come from lesson files).
fn table(lessons: &[Lesson]) -> String {
    let ids: Vec<_> = lessons.iter().map(|l| for_one_line(&l.id)).collect();
    let id_width = ids.iter().map(|id| id.chars().count()).max().unwrap_or(0);
    let steps: Vec<String> = lessons
        .iter()
        .map(|l| counted(l.steps.len(), "step"))
        .collect();
    let steps_width = steps.iter().map(|s| s.chars().count()).max().unwrap_or(0);
    let mut text = String::new();
    for ((lesson, id), steps) in lessons.iter().zip(&ids).zip(&steps) {
        let _ = writeln!(
            text,
            "{id:<id_width$}  {steps:>steps_width$}  {}",
            for_one_line(&lesson.title)
        );
    }
    text
}

/// `1 step`, `5 steps`.
fn counted(count: usize, noun: &str) -> String {
    let plural = if count == 1 { "" } else { "s" };
    format!("{count} {noun}{plural}")
}

/// Prints every problem on stderr, one per line, and gives the error that
/// ends the command with exit status 2.
fn problems_error(problems: &[Problem]) -> CliError {
    for problem in problems {
        super::error::to_stderr(&problem.to_string());
    }
    CliError::input(format!(
        "{} in the lesson files",
        counted(problems.len(), "problem")
    ))
}
