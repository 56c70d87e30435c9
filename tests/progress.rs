//! Progress: saved atomically and merged under a lock, read back exactly;
//! whatever is wrong with the file, the student's solved exercises are
//! never destroyed: a bad position resets only the position, a damaged
//! file is kept as a backup, a newer or unreadable one is never written.

mod common;

use std::fs;
#[cfg(unix)]
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::thread;
use std::time::{Duration, Instant, SystemTime};

use zeta::app::editor::EditorAction;
use zeta::app::{Action, Model, update};
use zeta::lesson::Grade;
use zeta::progress::{
    Autosave, FORMAT_VERSION, Place, Progress, Refusal, STALE_AFTER, Store, to_text,
};

use common::model;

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
        revealed: Default::default(),
    }
}

fn store_in(dir: &Path) -> Store {
    Store::at(dir.join("progress.json"))
}

/// The progress in the store's file, if it has a usable position.
fn loaded(store: &Store) -> Option<Progress> {
    let saved = store.load().ok().flatten()?;
    let (lesson, step) = saved.position.ok()?;
    Some(Progress {
        lesson,
        step,
        solved: saved.solved,
        revealed: saved.revealed,
    })
}

/// Saves `progress` to `store` as the workbook does with a change: a lock
/// another saver held for [`zeta::progress::LOCK_WAIT`] (a loaded machine,
/// writers saving at once) is tried again, as the workbook tries again at
/// its next change; any other refusal fails the test.
fn save_until_unlocked(store: &Store, progress: &Progress) {
    for _ in 0..100 {
        match store.save(progress) {
            Err(Refusal::Locked) => continue,
            result => {
                result.expect("saved");
                return;
            }
        }
    }
    panic!("the lock was never free in 100 tries");
}

