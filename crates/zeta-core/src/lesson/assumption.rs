//! What a step's prose assumes: a regime (`assumes = "critically damped"`)
//! or a comparison (`assumes = "zeta > 1"`, `"c >= 0"`, `"x0 = 0"`), possibly
//! chained (`"0 <= zeta < 1"`: every neighbouring pair holds), and the one
//! line the lesson pane shows when the live parameters break it.

use crate::expr::Expr;
use crate::format::{damping_ratio, number};
use crate::physics::Regime;

use super::pretty::{self, Style};
use super::slips::close;
use super::step_scope::StepScope;

/// How near the two sides of `=` (and of `≤`, `≥` at equality) must be:
/// the critical tolerance of the regimes, relative, so that c = 4 with
/// m = 0.1, k = 40 counts as ζ = 1 whatever the rounding.
const EQUAL: f64 = 1e-9;

/// A condition on the live parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum Assumption {
    Regime(Regime),
    /// `sides[0] ops[0] sides[1] ops[1] sides[2] …`, one more side than operators.
    Compare {
        sides: Vec<Expr>,
        ops: Vec<Op>,
    },
}

/// A comparison operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
    Equal,
}

impl Op {
    /// As written in a lesson (`<=` or `≤` …), longest first.
    const WRITTEN: [(&'static str, Op); 7] = [
        ("<=", Op::LessEqual),
        (">=", Op::GreaterEqual),
        ("≤", Op::LessEqual),
        ("≥", Op::GreaterEqual),
        ("<", Op::Less),
        (">", Op::Greater),
        ("=", Op::Equal),
    ];

    fn symbol(self) -> &'static str {
        match self {
            Op::Less => "<",
            Op::LessEqual => "≤",
            Op::Greater => ">",
            Op::GreaterEqual => "≥",
            Op::Equal => "=",
        }
    }

    fn holds(self, lhs: f64, rhs: f64) -> bool {
        match self {
            Op::Less => lhs < rhs,
            Op::LessEqual => lhs <= rhs || close(lhs, rhs, EQUAL),
            Op::Greater => lhs > rhs,
            Op::GreaterEqual => lhs >= rhs || close(lhs, rhs, EQUAL),
            Op::Equal => close(lhs, rhs, EQUAL),
        }
    }
}

/// The regimes by name, with the condition on ζ each stands for.
const REGIMES: [(Regime, &str); 5] = [
    (Regime::Undamped, "ζ = 0"),
    (Regime::Underdamped, "0 < ζ < 1"),
    (Regime::CriticallyDamped, "ζ = 1"),
    (Regime::Overdamped, "ζ > 1"),
    (Regime::Unstable, "ζ < 0"),
];

impl Assumption {
    /// A regime's name, or `lhs op rhs` (chained: `0 <= zeta < 1`) over the lesson's names; the
    /// error says what is wrong, with the character column when known.
    pub fn parse(text: &str) -> Result<Assumption, (String, Option<usize>)> {
        let trimmed = text.trim();
        if let Some(&(regime, _)) = REGIMES.iter().find(|(r, _)| r.name() == trimmed) {
            return Ok(Assumption::Regime(regime));
        }
        let operators = operators(text);
        if operators.is_empty() {
            let regimes: Vec<&str> = REGIMES.iter().map(|(r, _)| r.name()).collect();
            return Err((
                format!(
                    "an assumption is a regime ({}) or a comparison such as zeta > 1",
                    regimes.join(", ")
                ),
                None,
            ));
        }
        let columns = |bytes: usize| text[..bytes].chars().count();
        let side = |from: usize, to: usize| {
            Expr::parse(&text[from..to]).map_err(|e| {
                (
                    e.kind().to_string(),
                    e.position().map(|p| p + columns(from)),
                )
            })
        };
        let mut sides = Vec::with_capacity(operators.len() + 1);
        let mut from = 0;
        for &(at, written, _) in &operators {
            sides.push(side(from, at)?);
            from = at + written.len();
        }
        sides.push(side(from, text.len())?);
        let ops = operators.iter().map(|&(_, _, op)| op).collect();
        Ok(Assumption::Compare { sides, ops })
    }

    /// The condition for people: `ζ = 1 (critically damped)`, `ζ > 1`.
    pub fn describe(&self) -> String {
        match self {
            Assumption::Regime(regime) => {
                let condition = REGIMES
                    .iter()
                    .find(|(r, _)| r == regime)
                    .map_or("", |c| c.1);
                format!("{condition} ({})", regime.name())
            }
            Assumption::Compare { sides, ops } => {
                let mut written = symbolic(&sides[0]);
                for (op, side) in ops.iter().zip(&sides[1..]) {
                    written.push_str(&format!(" {} {}", op.symbol(), symbolic(side)));
                }
                written
            }
        }
    }

