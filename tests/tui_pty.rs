//! End to end: the real `zeta` binary in a pseudo-terminal the test creates
//! (no real TTY is needed), its output fed into a vt100 screen by a reader
//! thread. Waiting is by polling the screen for a text under a generous
//! deadline; no assertion depends on timing.

#![cfg(unix)]

use std::io::{Read, Write};
use std::num::NonZeroU16;
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver};
use std::sync::{Arc, Mutex};
use std::thread;
use std::time::{Duration, Instant};

use portable_pty::{Child, CommandBuilder, MasterPty, PtySize, native_pty_system};
use zeta::progress::Store;

const BIN: &str = env!("CARGO_BIN_EXE_zeta");
const ROWS: u16 = 30;
const COLS: u16 = 100;
/// How long anything may take before the test gives up (a loaded CI
/// machine is slow; a working zeta answers in milliseconds).
const DEADLINE: Duration = Duration::from_secs(20);
/// How often waits look again.
const POLL: Duration = Duration::from_millis(10);

/// A program running in a pseudo-terminal, and the screen it drew.
struct Pty {
    child: Box<dyn Child + Send + Sync>,
    master: Option<Box<dyn MasterPty + Send>>,
    writer: Option<Box<dyn Write + Send>>,
    screen: Arc<Mutex<vt100::Parser>>,
    /// Every byte the program wrote, as it came (lines a later one erased too).
    transcript: Arc<Mutex<Vec<u8>>>,
    /// Asks the reader to stop at its next read.
    stop: Arc<AtomicBool>,
    /// Says the reader has seen the end of the output (and dropped its end).
    reader_done: Receiver<()>,
    /// The terminal's line modes before the program started (cooked).
    cooked_modes: Option<LineModes>,
}

/// The input and local (line discipline) flags of a terminal, as Debug text:
/// raw mode changes both.
type LineModes = String;

impl Pty {
    /// Starts `program args` at 100×30 with the state directory `state`.
    fn spawn(program: &str, args: &[&str], state: &Path) -> Pty {
        Pty::spawn_with(program, args, state, &[])
    }

    /// [`Pty::spawn`] with the environment variables `env` set too.
    fn spawn_with(program: &str, args: &[&str], state: &Path, env: &[(&str, &str)]) -> Pty {
        let pair = native_pty_system()
            .openpty(PtySize {
                rows: ROWS,
                cols: COLS,
                pixel_width: 0,
                pixel_height: 0,
            })
            .expect("a pseudo-terminal opens");
        let mut command = CommandBuilder::new(program);
        command.args(args);
        command.env("TERM", "xterm-256color");
        command.env("ZETA_STATE_DIR", state);
        command.env_remove("NO_COLOR");
        for (name, value) in env {
            command.env(name, value);
        }
        let cooked_modes = line_modes(&*pair.master);
        let child = pair.slave.spawn_command(command).expect("zeta starts");
        drop(pair.slave);
        let reader = pair.master.try_clone_reader().expect("a reader");
        let writer = pair.master.take_writer().expect("a writer");
        let screen = Arc::new(Mutex::new(vt100::Parser::new(
            NonZeroU16::new(ROWS).expect("rows"),
            NonZeroU16::new(COLS).expect("columns"),
            0,
        )));
        let transcript = Arc::new(Mutex::new(Vec::new()));
        let stop = Arc::new(AtomicBool::new(false));
        let (done, reader_done) = mpsc::channel();
        {
            let screen = Arc::clone(&screen);
            let transcript = Arc::clone(&transcript);
            let stop = Arc::clone(&stop);
            thread::spawn(move || feed(reader, &screen, &transcript, &stop, &done));
        }
        Pty {
            child,
            master: Some(pair.master),
            writer: Some(writer),
            screen,
            transcript,
            stop,
            reader_done,
            cooked_modes,
        }
    }

    fn zeta(args: &[&str], state: &Path) -> Pty {
        Pty::spawn(BIN, args, state)
    }

