//! `[vary]`: how a lesson's values vary from student to student. Each
//! parameter that varies has a grid (`m = { from = 0.05, to = 0.5, step =
//! 0.01 }`: 0.05, 0.06, … 0.5, each as likely) or a formula over the drawn
//! values (`c = "2*sqrt(k*m)"`, to keep a lesson critically damped); a
//! lesson with a record may draw it as a mystery system (`record =
//! "mystery"`, the system `zeta --seed` draws). The draw itself, and what
//! makes a candidate acceptable, is [`crate::draw`]'s.

use crate::draw::random::Stream;
use crate::expr::{self, Expr};
use crate::format::number_text;

use super::parameters::Inputs;
use super::source::Location;

/// The largest number of points a grid may have.
pub const MAX_POINTS: f64 = 1e9;

/// The significant digits a formula's value is written with: enough that
/// `c = "2*sqrt(k*m)"` stays within the critical tolerance (1e−9) of ζ = 1.
pub const FOLLOWS_DIGITS: usize = 12;

/// The value `[vary]` gives `record` to draw a lesson's record.
pub const MYSTERY: &str = "mystery";

/// A lesson's `[vary]`, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// In the order of the lesson's parameters (the panel's), whatever the
    /// order written: the order the values are drawn in.
    entries: Vec<Entry>,
    /// Whether the lesson's record is drawn too (after the parameters).
    record: bool,
    /// Where the `[vary]` table was written.
    pub at: Location,
}

/// One parameter that varies.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub name: String,
    pub rule: Rule,
}

/// How it varies.
#[derive(Debug, Clone, PartialEq)]
pub enum Rule {
    Grid(Grid),
    /// Computed from the drawn values (and the others' starting values).
    Follows(Expr),
}

/// `from`, `from + step`, … up to `to`, each written with the decimals of
/// `step` (so 0.1 + 3·0.01 is 0.13, not 0.13000000000000001).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    from: f64,
    step: f64,
    /// How many points: ⌊(to − from)/step⌋ + 1.
    points: u64,
    decimals: usize,
}

impl Grid {
    /// The grid of a range, or why it is none.
    pub fn new(from: f64, to: f64, step: f64) -> Result<Grid, String> {
        if !(from.is_finite() && to.is_finite() && step.is_finite()) {
            return Err("from, to and step must be finite numbers".to_string());
        }
        if step <= 0.0 {
            return Err(format!(
                "step must be greater than 0, got {}",
                number_text(step)
            ));
        }
        if to < from {
            return Err(format!(
                "from ({}) must not be above to ({})",
                number_text(from),
                number_text(to)
            ));
        }
        let span = (to - from) / step;
        if span > MAX_POINTS {
            return Err(format!(
                "from {} to {} in steps of {} is more than {MAX_POINTS:e} values: take a larger step",
                number_text(from),
                number_text(to),
                number_text(step)
            ));
        }
        // A range written in steps (0.05 to 0.5 by 0.01) ends on a point
        // despite the rounding of (to − from)/step.
        let points = (span * (1.0 + 1e-12) + 1e-9).floor() as u64 + 1;
        Ok(Grid {
            from,
            step,
            points,
            decimals: decimals(step).max(decimals(from)),
        })
    }

    /// How many values the grid has.
    pub fn points(&self) -> u64 {
        self.points
    }

    /// Point `index` (from 0), rounded to the grid's decimals.
    pub fn value(&self, index: u64) -> f64 {
        let value = self.from + index as f64 * self.step;
        format!("{value:.*}", self.decimals)
            .parse()
            .unwrap_or(value)
    }

    /// A point drawn from `stream`, each as likely.
    pub fn draw(&self, stream: &mut Stream) -> f64 {
        self.value(stream.below(self.points))
    }
}

/// The decimals of `x` as its shortest text writes them: 0.01 → 2,
/// 2.5e-4 → 5, 40 → 0.
fn decimals(x: f64) -> usize {
    let text = number_text(x.abs());
    let (mantissa, exponent) = match text.split_once('e') {
        Some((mantissa, exponent)) => (mantissa, exponent.parse::<i64>().unwrap_or(0)),
        None => (text.as_str(), 0),
    };
    let fraction = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i64;
    (fraction - exponent).clamp(0, 17) as usize
}

impl Vary {
    /// The checked entries (each a parameter of the lesson, in any order)
    /// and whether the record is drawn.
    pub fn new(entries: Vec<Entry>, record: bool, inputs: &Inputs, at: Location) -> Vary {
        let mut entries = entries;
        let order = inputs.names();
        entries.sort_by_key(|entry| order.iter().position(|&n| n == entry.name));
        Vary {
            entries,
            record,
            at,
        }
    }

    /// The entries, in the order they are drawn.
    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// Whether the lesson's record is drawn as a mystery system.
    pub fn draws_record(&self) -> bool {
        self.record
    }

