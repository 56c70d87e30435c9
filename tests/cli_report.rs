//! What a report takes from the command line: `zeta plot --format svg`
//! (every theory plot as an SVG picture of the workbook's own figure).

mod common;

use plotters::style::RGBColor;
use roxmltree::{Document, Node};
use zeta::export::SAMPLES;
use zeta::export::placement::Rect;
use zeta::export::svg::{FRAME, LEGEND_BORDER};
use zeta::identify::Record;
use zeta::lesson::{PlotKind, TimePlot};
use zeta::physics::examples::{Bicycle, Dynamics, Example, SpringPendulum};
use zeta::physics::{Figures, Params, Response};
use zeta::ui::plot::figure::Figure;
use zeta::ui::plot::kinds::RecordPlot;
use zeta::ui::plot::{PlotInput, kinds};

use common::cli::{bad, success};

/// The texts of every `<text>` element, trimmed.
fn texts(svg: &Document) -> Vec<String> {
    svg.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .map(|t| t.trim().to_string())
        .collect()
}

/// The points of a `<polyline>`, in pixels.
fn points(node: Node) -> Vec<(f64, f64)> {
    node.attribute("points")
        .unwrap_or_default()
        .split_whitespace()
        .map(|pair| {
            let (x, y) = pair.split_once(',').expect("x,y");
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// The figure `zeta plot --format svg --kind KIND` draws for the default
/// parameters: the workbook's, over the natural span.
fn figure(kind: PlotKind) -> Figure {
    let params = Params::REFERENCE;
    let span = Figures::new(&Response::new(&params)).natural_span;
    let input = PlotInput {
        options: zeta::lesson::TimePlot {
            span: Some(span),
            ..Default::default()
        },
        ..PlotInput::theory(&params)
    };
    kinds::figure(kind, &input, SAMPLES)
}

#[test]
fn every_plot_kind_is_a_well_formed_svg_with_title_axes_and_legend() {
    // Every plot a theory lesson has, by its lesson-file name.
    for kind in PlotKind::ALL {
        let name = kind.name();
        let text = success(&["plot", "--format", "svg", "--kind", name]);
        let svg = Document::parse(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(svg.root_element().has_tag_name("svg"), "{name}");
        let texts = texts(&svg);
        let figure = figure(kind);
        let wanted = [
            "m = 0.1 kg · c = 0.5 N·s/m · k = 40 N/m · x0 = 0.1 m · v0 = 10 m/s · ζ = 0.125 (underdamped)"
                .to_string(),
            figure.x_axis.title(),
            figure.y_axis.title(),
        ];
        let legend = figure.curves.iter().map(|c| c.label.clone());
        let markers = figure.markers.iter().map(|m| m.label.clone());
        for want in wanted.into_iter().chain(legend).chain(markers) {
            assert!(
                texts.iter().any(|t| t.ends_with(&want)),
                "{name}: no {want:?} in {texts:?}"
            );
        }
        assert!(
            texts[0].starts_with(&zeta::ui::plot::title(kind, None)),
            "{name}: {texts:?}"
        );
    }
}

#[test]
fn the_svg_holds_every_point_of_the_curve_where_the_axes_put_it() {
    let text = success(&["plot", "--format", "svg"]);
    let svg = Document::parse(&text).unwrap();
    let figure = figure(PlotKind::Response);
    let curve = &figure.curves[0].points;
    // x(t) is the one line with a point per sample.
    let lines: Vec<Vec<(f64, f64)>> = svg
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .map(points)
        .filter(|p| p.len() == curve.len())
        .collect();
    assert_eq!(lines.len(), 1, "one polyline of {} points", curve.len());
    let drawn = &lines[0];
    // The axes map t and x affinely to pixels (y down): find that map from
    // the axis ranges' corner points, then every sample must lie on it.
    let (t, x) = (figure.x_axis.range, figure.y_axis.range);
    let (first, last) = (drawn[0], drawn[drawn.len() - 1]);
    let px_per_s = (last.0 - first.0) / (curve[curve.len() - 1].0 - curve[0].0);
    assert!(px_per_s > 0.0);
    let by_x = |a: &usize, b: &usize| curve[*a].1.total_cmp(&curve[*b].1);
    let top = (0..curve.len()).max_by(by_x).unwrap();
    let bottom = (0..curve.len()).min_by(by_x).unwrap();
    let px_per_m = (drawn[bottom].1 - drawn[top].1) / (curve[top].1 - curve[bottom].1);
    assert!(px_per_m > 0.0, "x grows upwards");
    let to_pixel = |(ts, xs): (f64, f64)| {
        (
            first.0 + (ts - curve[0].0) * px_per_s,
            drawn[top].1 - (xs - curve[top].1) * px_per_m,
        )
    };
    for (i, (&sample, &pixel)) in curve.iter().zip(drawn).enumerate() {
        let (want_x, want_y) = to_pixel(sample);
        assert!(
            (pixel.0 - want_x).abs() <= 1.0 && (pixel.1 - want_y).abs() <= 1.0,
            "sample {i} {sample:?} drawn at {pixel:?}, not ({want_x}, {want_y})"
        );
    }
    // The whole plotting area lies inside the picture.
    let (width, height) = zeta::export::svg::SIZE;
    for corner in [(t.low, x.low), (t.high, x.high)] {
        let (px, py) = to_pixel(corner);
        assert!((0.0..=f64::from(width)).contains(&px), "{corner:?} → {px}");
        assert!((0.0..=f64::from(height)).contains(&py), "{corner:?} → {py}");
    }
}

/// A colour as plotters writes it in SVG: `#B4B4B4`.
fn hex(colour: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", colour.0, colour.1, colour.2)
}

/// What an exported SVG draws, in its own pixels: the frame of the
/// plotting area, the legend's box, and every line of width 2 (the curves
/// and the markers' crosses) but the legend's own samples.
struct Drawn {
    frame: Rect,
    legend: Option<Rect>,
    lines: Vec<Vec<(f64, f64)>>,
}

fn rect(node: Node) -> Rect {
    let number = |name: &str| -> f64 { node.attribute(name).unwrap().parse().unwrap() };
    Rect::new(number("x"), number("y"), number("width"), number("height"))
}

fn drawn(text: &str, what: &str) -> Drawn {
    let svg = Document::parse(text).unwrap_or_else(|e| panic!("{what}: {e}"));
    let outline = |colour: String| {
        svg.descendants()
            .filter(|n| n.has_tag_name("rect") && n.attribute("fill") == Some("none"))
            .find(|n| n.attribute("stroke") == Some(colour.as_str()))
            .map(rect)
    };
    let frame = outline(hex(FRAME)).unwrap_or_else(|| panic!("{what}: no frame"));
    let legend = outline(hex(LEGEND_BORDER));
    let lines = svg
        .descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke-width") == Some("2"))
        .map(points)
        .filter(|line| !legend.is_some_and(|box_| line.iter().all(|&p| box_.contains(p))))
        .collect();
    Drawn {
        frame,
        legend,
        lines,
    }
}

/// A worked example as its lesson gives it to the plots.
struct Worked {
    model: Example,
    values: Vec<(String, f64)>,
    params: Params,
    options: TimePlot,
}

impl Worked {
    fn of(
        model: Example,
        named: &[(&str, f64)],
        dynamics: &impl Dynamics,
        options: TimePlot,
    ) -> Worked {
        Worked {
            model,
            values: named.iter().map(|&(n, v)| (n.to_string(), v)).collect(),
            params: dynamics.linear_model(),
            options,
        }
    }
}

/// The figures a report can take: every kind of plot (the five of a theory
/// lesson, the two of a worked example, the lab's record) at systems from
/// every regime, with a step's band and instant, and titled as exported.
fn report_figures() -> Vec<(String, Figure)> {
    let mut figures = Vec::new();
    let with = |c: f64, x0: f64, v0: f64| Params {
        c,
        x0,
        v0,
        ..Params::REFERENCE
    };
    let systems = [
        with(0.5, 0.1, 10.0),
        with(0.0, 0.1, 10.0),
        with(4.0, 0.1, 10.0),
        with(8.0, 0.1, 10.0),
        with(400.0, 0.1, 10.0),
        with(-0.5, 0.1, 10.0),
        with(0.5, 0.0, -10.0),
        with(2.0, 0.1, 0.0),
    ];
    let band = TimePlot {
        band: Some(0.05),
        at: Some(1.0),
        span: None,
    };
    for params in &systems {
        for options in [TimePlot::default(), band] {
            let input = PlotInput {
                options,
                ..PlotInput::theory(params)
            };
            for kind in PlotKind::ALL {
                let name = format!(
                    "{} c = {} x0 = {} {options:?}",
                    kind.name(),
                    params.c,
                    params.x0
                );
                figures.push((name, kinds::figure(kind, &input, SAMPLES)));
            }
        }
    }
    let pendulum = |c: f64, theta0: f64| SpringPendulum {
        c,
        theta0,
        ..SpringPendulum::TUTORIAL
    };
    let tutorial_band = TimePlot {
        band: Some(0.0035),
        at: Some(3.0),
        span: None,
    };
    let light_wheel = Bicycle {
        c1: 50.0,
        ..Bicycle::TUTORIAL
    };
    let examples = [
        Worked::of(
            Example::SpringPendulum,
            &pendulum(21.08, 0.175).named(),
            &pendulum(21.08, 0.175),
            tutorial_band,
        ),
        Worked::of(
            Example::SpringPendulum,
            &pendulum(0.0, 1.0).named(),
            &pendulum(0.0, 1.0),
            TimePlot::default(),
        ),
        Worked::of(
            Example::BicycleSuspension,
            &Bicycle::TUTORIAL.named(),
            &Bicycle::TUTORIAL,
            TimePlot::default(),
        ),
        Worked::of(
            Example::BicycleSuspension,
            &light_wheel.named(),
            &light_wheel,
            TimePlot::default(),
        ),
    ];
    for example in &examples {
        for kind in PlotKind::MODEL {
            for time in [0.0, 0.7] {
                let input = PlotInput {
                    params: &example.params,
                    values: &example.values,
                    options: example.options,
                    model: Some(example.model),
                    time,
                    record: None,
                };
                let name = format!(
                    "{} {} c = {} t = {time}",
                    kind.name(),
                    example.model.name(),
                    example.params.c
                );
                figures.push((name, kinds::figure(kind, &input, SAMPLES)));
            }
        }
    }
    let response = Response::new(&Params::REFERENCE);
    let time: Vec<f64> = (0..400).map(|i| f64::from(i) * 0.005).collect();
    let record = Record {
        signal: time.iter().map(|&t| 12.5 + 100.0 * response.x(t)).collect(),
        time,
        signal_name: Some("x_mm".to_string()),
    };
    let trace = kinds::record_trace(&record);
    for picks in [&[][..], &[12, 75, 138, 201][..]] {
        let input = PlotInput {
            record: Some(RecordPlot {
                record: &record,
                trace: &trace,
                rest: 12.5,
                cursor: 60,
                picks,
            }),
            ..PlotInput::theory(&Params::REFERENCE)
        };
        let name = format!("record with picks {picks:?}");
        figures.push((name, kinds::figure(PlotKind::Record, &input, SAMPLES)));
    }
    figures
}

fn export(figure: &Figure) -> String {
    let title = [
        "a plot of m·ẍ + c·ẋ + k·x = 0".to_string(),
        zeta::export::theory_parameters_line(&Params::REFERENCE),
    ];
    zeta::export::svg::svg(figure, &title).expect("an SVG")
}

/// Each axis is padded by 5 % as matplotlib's are: every point of every
/// curve and every marker's cross lies inside the frame, none on it (the
/// roots used to sit on the right edge, the data touched it everywhere).
#[test]
fn no_curve_point_or_marker_lies_on_the_frame_of_any_plot() {
    let figures = report_figures();
    let kinds: std::collections::BTreeSet<&str> = figures
        .iter()
        .map(|(name, _)| name.split(' ').next().unwrap())
        .collect();
    assert_eq!(kinds.len(), 8, "every kind of plot: {kinds:?}");
    for (name, figure) in &figures {
        let drawn = drawn(&export(figure), name);
        let inside = drawn.frame.grown(-2.0);
        assert!(!drawn.lines.is_empty(), "{name}: nothing drawn");
        for line in &drawn.lines {
            for &point in line {
                assert!(
                    inside.holds_inside(point),
                    "{name}: {point:?} on or outside the frame {:?}",
                    drawn.frame
                );
            }
        }
    }
}

/// The legend goes where no curve runs (the energy plot's "dissipated"
/// curve ran under its upper right corner), or beside the axes when every
/// place inside is taken.
#[test]
fn no_curve_segment_runs_under_the_legend_of_any_plot() {
    for (name, figure) in &report_figures() {
        let drawn = drawn(&export(figure), name);
        let named = figure.curves.iter().any(|c| !c.label.is_empty());
        let Some(legend) = drawn.legend else {
            assert!(!named, "{name}: no legend");
            continue;
        };
        for line in &drawn.lines {
            for pair in line.windows(2) {
                assert!(
                    !legend.crosses(pair[0], pair[1]),
                    "{name}: {pair:?} under the legend {legend:?}"
                );
            }
        }
        let (width, height) = zeta::export::svg::SIZE;
        let picture = Rect::new(0.0, 0.0, f64::from(width), f64::from(height));
        assert!(
            picture.contains((legend.left, legend.top))
                && picture.contains((legend.right, legend.bottom))
        );
        let in_frame = drawn.frame.contains((legend.left, legend.top))
            && drawn.frame.contains((legend.right, legend.bottom));
        assert!(
            in_frame || legend.left > drawn.frame.right,
            "{name}: {legend:?} across the frame"
        );
    }
}

/// A `viewBox` and no fixed size: the picture fills its container (a
/// 900 px column shows all of it, scaled) at its own aspect ratio.
#[test]
fn the_svg_scales_to_its_container() {
    let text = success(&["plot", "--format", "svg"]);
    let svg = Document::parse(&text).unwrap();
    let root = svg.root_element();
    assert_eq!(root.attribute("viewBox"), Some("0 0 960 600"));
    assert_eq!(
        (root.attribute("width"), root.attribute("height")),
        (None, None)
    );
}

#[test]
fn the_text_chart_stays_as_it_was_and_refuses_other_kinds() {
    assert_eq!(
        success(&["plot"]),
        success(&["plot", "--format", "text", "--kind", "response"])
    );
    assert!(success(&["plot"]).starts_with("x(t) in m for t from 0 to"));
    let message = bad(&["plot", "--kind", "roots"]);
    assert!(
        message.contains("--kind") && message.contains("--format svg"),
        "{message}"
    );
    let message = bad(&["plot", "--format", "png"]);
    assert!(message.contains("png"), "{message}");
    let message = bad(&["plot", "--format", "svg", "--m", "-1"]);
    assert!(message.contains("--m"), "{message}");
}

#[test]
fn solve_as_markdown_is_a_table_of_quantities_with_units_and_the_closed_form() {
    let text = success(&["solve", "--format", "markdown"]);
    insta::assert_snapshot!("solve-markdown", text);
    // Overdamped: no ωd, two real exponentials.
    let text = success(&["solve", "--format", "markdown", "--c", "8"]);
    assert!(
        text.contains("| damping ratio c/c_cr | ζ | 2.000 |  |\n"),
        "{text}"
    );
    assert!(
        text.contains("| the motion does not oscillate | ωd | none |  |\n"),
        "{text}"
    );
    assert!(
        text.contains("| stiffness | k | 40.000 | N/m |\n"),
        "{text}"
    );
    assert!(text.contains("Regime: **overdamped**"), "{text}");
    assert!(
        text.contains("```text\nx(t) = a1·e^(λ1·t) + a2·e^(λ2·t)"),
        "{text}"
    );
    // Every table row has as many cells as its header.
    for line in text.lines().filter(|l| l.starts_with('|')) {
        let cells = line.replace("\\|", "").matches('|').count();
        assert!(cells == 5 || cells == 3, "{line}");
    }
}

#[test]
fn solve_json_is_also_format_json_and_the_two_do_not_mix() {
    assert_eq!(
        success(&["solve", "--json"]),
        success(&["solve", "--format", "json"])
    );
    let message = bad(&["solve", "--json", "--format", "markdown"]);
    assert!(
        message.contains("--json") && message.contains("--format"),
        "{message}"
    );
}

/// The commands of `zeta`, from its own definition (`help` has no page).
fn commands() -> Vec<String> {
    use clap::CommandFactory;
    zeta::cli::Cli::command()
        .get_subcommands()
        .map(|c| c.get_name().to_string())
        .filter(|name| name != "help")
        .collect()
}

#[test]
fn completions_are_generated_for_every_shell_with_every_command() {
    let commands = commands();
    assert!(commands.len() >= 10, "{commands:?}");
    for shell in ["bash", "zsh", "fish", "powershell"] {
        let script = success(&["completions", shell]);
        for command in &commands {
            assert!(script.contains(command.as_str()), "{shell}: no {command}");
        }
        for option in ["export-dir", "format", "kind"] {
            assert!(script.contains(option), "{shell}: no {option}");
        }
    }
    assert!(success(&["completions", "bash"]).contains("complete -F _zeta"));
    assert!(success(&["completions", "fish"]).starts_with("# Print an optspec"));
    let message = bad(&["completions", "tcsh"]);
    assert!(message.contains("tcsh"), "{message}");
}

#[test]
fn the_man_page_lists_every_command_and_each_has_its_own() {
    let page = success(&["man"]);
    assert!(page.contains(".TH zeta 1"), "{page}");
    // ASCII with groff's escapes for ζ, ω, →, ·: no formatter warns, whatever
    // encoding it assumes (`groff -man -Tutf8 -ww` is silent on every page).
    assert!(page.is_ascii() && page.contains("\\[u03B6]"), "{page}");
    for command in commands() {
        let roff_name = format!("zeta\\-{}(1)", command.replace('-', "\\-"));
        assert!(page.contains(&roff_name), "no {roff_name} in zeta(1)");
        let own = success(&["man", &command]);
        assert!(own.contains(&format!(".TH zeta-{command} 1")), "{command}");
        assert!(own.is_ascii(), "{command}: {own}");
    }
    assert!(!page.contains("zeta\\-help"), "help has no page");
    let dir = tempfile::tempdir().expect("a temporary directory");
    let out = dir.path().to_str().expect("a UTF-8 path");
    success(&["man", "--out-dir", out]);
    for name in
        std::iter::once("zeta".to_string()).chain(commands().iter().map(|c| format!("zeta-{c}")))
    {
        let file = std::fs::read_to_string(dir.path().join(format!("{name}.1")))
            .unwrap_or_else(|e| panic!("no {name}.1: {e}"));
        assert!(file.is_ascii() && file.contains(".TH "), "{name}.1");
    }
    let message = bad(&["man", "nope"]);
    assert!(
        message.contains("'nope'") && message.contains("solve"),
        "{message}"
    );
    let missing = dir.path().join("missing");
    let message = bad(&["man", "--out-dir", missing.to_str().unwrap()]);
    assert!(message.contains("--out-dir"), "{message}");
}

#[test]
fn cargo_install_builds_the_binary_the_readme_names() {
    let root = env!("CARGO_MANIFEST_DIR");
    let manifest: toml::Table = std::fs::read_to_string(format!("{root}/Cargo.toml"))
        .expect("Cargo.toml")
        .parse()
        .expect("valid TOML");
    let bins = manifest["bin"].as_array().expect("[[bin]]");
    assert_eq!(bins.len(), 1, "cargo install puts one binary on the PATH");
    assert_eq!(bins[0]["name"].as_str(), Some("zeta"));
    let path = bins[0]["path"].as_str().expect("a path");
    assert!(std::path::Path::new(root).join(path).is_file(), "{path}");
    assert_eq!(manifest["package"]["default-run"].as_str(), Some("zeta"));
    let readme = std::fs::read_to_string(format!("{root}/README.md")).expect("README.md");
    for line in [
        "cargo install --path .",
        "~/.cargo/bin/zeta",
        "zeta completions bash",
        "zeta man --out-dir",
    ] {
        assert!(readme.contains(line), "README: no {line:?}");
    }
}
