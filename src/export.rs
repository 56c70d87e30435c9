//! Plots for a report: the core's SVG and CSV of a figure
//! (`zeta_core::export`, re-exported) and, here, writing their files.

pub use zeta_core::export::*;

pub mod files;
