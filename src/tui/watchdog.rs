//! The watchdog: keeps the student in control while the loop is stuck in a
//! slow computation (an update or a frame that does not return).
//!
//! The loop marks each piece of work it does ([`Watch::working`]); the
//! signal thread reports a signal ([`Watch::signal`]), the event reader
//! each stop key (q, Esc or Ctrl-C) it passes on ([`Watch::stop_key_sent`])
//! and the loop each it reads ([`Watch::stop_key_read`]). A thread of its
//! own then ends the process, after restoring the terminal, when
//! - a signal came and the loop has not ended within [`GRACE`], or
//! - the loop has been working for [`STUCK`] with a stop key waiting
//!   that it has not read, or the terminal hung up.
//!
//! It never waits on the loop, so a signal never waits on physics. The
//! progress the loop last offered is saved before the process ends, so
//! what is abandoned is only the work in progress.

use std::sync::Arc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::thread;
use std::time::{Duration, Instant};

use super::Exit;

/// How long the loop has to end by itself after a signal.
pub const GRACE: Duration = Duration::from_millis(500);

/// How long one piece of work may take before a stop key waiting behind
/// it ends the workbook rather than waiting to be read (a stop key the
/// loop reads means what the keymap says: q in the editor is a letter).
pub const STUCK: Duration = Duration::from_secs(1);

/// How often the watchdog looks.
const LOOK: Duration = Duration::from_millis(100);

/// What the loop, the reader, the signal thread and the watchdog share.
#[derive(Debug)]
struct Shared {
    epoch: Instant,
    /// When the loop's current work began, in ms since `epoch` plus 1;
    /// 0 while it waits for input.
    busy_since: AtomicU64,
    /// Stop keys the reader passed on, and the loop read.
    stop_keys_sent: AtomicU64,
    stop_keys_read: AtomicU64,
    /// The first signal, and when it came.
    signal: Mutex<Option<(i32, Instant)>>,
    /// Set when the workbook is over: the watchdog thread ends.
    over: AtomicBool,
}

impl Shared {
    fn now(&self) -> u64 {
        u64::try_from(self.epoch.elapsed().as_millis()).unwrap_or(u64::MAX - 1) + 1
    }
}

/// The watchdog; dropping it stops its thread (at its next look).
#[derive(Debug)]
pub struct Watchdog(Watch);

/// A handle on the watchdog, cloned into each thread that reports to it.
#[derive(Debug, Clone)]
pub struct Watch(Arc<Shared>);

/// Marks the loop busy while it lives.
pub struct Work<'a>(&'a Shared);

impl Drop for Work<'_> {
    fn drop(&mut self) {
        self.0.busy_since.store(0, Ordering::SeqCst);
    }
}

impl Watchdog {
    /// Starts the watchdog thread. `active` tells whether the terminal is
    /// still in the workbook's modes, `restore` restores it, `hung_up`
    /// whether the terminal has gone; `before_exit` runs after the restore
    /// when it ends the workbook (it saves the last progress offered).
    pub fn start(
        active: fn() -> bool,
        restore: fn(),
        hung_up: fn() -> bool,
        before_exit: Box<dyn Fn() + Send>,
    ) -> Watchdog {
        let shared = Arc::new(Shared {
            epoch: Instant::now(),
            busy_since: AtomicU64::new(0),
            stop_keys_sent: AtomicU64::new(0),
            stop_keys_read: AtomicU64::new(0),
            signal: Mutex::new(None),
            over: AtomicBool::new(false),
        });
        let watched = Arc::clone(&shared);
        thread::spawn(move || {
            while !watched.over.load(Ordering::SeqCst) {
                thread::sleep(LOOK);
                if !active() {
                    continue;
                }
                if let Some(exit) = verdict(&watched, hung_up) {
                    restore();
                    before_exit();
                    std::process::exit(i32::from(exit.status()));
                }
            }
        });
        Watchdog(Watch(shared))
    }

    pub fn watch(&self) -> Watch {
        self.0.clone()
    }
}

impl Drop for Watchdog {
    fn drop(&mut self) {
        self.0.0.over.store(true, Ordering::SeqCst);
    }
}

