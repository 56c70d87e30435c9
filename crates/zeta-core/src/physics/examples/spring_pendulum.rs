//! Example 1 of the tutorial: a damped spring-pendulum, as the planar
//! multibody model it is simulated with.
//!
//! A massless rod of length l swings about a pivot at the origin and carries
//! a point mass m at its end; gravity g acts along −y. The angle θ is
//! measured from the downward vertical, counter-clockwise positive, so the
//! rod points along (sin θ, −cos θ). A translational spring-damper runs from
//! the rod's point P at l/2 to a fixed anchor A; it has stiffness k, natural
//! length L0 and damping c, and pulls along its own line n = (P − A)/L with
//! the force F = −[k·(L − L0) + c·L̇]·n, where L = |P − A|. Then
//!
//! ```text
//! m·l²·θ̈ = −m·g·l·sin θ + τ,   τ = (P × F)_z = −[k·(L − L0) + c·L̇]·L′(θ)
//! ```
//!
//! with L′ = dL/dθ = n·dP/dθ and L̇ = L′·θ̇ (the cross product with
//! dP/dθ = ẑ × P is the chain rule). Linearised about θ = 0 it is the
//! tutorial's m·l²·θ̈ + c·(l/2)²·θ̇ + (k·(l/2)² + m·g·l)·θ = 0.

use crate::physics::Params;
use crate::physics::ode::OdeSystem;

use super::simulation::Dynamics;
use super::validation::{ModelError, Rule, check, check_equivalent};

/// The parameters of the spring-pendulum, in SI units (kg, m, N/m, m/s²,
/// N·s/m, rad, rad/s; the anchor and natural length in m).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SpringPendulum {
    /// The point mass at the end of the rod, kg.
    pub m: f64,
    /// The length of the rod, m.
    pub l: f64,
    /// The spring's stiffness, N/m.
    pub k: f64,
    /// Gravity, m/s², acting along −y.
    pub g: f64,
    /// The damper's coefficient, N·s/m.
    pub c: f64,
    /// The initial angle θ(0), rad, counter-clockwise from the downward vertical.
    pub theta0: f64,
    /// The initial angular velocity θ̇(0), rad/s.
    pub theta_dot0: f64,
    /// The fixed end A of the spring-damper, (x, y) in m.
    pub anchor: [f64; 2],
    /// The spring's natural length L0, m.
    pub natural_length: f64,
}

impl SpringPendulum {
    /// The tutorial's pendulum: m = 2 kg, l = 0.5 m, k = 20 N/m, g = 9.81 m/s²,
    /// θ0 = 0.175 rad, θ̇0 = 0, with c = 21.08 N·s/m (the damping the
    /// tutorial designs for an envelope of 0.0035 rad at 3 s).
    ///
    /// The anchor (−0.25, −0.25) m = (−l/2, −l/2) and the natural length
    /// 0.25 m = l/2 make the spring horizontal and unstretched at θ = 0, so
    /// θ = 0 is the equilibrium and θ0 > 0 starts with the spring stretched.
    pub const TUTORIAL: SpringPendulum = SpringPendulum {
        m: 2.0,
        l: 0.5,
        k: 20.0,
        g: 9.81,
        c: 21.08,
        theta0: 0.175,
        theta_dot0: 0.0,
        anchor: [-0.25, -0.25],
        natural_length: 0.25,
    };

    /// The pendulum of the parameters a student sets ([`Self::NAMES`]), each
    /// looked up by name; `None` when one is missing. The anchor and the
    /// natural length are [`Self::TUTORIAL`]'s, as in `zeta simulate`: they
    /// do not move with l, so only at l = 0.5 m is the spring horizontal and
    /// unstretched at θ = 0. Not validated: see [`Self::validate`].
    pub fn from_values(value: impl Fn(&str) -> Option<f64>) -> Option<SpringPendulum> {
        Some(SpringPendulum {
            m: value("m")?,
            l: value("l")?,
            k: value("k")?,
            g: value("g")?,
            c: value("c")?,
            theta0: value("theta0")?,
            theta_dot0: value("theta_dot0")?,
            ..SpringPendulum::TUTORIAL
        })
    }

