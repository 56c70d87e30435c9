//! The view: [`view`] draws one frame of the workbook from the [`Model`]; it
//! never changes the model. One module per panel; styles in [`theme`].
//!
//! ```text
//! header   zeta · 7 Underdamped motion …                 step 2 of 7 ■■□□□□□
//! ┌ Lesson ──────────────────┐┌ x(t) ────────────────────┐
//! │ prose, live formulas,    ││ the plot                 │
//! │ checks, exercise         ││                          │
//! └──────────────────────────┘└ g: [x(t)] overlay … ─────┘
//! ┌ Parameters ──────────────┐┌ Readouts ────────────────┐
//! │ ▸ m   0.1            kg  ││ ζ = 0.125  underdamped   │
//! └──────────────────────────┘└──────────────────────────┘
//! footer   n/p step · Tab focus · g plot · ? help · q quit
//! ```

pub mod ascii;
mod chrome;
pub mod giveaways;
pub mod hit;
mod lab_readouts;
pub mod layout;
mod lesson_pane;
pub mod masking;
mod overlay;
mod panel;
mod params_panel;
pub mod plot;
pub mod plot_pane;
mod readouts;
pub mod render;
pub mod theme;
pub mod wrap;

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::{Position, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};

use crate::app::model::Mode;
use crate::app::{Focus, Model};

use masking::FrameMask;
use theme::{Role, Theme};

/// The smallest frame the workbook draws; below it, a message says so.
pub const MIN_WIDTH: u16 = 60;
pub const MIN_HEIGHT: u16 = 18;

/// What the view measured while drawing, for the next update.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ViewInfo {
    /// How far the lesson pane (or the help, when it is open) can scroll.
    pub scroll_limit: usize,
    /// The footer said what a `?` stands for (see [`Model::mask_explained`]).
    pub explained_mask: bool,
}

/// Draws the whole frame.
pub fn view(model: &Model, theme: &Theme, frame: &mut Frame) -> ViewInfo {
    let area = frame.area();
    let (info, cursor) = draw(model, theme, area, frame.buffer_mut());
    if let Some(cursor) = cursor {
        frame.set_cursor_position(cursor);
    }
    info
}

/// Draws the frame into `buf`; returns what was measured and where the text
/// cursor belongs, if a value is being typed.
pub fn draw(
    model: &Model,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) -> (ViewInfo, Option<Position>) {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(theme, area, buf);
        return (ViewInfo::default(), None);
    }
    let panes = layout::panes(model, area);
    // One mask for the frame; the plot and the readouts are drawn before the
    // lesson pane, which says what they hid for another step.
    let mask = FrameMask::new(model);
    chrome::header(model, theme, panes.header, buf);
    if let Some(plot) = panes.plot {
        plot_pane::render(model, theme, &mask, plot, buf);
    }
    if let Some(readouts) = panes.readouts {
        readouts::render(model, theme, &mask, readouts, buf);
    }
    // A hidden lesson pane keeps its last measure, so zooming keeps the place.
    let mut info = panes.lesson.map_or(
        ViewInfo {
            scroll_limit: model.scroll_limit,
            explained_mask: false,
        },
        |lesson| draw_lesson_pane(model, theme, &mask, lesson, buf),
    );
    let cursor = panes
        .params
        .and_then(|params| params_panel::render(model, theme, params, buf));
    info.explained_mask = chrome::footer(model, theme, &mask, panes.footer, buf);
    let body = panes.body;
    match model.mode {
        Mode::Help => info.scroll_limit = overlay::help(model.help_scroll, theme, body, buf),
        Mode::LessonList { selected } => overlay::lesson_list(model, selected, theme, body, buf),
        _ => {}
    }
    if theme.ascii {
        ascii::downgrade(buf);
    }
    (info, cursor)
}

fn draw_lesson_pane(
    model: &Model,
    theme: &Theme,
    mask: &FrameMask<'_>,
    area: Rect,
    buf: &mut Buffer,
) -> ViewInfo {
    let focused = model.focus == Focus::Lesson && model.mode == Mode::Browse;
    let block = panel::block(theme, "Lesson", focused);
    let inner = block.inner(area);
    let pane = lesson_pane::lines(model, theme, inner.width as usize, mask);
    let lines = pane.lines;
    let scroll_limit = lines.len().saturating_sub(inner.height as usize);
    let scroll = if model.follow_end {
        scroll_limit
    } else {
        model.scroll.min(scroll_limit)
    };
    // The exercise's question below the last line shown: the bottom line
    // says so, since the first screen of most steps ends above it.
    let below = pane
        .exercise
        .is_some_and(|line| line >= scroll + inner.height as usize);
    let more = if below {
        Some(" ↓ Exercise below · a to answer ")
    } else {
        (scroll < scroll_limit).then_some(" ↓ more ")
    };
    let block = match more {
        Some(more) => block.title_bottom(Line::styled(
            theme.text(more).into_owned(),
            theme.style(Role::Muted),
        )),
        None => block,
    };
    block.render(area, buf);
    Paragraph::new(lines)
        .scroll((scroll.min(u16::MAX as usize) as u16, 0))
        .render(inner, buf);
    ViewInfo {
        scroll_limit,
        explained_mask: false,
    }
}

fn too_small(theme: &Theme, area: Rect, buf: &mut Buffer) {
    let message = format!(
        "zeta needs a terminal of at least {MIN_WIDTH}×{MIN_HEIGHT}; this one is {}×{}",
        area.width, area.height
    );
    Paragraph::new(theme.text(&message).into_owned())
        .style(theme.style(Role::Text))
        .wrap(Wrap { trim: true })
        .render(area, buf);
    if theme.ascii {
        ascii::downgrade(buf);
    }
}
