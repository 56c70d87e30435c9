//! The figures a student asks about: damped period, logarithmic decrement,
//! quality factor, time constants, peak, overshoot and 2 % settling time.
//!
//! Peak, overshoot and settling time are read off the response itself, from
//! the exact times at which x or v vanish (no sampling), so they hold for any
//! initial conditions, not only for a release from rest.

use std::cell::Cell;
use std::f64::consts::{FRAC_PI_2, PI};

use super::derived::Derived;
use super::regime::Regime;
use super::response::{Kernel, Response};
use super::roots::{self, DEFAULT_MAX_ITERATIONS, Tolerance};

/// The band of the settling time: 2 % of the largest |x|.
pub const SETTLING_BAND: f64 = 0.02;

/// The time constants of the decay (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TimeConstants {
    /// c ≤ 0: nothing decays.
    None,
    /// Complex or double roots: the envelope decays as e^(−t/τ), τ = 1/(ζωn).
    Envelope { tau: f64 },
    /// Two real roots: τ1 = −1/λ1 (the fast mode), τ2 = −1/λ2 (the slow mode).
    TwoModes { fast: f64, slow: f64 },
}

/// An instant and the value of |x| there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    /// s
    pub time: f64,
    /// m
    pub value: f64,
}

/// How far the motion swings past equilibrium after it first crosses it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Overshoot {
    /// The first extremum after the first crossing (s, and |x| in m).
    pub extremum: Extremum,
    /// Its size as a fraction of the largest |x| before the crossing; for
    /// underdamped motion after a peak this is e^(−ζπ/√(1−ζ²)).
    pub fraction: f64,
}

/// The textbook estimates of the 2 % settling time, one for each kind of decay.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SettlingRule {
    /// ζ < 1: the envelope e^(−ζωn·t) falls to 2 % at ln 50/(ζωn) ≈ 4/(ζωn).
    Envelope,
    /// ζ = 1: released from rest, x0·(1 + ωn·t)·e^(−ωn·t) falls to 2 % at
    /// ωn·t = [`CRITICAL_SETTLING`] ≈ 5.83.
    CriticalFromRest,
    /// ζ > 1: the slow mode e^(λ2·t) falls to 2 % at ln 50/|λ2| ≈ 4/|λ2|
    /// (4/(ζωn) would be the fast mode's, far too short: 0.100 s against
    /// 0.775 s for the tutorial's ζ = 2).
    SlowMode,
}

/// u with (1 + u)·e^(−u) = 0.02: the critically damped release from rest
/// settles at ωn·t = u.
pub const CRITICAL_SETTLING: f64 = 5.833_921_701_917_391;

impl SettlingRule {
    /// The rule of `regime`, when its motion decays.
    pub fn of(regime: Regime) -> Option<SettlingRule> {
        match regime {
            Regime::Underdamped => Some(SettlingRule::Envelope),
            Regime::CriticallyDamped => Some(SettlingRule::CriticalFromRest),
            Regime::Overdamped => Some(SettlingRule::SlowMode),
            Regime::Undamped | Regime::Unstable => None,
        }
    }

    /// The formula as the lessons and reports write it.
    pub fn formula(self) -> &'static str {
        match self {
            SettlingRule::Envelope => "4/(ζωn)",
            SettlingRule::CriticalFromRest => "5.83/ωn",
            SettlingRule::SlowMode => "4/|λ2|",
        }
    }

    /// The formula in ASCII, for JSON.
    pub fn ascii(self) -> &'static str {
        match self {
            SettlingRule::Envelope => "4/(zeta*omega_n)",
            SettlingRule::CriticalFromRest => "5.83/omega_n",
            SettlingRule::SlowMode => "4/|lambda2|",
        }
    }

    /// The estimate (s) for the derived quantities `d`.
    fn estimate(self, d: &Derived) -> f64 {
        match self {
            SettlingRule::Envelope => 4.0 / d.decay_rate,
            SettlingRule::CriticalFromRest => CRITICAL_SETTLING / d.omega_n,
            SettlingRule::SlowMode => 4.0 / d.roots[1].re.abs(),
        }
    }
}

