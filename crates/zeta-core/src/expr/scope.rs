//! Where the names in an expression get their values: the caller's variables
//! and functions. Built-ins ([`builtin_constant`](super::builtin_constant),
//! [`is_builtin_function`](super::is_builtin_function)) come first and
//! cannot be shadowed.

use std::borrow::Borrow;
use std::collections::{BTreeMap, HashMap};
use std::hash::Hash;

use super::error::Arity;

/// Why a function of a [`Scope`] could not be evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum CallError {
    /// The function takes a different number of arguments.
    WrongArgCount(Arity),
    /// Anything else, in words for the student.
    Failed(String),
}

/// Variables and functions supplied by the caller.
pub trait Scope {
    /// The value of variable `name`, if the scope has one.
    fn var(&self, name: &str) -> Option<f64>;

    /// Calls function `name`: `None` if the scope has no such function.
    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        let _ = (name, args);
        None
    }
}

/// No variables, no functions: built-ins only.
impl Scope for () {
    fn var(&self, _: &str) -> Option<f64> {
        None
    }
}

impl<T: Scope + ?Sized> Scope for &T {
    fn var(&self, name: &str) -> Option<f64> {
        (**self).var(name)
    }

    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        (**self).call(name, args)
    }
}

/// The first scope, then the second.
impl<A: Scope, B: Scope> Scope for (A, B) {
    fn var(&self, name: &str) -> Option<f64> {
        self.0.var(name).or_else(|| self.1.var(name))
    }

    fn call(&self, name: &str, args: &[f64]) -> Option<Result<f64, CallError>> {
        self.0.call(name, args).or_else(|| self.1.call(name, args))
    }
}

impl<K: Borrow<str> + Hash + Eq> Scope for HashMap<K, f64> {
    fn var(&self, name: &str) -> Option<f64> {
        self.get(name).copied()
    }
}

impl<K: Borrow<str> + Ord> Scope for BTreeMap<K, f64> {
    fn var(&self, name: &str) -> Option<f64> {
        self.get(name).copied()
    }
}

/// Name–value pairs; the first pair with the name wins.
impl<S: AsRef<str>> Scope for [(S, f64)] {
    fn var(&self, name: &str) -> Option<f64> {
        self.iter()
            .find(|(n, _)| n.as_ref() == name)
            .map(|&(_, value)| value)
    }
}

impl<S: AsRef<str>, const N: usize> Scope for [(S, f64); N] {
    fn var(&self, name: &str) -> Option<f64> {
        self.as_slice().var(name)
    }
}

impl<S: AsRef<str>> Scope for Vec<(S, f64)> {
    fn var(&self, name: &str) -> Option<f64> {
        self.as_slice().var(name)
    }
}
