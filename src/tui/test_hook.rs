//! The one test hook of the workbook: with `ZETA_TEST_SLOW_COMMIT_SECONDS`
//! set to a number of seconds, every commit of a parameter takes that much
//! longer, as a computation that hangs would, and first creates the file
//! `ZETA_TEST_SLOW_COMMIT_MARK` names (if set), so that a test knows the
//! workbook is stuck. The terminal tests use it to prove that q, Ctrl-C
//! and signals end the workbook whatever the model is doing; nothing else
//! reads these variables. The event loop calls it before `update` runs a
//! parameter's commit, on the thread and inside the work the watchdog
//! watches, as a slow update would be.

use std::time::Duration;

use crate::app::model::{EditTarget, Editing, Mode};
use crate::app::{Action, Model};

/// The seconds a commit is slowed by.
pub const SLOW_COMMIT_VAR: &str = "ZETA_TEST_SLOW_COMMIT_SECONDS";

/// The file created when a slowed commit begins.
pub const SLOW_COMMIT_MARK_VAR: &str = "ZETA_TEST_SLOW_COMMIT_MARK";

/// Blocks for the seconds `ZETA_TEST_SLOW_COMMIT_SECONDS` names (none when
/// it is unset or not a positive number; at most an hour), after creating
/// the mark file.
pub fn slow_commit() {
    if let Some(delay) = delay(std::env::var(SLOW_COMMIT_VAR).ok().as_deref()) {
        if let Some(mark) = std::env::var_os(SLOW_COMMIT_MARK_VAR) {
            let _ = std::fs::write(mark, "");
        }
        std::thread::sleep(delay);
    }
}

/// Whether `action` commits a parameter of `model` (the commits the hook slows).
pub fn commits_a_parameter(model: &Model, action: &Action) -> bool {
    let editing_a_parameter = matches!(
        &model.mode,
        Mode::Editing(Editing {
            target: EditTarget::Param(_),
            ..
        })
    );
    *action == Action::Commit && editing_a_parameter
}

/// The delay a value of the variable asks for.
fn delay(value: Option<&str>) -> Option<Duration> {
    let seconds: f64 = value?.trim().parse().ok()?;
    (seconds > 0.0).then(|| Duration::from_secs_f64(seconds.min(3600.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_positive_number_of_seconds_slows_a_commit() {
        assert_eq!(delay(Some("2.5")), Some(Duration::from_millis(2500)));
        assert_eq!(delay(Some("1e9")), Some(Duration::from_secs(3600)));
        for value in [
            None,
            Some(""),
            Some("0"),
            Some("-1"),
            Some("NaN"),
            Some("x"),
        ] {
            assert_eq!(delay(value), None, "{value:?}");
        }
    }
}
