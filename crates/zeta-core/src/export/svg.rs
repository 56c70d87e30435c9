//! A [`Figure`] as an SVG picture for a report, drawn with plotters' SVG
//! backend: the same curves, guides and markers the workbook draws, on
//! axes with units, with a legend and a title of one line or more.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::format::compact;
use crate::ui::plot::figure::{Curve, Figure, GuideLine, Range, Stroke};
use crate::ui::theme::Series;

/// The picture's size in pixels.
pub const SIZE: (u32, u32) = (960, 600);
/// The height of one title line, px.
const TITLE_LINE: u32 = 24;
const MARGIN: u32 = 16;
/// Room for the tick labels and the axis titles, px.
const X_LABEL_AREA: u32 = 48;
const Y_LABEL_AREA: u32 = 88;
const FONT: &str = "sans-serif";
const LINE_WIDTH: u32 = 2;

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
    Ok(out)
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
        header.draw(&Text::new(line.as_str(), (SIZE.0 as i32 / 2, y), style))?;
    }
    let (width, height) = plot_size(body.dim_in_pixel());
    let (x, y) = ranges(figure, width, height);
    let mut chart = ChartBuilder::on(&body)
        .margin(MARGIN)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(x.low..x.high, y.low..y.high)?;
    let (x_label, y_label) = (tick_label(x), tick_label(y));
    chart
        .configure_mesh()
        .x_desc(figure.x_axis.title())
        .y_desc(figure.y_axis.title())
        .x_label_formatter(&x_label)
        .y_label_formatter(&y_label)
        .axis_desc_style((FONT, 15))
        .label_style((FONT, 13))
        .bold_line_style(RGBColor(220, 220, 220))
        .light_line_style(RGBColor(242, 242, 242))
        .draw()?;
    let guide_colour = colour(Series::Guide);
    let guide_style = ShapeStyle::from(&guide_colour).stroke_width(1);
    for guide in &figure.guides {
        let (from, to, anchor) = match guide.line {
            GuideLine::Horizontal(v) if y.contains(v) => ((x.low, v), (x.high, v), (x.high, v)),
            GuideLine::Vertical(v) if x.contains(v) => ((v, y.low), (v, y.high), (v, y.high)),
            _ => continue,
        };
        chart.draw_series(DashedLineSeries::new([from, to], 4, 4, guide_style))?;
        if let Some(text) = &guide.label {
            let style = TextStyle::from((FONT, 13).into_font())
                .color(&guide_colour)
                .pos(Pos::new(HPos::Right, VPos::Bottom));
            chart.draw_series([Text::new(text.clone(), anchor, style)])?;
        }
    }
    // The first curve is the most important: drawn last, on top.
    for curve in figure.curves.iter().rev() {
        draw_curve(&mut chart, curve)?;
    }
    let marker_style = ShapeStyle::from(&colour(Series::Marker)).stroke_width(LINE_WIDTH);
    for marker in &figure.markers {
        let at = (marker.x, marker.y);
        chart.draw_series([Cross::new(at, 6, marker_style)])?;
        let style = TextStyle::from((FONT, 14).into_font()).pos(Pos::new(HPos::Left, VPos::Bottom));
        chart.draw_series([Text::new(format!(" {}", marker.label), at, style)])?;
    }
    let named: Vec<&Curve> = figure
        .curves
        .iter()
        .filter(|c| !c.label.is_empty())
        .collect();
    for curve in &named {
        legend_entry(&mut chart, curve)?;
    }
    if !named.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, 14))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .draw()?;
    }
    Ok(())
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

/// The legend's entry of a named curve: a short sample of its line. It
/// belongs to a series of its own that draws nothing, so that the legend
/// lists the curves in the figure's order whatever order they were drawn in.
fn legend_entry<'a>(chart: &mut Chart<'a>, curve: &Curve) -> Result<(), Failure<'a>> {
    let style = ShapeStyle::from(&colour(curve.series)).stroke_width(LINE_WIDTH);
    let dashes = dashes(curve.stroke);
    chart
        .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
        .label(curve.label.as_str())
        .legend(move |(x, y)| {
            let sample = [(x, y), (x + 24, y)];
            match dashes {
                None => PathElement::new(sample, style).into_dyn(),
                Some((on, off)) => {
                    DashedPathElement::new(sample, on / 2 + 1, off / 2 + 1, style).into_dyn()
                }
            }
        });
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

/// The plotting area inside a body of `(width, height)` px: less the margins
/// and the label areas.
fn plot_size((width, height): (u32, u32)) -> (f64, f64) {
    let width = width.saturating_sub(2 * MARGIN + Y_LABEL_AREA);
    let height = height.saturating_sub(2 * MARGIN + X_LABEL_AREA);
    (f64::from(width.max(1)), f64::from(height.max(1)))
}

/// The figure's ranges; for an equal aspect the narrower one widened about
/// its middle so that one unit is as long on both axes of a `width` ×
/// `height` plot.
fn ranges(figure: &Figure, width: f64, height: f64) -> (Range, Range) {
    let (x, y) = (figure.x_axis.range, figure.y_axis.range);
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
    fn an_equal_aspect_gives_both_axes_one_scale() {
        let (x, y) = ranges(&figure(Vec::new(), true), 800.0, 400.0);
        assert_eq!(x, Range::new(-4.0, 0.0));
        assert_eq!(x.span() / 800.0, y.span() / 400.0);
        assert_eq!(y.low + y.high, 0.0, "widened about its middle");
        let (x, y) = ranges(&figure(Vec::new(), false), 800.0, 400.0);
        assert_eq!((x, y), (Range::new(-4.0, 0.0), Range::new(-1.0, 1.0)));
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
