//! `zeta identify FILE` as scripts see it: the report, the JSON keys, every
//! option, and every kind of bad record (exit status 2, one line on stderr,
//! nothing on stdout).

mod common;
mod identify_records;

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

use serde_json::Value;
use tempfile::TempDir;

use common::cli::{bad, stderr, stdout, success};
use identify_records::Decay;

/// A folder of record files for one test.
struct Files(TempDir);

impl Files {
    fn new() -> Files {
        Files(tempfile::tempdir().expect("a temporary folder"))
    }

    /// Writes `text` to `name` and gives its path.
    fn write(&self, name: &str, text: &str) -> String {
        let path: PathBuf = self.0.path().join(name);
        std::fs::write(&path, text).expect("the record is written");
        path.to_str().expect("a UTF-8 path").to_string()
    }
}

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&success(&[&["identify"], args, &["--json"]].concat()))
        .expect("one JSON object")
}

fn number(json: &Value, key: &str) -> f64 {
    json[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is a number: {json}"))
}

/// `zeta identify ARGS` with `input` on stdin.
fn with_stdin(args: &[&str], input: &str) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_zeta"))
        .arg("identify")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("zeta runs");
    child
        .stdin
        .take()
        .expect("a stdin")
        .write_all(input.as_bytes())
        .expect("the record is sent");
    child.wait_with_output().expect("zeta finishes")
}

#[test]
fn json_has_every_contracted_key_and_the_true_values() {
    let files = Files::new();
    let decay = Decay::PLAIN;
    let path = files.write("decay.csv", &decay.csv());
    let json = json(&[&path]);
    for key in [
        "zeta",
        "omega_n",
        "omega_d",
        "decay_rate",
        "log_decrement",
        "zeta_ci95",
        "omega_n_ci95",
        "offset",
        "t_start",
        "t_end",
        "samples_used",
        "residual_rms",
        "from_peaks",
    ] {
        assert!(json.get(key).is_some(), "missing {key}: {json}");
    }
    // And the further keys docs/user-guide.md lists.
    for key in [
        "omega_d_ci95",
        "decay_rate_ci95",
        "log_decrement_ci95",
        "amplitude",
        "release_found",
        "noise_floor_reached",
    ] {
        assert!(json.get(key).is_some(), "missing {key}: {json}");
    }
    for key in [
        "log_decrement",
        "log_decrement_first_last",
        "zeta",
        "omega_d",
        "periods",
        "peaks",
    ] {
        assert!(
            json["from_peaks"].get(key).is_some(),
            "missing from_peaks.{key}"
        );
    }
    let first_peak = &json["from_peaks"]["peaks"][0];
    assert!(
        first_peak["t"].is_f64() && first_peak["height"].is_f64(),
        "{first_peak}"
    );
    assert_eq!(json["release_found"], true);
    assert_eq!(
        json["warnings"],
        serde_json::json!([]),
        "a sound fit: {json}"
    );
    assert_eq!(json["checks"]["interval_widening"], 1.0);
    assert!((number(&json, "amplitude") / Decay::PLAIN.amplitude - 1.0).abs() < 0.05);
    for key in ["m", "k", "c", "c_cr"] {
        assert!(json.get(key).is_none(), "{key} without --m or --k");
    }
    let zeta = number(&json, "zeta");
    let [low, high] = [0, 1].map(|i| json["zeta_ci95"][i].as_f64().unwrap());
    assert!(low < zeta && zeta < high);
    // 40 dB over ~60 periods: ζ to a few parts in a thousand.
    assert!(
        (zeta - decay.zeta).abs() < 3.0 * (high - low) / 2.0 / 1.96 + 1e-12,
        "{json}"
    );
    assert!((zeta / decay.zeta - 1.0).abs() < 0.01, "{json}");
    assert!((number(&json, "omega_n") / decay.omega_n() - 1.0).abs() < 1e-3);
    assert!((number(&json, "offset") - decay.offset).abs() < 1e-4);
    let omega_d = number(&json, "omega_d");
    assert!((number(&json, "decay_rate") - zeta * number(&json, "omega_n")).abs() < 1e-12);
    let delta = 2.0 * std::f64::consts::PI * number(&json, "decay_rate") / omega_d;
    assert!((number(&json, "log_decrement") - delta).abs() < 1e-12);
    // The release at t = 1 s is found, a little after it, never before.
    let t_start = number(&json, "t_start");
    assert!((1.0..1.02).contains(&t_start), "{t_start}");
    assert!(number(&json, "residual_rms") / decay.noise_rms() - 1.0 < 0.1);
    let from_peaks = &json["from_peaks"];
    let peaks = from_peaks["peaks"].as_array().unwrap();
    assert!(peaks.len() >= 10, "{from_peaks}");
    assert!((from_peaks["zeta"].as_f64().unwrap() / decay.zeta - 1.0).abs() < 0.1);
    assert!((from_peaks["omega_d"].as_f64().unwrap() / omega_d - 1.0).abs() < 0.01);
}

