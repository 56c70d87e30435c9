//! A plot as plain data: two axes, curves, guide lines and markers. Figures
//! are built by the pure functions of [`super::kinds`] and drawn by
//! [`super::render`]; nothing here depends on the terminal, so every figure
//! can be tested as numbers and labels.

use crate::lesson::giveaway::Giveaway;
use crate::ui::theme::Series;

/// Everything one plot shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub x_axis: Axis,
    pub y_axis: Axis,
    /// In order of importance: the legend lists them in this order and the
    /// first is drawn last, on top of the others.
    pub curves: Vec<Curve>,
    /// Straight reference lines across the whole plot (zero lines, bands, instants).
    pub guides: Vec<Guide>,
    /// Single points drawn with a distinct glyph (× or X) and their label.
    pub markers: Vec<Marker>,
    /// One unit on x is drawn as long as one unit on y (the complex plane).
    pub equal_aspect: bool,
    /// A line of text in the header, before the legend (a readout, the
    /// animation's clock); empty for none.
    pub caption: String,
}

impl Figure {
    /// The figure with every number of its text (axis names and units,
    /// legend, guide and marker labels, caption) that shows a hidden value
    /// read `?`, by the rule of [`Giveaway::mask`]. The points stay: they
    /// are the curve itself.
    pub fn masked(self, giveaway: &Giveaway) -> Figure {
        self.masked_by(&|text| giveaway.mask(text))
    }

    /// The figure with `mask` applied to every text it carries (see
    /// [`Figure::masked`]).
    pub fn masked_by(mut self, mask: &dyn Fn(&str) -> String) -> Figure {
        let mask = |text: &mut String| *text = mask(text);
        for axis in [&mut self.x_axis, &mut self.y_axis] {
            mask(&mut axis.label);
            mask(&mut axis.unit);
        }
        self.curves.iter_mut().for_each(|c| mask(&mut c.label));
        self.guides
            .iter_mut()
            .filter_map(|g| g.label.as_mut())
            .for_each(mask);
        self.markers.iter_mut().for_each(|m| mask(&mut m.label));
        mask(&mut self.caption);
        self
    }

    /// Whether every number it draws is finite: the axes' ranges, every
    /// point of every curve (a [`Curve::BREAK`] between pieces aside), the
    /// guides and the markers.
    pub fn is_finite(&self) -> bool {
        let range = |axis: &Axis| axis.range.low.is_finite() && axis.range.high.is_finite();
        let point =
            |&(x, y): &(f64, f64)| (x.is_finite() && y.is_finite()) || (x.is_nan() && y.is_nan());
        range(&self.x_axis)
            && range(&self.y_axis)
            && self.curves.iter().all(|c| c.points.iter().all(point))
            && self.guides.iter().all(|g| match g.line {
                GuideLine::Horizontal(v) | GuideLine::Vertical(v) => v.is_finite(),
            })
            && self
                .markers
                .iter()
                .all(|m| m.x.is_finite() && m.y.is_finite())
    }
}

/// An axis: what it measures, in which unit, over which range.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The quantity, e.g. `t` or `Re λ`.
    pub label: String,
    /// Its unit, e.g. `s`, `m/s`, `1/s`.
    pub unit: String,
    pub range: Range,
}

impl Axis {
    pub fn new(label: &str, unit: &str, range: Range) -> Axis {
        Axis {
            label: label.to_string(),
            unit: unit.to_string(),
            range,
        }
    }

    /// `label [unit]`, e.g. `x [m]`.
    pub fn title(&self) -> String {
        format!("{} [{}]", self.label, self.unit)
    }
}

/// A closed interval low ≤ high of finite values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub low: f64,
    pub high: f64,
}

impl Range {
    pub fn new(low: f64, high: f64) -> Range {
        Range { low, high }
    }

    /// high − low.
    pub fn span(&self) -> f64 {
        self.high - self.low
    }

    pub fn contains(&self, value: f64) -> bool {
        self.low <= value && value <= self.high
    }
}

/// The smallest range holding a set of values; non-finite values are ignored.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Bounds {
    extent: Option<(f64, f64)>,
}

impl Bounds {
    /// The bounds widened to hold `value` (unless it is NaN or infinite).
    pub fn with(self, value: f64) -> Bounds {
        if !value.is_finite() {
            return self;
        }
        let extent = match self.extent {
            Some((low, high)) => (low.min(value), high.max(value)),
            None => (value, value),
        };
        Bounds {
            extent: Some(extent),
        }
    }

    /// The bounds widened to hold every value.
    pub fn with_all(self, values: impl IntoIterator<Item = f64>) -> Bounds {
        values.into_iter().fold(self, Bounds::with)
    }

    /// The range, made non-degenerate: a constant v ≠ 0 gets [v − |v|, v + |v|],
    /// zero or no finite value at all gets [−1, 1].
    pub fn range(self) -> Range {
        match self.extent {
            Some((low, high)) if low < high => Range::new(low, high),
            Some((value, _)) if value != 0.0 => {
                Range::new(value - value.abs(), value + value.abs())
            }
            _ => Range::new(-1.0, 1.0),
        }
    }
}