/// A rule of thumb for the settling time and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RuleOfThumb {
    pub rule: SettlingRule,
    /// s
    pub time: f64,
}

/// Every figure of merit of one free response; `None` where it does not exist.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Figures {
    /// Td = 2π/ωd (s), when the motion oscillates.
    pub damped_period: Option<f64>,
    /// δ = ln(x(t)/x(t + Td)) = ζωn·Td = 2πζ/√(1 − ζ²), when the motion oscillates.
    pub log_decrement: Option<f64>,
    /// Q = 1/(2ζ), for c > 0.
    pub quality_factor: Option<f64>,
    /// The decay's time constants.
    pub time_constants: TimeConstants,
    /// The largest |x| over t ≥ 0 and when it happens (None at rest or when
    /// the motion grows without bound).
    pub peak: Option<Extremum>,
    /// The swing past equilibrium (None when x never crosses 0, or c < 0).
    pub overshoot: Option<Overshoot>,
    /// The time after which |x| stays within 2 % of its peak (s), for c > 0.
    pub settling_time: Option<f64>,
    /// The textbook estimate of the 2 % settling time, for c > 0.
    pub settling_rule_of_thumb: Option<RuleOfThumb>,
    /// A time span that shows the character of the motion (s): see [`natural_span`].
    pub natural_span: f64,
    /// How many times x(t) was evaluated to find these figures: at most
    /// [`MAX_EVALUATIONS`] for any system, since every search is bounded by a
    /// count, never by a step that must make progress.
    pub evaluations: usize,
}

/// The most evaluations of x(t) one [`Figures::new`] makes: a few for the
/// peak and overshoot, one Brent search for the settling time and the
/// doublings that bracket it (the count of swings needs none).
pub const MAX_EVALUATIONS: usize = 16 + (DEFAULT_MAX_ITERATIONS + 2) + (MAX_DOUBLINGS + 1);

impl Figures {
    /// The figures of one response.
    pub fn new(response: &Response) -> Figures {
        let d = Derived::from_response(response);
        let sigma = d.decay_rate;
        let damped = sigma > 0.0;
        let damped_period = d.omega_d.map(|omega_d| 2.0 * PI / omega_d);
        // Within the critical tolerance the figures are those of the double
        // root the regime names (a residual ωd of up to 4.5e-5·ωn would
        // otherwise put a "crossing" some 10⁴ periods away).
        let kernel = match d.regime {
            Regime::CriticallyDamped => Kernel::Real {
                mu: 0.0,
                larger_root: -sigma,
            },
            _ => response.kernel(),
        };
        let zeros = Zeros::new(response, kernel);
        let peak = if d.regime == Regime::Unstable {
            None
        } else {
            zeros.peak()
        };
        let settling_time = if damped {
            peak.map_or(Some(0.0), |peak| zeros.settling_time(peak))
        } else {
            None
        };
        Figures {
            damped_period,
            log_decrement: damped_period.map(|period| sigma * period),
            quality_factor: damped.then(|| 1.0 / (2.0 * d.zeta)),
            time_constants: time_constants(&d),
            peak,
            overshoot: if d.regime == Regime::Unstable {
                None
            } else {
                zeros.overshoot()
            },
            settling_time,
            settling_rule_of_thumb: SettlingRule::of(d.regime).map(|rule| RuleOfThumb {
                rule,
                time: rule.estimate(&d),
            }),
            natural_span: natural_span(&d, damped_period, settling_time),
            evaluations: zeros.evaluations.get(),
        }
    }
}

/// How many times the closed-form count of swings before the settling time
/// is corrected for rounding, each way (it is off by at most a few).
const MAX_SWING_CORRECTIONS: usize = 8;

/// How many times the search for a time below the band doubles its span.
const MAX_DOUBLINGS: usize = 64;

/// Periods shown at most when the motion oscillates.
const MAX_PERIODS_SHOWN: f64 = 20.0;