    fn contents(&self) -> String {
        self.screen.lock().expect("screen").screen().contents()
    }

    /// Everything the program wrote so far, as text.
    fn transcript(&self) -> String {
        String::from_utf8_lossy(&self.transcript.lock().expect("transcript")).into_owned()
    }

    /// Waits until the screen shows `text`; fails with the screen if it never does.
    fn wait_for(&self, text: &str) {
        self.wait_until(&format!("{text:?}"), |pty| pty.contents().contains(text));
    }

    /// Waits until `done` holds; fails with the screen if it never does.
    fn wait_until(&self, what: &str, done: impl Fn(&Pty) -> bool) {
        let start = Instant::now();
        while !done(self) {
            assert!(
                start.elapsed() < DEADLINE,
                "the screen never showed {what}; it shows:\n{}",
                self.contents()
            );
            thread::sleep(POLL);
        }
    }

    /// The columns the header fills (it ends at the right edge).
    fn header_width(&self) -> usize {
        let parser = self.screen.lock().expect("screen");
        let (_, columns) = parser.screen().size();
        let header = parser
            .screen()
            .rows(0, columns.get())
            .next()
            .unwrap_or_default();
        header.trim_end().chars().count()
    }

    /// Resizes the terminal (zeta gets SIGWINCH) and the screen with it.
    fn resize(&self, cols: u16, rows: u16) {
        let size = PtySize {
            rows,
            cols,
            pixel_width: 0,
            pixel_height: 0,
        };
        let master = self.master.as_ref().expect("the terminal is open");
        let mut parser = self.screen.lock().expect("screen");
        parser.set_size(
            NonZeroU16::new(rows).expect("rows"),
            NonZeroU16::new(cols).expect("columns"),
        );
        master.resize(size).expect("the terminal resizes");
    }

    fn send(&mut self, keys: &str) {
        let writer = self.writer.as_mut().expect("the terminal is open");
        writer.write_all(keys.as_bytes()).expect("keys are sent");
        writer.flush().expect("keys are flushed");
    }

    fn pid(&self) -> u32 {
        self.child.process_id().expect("a process id")
    }

    /// Waits for the program to exit; its exit code.
    fn exit_code(&mut self) -> u32 {
        let start = Instant::now();
        loop {
            if let Some(status) = self.child.try_wait().expect("the child can be waited for") {
                return status.exit_code();
            }
            assert!(
                start.elapsed() < DEADLINE,
                "zeta did not exit; the screen shows:\n{}",
                self.contents()
            );
            thread::sleep(POLL);
        }
    }

    /// Waits until the reader has seen all of the program's output.
    fn drain(&self) {
        self.reader_done
            .recv_timeout(DEADLINE)
            .expect("the output ends when zeta exits");
    }

    /// Closes the terminal from the test's side: the reader stops at the
    /// next output (`poke` makes some), and the master is dropped.
    fn close(&mut self, poke: &str) {
        self.stop.store(true, Ordering::SeqCst);
        self.send(poke);
        self.drain();
        self.writer = None;
        self.master = None;
    }

    /// The modes the workbook runs in: alternate screen, mouse reports,
    /// bracketed paste.
    fn assert_in_workbook_modes(&self) {
        let master = self.master.as_ref().expect("the terminal is open");
        assert_ne!(line_modes(&**master), self.cooked_modes, "not in raw mode");
        let parser = self.screen.lock().expect("screen");
        let screen = parser.screen();
        assert!(screen.alternate_screen(), "not on the alternate screen");
        assert!(screen.bracketed_paste(), "bracketed paste is off");
        assert_ne!(
            screen.mouse_protocol_mode(),
            vt100::MouseProtocolMode::None,
            "the mouse is not captured"
        );
        // SGR reports: any column, not only the first 223.
        assert_eq!(
            screen.mouse_protocol_encoding(),
            vt100::MouseProtocolEncoding::Sgr,
            "mouse reports are not in the SGR encoding"
        );
    }