/// One connected curve. A non-finite point (NaN or ±∞) is never drawn and
/// breaks the line, so one curve may consist of several pieces (the ± halves
/// of an envelope, the two branches of a root locus).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Its name in the legend.
    pub label: String,
    /// Its colour (and its glyph in ASCII mode).
    pub series: Series,
    /// Its dash pattern, which tells curves apart without colour.
    pub stroke: Stroke,
    pub points: Vec<(f64, f64)>,
}

impl Curve {
    pub fn new(label: &str, series: Series, stroke: Stroke, points: Vec<(f64, f64)>) -> Curve {
        Curve {
            label: label.to_string(),
            series,
            stroke,
            points,
        }
    }

    /// The point that separates two pieces of one curve.
    pub const BREAK: (f64, f64) = (f64::NAN, f64::NAN);
}

/// How a line is dashed, counted in dots along it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    Solid,
    /// 5 dots on, 3 off.
    Dashed,
    /// Every other dot.
    Dotted,
    /// Every fourth dot.
    Sparse,
}

impl Stroke {
    /// Whether the `n`-th dot along the line is drawn.
    pub fn draws(self, n: usize) -> bool {
        match self {
            Stroke::Solid => true,
            Stroke::Dashed => n % 8 < 5,
            Stroke::Dotted => n.is_multiple_of(2),
            Stroke::Sparse => n.is_multiple_of(4),
        }
    }
}

/// A straight reference line across the plot, with an optional label.
#[derive(Debug, Clone, PartialEq)]
pub struct Guide {
    pub line: GuideLine,
    pub label: Option<String>,
}

/// Where a guide runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GuideLine {
    /// y = constant.
    Horizontal(f64),
    /// x = constant.
    Vertical(f64),
}

impl Guide {
    pub fn horizontal(y: f64) -> Guide {
        Guide {
            line: GuideLine::Horizontal(y),
            label: None,
        }
    }

    pub fn vertical(x: f64) -> Guide {
        Guide {
            line: GuideLine::Vertical(x),
            label: None,
        }
    }

    pub fn labelled(self, label: &str) -> Guide {
        Guide {
            label: Some(label.to_string()),
            ..self
        }
    }
}

/// A highlighted point, e.g. a current root or the start of a trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    pub x: f64,
    pub y: f64,
    pub label: String,
}

impl Marker {
    pub fn new(x: f64, y: f64, label: &str) -> Marker {
        Marker {
            x,
            y,
            label: label.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_ignore_non_finite_values() {
        let range = Bounds::default()
            .with_all([1.0, f64::NAN, -2.0, f64::INFINITY, 0.5])
            .range();
        assert_eq!(range, Range::new(-2.0, 1.0));
    }

    #[test]
    fn degenerate_ranges_are_widened_symmetrically() {
        assert_eq!(Bounds::default().range(), Range::new(-1.0, 1.0));
        assert_eq!(Bounds::default().with(0.0).range(), Range::new(-1.0, 1.0));
        assert_eq!(Bounds::default().with(-3.0).range(), Range::new(-6.0, 0.0));
        assert_eq!(
            Bounds::default().with_all([f64::NAN]).range(),
            Range::new(-1.0, 1.0)
        );
    }

    #[test]
    fn strokes_tell_apart_by_their_pattern() {
        let pattern = |stroke: Stroke| (0..8).filter(|&n| stroke.draws(n)).count();
        assert_eq!(pattern(Stroke::Solid), 8);
        assert_eq!(pattern(Stroke::Dashed), 5);
        assert_eq!(pattern(Stroke::Dotted), 4);
        assert_eq!(pattern(Stroke::Sparse), 2);
    }

    #[test]
    fn a_masked_figure_hides_the_value_in_all_its_text_not_its_points() {
        let figure = Figure {
            x_axis: Axis::new("t·0.125", "s", Range::new(0.0, 1.0)),
            y_axis: Axis::new("x", "0.125 m", Range::new(-1.0, 1.0)),
            curves: vec![Curve::new(
                "ζ=0.125 under",
                Series::Primary,
                Stroke::Solid,
                vec![(0.125, 0.125)],
            )],
            guides: vec![
                Guide::vertical(0.125).labelled("t = 0.125 s"),
                Guide::horizontal(0.0),
            ],
            markers: vec![Marker::new(0.125, 0.0, "ζ 0.13")],
            equal_aspect: false,
            caption: "ζ = 0.125, k = 40".to_string(),
        };
        let masked = figure.clone().masked(&Giveaway::new(vec![0.125], 0.005));
        assert_eq!(masked.x_axis.label, "t·?");
        assert_eq!(masked.y_axis.unit, "? m");
        assert_eq!(masked.curves[0].label, "ζ=? under");
        assert_eq!(masked.curves[0].points, figure.curves[0].points);
        assert_eq!(masked.guides[0].label.as_deref(), Some("t = ? s"));
        assert_eq!(masked.guides[1].label, None);
        assert_eq!(masked.markers[0].label, "ζ ?");
        assert_eq!(masked.caption, "ζ = ?, k = 40");
    }

    #[test]
    fn axis_titles_carry_the_unit() {
        let axis = Axis::new("v", "m/s", Range::new(-1.0, 1.0));
        assert_eq!(axis.title(), "v [m/s]");
    }
}
