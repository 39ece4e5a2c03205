//! Forward kinematics, the Jacobian and its determinant of any 3R robot
//! (docs/model.md §8).
//!
//! The end point in frame 2 is `(u, v, w)` with
//!
//! ```text
//! u = d3 + d4·c3,   v = d4·s3·cα3 − r3·sα3,   w = d4·s3·sα3 + r3·cα3
//! ```
//!
//! and, with `P = c2·u − s2·v`, `Q = s2·u + c2·v` (so `P² + Q² = u² + v²`),
//! in frame 1
//!
//! ```text
//! x1 = 1 + P,   y1 = cα2·Q − sα2·(w + r2),   z = sα2·Q + cα2·(w + r2),
//! ```
//!
//! turned by θ1 about axis 1: `x = c1·x1 − s1·y1`, `y = s1·x1 + c1·y1`. Both
//! `g = ρ² + z² = G0(θ3) + 2P`, `G0 = 1 + d3² + d4² + r3² + r2² + 2·d3·d4·c3 + 2·r2·w`,
//! and `z` are linear in `(c2, s2)` for a fixed θ3. In cylindrical
//! coordinates `det J = −ρ·∂(ρ, z)/∂(θ2, θ3) = −½·∂(g, z)/∂(θ2, θ3)`:
//!
//! ```text
//! det J = Q·(sα2·Q' + cα2·w') + ½·sα2·P·(G0' + 2P')
//! ```
//!
//! (primes: ∂/∂θ3 at fixed θ2). Since `P·P' + Q·Q' = u·u' + v·v'` does not
//! depend on θ2, this is of degree 1 in θ2 at a fixed θ3,
//!
//! ```text
//! det J = sα2·(u·u' + v·v') + (cα2·w'·v + ½·sα2·G0'·u)·c2 + (cα2·w'·u − ½·sα2·G0'·v)·s2,
//! ```
//!
//! and of degree 2 in θ3 at a fixed θ2. Radians everywhere.

use crate::kinematics::Joints;
use crate::robot::Robot;

/// The end point in frame 2 and its θ3-derivative: `([u, v, w], [u', v', w'])`.
pub fn frame2(r: &Robot, theta3: f64) -> ([f64; 3], [f64; 3]) {
    let (s3, c3) = theta3.sin_cos();
    frame2_sc(r, s3, c3)
}

/// [`frame2`] from `(sin θ3, cos θ3)`.
pub fn frame2_sc(r: &Robot, s3: f64, c3: f64) -> ([f64; 3], [f64; 3]) {
    let (sa, ca) = r.sc3;
    let u = r.d3 + r.d4 * c3;
    let v = r.d4 * s3 * ca - r.r3 * sa;
    let w = r.d4 * s3 * sa + r.r3 * ca;
    ([u, v, w], [-r.d4 * s3, r.d4 * c3 * ca, r.d4 * c3 * sa])
}

/// The θ1-free end point `(x1, y1, z)` at `(θ2, θ3)`.
pub fn planar(r: &Robot, theta2: f64, theta3: f64) -> [f64; 3] {
    let ([u, v, w], _) = frame2(r, theta3);
    let (s2, c2) = theta2.sin_cos();
    let (sa, ca) = r.sc2;
    let p = c2 * u - s2 * v;
    let q = s2 * u + c2 * v;
    [1.0 + p, ca * q - sa * (w + r.r2), sa * q + ca * (w + r.r2)]
}

/// The section point `(ρ, z)` of `(θ2, θ3)`.
pub fn section_point(r: &Robot, theta2: f64, theta3: f64) -> [f64; 2] {
    let [x1, y1, z] = planar(r, theta2, theta3);
    [(x1 * x1 + y1 * y1).sqrt(), z]
}

/// End point `(x, y, z)` for joint angles `q`.
pub fn forward(r: &Robot, q: Joints) -> [f64; 3] {
    let [x1, y1, z] = planar(r, q[1], q[2]);
    let (s1, c1) = q[0].sin_cos();
    [c1 * x1 - s1 * y1, s1 * x1 + c1 * y1, z]
}

