//! `zeta render`: one frame of the workbook as plain text (exactly H lines
//! of at most W columns, no escape codes), drawn by the same view code as
//! the terminal UI.

use std::path::Path;

use clap::Args;

use super::CliError;
use super::params::{ParamArgs, SetArgs};
use super::workbook;
use crate::app::{Action, Model, update};
use crate::draw;
use crate::ui::theme::Theme;
use crate::ui::{MIN_HEIGHT, MIN_WIDTH, render};

/// The largest width and height of a rendered frame: 10⁶ cells, some 50 MB
/// of buffer (65535 × 65535 asked for 206 GB and aborted).
pub const MAX_SIZE: i64 = 1000;

/// One frame of a lesson step as plain text, at least the workbook's own
/// minimum of [`MIN_WIDTH`] × [`MIN_HEIGHT`] (a smaller frame would only ask
/// for a larger terminal).
#[derive(Debug, Clone, Args)]
#[command(
    mut_args(super::params::lesson_default),
    after_help = "Examples:\n  zeta render --lesson underdamped --step 1\n  zeta render --lesson explorer --step 2 --c \"2*sqrt(k*m)\" --width 80 --height 24 --ascii\n  zeta render --lesson spring-pendulum --step 3 --set c=21.08\n  zeta render --lesson underdamped --step 2 --student s123\n  zeta render --assignment hw3.toml --student s123 --lesson underdamped --step 2"
)]
pub struct RenderArgs {
    /// The lesson's id (see `zeta lessons`)
    #[arg(long, value_name = "ID")]
    pub lesson: String,
    /// The step, counting from 1
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub step: i64,
    /// Width in columns (60 to 1000, the workbook's minimum width up)
    #[arg(
        long,
        value_name = "W",
        default_value_t = 120,
        allow_hyphen_values = true,
        value_parser = clap::value_parser!(u16).range(MIN_WIDTH as i64..=MAX_SIZE)
    )]
    pub width: u16,
    /// Height in lines (18 to 1000, the workbook's minimum height up)
    #[arg(
        long,
        value_name = "H",
        default_value_t = 40,
        allow_hyphen_values = true,
        value_parser = clap::value_parser!(u16).range(MIN_HEIGHT as i64..=MAX_SIZE)
    )]
    pub height: u16,
    /// Parameters replacing the lesson's own (the lesson's values for the rest)
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub set: SetArgs,
    /// Draw with ASCII only: no Braille, no box drawing
    #[arg(long)]
    pub ascii: bool,
    /// The frame on the numbers drawn for this student (as `zeta --student ID` shows them)
    #[arg(long, value_name = "ID")]
    pub student: Option<String>,
    /// The frame on the student's numbers in this assignment (with --student)
    #[arg(long, value_name = "FILE", requires = "student")]
    pub assignment: Option<std::path::PathBuf>,
}

pub fn run(args: &RenderArgs, lessons_dir: Option<&Path>) -> Result<String, CliError> {
    let model = model(args, lessons_dir)?;
    let theme = Theme::new(false, args.ascii);
    let (buf, _) = render::frame(&model, &theme, args.width, args.height);
    Ok(render::text(&buf))
}

/// The model at the requested lesson, step and parameters.
pub fn model(args: &RenderArgs, lessons_dir: Option<&Path>) -> Result<Model, CliError> {
    let opened = args
        .assignment
        .as_deref()
        .map(|path| {
            if lessons_dir.is_some() {
                return Err(CliError::option(
                    "lessons",
                    "an assignment names its own lessons (its lessons field): give one or the other",
                ));
            }
            super::assignment::open(path)
        })
        .transpose()?;
    let (lessons, seed) = match opened {
        Some(opened) => (opened.lessons, Some(opened.assignment.seed)),
        None => (workbook::load_lessons(lessons_dir)?, None),
    };
    let index = workbook::lesson_index(&lessons, &args.lesson)?;
    let steps = lessons[index].steps.len();
    if args.step < 1 || args.step as usize > steps {
        return Err(CliError::option(
            "step",
            format!(
                "lesson '{}' has steps 1 to {steps}, got {}",
                args.lesson, args.step
            ),
        ));
    }
    let student = args
        .student
        .as_deref()
        .map(|id| draw::student_id(id).map_err(|why| CliError::option("student", why)))
        .transpose()?;
    let mut model = Model::new(lessons).ok_or_else(|| CliError::input("there are no lessons"))?;
    let numbers = match (student, seed) {
        (Some(student), Some(seed)) => Some(Action::DrawAssignment(draw::Key::assignment(
            &seed, &student,
        ))),
        (Some(student), None) => Some(Action::DrawFor(draw::Key::practice(&student))),
        (None, _) => None,
    };
    if let Some(action) = numbers {
        update(&mut model, action);
    }
    let step = args.step as usize - 1;
    update(
        &mut model,
        Action::OpenAt {
            lesson: index,
            step,
        },
    );
    args.set.check_not_in(&args.params)?;
    let inputs = model.lesson().inputs.clone();
    let names = inputs.names();
    let texts = args
        .set
        .over(&names, &args.params.given_over(&names, model.texts())?)?;
    inputs
        .resolve_after(&texts, Some(model.setting()))
        .map_err(|error| {
            let name = error.name().to_owned();
            CliError::option(&name, error)
        })?;
    update(&mut model, Action::SetTexts(texts));
    Ok(model)
}
