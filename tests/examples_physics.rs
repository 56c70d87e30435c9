//! The two worked examples against the tutorial's numbers (DESIGN.md,
//! "Reference numbers"), and the nonlinear pendulum against its linearisation.

mod common;

use common::envelope_search::{
    self, DESIGN_TOLERANCE, EnvelopeGoal, SEARCH_TOLERANCES, SearchError, envelope_damping,
    envelope_search_bracket,
};
use zeta::physics::examples::design::{linear_envelope, nonlinear_envelope};
use zeta::physics::examples::{
    Bicycle, DEFAULT_TOLERANCES, DesignError, Simulation, SpringPendulum,
};
use zeta::physics::ode::Tolerances;
use zeta::physics::roots::{self, DEFAULT_MAX_ITERATIONS, Tolerance};
use zeta::physics::{Derived, Response};

const PENDULUM: SpringPendulum = SpringPendulum::TUTORIAL;
const BICYCLE: Bicycle = Bicycle::TUTORIAL;

/// The damper coefficient at which the linearised pendulum's envelope
/// A·e^(−ζωn·t), A from the closed form, equals the goal.
fn linear_envelope_damping(
    pendulum: &SpringPendulum,
    goal: EnvelopeGoal,
) -> Result<f64, SearchError> {
    envelope_damping(pendulum, goal, |candidate| {
        let zeta = Derived::new(&candidate.linearized()).zeta;
        Ok(linear_envelope(candidate, goal.time).ok_or(DesignError::NoEnvelope { zeta })?)
    })
}

/// The least c1 at which the wheel does not oscillate: Brent's method on
/// ζ(c1) − 1, ζ = 2·c1/(2·√(2·k1·m)).
fn critical_damping_c1(bicycle: &Bicycle) -> f64 {
    let zeta_minus_one =
        |c1: f64| Derived::new(&Bicycle { c1, ..*bicycle }.equivalent()).zeta - 1.0;
    let (low, high) = roots::expand_bracket(zeta_minus_one, 0.0, 1.0, 200).unwrap();
    roots::brent(
        zeta_minus_one,
        low,
        high,
        DESIGN_TOLERANCE,
        DEFAULT_MAX_ITERATIONS,
    )
    .unwrap()
    .x
}

/// Far tighter than the default: the reference run of the tolerance proofs.
const REFERENCE_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-13,
    atol: 1e-18,
};

fn relative_error(value: f64, expected: f64) -> f64 {
    ((value - expected) / expected).abs()
}

/// max over t_i of |θ_a − θ_b| for two runs of the same pendulum.
fn max_angle_difference(pendulum: SpringPendulum, a: Tolerances, b: Tolerances) -> f64 {
    let run = |tolerances| Simulation::with_tolerances(pendulum, tolerances);
    let (a, b) = (run(a), run(b));
    let pairs = a
        .samples(4.0, 4001)
        .unwrap()
        .zip(b.samples(4.0, 4001).unwrap());
    pairs
        .map(|(a, b)| (a.unwrap().1[0] - b.unwrap().1[0]).abs())
        .fold(0.0, f64::max)
}

/// max over t_i ∈ [0, 4 s] of |θ_nonlinear − θ_linear| / θ0.
fn nonlinear_departure(theta0: f64) -> f64 {
    let pendulum = SpringPendulum { theta0, ..PENDULUM };
    let linear = Response::new(&pendulum.linearized());
    let simulation = Simulation::with_tolerances(pendulum, REFERENCE_TOLERANCES);
    let largest = simulation
        .samples(4.0, 4001)
        .unwrap()
        .map(|sample| {
            let (t, [theta, _], _) = sample.unwrap();
            (theta - linear.x(t)).abs()
        })
        .fold(0.0, f64::max);
    largest / theta0
}

#[test]
fn the_linearised_pendulum_has_the_tutorials_frequency_and_critical_damping() {
    let equivalent = PENDULUM.linearized();
    let d = Derived::new(&equivalent);
    assert!((d.omega_n - 4.703190407).abs() < 5e-10, "{}", d.omega_n);
    // The damper's c_cr: the equivalent system's c_cr over the lever arm squared.
    let lever = PENDULUM.damper_lever();
    let damper_critical = d.c_cr / (lever * lever);
    assert!(
        (damper_critical - 75.25104651).abs() < 5e-8,
        "{damper_critical}"
    );
}

#[test]
fn the_model_linearises_to_the_tutorials_equation() {
    // The cross-check that the multibody model is the tutorial's: its own
    // linearisation is m·l²·θ̈ + c·(l/2)²·θ̇ + (k·(l/2)² + m·g·l)·θ = 0.
    let SpringPendulum { m, l, k, g, c, .. } = PENDULUM;
    let equivalent = PENDULUM.linearized();
    assert!(relative_error(equivalent.m, m * l * l) <= 1e-12);
    assert!(relative_error(equivalent.c, c * (l / 2.0).powi(2)) <= 1e-12);
    assert!(relative_error(equivalent.k, k * (l / 2.0).powi(2) + m * g * l) <= 1e-12);
}

