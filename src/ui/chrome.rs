//! The header (lesson, step k of n, progress) and the footer (the keys that
//! work now, from the keymap, and any notice).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use crate::app::Model;
use crate::keymap;

use super::theme::{Role, Theme};
use super::wrap::{truncate, width};

/// The columns the title keeps before the step gauge is shortened (or
/// all of it, when shorter).
const TITLE_ROOM: usize = 24;

/// `zeta · 7 Underdamped motion …      step 2 of 7 ■■□□□□□`. When the gauge
/// would leave the title less than [`TITLE_ROOM`] columns (a lesson of
/// many steps), it shortens to `step 2/100`; the title takes the rest.
pub fn header(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let columns = area.width as usize;
    let left = theme
        .text(&format!(
            "zeta{}{} {}",
            theme.separator(),
            model.lesson_index() + 1,
            model.lesson().title
        ))
        .into_owned();
    let wanted = width(&left).min(TITLE_ROOM);
    let gauges = gauges(model, theme);
    let right = gauges
        .iter()
        .find(|gauge| width(gauge) + 1 + wanted <= columns)
        .or(gauges.last())
        .cloned()
        .unwrap_or_default();
    let line = if width(&right) + 1 > columns {
        Line::styled(
            truncate(&left, columns, theme.ascii),
            theme.style(Role::Title),
        )
    } else {
        let left = truncate(&left, columns - width(&right) - 1, theme.ascii);
        let gap = columns - width(&left) - width(&right);
        Line::from(vec![
            Span::styled(left, theme.style(Role::Title)),
            Span::raw(" ".repeat(gap)),
            Span::styled(right, theme.style(Role::Muted)),
        ])
    };
    Paragraph::new(line).render(area, buf);
}

/// The step gauges, longest first: `step 2 of 7 ■■□□□□□`, `step 2/7`,
/// each with ` ✓` when the step's exercise is solved.
fn gauges(model: &Model, theme: &Theme) -> [String; 2] {
    let steps = model.lesson().steps.len();
    let (done, todo) = if theme.ascii {
        ("#", ".")
    } else {
        ("■", "□")
    };
    let step = model.step_index() + 1;
    let bar = format!("{}{}", done.repeat(step), todo.repeat(steps - step));
    let solved = if model.is_solved() { " ✓" } else { "" };
    [
        format!("step {step} of {steps} {bar}{solved}"),
        format!("step {step}/{steps}{solved}"),
    ]
    .map(|gauge| theme.text(&gauge).into_owned())
}

/// The notice, if any, then `n/p step · Tab focus · … · q quit`: the hints
/// that fit, the least important left out first.
pub fn footer(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let columns = area.width as usize;
    let sep = theme.separator();
    let mut spans = Vec::new();
    let mut room = columns;
    if let Some(notice) = &model.notice {
        let notice = truncate(&theme.text(notice), columns, theme.ascii);
        room = room.saturating_sub(width(&notice) + width(sep));
        spans.push(Span::styled(notice, theme.style(Role::Value)));
        spans.push(Span::styled(sep, theme.style(Role::Muted)));
    }
    let hints: Vec<(String, &str, usize)> = keymap::footer(model)
        .iter()
        .map(|h| (theme.text(h.keys).into_owned(), h.what, h.priority))
        .collect();
    let cost = |(keys, what, _): &(String, &str, usize)| width(keys) + 1 + width(what);
    let mut kept: Vec<bool> = vec![true; hints.len()];
    let total = |kept: &[bool]| -> usize {
        let shown: Vec<usize> = hints
            .iter()
            .zip(kept)
            .filter(|(_, k)| **k)
            .map(|(h, _)| cost(h))
            .collect();
        shown.iter().sum::<usize>() + width(sep) * shown.len().saturating_sub(1)
    };
    let mut by_priority: Vec<usize> = (0..hints.len()).collect();
    by_priority.sort_by_key(|&i| std::cmp::Reverse(hints[i].2));
    for i in by_priority {
        if total(&kept) <= room {
            break;
        }
        kept[i] = false;
    }
    let mut first = true;
    for (hint, _) in hints.iter().zip(&kept).filter(|(_, k)| **k) {
        if !first {
            spans.push(Span::styled(sep, theme.style(Role::Muted)));
        }
        first = false;
        spans.push(Span::styled(hint.0.clone(), theme.style(Role::Key)));
        spans.push(Span::styled(
            format!(" {}", hint.1),
            theme.style(Role::Muted),
        ));
    }
    Paragraph::new(Line::from(spans)).render(area, buf);
}

#[cfg(test)]
mod tests {
    use crate::app::Model;
    use crate::lesson::{Source, loader};
    use crate::ui::render;
    use crate::ui::theme::Theme;

    /// A lesson of `steps` steps (the good fixture's step, repeated).
    fn model_of(steps: usize) -> Model {
        let text = include_str!("../../tests/fixtures/lessons/good/a-first.toml");
        let at = text.find("[[steps]]").expect("a step");
        let source = Source {
            name: "many.toml".into(),
            text: text[..at].to_string() + &text[at..].repeat(steps),
        };
        let lessons = loader::load_checked(&[source], crate::lesson::validate::Depth::AtStart)
            .unwrap_or_else(|problems| panic!("{problems:?}"));
        Model::new(lessons).expect("a lesson")
    }

    fn header_at(model: &Model, theme: &Theme, columns: u16) -> String {
        let (buf, _) = render::frame(model, theme, columns, 24);
        let text = render::text(&buf);
        text.lines().next().unwrap_or_default().to_string()
    }

    #[test]
    fn many_steps_shorten_the_gauge_and_keep_the_title() {
        let mut model = model_of(100);
        model.open(0, 1);
        let colour = Theme::new(true, false);
        for columns in [60u16, 80, 100, 120, 130] {
            let header = header_at(&model, &colour, columns);
            assert!(
                header.starts_with("zeta · 1 Listed first"),
                "{columns}: {header:?}"
            );
            assert!(header.ends_with(" step 2/100"), "{columns}: {header:?}");
            assert_eq!(header.chars().count(), usize::from(columns), "{header:?}");
        }
        let wide = header_at(&model, &colour, 200);
        assert!(wide.contains("step 2 of 100 ■■□□"), "{wide:?}");
        model.restore_solved([model.exercise_key()]);
        let solved = header_at(&model, &colour, 100);
        assert!(solved.ends_with(" step 2/100 ✓"), "{solved:?}");
        let ascii = header_at(&model, &Theme::new(false, true), 100);
        assert!(ascii.starts_with("zeta | 1 Listed first"), "{ascii:?}");
        assert!(ascii.ends_with(" step 2/100 ok"), "{ascii:?}");
    }

    #[test]
    fn a_few_steps_keep_the_whole_gauge_at_the_narrowest_width() {
        let mut model = model_of(7);
        model.open(0, 1);
        let header = header_at(&model, &Theme::new(true, false), 60);
        assert!(header.starts_with("zeta · 1 Listed first"), "{header:?}");
        assert!(header.ends_with(" step 2 of 7 ■■□□□□□"), "{header:?}");
    }
}
