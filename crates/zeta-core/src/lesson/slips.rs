//! The usual slips behind a wrong value, recognised by how the typed value
//! relates to the expected one: a factor 2 or ½, the wrong sign, the
//! reciprocal, a factor 2π (rad/s for Hz, a period for a frequency),
//! degrees for radians, a unit prefix off by 1000. A slip that is about
//! units is told only for an answer in a unit it can be about
//! ([`UnitClass`]): a pure number (ζ) has no 2π, degrees or prefix.

use std::f64::consts::{PI, TAU};

/// How a slip turns the expected value e into the typed one.
#[derive(Debug, Clone, Copy)]
enum Relation {
    /// typed = factor·e
    Times(f64),
    /// typed = 1/e
    Reciprocal,
}

/// Which answers a slip can be told for, by the answer's unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum UnitClass {
    /// Any answer, a pure number included.
    Any,
    /// A frequency or a time: `rad/s`, `Hz`, `1/s`, `s`.
    FrequencyOrTime,
    /// An angle: `rad`.
    Angle,
    /// A unit that takes a prefix (m, s, N·s/m, J …): not empty, no `rad`.
    Prefixable,
}

impl UnitClass {
    /// Whether an answer in `unit` belongs to the class.
    fn admits(self, unit: &str) -> bool {
        match self {
            UnitClass::Any => true,
            UnitClass::FrequencyOrTime => matches!(unit, "rad/s" | "Hz" | "1/s" | "s"),
            UnitClass::Angle => unit == "rad",
            UnitClass::Prefixable => !unit.is_empty() && !unit.contains("rad"),
        }
    }
}

/// The slips, in the order they are tried, each with the answers it is
/// told for and what to tell the student.
const SLIPS: &[(Relation, UnitClass, &str)] = &[
    (
        Relation::Times(-1.0),
        UnitClass::Any,
        "the right size with the wrong sign: check the sign of each term",
    ),
    (
        Relation::Times(2.0),
        UnitClass::Any,
        "twice the answer: a factor 2 too many (is a ½ or a 2 where it belongs?)",
    ),
    (
        Relation::Times(0.5),
        UnitClass::Any,
        "half the answer: a factor 2 missing (is a 2 or a ½ where it does not belong?)",
    ),
    (
        Relation::Reciprocal,
        UnitClass::Any,
        "the reciprocal of the answer: one ratio is upside down",
    ),
    (
        Relation::Times(TAU),
        UnitClass::FrequencyOrTime,
        "2π times the answer: rad/s where Hz is asked, or a frequency for a period",
    ),
    (
        Relation::Times(1.0 / TAU),
        UnitClass::FrequencyOrTime,
        "the answer divided by 2π: Hz where rad/s is asked, or a period for a frequency",
    ),
    (
        Relation::Times(180.0 / PI),
        UnitClass::Angle,
        "the answer in degrees: it is asked in radians",
    ),
    (
        Relation::Times(1000.0),
        UnitClass::Prefixable,
        "1000 times the answer: a unit prefix off (ms for s, mm for m)",
    ),
    (
        Relation::Times(0.001),
        UnitClass::Prefixable,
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

/// The slip, among those told for an answer in `unit`, that turns every
/// expected value of `pairs` (typed, expected) into its typed one within
/// `tolerance`, if one does; what to tell the student. A zero expected
/// value tells no slip apart.
pub fn find(pairs: &[(f64, f64)], tolerance: f64, unit: &str) -> Option<&'static str> {
    if pairs.is_empty() || pairs.iter().any(|&(_, expected)| expected == 0.0) {
        return None;
    }
    let mut told = SLIPS.iter().filter(|(_, class, _)| class.admits(unit));
    told.find_map(|&(relation, _, message)| {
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
        in_unit(typed, expected, "s")
    }

    fn in_unit(typed: f64, expected: f64, unit: &str) -> Option<&'static str> {
        find(&[(typed, expected)], 0.01, unit)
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
        assert!(
            in_unit(e.to_degrees(), e, "rad")
                .unwrap()
                .contains("degrees")
        );
        assert!(one(1000.0 * e, e).unwrap().starts_with("1000 times"));
        assert!(one(e / 1000.0, e).unwrap().contains("thousandth"));
    }

    #[test]
    fn unit_slips_are_told_only_for_answers_in_a_unit_they_are_about() {
        let e = 0.125;
        let units = |typed: f64| {
            ["", "rad", "rad/s", "Hz", "1/s", "s", "m", "N·s/m"]
                .into_iter()
                .filter(|unit| in_unit(typed, e, unit).is_some())
                .collect::<Vec<_>>()
        };
        // 2π: frequencies and times only.
        assert_eq!(units(TAU * e), ["rad/s", "Hz", "1/s", "s"]);
        assert_eq!(units(e / TAU), ["rad/s", "Hz", "1/s", "s"]);
        // Degrees: angles only.
        assert_eq!(units(e.to_degrees()), ["rad"]);
        // A prefix: units that take one.
        assert_eq!(units(1000.0 * e), ["Hz", "1/s", "s", "m", "N·s/m"]);
        assert_eq!(units(e / 1000.0), ["Hz", "1/s", "s", "m", "N·s/m"]);
        // A pure number: only the factor 2, ½, the sign and the reciprocal.
        let all = ["", "rad", "rad/s", "Hz", "1/s", "s", "m", "N·s/m"];
        for typed in [-e, 2.0 * e, 0.5 * e, 1.0 / e] {
            assert_eq!(units(typed), all, "{typed}");
        }
    }

    #[test]
    fn no_slip_for_other_values_a_zero_answer_or_a_right_one() {
        assert_eq!(one(0.2, 0.125), None);
        assert_eq!(one(1.0, 0.0), None);
        // 1 is its own reciprocal: a right answer is no slip.
        assert_eq!(one(1.0, 1.0), None);
        // A formula slips the same way at every point, or not at all.
        assert!(find(&[(8.0, 4.0), (4.0, 2.0)], 0.01, "").is_some());
        assert_eq!(find(&[(8.0, 4.0), (2.0, 2.0)], 0.01, ""), None);
    }
}
