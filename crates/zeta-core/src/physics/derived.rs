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
    /// λ1,2 = −ζωn ∓ ωn√(ζ² − 1), exact to a few ulps everywhere, within
    /// the critical tolerance too: λ1 takes the minus sign (for complex
    /// roots, λ1 = −σ − jωd), so that λ1 ≤ λ2 when they are real. What the
    /// views show as one double root there is [`Derived::double_root`].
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
        let roots = match response.kernel() {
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

    /// max |λ1|, |λ2|, 1/s: the rate of the fastest mode, which bounds the
    /// stable steps of an explicit integrator.
    pub fn fastest_rate(&self) -> f64 {
        self.roots
            .iter()
            .map(|root| root.norm())
            .fold(0.0, f64::max)
    }

    /// −σ when the roots are within the critical tolerance of a double root
    /// (||ζ| − 1| ≤ 1e-9), as the regime's name, the closed form
    /// (a1 + a2·t)·e^(−σ·t) and the figures treat them; `None` otherwise.
    /// The roots themselves stay exact: they differ from −σ by
    /// σ·√|ζ² − 1| ≤ 4.5e-5·σ there.
    pub fn double_root(&self) -> Option<f64> {
        ((self.zeta.abs() - 1.0).abs() <= CRITICAL_TOLERANCE).then_some(-self.decay_rate)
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
    fn within_the_critical_tolerance_the_roots_stay_exact_beside_the_double_root() {
        // c = 4 with m = 0.1 is 2^-50 short of critical in exact arithmetic
        // (c² − 4km = −2^-50): ωd = √(2^-50/(4m²)) = 2^-25/(2m).
        let d = with_c(4.0);
        assert_eq!(d.double_root(), Some(-20.0));
        let omega_d = 2.0_f64.powi(-25) / (2.0 * 0.1);
        assert_eq!(d.roots[0].re, -20.0);
        assert!((d.roots[0].im + omega_d).abs() <= 1e-15 * omega_d, "{d:?}");
        assert!((d.roots[1].im - omega_d).abs() <= 1e-15 * omega_d, "{d:?}");
        // Just above critical: two real roots −σ(1 ± √(ζ² − 1)), not one.
        let above = with_c(4.0 * (1.0 + 5e-10));
        let mu = above.decay_rate * (above.zeta * above.zeta - 1.0).sqrt();
        assert_eq!(above.double_root(), Some(-above.decay_rate));
        assert!((above.roots[1].re - (-above.decay_rate + mu)).abs() < 1e-6 * mu);
        assert!((above.roots[0].re - (-above.decay_rate - mu)).abs() < 1e-6 * mu);
        assert_eq!(with_c(-4.0).double_root(), Some(20.0));
        assert_eq!(with_c(4.0 * (1.0 - 1e-8)).double_root(), None);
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