    fn assert_restored(&self) {
        if let Some(master) = &self.master {
            assert_eq!(
                line_modes(&**master),
                self.cooked_modes,
                "the terminal is still in raw mode"
            );
        }
        let parser = self.screen.lock().expect("screen");
        let screen = parser.screen();
        assert!(!screen.alternate_screen(), "still on the alternate screen");
        assert!(!screen.hide_cursor(), "the cursor is still hidden");
        assert!(!screen.bracketed_paste(), "bracketed paste is still on");
        assert_eq!(
            screen.mouse_protocol_mode(),
            vt100::MouseProtocolMode::None,
            "the mouse is still captured"
        );
    }
}

impl Drop for Pty {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            let _ = self.child.kill();
        }
    }
}

/// Reads the terminal's output into the screen and the transcript until
/// it ends (or `stop` is set and a read returns), then says so.
fn feed(
    mut reader: Box<dyn Read + Send>,
    screen: &Mutex<vt100::Parser>,
    transcript: &Mutex<Vec<u8>>,
    stop: &AtomicBool,
    done: &mpsc::Sender<()>,
) {
    let mut buf = [0u8; 8192];
    loop {
        match reader.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(n) => {
                transcript
                    .lock()
                    .expect("transcript")
                    .extend_from_slice(&buf[..n]);
                screen.lock().expect("screen").process(&buf[..n]);
            }
        }
        if stop.load(Ordering::SeqCst) {
            break;
        }
    }
    drop(reader);
    let _ = done.send(());
}

/// The line modes of the terminal `master` drives.
fn line_modes(master: &dyn MasterPty) -> Option<LineModes> {
    master
        .get_termios()
        .map(|t| format!("{:?} {:?}", t.input_flags, t.local_flags))
}

fn kill(signal: &str, pid: u32) {
    let status = Command::new("kill")
        .args([signal, &pid.to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success(), "kill {signal} {pid} failed");
}

const ENTER: &str = "\r";
const TAB: &str = "\t";
const CTRL_U: &str = "\x15";
const CTRL_C: &str = "\x03";

#[test]
fn a_student_makes_c_critical_quits_and_resumes_at_the_same_step() {
    // The journey relies on c being selected when the workbook opens.
    let lessons = zeta::lesson::loader::load_embedded().expect("the lessons load");
    let fresh = zeta::app::Model::new(lessons).expect("there are lessons");
    assert_eq!((fresh.selected, fresh.selected_name()), (1, "c"));

    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of");
    zeta.assert_in_workbook_modes();
    zeta.send("n");
    zeta.wait_for("step 2 of");
    zeta.send(TAB);
    zeta.wait_for("▸ c");
    zeta.send(ENTER);
    zeta.wait_for("commit");
    zeta.send(CTRL_U);
    zeta.send("2*sqrt(k*m)");
    zeta.wait_for("2*sqrt(k*m)");
    zeta.send(ENTER);
    zeta.wait_for("ζ = 1.000");
    zeta.wait_for("critically damped");
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    zeta.assert_restored();

    let saved = Store::at(state.path().join("progress.json"))
        .load()
        .expect("the progress file reads")
        .expect("the progress file exists");
    let (first_lesson, step) = saved.position.clone().expect("a position");
    assert_eq!(step, 2, "{saved:?}");

    let mut again = Pty::zeta(&[], state.path());
    again.wait_for("step 2 of");
    again.send(CTRL_C);
    assert_eq!(again.exit_code(), 0);
    again.drain();
    again.assert_restored();
    let resaved = Store::at(state.path().join("progress.json")).load();
    assert_eq!(
        resaved.ok().flatten().map(|p| p.position),
        Some(Ok((first_lesson, 2)))
    );
}

#[test]
fn a_lesson_asked_for_opens_at_its_first_step_and_takes_a_paste() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&["--lesson", "underdamped", "--ascii"], state.path());
    zeta.wait_for("Underdamped motion");
    zeta.wait_for("step 1 of 7");
    let contents = zeta.contents();
    assert!(
        !contents.contains('│') && !contents.contains('■'),
        "--ascii draws no box drawing:\n{contents}"
    );
    zeta.send(TAB);
    zeta.send(ENTER);
    zeta.wait_for("commit");
    zeta.send(CTRL_U);
    // A bracketed paste, line break included, arrives as one text.
    zeta.send("\x1b[200~2*sqrt(\nk*m)\x1b[201~");
    zeta.wait_for("2*sqrt(k*m)");
    zeta.send(ENTER);
    zeta.wait_for("critically damped");
    // Ctrl-C quits even while a value is being typed.
    zeta.send(ENTER);
    zeta.wait_for("commit");
    zeta.send(CTRL_C);
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    zeta.assert_restored();
}

