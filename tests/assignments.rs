//! Assignments: the documented example checked and keyed as
//! docs/assignments.md says, every check-assignment problem at its
//! file:line:column, a teacher's own lessons, and the key's JSON in the
//! shape scripts rely on, its answers the workbook's own for that student.

mod common;

use std::path::Path;

use common::cli::{stderr, stdout, success, zeta};
use serde_json::Value;
use zeta::draw::{self, Key};
use zeta::lesson::loader;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/assignments");
const DOC: &str = include_str!("../docs/assignments.md");

/// The assignment of docs/assignments.md, written to a temporary folder.
fn documented() -> (tempfile::TempDir, String) {
    let start = DOC.find("```toml\n").expect("the doc has a TOML example") + 8;
    let end = start + DOC[start..].find("```").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hw3.toml");
    std::fs::write(&path, &DOC[start..end]).unwrap();
    (dir, path.display().to_string())
}

#[test]
fn the_documented_assignment_checks_as_the_doc_says() {
    let (_dir, path) = documented();
    let said = success(&["check-assignment", &path]);
    let line = said.trim_end();
    assert!(
        line.starts_with("hw-damping (Homework 3: damping ratio and the critical coefficient): "),
        "{line}"
    );
    assert!(line.ends_with(" attempt(s) each: no problems"), "{line}");
    let counts = line.split("): ").nth(1).unwrap();
    let (summary, _) = counts.split_once(", 3 attempt").unwrap();
    assert!(
        DOC.contains(&format!("prints `hw-damping (Homework 3: …): {summary}")),
        "{summary}"
    );
}

