//! From data to dots: the linear map of a figure's ranges onto a grid of
//! dots, and the dots of a polyline on it (clipped, dashed, never outside).

use crate::ui::plot::figure::{Range, Stroke};

/// A grid of `width` × `height` dots showing `x` × `y`; dot (0, 0) is the
/// top-left corner (x.low, y.high).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    pub x: Range,
    pub y: Range,
    pub width: usize,
    pub height: usize,
}

impl Viewport {
    /// The point in dot coordinates, unrounded; outside or non-finite for
    /// points off the grid.
    fn in_dots(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let columns = self.width.saturating_sub(1) as f64;
        let rows = self.height.saturating_sub(1) as f64;
        (
            (x - self.x.low) / self.x.span() * columns,
            (self.y.high - y) / self.y.span() * rows,
        )
    }

    /// The dot nearest (x, y), if it lies on the grid.
    pub fn dot(&self, point: (f64, f64)) -> Option<(usize, usize)> {
        let (column, row) = self.in_dots(point);
        let on = |value: f64, count: usize| {
            value.is_finite() && value > -0.5 && value < count as f64 - 0.5
        };
        (on(column, self.width) && on(row, self.height))
            .then(|| (column.round() as usize, row.round() as usize))
    }

    /// Calls `plot` with every dot of the polyline through `points` that
    /// `stroke` draws, counting dots along the line. A non-finite point
    /// breaks the line; the parts off the grid are clipped away first, so
    /// the work is bounded by the grid's size whatever the values.
    pub fn trace(&self, points: &[(f64, f64)], stroke: Stroke, mut plot: impl FnMut(usize, usize)) {
        if self.width == 0 || self.height == 0 {
            return;
        }
        let right = (self.width - 1) as f64;
        let bottom = (self.height - 1) as f64;
        let mut along = 0;
        let mut last = None;
        for pair in points.windows(2) {
            let (a, b) = (self.in_dots(pair[0]), self.in_dots(pair[1]));
            let Some((a, b)) = clip(a, b, right, bottom) else {
                continue;
            };
            for dot in Line::new(nearest(a), nearest(b)) {
                if last == Some(dot) {
                    continue;
                }
                last = Some(dot);
                if stroke.draws(along) {
                    plot(dot.0, dot.1);
                }
                along += 1;
            }
        }
    }
}

fn nearest((x, y): (f64, f64)) -> (usize, usize) {
    (x.round() as usize, y.round() as usize)
}

/// The part of segment a–b inside [0, right] × [0, bottom], or `None` when
/// there is none or a coordinate is not finite (Cohen–Sutherland: each step
/// moves an end outside onto the boundary it crosses, setting that
/// coordinate exactly, so horizontal and vertical lines stay exact however
/// far their ends lie).
fn clip(
    mut a: (f64, f64),
    mut b: (f64, f64),
    right: f64,
    bottom: f64,
) -> Option<((f64, f64), (f64, f64))> {
    const LEFT: u8 = 1;
    const RIGHT: u8 = 2;
    const TOP: u8 = 4;
    const BOTTOM: u8 = 8;
    let outside = |(x, y): (f64, f64)| {
        let mut code = 0;
        for (out, bit) in [
            (x < 0.0, LEFT),
            (x > right, RIGHT),
            (y < 0.0, TOP),
            (y > bottom, BOTTOM),
        ] {
            if out {
                code |= bit;
            }
        }
        code
    };
    let finite = |(x, y): (f64, f64)| x.is_finite() && y.is_finite();
    // Each end crosses at most two boundaries; rounding may cost a step more.
    for _ in 0..8 {
        if !(finite(a) && finite(b)) {
            return None;
        }
        let (code_a, code_b) = (outside(a), outside(b));
        if code_a | code_b == 0 {
            return Some((a, b));
        }
        if code_a & code_b != 0 {
            return None;
        }
        let code = if code_a != 0 { code_a } else { code_b };
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let at_x = |x: f64| (x, a.1 + dy * ((x - a.0) / dx));
        let at_y = |y: f64| (a.0 + dx * ((y - a.1) / dy), y);
        let moved = if code & LEFT != 0 {
            at_x(0.0)
        } else if code & RIGHT != 0 {
            at_x(right)
        } else if code & TOP != 0 {
            at_y(0.0)
        } else {
            at_y(bottom)
        };
        if code_a != 0 {
            a = moved;
        } else {
            b = moved;
        }
    }
    None
}

/// The dots of a straight line between two dots, both ends included
/// (Bresenham's algorithm).
struct Line {
    at: (i64, i64),
    end: (i64, i64),
    step: (i64, i64),
    delta: (i64, i64),
    error: i64,
    done: bool,
}

