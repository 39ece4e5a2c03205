//! Forward kinematics, the positional Jacobian and its determinant (docs/model.md §2).
//!
//! With `c_i = cos θ_i`, `s_i = sin θ_i` and `d2 = 1`:
//!
//! ```text
//! m = d3 + d4·c3     X = 1 + c2·m     Y = r2 + d4·s3
//! x = c1·X − s1·Y    y = s1·X + c1·Y   z = −s2·m
//! ```
//!
//! All angles are radians.

pub mod ik;

use crate::params::Manipulator;
use std::f64::consts::PI;

/// Joint angles `[θ1, θ2, θ3]` in radians.
pub type Joints = [f64; 3];

/// Quantities of the forward map that do not depend on θ1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Planar {
    /// `m = d3 + d4·c3`: distance of the end point from axis 2, signed.
    pub m: f64,
    /// `X = 1 + c2·m`.
    pub x: f64,
    /// `Y = r2 + d4·s3`.
    pub y: f64,
    /// `z = −s2·m`.
    pub z: f64,
}

impl Planar {
    /// Radial distance `ρ = sqrt(X² + Y²)` from axis 1.
    pub fn rho(&self) -> f64 {
        // lengths are at most 100: no overflow, and libm hypot is slow
        (self.x * self.x + self.y * self.y).sqrt()
    }
}

/// The θ1-free part of the forward map at `(θ2, θ3)`.
pub fn planar(man: &Manipulator, theta2: f64, theta3: f64) -> Planar {
    let (s2, c2) = theta2.sin_cos();
    let (s3, c3) = theta3.sin_cos();
    let m = man.d3 + man.d4 * c3;
    Planar {
        m,
        x: Manipulator::D2 + c2 * m,
        y: man.r2 + man.d4 * s3,
        z: -s2 * m,
    }
}

/// End point `(x, y, z)` for joint angles `q`.
pub fn forward(man: &Manipulator, q: Joints) -> [f64; 3] {
    let p = planar(man, q[1], q[2]);
    let (s1, c1) = q[0].sin_cos();
    [c1 * p.x - s1 * p.y, s1 * p.x + c1 * p.y, p.z]
}

/// Positional Jacobian `∂(x, y, z)/∂(θ1, θ2, θ3)`, row-major (`j[row][col]`).
pub fn jacobian(man: &Manipulator, q: Joints) -> [[f64; 3]; 3] {
    let (s1, c1) = q[0].sin_cos();
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    let m = man.d3 + man.d4 * c3;
    let xx = Manipulator::D2 + c2 * m;
    let yy = man.r2 + man.d4 * s3;
    // Columns in the θ1-rotated frame, then rotated by θ1.
    let col1 = [-yy, xx, 0.0];
    let col2 = [-s2 * m, 0.0, -c2 * m];
    let col3 = [-c2 * man.d4 * s3, man.d4 * c3, s2 * man.d4 * s3];
    let rot = |v: [f64; 3]| [c1 * v[0] - s1 * v[1], s1 * v[0] + c1 * v[1], v[2]];
    let (a, b, c) = (rot(col1), rot(col2), rot(col3));
    [[a[0], b[0], c[0]], [a[1], b[1], c[1]], [a[2], b[2], c[2]]]
}

/// The Gram matrix `G = JᵀJ` (symmetric, θ1-free) at `(θ2, θ3)`, as
/// `[g11, g22, g33, g12, g13, g23]`.
pub fn gram(man: &Manipulator, theta2: f64, theta3: f64) -> [f64; 6] {
    let (s2, c2) = theta2.sin_cos();
    let (s3, c3) = theta3.sin_cos();
    gram_sc(man, s2, c2, s3, c3)
}

/// [`gram`] from precomputed `sin`/`cos` of θ2 and θ3.
pub fn gram_sc(man: &Manipulator, s2: f64, c2: f64, s3: f64, c3: f64) -> [f64; 6] {
    let d4 = man.d4;
    let m = man.d3 + d4 * c3;
    let xx = Manipulator::D2 + c2 * m;
    let yy = man.r2 + d4 * s3;
    let a = [-yy, xx, 0.0];
    let b = [-s2 * m, 0.0, -c2 * m];
    let c = [-c2 * d4 * s3, d4 * c3, s2 * d4 * s3];
    let dot = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    [
        dot(a, a),
        dot(b, b),
        dot(c, c),
        dot(a, b),
        dot(a, c),
        dot(b, c),
    ]
}

/// `det J = d4 · (d3 + d4·c3) · [s3 + (d3·s3 − r2·c3)·c2]` (with `d2 = 1`).
pub fn det_j(man: &Manipulator, theta2: f64, theta3: f64) -> f64 {
    man.d4 * axis2_factor(man, theta3) * bracket(man, theta2, theta3)
}

/// The factor `m = d3 + d4·c3`; it vanishes when the end point is on axis 2.
pub fn axis2_factor(man: &Manipulator, theta3: f64) -> f64 {
    man.d3 + man.d4 * theta3.cos()
}

/// `β = acos(−d3/d4)` when `d3 <= d4`: the m = 0 lines are `θ3 = ±β`.
pub fn axis2_angle(man: &Manipulator) -> Option<f64> {
    if man.d3 <= man.d4 {
        Some((-man.d3 / man.d4).clamp(-1.0, 1.0).acos())
    } else {
        None
    }
}

