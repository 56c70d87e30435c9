//! `zeta check-assignment FILE` (every problem as `file:line:column`) and
//! `zeta grade --assignment FILE --key --student ID`: one student's answer
//! key, each exercise's parameters as drawn for them and its answer.

use std::path::{Path, PathBuf};

use clap::Args;
use serde_json::{Value, json};

use super::CliError;
use crate::assignment::drawn::{self, Answer, KeyEntry};
use crate::assignment_file::{self, Opened};
use crate::draw;
use crate::format::{self, number_text};
use crate::lesson::Problem;
use crate::sanitize::for_one_line;

/// Validate an assignment file; exit status 2 with every problem on stderr.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:\n  zeta check-assignment hw1.toml")]
pub struct CheckAssignmentArgs {
    /// The assignment file (see docs/assignments.md)
    pub file: PathBuf,
}

/// An assignment's answer key for one student.
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "Examples:\n  zeta grade --assignment hw1.toml --key --student s123\n  zeta grade --assignment hw1.toml --key --student s123 --json"
)]
pub struct GradeArgs {
    /// The assignment file
    #[arg(long, value_name = "FILE")]
    pub assignment: PathBuf,
    /// The answer key: each exercise's values and its expected answer
    #[arg(long, required = true, requires = "student")]
    pub key: bool,
    /// Whose key (the id the student opened the assignment with)
    #[arg(long, value_name = "ID")]
    pub student: Option<String>,
    /// Print JSON instead of text
    #[arg(long)]
    pub json: bool,
}

/// `zeta check-assignment FILE`: a one-line summary, or every problem.
pub fn check(args: &CheckAssignmentArgs) -> Result<String, CliError> {
    let Opened {
        assignment,
        lessons,
    } = open(&args.file)?;
    let counted = lessons
        .iter()
        .filter(|l| assignment.counts_lesson(&l.id))
        .count();
    Ok(format!(
        "{} ({}): {} exercise(s) from {counted} lesson(s), {} attempt(s) each: no problems\n",
        assignment.id,
        for_one_line(&assignment.title),
        assignment.exercises.len(),
        assignment.attempts
    ))
}

/// The assignment at `path` and its lessons; problems are bad input, each
/// on stderr.
pub fn open(path: &Path) -> Result<Opened, CliError> {
    assignment_file::open(path).map_err(|problems| problems_error(&problems))
}

fn problems_error(problems: &[Problem]) -> CliError {
    for problem in problems {
        super::error::to_stderr(&problem.to_string());
    }
    CliError::input(format!("{} problem(s) in the assignment", problems.len()))
}

/// `zeta grade --assignment FILE --key --student ID [--json]`.
pub fn grade(args: &GradeArgs) -> Result<String, CliError> {
    let student = args.student.as_deref().unwrap_or_default();
    let student = draw::student_id(student).map_err(|why| CliError::option("student", why))?;
    let Opened {
        assignment,
        lessons,
    } = open(&args.assignment)?;
    let drawn = drawn::lessons(&assignment, &lessons, &student)
        .map_err(|error| CliError::input(error.to_string()))?;
    let key = drawn::key(&assignment, &drawn);
    if args.json {
        let exercises: Vec<Value> = key.iter().map(entry_json).collect();
        let value = json!({
            "assignment": assignment.id,
            "student": student,
            "exercises": exercises,
        });
        let text = serde_json::to_string_pretty(&value)
            .map_err(|error| CliError::failure(error.to_string()))?;
        return Ok(text + "\n");
    }
    let mut text = format!(
        "{} · {} · the key for {student}\n",
        assignment.id,
        for_one_line(&assignment.title)
    );
    for entry in &key {
        text.push_str(&entry_text(entry));
    }
    Ok(text)
}

/// `{"id", "params": {name: value}, "answer": {"value", "unit"} or {"formula"}}`.
fn entry_json(entry: &KeyEntry) -> Value {
    let params: serde_json::Map<String, Value> = entry
        .params
        .iter()
        .map(|(name, value)| (name.clone(), json!(value)))
        .collect();
    let answer = match &entry.answer {
        Answer::Value { value, unit } => json!({"value": value, "unit": unit}),
        Answer::Formula(formula) => json!({"formula": formula}),
        Answer::Undefined(why) => json!({"undefined": why}),
    };
    json!({"id": entry.id, "params": params, "answer": answer})
}

/// `underdamped/caption-zeta  m = 0.11, c = 1.1, …  →  0.24437`.
fn entry_text(entry: &KeyEntry) -> String {
    let params: Vec<String> = entry
        .params
        .iter()
        .map(|(name, value)| format!("{name} = {}", number_text(*value)))
        .collect();
    let answer = match &entry.answer {
        Answer::Value { value, unit } if unit.is_empty() => format::significant(*value, 6),
        Answer::Value { value, unit } => format!("{} {unit}", format::significant(*value, 6)),
        Answer::Formula(formula) => formula.clone(),
        Answer::Undefined(why) => format!("(no value: {why})"),
    };
    format!(
        "{}\n  {}\n  answer: {answer}\n",
        entry.id,
        params.join(", ")
    )
}
