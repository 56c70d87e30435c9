//! Where the texts of an SVG go, in pixels: the legend at the first of
//! matplotlib's nine places inside the plotting area that no curve, marker
//! or label crosses, and a label beside its point on the side that keeps it
//! inside. Plain geometry, so it is tested without drawing.

/// An axis-aligned box in pixels, y down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
}

impl Rect {
    /// The box of `width` × `height` whose top left corner is (`left`, `top`).
    pub fn new(left: f64, top: f64, width: f64, height: f64) -> Rect {
        Rect {
            left,
            top,
            right: left + width,
            bottom: top + height,
        }
    }

    pub fn width(&self) -> f64 {
        self.right - self.left
    }

    pub fn height(&self) -> f64 {
        self.bottom - self.top
    }

    /// The box widened by `margin` on every side.
    pub fn grown(self, margin: f64) -> Rect {
        Rect {
            left: self.left - margin,
            top: self.top - margin,
            right: self.right + margin,
            bottom: self.bottom + margin,
        }
    }

    /// Whether `(x, y)` lies in the box or on its edge.
    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        self.left <= x && x <= self.right && self.top <= y && y <= self.bottom
    }

    /// Whether `(x, y)` lies strictly inside, off every edge.
    pub fn holds_inside(&self, (x, y): (f64, f64)) -> bool {
        self.left < x && x < self.right && self.top < y && y < self.bottom
    }

    /// Whether the two boxes share a point.
    pub fn overlaps(&self, other: &Rect) -> bool {
        self.left <= other.right
            && other.left <= self.right
            && self.top <= other.bottom
            && other.top <= self.bottom
    }

    /// Whether the segment from `a` to `b` has a point in the box
    /// (Liang–Barsky: the segment's parameter interval clipped by each edge).
    pub fn crosses(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let mut interval = (0.0_f64, 1.0_f64);
        for (p, q) in [
            (-dx, a.0 - self.left),
            (dx, self.right - a.0),
            (-dy, a.1 - self.top),
            (dy, self.bottom - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else if p < 0.0 {
                interval.0 = interval.0.max(q / p);
            } else {
                interval.1 = interval.1.min(q / p);
            }
        }
        interval.0 <= interval.1
    }
}

/// What a legend must not cover: polylines (curves, in pixels, each a run of
/// finite points) and boxes (markers and labels).
#[derive(Debug, Clone, Default)]
pub struct Obstacles {
    pub paths: Vec<Vec<(f64, f64)>>,
    pub boxes: Vec<Rect>,
}

impl Obstacles {
    /// Whether `area` is clear of every path segment and box.
    pub fn clear(&self, area: &Rect) -> bool {
        let crossed = self.paths.iter().any(|path| {
            path.windows(2).any(|pair| area.crosses(pair[0], pair[1]))
                || (path.len() == 1 && area.contains(path[0]))
        });
        !crossed && !self.boxes.iter().any(|other| area.overlaps(other))
    }
}

/// Distance of an inside legend from the frame, px.
pub const INSET: f64 = 10.0;
/// Room kept free around the legend's box, px: no curve passes closer.
pub const CLEARANCE: f64 = 4.0;

/// The first of matplotlib's places for a `size` box (upper right, upper
/// left, lower left, lower right, right, centre left, lower centre, upper
/// centre, centre), [`INSET`] inside `area`, that stays [`CLEARANCE`] clear
/// of every obstacle; `None` when every place is taken or the box does not
/// fit.
pub fn free_place(area: &Rect, (width, height): (f64, f64), obstacles: &Obstacles) -> Option<Rect> {
    let (left, right) = (area.left + INSET, area.right - INSET - width);
    let (top, bottom) = (area.top + INSET, area.bottom - INSET - height);
    if left > right || top > bottom {
        return None;
    }
    let (centre_x, centre_y) = ((left + right) / 2.0, (top + bottom) / 2.0);
    [
        (right, top),
        (left, top),
        (left, bottom),
        (right, bottom),
        (right, centre_y),
        (left, centre_y),
        (centre_x, bottom),
        (centre_x, top),
        (centre_x, centre_y),
    ]
    .into_iter()
    .map(|(x, y)| Rect::new(x, y, width, height))
    .find(|place| obstacles.clear(&place.grown(CLEARANCE)))
}

/// How text is laid out around its anchor point, as plotters' SVG backend
/// writes it (`text-anchor` and `dy`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Text to the right of the anchor, above it.
    RightAbove,
    /// Text to the left of the anchor, above it.
    LeftAbove,
    /// Text to the right of the anchor, below it.
    RightBelow,
    /// Text to the left of the anchor, below it.
    LeftBelow,
}

