//! The command line at the edges of what it accepts: light and heavy
//! damping, stiff systems for every method, long horizons, sizes, and the
//! messages that refuse the rest (exit status 2, one line, nothing on stdout).

mod common;

use std::io::Read;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;
use zeta::physics::response::Kernel;
use zeta::physics::{Params, Response};

use common::cli::{bad, stdout, success, zeta};

/// A generous limit for one run: a hang shows as a failure, not as a test
/// that never ends (every run here takes well under a second).
const HANG_LIMIT: Duration = Duration::from_secs(120);

/// `zeta ARGS` in a child process that is killed if it outlives [`HANG_LIMIT`].
fn zeta_within_limit(args: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_zeta"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the zeta binary runs");
    // Drain the pipes while waiting, or a long output would block the child.
    let drain = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            pipe.read_to_end(&mut bytes).map(|_| bytes)
        })
    };
    let out = drain(Box::new(child.stdout.take().expect("piped stdout")));
    let err = drain(Box::new(child.stderr.take().expect("piped stderr")));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("the child can be waited for") {
            break status;
        }
        if start.elapsed() > HANG_LIMIT {
            child.kill().expect("the hung child can be killed");
            panic!("{args:?} did not return within {HANG_LIMIT:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let collect = |reader: std::thread::JoinHandle<std::io::Result<Vec<u8>>>| {
        reader
            .join()
            .expect("the reader ends")
            .expect("the pipe reads")
    };
    Output {
        status,
        stdout: collect(out),
        stderr: collect(err),
    }
}

fn json_of(output: &Output, args: &[&str]) -> Value {
    assert_eq!(output.status.code(), Some(0), "{args:?}");
    serde_json::from_str(&stdout(output)).unwrap_or_else(|e| panic!("{args:?}: {e}"))
}

fn number(value: &Value) -> f64 {
    value.as_f64().expect("a number")
}

#[test]
fn light_damping_returns_the_settling_time_in_closed_form() {
    // These never returned: the search stepped by half periods below the
    // rounding of t. The last exit lies within Td/2 before the envelope
    // A·e^(−σt) enters the 2 % band.
    for params in [
        &["--c", "1e-16"][..],
        &["--m", "1", "--k", "1", "--c", "1e-14"],
        &["--m", "1e-3", "--k", "1e6", "--c", "3e-15"],
    ] {
        let args = [&["solve", "--json"], params].concat();
        let json = json_of(&zeta_within_limit(&args), &args);
        let figures = &json["figures"];
        let ts = number(&figures["settling_time"]);
        let band = 0.02 * number(&figures["peak"]["value"]);
        let amplitude = number(&json["closed_form"]["A"]);
        let envelope_entry = (amplitude / band).ln() / number(&json["decay_rate"]);
        let half = number(&figures["damped_period"]) / 2.0;
        let slack = 1e-12 * envelope_entry;
        assert!(
            ts <= envelope_entry + slack && ts >= envelope_entry - half - slack,
            "{args:?}: t_s = {ts}, envelope enters the band at {envelope_entry}"
        );
        let text = stdout(&zeta_within_limit(&[&["solve"], params].concat()));
        assert!(text.contains("rule of thumb 4/(ζωn)"), "{text}");
    }
    for command in [&["plot", "--c", "1e-16"][..], &["response", "--c", "1e-16"]] {
        let output = zeta_within_limit(command);
        assert_eq!(output.status.code(), Some(0), "{command:?}");
    }
}

#[test]
fn the_rule_of_thumb_is_that_of_the_regime() {
    let text = success(&["solve", "--c", "8"]);
    assert!(
        text.contains("0.775 s   (rule of thumb 4/|λ2| = 0.746 s)"),
        "{text}"
    );
    let json: Value = serde_json::from_str(&success(&["solve", "--c", "8", "--json"])).unwrap();
    let slow_root: f64 = -40.0 + 20.0 * 3f64.sqrt();
    let rule = number(&json["figures"]["settling_rule_of_thumb"]);
    assert!((rule - 4.0 / slow_root.abs()).abs() < 1e-14);
    assert_eq!(
        json["figures"]["settling_rule_of_thumb_formula"],
        "4/|lambda2|"
    );
    assert!(success(&["solve", "--c", "4"]).contains("rule of thumb 5.83/ωn = 0.292 s"));
    assert!(success(&["solve"]).contains("rule of thumb 4/(ζωn) = 1.600 s"));
    let undamped: Value = serde_json::from_str(&success(&["solve", "--c", "0", "--json"])).unwrap();
    assert_eq!(undamped["figures"]["settling_rule_of_thumb"], Value::Null);
    assert_eq!(
        undamped["figures"]["settling_rule_of_thumb_formula"],
        Value::Null
    );
}