#[test]
fn the_mouse_wheel_scrolls_the_lesson() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of");
    zeta.wait_for("↓ more");
    // Wheel down over the lesson pane, in the SGR encoding zeta asked for.
    zeta.send(&"\x1b[<65;10;10M".repeat(20));
    zeta.wait_until("the end of the lesson step", |pty| {
        !pty.contents().contains("↓ more")
    });
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
}

/// Where `text` first shows on the screen, once it does: its 1-based
/// column and row, as SGR mouse reports count them.
fn position_of(pty: &Pty, text: &str) -> (usize, usize) {
    pty.wait_for(text);
    let contents = pty.contents();
    for (row, line) in contents.lines().enumerate() {
        if let Some(at) = line.find(text) {
            return (line[..at].chars().count() + 1, row + 1);
        }
    }
    panic!("{text:?} is not on the screen:\n{contents}");
}

/// A press and release of the left button at 1-based `(column, row)`.
fn click((column, row): (usize, usize)) -> String {
    format!("\x1b[<0;{column};{row}M\x1b[<0;{column};{row}m")
}

#[test]
fn clicks_go_to_a_step_and_a_plot_and_a_double_click_edits_a_parameter() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&["--lesson", "underdamped"], state.path());
    zeta.wait_for("step 1 of 7");
    zeta.assert_in_workbook_modes();
    // The third marker of the header's progress bar.
    let (column, row) = position_of(&zeta, "■□");
    zeta.send(&click((column + 2, row)));
    zeta.wait_for("step 3 of 7 ■■■□□□□");
    // A plot's name in the tab strip shows that plot.
    zeta.send(&click(position_of(&zeta, "roots energy")));
    zeta.wait_for("┌ roots ─");
    // A click on k's row selects it; a double click types into it (sent
    // in one write, so the two presses are well within a double click).
    let k = position_of(&zeta, "  k ");
    zeta.send(&click(k));
    zeta.wait_for("▸ k");
    zeta.send(&click(k).repeat(2));
    zeta.wait_for("Enter commit");
    zeta.send(CTRL_U);
    zeta.send("160");
    zeta.send(ENTER);
    zeta.wait_for("ωn   40.000 rad/s");
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    zeta.assert_restored();
}

#[test]
fn a_resized_terminal_gets_a_frame_of_its_new_size() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of");
    assert_eq!(zeta.header_width(), COLS as usize);
    zeta.resize(120, 40);
    zeta.wait_until("a header 120 columns wide", |pty| pty.header_width() == 120);
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
}

#[test]
fn sigterm_ends_zeta_at_once_and_restores_the_terminal() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of");
    kill("-TERM", zeta.pid());
    assert_eq!(zeta.exit_code(), 128 + 15);
    zeta.drain();
    zeta.assert_restored();
}

/// zeta whose every parameter commit takes ten minutes (the test hook),
/// stuck in one: c is committed as it is. Returns once the commit has begun.
fn stuck_zeta(state: &Path) -> Pty {
    use zeta::tui::test_hook::{SLOW_COMMIT_MARK_VAR, SLOW_COMMIT_VAR};
    let mark = state.join("stuck");
    let mark_text = mark.to_string_lossy();
    let slow = [
        (SLOW_COMMIT_VAR, "600"),
        (SLOW_COMMIT_MARK_VAR, &*mark_text),
    ];
    let mut zeta = Pty::spawn_with(BIN, &[], state, &slow);
    zeta.wait_for("step 1 of");
    zeta.assert_in_workbook_modes();
    zeta.send(TAB);
    zeta.wait_for("▸ c");
    zeta.send(ENTER);
    zeta.wait_for("commit");
    zeta.send(ENTER);
    zeta.wait_until("the slow commit", |_| mark.exists());
    zeta
}

