//! The plot pane drawn into plain buffers: labels, units and legends appear,
//! ASCII mode is pure ASCII, any size renders and nothing is drawn outside
//! the area given.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;
use zeta::lesson::schema::PlotKind;
use zeta::physics::Params;
use zeta::ui::plot::{KINDS, PlotView, title};
use zeta::ui::theme::Theme;

const UNICODE: Theme = Theme {
    color: true,
    ascii: false,
};
const NO_COLOR: Theme = Theme {
    color: false,
    ascii: false,
};
const ASCII: Theme = Theme {
    color: false,
    ascii: true,
};

fn render(kind: PlotKind, params: &Params, theme: &Theme, width: u16, height: u16) -> Buffer {
    let mut buf = Buffer::empty(Rect::new(0, 0, width, height));
    let view = PlotView {
        kind,
        params,
        theme,
        focused: false,
    };
    view.render(buf.area, &mut buf);
    buf
}

fn lines(buf: &Buffer) -> Vec<String> {
    (0..buf.area.height)
        .map(|y| (0..buf.area.width).map(|x| buf[(x, y)].symbol()).collect())
        .collect()
}

fn text(buf: &Buffer) -> String {
    lines(buf).join("\n")
}

fn with_c(c: f64) -> Params {
    Params {
        c,
        ..Params::REFERENCE
    }
}

/// Parameters that reach every branch: each regime, rest, extremes, and
/// values `Params::validate` rejects (the pane must survive them too).
fn awkward_params() -> Vec<Params> {
    let mut all: Vec<Params> = [0.5, 0.0, 4.0, 8.0, 400.0, -0.5, -8.0]
        .into_iter()
        .map(with_c)
        .collect();
    all.extend([
        Params {
            x0: 0.0,
            v0: 0.0,
            ..Params::REFERENCE
        },
        Params {
            m: 1e-50,
            c: 1e50,
            k: 1e50,
            x0: -1e50,
            v0: 1e50,
        },
        Params {
            m: 0.0,
            ..Params::REFERENCE
        },
        Params {
            c: f64::NAN,
            ..Params::REFERENCE
        },
        Params {
            k: f64::INFINITY,
            ..Params::REFERENCE
        },
    ]);
    all
}

#[test]
fn each_plot_shows_its_axes_with_units_and_its_legend() {
    let expected: [(PlotKind, &[&str]); 5] = [
        (
            PlotKind::Response,
            &["x [m]", "t [s]", "x(t)", "±A·e^(−ζ·ωn·t)", "ts 2%"],
        ),
        (
            PlotKind::Overlay,
            &[
                "x [m]",
                "t [s]",
                "ζ=0.125 under",
                "ζ=1 critical",
                "ζ=2 over",
            ],
        ),
        (PlotKind::Phase, &["v [m/s]", "x [m]", "t: 0 → ", "start"]),
        (
            PlotKind::Roots,
            &[
                "Im λ [1/s]",
                "Re λ [1/s]",
                "locus c = 0 → 3·c_cr",
                "λ1",
                "λ2",
            ],
        ),
        (
            PlotKind::Energy,
            &[
                "E [J]",
                "t [s]",
                "total",
                "kinetic",
                "potential",
                "dissipated",
            ],
        ),
    ];
    for (kind, labels) in expected {
        let screen = text(&render(kind, &Params::REFERENCE, &UNICODE, 80, 20));
        for label in labels {
            assert!(
                screen.contains(label),
                "{}: no {label:?} in\n{screen}",
                title(kind)
            );
        }
        let ascii = text(&render(kind, &Params::REFERENCE, &ASCII, 80, 20));
        for label in labels {
            let spelled = zeta::ui::ascii::transliterate(label);
            assert!(
                ascii.contains(spelled.as_ref()),
                "{}: no {spelled:?} in\n{ascii}",
                title(kind)
            );
        }
    }
}

