//! A lesson at other starting values (a student's own): its start resolved
//! there and its texts ([`super::written`]) rendered there.

use std::sync::Arc;

use super::Lesson;
use super::formula;
use super::written::{StartError, StepTexts, WrittenError};

impl Lesson {
    /// The lesson at other starting texts (one per parameter, in the
    /// panel's order): its start resolved there and its texts rendered
    /// there; `drawn` when they are a student's own.
    pub fn with_start(&self, texts: Vec<String>, drawn: bool) -> Result<Lesson, StartError> {
        self.clone().started(texts, drawn)
    }

    /// [`Lesson::with_start`], taking the lesson.
    pub fn started(mut self, texts: Vec<String>, drawn: bool) -> Result<Lesson, StartError> {
        self.inputs = self.inputs.with_starts(texts);
        self.start = self
            .inputs
            .resolve(&self.inputs.start_texts())
            .map_err(StartError::Setting)?;
        self.drawn = drawn;
        render(&mut self, drawn).map_err(StartError::Written)?;
        Ok(self)
    }
}

/// Puts `lesson`'s texts, rendered at its starting values, into its steps;
/// `drawn` when they are a student's own. The first template without a
/// value there is the error (its text is left as written).
pub fn render(lesson: &mut Lesson, drawn: bool) -> Result<(), WrittenError> {
    let written = Arc::clone(&lesson.written);
    if !written.templated {
        return Ok(());
    }
    let start = lesson.start.clone();
    let mut first = written
        .summary_in(&super::StepScope::new(&start), drawn)
        .map(|summary| lesson.summary = summary)
        .err();
    for (s, (step, texts)) in lesson.steps.iter_mut().zip(&written.steps).enumerate() {
        let scope = formula::run(&step.formulas, &start, |_, _, _| {});
        let into = StepTexts {
            text: &mut step.text,
            after: &mut step.after,
            presets: &mut step.presets,
            exercise: step.exercise.as_mut(),
        };
        if let Err(error) = texts.render_into(s, &scope, drawn, into) {
            first.get_or_insert(error);
        }
    }
    match first {
        Some(error) => Err(error),
        None => Ok(()),
    }
}