/// Stuck zeta ends with `status` and restores the terminal after `stop`;
/// the progress it had before the stuck work is saved.
fn assert_stuck_zeta_ends(stop: impl FnOnce(&mut Pty), status: u32) {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = stuck_zeta(state.path());
    stop(&mut zeta);
    assert_eq!(zeta.exit_code(), status);
    zeta.drain();
    zeta.assert_restored();
    let saved = Store::at(state.path().join("progress.json")).load();
    let step = saved
        .ok()
        .flatten()
        .and_then(|p| p.position.ok())
        .map(|p| p.1);
    assert_eq!(step, Some(1), "the progress before the stuck work is saved");
}

#[test]
fn q_ends_zeta_and_restores_the_terminal_while_a_computation_is_stuck() {
    assert_stuck_zeta_ends(|zeta| zeta.send("q"), 0);
}

#[test]
fn ctrl_c_ends_zeta_while_a_computation_is_stuck() {
    assert_stuck_zeta_ends(|zeta| zeta.send(CTRL_C), 0);
}

#[test]
fn sigterm_ends_zeta_and_restores_the_terminal_while_a_computation_is_stuck() {
    assert_stuck_zeta_ends(|zeta| kill("-TERM", zeta.pid()), 128 + 15);
}

#[test]
fn sighup_ends_zeta_while_a_computation_is_stuck() {
    assert_stuck_zeta_ends(|zeta| kill("-HUP", zeta.pid()), 128 + 1);
}

#[test]
fn sighup_ends_zeta_at_once() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of");
    kill("-HUP", zeta.pid());
    assert_eq!(zeta.exit_code(), 128 + 1);
    zeta.drain();
    zeta.assert_restored();
}

/// The terminal closes under zeta without a SIGHUP reaching it: a shell
/// that ignores SIGHUP is the session leader, so the kernel's hang-up
/// signal goes to the shell only. zeta must notice the dead terminal by
/// itself and exit; the shell records its status.
#[test]
fn a_closed_terminal_ends_zeta_even_without_sighup() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let status_file = state.path().join("status");
    let script = "trap '' HUP; \"$0\"; echo $? > \"$1\"";
    let mut shell = Pty::spawn(
        "sh",
        &["-c", script, BIN, &status_file.to_string_lossy()],
        state.path(),
    );
    shell.wait_for("step 1 of");
    shell.close("g");
    assert_eq!(shell.exit_code(), 0, "the shell ends once zeta has");
    let status = std::fs::read_to_string(&status_file).expect("the shell wrote zeta's status");
    assert_eq!(status.trim(), "129");
}

#[test]
fn with_stdout_not_a_terminal_nothing_is_written_to_it() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let out = state.path().join("stdout");
    let status_file = state.path().join("status");
    let script = "\"$0\" > \"$1\"; echo $? > \"$2\"";
    let mut shell = Pty::spawn(
        "sh",
        &[
            "-c",
            script,
            BIN,
            &out.to_string_lossy(),
            &status_file.to_string_lossy(),
        ],
        state.path(),
    );
    assert_eq!(shell.exit_code(), 0);
    shell.drain();
    let status = std::fs::read_to_string(&status_file).expect("the status");
    assert_eq!(status.trim(), "2");
    assert_eq!(std::fs::read(&out).expect("the stdout file"), b"");
    assert!(shell.contents().contains("the workbook needs a terminal"));
}

