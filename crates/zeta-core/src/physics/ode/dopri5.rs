//! The Dormand–Prince 5(4) method (DOPRI5) with step-size control and dense
//! output, after E. Hairer, S. P. Nørsett and G. Wanner, *Solving Ordinary
//! Differential Equations I*, 2nd ed., §II.4–II.6 and their code DOPRI5.
//!
//! One step from (t, y) with size h evaluates seven stages (the last one is
//! the first of the next step), advances with the 5th-order formula, and
//! estimates its local error from the embedded 4th-order one. A PI
//! controller accepts the step when the scaled error norm err (see
//! [`Tolerances`]) is at most 1 and picks the next step,
//! h_new = h·0.9·err^(−0.17)·err_old^0.04, within [h/5, 10·h]. Between the ends of an accepted step the solution is a 4th-order
//! polynomial in θ = (t − t_old)/h (Hairer's continuous extension), so output
//! at any number of times costs no extra evaluations of f.

use super::butcher_tableau::*;
use super::controller::{PiController, Verdict};
use super::{OdeError, OdeSystem, Tolerances, sample_time};

/// How many step attempts (accepted and rejected) one integration may take
/// unless [`Dopri5::with_max_steps`] says otherwise.
pub const DEFAULT_MAX_STEPS: usize = 1_000_000;

/// The radius of DOPRI5's stability region in the left half-plane: a step h
/// is stable for a root λ with Re λ ≤ 0 only if |h·λ| ≤ 3.4 (the region
/// |R(z)| ≤ 1, R(z) = Σ z^j/j! to j = 5 plus z⁶/600, reaches 3.31 on the
/// negative real axis and 3.40 at most in any direction).
pub const STABILITY_RADIUS: f64 = 3.4;

/// The fewest steps DOPRI5 can take over `span` while staying stable for a
/// root of modulus `rate`: span·rate/[`STABILITY_RADIUS`], a lower bound on
/// the work whatever the tolerances.
pub fn fewest_stable_steps(rate: f64, span: f64) -> f64 {
    // The longest stable step first: span·rate alone overflows at 1e308 s.
    span / (STABILITY_RADIUS / rate)
}

/// The DOPRI5 integrator for one system at given tolerances.
///
/// It integrates y′ = f(t, y) forward in time. [`Dopri5::integrate`] returns
/// y(t1); [`Dopri5::samples`] streams y at N evenly spaced times.
///
/// ```
/// use zeta_core::physics::ode::{Dopri5, Tolerances};
///
/// // The harmonic oscillator ẍ = −x as y = (x, ẋ): x(t) = cos t.
/// let oscillator = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
///     dy[0] = y[1];
///     dy[1] = -y[0];
/// };
/// let solver = Dopri5::new(oscillator, Tolerances::default());
///
/// let end = solver.integrate([1.0, 0.0], 0.0, std::f64::consts::PI)?;
/// assert!((end[0] + 1.0).abs() < 1e-9);
///
/// for sample in solver.samples([1.0, 0.0], 10.0, 1001)? {
///     let (t, [x, _v]) = sample?;
///     assert!((x - t.cos()).abs() < 1e-8);
/// }
/// # Ok::<(), zeta_core::physics::ode::OdeError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Dopri5<S> {
    system: S,
    tolerances: Tolerances,
    max_steps: usize,
}

impl<S> Dopri5<S> {
    /// An integrator for `system`; the tolerances are checked when it runs.
    pub fn new(system: S, tolerances: Tolerances) -> Self {
        Dopri5 {
            system,
            tolerances,
            max_steps: DEFAULT_MAX_STEPS,
        }
    }

    /// The same integrator, giving up after `max_steps` step attempts per run.
    pub fn with_max_steps(self, max_steps: usize) -> Self {
        Dopri5 { max_steps, ..self }
    }

    /// The step attempts one run may take.
    pub fn max_steps(&self) -> usize {
        self.max_steps
    }

    /// The system, e.g. to evaluate f(t, y) at a sample (an acceleration).
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The tolerances the steps are held to.
    pub fn tolerances(&self) -> Tolerances {
        self.tolerances
    }

