//! The five inputs of a free-vibration problem and their validation.

use std::fmt;

/// The system m·ẍ + c·ẋ + k·x = 0 with x(0) = x0 and ẋ(0) = v0, in SI units
/// (kg, N·s/m, N/m, m, m/s).
///
/// `c` may be zero (undamped) or negative (the motion grows: "unstable").
/// `m` and `k` must be positive: without a spring ζ is undefined.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Params {
    pub m: f64,
    pub c: f64,
    pub k: f64,
    pub x0: f64,
    pub v0: f64,
}

impl Params {
    /// The underdamped curve of the reference tutorial: ζ = 0.125.
    pub const REFERENCE: Params = Params {
        m: 0.1,
        c: 0.5,
        k: 40.0,
        x0: 0.1,
        v0: 10.0,
    };

    /// The names of the parameters, in the order of [`Params::named`]: the
    /// one list of them (the panel, the CLI texts and the lessons' names use it).
    pub const NAMES: [&'static str; 5] = ["m", "c", "k", "x0", "v0"];

    /// The largest magnitude accepted for any parameter (and the inverse of
    /// the smallest m and k): it keeps every product the response forms, such
    /// as ωn²·v0·σ, inside the range of an f64.
    pub const LIMIT: f64 = 1e50;

    /// The lightest damping accepted: c = 0, or |ζ| ≥ 1e-100. Lighter damping
    /// would make ζ, the decay rate ζωn and Q = 1/(2ζ) underflow or overflow
    /// (c = 5e-324 with k = 1e-50, m = 1e50 gives ζ = 0 with c > 0); at the
    /// bound the 2 % settling time, about ln 50/(ζωn) ≤ 4e150 s, is still a
    /// number.
    pub const MIN_DAMPING_RATIO: f64 = 1e-100;

    /// The parameters in the order m, c, k, x0, v0 (that of [`Params::named`]),
    /// unchecked.
    pub fn from_array([m, c, k, x0, v0]: [f64; 5]) -> Params {
        Params { m, c, k, x0, v0 }
    }

    /// The parameters checked: every value finite, `m > 0`, `k > 0`.
    pub fn new(m: f64, c: f64, k: f64, x0: f64, v0: f64) -> Result<Params, ParamError> {
        let params = Params { m, c, k, x0, v0 };
        params.validate()?;
        Ok(params)
    }

    /// Checks every value is finite and within ±[`Params::LIMIT`], that
    /// `m` and `k` are positive and at least 1/[`Params::LIMIT`], and that
    /// c is 0 or gives |ζ| ≥ [`Params::MIN_DAMPING_RATIO`]; names the first
    /// offending parameter.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, value) in self.named() {
            if !value.is_finite() {
                return Err(ParamError::NotFinite { name, value });
            }
            if value.abs() > Params::LIMIT {
                return Err(ParamError::OutOfRange { name, value });
            }
        }
        for (name, value) in [("m", self.m), ("k", self.k)] {
            if value <= 0.0 {
                return Err(ParamError::NotPositive { name, value });
            }
            if value < 1.0 / Params::LIMIT {
                return Err(ParamError::OutOfRange { name, value });
            }
        }
        let zeta = self.c / (2.0 * (self.k * self.m).sqrt());
        if self.c != 0.0 && zeta.abs() < Params::MIN_DAMPING_RATIO {
            return Err(ParamError::TooLightlyDamped { c: self.c, zeta });
        }
        Ok(())
    }

    /// The parameters with their names, in the order m, c, k, x0, v0.
    pub fn named(&self) -> [(&'static str, f64); 5] {
        let values = [self.m, self.c, self.k, self.x0, self.v0];
        std::array::from_fn(|i| (Params::NAMES[i], values[i]))
    }
}

impl Default for Params {
    fn default() -> Self {
        Params::REFERENCE
    }
}

