//! The spring-pendulum at one instant: the pivot under its ceiling, the rod
//! to the bob, the spring-damper as a zigzag from l/2 to its anchor on a
//! wall, and the bob's path over the last second.

use crate::format;
use crate::physics::examples::SpringPendulum;
use crate::ui::plot::figure::{Axis, Bounds, Curve, Figure, Marker, Stroke};
use crate::ui::theme::Series;

use super::{Frame, shapes, widened};

pub const BOB_LABEL: &str = "rod and bob";
pub const SPRING_LABEL: &str = "spring-damper";
pub const PATH_LABEL: &str = "path";

/// The bob's radius as a fraction of l (the tutorial draws 0.05 m on 0.5 m).
const BOB_RADIUS: f64 = 0.1;
/// The spring's straight leads and its half width, as fractions of l.
const LEAD: f64 = 0.1;
const HALF_WIDTH: f64 = 0.04;
const COILS: usize = 8;
/// The supports' half length and hatch length, as fractions of l.
const SUPPORT: f64 = 0.12;
const HATCH: f64 = 0.05;
/// Seconds of the bob's path drawn behind it.
const PATH_SECONDS: f64 = 1.0;

type Point = (f64, f64);

pub fn figure(pendulum: &SpringPendulum, frame: &Frame) -> Figure {
    let l = pendulum.l;
    let geometry = pendulum.geometry(frame.q);
    let point = |[x, y]: [f64; 2]| (x, y);
    let (pivot, bob) = (point(geometry.pivot), point(geometry.bob));
    let anchor = point(geometry.anchor);
    let radius = BOB_RADIUS * l;

    let mut rod = vec![pivot, bob, Curve::BREAK];
    rod.extend(shapes::disk(bob, radius, 12));
    let spring = shapes::zigzag(
        point(geometry.attachment),
        anchor,
        COILS,
        LEAD * l,
        HALF_WIDTH * l,
    );
    let bob_at = |theta: f64| point(pendulum.geometry(theta).bob);
    let mut path: Vec<Point> = frame
        .trajectory
        .points
        .iter()
        .filter(|(t, _)| *t <= frame.t && *t >= frame.t - PATH_SECONDS)
        .map(|&(_, theta)| bob_at(theta))
        .collect();
    path.push(bob);
    let mut supports = shapes::support(
        (pivot.0 - SUPPORT * l, pivot.1),
        (pivot.0 + SUPPORT * l, pivot.1),
        (0.0, 1.0),
        4,
        HATCH * l,
    );
    supports.push(Curve::BREAK);
    supports.extend(wall(pendulum, anchor));

    // Fixed over the frames: the supports and the whole swing, widened by
    // the spring's half width (its zigzag keeps that close to the segment
    // from l/2 to the anchor, which lies inside).
    let swing = frame.trajectory.points.iter().flat_map(|&(_, theta)| {
        let (x, y) = bob_at(theta);
        [(x - radius, y - radius), (x + radius, y + radius)]
    });
    let fixed: Vec<Point> = supports.iter().copied().chain(swing).collect();
    let margin = HALF_WIDTH * l;
    let x = widened(
        Bounds::default().with_all(fixed.iter().map(|p| p.0)),
        margin,
    );
    let y = widened(
        Bounds::default().with_all(fixed.iter().map(|p| p.1)),
        margin,
    );
    let curves = vec![
        Curve::new(BOB_LABEL, Series::Primary, Stroke::Solid, rod),
        Curve::new(SPRING_LABEL, Series::Secondary, Stroke::Solid, spring),
        Curve::new(PATH_LABEL, Series::Guide, Stroke::Dotted, path),
        Curve::new("", Series::Guide, Stroke::Solid, supports),
    ];
    Figure {
        x_axis: Axis::new("x", "m", x),
        y_axis: Axis::new("y", "m", y),
        curves,
        guides: Vec::new(),
        markers: vec![Marker::new(anchor.0, anchor.1, "")],
        equal_aspect: true,
        caption: frame.caption(&format!("θ = {} rad", format::number(frame.q))),
    }
}