#[test]
fn the_linear_design_damping_is_21_0820942() {
    // Brent on A·e^(−ζωn·3) − 0.0035 over the linearised system, A from the
    // closed form. The tutorial prints 21.08209418 from 10-digit arithmetic;
    // the 12 digits here are 21.0820941961.
    let c = linear_envelope_damping(&PENDULUM, EnvelopeGoal::TUTORIAL).unwrap();
    assert!((c - 21.0820942).abs() < 5e-8, "{c}");
    let envelope = linear_envelope(&SpringPendulum { c, ..PENDULUM }, 3.0).unwrap();
    assert!(relative_error(envelope, 0.0035) < 1e-12, "{envelope}");
}

#[test]
fn the_nonlinear_design_damping_is_slightly_higher() {
    // Away from θ = 0 the damper's lever arm L′(θ) is shorter than l/2
    // (0.2467 m at +0.175 rad, 0.2453 m at −0.175 rad), so the large early
    // swings are damped less than the linearisation says: the nonlinear
    // model needs 21.0994822 N·s/m, 8.2e-4 more than the linear 21.0820942.
    let linear = linear_envelope_damping(&PENDULUM, EnvelopeGoal::TUTORIAL).unwrap();
    let nonlinear =
        envelope_search::nonlinear_envelope_damping(&PENDULUM, EnvelopeGoal::TUTORIAL).unwrap();
    assert!((nonlinear - 21.0994822).abs() < 5e-8, "{nonlinear}");
    let shift = (nonlinear - linear) / linear;
    assert!((8.0e-4..8.5e-4).contains(&shift), "{shift}");
    let envelope = nonlinear_envelope(
        &SpringPendulum {
            c: nonlinear,
            ..PENDULUM
        },
        3.0,
        SEARCH_TOLERANCES,
    )
    .unwrap();
    assert!(relative_error(envelope, 0.0035) < 1e-12, "{envelope}");
}

#[test]
fn the_nonlinear_design_does_not_depend_on_the_integrator_at_1e_12() {
    // The same search at an integrator tolerance ten times tighter moves c
    // by less than the design tolerance: integration noise does not show.
    let tighter = Tolerances {
        rtol: 1e-14,
        atol: 1e-19,
    };
    let miss = |c: f64| {
        let pendulum = SpringPendulum { c, ..PENDULUM };
        nonlinear_envelope(&pendulum, 3.0, tighter).unwrap() - 0.0035
    };
    let [low, high] = envelope_search_bracket(&PENDULUM, EnvelopeGoal::TUTORIAL).unwrap();
    let reference = roots::brent(
        miss,
        low,
        high,
        Tolerance::relative(1e-13),
        DEFAULT_MAX_ITERATIONS,
    )
    .unwrap()
    .x;
    let searched =
        envelope_search::nonlinear_envelope_damping(&PENDULUM, EnvelopeGoal::TUTORIAL).unwrap();
    assert!(
        relative_error(searched, reference) < 1e-12,
        "{searched} vs {reference}"
    );
}

#[test]
fn the_bicycles_least_damping_without_oscillation_is_100_root_30() {
    let c1 = critical_damping_c1(&BICYCLE);
    let exact = 100.0 * 30f64.sqrt();
    assert!(relative_error(c1, exact) <= 1e-12, "{c1}");
    assert!((c1 - 547.7225575).abs() < 5e-8);
}

#[test]
fn an_unreachable_goal_is_an_error_not_a_number() {
    // Above θ0 the envelope is reached without any damping; far below, the
    // smallest envelope the swing can have at 3 s (ζ ≈ 0.965) is too large.
    for amplitude in [0.5, 1e-12] {
        let goal = EnvelopeGoal {
            amplitude,
            time: 3.0,
        };
        for result in [
            linear_envelope_damping(&PENDULUM, goal),
            envelope_search::nonlinear_envelope_damping(&PENDULUM, goal),
        ] {
            let error = result.unwrap_err();
            assert!(
                matches!(error, SearchError::Unreachable { goal, .. } if goal == amplitude),
                "{error:?}"
            );
            let message = error.to_string();
            assert!(
                message.starts_with("no damping coefficient between 0 and ")
                    && message.contains(&amplitude.to_string()),
                "{message}"
            );
        }
    }
}

#[test]
fn the_default_tolerance_keeps_theta_within_1e_9_rad() {
    // Measured: 4.1e-12 rad over 4 s against rtol 1e-13 (asked: below 1e-8).
    let difference = max_angle_difference(PENDULUM, DEFAULT_TOLERANCES, REFERENCE_TOLERANCES);
    assert!(difference < 1e-11, "{difference:e}");
    // The reference run is itself converged: rtol 3e-14 moves it by about 4e-15.
    let tighter = Tolerances {
        rtol: 3e-14,
        atol: 1e-19,
    };
    let reference_error = max_angle_difference(PENDULUM, REFERENCE_TOLERANCES, tighter);
    assert!(reference_error < 1e-13, "{reference_error:e}");
}

