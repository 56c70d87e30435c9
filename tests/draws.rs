//! Each student's own numbers: the draw pinned by a golden table (a lesson
//! of the test's own, so that editing a shipped lesson never moves it),
//! draws that are pure functions of their key, and every built-in lesson
//! drawn for a thousand students, each draw sound.

use std::sync::OnceLock;

use zeta::app::editor::EditorAction;
use zeta::app::{Action, Model, update};
use zeta::draw::{self, Key};
use zeta::lesson::{Lesson, Setting, Source, loader};

fn lessons() -> &'static [Lesson] {
    static LESSONS: OnceLock<Vec<Lesson>> = OnceLock::new();
    LESSONS.get_or_init(|| loader::load_embedded().expect("the shipped lessons load"))
}

/// A theory lesson whose m, c and k vary, with three exercises.
const GOLDEN: &str = r#"
format_version = 1
id = "golden"
title = "Three numbers"

[vary]
m = { from = 0.05, to = 0.5, step = 0.01 }
c = { from = 0.1, to = 2, step = 0.05 }
k = { from = 20, to = 80, step = 1 }

[[steps]]
title = "Critical damping"
text = "The damping that just stops the swinging."

[steps.exercise]
id = "critical"
question = "c_cr?"
answer = "2*sqrt(k*m)"
unit = "N·s/m"

[[steps]]
title = "Natural frequency"
text = "How fast it swings without damping."

[steps.exercise]
id = "natural"
question = "ωn?"
answer = "sqrt(k/m)"
unit = "rad/s"

[[steps]]
title = "Damping ratio"
text = "The damper against the critical one."

[steps.exercise]
id = "ratio"
question = "ζ?"
answer = "c/(2*sqrt(k*m))"
"#;

fn golden() -> Lesson {
    let source = Source {
        name: "golden.toml".to_string(),
        text: GOLDEN.to_string(),
        records: Default::default(),
    };
    loader::load(&[source])
        .expect("the golden lesson loads")
        .remove(0)
}

/// The drawn m, c, k and the expected answer of exercise `id`.
fn answer(lesson: &Lesson, key: &Key, id: &str) -> ([String; 3], f64) {
    let drawn = draw::draw(lesson, key, 0).unwrap();
    let step = drawn
        .steps
        .iter()
        .find(|s| s.exercise.as_ref().and_then(|e| e.id.as_deref()) == Some(id))
        .unwrap();
    let value = step
        .exercise
        .as_ref()
        .unwrap()
        .expected(&step.scope(&drawn.start))
        .unwrap();
    let texts = drawn.inputs.start_texts();
    ([0, 1, 2].map(|i| texts[i].clone()), value)
}

#[test]
fn a_golden_table_pins_the_draw_of_three_students_and_three_exercises() {
    // Computed by the reference implementation of docs/assignments.md
    // (FNV-1a of the key, SplitMix64, the grids in the panel's order, in a
    // few lines of Python), independently of zeta; a change here changes
    // every student's numbers.
    let table: [(&str, &str, [&str; 3], f64); 9] = [
        ("ana", "critical", ["0.12", "0.85", "69"], 5.754997827975264),
        ("ana", "natural", ["0.12", "0.85", "69"], 23.979157616563597),
        ("ana", "ratio", ["0.12", "0.85", "69"], 0.1476977099570946),
        ("ben", "critical", ["0.24", "1.85", "37"], 5.959865770300536),
        ("ben", "natural", ["0.24", "1.85", "37"], 12.416387021459451),
        ("ben", "ratio", ["0.24", "1.85", "37"], 0.31040967553648624),
        (
            "chen",
            "critical",
            ["0.39", "0.75", "22"],
            5.858327406350724,
        ),
        (
            "chen",
            "natural",
            ["0.39", "0.75", "22"],
            7.5106761619881075,
        ),
        ("chen", "ratio", ["0.39", "0.75", "22"], 0.12802288912479728),
    ];
    let lesson = golden();
    for (student, id, texts, value) in table {
        let key = Key::assignment("golden table", student);
        let (drawn, expected) = answer(&lesson, &key, id);
        assert_eq!(drawn, texts.map(String::from), "{student} {id}");
        assert!(
            (expected / value - 1.0).abs() < 1e-12,
            "{student} {id}: {expected}"
        );
    }
}

#[test]
fn a_draw_is_a_function_of_its_key_alone() {
    let lesson = golden();
    let key = Key::assignment("phrase", "s1");
    let first = answer(&lesson, &key, "ratio");
    assert_eq!(
        answer(&lesson, &key, "ratio"),
        first,
        "the same key, the same numbers"
    );
    let other_student = answer(&lesson, &Key::assignment("phrase", "s2"), "ratio");
    let other_seed = answer(&lesson, &Key::assignment("other phrase", "s1"), "ratio");
    let practice = answer(&lesson, &Key::practice("s1"), "ratio");
    assert_ne!(other_student.0, first.0);
    assert_ne!(other_seed.0, first.0);
    assert_ne!(
        practice.0, first.0,
        "practice numbers are not the assignment's"
    );
    let again = draw::draw(&lesson, &key, 1).unwrap();
    assert_ne!(
        again.inputs.start_texts()[..3],
        first.0,
        "round 1 is a fresh set"
    );
    // Different lessons draw different numbers for the same student.
    let underdamped = |id: &str| {
        let lesson = lessons().iter().find(|l| l.id == id).unwrap();
        draw::draw(lesson, &key, 0).unwrap().inputs.start_texts()
    };
    assert_ne!(underdamped("underdamped"), underdamped("explorer"));
}

