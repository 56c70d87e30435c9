//! The modal quantities of a fitted damped sine with their 95 % confidence
//! intervals, and the physical ones when the mass or the stiffness is known.
//!
//! Each quantity q(σ, ωd) is propagated linearly from the fit's covariance C
//! of (σ, ωd): var q = ∇qᵀ·C·∇q (the delta method), half-width 1.96·√var
//! (normal quantile: records have far more samples than the five
//! parameters).

use std::f64::consts::PI;

use nalgebra::{Matrix2, Vector2};

use super::fit::{Fit, OMEGA, SIGMA};

/// The two-sided 95 % quantile of the standard normal distribution.
pub const Z95: f64 = 1.959_963_984_540_054;

/// A value and the half-width of its 95 % confidence interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    pub value: f64,
    pub half_width: f64,
}

impl Estimate {
    /// [value − half-width, value + half-width].
    pub fn interval(&self) -> [f64; 2] {
        [self.value - self.half_width, self.value + self.half_width]
    }
}

/// A quantity of (σ, ωd): its value and gradient.
#[derive(Debug, Clone, Copy)]
struct Linear {
    value: f64,
    gradient: Vector2<f64>,
}

/// ζ, ωn, ωd, σ and δ of the fit: ωn = √(σ² + ωd²), ζ = σ/ωn, δ = 2π·σ/ωd.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Modal {
    pub zeta: Estimate,
    pub omega_n: Estimate,
    pub omega_d: Estimate,
    pub decay_rate: Estimate,
    pub log_decrement: Estimate,
}

/// What is known besides the record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Known {
    Mass(f64),
    Stiffness(f64),
}

/// m, k, c and c_cr = 2√(km) from ωn, σ and the mass or the stiffness:
/// k = m·ωn², c = 2m·σ, c_cr = 2m·ωn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Physical {
    pub m: Estimate,
    pub k: Estimate,
    pub c: Estimate,
    pub c_cr: Estimate,
}

/// The covariance of (σ, ωd) and the linearised quantities of a fit.
struct Propagation {
    covariance: Matrix2<f64>,
    sigma: Linear,
    omega_d: Linear,
    omega_n: Linear,
}

impl Propagation {
    fn new(fit: &Fit) -> Propagation {
        let c = &fit.covariance;
        let (s, w) = (fit.model.decay_rate, fit.model.omega_d);
        let n = s.hypot(w);
        Propagation {
            covariance: Matrix2::new(
                c[(SIGMA, SIGMA)],
                c[(SIGMA, OMEGA)],
                c[(OMEGA, SIGMA)],
                c[(OMEGA, OMEGA)],
            ),
            sigma: Linear {
                value: s,
                gradient: Vector2::new(1.0, 0.0),
            },
            omega_d: Linear {
                value: w,
                gradient: Vector2::new(0.0, 1.0),
            },
            omega_n: Linear {
                value: n,
                gradient: Vector2::new(s / n, w / n),
            },
        }
    }

    fn estimate(&self, q: Linear) -> Estimate {
        let variance = (q.gradient.transpose() * self.covariance * q.gradient)[0].max(0.0);
        Estimate {
            value: q.value,
            half_width: Z95 * variance.sqrt(),
        }
    }
}

/// p·q, for quantities of (σ, ωd).
fn product(p: Linear, q: Linear) -> Linear {
    Linear {
        value: p.value * q.value,
        gradient: p.gradient * q.value + q.gradient * p.value,
    }
}

/// p^power.
fn power(p: Linear, power: i32) -> Linear {
    Linear {
        value: p.value.powi(power),
        gradient: p.gradient * (f64::from(power) * p.value.powi(power - 1)),
    }
}

fn scaled(p: Linear, factor: f64) -> Linear {
    Linear {
        value: p.value * factor,
        gradient: p.gradient * factor,
    }
}

impl Modal {
    pub fn new(fit: &Fit) -> Modal {
        let p = Propagation::new(fit);
        let zeta = product(p.sigma, power(p.omega_n, -1));
        let decrement = scaled(product(p.sigma, power(p.omega_d, -1)), 2.0 * PI);
        Modal {
            zeta: p.estimate(zeta),
            omega_n: p.estimate(p.omega_n),
            omega_d: p.estimate(p.omega_d),
            decay_rate: p.estimate(p.sigma),
            log_decrement: p.estimate(decrement),
        }
    }
}

