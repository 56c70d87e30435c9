//! Where every panel goes: one pure function of the model and the frame's
//! area. The view draws into these rectangles and the mouse is hit-tested
//! against the same ones, so a click lands on what the student sees.
//!
//! The lesson pane gets [`LESSON_LINES`] lines of text before the parameter
//! and readout panels grow to their full height; on a shorter terminal they
//! shrink, down to [`COMPACT_ROWS`] (two lines each: the selected parameter
//! and its neighbour; ζ with the regime, and ωn). Zoomed, one panel has the
//! whole body (the parameters share it with the readouts, side by side).

use ratatui::layout::{Constraint, Layout, Position, Rect};

use crate::app::{Focus, Model};

/// Lines of lesson text the layout keeps before it lets the bottom panels grow.
pub const LESSON_LINES: u16 = 16;

/// The least height of the parameter and readout panels, borders included.
pub const COMPACT_ROWS: u16 = 4;

/// The rectangles of one frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Panes {
    pub header: Rect,
    pub footer: Rect,
    /// Between the header and the footer; the overlays are centred in it.
    pub body: Rect,
    /// Each panel, or `None` while another one is zoomed.
    pub lesson: Option<Rect>,
    pub params: Option<Rect>,
    pub plot: Option<Rect>,
    pub readouts: Option<Rect>,
}

impl Panes {
    /// The panel a click at `at` focuses, if any (the readouts focus nothing).
    pub fn panel_at(&self, at: Position) -> Option<Focus> {
        [
            (self.lesson, Focus::Lesson),
            (self.params, Focus::Params),
            (self.plot, Focus::Plot),
        ]
        .into_iter()
        .find(|(rect, _)| rect.is_some_and(|r| r.contains(at)))
        .map(|(_, focus)| focus)
    }
}

/// Rows of the parameter and readout panels, borders included: one per
/// parameter or per readout (five, and one per design goal), whichever is
/// more, 7 to 9; fewer, down to [`COMPACT_ROWS`], when the lesson pane would
/// otherwise have less than [`LESSON_LINES`] lines in a body this high.
fn bottom_rows(model: &Model, body_height: u16) -> u16 {
    let readouts = 5 + model.setting().goals().len();
    let full = (model.parameters().len().max(readouts) as u16 + 2).clamp(7, 9);
    body_height
        .saturating_sub(LESSON_LINES + 2)
        .clamp(COMPACT_ROWS, full)
}

/// The two halves of `area`, side by side.
fn halves(area: Rect) -> [Rect; 2] {
    Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(area)
}

/// The panels of `model`'s frame in `area`.
pub fn panes(model: &Model, area: Rect) -> Panes {
    let [header, body, footer] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(0),
        Constraint::Length(1),
    ])
    .areas(area);
    let mut panes = Panes {
        header,
        footer,
        body,
        lesson: None,
        params: None,
        plot: None,
        readouts: None,
    };
    match model.zoomed_pane() {
        Some(Focus::Lesson) => panes.lesson = Some(body),
        Some(Focus::Plot) => panes.plot = Some(body),
        Some(Focus::Params) => {
            let [params, readouts] = halves(body);
            (panes.params, panes.readouts) = (Some(params), Some(readouts));
        }
        None => {
            let [left, right] = halves(body);
            let split = Layout::vertical([
                Constraint::Min(0),
                Constraint::Length(bottom_rows(model, body.height)),
            ]);
            let [lesson, params] = split.areas(left);
            let [plot, readouts] = split.areas(right);
            panes.lesson = Some(lesson);
            panes.params = Some(params);
            panes.plot = Some(plot);
            panes.readouts = Some(readouts);
        }
    }
    panes
}
