//! What [`update`](super::update) asks of the front end it runs in. The
//! core touches no file, clock or thread: an update that wants something
//! of the world returns it as an [`Effect`], and the terminal or the page
//! performs it and tells the model the outcome with an [`Action`](super::Action).

use std::path::PathBuf;

use crate::progress::Progress;

/// One thing for the front end to do.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Keep the student's progress, which this update changed (the
    /// terminal: `progress.json`; the page: localStorage).
    SaveProgress(Progress),
    /// Write an export's files; then send [`Action::Exported`](super::Action::Exported).
    Export(Export),
}

/// The files of one export, written side by side under one free name
/// (`stem.svg` and `stem.csv`, else `stem-1.*`…), never replacing a file.
#[derive(Debug, Clone, PartialEq)]
pub struct Export {
    /// Where the terminal writes them (`--export-dir`, else `.`); the page
    /// downloads them instead.
    pub dir: PathBuf,
    /// `zeta-<lesson>-<step>-<plot>`.
    pub stem: String,
    /// `(extension, contents)`: the SVG, then the CSV.
    pub files: Vec<(&'static str, String)>,
}
