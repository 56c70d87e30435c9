//! Text from a file never reaches the terminal raw: every command is run on
//! hostile fixtures (lesson folders, a record, file names, arguments whose
//! text holds ESC, BEL, CR, NUL, a C1 CSI and a right-to-left override),
//! and nothing it writes on stdout or stderr holds a byte below 0x20 but
//! `\n` and `\t`. What a person reads (everything but JSON, SVG and
//! scripts) holds no DEL, C1 or bidirectional control either; each
//! command that shows file text shows it, made visible (`^[`).
//!
//! The fixtures are made here, from the tests' own lesson files, so the
//! repository holds no control characters.

#![cfg(unix)]

mod common;

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use common::cli::within_deadline;

const BIN: &str = env!("CARGO_BIN_EXE_zeta");
const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/lessons");

/// The hostile text, raw: ESC with a colour, BEL, CR, NUL, RLO, C1 CSI.
const EVIL: &str = "\u{1b}[31m\u{7}\r\0\u{202e}\u{9b}";

/// [`EVIL`] without its NUL, for file names and arguments (which cannot
/// hold one).
const EVIL_NAME: &str = "\u{1b}[31m\u{7}\r\u{202e}\u{9b}";

/// [`EVIL`] as a TOML basic string's escapes.
const EVIL_TOML: &str = r"\u001b[31m\u0007\r\u0000\u202e\u009b";

/// How [`EVIL`] begins once made visible.
const SHOWN: &str = "^[[31m^G^M^@<U+202E><U+009B>";

/// The TOML `text` with [`EVIL_TOML`] put at the start of the string value
/// of each line whose key is one of `keys` (`title = "…"`).
fn poisoned(text: &str, keys: &[&str]) -> String {
    let mut out = String::new();
    let mut after_preset = false;
    for line in text.lines() {
        let key = line.split(" = \"").next().unwrap_or("");
        let single = line.contains(" = \"") && !line.contains(" = \"\"\"");
        let preset_name = after_preset && key == "name";
        if single && (keys.contains(&key) || preset_name) {
            out.push_str(&line.replacen(" = \"", &format!(" = \"{EVIL_TOML}"), 1));
        } else {
            out.push_str(line);
        }
        out.push('\n');
        after_preset = line.trim() == "[[steps.presets]]";
    }
    out
}

/// A free decay sampled 50 times a second, after a header of `header`.
fn decay_table(header: &str) -> String {
    let mut csv = format!("{header}\n");
    for i in 0..400 {
        let t = f64::from(i) / 50.0;
        csv.push_str(&format!("{t},{}\n", (-0.1 * t).exp() * (5.0 * t).cos()));
    }
    csv
}

/// The hostile fixtures, in a temporary folder.
struct Fixtures {
    _dir: tempfile::TempDir,
    /// Valid lessons whose titles, texts, units, meanings, descriptions,
    /// questions and preset names are hostile; a lab lesson shows `record`.
    valid: PathBuf,
    /// Broken lessons whose names, ids and given names are hostile, and a
    /// file whose name is.
    broken: PathBuf,
    /// A decay whose header is hostile.
    record: PathBuf,
    /// A table with a hostile cell, under a hostile name.
    bad_cell: PathBuf,
}

