//! The plot pane drawn into plain buffers: labels, units and legends appear,
//! ASCII mode is pure ASCII, any size renders and nothing is drawn outside
//! the area given — for the theory plots and for the worked examples'
//! simulation and animation.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::Widget;
use zeta::lesson::schema::PlotKind;
use zeta::lesson::{Lesson, Setting, Source, TimePlot, loader};
use zeta::physics::Params;
use zeta::physics::examples::Example;
use zeta::physics::examples::{Bicycle, SpringPendulum};
use zeta::ui::plot::{KINDS, PlotInput, PlotView, kinds, render as draw, title};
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

/// The tutorial's step options: the band ±0.0035 rad, the instant 3 s.
const TUTORIAL_OPTIONS: TimePlot = TimePlot {
    band: Some(0.0035),
    at: Some(3.0),
    span: Some(4.0),
};

/// Draws the figure of `input` as [`PlotView`] does, so that inputs no
/// setting would accept can be tried too.
fn render_input(
    kind: PlotKind,
    input: &PlotInput,
    theme: &Theme,
    width: u16,
    height: u16,
) -> Buffer {
    let mut buf = Buffer::empty(Rect::new(0, 0, width, height));
    draw_input(kind, input, theme, true, buf.area, &mut buf);
    buf
}

fn draw_input(
    kind: PlotKind,
    input: &PlotInput,
    theme: &Theme,
    focused: bool,
    area: Rect,
    buf: &mut Buffer,
) {
    let samples = 4 * draw::dots_per_cell(theme).0 * usize::from(area.width);
    let figure = kinds::figure(kind, input, samples);
    draw::draw(&figure, theme, focused, area, buf);
}

fn render(kind: PlotKind, params: &Params, theme: &Theme, width: u16, height: u16) -> Buffer {
    render_input(kind, &PlotInput::theory(params), theme, width, height)
}

/// A lesson of the worked example `kind` with `parameters` (name, value,
/// unit) and the equivalent system m, c, k, x0, v0 given by expressions.
fn example_lesson(kind: &str, parameters: &[(&str, f64, &str)], equivalent: [&str; 5]) -> Lesson {
    let mut text = format!(
        "format_version = 1\nid = \"{kind}\"\ntitle = \"t\"\norder = 1\n\n[model]\nkind = \"{kind}\"\n"
    );
    for (name, value, unit) in parameters {
        text.push_str(&format!(
            "\n[[model.params]]\nname = \"{name}\"\nvalue = {value}\nunit = \"{unit}\"\nmeaning = \"{name}\"\n"
        ));
    }
    let [m, c, k, x0, v0] = equivalent;
    text.push_str(&format!(
        "\n[model.equivalent]\nm = \"{m}\"\nc = \"{c}\"\nk = \"{k}\"\nx0 = \"{x0}\"\nv0 = \"{v0}\"\n\n[[steps]]\ntitle = \"s\"\ntext = \"t\"\nplot = \"simulation\"\n\n[steps.exercise]\nquestion = \"q\"\nanswer = \"m_eq\"\n"
    ));
    let source = Source::new(format!("{kind}.toml"), text);
    let mut lessons = loader::load(&[source]).unwrap();
    lessons.remove(0)
}

/// The tutorial's pendulum lesson, as a teacher writes it.
fn pendulum_lesson() -> Lesson {
    let p = SpringPendulum::TUTORIAL;
    example_lesson(
        "spring-pendulum",
        &[
            ("m", p.m, "kg"),
            ("l", p.l, "m"),
            ("k", p.k, "N/m"),
            ("g", p.g, "m/s²"),
            ("c", p.c, "N·s/m"),
            ("theta0", p.theta0, "rad"),
            ("theta_dot0", p.theta_dot0, "rad/s"),
        ],
        [
            "m*l^2",
            "c*(l/2)^2",
            "k*(l/2)^2 + m*g*l",
            "theta0",
            "theta_dot0",
        ],
    )
}

