//! The least-squares fit of a free decay in any regime,
//! x(t) = x̄ + e^(−σ·τ)·(a·C(τ) + b·S(τ)) with τ = t − t0, by
//! Levenberg–Marquardt on the five parameters (σ, q, a, b, x̄), q = ωd²:
//!
//! ```text
//! q > 0  C = cos ωd·τ,  S = sin(ωd·τ)/ωd     underdamped (ζ < 1)
//! q = 0  C = 1,         S = τ                critically damped: the double root
//! q < 0  C = cosh μτ,   S = sinh(μτ)/μ       overdamped (μ = √−q): two exponentials
//! ```
//!
//! the same branch-free form as the physics layer's response: a = x(t0) − x̄
//! and b = ẋ(t0) + σ·a are the initial conditions, the roots are −σ ± √−q,
//! and ζ = σ/√(σ² + q), ωn = √(σ² + q). Since C and S are analytic in
//! u = q·τ² (C = Σ (−u)^k/(2k)!, S/τ = Σ (−u)^k/(2k+1)!), the model and its
//! Jacobian are smooth through ζ = 1: one fit finds any ζ, and its
//! covariance gives an interval for ζ ≥ 1 as for ζ < 1. For |u| < 1 they are
//! summed as series, beyond in closed form; for real roots the exponents are
//! merged before exponentiating (e^(−στ)·cosh μτ would be 0·∞).
//!
//! Each iteration accumulates JᵀJ and Jᵀr in one pass over the samples (no
//! N×5 matrix is stored, so a 10⁶-sample record costs 5×5 of memory), scales
//! it to unit diagonal (Marquardt's scaling) and solves the damped normal
//! equations by Cholesky. The covariance is s²·(JᵀJ)⁻¹ at the optimum with
//! s² = RSS/(N − 5).

use nalgebra::{Matrix5, Vector5};

use super::normal::NormalEquations;

/// Parameters in the order of the covariance: σ, q = ωd², a, b, x̄.
pub const PARAMETERS: usize = 5;
/// Index of σ and of q in the parameter vector.
pub const SIGMA: usize = 0;
pub const Q: usize = 1;

const MAX_ITERATIONS: usize = 200;
/// Records longer than this are first fitted on every k-th sample (at most
/// this many), then polished on all: the thinned fit converges in the same
/// number of steps at a fraction of the cost, and the full one then needs
/// one or two.
pub const THINNED_SAMPLES: usize = 20_000;
/// The most passes over every sample that the polish after a thinned fit takes.
pub const MAX_POLISH_PASSES: usize = 6;
/// Converged when an accepted step lowers the RSS by less than this fraction.
const RELATIVE_TOLERANCE: f64 = 1e-12;
/// Below this |u| = |q|·τ², C, S and ∂S/∂q are summed as series.
const SERIES_BELOW: f64 = 1.0;
/// Terms of the series: the first left out is below 1/24! ≈ 2e-24.
const SERIES_TERMS: usize = 12;

/// A free decay about an offset, with time measured from `t0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeDecay {
    pub t0: f64,
    /// σ = ζ·ωn in 1/s: the mean of the two roots' decay rates.
    pub decay_rate: f64,
    /// q = ωd² = ωn²·(1 − ζ²) in 1/s²: positive when the decay oscillates,
    /// negative (−μ²) when it is overdamped.
    pub q: f64,
    /// x(t0) − x̄.
    pub a: f64,
    /// ẋ(t0) + σ·a.
    pub b: f64,
    pub offset: f64,
}

/// e^(−στ)·C, e^(−στ)·S and ∂(e^(−στ)·S)/∂q at one τ.
#[derive(Debug, Clone, Copy)]
struct Fundamentals {
    c: f64,
    s: f64,
    ds_dq: f64,
}

impl FreeDecay {
    /// The model with ωd² = `q` made from ωd (a decay that oscillates).
    pub fn oscillating(
        t0: f64,
        decay_rate: f64,
        omega_d: f64,
        a: f64,
        b: f64,
        offset: f64,
    ) -> Self {
        FreeDecay {
            t0,
            decay_rate,
            q: omega_d * omega_d,
            a,
            b,
            offset,
        }
    }

    fn parameters(&self) -> Vector5<f64> {
        Vector5::new(self.decay_rate, self.q, self.a, self.b, self.offset)
    }