#[test]
fn with_stdin_not_a_terminal_zeta_exits_2_and_writes_nothing_to_stdout() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let output = Command::new(BIN)
        .env("ZETA_STATE_DIR", state.path())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .output()
        .expect("zeta runs");
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(output.stdout, b"");
    assert_eq!(
        String::from_utf8_lossy(&output.stderr),
        "zeta: the workbook needs a terminal (stdin and stdout must be a TTY); for headless use see zeta --help\n"
    );
    assert!(
        std::fs::read_dir(state.path())
            .expect("the state dir")
            .next()
            .is_none(),
        "no progress is written"
    );
}

#[test]
fn an_unknown_lesson_names_the_option_and_lists_the_lessons() {
    let output = Command::new(BIN)
        .args(["--lesson", "nope"])
        .stdin(Stdio::null())
        .output()
        .expect("zeta runs");
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(output.stdout, b"");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with("zeta: --lesson: no lesson 'nope'; the lessons are: viscous-damping, "),
        "{stderr}"
    );
    assert!(stderr.contains("underdamped"), "{stderr}");
}

#[test]
fn workbook_options_with_a_command_are_refused() {
    let output = Command::new(BIN)
        .args(["--lesson", "roots", "solve"])
        .output()
        .expect("zeta runs");
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(output.stdout, b"");
    assert!(String::from_utf8_lossy(&output.stderr).starts_with("zeta: --lesson: "));
}

#[test]
fn the_lab_lesson_opens_on_the_students_own_record() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let decay = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/decay.csv");
    let mut zeta = Pty::zeta(&["--data", decay], state.path());
    zeta.wait_for("Measuring damping: the logarithmic decrement");
    zeta.wait_for("step 1 of 4");
    // The plot shows the file's record, named by its header.
    zeta.wait_for("Displacement (mm)");
    // The last step gives the fit of this record: ζ = 0.02 (tools/gen_decay.py),
    // once step 2, which asks for ζ, is revealed.
    zeta.send("n");
    zeta.wait_for("step 2 of 4");
    zeta.send("R");
    zeta.wait_for("expected: ");
    zeta.send("nn");
    zeta.wait_for("step 4 of 4");
    zeta.wait_for("= 0.020");
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    zeta.assert_restored();
    // Before the workbook opened, a line on the terminal said what took the time.
    let transcript = zeta.transcript();
    let opened = transcript
        .find("\x1b[?1049h")
        .expect("the alternate screen");
    let before = &transcript[..opened];
    assert!(
        before.contains("zeta: reading ")
            && before.contains("decay.csv…")
            && before.contains("zeta: measuring the record ("),
        "{before:?}"
    );
}

/// The fit's ζ the last step of the lab lesson shows under `args`.
fn lab_fit_zeta(args: &[&str]) -> String {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(args, state.path());
    zeta.wait_for("Measuring damping: the logarithmic decrement");
    // Step 2 asks for ζ: revealed there, the fit's ζ shows on step 4.
    zeta.send("n");
    zeta.wait_for("step 2 of 4");
    zeta.send("R");
    zeta.wait_for("expected: ");
    zeta.send("nn");
    zeta.wait_for("step 4 of 4");
    // The formula and its value (its note may be below the pane's end).
    zeta.wait_for("ζfit ± ζfit_ci");
    let contents = zeta.contents();
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    let lines: Vec<&str> = contents.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.contains("ζfit"))
        .expect("the fit's ζ");
    let value = lines[at + 1].split("= ").nth(1).unwrap_or("");
    value.split_whitespace().next().unwrap_or("").to_string()
}

#[test]
fn each_seed_gives_its_own_mystery_system() {
    let seven = lab_fit_zeta(&["--seed", "7"]);
    assert!(seven.starts_with("0.0"), "{seven}");
    assert_eq!(
        lab_fit_zeta(&["--seed", "7"]),
        seven,
        "the same seed, the same system"
    );
    assert_ne!(lab_fit_zeta(&["--seed", "8"]), seven);
}

/// `n` and `p` in pairs, `pairs` times: the step goes 2, 1, 2, 1…
fn back_and_forth(pairs: usize) -> String {
    "np".repeat(pairs)
}

