//! The `zeta` binary as scripts run it: its output as text, a run that must
//! succeed, and the contract for bad input (exit status 2, one line on
//! stderr, nothing on stdout).

use std::io::Read;
use std::process::{Child, Command, Output, Stdio};
use std::thread;
use std::time::{Duration, Instant};

/// How long one run may take before the test calls it hung (a loaded CI
/// machine is slow; zeta answers in well under a second).
pub const DEADLINE: Duration = Duration::from_secs(60);

/// `zeta ARGS`, run to completion (stdin empty).
pub fn zeta(args: &[&str]) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_zeta"));
    command.args(args).stdin(Stdio::null());
    within_deadline(&mut command)
}

/// Runs `command` to completion, failing the test if it is still running
/// after [`DEADLINE`] (a read that hangs, say): it is killed then.
pub fn within_deadline(command: &mut Command) -> Output {
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the zeta binary runs");
    let collect = |pipe: Option<Box<dyn Read + Send>>| {
        thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut pipe) = pipe {
                let _ = pipe.read_to_end(&mut bytes);
            }
            bytes
        })
    };
    let stdout = collect(
        child
            .stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let stderr = collect(
        child
            .stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let status = wait(&mut child);
    Output {
        status,
        stdout: stdout.join().expect("stdout is read"),
        stderr: stderr.join().expect("stderr is read"),
    }
}

fn wait(child: &mut Child) -> std::process::ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("the child can be waited for") {
            return status;
        }
        if start.elapsed() > DEADLINE {
            let _ = child.kill();
            panic!("zeta ran for more than {DEADLINE:?}: it hangs");
        }
        thread::sleep(Duration::from_millis(5));
    }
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