    /// `None` when the assumption holds in `scope`; else the live value it
    /// is about, `ζ = 1.100` (or why it has none).
    pub fn broken(&self, scope: &StepScope) -> Option<String> {
        match self {
            Assumption::Regime(regime) => {
                let physics = scope.setting().physics();
                (physics.regime() != *regime)
                    .then(|| format!("ζ = {}", damping_ratio(physics.derived().zeta)))
            }
            Assumption::Compare { sides, ops } => {
                let values: Vec<_> = sides.iter().map(|side| scope.evaluate(side)).collect();
                let holds = ops.iter().enumerate().all(|(i, op)| {
                    matches!((&values[i], &values[i + 1]), (Ok(l), Ok(r)) if op.holds(*l, *r))
                });
                // The side the condition is about: the first that is not a bare number.
                let about = sides
                    .iter()
                    .position(|side| side.source().trim().parse::<f64>().is_err())
                    .unwrap_or(0);
                (!holds).then(|| match &values[about] {
                    Ok(value) => format!("{} = {}", symbolic(&sides[about]), number(*value)),
                    Err(error) => error.message().to_string(),
                })
            }
        }
    }
}

/// The comparison operators in `text`, left to right (`<=` before `<`
/// where both start; one right after another is not): byte position,
/// as written, operator.
fn operators(text: &str) -> Vec<(usize, &'static str, Op)> {
    let mut found: Vec<(usize, &'static str, Op)> = Vec::new();
    let mut at = 0;
    while at < text.len() {
        match Op::WRITTEN
            .iter()
            .find(|(written, _)| text[at..].starts_with(written))
        {
            // An operator right after another (`>>`) is left to its side, whose
            // parse says it is unexpected there.
            Some(&(written, op)) => {
                if found
                    .last()
                    .is_none_or(|&(before, w, _)| before + w.len() != at)
                {
                    found.push((at, written, op));
                }
                at += written.len();
            }
            None => at += text[at..].chars().next().map_or(1, char::len_utf8),
        }
    }
    found
}

/// `expr` as symbols (`ζ`, `c/c_cr`), or as written.
fn symbolic(expr: &Expr) -> String {
    pretty::write(expr, Style::Symbolic).unwrap_or_else(|| expr.source().trim().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::setting::reference_with_damping;

    #[test]
    fn a_regime_holds_or_says_the_live_zeta() {
        let critical = Assumption::parse("critically damped").unwrap();
        assert_eq!(critical.describe(), "ζ = 1 (critically damped)");
        assert_eq!(
            critical.broken(&StepScope::new(&reference_with_damping(4.0))),
            None
        );
        assert_eq!(
            critical.broken(&StepScope::new(&reference_with_damping(4.4))),
            Some("ζ = 1.100".to_string())
        );
    }

    #[test]
    fn a_comparison_holds_or_says_the_value_of_its_left_side() {
        let over = Assumption::parse("zeta >= 1").unwrap();
        assert_eq!(over.describe(), "ζ ≥ 1");
        assert_eq!(
            over.broken(&StepScope::new(&reference_with_damping(8.0))),
            None
        );
        assert_eq!(
            over.broken(&StepScope::new(&reference_with_damping(2.0))),
            Some("ζ = 0.500".to_string())
        );
        assert_eq!(
            Assumption::parse("x0 = 0.1")
                .unwrap()
                .broken(&StepScope::new(&reference_with_damping(1.0))),
            None
        );
    }

    #[test]
    fn a_chained_comparison_needs_every_pair_and_says_the_named_side() {
        let light = Assumption::parse("0 <= zeta < 1").unwrap();
        assert_eq!(light.describe(), "0 ≤ ζ < 1");
        for holding in [0.0, 0.5, 3.9] {
            assert_eq!(
                light.broken(&StepScope::new(&reference_with_damping(holding))),
                None
            );
        }
        assert_eq!(
            light.broken(&StepScope::new(&reference_with_damping(-8.0))),
            Some("ζ = -2.000".to_string())
        );
        assert_eq!(
            light.broken(&StepScope::new(&reference_with_damping(8.0))),
            Some("ζ = 2.000".to_string())
        );
        assert_eq!(
            Assumption::parse("0 <= zeta < 1 +").unwrap_err().1,
            Some(14)
        );
    }

    #[test]
    fn a_bad_assumption_says_why_and_where() {
        assert!(
            Assumption::parse("very damped")
                .unwrap_err()
                .0
                .contains("a regime")
        );
        assert_eq!(Assumption::parse("zeta > 1 +").unwrap_err().1, Some(9),);
    }
}
