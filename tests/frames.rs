//! Every frame of every lesson step, as a student would see it: insta
//! snapshots at 80×24 and 120×40 (with a summary of the styles, so a colour
//! change is caught), plain assertions for the sweeps.

mod common;

use proptest::prelude::*;
use zeta::app::{Action, update};
use zeta::lesson::PlotKind;
use zeta::ui::render;
use zeta::ui::theme::Theme;

use common::{colour, model, model_at, snapshot};

const SIZES: [(u16, u16); 2] = [(80, 24), (120, 40)];

#[test]
fn every_step_of_every_lesson() {
    let mut model = model();
    let steps: Vec<(usize, String, usize)> = model
        .lessons()
        .iter()
        .enumerate()
        .map(|(i, l)| (i, l.id.clone(), l.steps.len()))
        .collect();
    for (lesson, id, count) in steps {
        for step in 0..count {
            model.open(lesson, step);
            for (width, height) in SIZES {
                let name = format!("{id}-{:02}-{width}x{height}", step + 1);
                insta::assert_snapshot!(name, snapshot(&model, &colour(), width, height));
            }
        }
    }
}

#[test]
fn ascii_frames_are_pure_ascii() {
    let theme = Theme::new(false, true);
    let mut model = model();
    for lesson in 0..model.lessons().len() {
        for step in 0..model.lessons()[lesson].steps.len() {
            model.open(lesson, step);
            for (width, height) in SIZES {
                let (buf, _) = render::frame(&model, &theme, width, height);
                let text = render::text(&buf);
                assert!(text.is_ascii(), "lesson {lesson} step {step}:\n{text}");
            }
        }
    }
    insta::assert_snapshot!(
        "ascii-underdamped-02-80x24",
        snapshot(&model_at("underdamped", 2), &theme, 80, 24)
    );
}

#[test]
fn no_colour_means_no_colour() {
    let theme = Theme::new(false, false);
    let (buf, _) = render::frame(&model_at("three-regimes", 1), &theme, 120, 40);
    for cell in buf.content.iter() {
        assert!(cell.fg == ratatui::style::Color::Reset && cell.bg == ratatui::style::Color::Reset);
    }
    // Regime and focus stay readable: in words and by the ▸ mark.
    let text = render::text(&buf);
    assert!(text.contains("underdamped") && text.contains("▸ Lesson"));
}

#[test]
fn critical_damping_typed_as_an_expression_turns_every_readout() {
    // Step 2 asks for ζ: revealed, so step 1 shows it.
    let mut model = model_at("underdamped", 2);
    update(&mut model, Action::Reveal);
    model.open(model.lesson_index(), 0);
    let mut texts = model.texts().to_vec();
    texts[1] = "2*sqrt(k*m)".to_string();
    model.set_texts(texts).expect("a valid expression");
    assert_eq!(model.params().c, 4.0);
    let text = render::text(&render::frame(&model, &colour(), 120, 40).0);
    assert!(text.contains("ζ = 1.000  critically damped"), "{text}");
    assert!(text.contains("ωd   none (no oscillation)"), "{text}");
    assert!(text.contains("λ1,2 -20.000 (double) 1/s"), "{text}");
    // The lesson's formulas follow: ζ = c/(2·√(k·m)) now evaluates to 1.
    assert!(
        text.contains("  = 1.000\n") || text.contains("  = 1.000 "),
        "{text}"
    );
    assert!(!text.contains("0.125"), "a stale ζ is left:\n{text}");
    // The plot pane title and readouts agree with the lesson pane.
    model.plot = PlotKind::Overlay;
    let text = render::text(&render::frame(&model, &colour(), 120, 40).0);
    assert!(text.contains("ζ=1 critically damped"), "{text}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn any_size_renders_within_its_bounds(width in 0u16..=300, height in 0u16..=100, lesson in 0usize..64, step in 0usize..16, ascii: bool, zoomed: bool, focus in 0usize..3) {
        let mut model = model();
        let lesson = lesson % model.lessons().len();
        let step = step % model.lessons()[lesson].steps.len();
        model.open(lesson, step);
        model.zoomed = zoomed;
        model.focus = zeta::app::Focus::ALL[focus];
        let (buf, _) = render::frame(&model, &Theme::new(true, ascii), width, height);
        let text = render::text(&buf);
        prop_assert_eq!(text.lines().count(), height as usize);
        for line in text.lines() {
            prop_assert!(zeta::ui::wrap::width(line) <= width as usize, "{}×{}: {:?}", width, height, line);
        }
        if ascii {
            prop_assert!(text.is_ascii());
        }
    }
}