    fn with_parameters(&self, p: &Vector5<f64>) -> FreeDecay {
        FreeDecay {
            t0: self.t0,
            decay_rate: p[0],
            q: p[1],
            a: p[2],
            b: p[3],
            offset: p[4],
        }
    }

    /// Whether the motion oscillates (q > 0, ζ < 1).
    pub fn oscillates(&self) -> bool {
        self.q > 0.0
    }

    /// ωd = √q, when the motion oscillates.
    pub fn omega_d(&self) -> Option<f64> {
        self.oscillates().then(|| self.q.sqrt())
    }

    /// ωn² = σ² + q (the product of the roots); not positive when a root
    /// does not decay.
    pub fn omega_n_squared(&self) -> f64 {
        self.decay_rate * self.decay_rate + self.q
    }

    /// The decay rate of the slowest part of the motion: σ when it
    /// oscillates (or is critical), σ − μ = ωn²/(σ + μ) for real roots.
    pub fn slowest_rate(&self) -> f64 {
        if self.q >= 0.0 {
            self.decay_rate
        } else {
            self.omega_n_squared() / (self.decay_rate + (-self.q).sqrt())
        }
    }

    /// The swing about x̄ at t0: √(a² + b²/q), the amplitude of the damped
    /// sine, when the motion oscillates; |a| when it does not.
    pub fn amplitude(&self) -> f64 {
        if self.oscillates() {
            self.a.hypot(self.b / self.q.sqrt())
        } else {
            self.a.abs()
        }
    }

    /// The damped sine's envelope √(a² + b²/q)·e^(−σ·τ) about the offset,
    /// when the motion oscillates.
    pub fn envelope(&self, t: f64) -> Option<f64> {
        self.oscillates()
            .then(|| self.amplitude() * (-self.decay_rate * (t - self.t0)).exp())
    }

    /// A bound on |x(t) − x̄| that falls for t beyond
    /// [`FreeDecay::falling_from`]: the envelope, or (|a| + |b|·τ)·e^(−στ)
    /// where that is lower (|cos| ≤ 1, |sin ωdτ/ωd| ≤ τ), when the motion
    /// oscillates; |a|·e^(−στ)·C + |b|·e^(−στ)·S (both positive) when not.
    pub fn bound(&self, t: f64) -> f64 {
        let tau = t - self.t0;
        let f = self.fundamentals(tau);
        let plain = self.a.abs() * f.c.abs() + self.b.abs() * f.s.abs();
        match self.envelope(t) {
            Some(envelope) => {
                let linear = (self.a.abs() + self.b.abs() * tau) * (-self.decay_rate * tau).exp();
                envelope.min(linear)
            }
            None => plain,
        }
    }

    /// The time after which [`FreeDecay::bound`] only falls: t0 + 1/(the
    /// slowest rate) (each of its terms peaks before it).
    pub fn falling_from(&self) -> f64 {
        self.t0 + 1.0 / self.slowest_rate()
    }

    /// x(t).
    pub fn value(&self, t: f64) -> f64 {
        let f = self.fundamentals(t - self.t0);
        self.offset + self.a * f.c + self.b * f.s
    }

    /// x(t) and ∂x/∂(σ, q, a, b, x̄).
    #[inline]
    pub fn value_and_gradient(&self, t: f64) -> (f64, [f64; PARAMETERS]) {
        let tau = t - self.t0;
        let f = self.fundamentals(tau);
        let motion = self.a * f.c + self.b * f.s;
        // ∂(e^(−στ)C)/∂q = −τ/2·e^(−στ)S, from C′(u) = −S/(2τ)·… (see the module).
        let gradient = [
            -tau * motion,
            -0.5 * tau * self.a * f.s + self.b * f.ds_dq,
            f.c,
            f.s,
            1.0,
        ];
        (motion + self.offset, gradient)
    }