/// Why a set of parameters describes no spring-mass system.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    /// A value is NaN or infinite.
    NotFinite { name: &'static str, value: f64 },
    /// `m` or `k` is zero or negative.
    NotPositive { name: &'static str, value: f64 },
    /// A magnitude beyond [`Params::LIMIT`], or an `m` or `k` below its inverse.
    OutOfRange { name: &'static str, value: f64 },
    /// A `c` other than 0 with |ζ| below [`Params::MIN_DAMPING_RATIO`].
    TooLightlyDamped { c: f64, zeta: f64 },
}

impl ParamError {
    /// The parameter at fault.
    pub fn name(&self) -> &'static str {
        match self {
            ParamError::NotFinite { name, .. }
            | ParamError::NotPositive { name, .. }
            | ParamError::OutOfRange { name, .. } => name,
            ParamError::TooLightlyDamped { .. } => "c",
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::NotFinite { name, value } => {
                write!(f, "{name} must be a finite number, got {value}")
            }
            ParamError::NotPositive { name: "k", value } => write!(
                f,
                "k must be greater than 0 (without a spring the damping ratio is undefined), got {value}"
            ),
            ParamError::NotPositive { name, value } => {
                write!(f, "{name} must be greater than 0, got {value}")
            }
            ParamError::OutOfRange { name, value } => write!(
                f,
                "{name} = {value:e} is outside the range zeta computes with (|value| ≤ 1e50; m and k ≥ 1e-50)"
            ),
            ParamError::TooLightlyDamped { c, zeta } => write!(
                f,
                "c = {c:e} gives ζ = {zeta:e}, lighter damping than zeta computes with (|ζ| ≥ 1e-100); for no damping give c = 0"
            ),
        }
    }
}

impl std::error::Error for ParamError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_non_positive_mass_and_stiffness_by_name() {
        assert_eq!(
            Params::new(0.0, 0.5, 40.0, 0.1, 10.0).unwrap_err().name(),
            "m"
        );
        assert_eq!(
            Params::new(0.1, 0.5, -1.0, 0.1, 10.0).unwrap_err().name(),
            "k"
        );
        assert_eq!(
            Params::new(0.1, f64::NAN, 40.0, 0.1, 10.0)
                .unwrap_err()
                .name(),
            "c"
        );
    }

    #[test]
    fn rejects_magnitudes_beyond_the_limit() {
        let err = Params::new(0.1, 1e51, 40.0, 0.1, 10.0).unwrap_err();
        assert_eq!(
            err,
            ParamError::OutOfRange {
                name: "c",
                value: 1e51
            }
        );
        assert_eq!(
            Params::new(1e-51, 0.5, 40.0, 0.1, 10.0).unwrap_err().name(),
            "m"
        );
        assert!(Params::new(1e-50, 0.5, 1e50, -1e50, 1e50).is_ok());
    }

    #[test]
    fn refuses_damping_lighter_than_the_smallest_ratio() {
        // ζ = c/(2√(km)) = 5e-324/2 underflows to 0 although c > 0.
        let err = Params::new(1e50, 5e-324, 1e-50, 0.1, 10.0).unwrap_err();
        assert_eq!(err.name(), "c");
        assert!(err.to_string().contains("ζ = 0e0"), "{err}");
        assert!(Params::new(0.1, -3e-100, 40.0, 0.1, 10.0).is_err());
        // ζ = 1e-100 exactly at the bound, either sign, and c = 0: accepted.
        assert!(Params::new(0.25, 1e-100, 1.0, 0.1, 10.0).is_ok());
        assert!(Params::new(0.25, -1e-100, 1.0, 0.1, 10.0).is_ok());
    }

    #[test]
    fn accepts_negative_and_zero_damping() {
        assert!(Params::new(0.1, -0.5, 40.0, 0.1, 10.0).is_ok());
        assert!(Params::new(0.1, 0.0, 40.0, 0.0, 0.0).is_ok());
    }
}