impl Fixtures {
    fn new() -> Fixtures {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let valid = dir.path().join("valid");
        let broken = dir.path().join("broken");
        fs::create_dir_all(valid.join("data")).expect("a folder");
        fs::create_dir_all(&broken).expect("a folder");
        let shown = [
            "title",
            "summary",
            "text",
            "unit",
            "meaning",
            "description",
            "question",
        ];
        for name in ["a-first.toml", "b-second.toml", "c-bicycle.toml"] {
            let text = read(&Path::new(FIXTURES).join("good").join(name));
            fs::write(valid.join(name), poisoned(&text, &shown)).expect("written");
        }
        let lab = read(&Path::new(FIXTURES).join("broken/record-missing.toml"))
            .replace("record-missing", "lab")
            .replace("data/none.csv", "data/rec.csv");
        fs::write(valid.join("d-lab.toml"), poisoned(&lab, &shown)).expect("written");
        let header = format!("t,x{EVIL} (mm{EVIL})");
        fs::write(valid.join("data/rec.csv"), decay_table(&header)).expect("written");

        let named = ["name", "id", "title", "unknown", "answer"];
        for entry in fs::read_dir(Path::new(FIXTURES).join("broken")).expect("the fixtures") {
            let path = entry.expect("an entry").path();
            if path.extension().is_some_and(|e| e == "toml") {
                let file = path.file_name().expect("a name");
                fs::write(broken.join(file), poisoned(&read(&path), &named)).expect("written");
            }
        }
        fs::write(broken.join(format!("evil{EVIL_NAME}.toml")), "id = [").expect("written");

        let record_path = dir.path().join(format!("decay{EVIL_NAME}.csv"));
        fs::write(&record_path, decay_table(&header)).expect("written");
        let bad_cell = dir.path().join(format!("cell{EVIL_NAME}.csv"));
        fs::write(&bad_cell, format!("t,x\n0,1\n0.1,{EVIL}\n")).expect("written");
        Fixtures {
            _dir: dir,
            valid,
            broken,
            record: record_path,
            bad_cell,
        }
    }
}

fn read(path: &Path) -> String {
    fs::read_to_string(path).expect("a fixture")
}

fn text(path: &Path) -> String {
    path.display().to_string()
}

/// Whether a program (not a person) reads this output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Reader {
    Person,
    Program,
}

/// `zeta ARGS` (with `stdin` on its standard input).
fn run(args: &[String], stdin: &[u8]) -> Output {
    let mut command = Command::new(BIN);
    command.args(args).stdin(Stdio::piped());
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("zeta runs");
    if let Some(mut input) = child.stdin.take() {
        let _ = input.write_all(stdin);
    }
    child.wait_with_output().expect("zeta finishes")
}

