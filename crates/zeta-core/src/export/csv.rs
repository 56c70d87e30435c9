//! The curves and markers of a [`Figure`] as CSV: one row a point, named by
//! its series and piece, under a header with the axes' names and units.

use std::fmt::Write as _;

use crate::ui::plot::figure::Figure;

use super::svg::pieces;

/// `series,piece,<x axis>,<y axis>` (e.g. `series,piece,t [s],x [m]`), then
/// every finite point of every curve, in the figure's order, numbered by
/// piece from 0 (a broken curve, such as the ± envelope, has several), then
/// each marker as a piece 0 of its own. Numbers in Rust's shortest
/// round-trip form; text quoted when it holds a comma or a quote.
pub fn csv(figure: &Figure) -> String {
    let mut out = format!(
        "series,piece,{},{}\n",
        field(&figure.x_axis.title()),
        field(&figure.y_axis.title())
    );
    for curve in &figure.curves {
        let name = field(&curve.label);
        for (piece, points) in pieces(&curve.points).enumerate() {
            for (x, y) in points {
                let _ = writeln!(out, "{name},{piece},{x},{y}");
            }
        }
    }
    for marker in &figure.markers {
        let _ = writeln!(out, "{},0,{},{}", field(&marker.label), marker.x, marker.y);
    }
    out
}

/// A CSV field: as it is, or in double quotes (doubled inside) when it
/// holds a comma, a quote or a line break (RFC 4180).
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::plot::figure::{Axis, Curve, Marker, Range, Stroke};
    use crate::ui::theme::Series;

    #[test]
    fn pieces_are_numbered_breaks_left_out_and_fields_quoted() {
        let range = Range::new(0.0, 1.0);
        let figure = Figure {
            x_axis: Axis::new("t", "s", range),
            y_axis: Axis::new("x", "m", range),
            curves: vec![Curve::new(
                "a, \"b\"",
                Series::Primary,
                Stroke::Solid,
                vec![
                    (0.0, 1.0),
                    (0.5, 0.25),
                    Curve::BREAK,
                    (0.0, -1.0),
                    (1.0, -0.5),
                ],
            )],
            guides: Vec::new(),
            markers: vec![Marker::new(-2.5, 19.8, "λ1")],
            equal_aspect: false,
            caption: String::new(),
        };
        assert_eq!(
            csv(&figure),
            "series,piece,t [s],x [m]\n\
             \"a, \"\"b\"\"\",0,0,1\n\
             \"a, \"\"b\"\"\",0,0.5,0.25\n\
             \"a, \"\"b\"\"\",1,0,-1\n\
             \"a, \"\"b\"\"\",1,1,-0.5\n\
             λ1,0,-2.5,19.8\n"
        );
    }
}