/// The wall the anchor sits on: across the spring's line at rest, hatched
/// on the far side from the rod.
fn wall(pendulum: &SpringPendulum, anchor: Point) -> Vec<Point> {
    let [px, py] = pendulum.attachment(0.0);
    let (dx, dy) = (anchor.0 - px, anchor.1 - py);
    let length = dx.hypot(dy);
    let (ux, uy) = if length > 0.0 {
        (dx / length, dy / length)
    } else {
        (-1.0, 0.0)
    };
    let half = SUPPORT * pendulum.l;
    shapes::support(
        (anchor.0 + uy * half, anchor.1 - ux * half),
        (anchor.0 - uy * half, anchor.1 + ux * half),
        (ux, uy),
        3,
        HATCH * pendulum.l,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::examples::Simulation;
    use crate::ui::plot::kinds::curve;
    use crate::ui::plot::kinds::mechanism::Mechanism;

    const P: SpringPendulum = SpringPendulum::TUTORIAL;

    fn at(pendulum: &SpringPendulum, t: f64) -> Figure {
        let mechanism = Mechanism::Pendulum(*pendulum);
        let trajectory = mechanism.trajectory(4.0, 401);
        let q = mechanism.state_at(t).unwrap()[0];
        let frame = Frame {
            t,
            q,
            trajectory: &trajectory,
            decimals: 2,
        };
        figure(pendulum, &frame)
    }

    #[test]
    fn the_bob_hangs_at_l_from_the_pivot_and_the_spring_spans_its_geometry() {
        for t in [0.0, 0.4, 1.25, 3.9] {
            let figure = at(&P, t);
            let theta = Simulation::new(P).state_at(t).unwrap()[0];
            let geometry = P.geometry(theta);
            let rod = curve(&figure, BOB_LABEL);
            assert_eq!(rod[0], (0.0, 0.0));
            let (x, y) = rod[1];
            assert!((x.hypot(y) - P.l).abs() < 1e-15, "t = {t}");
            assert_eq!([x, y], geometry.bob);
            let spring = curve(&figure, SPRING_LABEL);
            let ends = (spring[0], *spring.last().unwrap());
            let expected = (
                (geometry.attachment[0], geometry.attachment[1]),
                (geometry.anchor[0], geometry.anchor[1]),
            );
            assert_eq!(ends, expected, "t = {t}");
            assert_eq!(figure.markers, [Marker::new(-0.25, -0.25, "")]);
            assert!(figure.equal_aspect);
        }
    }

    #[test]
    fn the_caption_gives_the_clock_and_the_angle() {
        let figure = at(&P, 1.25);
        let theta = Simulation::new(P).state_at(1.25).unwrap()[0];
        assert_eq!(
            figure.caption,
            format!("t = 1.25 s  θ = {} rad", format::number(theta))
        );
        assert_eq!(at(&P, 0.0).caption, "t = 0.00 s  θ = 0.175 rad");
    }

    #[test]
    fn the_axes_hold_the_whole_swing_at_every_frame() {
        let first = at(&P, 0.0);
        let later = at(&P, 2.0);
        assert_eq!(first.x_axis.range, later.x_axis.range);
        assert_eq!(first.y_axis.range, later.y_axis.range);
        for t in [0.0, 0.7, 2.0] {
            let figure = at(&P, t);
            for &(x, y) in figure.curves.iter().flat_map(|c| &c.points) {
                if x.is_finite() {
                    assert!(figure.x_axis.range.contains(x) && figure.y_axis.range.contains(y));
                }
            }
        }
    }

    #[test]
    fn the_path_ends_at_the_bob() {
        let figure = at(&P, 1.25);
        let path = curve(&figure, PATH_LABEL);
        assert_eq!(path.last(), curve(&figure, BOB_LABEL).get(1));
        assert!(path.len() > 50, "a second of 401 samples over 4 s");
    }
}
