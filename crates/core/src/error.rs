//! The one error type of `ortho3r-core`.

use thiserror::Error;

/// Every way an input can be rejected by the core.
///
/// Bad input never panics: constructors and solvers return one of these.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A parameter or coordinate is NaN or infinite.
    #[error("{name} is not a finite number")]
    NotFinite {
        /// Name of the offending quantity (`d3`, `x`, …).
        name: &'static str,
    },
    /// A length that must be strictly positive is zero or negative.
    #[error("{name} must be > 0 (got {})", short(*.value))]
    NotPositive {
        /// Name of the offending quantity.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A length that must be non-negative is negative.
    #[error("{name} must be >= 0 (got {})", short(*.value))]
    Negative {
        /// Name of the offending quantity.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A value outside the range the numerics are validated for.
    #[error(
        "{name} = {} is outside the validated range [{}, {}] (lengths in units of d2)",
        short(*.value),
        short(*.min),
        short(*.max)
    )]
    OutOfRange {
        /// Name of the offending quantity.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Smallest accepted value.
        min: f64,
        /// Largest accepted value.
        max: f64,
    },
    /// A grid or map request that makes no sense (empty, inverted bounds, too large).
    #[error("invalid grid: {0}")]
    InvalidGrid(String),
    /// A design query that makes no sense (unknown name, bad box, …).
    #[error("invalid design query: {0}")]
    InvalidQuery(String),
    /// A path that cannot be tracked (too few or too many waypoints, a
    /// preset outside the half-plane ρ >= 0).
    #[error("invalid path: {0}")]
    InvalidPath(String),
    /// A class map that cannot be drawn (unknown parameter, an empty or
    /// reversed axis, robots outside the validated domain).
    #[error("invalid map: {0}")]
    InvalidMap(String),
    /// Joint limits that make no box (NaN, min ≥ max, a malformed list).
    #[error("invalid joint limits: {0}")]
    InvalidLimits(String),
    /// A path-lab preset the manipulator does not have (no cusp to loop
    /// around, no node to cross): the sentence says which.
    #[error("{0}")]
    NoPreset(String),
    /// A robot outside the validated domain of the general 3R (e.g. axes 1
    /// and 2 parallel); the sentence says why.
    #[error("{0}")]
    InvalidRobot(String),
    /// No design of the box satisfies the constraints.
    #[error("no design satisfies {0}")]
    NoFeasibleDesign(String),
}

/// A number as people write it: the shortest decimals that read back the
/// same, in exponent form when very large or very small (`1e300`, not 301
/// digits); `-0` reads `0`.
pub fn short(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Short alias used across the crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `v` is finite.
pub(crate) fn finite(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::NotFinite { name })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_stay_short() {
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(-0.0), "0");
        assert_eq!(short(2.5), "2.5");
        assert_eq!(short(1.5e-7), "1.5e-7");
        let e = Error::NotPositive {
            name: "d3",
            value: -1e300,
        };
        assert_eq!(e.to_string(), "d3 must be > 0 (got -1e300)");
    }
}