/// Checks one run's output; whether it showed the hostile text (made visible).
fn check(args: &[String], output: &Output, reader: Reader) -> bool {
    for (stream, bytes) in [("stdout", &output.stdout), ("stderr", &output.stderr)] {
        if let Some(at) = bytes
            .iter()
            .position(|&b| b < 0x20 && b != b'\n' && b != b'\t')
        {
            let around = String::from_utf8_lossy(&bytes[at.saturating_sub(60)..]);
            panic!("{args:?}: byte 0x{:02x} on {stream}: {around:?}", bytes[at]);
        }
        let text = String::from_utf8_lossy(bytes);
        if reader == Reader::Person || stream == "stderr" {
            let unsafe_char = text.chars().find(|&c| {
                matches!(c, '\u{7f}'..='\u{9f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
            });
            assert_eq!(unsafe_char, None, "{args:?}: {stream} holds {text:?}");
        }
    }
    let all = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    all.contains(SHOWN) || all.contains("^[[31m") || all.contains(r"\u001b[31m")
}

#[test]
fn no_command_puts_a_control_character_from_a_file_on_the_terminal() {
    let fixtures = Fixtures::new();
    let valid = text(&fixtures.valid);
    let broken = text(&fixtures.broken);
    let record = text(&fixtures.record);
    let bad_cell = text(&fixtures.bad_cell);
    let lessons = |rest: &[&str]| -> Vec<String> {
        ["--lessons", &valid]
            .iter()
            .chain(rest)
            .map(ToString::to_string)
            .collect()
    };
    let plain = |args: &[&str]| -> Vec<String> { args.iter().map(ToString::to_string).collect() };
    use Reader::{Person, Program};
    // (arguments, who reads stdout, whether the hostile text must show;
    // an expression's error quotes a bad character escaped, as '\u{1b}')
    let mut runs: Vec<(Vec<String>, Reader, bool)> = vec![
        (lessons(&["lessons"]), Person, true),
        (lessons(&["lessons", "--json"]), Program, true),
        (lessons(&["check-lessons"]), Person, false),
        (plain(&["check-lessons", &broken]), Person, true),
        (plain(&["--lessons", &broken, "lessons"]), Person, true),
        (plain(&["--lessons", &broken]), Person, true),
        (lessons(&["example", "list"]), Person, true),
        (lessons(&["example", "list", "--json"]), Program, true),
        (lessons(&["example", "bicycle-suspension"]), Person, true),
        (
            lessons(&["example", "bicycle-suspension", "--json"]),
            Program,
            true,
        ),
        (
            lessons(&["example", "bicycle-suspension", "--set", "c1=300"]),
            Person,
            true,
        ),
        (plain(&["identify", &record]), Person, true),
        (plain(&["identify", &record, "--json"]), Program, false),
        (plain(&["identify", &record, "--plot"]), Person, true),
        (plain(&["identify", &bad_cell]), Person, true),
        (plain(&["--data", &bad_cell]), Person, true),
        (plain(&["--data", &record]), Person, false),
        (lessons(&["--lesson", EVIL_NAME]), Person, true),
        (plain(&["solve", "--c", EVIL_NAME]), Person, false),
        (
            plain(&["response", "--t-end", "1", "--m", EVIL_NAME]),
            Person,
            false,
        ),
        (plain(&["plot", "--k", EVIL_NAME]), Person, false),
        (plain(&["plot", "--format", "svg"]), Program, false),
        (
            plain(&["simulate", "spring-pendulum", "--c", EVIL_NAME]),
            Person,
            false,
        ),
        (
            plain(&[
                "example",
                "spring-pendulum",
                "--set",
                &format!("c={EVIL_NAME}"),
            ]),
            Person,
            false,
        ),
        (
            plain(&["render", "--lesson", EVIL_NAME, "--step", "1"]),
            Person,
            true,
        ),
        (plain(&["completions", "bash"]), Program, false),
        (plain(&["man"]), Program, false),
    ];
    for id in ["first", "second", "bicycle", "lab"] {
        runs.push((
            lessons(&["render", "--lesson", id, "--step", "1"]),
            Person,
            false,
        ));
        runs.push((
            lessons(&["render", "--lesson", id, "--step", "1", "--ascii"]),
            Person,
            false,
        ));
    }
    for (args, reader, shows) in &runs {
        let output = within_deadline(Command::new(BIN).args(args).stdin(Stdio::null()));
        let showed = check(args, &output, *reader);
        assert!(
            showed || !shows,
            "{args:?} should show the file's text, made visible: {}{}",
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        );
    }
    // A record on stdin, and its header in the report.
    let stdin = decay_table(&format!("t,x{EVIL}"));
    let args = plain(&["identify", "-"]);
    assert!(check(&args, &run(&args, stdin.as_bytes()), Person));
}

/// A lesson's title, step titles, units and names reach the report's SVG
/// through `e`: what XML 1.0 forbids (ESC, BEL, NUL) is dropped, so every
/// export of every hostile lesson parses, and the rest of the text is kept.
#[test]
fn an_svg_export_of_a_hostile_lesson_is_well_formed_xml() {
    let fixtures = Fixtures::new();
    let lessons = zeta::lesson_folder::load_dir(&fixtures.valid).expect("the hostile lessons load");
    let count = lessons.len();
    let mut model = zeta::app::Model::new(lessons).expect("there are lessons");
    let out = tempfile::tempdir().expect("a temporary directory");
    model.export_dir = out.path().to_path_buf();
    for lesson in 0..count {
        model.open(lesson, 0);
        common::play(&mut model, "e", 120, 40);
    }
    let mut exported = 0;
    for entry in fs::read_dir(out.path()).expect("the exports") {
        let path = entry.expect("an entry").path();
        if path.extension().is_none_or(|e| e != "svg") {
            continue;
        }
        let svg = read(&path);
        let document = roxmltree::Document::parse(&svg)
            .unwrap_or_else(|error| panic!("{}: {error}", path.display()));
        let title = document
            .descendants()
            .find(|n| n.has_tag_name("text"))
            .and_then(|n| n.text())
            .unwrap_or_default();
        // The title begins with the lesson's title: its text kept, ESC,
        // BEL and NUL gone (XML reads the CR as a line feed).
        let title = title.trim_start();
        assert!(title.starts_with("[31m\n\u{202e}\u{9b}"), "{title:?}");
        exported += 1;
    }
    assert_eq!(exported, count, "one SVG a lesson");
}
