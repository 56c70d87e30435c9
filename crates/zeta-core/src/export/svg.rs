//! A [`Figure`] as an SVG picture for a report, drawn with plotters' SVG
//! backend: the same curves, guides and markers the workbook draws, on
//! axes with units, with a legend and a title of one line or more. As
//! matplotlib draws a figure: the data ranges padded by 5 % (nothing
//! touches the frame), a frame around the plotting area, the legend where
//! no curve runs (else beside the axes), labels turned to stay inside, and
//! a `viewBox` without a fixed size, so the picture scales to its container.

use std::borrow::Cow;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::placement::{self, Obstacles, Rect, Side};
use crate::format::compact;
use crate::ui::plot::figure::{Curve, Figure, GuideLine, Range, Stroke};
use crate::ui::theme::Series;

/// The picture's size in the units of its `viewBox` (pixels at 100 %).
pub const SIZE: (u32, u32) = (960, 600);
/// Each axis's range is widened by this fraction of its span on both sides
/// (matplotlib's default margin), so that no curve runs on the frame.
pub const PADDING: f64 = 0.05;
/// The frame drawn around the plotting area.
pub const FRAME: RGBColor = RGBColor(80, 80, 80);
/// The border of the legend's box.
pub const LEGEND_BORDER: RGBColor = RGBColor(180, 180, 180);
/// Half the size of a marker's cross, px.
pub const MARKER_SIZE: i32 = 6;
/// The height of one title line, px.
const TITLE_LINE: u32 = 24;
const MARGIN: u32 = 16;
/// Room for the tick labels and the axis titles, px.
const X_LABEL_AREA: u32 = 48;
const Y_LABEL_AREA: u32 = 88;
const FONT: &str = "sans-serif";
const LINE_WIDTH: u32 = 2;
/// Font sizes as plotters takes them (it writes `font-size` as size/1.24).
const LABEL_FONT: f64 = 13.0;
const LEGEND_FONT: f64 = 14.0;
/// The legend's inner padding, the height of an entry and the length of
/// its line sample, px; the gap between the frame and an outside legend.
const LEGEND_PADDING: f64 = 8.0;
const LEGEND_ROW: f64 = 20.0;
const LEGEND_SAMPLE: f64 = 24.0;
const LEGEND_GAP: f64 = 12.0;

/// The colour of a curve on white paper (the terminal's colours are for a
/// dark background; the dash patterns still tell curves apart in grey).
fn colour(series: Series) -> RGBColor {
    match series {
        Series::Primary | Series::Underdamped => RGBColor(31, 119, 180),
        Series::Secondary => RGBColor(148, 103, 189),
        Series::Guide => RGBColor(110, 110, 110),
        Series::Critical => RGBColor(44, 160, 44),
        Series::Overdamped => RGBColor(255, 127, 14),
        Series::Kinetic => RGBColor(214, 39, 40),
        Series::Potential => RGBColor(23, 190, 207),
        Series::Total => RGBColor(0, 0, 0),
        Series::Dissipated => RGBColor(140, 86, 75),
        Series::Marker => RGBColor(214, 39, 40),
    }
}

/// The dash and gap of a stroke, px; `None` for a solid line.
fn dashes(stroke: Stroke) -> Option<(u32, u32)> {
    match stroke {
        Stroke::Solid => None,
        Stroke::Dashed => Some((10, 6)),
        Stroke::Dotted => Some((3, 4)),
        Stroke::Sparse => Some((3, 10)),
    }
}

/// `figure` as an SVG document, `title` one line each above the plot.
/// Drawing into a string cannot fail for want of room or a file; an error
/// here is plotters' own, as text.
pub fn svg(figure: &Figure, title: &[String]) -> Result<String, String> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, SIZE).into_drawing_area();
        draw(&root, figure, title).map_err(|error| format!("cannot draw the plot: {error}"))?;
        root.present()
            .map_err(|error| format!("cannot draw the plot: {error}"))?;
    }
    Ok(scalable(out))
}

