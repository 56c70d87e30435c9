//! What the tests share. Here, for the frame and journey tests: the
//! shipped lessons in a Model, key scripts played through the real keymap,
//! frames as text with their styles summarised. In [`cli`], for the command
//! line's tests: the `zeta` binary run as scripts run it. In
//! [`envelope_search`], the nonlinear pendulum's design search, the oracle
//! of the physics and lesson tests.

#![allow(dead_code)]

pub mod cli;
pub mod envelope_search;

use std::sync::{Mutex, OnceLock, PoisonError};
use zeta::app::{Action, Model, update};
use zeta::keymap;
use zeta::keymap::event::KeyEvent;

use zeta::lesson::{Lesson, loader};
use zeta::ui::render;
use zeta::ui::theme::Theme;

/// The shipped lessons, loaded and fully validated once per test binary
/// (solving the worked examples' design goals makes loading the slow part
/// of a test: 0.26 s a load in a debug build); each call gets its own copy.
pub fn lessons() -> Vec<Lesson> {
    static LESSONS: OnceLock<Vec<Lesson>> = OnceLock::new();
    LESSONS
        .get_or_init(|| loader::load_embedded().expect("the shipped lessons load"))
        .clone()
}

/// The workbook with the shipped lessons, at the first step.
pub fn model() -> Model {
    static MODEL: OnceLock<Model> = OnceLock::new();
    MODEL
        .get_or_init(|| Model::new(lessons()).expect("there are lessons"))
        .clone()
}

/// The workbook at step `step` (from 1) of lesson `id`: opened once per
/// test binary and cloned (opening a worked example's step solves its
/// design goals, the slow part of a frame test in a debug build; the model
/// holds no clock, so a clone is the model opened afresh).
pub fn model_at(id: &str, step: usize) -> Model {
    static OPENED: Mutex<Vec<(String, usize, Model)>> = Mutex::new(Vec::new());
    let mut opened = OPENED.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some((_, _, model)) = opened.iter().find(|(i, s, _)| i == id && *s == step) {
        return model.clone();
    }
    let mut model = model();
    let index = model
        .lessons()
        .iter()
        .position(|l| l.id == id)
        .unwrap_or_else(|| panic!("no lesson {id}"));
    model.open(index, step - 1);
    opened.push((id.to_string(), step, model.clone()));
    model
}

/// Colour on, Unicode: the theme the snapshots record styles for.
pub fn colour() -> Theme {
    Theme::new(true, false)
}

/// Draws the frame as the terminal would, feeding what the view measured
/// back to the model (as the event loop does).
pub fn redraw(model: &mut Model, theme: &Theme, width: u16, height: u16) -> String {
    let (buf, info) = render::frame(model, theme, width, height);
    if info.scroll_limit != model.scroll_limit {
        update(model, Action::ScrollLimit(info.scroll_limit));
    }
    if info.explained_mask {
        update(model, Action::MaskExplained);
    }
    render::text(&buf)
}

/// The key presses of a script such as `"<tab><enter><c-u>2*sqrt(k*m)<enter>"`,
/// read key by key with the keymap's own parser ([`keymap::parse_key`]).
pub fn parse_script(script: &str) -> Result<Vec<KeyEvent>, String> {
    let mut keys = Vec::new();
    let mut rest = script;
    while !rest.is_empty() {
        let (key, after) = keymap::parse_key(rest)?;
        keys.push(KeyEvent::new(key.code, key.modifiers));
        rest = after;
    }
    Ok(keys)
}

/// Plays `script` (see [`parse_script`]) key by key through the keymap and
/// update, performing what update asks as the terminal does (an export
/// writes its files; there is no progress file here), redrawing after
/// each key; returns the last frame.
pub fn play(model: &mut Model, script: &str, width: u16, height: u16) -> String {
    let theme = colour();
    let mut frame = redraw(model, &theme, width, height);
    for key in parse_script(script).expect("a valid key script") {
        if let Some(action) = keymap::action_for_key(model, &key) {
            let effects = update(model, action);
            zeta::effects::perform(model, effects);
        }
        frame = redraw(model, &theme, width, height);
    }
    frame
}

/// The frame's text followed by its style summary, for a snapshot.
pub fn snapshot(model: &Model, theme: &Theme, width: u16, height: u16) -> String {
    let (buf, _) = render::frame(model, theme, width, height);
    format!(
        "{}--- styles ---\n{}",
        render::text(&buf),
        render::style_summary(&buf)
    )
}