#[test]
fn tick_labels_are_round_numbers_on_both_axes() {
    let screen = lines(&render(
        PlotKind::Response,
        &Params::REFERENCE,
        &UNICODE,
        80,
        20,
    ));
    let bottom: Vec<&str> = screen.last().unwrap().split_whitespace().collect();
    assert_eq!(bottom[..3], ["0", "0.2", "0.4"], "{bottom:?}");
    assert!(
        bottom.contains(&"1") && bottom.ends_with(&["t", "[s]"]),
        "{bottom:?}"
    );
    for tick in &bottom[..bottom.len() - 2] {
        let fifths = tick.parse::<f64>().unwrap() * 5.0;
        assert!((fifths - fifths.round()).abs() < 1e-9, "{tick}");
    }
    // The y axis: round values every 0.2 m, 0 among them.
    let labels: Vec<&str> = screen
        .iter()
        .filter_map(|l| l.split_once('┤'))
        .map(|(label, _)| label.trim())
        .collect();
    assert_eq!(labels, ["0.4", "0.2", "0", "-0.2", "-0.4"], "{screen:?}");
}

#[test]
fn ascii_mode_writes_only_ascii() {
    for params in awkward_params() {
        for kind in KINDS {
            for (width, height) in [(80, 24), (33, 9), (12, 5), (11, 4), (120, 40)] {
                let buf = render(kind, &params, &ASCII, width, height);
                let screen = text(&buf);
                assert!(
                    screen.is_ascii(),
                    "{} {width}x{height} {params:?}:\n{screen}",
                    title(kind)
                );
            }
        }
    }
}

#[test]
fn without_colour_nothing_is_coloured_and_curves_differ_by_stroke() {
    for kind in KINDS {
        let buf = render(kind, &Params::REFERENCE, &NO_COLOR, 80, 20);
        for cell in buf.content() {
            assert!(
                matches!(cell.fg, ratatui::style::Color::Reset),
                "{}: {:?}",
                title(kind),
                cell
            );
        }
    }
    // The overlay's legend names three different line samples.
    let screen = lines(&render(
        PlotKind::Overlay,
        &Params::REFERENCE,
        &NO_COLOR,
        80,
        20,
    ));
    let header = &screen[0];
    let samples: Vec<&str> = ["ζ=0.125 under", "ζ=1 critical", "ζ=2 over"]
        .iter()
        .map(|label| {
            let end = header.find(label).unwrap();
            header[..end].trim_end().rsplit("  ").next().unwrap()
        })
        .collect();
    assert_eq!(samples, ["⠒⠒⠒⠒", "⠒⠒⠂⠀", "⠂⠂⠂⠂"]);
}

#[test]
fn the_current_roots_and_the_start_are_marked_with_a_cross() {
    for (theme, cross) in [(UNICODE, "×"), (ASCII, "X")] {
        let roots = render(PlotKind::Roots, &Params::REFERENCE, &theme, 80, 20);
        let crosses = roots
            .content()
            .iter()
            .filter(|c| c.symbol() == cross)
            .count();
        assert_eq!(crosses, 2, "\n{}", text(&roots));
        let phase = render(PlotKind::Phase, &Params::REFERENCE, &theme, 80, 20);
        let crosses = phase
            .content()
            .iter()
            .filter(|c| c.symbol() == cross)
            .count();
        assert_eq!(crosses, 1, "\n{}", text(&phase));
    }
}

#[test]
fn curves_are_drawn_in_braille_by_default() {
    let buf = render(PlotKind::Response, &Params::REFERENCE, &UNICODE, 80, 20);
    let braille = buf
        .content()
        .iter()
        .filter(|c| {
            c.symbol()
                .chars()
                .all(|ch| ('\u{2801}'..='\u{28FF}').contains(&ch))
        })
        .count();
    assert!(braille > 100, "{braille} Braille cells");
}

#[test]
fn every_size_up_to_40_by_20_renders() {
    for theme in [UNICODE, ASCII] {
        for kind in KINDS {
            for width in 0..=40 {
                for height in 0..=20 {
                    render(kind, &Params::REFERENCE, &theme, width, height);
                }
            }
        }
    }
}