/// The document with its fixed `width` and `height` left out, so that the
/// `viewBox` alone sizes it: it fills its container (a browser window, a
/// report's column) at the picture's aspect ratio.
fn scalable(document: String) -> String {
    let fixed = format!("<svg width=\"{}\" height=\"{}\" ", SIZE.0, SIZE.1);
    match document.strip_prefix(&fixed) {
        Some(rest) => format!("<svg {rest}"),
        None => document,
    }
}

/// `text` without the characters XML 1.0 forbids (controls other than tab,
/// line feed and carriage return, U+FFFE and U+FFFF), which a lesson file
/// or a record's header could carry: a document with one is not XML.
pub fn xml_text(text: &str) -> Cow<'_, str> {
    let allowed = |c: char| !matches!(c, '\u{0}'..='\u{8}' | '\u{b}' | '\u{c}' | '\u{e}'..='\u{1f}' | '\u{fffe}' | '\u{ffff}');
    if text.chars().all(allowed) {
        Cow::Borrowed(text)
    } else {
        Cow::Owned(text.chars().filter(|&c| allowed(c)).collect())
    }
}

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type Chart<'a> = ChartContext<'a, SVGBackend<'a>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type Failure<'a> = DrawingAreaErrorKind<<SVGBackend<'a> as DrawingBackend>::ErrorType>;

fn draw<'a>(root: &Area<'a>, figure: &Figure, title: &[String]) -> Result<(), Failure<'a>> {
    root.fill(&WHITE)?;
    let title_height = TITLE_LINE * title.len() as u32 + MARGIN / 2;
    let (header, body) = root.split_vertically(title_height);
    for (i, line) in title.iter().enumerate() {
        let style = TextStyle::from((FONT, if i == 0 { 18 } else { 14 }).into_font())
            .pos(Pos::new(HPos::Center, VPos::Top));
        let y = (MARGIN / 2 + TITLE_LINE * i as u32) as i32;
        header.draw(&Text::new(xml_text(line), (SIZE.0 as i32 / 2, y), style))?;
    }
    let legend = Legend::of(figure);
    let mut chart = build(&body, figure, 0.0)?;
    let mut labels = labels(&chart, figure);
    let mut legend_box = None;
    if let Some(legend) = &legend {
        let inside = placement::free_place(
            &plot_rect(&chart),
            legend.size,
            &obstacles(&chart, figure, &labels),
        );
        legend_box = Some(match inside {
            Some(place) => place,
            None => {
                // Nowhere free inside: beside the axes, which make room.
                chart = build(&body, figure, legend.size.0 + LEGEND_GAP)?;
                labels = self::labels(&chart, figure);
                let area = plot_rect(&chart);
                Rect::new(
                    area.right + LEGEND_GAP,
                    area.top,
                    legend.size.0,
                    legend.size.1,
                )
            }
        });
    }
    let (x, y) = axis_ranges(&chart);
    let (x_label, y_label) = (tick_label(x), tick_label(y));
    chart
        .configure_mesh()
        .x_desc(xml_text(&figure.x_axis.title()))
        .y_desc(xml_text(&figure.y_axis.title()))
        .x_label_formatter(&x_label)
        .y_label_formatter(&y_label)
        .axis_desc_style((FONT, 15))
        .label_style((FONT, LABEL_FONT))
        .bold_line_style(RGBColor(220, 220, 220))
        .light_line_style(RGBColor(242, 242, 242))
        .draw()?;
    let guide_style = ShapeStyle::from(&colour(Series::Guide)).stroke_width(1);
    for guide in &figure.guides {
        let (from, to) = match guide.line {
            GuideLine::Horizontal(v) if y.contains(v) => ((x.low, v), (x.high, v)),
            GuideLine::Vertical(v) if x.contains(v) => ((v, y.low), (v, y.high)),
            _ => continue,
        };
        chart.draw_series(DashedLineSeries::new([from, to], 4, 4, guide_style))?;
    }
    // The first curve is the most important: drawn last, on top.
    for curve in figure.curves.iter().rev() {
        draw_curve(&mut chart, curve)?;
    }
    let marker_style = ShapeStyle::from(&colour(Series::Marker)).stroke_width(LINE_WIDTH);
    for marker in &figure.markers {
        chart.draw_series([Cross::new((marker.x, marker.y), MARKER_SIZE, marker_style)])?;
    }
    for label in &labels {
        label.draw(root)?;
    }
    let frame = plot_rect(&chart);
    root.draw(&Rectangle::new(
        [
            (frame.left as i32, frame.top as i32),
            (frame.right as i32, frame.bottom as i32),
        ],
        ShapeStyle::from(&FRAME).stroke_width(1),
    ))?;
    if let (Some(legend), Some(place)) = (legend, legend_box) {
        legend.draw(root, place)?;
    }
    Ok(())
}