#[test]
fn report_lists_each_quantity_with_its_interval_and_unit() {
    let files = Files::new();
    let long = Decay {
        after: 8.0,
        ..Decay::PLAIN
    };
    let path = files.write("decay.csv", &long.csv());
    let text = success(&["identify", &path]);
    assert!(
        text.starts_with(&format!("free decay of x in {path}\n")),
        "{text}"
    );
    assert!(
        text.contains("from the release to where the decay sinks into the noise"),
        "{text}"
    );
    for (symbol, unit) in [
        ("ζ", ""),
        ("ωn", "rad/s"),
        ("ωd", "rad/s"),
        ("σ", "1/s"),
        ("δ", ""),
    ] {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{symbol} ")))
            .unwrap_or_else(|| panic!("no {symbol} row: {text}"));
        assert!(line.contains(" ± "), "{line}");
        assert!(line.contains(unit), "{line}");
    }
    assert!(text.contains("the textbook way"), "{text}");
    assert!(text.contains("δ/√(4π² + δ²)"), "{text}");
}

#[test]
fn the_mass_or_the_stiffness_gives_the_rest() {
    let files = Files::new();
    let path = files.write("decay.csv", &Decay::PLAIN.csv());
    let plain = json(&[&path]);
    let (wn, zeta) = (number(&plain, "omega_n"), number(&plain, "zeta"));
    let with_mass = json(&[&path, "--m", "0.25"]);
    assert_eq!(number(&with_mass, "m"), 0.25);
    assert!((number(&with_mass, "k") - 0.25 * wn * wn).abs() < 1e-9);
    assert!((number(&with_mass, "c_cr") - 2.0 * 0.25 * wn).abs() < 1e-12);
    assert!((number(&with_mass, "c") - zeta * number(&with_mass, "c_cr")).abs() < 1e-12);
    let with_stiffness = json(&[&path, "--k", "250"]);
    assert_eq!(number(&with_stiffness, "k"), 250.0);
    let m = number(&with_stiffness, "m");
    assert!((m - 250.0 / (wn * wn)).abs() < 1e-12);
    assert!((number(&with_stiffness, "c_cr") - 2.0 * (250.0 * m).sqrt()).abs() < 1e-9);
    assert!(json(&[&path, "--k", "250"]).get("k_ci95").is_some());
    let text = success(&["identify", &path, "--m", "0.25"]);
    assert!(text.contains("N/m") && text.contains("N·s/m"), "{text}");
}

#[test]
fn stdin_and_a_file_give_the_same_answer() {
    let files = Files::new();
    let csv = Decay::PLAIN.csv();
    let path = files.write("decay.csv", &csv);
    let output = with_stdin(&["-", "--json"], &csv);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let from_stdin: Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(from_stdin, json(&[&path]));
    let output = with_stdin(&["-"], "");
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(stderr(&output), "zeta: stdin: the file is empty\n");
    assert_eq!(stdout(&output), "");
}

/// Decay::PLAIN's signal alone, one value a line.
fn signal_only() -> String {
    let (_, signal) = Decay::PLAIN.record();
    signal.iter().map(|x| format!("{x}\n")).collect()
}