    /// The names of the parameters a student sets, in the order of [`Self::named`].
    pub const NAMES: [&'static str; 7] = ["m", "l", "k", "g", "c", "theta0", "theta_dot0"];

    /// The parameters a student sets with their names (the geometry of the
    /// anchor is fixed by the tutorial and not among them).
    pub fn named(&self) -> [(&'static str, f64); 7] {
        [
            ("m", self.m),
            ("l", self.l),
            ("k", self.k),
            ("g", self.g),
            ("c", self.c),
            ("theta0", self.theta0),
            ("theta_dot0", self.theta_dot0),
        ]
    }

    /// Checks every value is finite and at most 1e50 in magnitude; m > 0,
    /// l > 0, k ≥ 0, g ≥ 0, c ≥ 0 (a damper only dissipates), L0 ≥ 0, k > 0
    /// when g = 0 (something must pull the pendulum back); the anchor off the
    /// circle of radius l/2 that P moves on (else L can vanish and the
    /// spring's direction is undefined); and the linearised system in range.
    pub fn validate(&self) -> Result<(), ModelError> {
        check(&[
            ("m", self.m, Rule::Positive("greater than 0 kg")),
            ("l", self.l, Rule::Positive("greater than 0 m")),
            ("k", self.k, Rule::NonNegative("at least 0 N/m")),
            ("g", self.g, Rule::NonNegative("at least 0 m/s²")),
            (
                "c",
                self.c,
                Rule::NonNegative("at least 0 N·s/m (a damper only dissipates)"),
            ),
            ("theta0", self.theta0, Rule::Any),
            ("theta_dot0", self.theta_dot0, Rule::Any),
            ("anchor_x", self.anchor[0], Rule::Any),
            ("anchor_y", self.anchor[1], Rule::Any),
            (
                "natural_length",
                self.natural_length,
                Rule::NonNegative("at least 0 m"),
            ),
        ])?;
        if self.g == 0.0 && self.k == 0.0 {
            return Err(ModelError::Parameter {
                name: "k",
                value: self.k,
                requirement: "greater than 0 N/m when g = 0 (nothing else pulls the pendulum back)",
            });
        }
        let anchor_radius = self.anchor[0].hypot(self.anchor[1]);
        if anchor_radius == self.l / 2.0 {
            return Err(ModelError::Parameter {
                name: "anchor",
                value: anchor_radius,
                requirement: "off the circle of radius l/2 the spring's end moves on",
            });
        }
        check_equivalent(&self.linearized(), ["m", "c", "k", "theta0", "theta_dot0"])
    }

    /// The rod's point P = (l/2)·(sin θ, −cos θ) where the spring-damper is attached.
    pub fn attachment(&self, theta: f64) -> [f64; 2] {
        let (sin, cos) = theta.sin_cos();
        [0.5 * self.l * sin, -0.5 * self.l * cos]
    }

    /// The spring's length L = |P − A| at angle θ, m.
    pub fn spring_length(&self, theta: f64) -> f64 {
        let [dx, dy] = self.spring_vector(theta);
        dx.hypot(dy)
    }

    /// L′(θ) = dL/dθ = n·dP/dθ, m/rad: how fast the spring lengthens as the
    /// rod turns, and the lever arm of its force about the pivot.
    pub fn spring_lever(&self, theta: f64) -> f64 {
        let [dx, dy] = self.spring_vector(theta);
        let [px, py] = self.attachment_velocity(theta);
        (dx * px + dy * py) / dx.hypot(dy)
    }

    /// The spring-damper's torque about the pivot, τ = (P × F)_z with
    /// F = −[k·(L − L0) + c·L̇]·n, N·m.
    pub fn spring_torque(&self, theta: f64, theta_dot: f64) -> f64 {
        let [dx, dy] = self.spring_vector(theta);
        let length = dx.hypot(dy);
        let [nx, ny] = [dx / length, dy / length];
        let [vx, vy] = self.attachment_velocity(theta);
        let length_rate = (nx * vx + ny * vy) * theta_dot;
        let tension = self.k * (length - self.natural_length) + self.c * length_rate;
        let [fx, fy] = [-tension * nx, -tension * ny];
        let [px, py] = self.attachment(theta);
        px * fy - py * fx
    }

    /// θ̈ = (−m·g·l·sin θ + τ)/(m·l²), rad/s².
    pub fn angular_acceleration(&self, theta: f64, theta_dot: f64) -> f64 {
        let gravity = -self.m * self.g * self.l * theta.sin();
        (gravity + self.spring_torque(theta, theta_dot)) / (self.m * self.l * self.l)
    }

    /// The total mechanical energy at (θ, θ̇), J:
    /// ½·m·l²·θ̇² + m·g·l·(1 − cos θ) + ½·k·(L − L0)²,
    /// with 1 − cos θ formed as 2·sin²(θ/2) so that small angles keep their precision.
    pub fn energy(&self, [theta, theta_dot]: [f64; 2]) -> f64 {
        let kinetic = 0.5 * self.m * self.l * self.l * theta_dot * theta_dot;
        let half_sin = (0.5 * theta).sin();
        let gravity = self.m * self.g * self.l * 2.0 * half_sin * half_sin;
        let stretch = self.spring_length(theta) - self.natural_length;
        kinetic + gravity + 0.5 * self.k * stretch * stretch
    }

    /// Where everything is at angle θ, for drawing the pendulum.
    pub fn geometry(&self, theta: f64) -> PendulumGeometry {
        let (sin, cos) = theta.sin_cos();
        PendulumGeometry {
            pivot: [0.0, 0.0],
            bob: [self.l * sin, -self.l * cos],
            attachment: self.attachment(theta),
            anchor: self.anchor,
            spring_length: self.spring_length(theta),
            natural_length: self.natural_length,
        }
    }

    /// The damper's lever arm L′(0) = dL/dθ at θ = 0, m/rad: the damper's
    /// torque there is −c·L′(0)²·θ̇. For the tutorial's geometry L′(0) = l/2.
    pub fn damper_lever(&self) -> f64 {
        self.spring_lever(0.0)
    }

    /// The equivalent single-degree-of-freedom system m_eq·θ̈ + c_eq·θ̇ +
    /// k_eq·θ = 0 (x = θ in rad, v = θ̇), from linearising this model about θ = 0:
    ///
    /// ```text
    /// m_eq = m·l²
    /// c_eq = −∂τ/∂θ̇ = c·L′(0)²
    /// k_eq = d²V/dθ² at 0 = m·g·l + k·(L′(0)² + (L(0) − L0)·L″(0))
    /// ```
    ///
    /// where V = m·g·l·(1 − cos θ) + ½·k·(L − L0)² and, from L = |P − A|,
    /// P″ = −P and |P′| = l/2: L″ = (l²/4 − (P − A)·P − L′²)/L.
    ///
    /// θ = 0 is an equilibrium when the spring is unstretched there (as with
    /// [`Self::TUTORIAL`], where L′(0) = l/2 gives the tutorial's
    /// m·l², c·(l/2)² and k·(l/2)² + m·g·l) or its line passes through the pivot.
    pub fn linearized(&self) -> Params {
        let lever = self.damper_lever();
        let [dx, dy] = self.spring_vector(0.0);
        let length = dx.hypot(dy);
        let [px, py] = self.attachment(0.0);
        let lever_rate = (0.25 * self.l * self.l - (dx * px + dy * py) - lever * lever) / length;
        let spring_curvature = lever * lever + (length - self.natural_length) * lever_rate;
        Params {
            m: self.m * self.l * self.l,
            c: self.c * lever * lever,
            k: self.m * self.g * self.l + self.k * spring_curvature,
            x0: self.theta0,
            v0: self.theta_dot0,
        }
    }

    /// P − A.
    fn spring_vector(&self, theta: f64) -> [f64; 2] {
        let [px, py] = self.attachment(theta);
        [px - self.anchor[0], py - self.anchor[1]]
    }

    /// dP/dθ = (l/2)·(cos θ, sin θ).
    fn attachment_velocity(&self, theta: f64) -> [f64; 2] {
        let (sin, cos) = theta.sin_cos();
        [0.5 * self.l * cos, 0.5 * self.l * sin]
    }
}

impl Default for SpringPendulum {
    fn default() -> Self {
        SpringPendulum::TUTORIAL
    }
}

/// The pendulum drawn at one angle: positions (x, y) in m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PendulumGeometry {
    /// The pivot, at the origin.
    pub pivot: [f64; 2],
    /// The point mass at the end of the rod.
    pub bob: [f64; 2],
    /// Where the spring-damper meets the rod (at l/2).
    pub attachment: [f64; 2],
    /// The spring-damper's fixed end.
    pub anchor: [f64; 2],
    /// |attachment − anchor|, m.
    pub spring_length: f64,
    /// The spring's natural length, m: longer means stretched.
    pub natural_length: f64,
}

/// y = (θ, θ̇), y′ = (θ̇, θ̈).
impl OdeSystem<2> for SpringPendulum {
    fn derivatives(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = self.angular_acceleration(y[0], y[1]);
    }
}

impl Dynamics for SpringPendulum {
    fn initial_state(&self) -> [f64; 2] {
        [self.theta0, self.theta_dot0]
    }

