//! The least-squares fit of a damped sine,
//! x(t) = e^(−σ·τ)·(a·cos ωd·τ + b·sin ωd·τ) + x̄ with τ = t − t0,
//! by Levenberg–Marquardt on the five parameters (σ, ωd, a, b, x̄).
//!
//! Each iteration accumulates JᵀJ and Jᵀr in one pass over the samples (no
//! N×5 matrix is stored, so a 10⁶-sample record costs 5×5 of memory), scales
//! it to unit diagonal (Marquardt's scaling) and solves the damped normal
//! equations by Cholesky. The covariance is s²·(JᵀJ)⁻¹ at the optimum with
//! s² = RSS/(N − 5).

use nalgebra::{Matrix5, SMatrix, Vector5};

/// Parameters in the order of the covariance: σ, ωd, a, b, x̄.
pub const PARAMETERS: usize = 5;
/// Index of σ and of ωd in the parameter vector.
pub const SIGMA: usize = 0;
pub const OMEGA: usize = 1;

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

/// A damped sine about an offset, with time measured from `t0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedSine {
    pub t0: f64,
    /// σ = ζ·ωn in 1/s.
    pub decay_rate: f64,
    /// ωd in rad/s.
    pub omega_d: f64,
    pub a: f64,
    pub b: f64,
    pub offset: f64,
}

impl DampedSine {
    fn parameters(&self) -> Vector5<f64> {
        Vector5::new(self.decay_rate, self.omega_d, self.a, self.b, self.offset)
    }

    fn with_parameters(&self, p: &Vector5<f64>) -> DampedSine {
        DampedSine {
            t0: self.t0,
            decay_rate: p[0],
            omega_d: p[1],
            a: p[2],
            b: p[3],
            offset: p[4],
        }
    }

    /// x(t).
    pub fn value(&self, t: f64) -> f64 {
        self.value_and_gradient(t).0
    }

    /// The envelope's half-height √(a² + b²)·e^(−σ·τ) about the offset.
    pub fn envelope(&self, t: f64) -> f64 {
        self.a.hypot(self.b) * (-self.decay_rate * (t - self.t0)).exp()
    }

    /// x(t) and ∂x/∂(σ, ωd, a, b, x̄).
    pub fn value_and_gradient(&self, t: f64) -> (f64, [f64; PARAMETERS]) {
        let tau = t - self.t0;
        let decay = (-self.decay_rate * tau).exp();
        let (sin, cos) = (self.omega_d * tau).sin_cos();
        let wave = self.a * cos + self.b * sin;
        let slope = self.b * cos - self.a * sin;
        let gradient = [
            -tau * decay * wave,
            tau * decay * slope,
            decay * cos,
            decay * sin,
            1.0,
        ];
        (decay * wave + self.offset, gradient)
    }