/// The chart on `body`, `legend_room` px narrower on the right, over the
/// figure's padded ranges.
fn build<'a>(body: &Area<'a>, figure: &Figure, legend_room: f64) -> Result<Chart<'a>, Failure<'a>> {
    let (width, height) = plot_size(body.dim_in_pixel(), legend_room);
    let (x, y) = ranges(figure, width, height);
    ChartBuilder::on(body)
        .margin(MARGIN)
        .margin_right(MARGIN + legend_room.round() as u32)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(x.low..x.high, y.low..y.high)
}

/// The chart's axis ranges.
fn axis_ranges(chart: &Chart) -> (Range, Range) {
    let (x, y) = (chart.x_range(), chart.y_range());
    (Range::new(x.start, x.end), Range::new(y.start, y.end))
}

/// The plotting area in the picture's pixels.
fn plot_rect(chart: &Chart) -> Rect {
    let (x, y) = chart.plotting_area().get_pixel_range();
    Rect {
        left: f64::from(x.start),
        top: f64::from(y.start),
        right: f64::from(x.end - 1),
        bottom: f64::from(y.end - 1),
    }
}

/// Where `point` is drawn, px.
fn pixel(chart: &Chart, point: (f64, f64)) -> (f64, f64) {
    let (x, y) = chart.backend_coord(&point);
    (f64::from(x), f64::from(y))
}

/// A text in the picture's pixels, beside its anchor.
struct Label {
    text: String,
    anchor: (f64, f64),
    side: Side,
    size: f64,
    colour: RGBColor,
}

impl Label {
    /// `text` beside `anchor` (px), turned to stay inside `area`.
    fn beside(text: &str, anchor: (f64, f64), area: &Rect, size: f64, colour: RGBColor) -> Label {
        let side = placement::inside_side(area, anchor, text_size(text, size));
        Label {
            text: xml_text(text).into_owned(),
            anchor,
            side,
            size,
            colour,
        }
    }

    fn bounds(&self) -> Rect {
        placement::text_box(self.anchor, text_size(&self.text, self.size), self.side)
    }

    fn draw<'a>(&self, root: &Area<'a>) -> Result<(), Failure<'a>> {
        let (h, v) = match self.side {
            Side::RightAbove => (HPos::Left, VPos::Bottom),
            Side::LeftAbove => (HPos::Right, VPos::Bottom),
            Side::RightBelow => (HPos::Left, VPos::Top),
            Side::LeftBelow => (HPos::Right, VPos::Top),
        };
        let style = TextStyle::from((FONT, self.size).into_font())
            .color(&self.colour)
            .pos(Pos::new(h, v));
        let at = (self.anchor.0.round() as i32, self.anchor.1.round() as i32);
        root.draw(&Text::new(self.text.as_str(), at, style))
    }
}

