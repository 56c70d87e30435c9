//! Progress: saved atomically, read back exactly, and anything unusable in
//! the file means a fresh start with a notice, never a crash.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::thread;
use std::time::{Duration, Instant};

use zeta::app::Model;
use zeta::lesson::loader;
use zeta::progress::{Autosave, FORMAT_VERSION, Place, Progress, Store};

fn model() -> Model {
    let lessons = loader::load_embedded().expect("the built-in lessons load");
    Model::new(lessons).expect("there are lessons")
}

fn lesson_index(model: &Model, id: &str) -> usize {
    model
        .lessons()
        .iter()
        .position(|l| l.id == id)
        .expect("the lesson exists")
}

fn progress(lesson: &str, step: usize, solved: &[&str]) -> Progress {
    Progress {
        lesson: lesson.to_string(),
        step,
        solved: solved.iter().map(|s| s.to_string()).collect(),
    }
}

fn store_in(dir: &Path) -> Store {
    Store::at(dir.join("progress.json"))
}

#[test]
fn progress_round_trips_through_the_file() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    assert_eq!(store.load().ok().flatten(), None, "nothing saved yet");
    let saved = progress("underdamped", 3, &["underdamped/a", "roots/b"]);
    store.save(&saved).expect("the save succeeds");
    assert_eq!(store.load().ok().flatten(), Some(saved));
    let text = fs::read_to_string(store.path()).expect("the file");
    assert!(
        text.contains(&format!("\"format_version\": {FORMAT_VERSION}")),
        "{text}"
    );
    let leftovers: Vec<PathBuf> = fs::read_dir(dir.path())
        .expect("the directory")
        .map(|e| e.expect("an entry").path())
        .filter(|p| p != store.path())
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

#[test]
fn the_model_resumes_where_it_was_saved() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let mut before = model();
    before.open(lesson_index(&before, "overdamped"), 2);
    before.restore_solved(["overdamped/x".to_string()]);
    store.save(&Progress::of(&before)).expect("saved");

    let mut after = model();
    Autosave::start(&mut after, Some(store), Place::Resume);
    assert_eq!(after.lesson().id, "overdamped");
    assert_eq!(after.step_index(), 2);
    assert!(after.solved().contains("overdamped/x"));
    assert_eq!(after.notice, None);
}

#[test]
fn a_lesson_asked_for_keeps_its_place_but_gets_the_solved_exercises() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    store
        .save(&progress("overdamped", 3, &["roots/y"]))
        .expect("saved");
    let mut model = model();
    let roots = lesson_index(&model, "roots");
    model.open(roots, 0);
    Autosave::start(&mut model, Some(store), Place::Keep);
    assert_eq!(
        (model.lesson().id.as_str(), model.step_index()),
        ("roots", 0)
    );
    assert!(model.solved().contains("roots/y"));
}

#[test]
fn a_step_past_a_shrunk_lesson_opens_its_last_step() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    store.save(&progress("roots", 99, &[])).expect("saved");
    let mut model = model();
    Autosave::start(&mut model, Some(store), Place::Resume);
    assert_eq!(model.lesson().id, "roots");
    assert_eq!(model.step_index(), model.lesson().steps.len() - 1);
}

#[test]
fn unusable_files_mean_a_fresh_start_with_a_notice() {
    let saved = zeta::progress::to_text(&progress("underdamped", 2, &["underdamped/a"]));
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty", Vec::new(), "empty"),
        (
            "truncated",
            saved.as_bytes()[..saved.len() / 2].to_vec(),
            "EOF",
        ),
        ("garbage", b"\x00\xffzeta\x01".to_vec(), "UTF-8"),
        ("not json", b"lesson = 3".to_vec(), "expected"),
        (
            "wrong version",
            saved
                .replace(
                    &format!("\"format_version\": {FORMAT_VERSION}"),
                    "\"format_version\": 99",
                )
                .into_bytes(),
            "version 99",
        ),
        (
            "unknown lesson",
            saved
                .replace("\"underdamped\"", "\"no-such-lesson\"")
                .into_bytes(),
            "no lesson 'no-such-lesson'",
        ),
    ];
    for (name, bytes, reason) in cases {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let store = store_in(dir.path());
        fs::write(store.path(), &bytes).expect("the file is written");
        let mut model = model();
        let mut autosave = Autosave::start(&mut model, Some(store.clone()), Place::Resume);
        assert_eq!(
            (model.lesson_index(), model.step_index()),
            (0, 0),
            "{name}: a fresh start"
        );
        assert!(model.solved().is_empty(), "{name}: nothing restored");
        let notice = model.notice.clone().unwrap_or_default();
        assert!(
            notice.starts_with("your saved progress could not be read (")
                && notice.ends_with("); starting fresh")
                && notice.contains(reason),
            "{name}: {notice:?} should mention {reason:?}"
        );
        autosave.after_update(&mut model);
        assert_eq!(
            store.load().ok().flatten(),
            Some(Progress::of(&model)),
            "{name}: the fresh start replaces the file"
        );
    }
}