    /// y(t1) for y(t0) = y0, with t0 ≤ t1 (t1 = t0 returns y0).
    pub fn integrate<const N: usize>(
        &self,
        y0: [f64; N],
        t0: f64,
        t1: f64,
    ) -> Result<[f64; N], OdeError>
    where
        S: OdeSystem<N>,
    {
        let mut stepper = Stepper::new(self, t0, y0, t1)?;
        while stepper.t < t1 {
            stepper.advance()?;
        }
        Ok(stepper.y)
    }

    /// The solution with y(0) = y0 at the `samples` times tᵢ = i·T/(N − 1),
    /// i = 0 … N − 1, T = `t_end` (see [`sample_time`]), as a stream.
    ///
    /// The steps are chosen by the error control alone; samples between the
    /// ends of a step come from the dense output, so memory and the number of
    /// evaluations of f do not grow with N. The steps are those of
    /// [`Dopri5::integrate`] over [0, T]: the last sample equals
    /// `integrate(y0, 0.0, t_end)` exactly. After an error the stream ends.
    ///
    /// Fails at once when N < 2, T is not finite and positive, the tolerances
    /// are invalid or y0 or f(0, y0) is not finite.
    pub fn samples<const N: usize>(
        &self,
        y0: [f64; N],
        t_end: f64,
        samples: usize,
    ) -> Result<Samples<'_, S, N>, OdeError>
    where
        S: OdeSystem<N>,
    {
        if samples < 2 {
            return Err(OdeError::TooFewSamples { samples });
        }
        if !(t_end.is_finite() && t_end > 0.0) {
            return Err(OdeError::InvalidEndTime { t_end });
        }
        let stepper = Stepper::new(self, 0.0, y0, t_end)?;
        Ok(Samples {
            stepper,
            samples,
            next_index: 0,
            failed: false,
        })
    }
}

/// The stream of (tᵢ, y(tᵢ)) made by [`Dopri5::samples`].
#[derive(Debug)]
pub struct Samples<'a, S, const N: usize> {
    stepper: Stepper<'a, S, N>,
    samples: usize,
    next_index: usize,
    failed: bool,
}

impl<S: OdeSystem<N>, const N: usize> Iterator for Samples<'_, S, N> {
    type Item = Result<(f64, [f64; N]), OdeError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.failed || self.next_index >= self.samples {
            return None;
        }
        let t = sample_time(self.next_index, self.samples, self.stepper.t_end);
        while self.stepper.t < t {
            if let Err(error) = self.stepper.advance() {
                self.failed = true;
                return Some(Err(error));
            }
        }
        self.next_index += 1;
        Some(Ok((t, self.stepper.state_at(t))))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = if self.failed {
            0
        } else {
            self.samples - self.next_index
        };
        (left.min(1), Some(left))
    }
}

impl<S: OdeSystem<N>, const N: usize> std::iter::FusedIterator for Samples<'_, S, N> {}

/// One integration in progress: the last accepted point, f there, the next
/// step size and the dense output of the last accepted step.
#[derive(Debug)]
struct Stepper<'a, S, const N: usize> {
    system: &'a S,
    tolerances: Tolerances,
    max_steps: usize,
    attempts: usize,
    t_end: f64,
    t: f64,
    y: [f64; N],
    /// f(t, y), the first stage of the next step.
    dy: [f64; N],
    h: f64,
    controller: PiController,
    dense: DenseOutput<N>,
}

