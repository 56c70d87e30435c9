//! The names every lesson expression can use, as the documentation lists
//! them, and what a name stands for at the current parameters.
//!
//! A name can be known but undefined at the current parameters (ωd when the
//! motion does not oscillate); using it gives an error that says why, e.g.
//! "ωd is undefined: the motion does not oscillate (ζ ≥ 1)". The tables
//! [`VARIABLES`], [`FUNCTIONS`] and (for example lessons) [`EQUIVALENT`]
//! list every name; `docs/lesson-format.md` shows the same tables (a test
//! keeps them equal). [`PhysicsScope`](super::PhysicsScope) gives the
//! physics names their values; a [`Setting`](super::Setting) adds a
//! model's parameters and its goals in front of and behind them.

use crate::physics::examples::Example;

/// One name of the lesson scope, as the documentation lists it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NameInfo {
    /// As written in an expression; functions with their argument, `x(t)`.
    pub name: &'static str,
    pub meaning: &'static str,
    /// `—` for a pure number.
    pub unit: &'static str,
    /// When it has a value.
    pub defined: &'static str,
}

const fn name(
    name: &'static str,
    meaning: &'static str,
    unit: &'static str,
    defined: &'static str,
) -> NameInfo {
    NameInfo {
        name,
        meaning,
        unit,
        defined,
    }
}

const ALWAYS: &str = "always";
const OSCILLATES: &str = "the motion oscillates (−1 < ζ < 1)";
const REAL_ROOTS: &str = "the roots are real (ζ ≥ 1 or ζ ≤ −1)";
const DAMPED: &str = "c > 0";

/// The variables, in the order of the documentation.
pub const VARIABLES: &[NameInfo] = &[
    name("m", "mass", "kg", ALWAYS),
    name("c", "damping coefficient", "N·s/m", ALWAYS),
    name("k", "stiffness", "N/m", ALWAYS),
    name("x0", "initial displacement x(0)", "m", ALWAYS),
    name("v0", "initial velocity ẋ(0)", "m/s", ALWAYS),
    name("omega_n", "natural frequency ωn = √(k/m)", "rad/s", ALWAYS),
    name("c_cr", "critical damping 2√(km) = 2mωn", "N·s/m", ALWAYS),
    name("zeta", "damping ratio ζ = c/c_cr", "—", ALWAYS),
    name("sigma", "decay rate σ = ζωn = c/(2m)", "1/s", ALWAYS),
    name(
        "omega_d",
        "damped natural frequency ωn√(1 − ζ²)",
        "rad/s",
        OSCILLATES,
    ),
    name(
        "mu",
        "μ = ωn√(ζ² − 1) (0 for a double root)",
        "1/s",
        REAL_ROOTS,
    ),
    name(
        "lambda1",
        "the root −σ − μ (the smaller)",
        "1/s",
        REAL_ROOTS,
    ),
    name("lambda2", "the root −σ + μ (the larger)", "1/s", REAL_ROOTS),
    name(
        "lambda_re",
        "real part of complex roots, −σ (the midpoint of real ones)",
        "1/s",
        ALWAYS,
    ),
    name(
        "lambda_im",
        "size of the imaginary part of the roots: ωd, or 0 for real roots",
        "rad/s",
        ALWAYS,
    ),
    name("disc", "discriminant c² − 4km", "kg²/s²", ALWAYS),
    name(
        "A",
        "amplitude of x = A·e^(−σt)·sin(ωd t + φ)",
        "m",
        OSCILLATES,
    ),
    name(
        "phi",
        "phase φ = atan2(ωd·x0, v0 + σ·x0)",
        "rad",
        OSCILLATES,
    ),
    name(
        "a1",
        "constant a1 of x = a1·e^(λ1 t) + a2·e^(λ2 t), or of (a1 + a2·t)·e^(−σt)",
        "m",
        REAL_ROOTS,
    ),
    name("a2", "constant a2 (m/s for a double root)", "m", REAL_ROOTS),
    name("T_d", "damped period 2π/ωd", "s", OSCILLATES),
    name("delta", "logarithmic decrement σ·T_d", "—", OSCILLATES),
    name("Q", "quality factor 1/(2ζ)", "—", DAMPED),
    name("tau", "time constant of the decay 1/σ", "s", DAMPED),
    name(
        "tau1",
        "time constant −1/λ1 of the fast mode",
        "s",
        "two distinct real roots, c > 0",
    ),
    name(
        "tau2",
        "time constant −1/λ2 of the slow mode",
        "s",
        "two distinct real roots, c > 0",
    ),
    name(
        "t_p",
        "time of the largest swing, where abs(x) peaks",
        "s",
        "c ≥ 0 and not at rest",
    ),
    name(
        "t_s",
        "2 % settling time: after it abs(x) stays within 2 % of its peak",
        "s",
        DAMPED,
    ),
    name(
        "overshoot",
        "first swing past 0, as a fraction of the largest swing before it",
        "—",
        "c ≥ 0 and x crosses 0",
    ),
    name("E0", "initial energy ½·m·v0² + ½·k·x0²", "J", ALWAYS),
];

