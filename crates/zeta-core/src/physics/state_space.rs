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
//!
//! nalgebra's exp (Padé with scaling and squaring) is evaluated on a better
//! conditioned matrix than A. In the units z = (x, v/ωn) the matrix is
//! balanced, B = D·A·D⁻¹ = [[0, ωn], [−ωn, −c/m]], D = diag(1, 1/ωn), and
//! exp(B·t) = e^(s·t)·exp((B − s·I)·t) for any scalar s: with s the larger
//! real part of the eigenvalues (from nalgebra) the matrix left to
//! exponentiate neither overflows nor underflows where the motion decays.
//! Even so its error grows as about ε·(ζ² + ‖B − s·I‖·t) (measured, see
//! docs/numerics.md), and the Padé powers overflow, and nalgebra's count of
//! squarings runs away, once ‖B − s·I‖·t is near 1e38; so the method is
//! offered only within [`MAX_DAMPING_RATIO`] and [`MAX_NORM_TIME`].

use std::fmt;

use nalgebra::{Complex, Matrix2, Vector2};

use super::{Params, State};

/// The largest |ζ| at which exp(A·t) is offered: its error, about ε·ζ², is
/// 1e-10 of the motion there.
pub const MAX_DAMPING_RATIO: f64 = 1e3;

/// The largest ‖B − s·I‖₁·t at which exp(A·t) is offered: about 10⁷ radians
/// of an oscillation, where its error reaches a few 1e-9.
pub const MAX_NORM_TIME: f64 = 1e8;

/// ẏ = A·y for one system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateSpace {
    matrix: Matrix2<f64>,
    /// ωn, the scale of the balancing D = diag(1, 1/ωn).
    omega_n: f64,
    /// B − s·I, the balanced matrix shifted by its larger real part s.
    shifted: Matrix2<f64>,
    shift: f64,
    /// z(0) = D·y(0).
    initial: Vector2<f64>,
    zeta: f64,
}

/// Why exp(A·t) is not offered for a system over a time span.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ExpmRangeError {
    /// |ζ| > [`MAX_DAMPING_RATIO`]: too stiff.
    Stiff { zeta: f64 },
    /// ‖B − s·I‖₁·T > [`MAX_NORM_TIME`]: too long.
    TooLong { norm_time: f64, t_end: f64 },
}

impl fmt::Display for ExpmRangeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExpmRangeError::Stiff { zeta } => write!(
                f,
                "expm (the matrix exponential) loses about ε·ζ² of the motion, so zeta offers it for |ζ| ≤ 1000 only, and here ζ = {zeta:.3e}; use --method exact"
            ),
            ExpmRangeError::TooLong { norm_time, t_end } => write!(
                f,
                "expm (the matrix exponential) loses about ε·‖A‖·T of the motion, so zeta offers it for ‖A‖·T ≤ 1e8 only, and here ‖A‖·T = {norm_time:.3e} (T = {t_end:.3e} s); use --method exact or a shorter --t-end"
            ),
        }
    }
}

impl std::error::Error for ExpmRangeError {}

impl StateSpace {
    /// The state-space form of `params`, which must satisfy [`Params::validate`].
    pub fn new(params: &Params) -> StateSpace {
        let Params { m, c, k, x0, v0 } = *params;
        let omega_n = (k / m).sqrt();
        let balanced = Matrix2::new(0.0, omega_n, -omega_n, -c / m);
        let shift = balanced
            .complex_eigenvalues()
            .iter()
            .map(|lambda| lambda.re)
            .fold(f64::NEG_INFINITY, f64::max);
        StateSpace {
            matrix: Matrix2::new(0.0, 1.0, -k / m, -c / m),
            omega_n,
            shifted: balanced - Matrix2::identity() * shift,
            shift,
            initial: Vector2::new(x0, v0 / omega_n),
            zeta: c / (2.0 * (k * m).sqrt()),
        }
    }

    /// Whether exp(A·t) is offered over [0, `t_end`] (see the module's notes).
    pub fn check_range(&self, t_end: f64) -> Result<(), ExpmRangeError> {
        if self.zeta.abs() > MAX_DAMPING_RATIO {
            return Err(ExpmRangeError::Stiff { zeta: self.zeta });
        }
        let norm_time = self.shifted.abs().row_sum().max() * t_end;
        if norm_time.is_nan() || norm_time > MAX_NORM_TIME {
            return Err(ExpmRangeError::TooLong { norm_time, t_end });
        }
        Ok(())
    }

    /// The system matrix A.
    pub fn matrix(&self) -> Matrix2<f64> {
        self.matrix
    }

    /// The eigenvalues of A, sorted by imaginary part then real part, so that
    /// they line up with [`super::Derived::roots`].
    ///
    /// ```
    /// use zeta_core::physics::{Params, StateSpace};
    /// let roots = StateSpace::new(&Params::REFERENCE).eigenvalues();
    /// assert!((roots[0].re + 2.5).abs() < 1e-12); // −ζωn = −0.125·20
    /// ```
    pub fn eigenvalues(&self) -> [Complex<f64>; 2] {
        let values = self.matrix.complex_eigenvalues();
        let mut roots = [values[0], values[1]];
        roots.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
        roots
    }

    /// [x, v] = exp(A·t)·[x0, v0] = D⁻¹·e^(s·t)·exp((B − s·I)·t)·D·[x0, v0],
    /// and a from the second row of A; for t within [`StateSpace::check_range`].
    pub fn state(&self, t: f64) -> State {
        let z = (self.shifted * t).exp() * self.initial * (self.shift * t).exp();
        let y = Vector2::new(z[0], z[1] * self.omega_n);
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
