//! The terminal UI: the only event loop. Draw, read an event, map it to an
//! [`Action`] with the keymap, [`update`], draw again.
//!
//! The terminal is put in raw mode on the alternate screen, with mouse
//! capture (see [`keymap::Pointer`]) and bracketed paste (a paste goes
//! into the editor whole). It is restored on every way out: quit, error,
//! SIGTERM, SIGHUP, SIGINT, SIGQUIT and panic. When the terminal goes away
//! (hang-up, end of input, a failed write) the loop ends at once.
//!
//! Events are read on a thread of their own and arrive over a channel,
//! together with the signals: the loop sleeps in the channel and wakes
//! for an event, a signal, or every [`TICK`] to check that the terminal is
//! still there (crossterm's reader does not report a hung-up terminal: it
//! retries the read), so it never spins and never outlives its terminal.
//!
//! A [`watchdog`] ends the workbook (terminal restored) on a signal, or on
//! q, Esc or Ctrl-C, even while the loop is stuck in a slow computation or
//! behind a burst of input: the loop counts as busy from the first event
//! of a backlog until the channel is empty, handles every event already
//! read, and draws once the backlog is done (or every [`FRAME`] while it
//! lasts), not after each key.
//!
//! Progress is offered to a [`Saver`] after the changes of a backlog; it
//! saves in the background, coalesced, so no key waits for a disk.
//!
//! Ctrl-Z and SIGTSTP suspend the workbook as any terminal program: the
//! terminal is restored (raw mode, mouse reports and the alternate screen
//! off), the process stops, and on SIGCONT the modes come back and the
//! frame is drawn anew ([`job`]).

mod input;
mod job;
pub mod test_hook;
mod watchdog;

use std::io::{self, IsTerminal, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::sync::{Mutex, MutexGuard, Once};
use std::thread;
use std::time::{Duration, Instant};

use ratatui::Terminal;
use ratatui::backend::CrosstermBackend;
use ratatui::crossterm::event::{
    self, DisableBracketedPaste, DisableMouseCapture, EnableBracketedPaste, EnableMouseCapture,
    Event, KeyCode, KeyEventKind, KeyModifiers,
};
use ratatui::crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use ratatui::crossterm::{cursor, execute};
use ratatui::layout::Rect;

use crate::app::{Action, Model, update};
use crate::effects;
use crate::keymap;
use crate::progress::{Progress, Saver};
use crate::ui::{self, theme::Theme};

use watchdog::{Watch, Watchdog, Work};

/// How often the loop wakes without input to check that the terminal is
/// still there.
pub const TICK: Duration = Duration::from_millis(250);

/// How often a playing animation is redrawn (25 frames a second), and
/// the screen while a burst of input is worked off.
pub const FRAME: Duration = Duration::from_millis(40);

/// How long the watchdog, ending a stuck workbook, lets the last change
/// be saved.
const EXIT_SAVE: Duration = Duration::from_secs(2);

/// Why the loop ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    /// The student quit (`q`, Ctrl-C).
    Quit,
    /// A signal asked zeta to stop (its number).
    Signal(i32),
    /// The terminal went away: hang-up, end of input, or a frame that
    /// could not be written.
    HungUp,
}

impl Exit {
    /// The exit status: 0 for a quit, 128 + the signal's number for a
    /// signal (as a shell reports a process the signal ended), 129 (as for
    /// SIGHUP) for a terminal that went away.
    pub fn status(self) -> u8 {
        match self {
            Exit::Quit => 0,
            Exit::Signal(number) => 128u8.saturating_add(u8::try_from(number).unwrap_or(0)),
            Exit::HungUp => 129,
        }
    }
}

/// Whether stdin and stdout are both terminals, as the workbook needs.
pub fn has_terminal() -> bool {
    io::stdin().is_terminal() && io::stdout().is_terminal()
}

/// Runs the workbook on the terminal until the student quits or the
/// terminal goes away, offering the model's progress to `saver` after
/// every change (and once more at the end: the caller then calls
/// [`Saver::finish`]); the saver's notices are shown as they come. The
/// other effects an update asks for are performed here
/// ([`effects::perform`](crate::effects::perform)).
///
/// Call only when [`has_terminal`] holds. An error means the terminal could
/// not be set up; it is restored before this returns.
pub fn run(model: &mut Model, theme: &Theme, saver: &Saver) -> io::Result<Exit> {
    let (sender, inputs) = mpsc::channel();
    let flush = saver.flush_handle();
    let watchdog = Watchdog::start(
        || ACTIVE.load(Ordering::SeqCst),
        restore,
        stdin_hung_up,
        Box::new(move || {
            flush.now(EXIT_SAVE);
        }),
    );
    let _signals = signals::forward(sender.clone(), watchdog.watch())?;
    // Declared before the session, so dropped after it has restored the
    // terminal: ratatui's Terminal shows the cursor when dropped.
    let mut terminal = Terminal::new(CrosstermBackend::new(FrameWriter::default()))?;
    let _session = Session::enter()?;
    // Opens crossterm's event source (it registers for SIGWINCH) before the
    // first frame, so that a resize right after it is not lost.
    event::poll(Duration::ZERO)?;
    spawn_event_reader(sender, watchdog.watch());
    let exit = event_loop(
        &mut terminal,
        model,
        theme,
        &inputs,
        &watchdog.watch(),
        saver,
    );
    saver.offer(Progress::of(model));
    Ok(exit)
}