#[test]
fn a_single_column_with_a_sample_rate() {
    let files = Files::new();
    let path = files.write("samples.txt", &signal_only());
    let json = json(&[&path, "--rate", "250"]);
    // 50 samples a period at 5 Hz is 250 Hz.
    assert!((number(&json, "omega_n") / Decay::PLAIN.omega_n() - 1.0).abs() < 1e-3);
    let line = bad(&["identify", &path]);
    assert!(
        line.contains("--rate") && line.contains("one column"),
        "{line}"
    );
    let line = bad(&["identify", &path, "--rate", "0"]);
    assert!(
        line.contains("--rate: the sample rate must be a positive number"),
        "{line}"
    );
    assert!(bad(&["identify", &path, "--rate", "250", "--time", "1"]).contains("--time"));
}

#[test]
fn columns_by_name_or_number_with_semicolons_quotes_and_comments() {
    let files = Files::new();
    let (time, signal) = Decay::PLAIN.record();
    let mut text = String::from("# phone export\n\"Index\";\"Time (s)\";\"Displacement (m)\"\n");
    for (i, (t, x)) in time.iter().zip(&signal).enumerate() {
        text.push_str(&format!("{i};{t};{x}\n"));
    }
    let path = files.write("phone.csv", &text);
    let by_name = json(&[&path, "--time", "time (s)", "--signal", "Displacement (m)"]);
    let by_number = json(&[&path, "--time", "2", "--signal", "3"]);
    assert_eq!(by_name, by_number);
    assert!((number(&by_name, "zeta") / Decay::PLAIN.zeta - 1.0).abs() < 0.01);
    let line = bad(&["identify", &path, "--signal", "accel"]);
    assert_eq!(
        line,
        "zeta: --signal: no column named 'accel'; the columns are Index, Time (s), Displacement (m)"
    );
    assert!(bad(&["identify", &path, "--signal", "4"]).contains("--signal: there is no column 4"));
}

#[test]
fn from_and_to_choose_the_span() {
    let files = Files::new();
    let path = files.write("decay.csv", &Decay::PLAIN.csv());
    let json = json(&[&path, "--from", "1.5", "--to", "3"]);
    let (t_start, t_end) = (number(&json, "t_start"), number(&json, "t_end"));
    assert!((1.5..1.51).contains(&t_start), "{t_start}");
    assert!((2.99..=3.0).contains(&t_end), "{t_end}");
    // 1.5 s at 250 Hz, both ends included.
    assert_eq!(json["samples_used"], 376);
    assert!((number(&json, "zeta") / Decay::PLAIN.zeta - 1.0).abs() < 0.02);
    let text = success(&["identify", &path, "--from", "1.5", "--to", "3"]);
    assert!(text.contains("(from --from to --to)"), "{text}");
    assert_eq!(
        bad(&["identify", &path, "--from", "9"]),
        "zeta: --from: 9 lies outside the record, which runs from 0 to 4.996"
    );
    assert!(
        bad(&["identify", &path, "--from", "3", "--to", "2"])
            .contains("--to: 2 must come after --from 3")
    );
    assert!(bad(&["identify", &path, "--from", "1.5", "--to", "1.52"]).contains("too few samples"));
    // The release (at 1 s) is looked for before --to only: ending the record
    // while the mass is still held leaves nothing but the noise.
    assert!(bad(&["identify", &path, "--to", "0.9"]).contains("does not stand out of the noise"));
}

#[test]
fn plot_draws_the_record_the_fit_and_the_envelope() {
    let files = Files::new();
    let path = files.write("decay.csv", &Decay::PLAIN.csv());
    let text = success(&["identify", &path, "--plot"]);
    let (report, chart) = text
        .split_once("\nthe record (dots)")
        .expect("a chart after the report");
    assert!(report.contains("ζ "));
    assert!(chart.contains("envelope"), "{chart}");
    let braille_rows = chart
        .lines()
        .filter(|l| l.chars().any(|c| ('\u{2801}'..='\u{28ff}').contains(&c)))
        .count();
    assert!(braille_rows >= 15, "{chart}");
    assert!(chart.contains(" s"), "time labels in s: {chart}");
    assert!(bad(&["identify", &path, "--plot", "--json"]).contains("--json"));
}