/// The labels of the guides in range (at the right end of a horizontal
/// line, at the top of a vertical one) and of the markers (beside the
/// cross), each inside the plotting area.
fn labels(chart: &Chart, figure: &Figure) -> Vec<Label> {
    let area = plot_rect(chart);
    let (x, y) = axis_ranges(chart);
    let guide_colour = colour(Series::Guide);
    let guides = figure.guides.iter().filter_map(|guide| {
        let text = guide.label.as_deref()?;
        let anchor = match guide.line {
            GuideLine::Horizontal(v) if y.contains(v) => {
                let (px, py) = pixel(chart, (x.high, v));
                (px - text_size(text, LABEL_FONT).0 - 4.0, py - 2.0)
            }
            GuideLine::Vertical(v) if x.contains(v) => {
                let (px, py) = pixel(chart, (v, y.high));
                (px + 4.0, py + 4.0)
            }
            _ => return None,
        };
        Some(Label::beside(text, anchor, &area, LABEL_FONT, guide_colour))
    });
    let markers = figure.markers.iter().map(|marker| {
        let (px, py) = pixel(chart, (marker.x, marker.y));
        let offset = f64::from(MARKER_SIZE) / 2.0 + 2.0;
        let anchor = (px + offset, py - offset);
        let mut label = Label::beside(&marker.label, anchor, &area, LEGEND_FONT, BLACK);
        if matches!(label.side, Side::LeftAbove | Side::LeftBelow) {
            // On the left of the cross, not over it.
            label.anchor.0 = px - offset;
        }
        label
    });
    guides.chain(markers).collect()
}

/// Every curve piece in pixels, and the boxes of the markers and labels.
fn obstacles(chart: &Chart, figure: &Figure, labels: &[Label]) -> Obstacles {
    let paths = figure
        .curves
        .iter()
        .flat_map(|curve| pieces(&curve.points))
        .map(|piece| piece.iter().map(|&p| pixel(chart, p)).collect())
        .collect();
    let crosses = figure.markers.iter().map(|marker| {
        let (px, py) = pixel(chart, (marker.x, marker.y));
        let half = f64::from(MARKER_SIZE);
        Rect::new(px - half, py - half, 2.0 * half, 2.0 * half)
    });
    Obstacles {
        paths,
        boxes: crosses.chain(labels.iter().map(Label::bounds)).collect(),
    }
}

/// The legend: a line sample and the name of each named curve, in the
/// figure's order, in a box of `size` px.
struct Legend<'f> {
    curves: Vec<&'f Curve>,
    size: (f64, f64),
}

impl<'f> Legend<'f> {
    /// The legend of `figure`'s named curves; `None` without any.
    fn of(figure: &'f Figure) -> Option<Legend<'f>> {
        let curves: Vec<&Curve> = figure
            .curves
            .iter()
            .filter(|c| !c.label.is_empty())
            .collect();
        let widest = curves
            .iter()
            .map(|c| text_size(&c.label, LEGEND_FONT).0)
            .fold(0.0, f64::max);
        let size = (
            2.0 * LEGEND_PADDING + LEGEND_SAMPLE + LEGEND_PADDING + widest,
            2.0 * LEGEND_PADDING + LEGEND_ROW * curves.len() as f64,
        );
        (!curves.is_empty()).then_some(Legend { curves, size })
    }

    fn draw<'a>(&self, root: &Area<'a>, place: Rect) -> Result<(), Failure<'a>> {
        let corners = [
            (place.left.round() as i32, place.top.round() as i32),
            (place.right.round() as i32, place.bottom.round() as i32),
        ];
        root.draw(&Rectangle::new(corners, WHITE.mix(0.85).filled()))?;
        root.draw(&Rectangle::new(corners, ShapeStyle::from(&LEGEND_BORDER)))?;
        for (i, curve) in self.curves.iter().enumerate() {
            let y = place.top + LEGEND_PADDING + LEGEND_ROW * (i as f64 + 0.5);
            let x = place.left + LEGEND_PADDING;
            let sample = [
                (x.round() as i32, y.round() as i32),
                ((x + LEGEND_SAMPLE).round() as i32, y.round() as i32),
            ];
            let style = ShapeStyle::from(&colour(curve.series)).stroke_width(LINE_WIDTH);
            match dashes(curve.stroke) {
                None => root.draw(&PathElement::new(sample, style))?,
                Some((on, off)) => root.draw(&DashedPathElement::new(
                    sample,
                    on / 2 + 1,
                    off / 2 + 1,
                    style,
                ))?,
            }
            let text = TextStyle::from((FONT, LEGEND_FONT).into_font())
                .pos(Pos::new(HPos::Left, VPos::Center));
            let at = (
                (x + LEGEND_SAMPLE + LEGEND_PADDING).round() as i32,
                y.round() as i32,
            );
            root.draw(&Text::new(xml_text(&curve.label), at, text))?;
        }
        Ok(())
    }
}

