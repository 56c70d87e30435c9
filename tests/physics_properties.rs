//! Properties of the physics core that hold for every system: three
//! independent methods agree, the initial conditions are met, energy never
//! grows under positive damping, and rescaling time changes nothing. Also the
//! reference numbers of the tutorial.

use proptest::prelude::*;
use zeta::physics::{Derived, Method, Params, Response, Sampler, State};

/// A system with ωn from about 0.03 to 1000 rad/s and ζ from 0 to 5, and
/// initial conditions of either sign.
fn system() -> impl Strategy<Value = Params> {
    (
        -2.0..2.0f64,
        -1.0..4.0f64,
        prop_oneof![Just(0.0), Just(1.0), 0.0..5.0f64],
        -1.0..1.0f64,
        -1.0..1.0f64,
    )
        .prop_map(|(log_m, log_k, zeta, x0, v0)| {
            let (m, k) = (10f64.powf(log_m), 10f64.powf(log_k));
            let omega_n = (k / m).sqrt();
            Params {
                m,
                c: zeta * 2.0 * (k * m).sqrt(),
                k,
                x0,
                v0: v0 * omega_n,
            }
        })
}

/// A horizon of a few natural periods, or until the slow mode has decayed.
fn horizon(p: &Params) -> f64 {
    let d = Derived::new(p);
    let slow_rate = -d.roots[1].re;
    let periods = 8.0 * std::f64::consts::TAU / d.omega_n;
    if slow_rate > 0.0 {
        periods.min(10.0 / slow_rate)
    } else {
        periods
    }
}

fn run(p: &Params, method: Method, t_end: f64, samples: usize) -> Vec<(f64, State)> {
    Sampler::new(p)
        .samples(method, t_end, samples)
        .expect("valid request")
        .collect::<Result<_, _>>()
        .expect("sampling succeeds")
}

