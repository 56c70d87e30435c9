//! The view: `view(&Model, &mut Frame)` draws one frame; it never mutates.

pub mod ascii;
pub mod plot;
pub mod theme;