/// The arm's polyline for drawing, in the base frame: `[O1, A, O2, O3, B, P]`
/// with `O1` the origin (on axis 1), `A = d2` along `x1`, `O2 = A + r2`
/// along axis 2 (the origin of frame 2), `O3 = O2 + d3` along `x3` (the
/// foot of the common normal on axis 3), `B = O3 + r3` along axis 3 and
/// `P` the end point. A point `p` of frame 2 is
/// `RotX(α2)·((1, 0, 0) + RotZ(θ2)·(p + (0, 0, r2)))` in frame 1; `B` is
/// `(d3, −sα3·r3, cα3·r3)` and `P` is `(u, v, w)` in frame 2.
pub fn arm_points(r: &Robot, q: Joints) -> [[f64; 3]; 6] {
    let (s1, c1) = q[0].sin_cos();
    let (s2, c2) = q[1].sin_cos();
    let (sa, ca) = r.sc2;
    let (sa3, ca3) = r.sc3;
    let ([u, v, w], _) = frame2(r, q[2]);
    let in_base = |[x, y, z]: [f64; 3]| {
        let (px, py, pz) = (1.0 + c2 * x - s2 * y, s2 * x + c2 * y, z + r.r2);
        let (x1, y1, z1) = (px, ca * py - sa * pz, sa * py + ca * pz);
        [c1 * x1 - s1 * y1, s1 * x1 + c1 * y1, z1]
    };
    [
        [0.0, 0.0, 0.0],
        [c1, s1, 0.0],
        in_base([0.0, 0.0, 0.0]),
        in_base([r.d3, 0.0, 0.0]),
        in_base([r.d3, -sa3 * r.r3, ca3 * r.r3]),
        in_base([u, v, w]),
    ]
}

/// Positional Jacobian `∂(x, y, z)/∂(θ1, θ2, θ3)`, row-major.
pub fn jacobian(r: &Robot, q: Joints) -> [[f64; 3]; 3] {
    let ([u, v, w], [du, dv, dw]) = frame2(r, q[2]);
    let (s1, c1) = q[0].sin_cos();
    let (s2, c2) = q[1].sin_cos();
    let (sa, ca) = r.sc2;
    let p = c2 * u - s2 * v;
    let qq = s2 * u + c2 * v;
    let dp3 = c2 * du - s2 * dv;
    let dq3 = s2 * du + c2 * dv;
    let x1 = 1.0 + p;
    let y1 = ca * qq - sa * (w + r.r2);
    // ∂/∂θ2: P → −Q, Q → P; ∂/∂θ3: P → P', Q → Q', w → w'
    let col1 = [-y1, x1, 0.0];
    let col2 = [-qq, ca * p, sa * p];
    let col3 = [dp3, ca * dq3 - sa * dw, sa * dq3 + ca * dw];
    let rot = |v: [f64; 3]| [c1 * v[0] - s1 * v[1], s1 * v[0] + c1 * v[1], v[2]];
    let (a, b, c) = (rot(col1), rot(col2), rot(col3));
    [[a[0], b[0], c[0]], [a[1], b[1], c[1]], [a[2], b[2], c[2]]]
}

/// `det J` at `(θ2, θ3)` (θ1-free), the closed form of the module doc.
pub fn det_j(r: &Robot, theta2: f64, theta3: f64) -> f64 {
    let (s2, c2) = theta2.sin_cos();
    DetColumn::new(r, theta3).at(s2, c2)
}

/// `det J` along one θ3 column of the torus: what depends on θ3 alone
/// (`u, v, u', v', w', G0'`) read once, then each θ2 costs a few products
/// (the torus grids of the curves and the aspects).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetColumn {
    u: f64,
    v: f64,
    du: f64,
    dv: f64,
    dw: f64,
    dg0: f64,
    sa: f64,
    ca: f64,
    /// `w + r2`
    wr: f64,
    /// Second θ3-derivatives `u'', v'', w'', G0''`.
    dd: [f64; 4],
    /// `det J` along the column, `[a0, a1, b1]` of `a0 + a1·c2 + b1·s2`.
    trig: [f64; 3],
    /// For a robot whose end reaches axis 2 ([`Robot::reaches_axis2`]):
    /// `B = det J / u` along the column (`[b0, b1, b2]` of `b0 + b1·c2 +
    /// b2·s2`) and the θ3-derivatives of those coefficients.
    factored: Option<([f64; 3], [f64; 3])>,
}