#[test]
fn bad_records_fail_with_one_line() {
    let files = Files::new();
    let missing = files
        .0
        .path()
        .join("missing.csv")
        .to_str()
        .unwrap()
        .to_string();
    let line = bad(&["identify", &missing]);
    assert_eq!(line, format!("zeta: {missing} does not exist"));
    let cases: [(&str, &str, &str); 7] = [
        ("empty.csv", "", "the file is empty"),
        ("comments.csv", "# nothing\n# yet\n", "no rows of numbers"),
        ("header.csv", "time,x\n", "no rows of numbers"),
        (
            "cell.csv",
            "time,x\n0,1\n0.1,1.5V\n",
            "cell.csv:3:5: '1.5V' is not a number (signal)",
        ),
        ("nan.csv", "time,x\n0,1\n0.1,nan\n", "cell.csv:3:5"),
        (
            "backwards.csv",
            "0,1\n0.2,2\n0.1,3\n",
            "backwards.csv:3: time 0.1 does not increase",
        ),
        ("few.csv", "0,1\n1,2\n2,1\n3,2\n", "too few samples: 4"),
    ];
    for (name, text, expected) in cases {
        let path = files.write(name, text);
        let line = bad(&["identify", &path]);
        let expected = expected.replace("cell.csv:3:5", &format!("{name}:3:5"));
        assert!(line.contains(&expected), "{name}: {line}");
        assert!(line.starts_with(&format!("zeta: {path}")), "{name}: {line}");
    }
    let nan = bad(&[
        "identify",
        &files.write("nan2.csv", "time,x\n0,1\n0.1,NaN\n"),
    ]);
    assert!(
        nan.ends_with("'NaN' is not a finite number (signal)"),
        "{nan}"
    );
    let constant: String = (0..100).map(|i| format!("{i},5\n")).collect();
    let line = bad(&["identify", &files.write("constant.csv", &constant)]);
    assert!(
        line.ends_with("the signal is constant: there is no decay to identify"),
        "{line}"
    );
    let binary = files.write("binary.csv", "");
    std::fs::write(&binary, [0xff, 0xfe, 0x00]).unwrap();
    assert!(bad(&["identify", &binary]).contains("not a text file"));
}

#[test]
fn an_overdamped_record_is_identified_with_its_two_exponentials() {
    let files = Files::new();
    // ζ = 2, ωn = 1 released from 1: x = (λ2·e^(−λ1 t) − λ1·e^(−λ2 t))/(λ2 − λ1).
    let (l1, l2) = (2.0 - 3f64.sqrt(), 2.0 + 3f64.sqrt());
    let overdamped: String = (0..2000)
        .map(|i| {
            let t = f64::from(i) * 0.005;
            let x = (l2 * (-l1 * t).exp() - l1 * (-l2 * t).exp()) / (l2 - l1);
            format!("{t},{x}\n")
        })
        .collect();
    let path = files.write("over.csv", &overdamped);
    let json = json(&[&path]);
    assert_eq!(json["regime"], "overdamped");
    assert!((number(&json, "zeta") - 2.0).abs() < 1e-9, "{json}");
    assert!((number(&json, "omega_n") - 1.0).abs() < 1e-9, "{json}");
    assert!(json["omega_d"].is_null() && json["log_decrement"].is_null());
    let rates = json["exponential_rates"].as_array().unwrap();
    assert!((rates[0]["rate"].as_f64().unwrap() - l1).abs() < 1e-9);
    assert!((rates[1]["rate"].as_f64().unwrap() - l2).abs() < 1e-9);
    let roots = json["roots"].as_array().unwrap();
    assert!((roots[0]["re"].as_f64().unwrap() + l1).abs() < 1e-9);
    assert_eq!(roots[1]["im"], 0.0);
    assert!(json["from_peaks"]["log_decrement"].is_null());
    let text = success(&["identify", &path]);
    assert!(text.contains("damping ratio σ/ωn: overdamped"), "{text}");
    assert!(text.contains("λ1") && text.contains("λ2"), "{text}");
    assert!(text.contains("no ωd and no δ"), "{text}");
}

