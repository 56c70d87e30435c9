//! The pure mathematics of the damped spring-mass system m·ẍ + c·ẋ + k·x = 0.
//!
//! Nothing in here knows about lessons, the terminal or the command line: the
//! module could be published as a crate of its own.

pub mod params;

pub use params::{ParamError, Params};
