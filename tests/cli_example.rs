//! `zeta example` as scripts see it: the worked examples read from their
//! lessons, the tutorial's numbers through the command, `--set`, the list,
//! and every kind of bad input.

mod common;

use serde_json::Value;

use common::cli::{bad, stderr, stdout, success, zeta};

const EXAMPLES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/examples");
const GOOD: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/lessons/good");

/// `zeta --lessons <fixtures> example ARGS`: its stdout.
fn example(args: &[&str]) -> String {
    success(&[&["--lessons", EXAMPLES, "example"], args].concat())
}

fn example_json(args: &[&str]) -> Value {
    serde_json::from_str(&example(&[args, &["--json"]].concat())).expect("valid JSON")
}

/// `zeta example ARGS` with the built-in lessons: its stdout.
fn built_in(args: &[&str]) -> String {
    success(&[&["example"], args].concat())
}

fn built_in_json(args: &[&str]) -> Value {
    serde_json::from_str(&built_in(&[args, &["--json"]].concat())).expect("valid JSON")
}

/// The report with every run of spaces made one, so that the assertions do
/// not depend on column widths.
fn squeezed(report: &str) -> String {
    report
        .lines()
        .map(|line| line.split_whitespace().collect::<Vec<_>>().join(" "))
        .collect::<Vec<_>>()
        .join("\n")
}

fn close(a: f64, b: f64, relative: f64) -> bool {
    (a - b).abs() <= relative * b.abs()
}

fn number(value: &Value) -> f64 {
    value
        .as_f64()
        .unwrap_or_else(|| panic!("not a number: {value}"))
}

/// The goal called `name` of a report.
fn goal<'a>(report: &'a Value, name: &str) -> &'a Value {
    report["goals"]
        .as_array()
        .expect("goals is an array")
        .iter()
        .find(|g| g["name"] == name)
        .unwrap_or_else(|| panic!("no goal {name}: {report}"))
}

fn keys(value: &Value) -> Vec<&str> {
    let mut keys: Vec<&str> = value
        .as_object()
        .unwrap_or_else(|| panic!("not an object: {value}"))
        .keys()
        .map(String::as_str)
        .collect();
    keys.sort_unstable();
    keys
}