/// The span plots show by default: a quarter beyond the 2 % settling time
/// (at most [`MAX_PERIODS_SHOWN`] periods); 6 periods of undamped motion;
/// for growing motion 5 e-folds of growth or 6 periods, whichever is shorter.
pub fn natural_span(d: &Derived, damped_period: Option<f64>, settling_time: Option<f64>) -> f64 {
    let period = damped_period.unwrap_or(2.0 * PI / d.omega_n);
    let growth_rate = d.roots[1].re.max(d.roots[0].re);
    let span = match settling_time {
        Some(settling) if settling > 0.0 => {
            let settled = 1.25 * settling;
            match damped_period {
                Some(period) => settled.min(MAX_PERIODS_SHOWN * period),
                None => settled,
            }
        }
        _ if growth_rate > 0.0 => (5.0 / growth_rate).min(6.0 * period),
        _ => 6.0 * period,
    };
    if span.is_finite() && span > 0.0 {
        span
    } else {
        6.0 * 2.0 * PI / d.omega_n
    }
}

fn time_constants(d: &Derived) -> TimeConstants {
    if d.decay_rate <= 0.0 {
        TimeConstants::None
    } else if d.omega_d.is_some() || d.double_root().is_some() {
        TimeConstants::Envelope {
            tau: 1.0 / d.decay_rate,
        }
    } else {
        TimeConstants::TwoModes {
            fast: -1.0 / d.roots[0].re,
            slow: -1.0 / d.roots[1].re,
        }
    }
}

/// The zeros of x(t) and v(t) for t > 0, from the fundamental solutions.
struct Zeros<'a> {
    response: &'a Response,
    kernel: Kernel,
    /// The first t > 0 with x = 0.
    first_x_zero: Option<f64>,
    /// The first t > 0 with v = 0.
    first_v_zero: Option<f64>,
    /// The evaluations of x(t) so far.
    evaluations: Cell<usize>,
}

