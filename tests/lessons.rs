//! The lesson engine end to end: the shipped lessons, the documented example
//! and tables, broken fixtures and their `file:line:column` messages.

use std::path::Path;

use zeta::expr::Expr;
use zeta::lesson::pretty::{self, Style};
use zeta::lesson::scope::{FUNCTIONS, NameInfo, VARIABLES};
use zeta::lesson::{Lesson, PhysicsScope, Problem, Source, loader};
use zeta::physics::Params;

const DOC: &str = include_str!("../docs/lesson-format.md");
const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/lessons");

fn listed(problems: &[Problem]) -> String {
    let lines: Vec<String> = problems.iter().map(ToString::to_string).collect();
    lines.join("\n")
}

fn load_fixtures(folder: &str) -> Result<Vec<Lesson>, Vec<Problem>> {
    loader::load_dir(&Path::new(FIXTURES).join(folder))
}

#[test]
fn shipped_lessons_load_and_validate_without_problems() {
    match loader::load_embedded() {
        Ok(lessons) => assert!(!lessons.is_empty(), "no lessons embedded"),
        Err(problems) => panic!("{} problems:\n{}", problems.len(), listed(&problems)),
    }
}

/// The one ```toml block of the format documentation.
fn documented_example() -> Source {
    let start = DOC.find("```toml\n").expect("the doc has a ```toml block") + "```toml\n".len();
    let end = start + DOC[start..].find("```").expect("the block is closed");
    assert!(
        !DOC[end + 3..].contains("```toml"),
        "only one ```toml block"
    );
    Source {
        name: "docs/lesson-format.md".to_string(),
        text: DOC[start..end].to_string(),
    }
}

#[test]
fn documented_example_loads_and_renders_as_documented() {
    let lessons = loader::load(&[documented_example()])
        .unwrap_or_else(|problems| panic!("{}", listed(&problems)));
    let lesson = &lessons[0];
    assert_eq!(
        (lesson.id.as_str(), lesson.steps.len()),
        ("damped-frequency", 2)
    );
    let physics = PhysicsScope::new(&lesson.params).unwrap();
    let step = &lesson.steps[0];
    let rendered = step.render(&physics);
    for formula in &rendered {
        let value = formula.value.as_ref().unwrap();
        let substituted = formula.substituted.as_ref().unwrap();
        for shown in [&formula.symbolic, substituted, value] {
            assert!(
                DOC.contains(shown.as_str()),
                "the doc does not show {shown}"
            );
        }
    }
    assert_eq!(rendered[0].value, Ok("19.843 rad/s".to_string()));
    assert_eq!(rendered[1].value, Ok("−2.500 ± j19.843 1/s".to_string()));
    assert!(step.run_checks(&physics).iter().all(|check| check.passed));

    let critical = step.presets[1].apply(&lesson.params).unwrap();
    let physics = PhysicsScope::new(&critical).unwrap();
    let undefined = "ωd is undefined: the motion does not oscillate (ζ ≥ 1)";
    assert_eq!(step.render(&physics)[0].value, Err(undefined.to_string()));
    assert!(DOC.contains(undefined));
}

/// The markdown table the documentation must show for `names`.
fn table(names: &[NameInfo]) -> String {
    let mut text =
        "| name | meaning | unit | defined when |\n| --- | --- | --- | --- |\n".to_string();
    for n in names {
        text.push_str(&format!(
            "| `{}` | {} | {} | {} |\n",
            n.name, n.meaning, n.unit, n.defined
        ));
    }
    text
}

#[test]
fn documented_names_are_the_names_of_the_scope() {
    for names in [VARIABLES, FUNCTIONS] {
        let expected = table(names);
        assert!(
            DOC.contains(&expected),
            "docs/lesson-format.md should show:\n{expected}"
        );
        for n in names {
            let cells = [n.name, n.meaning, n.unit, n.defined];
            assert!(
                !cells.iter().any(|c| c.contains('|')),
                "'|' breaks the table: {n:?}"
            );
        }
    }
}

