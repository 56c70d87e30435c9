//! What the page keeps and hands out: the progress in localStorage under
//! [`KEY`], in the same JSON as the terminal's progress.json (so the same
//! parser reads both, and the same merge keeps what another tab solved);
//! the place in the URL fragment; exports as downloads.

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Blob, BlobPropertyBag, Document, HtmlAnchorElement, Url, Window};

use zeta_core::app::Model;
use zeta_core::progress::{self, Progress};

/// The localStorage key of the progress.
pub const KEY: &str = "zeta.progress.json";

/// The progress saved in this browser, if any can be used.
fn saved(window: &Window) -> Option<progress::Saved> {
    let storage = window.local_storage().ok()??;
    let text = storage.get_item(KEY).ok()??;
    progress::parse(text.as_bytes()).ok()
}

/// Restores the saved progress into `model`: the solved and revealed
/// exercises, and the place (a fragment in the URL may then move it).
pub fn restore(window: &Window, model: &mut Model) {
    if let Some(saved) = saved(window) {
        if let Err(why) = progress::restore(model, saved, true) {
            let notice = format!("your solved exercises are kept, not your place: {why}");
            zeta_core::app::update(model, zeta_core::app::Action::Notice(notice));
        }
    }
}

/// Saves `progress` over what the storage holds (the union of solved and
/// revealed exercises, this place).
pub fn save(window: &Window, progress: &Progress) -> Result<(), String> {
    let storage = window
        .local_storage()
        .map_err(|e| format!("{e:?}"))?
        .ok_or("no localStorage")?;
    let (merged, extra) = progress.merged_over(saved(window));
    storage
        .set_item(KEY, &progress::to_text(&merged, &extra))
        .map_err(|e| format!("{e:?}"))
}

/// The place of the fragment `#lesson=ID&step=N` (step 1 without `step`).
pub fn fragment(window: &Window) -> Option<(String, usize)> {
    let hash = window.location().hash().ok()?;
    parse_fragment(&hash)
}

/// `#lesson=ID&step=N` read: the id and the step from 1.
fn parse_fragment(hash: &str) -> Option<(String, usize)> {
    let mut lesson = None;
    let mut step = 1;
    for pair in hash.trim_start_matches('#').split('&') {
        match pair.split_once('=') {
            Some(("lesson", id)) if !id.is_empty() => lesson = Some(id.to_string()),
            Some(("step", n)) => step = n.parse().ok().filter(|&n| n >= 1)?,
            _ => {}
        }
    }
    Some((lesson?, step))
}

/// Writes the place into the URL fragment without a new history entry.
pub fn set_fragment(window: &Window, lesson: &str, step: usize) {
    if let Ok(history) = window.history() {
        let url = format!("#lesson={lesson}&step={step}");
        let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&url));
    }
}

/// Offers `text` as a file `name` of type `kind` to download.
pub fn download(document: &Document, name: &str, kind: &str, text: &str) -> Result<(), JsValue> {
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let options = BlobPropertyBag::new();
    options.set_type(kind);
    let blob = Blob::new_with_str_sequence_and_options(&parts, &options)?;
    let url = Url::create_object_url_with_blob(&blob)?;
    let anchor: HtmlAnchorElement = document.create_element("a")?.dyn_into()?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    Url::revoke_object_url(&url)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fragment_names_a_lesson_and_a_step() {
        let place = |hash| parse_fragment(hash);
        assert_eq!(
            place("#lesson=underdamped&step=2"),
            Some(("underdamped".into(), 2))
        );
        assert_eq!(place("#lesson=regimes"), Some(("regimes".into(), 1)));
        assert_eq!(place("#step=2"), None);
        assert_eq!(place("#lesson=a&step=0"), None);
        assert_eq!(place(""), None);
    }
}