#[test]
fn every_key_of_a_burst_is_handled_without_waiting_for_more() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of 5");
    // 4.5 kB in one write, not bracketed as a paste: the last keys must not
    // wait in the input for more to arrive.
    zeta.send(&(back_and_forth(2250) + "nnn"));
    zeta.wait_for("step 4 of 5");
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    zeta.assert_restored();
    let saved = Store::at(state.path().join("progress.json")).load();
    let position = saved.ok().flatten().map(|p| p.position);
    assert_eq!(position, Some(Ok(("viscous-damping".to_string(), 4))));
}

/// Sends 30 kB of unbracketed step keys and then `stop`: zeta ends with
/// the terminal restored, and every step before the stop key is saved.
fn assert_a_long_burst_ends_at(stop: &str) {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of 5");
    zeta.send(&(back_and_forth(15_000) + "n"));
    zeta.send(stop);
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    zeta.assert_restored();
    // The stop key came last: whether the loop read it or the watchdog
    // ended a backlog of more than a second, every step before it was saved.
    let saved = Store::at(state.path().join("progress.json")).load();
    let step = saved
        .ok()
        .flatten()
        .and_then(|p| p.position.ok())
        .map(|p| p.1);
    assert!(matches!(step, Some(1 | 2)), "{step:?}");
}

#[test]
fn q_after_a_long_burst_ends_zeta_and_the_last_step_is_saved() {
    assert_a_long_burst_ends_at("q");
}

#[test]
fn ctrl_c_after_a_long_burst_ends_zeta_and_the_last_step_is_saved() {
    assert_a_long_burst_ends_at(CTRL_C);
}

#[test]
fn a_progress_lock_held_by_another_zeta_is_waited_for_a_moment_then_said() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let lock =
        std::fs::File::create(state.path().join(".progress.json.lock")).expect("a lock file");
    lock.lock().expect("the test holds the lock");
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of");
    zeta.wait_for("progress is locked by another zeta; not saving");
    zeta.send("n");
    zeta.wait_for("step 2 of");
    zeta.send("n");
    zeta.wait_for("step 3 of");
    let progress = state.path().join("progress.json");
    assert!(
        !progress.exists(),
        "nothing is written under another's lock"
    );
    // The other zeta is done: the next change is saved.
    drop(lock);
    zeta.send("p");
    zeta.wait_for("step 2 of");
    zeta.wait_for("progress is saved again");
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    zeta.assert_restored();
    let saved = Store::at(&progress).load().ok().flatten();
    assert_eq!(saved.and_then(|p| p.position.ok()).map(|p| p.1), Some(2));
}

/// Makes a FIFO at `path`.
fn mkfifo(path: &Path) {
    let made = Command::new("mkfifo").arg(path).status();
    assert!(made.expect("mkfifo runs").success());
}

#[test]
fn a_fifo_as_progress_file_data_or_record_is_refused_and_never_waited_on() {
    let state = tempfile::tempdir().expect("a temporary directory");
    mkfifo(&state.path().join("progress.json"));
    let mut zeta = Pty::zeta(&[], state.path());
    zeta.wait_for("step 1 of");
    zeta.wait_for("is not a regular file");
    zeta.send("q");
    assert_eq!(zeta.exit_code(), 0);
    zeta.drain();
    zeta.assert_restored();

    let fifo = state.path().join("record.csv");
    mkfifo(&fifo);
    let mut zeta = Pty::zeta(&["--data", &fifo.to_string_lossy()], state.path());
    assert_eq!(zeta.exit_code(), 2);
    zeta.drain();
    assert!(
        zeta.contents().contains("is not a regular file"),
        "{}",
        zeta.contents()
    );

    let lessons = state.path().join("lessons");
    std::fs::create_dir_all(lessons.join("data")).expect("a folder");
    let fixtures = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/lessons/broken");
    let lab = std::fs::read_to_string(Path::new(fixtures).join("record-missing.toml"))
        .expect("a fixture")
        .replace("data/none.csv", "data/rec.csv");
    std::fs::write(lessons.join("lab.toml"), lab).expect("written");
    mkfifo(&lessons.join("data/rec.csv"));
    let mut zeta = Pty::zeta(&["--lessons", &lessons.to_string_lossy()], state.path());
    assert_eq!(zeta.exit_code(), 2);
    zeta.drain();
    assert!(
        zeta.contents().contains("is not a regular file"),
        "{}",
        zeta.contents()
    );
}

