//! Bare `zeta`: the workbook in the terminal, where the student left off or
//! at `--lesson ID`; and the lesson loading it shares with `zeta render`.

use std::io::{self, IsTerminal, Write};
use std::path::Path;
use std::process::ExitCode;

use super::CliError;
use crate::app::{Action, Model, update};
use crate::draw;
use crate::identify::Record;
use crate::identify::table::Layout;
use crate::lesson::{Lesson, mystery, record};
use crate::lesson_folder;
use crate::progress::{Autosave, Place, Saver, Store};
use crate::sanitize;
use crate::tui;
use crate::ui::theme::Theme;

/// What bare `zeta` was asked for.
#[derive(Debug, Clone, Copy)]
pub struct WorkbookArgs<'a> {
    /// `--lesson ID`: open this lesson at step 1.
    pub lesson: Option<&'a str>,
    /// `--ascii`.
    pub ascii: bool,
    /// `--lessons DIR`.
    pub lessons_dir: Option<&'a Path>,
    /// `--export-dir DIR`: where `e` writes.
    pub export_dir: Option<&'a Path>,
    /// `--data FILE`: the lab lesson on this record.
    pub data: Option<&'a Path>,
    /// `--seed N`: the lab lesson on the mystery system of this seed.
    pub seed: Option<u64>,
    /// `--student ID`: every lesson on numbers drawn for this student.
    pub student: Option<&'a str>,
}

/// Opens the workbook; returns when the student quits or the terminal goes.
pub fn run(args: WorkbookArgs<'_>) -> Result<ExitCode, CliError> {
    let student = args
        .student
        .map(|id| draw::student_id(id).map_err(|why| CliError::option("student", why)))
        .transpose()?;
    if student.is_some() && (args.data.is_some() || args.seed.is_some()) {
        let option = if args.data.is_some() { "data" } else { "seed" };
        return Err(CliError::option(
            option,
            "replaces the lab's record, which --student draws for you: give one or the other",
        ));
    }
    let mut lessons = load_lessons(args.lessons_dir)?;
    let mut status = Status::default();
    let index = match (lab_record(&args, &mut status)?, args.lesson) {
        (Some(_), Some(_)) => {
            let option = if args.data.is_some() { "data" } else { "seed" };
            return Err(CliError::option(
                option,
                "opens the lab lesson on the record: give it without --lesson",
            ));
        }
        (Some((record, source)), None) => {
            status.say(&format!(
                "measuring the record ({} samples)…",
                record.time.len()
            ));
            Some(
                record::measure(&mut lessons, record)
                    .map_err(|e| CliError::input(format!("{source}: {e}")))?,
            )
        }
        (None, lesson) => lesson.map(|id| lesson_index(&lessons, id)).transpose()?,
    };
    drop(status);
    if !tui::has_terminal() {
        return Err(CliError::input(
            "the workbook needs a terminal (stdin and stdout must be a TTY); for headless use see zeta --help",
        ));
    }
    let mut model = Model::new(lessons).ok_or_else(|| CliError::input("there are no lessons"))?;
    if let Some(dir) = args.export_dir {
        update(&mut model, Action::ExportTo(dir.to_path_buf()));
    }
    if let Some(student) = student {
        update(&mut model, Action::DrawFor(draw::Key::practice(&student)));
    }
    let place = match index {
        Some(index) => {
            update(
                &mut model,
                Action::OpenAt {
                    lesson: index,
                    step: 0,
                },
            );
            Place::Keep
        }
        None => Place::Resume,
    };
    let store = Store::locate(args.lessons_dir);
    let saver = Saver::start(Autosave::start(&mut model, store, place));
    let theme = Theme::new(color_wanted(), args.ascii);
    let ran = tui::run(&mut model, &theme, &saver);
    // The terminal is restored: what the last save has to say goes to stderr.
    for notice in saver.finish() {
        super::error::to_stderr(&format!("zeta: {notice}"));
    }
    match ran {
        Ok(exit) => Ok(ExitCode::from(exit.status())),
        Err(error) => {
            // stderr may be the terminal that failed: a failed write is not news.
            let _ = writeln!(io::stderr(), "zeta: cannot set up the terminal: {error}");
            Ok(ExitCode::from(super::error::FAILURE))
        }
    }
}

/// Colour unless the `NO_COLOR` environment variable is set to anything
/// non-empty (<https://no-color.org>).
fn color_wanted() -> bool {
    std::env::var_os("NO_COLOR").is_none_or(|value| value.is_empty())
}

/// The record the lab lesson opens on, and how messages name it: the
/// file of `--data` (read as `zeta identify` reads it), the mystery system
/// of `--seed`, or none.
fn lab_record(
    args: &WorkbookArgs<'_>,
    status: &mut Status,
) -> Result<Option<(Record, String)>, CliError> {
    match (args.data, args.seed) {
        (Some(_), Some(_)) => Err(CliError::option(
            "seed",
            "draws the lab lesson's record: give either --data or --seed",
        )),
        (Some(path), None) => {
            status.say(&format!("reading {}…", path.display()));
            let layout = Layout::default();
            let (record, source) = super::identify::read_record(path, &mut io::empty(), &layout)?;
            let record = record::enough(record, &source).map_err(CliError::input)?;
            Ok(Some((record, source)))
        }
        (None, Some(seed)) => Ok(Some((mystery::record(seed), format!("--seed {seed}")))),
        (None, None) => Ok(None),
    }
}

/// One line on stderr saying what is taking time before the workbook
/// opens (reading and measuring a record of 10⁷ samples takes seconds),
/// when stderr is a terminal; erased when a new one is said and when
/// dropped, so that an error or the workbook follows on a clean line.
#[derive(Default)]
struct Status {
    shown: bool,
}

impl Status {
    fn say(&mut self, text: &str) {
        let mut stderr = io::stderr();
        if stderr.is_terminal() {
            let _ = write!(stderr, "\r\x1b[2Kzeta: {}", sanitize::for_one_line(text));
            let _ = stderr.flush();
            self.shown = true;
        }
    }
}

impl Drop for Status {
    fn drop(&mut self) {
        if self.shown {
            let _ = write!(io::stderr(), "\r\x1b[2K");
        }
    }
}

/// The lessons of `dir`, or the built-in ones, checked at their starting
/// parameters (`zeta check-lessons` checks every preset too); problems are
/// bad input.
pub fn load_lessons(dir: Option<&Path>) -> Result<Vec<Lesson>, CliError> {
    lesson_folder::open_from(dir).map_err(|problems| {
        let first = problems.first().map_or_else(String::new, ToString::to_string);
        CliError::input(format!(
            "the lessons have {} problem(s), the first: {first} (zeta check-lessons lists them all)",
            problems.len()
        ))
    })
}

/// The index of lesson `id`; an unknown id names `--lesson` and lists the ids.
pub fn lesson_index(lessons: &[Lesson], id: &str) -> Result<usize, CliError> {
    lessons.iter().position(|l| l.id == id).ok_or_else(|| {
        let ids: Vec<&str> = lessons.iter().map(|l| l.id.as_str()).collect();
        CliError::option(
            "lesson",
            format!("no lesson '{id}'; the lessons are: {}", ids.join(", ")),
        )
    })
}
