//! Angles on the circle: wrapping to `(−π, π]` and the distance of two angles.

use std::f64::consts::PI;

/// Wraps an angle to `(−π, π]`.
pub fn wrap(a: f64) -> f64 {
    let mut r = a % (2.0 * PI);
    if r <= -PI {
        r += 2.0 * PI;
    } else if r > PI {
        r -= 2.0 * PI;
    }
    r
}

/// Distance between two angles on the circle.
pub fn angle_dist(a: f64, b: f64) -> f64 {
    wrap(a - b).abs()
}