/// The names in `dir` other than the progress file and its lock file.
fn others(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .expect("the directory")
        .map(|e| {
            e.expect("an entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n != "progress.json" && n != ".progress.json.lock")
        .collect();
    names.sort();
    names
}

/// A model started from a file holding `text`, and its autosave.
fn started_from(dir: &Path, text: &[u8]) -> (Model, Autosave, Store) {
    let store = store_in(dir);
    fs::write(store.path(), text).expect("the file is written");
    let mut model = model();
    let autosave = Autosave::start(&mut model, Some(store.clone()), Place::Resume);
    (model, autosave, store)
}

#[test]
fn progress_round_trips_through_the_file() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    assert_eq!(loaded(&store), None, "nothing saved yet");
    let saved = progress("underdamped", 3, &["underdamped/a", "roots/b"]);
    store.save(&saved).expect("the save succeeds");
    assert_eq!(loaded(&store), Some(saved));
    let text = fs::read_to_string(store.path()).expect("the file");
    assert!(
        text.contains(&format!("\"format_version\": {FORMAT_VERSION}")),
        "{text}"
    );
    assert!(
        others(dir.path()).is_empty(),
        "{:?} left",
        others(dir.path())
    );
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
fn an_unusable_position_resets_only_the_position() {
    let solved = r#""solved": ["roots/a", "gone/b"]"#;
    let cases = [
        (
            format!(r#"{{"format_version": 1, "lesson": "no-such-lesson", "step": 2, {solved}}}"#),
            "no lesson 'no-such-lesson'",
        ),
        (
            format!(r#"{{"format_version": 1, "lesson": "roots", "step": 0, {solved}}}"#),
            "step 0 does not exist",
        ),
        (
            format!(r#"{{"format_version": 1, "lesson": "roots", "step": -3, {solved}}}"#),
            "step -3",
        ),
        (
            format!(r#"{{"format_version": 1, "lesson": "roots", {solved}}}"#),
            "no step",
        ),
    ];
    for (text, reason) in cases {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let (mut model, mut autosave, store) = started_from(dir.path(), text.as_bytes());
        assert_eq!((model.lesson_index(), model.step_index()), (0, 0), "{text}");
        assert!(
            model.solved().contains("roots/a") && model.solved().contains("gone/b"),
            "{text}: {:?}",
            model.solved()
        );
        let notice = model.notice.clone().unwrap_or_default();
        assert!(
            notice.contains(reason) && notice.contains("your solved exercises are kept"),
            "{text}: {notice:?}"
        );
        autosave.after_update(&mut model);
        let saved = loaded(&store).expect("saved with the first lesson's position");
        assert_eq!(saved.step, 1, "{text}");
        assert!(
            saved.solved.contains("roots/a") && saved.solved.contains("gone/b"),
            "{text}: {saved:?}"
        );
        assert!(others(dir.path()).is_empty(), "{text}: no backup needed");
    }
}

#[test]
fn unknown_fields_are_kept_on_save() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let text = r#"{"format_version": 1, "lesson": "roots", "step": 1, "solved": [],
        "theme": {"colours": ["dark", 3]}, "notes": "from a teacher"}"#;
    let (mut model, mut autosave, store) = started_from(dir.path(), text.as_bytes());
    assert_eq!(model.notice, None, "an unknown field is no problem");
    model.open(lesson_index(&model, "overdamped"), 1);
    autosave.after_update(&mut model);
    let saved = store.load().expect("reads").expect("exists");
    assert_eq!(saved.position, Ok(("overdamped".to_string(), 2)));
    let extra: Vec<(&str, &str)> = saved
        .extra
        .0
        .iter()
        .map(|(name, raw)| (name.as_str(), raw.get()))
        .collect();
    assert_eq!(
        extra,
        [
            ("notes", r#""from a teacher""#),
            ("theme", r#"{"colours": ["dark", 3]}"#)
        ]
    );
}

#[test]
fn a_damaged_file_is_kept_beside_the_fresh_one_and_named() {
    let saved = to_text(
        &progress("underdamped", 2, &["underdamped/a"]),
        &Default::default(),
    );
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
            "no version",
            br#"{"lesson": "roots", "step": 1}"#.to_vec(),
            "no format_version",
        ),
    ];
    for (name, bytes, reason) in cases {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let (mut model, mut autosave, store) = started_from(dir.path(), &bytes);
        assert_eq!(
            (model.lesson_index(), model.step_index()),
            (0, 0),
            "{name}: a fresh start"
        );
        assert!(model.solved().is_empty(), "{name}: nothing restored");
        let backups = others(dir.path());
        assert_eq!(backups.len(), 1, "{name}: {backups:?}");
        assert!(backups[0].starts_with("progress.json.bak-"), "{name}");
        let backup = dir.path().join(&backups[0]);
        assert_eq!(fs::read(&backup).ok(), Some(bytes), "{name}: kept exactly");
        let notice = model.notice.clone().unwrap_or_default();
        assert!(
            notice.contains(reason)
                && notice.contains(&backup.display().to_string())
                && notice.ends_with("starting fresh"),
            "{name}: {notice:?} should mention {reason:?} and the backup"
        );
        autosave.after_update(&mut model);
        assert_eq!(loaded(&store), Some(Progress::of(&model)), "{name}");
        assert_eq!(others(dir.path()), backups, "{name}: the backup stays");
    }
}

#[test]
fn a_file_damaged_while_the_workbook_runs_is_kept_before_the_next_save() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let mut model = model();
    let mut autosave = Autosave::start(&mut model, Some(store.clone()), Place::Resume);
    fs::write(store.path(), "garbage").expect("damaged by something else");
    model.open(1, 0);
    autosave.after_update(&mut model);
    let backups = others(dir.path());
    assert_eq!(backups.len(), 1, "{backups:?}");
    assert_eq!(
        fs::read(dir.path().join(&backups[0])).ok(),
        Some(b"garbage".to_vec())
    );
    let notice = model.notice.clone().unwrap_or_default();
    assert!(
        notice.contains(&backups[0]) && !notice.contains("starting fresh"),
        "{notice:?}"
    );
    assert_eq!(loaded(&store), Some(Progress::of(&model)));
}

#[test]
fn solved_entries_that_are_not_keys_send_the_file_to_a_backup_but_keep_the_keys() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let text = br#"{"format_version": 1, "lesson": "roots", "step": 2, "solved": ["roots/a", 7]}"#;
    let (mut model, mut autosave, store) = started_from(dir.path(), text);
    assert_eq!(
        (model.lesson().id.as_str(), model.step_index()),
        ("roots", 1)
    );
    assert!(model.solved().contains("roots/a"));
    let backups = others(dir.path());
    assert_eq!(backups.len(), 1, "{backups:?}");
    assert_eq!(
        fs::read(dir.path().join(&backups[0])).ok(),
        Some(text.to_vec())
    );
    assert!(
        model
            .notice
            .as_deref()
            .is_some_and(|n| n.contains(&backups[0])),
        "{:?}",
        model.notice
    );
    autosave.after_update(&mut model);
    assert!(loaded(&store).is_some_and(|p| p.solved.contains("roots/a")));
}

#[test]
fn a_file_from_a_newer_zeta_is_never_rewritten() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let text = br#"{"format_version": 2, "lesson": "roots", "solved": {"roots/a": "2026"}}"#;
    let (mut newer, mut autosave, store) = started_from(dir.path(), text);
    let notice = newer.notice.clone().unwrap_or_default();
    assert!(
        notice.contains("format version 2, from a newer zeta") && notice.contains("is not saved"),
        "{notice:?}"
    );
    newer.open(lesson_index(&newer, "overdamped"), 1);
    autosave.after_update(&mut newer);
    assert_eq!(fs::read(store.path()).ok(), Some(text.to_vec()));
    assert!(others(dir.path()).is_empty(), "{:?}", others(dir.path()));

    // A newer zeta writing while this one runs is not overwritten either.
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let mut fresh = model();
    let mut autosave = Autosave::start(&mut fresh, Some(store.clone()), Place::Resume);
    fs::write(store.path(), text).expect("written by a newer zeta");
    fresh.open(1, 0);
    autosave.after_update(&mut fresh);
    assert_eq!(fs::read(store.path()).ok(), Some(text.to_vec()));
    assert!(
        fresh
            .notice
            .as_deref()
            .is_some_and(|n| n.contains("newer zeta")),
        "{:?}",
        fresh.notice
    );
}

#[test]
fn an_unreadable_file_is_not_clobbered() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    fs::create_dir(store.path()).expect("a directory where the file should be");
    fs::write(store.path().join("keep"), "x").expect("written");
    let mut model = model();
    let mut autosave = Autosave::start(&mut model, Some(store.clone()), Place::Resume);
    assert_eq!((model.lesson_index(), model.step_index()), (0, 0));
    assert!(
        model
            .notice
            .as_deref()
            .is_some_and(|n| n.contains("is left as it is") && n.contains("not saved")),
        "{:?}",
        model.notice
    );
    model.open(1, 0);
    autosave.after_update(&mut model);
    assert!(store.path().join("keep").exists(), "the file is untouched");
}

#[cfg(unix)]
#[test]
fn a_progress_file_that_is_a_fifo_or_too_large_is_left_alone_unread() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let made = Command::new("mkfifo").arg(store.path()).status();
    assert!(made.expect("mkfifo runs").success());
    // Without a writer, opening the FIFO to read would wait forever.
    let mut fifo = model();
    let mut autosave = Autosave::start(&mut fifo, Some(store.clone()), Place::Resume);
    let notice = fifo.notice.clone().unwrap_or_default();
    assert!(
        notice.contains("is not saved")
            && notice.contains("it is not a regular file (a FIFO, socket or device)"),
        "{notice:?}"
    );
    fifo.open(1, 0);
    autosave.after_update(&mut fifo);
    assert!(fs::symlink_metadata(store.path()).is_ok_and(|m| m.file_type().is_fifo()));

    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let file = fs::File::create(store.path()).expect("created");
    file.set_len(zeta::progress::MAX_BYTES + 1)
        .expect("a large file");
    let mut large = model();
    let mut autosave = Autosave::start(&mut large, Some(store.clone()), Place::Resume);
    let notice = large.notice.clone().unwrap_or_default();
    assert!(
        notice.contains("is not saved") && notice.contains("it is larger than 16 MiB"),
        "{notice:?}"
    );
    // A change is not saved there: no notice, no temporary file, the file as it was.
    large.open(1, 0);
    assert_eq!(autosave.save(&Progress::of(&large)), None);
    assert!(others(dir.path()).is_empty(), "{:?}", others(dir.path()));
    assert_eq!(
        fs::metadata(store.path()).map(|m| m.len()).ok(),
        Some(zeta::progress::MAX_BYTES + 1)
    );
}

