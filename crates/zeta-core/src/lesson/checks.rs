//! Numeric checks that prove a step's algebra at the current parameters,
//! shown as ✓ with their residual.
//!
//! Every residual is relative: the size of what should vanish divided by
//! the sum of the sizes of its terms, so 1e-16 is rounding and 1 is nothing
//! in common. A check passes when its residual is at most [`THRESHOLD`].

use nalgebra::Complex;

use crate::format;
use crate::physics::closed_form::ClosedForm;
use crate::physics::examples::Example;

use super::physics_scope::PhysicsScope;
use super::schema::CheckKind;
use super::setting::Setting;

/// The largest relative residual that passes: 1e-9, far above rounding
/// (~1e-15) and far below any mistake in the algebra.
pub const THRESHOLD: f64 = 1e-9;

/// Samples of the equation-of-motion check, spread evenly over the
/// natural span of the motion (what the plot shows).
pub const EQUATION_SAMPLES: usize = 101;

/// One check evaluated at one set of parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckResult {
    pub kind: CheckKind,
    /// What is checked, e.g. `m·λ² + c·λ + k = 0`.
    pub label: String,
    /// The relative residual (0 for an exact match).
    pub residual: f64,
    /// `residual <= THRESHOLD`.
    pub passed: bool,
}

impl CheckResult {
    fn new(kind: CheckKind, label: &str, residual: f64) -> CheckResult {
        CheckResult {
            kind,
            label: label.to_string(),
            residual,
            passed: residual <= THRESHOLD,
        }
    }

    /// `✓` or `✗`.
    pub fn mark(&self) -> &'static str {
        if self.passed { "✓" } else { "✗" }
    }

    /// `✓ m·λ² + c·λ + k = 0 (residual 2.220e−16)`.
    pub fn summary(&self) -> String {
        format!(
            "{} {} (residual {})",
            self.mark(),
            self.label,
            format::typeset_number(self.residual)
        )
    }
}

/// Evaluates check `kind` at the parameters of `setting`, labelled in the
/// coordinate of its model.
pub fn run(kind: CheckKind, setting: &Setting) -> CheckResult {
    let physics = setting.physics();
    let labels = MotionLabels::of(setting.kind());
    match kind {
        CheckKind::CharacteristicEquation => characteristic_equation(physics),
        CheckKind::EquationOfMotion => equation_of_motion(physics, labels),
        CheckKind::InitialConditions => initial_conditions(physics, labels),
        CheckKind::Constants => constants(physics),
    }
}

/// The equation of motion and the initial conditions as the model names
/// its coordinate: x of the spring-mass system, the pendulum's θ (starting
/// at θ0, θ̇0), the wheel's y (starting at y0, v0).
#[derive(Debug, Clone, Copy)]
struct MotionLabels {
    equation: &'static str,
    start: &'static str,
}

impl MotionLabels {
    fn of(model: Option<Example>) -> MotionLabels {
        match model {
            None => MotionLabels {
                equation: "m·ẍ + c·ẋ + k·x = 0",
                start: "x(0) = x0, ẋ(0) = v0",
            },
            Some(Example::SpringPendulum) => MotionLabels {
                equation: "m·θ̈ + c·θ̇ + k·θ = 0",
                start: "θ(0) = θ0, θ̇(0) = θ̇0",
            },
            Some(Example::BicycleSuspension) => MotionLabels {
                equation: "m·ÿ + c·ẏ + k·y = 0",
                start: "y(0) = y0, ẏ(0) = v0",
            },
        }
    }
}

/// Both roots: |m·λ² + c·λ + k| / (m·|λ|² + |c|·|λ| + k).
fn characteristic_equation(physics: &PhysicsScope) -> CheckResult {
    let p = physics.params();
    let residual = physics
        .derived()
        .roots
        .iter()
        .map(|&lambda: &Complex<f64>| {
            let value = p.m * lambda * lambda + p.c * lambda + p.k;
            value.norm() / (p.m * lambda.norm_sqr() + p.c.abs() * lambda.norm() + p.k)
        })
        .fold(0.0, f64::max);
    CheckResult::new(
        CheckKind::CharacteristicEquation,
        "m·λ² + c·λ + k = 0",
        residual,
    )
}

