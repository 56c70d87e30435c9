//! The bicycle's wheel at one instant, hanging below the frame on two legs,
//! each a spring (a zigzag) beside a damper (a cylinder with its piston),
//! all running from the frame down to the axle. y > 0 lengthens the legs
//! and lowers the wheel; y < 0 compresses them. Drawn to scale: the
//! tutorial's wheel moves a few millimetres.

use crate::format;
use crate::physics::examples::Bicycle;
use crate::ui::plot::figure::{Axis, Bounds, Curve, Figure, Marker, Stroke};
use crate::ui::theme::Series;

use super::{Frame, shapes, widened};

pub const WHEEL_LABEL: &str = "wheel";
pub const SPRINGS_LABEL: &str = "springs k1";
pub const DAMPERS_LABEL: &str = "dampers c1";

/// The wheel's radius and the spacing of the legs, as fractions of the
/// legs' rest length.
const RADIUS: f64 = 0.5;
const SPACING: f64 = 0.25;
/// The springs' straight leads, coils and half width (of the spacing).
const LEAD: f64 = 0.15;
const COILS: usize = 6;
const SPRING_HALF_WIDTH: f64 = 0.3;
/// The damper's cylinder hangs from the frame between these depths (of the
/// rest length); its piston rod, fixed to the axle, is this long.
const CYLINDER: (f64, f64) = (0.15, 0.6);
const PISTON_ROD: f64 = 0.55;
const CYLINDER_HALF_WIDTH: f64 = 0.35;
/// The frame's hatches, of the rest length.
const HATCH: f64 = 0.1;
const SPOKES: usize = 8;

type Point = (f64, f64);

pub fn figure(bicycle: &Bicycle, frame: &Frame) -> Figure {
    let rest = bicycle.rest_length;
    let (radius, spacing) = (RADIUS * rest, SPACING * rest);
    let centre = (0.0, -bicycle.geometry(frame.q).wheel_centre_height);
    let outer = radius + 2.0 * spacing;

    let mut wheel = shapes::circle(centre, radius, 48);
    for i in 0..SPOKES {
        let angle = std::f64::consts::TAU * (i as f64 + 0.5) / SPOKES as f64;
        let rim = (
            centre.0 + radius * angle.cos(),
            centre.1 + radius * angle.sin(),
        );
        wheel.extend([Curve::BREAK, centre, rim]);
    }
    wheel.extend([Curve::BREAK, (-outer, centre.1), (outer, centre.1)]);
    let mut springs = Vec::new();
    let mut dampers = Vec::new();
    for side in [-1.0, 1.0] {
        let x = side * outer;
        springs.extend(shapes::zigzag(
            (x, 0.0),
            (x, centre.1),
            COILS,
            LEAD * rest,
            SPRING_HALF_WIDTH * spacing,
        ));
        springs.push(Curve::BREAK);
        dampers.extend(damper(side * (radius + spacing), centre.1, rest, spacing));
        dampers.push(Curve::BREAK);
    }
    let half_frame = outer + 0.5 * spacing;
    let frame_line = shapes::support(
        (-half_frame, 0.0),
        (half_frame, 0.0),
        (0.0, 1.0),
        6,
        HATCH * rest,
    );

    // Fixed over the frames: the frame and the wheel over its whole travel.
    let travel = frame.trajectory.points.iter().flat_map(|&(_, y)| {
        let height = -bicycle.geometry(y).wheel_centre_height;
        [height - radius, height + radius]
    });
    let margin = SPRING_HALF_WIDTH * spacing;
    let x = widened(
        Bounds::default().with_all(frame_line.iter().map(|p| p.0)),
        margin,
    );
    let heights = frame_line
        .iter()
        .map(|p| p.1)
        .chain(travel)
        .chain([centre.1 - radius, centre.1 + radius]);
    let y = widened(Bounds::default().with_all(heights), margin);
    let curves = vec![
        Curve::new(WHEEL_LABEL, Series::Primary, Stroke::Solid, wheel),
        Curve::new(SPRINGS_LABEL, Series::Secondary, Stroke::Solid, springs),
        Curve::new(DAMPERS_LABEL, Series::Overdamped, Stroke::Solid, dampers),
        Curve::new("", Series::Guide, Stroke::Solid, frame_line),
    ];
    Figure {
        x_axis: Axis::new("width", "m", x),
        y_axis: Axis::new("height", "m", y),
        curves,
        guides: Vec::new(),
        markers: vec![Marker::new(centre.0, centre.1, "")],
        equal_aspect: true,
        caption: frame.caption(&format!("y = {} mm", millimetres(frame.q))),
    }
}