    /// The model with σ and ωd as given and a, b, x̄ solved exactly by
    /// linear least squares over the samples: a start for [`fit`].
    pub fn linear_start(
        time: &[f64],
        x: &[f64],
        t0: f64,
        decay_rate: f64,
        omega_d: f64,
    ) -> DampedSine {
        let model = DampedSine {
            t0,
            decay_rate,
            omega_d,
            a: 0.0,
            b: 0.0,
            offset: 0.0,
        };
        let mut normal = SMatrix::<f64, 3, 3>::zeros();
        let mut right = nalgebra::Vector3::zeros();
        for (&t, &value) in time.iter().zip(x) {
            let g = model.value_and_gradient(t).1;
            let basis = nalgebra::Vector3::new(g[2], g[3], g[4]);
            normal += basis * basis.transpose();
            right += basis * value;
        }
        let solution = normal.lu().solve(&right).unwrap_or_default();
        DampedSine {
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
    pub model: DampedSine,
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

    fn model_in(&self, model: &DampedSine) -> DampedSine {
        DampedSine {
            a: model.a * self.scale,
            b: model.b * self.scale,
            offset: (model.offset - self.center) * self.scale,
            ..*model
        }
    }

    fn model_out(&self, model: &DampedSine) -> DampedSine {
        DampedSine {
            a: model.a / self.scale,
            b: model.b / self.scale,
            offset: model.offset / self.scale + self.center,
            ..*model
        }
    }
}

/// Plain arrays in the loop over the samples: it is the whole cost of a fit.
fn pass(model: &DampedSine, time: &[f64], x: &[f64], scaling: Scaling) -> Pass {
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
    pub model: DampedSine,
    pub residual_rms: f64,
}

/// The fit of every k-th sample (at most about [`THINNED_SAMPLES`] of
/// them; all of a shorter record): the model to polish on the whole record,
/// at a fraction of its cost.
pub fn thinned(
    time: &[f64],
    x: &[f64],
    start: DampedSine,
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
pub fn fit(time: &[f64], x: &[f64], start: DampedSine) -> Result<Fit, FitError> {
    fit_scaled(time, x, start, Scaling::of(x))
}

/// Fits the samples (t, x) as [`fit`] does, seeing x through `scaling`;
/// the model and its covariance come back in the units of x.
pub fn fit_scaled(
    time: &[f64],
    x: &[f64],
    start: DampedSine,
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
    let mut model = scaling.model_out(&model);
    // (−ωd, −b) is the same curve as (ωd, b): report ωd > 0, and turn the
    // covariances of both with the rest.
    if model.omega_d < 0.0 {
        model.omega_d = -model.omega_d;
        model.b = -model.b;
        flip_signs(&mut covariance, &[OMEGA, 3]);
    }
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

/// The covariance of the parameters with those at `indices` negated.
fn flip_signs(covariance: &mut Matrix5<f64>, indices: &[usize]) {
    for &i in indices {
        for j in 0..PARAMETERS {
            covariance[(i, j)] = -covariance[(i, j)];
            covariance[(j, i)] = -covariance[(j, i)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MODEL: DampedSine = DampedSine {
        t0: 0.5,
        decay_rate: 0.8,
        omega_d: 9.0,
        a: 0.7,
        b: -0.4,
        offset: 0.05,
    };

    #[test]
    fn the_gradient_matches_finite_differences() {
        let p = MODEL.parameters();
        for t in [0.5, 0.9, 1.7, 3.2] {
            let (_, gradient) = MODEL.value_and_gradient(t);
            for k in 0..PARAMETERS {
                let h = 1e-6 * p[k].abs().max(1.0);
                let mut up = p;
                up[k] += h;
                let mut down = p;
                down[k] -= h;
                let difference = (MODEL.with_parameters(&up).value(t)
                    - MODEL.with_parameters(&down).value(t))
                    / (2.0 * h);
                assert!(
                    (gradient[k] - difference).abs() < 1e-7,
                    "t = {t}, parameter {k}: {} vs {difference}",
                    gradient[k]
                );
            }
        }
    }

    /// Samples of MODEL from t0 over `periods`, 50 a period, plus `noise(i)`.
    fn samples(periods: f64, noise: impl Fn(usize) -> f64) -> (Vec<f64>, Vec<f64>) {
        let n = (periods * 50.0) as usize;
        let dt = 2.0 * std::f64::consts::PI / MODEL.omega_d / 50.0;
        let time: Vec<f64> = (0..n).map(|i| MODEL.t0 + i as f64 * dt).collect();
        let x = time
            .iter()
            .enumerate()
            .map(|(i, &t)| MODEL.value(t) + noise(i))
            .collect();
        (time, x)
    }

    #[test]
    fn an_exact_record_is_recovered_from_a_rough_start() {
        let (time, x) = samples(6.0, |_| 0.0);
        let start = DampedSine::linear_start(&time, &x, MODEL.t0, 0.5, 8.6);
        let fit = fit(&time, &x, start).unwrap();
        let (got, want) = (fit.model.parameters(), MODEL.parameters());
        assert!((got - want).abs().max() < 1e-9, "{got} vs {want}");
        assert!(fit.residual_rms < 1e-10);
    }

    #[test]
    fn the_linear_start_is_exact_for_the_true_rates() {
        let (time, x) = samples(3.0, |_| 0.0);
        let start = DampedSine::linear_start(&time, &x, MODEL.t0, MODEL.decay_rate, MODEL.omega_d);
        assert!((start.parameters() - MODEL.parameters()).abs().max() < 1e-12);
    }

    #[test]
    fn the_covariance_scales_with_the_noise() {
        // A deterministic ±h square pattern: RMS h, nearly orthogonal to the model.
        let (time, x) = samples(6.0, |i| if i % 2 == 0 { 1e-3 } else { -1e-3 });
        let small = fit(&time, &x, MODEL).unwrap();
        let (time, x) = samples(6.0, |i| if i % 2 == 0 { 2e-3 } else { -2e-3 });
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
        let (time, x) = samples(0.1, |_| 0.0);
        assert_eq!(fit(&time, &x, MODEL), Err(FitError::Degenerate));
    }

    #[test]
    fn a_negative_frequency_comes_back_positive() {
        let (time, x) = samples(4.0, |_| 0.0);
        let mirrored = DampedSine {
            omega_d: -MODEL.omega_d * 0.98,
            b: -MODEL.b,
            ..MODEL
        };
        let fit = fit(&time, &x, mirrored).unwrap();
        assert!((fit.model.omega_d - MODEL.omega_d).abs() < 1e-9);
        assert!((fit.model.b - MODEL.b).abs() < 1e-9);
        assert!(fit.covariance[(OMEGA, OMEGA)] >= 0.0);
    }
}
