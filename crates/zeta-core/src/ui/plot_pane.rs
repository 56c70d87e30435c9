//! The plot pane: its border, the strip of plots with the current one
//! marked, and the plot itself.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::app::model::Mode;
use crate::app::{Focus, Model};
use crate::lesson::PlotKind;

use super::masking::FrameMask;
use super::panel;
use super::plot::{self, PlotView};
use super::theme::{Role, Theme};
use super::wrap::width;

pub fn render(model: &Model, theme: &Theme, mask: &FrameMask<'_>, area: Rect, buf: &mut Buffer) {
    let focused = model.focus == Focus::Plot && model.mode == Mode::Browse;
    let block = panel::block(
        theme,
        &plot::title(model.plot, model.lesson().inputs.kind()),
        focused,
    )
    .title_bottom(tabs(model, theme, strip_room(area)));
    let inner = block.inner(area);
    block.render(area, buf);
    let view = PlotView {
        kind: model.plot,
        setting: model.setting(),
        options: model.view().time_plot,
        model: model.lesson().inputs.kind(),
        time: model.animation_time(),
        theme,
        focused,
        mask: Some(mask),
        record: model.record_plot(),
    };
    (&view).render(inner, buf);
}

/// What a piece of the tab strip does when it is clicked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tab {
    /// Show this plot.
    Show(PlotKind),
    /// Show the next (`1`) or previous (`-1`) plot.
    Cycle(isize),
}

/// One piece of the tab strip: its text, its style, what a click does.
pub type Piece = (String, Role, Option<Tab>);

/// The strip in `room` columns: ` g: [x(t)] overlay phase roots energy `
/// when every name fits, else the current plot between arrows with its
/// place, ` g: ‹ x(t) › 3/7 ` (ASCII: `<` `>`), so no name is ever cut.
pub fn tab_strip(model: &Model, theme: &Theme, room: usize) -> Vec<Piece> {
    let plots = model.plots();
    let name = |kind: PlotKind| {
        theme
            .text(&plot::title(kind, model.lesson().inputs.kind()))
            .into_owned()
    };
    let mut all: Vec<Piece> = vec![(" g:".into(), Role::Key, None)];
    for &kind in &plots {
        all.push((" ".into(), Role::Muted, None));
        if kind == model.plot {
            all.push((
                format!("[{}]", name(kind)),
                Role::Title,
                Some(Tab::Show(kind)),
            ));
        } else {
            all.push((name(kind), Role::Muted, Some(Tab::Show(kind))));
        }
    }
    all.push((" ".into(), Role::Muted, None));
    if all.iter().map(|(text, ..)| width(text)).sum::<usize>() <= room {
        return all;
    }
    let (left, right) = if theme.ascii {
        ("<", ">")
    } else {
        ("‹", "›")
    };
    let place = plots.iter().position(|&p| p == model.plot).unwrap_or(0) + 1;
    vec![
        (" g: ".into(), Role::Key, None),
        (left.into(), Role::Key, Some(Tab::Cycle(-1))),
        (format!(" {} ", name(model.plot)), Role::Title, None),
        (right.into(), Role::Key, Some(Tab::Cycle(1))),
        (format!(" {place}/{} ", plots.len()), Role::Muted, None),
    ]
}

/// The tab strip as a line of the bottom border.
fn tabs(model: &Model, theme: &Theme, room: usize) -> Line<'static> {
    let spans: Vec<Span<'static>> = tab_strip(model, theme, room)
        .into_iter()
        .map(|(text, role, _)| Span::styled(text, theme.style(role)))
        .collect();
    Line::from(spans)
}

/// What the tab strip of the plot pane in `area` does at column `x`.
pub fn tab_at(model: &Model, theme: &Theme, area: Rect, x: u16) -> Option<Tab> {
    let mut left = area.x + 1;
    for (text, _, tab) in tab_strip(model, theme, strip_room(area)) {
        let right = left + width(&text) as u16;
        if (left..right).contains(&x) {
            return tab;
        }
        left = right;
    }
    None
}

/// The columns of the bottom border between its corners.
fn strip_room(area: Rect) -> usize {
    area.width.saturating_sub(2) as usize
}
