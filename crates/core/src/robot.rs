//! Any 3R positioning robot: the twist angles α2, α3 and the offsets r2,
//! r3 besides the lengths d3, d4 (`d2 = 1`), docs/model.md §8.
//!
//! Modified DH (Khalil–Kleinfinger), `T(i−1, i) = RotX(αi)·TransX(di)·
//! RotZ(θi)·TransZ(ri)`: joint 1 `α1 = d1 = r1 = 0`; joint 2 `(α2, d2 = 1,
//! r2)`; joint 3 `(α3, d3, r3)`; the end point `(d4, 0, 0)` in frame 3. The
//! paper's orthogonal family is `α2 = −π/2`, `α3 = +π/2`, `r3 = 0`
//! ([`Robot::family`], recognised exactly by [`Robot::as_family`]).

use crate::error::{finite, Error, Result};
use crate::params::{Manipulator, MAX_LENGTH, MIN_LENGTH};
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, PI};

/// The smallest `|sin α2|` accepted: α2 within 1° of 0° or 180° (axes 1
/// and 2 parallel, where the section's equations divide by `sin α2` and
/// the workspace degenerates) is outside the validated domain.
pub const MIN_SIN_ALPHA2: f64 = 0.017_452_406_437_283_51; // sin 1°

/// A 3R positioning robot, lengths in units of `d2`, angles in radians.
///
/// Always valid: built by [`Robot::new`], [`Robot::from_degrees`] or
/// [`Robot::family`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Robot {
    pub(crate) alpha2: f64,
    pub(crate) alpha3: f64,
    pub(crate) d3: f64,
    pub(crate) d4: f64,
    pub(crate) r2: f64,
    pub(crate) r3: f64,
    /// `(sin α2, cos α2)`, read once (the kinematics' inner loops use them).
    #[serde(skip)]
    pub(crate) sc2: (f64, f64),
    /// `(sin α3, cos α3)`.
    #[serde(skip)]
    pub(crate) sc3: (f64, f64),
}

impl Robot {
    /// Validated constructor (angles in radians, wrapped to `(−π, π]`).
    ///
    /// Errors: non-finite values; `d3`, `d4`, `r2` as for [`Manipulator`];
    /// `|r3| > MAX_LENGTH`; `|sin α2| < sin 1°` (axes 1 and 2 parallel or
    /// nearly so); `sin α3 = 0` exactly (α3 = 0° or 180°: axes 2 and 3
    /// parallel, a planar arm on a turntable — never cuspidal, but its
    /// singular set holds whole lines of the torus, which the sampled
    /// analysis does not handle; any other α3 is accepted).
    pub fn new(alpha2: f64, alpha3: f64, d3: f64, d4: f64, r2: f64, r3: f64) -> Result<Robot> {
        let man = Manipulator::new(d3, d4, r2)?;
        let alpha2 = crate::math::angle::wrap(finite("alpha2", alpha2)?);
        let alpha3 = crate::math::angle::wrap(finite("alpha3", alpha3)?);
        // sin 179° rounds a hair below sin 1°: both ends of [1°, 179°] are in
        if alpha2.sin().abs() < MIN_SIN_ALPHA2 * (1.0 - 1e-12) {
            return Err(Error::InvalidRobot(format!(
                "alpha2 = {}° makes axes 1 and 2 (nearly) parallel: |alpha2| must be in [1°, 179°]",
                crate::error::short(alpha2.to_degrees())
            )));
        }
        if alpha3.sin().abs() < 1e-9 {
            return Err(Error::InvalidRobot(format!(
                "alpha3 = {}° makes axes 2 and 3 parallel: a planar arm on a turntable, never \
                 cuspidal, whose singular set holds the whole lines θ3 = 0° and 180° (not generic): \
                 outside the sampled analysis — any other alpha3 is accepted",
                crate::error::short(alpha3.to_degrees())
            )));
        }
        let r3 = finite("r3", r3)? + 0.0;
        if r3.abs() > MAX_LENGTH {
            return Err(Error::OutOfRange {
                name: "r3",
                value: r3,
                min: -MAX_LENGTH,
                max: MAX_LENGTH,
            });
        }
        Ok(Robot {
            alpha2,
            alpha3,
            d3: man.d3,
            d4: man.d4,
            r2: man.r2,
            r3,
            sc2: alpha2.sin_cos(),
            sc3: alpha3.sin_cos(),
        })
    }

