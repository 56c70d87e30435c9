//! Saving in the background, coalesced: the event loop offers the progress
//! after every change and never waits; a thread of its own saves the last
//! state offered once no change has come for [`COALESCE`] (or at the
//! latest [`COALESCE`] after the first unsaved one), so 6000 step changes
//! cost a handful of writes, not 6000 fsyncs, and a slow save (a large
//! file, a lock held by another zeta) never freezes the screen.
//!
//! [`Saver::finish`] saves what is still pending before the workbook
//! exits; [`Flush`] does the same for the watchdog, which ends a stuck
//! workbook from another thread.

use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::{self, JoinHandle};
use std::time::{Duration, Instant};

use super::{Autosave, Progress};

/// How long a change waits for the next before it is saved.
pub const COALESCE: Duration = Duration::from_millis(200);

/// Whatever saves a progress: [`Autosave`], or a test's stand-in. Returns
/// the notice to show, if any.
pub trait Save: Send + 'static {
    fn save(&mut self, progress: &Progress) -> Option<String>;
}

impl Save for Autosave {
    fn save(&mut self, progress: &Progress) -> Option<String> {
        Autosave::save(self, progress)
    }
}

/// The saving thread and what it shares with the loop.
pub struct Saver {
    shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
}

/// A handle that saves what is pending now and waits for it.
#[derive(Clone)]
pub struct Flush(Arc<Shared>);

struct Shared {
    state: Mutex<State>,
    /// Wakes the thread (a change, a flush, the end) and the flushers (a
    /// save done).
    changed: Condvar,
}

#[derive(Default)]
struct State {
    /// The last progress offered and not yet taken by the thread.
    wanted: Option<Progress>,
    /// When the first offer since the last save came.
    since: Option<Instant>,
    /// Save without waiting for more changes.
    now: bool,
    /// The thread is saving.
    busy: bool,
    /// The workbook is over: save what is wanted, then end.
    over: bool,
    /// Notices of the saves, for the loop to show.
    notices: Vec<String>,
}

impl Shared {
    fn state(&self) -> MutexGuard<'_, State> {
        // A panic while holding the lock is a bug; the state stays usable.
        self.state
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// Saves what is wanted now and waits (at most `limit`) until it is
    /// saved; whether it was.
    fn flush(&self, limit: Duration) -> bool {
        let deadline = Instant::now() + limit;
        let mut state = self.state();
        state.now = true;
        self.changed.notify_all();
        while state.wanted.is_some() || state.busy {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return false;
            }
            state = match self.changed.wait_timeout(state, left) {
                Ok((state, _)) => state,
                Err(poisoned) => poisoned.into_inner().0,
            };
        }
        true
    }
}

impl Saver {
    /// Starts the thread that saves with `target`.
    pub fn start(target: impl Save) -> Saver {
        let shared = Arc::new(Shared {
            state: Mutex::new(State::default()),
            changed: Condvar::new(),
        });
        let thread = {
            let shared = Arc::clone(&shared);
            thread::spawn(move || run(&shared, target))
        };
        Saver {
            shared,
            thread: Some(thread),
        }
    }

    /// Offers the progress the model shows now; returns at once.
    pub fn offer(&self, progress: Progress) {
        let mut state = self.shared.state();
        state.since.get_or_insert_with(Instant::now);
        state.wanted = Some(progress);
        self.shared.changed.notify_all();
    }

    /// The notices of the saves since the last call.
    pub fn notices(&self) -> Vec<String> {
        std::mem::take(&mut self.shared.state().notices)
    }

    /// A handle for another thread to save what is pending.
    pub fn flush_handle(&self) -> Flush {
        Flush(Arc::clone(&self.shared))
    }

    /// Saves what is still pending, ends the thread and returns the
    /// notices not yet shown (the workbook is closing: they are for stderr).
    pub fn finish(mut self) -> Vec<String> {
        self.stop();
        std::mem::take(&mut self.shared.state().notices)
    }

