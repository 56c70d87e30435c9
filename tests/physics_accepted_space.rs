//! The whole accepted parameter space (docs/numerics.md, "The accepted
//! parameter space"): m and k from 1e-50 to 1e50, |c| up to 1e50 with |ζ|
//! from 1e-100 (or 0) up to what that allows, ζ = 1 and its neighbours,
//! initial conditions from 0 to ±1e50. For every system every derived
//! quantity and figure is a finite number (or absent, where it does not
//! exist), found with a bounded number of evaluations; every method either
//! refuses the span with a reason or returns finite samples.

use proptest::prelude::*;
use zeta::physics::figures::{MAX_EVALUATIONS, TimeConstants};
use zeta::physics::sampling::SampleError;
use zeta::physics::{Analysis, ClosedForm, Method, ParamError, Params, Sampler};

/// ±10^e for e in `exponents`, or 0.
fn magnitude(exponents: std::ops::Range<f64>) -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        6 => (exponents, any::<bool>()).prop_map(|(e, negative)| {
            let value = 10f64.powf(e);
            if negative { -value } else { value }
        }),
    ]
}

/// |ζ| log-uniform over the whole range, the light end the issue found
/// (1e-18 … 1e-14), and ζ = 1 with its neighbours 1 ± 10^−e.
fn damping_ratio() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        1 => Just(1.0),
        2 => (1.0..15.0f64, any::<bool>())
            .prop_map(|(e, below)| if below { 1.0 - 10f64.powf(-e) } else { 1.0 + 10f64.powf(-e) }),
        3 => (-18.0..-14.0f64).prop_map(|e| 10f64.powf(e)),
        6 => magnitude(-100.0..100.0),
    ]
}

fn system() -> impl Strategy<Value = Params> {
    (
        -50.0..50.0f64,
        -50.0..50.0f64,
        damping_ratio(),
        magnitude(-50.0..50.0),
        magnitude(-50.0..50.0),
    )
        .prop_map(|(log_m, log_k, zeta, x0, v0)| {
            let (m, k) = (10f64.powf(log_m), 10f64.powf(log_k));
            let c = (zeta * 2.0 * (k * m).sqrt()).clamp(-Params::LIMIT, Params::LIMIT);
            Params { m, c, k, x0, v0 }
        })
}

fn all_finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// Every number of the analysis: derived quantities, closed form, figures.
fn numbers_of(a: &Analysis) -> Vec<f64> {
    let (d, f) = (&a.derived, &a.figures);
    let mut numbers = vec![d.omega_n, d.c_cr, d.zeta, d.decay_rate, f.natural_span];
    numbers.extend(d.omega_d);
    numbers.extend(d.roots.iter().flat_map(|r| [r.re, r.im]));
    numbers.extend(match a.closed_form {
        ClosedForm::ComplexPair {
            amplitude,
            phase,
            omega_d,
            decay_rate,
        } => vec![amplitude, phase, omega_d, decay_rate],
        ClosedForm::DoubleRoot { a1, a2, decay_rate } => vec![a1, a2, decay_rate],
        ClosedForm::RealPair {
            a1,
            a2,
            lambda1,
            lambda2,
        } => vec![a1, a2, lambda1, lambda2],
    });
    numbers.extend(f.damped_period);
    numbers.extend(f.log_decrement);
    numbers.extend(f.quality_factor);
    numbers.extend(match f.time_constants {
        TimeConstants::None => vec![],
        TimeConstants::Envelope { tau } => vec![tau],
        TimeConstants::TwoModes { fast, slow } => vec![fast, slow],
    });
    numbers.extend(f.peak.iter().flat_map(|p| [p.time, p.value]));
    numbers.extend(
        f.overshoot
            .iter()
            .flat_map(|o| [o.extremum.time, o.extremum.value, o.fraction]),
    );
    numbers.extend(f.settling_time);
    numbers.extend(f.settling_rule_of_thumb.map(|rule| rule.time));
    numbers
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn every_figure_is_a_number_found_with_bounded_work(p in system()) {
        let analysis = match Analysis::new(&p) {
            Ok(analysis) => analysis,
            Err(error) => {
                // The one refusal inside the box: damping too light for ζ.
                prop_assert!(matches!(error, ParamError::TooLightlyDamped { .. }), "{error}");
                prop_assert!(p.c != 0.0);
                return Ok(());
            }
        };
        let numbers = numbers_of(&analysis);
        prop_assert!(all_finite(&numbers), "{p:?}: {numbers:?}");
        let f = &analysis.figures;
        prop_assert!(f.evaluations <= MAX_EVALUATIONS, "{p:?}: {} evaluations", f.evaluations);
        prop_assert!(f.natural_span > 0.0);
        if p.c > 0.0 {
            prop_assert!(f.settling_time.is_some() && f.settling_rule_of_thumb.is_some(), "{p:?}");
        }
    }

    #[test]
    fn every_method_refuses_or_returns_numbers(p in system(), log_fraction in -2.0..11.0f64) {
        let Ok(analysis) = Analysis::new(&p) else { return Ok(()) };
        // Up to 10¹¹ natural spans, into the refusals of long horizons.
        let fraction = 10f64.powf(log_fraction);
        let t_end = fraction * analysis.figures.natural_span;
        if let Err(error) = analysis.response.check_horizon(t_end) {
            // Refused up front, in one sentence with the times in it.
            prop_assert!(error.to_string().contains(" s"), "{error}");
            return Ok(());
        }
        let sampler = Sampler::new(&p);
        // rk45 over at most the natural span: beyond it, it would only give
        // up after its million steps (bounded, but slow for a test).
        let methods = if fraction <= 1.0 { &Method::ALL[..] } else { &Method::ALL[..2] };
        for &method in methods {
            let samples = match sampler.samples(method, t_end, 9) {
                Ok(samples) => samples,
                Err(error @ (SampleError::Expm(_) | SampleError::TooStiffForRk45 { .. })) => {
                    prop_assert!(method != Method::Exact, "{p:?}: {error}");
                    prop_assert!(error.to_string().contains("--method exact"), "{error}");
                    continue;
                }
                Err(error) => return Err(TestCaseError::fail(format!("{p:?}: {error}"))),
            };
            for sample in samples {
                match sample {
                    Ok((t, s)) => prop_assert!(
                        all_finite(&[t, s.x, s.v, s.a]),
                        "{p:?} by {}: {s:?} at t = {t}", method.name()
                    ),
                    // Only the integrator may give up, after its bounded steps.
                    Err(error) => {
                        prop_assert_eq!(method, Method::Rk45, "{:?}: {}", p, error);
                        break;
                    }
                }
            }
        }
    }
}
