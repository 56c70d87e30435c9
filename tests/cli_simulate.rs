//! `zeta simulate NAME` as scripts see it: the time series of the worked
//! examples, their parameters as options, and bad input.

mod common;

use serde_json::Value;
use zeta::physics::examples::{Bicycle, Dynamics, Simulation, SpringPendulum};

use common::cli::{assert_bad_input_names, stderr, stdout, success, zeta};

/// The CSV of a successful `zeta simulate ARGS`.
fn csv(args: &[&str]) -> String {
    success(&[&["simulate"], args].concat())
}

/// The rows the library gives for `model`, in the CLI's number format.
fn library_rows<M: Dynamics>(model: M, t_end: f64, samples: usize) -> Vec<String> {
    Simulation::new(model)
        .samples(t_end, samples)
        .unwrap()
        .map(|sample| {
            let (t, [q, rate], acceleration) = sample.unwrap();
            format!("{t},{q},{rate},{acceleration}")
        })
        .collect()
}

#[test]
fn pendulum_csv_is_the_librarys_nonlinear_simulation() {
    let text = csv(&["spring-pendulum"]);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,theta,omega,alpha"));
    let rows: Vec<&str> = lines.collect();
    // Defaults: T = 4 s, N = 401, the tutorial's pendulum with c = 21.08.
    assert_eq!(rows.len(), 401);
    assert_eq!(rows, library_rows(SpringPendulum::TUTORIAL, 4.0, 401));
    let alpha0 = SpringPendulum::TUTORIAL.angular_acceleration(0.175, 0.0);
    assert_eq!(rows[0], format!("0,0.175,0,{alpha0}"));
    for (i, row) in rows.iter().enumerate().take(400) {
        let t = i as f64 * 4.0 / 400.0;
        assert!(row.starts_with(&format!("{t},")), "row {i}: {row}");
    }
    assert!(rows[400].starts_with("4,"));
}

#[test]
fn bicycle_csv_is_the_librarys_simulation() {
    let text = csv(&["bicycle-suspension", "--samples", "7", "--t-end", "0.07"]);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,y,v,a"));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows, library_rows(Bicycle::TUTORIAL, 0.07, 7));
    let a0 = Bicycle::TUTORIAL.acceleration_at(0.0, -1.0);
    assert_eq!(rows[0], format!("0,0,-1,{a0}"));
    for (i, row) in rows.iter().enumerate().take(6) {
        let t = i as f64 * 0.07 / 6.0;
        assert!(row.starts_with(&format!("{t},")), "row {i}: {row}");
    }
    // Default T for the wheel: 0.2 s.
    let text = csv(&["bicycle-suspension", "--samples", "3"]);
    assert!(text.lines().last().unwrap().starts_with("0.2,"), "{text}");
}

#[test]
fn options_set_the_model_and_may_refer_to_each_other() {
    let text = csv(&[
        "spring-pendulum",
        "--theta0",
        "1",
        "--c",
        "0.28*75.25",
        "--k",
        "10*m",
        "--theta-dot0",
        "-theta0/2",
        "--samples",
        "11",
        "--t-end",
        "2*pi/sqrt(g/l)",
    ]);
    let pendulum = SpringPendulum {
        theta0: 1.0,
        theta_dot0: -0.5,
        c: 0.28 * 75.25,
        k: 20.0,
        ..SpringPendulum::TUTORIAL
    };
    let t_end = 2.0 * std::f64::consts::PI / (9.81f64 / 0.5).sqrt();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows, library_rows(pendulum, t_end, 11));

    let text = csv(&["bicycle-suspension", "--c1", "100", "--m", "k1/25000+1"]);
    let bicycle = Bicycle {
        c1: 100.0,
        m: 3.0,
        ..Bicycle::TUTORIAL
    };
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows, library_rows(bicycle, 0.2, 401));
}