type Screen = Terminal<CrosstermBackend<FrameWriter>>;

/// Stdout for the frames: a frame is collected and written in one go when
/// ratatui flushes. Once the terminal is restored, whatever ratatui still
/// writes is dropped: ratatui's Terminal shows the cursor when dropped and,
/// if that fails, prints to stderr, which may be the same dead terminal.
#[derive(Default)]
struct FrameWriter {
    frame: Vec<u8>,
}

impl Write for FrameWriter {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        if ACTIVE.load(Ordering::SeqCst) {
            self.frame.extend_from_slice(bytes);
        }
        Ok(bytes.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        let frame = std::mem::take(&mut self.frame);
        let _modes = modes_lock();
        if !ACTIVE.load(Ordering::SeqCst) {
            return Ok(());
        }
        let mut stdout = io::stdout().lock();
        stdout.write_all(&frame)?;
        stdout.flush()
    }
}

/// Draws, then reads, maps, updates and draws until the student quits or
/// the terminal goes; a frame that cannot be written means the latter.
/// All but the wait for input is work that `watch` watches: from the first
/// event of a backlog until the channel is empty.
fn event_loop(
    terminal: &mut Screen,
    model: &mut Model,
    theme: &Theme,
    inputs: &Receiver<Input>,
    watch: &Watch,
    saver: &Saver,
) -> Exit {
    let mut pointer = keymap::Pointer::new(*theme);
    let mut work: Option<Work<'_>> = Some(watch.working());
    match draw(terminal, model, theme) {
        Ok(frame) => pointer.frame = frame,
        Err(_) => return Exit::HungUp,
    }
    let started = Instant::now();
    let mut last_frame = started;
    let mut last_draw = started;
    let mut redraw = false;
    // The place the workbook opened at is offered once, before the first
    // wait: then it is saved even if the first key's work never ends.
    let mut changed = true;
    while !model.quit {
        let playing = model.animation.playing && model.is_animating();
        let input = match inputs.try_recv() {
            Ok(input) => Ok(input),
            Err(TryRecvError::Disconnected) => Err(RecvTimeoutError::Disconnected),
            Err(TryRecvError::Empty) => {
                // The backlog is worked off: save, show, then wait idle.
                if std::mem::take(&mut changed) {
                    saver.offer(Progress::of(model));
                }
                for notice in saver.notices() {
                    update(model, Action::Notice(notice));
                    redraw = true;
                }
                if std::mem::take(&mut redraw) {
                    match draw(terminal, model, theme) {
                        Ok(frame) => pointer.frame = frame,
                        Err(_) => return Exit::HungUp,
                    }
                    last_draw = Instant::now();
                }
                drop(work.take());
                let wait = if playing { FRAME } else { TICK };
                let input = inputs.recv_timeout(wait);
                work = Some(watch.working());
                input
            }
        };
        let event = match input {
            Ok(Input::Event(event)) => {
                if is_stop_key(&event) {
                    watch.stop_key_read();
                }
                Some(event)
            }
            Ok(Input::Signal(number)) => return Exit::Signal(number),
            Ok(Input::Resumed) => {
                // The screen was the shell's meanwhile: clear it and draw it
                // all anew (`Terminal::clear` would ask the terminal where
                // its cursor is, and wait for the answer).
                let cleared = terminal
                    .size()
                    .and_then(|size| terminal.resize(size.into()));
                if cleared.is_err() {
                    return Exit::HungUp;
                }
                redraw = true;
                None
            }
            Ok(Input::ReadFailed) | Err(RecvTimeoutError::Disconnected) => return Exit::HungUp,
            Err(RecvTimeoutError::Timeout) if stdin_hung_up() => return Exit::HungUp,
            Err(RecvTimeoutError::Timeout) => None,
        };
        redraw |= matches!(event, Some(Event::Resize(..)));
        if event.as_ref().is_some_and(is_suspend_key) {
            job::suspend_from_key();
        } else if let Some(action) = event
            .as_ref()
            .and_then(input::from_terminal)
            .and_then(|e| pointer.action(model, &e, started.elapsed()))
        {
            if test_hook::commits_a_parameter(model, &action) {
                test_hook::slow_commit();
            }
            let effects = update(model, action);
            changed |= effects::perform(model, effects);
            redraw = true;
        }
        // The animation advances by the real time since its last frame; a
        // paused one gets no ticks, so the loop sleeps and the CPU idles.
        let now = Instant::now();
        if playing && now.duration_since(last_frame) >= FRAME {
            let effects = update(
                model,
                Action::Tick(now.duration_since(last_frame).as_secs_f64()),
            );
            changed |= effects::perform(model, effects);
            redraw = true;
        }
        if !playing || now.duration_since(last_frame) >= FRAME {
            last_frame = now;
        }
        // A long backlog still shows (and saves) its progress now and then.
        if redraw && now.duration_since(last_draw) >= FRAME {
            if std::mem::take(&mut changed) {
                saver.offer(Progress::of(model));
            }
            match draw(terminal, model, theme) {
                Ok(frame) => pointer.frame = frame,
                Err(_) => return Exit::HungUp,
            }
            redraw = false;
            last_draw = Instant::now();
        }
    }
    Exit::Quit
}

