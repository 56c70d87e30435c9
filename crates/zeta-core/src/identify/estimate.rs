//! The modal quantities of a fitted damped sine with their 95 % confidence
//! intervals, and the physical ones when the mass or the stiffness is known.
//!
//! Each quantity f(σ, q) (q = ωd², negative for real roots) is propagated
//! linearly from the fit's covariance C of (σ, q): var f = ∇fᵀ·C·∇f (the
//! delta method), half-width 1.96·√var (normal quantile: records have far
//! more samples than the five parameters). ζ = σ/√(σ² + q) and
//! ωn = √(σ² + q) are smooth through ζ = 1, so their intervals hold in
//! every regime.

use std::f64::consts::PI;

use nalgebra::{Matrix2, Vector2};

use super::fit::{Fit, Q, SIGMA};
use crate::physics::Regime;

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

/// A quantity of (σ, q): its value and gradient.
#[derive(Debug, Clone, Copy)]
struct Linear {
    value: f64,
    gradient: Vector2<f64>,
}

/// ζ, ωn and σ of the fit (ωn = √(σ² + q), ζ = σ/ωn); ωd = √q and
/// δ = 2π·σ/ωd when it oscillates; the decay rates of its two exponentials,
/// σ ∓ μ with μ = √−q, when it does not.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Modal {
    pub zeta: Estimate,
    pub omega_n: Estimate,
    pub omega_d: Option<Estimate>,
    pub decay_rate: Estimate,
    pub log_decrement: Option<Estimate>,
    /// σ − μ and σ + μ, slower first (real roots −σ ± μ).
    pub exponential_rates: Option<[Estimate; 2]>,
}

impl Modal {
    /// The regime the fit shows: critically damped when the 95 % interval
    /// of ζ holds 1 (an interval, not a point, is what a measurement can
    /// tell), else underdamped or overdamped by ζ.
    pub fn regime(&self) -> Regime {
        let [low, high] = self.zeta.interval();
        if low <= 1.0 && 1.0 <= high {
            Regime::CriticallyDamped
        } else if self.zeta.value < 1.0 {
            Regime::Underdamped
        } else {
            Regime::Overdamped
        }
    }

