//! The usual slips behind a wrong value, recognised by how the typed value
//! relates to the expected one: a factor 2 or ½, the wrong sign, the
//! reciprocal, a factor 2π (rad/s for Hz, a period for a frequency),
//! degrees for radians, a unit prefix off by 1000.

use std::f64::consts::{PI, TAU};

/// How a slip turns the expected value e into the typed one.
#[derive(Debug, Clone, Copy)]
enum Relation {
    /// typed = factor·e
    Times(f64),
    /// typed = 1/e
    Reciprocal,
}

/// The slips, in the order they are tried, each with what to tell the student.
const SLIPS: &[(Relation, &str)] = &[
    (
        Relation::Times(-1.0),
        "the right size with the wrong sign: check the sign of each term",
    ),
    (
        Relation::Times(2.0),
        "twice the answer: a factor 2 too many (is a ½ or a 2 where it belongs?)",
    ),
    (
        Relation::Times(0.5),
        "half the answer: a factor 2 missing (c_cr = 2·√(k·m) has a 2)",
    ),
    (
        Relation::Reciprocal,
        "the reciprocal of the answer: one ratio is upside down",
    ),
    (
        Relation::Times(TAU),
        "2π times the answer: rad/s where Hz is asked, or a frequency for a period",
    ),
    (
        Relation::Times(1.0 / TAU),
        "the answer divided by 2π: Hz where rad/s is asked, or a period for a frequency",
    ),
    (
        Relation::Times(180.0 / PI),
        "the answer in degrees: it is asked in radians",
    ),
    (
        Relation::Times(1000.0),
        "1000 times the answer: a unit prefix off (ms for s, mm for m)",
    ),
    (
        Relation::Times(0.001),
        "a thousandth of the answer: a unit prefix off (s for ms, m for mm)",
    ),
];

/// Whether `typed` is within `tolerance` (relative; absolute when
/// `expected` is 0) of `expected`.
pub fn close(typed: f64, expected: f64, tolerance: f64) -> bool {
    let allowed = if expected == 0.0 {
        tolerance
    } else {
        tolerance * expected.abs()
    };
    (typed - expected).abs() <= allowed
}

/// The slip that turns every expected value of `pairs` (typed, expected)
/// into its typed one within `tolerance`, if one does; what to tell the
/// student. A zero expected value tells no slip apart.
pub fn find(pairs: &[(f64, f64)], tolerance: f64) -> Option<&'static str> {
    if pairs.is_empty() || pairs.iter().any(|&(_, expected)| expected == 0.0) {
        return None;
    }
    SLIPS.iter().find_map(|&(relation, message)| {
        pairs
            .iter()
            .all(|&(typed, expected)| {
                let slipped = match relation {
                    Relation::Times(factor) => factor * expected,
                    Relation::Reciprocal => 1.0 / expected,
                };
                close(typed, slipped, tolerance) && !close(typed, expected, tolerance)
            })
            .then_some(message)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(typed: f64, expected: f64) -> Option<&'static str> {
        find(&[(typed, expected)], 0.01)
    }

    #[test]
    fn each_slip_is_recognised() {
        let e = 0.125;
        assert!(one(-e, e).unwrap().contains("wrong sign"));
        assert!(one(2.0 * e, e).unwrap().starts_with("twice"));
        assert!(one(0.5 * e, e).unwrap().starts_with("half"));
        assert!(one(1.0 / e, e).unwrap().contains("reciprocal"));
        assert!(one(TAU * e, e).unwrap().starts_with("2π times"));
        assert!(one(e / TAU, e).unwrap().contains("divided by 2π"));
        assert!(one(e.to_degrees(), e).unwrap().contains("degrees"));
        assert!(one(1000.0 * e, e).unwrap().starts_with("1000 times"));
        assert!(one(e / 1000.0, e).unwrap().contains("thousandth"));
    }

    #[test]
    fn no_slip_for_other_values_a_zero_answer_or_a_right_one() {
        assert_eq!(one(0.2, 0.125), None);
        assert_eq!(one(1.0, 0.0), None);
        // 1 is its own reciprocal: a right answer is no slip.
        assert_eq!(one(1.0, 1.0), None);
        // A formula slips the same way at every point, or not at all.
        assert!(find(&[(8.0, 4.0), (4.0, 2.0)], 0.01).is_some());
        assert_eq!(find(&[(8.0, 4.0), (2.0, 2.0)], 0.01), None);
    }
}