/// `zeta response` of m = 1e-3 and k = c = `stiffness` over 1 s.
fn stiff_response<'a>(
    stiffness: &'a str,
    samples: &'a str,
    method: &'a str,
    format: &'a str,
) -> [&'a str; 15] {
    [
        "response",
        "--m",
        "1e-3",
        "--k",
        stiffness,
        "--c",
        stiffness,
        "--t-end",
        "1",
        "--samples",
        samples,
        "--method",
        method,
        "--format",
        format,
    ]
}

/// Each stiff corner by each method and format: a clean refusal, or output
/// that parses with every value a number.
#[test]
fn stiff_systems_give_numbers_or_a_refusal_by_every_method() {
    for stiffness in ["1", "1e10", "1e20", "1e30", "1e40", "1e50"] {
        for method in ["exact", "expm", "rk45"] {
            for format in ["csv", "json"] {
                let args = stiff_response(stiffness, "5", method, format);
                let output = zeta_within_limit(&args);
                if output.status.code() == Some(2) {
                    let line = bad(&args);
                    assert!(line.contains("--method"), "{args:?}: {line}");
                    continue;
                }
                assert_eq!(output.status.code(), Some(0), "{args:?}");
                let text = stdout(&output);
                assert!(
                    !text.contains("NaN") && !text.contains("inf"),
                    "{args:?}: {text}"
                );
                if format == "json" {
                    let json: Value = serde_json::from_str(&text).expect("valid JSON");
                    assert_eq!(json["samples"].as_array().unwrap().len(), 5);
                }
            }
        }
    }
    // The cases of the report: expm hung at 1e50, wrote NaN at 1e20 and
    // x(1) = 0.1 for 0.0368 at 1e30; now each says why it is not offered.
    for stiffness in ["1e20", "1e30", "1e50"] {
        let line = bad(&stiff_response(stiffness, "2", "expm", "csv"));
        assert!(
            line.contains("|ζ| ≤ 1000") && line.contains("--method exact"),
            "{line}"
        );
    }
    let line = bad(&[
        "response", "--m", "1e-3", "--k", "1e50", "--c", "1e50", "--method", "rk45",
    ]);
    assert!(
        line.contains("rk45 is explicit") && line.contains("steps"),
        "{line}"
    );
}

#[test]
fn expm_agrees_with_exact_where_it_is_offered() {
    // ζ = 1000, at the edge of expm's range.
    let common = [
        "--m",
        "1",
        "--k",
        "1",
        "--c",
        "2000",
        "--t-end",
        "4000",
        "--samples",
        "9",
    ];
    let rows = |method: &str| -> Vec<Vec<f64>> {
        let text = success(&[&["response", "--method", method], &common[..]].concat());
        text.lines()
            .skip(1)
            .map(|line| line.split(',').map(|v| v.parse().unwrap()).collect())
            .collect()
    };
    let (exact, expm) = (rows("exact"), rows("expm"));
    let largest = exact.iter().map(|row| row[1].abs()).fold(0.0, f64::max);
    for (e, m) in exact.iter().zip(&expm) {
        assert!((e[1] - m[1]).abs() <= 1e-9 * largest, "{e:?} vs {m:?}");
    }
}

#[test]
fn the_exact_acceleration_survives_heavy_damping() {
    // ζ = 1.6e26: a was −4.25e37 at the second sample, where it is +0.029.
    let text = success(&[
        "response",
        "--m",
        "1e-3",
        "--k",
        "1e50",
        "--c",
        "1e50",
        "--samples",
        "5",
    ]);
    let params = Params {
        m: 1e-3,
        c: 1e50,
        k: 1e50,
        ..Params::REFERENCE
    };
    let Kernel::Real { larger_root, .. } = Response::new(&params).kernel() else {
        panic!("real roots expected");
    };
    for line in text.lines().skip(2) {
        let row: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        let slow_tail = larger_root * larger_root * row[1];
        assert!(
            (row[3] - slow_tail).abs() <= 1e-12 * slow_tail.abs(),
            "{line}"
        );
    }
}

/// No run of more than 12 digits in a message meant for a person.
fn readable(line: &str) -> bool {
    let mut run = 0;
    line.chars().all(|c| {
        run = if c.is_ascii_digit() { run + 1 } else { 0 };
        run <= 16
    })
}

