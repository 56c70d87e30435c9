//! zeta in a browser tab: the same workbook as the terminal's (the core's
//! Model, update and view), drawn by ratzilla's DOM backend into
//! `#grid`. This file is the page's front end, as `src/tui.rs` is the
//! terminal's: it turns the browser's keys, clicks, wheel and pastes into
//! zeta's events, keeps the progress in localStorage (the JSON of
//! progress.json), downloads exports, follows the window's size and the
//! URL fragment (`#lesson=ID&step=N`), and mirrors every frame as text in
//! `#frame-text` for screen readers and tests.

mod input;
mod storage;

use std::cell::RefCell;
use std::rc::Rc;

use ratzilla::DomBackend;
use ratzilla::ratatui::layout::Rect;
use ratzilla::ratatui::{Terminal, TerminalOptions, Viewport};
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use web_sys::{Document, Window};

use zeta_core::app::{Action, Effect, Export, Model, update};
use zeta_core::keymap::{Pointer, event::Event};
use zeta_core::lesson::{loader, validate::Depth};
use zeta_core::progress::Progress;
use zeta_core::ui::{self, render, theme::Theme};

/// The element the DOM backend fills with the grid.
const GRID: &str = "grid";
/// The element whose text is the frame, one line a row.
const FRAME_TEXT: &str = "frame-text";

/// The page: the workbook and what draws it.
struct Page {
    window: Window,
    document: Document,
    model: Model,
    theme: Theme,
    pointer: Pointer,
    terminal: Terminal<DomBackend>,
    /// The place last written into the URL fragment.
    place: (String, usize),
    /// `performance.now()` of the last animation tick, while one plays.
    last_tick: Option<f64>,
}

fn main() {
    let window = web_sys::window().expect("a page has a window");
    let document = window.document().expect("a page has a document");
    let lessons = match loader::load_checked(&loader::embedded_sources(), Depth::AtStart) {
        Ok(lessons) => lessons,
        Err(problems) => {
            return fail(
                &document,
                &format!("the lessons have problems: {problems:?}"),
            );
        }
    };
    let Some(mut model) = Model::new(lessons) else {
        return fail(&document, "there are no lessons");
    };
    storage::restore(&window, &mut model);
    if let Some((lesson, step)) = storage::fragment(&window) {
        // Saved at the first change (the page's place starts as this one).
        let _ = open_at(&mut model, &lesson, step);
    }
    let theme = Theme::new(true, false);
    let terminal = match terminal() {
        Ok(terminal) => terminal,
        Err(why) => return fail(&document, &why),
    };
    let place = place(&model);
    let page = Rc::new(RefCell::new(Page {
        window: window.clone(),
        document,
        model,
        theme,
        pointer: Pointer::new(theme),
        terminal,
        place,
        last_tick: None,
    }));
    page.borrow_mut().draw();
    // The budget's mark (docs/performance.md): the first frame is drawn.
    if let Some(performance) = window.performance() {
        let _ = performance.mark("zeta-first-frame");
    }
    input::listen(&window, &page);
    animate(&page);
}

impl Page {
    /// Milliseconds since the page loaded (the pointer's clock).
    fn now(&self) -> std::time::Duration {
        let ms = self.window.performance().map_or(0.0, |p| p.now());
        std::time::Duration::from_secs_f64(ms.max(0.0) / 1000.0)
    }

    /// Handles one of zeta's events as the terminal's loop does: map it,
    /// update, perform the effects, draw. Whether it did anything.
    fn handle(&mut self, event: &Event) -> bool {
        if let Event::Resize(..) = event {
            return self.resize();
        }
        let now = self.now();
        let Some(action) = self.pointer.action(&self.model, event, now) else {
            return false;
        };
        // A tab is not closed by a key: quitting means leaving the page.
        let action = match action {
            Action::Quit => Action::Notice(
                "your progress is kept in this browser: close the tab to leave".into(),
            ),
            other => other,
        };
        self.act(action);
        true
    }

    /// Updates with `action`, performs what it asks, and draws.
    fn act(&mut self, action: Action) {
        let effects = update(&mut self.model, action);
        self.perform(effects);
        self.draw();
    }

    fn perform(&mut self, effects: Vec<Effect>) {
        for effect in effects {
            match effect {
                Effect::SaveProgress(progress) => self.save(&progress),
                Effect::Export(export) => {
                    let outcome = download(&self.document, &export);
                    let more = update(
                        &mut self.model,
                        Action::Exported {
                            dir: ".".into(),
                            outcome,
                        },
                    );
                    self.perform(more);
                }
            }
        }
    }

    /// Keeps `progress` in localStorage and the place in the URL fragment,
    /// so that a reload or a shared link opens it.
    fn save(&mut self, progress: &Progress) {
        if let Err(why) = storage::save(&self.window, progress) {
            let notice = format!("your progress could not be saved in this browser ({why})");
            update(&mut self.model, Action::Notice(notice));
        }
        let place = place(&self.model);
        if place != self.place {
            storage::set_fragment(&self.window, &place.0, place.1);
            self.place = place;
        }
    }

