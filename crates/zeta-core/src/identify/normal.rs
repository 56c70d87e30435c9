//! Normal equations of a three-function linear least-squares problem (a
//! parabola, or a, b and x̄ of a damped sine), accumulated a sample at a
//! time: Σ b·bᵀ and Σ b·y for the basis b.
//!
//! Plain arrays in the loop (only the lower triangle of Σ b·bᵀ is summed);
//! one matrix is built, and solved, at the end.

use nalgebra::{Matrix3, Vector3};

const N: usize = 3;

/// Σ b·bᵀ (lower triangle), Σ b·y and Σ y² over the samples added.
#[derive(Debug, Clone, Copy)]
pub struct NormalEquations {
    products: [[f64; N]; N],
    right: [f64; N],
    squares: f64,
}

impl Default for NormalEquations {
    fn default() -> Self {
        NormalEquations {
            products: [[0.0; N]; N],
            right: [0.0; N],
            squares: 0.0,
        }
    }
}

impl NormalEquations {
    /// Adds one sample: the basis functions' values `basis` and the datum `y`.
    #[inline]
    pub fn add(&mut self, basis: [f64; N], y: f64) {
        self.squares += y * y;
        for i in 0..N {
            self.right[i] += basis[i] * y;
            for j in 0..=i {
                self.products[i][j] += basis[i] * basis[j];
            }
        }
    }

    /// The least-squares coefficients, or `None` when the basis is degenerate
    /// over the samples added.
    pub fn solve(&self) -> Option<[f64; N]> {
        let normal = Matrix3::from_fn(|i, j| self.products[i.max(j)][i.min(j)]);
        let solution = normal.lu().solve(&Vector3::from(self.right))?;
        Some(std::array::from_fn(|i| solution[i]))
    }

    /// The residual sum of squares at the least-squares `solution`:
    /// Σ y² − solutionᵀ·Σ b·y (rounding of about ε·Σ y²: for comparing
    /// fits, not for quoting).
    pub fn residual_sum_of_squares(&self, solution: &[f64; N]) -> f64 {
        let explained: f64 = solution.iter().zip(&self.right).map(|(c, r)| c * r).sum();
        (self.squares - explained).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parabola_through_exact_samples_is_recovered() {
        let mut normal = NormalEquations::default();
        for i in 0..7 {
            let u = f64::from(i) - 3.0;
            normal.add([1.0, u, u * u], 2.0 - 0.5 * u + 0.25 * u * u);
        }
        let solution = normal.solve().unwrap();
        assert!(normal.residual_sum_of_squares(&solution) < 1e-12);
        normal.add([1.0, 0.0, 0.0], 3.0);
        let refitted = normal.solve().unwrap();
        // One more sample at u = 0, 1 above the parabola: e²/(1 + h) ≈ 0.75 of it stays.
        assert!(normal.residual_sum_of_squares(&refitted) > 0.5);
        let [c0, c1, c2] = solution;
        assert!((c0 - 2.0).abs() < 1e-12 && (c1 + 0.5).abs() < 1e-12 && (c2 - 0.25).abs() < 1e-12);
    }

    #[test]
    fn a_degenerate_basis_has_no_solution() {
        let mut normal = NormalEquations::default();
        for i in 0..5 {
            normal.add([1.0, 2.0, f64::from(i)], f64::from(i));
        }
        assert_eq!(normal.solve(), None);
    }
}
