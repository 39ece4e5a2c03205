//! A path of end points: a polyline of waypoints in the base frame, closed
//! when its last waypoint repeats its first; circles and segments of the
//! half-plane `y = 0`.

use super::MAX_WAYPOINTS;
use crate::error::{finite, Error, Result};
use crate::kinematics::ik::MAX_COORD;
use std::f64::consts::PI;

/// A path of end points.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    pub(super) points: Vec<[f64; 3]>,
    pub(super) closed: bool,
}

impl Path {
    /// A polyline through `points` (base frame, units of d2); closed when
    /// the last point repeats the first (to `1e-9·max(1, |p|)`).
    ///
    /// Errors: fewer than 2 points, more than [`MAX_WAYPOINTS`], a
    /// non-finite coordinate or one beyond [`MAX_COORD`], a path whose
    /// waypoints are all one point (it does not move).
    pub fn polyline(points: Vec<[f64; 3]>) -> Result<Path> {
        if points.len() < 2 {
            return Err(Error::InvalidPath(format!(
                "a path needs at least 2 waypoints (got {})",
                points.len()
            )));
        }
        if points.len() > MAX_WAYPOINTS {
            return Err(Error::InvalidPath(format!(
                "a path has at most {MAX_WAYPOINTS} waypoints (got {})",
                points.len()
            )));
        }
        let names = ["x", "y", "z"];
        for p in &points {
            for (k, &v) in p.iter().enumerate() {
                finite(names[k], v)?;
                if v.abs() > MAX_COORD {
                    return Err(Error::OutOfRange {
                        name: names[k],
                        value: v,
                        min: -MAX_COORD,
                        max: MAX_COORD,
                    });
                }
            }
        }
        let (a, b) = (points[0], points[points.len() - 1]);
        let scale = a.iter().chain(b.iter()).fold(1.0f64, |m, v| m.max(v.abs()));
        if points.iter().all(|p| dist3(*p, a) <= 1e-9 * scale) {
            return Err(Error::InvalidPath(format!(
                "the path does not move: its {} waypoints are all the point ({}, {}, {})",
                points.len(),
                crate::error::short(a[0]),
                crate::error::short(a[1]),
                crate::error::short(a[2])
            )));
        }
        let closed = dist3(a, b) <= 1e-9 * scale;
        let mut points = points;
        if closed {
            let n = points.len();
            points[n - 1] = points[0];
        }
        Ok(Path { points, closed })
    }

    /// The circle of centre `(ρ, z)` and `radius` in the half-plane
    /// `y = 0, x = ρ >= 0`, counter-clockwise in `(ρ, z)` from its point of
    /// largest ρ, as `samples` waypoints, the last repeating the first
    /// (closed).
    pub fn circle(rho: f64, z: f64, radius: f64, samples: usize) -> Result<Path> {
        let (rho, z, radius) = (
            finite("rho", rho)?,
            finite("z", z)?,
            finite("radius", radius)?,
        );
        if radius <= 0.0 {
            return Err(Error::NotPositive {
                name: "radius",
                value: radius,
            });
        }
        if rho - radius < 0.0 {
            return Err(Error::InvalidPath(format!(
                "the circle must lie in ρ >= 0 (ρ − radius = {})",
                crate::error::short(rho - radius)
            )));
        }
        if !(4..=MAX_WAYPOINTS).contains(&samples) {
            return Err(Error::InvalidPath(format!(
                "a circle needs 4 to {MAX_WAYPOINTS} waypoints (got {samples})"
            )));
        }
        let n = samples - 1;
        let mut pts: Vec<[f64; 3]> = (0..n)
            .map(|i| {
                let a = 2.0 * PI * i as f64 / n as f64;
                [rho + radius * a.cos(), 0.0, z + radius * a.sin()]
            })
            .collect();
        pts.push(pts[0]);
        let path = Path::polyline(pts)?;
        debug_assert!(path.closed);
        Ok(path)
    }

    /// The segment from `(ρ0, z0)` to `(ρ1, z1)` in the half-plane
    /// `y = 0, x = ρ >= 0`, as `samples` evenly spaced waypoints (open).
    pub fn line(rho0: f64, z0: f64, rho1: f64, z1: f64, samples: usize) -> Result<Path> {
        for (name, v) in [("rho0", rho0), ("z0", z0), ("rho1", rho1), ("z1", z1)] {
            finite(name, v)?;
        }
        for (name, v) in [("rho0", rho0), ("rho1", rho1)] {
            if v < 0.0 {
                return Err(Error::Negative { name, value: v });
            }
        }
        if !(2..=MAX_WAYPOINTS).contains(&samples) {
            return Err(Error::InvalidPath(format!(
                "a line needs 2 to {MAX_WAYPOINTS} waypoints (got {samples})"
            )));
        }
        let n = (samples - 1) as f64;
        let pts = (0..samples)
            .map(|i| {
                let t = i as f64 / n;
                [rho0 + t * (rho1 - rho0), 0.0, z0 + t * (z1 - z0)]
            })
            .collect();
        let mut p = Path::polyline(pts)?;
        p.closed = false;
        Ok(p)
    }

    /// A number of waypoints as a program passes it: a whole number (a
    /// fraction, a negative or a non-finite count is refused, not rounded;
    /// the range is checked by [`Path::circle`] and [`Path::line`]).
    pub fn samples(v: f64) -> Result<usize> {
        if !(v.is_finite() && v >= 0.0 && v.fract() == 0.0) {
            return Err(Error::InvalidPath(format!(
                "the number of waypoints must be a whole number (got {})",
                crate::error::short(v)
            )));
        }
        Ok(v.min(usize::MAX as f64) as usize)
    }

    /// The waypoints.
    pub fn points(&self) -> &[[f64; 3]] {
        &self.points
    }

    /// Whether the last waypoint repeats the first.
    pub fn is_closed(&self) -> bool {
        self.closed
    }
}

/// Euclidean distance of two end points.
pub(crate) fn dist3(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
