//! `zeta --data FILE`: the lab lesson on the student's own record. A bad
//! file is refused before the workbook starts: exit status 2, one line on
//! stderr, nothing on stdout.

mod common;

use std::fs;

use common::cli::bad;

#[test]
fn a_bad_data_file_is_refused_before_the_workbook_starts() {
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name).display().to_string();
    fs::write(path("cell.csv"), "0,1\n0.1,x\n").unwrap();
    fs::write(
        path("flat.csv"),
        (0..40).map(|i| format!("{i},1\n")).collect::<String>(),
    )
    .unwrap();
    fs::write(path("short.csv"), "0,1\n1,2\n").unwrap();
    let missing = bad(&["--data", &path("none.csv")]);
    assert!(missing.contains("none.csv does not exist"), "{missing}");
    let cell = bad(&["--data", &path("cell.csv")]);
    assert!(cell.contains("cell.csv:2:"), "{cell}");
    let flat = bad(&["--data", &path("flat.csv")]);
    assert!(
        flat.contains("the record cannot be identified: the signal is constant"),
        "{flat}"
    );
    let short = bad(&["--data", &path("short.csv")]);
    assert!(
        short.contains("2 samples, a record needs at least 16"),
        "{short}"
    );
}

#[test]
fn data_opens_the_lab_lesson_so_it_takes_no_lesson_and_no_command() {
    let decay = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/decay.csv");
    let both = bad(&["--data", decay, "--lesson", "underdamped"]);
    assert!(
        both.contains("--data") && both.contains("without --lesson"),
        "{both}"
    );
    let command = bad(&["--data", decay, "solve"]);
    assert!(command.contains("--data"), "{command}");
}

#[test]
fn seed_is_a_number_and_takes_neither_data_nor_lesson() {
    let decay = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/decay.csv");
    let both = bad(&["--seed", "7", "--data", decay]);
    assert!(
        both.contains("--seed") && both.contains("either --data or --seed"),
        "{both}"
    );
    let lesson = bad(&["--seed", "7", "--lesson", "underdamped"]);
    assert!(
        lesson.contains("--seed") && lesson.contains("without --lesson"),
        "{lesson}"
    );
    let word = bad(&["--seed", "seven"]);
    assert!(word.contains("--seed"), "{word}");
    let command = bad(&["--seed", "7", "solve"]);
    assert!(command.contains("--seed"), "{command}");
}

#[cfg(unix)]
#[test]
fn a_data_file_that_is_a_device_or_a_fifo_is_refused_unread() {
    let zero = bad(&["--data", "/dev/zero"]);
    assert_eq!(
        zero,
        "zeta: /dev/zero is not a regular file (a FIFO, socket or device), so it is not read"
    );
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.csv");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(made.unwrap().success());
    // Without a writer, opening a FIFO to read would wait forever.
    let line = bad(&["--data", &fifo.display().to_string()]);
    assert!(
        line.ends_with(
            "pipe.csv is not a regular file (a FIFO, socket or device), so it is not read"
        ),
        "{line}"
    );
}