#[test]
fn the_pendulum_gives_the_tutorials_numbers() {
    let report = example_json(&["spring-pendulum"]);
    assert_eq!(report["example"], "spring-pendulum");
    assert_eq!(report["lesson"]["id"], "pendulum-example");
    assert_eq!(report["lesson"]["title"], "The spring-pendulum");
    let derived = &report["derived"];
    assert!(close(number(&derived["omega_n"]), 4.703190407, 1e-9));
    // The damper's c for ζ = 1, the tutorial's c_cr = 75.25104651 N·s/m.
    let critical = goal(&report, "c_critical");
    assert!(close(number(&critical["value"]), 75.25104651, 1e-9));
    assert_eq!(critical["unit"], "N·s/m");
    let design = goal(&report, "c_design");
    assert!(close(number(&design["value"]), 21.0820942, 1e-9));
    assert_eq!(design["unknown"], "c");
    assert_eq!(design["equation"], "env(3) = 0.0035");
    assert_eq!(
        design["description"],
        "c for an envelope of 0.0035 rad at t = 3 s"
    );
    assert!(design.get("error").is_none());
    // The equivalent system's c_cr is 2·√(k_eq·m_eq) = the damper's · (l/2)².
    let c_cr = number(&derived["c_cr"]);
    assert!(close(c_cr, 75.25104651 * 0.0625, 1e-9), "{c_cr}");
    assert_eq!(derived["units"]["c_cr"], "N·m·s/rad");
    // …and the damper's own, in the unit of c, is beside it as a number.
    let damper = number(&derived["c_cr_damper"]);
    assert!(close(damper, 75.25104651, 1e-9), "{damper}");
    assert_eq!(derived["units"]["c_cr_damper"], "N·s/m");
    assert_eq!(derived["regime"], "underdamped");
    let zeta = number(&derived["zeta"]);
    assert!(close(zeta, 0.625 / c_cr, 1e-12), "{zeta}");
    let omega_d = number(&derived["omega_d"]);
    assert!(close(
        omega_d,
        4.703190407 * (1.0 - zeta * zeta).sqrt(),
        1e-9
    ));
    let period = number(&derived["damped_period"]);
    assert!(close(period, 2.0 * std::f64::consts::PI / omega_d, 1e-12));
    assert!(number(&derived["settling_time"]) > 0.0);
    let roots = derived["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 2);
    // c_eq/(2·m_eq) = 0.625/(2·0.5).
    assert!(close(number(&roots[0]["re"]), -0.625, 1e-12));
    assert!(close(
        number(&roots[0]["im"]),
        -number(&roots[1]["im"]),
        1e-12
    ));
    assert!(close(number(&roots[0]["im"]).abs(), omega_d, 1e-9));
}

#[test]
fn the_pendulums_equivalent_system_shows_its_mapping_and_units() {
    let report = example_json(&["spring-pendulum"]);
    let equivalent = &report["equivalent"];
    assert_eq!(keys(equivalent), ["c", "k", "m", "v0", "x0"]);
    let m = &equivalent["m"];
    assert_eq!(m["name"], "m_eq");
    assert_eq!(m["expression"], "m*l^2");
    assert_eq!(m["symbolic"], "m·l²");
    assert_eq!(number(&m["value"]), 0.5);
    assert_eq!(m["unit"], "kg·m²");
    let k = &equivalent["k"];
    assert_eq!(k["symbolic"], "k·(l/2)² + m·g·l");
    assert!(close(
        number(&k["value"]),
        20.0 * 0.0625 + 2.0 * 9.81 * 0.5,
        1e-12
    ));
    assert_eq!(k["unit"], "N·m/rad");
    assert_eq!(equivalent["c"]["unit"], "N·m·s/rad");
    assert_eq!(equivalent["x0"]["unit"], "rad");
    assert_eq!(equivalent["v0"]["unit"], "rad/s");
    assert_eq!(number(&equivalent["x0"]["value"]), 0.175);
}

#[test]
fn json_keys_are_descriptive_and_complete() {
    let report = example_json(&["spring-pendulum"]);
    assert_eq!(
        keys(&report),
        [
            "derived",
            "equivalent",
            "example",
            "goals",
            "lesson",
            "parameters"
        ]
    );
    assert_eq!(keys(&report["lesson"]), ["id", "title"]);
    assert_eq!(
        keys(&report["derived"]),
        [
            "c_cr",
            "c_cr_damper",
            "damped_period",
            "decay_rate",
            "omega_d",
            "omega_n",
            "regime",
            "roots",
            "settling_time",
            "units",
            "zeta"
        ]
    );
    assert_eq!(report["derived"]["units"]["omega_n"], "rad/s");
    assert_eq!(report["derived"]["units"]["zeta"], "");
    let parameters = report["parameters"].as_array().unwrap();
    let names: Vec<&str> = parameters
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["m", "l", "k", "g", "c", "theta0", "theta_dot0"]);
    assert_eq!(
        keys(&parameters[0]),
        ["meaning", "name", "text", "unit", "value"]
    );
    assert_eq!(parameters[0]["unit"], "kg");
    assert_eq!(parameters[0]["meaning"], "mass of the bob");
    assert_eq!(number(&parameters[1]["value"]), 0.5);
    assert_eq!(
        keys(goal(&report, "c_design")),
        [
            "description",
            "equation",
            "name",
            "unit",
            "unknown",
            "value"
        ]
    );
    assert_eq!(
        keys(&report["equivalent"]["m"]),
        ["expression", "name", "symbolic", "unit", "value"]
    );
}

