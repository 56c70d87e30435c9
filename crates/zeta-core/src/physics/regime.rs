//! The kind of motion, read off the damping ratio.

use std::fmt;

/// How close to 1 the damping ratio must be to count as critical damping:
/// |ζ − 1| ≤ 1e-9. Within it ωd ≤ ωn·√(2e-9) ≈ 4.5e-5·ωn, so the damped
/// period exceeds 2·10⁴ natural periods and no oscillation could ever be seen; the response itself is still
/// evaluated exactly, not by the critical formula.
pub const CRITICAL_TOLERANCE: f64 = 1e-9;

/// The five regimes of free motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Regime {
    /// c = 0: the motion oscillates forever at ωn.
    Undamped,
    /// 0 < ζ < 1: a decaying oscillation at ωd.
    Underdamped,
    /// ζ = 1: the fastest return to rest without oscillation.
    #[serde(rename = "critically damped")]
    CriticallyDamped,
    /// ζ > 1: a slow return to rest without oscillation.
    Overdamped,
    /// c < 0: negative damping feeds energy in and the motion grows.
    Unstable,
}

impl Regime {
    /// The regime of damping ratio `zeta` for damping coefficient `c`.
    pub fn classify(c: f64, zeta: f64) -> Regime {
        if c == 0.0 {
            Regime::Undamped
        } else if c < 0.0 {
            Regime::Unstable
        } else if (zeta - 1.0).abs() <= CRITICAL_TOLERANCE {
            Regime::CriticallyDamped
        } else if zeta < 1.0 {
            Regime::Underdamped
        } else {
            Regime::Overdamped
        }
    }

    /// The regime in words, as the CLI contract spells it.
    pub fn name(self) -> &'static str {
        match self {
            Regime::Undamped => "undamped",
            Regime::Underdamped => "underdamped",
            Regime::CriticallyDamped => "critically damped",
            Regime::Overdamped => "overdamped",
            Regime::Unstable => "unstable",
        }
    }

    /// Whether free motion in this regime eventually comes to rest.
    pub fn decays(self) -> bool {
        matches!(
            self,
            Regime::Underdamped | Regime::CriticallyDamped | Regime::Overdamped
        )
    }
}

impl fmt::Display for Regime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classifies_the_reference_cases() {
        assert_eq!(Regime::classify(0.5, 0.125), Regime::Underdamped);
        assert_eq!(Regime::classify(4.0, 1.0), Regime::CriticallyDamped);
        assert_eq!(Regime::classify(4.0, 1.0 - 1e-10), Regime::CriticallyDamped);
        assert_eq!(Regime::classify(4.0, 1.0 - 1e-8), Regime::Underdamped);
        assert_eq!(Regime::classify(8.0, 2.0), Regime::Overdamped);
        assert_eq!(Regime::classify(0.0, 0.0), Regime::Undamped);
        assert_eq!(Regime::classify(-0.5, -0.125), Regime::Unstable);
    }

    #[test]
    fn serializes_as_its_name() {
        let json = serde_json::to_string(&Regime::CriticallyDamped).unwrap();
        assert_eq!(json, "\"critically damped\"");
    }
}