    /// Whether the fit oscillates (ζ < 1: ωd and δ exist).
    pub fn oscillates(&self) -> bool {
        self.omega_d.is_some()
    }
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

/// The covariance of (σ, q) and the linearised quantities of a fit.
struct Propagation {
    covariance: Matrix2<f64>,
    sigma: Linear,
    q: Linear,
    omega_n: Linear,
}

impl Propagation {
    fn new(fit: &Fit) -> Propagation {
        let c = &fit.covariance;
        let (s, q) = (fit.model.decay_rate, fit.model.q);
        let n = fit.model.omega_n_squared().max(0.0).sqrt();
        Propagation {
            covariance: Matrix2::new(c[(SIGMA, SIGMA)], c[(SIGMA, Q)], c[(Q, SIGMA)], c[(Q, Q)]),
            sigma: Linear {
                value: s,
                gradient: Vector2::new(1.0, 0.0),
            },
            q: Linear {
                value: q,
                gradient: Vector2::new(0.0, 1.0),
            },
            omega_n: Linear {
                value: n,
                gradient: Vector2::new(s / n, 0.5 / n),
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

/// p·q, for quantities of (σ, q).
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

/// √p, for p > 0.
fn sqrt(p: Linear) -> Linear {
    let root = p.value.sqrt();
    Linear {
        value: root,
        gradient: p.gradient * (0.5 / root),
    }
}

/// p + q.
fn sum(p: Linear, q: Linear) -> Linear {
    Linear {
        value: p.value + q.value,
        gradient: p.gradient + q.gradient,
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
        let omega_d = (p.q.value > 0.0).then(|| sqrt(p.q));
        let decrement = omega_d.map(|w| scaled(product(p.sigma, power(w, -1)), 2.0 * PI));
        let mu = (p.q.value < 0.0).then(|| sqrt(scaled(p.q, -1.0)));
        Modal {
            zeta: p.estimate(zeta),
            omega_n: p.estimate(p.omega_n),
            omega_d: omega_d.map(|w| p.estimate(w)),
            decay_rate: p.estimate(p.sigma),
            log_decrement: decrement.map(|d| p.estimate(d)),
            exponential_rates: mu.map(|mu| {
                // σ − μ as ωn²/(σ + μ): no cancellation when μ is near σ.
                let fast = sum(p.sigma, mu);
                let slow = product(power(p.omega_n, 2), power(fast, -1));
                [p.estimate(slow), p.estimate(fast)]
            }),
        }
    }
}

impl Physical {
    pub fn new(fit: &Fit, known: Known) -> Physical {
        let p = Propagation::new(fit);
        // The mass as a quantity of (σ, q): given, or k/ωn².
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
    use crate::identify::fit::FreeDecay;
    use nalgebra::Matrix5;

    const SIGMA_VALUE: f64 = 0.3;

    /// A fit of σ = 0.3 and `q` whose (σ, q) covariance is `c`.
    fn fit_with(q: f64, c: [[f64; 2]; 2]) -> Fit {
        let mut covariance = Matrix5::zeros();
        for (i, row) in c.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                covariance[(i, j)] = v;
            }
        }
        Fit {
            model: FreeDecay {
                t0: 0.0,
                decay_rate: SIGMA_VALUE,
                q,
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

    /// Central differences of f(σ, q) at (0.3, q), propagated by hand.
    fn numeric(f: impl Fn(f64, f64) -> f64, q: f64, c: [[f64; 2]; 2]) -> f64 {
        let (s, h) = (SIGMA_VALUE, 1e-7);
        let gs = (f(s + h, q) - f(s - h, q)) / (2.0 * h);
        let gq = (f(s, q + h) - f(s, q - h)) / (2.0 * h);
        let variance = gs * gs * c[0][0] + 2.0 * gs * gq * c[0][1] + gq * gq * c[1][1];
        Z95 * variance.sqrt()
    }

    const COVARIANCE: [[f64; 2]; 2] = [[4e-4, 1e-4], [1e-4, 9e-4]];

    fn assert_close(got: f64, want: f64) {
        assert!((got - want).abs() < 1e-6 * want, "{got} vs {want}");
    }

    #[test]
    fn modal_values_and_half_widths_of_an_oscillating_fit() {
        let q = 16.0;
        let modal = Modal::new(&fit_with(q, COVARIANCE));
        let n = |s: f64, q: f64| (s * s + q).sqrt();
        assert!((modal.omega_n.value - 0.3f64.hypot(4.0)).abs() < 1e-15);
        assert!((modal.zeta.value - 0.3 / 0.3f64.hypot(4.0)).abs() < 1e-15);
        let (omega_d, delta) = (modal.omega_d.unwrap(), modal.log_decrement.unwrap());
        assert_eq!(omega_d.value, 4.0);
        assert!((delta.value - 2.0 * PI * 0.3 / 4.0).abs() < 1e-15);
        assert_eq!(modal.exponential_rates, None);
        assert_close(
            modal.zeta.half_width,
            numeric(|s, q| s / n(s, q), q, COVARIANCE),
        );
        assert_close(modal.omega_n.half_width, numeric(n, q, COVARIANCE));
        assert_close(modal.decay_rate.half_width, Z95 * 2e-2);
        assert_close(omega_d.half_width, numeric(|_, q| q.sqrt(), q, COVARIANCE));
        assert_close(
            delta.half_width,
            numeric(|s, q| 2.0 * PI * s / q.sqrt(), q, COVARIANCE),
        );
        let [low, high] = modal.zeta.interval();
        assert!((high - low - 2.0 * modal.zeta.half_width).abs() < 1e-15);
        assert_eq!(modal.regime(), Regime::Underdamped);
    }

    #[test]
    fn an_overdamped_fit_has_a_zeta_above_one_and_two_exponentials() {
        // σ = 0.3, μ = 0.2: roots −0.1 and −0.5, ωn = √0.05, ζ = 1.342.
        let q = -0.04;
        let c = [[1e-6, 2e-7], [2e-7, 4e-6]];
        let modal = Modal::new(&fit_with(q, c));
        let n = |s: f64, q: f64| (s * s + q).sqrt();
        assert!((modal.omega_n.value - 0.05f64.sqrt()).abs() < 1e-15);
        assert!((modal.zeta.value - 0.3 / 0.05f64.sqrt()).abs() < 1e-14);
        assert_eq!((modal.omega_d, modal.log_decrement), (None, None));
        let [slow, fast] = modal.exponential_rates.unwrap();
        assert!((slow.value - 0.1).abs() < 1e-15 && (fast.value - 0.5).abs() < 1e-15);
        assert_close(modal.zeta.half_width, numeric(|s, q| s / n(s, q), q, c));
        assert_close(slow.half_width, numeric(|s, q| s - (-q).sqrt(), q, c));
        assert_close(fast.half_width, numeric(|s, q| s + (-q).sqrt(), q, c));
        assert_eq!(modal.regime(), Regime::Overdamped);
        // An interval of ζ that holds 1 is critical damping, from either side.
        let wide = Modal::new(&fit_with(q, [[1e-2, 0.0], [0.0, 1e-2]]));
        assert_eq!(wide.regime(), Regime::CriticallyDamped);
    }

    #[test]
    fn physical_from_the_mass_or_the_stiffness() {
        let q = 16.0;
        let fit = fit_with(q, COVARIANCE);
        let n = |s: f64, q: f64| (s * s + q).sqrt();
        let from_mass = Physical::new(&fit, Known::Mass(2.0));
        assert_eq!(
            from_mass.m,
            Estimate {
                value: 2.0,
                half_width: 0.0
            }
        );
        let wn = n(0.3, q);
        assert!((from_mass.k.value - 2.0 * wn * wn).abs() < 1e-12);
        assert!((from_mass.c.value - 2.0 * 2.0 * 0.3).abs() < 1e-12);
        assert!((from_mass.c_cr.value - 2.0 * (from_mass.k.value * 2.0).sqrt()).abs() < 1e-12);
        assert_close(
            from_mass.k.half_width,
            numeric(|s, q| 2.0 * n(s, q).powi(2), q, COVARIANCE),
        );
        let from_stiffness = Physical::new(&fit, Known::Stiffness(50.0));
        assert!((from_stiffness.m.value - 50.0 / (wn * wn)).abs() < 1e-12);
        assert!(
            (from_stiffness.c_cr.value - 2.0 * (50.0 * from_stiffness.m.value).sqrt()).abs()
                < 1e-12
        );
        assert_close(
            from_stiffness.c.half_width,
            numeric(|s, q| 2.0 * 50.0 / n(s, q).powi(2) * s, q, COVARIANCE),
        );
    }
}
