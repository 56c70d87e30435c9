//! Example 2 of the tutorial: a bicycle's front wheel assembly, a mass m on
//! two parallel spring-dampers (stiffness k1, damping c1 each):
//!
//! ```text
//! m·ÿ = −k1·y − k1·y − c1·ẏ − c1·ẏ,   i.e.   m·ÿ + 2·c1·ẏ + 2·k1·y = 0
//! ```
//!
//! y is the wheel's displacement from equilibrium, positive away from the
//! frame the spring-dampers stand on: y < 0 compresses them. The model is
//! linear, so its equivalent system (m, 2·c1, 2·k1) is exact.

use crate::physics::figures::Overshoot;
use crate::physics::ode::OdeSystem;
use crate::physics::{Figures, Params, Response};

use super::simulation::Dynamics;
use super::validation::{ModelError, Rule, check, check_equivalent};

/// The parameters of the wheel assembly, in SI units (kg, N/m, N·s/m, m, m/s).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bicycle {
    /// The wheel and tyre, kg.
    pub m: f64,
    /// The stiffness of each of the two springs, N/m.
    pub k1: f64,
    /// The damping of each of the two dampers, N·s/m.
    pub c1: f64,
    /// The initial displacement y(0), m.
    pub y0: f64,
    /// The initial velocity ẏ(0), m/s (negative compresses).
    pub v0: f64,
    /// The spring-dampers' length at equilibrium, m: only for drawing, the
    /// motion does not depend on it (the tutorial gives none).
    pub rest_length: f64,
}

impl Bicycle {
    /// The tutorial's wheel: m = 3 kg, k1 = 50000 N/m, y0 = 0, v0 = −1 m/s
    /// (compressing), with c1 = 547.72 N·s/m, the tutorial's five digits of
    /// 100·√30 = 547.7225575… (they fall 4.7e-6 short of critical in ζ).
    pub const TUTORIAL: Bicycle = Bicycle {
        m: 3.0,
        k1: 50000.0,
        c1: 547.72,
        y0: 0.0,
        v0: -1.0,
        rest_length: 0.1,
    };

    /// The wheel of the parameters a student sets ([`Self::NAMES`]), each
    /// looked up by name; `None` when one is missing. The rest length, which
    /// only the drawing uses, is [`Self::TUTORIAL`]'s. Not validated: see
    /// [`Self::validate`].
    pub fn from_values(value: impl Fn(&str) -> Option<f64>) -> Option<Bicycle> {
        Some(Bicycle {
            m: value("m")?,
            k1: value("k1")?,
            c1: value("c1")?,
            y0: value("y0")?,
            v0: value("v0")?,
            ..Bicycle::TUTORIAL
        })
    }

    /// The names of the parameters a student sets, in the order of [`Self::named`].
    pub const NAMES: [&'static str; 5] = ["m", "k1", "c1", "y0", "v0"];

    /// The parameters a student sets with their names.
    pub fn named(&self) -> [(&'static str, f64); 5] {
        [
            ("m", self.m),
            ("k1", self.k1),
            ("c1", self.c1),
            ("y0", self.y0),
            ("v0", self.v0),
        ]
    }

    /// Checks every value is finite and at most 1e50 in magnitude; m > 0,
    /// k1 > 0 (without springs ζ is undefined), c1 ≥ 0 (a damper only
    /// dissipates), rest length > 0; and the equivalent system in range.
    pub fn validate(&self) -> Result<(), ModelError> {
        check(&[
            ("m", self.m, Rule::Positive("greater than 0 kg")),
            (
                "k1",
                self.k1,
                Rule::Positive(
                    "greater than 0 N/m (without a spring the damping ratio is undefined)",
                ),
            ),
            (
                "c1",
                self.c1,
                Rule::NonNegative("at least 0 N·s/m (a damper only dissipates)"),
            ),
            ("y0", self.y0, Rule::Any),
            ("v0", self.v0, Rule::Any),
            (
                "rest_length",
                self.rest_length,
                Rule::Positive("greater than 0 m"),
            ),
        ])?;
        check_equivalent(&self.equivalent(), ["m", "c1", "k1", "y0", "v0"])
    }

    /// The equivalent system m·ẍ + c·ẋ + k·x = 0 with c = 2·c1, k = 2·k1,
    /// x0 = y0, v0 = v0 (exact: the model is linear).
    pub fn equivalent(&self) -> Params {
        Params {
            m: self.m,
            c: 2.0 * self.c1,
            k: 2.0 * self.k1,
            x0: self.y0,
            v0: self.v0,
        }
    }

    /// ÿ = −(2·c1·ẏ + 2·k1·y)/m, m/s².
    pub fn acceleration_at(&self, y: f64, v: f64) -> f64 {
        -2.0 * (self.c1 * v + self.k1 * y) / self.m
    }

    /// How far the wheel swings past equilibrium, from the exact response:
    /// the largest excursion on the other side after y first changes sign at
    /// t > 0 (|y| in m, and as a fraction of the first peak). `None` when y
    /// never changes sign after it first leaves 0: the wheel does not oscillate.
    pub fn overshoot(&self) -> Option<Overshoot> {
        Figures::new(&Response::new(&self.equivalent())).overshoot
    }

    /// Whether y changes sign after it first leaves 0 (the tutorial's "oscillations").
    pub fn oscillates(&self) -> bool {
        self.overshoot().is_some()
    }

    /// Where everything is at displacement y, for drawing the assembly.
    pub fn geometry(&self, y: f64) -> BicycleGeometry {
        BicycleGeometry {
            wheel_centre_height: self.rest_length + y,
            rest_length: self.rest_length,
        }
    }
}

impl Default for Bicycle {
    fn default() -> Self {
        Bicycle::TUTORIAL
    }
}

/// The wheel assembly drawn at one displacement: heights above the frame
/// the spring-dampers stand on, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BicycleGeometry {
    /// rest length + y: also the length of the spring-dampers, which run
    /// from the frame (height 0) to the wheel's centre.
    pub wheel_centre_height: f64,
    /// The spring-dampers' length at equilibrium: shorter means compressed.
    pub rest_length: f64,
}

/// y = (y, ẏ), y′ = (ẏ, ÿ).
impl OdeSystem<2> for Bicycle {
    fn derivatives(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = self.acceleration_at(y[0], y[1]);
    }
}

impl Dynamics for Bicycle {
    fn initial_state(&self) -> [f64; 2] {
        [self.y0, self.v0]
    }