impl DetColumn {
    /// The column θ3 of robot `r`.
    pub fn new(r: &Robot, theta3: f64) -> DetColumn {
        let (s3, c3) = theta3.sin_cos();
        DetColumn::from_sc(r, s3, c3)
    }

    /// The column of `(sin θ3, cos θ3)`.
    pub fn from_sc(r: &Robot, s3: f64, c3: f64) -> DetColumn {
        let ([u, v, w], [du, dv, dw]) = frame2_sc(r, s3, c3);
        let (sa, ca) = r.sc2;
        let dg0 = -2.0 * r.d3 * r.d4 * s3 + 2.0 * r.r2 * dw;
        let (sa3, ca3) = r.sc3;
        let (v_dd, w_dd) = (-r.d4 * s3 * ca3, -r.d4 * s3 * sa3);
        DetColumn {
            u,
            v,
            du,
            dv,
            dw,
            dg0,
            sa,
            ca,
            wr: w + r.r2,
            dd: [
                -r.d4 * c3,
                v_dd,
                w_dd,
                -2.0 * r.d3 * r.d4 * c3 + 2.0 * r.r2 * w_dd,
            ],
            trig: [
                sa * (u * du + v * dv),
                ca * dw * v + 0.5 * sa * dg0 * u,
                ca * dw * u - 0.5 * sa * dg0 * v,
            ],
            // v = 0 there: each coefficient of `trig` is u times these
            factored: r.reaches_axis2().then(|| {
                let dd_g0 = -2.0 * r.d3 * r.d4 * c3 + 2.0 * r.r2 * w_dd;
                (
                    [sa * du, 0.5 * sa * dg0, ca * dw],
                    [-sa * r.d4 * c3, 0.5 * sa * dd_g0, ca * w_dd],
                )
            }),
        }
    }

    /// The function whose zeros are the singular curves drawn in the
    /// section: `det J`, or `B = det J / u` for a robot whose end reaches
    /// axis 2 (the lines `u = 0` left out: each maps to one section
    /// point). At `(sin θ2, cos θ2)`.
    pub fn curve_at(&self, s2: f64, c2: f64) -> f64 {
        match &self.factored {
            Some(([b0, b1, b2], _)) => b0 + b1 * c2 + b2 * s2,
            None => self.at(s2, c2),
        }
    }

    /// Which side of the singular set `(sin θ2, cos θ2)` is on: the sign of
    /// `det J` (±1), or for a robot whose end reaches axis 2 `sign B +
    /// 2·sign u` (±1, ±3); 0 on the set.
    pub fn side(&self, s2: f64, c2: f64) -> i8 {
        let sign = |x: f64| {
            if x > 0.0 {
                1
            } else if x < 0.0 {
                -1
            } else {
                0
            }
        };
        match &self.factored {
            Some(_) => {
                let (b, u) = (sign(self.curve_at(s2, c2)), sign(self.u));
                if b == 0 || u == 0 {
                    0
                } else {
                    b + 2 * u
                }
            }
            None => sign(self.at(s2, c2)),
        }
    }

    /// The gradient `(∂/∂θ2, ∂/∂θ3)` of [`DetColumn::curve_at`].
    pub fn curve_gradient(&self, s2: f64, c2: f64) -> [f64; 2] {
        match &self.factored {
            Some(([_, b1, b2], [e0, e1, e2])) => [-b1 * s2 + b2 * c2, e0 + e1 * c2 + e2 * s2],
            None => self.gradient(s2, c2),
        }
    }

