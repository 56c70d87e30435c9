//! The headless command line as scripts see it: the `zeta` binary's output,
//! exit status and error lines (DESIGN.md, "Interfaces others rely on").

mod common;

use serde_json::Value;
use zeta::physics::{Params, Response};

use common::cli::{assert_bad_input_names, stderr, stdout, success, zeta};

fn solve_json(args: &[&str]) -> Value {
    let text = success(&[&["solve", "--json"], args].concat());
    serde_json::from_str(&text).expect("one JSON object")
}

#[test]
fn solve_json_has_every_contracted_key() {
    let json = solve_json(&[]);
    for key in [
        "m", "c", "k", "x0", "v0", "omega_n", "zeta", "c_cr", "omega_d", "regime", "roots",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    assert_eq!(json["m"], 0.1);
    assert_eq!(json["c"], 0.5);
    assert_eq!(json["k"], 40.0);
    assert_eq!(json["x0"], 0.1);
    assert_eq!(json["v0"], 10.0);
    assert_eq!(json["omega_n"], 20.0);
    assert_eq!(json["c_cr"], 4.0);
    assert_eq!(json["zeta"], 0.125);
    assert_eq!(json["regime"], "underdamped");
    let omega_d = json["omega_d"].as_f64().unwrap();
    assert!((omega_d - 19.84313483298443).abs() < 1e-13);
    let roots = json["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 2);
    assert_eq!(roots[0]["re"], -2.5);
    assert!((roots[0]["im"].as_f64().unwrap() + omega_d).abs() < 1e-13);
    assert!((roots[1]["im"].as_f64().unwrap() - omega_d).abs() < 1e-13);
}

#[test]
fn solve_json_names_every_regime() {
    let cases = [
        ("0", "undamped", true),
        ("0.5", "underdamped", true),
        ("4", "critically damped", false),
        ("2*sqrt(k*m)", "critically damped", false),
        ("8", "overdamped", false),
        ("-0.5", "unstable", true),
    ];
    for (c, regime, oscillates) in cases {
        let json = solve_json(&["--c", c]);
        assert_eq!(json["regime"], regime, "c = {c}");
        assert_eq!(json["omega_d"].is_null(), !oscillates, "c = {c}");
        for root in json["roots"].as_array().unwrap() {
            assert!(root["re"].is_number() && root["im"].is_number());
        }
    }
    assert_eq!(solve_json(&["--c", "8"])["zeta"], 2.0);
    assert_eq!(solve_json(&["--c", "2*sqrt(k*m)"])["zeta"], 1.0);
}

#[test]
fn solve_at_the_critical_case_prints_the_exact_roots_and_shows_the_double_root() {
    // c = 4 with m = 0.1 is 2^-50 short of critical (c² − 4km = −2^-50 of
    // the f64 inputs): the roots are −20 ∓ jωd, ωd = 2^-25/(2m) = 1.49e-7.
    let omega_d = 2.0_f64.powi(-25) / (2.0 * 0.1);
    for c in ["4", "2*sqrt(k*m)"] {
        let json = solve_json(&["--c", c]);
        assert_eq!(json["regime"], "critically damped", "c = {c}");
        let roots = json["roots"].as_array().unwrap();
        for (root, sign) in roots.iter().zip([-1.0, 1.0]) {
            assert_eq!(root["re"].as_f64(), Some(-20.0), "c = {c}");
            let im = root["im"].as_f64().unwrap();
            assert!(
                (im - sign * omega_d).abs() <= 1e-13 * omega_d,
                "c = {c}: {im}"
            );
        }
        let text = success(&["solve", "--c", c]);
        for symbol in ["λ1", "λ2"] {
            let line = text
                .lines()
                .find(|line| line.trim_start().starts_with(symbol))
                .unwrap();
            assert!(
                line.contains("= -20.000 1/s") && line.contains("within 1e-9 of critical"),
                "c = {c}: {line}"
            );
        }
    }
    // Typed values 6e-10 above critical: two real roots −σ(1 ± √(ζ² − 1)),
    // 3.5e-5 of σ apart (from tools/gen_reference.py at 60 digits).
    let json = solve_json(&[
        "--m",
        "123.9996",
        "--k",
        "0.3212781",
        "--c",
        "12.62352659704348",
    ]);
    assert_eq!(json["regime"], "critically damped");
    let want = [-0.05090324440099346, -0.05089971784278377];
    for (root, want) in json["roots"].as_array().unwrap().iter().zip(want) {
        let re = root["re"].as_f64().unwrap();
        assert!(
            (re - want).abs() <= 1e-13 * want.abs(),
            "{re} against {want}"
        );
        assert_eq!(root["im"], 0.0);
    }
}

/// The figure row `label` of a text or Markdown report.
fn figure_row<'a>(report: &'a str, label: &str) -> &'a str {
    report
        .lines()
        .find(|line| {
            line.trim_start()
                .trim_start_matches("| ")
                .starts_with(label)
        })
        .unwrap_or_else(|| panic!("no {label} row in {report}"))
}