    /// [`Robot::new`] with the twist angles in degrees (the CLI's and the
    /// front ends' unit). −90 and 90 give exactly −π/2 and π/2.
    pub fn from_degrees(
        alpha2: f64,
        alpha3: f64,
        d3: f64,
        d4: f64,
        r2: f64,
        r3: f64,
    ) -> Result<Robot> {
        Robot::new(degrees(alpha2), degrees(alpha3), d3, d4, r2, r3)
    }

    /// The orthogonal manipulator `man` as a robot.
    pub fn family(man: &Manipulator) -> Robot {
        Robot {
            alpha2: -FRAC_PI_2,
            alpha3: FRAC_PI_2,
            d3: man.d3,
            d4: man.d4,
            r2: man.r2,
            r3: 0.0,
            sc2: (-FRAC_PI_2).sin_cos(),
            sc3: FRAC_PI_2.sin_cos(),
        }
    }

    /// `ρmax`, the radius of the smallest sphere about the base holding the
    /// workspace: the family's closed form for a robot of the family, else
    /// the general search ([`crate::general::indices::rho_max`]).
    pub fn rho_max(&self) -> f64 {
        match self.as_family() {
            Some(m) => m.rho_max(),
            None => crate::general::indices::rho_max(self),
        }
    }

    /// The lines `θ3 = β` of the torus on which the end point lies on axis
    /// 2 whatever θ2 (radians, in `(−π, π]`), for a robot with `α3 = ±90°`
    /// and `r3 = 0` (to 1e-9) and `d4 ≥ d3`: `β = ±acos(−d3/d4)`, one line
    /// `β = π` when `d3 = d4`; none otherwise. In frame 2 the end point is
    /// then `(u, v, w) = (d3 + d4·c3, 0, ±d4·s3)`, so the column of θ2 in
    /// `J` is `u` times a vector of θ2 alone: `det J = u·B` and the lines
    /// `u = 0` are singular for every θ2, each mapped to one section point
    /// (the family's, docs/model.md §3).
    pub fn axis2_lines(&self) -> Vec<f64> {
        if !self.reaches_axis2() {
            return Vec::new();
        }
        let beta = (-self.d3 / self.d4).clamp(-1.0, 1.0).acos();
        if beta >= PI {
            vec![PI]
        } else {
            vec![-beta, beta]
        }
    }

    /// Whether the end point reaches axis 2 along whole lines of the torus
    /// ([`Robot::axis2_lines`] is not empty).
    pub fn reaches_axis2(&self) -> bool {
        self.sc3.1.abs() < 1e-9 && self.r3.abs() < 1e-9 * self.length_scale() && self.d4 >= self.d3
    }

    /// The orthogonal manipulator this robot is, when it is exactly one of
    /// the family (`α2 = −π/2`, `α3 = π/2`, `r3 = 0`): its answers are the
    /// family's closed forms.
    pub fn as_family(&self) -> Option<Manipulator> {
        (self.alpha2 == -FRAC_PI_2 && self.alpha3 == FRAC_PI_2 && self.r3 == 0.0).then_some(
            Manipulator {
                d3: self.d3,
                d4: self.d4,
                r2: self.r2,
            },
        )
    }

    /// Twist α2 (radians).
    pub fn alpha2(&self) -> f64 {
        self.alpha2
    }
    /// Twist α3 (radians).
    pub fn alpha3(&self) -> f64 {
        self.alpha3
    }
    /// Length d3.
    pub fn d3(&self) -> f64 {
        self.d3
    }
    /// Length d4.
    pub fn d4(&self) -> f64 {
        self.d4
    }
    /// Offset r2 along axis 2.
    pub fn r2(&self) -> f64 {
        self.r2
    }
    /// Offset r3 along axis 3.
    pub fn r3(&self) -> f64 {
        self.r3
    }

    /// The length scale `L = 1 + d3 + d4 + r2 + |r3|` of the tolerances (an
    /// upper bound of the distance from the base to the end point).
    pub fn length_scale(&self) -> f64 {
        1.0 + self.d3 + self.d4 + self.r2 + self.r3.abs()
    }

    /// The smallest length of the robot that is not zero (a feature size).
    pub fn min_length(&self) -> f64 {
        [1.0, self.d3, self.d4]
            .into_iter()
            .fold(f64::INFINITY, f64::min)
            .max(MIN_LENGTH)
    }
}