/// An estimate of the (width, height) in px of `text` at plotters' font
/// `size`: 0.6 em a character, one em high, em = size/1.24 as the SVG
/// backend writes it (the viewer picks the glyphs; this errs wide).
fn text_size(text: &str, size: f64) -> (f64, f64) {
    let em = size / 1.24;
    (0.6 * em * text.chars().count() as f64, em)
}

/// One curve, piece by piece (a non-finite point breaks it).
fn draw_curve<'a>(chart: &mut Chart<'a>, curve: &Curve) -> Result<(), Failure<'a>> {
    let style = ShapeStyle::from(&colour(curve.series)).stroke_width(LINE_WIDTH);
    // A lone point is no line.
    for piece in pieces(&curve.points).filter(|piece| piece.len() >= 2) {
        let points = piece.iter().copied();
        match dashes(curve.stroke) {
            None => chart.draw_series(LineSeries::new(points, style))?,
            Some((on, off)) => chart.draw_series(DashedLineSeries::new(points, on, off, style))?,
        };
    }
    Ok(())
}

/// The runs of finite points of `points` that non-finite ones separate.
pub fn pieces(points: &[(f64, f64)]) -> impl Iterator<Item = &[(f64, f64)]> {
    points
        .split(|(x, y)| !(x.is_finite() && y.is_finite()))
        .filter(|piece| !piece.is_empty())
}

/// A tick's label on an axis over `range`: plotters adds up its ticks, so a
/// tick at 0 may come as −1.1e-16; anything that close to 0 is written 0.
fn tick_label(range: Range) -> impl Fn(&f64) -> String {
    let tiny = range.span().abs() * 1e-9;
    move |&value| compact(if value.abs() <= tiny { 0.0 } else { value })
}

/// The plotting area inside a body of `(width, height)` px: less the margins,
/// the label areas and `legend_room` on the right.
fn plot_size((width, height): (u32, u32), legend_room: f64) -> (f64, f64) {
    let room = 2 * MARGIN + Y_LABEL_AREA + legend_room.round() as u32;
    let width = width.saturating_sub(room);
    let height = height.saturating_sub(2 * MARGIN + X_LABEL_AREA);
    (f64::from(width.max(1)), f64::from(height.max(1)))
}

/// `range` widened by [`PADDING`] of its span on each side.
fn padded(range: Range) -> Range {
    let pad = PADDING * range.span();
    Range::new(range.low - pad, range.high + pad)
}

