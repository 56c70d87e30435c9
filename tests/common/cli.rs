//! The `zeta` binary as scripts run it: its output as text, a run that must
//! succeed, and the contract for bad input (exit status 2, one line on
//! stderr, nothing on stdout).

use std::process::{Command, Output};

/// `zeta ARGS`, run to completion.
pub fn zeta(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_zeta"))
        .args(args)
        .output()
        .expect("the zeta binary runs")
}

pub fn stdout(output: &Output) -> String {
    String::from_utf8(output.stdout.clone()).expect("UTF-8 output")
}

pub fn stderr(output: &Output) -> String {
    String::from_utf8(output.stderr.clone()).expect("UTF-8 errors")
}

/// `zeta ARGS`, which must succeed with nothing on stderr: its stdout.
pub fn success(args: &[&str]) -> String {
    let output = zeta(args);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{args:?}: {}",
        stderr(&output)
    );
    assert_eq!(stderr(&output), "", "{args:?}");
    stdout(&output)
}

/// `zeta ARGS`, which must fail as bad input: exit status 2, nothing on
/// stdout, one line on stderr and no panic; returns that line.
pub fn bad(args: &[&str]) -> String {
    let output = zeta(args);
    let stderr = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
    assert_eq!(stdout(&output), "", "{args:?} wrote to stdout");
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    stderr.trim_end().to_string()
}

/// Each case's arguments fail as bad input (see [`bad`]) with a line that
/// names the case's parameter or option.
pub fn assert_bad_input_names(cases: &[(&[&str], &str)]) {
    for (args, name) in cases {
        let line = bad(args);
        assert!(
            line.contains(name),
            "{args:?}: {line:?} does not name {name}"
        );
    }
}
