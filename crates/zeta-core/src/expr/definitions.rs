//! Named definitions that may refer to each other (`m = 0.1`,
//! `c = 2*sqrt(k*m)`, `k = 40`), evaluated in dependency order.

use std::collections::HashMap;
use std::fmt;

use super::error::ExprError;
use super::scope::{CallError, Scope};
use super::{Expr, Token, builtin_constant};

/// What is wrong with a set of definitions.
#[derive(Debug, Clone, PartialEq)]
pub enum DefinitionErrorKind {
    /// The definition's expression does not parse or evaluate.
    Invalid(ExprError),
    /// The definition depends on itself: `cycle` starts and ends with its
    /// name, e.g. `["c", "k", "c"]`.
    Circular { cycle: Vec<String> },
    /// The name is not letters, digits and `_` starting with a letter or `_`.
    InvalidName,
    /// The name is a built-in constant (`pi`, `e`).
    Reserved,
    /// The name is defined more than once.
    Duplicate,
}

/// Which definition failed, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct DefinitionError {
    name: String,
    kind: DefinitionErrorKind,
    position: Option<usize>,
}

impl DefinitionError {
    fn new(name: &str, kind: DefinitionErrorKind, position: Option<usize>) -> DefinitionError {
        DefinitionError {
            name: name.to_string(),
            kind,
            position,
        }
    }

    /// The name of the definition that failed.
    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn kind(&self) -> &DefinitionErrorKind {
        &self.kind
    }

    /// The 0-based character column in that definition's text, when known
    /// (for a cycle: where it refers to the next name of the cycle).
    pub fn position(&self) -> Option<usize> {
        self.position
    }
}

/// One line naming the definition, e.g. `c: unknown name 'kk' at column 3`
/// or `c refers to itself through k → c`.
impl fmt::Display for DefinitionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = &self.name;
        match &self.kind {
            DefinitionErrorKind::Invalid(error) => write!(f, "{name}: {error}"),
            DefinitionErrorKind::Circular { cycle } if cycle.len() <= 2 => {
                write!(f, "{name} refers to itself")
            }
            DefinitionErrorKind::Circular { cycle } => {
                write!(
                    f,
                    "{name} refers to itself through {}",
                    cycle[1..].join(" → ")
                )
            }
            DefinitionErrorKind::InvalidName => write!(
                f,
                "'{name}' is not a valid name (use letters, digits and _, not starting with a digit)"
            ),
            DefinitionErrorKind::Reserved => {
                write!(f, "'{name}' is a built-in constant and cannot be redefined")
            }
            DefinitionErrorKind::Duplicate => write!(f, "{name} is defined more than once"),
        }
    }
}

impl std::error::Error for DefinitionError {}

/// Whether `name` can name a variable: letters, digits and `_`, not
/// starting with a digit.
pub fn is_valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The definitions resolved so far, in front of the caller's scope.
struct Resolved<'a> {
    index: &'a HashMap<&'a str, usize>,
    values: &'a [Option<f64>],
    outer: &'a dyn Scope,
}

impl Scope for Resolved<'_> {
    fn var(&self, name: &str) -> Option<f64> {
        match self.index.get(name) {
            Some(&i) => self.values.get(i).copied().flatten(),
            None => self.outer.var(name),
        }
    }

    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        self.outer.call(name, args)
    }
}

/// Evaluates `(name, expression)` definitions that may use each other and
/// the names of `scope` (definitions take precedence over it). Returns the
/// values in the order given. Fails on the first definition, in dependency
/// order, that is invalid or circular, naming it.
pub fn resolve<N: AsRef<str>, S: AsRef<str>>(
    definitions: &[(N, S)],
    scope: &dyn Scope,
) -> Result<Vec<(String, f64)>, DefinitionError> {
    let names: Vec<&str> = definitions.iter().map(|(n, _)| n.as_ref()).collect();
    let mut index = HashMap::with_capacity(names.len());
    for (i, &name) in names.iter().enumerate() {
        let problem = if !is_valid_name(name) {
            Some(DefinitionErrorKind::InvalidName)
        } else if builtin_constant(name).is_some() {
            Some(DefinitionErrorKind::Reserved)
        } else if index.insert(name, i).is_some() {
            Some(DefinitionErrorKind::Duplicate)
        } else {
            None
        };
        if let Some(kind) = problem {
            return Err(DefinitionError::new(name, kind, None));
        }
    }
    let mut parsed = Vec::with_capacity(names.len());
    for (name, (_, text)) in names.iter().zip(definitions) {
        let expr = Expr::parse(text.as_ref()).map_err(|e| {
            let position = e.position();
            DefinitionError::new(name, DefinitionErrorKind::Invalid(e), position)
        })?;
        parsed.push(expr);
    }
    // For each definition: the definitions it uses, with the column of first use.
    let uses: Vec<Vec<(usize, usize)>> = parsed
        .iter()
        .map(|expr| {
            let mut found: Vec<(usize, usize)> = Vec::new();
            for (i, token) in expr.rpn().iter().enumerate() {
                if let Token::Var(name) = token
                    && let Some(&dependency) = index.get(name.as_str())
                    && !found.iter().any(|&(d, _)| d == dependency)
                {
                    found.push((dependency, expr.span(i).map_or(0, |span| span.start)));
                }
            }
            found
        })
        .collect();

    let mut values: Vec<Option<f64>> = vec![None; names.len()];
    let mut on_path = vec![false; names.len()];
    for root in 0..names.len() {
        if values[root].is_some() {
            continue;
        }
        // Depth-first without recursion: each entry is a definition and how
        // many of its uses have been looked at.
        let mut path = vec![(root, 0usize)];
        on_path[root] = true;
        while let Some(&(current, next)) = path.last() {
            if let Some(&(dependency, _)) = uses[current].get(next) {
                if let Some(top) = path.last_mut() {
                    top.1 += 1;
                }
                if values[dependency].is_some() {
                    continue;
                }
                if on_path[dependency] {
                    return Err(circular(&names, &uses, &path, dependency));
                }
                on_path[dependency] = true;
                path.push((dependency, 0));
            } else {
                let scope = Resolved {
                    index: &index,
                    values: &values,
                    outer: scope,
                };
                let value = parsed[current].eval(&scope).map_err(|e| {
                    let position = e.position();
                    DefinitionError::new(names[current], DefinitionErrorKind::Invalid(e), position)
                })?;
                values[current] = Some(value);
                on_path[current] = false;
                path.pop();
            }
        }
    }
    // Every root loop above ends with its root evaluated, so no value is missing.
    Ok(names
        .iter()
        .zip(values)
        .filter_map(|(name, value)| Some((name.to_string(), value?)))
        .collect())
}

/// The error for the cycle closed by a use of `dependency`, which is on `path`.
fn circular(
    names: &[&str],
    uses: &[Vec<(usize, usize)>],
    path: &[(usize, usize)],
    dependency: usize,
) -> DefinitionError {
    let start = path.iter().position(|&(d, _)| d == dependency).unwrap_or(0);
    let mut members: Vec<usize> = path[start..].iter().map(|&(d, _)| d).collect();
    members.push(dependency);
    let position = members.get(1).and_then(|next| {
        uses[dependency]
            .iter()
            .find(|&&(d, _)| d == *next)
            .map(|&(_, column)| column)
    });
    let cycle = members.iter().map(|&d| names[d].to_string()).collect();
    DefinitionError::new(
        names[dependency],
        DefinitionErrorKind::Circular { cycle },
        position,
    )
}