/// |m·a + c·v + k·x| / (m·|a| + |c|·|v| + k·|x|), the largest over
/// [`EQUATION_SAMPLES`] times across the natural span.
fn equation_of_motion(physics: &PhysicsScope, labels: MotionLabels) -> CheckResult {
    let p = physics.params();
    let span = physics.figures().natural_span;
    let last = (EQUATION_SAMPLES - 1) as f64;
    let residual = (0..EQUATION_SAMPLES)
        .map(|i| {
            let s = physics.response().state(span * i as f64 / last);
            let scale = p.m * s.a.abs() + p.c.abs() * s.v.abs() + p.k * s.x.abs();
            relative((p.m * s.a + p.c * s.v + p.k * s.x).abs(), scale)
        })
        .fold(0.0, f64::max);
    CheckResult::new(CheckKind::EquationOfMotion, labels.equation, residual)
}

fn initial_conditions(physics: &PhysicsScope, labels: MotionLabels) -> CheckResult {
    let start = physics.response().state(0.0);
    let residual = start_residual(physics, start.x, start.v);
    CheckResult::new(CheckKind::InitialConditions, labels.start, residual)
}

/// The textbook constants put into the textbook form at t = 0.
fn constants(physics: &PhysicsScope) -> CheckResult {
    let form = physics.closed_form();
    let (x, v) = form.position_velocity(0.0);
    let label = match form {
        ClosedForm::ComplexPair { .. } => "A·sin φ = x0, A·(ωd·cos φ − σ·sin φ) = v0",
        ClosedForm::DoubleRoot { .. } => "a1 = x0, a2 − σ·a1 = v0",
        ClosedForm::RealPair { .. } => "a1 + a2 = x0, λ1·a1 + λ2·a2 = v0",
    };
    CheckResult::new(CheckKind::Constants, label, start_residual(physics, x, v))
}

/// How far (x, v) is from (x0, v0), relative to the size of the start
/// |x0| + |v0|/ωn (velocities measured in m by dividing by ωn).
fn start_residual(physics: &PhysicsScope, x: f64, v: f64) -> f64 {
    let p = physics.params();
    let omega_n = physics.derived().omega_n;
    let error = (x - p.x0).abs() + (v - p.v0).abs() / omega_n;
    relative(error, p.x0.abs() + p.v0.abs() / omega_n)
}

/// `error / scale`, or `error` itself when the scale is 0 (all at rest).
fn relative(error: f64, scale: f64) -> f64 {
    if scale > 0.0 { error / scale } else { error }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Params;

    fn all_checks(params: Params) -> Vec<CheckResult> {
        let setting = Setting::theory(&params).unwrap();
        [
            CheckKind::CharacteristicEquation,
            CheckKind::EquationOfMotion,
            CheckKind::InitialConditions,
            CheckKind::Constants,
        ]
        .into_iter()
        .map(|kind| run(kind, &setting))
        .collect()
    }

    #[test]
    fn every_check_passes_in_every_regime() {
        for c in [0.0, 0.5, 3.9, 4.0, 8.0, 400.0, -0.5, -8.0] {
            for result in all_checks(Params {
                c,
                ..Params::REFERENCE
            }) {
                assert!(result.passed, "c = {c}: {}", result.summary());
                assert!(result.residual < 1e-12, "c = {c}: {}", result.summary());
            }
        }
    }

    #[test]
    fn a_system_at_rest_passes_with_zero_residuals() {
        for result in all_checks(Params {
            x0: 0.0,
            v0: 0.0,
            ..Params::REFERENCE
        }) {
            assert_eq!(result.residual, 0.0, "{}", result.label);
        }
    }

    #[test]
    fn labels_name_the_constants_of_the_form_in_use() {
        let label = |c| {
            all_checks(Params {
                c,
                ..Params::REFERENCE
            })[3]
                .label
                .clone()
        };
        assert!(label(0.5).starts_with("A·sin φ"));
        assert!(label(4.0).starts_with("a1 = x0"));
        assert!(label(8.0).starts_with("a1 + a2"));
    }

    #[test]
    fn summary_shows_mark_label_and_residual() {
        let result = CheckResult::new(
            CheckKind::CharacteristicEquation,
            "m·λ² + c·λ + k = 0",
            2.0e-15,
        );
        assert_eq!(
            result.summary(),
            "✓ m·λ² + c·λ + k = 0 (residual 2.000e−15)"
        );
        let failed = CheckResult::new(CheckKind::Constants, "a1 = x0", 1e-3);
        assert_eq!(failed.mark(), "✗");
    }
}
