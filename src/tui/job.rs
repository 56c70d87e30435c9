//! Job control: the workbook suspended (Ctrl-Z, SIGTSTP) and continued
//! (SIGCONT, `fg`) as any terminal program is. Raw mode turns the
//! terminal's own Ctrl-Z off, so the key is read and sent on as SIGTSTP
//! to the job; the signal thread then restores the terminal (raw mode,
//! mouse reports, bracketed paste and the alternate screen off) before
//! the process stops, and enters the modes again when it continues, while
//! no frame is written ([`modes_lock`]). The loop then draws the whole
//! frame anew.
//!
//! A process stops only when something can continue it: POSIX discards
//! SIGTSTP for an orphaned process group (no shell with job control
//! above it), and so does zeta, which then only redraws.

#[cfg(unix)]
use ratatui::crossterm::terminal::disable_raw_mode;

#[cfg(unix)]
use super::{ACTIVE, SESSION, enter_modes, modes_lock, restore};
#[cfg(unix)]
use std::sync::atomic::Ordering;

/// Ctrl-Z, read as a key: SIGTSTP for the whole job, as the terminal
/// sends it out of raw mode.
pub fn suspend_from_key() {
    #[cfg(unix)]
    {
        let _ = rustix::process::kill_current_process_group(rustix::process::Signal::TSTP);
    }
}

/// SIGTSTP: restores the terminal, stops the process if something can
/// continue it, and enters the workbook's modes again once it continues;
/// whether the frame must be drawn anew.
#[cfg(unix)]
pub fn suspend() -> bool {
    let _modes = modes_lock();
    if !SESSION.load(Ordering::SeqCst) || !ACTIVE.load(Ordering::SeqCst) {
        return false;
    }
    restore();
    if can_be_continued() {
        // Stops the process here (SIGSTOP) until SIGCONT.
        let _ = signal_hook::low_level::emulate_default_handler(signal_hook::consts::SIGTSTP);
    }
    enter_modes().is_ok()
}

/// SIGCONT: the process continues after a stop, maybe one zeta did not
/// see coming (SIGSTOP), with the terminal as the shell left it: the
/// workbook's modes are set again; whether the frame must be drawn anew.
#[cfg(unix)]
pub fn continued() -> bool {
    let _modes = modes_lock();
    if !SESSION.load(Ordering::SeqCst) {
        return false;
    }
    // Raw mode is entered from the terminal's modes as they are now.
    let _ = disable_raw_mode();
    enter_modes().is_ok()
}

/// Whether a stopped zeta could be continued: its process group is not
/// orphaned, i.e. zeta or an ancestor in its group has a parent in
/// another group of the same session (a shell with job control).
#[cfg(unix)]
fn can_be_continued() -> bool {
    use rustix::process::{Pid, getpgid, getpgrp, getppid, getsid};
    let group = getpgrp();
    let Ok(session) = getsid(None) else {
        return false;
    };
    let mut parent = getppid();
    // A chain of processes in one group is short; the bound is for safety.
    for _ in 0..64 {
        let Some(pid) = parent else {
            return false;
        };
        match (getpgid(Some(pid)), getsid(Some(pid))) {
            (Ok(_), Ok(other)) if other != session => return false,
            (Ok(other), Ok(_)) if other != group => return true,
            (Ok(_), Ok(_)) => parent = parent_of(pid).and_then(Pid::from_raw),
            _ => return false,
        }
    }
    false
}

/// The parent of process `pid`, from /proc (Linux); `None` elsewhere.
#[cfg(unix)]
fn parent_of(pid: rustix::process::Pid) -> Option<i32> {
    let stat = std::fs::read_to_string(format!("/proc/{}/stat", pid.as_raw_nonzero())).ok()?;
    // "pid (name) state ppid …": the name may hold spaces and parentheses.
    let after_name = &stat[stat.rfind(')')? + 1..];
    after_name.split_whitespace().nth(1)?.parse().ok()
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn the_parent_of_this_process_is_read_from_proc() {
        if !std::path::Path::new("/proc/self/stat").exists() {
            return;
        }
        let me = rustix::process::getpid();
        let parent = rustix::process::getppid().map(|p| p.as_raw_nonzero().get());
        assert_eq!(parent_of(me), parent);
    }
}