/// The tutorial's wheel lesson with c1 = 100 N·s/m (it oscillates).
fn bicycle_lesson() -> Lesson {
    let b = Bicycle::TUTORIAL;
    example_lesson(
        "bicycle-suspension",
        &[
            ("m", b.m, "kg"),
            ("k1", b.k1, "N/m"),
            ("c1", 100.0, "N·s/m"),
            ("y0", b.y0, "m"),
            ("v0", b.v0, "m/s"),
        ],
        ["m", "2*c1", "2*k1", "y0", "v0"],
    )
}

/// The lesson's setting with `name` set to `value`.
fn setting_with(lesson: &Lesson, name: &str, value: f64) -> Setting {
    let texts: Vec<String> = lesson
        .start
        .values()
        .iter()
        .map(|(n, v)| if n == name { value } else { *v }.to_string())
        .collect();
    lesson.inputs.resolve(&texts).unwrap()
}

struct ExampleCase {
    model: Example,
    setting: Setting,
    options: TimePlot,
}

fn examples() -> [ExampleCase; 2] {
    [
        ExampleCase {
            model: Example::SpringPendulum,
            setting: pendulum_lesson().start,
            options: TUTORIAL_OPTIONS,
        },
        ExampleCase {
            model: Example::BicycleSuspension,
            setting: bicycle_lesson().start,
            options: TimePlot::default(),
        },
    ]
}

/// The view a worked example's step builds.
fn view<'a>(kind: PlotKind, example: &'a ExampleCase, time: f64, theme: &'a Theme) -> PlotView<'a> {
    PlotView {
        kind,
        setting: &example.setting,
        options: example.options,
        model: Some(example.model),
        time,
        theme,
        focused: false,
        mask: None,
        record: None,
    }
}

fn render_view(view: &PlotView, width: u16, height: u16) -> Buffer {
    let mut buf = Buffer::empty(Rect::new(0, 0, width, height));
    view.render(buf.area, &mut buf);
    buf
}

/// Every kind a worked example offers.
const EXAMPLE_KINDS: [PlotKind; 7] = [
    PlotKind::Response,
    PlotKind::Overlay,
    PlotKind::Phase,
    PlotKind::Roots,
    PlotKind::Energy,
    PlotKind::Simulation,
    PlotKind::Animation,
];

fn lines(buf: &Buffer) -> Vec<String> {
    (0..buf.area.height)
        .map(|y| (0..buf.area.width).map(|x| buf[(x, y)].symbol()).collect())
        .collect()
}

fn text(buf: &Buffer) -> String {
    lines(buf).join("\n")
}

/// What tests/frames.rs checks of every frame: the buffer is `width` ×
/// `height` and no line is wider on screen than `width` columns.
fn assert_fits(buf: &Buffer, width: u16, height: u16, what: &str) {
    assert_eq!(buf.area, Rect::new(0, 0, width, height), "{what}");
    let lines = lines(buf);
    assert_eq!(lines.len(), usize::from(height), "{what}");
    for line in lines {
        let shown = zeta::ui::wrap::width(&line);
        assert!(
            shown <= usize::from(width),
            "{what} {width}×{height}: {line:?}"
        );
    }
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
                "ζ=0.125 underdamped",
                "ζ=1 critically damped",
                "ζ=2 overdamped",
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
                title(kind, None)
            );
        }
        let ascii = text(&render(kind, &Params::REFERENCE, &ASCII, 80, 20));
        for label in labels {
            let spelled = zeta::ui::ascii::transliterate(label);
            assert!(
                ascii.contains(spelled.as_ref()),
                "{}: no {spelled:?} in\n{ascii}",
                title(kind, None)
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
                    title(kind, None)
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
                title(kind, None),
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
    let samples: Vec<&str> = [
        "ζ=0.125 underdamped",
        "ζ=1 critically damped",
        "ζ=2 overdamped",
    ]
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
            for (width, height) in sizes() {
                let buf = render(kind, &Params::REFERENCE, &theme, width, height);
                assert_fits(&buf, width, height, &title(kind, None));
            }
        }
    }
}