/// An interactive bash (job control on) in the terminal, at its prompt.
fn shell(state: &Path) -> Pty {
    let env = [("PS1", "$ "), ("HISTFILE", "/dev/null")];
    let shell = Pty::spawn_with("bash", &["--norc", "--noprofile", "-i"], state, &env);
    shell.wait_for("$ ");
    shell
}

/// Whether the terminal generates signals from keys, as it does out of
/// raw mode (a shell's line editor keeps ISIG; zeta's raw mode clears it).
fn signals_from_keys(pty: &Pty) -> bool {
    let master = pty.master.as_ref().expect("the terminal is open");
    line_modes(&**master).is_some_and(|modes| modes.contains("ISIG"))
}

/// The terminal is the shell's again: main screen, no mouse reports,
/// signals from keys.
fn assert_given_back(pty: &Pty) {
    pty.wait_until("the terminal given back to the shell", |pty| {
        let parser = pty.screen.lock().expect("screen");
        let screen = parser.screen();
        !screen.alternate_screen()
            && screen.mouse_protocol_mode() == vt100::MouseProtocolMode::None
            && screen.contents().contains("Stopped")
    });
    assert!(signals_from_keys(pty), "the terminal is still in raw mode");
}

/// The workbook is back from `fg`: redrawn on the alternate screen with
/// the mouse captured and raw mode on.
fn assert_resumed(pty: &Pty) {
    pty.wait_until("the workbook redrawn", |pty| {
        let parser = pty.screen.lock().expect("screen");
        let screen = parser.screen();
        screen.alternate_screen()
            && screen.mouse_protocol_mode() != vt100::MouseProtocolMode::None
            && screen.contents().contains("step 2 of")
    });
    assert!(!signals_from_keys(pty), "not back in raw mode");
}

#[test]
fn ctrl_z_and_sigtstp_suspend_the_workbook_and_fg_brings_it_back_redrawn() {
    let state = tempfile::tempdir().expect("a temporary directory");
    let mut shell = shell(state.path());
    shell.send(&format!("'{BIN}'{ENTER}"));
    shell.wait_for("step 1 of");
    shell.send("n");
    shell.wait_for("step 2 of");
    shell.send("\x1a");
    assert_given_back(&shell);
    shell.send(&format!("clear; fg{ENTER}"));
    assert_resumed(&shell);
    #[cfg(target_os = "linux")]
    {
        let zeta = children(shell.pid());
        assert_eq!(zeta.len(), 1, "{zeta:?}");
        kill("-TSTP", zeta[0]);
        assert_given_back(&shell);
        shell.send(&format!("clear; fg{ENTER}"));
        assert_resumed(&shell);
    }
    shell.send("q");
    // zeta reads the terminal until it has exited: wait for the prompt.
    shell.wait_until("the shell's prompt", |pty| {
        let parser = pty.screen.lock().expect("screen");
        let screen = parser.screen();
        !screen.alternate_screen() && screen.contents().trim_end().ends_with('$')
    });
    shell.send(&format!("exit{ENTER}"));
    assert_eq!(shell.exit_code(), 0);
}

/// The child processes of `pid`.
#[cfg(target_os = "linux")]
fn children(pid: u32) -> Vec<u32> {
    let path = format!("/proc/{pid}/task/{pid}/children");
    let text = std::fs::read_to_string(path).unwrap_or_default();
    text.split_whitespace()
        .filter_map(|p| p.parse().ok())
        .collect()
}