#[test]
fn the_bicycle_needs_c1_of_100_sqrt_30_and_says_its_units_are_not_given() {
    let report = example_json(&["bicycle-suspension"]);
    assert_eq!(report["lesson"]["id"], "bicycle-example");
    let c1_min = number(&goal(&report, "c1_min")["value"]);
    assert!(close(c1_min, 547.7225575, 1e-9), "{c1_min}");
    assert!(close(c1_min, 100.0 * 30f64.sqrt(), 1e-9), "{c1_min}");
    // The fixture's [model.equivalent] gives no units.
    assert_eq!(report["equivalent"]["c"]["unit"], Value::Null);
    assert_eq!(report["derived"]["units"]["c_cr"], Value::Null);
    assert_eq!(report["equivalent"]["c"]["symbolic"], "2·c1");
    assert_eq!(number(&report["equivalent"]["k"]["value"]), 100000.0);
    // c_cr = 2·√(2·k1·m) = 2·c1_min.
    assert!(close(
        number(&report["derived"]["c_cr"]),
        2.0 * c1_min,
        1e-9
    ));

    let shown = squeezed(&example(&["bicycle-suspension"]));
    assert!(shown.contains("c_eq = 2·c1 = 200.000\n"), "{shown}");
    assert!(
        shown.contains("c1_min = 547.723 N·s/m the smallest c1"),
        "{shown}"
    );
    assert!(
        shown.contains("they are in\nthe units of the model's coordinate"),
        "{shown}"
    );
}

#[test]
fn the_report_shows_each_quantity_with_symbol_value_and_unit() {
    let shown = squeezed(&example(&["spring-pendulum"]));
    let expected = [
        "spring-pendulum, from the lesson 'pendulum-example': The spring-pendulum",
        "at the lesson's starting parameters",
        "model parameters",
        "m = 2.000 kg mass of the bob",
        "c = 10.000 N·s/m damping coefficient of the damper at l/2",
        "θ0 = 0.175 rad initial angle θ(0)",
        "equivalent system: m_eq·ẍ + c_eq·ẋ + k_eq·x = 0, x(0) = x0_eq, ẋ(0) = v0_eq",
        "m_eq = m·l² = 0.500 kg·m²",
        "c_eq = c·(l/2)² = 0.625 N·m·s/rad",
        "k_eq = k·(l/2)² + m·g·l = 11.060 N·m/rad",
        "x0_eq = θ0 = 0.175 rad",
        "derived (of the equivalent system)",
        "ωn = 4.703 rad/s natural frequency √(k_eq/m_eq)",
        "ζ = 0.133 damping ratio c_eq/c_cr",
        "c_cr = 4.703 N·m·s/rad critical damping",
        "ωd = 4.661 rad/s damped natural frequency",
        "Td = 1.348 s damped period 2π/ωd",
        "ts = ",
        "λ1,2 = -0.625 ± 4.661j 1/s roots of m_eq·λ² + c_eq·λ + k_eq = 0",
        "regime: underdamped",
        "goals (solved at these parameters)",
        "c_critical = 75.251 N·s/m the damper's c for critical damping (ζ = 1, solved for c)",
        "c_design = 21.082 N·s/m c for an envelope of 0.0035 rad at t = 3 s (env(3) = 0.0035, solved for c)",
    ];
    for line in expected {
        assert!(shown.contains(line), "missing {line:?} in\n{shown}");
    }
    assert!(
        !shown.contains("units of the model's coordinate"),
        "{shown}"
    );
}

