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
    #[error("{name} must be > 0 (got {value})")]
    NotPositive {
        /// Name of the offending quantity.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A length that must be non-negative is negative.
    #[error("{name} must be >= 0 (got {value})")]
    Negative {
        /// Name of the offending quantity.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A value outside the range the numerics are validated for.
    #[error(
        "{name} = {value} is outside the validated range [{min}, {max}] (lengths in units of d2)"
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