    fn linear_model(&self) -> Params {
        self.equivalent()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const B: Bicycle = Bicycle::TUTORIAL;

    #[test]
    fn the_equivalent_system_doubles_spring_and_damper() {
        assert_eq!(
            B.equivalent(),
            Params {
                m: 3.0,
                c: 1095.44,
                k: 100000.0,
                x0: 0.0,
                v0: -1.0
            }
        );
        assert_eq!(B.acceleration_at(0.0, -1.0), 2.0 * 547.72 / 3.0);
    }

    #[test]
    fn light_damping_overshoots_by_the_classical_ratio() {
        let light = Bicycle { c1: 100.0, ..B };
        let overshoot = light.overshoot().unwrap();
        let zeta = 100.0 / 547.722_557_505_166_1;
        let ratio = (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
        assert!((overshoot.fraction - ratio).abs() < 1e-12, "{overshoot:?}");
        assert!(light.oscillates());
    }

    #[test]
    fn at_and_beyond_critical_it_does_not_oscillate() {
        assert!(!Bicycle { c1: 548.0, ..B }.oscillates());
        assert!(
            !Bicycle {
                c1: 100.0 * 30f64.sqrt(),
                ..B
            }
            .oscillates()
        );
        assert!(!Bicycle { v0: 0.0, ..B }.oscillates(), "at rest");
    }

    #[test]
    fn geometry_shortens_the_springs_when_compressed() {
        let g = B.geometry(-0.004);
        assert!(g.wheel_centre_height < g.rest_length);
        assert_eq!(B.geometry(0.0).wheel_centre_height, B.rest_length);
    }

    #[test]
    fn from_values_reads_every_name() {
        let light = Bicycle { c1: 100.0, ..B };
        let lookup = |name: &str| {
            light
                .named()
                .iter()
                .find(|(n, _)| *n == name)
                .map(|&(_, v)| v)
        };
        assert_eq!(Bicycle::from_values(lookup), Some(light));
        let without_k1 = |name: &str| if name == "k1" { None } else { lookup(name) };
        assert_eq!(Bicycle::from_values(without_k1), None);
    }

    #[test]
    fn invalid_parameters_are_named() {
        let cases = [
            (Bicycle { m: -3.0, ..B }, "m"),
            (Bicycle { k1: 0.0, ..B }, "k1"),
            (Bicycle { c1: -1.0, ..B }, "c1"),
            (
                Bicycle {
                    v0: f64::INFINITY,
                    ..B
                },
                "v0",
            ),
            (
                Bicycle {
                    rest_length: 0.0,
                    ..B
                },
                "rest_length",
            ),
            (Bicycle { k1: 1e50, ..B }, "k1"),
        ];
        for (bicycle, name) in cases {
            let error = bicycle.validate().unwrap_err();
            assert_eq!(error.name(), name, "{error}");
        }
        assert_eq!(B.validate(), Ok(()));
    }
}