/// The functions of one argument, the time t in s.
pub const FUNCTIONS: &[NameInfo] = &[
    name("x(t)", "displacement (the exact response)", "m", ALWAYS),
    name("v(t)", "velocity", "m/s", ALWAYS),
    name("a(t)", "acceleration", "m/s²", ALWAYS),
    name("env(t)", "envelope A·e^(−σt)", "m", OSCILLATES),
    name("E(t)", "total energy ½·m·v² + ½·k·x²", "J", ALWAYS),
];

const EXAMPLE: &str = "an example lesson";

/// The equivalent system of an example lesson, m_eq·ẍ + c_eq·ẋ + k_eq·x = 0
/// with x(0) = x0_eq and ẋ(0) = v0_eq: the model's mapping evaluated. (In
/// an example lesson the physics names `m`, `c`, `k`, `x0`, `v0`, when no
/// model parameter takes them, are these too.)
pub const EQUIVALENT: &[NameInfo] = &[
    name(
        "m_eq",
        "mass (or inertia) of the equivalent system",
        "kg or kg·m²",
        EXAMPLE,
    ),
    name(
        "c_eq",
        "damping coefficient of the equivalent system",
        "N·s/m or N·m·s/rad",
        EXAMPLE,
    ),
    name(
        "k_eq",
        "stiffness of the equivalent system",
        "N/m or N·m/rad",
        EXAMPLE,
    ),
    name(
        "x0_eq",
        "initial displacement of the equivalent system",
        "m or rad",
        EXAMPLE,
    ),
    name(
        "v0_eq",
        "initial velocity of the equivalent system",
        "m/s or rad/s",
        EXAMPLE,
    ),
];

const PENDULUM: &str = "a spring-pendulum lesson, t ≥ 0";
const BICYCLE: &str = "a bicycle-suspension lesson, t ≥ 0";

/// The functions of a spring-pendulum lesson: its nonlinear planar model at
/// the model's values, integrated from t = 0 by Dormand–Prince at the
/// examples' default tolerances (rtol 1e-10, atol 1e-12). In the order
/// coordinate, rate, acceleration, envelope.
pub const PENDULUM_SIMULATION: &[NameInfo] = &[
    name(
        "theta_nl(t)",
        "angle θ of the nonlinear model, simulated",
        "rad",
        PENDULUM,
    ),
    name(
        "omega_nl(t)",
        "angular speed θ̇ of the nonlinear model",
        "rad/s",
        PENDULUM,
    ),
    name(
        "alpha_nl(t)",
        "angular acceleration θ̈ of the nonlinear model",
        "rad/s²",
        PENDULUM,
    ),
    name(
        "env_nl(t)",
        "envelope of the nonlinear swing √(θ² + ((θ̇ + σθ)/ωd)²), σ and ωd of the model's linearisation",
        "rad",
        "a spring-pendulum lesson whose linearisation oscillates, t ≥ 0",
    ),
];

/// The functions of a bicycle-suspension lesson: the wheel at the model's
/// values, integrated by Runge–Kutta (Dormand–Prince) as for the pendulum.
/// In the order coordinate, rate, acceleration.
pub const BICYCLE_SIMULATION: &[NameInfo] = &[
    name(
        "y_sim(t)",
        "displacement y of the wheel, simulated",
        "m",
        BICYCLE,
    ),
    name("v_sim(t)", "velocity ẏ of the simulation", "m/s", BICYCLE),
    name(
        "a_sim(t)",
        "acceleration ÿ of the simulation",
        "m/s²",
        BICYCLE,
    ),
];

/// The simulation functions of a lesson whose model is of `kind`.
pub fn simulation_functions(kind: Example) -> &'static [NameInfo] {
    match kind {
        Example::SpringPendulum => PENDULUM_SIMULATION,
        Example::BicycleSuspension => BICYCLE_SIMULATION,
    }
}

/// What looking a name up at the current parameters gives: what it stands for.
#[derive(Debug, Clone, PartialEq)]
pub enum Lookup {
    Value(f64),
    /// The quantity does not exist here; the message says why
    /// ("ωd is undefined: the motion does not oscillate (ζ ≥ 1)").
    Undefined(String),
    /// It was defined by an earlier formula that cannot be evaluated; the
    /// message is that formula's error.
    Failed(String),
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Params;

    #[test]
    fn the_table_starts_with_the_systems_own_names_in_their_order() {
        let first: Vec<&str> = VARIABLES.iter().take(5).map(|info| info.name).collect();
        assert_eq!(first, Params::NAMES);
        let equivalent: Vec<String> = EQUIVALENT
            .iter()
            .map(|info| info.name.to_string())
            .collect();
        let expected: Vec<String> = Params::NAMES.iter().map(|n| format!("{n}_eq")).collect();
        assert_eq!(equivalent, expected);
    }
}