/// Draws a frame, then tells the model how far the lesson can scroll (and
/// that a `?` was explained, if it was);
/// returns the frame's area, for the mouse.
fn draw(terminal: &mut Screen, model: &mut Model, theme: &Theme) -> io::Result<Rect> {
    let mut info = ui::ViewInfo::default();
    let area = terminal
        .draw(|frame| info = ui::view(model, theme, frame))?
        .area;
    update(model, Action::ScrollLimit(info.scroll_limit));
    if info.explained_mask {
        update(model, Action::MaskExplained);
    }
    Ok(area)
}

/// What the loop wakes for.
enum Input {
    Event(Event),
    /// Reading the terminal failed: it is gone.
    ReadFailed,
    Signal(i32),
    /// The workbook continues after a stop: the frame must be drawn anew.
    Resumed,
}

/// Reads terminal events on a thread of its own, forever, telling `watch`
/// of every stop key it passes on; the thread ends when a read fails or the loop has
/// gone (and with the process).
fn spawn_event_reader(sender: Sender<Input>, watch: Watch) {
    thread::spawn(move || {
        loop {
            let input = match event::read() {
                Ok(event) => {
                    if is_stop_key(&event) {
                        watch.stop_key_sent();
                    }
                    Input::Event(event)
                }
                Err(_) => Input::ReadFailed,
            };
            let failed = matches!(input, Input::ReadFailed);
            if sender.send(input).is_err() || failed {
                return;
            }
        }
    });
}

/// Whether `event` is a press of q, Esc or Ctrl-C: the keys that end a
/// stuck workbook (see [`watchdog`]).
fn is_stop_key(event: &Event) -> bool {
    let Event::Key(key) = event else {
        return false;
    };
    let plain = key.modifiers - KeyModifiers::SHIFT;
    key.kind != KeyEventKind::Release
        && match key.code {
            KeyCode::Char('q') | KeyCode::Esc => plain.is_empty(),
            KeyCode::Char('c') => plain == KeyModifiers::CONTROL,
            _ => false,
        }
}

/// Whether `event` is a press of Ctrl-Z, which suspends the workbook.
fn is_suspend_key(event: &Event) -> bool {
    matches!(event, Event::Key(key) if key.kind != KeyEventKind::Release
        && key.code == KeyCode::Char('z')
        && key.modifiers - KeyModifiers::SHIFT == KeyModifiers::CONTROL)
}

/// Whether the terminal on stdin has hung up.
#[cfg(unix)]
fn stdin_hung_up() -> bool {
    use rustix::event::{PollFd, PollFlags, Timespec, poll};
    let stdin = rustix::stdio::stdin();
    let mut fds = [PollFd::from_borrowed_fd(stdin, PollFlags::IN)];
    let now = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    poll(&mut fds, Some(&now)).is_ok() && fds[0].revents().contains(PollFlags::HUP)
}

#[cfg(not(unix))]
fn stdin_hung_up() -> bool {
    false
}

/// Whether the terminal is in the workbook's modes, so that restoring
/// happens once whichever way out comes first.
static ACTIVE: AtomicBool = AtomicBool::new(false);

/// Whether the workbook's session is open (its modes may be entered again
/// after a suspension).
static SESSION: AtomicBool = AtomicBool::new(false);

/// Held while frames are written and while the modes change for a
/// suspension, so that no frame lands on the shell's screen.
static MODES: Mutex<()> = Mutex::new(());

fn modes_lock() -> MutexGuard<'static, ()> {
    MODES
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// The terminal in the workbook's modes; dropping it restores the terminal.
struct Session;