#[test]
fn solve_gives_the_reason_peak_and_overshoot_are_absent() {
    let growing = "not defined (c < 0: the motion grows without bound)";
    let cases: [(&[&str], &str, &str); 4] = [
        (&["--c", "-0.5"], growing, growing),
        (&["--c", "-8"], growing, growing),
        (
            &["--x0", "0", "--v0", "0"],
            "none (at rest: x0 = v0 = 0)",
            "none (at rest: x0 = v0 = 0)",
        ),
        (
            &["--c", "8", "--v0", "0"],
            "0.100 m at t = 0.000 s",
            "none (x never crosses 0)",
        ),
    ];
    for (args, peak, overshoot) in cases {
        for format in ["text", "markdown"] {
            let report = success(&[&["solve", "--format", format], args].concat());
            assert!(
                figure_row(&report, "peak").contains(peak),
                "{args:?} {format}"
            );
            assert!(
                figure_row(&report, "overshoot").contains(overshoot),
                "{args:?} {format}"
            );
        }
    }
}

#[test]
fn render_help_says_parameters_default_to_the_lesson_values() {
    let options = [
        "--m <EXPR>",
        "--c <EXPR>",
        "--k <EXPR>",
        "--x0 <EXPR>",
        "--v0 <EXPR>",
    ];
    let option_line = |help: &str, option: &str| -> String {
        let line = help
            .lines()
            .find(|line| line.trim_start().starts_with(option));
        line.unwrap_or_else(|| panic!("no {option} in {help}"))
            .to_string()
    };
    let render = success(&["render", "--help"]);
    for option in options {
        let line = option_line(&render, option);
        assert!(line.ends_with("[default: the lesson's value]"), "{line}");
    }
    for command in ["solve", "response", "plot"] {
        let help = success(&[command, "--help"]);
        assert!(
            option_line(&help, "--c <EXPR>").ends_with("[default: 0.5]"),
            "{command}"
        );
        assert!(
            option_line(&help, "--v0 <EXPR>").ends_with("[default: 10]"),
            "{command}"
        );
    }
}

#[test]
fn solve_report_shows_each_quantity_with_its_unit() {
    let output = zeta(&["solve"]);
    assert!(output.status.success());
    let text = stdout(&output);
    for line in [
        "ωn    = 20.000 rad/s",
        "c_cr  = 4.000 N·s/m",
        "ζ     = 0.125",
        "ωd    = 19.843 rad/s",
        "regime: underdamped",
        "x(t) = A·e^(−ζωn·t)·sin(ωd·t + φ)",
        "= 0.526·e^(-2.5·t)·sin(19.843·t + 0.191) m",
        "settling time (2 %)",
        "rule of thumb 4/(ζωn) = 1.600 s",
    ] {
        assert!(text.contains(line), "missing {line:?} in\n{text}");
    }
}