/// The sizes up to 40×20 that the size tests draw: every one with a side
/// where the layout degenerates (under 12 columns or 6 rows: the short
/// message, the legend and axes squeezed out), and one in four of the rest
/// (every width and every height still among them); the property tests
/// below draw the others at random.
fn sizes() -> impl Iterator<Item = (u16, u16)> {
    (0..=40u16)
        .flat_map(|width| (0..=20u16).map(move |height| (width, height)))
        .filter(|&(width, height)| width < 12 || height < 6 || (width + height) % 4 == 0)
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    /// Any size up to 40×20 of any theory plot, in either theme.
    #[test]
    fn any_size_up_to_40_by_20_renders(kind in 0..KINDS.len(), ascii: bool, width in 0..=40u16, height in 0..=20u16) {
        let theme = if ascii { ASCII } else { UNICODE };
        let buf = render(KINDS[kind], &Params::REFERENCE, &theme, width, height);
        assert_fits(&buf, width, height, &title(KINDS[kind], None));
    }

    /// Any size up to 40×20 of the example plots, in either theme.
    #[test]
    fn any_size_up_to_40_by_20_renders_the_example_plots(example in 0..2usize, kind in 0..3usize, ascii: bool, width in 0..=40u16, height in 0..=20u16) {
        let theme = if ascii { ASCII } else { UNICODE };
        let kind = [PlotKind::Response, PlotKind::Simulation, PlotKind::Animation][kind];
        let example = &examples()[example];
        let buf = render_view(&view(kind, example, 1.0, &theme), width, height);
        assert_fits(&buf, width, height, &title(kind, None));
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
                    let input = PlotInput::theory(&params);
                    draw_input(kind, &input, &theme, true, area, &mut buf);
                    for y in 0..outer.height {
                        for x in 0..outer.width {
                            let inside = area.contains(ratatui::layout::Position { x, y });
                            if !inside {
                                assert_eq!(
                                    buf[(x, y)].symbol(),
                                    "@",
                                    "{} in {area:?} wrote ({x}, {y})",
                                    title(kind, None)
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
                let buf = render(kind, &params, &theme, 70, 22);
                assert_fits(&buf, 70, 22, &format!("{} {params:?}", title(kind, None)));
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
        let setting = Setting::theory(&Params::REFERENCE).unwrap();
        let view = PlotView {
            kind: PlotKind::Response,
            setting: &setting,
            options: TimePlot::default(),
            model: None,
            time: 0.0,
            theme: &theme,
            focused,
            mask: None,
            record: None,
        };
        view.render(buf.area, &mut buf);
        let axis = buf.content().iter().find(|c| c.symbol() == "┤").unwrap();
        let bold = axis.modifier.contains(ratatui::style::Modifier::BOLD);
        assert_eq!(bold, focused);
    }
}

// ------------------------------------------------------- worked examples

/// Screens where `label` (or its ASCII spelling) must appear.
fn assert_shows(buf: &Buffer, label: &str, ascii: bool, what: &str) {
    let screen = text(buf);
    let spelled = if ascii {
        zeta::ui::ascii::transliterate(label)
    } else {
        label.into()
    };
    assert!(
        screen.contains(spelled.as_ref()),
        "{what}: no {spelled:?} in\n{screen}"
    );
}

#[test]
fn example_plots_show_their_coordinate_readouts_and_captions() {
    let [pendulum, bicycle] = examples();
    let expected: [(&ExampleCase, PlotKind, &[&str]); 6] = [
        (
            &pendulum,
            PlotKind::Response,
            &["θ [rad]", "t [s]", "θ(t)", "±0.0035 rad", "t = 3 s"],
        ),
        (
            &pendulum,
            PlotKind::Simulation,
            &[
                "θ [rad]",
                "t [s]",
                "nonlinear",
                "linear",
                "max |Δθ| = ",
                "±0.0035 rad",
                "t = 3 s",
            ],
        ),
        (
            &pendulum,
            PlotKind::Animation,
            &[
                "y [m]",
                "x [m]",
                "t = 1.25 s  θ = ",
                " rad",
                "rod and bob",
                "spring-damper",
            ],
        ),
        (&bicycle, PlotKind::Response, &["y [m]", "y(t)"]),
        (
            &bicycle,
            PlotKind::Simulation,
            &["y [m]", "Runge–Kutta", "exact", "max |Δy| = "],
        ),
        (
            &bicycle,
            PlotKind::Animation,
            &[
                "height [m]",
                "t = 0.050 s  y = ",
                " mm",
                "wheel",
                "springs k1",
                "dampers c1",
            ],
        ),
    ];
    for (example, kind, labels) in expected {
        // The clock loops: 5.25 s is 1.25 s into the pendulum's 4 s,
        // 0.25 s is 0.05 s into the wheel's 0.2 s.
        let time = if example.model == Example::SpringPendulum {
            5.25
        } else {
            0.25
        };
        for (theme, ascii) in [(UNICODE, false), (ASCII, true)] {
            let buf = render_view(&view(kind, example, time, &theme), 100, 24);
            for label in labels {
                assert_shows(&buf, label, ascii, &title(kind, None));
            }
        }
    }
}

#[test]
fn the_readout_of_the_simulation_is_tiny_for_the_wheel() {
    let [_, bicycle] = examples();
    let screen = text(&render_view(
        &view(PlotKind::Simulation, &bicycle, 0.0, &UNICODE),
        100,
        20,
    ));
    let readout = screen
        .split("max |Δy| = ")
        .nth(1)
        .and_then(|rest| rest.split(" m").next())
        .unwrap();
    let difference: f64 = readout.parse().unwrap();
    assert!(difference < 1e-8, "{readout}");
}

#[test]
fn the_animation_moves_and_stops_with_its_clock() {
    let [pendulum, bicycle] = examples();
    for example in [&pendulum, &bicycle] {
        let at = |time| {
            text(&render_view(
                &view(PlotKind::Animation, example, time, &UNICODE),
                80,
                24,
            ))
        };
        let span = example.model.default_t_end();
        assert_eq!(
            at(0.3 * span),
            at(0.3 * span),
            "the same instant, the same frame"
        );
        assert_ne!(at(0.0), at(0.05 * span), "{:?} moves", example.model);
        assert_eq!(at(0.0), at(span), "the clock loops");
    }
}

#[test]
fn the_pendulum_setting_builds_the_tutorial_model() {
    let lesson = pendulum_lesson();
    let c = setting_with(&lesson, "c", 21.08);
    assert_eq!(c.value("c"), Some(21.08));
    let lookup = |name: &str| c.value(name);
    assert_eq!(
        SpringPendulum::from_values(lookup),
        Some(SpringPendulum::TUTORIAL)
    );
}

#[test]
fn example_plots_in_ascii_write_only_ascii_and_without_colour_no_colour() {
    for example in examples() {
        for kind in EXAMPLE_KINDS {
            for (width, height) in [(80, 24), (33, 9), (12, 5), (11, 4), (120, 40)] {
                let screen = text(&render_view(
                    &view(kind, &example, 0.7, &ASCII),
                    width,
                    height,
                ));
                assert!(
                    screen.is_ascii(),
                    "{} {width}x{height}:\n{screen}",
                    title(kind, None)
                );
            }
            let buf = render_view(&view(kind, &example, 0.7, &NO_COLOR), 80, 20);
            for cell in buf.content() {
                assert!(
                    matches!(cell.fg, ratatui::style::Color::Reset),
                    "{}: {cell:?}",
                    title(kind, None)
                );
            }
        }
    }
}

#[test]
fn every_size_up_to_40_by_20_renders_the_example_plots() {
    for example in examples() {
        for theme in [UNICODE, ASCII] {
            for kind in [
                PlotKind::Response,
                PlotKind::Simulation,
                PlotKind::Animation,
            ] {
                for (width, height) in sizes() {
                    let buf = render_view(&view(kind, &example, 1.0, &theme), width, height);
                    assert_fits(&buf, width, height, &title(kind, None));
                }
            }
        }
    }
}

/// A lesson's parameter values by name.
type Values = Vec<(String, f64)>;

/// Model values a lesson would refuse, and clocks no lesson sets: the
/// mechanism plots must survive them.
fn awkward_examples() -> Vec<(Example, Values, f64)> {
    let named = |pairs: &[(&str, f64)]| -> Values {
        pairs.iter().map(|&(n, v)| (n.to_string(), v)).collect()
    };
    let pendulum = SpringPendulum::TUTORIAL.named();
    let bicycle = Bicycle::TUTORIAL.named();
    let with = |base: &[(&'static str, f64)], name: &str, value: f64| {
        let mut changed = base.to_vec();
        for pair in &mut changed {
            if pair.0 == name {
                pair.1 = value;
            }
        }
        named(&changed)
    };
    vec![
        (Example::SpringPendulum, named(&pendulum), f64::NAN),
        (Example::SpringPendulum, named(&pendulum), -3.0),
        (Example::SpringPendulum, named(&pendulum), 1e300),
        (Example::SpringPendulum, with(&pendulum, "c", f64::NAN), 1.0),
        (Example::SpringPendulum, with(&pendulum, "m", -2.0), 1.0),
        (Example::SpringPendulum, with(&pendulum, "theta0", 3.0), 1.0),
        (
            Example::SpringPendulum,
            with(&pendulum, "theta_dot0", 1e6),
            1.0,
        ),
        (Example::SpringPendulum, with(&pendulum, "k", 1e40), 1.0),
        (Example::SpringPendulum, with(&pendulum, "l", 1e-40), 1.0),
        (Example::SpringPendulum, named(&bicycle), 1.0),
        (Example::BicycleSuspension, with(&bicycle, "k1", 1e40), 0.1),
        (Example::BicycleSuspension, with(&bicycle, "c1", 0.0), 0.1),
        (Example::BicycleSuspension, with(&bicycle, "v0", -1e30), 0.1),
        (
            Example::BicycleSuspension,
            with(&bicycle, "m", f64::INFINITY),
            0.1,
        ),
        (Example::BicycleSuspension, Vec::new(), 0.1),
    ]
}

#[test]
fn awkward_model_values_never_panic_nor_write_outside_the_area() {
    let outer = Rect::new(0, 0, 60, 30);
    let area = Rect::new(5, 4, 40, 15);
    for (model, values, time) in awkward_examples() {
        for params in [
            Params::REFERENCE,
            Params {
                m: f64::NAN,
                ..Params::REFERENCE
            },
        ] {
            let input = PlotInput {
                params: &params,
                values: &values,
                options: TUTORIAL_OPTIONS,
                model: Some(model),
                time,
                record: None,
            };
            for theme in [UNICODE, ASCII] {
                for kind in [PlotKind::Simulation, PlotKind::Animation] {
                    let mut buf = Buffer::filled(outer, ratatui::buffer::Cell::new("@"));
                    draw_input(kind, &input, &theme, false, area, &mut buf);
                    for y in 0..outer.height {
                        for x in 0..outer.width {
                            if !area.contains(ratatui::layout::Position { x, y }) {
                                assert_eq!(
                                    buf[(x, y)].symbol(),
                                    "@",
                                    "{} {values:?}",
                                    title(kind, None)
                                );
                            }
                        }
                    }
                    if theme.ascii {
                        let screen: String = buf.content().iter().map(|c| c.symbol()).collect();
                        assert!(screen.is_ascii(), "{} {values:?}", title(kind, None));
                    }
                }
            }
        }
    }
}

#[test]
fn a_model_that_cannot_be_simulated_says_why() {
    let values: Vec<(String, f64)> = SpringPendulum::TUTORIAL
        .named()
        .iter()
        .map(|&(n, v)| (n.to_string(), if n == "m" { -2.0 } else { v }))
        .collect();
    let input = PlotInput {
        values: &values,
        model: Some(Example::SpringPendulum),
        ..PlotInput::theory(&Params::REFERENCE)
    };
    let screen = text(&render_input(
        PlotKind::Animation,
        &input,
        &UNICODE,
        120,
        20,
    ));
    assert!(
        screen.contains("cannot animate: m must be greater than 0 kg"),
        "{screen}"
    );
}
