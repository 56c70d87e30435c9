//! The student's progress as data: where they are (lesson id and step) and
//! the exercises they solved or had revealed, and the JSON both front ends
//! keep it in (`progress.json` in the terminal, the browser's localStorage
//! on the page). Where the text is kept, and how two writers are kept
//! apart, is the front end's business.

pub mod file;

use std::collections::BTreeSet;

pub use file::{FORMAT_VERSION, LoadError, Saved, parse, to_text};

use crate::app::Model;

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