impl<'a, S: OdeSystem<N>, const N: usize> Stepper<'a, S, N> {
    fn new(solver: &'a Dopri5<S>, t0: f64, y0: [f64; N], t_end: f64) -> Result<Self, OdeError> {
        let tolerances = solver.tolerances;
        tolerances.validate()?;
        if !(t0.is_finite() && t_end.is_finite() && t_end >= t0) {
            return Err(OdeError::InvalidInterval { t0, t1: t_end });
        }
        if let Some((index, &value)) = y0.iter().enumerate().find(|(_, value)| !value.is_finite()) {
            return Err(OdeError::NonFiniteInitialState { index, value });
        }
        let system = &solver.system;
        let mut dy = [0.0; N];
        system.derivatives(t0, &y0, &mut dy);
        if !all_finite(&dy) {
            return Err(OdeError::NonFinite { t: t0 });
        }
        let h = if t_end > t0 {
            initial_step(system, tolerances, t0, &y0, &dy, t_end - t0)
        } else {
            0.0
        };
        Ok(Stepper {
            system,
            tolerances,
            max_steps: solver.max_steps,
            attempts: 0,
            t_end,
            t: t0,
            y: y0,
            dy,
            h,
            controller: PiController::new(),
            dense: DenseOutput::constant(t0, y0),
        })
    }

    /// y at `t`, which lies in the last accepted step: the step's end exactly
    /// when `t` is that end, the dense output otherwise.
    fn state_at(&self, t: f64) -> [f64; N] {
        if t == self.t {
            self.y
        } else {
            self.dense.evaluate(t)
        }
    }

    /// Takes one accepted step (after as many rejected ones as it needs).
    fn advance(&mut self) -> Result<(), OdeError> {
        let h_max = self.t_end - self.t;
        let mut last_failure_non_finite = false;
        loop {
            if self.attempts >= self.max_steps {
                return Err(OdeError::MaxSteps {
                    t: self.t,
                    max_steps: self.max_steps,
                });
            }
            if self.h.is_nan() || self.h <= 10.0 * f64::EPSILON * self.t.abs() {
                return Err(if last_failure_non_finite {
                    OdeError::NonFinite { t: self.t }
                } else {
                    OdeError::StepSizeTooSmall {
                        t: self.t,
                        h: self.h,
                    }
                });
            }
            self.attempts += 1;
            // Stretch a step that would end just short of t_end onto it.
            let last = self.t + 1.01 * self.h >= self.t_end;
            let h = if last { h_max } else { self.h };
            let Some(trial) = self.try_step(h) else {
                self.h = self.controller.reject_non_finite(h);
                last_failure_non_finite = true;
                continue;
            };
            last_failure_non_finite = false;
            match self.controller.judge(h, trial.error_norm) {
                Verdict::Accept { h_next } => {
                    let t_new = if last { self.t_end } else { self.t + h };
                    self.dense = DenseOutput::new(self.t, h, &self.y, &trial);
                    self.t = t_new;
                    self.y = trial.y;
                    self.dy = trial.k[6];
                    self.h = h_next;
                    return Ok(());
                }
                Verdict::Reject { h_next } => self.h = h_next,
            }
        }
    }

    /// The step of size `h` from the current point, or `None` when some
    /// stage is not finite.
    fn try_step(&self, h: f64) -> Option<Trial<N>> {
        let (t, y, f) = (self.t, &self.y, self.system);
        let mut k = [[0.0; N]; 7];
        k[0] = self.dy;
        f.derivatives(t + C2 * h, &combine(y, h, &[(A21, &k[0])]), &mut k[1]);
        f.derivatives(
            t + C3 * h,
            &combine(y, h, &[(A31, &k[0]), (A32, &k[1])]),
            &mut k[2],
        );
        let y4 = combine(y, h, &[(A41, &k[0]), (A42, &k[1]), (A43, &k[2])]);
        f.derivatives(t + C4 * h, &y4, &mut k[3]);
        let y5 = combine(
            y,
            h,
            &[(A51, &k[0]), (A52, &k[1]), (A53, &k[2]), (A54, &k[3])],
        );
        f.derivatives(t + C5 * h, &y5, &mut k[4]);
        let y6 = combine(
            y,
            h,
            &[
                (A61, &k[0]),
                (A62, &k[1]),
                (A63, &k[2]),
                (A64, &k[3]),
                (A65, &k[4]),
            ],
        );
        f.derivatives(t + h, &y6, &mut k[5]);
        let y_new = combine(
            y,
            h,
            &[
                (B1, &k[0]),
                (B3, &k[2]),
                (B4, &k[3]),
                (B5, &k[4]),
                (B6, &k[5]),
            ],
        );
        f.derivatives(t + h, &y_new, &mut k[6]);
        if !(all_finite(&y_new) && k.iter().all(all_finite)) {
            return None;
        }
        let error = combine(
            &[0.0; N],
            h,
            &[
                (E1, &k[0]),
                (E3, &k[2]),
                (E4, &k[3]),
                (E5, &k[4]),
                (E6, &k[5]),
                (E7, &k[6]),
            ],
        );
        let error_norm = self.error_norm(&error, &y_new);
        Some(Trial {
            y: y_new,
            k,
            error_norm,
        })
    }