/// `y` in mm with two decimals; `0.00` below half a hundredth (so that the
/// wheel at rest does not read `-5.11e-12 mm`).
fn millimetres(y: f64) -> String {
    let mm = 1000.0 * y;
    if mm.abs() < 0.005 {
        "0.00".to_string()
    } else {
        format::fixed(mm, 2)
    }
}

/// A damper at `x`: a cylinder hanging from the frame (height 0), open at
/// the bottom, and the piston on its rod up from the axle at `axle`, which
/// slides in it as the leg's length changes.
fn damper(x: f64, axle: f64, rest: f64, spacing: f64) -> Vec<Point> {
    let w = CYLINDER_HALF_WIDTH * spacing;
    let (top, bottom) = (-CYLINDER.0 * rest, -CYLINDER.1 * rest);
    let head = axle + PISTON_ROD * rest;
    vec![
        (x, 0.0),
        (x, top),
        Curve::BREAK,
        (x - w, bottom),
        (x - w, top),
        (x + w, top),
        (x + w, bottom),
        Curve::BREAK,
        (x, axle),
        (x, head),
        Curve::BREAK,
        (x - 0.8 * w, head),
        (x + 0.8 * w, head),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::plot::kinds::mechanism::Mechanism;

    const B: Bicycle = Bicycle {
        c1: 100.0,
        ..Bicycle::TUTORIAL
    };

    fn at(t: f64) -> (Figure, f64) {
        let mechanism = Mechanism::Wheel(B);
        let trajectory = mechanism.trajectory(0.2, 401);
        let y = mechanism.state_at(t).unwrap()[0];
        let frame = Frame {
            t,
            q: y,
            trajectory: &trajectory,
            decimals: 3,
        };
        (figure(&B, &frame), y)
    }

    fn hub(figure: &Figure) -> (f64, f64) {
        (figure.markers[0].x, figure.markers[0].y)
    }

    #[test]
    fn the_wheel_centre_moves_with_y() {
        let (rest, _) = at(0.0);
        assert_eq!(hub(&rest), (0.0, -B.rest_length));
        for t in [0.004, 0.009, 0.03] {
            let (figure, y) = at(t);
            assert!(y != 0.0);
            let (x, height) = hub(&figure);
            assert_eq!(x, 0.0);
            assert!((height - (-B.rest_length - y)).abs() < 1e-15, "t = {t}");
            // The wheel's rim keeps its radius about the hub.
            let rim = &figure.curves[0].points[0];
            assert!((rim.0.hypot(rim.1 - height) - RADIUS * B.rest_length).abs() < 1e-15);
        }
        // v0 < 0 compresses first: the wheel rises towards the frame.
        assert!(hub(&at(0.004).0).1 > hub(&rest).1);
    }

    #[test]
    fn the_legs_run_from_the_frame_to_the_axle() {
        let (figure, y) = at(0.006);
        let springs = &figure.curves[1].points;
        let axle = -(B.rest_length + y);
        let pieces: Vec<&[Point]> = springs
            .split(|p| p.0.is_nan())
            .filter(|p| !p.is_empty())
            .collect();
        assert_eq!(pieces.len(), 2);
        for piece in pieces {
            assert_eq!(piece[0].1, 0.0);
            assert_eq!(piece.last().unwrap().1, axle);
        }
        assert!(
            figure.caption.starts_with("t = 0.006 s  y = -"),
            "{}",
            figure.caption
        );
        assert!(figure.caption.ends_with(" mm"));
    }

    #[test]
    fn millimetres_have_two_decimals() {
        assert_eq!(millimetres(-0.004104), "-4.10");
        assert_eq!(millimetres(-5.11e-15), "0.00");
        assert_eq!(millimetres(0.0), "0.00");
    }

    #[test]
    fn the_axes_hold_the_whole_travel() {
        let (first, _) = at(0.0);
        let (later, _) = at(0.01);
        assert_eq!(first.y_axis.range, later.y_axis.range);
        for curve in &later.curves {
            for &(x, y) in &curve.points {
                if x.is_finite() {
                    assert!(later.x_axis.range.contains(x) && later.y_axis.range.contains(y));
                }
            }
        }
    }
}