impl Line {
    fn new(from: (usize, usize), to: (usize, usize)) -> Line {
        let at = (from.0 as i64, from.1 as i64);
        let end = (to.0 as i64, to.1 as i64);
        let delta = ((end.0 - at.0).abs(), -(end.1 - at.1).abs());
        Line {
            at,
            end,
            step: ((end.0 - at.0).signum(), (end.1 - at.1).signum()),
            delta,
            error: delta.0 + delta.1,
            done: false,
        }
    }
}

impl Iterator for Line {
    type Item = (usize, usize);

    fn next(&mut self) -> Option<(usize, usize)> {
        if self.done {
            return None;
        }
        let dot = (self.at.0 as usize, self.at.1 as usize);
        if self.at == self.end {
            self.done = true;
            return Some(dot);
        }
        let doubled = 2 * self.error;
        if doubled >= self.delta.1 {
            self.error += self.delta.1;
            self.at.0 += self.step.0;
        }
        if doubled <= self.delta.0 {
            self.error += self.delta.0;
            self.at.1 += self.step.1;
        }
        Some(dot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_square(width: usize, height: usize) -> Viewport {
        Viewport {
            x: Range::new(0.0, 1.0),
            y: Range::new(0.0, 1.0),
            width,
            height,
        }
    }

    fn dots(viewport: &Viewport, points: &[(f64, f64)], stroke: Stroke) -> Vec<(usize, usize)> {
        let mut dots = Vec::new();
        viewport.trace(points, stroke, |x, y| dots.push((x, y)));
        dots
    }

    #[test]
    fn corners_map_to_corner_dots() {
        let v = unit_square(10, 5);
        assert_eq!(v.dot((0.0, 1.0)), Some((0, 0)));
        assert_eq!(v.dot((1.0, 0.0)), Some((9, 4)));
        assert_eq!(v.dot((1.2, 0.0)), None);
        assert_eq!(v.dot((f64::NAN, 0.0)), None);
    }

    #[test]
    fn a_diagonal_visits_every_column_once() {
        let v = unit_square(5, 5);
        let line = dots(&v, &[(0.0, 0.0), (1.0, 1.0)], Stroke::Solid);
        assert_eq!(line, [(0, 4), (1, 3), (2, 2), (3, 1), (4, 0)]);
    }

    #[test]
    fn joints_are_not_drawn_twice_and_dashes_continue() {
        let v = unit_square(9, 1);
        let points = [(0.0, 0.0), (0.5, 0.0), (1.0, 0.0)];
        assert_eq!(dots(&v, &points, Stroke::Solid).len(), 9);
        let dotted: Vec<usize> = dots(&v, &points, Stroke::Dotted)
            .iter()
            .map(|d| d.0)
            .collect();
        assert_eq!(dotted, [0, 2, 4, 6, 8]);
    }

    #[test]
    fn segments_are_clipped_to_the_grid() {
        let v = unit_square(11, 11);
        let line = dots(&v, &[(-1e300, 0.5), (1e300, 0.5)], Stroke::Solid);
        assert_eq!(line.len(), 11);
        assert!(line.iter().all(|&(_, y)| y == 5));
        assert!(dots(&v, &[(2.0, 2.0), (3.0, 3.0)], Stroke::Solid).is_empty());
    }

    #[test]
    fn non_finite_points_break_the_line() {
        let v = unit_square(11, 11);
        let points = [
            (0.0, 0.0),
            (0.2, 0.0),
            (f64::NAN, 0.5),
            (0.8, 1.0),
            (1.0, 1.0),
            (f64::INFINITY, 0.0),
        ];
        let line = dots(&v, &points, Stroke::Solid);
        assert_eq!(line.len(), 3 + 3);
        assert!(line.iter().all(|&(_, y)| y == 10 || y == 0));
    }

    #[test]
    fn an_empty_or_degenerate_grid_draws_nothing_or_stays_inside() {
        assert!(dots(&unit_square(0, 3), &[(0.0, 0.0), (1.0, 1.0)], Stroke::Solid).is_empty());
        let single = dots(&unit_square(1, 1), &[(0.0, 0.0), (1.0, 1.0)], Stroke::Solid);
        assert_eq!(single, [(0, 0)]);
        let flat = Viewport {
            y: Range::new(0.0, 0.0),
            ..unit_square(4, 4)
        };
        assert!(dots(&flat, &[(0.0, 0.0), (1.0, 0.0)], Stroke::Solid).is_empty());
    }
}
