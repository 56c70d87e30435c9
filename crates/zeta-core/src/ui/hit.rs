//! What is under the pointer: a position in the frame to the thing drawn
//! there, from the same layout the view draws with ([`super::layout`]).

use ratatui::layout::{Position, Rect};

use crate::app::{Focus, Mode, Model};

use super::plot_pane::{self, Tab};
use super::theme::Theme;
use super::{MIN_HEIGHT, MIN_WIDTH, chrome, layout, overlay, params_panel};

/// Something a click or the wheel can act on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// The header's marker of step N (0-based).
    Step(usize),
    /// A piece of the plot's tab strip.
    Tab(Tab),
    /// The row of parameter N.
    Param(usize),
    /// Lesson N in the open lesson list.
    Lesson(usize),
    /// Anywhere else in a panel.
    Panel(Focus),
}

/// What is at `at` in `model`'s frame of `area`, if anything; nothing
/// while the help is open or a value is being typed.
pub fn target(model: &Model, theme: &Theme, area: Rect, at: Position) -> Option<Target> {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT || !area.contains(at) {
        return None;
    }
    let panes = layout::panes(model, area);
    match model.mode {
        Mode::LessonList { selected } => {
            overlay::lesson_at(model, selected, theme, panes.body, at).map(Target::Lesson)
        }
        Mode::Browse => {
            if panes.header.contains(at) {
                return chrome::step_at(model, theme, panes.header, at.x).map(Target::Step);
            }
            if let Some(plot) = panes.plot.filter(|p| at.y == p.bottom() - 1) {
                let tab = plot_pane::tab_at(model, theme, plot, at.x);
                if let Some(tab) = tab {
                    return Some(Target::Tab(tab));
                }
            }
            if let Some(params) = panes.params.filter(|p| p.contains(at)) {
                let row = params_panel::row_at(model, params, at.y);
                if let Some(row) = row {
                    return Some(Target::Param(row));
                }
            }
            panes.panel_at(at).map(Target::Panel)
        }
        Mode::Help | Mode::Editing(_) => None,
    }
}