    /// `G = JᵀJ` (θ1-free) as `[g11, g22, g33, g12, g13, g23]`, and
    /// `det J`, at the θ2 of `(sin θ2, cos θ2)`. The columns of `J` at
    /// θ1 = 0 are `(−y1, x1, 0)`, `(−Q, cα2·P, sα2·P)` and
    /// `(P', cα2·Q' − sα2·w', sα2·Q' + cα2·w')`, so `g22 = P² + Q²`,
    /// `g33 = P'² + Q'² + w'²` and `g23 = P·Q' − Q·P'`.
    pub fn gram_det(&self, s2: f64, c2: f64) -> ([f64; 6], f64) {
        let p = c2 * self.u - s2 * self.v;
        let q = s2 * self.u + c2 * self.v;
        let dp = c2 * self.du - s2 * self.dv;
        let dq = s2 * self.du + c2 * self.dv;
        let x1 = 1.0 + p;
        let y1 = self.ca * q - self.sa * self.wr;
        let c3y = self.ca * dq - self.sa * self.dw;
        let g = [
            x1 * x1 + y1 * y1,
            p * p + q * q,
            dp * dp + dq * dq + self.dw * self.dw,
            y1 * q + self.ca * x1 * p,
            -y1 * dp + x1 * c3y,
            p * dq - q * dp,
        ];
        (g, self.at(s2, c2))
    }

    /// The gradient `(∂/∂θ2, ∂/∂θ3)` of `det J` at `(sin θ2, cos θ2)`. Along
    /// θ2, `P → −Q`, `Q → P` (and the same for `P'`, `Q'`), which leaves
    /// `∂det/∂θ2 = cα2·P·w' − ½·sα2·Q·G0'`; along θ3 each factor is
    /// differentiated once more (`u'' = −d4·c3`, `v'' = −d4·s3·cα3`,
    /// `w'' = −d4·s3·sα3`, `G0'' = −2·d3·d4·c3 + 2·r2·w''`).
    pub fn gradient(&self, s2: f64, c2: f64) -> [f64; 2] {
        let p = c2 * self.u - s2 * self.v;
        let q = s2 * self.u + c2 * self.v;
        let dp = c2 * self.du - s2 * self.dv;
        let dq = s2 * self.du + c2 * self.dv;
        let [ddu, ddv, ddw, ddg0] = self.dd;
        let ddp = c2 * ddu - s2 * ddv;
        let ddq = s2 * ddu + c2 * ddv;
        let (sa, ca) = (self.sa, self.ca);
        [
            ca * p * self.dw - 0.5 * sa * q * self.dg0,
            dq * (sa * dq + ca * self.dw)
                + q * (sa * ddq + ca * ddw)
                + 0.5 * sa * dp * (self.dg0 + 2.0 * dp)
                + 0.5 * sa * p * (ddg0 + 2.0 * ddp),
        ]
    }

    /// The θ1-free end point's `(x1, y1)` at `(sin θ2, cos θ2)` (see
    /// [`planar`]).
    pub fn planar_xy(&self, s2: f64, c2: f64) -> (f64, f64) {
        let p = c2 * self.u - s2 * self.v;
        let q = s2 * self.u + c2 * self.v;
        (1.0 + p, self.ca * q - self.sa * self.wr)
    }

    /// `∂(ρ, z)/∂(θ2, θ3)` at the θ2 of `(sin θ2, cos θ2)`,
    /// `[[ρ2, ρ3], [z2, z3]]`: with the columns of [`DetColumn::gram_det`]
    /// and `(x, y) = (x1, y1)` at θ1 = 0, `ρ' = (x1·x' + y1·y')/ρ`.
    pub fn section_jacobian(&self, s2: f64, c2: f64) -> [[f64; 2]; 2] {
        let p = c2 * self.u - s2 * self.v;
        let q = s2 * self.u + c2 * self.v;
        let dp = c2 * self.du - s2 * self.dv;
        let dq = s2 * self.du + c2 * self.dv;
        let (sa, ca) = (self.sa, self.ca);
        let x1 = 1.0 + p;
        let y1 = ca * q - sa * self.wr;
        let rho = (x1 * x1 + y1 * y1).sqrt().max(1e-300);
        [
            [
                (-x1 * q + y1 * ca * p) / rho,
                (x1 * dp + y1 * (ca * dq - sa * self.dw)) / rho,
            ],
            [sa * p, sa * dq + ca * self.dw],
        ]
    }

