//! The student's progress as data: where they are (lesson id and step) and
//! the exercises they solved or had revealed, and the JSON both front ends
//! keep it in (`progress.json` in the terminal, the browser's localStorage
//! on the page). Where the text is kept, and how two writers are kept
//! apart, is the front end's business.

pub mod file;

use std::collections::BTreeSet;

pub use file::{Extra, FORMAT_VERSION, LoadError, Saved, parse, to_text};

use crate::app::{Action, Model, update};

/// Where the student is, and what they solved.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Progress {
    /// The id of the open lesson.
    pub lesson: String,
    /// The open step, counting from 1 as the header does.
    pub step: usize,
    /// The exercises answered right, by [`Model::exercise_key`].
    pub solved: BTreeSet<String>,
    /// The exercises whose answer was revealed, keyed like `solved`.
    pub revealed: BTreeSet<String>,
}

impl Progress {
    /// This progress saved over `saved` (what the file or the storage holds
    /// now, if anything usable): the solved and revealed exercises are the
    /// union of both, the place is this one's; with the fields to write
    /// back that this format does not know.
    pub fn merged_over(&self, saved: Option<Saved>) -> (Progress, Extra) {
        let mut merged = self.clone();
        let extra = match saved {
            Some(saved) => {
                merged.solved.extend(saved.solved);
                merged.revealed.extend(saved.revealed);
                saved.extra
            }
            None => Default::default(),
        };
        (merged, extra)
    }

    /// The progress the model shows now.
    pub fn of(model: &Model) -> Progress {
        Progress {
            lesson: model.lesson().id.clone(),
            step: model.step_index() + 1,
            solved: model.solved().clone(),
            revealed: model.revealed().clone(),
        }
    }
}

/// Restores the solved and revealed exercises of `saved` and, when
/// `open_place`, opens its lesson and step (a step past the lesson's end
/// opens its last: lessons may shrink). `Ok(true)` when the saved place
/// was opened, `Err` saying why it could not be. Both front ends restore
/// with it.
pub fn restore(model: &mut Model, saved: Saved, open_place: bool) -> Result<bool, String> {
    update(
        model,
        Action::RestoreSolved(saved.solved.into_iter().collect()),
    );
    update(
        model,
        Action::RestoreRevealed(saved.revealed.into_iter().collect()),
    );
    if !open_place {
        return Ok(false);
    }
    let (lesson, step) = saved.position?;
    let index = model
        .lessons()
        .iter()
        .position(|l| l.id == lesson)
        .ok_or_else(|| format!("there is no lesson '{lesson}' here"))?;
    update(
        model,
        Action::OpenAt {
            lesson: index,
            step: step - 1,
        },
    );
    Ok(true)
}
