//! zeta: a terminal workbook that teaches the free vibration of a damped
//! spring-mass system, m·ẍ + c·ẋ + k·x = 0.
//!
//! The crate is layered so that data flows one way:
//! [`physics`] (pure maths) ← [`expr`] (user expressions) ← the lessons, the
//! command line and the terminal UI.

pub mod app;
pub mod bounded_read;
pub mod cli;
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
pub mod tui;
pub mod ui;
