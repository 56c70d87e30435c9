//! The Dormand–Prince 5(4) tableau (J. R. Dormand and P. J. Prince, "A family
//! of embedded Runge–Kutta formulae", J. Comput. Appl. Math. 6, 1980), with the
//! error weights and the dense-output weights of E. Hairer, S. P. Nørsett and
//! G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., §II.4–II.6
//! (Table 5.2 and the code DOPRI5).
//!
//! Stage i evaluates kᵢ = f(t + cᵢ·h, y + h·Σⱼ aᵢⱼ·kⱼ). The 5th-order solution
//! is y + h·Σ bᵢ·kᵢ, with bᵢ = a₇ᵢ, so k₇ is f at the new point and serves as
//! k₁ of the next step ("first same as last"). The error estimate is
//! h·Σ eᵢ·kᵢ, eᵢ = bᵢ − b̂ᵢ, the difference from the embedded 4th-order
//! solution. Coefficients that are zero (a₇₂ = b₂, e₂) are left out.

pub(super) const C2: f64 = 1.0 / 5.0;
pub(super) const C3: f64 = 3.0 / 10.0;
pub(super) const C4: f64 = 4.0 / 5.0;
pub(super) const C5: f64 = 8.0 / 9.0;

pub(super) const A21: f64 = 1.0 / 5.0;

pub(super) const A31: f64 = 3.0 / 40.0;
pub(super) const A32: f64 = 9.0 / 40.0;

pub(super) const A41: f64 = 44.0 / 45.0;
pub(super) const A42: f64 = -56.0 / 15.0;
pub(super) const A43: f64 = 32.0 / 9.0;

pub(super) const A51: f64 = 19372.0 / 6561.0;
pub(super) const A52: f64 = -25360.0 / 2187.0;
pub(super) const A53: f64 = 64448.0 / 6561.0;
pub(super) const A54: f64 = -212.0 / 729.0;

pub(super) const A61: f64 = 9017.0 / 3168.0;
pub(super) const A62: f64 = -355.0 / 33.0;
pub(super) const A63: f64 = 46732.0 / 5247.0;
pub(super) const A64: f64 = 49.0 / 176.0;
pub(super) const A65: f64 = -5103.0 / 18656.0;

/// The 5th-order weights bᵢ (= a₇ᵢ; b₂ = b₇ = 0).
pub(super) const B1: f64 = 35.0 / 384.0;
pub(super) const B3: f64 = 500.0 / 1113.0;
pub(super) const B4: f64 = 125.0 / 192.0;
pub(super) const B5: f64 = -2187.0 / 6784.0;
pub(super) const B6: f64 = 11.0 / 84.0;

/// The error weights eᵢ = bᵢ − b̂ᵢ (e₂ = 0).
pub(super) const E1: f64 = 71.0 / 57600.0;
pub(super) const E3: f64 = -71.0 / 16695.0;
pub(super) const E4: f64 = 71.0 / 1920.0;
pub(super) const E5: f64 = -17253.0 / 339200.0;
pub(super) const E6: f64 = 22.0 / 525.0;
pub(super) const E7: f64 = -1.0 / 40.0;

/// The weights of the 4th-order continuous extension (Hairer's d₁ … d₇, d₂ = 0).
pub(super) const D1: f64 = -12715105075.0 / 11282082432.0;
pub(super) const D3: f64 = 87487479700.0 / 32700410799.0;
pub(super) const D4: f64 = -10690763975.0 / 1880347072.0;
pub(super) const D5: f64 = 701980252875.0 / 199316789632.0;
pub(super) const D6: f64 = -1453857185.0 / 822651844.0;
pub(super) const D7: f64 = 69997945.0 / 29380423.0;

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-15
    }

    #[test]
    fn each_row_of_a_sums_to_its_node() {
        assert!(close(A21, C2));
        assert!(close(A31 + A32, C3));
        assert!(close(A41 + A42 + A43, C4));
        assert!(close(A51 + A52 + A53 + A54, C5));
        assert!(close(A61 + A62 + A63 + A64 + A65, 1.0));
    }

    #[test]
    fn weights_satisfy_the_order_conditions_up_to_five() {
        let b = [B1, 0.0, B3, B4, B5, B6];
        let c = [0.0, C2, C3, C4, C5, 1.0];
        // Σ bᵢ cᵢ^(q−1) = 1/q for q = 1 … 5 (the "bushy tree" conditions).
        for q in 1..=5 {
            let sum: f64 = b.iter().zip(c).map(|(bi, ci)| bi * ci.powi(q - 1)).sum();
            assert!(close(sum, 1.0 / f64::from(q)), "q = {q}: {sum}");
        }
    }

    #[test]
    fn error_weights_sum_to_zero_and_match_the_embedded_4th_order_weights() {
        assert!(close(E1 + E3 + E4 + E5 + E6 + E7, 0.0));
        let b_hat = [
            5179.0 / 57600.0,
            7571.0 / 16695.0,
            393.0 / 640.0,
            -92097.0 / 339200.0,
            187.0 / 2100.0,
            1.0 / 40.0,
        ];
        let b = [B1, B3, B4, B5, B6, 0.0];
        let e = [E1, E3, E4, E5, E6, E7];
        for i in 0..6 {
            assert!(close(e[i], b[i] - b_hat[i]), "e[{i}]");
        }
    }

    #[test]
    fn dense_output_weights_sum_to_zero() {
        // For a constant f the extension must be the exact straight line,
        // which needs Σ dᵢ = 0.
        assert!((D1 + D3 + D4 + D5 + D6 + D7).abs() <= 1e-14);
    }
}