    fn linear_model(&self) -> Params {
        self.linearized()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: SpringPendulum = SpringPendulum::TUTORIAL;

    fn close(a: f64, b: f64, tolerance: f64) -> bool {
        (a - b).abs() <= tolerance * b.abs().max(1.0)
    }

    #[test]
    fn the_spring_is_horizontal_and_unstretched_at_rest() {
        assert_eq!(P.spring_length(0.0), P.natural_length);
        assert_eq!(P.attachment(0.0), [0.0, -0.25]);
        assert_eq!(P.spring_torque(0.0, 0.0), 0.0);
        assert_eq!(P.angular_acceleration(0.0, 0.0), 0.0);
        assert_eq!(P.energy([0.0, 0.0]), 0.0);
    }

    #[test]
    fn a_positive_angle_stretches_the_spring_and_pulls_back() {
        assert!(P.spring_length(0.175) > P.natural_length);
        assert!(P.spring_torque(0.175, 0.0) < 0.0);
        assert!(P.spring_length(-0.175) < P.natural_length);
        assert!(P.spring_torque(-0.175, 0.0) > 0.0);
    }

    #[test]
    fn the_torque_is_the_cross_product_and_also_minus_force_times_lever() {
        for (theta, theta_dot) in [(0.175, 0.0), (-0.4, 1.3), (1.0, -2.0), (2.5, 0.7)] {
            let length = P.spring_length(theta);
            let lever = P.spring_lever(theta);
            let tension = P.k * (length - P.natural_length) + P.c * lever * theta_dot;
            assert!(
                close(P.spring_torque(theta, theta_dot), -tension * lever, 1e-14),
                "θ = {theta}"
            );
        }
    }

    #[test]
    fn the_lever_is_the_derivative_of_the_length() {
        let h = 1e-6;
        for theta in [0.0, 0.175, -0.9, 2.0] {
            let numeric = (P.spring_length(theta + h) - P.spring_length(theta - h)) / (2.0 * h);
            assert!(close(P.spring_lever(theta), numeric, 1e-9), "θ = {theta}");
        }
    }

    #[test]
    fn energy_rate_is_minus_the_damper_power() {
        // dE/dt = θ̇·(m·l²·θ̈ + m·g·l·sin θ + k·(L − L0)·L′) = −c·L̇².
        for (theta, theta_dot) in [(0.175, 0.3), (-1.0, 2.0), (2.9, -0.5)] {
            let h = 1e-6;
            let step = |sign: f64| {
                let alpha = P.angular_acceleration(theta, theta_dot);
                [theta + sign * h * theta_dot, theta_dot + sign * h * alpha]
            };
            let rate = (P.energy(step(1.0)) - P.energy(step(-1.0))) / (2.0 * h);
            let length_rate = P.spring_lever(theta) * theta_dot;
            assert!(
                close(rate, -P.c * length_rate * length_rate, 1e-6),
                "θ = {theta}: {rate}"
            );
        }
    }

    #[test]
    fn linearized_matches_the_tutorial_mapping_to_1e_12() {
        let equivalent = P.linearized();
        let half = P.l / 2.0;
        assert!(close(equivalent.m, P.m * P.l * P.l, 1e-12));
        assert!(close(equivalent.c, P.c * half * half, 1e-12));
        assert!(close(
            equivalent.k,
            P.k * half * half + P.m * P.g * P.l,
            1e-12
        ));
        assert_eq!((equivalent.x0, equivalent.v0), (P.theta0, P.theta_dot0));
        assert!(close(P.damper_lever(), half, 1e-15));
    }

    #[test]
    fn linearized_is_the_jacobian_of_the_equation_of_motion() {
        // m_eq·θ̈ ≈ −k_eq·θ − c_eq·θ̇ near rest, for any anchor that keeps θ = 0 an
        // equilibrium (here the spring points at the pivot, stretched).
        for pendulum in [
            P,
            SpringPendulum {
                anchor: [0.0, -0.6],
                natural_length: 0.2,
                ..P
            },
        ] {
            let equivalent = pendulum.linearized();
            let h = 1e-6;
            let torque = |theta, theta_dot| {
                pendulum.m
                    * pendulum.l
                    * pendulum.l
                    * pendulum.angular_acceleration(theta, theta_dot)
            };
            let stiffness = -(torque(h, 0.0) - torque(-h, 0.0)) / (2.0 * h);
            let damping = -(torque(0.0, h) - torque(0.0, -h)) / (2.0 * h);
            assert!(
                close(stiffness, equivalent.k, 1e-8),
                "{stiffness} vs {}",
                equivalent.k
            );
            assert!(
                close(damping, equivalent.c, 1e-8),
                "{damping} vs {}",
                equivalent.c
            );
        }
    }

    #[test]
    fn geometry_places_the_bob_at_the_end_of_the_rod() {
        let g = P.geometry(0.175);
        let [x, y] = g.bob;
        assert!(close(x.hypot(y), P.l, 1e-15));
        assert!(x > 0.0 && y < 0.0);
        assert!(close(g.attachment[0], x / 2.0, 1e-15));
        assert!(close(g.attachment[1], y / 2.0, 1e-15));
        assert_eq!(g.anchor, P.anchor);
        assert_eq!(g.spring_length, P.spring_length(0.175));
        assert_eq!(g.pivot, [0.0, 0.0]);
    }

    #[test]
    fn from_values_reads_every_name_and_keeps_the_tutorial_anchor() {
        let lookup = |pendulum: SpringPendulum| {
            move |name: &str| {
                pendulum
                    .named()
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map(|&(_, v)| v)
            }
        };
        assert_eq!(SpringPendulum::from_values(lookup(P)), Some(P));
        let long = SpringPendulum {
            l: 1.0,
            c: 5.0,
            ..P
        };
        assert_eq!(SpringPendulum::from_values(lookup(long)), Some(long));
        let without_c = |name: &str| if name == "c" { None } else { lookup(P)(name) };
        assert_eq!(SpringPendulum::from_values(without_c), None);
    }

    #[test]
    fn invalid_parameters_are_named() {
        let cases = [
            (SpringPendulum { m: 0.0, ..P }, "m"),
            (SpringPendulum { l: -0.5, ..P }, "l"),
            (SpringPendulum { k: -1.0, ..P }, "k"),
            (SpringPendulum { g: -9.81, ..P }, "g"),
            (SpringPendulum { c: -1.0, ..P }, "c"),
            (
                SpringPendulum {
                    theta0: f64::NAN,
                    ..P
                },
                "theta0",
            ),
            (
                SpringPendulum {
                    k: 0.0,
                    g: 0.0,
                    ..P
                },
                "k",
            ),
            (
                SpringPendulum {
                    anchor: [0.0, -0.25],
                    ..P
                },
                "anchor",
            ),
            (
                SpringPendulum {
                    m: 1e-40,
                    l: 1e-40,
                    ..P
                },
                "m",
            ),
        ];
        for (pendulum, name) in cases {
            let error = pendulum.validate().unwrap_err();
            assert_eq!(error.name(), name, "{error}");
        }
        assert_eq!(P.validate(), Ok(()));
        assert_eq!(
            SpringPendulum {
                k: 0.0,
                c: 0.0,
                ..P
            }
            .validate(),
            Ok(())
        );
    }
}