#[test]
fn a_damaged_file_that_cannot_be_set_aside_is_not_replaced() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    // A folder where the lock file belongs: the store cannot be locked, so
    // the damaged file cannot be moved aside safely.
    fs::create_dir(dir.path().join(".progress.json.lock")).expect("a folder");
    let (mut model, mut autosave, store) = started_from(dir.path(), b"{ damaged");
    let notice = model.notice.clone().unwrap_or_default();
    assert!(
        notice.contains("could not be set aside") && notice.contains("not saved"),
        "{notice:?}"
    );
    model.open(1, 0);
    autosave.after_update(&mut model);
    assert_eq!(fs::read(store.path()).ok(), Some(b"{ damaged".to_vec()));
}

#[test]
fn the_directory_is_created_when_missing() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = Store::at(dir.path().join("state/zeta/progress.json"));
    store
        .save(&progress("roots", 1, &[]))
        .expect("the save creates the directories");
    assert_eq!(loaded(&store), Some(progress("roots", 1, &[])));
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
    assert_eq!(loaded(&store).map(|p| p.step), Some(2));
}

#[test]
fn a_failed_save_is_a_notice() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let blocker = dir.path().join("not-a-directory");
    fs::write(&blocker, "a file").expect("written");
    let store = Store::at(blocker.join("progress.json"));
    let mut model = model();
    let mut autosave = Autosave::start(&mut model, Some(store), Place::Resume);
    assert_eq!(model.notice, None, "no file there: nothing to read");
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

    // Died half-way through writing the temporary file.
    let new = progress("overdamped", 1, &["overdamped/b"]);
    let text = to_text(&new, &Default::default());
    let temporary = store.temporary_path();
    fs::write(&temporary, &text.as_bytes()[..text.len() / 3]).expect("written");
    assert_eq!(loaded(&store), Some(old));

    // The next save goes through the same temporary name and succeeds.
    store.save(&new).expect("saved");
    let merged = progress("overdamped", 1, &["roots/a", "overdamped/b"]);
    assert_eq!(loaded(&store), Some(merged));
    assert!(!temporary.exists());
}

