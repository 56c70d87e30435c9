//! Roots of f(x) = 0 in one variable by bracketing: Brent's method (R. P.
//! Brent, *Algorithms for Minimization without Derivatives*, 1973, ch. 4, the
//! procedure `zero`, known as zeroin).
//!
//! Given a and b with f(a) and f(b) of opposite signs, a continuous f has a
//! root between them. Brent's method keeps such a bracket and shrinks it with
//! inverse quadratic interpolation or the secant where those behave, and with
//! bisection where they do not: it converges superlinearly on smooth
//! functions and never needs more than a few times the steps of bisection.

use std::fmt;

/// How many iterations [`brent`] is usually given: enough for any bracket of
/// finite numbers at the default tolerance (bisection alone would need fewer
/// than 2100).
pub const DEFAULT_MAX_ITERATIONS: usize = 200;

/// When a bracket is small enough.
///
/// [`brent`] stops when f changes sign within an interval of width
/// `relative·|x| + absolute + 4ε·|x|` around x (ε = `f64::EPSILON`). The
/// relative part alone cannot resolve a root at x = 0: give a positive
/// `absolute` (in the units of x) there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub relative: f64,
    pub absolute: f64,
}

impl Tolerance {
    /// A purely relative tolerance.
    pub fn relative(relative: f64) -> Self {
        Tolerance {
            relative,
            absolute: 0.0,
        }
    }

    /// A purely absolute tolerance (plus the 4ε·|x| that floating point imposes).
    pub fn absolute(absolute: f64) -> Self {
        Tolerance {
            relative: 0.0,
            absolute,
        }
    }

    /// The tolerance checked: both parts finite and ≥ 0.
    pub fn validate(&self) -> Result<(), RootError> {
        let valid = [self.relative, self.absolute]
            .iter()
            .all(|v| v.is_finite() && *v >= 0.0);
        if valid {
            Ok(())
        } else {
            Err(RootError::InvalidTolerance {
                relative: self.relative,
                absolute: self.absolute,
            })
        }
    }
}

impl Default for Tolerance {
    /// `relative = 4ε` (≈ 8.9e-16), `absolute = 0`: x to within a few units in
    /// the last place, unless the root is 0.
    fn default() -> Self {
        Tolerance::relative(4.0 * f64::EPSILON)
    }
}

/// A sign change of f located to the tolerance asked for.
///
/// f(`bracket[0]`) and f(`bracket[1]`) have opposite signs (or `fx` is 0 and
/// the bracket is [x, x]), `x` is one of the two ends: the one with the
/// smaller |f|. For a continuous f a root lies in the bracket; where f jumps,
/// x marks the jump and `fx` need not be small.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    pub x: f64,
    /// f(x).
    pub fx: f64,
    /// The final interval, `bracket[0] ≤ bracket[1]`.
    pub bracket: [f64; 2],
    /// Evaluations of f after the two at the ends of the first bracket.
    pub iterations: usize,
}

impl Root {
    /// f(x) is exactly 0.
    fn exact(x: f64, iterations: usize) -> Self {
        Root {
            x,
            fx: 0.0,
            bracket: [x, x],
            iterations,
        }
    }
}

/// Why no root was found.
#[derive(Debug, Clone, PartialEq)]
pub enum RootError {
    /// An end of the interval is not finite (or, to [`expand_bracket`], the
    /// two ends are equal).
    InvalidInterval { a: f64, b: f64 },
    /// A tolerance is negative or not finite.
    InvalidTolerance { relative: f64, absolute: f64 },
    /// f(a) and f(b) have the same sign, so the interval brackets no root
    /// (it may hold none, or an even number, or a root of even multiplicity
    /// such as that of (x − 1)²).
    NoBracket { a: f64, fa: f64, b: f64, fb: f64 },
    /// f returned NaN or infinity.
    NotFinite { x: f64, fx: f64 },
    /// The bracket was not small enough after `iterations` evaluations; `x`
    /// is the best estimate then.
    MaxIterations { x: f64, iterations: usize },
}

