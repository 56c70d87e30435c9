//! The pure mathematics of the damped spring-mass system m·ẍ + c·ẋ + k·x = 0.
//!
//! Nothing in here knows about lessons, the terminal or the command line: the
//! module could be published as a crate of its own.

pub mod analysis;
pub mod closed_form;
pub mod derived;
pub mod examples;
pub mod figures;
pub mod ode;
pub mod oscillator;
pub mod params;
pub mod regime;
pub mod response;
pub mod roots;
pub mod sampling;
pub mod state_space;

pub use analysis::Analysis;
pub use closed_form::ClosedForm;
pub use derived::Derived;
pub use figures::Figures;
pub use params::{ParamError, Params};
pub use regime::Regime;
pub use response::{Response, State};
pub use sampling::{Method, Sampler};
pub use state_space::StateSpace;
