//! The mouse: a click or the wheel, on what [`crate::ui::hit`] finds under
//! the pointer in the frame last drawn, to an [`Action`]. Everything it
//! does has a key too.

use std::time::Duration;

use super::event::{Event, MouseButton, MouseEvent, MouseEventKind};
use ratatui::layout::{Position, Rect};

use crate::app::{Action, Focus, Mode, Model};
use crate::ui::hit::{Target, target};
use crate::ui::plot_pane::Tab;
use crate::ui::theme::Theme;

/// Two presses of the left button on one cell within this time are a double click.
pub const DOUBLE_CLICK: Duration = Duration::from_millis(400);

/// Lines the wheel scrolls the lesson or the help by.
const WHEEL_LINES: isize = 3;

/// The pointer: the frame it points into and its last press, which tells
/// a double click from two clicks. Time is the front end's: each event
/// comes with `now`, the time since any fixed instant (the terminal counts
/// from its start, the page from its load), so no clock is read here.
#[derive(Debug, Clone)]
pub struct Pointer {
    /// The area of the frame last drawn (the event loop sets it).
    pub frame: Rect,
    theme: Theme,
    last_press: Option<(Position, Duration)>,
}

impl Pointer {
    /// A pointer into frames drawn with `theme` (its symbols set the widths).
    pub fn new(theme: Theme) -> Pointer {
        Pointer {
            frame: Rect::default(),
            theme,
            last_press: None,
        }
    }

    /// The action for any terminal event at time `now`: mouse events here,
    /// keys and pasted text by [`super::action_for_event`].
    pub fn action(&mut self, model: &Model, event: &Event, now: Duration) -> Option<Action> {
        match event {
            Event::Mouse(mouse) => self.mouse(model, mouse, now),
            other => super::action_for_event(model, other),
        }
    }

    fn mouse(&mut self, model: &Model, event: &MouseEvent, now: Duration) -> Option<Action> {
        let at = Position::new(event.column, event.row);
        let under = target(model, &self.theme, self.frame, at);
        match event.kind {
            MouseEventKind::Down(MouseButton::Left) => {
                let double = self.press(at, now);
                click(model, under?, double)
            }
            MouseEventKind::ScrollUp => wheel(model, under, -1),
            MouseEventKind::ScrollDown => wheel(model, under, 1),
            _ => None,
        }
    }

    /// Records a press at `at`; whether it is the second of a double click.
    fn press(&mut self, at: Position, now: Duration) -> bool {
        let double = self
            .last_press
            .is_some_and(|(last, then)| last == at && now.saturating_sub(then) <= DOUBLE_CLICK);
        self.last_press = if double { None } else { Some((at, now)) };
        double
    }
}

/// A click on `target`: a step marker goes there, a tab shows its plot, a
/// parameter is selected (a double click edits it), a lesson in the list
/// opens, anywhere else in a panel focuses it.
fn click(model: &Model, target: Target, double: bool) -> Option<Action> {
    let action = match target {
        Target::Lesson(index) => Action::OpenLesson(index),
        Target::Step(step) => Action::GoToStep(step),
        Target::Tab(Tab::Show(kind)) => Action::ShowPlot(kind),
        Target::Tab(Tab::Cycle(by)) => Action::CyclePlot(by),
        Target::Param(index)
            if double && model.focus == Focus::Params && model.selected == index =>
        {
            Action::EditParam
        }
        Target::Param(index) => Action::PickParam(index),
        Target::Panel(focus) => Action::FocusOn(focus),
    };
    Some(action)
}

/// The wheel (`by` = -1 up, 1 down): it scrolls the help, moves in the
/// lesson list, scrolls the lesson or moves through the parameters under
/// the pointer.
fn wheel(model: &Model, under: Option<Target>, by: isize) -> Option<Action> {
    match (&model.mode, under) {
        (Mode::Help, _) => Some(Action::Scroll(by * WHEEL_LINES)),
        (Mode::LessonList { .. }, _) => Some(Action::ListMove(by)),
        (Mode::Browse, Some(Target::Panel(Focus::Lesson))) => {
            Some(Action::Scroll(by * WHEEL_LINES))
        }
        (Mode::Browse, Some(Target::Param(_) | Target::Panel(Focus::Params))) => {
            Some(Action::SelectParam(by))
        }
        _ => None,
    }
}