#[test]
fn the_nonlinear_pendulum_stays_close_to_its_linearisation_at_10_degrees() {
    // Measured: max |θ_nl − θ_lin| = 1.80e-4 rad = 1.029e-3·θ0 over 4 s.
    let departure = nonlinear_departure(0.175);
    assert!(departure < 1.1e-3, "{departure:e}");
    assert!(departure > 1e-4, "the models must differ: {departure:e}");
}

#[test]
fn the_nonlinear_pendulum_departs_from_the_linear_as_the_swing_grows() {
    // Measured: 1.03e-3, 8.35e-3 and 3.90e-2 of θ0 at 0.175, 0.5 and 1 rad
    // (roughly as θ0², the order of the first neglected terms).
    let departures: Vec<f64> = [0.175, 0.5, 1.0]
        .into_iter()
        .map(nonlinear_departure)
        .collect();
    assert!(departures[1] > 4.0 * departures[0], "{departures:?}");
    assert!(departures[2] > 4.0 * departures[1], "{departures:?}");
    assert!(departures[2] > 0.03, "{departures:?}");
}

#[test]
fn the_undamped_pendulum_conserves_its_energy() {
    // Measured: 8.3e-12 relative over 10 s at rtol 1e-12 (asked: 1e-8).
    let undamped = SpringPendulum { c: 0.0, ..PENDULUM };
    let tolerances = Tolerances {
        rtol: 1e-12,
        atol: 1e-15,
    };
    let simulation = Simulation::with_tolerances(undamped, tolerances);
    let initial = undamped.energy([PENDULUM.theta0, PENDULUM.theta_dot0]);
    for sample in simulation.samples(10.0, 2001).unwrap() {
        let (t, state, _) = sample.unwrap();
        let drift = relative_error(undamped.energy(state), initial);
        assert!(drift < 1e-10, "t = {t}: {drift:e}");
    }
}

#[test]
fn the_damped_pendulum_loses_energy_all_the_time() {
    let simulation = Simulation::new(PENDULUM);
    let energies: Vec<f64> = simulation
        .samples(4.0, 401)
        .unwrap()
        .map(|sample| PENDULUM.energy(sample.unwrap().1))
        .collect();
    assert!(energies.windows(2).all(|pair| pair[1] <= pair[0]));
    assert!(energies[400] < 1e-3 * energies[0]);
}

#[test]
fn the_bicycle_oscillates_at_100_and_not_at_548() {
    let light = Bicycle {
        c1: 100.0,
        ..BICYCLE
    };
    let overshoot = light.overshoot().expect("c1 = 100 N·s/m overshoots");
    // The first swing (compressing) peaks at 4.2 mm; the rebound reaches 2.4 mm.
    assert!(
        (overshoot.extremum.value - 2.3623e-3).abs() < 1e-7,
        "{overshoot:?}"
    );
    assert!((overshoot.fraction - 0.55801).abs() < 1e-5, "{overshoot:?}");
    // y really is on the other side there (rebounding above equilibrium).
    let response = Response::new(&light.equivalent());
    assert!(response.x(overshoot.extremum.time) > 0.0);
    assert!(
        !Bicycle {
            c1: 548.0,
            ..BICYCLE
        }
        .oscillates()
    );
}

#[test]
fn the_bicycle_simulation_is_its_exact_response() {
    for c1 in [100.0, 547.72, 548.0, 2000.0] {
        let bicycle = Bicycle { c1, ..BICYCLE };
        let exact = Response::new(&bicycle.equivalent());
        for sample in Simulation::new(bicycle).samples(0.2, 201).unwrap() {
            let (t, [y, v], a) = sample.unwrap();
            let s = exact.state(t);
            // Within 1e-8 of the largest |y| (below 5 mm), |v| (1 m/s) and
            // |a| (below 2·c1·|v0|/m + 2·k1·5 mm/m).
            let largest_a = 2.0 * c1 / 3.0 + 2.0 * 50000.0 * 5e-3 / 3.0;
            assert!((y - s.x).abs() < 1e-8 * 5e-3, "c1 = {c1}, t = {t}");
            assert!((v - s.v).abs() < 1e-8, "c1 = {c1}, t = {t}");
            assert!((a - s.a).abs() < 1e-8 * largest_a, "c1 = {c1}, t = {t}");
        }
    }
}

#[test]
fn the_search_bracket_ends_below_critical_damping() {
    let [low, high] = envelope_search_bracket(&PENDULUM, EnvelopeGoal::TUTORIAL).unwrap();
    let critical = 75.251_046_51;
    assert_eq!(low, 0.0);
    assert!(high > 0.9 * critical && high < critical, "{high}");
}