    /// √(Σᵢ (eᵢ / sᵢ)² / N), sᵢ = atol + rtol·max(|yᵢ|, |y_newᵢ|).
    fn error_norm(&self, error: &[f64; N], y_new: &[f64; N]) -> f64 {
        let Tolerances { rtol, atol } = self.tolerances;
        let sum: f64 = (0..N)
            .map(|i| {
                let scale = atol + rtol * self.y[i].abs().max(y_new[i].abs());
                (error[i] / scale).powi(2)
            })
            .sum();
        (sum / N.max(1) as f64).sqrt()
    }
}

/// A computed step: the new state, all seven stages and the error norm.
struct Trial<const N: usize> {
    y: [f64; N],
    k: [[f64; N]; 7],
    error_norm: f64,
}

/// Hairer's continuous extension of one step from (t_old, y) to
/// (t_old + h, y_new), with θ = (t − t_old)/h:
/// y(t) ≈ r₁ + θ(r₂ + (1−θ)(r₃ + θ(r₄ + (1−θ) r₅))),
/// r₁ = y, r₂ = y_new − y, r₃ = h·k₁ − r₂, r₄ = r₂ − h·k₇ − r₃, r₅ = h·Σ dᵢkᵢ.
/// It matches y, y_new, and the slopes k₁, k₇ at both ends.
#[derive(Debug, Clone, Copy)]
struct DenseOutput<const N: usize> {
    t_old: f64,
    h: f64,
    r: [[f64; N]; 5],
}

impl<const N: usize> DenseOutput<N> {
    fn new(t_old: f64, h: f64, y: &[f64; N], step: &Trial<N>) -> Self {
        let k = &step.k;
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let dy = step.y[i] - y[i];
            let bulge = h * k[0][i] - dy;
            r[0][i] = y[i];
            r[1][i] = dy;
            r[2][i] = bulge;
            r[3][i] = dy - h * k[6][i] - bulge;
        }
        r[4] = combine(
            &[0.0; N],
            h,
            &[
                (D1, &k[0]),
                (D3, &k[2]),
                (D4, &k[3]),
                (D5, &k[4]),
                (D6, &k[5]),
                (D7, &k[6]),
            ],
        );
        DenseOutput { t_old, h, r }
    }

    /// The solution before any step: the constant y at t.
    fn constant(t: f64, y: [f64; N]) -> Self {
        let mut r = [[0.0; N]; 5];
        r[0] = y;
        DenseOutput {
            t_old: t,
            h: 1.0,
            r,
        }
    }

    fn evaluate(&self, t: f64) -> [f64; N] {
        let theta = (t - self.t_old) / self.h;
        let theta1 = 1.0 - theta;
        let r = &self.r;
        std::array::from_fn(|i| {
            r[0][i] + theta * (r[1][i] + theta1 * (r[2][i] + theta * (r[3][i] + theta1 * r[4][i])))
        })
    }
}

/// y + h·Σⱼ aⱼ·kⱼ.
fn combine<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    std::array::from_fn(|i| y[i] + h * terms.iter().map(|(a, k)| a * k[i]).sum::<f64>())
}

fn all_finite<const N: usize>(values: &[f64; N]) -> bool {
    values.iter().all(|value| value.is_finite())
}