#[test]
fn json_holds_the_same_samples_and_the_parameters() {
    let output = zeta(&[
        "simulate",
        "spring-pendulum",
        "--samples",
        "5",
        "--format",
        "json",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: Value = serde_json::from_str(&stdout(&output)).expect("one JSON object");
    assert_eq!(json["example"], "spring-pendulum");
    let params = json["params"].as_object().unwrap();
    let names: Vec<&str> = params.keys().map(String::as_str).collect();
    let mut expected = SpringPendulum::NAMES.to_vec();
    expected.sort_unstable();
    assert_eq!(names, expected);
    for (name, value) in SpringPendulum::TUTORIAL.named() {
        assert_eq!(params[name], value, "{name}");
    }
    assert_eq!(json["samples"].as_array().unwrap().len(), 5);
    // The numbers exactly, in the text (a JSON parser may round the last digit).
    let lines: Vec<String> = stdout(&output)
        .lines()
        .filter(|line| line.starts_with("{\"t\":"))
        .map(|line| line.trim_end_matches(',').to_string())
        .collect();
    let expected: Vec<String> = library_rows(SpringPendulum::TUTORIAL, 4.0, 5)
        .iter()
        .map(|row| {
            let values: Vec<&str> = row.split(',').collect();
            format!(
                "{{\"t\":{},\"theta\":{},\"omega\":{},\"alpha\":{}}}",
                values[0], values[1], values[2], values[3]
            )
        })
        .collect();
    assert_eq!(lines, expected);
    let output = zeta(&["simulate", "bicycle-suspension", "--format", "json"]);
    let json: Value = serde_json::from_str(&stdout(&output)).expect("one JSON object");
    assert_eq!(json["example"], "bicycle-suspension");
    assert_eq!(json["params"]["c1"], 547.72);
    assert!(json["samples"][0]["y"].is_number() && json["samples"][0]["a"].is_number());
}

#[test]
fn a_large_run_streams_every_row() {
    let text = csv(&["spring-pendulum", "--samples", "200001", "--t-end", "10"]);
    let mut count = 0;
    let mut last = "";
    for line in text.lines().skip(1) {
        count += 1;
        last = line;
    }
    assert_eq!(count, 200_001);
    assert!(last.starts_with("10,"), "{last}");
}

#[test]
fn a_swing_over_the_top_is_simulated() {
    // θ̇0 = 20 rad/s carries the mass over the top: θ passes π.
    let text = csv(&["spring-pendulum", "--theta-dot0", "20", "--c", "0"]);
    let largest = text
        .lines()
        .skip(1)
        .map(|row| row.split(',').nth(1).unwrap().parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    assert!(largest > std::f64::consts::PI, "{largest}");
}

#[test]
fn bad_input_is_one_line_naming_the_option_and_exit_status_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["simulate"], "NAME"),
        (
            &["simulate", "pendulum"],
            "spring-pendulum, bicycle-suspension",
        ),
        (&["simulate", "spring-pendulum", "--k1", "1"], "--k1"),
        (&["simulate", "spring-pendulum", "--v0", "1"], "--v0"),
        (
            &["simulate", "bicycle-suspension", "--theta0", "1"],
            "--theta0",
        ),
        (&["simulate", "bicycle-suspension", "--l", "1"], "--l"),
        (&["simulate", "spring-pendulum", "--m", "0"], "--m"),
        (&["simulate", "spring-pendulum", "--m", "-2"], "--m"),
        (&["simulate", "spring-pendulum", "--l", "0"], "--l"),
        (&["simulate", "spring-pendulum", "--k", "-20"], "--k"),
        (&["simulate", "spring-pendulum", "--g", "-9.81"], "--g"),
        (&["simulate", "spring-pendulum", "--c", "-1"], "--c"),
        (
            &["simulate", "spring-pendulum", "--k", "0", "--g", "0"],
            "--k",
        ),
        (
            &["simulate", "spring-pendulum", "--theta0", "nan"],
            "--theta0",
        ),
        (
            &["simulate", "spring-pendulum", "--theta-dot0", "1/0"],
            "--theta-dot0",
        ),
        (&["simulate", "spring-pendulum", "--c", "kk*2"], "--c"),
        (&["simulate", "spring-pendulum", "--c", " "], "--c"),
        (&["simulate", "spring-pendulum", "--c", "c+1"], "--c"),
        (
            &["simulate", "spring-pendulum", "--m", "l", "--l", "m"],
            "--m",
        ),
        (&["simulate", "spring-pendulum", "--m", "1e60"], "--m"),
        (&["simulate", "bicycle-suspension", "--m", "0"], "--m"),
        (&["simulate", "bicycle-suspension", "--k1", "0"], "--k1"),
        (&["simulate", "bicycle-suspension", "--c1", "-5"], "--c1"),
        (&["simulate", "bicycle-suspension", "--y0", "inf"], "--y0"),
        (
            &["simulate", "spring-pendulum", "--samples", "1"],
            "--samples",
        ),
        (
            &["simulate", "spring-pendulum", "--samples", "0"],
            "--samples",
        ),
        (
            &["simulate", "spring-pendulum", "--samples", "x"],
            "--samples",
        ),
        (&["simulate", "spring-pendulum", "--t-end", "0"], "--t-end"),
        (&["simulate", "spring-pendulum", "--t-end", "-4"], "--t-end"),
        (&["simulate", "spring-pendulum", "--t-end", "k1"], "--t-end"),
        (
            &["simulate", "spring-pendulum", "--t-end", "1e9"],
            "--t-end",
        ),
        (
            &["simulate", "bicycle-suspension", "--k1", "1e45"],
            "--t-end",
        ),
        (
            &["simulate", "spring-pendulum", "--format", "xml"],
            "--format",
        ),
    ];
    assert_bad_input_names(cases);
}