    /// Draws a frame, tells the model how far the lesson can scroll, and
    /// mirrors the frame's text in `#frame-text`.
    fn draw(&mut self) {
        let mut info = ui::ViewInfo::default();
        let mut text = String::new();
        let (model, theme) = (&self.model, &self.theme);
        let drawn = self.terminal.draw(|frame| {
            info = ui::view(model, theme, frame);
            text = render::text(frame.buffer_mut());
        });
        let Ok(drawn) = drawn else {
            return;
        };
        self.pointer.frame = drawn.area;
        if info.scroll_limit != self.model.scroll_limit {
            update(&mut self.model, Action::ScrollLimit(info.scroll_limit));
        }
        if let Some(element) = self.document.get_element_by_id(FRAME_TEXT) {
            if element.text_content().as_deref() != Some(text.as_str()) {
                element.set_text_content(Some(&text));
            }
        }
    }

    /// A new grid for the window's size (the DOM backend measures it).
    fn resize(&mut self) -> bool {
        match terminal() {
            Ok(terminal) => {
                self.terminal = terminal;
                self.draw();
                true
            }
            Err(_) => false,
        }
    }

    /// Advances a playing animation by the time since its last frame.
    fn tick(&mut self, now_ms: f64) {
        let playing = self.model.animation.playing && self.model.is_animating();
        if !playing {
            self.last_tick = None;
            return;
        }
        if let Some(last) = self.last_tick {
            let seconds = (now_ms - last) / 1000.0;
            if seconds >= 0.04 {
                self.last_tick = Some(now_ms);
                self.act(Action::Tick(seconds.min(0.25)));
            }
        } else {
            self.last_tick = Some(now_ms);
        }
    }
}

/// A terminal on a fresh DOM grid in `#grid`, exactly as large as the
/// backend measured the element (cells of the page's font).
fn terminal() -> Result<Terminal<DomBackend>, String> {
    use ratzilla::ratatui::backend::Backend;
    let mut backend = DomBackend::new_by_id(GRID).map_err(|e| e.to_string())?;
    let size = backend
        .window_size()
        .map_err(|e| e.to_string())?
        .columns_rows;
    let viewport = Viewport::Fixed(Rect::new(0, 0, size.width, size.height));
    Terminal::with_options(backend, TerminalOptions { viewport }).map_err(|e| e.to_string())
}

/// The lesson id and step (from 1) the model shows.
fn place(model: &Model) -> (String, usize) {
    (model.lesson().id.clone(), model.step_index() + 1)
}

/// Opens lesson `id` at `step` (from 1, clamped by the model); an unknown
/// id is said on the notice line. The effects the opening asks for.
fn open_at(model: &mut Model, id: &str, step: usize) -> Vec<Effect> {
    match model.lessons().iter().position(|l| l.id == id) {
        Some(lesson) => {
            let step = step.saturating_sub(1);
            update(model, Action::OpenAt { lesson, step })
        }
        None => {
            let notice = format!("the link names no lesson '{id}'");
            update(model, Action::Notice(notice))
        }
    }
}

/// Downloads each file of `export` (`stem.svg`, `stem.csv`); the names.
fn download(document: &Document, export: &Export) -> Result<Vec<std::path::PathBuf>, String> {
    let mut names = Vec::new();
    for (extension, text) in &export.files {
        let name = format!("{}.{extension}", export.stem);
        let kind = match *extension {
            "svg" => "image/svg+xml",
            _ => "text/csv",
        };
        storage::download(document, &name, kind, text).map_err(|e| format!("{e:?}"))?;
        names.push(name.into());
    }
    Ok(names)
}

/// Runs every animation frame: ticks a playing animation.
fn animate(page: &Rc<RefCell<Page>>) {
    let frame: Rc<RefCell<Option<Closure<dyn FnMut(f64)>>>> = Rc::new(RefCell::new(None));
    let again = Rc::clone(&frame);
    let page = Rc::clone(page);
    *frame.borrow_mut() = Some(Closure::new(move |now: f64| {
        let mut page = page.borrow_mut();
        page.tick(now);
        if let Some(callback) = again.borrow().as_ref() {
            let _ = page
                .window
                .request_animation_frame(callback.as_ref().unchecked_ref());
        }
    }));
    if let (Some(window), Some(callback)) = (web_sys::window(), frame.borrow().as_ref()) {
        let _ = window.request_animation_frame(callback.as_ref().unchecked_ref());
    }
}

/// Says on the page why the workbook cannot start.
fn fail(document: &Document, why: &str) {
    if let Some(element) = document.get_element_by_id(FRAME_TEXT) {
        element.set_text_content(Some(&format!("zeta cannot start: {why}")));
    }
}