#[test]
fn an_unreadable_file_is_a_fresh_start_too() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    fs::create_dir(store.path()).expect("a directory where the file should be");
    let mut model = model();
    Autosave::start(&mut model, Some(store), Place::Resume);
    assert_eq!((model.lesson_index(), model.step_index()), (0, 0));
    assert!(
        model
            .notice
            .as_deref()
            .is_some_and(|n| n.ends_with("starting fresh")),
        "{:?}",
        model.notice
    );
}

#[test]
fn the_directory_is_created_when_missing() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = Store::at(dir.path().join("state/zeta/progress.json"));
    store
        .save(&progress("roots", 1, &[]))
        .expect("the save creates the directories");
    assert_eq!(store.load().ok().flatten(), Some(progress("roots", 1, &[])));
}

#[test]
fn autosave_writes_only_when_the_progress_changes() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let mut model = model();
    let mut autosave = Autosave::start(&mut model, Some(store.clone()), Place::Resume);
    autosave.after_update(&mut model);
    assert!(store.path().exists(), "a first run saves its place");

    fs::remove_file(store.path()).expect("removed");
    model.selected = 3;
    autosave.after_update(&mut model);
    assert!(!store.path().exists(), "no change of progress, no write");

    model.open(0, 1);
    autosave.after_update(&mut model);
    assert_eq!(store.load().ok().flatten().map(|p| p.step), Some(2));
}

#[test]
fn a_failed_save_is_a_notice() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let blocker = dir.path().join("not-a-directory");
    fs::write(&blocker, "a file").expect("written");
    let store = Store::at(blocker.join("progress.json"));
    let mut model = model();
    let mut autosave = Autosave::start(&mut model, Some(store), Place::Resume);
    // Reading through a file as if it were a directory fails too.
    assert!(
        model
            .notice
            .take()
            .is_some_and(|n| n.contains("could not be read"))
    );
    autosave.after_update(&mut model);
    let notice = model.notice.clone().unwrap_or_default();
    assert!(
        notice.starts_with("your progress could not be saved to "),
        "{notice:?}"
    );
}

#[test]
fn a_save_interrupted_before_the_rename_leaves_the_old_file() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let old = progress("roots", 2, &["roots/a"]);
    store.save(&old).expect("saved");

    // Died after writing the temporary file, before renaming it.
    let new = progress("overdamped", 1, &[]);
    let temporary = store.write_temporary(&new).expect("written");
    assert_eq!(store.load().ok().flatten(), Some(old.clone()));

    // Died half-way through writing the temporary file.
    let text = zeta::progress::to_text(&new);
    fs::write(&temporary, &text.as_bytes()[..text.len() / 3]).expect("written");
    assert_eq!(store.load().ok().flatten(), Some(old));

    // The next save goes through the same temporary name and succeeds.
    store.save(&new).expect("saved");
    assert_eq!(store.load().ok().flatten(), Some(new));
    assert!(!temporary.exists());
}

/// The environment variable that turns [`save_loop_child`] into a process
/// that saves forever into the directory it names.
const SAVE_LOOP_DIR: &str = "ZETA_TEST_SAVE_LOOP_DIR";

/// Not a test by itself: run by [`a_process_killed_at_any_moment_of_a_save_leaves_a_readable_file`]
/// as a child that saves alternating progress until it is killed.
#[test]
fn save_loop_child() {
    let Some(dir) = std::env::var_os(SAVE_LOOP_DIR) else {
        return;
    };
    let store = store_in(Path::new(&dir));
    for round in 0usize.. {
        let step = round % 3 + 1;
        let solved: Vec<String> = (0..round % 50).map(|i| format!("roots/{i}")).collect();
        let refs: Vec<&str> = solved.iter().map(String::as_str).collect();
        if store.save(&progress("roots", step, &refs)).is_err() {
            return;
        }
    }
}

#[test]
fn a_process_killed_at_any_moment_of_a_save_leaves_a_readable_file() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let exe = std::env::current_exe().expect("the test binary");
    for kill in 0..10 {
        let before = fs::read(store.path()).ok();
        let mut child = Command::new(&exe)
            .args(["save_loop_child", "--exact", "--test-threads=1"])
            .env(SAVE_LOOP_DIR, dir.path())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("the child starts");
        // Wait until the child has replaced the file at least once, then
        // kill it wherever it is in its next save.
        let start = Instant::now();
        while fs::read(store.path()).ok() == before {
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "the child never saved"
            );
            thread::sleep(Duration::from_millis(1));
        }
        child.kill().expect("the child is killed");
        child.wait().expect("the child is reaped");
        let loaded = store.load();
        assert!(
            matches!(&loaded, Ok(Some(p)) if p.lesson == "roots" && (1..=3).contains(&p.step)),
            "kill {kill}: {loaded:?}"
        );
    }
}