impl Watch {
    /// Marks the loop busy until the returned guard is dropped.
    pub fn working(&self) -> Work<'_> {
        self.0.busy_since.store(self.0.now(), Ordering::SeqCst);
        Work(&self.0)
    }

    /// The reader passes a stop key on to the loop (call before sending).
    pub fn stop_key_sent(&self) {
        self.0.stop_keys_sent.fetch_add(1, Ordering::SeqCst);
    }

    /// The loop has read a stop key.
    pub fn stop_key_read(&self) {
        self.0.stop_keys_read.fetch_add(1, Ordering::SeqCst);
    }

    /// A signal came: the loop has [`GRACE`] to end.
    pub fn signal(&self, number: i32) {
        if let Ok(mut signal) = self.0.signal.lock() {
            signal.get_or_insert((number, Instant::now()));
        }
    }
}

/// How the workbook must end now, if it must.
fn verdict(shared: &Shared, hung_up: fn() -> bool) -> Option<Exit> {
    let signal = shared.signal.lock().ok().and_then(|s| *s);
    if let Some((number, at)) = signal
        && at.elapsed() >= GRACE
    {
        return Some(Exit::Signal(number));
    }
    let busy = shared.busy_since.load(Ordering::SeqCst);
    let stuck = busy != 0 && shared.now().saturating_sub(busy) >= millis(STUCK);
    if !stuck {
        return None;
    }
    let waiting =
        shared.stop_keys_sent.load(Ordering::SeqCst) > shared.stop_keys_read.load(Ordering::SeqCst);
    if waiting {
        Some(Exit::Quit)
    } else if hung_up() {
        Some(Exit::HungUp)
    } else {
        None
    }
}

fn millis(duration: Duration) -> u64 {
    u64::try_from(duration.as_millis()).unwrap_or(u64::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shared() -> Shared {
        Shared {
            epoch: Instant::now() - Duration::from_secs(60),
            busy_since: AtomicU64::new(0),
            stop_keys_sent: AtomicU64::new(0),
            stop_keys_read: AtomicU64::new(0),
            signal: Mutex::new(None),
            over: AtomicBool::new(false),
        }
    }

    /// Marks `shared` busy since `ago`.
    fn busy_for(shared: &Shared, ago: Duration) {
        let since = shared.now() - millis(ago);
        shared.busy_since.store(since, Ordering::SeqCst);
    }

    #[test]
    fn a_signal_gives_the_loop_its_grace_then_ends_the_workbook() {
        let shared = shared();
        assert_eq!(verdict(&shared, || false), None, "nothing happened");
        *shared.signal.lock().expect("lock") = Some((15, Instant::now()));
        assert_eq!(verdict(&shared, || false), None, "the loop may answer");
        *shared.signal.lock().expect("lock") = Some((15, Instant::now() - GRACE));
        assert_eq!(verdict(&shared, || false), Some(Exit::Signal(15)));
    }

    #[test]
    fn a_stop_key_the_loop_has_not_read_ends_stuck_work() {
        let shared = shared();
        let watch = Watch(Arc::new(shared));
        let shared = &watch.0;
        busy_for(shared, STUCK * 2);
        assert_eq!(verdict(shared, || false), None, "stuck, but no key");
        watch.stop_key_sent();
        watch.stop_key_read();
        assert_eq!(verdict(shared, || false), None, "the loop read the key");
        watch.stop_key_sent();
        assert_eq!(verdict(shared, || false), Some(Exit::Quit));
        busy_for(shared, STUCK / 2);
        assert_eq!(verdict(shared, || false), None, "not stuck yet");
        shared.busy_since.store(0, Ordering::SeqCst);
        assert_eq!(verdict(shared, || true), None, "idle: the loop reads it");
    }

    #[test]
    fn a_hung_up_terminal_ends_stuck_work() {
        let shared = shared();
        busy_for(&shared, STUCK * 2);
        assert_eq!(verdict(&shared, || false), None);
        assert_eq!(verdict(&shared, || true), Some(Exit::HungUp));
    }
}
