//! The terminal performs what [`update`] asks of it ([`Effect`]): an
//! export's files are written into their folder, never replacing one; a
//! changed progress is reported to the caller, who offers it to the
//! [`Saver`](crate::progress::Saver).

use crate::app::{Action, Effect, Export, Model, update};
use crate::export::files;

/// Performs `effects`; whether one of them asked for the progress to be
/// saved (the caller saves it). The outcome of an export reaches the model
/// as [`Action::Exported`].
pub fn perform(model: &mut Model, effects: Vec<Effect>) -> bool {
    let mut save = false;
    for effect in effects {
        match effect {
            Effect::SaveProgress(_) => save = true,
            Effect::Export(export) => {
                let more = update(model, write(&export));
                save |= perform(model, more);
            }
        }
    }
    save
}

/// Writes the files of `export`; the action that tells the model how it went.
fn write(export: &Export) -> Action {
    let contents: Vec<(&str, &str)> = export
        .files
        .iter()
        .map(|(extension, text)| (*extension, text.as_str()))
        .collect();
    let outcome =
        files::write_new(&export.dir, &export.stem, &contents).map_err(|error| error.to_string());
    Action::Exported {
        dir: export.dir.clone(),
        outcome,
    }
}