/// Degrees to radians, exact at ±90° and ±180° (the family's twists); the
/// angle is first reduced to `(−180°, 180°]` exactly in degrees (`fmod` is
/// exact), so that `1e20°` is the `−80°` it is, not what its radians round to.
pub fn degrees(v: f64) -> f64 {
    let v = if v.is_finite() && !(-180.0..=180.0).contains(&v) {
        let r = v.rem_euclid(360.0);
        if r > 180.0 {
            r - 360.0
        } else {
            r
        }
    } else {
        v
    };
    if v == 90.0 {
        FRAC_PI_2
    } else if v == -90.0 {
        -FRAC_PI_2
    } else if v == 180.0 || v == -180.0 {
        PI
    } else {
        v.to_radians()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reach_is_the_familys_closed_form_on_the_family() {
        let m = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        assert_eq!(Robot::family(&m).rho_max(), m.rho_max());
        let r = Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.0).unwrap();
        assert_eq!(r.rho_max(), crate::general::indices::rho_max(&r));
        // near the family the two agree
        assert!((r.rho_max() - m.rho_max()).abs() < 1e-2);
    }

    #[test]
    fn twists_reduce_exactly_in_degrees_and_parallel_axes_are_refused() {
        // 1e20 mod 360 = 280 → −80 exactly; 361° is 1°, inside the domain
        let r = Robot::from_degrees(1e20, 90.0, 2.0, 1.5, 1.0, 0.0).unwrap();
        assert!(
            (r.alpha2().to_degrees() + 80.0).abs() < 1e-9,
            "{}",
            r.alpha2().to_degrees()
        );
        assert!(Robot::from_degrees(361.0, 90.0, 2.0, 1.5, 1.0, 0.0).is_ok());
        assert!(Robot::from_degrees(-450.0, 450.0, 2.0, 1.5, 1.0, 0.0)
            .unwrap()
            .as_family()
            .is_some());
        // both ends of |α2| in [1°, 179°]
        for a in [1.0, 179.0, -179.0, -1.0] {
            assert!(
                Robot::from_degrees(a, 90.0, 2.0, 1.5, 1.0, 0.0).is_ok(),
                "{a}"
            );
        }
        for a in [0.5, 179.5, 180.0, 0.0] {
            assert!(
                Robot::from_degrees(a, 90.0, 2.0, 1.5, 1.0, 0.0).is_err(),
                "{a}"
            );
        }
        for a in [0.0, 180.0, -180.0, 360.0] {
            let e = Robot::from_degrees(-90.0, a, 2.0, 1.5, 1.0, 0.0)
                .unwrap_err()
                .to_string();
            assert!(e.contains("axes 2 and 3 parallel"), "{a}: {e}");
        }
        assert!(Robot::from_degrees(-90.0, 0.3, 2.0, 1.5, 1.0, 0.0).is_ok());
    }

    #[test]
    fn the_family_is_recognised_exactly() {
        let m = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let r = Robot::from_degrees(-90.0, 90.0, 2.0, 1.5, 1.0, 0.0).unwrap();
        assert_eq!(r, Robot::family(&m));
        assert_eq!(r.as_family(), Some(m));
        let near = Robot::from_degrees(-90.0, 90.01, 2.0, 1.5, 1.0, 0.0).unwrap();
        assert_eq!(near.as_family(), None);
        let off = Robot::from_degrees(-90.0, 90.0, 2.0, 1.5, 1.0, 1e-4).unwrap();
        assert_eq!(off.as_family(), None);
    }

    #[test]
    fn bad_robots_are_sentences() {
        let e = Robot::from_degrees(0.5, 90.0, 2.0, 1.5, 1.0, 0.0).unwrap_err();
        assert!(e.to_string().contains("axes 1 and 2"), "{e}");
        assert!(Robot::from_degrees(179.5, 90.0, 2.0, 1.5, 1.0, 0.0).is_err());
        assert!(Robot::from_degrees(f64::NAN, 90.0, 2.0, 1.5, 1.0, 0.0).is_err());
        assert!(Robot::from_degrees(-90.0, 90.0, 2.0, 1.5, 1.0, 1e3).is_err());
        assert!(Robot::from_degrees(-90.0, 90.0, -2.0, 1.5, 1.0, 0.0).is_err());
        assert!(Robot::from_degrees(45.0, 0.5, 2.0, 1.5, 1.0, -0.5).is_ok());
    }
}
