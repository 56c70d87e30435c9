//! `zeta response` streams: its peak memory stays far below the size of its
//! output. The real binary writes 2 × 10⁶ CSV rows (about 180 MB) into a pipe
//! that this test drains slowly enough for the child to block on it; near the
//! end, while the child is still alive, its peak resident set size (VmHWM in
//! /proc/<pid>/status) is read and bounded.
//!
//! Linux only: elsewhere (no /proc/<pid>/status) the test is ignored, so it
//! shows as not run rather than passing without checking.

use std::fs;
use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};

/// Rows after the header.
const SAMPLES: usize = 2_000_000;

/// The peak resident set size allowed, in bytes. Measured: about 4 MB in a
/// release build and 5 MB in a debug build, whatever N.
const PEAK_RSS_BOUND: u64 = 16 << 20;

/// After how many lines read the child's peak memory is sampled: near the
/// end, when almost all of the output has passed through the pipe, but with
/// far more than a pipe's and a write buffer's worth still to come.
const PROBES: [usize; 3] = [1_900_000, 1_950_000, 1_990_000];

/// The peak resident set size of a live process, in bytes, from the
/// `VmHWM:   3704 kB` line of its status; `None` once it has exited.
fn peak_rss(pid: u32) -> Option<u64> {
    let status = fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|line| line.starts_with("VmHWM:"))?;
    let kilobytes = line.split_whitespace().nth(1)?.parse::<u64>().ok()?;
    Some(kilobytes * 1024)
}

fn spawn_response() -> Child {
    Command::new(env!("CARGO_BIN_EXE_zeta"))
        .args(["response", "--t-end", "10", "--samples"])
        .arg(SAMPLES.to_string())
        .args(["--format", "csv"])
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("the zeta binary starts")
}

#[test]
#[cfg_attr(
    not(target_os = "linux"),
    ignore = "peak memory is read from /proc/<pid>/status, which only Linux has"
)]
fn response_streams_without_growing_memory() {
    let mut child = spawn_response();
    let pid = child.id();
    let stdout = child.stdout.take().expect("stdout is piped");
    let mut reader = BufReader::with_capacity(1 << 16, stdout);
    let (mut lines, mut bytes) = (0usize, 0u64);
    let mut probes = PROBES.iter().peekable();
    let mut peaks = Vec::new();
    loop {
        let chunk = reader.fill_buf().expect("stdout can be read");
        if chunk.is_empty() {
            break;
        }
        lines += chunk.iter().filter(|&&byte| byte == b'\n').count();
        let length = chunk.len();
        bytes += length as u64;
        reader.consume(length);
        while probes.next_if(|&&probe| lines >= probe).is_some() {
            peaks.extend(peak_rss(pid));
        }
    }
    let status = child.wait().expect("the child can be waited for");
    assert!(status.success(), "zeta response failed: {status}");
    assert_eq!(lines, SAMPLES + 1, "header plus one row a sample");
    assert!(
        bytes > 10 * PEAK_RSS_BOUND,
        "the output ({bytes} bytes) must dwarf the bound for the test to mean anything"
    );
    assert!(
        !peaks.is_empty(),
        "the child exited before its memory could be read"
    );
    for peak in peaks {
        assert!(
            peak < PEAK_RSS_BOUND,
            "peak RSS {peak} bytes while writing {bytes} bytes (bound {PEAK_RSS_BOUND})"
        );
    }
}