    /// e^(−στ)·C(τ), e^(−στ)·S(τ) and ∂(e^(−στ)·S)/∂q.
    #[inline]
    fn fundamentals(&self, tau: f64) -> Fundamentals {
        let (sigma, q) = (self.decay_rate, self.q);
        let u = q * tau * tau;
        if u.abs() < SERIES_BELOW {
            return series(sigma, tau, u);
        }
        let (c, s) = if q > 0.0 {
            let omega_d = q.sqrt();
            let decay = (-sigma * tau).exp();
            let (sin, cos) = (omega_d * tau).sin_cos();
            (decay * cos, decay * sin / omega_d)
        } else {
            // Real roots −σ ± μ: e^(−στ)·cosh μτ = (e^(−λ1τ) + e^(−λ2τ))/2 with
            // λ1 = σ − μ = ωn²/(σ + μ) (no cancellation), λ2 = σ + μ.
            let mu = (-q).sqrt();
            let slow = (sigma * sigma + q) / (sigma + mu);
            let (e1, e2) = ((-slow * tau).exp(), (-(sigma + mu) * tau).exp());
            (0.5 * (e1 + e2), 0.5 * (e1 - e2) / mu)
        };
        // S′(u) = (C − S/τ)/(2u), so ∂(e^(−στ)S)/∂q = (τ·e^(−στ)C − e^(−στ)S)/(2q):
        // for |u| ≥ 1 the difference loses at most a few bits.
        Fundamentals {
            c,
            s,
            ds_dq: (tau * c - s) / (2.0 * q),
        }
    }
}

/// The fundamentals for |u| = |q·τ²| < 1 by their series in u, summed by
/// Horner's rule from the last term:
/// C = Σ (−u)^k/(2k)!, S = τ·Σ (−u)^k/(2k+1)!, ∂S/∂q = τ³·Σ_(k≥1) k·(−1)^k·u^(k−1)/(2k+1)!.
fn series(sigma: f64, tau: f64, u: f64) -> Fundamentals {
    let (mut c, mut s, mut ds) = (1.0, 1.0, 1.0);
    for k in (1..SERIES_TERMS).rev() {
        let k = k as f64;
        c = 1.0 - u * c / ((2.0 * k - 1.0) * (2.0 * k));
        s = 1.0 - u * s / ((2.0 * k) * (2.0 * k + 1.0));
        ds = 1.0 - u * ds * ((k + 1.0) / k) / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
    }
    let decay = (-sigma * tau).exp();
    Fundamentals {
        c: decay * c,
        s: decay * tau * s,
        ds_dq: -decay * tau * tau * tau * ds / 6.0,
    }
}

impl FreeDecay {
    /// The model with σ and q as given and a, b, x̄ solved exactly by
    /// linear least squares over the samples: a start for [`fit`].
    pub fn linear_start(time: &[f64], x: &[f64], t0: f64, decay_rate: f64, q: f64) -> FreeDecay {
        let model = FreeDecay {
            t0,
            decay_rate,
            q,
            a: 0.0,
            b: 0.0,
            offset: 0.0,
        };
        let mut normal = NormalEquations::default();
        for (&t, &value) in time.iter().zip(x) {
            let g = model.value_and_gradient(t).1;
            normal.add([g[2], g[3], g[4]], value);
        }
        let solution = normal.solve().unwrap_or_default();
        FreeDecay {
            a: solution[0],
            b: solution[1],
            offset: solution[2],
            ..model
        }
    }
}

/// The fitted model and what the fit knows about its uncertainty.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    pub model: FreeDecay,
    /// Covariance of (σ, ωd, a, b, x̄).
    pub covariance: Matrix5<f64>,
    /// √(RSS/N).
    pub residual_rms: f64,
    pub samples: usize,
    pub iterations: usize,
    /// The residuals at the optimum, for the checks.
    pub residuals: Residuals,
    /// Passes over all the samples given (the thinned fit's not counted).
    pub passes: usize,
}

/// What the residuals r_i = x_i − x(t_i) of a fit say besides their size:
/// Σ r_i·r_(i−1) (their lag-1 autocorrelation), and their runs of one sign.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Residuals {
    pub sum_squares: f64,
    pub lag_product: f64,
    pub positive: usize,
    pub negative: usize,
    /// Runs of residuals of one sign (zeros not counted).
    pub runs: usize,
}

impl Residuals {
    /// The lag-1 autocorrelation Σ r_i·r_(i−1) / Σ r_i².
    pub fn lag1(&self) -> f64 {
        if self.sum_squares > 0.0 {
            self.lag_product / self.sum_squares
        } else {
            0.0
        }
    }

    /// The runs test (Wald–Wolfowitz): (runs − expected)/standard deviation
    /// for residuals of random signs; well below −3 when they come in long
    /// stretches of one sign. 0 when there are too few of either sign.
    pub fn runs_z(&self) -> f64 {
        let (p, q) = (self.positive as f64, self.negative as f64);
        let n = p + q;
        if p < 2.0 || q < 2.0 {
            return 0.0;
        }
        let expected = 2.0 * p * q / n + 1.0;
        let variance = 2.0 * p * q * (2.0 * p * q - n) / (n * n * (n - 1.0));
        (self.runs as f64 - expected) / variance.sqrt()
    }
}

