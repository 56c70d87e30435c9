//! The pieces a mechanism is drawn from, as polylines in model units:
//! zigzag springs, circles, filled disks, hatched supports. Pieces of one
//! curve are joined with [`Curve::BREAK`].

use std::f64::consts::TAU;

use crate::ui::plot::figure::Curve;

type Point = (f64, f64);

/// A spring from `from` to `to`: straight leads of `lead` at both ends and
/// `coils` zigzags between them, `half_width` to either side. The leads
/// keep their length, so the coils stretch and squeeze with the spring (a
/// spring shorter than both leads is all zigzag).
pub fn zigzag(from: Point, to: Point, coils: usize, lead: f64, half_width: f64) -> Vec<Point> {
    let (dx, dy) = (to.0 - from.0, to.1 - from.1);
    let length = dx.hypot(dy);
    if !(length.is_finite() && length > 0.0) {
        return vec![from, to];
    }
    let (ux, uy) = (dx / length, dy / length);
    let (nx, ny) = (-uy, ux);
    let lead = lead.clamp(0.0, 0.5 * length);
    let coiled = length - 2.0 * lead;
    let at = |along: f64, across: f64| {
        (
            from.0 + ux * along + nx * across,
            from.1 + uy * along + ny * across,
        )
    };
    let turns = 2 * coils.max(1);
    let mut points = vec![from, at(lead, 0.0)];
    points.extend((0..turns).map(|i| {
        let side = if i % 2 == 0 { half_width } else { -half_width };
        at(lead + coiled * (i as f64 + 0.5) / turns as f64, side)
    }));
    points.extend([at(length - lead, 0.0), to]);
    points
}

/// A closed circle of `segments` chords.
pub fn circle(centre: Point, radius: f64, segments: usize) -> Vec<Point> {
    let segments = segments.max(3);
    (0..=segments)
        .map(|i| {
            let angle = TAU * i as f64 / segments as f64;
            (
                centre.0 + radius * angle.cos(),
                centre.1 + radius * angle.sin(),
            )
        })
        .collect()
}

/// A disk that looks filled: its outline and `chords` horizontal chords.
pub fn disk(centre: Point, radius: f64, chords: usize) -> Vec<Point> {
    let mut points = circle(centre, radius, 32);
    for i in 0..chords {
        let height = radius * (2.0 * (i as f64 + 0.5) / chords as f64 - 1.0);
        let half = (radius * radius - height * height).max(0.0).sqrt();
        let y = centre.1 + height;
        points.extend([Curve::BREAK, (centre.0 - half, y), (centre.0 + half, y)]);
    }
    points
}

/// A fixed support: the line from `a` to `b` with `ticks` short hatches
/// of length `tick` on the side of `side` (a direction), as drawings of a
/// wall or a ceiling have.
pub fn support(a: Point, b: Point, side: Point, ticks: usize, tick: f64) -> Vec<Point> {
    let norm = side.0.hypot(side.1);
    let (sx, sy) = if norm > 0.0 {
        (side.0 / norm * tick, side.1 / norm * tick)
    } else {
        (0.0, 0.0)
    };
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    // Hatches lean along the line, as in engineering drawings.
    let (lx, ly) = (
        dx * 0.5 / ticks.max(1) as f64,
        dy * 0.5 / ticks.max(1) as f64,
    );
    let mut points = vec![a, b];
    for i in 0..ticks {
        let f = (i as f64 + 0.5) / ticks as f64;
        let foot = (a.0 + dx * f, a.1 + dy * f);
        points.extend([Curve::BREAK, foot, (foot.0 + sx + lx, foot.1 + sy + ly)]);
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distance(a: Point, b: Point) -> f64 {
        (a.0 - b.0).hypot(a.1 - b.1)
    }

    #[test]
    fn a_zigzag_runs_end_to_end_and_its_coils_stretch() {
        let short = zigzag((0.0, 0.0), (0.2, 0.0), 5, 0.02, 0.01);
        let long = zigzag((0.0, 0.0), (0.4, 0.0), 5, 0.02, 0.01);
        for spring in [&short, &long] {
            assert_eq!(spring.len(), 2 + 10 + 2);
            assert_eq!(spring[0], (0.0, 0.0));
            assert_eq!(spring[1], (0.02, 0.0));
            assert!(
                spring[2..12]
                    .iter()
                    .all(|p| (p.1.abs() - 0.01).abs() < 1e-15)
            );
        }
        assert_eq!(*long.last().unwrap(), (0.4, 0.0));
        // One coil (two turns) takes a fifth of the length between the leads.
        let pitch = |s: &[Point]| s[4].0 - s[2].0;
        assert!((pitch(&long) - 0.36 / 5.0).abs() < 1e-12);
        assert!((pitch(&short) - 0.16 / 5.0).abs() < 1e-12);
    }

    #[test]
    fn a_zigzag_follows_any_direction_and_survives_zero_length() {
        let spring = zigzag((1.0, 1.0), (1.0, 0.0), 3, 0.1, 0.05);
        assert!(spring.iter().all(|p| (p.0 - 1.0).abs() <= 0.05 + 1e-15));
        assert_eq!(*spring.last().unwrap(), (1.0, 0.0));
        assert_eq!(zigzag((0.0, 0.0), (0.0, 0.0), 3, 0.1, 0.1).len(), 2);
        assert_eq!(zigzag((f64::NAN, 0.0), (1.0, 0.0), 3, 0.1, 0.1).len(), 2);
    }

    #[test]
    fn circles_and_disks_keep_to_their_radius() {
        let ring = circle((1.0, -1.0), 0.5, 24);
        assert_eq!(ring.first(), Some(&(1.5, -1.0)));
        assert!(
            ring.iter()
                .all(|&p| (distance(p, (1.0, -1.0)) - 0.5).abs() < 1e-12)
        );
        let filled = disk((0.0, 0.0), 1.0, 8);
        let chords = filled.iter().filter(|p| p.0.is_nan()).count();
        assert_eq!(chords, 8);
        assert!(
            filled
                .iter()
                .filter(|p| !p.0.is_nan())
                .all(|&p| distance(p, (0.0, 0.0)) <= 1.0 + 1e-12)
        );
    }

    #[test]
    fn hatches_lie_on_the_given_side() {
        let wall = support((0.0, -1.0), (0.0, 1.0), (-1.0, 0.0), 4, 0.1);
        let hatch_ends: Vec<Point> = wall
            .split(|p| p.0.is_nan())
            .skip(1)
            .map(|piece| piece[1])
            .collect();
        assert_eq!(hatch_ends.len(), 4);
        assert!(hatch_ends.iter().all(|p| (p.0 + 0.1).abs() < 1e-12));
    }
}
