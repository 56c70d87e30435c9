//! The quantities derived from m, c and k: ωn, c_cr, ζ, ωd, σ and the roots.

use nalgebra::Complex;

use super::Params;
use super::regime::{CRITICAL_TOLERANCE, Regime};
use super::response::{Kernel, Response};

/// Everything the characteristic equation m·λ² + c·λ + k = 0 says about a system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derived {
    /// Natural frequency ωn = √(k/m), rad/s.
    pub omega_n: f64,
    /// Critical damping c_cr = 2√(km) = 2mωn, N·s/m.
    pub c_cr: f64,
    /// Damping ratio ζ = c/c_cr.
    pub zeta: f64,
    /// Decay rate σ = ζωn = c/(2m), 1/s.
    pub decay_rate: f64,
    /// Damped natural frequency ωd = ωn√(1 − ζ²), rad/s, when the motion
    /// oscillates (|ζ| < 1 beyond the critical tolerance); `None` otherwise.
    pub omega_d: Option<f64>,
    /// λ1,2 = −ζωn ∓ ωn√(ζ² − 1): λ1 takes the minus sign (for complex roots,
    /// λ1 = −σ − jωd), so that λ1 ≤ λ2 when they are real. Within the
    /// critical tolerance (||ζ| − 1| ≤ 1e-9) the double root λ1 = λ2 = −σ,
    /// real, as the closed form (a1 + a2·t)·e^(−σ·t) has it.
    pub roots: [Complex<f64>; 2],
    /// The kind of motion.
    pub regime: Regime,
}

impl Derived {
    /// The derived quantities of `params`, which must satisfy [`Params::validate`].
    pub fn new(params: &Params) -> Derived {
        Derived::from_response(&Response::new(params))
    }

    /// The derived quantities of an already built response.
    pub fn from_response(response: &Response) -> Derived {
        let p = response.params();
        let omega_n = (p.k / p.m).sqrt();
        let c_cr = 2.0 * (p.k * p.m).sqrt();
        let zeta = p.c / c_cr;
        let sigma = response.sigma();
        let oscillates = 1.0 - zeta.abs() > CRITICAL_TOLERANCE;
        let double_root = (zeta.abs() - 1.0).abs() <= CRITICAL_TOLERANCE;
        let roots = match response.kernel() {
            _ if double_root => [Complex::new(-sigma, 0.0); 2],
            Kernel::Oscillatory { omega_d } => [
                Complex::new(-sigma, -omega_d),
                Complex::new(-sigma, omega_d),
            ],
            Kernel::Real { larger_root, .. } => [
                Complex::new(response.smaller_root(larger_root), 0.0),
                Complex::new(larger_root, 0.0),
            ],
        };
        let omega_d = match response.kernel() {
            Kernel::Oscillatory { omega_d } if oscillates => Some(omega_d),
            _ => None,
        };
        Derived {
            omega_n,
            c_cr,
            zeta,
            decay_rate: sigma,
            omega_d,
            roots,
            regime: Regime::classify(p.c, zeta),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_c(c: f64) -> Derived {
        Derived::new(&Params {
            c,
            ..Params::REFERENCE
        })
    }

    #[test]
    fn reference_curve_is_underdamped_at_zeta_one_eighth() {
        let d = with_c(0.5);
        assert_eq!(d.omega_n, 20.0);
        assert_eq!(d.c_cr, 4.0);
        assert_eq!(d.zeta, 0.125);
        assert_eq!(d.regime, Regime::Underdamped);
        let omega_d = 20.0 * (1.0_f64 - 0.125 * 0.125).sqrt();
        assert!((d.omega_d.unwrap() - omega_d).abs() < 1e-13);
        assert!((d.roots[0].re + 2.5).abs() < 1e-14);
        assert!((d.roots[0].im + omega_d).abs() < 1e-13);
        assert!((d.roots[1].im - omega_d).abs() < 1e-13);
    }

    #[test]
    fn reference_critical_and_overdamped_cases() {
        let critical = with_c(4.0);
        assert_eq!(critical.zeta, 1.0);
        assert_eq!(critical.regime, Regime::CriticallyDamped);
        assert_eq!(critical.omega_d, None);
        let over = with_c(8.0);
        assert_eq!(over.zeta, 2.0);
        assert_eq!(over.regime, Regime::Overdamped);
        let mu = 20.0 * 3.0_f64.sqrt();
        assert!((over.roots[0].re - (-40.0 - mu)).abs() < 1e-12);
        assert!((over.roots[1].re - (-40.0 + mu)).abs() < 1e-12);
    }

    #[test]
    fn roots_within_the_critical_tolerance_are_one_real_double_root() {
        for c in [4.0, 4.0 * (1.0 - 5e-10), 4.0 * (1.0 + 5e-10), -4.0] {
            let d = with_c(c);
            let double = Complex::new(-d.decay_rate, 0.0);
            assert_eq!(d.roots, [double, double], "c = {c}");
        }
        let outside = with_c(4.0 * (1.0 - 1e-8));
        assert!(outside.roots[0].im < 0.0 && outside.roots[1].im > 0.0);
    }

    #[test]
    fn roots_satisfy_the_characteristic_equation() {
        for c in [0.0, 0.5, 4.0, 8.0, 400.0, -0.5, -8.0, -400.0] {
            let p = Params {
                c,
                ..Params::REFERENCE
            };
            for lambda in Derived::new(&p).roots {
                let residual = p.m * lambda * lambda + p.c * lambda + p.k;
                let scale = p.m * lambda.norm_sqr() + p.c.abs() * lambda.norm() + p.k;
                assert!(residual.norm() <= 1e-14 * scale, "c = {c}: {residual}");
            }
        }
    }

    #[test]
    fn negative_damping_is_unstable_with_growing_roots() {
        let d = with_c(-0.5);
        assert_eq!(d.regime, Regime::Unstable);
        assert!(d.roots.iter().all(|r| r.re > 0.0));
        assert!(d.omega_d.is_some());
        assert!(with_c(-8.0).omega_d.is_none());
    }
}
