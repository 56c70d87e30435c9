//! An assignment read from disk: the file through [`bounded_read`] (a
//! regular file of at most [`MAX_BYTES`], UTF-8), the lessons it draws on
//! (its `lessons` folder, relative to the file, else the built-in ones),
//! and the assignment checked against them ([`zeta_core::assignment`]).

use std::path::Path;

use crate::assignment::{self, Assignment};
use crate::bounded_read::{self, ReadError};
use crate::lesson::source::MAX_BYTES;
use crate::lesson::{Lesson, Problem, Source, loader};
use crate::lesson_folder;

/// An assignment and the lessons it draws on, both checked.
#[derive(Debug, Clone)]
pub struct Opened {
    pub assignment: Assignment,
    pub lessons: Vec<Lesson>,
}

/// The assignment at `path` and its lessons, or every problem found.
pub fn open(path: &Path) -> Result<Opened, Vec<Problem>> {
    let name = path.display().to_string();
    let bytes = bounded_read::regular_file(path, MAX_BYTES).map_err(|error| {
        let message = match error {
            ReadError::Folder => "is a folder, not an assignment file".to_string(),
            ReadError::NotFound => "no such file".to_string(),
            other => other.to_string(),
        };
        vec![Problem {
            file: name.clone(),
            location: None,
            message,
        }]
    })?;
    let source = Source::from_bytes(name, bytes).map_err(|problem| vec![problem])?;
    let file = assignment::parse(&source).map_err(|problem| vec![problem])?;
    let lessons = match &file.lessons {
        Some(folder) => {
            let dir = path
                .parent()
                .unwrap_or(Path::new("."))
                .join(folder.get_ref());
            lesson_folder::load_dir(&dir)?
        }
        None => loader::load_embedded()?,
    };
    let assignment = assignment::check(&source, &file, &lessons)?;
    Ok(Opened {
        assignment,
        lessons,
    })
}