impl Physical {
    pub fn new(fit: &Fit, known: Known) -> Physical {
        let p = Propagation::new(fit);
        // The mass as a quantity of (σ, ωd): given, or k/ωn².
        let m = match known {
            Known::Mass(m) => Linear {
                value: m,
                gradient: Vector2::zeros(),
            },
            Known::Stiffness(k) => scaled(power(p.omega_n, -2), k),
        };
        let k = match known {
            Known::Mass(m) => scaled(power(p.omega_n, 2), m),
            Known::Stiffness(k) => Linear {
                value: k,
                gradient: Vector2::zeros(),
            },
        };
        Physical {
            m: p.estimate(m),
            k: p.estimate(k),
            c: p.estimate(scaled(product(m, p.sigma), 2.0)),
            c_cr: p.estimate(scaled(product(m, p.omega_n), 2.0)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::fit::DampedSine;
    use nalgebra::Matrix5;

    /// A fit of σ = 0.3, ωd = 4 whose (σ, ωd) covariance is `c`.
    fn fit_with(c: [[f64; 2]; 2]) -> Fit {
        let mut covariance = Matrix5::zeros();
        for (i, row) in c.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                covariance[(i, j)] = v;
            }
        }
        Fit {
            model: DampedSine {
                t0: 0.0,
                decay_rate: 0.3,
                omega_d: 4.0,
                a: 1.0,
                b: 0.0,
                offset: 0.0,
            },
            covariance,
            residual_rms: 0.0,
            samples: 100,
            iterations: 1,
            residuals: Default::default(),
            passes: 1,
        }
    }

    /// Central differences of f(σ, ωd) at the fit, propagated by hand.
    fn numeric(f: impl Fn(f64, f64) -> f64, c: [[f64; 2]; 2]) -> f64 {
        let (s, w, h) = (0.3, 4.0, 1e-6);
        let gs = (f(s + h, w) - f(s - h, w)) / (2.0 * h);
        let gw = (f(s, w + h) - f(s, w - h)) / (2.0 * h);
        let variance = gs * gs * c[0][0] + 2.0 * gs * gw * c[0][1] + gw * gw * c[1][1];
        Z95 * variance.sqrt()
    }

    const COVARIANCE: [[f64; 2]; 2] = [[4e-4, 1e-4], [1e-4, 9e-4]];

    #[test]
    fn modal_values_and_half_widths() {
        let modal = Modal::new(&fit_with(COVARIANCE));
        let n = |s: f64, w: f64| s.hypot(w);
        assert!((modal.omega_n.value - 0.3f64.hypot(4.0)).abs() < 1e-15);
        assert!((modal.zeta.value - 0.3 / 0.3f64.hypot(4.0)).abs() < 1e-15);
        assert!((modal.log_decrement.value - 2.0 * PI * 0.3 / 4.0).abs() < 1e-15);
        let cases = [
            (
                modal.zeta.half_width,
                numeric(|s, w| s / n(s, w), COVARIANCE),
            ),
            (modal.omega_n.half_width, numeric(n, COVARIANCE)),
            (modal.decay_rate.half_width, Z95 * 2e-2),
            (modal.omega_d.half_width, Z95 * 3e-2),
            (
                modal.log_decrement.half_width,
                numeric(|s, w| 2.0 * PI * s / w, COVARIANCE),
            ),
        ];
        for (got, want) in cases {
            assert!((got - want).abs() < 1e-8 * want, "{got} vs {want}");
        }
        let [low, high] = modal.zeta.interval();
        assert!((high - low - 2.0 * modal.zeta.half_width).abs() < 1e-15);
    }

    #[test]
    fn physical_from_the_mass_or_the_stiffness() {
        let fit = fit_with(COVARIANCE);
        let n = |s: f64, w: f64| s.hypot(w);
        let from_mass = Physical::new(&fit, Known::Mass(2.0));
        assert_eq!(
            from_mass.m,
            Estimate {
                value: 2.0,
                half_width: 0.0
            }
        );
        let wn = n(0.3, 4.0);
        assert!((from_mass.k.value - 2.0 * wn * wn).abs() < 1e-12);
        assert!((from_mass.c.value - 2.0 * 2.0 * 0.3).abs() < 1e-12);
        assert!((from_mass.c_cr.value - 2.0 * (from_mass.k.value * 2.0).sqrt()).abs() < 1e-12);
        let want = numeric(|s, w| 2.0 * n(s, w).powi(2), COVARIANCE);
        assert!((from_mass.k.half_width - want).abs() < 1e-8 * want);

        let from_stiffness = Physical::new(&fit, Known::Stiffness(50.0));
        assert!((from_stiffness.m.value - 50.0 / (wn * wn)).abs() < 1e-12);
        assert!(
            (from_stiffness.c_cr.value - 2.0 * (50.0 * from_stiffness.m.value).sqrt()).abs()
                < 1e-12
        );
        let want = numeric(|s, w| 2.0 * 50.0 / n(s, w).powi(2) * s, COVARIANCE);
        assert!((from_stiffness.c.half_width - want).abs() < 1e-8 * want);
    }
}