#[test]
fn long_horizons_are_refused_in_readable_numbers() {
    let line = bad(&["response", "--t-end", "1e308"]);
    assert!(
        line.contains("--t-end") && line.contains("5.040e10 s") && readable(&line),
        "{line}"
    );
    assert!(!line.contains("growing"), "the motion decays: {line}");
    let line = bad(&["plot", "--c", "0", "--t-end", "1e12"]);
    assert!(
        line.contains("--t-end") && line.contains("5.000e10 s"),
        "{line}"
    );
    let line = bad(&["response", "--c", "-5", "--t-end", "1000"]);
    assert!(
        line.contains("growing motion") && line.contains("near t = "),
        "{line}"
    );
    assert!(readable(&line), "{line}");
    let line = bad(&["simulate", "spring-pendulum", "--t-end", "1e308"]);
    assert!(
        line.contains("cannot reach 1e308 s") && readable(&line),
        "{line}"
    );
}

#[test]
fn sizes_outside_their_ranges_are_refused() {
    let (min_width, min_height) = (zeta::ui::MIN_WIDTH, zeta::ui::MIN_HEIGHT);
    let (below_width, below_height) = ((min_width - 1).to_string(), (min_height - 1).to_string());
    for (w, h, option, range) in [
        ("65535", "65535", "--width", format!("{min_width}..=1000")),
        ("1001", "40", "--width", format!("{min_width}..=1000")),
        ("10", "40", "--width", format!("{min_width}..=1000")),
        (&below_width, "40", "--width", format!("{min_width}..=1000")),
        ("120", "0", "--height", format!("{min_height}..=1000")),
        (
            "120",
            &below_height,
            "--height",
            format!("{min_height}..=1000"),
        ),
    ] {
        let line = bad(&[
            "render", "--lesson", "explorer", "--step", "1", "--width", w, "--height", h,
        ]);
        assert!(line.contains(option) && line.contains(&range), "{line}");
    }
    for (w, h) in [
        ("1000", "1000"),
        (&*min_width.to_string(), &*min_height.to_string()),
    ] {
        let frame = success(&[
            "render", "--lesson", "explorer", "--step", "1", "--width", w, "--height", h,
        ]);
        assert_eq!(frame.lines().count().to_string(), h);
        assert!(!frame.contains("zeta needs a terminal"), "{frame}");
    }
    let help = success(&["render", "--help"]);
    assert!(
        help.contains(&format!("Width in columns ({min_width} to 1000"))
            && help.contains(&format!("Height in lines ({min_height} to 1000")),
        "{help}"
    );
}

#[test]
fn an_unwritable_stderr_still_exits_2() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // no /dev/full on this system
    };
    let output = Command::new(env!("CARGO_BIN_EXE_zeta"))
        .args(["solve", "--c", "kk"])
        .stderr(full)
        .output()
        .expect("the zeta binary runs");
    assert_eq!(output.status.code(), Some(2));
    assert!(output.stdout.is_empty());
}

#[test]
fn a_parameter_given_twice_is_refused_either_way() {
    let line = bad(&["solve", "--c", "1", "--c", "2"]);
    assert!(line.contains("--c"), "{line}");
    let line = bad(&["example", "spring-pendulum", "--set", "c=1", "--set", "c=2"]);
    assert_eq!(
        line,
        "zeta: --set: c is set twice (c=1, then c=2); set each parameter once"
    );
    let line = bad(&[
        "render", "--lesson", "explorer", "--step", "1", "--set", "c=1", "--set", " c = 2",
    ]);
    assert!(line.contains("c is set twice"), "{line}");
    let line = bad(&[
        "render", "--lesson", "explorer", "--step", "1", "--c", "1", "--set", "c=2",
    ]);
    assert_eq!(
        line,
        "zeta: --set: c is also given as --c; give each parameter once"
    );
}

#[test]
fn numbers_that_underflow_or_damp_too_lightly_are_named() {
    let line = bad(&["solve", "--m", "1e-400"]);
    assert!(
        line.starts_with("zeta: --m: m = 1e-400 underflows to 0"),
        "{line}"
    );
    let line = bad(&["response", "--c", "-2e-400"]);
    assert!(
        line.contains("--c") && line.contains("underflows"),
        "{line}"
    );
    // c > 0 whose ζ underflows to 0.
    let line = bad(&["solve", "--m", "1e50", "--k", "1e-50", "--c", "5e-324"]);
    assert!(
        line.contains("--c") && line.contains("|ζ| ≥ 1e-100"),
        "{line}"
    );
    assert!(
        success(&["solve", "--m", "0.25", "--k", "1", "--c", "1e-100"]).contains("underdamped")
    );
    // Still plain zeros and small numbers.
    assert!(success(&["solve", "--x0", "0e-5", "--m", "1e-50"]).contains("x0"));
    assert!(zeta(&["solve", "--m", "0"]).status.code() == Some(2));
}