impl<'a> Zeros<'a> {
    fn new(response: &'a Response, kernel: Kernel) -> Zeros<'a> {
        let p = response.params();
        let sigma = response.sigma();
        let x_slope = p.v0 + sigma * p.x0;
        let v_slope = -sigma * p.v0 - response.omega_n_sq() * p.x0;
        Zeros {
            response,
            kernel,
            first_x_zero: first_zero(kernel, p.x0, x_slope),
            first_v_zero: first_zero(kernel, p.v0, v_slope),
            evaluations: Cell::new(0),
        }
    }

    /// π/ωd, the spacing of successive zeros, when the motion oscillates.
    fn half_period(&self) -> Option<f64> {
        match self.kernel {
            Kernel::Oscillatory { omega_d } => Some(PI / omega_d),
            Kernel::Real { .. } => None,
        }
    }

    fn abs_x(&self, t: f64) -> f64 {
        self.evaluations.set(self.evaluations.get() + 1);
        self.response.x(t).abs()
    }

    /// The first zero of v after `t`, if any.
    fn v_zero_after(&self, t: f64) -> Option<f64> {
        let first = self.first_v_zero?;
        match self.half_period() {
            Some(half) if first <= t => Some(first + ((t - first) / half).floor() * half + half),
            _ => (first > t).then_some(first),
        }
    }

    /// The first zero of x after `t`, if any.
    fn x_zero_after(&self, t: f64) -> Option<f64> {
        let first = self.first_x_zero?;
        match self.half_period() {
            Some(half) if first <= t => Some(first + ((t - first) / half).floor() * half + half),
            _ => (first > t).then_some(first),
        }
    }

    /// The largest |x| for t ≥ 0: at t = 0 or at the first zero of v (later
    /// extrema only shrink when c ≥ 0).
    fn peak(&self) -> Option<Extremum> {
        let start = Extremum {
            time: 0.0,
            value: self.abs_x(0.0),
        };
        let first_swing = self.first_v_zero.map(|time| Extremum {
            time,
            value: self.abs_x(time),
        });
        let peak = match first_swing {
            Some(swing) if swing.value > start.value => swing,
            _ => start,
        };
        (peak.value > 0.0).then_some(peak)
    }

    fn overshoot(&self) -> Option<Overshoot> {
        let crossing = self.first_x_zero?;
        let time = self.v_zero_after(crossing)?;
        let before = match self.first_v_zero {
            Some(swing) if swing < crossing => self.abs_x(swing).max(self.abs_x(0.0)),
            _ => self.abs_x(0.0),
        };
        let value = self.abs_x(time);
        Some(Overshoot {
            extremum: Extremum { time, value },
            fraction: value / before,
        })
    }

    /// The last time |x| falls through the 2 % band of `peak`: it lies on the
    /// last stretch where |x| decreases from above the band, which runs from
    /// an extremum (or t = 0) to the next zero of x (or on to infinity).
    /// `None` only if the bracket search fails, which the stretch's
    /// construction rules out.
    fn settling_time(&self, peak: Extremum) -> Option<f64> {
        let band = SETTLING_BAND * peak.value;
        let swinging = match (self.first_v_zero, self.half_period()) {
            (Some(first), Some(half)) if self.abs_x(first) > band => Some((first, half)),
            _ => None,
        };
        if let Some((first, half)) = swinging {
            return self.settling_of_swings(first, half, band);
        }
        let start = match self.first_v_zero {
            Some(first) if self.abs_x(first) > band => first,
            _ => 0.0,
        };
        let end = match self.x_zero_after(start) {
            Some(zero) => zero,
            None => self.time_below(start, band),
        };
        self.band_exit(start, end, 0.0, band)
    }

    /// The settling time of an oscillation whose first extremum, at `first`,
    /// lies above `band`. Shifting by a half period h = π/ωd maps the motion
    /// onto itself scaled: x(t + n·h) = (−ρ)^n·x(t), ρ = e^(−σh). So the last
    /// exit is n·h + τ, where n is the last swing whose extremum ρ^n·|x(first)|
    /// is above the band and τ ∈ [first, next zero] solves ρ^n·|x(τ)| = band:
    /// a root in the first swing, however many swings (up to 10^17 at
    /// ζ = 1e-18) come before it. The count starts from its closed form
    /// n = ⌊ln(|x(first)|/band)/(σh)⌋ and is corrected a bounded number of
    /// times for rounding; beyond n ≈ 2^52 a swing is below the resolution of
    /// t and the answer is exact to that resolution.
    fn settling_of_swings(&self, first: f64, half: f64, band: f64) -> Option<f64> {
        let shrink_per_swing = self.response.sigma() * half;
        let first_value = self.abs_x(first);
        let above = |n: f64| first_value * (-n * shrink_per_swing).exp() > band;
        let mut n = ((first_value / band).ln() / shrink_per_swing)
            .floor()
            .max(0.0);
        for _ in 0..MAX_SWING_CORRECTIONS {
            let next = n + 1.0;
            if next == n || !above(next) {
                break;
            }
            n = next;
        }
        for _ in 0..MAX_SWING_CORRECTIONS {
            if above(n) {
                break;
            }
            n = (n - 1.0).min(n * (1.0 - 4.0 * f64::EPSILON)).max(0.0);
        }
        if !above(n) {
            n = 0.0;
        }
        let end = self.x_zero_after(first)?;
        let tau = self.band_exit(first, end, n * shrink_per_swing, band)?;
        Some(n * half + tau)
    }

    /// The root of |x(t)|·e^(−decay) = band between `start` (above the band)
    /// and `end` (below it), by Brent's method.
    fn band_exit(&self, start: f64, end: f64, decay: f64, band: f64) -> Option<f64> {
        let scale = (-decay).exp();
        let above_band = |t: f64| self.abs_x(t) * scale - band;
        roots::brent(
            above_band,
            start,
            end,
            Tolerance::default(),
            DEFAULT_MAX_ITERATIONS,
        )
        .ok()
        .map(|root| root.x)
    }

    /// A time after `start` at which |x| is below `band`, for motion that
    /// decays to 0 without crossing it again.
    fn time_below(&self, start: f64, band: f64) -> f64 {
        let slowest = match self.kernel {
            Kernel::Real { larger_root, .. } => -1.0 / larger_root,
            Kernel::Oscillatory { .. } => 1.0 / self.response.sigma(),
        };
        let mut span = slowest;
        let mut end = start + span;
        for _ in 0..MAX_DOUBLINGS {
            if self.abs_x(end) < band {
                break;
            }
            span *= 2.0;
            end = start + span;
        }
        end
    }
}

/// The first t > 0 at which y(t) = e^(−σt)·(y0·C(t) + b·S(t)) vanishes, where
/// b = ẏ(0) + σ·y(0). With complex roots y ∝ sin(ωd t + φ), φ = atan2(ωd·y0, b);
/// tan(ωd·t) = −ωd·y0/b; with real roots y = 0 where tanh(μt)/μ = −y0/b, i.e. t = artanh(μu)/μ with
/// u = −y0/b (→ u as μ → 0).
fn first_zero(kernel: Kernel, y0: f64, b: f64) -> Option<f64> {
    if y0 == 0.0 && b == 0.0 {
        return None;
    }
    match kernel {
        Kernel::Oscillatory { omega_d } => {
            // tan(ωd·t) = −ωd·y0/b; atan of the ratio keeps full relative
            // precision even when the angle is tiny (ωd → 0).
            let angle = if b == 0.0 {
                FRAC_PI_2
            } else {
                (-omega_d * y0 / b).atan()
            };
            Some(if angle > 0.0 { angle } else { angle + PI } / omega_d)
        }
        Kernel::Real { mu, .. } => {
            if b == 0.0 {
                return None; // y = y0·e^(rt)·(1 + e^(−2μt))/2 never vanishes
            }
            let u = -y0 / b;
            let s = mu * u;
            if u <= 0.0 || s >= 1.0 {
                return None;
            }
            Some(if s < 1e-8 {
                u * (1.0 + s * s / 3.0)
            } else {
                s.atanh() / mu
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{ClosedForm, Params};

    fn figures(c: f64, x0: f64, v0: f64) -> Figures {
        Figures::new(&Response::new(&Params {
            c,
            x0,
            v0,
            ..Params::REFERENCE
        }))
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(f64::MIN_POSITIVE)
    }

    #[test]
    fn underdamped_reference_figures() {
        let f = figures(0.5, 0.1, 10.0);
        let zeta: f64 = 0.125;
        let omega_d = 20.0 * (1.0 - zeta * zeta).sqrt();
        assert!(close(f.damped_period.unwrap(), 2.0 * PI / omega_d, 1e-14));
        let delta = 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt();
        assert!(close(f.log_decrement.unwrap(), delta, 1e-14));
        assert!(close(f.quality_factor.unwrap(), 4.0, 1e-15));
        assert_eq!(f.time_constants, TimeConstants::Envelope { tau: 0.4 });
        assert_eq!(
            f.settling_rule_of_thumb,
            Some(RuleOfThumb {
                rule: SettlingRule::Envelope,
                time: 1.6
            })
        );
    }

    #[test]
    fn peak_is_where_the_velocity_first_vanishes() {
        let f = figures(0.5, 0.1, 10.0);
        let peak = f.peak.unwrap();
        let r = Response::new(&Params::REFERENCE);
        assert!(r.state(peak.time).v.abs() < 1e-12);
        assert!(close(peak.value, r.x(peak.time), 1e-15));
        for i in 0..2000 {
            assert!(r.x(i as f64 * 1e-3).abs() <= peak.value * (1.0 + 1e-15));
        }
    }

    #[test]
    fn underdamped_overshoot_after_a_peak_is_the_classical_ratio() {
        for zeta in [0.05, 0.125, 0.5, 0.9] {
            let f = figures(zeta * 4.0, 0.1, 10.0);
            let expected = (-zeta * PI / (1.0 - zeta * zeta).sqrt()).exp();
            let fraction = f.overshoot.unwrap().fraction;
            assert!(close(fraction, expected, 1e-12), "ζ = {zeta}: {fraction}");
        }
    }

    #[test]
    fn overdamped_overshoot_exists_only_when_x_crosses_zero() {
        assert_eq!(figures(8.0, 0.1, 10.0).overshoot, None);
        assert_eq!(figures(8.0, 0.0, -1.0).overshoot, None);
        let crossing = figures(8.0, 0.1, -30.0).overshoot.unwrap();
        let r = Response::new(&Params {
            c: 8.0,
            v0: -30.0,
            ..Params::REFERENCE
        });
        assert!(r.x(crossing.extremum.time) < 0.0);
        assert!(r.state(crossing.extremum.time).v.abs() < 1e-10);
    }

    #[test]
    fn settling_time_is_the_last_exit_from_the_band() {
        for (c, x0, v0) in [
            (0.5, 0.1, 10.0),
            (0.05, 0.1, 10.0),
            (4.0, 0.1, 10.0),
            (8.0, 0.1, 10.0),
            (8.0, 0.1, -30.0),
            (40.0, 1.0, 0.0),
            (1.0, 1.0, -5.0),
        ] {
            let f = figures(c, x0, v0);
            let r = Response::new(&Params {
                c,
                x0,
                v0,
                ..Params::REFERENCE
            });
            let band = SETTLING_BAND * f.peak.unwrap().value;
            let ts = f.settling_time.unwrap();
            assert!(close(r.x(ts).abs(), band, 1e-9), "c = {c}: |x(ts)| ≠ band");
            // Never outside the band afterwards (sampled densely).
            let horizon = 10.0 * ts.max(f.settling_rule_of_thumb.unwrap().time);
            for i in 1..=20_000 {
                let t = ts + horizon * i as f64 / 20_000.0;
                assert!(
                    r.x(t).abs() <= band * (1.0 + 1e-9),
                    "c = {c}: out at t = {t}"
                );
            }
        }
    }

    #[test]
    fn undamped_and_unstable_motion_never_settle() {
        let undamped = figures(0.0, 0.1, 10.0);
        assert_eq!(undamped.settling_time, None);
        assert_eq!(undamped.quality_factor, None);
        assert_eq!(undamped.log_decrement, Some(0.0));
        assert!(close(undamped.overshoot.unwrap().fraction, 1.0, 1e-12));
        let unstable = figures(-0.5, 0.1, 10.0);
        assert_eq!((unstable.peak, unstable.settling_time), (None, None));
        assert_eq!(unstable.time_constants, TimeConstants::None);
    }

    #[test]
    fn critical_release_from_rest_with_no_slope_never_crosses() {
        // b = v0 + σ·x0 = 0: x = x0·e^(−σt)·(1 + σt − σt) stays positive.
        let p = Params {
            m: 0.5,
            c: 4.0,
            k: 8.0,
            x0: 1.0,
            v0: -4.0,
        };
        let f = Figures::new(&Response::new(&p));
        assert_eq!(f.overshoot, None);
        assert!(f.settling_time.unwrap().is_finite());
    }

    #[test]
    fn natural_span_covers_the_settling_of_each_regime() {
        for c in [0.5, 4.0, 8.0] {
            let f = figures(c, 0.1, 10.0);
            assert!(
                close(f.natural_span, 1.25 * f.settling_time.unwrap(), 1e-15),
                "c = {c}"
            );
        }
        let light = figures(0.001, 0.1, 10.0);
        assert!(close(
            light.natural_span,
            20.0 * light.damped_period.unwrap(),
            1e-15
        ));
        let undamped = figures(0.0, 0.1, 10.0);
        assert!(close(
            undamped.natural_span,
            6.0 * undamped.damped_period.unwrap(),
            1e-15
        ));
        let unstable = figures(-0.5, 0.1, 10.0);
        let six_periods = 6.0 * unstable.damped_period.unwrap();
        assert!(close(
            unstable.natural_span,
            six_periods.min(5.0 / 2.5),
            1e-15
        ));
    }

    #[test]
    fn critical_damping_within_tolerance_has_the_double_root_figures() {
        // c = 4 with m = 0.1, k = 40 is 2.8e-17 short of critical in exact
        // arithmetic: the figures must still be those of the double root.
        let f = figures(4.0, 0.1, 10.0);
        assert_eq!(f.overshoot, None);
        // v = (a2 − σ(a1 + a2·t))·e^(−σt) = 0 at t = (a2 − σ·a1)/(σ·a2), a2 = v0 + σ·x0.
        let (sigma, a1, a2) = (20.0, 0.1, 12.0);
        let peak_time = (a2 - sigma * a1) / (sigma * a2);
        assert!(
            close(f.peak.unwrap().time, peak_time, 1e-14),
            "{:?}",
            f.peak
        );
    }

    #[test]
    fn peak_time_keeps_its_precision_next_to_critical() {
        let zeta = 1.0 - 1e-8; // beyond the tolerance: underdamped, ωd ≈ 1.4e-4·ωn
        let f = figures(zeta * 4.0, 0.1, 10.0);
        let r = Response::new(&Params {
            c: zeta * 4.0,
            ..Params::REFERENCE
        });
        let t = f.peak.unwrap().time;
        assert!(
            r.state(t).v.abs() <= 1e-13 * 10.0,
            "v(t_p) = {}",
            r.state(t).v
        );
    }

    #[test]
    fn light_damping_settles_within_a_half_period_of_the_envelope() {
        // ζ → 0: the last exit from the band lies in the half period before
        // the envelope A·e^(−σt) enters it, at ln(A/band)/σ ≈ ln 50/(ζωn),
        // however many swings come first (3·10^16 at ζ = 1e-18).
        for zeta in [1e-4, 1e-8, 1e-12, 1e-14, 2.5e-17, 1e-18] {
            let p = Params {
                c: zeta * 4.0,
                ..Params::REFERENCE
            };
            let f = Figures::new(&Response::new(&p));
            assert!(
                f.evaluations <= MAX_EVALUATIONS,
                "ζ = {zeta}: {}",
                f.evaluations
            );
            let ClosedForm::ComplexPair {
                amplitude,
                decay_rate,
                ..
            } = ClosedForm::new(&p)
            else {
                panic!("ζ = {zeta}: expected complex roots");
            };
            let band = SETTLING_BAND * f.peak.unwrap().value;
            let envelope_entry = (amplitude / band).ln() / decay_rate;
            let half = f.damped_period.unwrap() / 2.0;
            let ts = f.settling_time.unwrap();
            let slack = 1e-12 * envelope_entry;
            assert!(
                ts <= envelope_entry + slack && ts >= envelope_entry - half - slack,
                "ζ = {zeta}: t_s = {ts}, envelope at {envelope_entry}"
            );
        }
        // Few enough swings to evaluate x(t_s) itself: it is on the band.
        let p = Params {
            c: 4e-4,
            ..Params::REFERENCE
        };
        let f = Figures::new(&Response::new(&p));
        let band = SETTLING_BAND * f.peak.unwrap().value;
        let x = Response::new(&p).x(f.settling_time.unwrap()).abs();
        assert!(close(x, band, 1e-8), "|x(t_s)| = {x}, band {band}");
    }

    #[test]
    fn the_rule_of_thumb_follows_the_regime() {
        // ζ = 2: the slow root λ2 = −40 + 20√3 sets the decay, not ζωn = 40.
        let over = figures(8.0, 0.1, 10.0).settling_rule_of_thumb.unwrap();
        assert_eq!(over.rule, SettlingRule::SlowMode);
        assert!(close(over.time, 4.0 / (40.0 - 20.0 * 3f64.sqrt()), 1e-14));
        let under = figures(0.5, 0.1, 10.0).settling_rule_of_thumb.unwrap();
        assert_eq!((under.rule, under.time), (SettlingRule::Envelope, 1.6));
        assert_eq!(figures(0.0, 0.1, 10.0).settling_rule_of_thumb, None);
        assert_eq!(figures(-0.5, 0.1, 10.0).settling_rule_of_thumb, None);
    }

    #[test]
    fn a_critical_release_from_rest_settles_at_the_rule_of_thumb() {
        // Exactly critical (c² = 4km), ωn = 2 rad/s, from rest: the rule is exact.
        let p = Params {
            m: 1.0,
            c: 4.0,
            k: 4.0,
            x0: 0.5,
            v0: 0.0,
        };
        let f = Figures::new(&Response::new(&p));
        let rule = f.settling_rule_of_thumb.unwrap();
        assert_eq!(rule.rule, SettlingRule::CriticalFromRest);
        assert!(close(f.settling_time.unwrap(), rule.time, 1e-12));
        let u = CRITICAL_SETTLING;
        assert!(((1.0 + u) * (-u).exp() - SETTLING_BAND).abs() < 1e-16);
    }

    #[test]
    fn at_rest_has_settled_from_the_start() {
        let f = figures(0.5, 0.0, 0.0);
        assert_eq!(
            (f.peak, f.overshoot, f.settling_time),
            (None, None, Some(0.0))
        );
    }
}
