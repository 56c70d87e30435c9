//! The lessons: the core's lesson layer ([`zeta_core::lesson`], re-exported
//! here under the same paths) and, in [`loader`], the reading of a
//! teacher's folder, which only the terminal does.

pub use zeta_core::lesson::*;

pub mod loader;