#[test]
fn tiny_sizes_render() {
    let model = model();
    for (width, height) in [(0, 0), (1, 1), (2, 2), (1, 30), (30, 1), (59, 17)] {
        let (buf, _) = render::frame(&model, &colour(), width, height);
        assert_eq!(render::text(&buf).lines().count(), height as usize);
    }
    let text = render::text(&render::frame(&model, &colour(), 50, 10).0);
    assert!(
        text.contains("zeta needs a terminal of at least 60×18"),
        "{text}"
    );
}

/// The rows of lesson text in a frame where the lesson pane has focus (`┃ … ┃`).
fn lesson_lines(text: &str) -> usize {
    text.lines().filter(|l| l.starts_with('┃')).count()
}

#[test]
fn at_80x24_the_lesson_gets_16_lines_and_zeta_stays_in_view() {
    let mut model = model();
    for lesson in 0..model.lessons().len() {
        for step in 0..model.lessons()[lesson].steps.len() {
            model.open(lesson, step);
            let regime = model.physics().derived().regime.to_string();
            for (width, height, lines) in [(80, 24, 16), (60, 18, 10), (100, 30, 17)] {
                let text = render::text(&render::frame(&model, &colour(), width, height).0);
                assert!(
                    lesson_lines(&text) >= lines,
                    "lesson {lesson} step {step} at {width}×{height}:\n{text}"
                );
                // A lab lesson's readouts measure its record instead.
                let readout = match model.lesson().record {
                    Some(_) => text.contains("δ    "),
                    None => text.contains("ζ = ") && text.contains(&regime),
                };
                assert!(
                    readout,
                    "lesson {lesson} step {step} at {width}×{height}:\n{text}"
                );
            }
        }
    }
}

#[test]
fn a_tall_terminal_shows_every_parameter_and_readout() {
    let model = model_at("underdamped", 2);
    let text = render::text(&render::frame(&model, &colour(), 120, 40).0);
    for row in ["▸ c", "  x0", "  v0", "ωd", "c_cr", "λ1,2"] {
        assert!(text.contains(row), "{row}:\n{text}");
    }
    assert!(lesson_lines(&text) >= 16, "{text}");
}

/// The plot pane's tab strip: its bottom border from ` g:` on.
fn tab_strip(text: &str) -> String {
    let line = text
        .lines()
        .find(|l| l.contains(" g:"))
        .unwrap_or_else(|| panic!("no tab strip:\n{text}"));
    line[line.find(" g:").unwrap_or(0)..].to_string()
}

#[test]
fn the_plot_tab_strip_never_cuts_a_name() {
    // The spring-pendulum has seven plots: at 100 columns they do not fit.
    let mut model = model_at("spring-pendulum", 3);
    let plots = model.plots();
    assert_eq!(plots.len(), 7);
    for (place, &kind) in plots.iter().enumerate() {
        model.plot = kind;
        let name = zeta::ui::plot::title(kind, model.lesson().inputs.kind());
        let wanted = format!(" g: ‹ {name} › {}/7 ", place + 1);
        for width in [100, 80, 60] {
            let strip = tab_strip(&render::text(
                &render::frame(&model, &colour(), width, 24).0,
            ));
            assert!(strip.starts_with(&wanted), "{width}: {strip:?}");
        }
        let ascii_theme = Theme::new(false, true);
        let ascii = render::frame(&model, &ascii_theme, 100, 24).0;
        let strip = tab_strip(&render::text(&ascii));
        let wanted = format!(" g: < {} > {}/7 ", ascii_theme.text(&name), place + 1);
        assert!(strip.starts_with(&wanted), "{strip:?}");
    }
    // Zoomed, the plot pane is wide enough for every name.
    model.focus = zeta::app::Focus::Plot;
    model.zoomed = true;
    let strip = tab_strip(&render::text(&render::frame(&model, &colour(), 120, 24).0));
    for &kind in &plots {
        let name = zeta::ui::plot::title(kind, model.lesson().inputs.kind());
        assert!(strip.contains(&name), "{strip:?}");
    }
    assert!(!strip.contains('‹'), "{strip:?}");
}