#[test]
fn set_changes_a_model_parameter_and_the_goals_follow() {
    let report = example_json(&["spring-pendulum", "--set", "c=21.08"]);
    let c = &report["parameters"][4];
    assert_eq!(
        (c["name"].as_str(), c["text"].as_str()),
        (Some("c"), Some("21.08"))
    );
    assert_eq!(number(&c["value"]), 21.08);
    assert!(close(
        number(&report["equivalent"]["c"]["value"]),
        21.08 * 0.0625,
        1e-12
    ));
    // c is the goals' unknown: they do not depend on its current value.
    assert!(close(
        number(&goal(&report, "c_design")["value"]),
        21.0820942,
        1e-9
    ));

    // Several, with expressions over the other parameters.
    let report = example_json(&[
        "spring-pendulum",
        "--set",
        "theta0=10*pi/180",
        "--set",
        "l = 2*0.5",
    ]);
    let theta0 = number(&report["equivalent"]["x0"]["value"]);
    assert!(close(theta0, 10.0 * std::f64::consts::PI / 180.0, 1e-15));
    assert_eq!(number(&report["equivalent"]["m"]["value"]), 2.0);

    let shown = squeezed(&example(&["spring-pendulum", "--set", "c=21.08"]));
    assert!(shown.contains("with c=21.08\n"), "{shown}");
    assert!(shown.contains("c = 21.080 N·s/m"), "{shown}");
}

#[test]
fn a_goal_without_a_solution_says_why() {
    // With θ0 = 0.001 rad the envelope is below 0.0035 rad for every c.
    let report = example_json(&["spring-pendulum", "--set", "theta0=0.001"]);
    let design = goal(&report, "c_design");
    assert_eq!(design["value"], Value::Null);
    let error = design["error"].as_str().expect("an error");
    assert!(
        error.starts_with("no c between 1 and 70 N·s/m makes env(3) = 0.0035"),
        "{error}"
    );
    assert!(close(
        number(&goal(&report, "c_critical")["value"]),
        75.25104651,
        1e-9
    ));

    let shown = squeezed(&example(&["spring-pendulum", "--set", "theta0=0.001"]));
    assert!(
        shown.contains("c_design has no value: no c between 1 and 70 N·s/m"),
        "{shown}"
    );
}

#[test]
fn a_regime_without_oscillation_shows_none_and_null() {
    let report = example_json(&["spring-pendulum", "--set", "c=500"]);
    let derived = &report["derived"];
    assert_eq!(derived["regime"], "overdamped");
    assert_eq!(derived["omega_d"], Value::Null);
    assert_eq!(derived["damped_period"], Value::Null);
    assert_eq!(number(&derived["roots"][0]["im"]), 0.0);
    let shown = squeezed(&example(&["spring-pendulum", "--set", "c=500"]));
    assert!(
        shown.contains("ωd = none: the motion does not oscillate"),
        "{shown}"
    );
    assert!(shown.contains("regime: overdamped"), "{shown}");
}

#[test]
fn list_names_each_example_with_its_lesson() {
    assert_eq!(
        squeezed(&example(&["list"])),
        "spring-pendulum pendulum-example The spring-pendulum\n\
         bicycle-suspension bicycle-example The bicycle suspension"
    );
    let listed = example_json(&["list"]);
    assert_eq!(
        listed,
        serde_json::json!([
            {"name": "spring-pendulum", "lesson": "pendulum-example", "title": "The spring-pendulum"},
            {"name": "bicycle-suspension", "lesson": "bicycle-example", "title": "The bicycle suspension"},
        ])
    );
}

