//! The terminal performs what [`update`] asks of it ([`Effect`]): an
//! export's files are written into their folder, never replacing one; a
//! changed progress is handed to the caller's save (the autosave).

use crate::app::{Action, Effect, Export, Model, update};
use crate::export::files;

/// Performs `effects`, calling `save` when the progress changed. The
/// outcome of an export reaches the model as [`Action::Exported`].
pub fn perform(model: &mut Model, effects: Vec<Effect>, save: &mut impl FnMut(&mut Model)) {
    for effect in effects {
        match effect {
            Effect::SaveProgress(_) => save(model),
            Effect::Export(export) => {
                let more = update(model, write(&export));
                perform(model, more, save);
            }
        }
    }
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
