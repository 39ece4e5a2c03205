//! The manipulator parameters `(d3, d4, r2)` with `d2 = 1`.

use crate::error::{finite, Error, Result};
use serde::{Deserialize, Serialize};

/// Largest length (in units of `d2`) accepted by [`Manipulator::new`].
///
/// The validated domain: the tests check the geometry (cusps and nodes
/// against the analytic topology) and the inverse kinematics (every posture
/// recovered from its forward image) on log-uniform lengths over
/// `[MIN_LENGTH, MAX_LENGTH]`. Beyond it one link dwarfs `d2` so much that
/// the terms of the inverse-kinematic polynomial (of order `L⁴`) swamp the
/// features of size `d2`, and answers were seen to go wrong.
pub const MAX_LENGTH: f64 = 1.0e2;
/// Smallest positive length accepted for `d3` and `d4`.
pub const MIN_LENGTH: f64 = 1.0e-3;

/// A 3R orthogonal manipulator, lengths normalised by `d2 = 1`.
///
/// Modified DH (Khalil–Kleinfinger): `α = (0, −π/2, +π/2)`, `d = (0, 1, d3)`,
/// `r = (0, r2, 0)`, end point `P = (d4, 0, 0)` in frame 3.
///
/// Always valid: the only ways to build one are [`Manipulator::new`] and
/// deserialisation, which goes through it (`{"d3", "d4", "r2"}`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Lengths")]
pub struct Manipulator {
    pub(crate) d3: f64,
    pub(crate) d4: f64,
    pub(crate) r2: f64,
}

/// The unvalidated lengths a [`Manipulator`] is deserialised from.
#[derive(Deserialize)]
struct Lengths {
    d3: f64,
    d4: f64,
    r2: f64,
}

impl TryFrom<Lengths> for Manipulator {
    type Error = Error;
    fn try_from(l: Lengths) -> Result<Self> {
        Manipulator::new(l.d3, l.d4, l.r2)
    }
}

impl Manipulator {
    /// `d2`, the unit of length.
    pub const D2: f64 = 1.0;

    /// Validated constructor.
    ///
    /// Errors: non-finite values, `d3 <= 0`, `d4 <= 0`, `r2 < 0`, or any length
    /// outside `[MIN_LENGTH, MAX_LENGTH]` (`r2` may be exactly 0).
    pub fn new(d3: f64, d4: f64, r2: f64) -> Result<Self> {
        let d3 = positive("d3", d3)?;
        let d4 = positive("d4", d4)?;
        let r2 = valid_r2(r2)?;
        Ok(Self { d3, d4, r2 })
    }

    /// Length `d3` (distance between axes 2 and 3), `> 0`, units of d2.
    pub fn d3(&self) -> f64 {
        self.d3
    }

    /// Length `d4` (distance from axis 3 to the end point), `> 0`.
    pub fn d4(&self) -> f64 {
        self.d4
    }

    /// Offset `r2` along axis 2, `>= 0`.
    pub fn r2(&self) -> f64 {
        self.r2
    }

    /// The same manipulator with another `r2` (validated).
    pub fn with_r2(&self, r2: f64) -> Result<Self> {
        Manipulator::new(self.d3, self.d4, r2)
    }

    /// Outer radius of the workspace, `ρmax = d4 + sqrt(r2² + (d3 + 1)²)`.
    pub fn rho_max(&self) -> f64 {
        self.d4 + (self.r2 * self.r2 + (self.d3 + 1.0).powi(2)).sqrt()
    }
}

/// An offset `r2` of the validated domain: finite, `0 <= r2 <= MAX_LENGTH`
/// (`−0` is 0: it would print, and serialise, as "-0").
pub fn valid_r2(r2: f64) -> Result<f64> {
    let r2 = finite("r2", r2)? + 0.0;
    if r2 < 0.0 {
        return Err(Error::Negative {
            name: "r2",
            value: r2,
        });
    }
    if r2 > MAX_LENGTH {
        return Err(Error::OutOfRange {
            name: "r2",
            value: r2,
            min: 0.0,
            max: MAX_LENGTH,
        });
    }
    Ok(r2)
}

fn positive(name: &'static str, v: f64) -> Result<f64> {
    let v = finite(name, v)?;
    if v <= 0.0 {
        return Err(Error::NotPositive { name, value: v });
    }
    if !(MIN_LENGTH..=MAX_LENGTH).contains(&v) {
        return Err(Error::OutOfRange {
            name,
            value: v,
            min: MIN_LENGTH,
            max: MAX_LENGTH,
        });
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_input() {
        assert!(matches!(
            Manipulator::new(f64::NAN, 1.0, 1.0),
            Err(Error::NotFinite { name: "d3" })
        ));
        assert!(matches!(
            Manipulator::new(1.0, f64::INFINITY, 1.0),
            Err(Error::NotFinite { name: "d4" })
        ));
        assert!(matches!(
            Manipulator::new(0.0, 1.0, 1.0),
            Err(Error::NotPositive { name: "d3", .. })
        ));
        assert!(matches!(
            Manipulator::new(1.0, -1.0, 1.0),
            Err(Error::NotPositive { name: "d4", .. })
        ));
        assert!(matches!(
            Manipulator::new(1.0, 1.0, -0.1),
            Err(Error::Negative { name: "r2", .. })
        ));
        assert!(matches!(
            Manipulator::new(1e9, 1.0, 1.0),
            Err(Error::OutOfRange { name: "d3", .. })
        ));
        assert!(Manipulator::new(1.0, 1.0, 0.0).is_ok());
    }

    #[test]
    fn deserialisation_is_validated() {
        let m: Manipulator = serde_json::from_str(r#"{"d3": 2, "d4": 1.5, "r2": 1}"#).unwrap();
        assert_eq!((m.d3(), m.d4(), m.r2()), (2.0, 1.5, 1.0));
        let e = serde_json::from_str::<Manipulator>(r#"{"d3": -2, "d4": 1.5, "r2": 1}"#);
        assert!(e.unwrap_err().to_string().contains("d3 must be > 0"));
    }

    #[test]
    fn rho_max_formula() {
        let m = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        assert!((m.rho_max() - (1.5 + 10f64.sqrt())).abs() < 1e-15);
    }
}