#[test]
fn without_a_vary_table_every_student_gets_the_lessons_own_numbers() {
    let source = Source {
        name: "plain.toml".to_string(),
        text: GOLDEN.replace("[vary]", "[params]").replace(
            "m = { from = 0.05, to = 0.5, step = 0.01 }\nc = { from = 0.1, to = 2, step = 0.05 }\nk = { from = 20, to = 80, step = 1 }",
            "c = 0.5",
        ),
        records: Default::default(),
    };
    let lesson = loader::load(&[source]).unwrap().remove(0);
    let drawn = draw::draw(&lesson, &Key::practice("s1"), 0).unwrap();
    assert_eq!(drawn, lesson);
}

/// How many student ids each built-in lesson is drawn for.
const STUDENTS: usize = 1000;

#[test]
fn every_built_in_lesson_draws_for_a_thousand_students_and_keeps_its_assumptions() {
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    std::thread::scope(|scope| {
        for thread in 0..threads {
            scope.spawn(move || {
                for i in (thread..STUDENTS).step_by(threads) {
                    let key = Key::assignment("a thousand students", &format!("s{i}"));
                    for lesson in lessons() {
                        assert!(lesson.vary.is_some(), "{} declares no [vary]", lesson.id);
                        let drawn = draw::draw(lesson, &key, 0)
                            .unwrap_or_else(|e| panic!("student s{i}: {e}"));
                        assert!(drawn.drawn);
                        for (n, step) in drawn.steps.iter().enumerate() {
                            assert_eq!(
                                step.broken_assumption(&drawn.start),
                                None,
                                "{} step {} for s{i}",
                                lesson.id,
                                n + 1
                            );
                        }
                    }
                }
            });
        }
    });
}

/// The workbook on the shipped lessons drawn for `student`, at step `step`
/// (from 1) of lesson `id`.
fn workbook_for(student: &str, id: &str, step: usize) -> Model {
    let mut model = Model::new(lessons().to_vec()).unwrap();
    update(&mut model, Action::DrawFor(Key::practice(student)));
    let index = model.lessons().iter().position(|l| l.id == id).unwrap();
    model.open(index, step - 1);
    model
}

/// Types `answer` into the current step's exercise; whether it was solved.
fn answer_with(model: &mut Model, answer: &str) -> bool {
    update(model, Action::StartAnswer);
    update(model, Action::Editor(EditorAction::Clear));
    update(
        model,
        Action::Editor(EditorAction::Paste(answer.to_string())),
    );
    update(model, Action::Commit);
    model.is_solved()
}

#[test]
fn the_text_says_whose_numbers_it_quotes_beside_the_students_own() {
    let tutorial = lessons()
        .iter()
        .find(|l| l.id == "spring-pendulum")
        .unwrap();
    let drawn = draw::draw(tutorial, &Key::practice("s7"), 0).unwrap();
    let at = drawn.inputs.names().iter().position(|&n| n == "m").unwrap();
    let m = &drawn.inputs.start_texts()[at];
    assert!(
        drawn.steps[0].text.contains(&format!(
            "the tutorial's data a 2 kg bob (yours has {m} kg)"
        )),
        "{}",
        drawn.steps[0].text
    );
    assert!(
        !tutorial.steps[0].text.contains("yours"),
        "without a student the tutorial's numbers alone"
    );
    assert!(!tutorial.steps[0].text.contains('{'));
}

#[test]
fn an_exercise_is_graded_on_the_students_own_numbers() {
    let mut model = workbook_for("s1", "underdamped", 2);
    let start = &model.lesson().start;
    let zeta = |s: &Setting| {
        s.value("c").unwrap() / (2.0 * (s.value("k").unwrap() * s.value("m").unwrap()).sqrt())
    };
    let own = zeta(start);
    assert!(
        (own / 0.125 - 1.0).abs() > 0.05,
        "s1's ζ is not the tutorial's"
    );
    assert!(
        model
            .step()
            .exercise
            .as_ref()
            .unwrap()
            .question
            .contains("your underdamped curve")
    );
    assert!(
        !answer_with(&mut model, "0.125"),
        "the tutorial's answer is wrong for s1"
    );
    let other = workbook_for("s2", "underdamped", 2);
    let theirs = zeta(&other.lesson().start);
    assert!((theirs / own - 1.0).abs() > 0.05);
    assert!(
        !answer_with(&mut model, &theirs.to_string()),
        "s2's answer is wrong for s1"
    );
    assert!(answer_with(&mut model, &own.to_string()));
}

#[test]
fn the_fresh_numbers_key_draws_a_new_set_and_keeps_what_was_solved() {
    let mut model = workbook_for("s1", "underdamped", 2);
    let first = model.lesson().inputs.start_texts();
    let own = model.lesson().steps[1]
        .exercise
        .as_ref()
        .unwrap()
        .expected(&model.step().scope(&model.lesson().start))
        .unwrap();
    assert!(answer_with(&mut model, &own.to_string()));
    update(&mut model, Action::Redraw);
    let second = model.lesson().inputs.start_texts();
    assert_ne!(first, second, "a fresh set");
    assert_eq!(model.setting().values().len(), 5);
    assert_eq!(
        model.setting().source_texts(),
        second.as_slice(),
        "the panel starts from it"
    );
    assert!(model.is_solved(), "what was solved stays solved");
    assert!(model.notice.as_deref().unwrap().contains("practice set 1"));
    let others: Vec<_> = model
        .lessons()
        .iter()
        .filter(|l| l.id != "underdamped")
        .map(|l| l.inputs.start_texts())
        .collect();
    let again = workbook_for("s1", "underdamped", 2);
    let unchanged: Vec<_> = again
        .lessons()
        .iter()
        .filter(|l| l.id != "underdamped")
        .map(|l| l.inputs.start_texts())
        .collect();
    assert_eq!(
        others, unchanged,
        "the other lessons keep the student's own set"
    );
}
