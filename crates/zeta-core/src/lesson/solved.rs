//! What solving a design goal at one setting gave: its value, or why it
//! has none.

use std::fmt;
use std::sync::{Arc, OnceLock};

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

/// A lesson's goals at one setting, each solved the first time it is
/// asked for (solving a goal on the nonlinear model integrates it many
/// times, and many settings are resolved only to check something else).
/// Clones share what was solved.
#[derive(Clone)]
pub struct Goals {
    names: Arc<[String]>,
    cells: Arc<[OnceLock<Solved>]>,
    all: Arc<OnceLock<Vec<Solved>>>,
    solver: Option<Arc<Solver>>,
}

/// Solves goal `index` of the lesson at one setting.
pub type Solver = dyn Fn(usize) -> Solved + Send + Sync;

impl Goals {
    /// No goals (a theory lesson's, or a model's without any).
    pub fn none() -> Goals {
        Goals::lazy(Vec::new(), Vec::new(), None)
    }

    /// The goals `names`, those already known (`known[i]`, e.g. reused from
    /// a setting where they cannot have changed) and the rest left to
    /// `solver`.
    pub fn lazy(
        names: Vec<String>,
        known: Vec<Option<Solved>>,
        solver: Option<Arc<Solver>>,
    ) -> Goals {
        let cells: Vec<OnceLock<Solved>> = names
            .iter()
            .enumerate()
            .map(|(i, _)| {
                let cell = OnceLock::new();
                if let Some(Some(solved)) = known.get(i) {
                    let _ = cell.set(solved.clone());
                }
                cell
            })
            .collect();
        Goals {
            names: names.into(),
            cells: cells.into(),
            all: Arc::new(OnceLock::new()),
            solver,
        }
    }

    /// Goal `name`, solved now if it was not yet.
    pub fn get(&self, name: &str) -> Option<&Solved> {
        let index = self.names.iter().position(|n| n == name)?;
        Some(self.at(index))
    }

    /// Goal `name` if it was solved already (nothing is solved here).
    pub fn known(&self, name: &str) -> Option<&Solved> {
        let index = self.names.iter().position(|n| n == name)?;
        self.cells[index].get()
    }

    /// Every goal, in the lesson's order, each solved now if it was not yet.
    pub fn all(&self) -> &[Solved] {
        self.all
            .get_or_init(|| (0..self.names.len()).map(|i| self.at(i).clone()).collect())
    }

    fn at(&self, index: usize) -> &Solved {
        self.cells[index].get_or_init(|| match &self.solver {
            Some(solver) => solver(index),
            None => Solved {
                name: self.names[index].clone(),
                unit: String::new(),
                description: String::new(),
                value: Err(GoalError::Failed("not solved".to_string())),
            },
        })
    }
}

impl PartialEq for Goals {
    fn eq(&self, other: &Goals) -> bool {
        self.names == other.names && self.all() == other.all()
    }
}

impl fmt::Debug for Goals {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let solved: Vec<&Solved> = self.cells.iter().filter_map(OnceLock::get).collect();
        f.debug_struct("Goals")
            .field("names", &self.names)
            .field("solved", &solved)
            .finish()
    }
}
