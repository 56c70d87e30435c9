//! The second way to the response: the state-space form ẏ = A·y with
//! y = [x, v] and
//!
//! ```text
//! A = [   0      1  ]
//!     [ −k/m   −c/m ]
//! ```
//!
//! whose eigenvalues are the roots λ1,2 and whose matrix exponential carries
//! the initial state forward: y(t) = exp(A·t)·y(0). It is independent of the
//! closed form in [`super::response`] and serves as its cross-check.

use nalgebra::{Complex, Matrix2, Vector2};

use super::{Params, State};

/// ẏ = A·y for one system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateSpace {
    matrix: Matrix2<f64>,
    initial: Vector2<f64>,
}

impl StateSpace {
    /// The state-space form of `params`.
    pub fn new(params: &Params) -> StateSpace {
        let Params { m, c, k, x0, v0 } = *params;
        StateSpace {
            matrix: Matrix2::new(0.0, 1.0, -k / m, -c / m),
            initial: Vector2::new(x0, v0),
        }
    }

    /// The system matrix A.
    pub fn matrix(&self) -> Matrix2<f64> {
        self.matrix
    }

    /// The eigenvalues of A, sorted by imaginary part then real part, so that
    /// they line up with [`super::Derived::roots`].
    ///
    /// ```
    /// use zeta::physics::{Params, StateSpace};
    /// let roots = StateSpace::new(&Params::REFERENCE).eigenvalues();
    /// assert!((roots[0].re + 2.5).abs() < 1e-12); // −ζωn = −0.125·20
    /// ```
    pub fn eigenvalues(&self) -> [Complex<f64>; 2] {
        let values = self.matrix.complex_eigenvalues();
        let mut roots = [values[0], values[1]];
        roots.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
        roots
    }

    /// [x, v] = exp(A·t)·[x0, v0], and a from the second row of A.
    pub fn state(&self, t: f64) -> State {
        let y = (self.matrix * t).exp() * self.initial;
        let a = (self.matrix * y)[1];
        State {
            x: y[0],
            v: y[1],
            a,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Derived, Response};

    #[test]
    fn eigenvalues_are_the_roots() {
        for c in [0.0, 0.5, 8.0, -0.5] {
            let p = Params {
                c,
                ..Params::REFERENCE
            };
            let (eig, roots) = (StateSpace::new(&p).eigenvalues(), Derived::new(&p).roots);
            for (e, r) in eig.iter().zip(roots) {
                assert!((e - r).norm() < 1e-12 * r.norm(), "c = {c}: {e} vs {r}");
            }
        }
    }

    #[test]
    fn matrix_exponential_matches_the_closed_form() {
        for c in [0.0, 0.5, 4.0, 8.0] {
            let p = Params {
                c,
                ..Params::REFERENCE
            };
            let (ss, exact) = (StateSpace::new(&p), Response::new(&p));
            for i in 0..=100 {
                let t = i as f64 * 0.01;
                let (a, b) = (ss.state(t), exact.state(t));
                assert!((a.x - b.x).abs() < 1e-11, "c = {c}, t = {t}");
                assert!((a.v - b.v).abs() < 1e-9, "c = {c}, t = {t}");
            }
        }
    }
}