#[test]
fn a_workbook_that_only_moved_keeps_what_another_solved() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let mut a = model();
    let mut b = model();
    let mut autosave_a = Autosave::start(&mut a, Some(store.clone()), Place::Resume);
    let mut autosave_b = Autosave::start(&mut b, Some(store.clone()), Place::Resume);
    a.restore_solved(["roots/solved by a".to_string()]);
    autosave_a.after_update(&mut a);
    b.open(lesson_index(&b, "overdamped"), 2);
    autosave_b.after_update(&mut b);
    assert_eq!(
        loaded(&store),
        Some(progress("overdamped", 3, &["roots/solved by a"])),
        "the union of the solved, the position of the last saver"
    );
}

#[test]
fn a_revealed_exercise_stays_revealed_after_reopening_and_merges_as_a_union() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let mut first = model();
    let mut autosave = Autosave::start(&mut first, Some(store.clone()), Place::Resume);
    first.open(lesson_index(&first, "underdamped"), 1);
    update(&mut first, Action::Reveal);
    autosave.after_update(&mut first);
    let mut other = model();
    other.restore_revealed(["roots/revealed elsewhere".to_string()]);
    store.save(&Progress::of(&other)).expect("saved");

    let mut again = model();
    again.open(lesson_index(&again, "underdamped"), 1);
    Autosave::start(&mut again, Some(store.clone()), Place::Keep);
    assert_eq!(again.exercise_key(), "underdamped/caption-zeta");
    assert!(again.attempt().answer_shown(), "still revealed");
    let keys: Vec<&str> = again.revealed().iter().map(String::as_str).collect();
    assert_eq!(
        keys,
        ["roots/revealed elsewhere", "underdamped/caption-zeta"]
    );
    update(&mut again, Action::StartAnswer);
    update(
        &mut again,
        Action::Editor(EditorAction::Paste("0.125".into())),
    );
    update(&mut again, Action::Commit);
    assert_eq!(
        again.feedback().map(|f| &f.grade),
        Some(&Grade::RightRevealed)
    );
    assert!(!again.is_solved() && again.solved().is_empty());
}

#[test]
fn saves_from_many_threads_lose_no_solved_exercise() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let writers: Vec<_> = (0..4)
        .map(|writer| {
            let store = store_in(dir.path());
            thread::spawn(move || {
                let mut mine = Vec::new();
                for i in 0..15 {
                    mine.push(format!("w{writer}/{i}"));
                    let refs: Vec<&str> = mine.iter().map(String::as_str).collect();
                    save_until_unlocked(&store, &progress("roots", writer + 1, &refs));
                }
            })
        })
        .collect();
    for writer in writers {
        writer.join().expect("the writer finishes");
    }
    let solved = loaded(&store_in(dir.path())).expect("saved").solved;
    assert_eq!(solved.len(), 60, "{solved:?}");
    assert!(others(dir.path()).is_empty(), "{:?}", others(dir.path()));
}

