//! What solving a design goal at one setting gave: its value, or why it
//! has none.

use std::fmt;

/// A goal solved at one setting.
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    pub name: String,
    pub unit: String,
    pub description: String,
    pub value: Result<f64, GoalError>,
}

/// Why a goal has no solution at the current parameters.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum GoalError {
    /// The two sides differ with the same sign at both ends of the bracket:
    /// "no c between 1 and 70 N·s/m makes env(3) = 0.0035: …".
    NoSignChange(String),
    /// The equation has no value somewhere in the bracket, or the solver
    /// did not converge.
    Failed(String),
}

impl fmt::Display for GoalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GoalError::NoSignChange(message) | GoalError::Failed(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for GoalError {}