/// max |a − b| / max |b| for x and for v.
fn normalized_errors(a: &[(f64, State)], b: &[(f64, State)]) -> (f64, f64) {
    let max = |f: &dyn Fn(&State) -> f64| b.iter().map(|(_, s)| f(s).abs()).fold(0.0, f64::max);
    let diff = |f: &dyn Fn(&State) -> f64| {
        a.iter()
            .zip(b)
            .map(|((_, p), (_, q))| (f(p) - f(q)).abs())
            .fold(0.0, f64::max)
    };
    (
        diff(&|s| s.x) / max(&|s| s.x),
        diff(&|s| s.v) / max(&|s| s.v),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn matrix_exponential_agrees_with_the_closed_form(p in system()) {
        prop_assume!(p.x0 != 0.0 || p.v0 != 0.0);
        let t_end = horizon(&p);
        let exact = run(&p, Method::Exact, t_end, 200);
        let expm = run(&p, Method::Expm, t_end, 200);
        let (ex, ev) = normalized_errors(&expm, &exact);
        prop_assert!(ex <= 1e-9 && ev <= 1e-9, "x: {ex:e}, v: {ev:e} for {p:?}");
    }

    #[test]
    fn runge_kutta_agrees_with_the_closed_form(p in system()) {
        prop_assume!(p.x0 != 0.0 || p.v0 != 0.0);
        let t_end = horizon(&p);
        let exact = run(&p, Method::Exact, t_end, 200);
        let rk45 = run(&p, Method::Rk45, t_end, 200);
        let (ex, ev) = normalized_errors(&rk45, &exact);
        prop_assert!(ex <= 1e-7 && ev <= 1e-7, "x: {ex:e}, v: {ev:e} for {p:?}");
    }

    #[test]
    fn every_method_starts_at_the_initial_conditions(p in system()) {
        for method in Method::ALL {
            let (t, s) = run(&p, method, 1.0, 2)[0];
            prop_assert_eq!(t, 0.0);
            prop_assert!((s.x - p.x0).abs() <= 1e-15 * p.x0.abs());
            prop_assert!((s.v - p.v0).abs() <= 1e-15 * p.v0.abs());
            let a0 = -(p.c * p.v0 + p.k * p.x0) / p.m;
            prop_assert!((s.a - a0).abs() <= 1e-13 * (a0.abs() + p.c.abs() / p.m * p.v0.abs()));
        }
    }

    #[test]
    fn energy_never_increases_with_positive_damping(p in system()) {
        let energy = |s: &State| 0.5 * p.m * s.v * s.v + 0.5 * p.k * s.x * s.x;
        let samples = run(&p, Method::Exact, horizon(&p), 500);
        let initial = energy(&samples[0].1);
        for pair in samples.windows(2) {
            let (before, after) = (energy(&pair[0].1), energy(&pair[1].1));
            prop_assert!(after <= before + 1e-13 * initial, "{before} → {after} at t = {}", pair[1].0);
        }
    }

    #[test]
    fn rescaling_time_changes_nothing(p in system(), log_s in -2.0..2.0f64) {
        // y(τ) = x(τ/s) solves (m·s²)·y'' + (c·s)·y' + k·y = 0 with y'(0) = v0/s.
        let s = 10f64.powf(log_s);
        let scaled = Params { m: p.m * s * s, c: p.c * s, v0: p.v0 / s, ..p };
        prop_assert!((Derived::new(&scaled).zeta - Derived::new(&p).zeta).abs() <= 1e-14);
        let (original, rescaled) = (Response::new(&p), Response::new(&scaled));
        let t_end = horizon(&p);
        let scale = p.x0.abs() + p.v0.abs() / Derived::new(&p).omega_n;
        for i in 0..100 {
            let t = t_end * i as f64 / 99.0;
            let (x, y) = (original.x(t), rescaled.x(s * t));
            prop_assert!((x - y).abs() <= 1e-12 * scale, "t = {t}: {x} vs {y}");
        }
    }
}

#[test]
fn reference_damping_ratios() {
    for (c, zeta) in [(0.5, 0.125), (4.0, 1.0), (8.0, 2.0)] {
        let d = Derived::new(&Params {
            c,
            ..Params::REFERENCE
        });
        assert_eq!((d.omega_n, d.c_cr, d.zeta), (20.0, 4.0, zeta));
    }
}

#[test]
fn spring_pendulum_natural_frequency_and_critical_damping() {
    // m·l²·θ̈ + c·(l/2)²·θ̇ + (k·(l/2)² + m·g·l)·θ = 0.
    let (m, l, k, g) = (2.0, 0.5, 20.0, 9.81);
    let lever = l / 2.0;
    let equivalent = Params {
        m: m * l * l,
        c: 0.0,
        k: k * lever * lever + m * g * l,
        x0: 0.175,
        v0: 0.0,
    };
    let d = Derived::new(&equivalent);
    // ωn = √(k_eq/m_eq) = √22.12; 30-digit values from mpmath.
    assert!(
        (d.omega_n - 4.703190406521939).abs() < 1e-14,
        "ωn = {}",
        d.omega_n
    );
    assert!((d.omega_n - 4.703190407).abs() < 5e-10, "tutorial ωn");
    // The damper's own critical coefficient: c_cr,eq/(l/2)² = 8·m·ωn.
    let c_cr = d.c_cr / (lever * lever);
    assert!((c_cr - 75.25104650435102).abs() < 1e-12, "c_cr = {c_cr}");
    // The tutorial prints 75.25104651: 16 × its 10-digit ωn, 4.703190407.
    assert!((c_cr - 75.25104651).abs() < 1e-8, "tutorial c_cr");
}

#[test]
fn bicycle_suspension_minimum_damping() {
    // m·ÿ + 2c1·ẏ + 2k1·y = 0 is critically damped when 2c1 = 2√(2k1·m).
    let (m, k1) = (3.0, 50000.0);
    let d = Derived::new(&Params {
        m,
        c: 0.0,
        k: 2.0 * k1,
        x0: 0.0,
        v0: -1.0,
    });
    let c1 = d.c_cr / 2.0;
    assert!((c1 - 100.0 * 30f64.sqrt()).abs() < 1e-12 * c1);
    assert!((c1 - 547.7225575).abs() < 5e-8, "c1 = {c1}");
}
