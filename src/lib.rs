//! zeta: a terminal workbook that teaches the free vibration of a damped
//! spring-mass system, m·ẍ + c·ẋ + k·x = 0.
//!
//! The workbook itself (physics, expressions, lessons, the app and its
//! view) is the `zeta-core` crate, re-exported here under the same module
//! paths (`zeta::lesson::…`); this crate adds what touches the platform:
//! the command line, the terminal's event loop, the progress file, a
//! teacher's lesson folder read from disk.

pub use zeta_core::{
    app, assignment, draw, expr, format, identify, inputs, keymap, lesson, physics, sanitize, ui,
};

pub mod assignment_file;
pub mod bounded_read;
pub mod cli;
pub mod effects;
pub mod export;
pub mod lesson_folder;
pub mod progress;
pub mod tui;