#[test]
fn below_the_minimum_size_a_short_message_asks_for_room() {
    let screen = text(&render(
        PlotKind::Response,
        &Params::REFERENCE,
        &UNICODE,
        24,
        4,
    ));
    assert!(screen.contains("plot needs more room"), "{screen}");
    let screen = text(&render(PlotKind::Roots, &Params::REFERENCE, &ASCII, 11, 12));
    assert!(screen.contains("needs room"), "{screen}");
    assert!(
        !screen.contains('|'),
        "no axis below the minimum:\n{screen}"
    );
    // Too narrow for any message: nothing at all rather than a fragment.
    let screen = text(&render(
        PlotKind::Energy,
        &Params::REFERENCE,
        &UNICODE,
        3,
        3,
    ));
    assert_eq!(screen.trim(), "");
    // At the minimum the plot itself is drawn.
    let screen = text(&render(
        PlotKind::Response,
        &Params::REFERENCE,
        &UNICODE,
        12,
        5,
    ));
    assert!(screen.contains("t [s]") && screen.contains('┤'), "{screen}");
}

#[test]
fn nothing_is_written_outside_the_area() {
    let outer = Rect::new(0, 0, 60, 30);
    let areas = [
        Rect::new(5, 4, 40, 15),
        Rect::new(10, 10, 12, 5),
        Rect::new(3, 3, 1, 1),
        Rect::new(59, 29, 1, 1),
        Rect::new(20, 2, 0, 0),
        Rect::new(50, 25, 30, 30), // reaches past the buffer: clipped to it
    ];
    for theme in [UNICODE, ASCII] {
        for params in awkward_params() {
            for kind in KINDS {
                for area in areas {
                    let mut buf = Buffer::filled(outer, ratatui::buffer::Cell::new("@"));
                    let view = PlotView {
                        kind,
                        params: &params,
                        theme: &theme,
                        focused: true,
                    };
                    view.render(area, &mut buf);
                    for y in 0..outer.height {
                        for x in 0..outer.width {
                            let inside = area.contains(ratatui::layout::Position { x, y });
                            if !inside {
                                assert_eq!(
                                    buf[(x, y)].symbol(),
                                    "@",
                                    "{} in {area:?} wrote ({x}, {y})",
                                    title(kind)
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn awkward_parameters_never_panic() {
    for params in awkward_params() {
        for kind in KINDS {
            for theme in [UNICODE, ASCII] {
                render(kind, &params, &theme, 70, 22);
            }
        }
    }
}

#[test]
fn at_rest_the_plot_is_a_flat_line_on_a_symmetric_axis() {
    let params = Params {
        x0: 0.0,
        v0: 0.0,
        ..Params::REFERENCE
    };
    let screen = lines(&render(PlotKind::Response, &params, &ASCII, 40, 12));
    let gutter: Vec<String> = screen
        .iter()
        .map(|l| l.split('+').next().unwrap_or("").trim().to_string())
        .collect();
    assert!(
        gutter.contains(&"1".to_string()) && gutter.contains(&"-1".to_string()),
        "{screen:?}"
    );
    let zero_row = screen
        .iter()
        .find(|l| l.trim_start().starts_with("0+"))
        .unwrap();
    assert!(zero_row.contains("****"), "{zero_row}");
}

#[test]
fn focus_makes_the_axis_bold() {
    let theme = NO_COLOR;
    for focused in [false, true] {
        let mut buf = Buffer::empty(Rect::new(0, 0, 40, 12));
        let view = PlotView {
            kind: PlotKind::Response,
            params: &Params::REFERENCE,
            theme: &theme,
            focused,
        };
        view.render(buf.area, &mut buf);
        let axis = buf.content().iter().find(|c| c.symbol() == "┤").unwrap();
        let bold = axis.modifier.contains(ratatui::style::Modifier::BOLD);
        assert_eq!(bold, focused);
    }
}