impl fmt::Display for RootError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RootError::InvalidInterval { a, b } => {
                write!(
                    f,
                    "the interval needs two different finite ends, got a = {a} and b = {b}"
                )
            }
            RootError::InvalidTolerance { relative, absolute } => write!(
                f,
                "tolerances must be finite and >= 0, got relative = {relative}, absolute = {absolute}"
            ),
            RootError::NoBracket { a, fa, b, fb } => write!(
                f,
                "no root between a = {a} and b = {b}: f(a) = {fa} and f(b) = {fb} have the same sign"
            ),
            RootError::NotFinite { x, fx } => {
                write!(f, "the function is not finite at x = {x}: f(x) = {fx}")
            }
            RootError::MaxIterations { x, iterations } => write!(
                f,
                "no convergence after {iterations} iterations; the best estimate was x = {x}"
            ),
        }
    }
}

impl std::error::Error for RootError {}

/// A root of f between `a` and `b` (in either order) by Brent's method.
///
/// Requires f(a) and f(b) of opposite signs, or one of them zero (that end is
/// returned). Stops when the sign change is located within `tolerance` (see
/// [`Tolerance`]) or f(x) is exactly 0, or fails after `max_iterations`
/// evaluations of f.
///
/// ```
/// use zeta_core::physics::roots::{DEFAULT_MAX_ITERATIONS, Tolerance, brent};
///
/// let root = brent(|x| x * x - 2.0, 0.0, 2.0, Tolerance::default(), DEFAULT_MAX_ITERATIONS)?;
/// assert!((root.x - 2f64.sqrt()).abs() <= 1e-15);
/// # Ok::<(), zeta_core::physics::roots::RootError>(())
/// ```
pub fn brent<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    tolerance: Tolerance,
    max_iterations: usize,
) -> Result<Root, RootError> {
    tolerance.validate()?;
    if !(a.is_finite() && b.is_finite()) {
        return Err(RootError::InvalidInterval { a, b });
    }
    let mut evaluate = |x: f64| finite_value(&mut f, x);
    // Brent's names: b is the best estimate, c the other end of the bracket
    // (f(b) and f(c) of opposite signs), a the previous b; d is the last
    // step and e the one before it.
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (evaluate(a)?, evaluate(b)?);
    if fa == 0.0 {
        return Ok(Root::exact(a, 0));
    }
    if fb == 0.0 {
        return Ok(Root::exact(b, 0));
    }
    if !changes_sign(fa, fb) {
        return Err(RootError::NoBracket { a, fa, b, fb });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    let mut iterations = 0;
    loop {
        if fb.signum() == fc.signum() {
            // The sign change is now between a and b.
            (c, fc) = (a, fa);
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, fa) = (b, fb);
            (b, fb) = (c, fc);
            (c, fc) = (a, fa);
        }
        let tol = 2.0 * f64::EPSILON * b.abs()
            + 0.5 * (tolerance.relative * b.abs() + tolerance.absolute);
        let half_width = 0.5 * (c - b);
        if fb == 0.0 {
            return Ok(Root::exact(b, iterations));
        }
        if half_width.abs() <= tol {
            let bracket = [b.min(c), b.max(c)];
            return Ok(Root {
                x: b,
                fx: fb,
                bracket,
                iterations,
            });
        }
        if iterations >= max_iterations {
            return Err(RootError::MaxIterations { x: b, iterations });
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                // The secant through a and b.
                (2.0 * half_width * s, 1.0 - s)
            } else {
                // Inverse quadratic interpolation through a, b and c.
                let q = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * half_width * q * (q - r) - (b - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            let step_before = e;
            e = d;
            // Interpolate only when the new point falls well inside the
            // bracket and the steps keep shrinking fast enough; else bisect.
            if 2.0 * p < 3.0 * half_width * q - (tol * q).abs() && p < (0.5 * step_before * q).abs()
            {
                d = p / q;
            } else {
                d = half_width;
                e = d;
            }
        } else {
            d = half_width;
            e = d;
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol {
            d
        } else {
            tol.copysign(half_width)
        };
        fb = evaluate(b)?;
        iterations += 1;
    }
}

/// Widens [a, b] until f changes sign over it: each try moves the end with
/// the smaller |f| outwards by 1.6 times the current width (the bracket
/// search of *Numerical Recipes*, `zbrac`). Returns the interval, ends in
/// the order given, for [`brent`].
///
/// Fails with [`RootError::NoBracket`] (naming the last interval tried) after
/// `max_tries` widenings, or sooner if an end would overflow.
pub fn expand_bracket<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    max_tries: usize,
) -> Result<(f64, f64), RootError> {
    const GROWTH: f64 = 1.6;
    if !(a.is_finite() && b.is_finite()) || a == b {
        return Err(RootError::InvalidInterval { a, b });
    }
    let mut evaluate = |x: f64| finite_value(&mut f, x);
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (evaluate(a)?, evaluate(b)?);
    let mut tries = 0;
    while !changes_sign(fa, fb) {
        let no_bracket = RootError::NoBracket { a, fa, b, fb };
        if tries == max_tries {
            return Err(no_bracket);
        }
        tries += 1;
        if fa.abs() < fb.abs() {
            a += GROWTH * (a - b);
            if !a.is_finite() {
                return Err(no_bracket);
            }
            fa = evaluate(a)?;
        } else {
            b += GROWTH * (b - a);
            if !b.is_finite() {
                return Err(no_bracket);
            }
            fb = evaluate(b)?;
        }
    }
    Ok((a, b))
}

/// Whether f changes sign between two points where it is `fa` and `fb`
/// (a zero at either counts).
fn changes_sign(fa: f64, fb: f64) -> bool {
    fa == 0.0 || fb == 0.0 || fa.signum() != fb.signum()
}

/// f(x), or the error naming x when it is NaN or infinite.
fn finite_value<F: FnMut(f64) -> f64>(f: &mut F, x: f64) -> Result<f64, RootError> {
    let fx = f(x);
    if fx.is_finite() {
        Ok(fx)
    } else {
        Err(RootError::NotFinite { x, fx })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve<F: FnMut(f64) -> f64>(f: F, a: f64, b: f64, tolerance: Tolerance) -> Root {
        brent(f, a, b, tolerance, DEFAULT_MAX_ITERATIONS).unwrap()
    }

    fn relative_error(x: f64, exact: f64) -> f64 {
        ((x - exact) / exact).abs()
    }

    #[test]
    fn square_root_of_two_to_1e_14() {
        let root = solve(|x| x * x - 2.0, 0.0, 2.0, Tolerance::default());
        assert!(relative_error(root.x, 2f64.sqrt()) <= 1e-14, "{root:?}");
        assert!(root.fx.abs() <= 1e-15);
        // Superlinear: bisection would need about 50 halvings.
        assert!(root.iterations <= 12, "{root:?}");
        let [low, high] = root.bracket;
        assert!(low <= root.x && root.x <= high && (low * low - 2.0) * (high * high - 2.0) <= 0.0);
    }

    #[test]
    fn a_relative_tolerance_of_1e_12_is_met() {
        let root = solve(|x| x * x - 2.0, 2.0, 0.0, Tolerance::relative(1e-12));
        assert!(relative_error(root.x, 2f64.sqrt()) <= 1e-12, "{root:?}");
        let [low, high] = root.bracket;
        assert!(high - low <= 1e-12 * root.x + 4.0 * f64::EPSILON * root.x);
    }

    #[test]
    fn cos_x_equals_x() {
        let root = solve(|x| x.cos() - x, 0.0, 1.0, Tolerance::default());
        assert!(
            relative_error(root.x, 0.739_085_133_215_160_6) <= 4.0 * f64::EPSILON,
            "{root:?}"
        );
    }

    #[test]
    fn a_root_at_an_end_is_returned_without_iterating() {
        let root = solve(|x| x - 1.0, 1.0, 3.0, Tolerance::default());
        assert_eq!((root.x, root.fx, root.iterations), (1.0, 0.0, 0));
        let root = solve(|x| x * x - 9.0, -1.0, 3.0, Tolerance::default());
        assert_eq!((root.x, root.bracket), (3.0, [3.0, 3.0]));
    }

    #[test]
    fn a_flat_triple_root_is_still_located() {
        // f is below 1e-36 within 1e-12 of the root: interpolation stalls,
        // bisection carries on.
        let root = solve(|x| (x - 1.0).powi(3), 0.0, 3.0, Tolerance::relative(1e-12));
        assert!((root.x - 1.0).abs() <= 1e-12, "{root:?}");
    }

    #[test]
    fn two_close_roots_are_told_apart_by_the_bracket() {
        let f = |x: f64| (x - 1.0) * (x - 1.0 - 1e-9);
        let root = solve(f, 0.0, 1.0 + 5e-10, Tolerance::default());
        assert!((root.x - 1.0).abs() <= 4.0 * f64::EPSILON, "{root:?}");
        let root = solve(f, 1.0 + 5e-10, 2.0, Tolerance::default());
        assert!(
            (root.x - (1.0 + 1e-9)).abs() <= 4.0 * f64::EPSILON,
            "{root:?}"
        );
    }

    #[test]
    fn a_double_root_has_no_sign_change() {
        let error = brent(|x| (x - 1.0).powi(2), 0.0, 3.0, Tolerance::default(), 100).unwrap_err();
        assert_eq!(
            error,
            RootError::NoBracket {
                a: 0.0,
                fa: 1.0,
                b: 3.0,
                fb: 4.0
            }
        );
    }

    #[test]
    fn a_root_at_zero_needs_an_absolute_tolerance() {
        let root = solve(|x| x * x * x, -1.0, 2.0, Tolerance::absolute(1e-12));
        assert!(root.x.abs() <= 1e-12, "{root:?}");
        // A relative tolerance alone shrinks with |x| as x nears 0.
        let error = brent(|x| x * x * x, -1.0, 2.0, Tolerance::relative(1e-12), 100).unwrap_err();
        assert!(
            matches!(
                error,
                RootError::MaxIterations {
                    iterations: 100,
                    ..
                }
            ),
            "{error}"
        );
    }

    #[test]
    fn a_jump_through_zero_is_located_as_a_sign_change() {
        let step = |x: f64| if x < 1.0 / 3.0 { -1.0 } else { 1.0 };
        let root = solve(step, 0.0, 1.0, Tolerance::default());
        assert!((root.x - 1.0 / 3.0).abs() <= 1e-15, "{root:?}");
        assert_eq!(root.fx.abs(), 1.0);
        let [low, high] = root.bracket;
        assert!(low < 1.0 / 3.0 && 1.0 / 3.0 <= high);
    }

    #[test]
    fn same_signs_are_reported_with_their_values() {
        let error = brent(|x| x * x + 1.0, -1.0, 2.0, Tolerance::default(), 100).unwrap_err();
        assert_eq!(
            error,
            RootError::NoBracket {
                a: -1.0,
                fa: 2.0,
                b: 2.0,
                fb: 5.0
            }
        );
        assert_eq!(
            error.to_string(),
            "no root between a = -1 and b = 2: f(a) = 2 and f(b) = 5 have the same sign"
        );
    }

    #[test]
    fn nan_or_infinite_values_are_errors() {
        let error = brent(|x| (x - 0.5).ln(), 0.0, 2.0, Tolerance::default(), 100).unwrap_err();
        assert!(
            matches!(error, RootError::NotFinite { x, fx } if x == 0.0 && fx.is_nan()),
            "{error}"
        );
        // A pole inside the bracket shows up once an iterate hits it.
        let error = brent(|x| 1.0 / (x - 1.0), 0.0, 2.0, Tolerance::default(), 100).unwrap_err();
        assert!(
            matches!(error, RootError::NotFinite { x, .. } if x == 1.0),
            "{error}"
        );
    }

    #[test]
    fn bad_intervals_and_tolerances_are_errors() {
        let f = |x: f64| x - 1.0;
        let error = brent(f, f64::NAN, 2.0, Tolerance::default(), 100).unwrap_err();
        assert!(matches!(error, RootError::InvalidInterval { .. }));
        let error = brent(f, 0.0, 2.0, Tolerance::relative(-1e-9), 100).unwrap_err();
        assert_eq!(
            error,
            RootError::InvalidTolerance {
                relative: -1e-9,
                absolute: 0.0
            }
        );
    }

    #[test]
    fn damping_for_an_envelope_of_0_0035_rad_at_3_s() {
        // The spring-pendulum of the reference tutorial as an equivalent SDOF
        // system: M = m·l² = 0.5, C = c·(l/2)², K = k·(l/2)² + m·g·l = 11.06.
        // Its envelope at 3 s, θ0·(ωn/ωd)·e^(−σ·3) with σ = C/2M = 0.0625·c,
        // falls as c grows; find where it is 0.0035 rad.
        let omega_n_squared = 11.06 / 0.5;
        let envelope_excess = |c: f64| {
            let sigma = 0.0625 * c;
            let omega_d = (omega_n_squared - sigma * sigma).sqrt();
            (-sigma * 3.0).exp() * 0.175 * omega_n_squared.sqrt() / omega_d - 0.0035
        };
        let root = solve(envelope_excess, 0.0, 70.0, Tolerance::default());
        // The reference value from 40-digit arithmetic: 21.0820941960673146…
        assert!(
            relative_error(root.x, 21.082_094_196_067_315) <= 1e-14,
            "{root:?}"
        );
        assert!((root.x - 21.0820942).abs() <= 1e-7);
    }

    #[test]
    fn expand_bracket_grows_towards_the_root() {
        let f = |x: f64| 100.0 - x;
        let (a, b) = expand_bracket(f, 0.0, 1.0, 50).unwrap();
        assert!(f(a) * f(b) <= 0.0, "[{a}, {b}]");
        let root = solve(f, a, b, Tolerance::default());
        assert!(relative_error(root.x, 100.0) <= 1e-15);
    }

    #[test]
    fn expand_bracket_gives_up_after_its_tries() {
        let error = expand_bracket(|x| x * x + 1.0, 0.0, 1.0, 10).unwrap_err();
        assert!(matches!(error, RootError::NoBracket { .. }), "{error}");
        let error = expand_bracket(|x| x, 1.0, 1.0, 10).unwrap_err();
        assert_eq!(error, RootError::InvalidInterval { a: 1.0, b: 1.0 });
        let error = expand_bracket(|x| 1.0 / x.sqrt() - 10.0, 1.0, 2.0, 10).unwrap_err();
        assert!(matches!(
            error,
            RootError::NotFinite { .. } | RootError::NoBracket { .. }
        ));
    }

    proptest::proptest! {
        #[test]
        fn any_bracketed_simple_root_is_found_to_the_tolerance(
            r in -1e3_f64..1e3,
            below in 1e-3_f64..1e3,
            above in 1e-3_f64..1e3,
            relative in proptest::sample::select(vec![4.0 * f64::EPSILON, 1e-12, 1e-8]),
        ) {
            // A monotone cubic with its only root at r.
            let f = |x: f64| (x - r) * (1.0 + (x - r) * (x - r));
            let tolerance = Tolerance { relative, absolute: 1e-300 };
            let root = brent(f, r - below, r + above, tolerance, DEFAULT_MAX_ITERATIONS).unwrap();
            let bound = (relative + 4.0 * f64::EPSILON) * root.x.abs() + 1e-300;
            // f changes sign exactly at r (x − r is exact in sign).
            proptest::prop_assert!((root.x - r).abs() <= bound, "{:?} for r = {}", root, r);
        }
    }
}