/// Why a fit has no answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitError {
    /// Fewer samples than parameters, or a Jacobian without full rank.
    Degenerate,
    /// No step lowered the sum of squares from a non-finite start.
    NotFinite,
}

/// Σr², JᵀJ, Jᵀr and the residuals' statistics of `model` over the samples.
struct Pass {
    rss: f64,
    normal: Matrix5<f64>,
    gradient: Vector5<f64>,
    residuals: Residuals,
}

/// The signal as the fit sees it: (x − center)·scale, so that a record of
/// 1e9 + 1e-6·decay or of amplitude 1e300 is fitted near 1 (its
/// quantisation kept as residuals, nothing overflowing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scaling {
    pub center: f64,
    /// 1 / the largest |x − center|.
    pub scale: f64,
}

impl Scaling {
    /// The scaling of `x`: about its first sample, to its largest departure.
    pub fn of(x: &[f64]) -> Scaling {
        let center = x.first().copied().unwrap_or(0.0);
        let largest = x.iter().fold(0.0f64, |m, &v| m.max((v - center).abs()));
        Scaling {
            center,
            scale: if largest > 0.0 && largest.is_finite() {
                1.0 / largest
            } else {
                1.0
            },
        }
    }

    fn model_in(&self, model: &FreeDecay) -> FreeDecay {
        FreeDecay {
            a: model.a * self.scale,
            b: model.b * self.scale,
            offset: (model.offset - self.center) * self.scale,
            ..*model
        }
    }

    fn model_out(&self, model: &FreeDecay) -> FreeDecay {
        FreeDecay {
            a: model.a / self.scale,
            b: model.b / self.scale,
            offset: model.offset / self.scale + self.center,
            ..*model
        }
    }
}

/// Plain arrays in the loop over the samples: it is the whole cost of a fit.
fn pass(model: &FreeDecay, time: &[f64], x: &[f64], scaling: Scaling) -> Pass {
    let mut rss = 0.0;
    let mut normal = [[0.0; PARAMETERS]; PARAMETERS];
    let mut gradient = [0.0; PARAMETERS];
    let mut residuals = Residuals::default();
    let mut previous = 0.0f64;
    for (&t, &value) in time.iter().zip(x) {
        let (fitted, g) = model.value_and_gradient(t);
        let r = (value - scaling.center) * scaling.scale - fitted;
        rss += r * r;
        residuals.lag_product += r * previous;
        if r != 0.0 {
            if r > 0.0 {
                residuals.positive += 1;
            } else {
                residuals.negative += 1;
            }
            if previous == 0.0 || (r > 0.0) != (previous > 0.0) {
                residuals.runs += 1;
            }
        }
        previous = r;
        for i in 0..PARAMETERS {
            gradient[i] += r * g[i];
            for j in 0..=i {
                normal[i][j] += g[i] * g[j];
            }
        }
    }
    residuals.sum_squares = rss;
    Pass {
        rss,
        normal: Matrix5::from_fn(|i, j| normal[i.max(j)][i.min(j)]),
        gradient: Vector5::from(gradient),
        residuals,
    }
}

/// JᵀJ scaled to unit diagonal, and the scale: (D⁻¹·JᵀJ·D⁻¹, D⁻¹) with D = √diag.
fn scaled(normal: &Matrix5<f64>) -> Option<(Matrix5<f64>, Vector5<f64>)> {
    let inverse_scale = normal
        .diagonal()
        .map(|d| if d > 0.0 { 1.0 / d.sqrt() } else { 0.0 });
    if inverse_scale.iter().any(|&s| s == 0.0 || !s.is_finite()) {
        return None;
    }
    let d = Matrix5::from_diagonal(&inverse_scale);
    Some((d * normal * d, inverse_scale))
}

/// A fit on a thinned record: the model and its residual RMS.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thinned {
    pub model: FreeDecay,
    pub residual_rms: f64,
}