/// A first step size for y(t0) = y0, f0 = f(t0, y0), no longer than `h_max`:
/// Hairer, Nørsett & Wanner's algorithm (§II.4, "Starting step size"). It
/// makes the explicit Euler step's error, estimated from a second derivative,
/// about 0.01 in the tolerance's units.
fn initial_step<S: OdeSystem<N>, const N: usize>(
    system: &S,
    tolerances: Tolerances,
    t0: f64,
    y0: &[f64; N],
    f0: &[f64; N],
    h_max: f64,
) -> f64 {
    let Tolerances { rtol, atol } = tolerances;
    let scale: [f64; N] = std::array::from_fn(|i| atol + rtol * y0[i].abs());
    let scaled_norm = |v: &[f64; N]| {
        (0..N)
            .map(|i| (v[i] / scale[i]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let (norm_f0, norm_y0) = (scaled_norm(f0), scaled_norm(y0));
    let h_euler = if norm_f0 <= 1e-5 || norm_y0 <= 1e-5 {
        1e-6
    } else {
        0.01 * norm_y0 / norm_f0
    };
    let h_euler = h_euler.min(h_max);

    let mut f1 = [0.0; N];
    system.derivatives(t0 + h_euler, &combine(y0, h_euler, &[(1.0, f0)]), &mut f1);
    let change: [f64; N] = std::array::from_fn(|i| f1[i] - f0[i]);
    let second_derivative = scaled_norm(&change) / h_euler;
    let largest = second_derivative.max(norm_f0);
    let h_order = if largest <= 1e-15 {
        (h_euler * 1e-3).max(1e-6)
    } else {
        (0.01 / largest).powf(0.2)
    };

    let h = (100.0 * h_euler).min(h_order).min(h_max);
    // A non-finite f at the trial point leaves the first guess.
    if h > 0.0 { h } else { h_euler }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;
    use std::f64::consts::PI;

    fn tolerances(rtol: f64, atol: f64) -> Tolerances {
        Tolerances { rtol, atol }
    }

    fn decay(_t: f64, y: &[f64; 1], dy: &mut [f64; 1]) {
        dy[0] = -y[0];
    }

    /// ẍ = −ω²x as y = (x, ẋ).
    struct Harmonic {
        omega: f64,
    }

    impl OdeSystem<2> for Harmonic {
        fn derivatives(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
            dy[0] = y[1];
            dy[1] = -self.omega * self.omega * y[0];
        }
    }

    /// m·ẍ + c·ẋ + k·x = 0 as y = (x, ẋ).
    struct Damped {
        m: f64,
        c: f64,
        k: f64,
    }

    impl OdeSystem<2> for Damped {
        fn derivatives(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
            dy[0] = y[1];
            dy[1] = -(self.c * y[1] + self.k * y[0]) / self.m;
        }
    }

    const REFERENCE: Damped = Damped {
        m: 0.1,
        c: 0.5,
        k: 40.0,
    };
    const REFERENCE_Y0: [f64; 2] = [0.1, 10.0];

    /// The underdamped closed form x = e^(−σt)(x0 cos ωd t + (v0 + σ x0)/ωd sin ωd t),
    /// σ = c/2m, ωd = √(k/m − σ²).
    fn reference_x(t: f64) -> f64 {
        let Damped { m, c, k } = REFERENCE;
        let [x0, v0] = REFERENCE_Y0;
        let sigma = c / (2.0 * m);
        let omega_d = (k / m - sigma * sigma).sqrt();
        (-sigma * t).exp()
            * (x0 * (omega_d * t).cos() + (v0 + sigma * x0) / omega_d * (omega_d * t).sin())
    }

    fn collect<S: OdeSystem<N>, const N: usize>(
        solver: &Dopri5<S>,
        y0: [f64; N],
        t_end: f64,
        samples: usize,
    ) -> Vec<(f64, [f64; N])> {
        let stream = solver.samples(y0, t_end, samples).unwrap();
        stream.collect::<Result<_, _>>().unwrap()
    }

    /// Counts evaluations of the system it wraps.
    struct Counting<S> {
        inner: S,
        evaluations: Cell<usize>,
    }

    impl<S: OdeSystem<N>, const N: usize> OdeSystem<N> for Counting<S> {
        fn derivatives(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
            self.evaluations.set(self.evaluations.get() + 1);
            self.inner.derivatives(t, y, dy);
        }
    }

    fn counting<S>(inner: S) -> Counting<S> {
        Counting {
            inner,
            evaluations: Cell::new(0),
        }
    }

    #[test]
    fn exponential_decay_to_1e_10_relative() {
        // An atol far below y keeps the control relative down to y(20) ≈ 2e-9.
        let solver = Dopri5::new(decay, tolerances(1e-12, 1e-30));
        for t1 in [0.5, 1.0, 5.0, 20.0] {
            let [y] = solver.integrate([1.0], 0.0, t1).unwrap();
            let exact = (-t1).exp();
            assert!(
                ((y - exact) / exact).abs() <= 1e-10,
                "t = {t1}: {y} vs {exact}"
            );
        }
    }

    #[test]
    fn integrates_from_a_nonzero_start() {
        let solver = Dopri5::new(decay, tolerances(1e-12, 1e-14));
        let [y] = solver.integrate([2.0], 3.0, 4.0).unwrap();
        assert!((y - 2.0 * (-1.0_f64).exp()).abs() <= 1e-11);
    }

    #[test]
    fn an_empty_interval_returns_the_initial_state() {
        let solver = Dopri5::new(decay, Tolerances::default());
        assert_eq!(solver.integrate([0.3], 2.0, 2.0), Ok([0.3]));
    }

    #[test]
    fn harmonic_oscillator_over_ten_periods() {
        let omega = 3.0;
        let solver = Dopri5::new(Harmonic { omega }, tolerances(1e-10, 1e-12));
        let t_end = 10.0 * 2.0 * PI / omega;
        let energy = |[x, v]: [f64; 2]| 0.5 * v * v + 0.5 * omega * omega * x * x;
        let initial_energy = energy([1.0, 0.0]);
        let samples = collect(&solver, [1.0, 0.0], t_end, 2001);
        for &(t, y) in &samples {
            let [x, v] = y;
            assert!((x - (omega * t).cos()).abs() <= 1e-8, "x at t = {t}");
            assert!(
                (v + omega * (omega * t).sin()).abs() <= 1e-8 * omega,
                "v at t = {t}"
            );
            // DOPRI5 is not symplectic: the energy drifts linearly, by about
            // 1.1e-9 over these ten periods.
            assert!(
                ((energy(y) - initial_energy) / initial_energy).abs() <= 2e-9,
                "energy at t = {t}"
            );
        }
    }

    #[test]
    fn damped_oscillator_matches_its_closed_form() {
        let solver = Dopri5::new(REFERENCE, tolerances(1e-10, 1e-12));
        let samples = collect(&solver, REFERENCE_Y0, 2.0, 4001);
        let max_x = samples
            .iter()
            .map(|(t, _)| reference_x(*t).abs())
            .fold(0.0, f64::max);
        let max_error = samples
            .iter()
            .map(|&(t, [x, _])| (x - reference_x(t)).abs())
            .fold(0.0, f64::max);
        assert!(
            max_error <= 1e-7 * max_x,
            "max error {max_error} against max |x| {max_x}"
        );
    }

    #[test]
    fn sample_times_are_exactly_i_t_over_n_minus_1() {
        let solver = Dopri5::new(REFERENCE, Tolerances::default());
        let (t_end, n) = (0.7, 8);
        let samples = collect(&solver, REFERENCE_Y0, t_end, n);
        assert_eq!(samples.len(), n);
        for (i, (t, _)) in samples.iter().enumerate() {
            assert_eq!(*t, i as f64 * t_end / (n - 1) as f64);
        }
        assert_eq!(samples[0], (0.0, REFERENCE_Y0));
        assert_eq!(samples[n - 1].0, t_end);
    }

    #[test]
    fn the_last_sample_equals_integrating_to_t_end() {
        let solver = Dopri5::new(REFERENCE, Tolerances::default());
        for (t_end, n) in [(1.0, 2), (2.5, 17), (0.3, 1000)] {
            let last = collect(&solver, REFERENCE_Y0, t_end, n).pop().unwrap();
            assert_eq!(
                last,
                (t_end, solver.integrate(REFERENCE_Y0, 0.0, t_end).unwrap())
            );
        }
    }

    #[test]
    fn dense_output_agrees_with_stepping_to_each_sample() {
        let solver = Dopri5::new(REFERENCE, tolerances(1e-10, 1e-12));
        for (t, [x, v]) in collect(&solver, REFERENCE_Y0, 1.0, 101) {
            let [x_stepped, v_stepped] = solver.integrate(REFERENCE_Y0, 0.0, t).unwrap();
            // Within ten times rtol of the sizes of x (≤ 0.5 m) and v (≤ 10 m/s).
            assert!((x - x_stepped).abs() <= 10.0 * 1e-10 * 0.5, "x at t = {t}");
            assert!((v - v_stepped).abs() <= 10.0 * 1e-10 * 10.0, "v at t = {t}");
        }
    }

    #[test]
    fn a_million_samples_cost_no_more_evaluations_than_integrating() {
        let stepping = Dopri5::new(counting(REFERENCE), Tolerances::default());
        stepping.integrate(REFERENCE_Y0, 0.0, 1.0).unwrap();
        let sampling = Dopri5::new(counting(REFERENCE), Tolerances::default());
        let mut stream = sampling.samples(REFERENCE_Y0, 1.0, 1_000_000).unwrap();
        assert_eq!(stream.size_hint(), (1, Some(1_000_000)));
        assert_eq!(stream.by_ref().filter(Result::is_ok).count(), 1_000_000);
        assert_eq!(stream.next(), None);
        let evaluations = stepping.system().evaluations.get();
        assert_eq!(sampling.system().evaluations.get(), evaluations);
        assert!(evaluations < 10_000, "{evaluations} evaluations");
    }

    #[test]
    fn the_error_falls_with_the_tolerance_at_about_fifth_order() {
        let run = |rtol: f64| {
            let solver = Dopri5::new(counting(REFERENCE), tolerances(rtol, rtol * 1e-2));
            let [x, _] = solver.integrate(REFERENCE_Y0, 0.0, 2.0).unwrap();
            (
                (x - reference_x(2.0)).abs(),
                solver.system().evaluations.get() as f64,
            )
        };
        let results: Vec<_> = [1e-5, 1e-7, 1e-9, 1e-11].into_iter().map(run).collect();
        for pair in results.windows(2) {
            let [(coarse_error, coarse_cost), (fine_error, fine_cost)] = [pair[0], pair[1]];
            assert!(
                fine_error < coarse_error / 10.0,
                "{fine_error} vs {coarse_error}"
            );
            // error ∝ h⁵ ∝ cost^(−5)
            let order = (coarse_error / fine_error).ln() / (fine_cost / coarse_cost).ln();
            assert!((4.0..=6.5).contains(&order), "observed order {order}");
        }
    }

    #[test]
    fn a_system_that_turns_nan_is_an_error_not_a_panic() {
        // √(0.5 − t) is NaN for t > 0.5.
        let solver = Dopri5::new(
            |t: f64, _: &[f64; 1], dy: &mut [f64; 1]| dy[0] = (0.5 - t).sqrt(),
            Tolerances::default(),
        );
        match solver.integrate([0.0], 0.0, 1.0) {
            Err(OdeError::NonFinite { t }) => assert!((0.4..=0.5).contains(&t), "t = {t}"),
            other => panic!("expected NonFinite, got {other:?}"),
        }
        let results: Vec<_> = solver.samples([0.0], 1.0, 11).unwrap().collect();
        // Samples up to t = 0.4; reaching t = 0.5 needs steps past it.
        assert!(results[..5].iter().all(Result::is_ok), "{results:?}");
        assert!(
            matches!(results[5], Err(OdeError::NonFinite { .. })),
            "{results:?}"
        );
        assert_eq!(results.len(), 6, "the stream ends after the error");
    }

    #[test]
    fn nan_at_the_start_or_in_the_initial_state_is_reported() {
        let nan = |_: f64, _: &[f64; 1], dy: &mut [f64; 1]| dy[0] = f64::NAN;
        let solver = Dopri5::new(nan, Tolerances::default());
        assert_eq!(
            solver.integrate([1.0], 0.0, 1.0).unwrap_err(),
            OdeError::NonFinite { t: 0.0 }
        );
        let solver = Dopri5::new(REFERENCE, Tolerances::default());
        let error = solver
            .integrate([0.1, f64::INFINITY], 0.0, 1.0)
            .unwrap_err();
        assert_eq!(
            error,
            OdeError::NonFiniteInitialState {
                index: 1,
                value: f64::INFINITY
            }
        );
    }

    #[test]
    fn a_blow_up_stops_with_step_size_too_small() {
        // y′ = y², y(0) = 1: y = 1/(1 − t), singular at t = 1.
        let solver = Dopri5::new(
            |_: f64, y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = y[0] * y[0],
            Tolerances::default(),
        );
        match solver.integrate([1.0], 0.0, 2.0) {
            Err(OdeError::StepSizeTooSmall { t, h }) => {
                assert!((t - 1.0).abs() < 1e-6 && h > 0.0, "t = {t}, h = {h}")
            }
            other => panic!("expected StepSizeTooSmall, got {other:?}"),
        }
    }

    #[test]
    fn too_many_steps_is_an_error() {
        let solver = Dopri5::new(REFERENCE, Tolerances::default()).with_max_steps(5);
        match solver.integrate(REFERENCE_Y0, 0.0, 10.0) {
            Err(OdeError::MaxSteps { t, max_steps: 5 }) => assert!(t > 0.0 && t < 10.0),
            other => panic!("expected MaxSteps, got {other:?}"),
        }
    }

    #[test]
    fn bad_sampling_requests_are_rejected() {
        let solver = Dopri5::new(REFERENCE, Tolerances::default());
        let error = |t_end, n| solver.samples(REFERENCE_Y0, t_end, n).err();
        assert_eq!(error(1.0, 1), Some(OdeError::TooFewSamples { samples: 1 }));
        assert_eq!(error(1.0, 0), Some(OdeError::TooFewSamples { samples: 0 }));
        assert_eq!(
            error(0.0, 10),
            Some(OdeError::InvalidEndTime { t_end: 0.0 })
        );
        assert_eq!(
            error(-1.0, 10),
            Some(OdeError::InvalidEndTime { t_end: -1.0 })
        );
        assert_eq!(
            error(f64::INFINITY, 10),
            Some(OdeError::InvalidEndTime {
                t_end: f64::INFINITY
            })
        );
        assert!(matches!(
            error(f64::NAN, 10),
            Some(OdeError::InvalidEndTime { .. })
        ));
    }

    #[test]
    fn bad_intervals_and_tolerances_are_rejected() {
        let solver = Dopri5::new(REFERENCE, Tolerances::default());
        assert_eq!(
            solver.integrate(REFERENCE_Y0, 1.0, 0.0),
            Err(OdeError::InvalidInterval { t0: 1.0, t1: 0.0 })
        );
        assert!(matches!(
            solver.integrate(REFERENCE_Y0, 0.0, f64::NAN),
            Err(OdeError::InvalidInterval { .. })
        ));
        let loose = Dopri5::new(REFERENCE, tolerances(1e-6, 0.0));
        assert_eq!(
            loose.samples(REFERENCE_Y0, 1.0, 10).err(),
            Some(OdeError::InvalidTolerances {
                rtol: 1e-6,
                atol: 0.0
            })
        );
    }

    proptest::proptest! {
        #[test]
        fn any_sampling_request_gives_exact_times_and_ends_at_t_end(
            t_end in 1e-3_f64..50.0,
            n in 2_usize..300,
        ) {
            let solver = Dopri5::new(REFERENCE, tolerances(1e-6, 1e-9));
            let samples = collect(&solver, REFERENCE_Y0, t_end, n);
            proptest::prop_assert_eq!(samples.len(), n);
            for (i, (t, _)) in samples.iter().enumerate().take(n - 1) {
                proptest::prop_assert_eq!(*t, i as f64 * t_end / (n - 1) as f64);
            }
            proptest::prop_assert_eq!(samples[n - 1].0, t_end);
        }
    }
}
