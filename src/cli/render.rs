//! `zeta render`: one frame of the workbook as plain text (exactly H lines
//! of at most W columns, no escape codes), drawn by the same view code as
//! the terminal UI.

use std::path::Path;

use clap::Args;

use super::CliError;
use super::params::{ParamArgs, SetArgs};
use super::workbook;
use crate::app::{Action, Model, update};
use crate::ui::render;
use crate::ui::theme::Theme;

/// One frame of a lesson step as plain text.
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "Examples:\n  zeta render --lesson underdamped --step 1\n  zeta render --lesson explorer --step 2 --c \"2*sqrt(k*m)\" --width 80 --height 24 --ascii\n  zeta render --lesson spring-pendulum --step 3 --set c=21.08"
)]
pub struct RenderArgs {
    /// The lesson's id (see `zeta lessons`)
    #[arg(long, value_name = "ID")]
    pub lesson: String,
    /// The step, counting from 1
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub step: i64,
    /// Width in columns
    #[arg(
        long,
        value_name = "W",
        default_value_t = 120,
        allow_hyphen_values = true
    )]
    pub width: u16,
    /// Height in lines
    #[arg(
        long,
        value_name = "H",
        default_value_t = 40,
        allow_hyphen_values = true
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
}

pub fn run(args: &RenderArgs, lessons_dir: Option<&Path>) -> Result<String, CliError> {
    let model = model(args, lessons_dir)?;
    let theme = Theme::new(false, args.ascii);
    let (buf, _) = render::frame(&model, &theme, args.width, args.height);
    Ok(render::text(&buf))
}

/// The model at the requested lesson, step and parameters.
pub fn model(args: &RenderArgs, lessons_dir: Option<&Path>) -> Result<Model, CliError> {
    let lessons = workbook::load_lessons(lessons_dir)?;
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
    let mut model = Model::new(lessons).ok_or_else(|| CliError::input("there are no lessons"))?;
    let step = args.step as usize - 1;
    update(
        &mut model,
        Action::OpenAt {
            lesson: index,
            step,
        },
    );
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
