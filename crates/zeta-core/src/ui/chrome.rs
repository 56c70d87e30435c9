//! The header (lesson, step k of n, progress) and the footer (the keys that
//! work now, from the keymap, and any notice).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use crate::app::Model;
use crate::keymap;

use super::masking::FrameMask;
use super::theme::{Role, Theme};
use super::wrap::{truncate, width};

/// The columns the title keeps before the step gauge is shortened (or
/// all of it, when shorter).
const TITLE_ROOM: usize = 24;

/// `zeta · 7 Underdamped motion (0 < ζ < 1)`; with drawn numbers, whose
/// they are first: `zeta · s123 · 7 …`, `zeta · s123, set 2 · 7 …` for a
/// practice set.
fn title(model: &Model, theme: &Theme) -> String {
    let sep = theme.separator();
    let whose = model.numbers().map(|numbers| {
        let round = numbers.round(&model.lesson().id);
        let set = (round > 0).then(|| format!("set {round}"));
        let student = (!numbers.key.student.is_empty()).then(|| numbers.key.student.clone());
        let parts: Vec<String> = student.into_iter().chain(set).collect();
        format!("{}{sep}", parts.join(", "))
    });
    let whose = whose.filter(|w| w != sep).unwrap_or_default();
    theme
        .text(&format!(
            "zeta{sep}{whose}{} {}",
            model.lesson_index() + 1,
            model.lesson().title
        ))
        .into_owned()
}

/// The header's right part at `columns` of width, and the column in it
/// where the step markers begin: `step 2 of 7 ■■□□□□□ ✓`, or, when that
/// would leave the title less than [`TITLE_ROOM`] columns (a lesson of many
/// steps), `step 2/100 ✓` without markers.
fn progress(model: &Model, theme: &Theme, columns: usize) -> (String, Option<usize>) {
    let steps = model.lesson().steps.len();
    let (done, todo) = if theme.ascii {
        ("#", ".")
    } else {
        ("■", "□")
    };
    let step = model.step_index() + 1;
    let bar = format!("{}{}", done.repeat(step), todo.repeat(steps - step));
    let solved = if model.is_solved() { " ✓" } else { "" };
    let lead = theme.text(&format!("step {step} of {steps} ")).into_owned();
    let full = format!("{lead}{}", theme.text(&format!("{bar}{solved}")));
    let wanted = width(&title(model, theme)).min(TITLE_ROOM);
    if width(&full) + 1 + wanted <= columns {
        (full, Some(width(&lead)))
    } else {
        let short = format!("step {step}/{steps}{solved}");
        (theme.text(&short).into_owned(), None)
    }
}

/// The step (0-based) whose marker is at column `x` of the header in `area`.
pub fn step_at(model: &Model, theme: &Theme, area: Rect, x: u16) -> Option<usize> {
    let (right, Some(bar)) = progress(model, theme, area.width as usize) else {
        return None;
    };
    let right_width = width(&right) as u16;
    let first = area.right() - right_width + bar as u16;
    let steps = model.lesson().steps.len() as u16;
    (first..first + steps)
        .contains(&x)
        .then(|| usize::from(x - first))
}

/// `zeta · 7 Underdamped motion …      step 2 of 7 ■■□□□□□`; with many
/// steps `step 2/100` (see [`progress`]), the title taking the rest.
pub fn header(model: &Model, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let columns = area.width as usize;
    let (right, _) = progress(model, theme, columns);
    let left = title(model, theme);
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

/// What the footer says, once, the first time a frame hides something.
pub const MASK_EXPLAINED: &str = "? marks the answer of an open exercise";

/// The notice, if any, then `n/p step · Tab focus · … · q quit`: the most
/// important hints that fit, whole, in the keymap's order. Without a
/// notice, the first frame that hides something says what a `?` is
/// ([`MASK_EXPLAINED`]); returns whether it did.
pub fn footer(
    model: &Model,
    theme: &Theme,
    mask: &FrameMask<'_>,
    area: Rect,
    buf: &mut Buffer,
) -> bool {
    let columns = area.width as usize;
    let sep = theme.separator();
    let mut spans = Vec::new();
    let mut room = columns;
    let explain = model.notice.is_none() && !model.mask_explained && mask.hid_anything();
    let notice = match &model.notice {
        Some(notice) => Some(notice.as_str()),
        None => explain.then_some(MASK_EXPLAINED),
    };
    if let Some(notice) = notice {
        let notice = truncate(&theme.text(notice), columns, theme.ascii);
        room = room.saturating_sub(width(&notice) + width(sep));
        spans.push(Span::styled(notice, theme.style(Role::Value)));
        spans.push(Span::styled(sep, theme.style(Role::Muted)));
    }
    let hints: Vec<(String, &str, usize)> = keymap::footer(model)
        .iter()
        .map(|h| (theme.text(h.keys).into_owned(), h.what, h.priority))
        .collect();
    // Most important first, each taken if it still fits with its separator.
    let mut by_priority: Vec<usize> = (0..hints.len()).collect();
    by_priority.sort_by_key(|&i| hints[i].2);
    let mut kept = vec![false; hints.len()];
    let mut used = 0;
    for i in by_priority {
        let (keys, what, _) = &hints[i];
        let cost = width(keys) + 1 + width(what) + if used > 0 { width(sep) } else { 0 };
        if used + cost <= room {
            used += cost;
            kept[i] = true;
        }
    }
    let shown = hints.iter().zip(&kept).filter(|(_, k)| **k);
    for (n, ((keys, what, _), _)) in shown.enumerate() {
        if n > 0 {
            spans.push(Span::styled(sep, theme.style(Role::Muted)));
        }
        spans.push(Span::styled(keys.clone(), theme.style(Role::Key)));
        spans.push(Span::styled(format!(" {what}"), theme.style(Role::Muted)));
    }
    Paragraph::new(Line::from(spans)).render(area, buf);
    explain
}

#[cfg(test)]
mod tests {
    use ratatui::layout::Rect;

    use crate::app::Model;
    use crate::lesson::{Source, loader};
    use crate::ui::render;
    use crate::ui::theme::Theme;

    /// A lesson of `steps` steps (the good fixture's step, repeated).
    fn model_of(steps: usize) -> Model {
        let text = include_str!("../../../../tests/fixtures/lessons/good/a-first.toml");
        let at = text.find("[[steps]]").expect("a step");
        let source = Source::new(
            "many.toml".into(),
            text[..at].to_string() + &text[at..].repeat(steps),
        );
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
        // Only a drawn marker is a step to click.
        let header = |columns| Rect::new(0, 0, columns, 1);
        assert!((0..100).all(|x| super::step_at(&model, &colour, header(100), x).is_none()));
        let first_marker = 200 - 100; // the 100 markers end the line
        assert_eq!(
            super::step_at(&model, &colour, header(200), first_marker),
            Some(0)
        );
        assert_eq!(super::step_at(&model, &colour, header(200), 199), Some(99));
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