    /// The starting texts of one draw from `stream`: each grid's value, then
    /// each formula's, over the drawn values and the other parameters'
    /// starting texts; the parameters that do not vary keep their texts.
    /// An error says why a formula has no value.
    pub fn texts(&self, inputs: &Inputs, stream: &mut Stream) -> Result<Vec<String>, String> {
        let mut texts = inputs.start_texts();
        let names = inputs.names();
        let index = |name: &str| names.iter().position(|&n| n == name);
        for entry in &self.entries {
            if let (Rule::Grid(grid), Some(i)) = (&entry.rule, index(&entry.name)) {
                texts[i] = number_text(grid.draw(stream));
            }
        }
        for entry in &self.entries {
            let (Rule::Follows(formula), Some(i)) = (&entry.rule, index(&entry.name)) else {
                continue;
            };
            texts[i] = formula.source().to_string();
            let definitions: Vec<(&str, &str)> = names
                .iter()
                .zip(&texts)
                .map(|(name, text)| (*name, text.as_str()))
                .collect();
            let values =
                expr::resolve(&definitions, &()).map_err(|e| format!("{}: {e}", entry.name))?;
            let value = values
                .iter()
                .find(|(n, _)| *n == entry.name)
                .map_or(0.0, |&(_, v)| v);
            texts[i] = significant(value, FOLLOWS_DIGITS);
        }
        Ok(texts)
    }
}

/// `value` rounded to `digits` significant digits, as its shortest text.
fn significant(value: f64, digits: usize) -> String {
    let rounded: f64 = format!("{value:.*e}", digits.saturating_sub(1))
        .parse()
        .unwrap_or(value);
    number_text(rounded)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_grid_ends_on_its_last_point_and_writes_the_steps_decimals() {
        let grid = Grid::new(0.05, 0.5, 0.01).unwrap();
        assert_eq!(grid.points(), 46);
        assert_eq!(grid.value(0), 0.05);
        assert_eq!(grid.value(8), 0.13);
        assert_eq!(grid.value(45), 0.5);
        let whole = Grid::new(20.0, 80.0, 1.0).unwrap();
        assert_eq!((whole.points(), whole.value(60)), (61, 80.0));
        let single = Grid::new(3.0, 3.0, 0.5).unwrap();
        assert_eq!((single.points(), single.value(0)), (1, 3.0));
        assert_eq!(Grid::new(0.0, 1.0, 0.3).unwrap().points(), 4);
    }

    #[test]
    fn a_bad_range_says_why() {
        assert!(
            Grid::new(1.0, 0.0, 0.1)
                .unwrap_err()
                .contains("must not be above")
        );
        assert!(
            Grid::new(0.0, 1.0, 0.0)
                .unwrap_err()
                .contains("greater than 0")
        );
        assert!(
            Grid::new(0.0, f64::INFINITY, 1.0)
                .unwrap_err()
                .contains("finite")
        );
        assert!(
            Grid::new(0.0, 1e12, 1e-3)
                .unwrap_err()
                .contains("larger step")
        );
    }

    #[test]
    fn decimals_come_from_the_shortest_text() {
        assert_eq!(decimals(0.01), 2);
        assert_eq!(decimals(2.5e-4), 5);
        assert_eq!(decimals(40.0), 0);
        assert_eq!(decimals(0.5), 1);
        assert_eq!(decimals(1e21), 0);
    }

    #[test]
    fn draws_keep_the_other_texts_and_compute_the_formulas_last() {
        let inputs = Inputs::theory(["0.1", "0.5", "40", "0.1", "10"].map(String::from));
        let entries = vec![
            Entry {
                name: "c".to_string(),
                rule: Rule::Follows(Expr::parse("2*sqrt(k*m)").unwrap()),
            },
            Entry {
                name: "k".to_string(),
                rule: Rule::Grid(Grid::new(20.0, 80.0, 1.0).unwrap()),
            },
        ];
        let vary = Vary::new(entries, false, &inputs, Location { line: 1, column: 1 });
        assert_eq!(vary.entries()[0].name, "c", "in the panel's order");
        let mut stream = Stream::new(&["test"]);
        let texts = vary.texts(&inputs, &mut stream).unwrap();
        assert_eq!([&texts[0], &texts[3], &texts[4]], ["0.1", "0.1", "10"]);
        let k: f64 = texts[2].parse().unwrap();
        assert!((20.0..=80.0).contains(&k) && k.fract() == 0.0, "{k}");
        let c: f64 = texts[1].parse().unwrap();
        assert!((c / (2.0 * (k * 0.1f64).sqrt()) - 1.0).abs() < 1e-11, "{c}");
        let again = vary.texts(&inputs, &mut Stream::new(&["test"])).unwrap();
        assert_eq!(texts, again, "the same stream, the same texts");
    }
}
