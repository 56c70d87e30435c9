//! The workbook's state and behaviour, as The Elm Architecture has them:
//! a [`Model`], the [`Action`]s a student can take (no terminal types), and
//! [`update`], the only function that changes the model; it returns the
//! [`Effect`]s (a save, an export) that the front end performs.

pub mod action;
pub mod editor;
pub mod effect;
pub mod export;
pub mod lab;
pub mod mask;
pub mod model;
pub mod step_view;
pub mod update;

pub use action::Action;
pub use effect::{Effect, Export};
pub use model::{Focus, Mode, Model};
pub use update::update;
