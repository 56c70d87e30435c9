//! What the plots over t share: the name of the coordinate they show, the
//! span, the step's guides (± a band, an instant), and the figure itself.

use crate::format::number_text;
use crate::lesson::TimePlot;
use crate::physics::examples::Example;
use crate::ui::plot::figure::{Axis, Bounds, Curve, Figure, Guide};

/// The coordinate of the equivalent system and its rate, as the plots name
/// them: x and v of the spring-mass system, the pendulum's θ and ω, the
/// wheel's y and v.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Coordinate {
    pub name: &'static str,
    pub unit: &'static str,
    pub rate: &'static str,
    pub rate_unit: &'static str,
}

impl Coordinate {
    /// The spring-mass system's x [m] and v [m/s].
    pub const X: Coordinate = Coordinate {
        name: "x",
        unit: "m",
        rate: "v",
        rate_unit: "m/s",
    };

    /// The coordinate of `model`'s equivalent system (x without a model).
    pub fn of(model: Option<Example>) -> Coordinate {
        match model {
            None => Coordinate::X,
            Some(Example::SpringPendulum) => Coordinate {
                name: "θ",
                unit: "rad",
                rate: "ω",
                rate_unit: "rad/s",
            },
            Some(Example::BicycleSuspension) => Coordinate {
                name: "y",
                ..Coordinate::X
            },
        }
    }

    /// `x(t)`, `θ(t)`.
    pub fn of_time(self) -> String {
        format!("{}(t)", self.name)
    }

    /// The coordinate as the quantity of a plot over t, with the step's band.
    pub fn quantity(self) -> Quantity {
        Quantity {
            name: self.name,
            unit: self.unit,
            band: true,
        }
    }
}

/// What a plot over t shows on its y axis: the quantity's name and unit,
/// and whether the step's ±band (in the coordinate's unit) is drawn there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quantity {
    pub name: &'static str,
    pub unit: &'static str,
    pub band: bool,
}

/// `curves` of `quantity` over t ∈ [0, span], with a zero line, then
/// `guides`, then the step's guides; the y axis holds 0, every curve and
/// (when the band is drawn) ±band.
pub fn figure(
    options: &TimePlot,
    span: f64,
    quantity: Quantity,
    curves: Vec<Curve>,
    guides: impl IntoIterator<Item = Guide>,
    caption: String,
) -> Figure {
    let values = curves.iter().flat_map(|c| c.points.iter().map(|p| p.1));
    let band = if quantity.band {
        band_values(options)
    } else {
        Vec::new()
    };
    let y = Bounds::default().with(0.0).with_all(values).with_all(band);
    let mut all_guides = vec![Guide::horizontal(0.0)];
    all_guides.extend(guides);
    all_guides.extend(step_guides(options, quantity.unit, quantity.band));
    Figure {
        x_axis: Axis::new("t", "s", Bounds::default().with(0.0).with(span).range()),
        y_axis: Axis::new(quantity.name, quantity.unit, y.range()),
        curves,
        guides: all_guides,
        markers: Vec::new(),
        equal_aspect: false,
        caption,
    }
}

/// The span shown, s: the step's own, else `natural` — widened to 1.25 × the
/// step's instant when that lies beyond it, so that the instant is seen.
pub fn span(options: &TimePlot, natural: f64) -> f64 {
    if let Some(span) = options.span.filter(|s| s.is_finite() && *s > 0.0) {
        return span;
    }
    match options.at.filter(|at| at.is_finite()) {
        Some(at) if 1.25 * at > natural => 1.25 * at,
        _ => natural,
    }
}

/// The step's guides: ±band as two horizontal lines, the upper labelled
/// `±0.0035 rad` (when `band` is plotted here), and a vertical line at the
/// instant labelled `t = 3 s`.
pub fn step_guides(options: &TimePlot, unit: &str, band: bool) -> Vec<Guide> {
    let mut guides = Vec::new();
    if let Some(b) = options.band.filter(|b| band && b.is_finite()) {
        let label = format!("±{} {unit}", short(b));
        guides.push(Guide::horizontal(b).labelled(label.trim_end()));
        guides.push(Guide::horizontal(-b));
    }
    if let Some(at) = options.at.filter(|at| at.is_finite()) {
        guides.push(Guide::vertical(at).labelled(&format!("t = {} s", short(at))));
    }
    guides
}

/// The values the y axis must hold for the step's band: ±band.
fn band_values(options: &TimePlot) -> Vec<f64> {
    options.band.map_or(Vec::new(), |b| vec![b, -b])
}

/// `value` to four significant digits, as short as it reads: `0.0035`
/// (also for 0.02·0.175 = 0.0035000000000000005), `3`, `21.08`.
fn short(value: f64) -> String {
    let rounded = format!("{value:.3e}").parse().unwrap_or(value);
    number_text(rounded)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::plot::figure::GuideLine;

    const TUTORIAL: TimePlot = TimePlot {
        band: Some(0.02 * 0.175),
        at: Some(3.0),
        span: None,
    };

    #[test]
    fn the_band_and_the_instant_are_labelled_with_units() {
        let guides = step_guides(&TUTORIAL, "rad", true);
        let lines: Vec<GuideLine> = guides.iter().map(|g| g.line).collect();
        assert_eq!(
            lines,
            [
                GuideLine::Horizontal(0.02 * 0.175),
                GuideLine::Horizontal(-0.02 * 0.175),
                GuideLine::Vertical(3.0)
            ]
        );
        let labels: Vec<Option<&str>> = guides.iter().map(|g| g.label.as_deref()).collect();
        assert_eq!(labels, [Some("±0.0035 rad"), None, Some("t = 3 s")]);
        assert_eq!(step_guides(&TUTORIAL, "J", false).len(), 1);
        assert!(step_guides(&TimePlot::default(), "m", true).is_empty());
    }

    #[test]
    fn the_span_is_the_steps_or_shows_the_instant() {
        assert_eq!(span(&TUTORIAL, 5.0), 5.0);
        assert_eq!(span(&TUTORIAL, 2.0), 3.75);
        let given = TimePlot {
            span: Some(4.0),
            ..TUTORIAL
        };
        assert_eq!(span(&given, 2.0), 4.0);
        assert_eq!(span(&TimePlot::default(), 1.5), 1.5);
    }

    #[test]
    fn each_example_names_its_coordinate() {
        assert_eq!(Coordinate::of(None).of_time(), "x(t)");
        let theta = Coordinate::of(Some(Example::SpringPendulum));
        assert_eq!((theta.name, theta.unit), ("θ", "rad"));
        let y = Coordinate::of(Some(Example::BicycleSuspension));
        assert_eq!((y.name, y.unit, y.rate_unit), ("y", "m", "m/s"));
    }
}