#[test]
fn heavy_damping_in_noise_is_identified_without_a_decrement() {
    let files = Files::new();
    // The first trough (0.37 of the release) stands out of the noise, the
    // second peak (0.14) does not: it is below 5 × the noise RMS (0.04).
    // The fit needs no second peak; the textbook decrement does.
    let decay = Decay {
        zeta: 0.3,
        snr_db: 25.0,
        ..Decay::PLAIN
    };
    let path = files.write("heavy.csv", &decay.csv());
    let json = json(&[&path]);
    let [low, high] = [0, 1].map(|i| json["zeta_ci95"][i].as_f64().unwrap());
    assert!(low <= 0.3 && 0.3 <= high, "{json}");
    assert_eq!(json["regime"], "underdamped");
    assert!(json["from_peaks"]["log_decrement"].is_null(), "{json}");
    let text = success(&["identify", &path]);
    assert!(text.contains("no log decrement"), "{text}");
}

#[test]
fn mass_and_stiffness_must_be_positive_and_not_both() {
    let files = Files::new();
    let path = files.write("decay.csv", &Decay::PLAIN.csv());
    assert_eq!(
        bad(&["identify", &path, "--m", "-1"]),
        "zeta: --m: the mass must be a positive number of kg, not -1"
    );
    assert!(
        bad(&["identify", &path, "--k", "nan"]).contains("--k: the stiffness must be a positive")
    );
    assert!(bad(&["identify", &path, "--m", "1", "--k", "2"]).contains("--k"));
    assert!(bad(&["identify", &path, "--m", "heavy"]).contains("--m"));
    assert!(bad(&["identify"]).contains("required"));
}

/// tests/fixtures/decay.csv, made by tools/gen_decay.py: ζ = 0.02,
/// fn = 3.2 Hz, rest at 12.5 mm, released at 1.2 s.
const FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/decay.csv");

#[test]
fn the_example_record_gives_back_its_hidden_parameters() {
    let json = json(&[FIXTURE, "--k", "200"]);
    let interval = |key: &str| [0, 1].map(|i| json[key][i].as_f64().unwrap());
    let [low, high] = interval("zeta_ci95");
    assert!(low < 0.02 && 0.02 < high, "{low} … {high}");
    let [low, high] = interval("omega_n_ci95");
    let omega_n = 2.0 * std::f64::consts::PI * 3.2;
    assert!(low < omega_n && omega_n < high, "{low} … {high}");
    assert!((number(&json, "offset") - 12.5).abs() < 1e-3);
    assert!((1.2..1.25).contains(&number(&json, "t_start")));
    assert!((number(&json, "m") - 200.0 / (omega_n * omega_n)).abs() < 1e-3);
    let text = success(&["identify", FIXTURE, "--k", "200"]);
    assert!(
        text.starts_with("free decay of Displacement (mm) in "),
        "{text}"
    );
    assert!(
        text.contains("stiffness (given)") && text.contains("mass k/ωn²"),
        "{text}"
    );
    // The textbook estimate to four digits, next to the fit's.
    let row = text.lines().find(|l| l.contains("δ/√(4π² + δ²)")).unwrap();
    assert!(
        row.contains("= 0.0200") || row.contains("= 0.0199") || row.contains("= 0.0201"),
        "{row}"
    );
}

/// `zeta identify ARGS` with stdin read from `file`.
fn with_stdin_from(args: &[&str], file: &str) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_zeta"))
        .arg("identify")
        .args(args)
        .stdin(std::fs::File::open(file).expect("the input opens"))
        .output()
        .expect("zeta runs")
}