/// The box of a text of `size` (width, height) px at `anchor` on `side`.
pub fn text_box(anchor: (f64, f64), (width, height): (f64, f64), side: Side) -> Rect {
    let left = match side {
        Side::RightAbove | Side::RightBelow => anchor.0,
        Side::LeftAbove | Side::LeftBelow => anchor.0 - width,
    };
    let top = match side {
        Side::RightAbove | Side::LeftAbove => anchor.1 - height,
        Side::RightBelow | Side::LeftBelow => anchor.1,
    };
    Rect::new(left, top, width, height)
}

/// The side of `anchor` on which a text of `size` stays inside `area`:
/// right and above if it can, else the side with the room.
pub fn inside_side(area: &Rect, anchor: (f64, f64), size: (f64, f64)) -> Side {
    let right = anchor.0 + size.0 <= area.right;
    let above = anchor.1 - size.1 >= area.top;
    match (right, above) {
        (true, true) => Side::RightAbove,
        (false, true) => Side::LeftAbove,
        (true, false) => Side::RightBelow,
        (false, false) => Side::LeftBelow,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const AREA: Rect = Rect {
        left: 0.0,
        top: 0.0,
        right: 400.0,
        bottom: 200.0,
    };

    #[test]
    fn segments_cross_a_box_through_it_or_ending_in_it() {
        let r = Rect::new(10.0, 10.0, 10.0, 10.0);
        assert!(r.crosses((0.0, 15.0), (30.0, 15.0)), "straight through");
        assert!(r.crosses((15.0, 15.0), (15.0, 16.0)), "inside");
        assert!(r.crosses((0.0, 0.0), (30.0, 30.0)), "diagonal");
        assert!(!r.crosses((0.0, 0.0), (30.0, 0.0)), "above");
        assert!(!r.crosses((0.0, 25.0), (25.0, 50.0)), "below the corner");
        assert!(!r.crosses((21.0, 0.0), (21.0, 30.0)), "beside");
        assert!(r.crosses((20.0, 0.0), (20.0, 30.0)), "along an edge");
    }

    #[test]
    fn the_legend_takes_the_first_free_place_of_nine() {
        let size = (100.0, 50.0);
        let free = Obstacles::default();
        let upper_right = free_place(&AREA, size, &free).unwrap();
        assert_eq!(upper_right, Rect::new(290.0, 10.0, 100.0, 50.0));
        // A curve along the top: the lower left is the first clear corner.
        let along_the_top = Obstacles {
            paths: vec![vec![(0.0, 30.0), (400.0, 30.0)]],
            boxes: Vec::new(),
        };
        let place = free_place(&AREA, size, &along_the_top).unwrap();
        assert_eq!(place, Rect::new(10.0, 140.0, 100.0, 50.0));
        // Curves near the top and the bottom: the right, half-way down.
        let both = Obstacles {
            paths: vec![
                vec![(0.0, 30.0), (400.0, 30.0)],
                vec![(0.0, 170.0), (400.0, 170.0)],
            ],
            boxes: Vec::new(),
        };
        assert_eq!(
            free_place(&AREA, size, &both).unwrap(),
            Rect::new(290.0, 75.0, 100.0, 50.0)
        );
        // A marker box in the way counts too; a full area has no place.
        let marker = Obstacles {
            paths: Vec::new(),
            boxes: vec![Rect::new(300.0, 20.0, 5.0, 5.0)],
        };
        assert_eq!(free_place(&AREA, size, &marker).unwrap().left, 10.0);
        let everywhere = Obstacles {
            paths: (0..40)
                .map(|i| vec![(0.0, f64::from(i) * 5.0), (400.0, f64::from(i) * 5.0)])
                .collect(),
            boxes: Vec::new(),
        };
        assert_eq!(free_place(&AREA, size, &everywhere), None);
        assert_eq!(free_place(&AREA, (500.0, 10.0), &free), None);
    }

    #[test]
    fn a_label_turns_to_the_side_with_room() {
        let size = (40.0, 12.0);
        assert_eq!(inside_side(&AREA, (100.0, 100.0), size), Side::RightAbove);
        assert_eq!(inside_side(&AREA, (390.0, 100.0), size), Side::LeftAbove);
        assert_eq!(inside_side(&AREA, (100.0, 5.0), size), Side::RightBelow);
        assert_eq!(inside_side(&AREA, (390.0, 5.0), size), Side::LeftBelow);
        for (anchor, side) in [
            ((390.0, 5.0), Side::LeftBelow),
            ((100.0, 100.0), Side::RightAbove),
        ] {
            let r = text_box(anchor, size, side);
            assert!(AREA.contains((r.left, r.top)) && AREA.contains((r.right, r.bottom)));
        }
    }
}