/// The environment variable that turns the `#[ignore]`d child helpers
/// below into processes that save into the directory it names.
const CHILD_DIR: &str = "ZETA_TEST_PROGRESS_CHILD_DIR";
/// Which writer a [`marks_child`] is.
const CHILD_WRITER: &str = "ZETA_TEST_PROGRESS_CHILD_WRITER";

/// Runs the `#[ignore]`d test `name` of this binary as a child process.
fn child(name: &str, dir: &Path, writer: usize) -> Command {
    let exe = std::env::current_exe().expect("the test binary");
    let mut command = Command::new(exe);
    command
        .args([name, "--exact", "--ignored", "--test-threads=1"])
        .env(CHILD_DIR, dir)
        .env(CHILD_WRITER, writer.to_string())
        .stdout(Stdio::null())
        .stderr(Stdio::null());
    command
}

fn child_store() -> Store {
    store_in(Path::new(
        &std::env::var_os(CHILD_DIR).expect("run by a parent test"),
    ))
}

/// A child of [`two_processes_saving_at_once_lose_nothing`]: saves 20
/// solved exercises of its own, one save each.
#[test]
#[ignore = "a child process of two_processes_saving_at_once_lose_nothing"]
fn marks_child() {
    let store = child_store();
    let writer = std::env::var(CHILD_WRITER).expect("a writer number");
    let mut mine = Vec::new();
    for i in 0..20 {
        mine.push(format!("p{writer}/{i}"));
        let refs: Vec<&str> = mine.iter().map(String::as_str).collect();
        save_until_unlocked(&store, &progress("roots", 1, &refs));
    }
}

#[test]
fn two_processes_saving_at_once_lose_nothing() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let children: Vec<_> = (0..2)
        .map(|writer| {
            child("marks_child", dir.path(), writer)
                .spawn()
                .expect("the child starts")
        })
        .collect();
    for mut child in children {
        assert!(child.wait().expect("the child ends").success());
    }
    let solved = loaded(&store_in(dir.path())).expect("saved").solved;
    assert_eq!(solved.len(), 40, "{solved:?}");
}

/// A child of [`a_process_killed_at_any_moment_of_a_save_leaves_a_readable_file`]:
/// saves alternating progress until it is killed.
#[test]
#[ignore = "a child process of a_process_killed_at_any_moment_of_a_save_leaves_a_readable_file"]
fn save_loop_child() {
    let store = child_store();
    for round in 0usize.. {
        let step = round % 3 + 1;
        store
            .save(&progress("roots", step, &["roots/a"]))
            .expect("saved");
    }
}

#[test]
fn a_process_killed_at_any_moment_of_a_save_leaves_a_readable_file() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    for kill in 0..10 {
        let before = fs::read(store.path()).ok();
        let mut child = child("save_loop_child", dir.path(), 0)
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
        let loaded = loaded(&store);
        assert!(
            loaded
                .as_ref()
                .is_some_and(|p| p.lesson == "roots" && (1..=3).contains(&p.step)),
            "kill {kill}: {loaded:?}"
        );
    }
    // The killed children left their temporary files, if any, behind:
    // opening the store removes them all, and keeps the progress.
    let mut model = model();
    Autosave::start(&mut model, Some(store.clone()), Place::Resume);
    assert_eq!(others(dir.path()), Vec::<String>::new());
    assert_eq!(model.lesson().id, "roots");
}

/// Makes `path` look last written `age` ago.
fn age(path: &Path, age: Duration) {
    let file = fs::File::options().write(true).open(path).expect("opens");
    file.set_modified(SystemTime::now() - age)
        .expect("the time is set");
}

