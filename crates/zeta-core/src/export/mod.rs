//! Plots and numbers for a report: a plot's [`Figure`] (the workbook's own,
//! built by `ui::plot::kinds`) as an SVG picture and as a CSV of its curves.
//! `zeta plot --format svg` and the workbook's `e` both use it; writing the
//! files is the front end's (the terminal's `export::files`, the page's
//! downloads).

pub mod csv;
pub mod placement;
pub mod svg;

use crate::format::{compact, damping_ratio, with_unit};
use crate::inputs::UNITS;
use crate::physics::{Derived, Params};
use crate::ui::plot::Figure;

/// Points along each curve of an exported figure: smooth at [`svg::SIZE`].
pub const SAMPLES: usize = 1200;

/// What is written for one plot: the SVG and the CSV, by extension.
pub struct Report {
    pub svg: String,
    pub csv: String,
}

impl Report {
    /// `figure` as both files, `title` above the picture.
    pub fn new(figure: &Figure, title: &[String]) -> Result<Report, String> {
        Ok(Report {
            svg: svg::svg(figure, title)?,
            csv: csv::csv(figure),
        })
    }
}

/// The title's second line: each `(name, value, unit)` as `m = 0.1 kg`,
/// then the damping ratio and regime of the system `params`, joined by ` · `.
pub fn parameters_line<'a>(
    named: impl IntoIterator<Item = (&'a str, f64, &'a str)>,
    params: &Params,
) -> String {
    let derived = Derived::new(params);
    let mut parts: Vec<String> = named
        .into_iter()
        .map(|(name, value, unit)| format!("{name} = {}", with_unit(compact(value), unit)))
        .collect();
    parts.push(format!(
        "ζ = {} ({})",
        damping_ratio(derived.zeta),
        derived.regime
    ));
    parts.join(" · ")
}

/// [`parameters_line`] of m, c, k, x0, v0 themselves.
pub fn theory_parameters_line(params: &Params) -> String {
    let named = params.named().into_iter().zip(UNITS);
    parameters_line(
        named.map(|((name, value), unit)| (name, value, unit)),
        params,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_parameters_line_carries_units_and_the_regime() {
        assert_eq!(
            theory_parameters_line(&Params::REFERENCE),
            "m = 0.1 kg · c = 0.5 N·s/m · k = 40 N/m · x0 = 0.1 m · v0 = 10 m/s · ζ = 0.125 (underdamped)"
        );
    }
}