#[test]
fn errors_give_the_reason() {
    let message = |args: &[&str]| stderr(&zeta(args)).trim().to_string();
    assert_eq!(
        message(&["simulate", "pendulum"]),
        "zeta: NAME: unknown example 'pendulum'; the examples are spring-pendulum, bicycle-suspension"
    );
    assert_eq!(
        message(&["simulate", "spring-pendulum", "--k1", "1"]),
        "zeta: --k1: is a parameter of bicycle-suspension, not of spring-pendulum"
    );
    assert_eq!(
        message(&["simulate", "spring-pendulum", "--l", "-0.5"]),
        "zeta: --l: l must be greater than 0 m, got -0.5"
    );
    assert_eq!(
        message(&["simulate", "spring-pendulum", "--theta-dot0", "2*omeg"]),
        "zeta: --theta-dot0: unknown name 'omeg' at column 3"
    );
    assert_eq!(
        message(&["simulate", "bicycle-suspension", "--c1", "-5"]),
        "zeta: --c1: c1 must be at least 0 N·s/m (a damper only dissipates), got -5"
    );
    // Refused from the step budget before a step is taken (integrating up to
    // the budget first would say "gave up after 1000000 steps at t = …").
    assert_eq!(
        message(&["simulate", "spring-pendulum", "--t-end", "1e9"]),
        "zeta: --t-end: the simulation cannot reach 1e9 s: at least 1.4e9 steps are needed, \
         more than the 1000000 the integrator may take (no stable step is longer than \
         3.4/|λ| = 7.229e-1 s, |λ| = 4.703e0 1/s the fastest root)"
    );
}

#[test]
fn help_states_the_defaults_and_gives_examples() {
    let output = zeta(&["simulate", "--help"]);
    assert!(output.status.success());
    let text = stdout(&output);
    for needle in [
        "Examples:",
        "zeta simulate spring-pendulum",
        "zeta simulate bicycle-suspension",
        "[default: 21.08",
        "[default: 547.72",
        "[default: 401]",
        "[default: 4 (pendulum), 0.2 (bicycle)]",
        "t,theta,omega,alpha",
        "t,y,v,a",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}