#[test]
fn only_stale_temporary_files_are_removed() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    store.save(&progress("roots", 1, &[])).expect("saved");
    let dead = {
        let mut gone = Command::new("true").spawn().expect("a process starts");
        gone.wait().expect("and ends");
        gone.id()
    };
    let temporary = |pid: u32| -> PathBuf { dir.path().join(format!(".progress.json.{pid}.tmp")) };
    let live = std::process::id();
    let kept = [
        temporary(live),
        dir.path().join(".other.json.1.tmp"),
        dir.path().join(".progress.json.x.tmp"),
    ];
    let removed = [temporary(dead), temporary(1)];
    for path in kept.iter().chain(&removed) {
        fs::write(path, "{").expect("written");
    }
    // pid 1 runs, but its file is too old to be a save in progress.
    age(&removed[1], STALE_AFTER * 2);
    Autosave::start(&mut model(), Some(store), Place::Resume);
    for path in &kept {
        assert!(path.exists(), "{} should be kept", path.display());
    }
    for path in &removed {
        assert!(!path.exists(), "{} should be removed", path.display());
    }
}

#[cfg(unix)]
#[test]
fn no_symbolic_link_is_followed_where_zeta_creates_a_file() {
    use std::os::unix::fs::symlink;
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let victim = dir.path().join("victim.txt");
    fs::write(&victim, "keep me").expect("written");
    // A link planted where this process writes its temporary file.
    symlink(&victim, store.temporary_path()).expect("a link");
    store.save(&progress("roots", 2, &[])).expect("saved");
    assert_eq!(fs::read_to_string(&victim).ok().as_deref(), Some("keep me"));
    assert_eq!(loaded(&store).map(|p| p.step), Some(2));
    assert!(!store.temporary_path().exists());

    // A link planted as the lock file: not followed, not created, said.
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    let target = dir.path().join("created-by-the-link");
    symlink(&target, dir.path().join(".progress.json.lock")).expect("a link");
    let refusal = store.save(&progress("roots", 2, &[])).expect_err("refused");
    assert!(
        refusal.to_string().contains("is a symbolic link"),
        "{refusal}"
    );
    assert!(!target.exists(), "the link's target is not created");
    assert!(!store.path().exists());
}

#[cfg(unix)]
#[test]
fn a_students_own_link_to_the_progress_file_stays_a_link_to_the_saved_file() {
    use std::os::unix::fs::symlink;
    let dir = tempfile::tempdir().expect("a temporary directory");
    let synced = dir.path().join("synced");
    fs::create_dir(&synced).expect("a folder");
    let state = dir.path().join("state");
    fs::create_dir(&state).expect("a folder");
    let store = store_in(&state);
    // A link to a file that does not exist yet, relative to the state folder.
    symlink("../synced/progress.json", store.path()).expect("a link");
    store
        .save(&progress("roots", 2, &["roots/a"]))
        .expect("saved");
    store.save(&progress("roots", 3, &[])).expect("saved");
    let link = fs::symlink_metadata(store.path()).expect("the link");
    assert!(link.file_type().is_symlink(), "the link is kept");
    assert_eq!(
        loaded(&Store::at(synced.join("progress.json"))),
        Some(progress("roots", 3, &["roots/a"]))
    );
    assert_eq!(loaded(&store), Some(progress("roots", 3, &["roots/a"])));
    // Its lock and temporary files live beside the target.
    assert!(synced.join(".progress.json.lock").exists());
    let mut model = model();
    Autosave::start(&mut model, Some(store.clone()), Place::Resume);
    assert_eq!(
        (model.lesson().id.as_str(), model.step_index()),
        ("roots", 2)
    );
}

#[test]
fn a_lock_held_by_another_zeta_is_waited_for_then_said_once_and_retried() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let store = store_in(dir.path());
    store.save(&progress("roots", 1, &[])).expect("saved");
    let held = fs::File::options()
        .write(true)
        .open(dir.path().join(".progress.json.lock"))
        .expect("the lock file");
    held.lock().expect("another holds the lock");
    let mut model = model();
    let mut autosave = Autosave::start(&mut model, Some(store.clone()), Place::Resume);
    assert_eq!(model.notice.as_deref(), Some(zeta::progress::LOCKED));
    assert_eq!(
        (model.lesson().id.as_str(), model.step_index()),
        ("roots", 0)
    );
    assert_eq!(
        autosave.save(&progress("roots", 2, &[])),
        None,
        "said once while it lasts"
    );
    assert_eq!(loaded(&store).map(|p| p.step), Some(1), "nothing written");
    drop(held);
    assert_eq!(
        autosave.save(&progress("roots", 2, &[])).as_deref(),
        Some("progress is saved again")
    );
    assert_eq!(loaded(&store).map(|p| p.step), Some(2));
}