impl Session {
    fn enter() -> io::Result<Session> {
        install_panic_hook();
        SESSION.store(true, Ordering::SeqCst);
        let session = Session;
        enter_modes()?;
        Ok(session)
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _modes = modes_lock();
        SESSION.store(false, Ordering::SeqCst);
        restore();
    }
}

/// Raw mode, the alternate screen, mouse reports and bracketed paste.
fn enter_modes() -> io::Result<()> {
    enable_raw_mode()?;
    ACTIVE.store(true, Ordering::SeqCst);
    execute!(
        io::stdout(),
        EnterAlternateScreen,
        EnableMouseCapture,
        EnableBracketedPaste
    )
}

/// Leaves the workbook's modes, if the terminal is in them: paste and
/// mouse off, back to the main screen, cursor shown, raw mode off. Errors
/// are ignored: the terminal may be gone.
fn restore() {
    if ACTIVE.swap(false, Ordering::SeqCst) {
        let _ = execute!(
            io::stdout(),
            DisableBracketedPaste,
            DisableMouseCapture,
            LeaveAlternateScreen,
            cursor::Show
        );
        let _ = io::stdout().flush();
        let _ = disable_raw_mode();
    }
}

/// Restores the terminal before any panic message is printed (there should
/// be none: a panic is a bug).
fn install_panic_hook() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            restore();
            previous(info);
        }));
    });
}

#[cfg(unix)]
mod signals {
    //! The signals that end the workbook, forwarded into the loop's channel.

    use std::io;
    use std::sync::mpsc::Sender;
    use std::thread;

    use signal_hook::consts::{SIGCONT, SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGTSTP};
    use signal_hook::iterator::{Handle, Signals};

    use super::watchdog::Watch;
    use super::{Input, job};

    /// Stops forwarding (and handling) when dropped.
    pub struct Forwarding(Handle);

    impl Drop for Forwarding {
        fn drop(&mut self) {
            self.0.close();
        }
    }

    /// Forwards SIGTERM, SIGHUP, SIGINT and SIGQUIT to `sender`, and tells
    /// `watch`, which ends the process if the loop does not answer.
    /// Suspends the workbook on SIGTSTP and brings it back on SIGCONT
    /// (see [`job`]), here, so that it works while the loop is busy.
    pub fn forward(sender: Sender<Input>, watch: Watch) -> io::Result<Forwarding> {
        let mut signals = Signals::new([SIGTERM, SIGHUP, SIGINT, SIGQUIT, SIGTSTP, SIGCONT])?;
        let handle = signals.handle();
        thread::spawn(move || {
            for number in signals.forever() {
                if number == SIGTSTP || number == SIGCONT {
                    let redraw = if number == SIGTSTP {
                        job::suspend()
                    } else {
                        job::continued()
                    };
                    if redraw && sender.send(Input::Resumed).is_err() {
                        return;
                    }
                    continue;
                }
                watch.signal(number);
                if sender.send(Input::Signal(number)).is_err() {
                    return;
                }
            }
        });
        Ok(Forwarding(handle))
    }
}

#[cfg(not(unix))]
mod signals {
    //! No POSIX signals here: Ctrl-C is a key in raw mode.

    use std::io;
    use std::sync::mpsc::Sender;

    use super::Input;
    use super::watchdog::Watch;

    pub struct Forwarding;

    pub fn forward(_sender: Sender<Input>, _watch: Watch) -> io::Result<Forwarding> {
        Ok(Forwarding)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_statuses_follow_the_shell_convention() {
        assert_eq!(Exit::Quit.status(), 0);
        assert_eq!(Exit::Signal(15).status(), 143);
        assert_eq!(Exit::Signal(1).status(), 129);
        assert_eq!(Exit::HungUp.status(), 129);
        assert_eq!(Exit::Signal(-3).status(), 128);
    }

    #[test]
    fn q_esc_and_ctrl_c_are_the_stop_keys() {
        use ratatui::crossterm::event::KeyEvent;
        let press = |code, modifiers| Event::Key(KeyEvent::new(code, modifiers));
        let none = KeyModifiers::NONE;
        assert!(is_stop_key(&press(KeyCode::Char('q'), none)));
        assert!(is_stop_key(&press(KeyCode::Esc, none)));
        assert!(is_stop_key(&press(
            KeyCode::Char('c'),
            KeyModifiers::CONTROL
        )));
        assert!(!is_stop_key(&press(KeyCode::Char('c'), none)));
        assert!(!is_stop_key(&press(KeyCode::Char('q'), KeyModifiers::ALT)));
        assert!(!is_stop_key(&press(KeyCode::Enter, none)));
        assert!(!is_stop_key(&Event::Paste("q".into())));
    }
}