    /// The zeros of `det J` along the column, `(θ2, |∂det/∂θ2|)` each: with
    /// `a1·c2 + b1·s2 = R·cos(θ2 − φ)`, `θ2 = φ ± acos(−a0/R)` where
    /// `|a0| < R`, and `|∂det/∂θ2| = R·sin(acos(−a0/R))` there (none when the
    /// column misses or touches `det J = 0`).
    pub fn theta2_zeros(&self) -> Vec<(f64, f64)> {
        let [a0, a1, b1] = self.trig;
        let rr = (a1 * a1 + b1 * b1).sqrt();
        // (NaN coefficients: no zeros either)
        if rr.partial_cmp(&a0.abs()) != Some(std::cmp::Ordering::Greater) {
            return Vec::new();
        }
        let c = -a0 / rr;
        let (phi, d) = (b1.atan2(a1), c.acos());
        let slope = rr * (1.0 - c * c).sqrt();
        vec![(phi + d, slope), (phi - d, slope)]
    }

    /// `det J` at the θ2 of `(sin θ2, cos θ2)`: `a0 + a1·c2 + b1·s2` (the
    /// module doc).
    pub fn at(&self, s2: f64, c2: f64) -> f64 {
        let [a0, a1, b1] = self.trig;
        a0 + a1 * c2 + b1 * s2
    }
}

/// The gradient `(∂/∂θ2, ∂/∂θ3)` of [`det_j`] (see [`DetColumn::gradient`]).
pub fn det_gradient(r: &Robot, theta2: f64, theta3: f64) -> [f64; 2] {
    let (s2, c2) = theta2.sin_cos();
    DetColumn::new(r, theta3).gradient(s2, c2)
}

/// [`DetColumn::curve_at`] and [`DetColumn::curve_gradient`] at
/// `(θ2, θ3)`: `det J` and its gradient, or `det J / u` and its gradient
/// for a robot whose end reaches axis 2.
pub fn curve_with_gradient(r: &Robot, theta2: f64, theta3: f64) -> (f64, [f64; 2]) {
    let (s2, c2) = theta2.sin_cos();
    let col = DetColumn::new(r, theta3);
    (col.curve_at(s2, c2), col.curve_gradient(s2, c2))
}

/// Which side of the singular set `(θ2, θ3)` is on ([`DetColumn::side`]):
/// the sign of `det J`, or for a robot whose end reaches axis 2 the pair of
/// signs of `B` and `u` (so that regions joined only at a crossing of a
/// line `u = 0` and a curve `B = 0` stay apart).
pub fn side(r: &Robot, theta2: f64, theta3: f64) -> i8 {
    let (s2, c2) = theta2.sin_cos();
    DetColumn::new(r, theta3).side(s2, c2)
}

/// `det J` and its gradient at `(θ2, θ3)`, from one column.
pub fn det_with_gradient(r: &Robot, theta2: f64, theta3: f64) -> (f64, [f64; 2]) {
    let (s2, c2) = theta2.sin_cos();
    let col = DetColumn::new(r, theta3);
    (col.at(s2, c2), col.gradient(s2, c2))
}