#[test]
fn list_says_which_examples_have_no_lesson() {
    // The good fixtures have a bicycle but no pendulum.
    let output = zeta(&["--lessons", GOOD, "example", "list"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let shown = squeezed(&stdout(&output));
    let lines: Vec<&str> = shown.lines().collect();
    assert_eq!(lines.len(), 2, "{shown}");
    assert!(
        lines[0].starts_with(&format!(
            "spring-pendulum (no lesson: none of the lessons of {GOOD} has a model of kind 'spring-pendulum'"
        )),
        "{shown}"
    );
    assert_eq!(
        lines[1],
        "bicycle-suspension bicycle Listed third: a bicycle suspension"
    );
    let json = zeta(&["--lessons", GOOD, "example", "list", "--json"]);
    let listed: Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(listed[0]["lesson"], Value::Null);
    assert_eq!(listed[0]["title"], Value::Null);
    assert_eq!(listed[1]["lesson"], "bicycle");
}

#[test]
fn bad_names_and_missing_lessons_are_one_line_with_exit_2() {
    assert_eq!(
        bad(&["example"]),
        "zeta: example: give list or an example's name (spring-pendulum, bicycle-suspension)"
    );
    assert_eq!(
        bad(&["--lessons", EXAMPLES, "example", "pendulum"]),
        "zeta: no example 'pendulum'; the examples are: spring-pendulum, bicycle-suspension (or list)"
    );
    assert_eq!(
        bad(&["--lessons", GOOD, "example", "spring-pendulum"]),
        format!(
            "zeta: no lesson has a model of kind 'spring-pendulum' in the lessons of {GOOD}: give a folder with one, zeta --lessons DIR example spring-pendulum"
        )
    );
    let missing = bad(&["--lessons", "/no/such/folder", "example", "list"]);
    assert!(
        missing.starts_with("zeta: the lessons have 1 problem(s), the first: /no/such/folder"),
        "{missing}"
    );
    let broken = format!("{EXAMPLES}/broken");
    let problems = bad(&["--lessons", &broken, "example", "spring-pendulum"]);
    assert!(
        problems.starts_with("zeta: the lessons have 3 problem(s)"),
        "{problems}"
    );
    let extra = bad(&[
        "--lessons",
        EXAMPLES,
        "example",
        "spring-pendulum",
        "bicycle-suspension",
    ]);
    assert!(extra.contains("unexpected argument"), "{extra}");
}

#[test]
fn bad_settings_name_the_parameter() {
    let pendulum = |set: &str| {
        bad(&[
            "--lessons",
            EXAMPLES,
            "example",
            "spring-pendulum",
            "--set",
            set,
        ])
    };
    assert_eq!(pendulum("c"), "zeta: --set: expected NAME=EXPR, got 'c'");
    assert_eq!(
        pendulum("q=1"),
        "zeta: --set: no parameter 'q' here; the parameters are m, l, k, g, c, theta0, theta_dot0"
    );
    assert_eq!(
        pendulum("c=kk"),
        "zeta: --set: c: unknown name 'kk' at column 1"
    );
    assert_eq!(
        pendulum("c=1/0"),
        "zeta: --set: c: division by zero at column 2"
    );
    assert_eq!(pendulum("c=c"), "zeta: --set: c refers to itself");
    assert!(pendulum("c=").starts_with("zeta: --set: c: "));
    assert!(pendulum("c= ").starts_with("zeta: --set: c: "));
    assert_eq!(
        pendulum("m=-1"),
        "zeta: --set: m_eq = m*l^2 must be greater than 0, got −0.25"
    );
    assert!(pendulum("k=-1000").starts_with("zeta: --set: k_eq = "));
    // The model's own rules, as `zeta simulate` refuses by them.
    assert_eq!(
        pendulum("c=-5"),
        "zeta: --set: c must be at least 0 N·s/m (a damper only dissipates), got -5"
    );
    assert_eq!(
        bad(&["--lessons", EXAMPLES, "example", "list", "--set", "c=1"]),
        "zeta: --set: sets a parameter of one example's model: zeta example NAME --set NAME=EXPR"
    );
}

#[test]
fn help_shows_the_usage_and_examples() {
    let output = zeta(&["example", "--help"]);
    assert_eq!(output.status.code(), Some(0));
    let help = stdout(&output);
    assert!(help.contains("zeta example list [--json]"), "{help}");
    assert!(
        help.contains("zeta example spring-pendulum --set c=21.08 --json"),
        "{help}"
    );
    assert!(help.contains("--set <NAME=EXPR>"), "{help}");
}

#[test]
fn equivalent_units_are_checked_like_the_rest_of_a_lesson() {
    let good = zeta(&["check-lessons", EXAMPLES]);
    assert_eq!(good.status.code(), Some(0), "{}", stderr(&good));
    let broken = format!("{EXAMPLES}/broken");
    let output = zeta(&["check-lessons", &broken]);
    assert_eq!(output.status.code(), Some(2));
    let shown = stderr(&output).replace(&format!("{broken}/"), "");
    assert_eq!(
        shown,
        "bad-units.toml:58:42: unknown field `kk`, expected one of `m`, `c`, `k`, `x0`, `v0`\n\
         blank-unit.toml:58:15: the unit of m_eq must be one line of text, e.g. \"kg·m²\" (leave it out if it is not known)\n\
         blank-unit.toml:58:24: the unit of c_eq must be one line of text, e.g. \"kg·m²\" (leave it out if it is not known)\n\
         zeta: 3 problems in the lesson files\n"
    );
}

#[test]
fn the_built_in_lessons_have_both_examples() {
    let listed = built_in_json(&["list"]);
    let names: Vec<&str> = listed
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["spring-pendulum", "bicycle-suspension"]);
    for example in listed.as_array().unwrap() {
        assert!(example["lesson"].is_string(), "{example}");
        assert!(example["title"].is_string(), "{example}");
    }
}

#[test]
fn the_built_in_pendulum_gives_the_tutorials_numbers() {
    let report = built_in_json(&["spring-pendulum"]);
    let derived = &report["derived"];
    assert!(close(number(&derived["omega_n"]), 4.703190407, 1e-9));
    let design = goal(&report, "c_design");
    assert!(
        close(number(&design["value"]), 21.0820942, 1e-9),
        "{design}"
    );
    assert_eq!(design["unit"], "N·s/m");
    // The tutorial's c_cr is the damper's: the equivalent c_cr over (l/2)².
    let l = report["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "l")
        .map(|p| number(&p["value"]))
        .expect("the pendulum has a length l");
    let damper = number(&derived["c_cr"]) / (l / 2.0).powi(2);
    assert!(close(damper, 75.25104651, 1e-9), "{damper}");
    assert_eq!(report["equivalent"]["m"]["unit"], "kg·m²");
    assert_eq!(report["equivalent"]["m"]["symbolic"], "m·l²");
    assert_eq!(derived["units"]["c_cr"], report["equivalent"]["c"]["unit"]);
    assert_eq!(derived["regime"], "underdamped");
}

#[test]
fn the_built_in_bicycle_needs_c1_of_100_sqrt_30() {
    let report = built_in_json(&["bicycle-suspension"]);
    let c1_min = number(&goal(&report, "c1_min")["value"]);
    assert!(close(c1_min, 547.7225575, 1e-9), "{c1_min}");
    assert!(close(c1_min, 100.0 * 30f64.sqrt(), 1e-9), "{c1_min}");
    assert_eq!(report["equivalent"]["c"]["unit"], "N·s/m");
    let shown = squeezed(&built_in(&["bicycle-suspension"]));
    assert!(shown.contains("c1_min = 547.723 N·s/m"), "{shown}");
    assert!(
        !shown.contains("units of the model's coordinate"),
        "{shown}"
    );
}

#[test]
fn the_pendulums_text_shows_the_dampers_critical_coefficient_beside_the_equivalent() {
    let text = success(&["example", "spring-pendulum"]);
    assert!(text.contains("c_cr  = 4.703 N·m·s/rad"), "{text}");
    assert!(
        text.contains("c_cr  = 75.251 N·s/m         the damper's c for ζ = 1"),
        "{text}"
    );
    // The bicycle has no parameter c: its c_cr is already the pair's.
    let report: Value =
        serde_json::from_str(&success(&["example", "bicycle-suspension", "--json"])).unwrap();
    assert!(report["derived"].get("c_cr_damper").is_none());
}