/// The backticked items of one table cell: "`a`, `b`" → ["a", "b"].
fn items(cell: &str) -> Vec<&str> {
    cell.split('`').skip(1).step_by(2).collect()
}

#[test]
fn documented_rendering_rules_hold() {
    let section = &DOC[DOC.find("How a formula is shown:").unwrap()..];
    let rows = section
        .lines()
        .skip_while(|l| !l.starts_with("| `"))
        .take_while(|l| l.starts_with('|'));
    let physics = PhysicsScope::new(&Params::REFERENCE).unwrap();
    let values = |name: &str| match physics.binding(name) {
        Some(zeta::lesson::scope::Binding::Value(value)) => Some(value),
        _ => None,
    };
    let mut checked = 0;
    for row in rows {
        let cells: Vec<&str> = row.trim_matches('|').split(" | ").collect();
        let (written, symbolic, substituted) = (items(cells[0]), items(cells[1]), items(cells[2]));
        assert_eq!(written.len(), symbolic.len(), "{row}");
        for (i, input) in written.iter().enumerate() {
            let expr = Expr::parse(input).unwrap();
            assert_eq!(
                pretty::write(&expr, Style::Symbolic).as_deref(),
                Some(symbolic[i]),
                "{row}"
            );
            if let Some(expected) = substituted.get(i) {
                let shown = pretty::write(&expr, Style::Substituted(&values));
                assert_eq!(shown.as_deref(), Some(*expected), "{row}");
            }
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} rules found");
}

#[test]
fn good_fixtures_load_sorted_by_order_then_id() {
    let lessons = load_fixtures("good").unwrap_or_else(|problems| panic!("{}", listed(&problems)));
    let ids: Vec<&str> = lessons.iter().map(|l| l.id.as_str()).collect();
    assert_eq!(ids, ["first", "second"]);
}

#[test]
fn an_expression_for_c_makes_the_system_critically_damped() {
    let lessons = load_fixtures("good").unwrap();
    let lesson = &lessons[1];
    assert_eq!(lesson.params.c, 4.0);
    let physics = PhysicsScope::new(&lesson.params).unwrap();
    let zeta = &lesson.steps[0].render(&physics)[0];
    assert_eq!(zeta.symbolic, "ζ = c/c_cr");
    assert_eq!(zeta.value, Ok("1.000".to_string()));
    assert_eq!(physics.regime().name(), "critically damped");
}

#[test]
fn every_broken_fixture_is_reported_at_its_place() {
    let problems = load_fixtures("broken").expect_err("the broken fixtures must not load");
    let prefix = format!("{FIXTURES}/broken/");
    let shown: Vec<String> = problems
        .iter()
        .map(|p| p.to_string().replace(&prefix, ""))
        .collect();
    let expected = [
        "bad-formula.toml:10:9: the left side of '=' must be a name, e.g. omega_d = omega_n*sqrt(1 - zeta^2)",
        "bad-formula.toml:13:36: missing 2 ')', the innermost for '('",
        "bad-id.toml:2:6: id 'Bad Id' must be lowercase letters, digits and '-'",
        "bad-param.toml:6:13: c: unknown name 'kk'",
        "bad-preset.toml:11:5: preset 'no spring': k must be greater than 0 (without a spring the damping ratio is undefined), got 0",
        "bad-tolerance.toml:18:13: tolerance must be greater than 0, got 0",
        "bad-toml.toml:3:27: invalid basic string, expected `\"`",
        "duplicate-id-b.toml:2:6: duplicate id 'twin': duplicate-id-a.toml:2:6 uses it too",
        "missing-exercise.toml:2:6: lesson 'missing-exercise' has no exercise: give at least one step a [steps.exercise]",
        "missing-id.toml:1:1: missing field `id`",
        "no-steps.toml:4:9: a lesson needs at least one step",
        "preset-division.toml:14:10: with preset 'c = 8': division by zero",
        "too-many-hints.toml:18:24: too many hints: at most 2, found 3",
        "undefined-at-start.toml:13:8: at the starting parameters: ωd is undefined: the motion does not oscillate (ζ ≥ 1)",
        "unknown-check.toml:8:11: unknown variant `energy_balance`, expected one of `characteristic_equation`, `equation_of_motion`, `initial_conditions`, `constants`",
        "unknown-field.toml:8:1: unknown field `colour`, expected one of `title`, `text`, `formulas`, `after`, `checks`, `plot`, `presets`, `exercise`",
        "unknown-name.toml:10:36: unknown name 'zetaa'",
        "unknown-plot.toml:8:8: unknown variant `spectrum`, expected one of `response`, `overlay`, `phase`, `roots`, `energy`",
        "wrong-version.toml:1:18: format_version 2 is not supported: this zeta reads format_version 1",
    ];
    assert_eq!(shown, expected);
}

#[test]
fn a_folder_without_lessons_is_a_problem() {
    let problems = loader::load_dir(Path::new(FIXTURES)).unwrap_err();
    assert_eq!(problems.len(), 1);
    assert!(
        problems[0]
            .to_string()
            .ends_with("no lesson files (*.toml) in this folder")
    );
}

/// Runs the zeta binary with `args`.
fn zeta(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_zeta"))
        .args(args)
        .output()
        .expect("the zeta binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn check_lessons_passes_a_good_folder_and_the_built_in_lessons() {
    let good = format!("{FIXTURES}/good");
    let output = zeta(&["check-lessons", &good]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    assert_eq!(text(&output.stdout), "2 lessons, 2 steps: no problems\n");
    assert_eq!(text(&output.stderr), "");

    let built_in = zeta(&["check-lessons"]);
    assert_eq!(
        built_in.status.code(),
        Some(0),
        "{}",
        text(&built_in.stderr)
    );
    assert!(text(&built_in.stdout).ends_with("steps: no problems\n"));
}

#[test]
fn check_lessons_lists_every_problem_and_exits_2() {
    let broken = format!("{FIXTURES}/broken");
    let output = zeta(&["check-lessons", &broken]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(text(&output.stdout), "");
    let stderr = text(&output.stderr);
    let lines: Vec<&str> = stderr.lines().collect();
    let expected = load_fixtures("broken").unwrap_err();
    assert_eq!(lines.len(), expected.len() + 1, "{stderr}");
    for (line, problem) in lines.iter().zip(&expected) {
        assert_eq!(*line, problem.to_string());
    }
    assert_eq!(
        lines[expected.len()],
        format!("zeta: {} problems in the lesson files", expected.len())
    );
}

#[test]
fn lessons_lists_id_steps_and_title_and_honours_the_lessons_option() {
    let good = format!("{FIXTURES}/good");
    let output = zeta(&["--lessons", &good, "lessons"]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    assert_eq!(
        text(&output.stdout),
        "first   1 step  Listed first: order 1\nsecond  1 step  Listed second: order 2\n"
    );
}

#[test]
fn lessons_json_is_an_array_with_id_title_and_step_count() {
    let output = zeta(&["lessons", "--json"]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let listed: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    let lessons = loader::load_embedded().unwrap();
    let array = listed.as_array().expect("an array");
    assert_eq!(array.len(), lessons.len());
    for (entry, lesson) in array.iter().zip(&lessons) {
        assert_eq!(entry["id"], lesson.id.as_str());
        assert_eq!(entry["title"], lesson.title.as_str());
        assert_eq!(entry["steps"], lesson.steps.len());
        assert_eq!(entry["order"], lesson.order);
        assert_eq!(entry["summary"], lesson.summary.as_str());
    }
}

#[test]
fn lessons_from_a_broken_folder_exit_2_with_the_problems() {
    let broken = format!("{FIXTURES}/broken");
    let output = zeta(&["lessons", "--lessons", &broken]);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(text(&output.stdout), "");
    assert!(text(&output.stderr).contains("unknown-name.toml:10:36: unknown name 'zetaa'"));
}
