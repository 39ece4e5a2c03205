//! The kinematic quantities as nalgebra types (feature `nalgebra`), for
//! Rust robotics code: positions as `Vector3<f64>`, the Jacobian as
//! `Matrix3<f64>` (column `k` = ∂p/∂θk), joints as `Vector3<f64>`
//! `(θ1, θ2, θ3)` in radians.
//!
//! ```
//! use nalgebra::Vector3;
//! use ortho3r_core::{na, Manipulator};
//! let m = Manipulator::new(2.0, 1.5, 1.0).unwrap();
//! let q = Vector3::new(0.1, 0.4, -1.2);
//! let p = na::position(&m, &q);
//! // every inverse solution reaches the point
//! for s in na::inverse(&m, &p).unwrap() {
//!     assert!((na::position(&m, &s) - p).norm() < 1e-9);
//! }
//! // det J from the matrix equals the closed form
//! let j = na::jacobian(&m, &q);
//! assert!((j.determinant() - ortho3r_core::kinematics::det_j(&m, q[1], q[2])).abs() < 1e-9);
//! ```

use crate::error::Result;
use crate::kinematics::{forward, jacobian as jac};
use crate::params::Manipulator;
use nalgebra::{Matrix3, Vector3};

/// The end point `p(q)`.
pub fn position(man: &Manipulator, q: &Vector3<f64>) -> Vector3<f64> {
    Vector3::from(forward(man, [q[0], q[1], q[2]]))
}

/// The positional Jacobian `∂p/∂q`.
pub fn jacobian(man: &Manipulator, q: &Vector3<f64>) -> Matrix3<f64> {
    let j = jac(man, [q[0], q[1], q[2]]);
    Matrix3::from_fn(|r, c| j[r][c])
}

/// Every isolated inverse solution of `p` (see [`crate::kinematics::ik::solve`]; a
/// continuum is given by its representatives).
pub fn inverse(man: &Manipulator, p: &Vector3<f64>) -> Result<Vec<Vector3<f64>>> {
    Ok(crate::kinematics::ik::solve(man, [p[0], p[1], p[2]])?
        .solutions
        .into_iter()
        .map(Vector3::from)
        .collect())
}