    fn stop(&mut self) {
        {
            let mut state = self.shared.state();
            state.over = true;
            self.shared.changed.notify_all();
        }
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

impl Drop for Saver {
    fn drop(&mut self) {
        self.stop();
    }
}

impl Flush {
    /// Saves what is pending and waits for it, at most `limit`; whether
    /// it was saved.
    pub fn now(&self, limit: Duration) -> bool {
        self.0.flush(limit)
    }
}

/// The thread: waits for an offer, lets more changes come for
/// [`COALESCE`] (unless told to save now), saves the last, and so on until
/// the workbook is over and nothing is pending.
fn run(shared: &Shared, mut target: impl Save) {
    let mut state = shared.state();
    loop {
        if state.wanted.is_none() {
            if state.over {
                return;
            }
            state = match shared.changed.wait(state) {
                Ok(state) => state,
                Err(poisoned) => poisoned.into_inner(),
            };
            continue;
        }
        let due = state
            .since
            .map_or_else(Instant::now, |since| since + COALESCE);
        let left = due.saturating_duration_since(Instant::now());
        if !(state.now || state.over || left.is_zero()) {
            state = match shared.changed.wait_timeout(state, left) {
                Ok((state, _)) => state,
                Err(poisoned) => poisoned.into_inner().0,
            };
            continue;
        }
        let Some(progress) = state.wanted.take() else {
            continue;
        };
        state.since = None;
        state.now = false;
        state.busy = true;
        drop(state);
        let notice = target.save(&progress);
        state = shared.state();
        state.busy = false;
        state.notices.extend(notice);
        shared.changed.notify_all();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::mpsc;

    /// Records every progress it is asked to save.
    struct Recorder(mpsc::Sender<usize>);

    impl Save for Recorder {
        fn save(&mut self, progress: &Progress) -> Option<String> {
            let _ = self.0.send(progress.step);
            (progress.step == 0).then(|| "step 0".to_string())
        }
    }

    fn at(step: usize) -> Progress {
        Progress {
            lesson: "roots".into(),
            step,
            solved: Default::default(),
            revealed: Default::default(),
        }
    }

    /// Says when a save begins, then holds it until the test lets it go.
    struct Gate {
        begun: mpsc::Sender<usize>,
        release: mpsc::Receiver<()>,
        saved: mpsc::Sender<usize>,
    }

    impl Save for Gate {
        fn save(&mut self, progress: &Progress) -> Option<String> {
            let _ = self.begun.send(progress.step);
            let _ = self.release.recv();
            let _ = self.saved.send(progress.step);
            None
        }
    }

    /// A saver whose saves wait for the test: the saver, the steps whose
    /// save began, the releases, the steps saved.
    fn gated() -> (
        Saver,
        mpsc::Receiver<usize>,
        mpsc::Sender<()>,
        mpsc::Receiver<usize>,
    ) {
        let (begun, begins) = mpsc::channel();
        let (release, releases) = mpsc::channel();
        let (saved, saves) = mpsc::channel();
        let gate = Gate {
            begun,
            release: releases,
            saved,
        };
        (Saver::start(gate), begins, release, saves)
    }

    #[test]
    fn changes_made_while_a_save_lasts_are_one_save_of_the_last() {
        let (saver, begins, release, saves) = gated();
        saver.offer(at(1));
        assert_eq!(begins.recv(), Ok(1), "the first change is saved");
        // 5999 changes while that save lasts: one save of the last of them.
        for step in 2..=6000 {
            saver.offer(at(step));
        }
        for _ in 0..2 {
            release.send(()).expect("the saver waits");
        }
        assert!(saver.finish().is_empty());
        assert_eq!(saves.try_iter().collect::<Vec<_>>(), [1, 6000]);
        assert_eq!(begins.try_iter().collect::<Vec<_>>(), [6000]);
    }

    #[test]
    fn a_change_made_while_a_save_lasts_is_saved_when_the_workbook_quits() {
        let (saver, begins, release, saves) = gated();
        saver.offer(at(1));
        assert_eq!(begins.recv(), Ok(1));
        saver.offer(at(2));
        // q: the workbook finishes while step 1 is still being written.
        let quit = thread::spawn(move || saver.finish());
        release.send(()).expect("the saver waits");
        assert_eq!(begins.recv(), Ok(2), "the last change is saved at quit");
        release.send(()).expect("the saver waits");
        assert!(quit.join().expect("finish returns").is_empty());
        assert_eq!(saves.try_iter().collect::<Vec<_>>(), [1, 2]);
    }

    #[test]
    fn a_flush_saves_what_is_pending_and_notices_come_back() {
        let (sender, saved) = mpsc::channel();
        let saver = Saver::start(Recorder(sender));
        saver.offer(at(0));
        assert!(saver.flush_handle().now(Duration::from_secs(60)));
        assert_eq!(saved.try_iter().collect::<Vec<_>>(), [0]);
        assert_eq!(saver.notices(), ["step 0"]);
        assert!(saver.notices().is_empty());
        assert!(saver.flush_handle().now(Duration::ZERO), "nothing pending");
        assert!(saver.finish().is_empty());
    }
}