/// `∂(ρ, z)/∂(θ2, θ3)` at `(θ2, θ3)`: `[[ρ2, ρ3], [z2, z3]]`.
pub fn section_jacobian(r: &Robot, theta2: f64, theta3: f64) -> [[f64; 2]; 2] {
    let (s2, c2) = theta2.sin_cos();
    DetColumn::new(r, theta3).section_jacobian(s2, c2)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// `RotX(α)·TransX(d)·RotZ(θ)·TransZ(r)` as a 4×4 matrix.
    fn dh(alpha: f64, d: f64, theta: f64, r: f64) -> [[f64; 4]; 4] {
        let (sa, ca) = alpha.sin_cos();
        let (st, ct) = theta.sin_cos();
        [
            [ct, -st, 0.0, d],
            [ca * st, ca * ct, -sa, -r * sa],
            [sa * st, sa * ct, ca, r * ca],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }

    fn mul(a: [[f64; 4]; 4], b: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
        let mut c = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        c
    }

    /// Random robots over the validated domain (a fixed LCG: repeatable).
    pub(crate) fn robots(n: usize) -> Vec<Robot> {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| {
                let a2 = if next() < 0.5 { -1.0 } else { 1.0 } * (5.0 + 170.0 * next());
                let a3 = -180.0 + 360.0 * next();
                Robot::from_degrees(
                    a2,
                    a3,
                    0.2 + 3.0 * next(),
                    0.2 + 3.0 * next(),
                    2.0 * next(),
                    -1.0 + 2.0 * next(),
                )
                .unwrap()
            })
            .collect()
    }

    /// Where the end reaches axis 2, `det J = u·B` with `u = d3 + d4·c3`
    /// (the determinant of the DH Jacobian by the closed form, itself
    /// checked below), and `B`'s gradient is its finite differences.
    #[test]
    fn where_the_end_reaches_axis_2_det_j_is_u_times_the_curve_function() {
        for (k, r) in robots(20).into_iter().enumerate() {
            let a3 = if k % 2 == 0 { PI / 2.0 } else { -PI / 2.0 };
            let r = Robot::new(r.alpha2, a3, r.d3, r.d3 + r.d4, r.r2, 0.0).unwrap();
            assert!(r.reaches_axis2() && r.axis2_lines().len() == 2);
            for beta in r.axis2_lines() {
                assert!((r.d3 + r.d4 * beta.cos()).abs() < 1e-12, "{r:?}");
            }
            for i in 0..15 {
                let (t2, t3) = (0.43 * i as f64 - 3.0, -0.71 * i as f64 + 2.5);
                let col = DetColumn::new(&r, t3);
                let (s2, c2) = t2.sin_cos();
                let u = r.d3 + r.d4 * t3.cos();
                let scale = r.length_scale().powi(3);
                let b = col.curve_at(s2, c2);
                assert!((u * b - det_j(&r, t2, t3)).abs() < 1e-12 * scale, "{r:?}");
                let h = 1e-6;
                let f = |a: f64, c: f64| curve_with_gradient(&r, a, c).0;
                let fd = [
                    (f(t2 + h, t3) - f(t2 - h, t3)) / (2.0 * h),
                    (f(t2, t3 + h) - f(t2, t3 - h)) / (2.0 * h),
                ];
                let g = col.curve_gradient(s2, c2);
                for d in 0..2 {
                    assert!((g[d] - fd[d]).abs() < 1e-6 * scale, "{r:?} {g:?} {fd:?}");
                }
            }
        }
        // any other robot: the curve function is det J itself
        for r in robots(10) {
            assert!(!r.reaches_axis2());
            let col = DetColumn::new(&r, 0.7);
            assert_eq!(col.curve_at(0.3, 0.2), col.at(0.3, 0.2));
        }
    }

    #[test]
    fn the_closed_forms_are_the_product_of_the_dh_matrices() {
        for r in robots(50) {
            for k in 0..20 {
                let q = [0.3 * k as f64 - 2.0, 1.1 * k as f64, -0.7 * k as f64 + 0.4];
                let t = mul(
                    mul(dh(0.0, 0.0, q[0], 0.0), dh(r.alpha2, 1.0, q[1], r.r2)),
                    dh(r.alpha3, r.d3, q[2], r.r3),
                );
                let want: Vec<f64> = (0..3).map(|i| t[i][0] * r.d4 + t[i][3]).collect();
                let got = forward(&r, q);
                for i in 0..3 {
                    assert!(
                        (got[i] - want[i]).abs() < 1e-12 * r.length_scale(),
                        "{r:?} {q:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_jacobian_and_its_determinant_match_finite_differences() {
        let det3 = |m: [[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        for r in robots(30) {
            for k in 0..10 {
                let q = [0.5 * k as f64, 0.9 * k as f64 - 1.0, PI - 0.8 * k as f64];
                let j = jacobian(&r, q);
                let h = 1e-6;
                for c in 0..3 {
                    let (mut a, mut b) = (q, q);
                    a[c] += h;
                    b[c] -= h;
                    let (fa, fb) = (forward(&r, a), forward(&r, b));
                    for row in 0..3 {
                        let fd = (fa[row] - fb[row]) / (2.0 * h);
                        assert!((fd - j[row][c]).abs() < 1e-6 * r.length_scale(), "{r:?}");
                    }
                }
                let d = det3(j);
                let scale = r.length_scale().powi(3);
                assert!(
                    (d - det_j(&r, q[1], q[2])).abs() < 1e-10 * scale,
                    "{d} vs {}",
                    det_j(&r, q[1], q[2])
                );
                // the closed-form gradient of det J against central differences
                let g = det_gradient(&r, q[1], q[2]);
                let fd = [
                    (det_j(&r, q[1] + h, q[2]) - det_j(&r, q[1] - h, q[2])) / (2.0 * h),
                    (det_j(&r, q[1], q[2] + h) - det_j(&r, q[1], q[2] - h)) / (2.0 * h),
                ];
                for (a, b) in g.iter().zip(fd) {
                    assert!((a - b).abs() < 1e-7 * scale, "{r:?}: {g:?} vs {fd:?}");
                }
            }
        }
    }

    #[test]
    fn the_arm_points_are_the_origins_of_the_dh_frames() {
        for r in robots(20) {
            for k in 0..6 {
                let q = [
                    0.7 * k as f64 - 2.0,
                    1.1 * k as f64 - 3.0,
                    PI - 0.9 * k as f64,
                ];
                let t1 = dh(0.0, 0.0, q[0], 0.0);
                let t12 = mul(t1, dh(r.alpha2, 1.0, q[1], r.r2));
                let t123 = mul(t12, dh(r.alpha3, r.d3, q[2], r.r3));
                // A: after TransX(d2) of frame 2 (before its rotation and offset)
                let a = mul(t1, dh(r.alpha2, 1.0, 0.0, 0.0));
                let o3 = mul(t12, dh(r.alpha3, r.d3, 0.0, 0.0));
                let at = |t: [[f64; 4]; 4], p: [f64; 3]| {
                    [0, 1, 2].map(|i| t[i][0] * p[0] + t[i][1] * p[1] + t[i][2] * p[2] + t[i][3])
                };
                let want = [
                    [0.0; 3],
                    at(a, [0.0; 3]),
                    at(t12, [0.0; 3]),
                    at(o3, [0.0; 3]),
                    at(t123, [0.0; 3]),
                    at(t123, [r.d4, 0.0, 0.0]),
                ];
                let pts = arm_points(&r, q);
                for (p, w) in pts.iter().zip(want) {
                    for i in 0..3 {
                        assert!(
                            (p[i] - w[i]).abs() < 1e-12,
                            "{r:?} {q:?}: {pts:?} vs {want:?}"
                        );
                    }
                }
            }
        }
        // the family's: B = O3 (r3 = 0), and the family's links
        let m = crate::Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let pts = arm_points(&Robot::family(&m), [0.3, -1.2, 2.0]);
        assert_eq!(pts[3], pts[4]);
        let p = crate::kinematics::forward(&m, [0.3, -1.2, 2.0]);
        assert!((0..3).all(|i| (pts[5][i] - p[i]).abs() < 1e-12));
    }

    #[test]
    fn the_section_jacobian_matches_finite_differences_of_the_section_point() {
        for r in robots(30) {
            for k in 0..10 {
                let (t2, t3) = (0.9 * k as f64 - 4.0, PI - 0.7 * k as f64);
                let j = section_jacobian(&r, t2, t3);
                let h = 1e-6;
                let d2 = [section_point(&r, t2 + h, t3), section_point(&r, t2 - h, t3)];
                let d3 = [section_point(&r, t2, t3 + h), section_point(&r, t2, t3 - h)];
                for row in 0..2 {
                    let fd = [
                        (d2[0][row] - d2[1][row]) / (2.0 * h),
                        (d3[0][row] - d3[1][row]) / (2.0 * h),
                    ];
                    for c in 0..2 {
                        assert!(
                            (fd[c] - j[row][c]).abs() < 1e-6 * r.length_scale(),
                            "{r:?} at ({t2}, {t3}): {j:?}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn on_the_family_the_determinant_is_the_familys() {
        let m = crate::Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let r = Robot::family(&m);
        for k in 0..50 {
            let (t2, t3) = (0.13 * k as f64 - 3.0, 0.29 * k as f64 - 3.0);
            let f = crate::kinematics::det_j(&m, t2, t3);
            assert!((det_j(&r, t2, t3) - f).abs() < 1e-12 * 100.0, "{t2} {t3}");
            let fk = crate::kinematics::forward(&m, [0.2, t2, t3]);
            let g = forward(&r, [0.2, t2, t3]);
            assert!((0..3).all(|i| (fk[i] - g[i]).abs() < 1e-14 * 10.0));
        }
    }
}