#[test]
fn every_plot_name_in_the_strip_is_whole_at_every_width() {
    let mut model = model();
    for lesson in 0..model.lessons().len() {
        model.open(lesson, 0);
        let plots = model.plots();
        for width in (60..=200).step_by(7) {
            let strip = tab_strip(&render::text(
                &render::frame(&model, &colour(), width, 24).0,
            ));
            let coordinate = model.lesson().inputs.kind();
            let current = zeta::ui::plot::title(model.plot, coordinate);
            let all = plots
                .iter()
                .all(|&k| strip.contains(&zeta::ui::plot::title(k, coordinate)));
            let one = strip.contains(&format!("‹ {current} ›"));
            assert!(all || one, "lesson {lesson} at {width}: {strip:?}");
            // The full list marks the current plot; the short form says
            // where it is among them.
            let mark = if one {
                format!("/{} ", plots.len())
            } else {
                format!("[{current}]")
            };
            assert!(
                strip.contains(&mark),
                "lesson {lesson} at {width}: {strip:?}"
            );
        }
    }
    // At 120 columns a theory lesson's five plots all show.
    let strip = tab_strip(&render::text(
        &render::frame(&model_at("underdamped", 2), &colour(), 120, 40).0,
    ));
    assert!(
        strip.starts_with(" g: [x(t)] overlay phase (x, v) roots energy "),
        "{strip:?}"
    );
}

/// An entry (16–255) of the 256-colour palette as xterm defines it: the
/// 6×6×6 cube, then 24 greys.
fn palette_rgb(index: u8) -> [u8; 3] {
    const LEVELS: [u8; 6] = [0, 95, 135, 175, 215, 255];
    match index {
        16..=231 => {
            let i = usize::from(index - 16);
            [LEVELS[i / 36], LEVELS[i / 6 % 6], LEVELS[i % 6]]
        }
        232.. => [8 + 10 * (index - 232); 3],
        _ => panic!("entry {index} is one of the 16 colours every terminal theme redefines"),
    }
}

/// WCAG 2 relative luminance of an sRGB colour.
fn luminance(rgb: [u8; 3]) -> f64 {
    let linear = |c: u8| {
        let c = f64::from(c) / 255.0;
        if c <= 0.03928 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * linear(rgb[0]) + 0.7152 * linear(rgb[1]) + 0.0722 * linear(rgb[2])
}

/// The WCAG contrast ratio of two luminances.
fn contrast(a: f64, b: f64) -> f64 {
    (a.max(b) + 0.05) / (a.min(b) + 0.05)
}

#[test]
fn every_colour_reads_on_a_dark_and_on_a_light_background() {
    use ratatui::style::{Color, Style};
    use zeta::ui::theme::{Role, Series, palette};
    let theme = colour();
    let roles = [
        Role::Text,
        Role::Muted,
        Role::Title,
        Role::Symbolic,
        Role::Substituted,
        Role::Value,
        Role::Zeta,
        Role::Good,
        Role::Bad,
        Role::Selected,
        Role::Key,
    ];
    let series = [
        Series::Primary,
        Series::Secondary,
        Series::Guide,
        Series::Underdamped,
        Series::Critical,
        Series::Overdamped,
        Series::Kinetic,
        Series::Potential,
        Series::Total,
        Series::Dissipated,
        Series::Marker,
    ];
    let mut styles: Vec<(String, Style)> = roles
        .iter()
        .map(|&r| (format!("{r:?}"), theme.style(r)))
        .chain(
            series
                .iter()
                .map(|&s| (format!("curve {s:?}"), theme.series(s))),
        )
        .collect();
    styles.push(("border".into(), theme.border(false)));
    styles.push(("border focused".into(), theme.border(true)));
    let (black, white) = (0.0, 1.0);
    let mut table = String::new();
    for (name, style) in styles {
        let colour = match style.fg {
            None | Some(Color::Reset) => "the terminal's own foreground".to_string(),
            Some(Color::Indexed(index)) => {
                let l = luminance(palette_rgb(index));
                let (on_dark, on_light) = (contrast(l, black), contrast(l, white));
                assert!(
                    on_dark >= 3.0 && on_light >= 3.0,
                    "{name}: {on_dark:.2} / {on_light:.2}"
                );
                format!("{index:>3}: {on_dark:.1}:1 on black, {on_light:.1}:1 on white")
            }
            Some(other) => panic!("{name}: {other:?} is redefined by every terminal theme"),
        };
        let modifiers = format!("{:?}", style.add_modifier);
        table.push_str(&format!("{name:<18} {colour}  {modifiers}\n"));
    }
    for colour in palette::ALL {
        let Color::Indexed(index) = colour else {
            panic!("{colour:?} is not from the 256-colour palette");
        };
        let l = luminance(palette_rgb(index));
        assert!(
            contrast(l, black) >= 3.0 && contrast(l, white) >= 3.0,
            "{index}"
        );
    }
    insta::assert_snapshot!("palette-on-dark-and-light", table);
}
