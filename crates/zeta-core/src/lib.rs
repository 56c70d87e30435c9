//! zeta's workbook core: everything the terminal workbook and the web page
//! share. The crate is layered so that data flows one way: [`physics`]
//! (pure maths) ← [`expr`] (user expressions) ← [`lesson`] ← [`app`]
//! (Model, Action, update) ← [`ui`] (the view).

pub mod app;
pub mod assignment;
pub mod draw;
pub mod export;
pub mod expr;
pub mod format;
pub mod identify;
pub mod inputs;
pub mod keymap;
pub mod lesson;
pub mod physics;
pub mod progress;
pub mod sanitize;
pub mod ui;