#[test]
fn every_problem_of_an_assignment_is_named_at_its_place() {
    let output = zeta(&[
        "check-assignment",
        &format!("{FIXTURES}/broken/problems.toml"),
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(stdout(&output), "");
    let prefix = format!("{FIXTURES}/broken/");
    let lines: Vec<String> = stderr(&output)
        .lines()
        .map(|line| line.replace(&prefix, ""))
        .collect();
    assert_eq!(lines.len(), 7, "{lines:?}");
    assert_eq!(
        lines[0],
        "problems.toml:1:6: the id 'Homework 1' must be lowercase letters, digits and '-' (it names the hand-ins)"
    );
    assert_eq!(
        lines[1],
        "problems.toml:1:1: the assignment has no seed: add seed = \"a phrase of your own\" (with each student's id it draws their numbers)"
    );
    assert_eq!(
        lines[2],
        "problems.toml:3:12: attempts must be from 1 to 100, got 0"
    );
    assert!(
        lines[3]
            .starts_with("problems.toml:4:14: no lesson 'nosuch' (the lessons: viscous-damping, "),
        "{}",
        lines[3]
    );
    assert!(
        lines[4].starts_with(
            "problems.toml:4:29: lesson 'underdamped' has no exercise 'nosuch' (its exercises: "
        ) && lines[4].contains("caption-zeta"),
        "{}",
        lines[4]
    );
    assert_eq!(
        lines[5],
        "problems.toml:4:79: underdamped/caption-zeta is named twice"
    );
    assert_eq!(lines[6], "zeta: 6 problem(s) in the assignment");
    let unknown = zeta(&[
        "check-assignment",
        &format!("{FIXTURES}/broken/unknown-field.toml"),
    ]);
    assert_eq!(unknown.status.code(), Some(2));
    let line = stderr(&unknown)
        .lines()
        .next()
        .unwrap()
        .replace(&prefix, "");
    assert!(
        line.starts_with("unknown-field.toml:6:1: unknown field `points`"),
        "{line}"
    );
    let missing = zeta(&["check-assignment", &format!("{FIXTURES}/broken/none.toml")]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        stderr(&missing).contains("none.toml: no such file"),
        "{}",
        stderr(&missing)
    );
}

#[test]
fn a_teachers_own_lessons_are_read_beside_the_assignment_and_must_vary() {
    let output = zeta(&[
        "check-assignment",
        &format!("{FIXTURES}/own-lessons/hw.toml"),
    ]);
    assert_eq!(output.status.code(), Some(2));
    let first = stderr(&output).lines().next().unwrap().to_string();
    assert!(
        first.ends_with("hw.toml:6:23: lesson 'fixed' declares no [vary]: every student would have the same numbers"),
        "{first}"
    );
}

#[test]
fn the_key_gives_each_students_own_numbers_and_answers_in_the_documented_shape() {
    let (_dir, path) = documented();
    let key = |student: &str| -> Value {
        let text = success(&[
            "grade",
            "--assignment",
            &path,
            "--key",
            "--student",
            student,
            "--json",
        ]);
        serde_json::from_str(&text).expect("the key is JSON")
    };
    let ana = key("ana");
    assert_eq!(ana["assignment"], "hw-damping");
    assert_eq!(ana["student"], "ana");
    let exercises = ana["exercises"].as_array().unwrap();
    assert_eq!(exercises[0]["id"], "underdamped/caption-zeta");
    let params = exercises[0]["params"].as_object().unwrap();
    let names: Vec<&str> = params.keys().map(String::as_str).collect();
    let mut expected_names = vec!["m", "c", "k", "x0", "v0"];
    expected_names.sort_unstable();
    let mut sorted = names.clone();
    sorted.sort_unstable();
    assert_eq!(sorted, expected_names);
    // The workbook's own numbers for ana in this assignment.
    let lessons = loader::load_embedded().unwrap();
    let underdamped = lessons.iter().find(|l| l.id == "underdamped").unwrap();
    let drawn = draw::draw(
        underdamped,
        &Key::assignment("autumn term, section B", "ana"),
        0,
    )
    .unwrap();
    let m = params["m"].as_f64().unwrap();
    assert_eq!(Some(m), drawn.start.value("m"));
    let answer = &exercises[0]["answer"];
    let zeta_ana =
        params["c"].as_f64().unwrap() / (2.0 * (params["k"].as_f64().unwrap() * m).sqrt());
    assert!((answer["value"].as_f64().unwrap() / zeta_ana - 1.0).abs() < 1e-12);
    assert_eq!(answer["unit"], "");
    assert_eq!(exercises[1]["id"], "underdamped/quadrant-threshold");
    assert_eq!(exercises[1]["answer"]["formula"], "-c*x0/(2*m)");
    assert!(exercises.len() > 2);
    assert!(
        exercises[2..]
            .iter()
            .all(|e| e["id"].as_str().unwrap().starts_with("critical-damping/"))
    );
    // The documented key is s123's.
    let documented = key("s123");
    let first = &documented["exercises"][0];
    let p = &first["params"];
    let line = format!(
        "\"params\": {{\"m\": {}, \"c\": {}, \"k\": {}, \"x0\": {}, \"v0\": {}}},",
        p["m"],
        p["c"],
        p["k"].as_f64().unwrap(),
        p["x0"],
        p["v0"].as_f64().unwrap()
    );
    assert!(DOC.contains(&line), "{line}");
    let value = format!(
        "\"answer\": {{\"value\": {}, \"unit\": \"\"}}",
        first["answer"]["value"]
    );
    assert!(DOC.contains(&value), "{value}");
    let ben = key("ben");
    assert_ne!(ben["exercises"][0]["params"], ana["exercises"][0]["params"]);
    // As text too, one exercise after the other.
    let text = success(&["grade", "--assignment", &path, "--key", "--student", "ana"]);
    assert!(text.starts_with("hw-damping · Homework 3: damping ratio and the critical coefficient · the key for ana\n"), "{text}");
    assert!(text.contains("underdamped/caption-zeta\n  m = "), "{text}");
}

#[test]
fn the_key_needs_a_valid_student() {
    let (_dir, path) = documented();
    let output = zeta(&["grade", "--assignment", &path, "--key", "--student", "a/b"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output)
            .contains("--student: a student id has letters, digits and . _ - @ + only, not '/'"),
        "{}",
        stderr(&output)
    );
    let output = zeta(&["grade", "--assignment", &path, "--key"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(Path::new(&path).exists());
}

#[test]
fn render_draws_the_frame_the_student_sees_in_the_assignment() {
    let (_dir, path) = documented();
    let frame = |extra: &[&str]| {
        let mut args = vec![
            "render",
            "--lesson",
            "underdamped",
            "--step",
            "2",
            "--student",
            "s123",
        ];
        args.extend_from_slice(extra);
        success(&args)
    };
    let in_assignment = frame(&["--assignment", &path]);
    let key = success(&[
        "grade",
        "--assignment",
        &path,
        "--key",
        "--student",
        "s123",
        "--json",
    ]);
    let key: Value = serde_json::from_str(&key).unwrap();
    let m = key["exercises"][0]["params"]["m"].as_f64().unwrap();
    assert!(
        in_assignment.starts_with("zeta · s123 · 7 "),
        "{in_assignment}"
    );
    assert!(
        in_assignment
            .lines()
            .any(|l| l.contains(&format!(" m   {m} "))),
        "the panel starts from the key's m = {m}: {in_assignment}"
    );
    assert!(
        in_assignment.contains("ζ = ?"),
        "the student's own ζ is masked: {in_assignment}"
    );
    assert_ne!(
        in_assignment,
        frame(&[]),
        "the assignment's numbers are not the practice ones"
    );
    let output = zeta(&[
        "render",
        "--lesson",
        "underdamped",
        "--step",
        "2",
        "--assignment",
        &path,
    ]);
    assert_eq!(
        output.status.code(),
        Some(2),
        "an assignment's frame is a student's"
    );
}

#[test]
fn an_assignments_numbers_stay_when_the_fresh_numbers_key_is_pressed() {
    use zeta::app::{Action, Model, update};
    let lessons = loader::load_embedded().unwrap();
    let mut model = Model::new(lessons).unwrap();
    update(
        &mut model,
        Action::DrawAssignment(Key::assignment("autumn", "s1")),
    );
    let before = model.lesson().inputs.start_texts();
    update(&mut model, Action::Redraw);
    assert_eq!(model.lesson().inputs.start_texts(), before);
    assert!(
        model
            .notice
            .as_deref()
            .unwrap()
            .contains("your numbers are the assignment's"),
        "{:?}",
        model.notice
    );
}
