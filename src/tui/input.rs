//! crossterm's events as zeta's own ([`keymap::event`]): the one place the
//! terminal's key and mouse types are converted. Key releases (Windows
//! sends them) and events the workbook has no use for give `None`.

use ratatui::crossterm::event as term;

use crate::keymap::event::{
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};

/// `event` as zeta's event, if the workbook takes it.
pub fn from_terminal(event: &term::Event) -> Option<Event> {
    match event {
        term::Event::Key(key) if key.kind != term::KeyEventKind::Release => Some(Event::Key(
            KeyEvent::new(code(key.code)?, modifiers(key.modifiers)),
        )),
        term::Event::Mouse(mouse) => Some(Event::Mouse(MouseEvent {
            kind: mouse_kind(mouse.kind)?,
            column: mouse.column,
            row: mouse.row,
            modifiers: modifiers(mouse.modifiers),
        })),
        term::Event::Paste(text) => Some(Event::Paste(text.clone())),
        term::Event::Resize(columns, rows) => Some(Event::Resize(*columns, *rows)),
        _ => None,
    }
}

fn code(code: term::KeyCode) -> Option<KeyCode> {
    Some(match code {
        term::KeyCode::Char(c) => KeyCode::Char(c),
        term::KeyCode::Enter => KeyCode::Enter,
        term::KeyCode::Esc => KeyCode::Esc,
        term::KeyCode::Tab => KeyCode::Tab,
        term::KeyCode::BackTab => KeyCode::BackTab,
        term::KeyCode::Up => KeyCode::Up,
        term::KeyCode::Down => KeyCode::Down,
        term::KeyCode::Left => KeyCode::Left,
        term::KeyCode::Right => KeyCode::Right,
        term::KeyCode::Home => KeyCode::Home,
        term::KeyCode::End => KeyCode::End,
        term::KeyCode::Backspace => KeyCode::Backspace,
        term::KeyCode::Delete => KeyCode::Delete,
        term::KeyCode::PageUp => KeyCode::PageUp,
        term::KeyCode::PageDown => KeyCode::PageDown,
        term::KeyCode::F(n) => KeyCode::F(n),
        _ => return None,
    })
}

fn modifiers(held: term::KeyModifiers) -> KeyModifiers {
    [
        (term::KeyModifiers::SHIFT, KeyModifiers::SHIFT),
        (term::KeyModifiers::CONTROL, KeyModifiers::CONTROL),
        (term::KeyModifiers::ALT, KeyModifiers::ALT),
    ]
    .into_iter()
    .filter(|(theirs, _)| held.contains(*theirs))
    .fold(KeyModifiers::NONE, |all, (_, ours)| all | ours)
}

fn mouse_kind(kind: term::MouseEventKind) -> Option<MouseEventKind> {
    let button = |button| match button {
        term::MouseButton::Left => MouseButton::Left,
        term::MouseButton::Right => MouseButton::Right,
        term::MouseButton::Middle => MouseButton::Middle,
    };
    Some(match kind {
        term::MouseEventKind::Down(b) => MouseEventKind::Down(button(b)),
        term::MouseEventKind::Up(b) => MouseEventKind::Up(button(b)),
        term::MouseEventKind::ScrollUp => MouseEventKind::ScrollUp,
        term::MouseEventKind::ScrollDown => MouseEventKind::ScrollDown,
        term::MouseEventKind::Moved | term::MouseEventKind::Drag(_) => MouseEventKind::Moved,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presses_convert_and_releases_are_dropped() {
        let press = term::KeyEvent::new(
            term::KeyCode::Char('c'),
            term::KeyModifiers::CONTROL | term::KeyModifiers::SHIFT,
        );
        assert_eq!(
            from_terminal(&term::Event::Key(press)),
            Some(Event::Key(KeyEvent::new(
                KeyCode::Char('c'),
                KeyModifiers::CONTROL | KeyModifiers::SHIFT
            )))
        );
        let mut release = press;
        release.kind = term::KeyEventKind::Release;
        assert_eq!(from_terminal(&term::Event::Key(release)), None);
        assert_eq!(from_terminal(&term::Event::FocusGained), None);
    }

    #[test]
    fn the_wheel_and_a_click_keep_their_cell() {
        let wheel = term::MouseEvent {
            kind: term::MouseEventKind::ScrollDown,
            column: 3,
            row: 7,
            modifiers: term::KeyModifiers::NONE,
        };
        let Some(Event::Mouse(mouse)) = from_terminal(&term::Event::Mouse(wheel)) else {
            panic!("a mouse event");
        };
        assert_eq!(
            (mouse.kind, mouse.column, mouse.row),
            (MouseEventKind::ScrollDown, 3, 7)
        );
    }
}