/// The fit of every k-th sample (at most about [`THINNED_SAMPLES`] of
/// them; all of a shorter record): the model to polish on the whole record,
/// at a fraction of its cost.
pub fn thinned(
    time: &[f64],
    x: &[f64],
    start: FreeDecay,
    scaling: Scaling,
) -> Result<Thinned, FitError> {
    let stride = (time.len() / THINNED_SAMPLES).max(1);
    let fit = if stride > 1 {
        let thin = |v: &[f64]| v.iter().step_by(stride).copied().collect::<Vec<f64>>();
        fit_scaled(&thin(time), &thin(x), start, scaling)?
    } else {
        fit_scaled(time, x, start, scaling)?
    };
    Ok(Thinned {
        model: fit.model,
        residual_rms: fit.residual_rms,
    })
}

/// Fits the samples (t, x), starting from `start`.
pub fn fit(time: &[f64], x: &[f64], start: FreeDecay) -> Result<Fit, FitError> {
    fit_scaled(time, x, start, Scaling::of(x))
}

/// Fits the samples (t, x) as [`fit`] does, seeing x through `scaling`;
/// the model and its covariance come back in the units of x.
pub fn fit_scaled(
    time: &[f64],
    x: &[f64],
    start: FreeDecay,
    scaling: Scaling,
) -> Result<Fit, FitError> {
    let n = time.len().min(x.len());
    if n <= PARAMETERS {
        return Err(FitError::Degenerate);
    }
    let polish = n > 2 * THINNED_SAMPLES;
    let mut model = if polish {
        let stride = n / THINNED_SAMPLES;
        let thin = |v: &[f64]| v.iter().step_by(stride).copied().collect::<Vec<f64>>();
        fit_scaled(&thin(time), &thin(x), start, scaling)
            .map_or(scaling.model_in(&start), |f| scaling.model_in(&f.model))
    } else {
        scaling.model_in(&start)
    };
    let mut current = pass(&model, time, x, scaling);
    let mut passes = 1;
    if !current.rss.is_finite() {
        return Err(FitError::NotFinite);
    }
    // From the thinned fit's optimum the full record's is a Gauss–Newton
    // step or two away: start undamped, and stop after a few passes.
    let (mut lambda, max_passes) = if polish {
        (1e-9, MAX_POLISH_PASSES)
    } else {
        (1e-3, usize::MAX)
    };
    let mut iterations = 0;
    while iterations < MAX_ITERATIONS && passes < max_passes {
        iterations += 1;
        let (unit, inverse_scale) = scaled(&current.normal).ok_or(FitError::Degenerate)?;
        let scaled_gradient = current.gradient.component_mul(&inverse_scale);
        let mut improved = None;
        while lambda < 1e12 && passes < max_passes {
            let damped = unit + Matrix5::identity() * lambda;
            if let Some(cholesky) = damped.cholesky() {
                let step = cholesky
                    .solve(&scaled_gradient)
                    .component_mul(&inverse_scale);
                let trial = model.with_parameters(&(model.parameters() + step));
                let next = pass(&trial, time, x, scaling);
                passes += 1;
                if next.rss.is_finite() && next.rss <= current.rss {
                    improved = Some((trial, next));
                    lambda = (lambda / 3.0).max(1e-12);
                    break;
                }
                // A step that changes the RSS by its rounding only: converged.
                if (next.rss - current.rss).abs() <= RELATIVE_TOLERANCE * current.rss {
                    break;
                }
            }
            lambda *= 4.0;
        }
        let Some((trial, next)) = improved else {
            break;
        };
        let gain = current.rss - next.rss;
        model = trial;
        current = next;
        if gain <= RELATIVE_TOLERANCE * current.rss {
            break;
        }
    }
    let (unit, inverse_scale) = scaled(&current.normal).ok_or(FitError::Degenerate)?;
    let inverse = unit.cholesky().ok_or(FitError::Degenerate)?.inverse();
    let d = Matrix5::from_diagonal(&inverse_scale);
    let variance = current.rss / (n - PARAMETERS) as f64;
    let mut covariance = d * inverse * d * variance;
    // Back to the units of x: a, b and x̄ were fitted multiplied by the scale.
    let units = Vector5::new(
        1.0,
        1.0,
        1.0 / scaling.scale,
        1.0 / scaling.scale,
        1.0 / scaling.scale,
    );
    covariance = Matrix5::from_diagonal(&units) * covariance * Matrix5::from_diagonal(&units);
    let model = scaling.model_out(&model);
    Ok(Fit {
        model,
        covariance,
        residual_rms: (current.rss / n as f64).sqrt() / scaling.scale,
        samples: n,
        iterations,
        residuals: current.residuals,
        passes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const MODEL: FreeDecay = FreeDecay {
        t0: 0.5,
        decay_rate: 0.8,
        q: 81.0,
        a: 0.7,
        b: -3.6,
        offset: 0.05,
    };

    /// MODEL with ωd² = `q` (negative: overdamped).
    fn with_q(q: f64) -> FreeDecay {
        FreeDecay { q, ..MODEL }
    }

    #[test]
    fn the_gradient_matches_finite_differences_in_every_regime() {
        // Oscillating, near critical on either side, exactly critical and
        // overdamped; τ on both sides of the series' edge |q|·τ² = 1.
        for q in [81.0, 4.0, 1e-6, 0.0, -1e-6, -0.36, -4.0] {
            let model = with_q(q);
            let p = model.parameters();
            for t in [0.5, 0.6, 0.9, 1.0, 1.01, 1.7, 3.2] {
                let (_, gradient) = model.value_and_gradient(t);
                for k in 0..PARAMETERS {
                    let h = 1e-6 * p[k].abs().max(1.0);
                    let mut up = p;
                    up[k] += h;
                    let mut down = p;
                    down[k] -= h;
                    let difference = (model.with_parameters(&up).value(t)
                        - model.with_parameters(&down).value(t))
                        / (2.0 * h);
                    assert!(
                        (gradient[k] - difference).abs() < 1e-7,
                        "q = {q}, t = {t}, parameter {k}: {} vs {difference}",
                        gradient[k]
                    );
                }
            }
        }
    }

    #[test]
    fn the_series_and_the_closed_forms_meet_at_the_edge() {
        // |q|·τ² = 1 at τ = 1/ωd (or 1/μ): just inside and outside agree.
        for q in [4.0, -4.0, 0.25, -0.25] {
            let model = FreeDecay {
                t0: 0.0,
                ..with_q(q)
            };
            let edge = 1.0 / q.abs().sqrt();
            let inside = model.fundamentals(edge * (1.0 - 1e-12));
            let outside = model.fundamentals(edge * (1.0 + 1e-12));
            for (a, b) in [
                (inside.c, outside.c),
                (inside.s, outside.s),
                (inside.ds_dq, outside.ds_dq),
            ] {
                assert!(
                    (a - b).abs() < 1e-10 * a.abs().max(1e-3),
                    "q = {q}: {a} vs {b}"
                );
            }
        }
    }

    #[test]
    fn the_three_regimes_are_the_textbook_forms() {
        let t0 = 0.0;
        let (sigma, a, b) = (2.0, 0.3, 1.1);
        let at = |q: f64, t: f64| {
            FreeDecay {
                t0,
                decay_rate: sigma,
                q,
                a,
                b,
                offset: 0.0,
            }
            .value(t)
        };
        for t in [0.1, 0.7, 2.0, 9.0] {
            let e = (-sigma * t).exp();
            // ωd = 3: e^(−σt)(a cos 3t + b sin 3t / 3).
            let under = e * (a * (3.0 * t).cos() + b * (3.0 * t).sin() / 3.0);
            assert!((at(9.0, t) - under).abs() < 1e-15, "{t}");
            // The double root: (a + b·t)·e^(−σt).
            assert!((at(0.0, t) - (a + b * t) * e).abs() < 1e-15, "{t}");
            // μ = 1: A1·e^(−t) + A2·e^(−3t), A1 = (a + b)/2, A2 = (a − b)/2.
            let over = 0.5 * (a + b) * (-t).exp() + 0.5 * (a - b) * (-3.0 * t).exp();
            assert!((at(-1.0, t) - over).abs() < 1e-15, "{t}");
        }
        // Far out on a heavily overdamped tail e^(−στ)·cosh μτ is 0·∞ unless
        // the exponents are merged: the slow root is ωn²/(σ + μ).
        let slow = FreeDecay {
            t0,
            decay_rate: 1e4,
            q: 1e8 - 1.0,
            a: 1.0,
            b: 0.0,
            offset: 0.0,
        };
        assert!(slow.q > 0.0);
        let tail = FreeDecay {
            q: -(1e8 - 1.0),
            ..slow
        };
        let x = tail.value(1e3);
        assert!(x.is_finite() && x > 0.0, "{x}");
        assert!((tail.slowest_rate() - 1.0 / (1e4 + (1e8 - 1.0f64).sqrt())).abs() < 1e-18);
    }

    /// Samples of `model` from t0 over `length` s, 50 a time unit… of
    /// 2π/|ωd| or 1/σ, plus `noise(i)`.
    fn samples(
        model: &FreeDecay,
        length: f64,
        noise: impl Fn(usize) -> f64,
    ) -> (Vec<f64>, Vec<f64>) {
        let n = (length * 100.0) as usize;
        let time: Vec<f64> = (0..n).map(|i| model.t0 + i as f64 * 0.01).collect();
        let x = time
            .iter()
            .enumerate()
            .map(|(i, &t)| model.value(t) + noise(i))
            .collect();
        (time, x)
    }

    #[test]
    fn an_exact_record_is_recovered_from_a_rough_start_in_every_regime() {
        for (q, sigma_start, q_start) in [
            (81.0, 0.5, 74.0),
            (0.0, 1.0, 0.3),
            (-0.36, 1.0, 0.0),
            (-0.3, 0.6, 0.5),
        ] {
            let model = with_q(q);
            let (time, x) = samples(&model, 6.0, |_| 0.0);
            let start = FreeDecay::linear_start(&time, &x, model.t0, sigma_start, q_start);
            let fit = fit(&time, &x, start).unwrap();
            let (got, want) = (fit.model.parameters(), model.parameters());
            assert!((got - want).abs().max() < 1e-8, "q = {q}: {got} vs {want}");
            assert!(fit.residual_rms < 1e-10);
        }
    }

    #[test]
    fn the_linear_start_is_exact_for_the_true_rates() {
        let (time, x) = samples(&MODEL, 3.0, |_| 0.0);
        let start = FreeDecay::linear_start(&time, &x, MODEL.t0, MODEL.decay_rate, MODEL.q);
        assert!((start.parameters() - MODEL.parameters()).abs().max() < 1e-12);
    }

    #[test]
    fn the_covariance_scales_with_the_noise() {
        // A deterministic ±h square pattern: RMS h, nearly orthogonal to the model.
        let (time, x) = samples(&MODEL, 6.0, |i| if i % 2 == 0 { 1e-3 } else { -1e-3 });
        let small = fit(&time, &x, MODEL).unwrap();
        let (time, x) = samples(&MODEL, 6.0, |i| if i % 2 == 0 { 2e-3 } else { -2e-3 });
        let large = fit(&time, &x, MODEL).unwrap();
        let ratio = large.covariance[(SIGMA, SIGMA)] / small.covariance[(SIGMA, SIGMA)];
        assert!((ratio - 4.0).abs() < 0.05, "{ratio}");
        assert!(
            (small.residual_rms - 1e-3).abs() < 1e-4,
            "{}",
            small.residual_rms
        );
        // Symmetric and positive on the diagonal.
        assert!(
            (small.covariance - small.covariance.transpose())
                .abs()
                .max()
                < 1e-20
        );
        assert!(small.covariance.diagonal().iter().all(|&v| v > 0.0));
    }

    #[test]
    fn too_few_samples_are_degenerate() {
        let (time, x) = samples(&MODEL, 0.04, |_| 0.0);
        assert_eq!(fit(&time, &x, MODEL), Err(FitError::Degenerate));
    }

    #[test]
    fn amplitude_envelope_and_bound() {
        let model = with_q(81.0);
        // √(a² + (b/ωd)²) = √(0.49 + 0.16).
        assert!((model.amplitude() - 0.65f64.sqrt()).abs() < 1e-15);
        assert_eq!(model.omega_d(), Some(9.0));
        for t in [0.5, 0.6, 1.0, 2.0, 5.0] {
            let off = (model.value(t) - model.offset).abs();
            assert!(off <= model.bound(t) * (1.0 + 1e-12), "{t}");
            assert!(model.bound(t) <= model.envelope(t).unwrap());
        }
        let over = with_q(-0.36);
        assert_eq!((over.omega_d(), over.envelope(1.0)), (None, None));
        assert_eq!(over.amplitude(), 0.7);
        for t in [0.5, 0.6, 1.0, 2.0, 5.0, 50.0] {
            let off = (over.value(t) - over.offset).abs();
            assert!(off <= over.bound(t) * (1.0 + 1e-12), "{t}");
        }
        // σ − μ = 0.8 − 0.6: the bound falls from 1/0.2 s after t0 on.
        assert!((over.falling_from() - (0.5 + 5.0)).abs() < 1e-12);
    }
}