/// The angles θ3 of the m = 0 lines: `[β, −β]`, `[π]` when `d3 = d4`, or none.
pub fn axis2_lines(man: &Manipulator) -> Vec<f64> {
    match axis2_angle(man) {
        None => vec![],
        Some(b) if (PI - b).abs() < 1e-12 => vec![PI],
        Some(b) => vec![b, -b],
    }
}

/// The bracket factor `g = s3 + (d3·s3 − r2·c3)·c2` whose zero set is S1 ∪ S2.
pub fn bracket(man: &Manipulator, theta2: f64, theta3: f64) -> f64 {
    let (s3, c3) = theta3.sin_cos();
    s3 + (man.d3 * s3 - man.r2 * c3) * theta2.cos()
}

/// Relative singular tolerance: a posture with
/// `|det J| <= DET_TOL·d4·L²` is on a singular curve.
pub const DET_TOL: f64 = 1e-7;

#[cfg(test)]
mod tests {
    use super::*;

    type M4 = [[f64; 4]; 4];

    fn mul(a: &M4, b: &M4) -> M4 {
        let mut c = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                for k in 0..4 {
                    c[i][j] += a[i][k] * b[k][j];
                }
            }
        }
        c
    }

    /// Modified DH transform `RotX(α)·TransX(d)·RotZ(θ)·TransZ(r)`, built from
    /// elementary matrices (independent of the closed form).
    fn mdh(alpha: f64, d: f64, theta: f64, r: f64) -> M4 {
        let (sa, ca) = alpha.sin_cos();
        let (st, ct) = theta.sin_cos();
        let rotx = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, ca, -sa, 0.0],
            [0.0, sa, ca, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let transx = [
            [1.0, 0.0, 0.0, d],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let rotz = [
            [ct, -st, 0.0, 0.0],
            [st, ct, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let transz = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, r],
            [0.0, 0.0, 0.0, 1.0],
        ];
        mul(&mul(&mul(&rotx, &transx), &rotz), &transz)
    }

    fn fk_dh(man: &Manipulator, q: Joints) -> [f64; 3] {
        use std::f64::consts::FRAC_PI_2;
        let t1 = mdh(0.0, 0.0, q[0], 0.0);
        let t2 = mdh(-FRAC_PI_2, 1.0, q[1], man.r2);
        let t3 = mdh(FRAC_PI_2, man.d3, q[2], 0.0);
        let t = mul(&mul(&t1, &t2), &t3);
        let p = [man.d4, 0.0, 0.0, 1.0];
        let mut out = [0.0; 3];
        for (i, o) in out.iter_mut().enumerate() {
            *o = (0..4).map(|k| t[i][k] * p[k]).sum();
        }
        out
    }

    fn samples() -> Vec<(Manipulator, Joints)> {
        let mut v = Vec::new();
        let mut rng = ortho3r_testkit::rng(12345);
        let mut rnd = || rng.unit();
        for _ in 0..200 {
            let man = Manipulator::new(0.1 + 4.0 * rnd(), 0.1 + 4.0 * rnd(), 3.0 * rnd()).unwrap();
            let q = [
                (rnd() - 0.5) * 7.0,
                (rnd() - 0.5) * 7.0,
                (rnd() - 0.5) * 7.0,
            ];
            v.push((man, q));
        }
        v
    }

    #[test]
    fn closed_form_equals_dh_product() {
        for (man, q) in samples() {
            let a = forward(&man, q);
            let b = fk_dh(&man, q);
            for i in 0..3 {
                assert!((a[i] - b[i]).abs() < 1e-12, "{man:?} {q:?}: {a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn jacobian_equals_finite_differences() {
        let h = 1e-6;
        for (man, q) in samples() {
            let j = jacobian(&man, q);
            for col in 0..3 {
                let mut qp = q;
                let mut qm = q;
                qp[col] += h;
                qm[col] -= h;
                let fp = fk_dh(&man, qp);
                let fm = fk_dh(&man, qm);
                for row in 0..3 {
                    let fd = (fp[row] - fm[row]) / (2.0 * h);
                    assert!((fd - j[row][col]).abs() < 1e-7, "J[{row}][{col}]");
                }
            }
        }
    }

    #[test]
    fn determinant_matches_factorised_formula_with_sign() {
        for (man, q) in samples() {
            let j = jacobian(&man, q);
            let det = nalgebra::Matrix3::from_fn(|r, c| j[r][c]).determinant();
            let f = det_j(&man, q[1], q[2]);
            assert!((det - f).abs() < 1e-10 * (1.0 + det.abs()), "{det} vs {f}");
        }
    }

    #[test]
    fn gram_is_jt_j_and_theta1_free() {
        for (man, q) in samples() {
            let j = nalgebra::Matrix3::from_fn(|r, c| jacobian(&man, q)[r][c]);
            let g = j.transpose() * j;
            let ours = gram(&man, q[1], q[2]);
            let idx = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
            for (k, (r, c)) in idx.iter().enumerate() {
                assert!((g[(*r, *c)] - ours[k]).abs() < 1e-10);
            }
        }
    }
}