#[cfg(unix)]
#[test]
fn devices_fifos_and_endless_streams_are_refused_with_one_line() {
    assert_eq!(
        bad(&["identify", "/dev/zero"]),
        "zeta: /dev/zero is not a regular file (a FIFO, socket or device), so it is not read"
    );
    assert!(bad(&["identify", "/dev/urandom"]).contains("not a regular file"));
    let files = Files::new();
    let fifo = files.0.path().join("pipe");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let fifo = fifo.to_str().unwrap();
    assert!(bad(&["identify", fifo]).contains("not a regular file"));
    // On stdin, a stream of zero bytes or of random bytes is not a table:
    // refused at its first line, not read until memory runs out.
    for device in ["/dev/zero", "/dev/urandom"] {
        let output = with_stdin_from(&["-"], device);
        assert_eq!(output.status.code(), Some(2), "{device}");
        let line = stderr(&output);
        assert!(
            line.starts_with("zeta: stdin: not a text file") && line.lines().count() == 1,
            "{device}: {line}"
        );
        assert_eq!(stdout(&output), "");
    }
}

/// Decay::PLAIN as a German Excel export: `;`, decimal commas, a header
/// naming µm, CR LF line ends.
fn german_export() -> String {
    let (time, signal) = Decay::PLAIN.record();
    let mut text = String::from("Zeit (s);Weg (µm)\r\n");
    for (t, x) in time.iter().zip(&signal) {
        text.push_str(&format!("{t};{x}\r\n").replace('.', ","));
    }
    text
}

#[test]
fn windows_1252_and_utf16_exports_are_read() {
    let files = Files::new();
    let utf8 = german_export();
    let reference = json(&[&files.write("utf8.csv", &utf8)]);
    let cp1252: Vec<u8> = utf8
        .chars()
        .map(|c| if c == 'µ' { 0xb5 } else { c as u8 })
        .collect();
    let utf16: Vec<u8> = [0xff, 0xfe]
        .into_iter()
        .chain(utf8.encode_utf16().flat_map(u16::to_le_bytes))
        .collect();
    for (name, bytes) in [("cp1252.csv", cp1252), ("utf16.txt", utf16)] {
        let path = files.write(name, "");
        std::fs::write(&path, bytes).unwrap();
        assert_eq!(json(&[&path]), reference, "{name}");
        let text = success(&["identify", &path]);
        assert!(text.starts_with("free decay of Weg (µm) in "), "{text}");
        assert!(text.contains(" µm "), "the unit from the header: {text}");
    }
}

#[test]
fn echoed_cells_are_cut_to_a_readable_length() {
    let files = Files::new();
    let cell = "9".repeat(1_000_064);
    let path = files.write("huge.csv", &format!("t,x\n0,1\n1,{cell}x\n"));
    let line = bad(&["identify", &path]);
    assert!(line.len() < 200 + path.len(), "{} bytes", line.len());
    assert!(line.contains("(1000065 characters)"), "{line}");
    // 2e308, 309 digits: beyond the largest f64.
    let digits = format!("2{}", "0".repeat(308));
    let path = files.write("digits.csv", &format!("t,x\n0,1\n1,{digits}\n"));
    let line = bad(&["identify", &path]);
    assert!(line.len() < 200 + path.len(), "{line}");
    assert!(line.contains("is not a finite number"), "{line}");
    let path = files.write("decay.csv", &Decay::PLAIN.csv());
    let line = bad(&["identify", &path, "--signal", &"y".repeat(5000)]);
    assert!(line.len() < 300, "{line}");
}

#[test]
fn mass_stiffness_and_rate_have_the_limits_of_solve() {
    let files = Files::new();
    let path = files.write("decay.csv", &Decay::PLAIN.csv());
    assert_eq!(
        bad(&["identify", &path, "--m", "1e308"]),
        "zeta: --m: 1e308 kg is outside the masses zeta accepts, 1e-50 to 1e50 kg"
    );
    assert!(bad(&["identify", &path, "--k", "1e-60"]).contains("--k: 1e-60 N/m is outside"));
    let samples = files.write("samples.txt", &signal_only());
    assert_eq!(
        bad(&["identify", &samples, "--rate", "1e-320"]),
        "zeta: --rate: 1e-320 Hz is outside the rates zeta accepts, 1e-50 to 1e50 Hz"
    );
    // At the limits every figure is still a number.
    let json = json(&[&path, "--m", "1e50"]);
    for key in ["k", "c", "c_cr"] {
        assert!(number(&json, key).is_finite(), "{key}: {json}");
    }
}