#[test]
fn response_csv_follows_the_contract_to_the_letter() {
    let output = zeta(&["response", "--t-end", "0.7", "--samples", "8"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,x,v,a"));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 8);
    let response = Response::new(&Params::REFERENCE);
    for (i, row) in rows.iter().enumerate() {
        let t = i as f64 * 0.7 / 7.0;
        let s = response.state(t);
        // Shortest round-trip form of the very values the library computes.
        assert_eq!(*row, format!("{t},{},{},{}", s.x, s.v, s.a));
    }
    assert!(rows[7].starts_with("0.7,"), "the last sample is exactly T");
}

#[test]
fn response_json_holds_the_same_samples() {
    let output = zeta(&[
        "response",
        "--t-end",
        "1",
        "--samples",
        "3",
        "--format",
        "json",
        "--method",
        "expm",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(json["method"], "expm");
    assert_eq!(json["params"]["k"], 40.0);
    let samples = json["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 3);
    assert_eq!(samples[1]["t"], 0.5);
    let exact = Response::new(&Params::REFERENCE).state(0.5);
    assert!((samples[1]["x"].as_f64().unwrap() - exact.x).abs() < 1e-12);
}

#[test]
fn response_methods_agree() {
    let run = |method: &str| {
        let output = zeta(&[
            "response",
            "--c",
            "8",
            "--t-end",
            "0.5",
            "--samples",
            "11",
            "--method",
            method,
        ]);
        assert!(output.status.success(), "{}", stderr(&output));
        stdout(&output)
            .lines()
            .skip(1)
            .map(|row| {
                row.split(',')
                    .map(|v| v.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
    };
    let (exact, expm, rk45) = (run("exact"), run("expm"), run("rk45"));
    for ((e, m), r) in exact.iter().zip(&expm).zip(&rk45) {
        assert_eq!(e[0], m[0]);
        assert_eq!(e[0], r[0]);
        assert!(
            (e[1] - m[1]).abs() < 1e-12 && (e[1] - r[1]).abs() < 1e-9,
            "{e:?} {m:?} {r:?}"
        );
    }
}

#[test]
fn bad_input_is_one_line_naming_the_parameter_and_exit_status_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["solve", "--m", "0"], "--m"),
        (&["solve", "--m", "-1"], "--m"),
        (&["solve", "--k", "0"], "--k"),
        (&["solve", "--k", "-40"], "--k"),
        (&["solve", "--c", "kk*2"], "--c"),
        (&["solve", "--c", " "], "--c"),
        (&["solve", "--c", ""], "--c"),
        (&["solve", "--c", "1/0"], "--c"),
        (&["solve", "--x0", "sqrt(-1)"], "--x0"),
        (&["solve", "--v0", "1e999"], "--v0"),
        (&["solve", "--c", "c+1"], "--c"),
        (&["solve", "--m", "k", "--k", "m"], "--m"),
        (&["solve", "--c", "((1"], "--c"),
        (&["solve", "--c", "1e60"], "--c"),
        (&["solve", "--json", "--k", "nan"], "--k"),
        (&["response", "--samples", "1"], "--samples"),
        (&["response", "--samples", "abc"], "--samples"),
        (&["response", "--samples", "-3"], "--samples"),
        (&["response", "--t-end", "0"], "--t-end"),
        (&["response", "--t-end", "-1"], "--t-end"),
        (&["response", "--t-end", "inf"], "--t-end"),
        (&["response", "--c", "-5", "--t-end", "1000"], "--t-end"),
        (&["response", "--method", "euler"], "--method"),
        (&["response", "--format", "xml"], "--format"),
        (&["plot", "--t-end", "x"], "--t-end"),
        (&["plot", "--width", "wide"], "--width"),
        (&["solve", "--mass", "1"], "--mass"),
        (&["transmogrify"], "transmogrify"),
    ];
    assert_bad_input_names(cases);
}

#[test]
fn expression_errors_say_where() {
    let output = zeta(&["solve", "--c", "2*sqrt(kk*m)"]);
    assert_eq!(
        stderr(&output).trim(),
        "zeta: --c: unknown name 'kk' at column 8"
    );
    let output = zeta(&["solve", "--c", "kk"]);
    assert_eq!(
        stderr(&output).trim(),
        "zeta: --c: unknown name 'kk' at column 1"
    );
}

#[test]
fn every_subcommand_has_help_with_an_example() {
    for command in ["solve", "response", "plot"] {
        let output = zeta(&[command, "--help"]);
        assert!(output.status.success());
        let text = stdout(&output);
        assert!(
            text.contains("Examples:") && text.contains("zeta "),
            "{command}: {text}"
        );
    }
    let output = zeta(&["--help"]);
    assert!(stdout(&output).contains("solve") && stdout(&output).contains("PARAMS"));
}

#[test]
fn plot_has_a_caption_and_the_requested_size() {
    let output = zeta(&["plot", "--t-end", "2", "--width", "40", "--height", "10"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].contains("ζ = 0.125") && lines[0].contains("underdamped"));
    assert!(lines[0].contains("envelope"));
    // Caption, 10 rows of chart, the time axis labels.
    assert_eq!(lines.len(), 12, "{text}");
    assert!(lines[1].ends_with(" m") && lines[11].contains("2 s"));
    assert!(lines[1..11].iter().all(|l| l.chars().count() <= 40 + 12));
    let overdamped = stdout(&zeta(&["plot", "--c", "8"]));
    assert!(overdamped.lines().next().unwrap().contains("overdamped"));
    assert!(!overdamped.contains("envelope"));
}

/// 3.2e8 periods in 158 dot columns: sampled, they aliased into two slow
/// false waves; the chart draws the band ±A they fill instead, and says so.
#[test]
fn an_oscillation_faster_than_the_chart_is_drawn_as_its_band() {
    for t_end in ["1e6", "1e8"] {
        let text = success(&[
            "plot", "--c", "0", "--t-end", t_end, "--width", "40", "--height", "10",
        ]);
        let lines: Vec<&str> = text.lines().collect();
        assert!(
            lines[0].ends_with("periods, too many to draw one by one: the band ±A they fill"),
            "{text}"
        );
        // The rows inside the band are full, in every column of dots.
        for row in &lines[2..9] {
            let plot: String = row.chars().take(39).collect();
            assert_eq!(plot, "⣿".repeat(39), "t-end {t_end}:\n{text}");
        }
    }
    let decaying = success(&["plot", "--t-end", "1e3", "--width", "40", "--height", "10"]);
    assert!(
        decaying
            .lines()
            .next()
            .unwrap()
            .contains("the band ±A·e^(−ζωn·t) they fill"),
        "{decaying}"
    );
    let resolved = success(&[
        "plot", "--c", "0", "--t-end", "2", "--width", "40", "--height", "10",
    ]);
    assert!(!resolved.contains("band"), "{resolved}");
}

#[test]
fn plot_sizes_outside_the_documented_range_are_refused() {
    for (w, h, option) in [
        ("0", "0", "--width"),
        ("16", "20", "--width"),
        ("5000", "2", "--width"),
        ("17", "1", "--height"),
        ("0", "100000", "--width"),
        ("80", "100000", "--height"),
    ] {
        let line = common::cli::bad(&["plot", "--width", w, "--height", h]);
        assert!(line.contains(option), "{w}×{h}: {line}");
    }
    for (w, h) in [("17", "2"), ("1000", "500")] {
        let output = zeta(&["plot", "--width", w, "--height", h]);
        assert!(output.status.success(), "{w}×{h}: {}", stderr(&output));
    }
    let at_rest = zeta(&["plot", "--x0", "0", "--v0", "0"]);
    assert!(at_rest.status.success(), "{}", stderr(&at_rest));
}

/// `zeta ARGS` run by a shell with stdout redirected by `redirect`.
#[cfg(unix)]
fn with_stdout(args: &str, redirect: &str) -> std::process::Output {
    let script = format!("exec \"$0\" {args} {redirect}");
    common::cli::within_deadline(
        std::process::Command::new("sh")
            .args(["-c", &script, env!("CARGO_BIN_EXE_zeta")])
            .stdin(std::process::Stdio::null()),
    )
}

#[cfg(unix)]
#[test]
fn a_closed_stdout_is_a_failure_to_write_like_a_full_disk() {
    for args in ["solve", "response --t-end 1", "lessons", "plot"] {
        let output = with_stdout(args, ">&-");
        assert_eq!(output.status.code(), Some(1), "{args}");
        assert_eq!(
            stderr(&output),
            "zeta: cannot write the output: stdout is closed\n",
            "{args}"
        );
    }
    // Bad input is still bad input, and /dev/null is a place to write to.
    assert_eq!(with_stdout("solve --c x", ">&-").status.code(), Some(2));
    assert_eq!(with_stdout("solve", ">/dev/null").status.code(), Some(0));
    assert_eq!(
        with_stdout("solve", "<>/dev/null >&0").status.code(),
        Some(0)
    );
}

#[test]
fn a_number_may_start_with_its_decimal_point_as_it_may_end_with_it() {
    let leading = success(&["solve", "--c", ".5", "--json"]);
    let trailing = success(&["solve", "--c", "0.5", "--json"]);
    assert_eq!(leading, trailing);
    assert!(success(&["solve", "--c", "5.", "--json"]).contains("\"c\": 5.0"));
}
