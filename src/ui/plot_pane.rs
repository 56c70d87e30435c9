//! The plot pane: its border, the list of plots with the current one
//! marked, and the plot itself.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::app::model::Mode;
use crate::app::{Focus, Model};

use super::panel;
use super::plot::{self, PlotView};
use super::theme::{Role, Theme};

pub fn render(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let focused = model.focus == Focus::Plot && model.mode == Mode::Browse;
    let block =
        panel::block(theme, plot::title(model.plot), focused).title_bottom(tabs(model, theme));
    let inner = block.inner(area);
    block.render(area, buf);
    let view = PlotView {
        kind: model.plot,
        setting: model.setting(),
        options: model.step().time_plot(model.setting()),
        model: model.lesson().inputs.kind(),
        time: model.animation_time(),
        theme,
        focused,
    };
    (&view).render(inner, buf);
}

/// ` g: [x(t)] overlay phase roots energy `: the current plot in brackets.
fn tabs(model: &Model, theme: &Theme) -> Line<'static> {
    let mut spans = vec![Span::styled(" g:", theme.style(Role::Key))];
    for kind in model.plots() {
        let name = theme.text(plot::title(kind)).into_owned();
        if kind == model.plot {
            spans.push(Span::styled(format!(" [{name}]"), theme.style(Role::Title)));
        } else {
            spans.push(Span::styled(format!(" {name}"), theme.style(Role::Muted)));
        }
    }
    spans.push(Span::raw(" "));
    Line::from(spans)
}