#[test]
fn format_json_is_json() {
    let files = Files::new();
    let path = files.write("decay.csv", &Decay::PLAIN.csv());
    let by_format: Value =
        serde_json::from_str(&success(&["identify", &path, "--format", "json"])).unwrap();
    assert_eq!(by_format, json(&[&path]));
    let text = success(&["identify", &path, "--format", "text"]);
    assert_eq!(text, success(&["identify", &path]));
    assert!(bad(&["identify", &path, "--format", "json", "--plot"]).contains("--plot"));
    assert!(bad(&["identify", &path, "--format", "yaml"]).contains("--format"));
}

/// The lab lesson's record (lessons/data/lab-decay.csv).
const LAB_RECORD: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/lessons/data/lab-decay.csv");

#[test]
fn the_first_and_last_decrement_of_the_shipped_record_agrees_with_the_fit() {
    let json = json(&[LAB_RECORD]);
    let fit = number(&json, "log_decrement");
    let peaks = &json["from_peaks"];
    let first_last = peaks["log_decrement_first_last"].as_f64().unwrap();
    // It was 0.7142 (42 % off): the last trough's parabola spanned the whole
    // tail of the record after it, and came out at −0.025 for −0.17 mm.
    assert!(
        (first_last / fit - 1.0).abs() < 0.02,
        "{first_last} against the fit's {fit}"
    );
    let last = peaks["peaks"].as_array().unwrap().last().unwrap().clone();
    let height = last["height"].as_f64().unwrap();
    // The record reads about 12.33 mm there, 0.17 below the rest value.
    assert!((height + 0.17).abs() < 0.02, "{last}");
    let text = success(&["identify", LAB_RECORD]);
    let row = text.lines().find(|l| l.contains("first and last")).unwrap();
    assert!(row.contains("= 0.50"), "{row}");
}

#[test]
fn turning_points_within_the_noise_are_left_out_and_the_report_says_so() {
    let files = Files::new();
    // A decay that sinks into a long noise tail: its last excursions beyond
    // 5 × the noise are lifted there by the noise itself.
    let decay = Decay {
        after: 20.0,
        snr_db: 30.0,
        seed: 4,
        ..Decay::PLAIN
    };
    let path = files.write("tail.csv", &decay.csv());
    let json = json(&[&path]);
    let floor = 5.0 * number(&json, "residual_rms");
    let peaks = &json["from_peaks"];
    for peak in peaks["peaks"].as_array().unwrap() {
        assert!(peak["height"].as_f64().unwrap().abs() >= floor, "{peak}");
    }
    let left_out = peaks["within_noise"].as_u64().unwrap();
    assert!(left_out >= 1, "{peaks}");
    let text = success(&["identify", &path]);
    assert!(
        text.contains(&format!(
            "{left_out} more turning points after it are within the noise"
        )),
        "{text}"
    );
}

#[test]
fn a_failed_check_is_a_warning_and_the_intervals_are_not_called_trustworthy() {
    let files = Files::new();
    let clipped = Decay {
        zeta: 0.03,
        amplitude: 1.0,
        snr_db: 57.0,
        after: 6.0,
        fault: identify_records::Fault::Clipped(0.6),
        ..Decay::PLAIN
    };
    let path = files.write("clipped.csv", &clipped.csv());
    let json = json(&[&path]);
    let warnings = json["warnings"].as_array().unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().unwrap().starts_with("the record is clipped")),
        "{json}"
    );
    let text = success(&["identify", &path]);
    assert!(text.contains("\nwarnings: "), "{text}");
    assert!(text.contains("not trustworthy: see the warnings"), "{text}");
    assert!(text.contains("--from "), "{text}");
}
