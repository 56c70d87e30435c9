//! The browser's input as zeta's events ([`zeta_core::keymap::event`]):
//! keys are heard on the whole window, so they work as soon as the page
//! opens, with no click to focus first; clicks and the wheel on the grid
//! are mapped to its cells; a paste goes to the editor whole; a resize or
//! a new URL fragment redraws.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use web_sys::{ClipboardEvent, KeyboardEvent, MouseEvent as DomMouse, WheelEvent, Window};

use zeta_core::keymap::event::{
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};

use super::{GRID, Page};

/// Attaches the page's listeners; they live as long as the page.
pub fn listen(window: &Window, page: &Rc<RefCell<Page>>) {
    on(window, "keydown", page, |page, event: KeyboardEvent| {
        let Some(key) = key(&event) else {
            return;
        };
        if page.handle(&Event::Key(key)) {
            // Tab, Space, arrows and / are the workbook's, not the page's.
            event.prevent_default();
        }
    });
    on(window, "paste", page, |page, event: ClipboardEvent| {
        let text = event
            .clipboard_data()
            .and_then(|data| data.get_data("text").ok());
        if let Some(text) = text.filter(|t| !t.is_empty()) {
            if page.handle(&Event::Paste(text)) {
                event.prevent_default();
            }
        }
    });
    on(window, "resize", page, |page, _: web_sys::Event| {
        page.handle(&Event::Resize(0, 0));
    });
    on(window, "hashchange", page, |page, _: web_sys::Event| {
        if let Some((lesson, step)) = super::storage::fragment(&page.window) {
            if (lesson.clone(), step) != page.place {
                // The address now says this place: a later move saves over it.
                page.place = (lesson.clone(), step);
                let effects = super::open_at(&mut page.model, &lesson, step);
                page.perform(effects);
                page.draw();
            }
        }
    });
    if let Some(grid) = window.document().and_then(|d| d.get_element_by_id(GRID)) {
        on(&grid, "mousedown", page, |page, event: DomMouse| {
            let kind = match event.button() {
                0 => MouseEventKind::Down(MouseButton::Left),
                1 => MouseEventKind::Down(MouseButton::Middle),
                _ => MouseEventKind::Down(MouseButton::Right),
            };
            if let Some(mouse) = mouse(page, &event, kind) {
                page.handle(&Event::Mouse(mouse));
            }
        });
        on(&grid, "wheel", page, |page, event: WheelEvent| {
            let kind = match event.delta_y() < 0.0 {
                true => MouseEventKind::ScrollUp,
                false => MouseEventKind::ScrollDown,
            };
            if let Some(mouse) = mouse(page, &event, kind) {
                if page.handle(&Event::Mouse(mouse)) {
                    event.prevent_default();
                }
            }
        });
    }
}

/// Calls `handle` with the page for every `name` event on `target`.
fn on<E: JsCast + 'static>(
    target: &web_sys::EventTarget,
    name: &str,
    page: &Rc<RefCell<Page>>,
    mut handle: impl FnMut(&mut Page, E) + 'static,
) {
    let page = Rc::clone(page);
    let callback = Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
        if let (Ok(event), Ok(mut page)) = (event.dyn_into::<E>(), page.try_borrow_mut()) {
            handle(&mut page, event);
        }
    });
    let _ = target.add_event_listener_with_callback(name, callback.as_ref().unchecked_ref());
    callback.forget();
}

/// A key press as zeta's key; keys held with the platform's command key
/// (the browser's own shortcuts) and keys zeta has no name for give `None`.
pub fn key(event: &KeyboardEvent) -> Option<KeyEvent> {
    if event.meta_key() {
        return None;
    }
    let mut modifiers = KeyModifiers::NONE;
    for (held, modifier) in [
        (event.shift_key(), KeyModifiers::SHIFT),
        (event.ctrl_key(), KeyModifiers::CONTROL),
        (event.alt_key(), KeyModifiers::ALT),
    ] {
        if held {
            modifiers = modifiers | modifier;
        }
    }
    Some(KeyEvent::new(
        code(&event.key(), event.shift_key())?,
        modifiers,
    ))
}

/// The code of a `KeyboardEvent.key` value.
fn code(key: &str, shift: bool) -> Option<KeyCode> {
    let mut chars = key.chars();
    if let (Some(c), None) = (chars.next(), chars.next()) {
        return Some(KeyCode::Char(c));
    }
    Some(match key {
        "Enter" => KeyCode::Enter,
        "Escape" => KeyCode::Esc,
        "Tab" if shift => KeyCode::BackTab,
        "Tab" => KeyCode::Tab,
        "ArrowUp" => KeyCode::Up,
        "ArrowDown" => KeyCode::Down,
        "ArrowLeft" => KeyCode::Left,
        "ArrowRight" => KeyCode::Right,
        "Home" => KeyCode::Home,
        "End" => KeyCode::End,
        "Backspace" => KeyCode::Backspace,
        "Delete" => KeyCode::Delete,
        "PageUp" => KeyCode::PageUp,
        "PageDown" => KeyCode::PageDown,
        f if f.starts_with('F') => KeyCode::F(f[1..].parse().ok()?),
        _ => return None,
    })
}

/// The mouse `event` at its cell of the grid: the cell's size is the first
/// row's and its first cell's, as the DOM backend laid them out.
fn mouse(page: &Page, event: &DomMouse, kind: MouseEventKind) -> Option<MouseEvent> {
    let grid = page
        .document
        .get_element_by_id(&format!("{GRID}_ratzilla_grid"))?;
    let row = grid.query_selector("pre").ok()??.get_bounding_client_rect();
    let cell = grid
        .query_selector("span")
        .ok()??
        .get_bounding_client_rect();
    if cell.width() <= 0.0 || row.height() <= 0.0 {
        return None;
    }
    let origin = grid.get_bounding_client_rect();
    let column = ((f64::from(event.client_x()) - origin.left()) / cell.width()).floor();
    let row = ((f64::from(event.client_y()) - origin.top()) / row.height()).floor();
    if column < 0.0 || row < 0.0 {
        return None;
    }
    Some(MouseEvent {
        kind,
        column: column as u16,
        row: row as u16,
        modifiers: KeyModifiers::NONE,
    })
}