/// The figure's ranges, padded; for an equal aspect the narrower one
/// widened about its middle so that one unit is as long on both axes of a
/// `width` × `height` plot.
fn ranges(figure: &Figure, width: f64, height: f64) -> (Range, Range) {
    let (x, y) = (padded(figure.x_axis.range), padded(figure.y_axis.range));
    if !figure.equal_aspect {
        return (x, y);
    }
    let (x_per_px, y_per_px) = (x.span() / width, y.span() / height);
    let widen = |range: Range, span: f64| {
        let middle = range.low + range.span() / 2.0;
        Range::new(middle - span / 2.0, middle + span / 2.0)
    };
    if x_per_px > y_per_px {
        (x, widen(y, x_per_px * height))
    } else {
        (widen(x, y_per_px * width), y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::plot::figure::{Axis, Guide, Marker};

    fn figure(curves: Vec<Curve>, equal_aspect: bool) -> Figure {
        Figure {
            x_axis: Axis::new("Re λ", "1/s", Range::new(-4.0, 0.0)),
            y_axis: Axis::new("Im λ", "1/s", Range::new(-1.0, 1.0)),
            curves,
            guides: vec![
                Guide::horizontal(0.0),
                Guide::vertical(5.0).labelled("outside"),
            ],
            markers: vec![Marker::new(-1.0, 0.5, "λ1")],
            equal_aspect,
            caption: String::new(),
        }
    }

    #[test]
    fn ranges_are_padded_and_an_equal_aspect_gives_both_axes_one_scale() {
        let close =
            |a: Range, b: Range| (a.low - b.low).abs() < 1e-12 && (a.high - b.high).abs() < 1e-12;
        let (x, y) = ranges(&figure(Vec::new(), true), 800.0, 400.0);
        assert!(
            close(x, Range::new(-4.2, 0.2)),
            "5 % of 4 on each side: {x:?}"
        );
        assert!((x.span() / 800.0 - y.span() / 400.0).abs() < 1e-15);
        assert!((y.low + y.high).abs() < 1e-15, "widened about its middle");
        let (x, y) = ranges(&figure(Vec::new(), false), 800.0, 400.0);
        assert!(close(x, Range::new(-4.2, 0.2)) && close(y, Range::new(-1.1, 1.1)));
    }

    #[test]
    fn text_that_xml_forbids_is_dropped_so_the_document_parses() {
        let hostile =
            |text: &str| format!("{text}\u{1b}[31m\u{0}\u{7}\u{b}\u{fffe}\u{ffff}\u{1f}end");
        let mut figure = figure(
            vec![Curve::new(
                &hostile("ζ=0.125 underdamped"),
                Series::Primary,
                Stroke::Solid,
                vec![(-3.0, 0.0), (-1.0, 0.5)],
            )],
            false,
        );
        figure.x_axis.label = hostile("Re λ");
        figure.markers[0].label = hostile("λ1");
        figure.guides[0] = Guide::horizontal(0.0).labelled(&hostile("zero"));
        let text = svg(
            &figure,
            &[hostile("a title"), "tab\tand line\nfeed".to_string()],
        )
        .unwrap();
        let document = roxmltree::Document::parse(&text).expect("valid XML");
        let texts: Vec<&str> = document
            .descendants()
            .filter_map(|n| n.text())
            .map(str::trim)
            .collect();
        for want in [
            "a title[31mend",
            "ζ=0.125 underdamped[31mend",
            "λ1[31mend",
            "zero[31mend",
            "Re λ[31mend [1/s]",
        ] {
            assert!(texts.contains(&want), "no {want:?} in {texts:?}");
        }
        assert_eq!(xml_text("tab\tand line\nfeed\r"), "tab\tand line\nfeed\r");
        assert!(matches!(xml_text("plain ζ"), Cow::Borrowed(_)));
    }

    #[test]
    fn broken_and_empty_curves_draw_their_pieces_only() {
        let broken = Curve::new(
            "",
            Series::Primary,
            Stroke::Solid,
            vec![
                (-3.0, 0.0),
                (-2.0, 0.5),
                Curve::BREAK,
                (-1.0, f64::INFINITY),
                (0.0, 0.0),
            ],
        );
        let empty = Curve::new("nothing", Series::Guide, Stroke::Dashed, Vec::new());
        let text = svg(&figure(vec![broken, empty], true), &["a title".to_string()]).unwrap();
        let document = roxmltree::Document::parse(&text).unwrap();
        let lines: Vec<&str> = document
            .descendants()
            .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some("#1F77B4"))
            .filter_map(|n| n.attribute("points"))
            .collect();
        assert_eq!(lines.len(), 1, "the lone point is left out: {lines:?}");
        assert_eq!(lines[0].split_whitespace().count(), 2);
        let texts: Vec<&str> = document
            .descendants()
            .filter_map(|n| n.text())
            .map(str::trim)
            .collect();
        assert!(texts.contains(&"a title") && texts.contains(&"nothing") && texts.contains(&"λ1"));
        assert!(
            !texts.contains(&"outside"),
            "a guide outside the range is left out"
        );
    }
}
