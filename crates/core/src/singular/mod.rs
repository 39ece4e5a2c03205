//! Singular curves in joint space and their images in the workspace section.
//!
//! The bracket factor of `det J` is linear in `(s3, c3)`:
//! `g = s3·(1 + d3·c2) − r2·c2·c3`, so for every θ2 it vanishes at exactly two
//! values of θ3, half a turn apart:
//!
//! ```text
//! S1: θ3 = f(θ2) = atan2(r2·c2, 1 + d3·c2)      S2: θ3 = f(θ2) + π
//! f'(θ2) = −r2·s2 / ((1 + d3·c2)² + r2²·c2²)
//! ```
//!
//! For `r2 > 0` both branches are smooth closed curves on the torus, graphs
//! over θ2, and never meet. When `d3 <= d4` the first factor `m = d3 + d4·c3`
//! adds the two lines `θ3 = ±β`, `β = acos(−d3/d4)` (one line `θ3 = π` when
//! `d3 = d4`); they map to single points of the section, on `z = 0`.
//!
//! **Naming.** Branch `b = 0` (`θ3 = f`, the extended arm) maps onto the outer
//! curve WS2, which reaches `ρmax` at θ2 = 0; branch `b = 1` (`θ3 = f + π`,
//! the folded arm) is S1 and maps onto the inner curve WS1 (docs/model.md §3).
//!
//! The images are `γ_b(θ2) = (ρ, z)(θ2, f_b(θ2))`.
//! Their velocity is `γ' = D·(1, f')` with `D = ∂(ρ, z)/∂(θ2, θ3)`; it vanishes
//! exactly at the cusps.

pub mod aspects;
pub mod distance;
pub mod features;
pub mod regions;

use crate::params::Manipulator;
use serde::Serialize;
use std::f64::consts::PI;

/// A bracket branch of the singular set (docs/model.md §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum Branch {
    /// `θ3 = f(θ2)`, the extended arm; its image is the outer curve WS2,
    /// which reaches ρmax at θ2 = 0.
    S2,
    /// `θ3 = f(θ2) + π`, the folded arm; its image is the inner curve WS1.
    S1,
}

impl Branch {
    /// Both branches, S2 first (the order of [`Branch::index`]).
    pub const ALL: [Branch; 2] = [Branch::S2, Branch::S1];

    /// `0` for S2, `1` for S1: the slot in per-branch arrays.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The offset added to `f(θ2)`: 0 or π.
    pub fn offset(self) -> f64 {
        match self {
            Branch::S2 => 0.0,
            Branch::S1 => PI,
        }
    }

    /// `"S2"` or `"S1"`.
    pub fn label(self) -> &'static str {
        match self {
            Branch::S2 => "S2",
            Branch::S1 => "S1",
        }
    }

    /// The name of its image in the section: `"WS2"` or `"WS1"`.
    pub fn image_label(self) -> &'static str {
        match self {
            Branch::S2 => "WS2",
            Branch::S1 => "WS1",
        }
    }
}

/// `r2 = 0` is non-generic (S1 and S2 meet), and the parametrisation above
/// needs `r2 > 0`: the geometric engine evaluates it as the limit `r2 → 0⁺`
/// at `r2 = min(R2_FLOOR·L, 0.01·|d3 − 1|)` (`L = 1 + d3 + d4`, at least
/// `1e-4·R2_FLOOR·L`). The first bound keeps the features of size ~r2 far
/// above rounding; the second keeps the classification surfaces in place:
/// their `r2`-dependence is through `B = sqrt((d3 − 1)² + r2²)`, which moves
/// by less than the margin [`crate::classify::NEAR_SURFACE`] when
/// `r2 <= 0.01·|d3 − 1|`.
pub const R2_FLOOR: f64 = 1.0e-4;

/// The manipulator as seen by the geometric engine (see [`R2_FLOOR`]).
#[inline]
pub fn engine_manipulator(man: &Manipulator) -> Manipulator {
    let l = 1.0 + man.d3 + man.d4;
    let floor = (R2_FLOOR * l)
        .min(0.01 * (man.d3 - 1.0).abs())
        .max(1e-4 * R2_FLOOR * l);
    Manipulator {
        r2: man.r2.max(floor),
        ..*man
    }
}

/// θ3 on branch `b` at θ2 (not wrapped).
pub fn theta3_on(man: &Manipulator, b: Branch, theta2: f64) -> f64 {
    let c2 = theta2.cos();
    (man.r2 * c2).atan2(1.0 + man.d3 * c2) + b.offset()
}

/// `f'(θ2)`, the same for both branches.
pub fn dtheta3(man: &Manipulator, theta2: f64) -> f64 {
    let (s2, c2) = theta2.sin_cos();
    let u = 1.0 + man.d3 * c2;
    let v = man.r2 * c2;
    -man.r2 * s2 / (u * u + v * v)
}

/// Image point `(ρ, z)` of branch `b` at θ2.
pub fn image(man: &Manipulator, b: Branch, theta2: f64) -> [f64; 2] {
    // (the branch's cos/sin θ3 come from a square root: no atan2 and one
    // sin_cos fewer than forward kinematics at `theta3_on`)
    branch_point(man, b, theta2).point
}

/// Image velocity `(dρ/dθ2, dz/dθ2)` along branch `b` at θ2.
pub fn image_velocity(man: &Manipulator, b: Branch, theta2: f64) -> [f64; 2] {
    let t3 = theta3_on(man, b, theta2);
    let (s2, c2) = theta2.sin_cos();
    let (s3, c3) = t3.sin_cos();
    let d4 = man.d4;
    let m = man.d3 + d4 * c3;
    let xx = 1.0 + c2 * m;
    let yy = man.r2 + d4 * s3;
    let fp = dtheta3(man, theta2);
    // R = ρ²/2
    let r_t2 = -xx * s2 * m;
    let r_t3 = -xx * c2 * d4 * s3 + yy * d4 * c3;
    let z_t2 = -c2 * m;
    let z_t3 = s2 * d4 * s3;
    let rho = xx.hypot(yy).max(1e-300);
    [(r_t2 + r_t3 * fp) / rho, z_t2 + z_t3 * fp]
}

/// A point of branch `b` at θ2 with everything the engine needs there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BranchPoint {
    /// `cos θ3`, `sin θ3`.
    pub cs3: [f64; 2],
    /// Image point `(ρ, z)`.
    pub point: [f64; 2],
    /// Image velocity `(dρ/dθ2, dz/dθ2)`.
    pub velocity: [f64; 2],
    /// `(u, v) = (1 + d3·c2, r2·c2)`: θ3 on the branch is
    /// `atan2(v, u) + offset` ([`theta3_on`] without a second cosine).
    pub uv: [f64; 2],
}

/// [`BranchPoint`] of branch `b` at θ2, without evaluating θ3: on the
/// branch `(cos θ3, sin θ3) = ±(1 + d3·c2, r2·c2) / |(1 + d3·c2, r2·c2)|`
/// (+ on S2, − on S1), so one `sin_cos` and two square roots serve the
/// point and the velocity — the inner loop of the sampling, of the
/// quadrature and of [`crate::singular::regions::Piece::t_at`]. (`ρ = √(x² + y²)`
/// directly: lengths are at most 100, far from overflow, and libm's
/// `hypot` cost a quarter of the whole analysis.)
pub fn branch_point(man: &Manipulator, b: Branch, theta2: f64) -> BranchPoint {
    let (s2, c2) = theta2.sin_cos();
    let u = 1.0 + man.d3 * c2;
    let v = man.r2 * c2;
    let n2 = u * u + v * v;
    let sign = match b {
        Branch::S2 => 1.0,
        Branch::S1 => -1.0,
    };
    let (c3, s3) = if n2 > 0.0 {
        let n = n2.sqrt();
        (sign * u / n, sign * v / n)
    } else {
        // atan2(0, 0) = 0: θ3 = offset
        (sign, 0.0)
    };
    let fp = if n2 > 0.0 { -man.r2 * s2 / n2 } else { 0.0 };
    let d4 = man.d4;
    let m = man.d3 + d4 * c3;
    let xx = Manipulator::D2 + c2 * m;
    let yy = man.r2 + d4 * s3;
    let z = -s2 * m;
    let rho = (xx * xx + yy * yy).sqrt();
    let r_t2 = -xx * s2 * m;
    let r_t3 = -xx * c2 * d4 * s3 + yy * d4 * c3;
    let z_t2 = -c2 * m;
    let z_t3 = s2 * d4 * s3;
    BranchPoint {
        cs3: [c3, s3],
        point: [rho, z],
        velocity: [(r_t2 + r_t3 * fp) / rho.max(1e-300), z_t2 + z_t3 * fp],
        uv: [u, v],
    }
}

/// Image point `(ρ, z)` and velocity `(dρ/dθ2, dz/dθ2)` of branch `b` at
/// θ2 together (see [`branch_point`]).
pub fn image_and_velocity(man: &Manipulator, b: Branch, theta2: f64) -> ([f64; 2], [f64; 2]) {
    let p = branch_point(man, b, theta2);
    (p.point, p.velocity)
}

/// θ2 values where branches S1 ∪ S2 cross the line `θ3 = β`, with the branch.
///
/// From `tan β = r2·c2/(1 + d3·c2)`: `c2 = sin β/(r2·cos β − d3·sin β)`; at
/// that θ2 one of the two branches (half a turn apart) passes through β —
/// the nearer one (where the branch turns fast, small r2, θ3 is only known
/// to ε·|f'| there, so the branch is chosen rather than tested).
pub fn crossings_with_line(man: &Manipulator, beta: f64) -> Vec<(Branch, f64)> {
    let (sb, cb) = beta.sin_cos();
    let den = man.r2 * cb - man.d3 * sb;
    let mut out = Vec::new();
    if den == 0.0 {
        return out;
    }
    let c2 = sb / den;
    if c2.abs() > 1.0 {
        return out;
    }
    let a = c2.acos();
    for t2 in [a, -a] {
        if out
            .iter()
            .any(|&(_, o): &(Branch, f64)| (o - t2).abs() < 1e-15)
        {
            continue;
        }
        let d = |b: Branch| crate::math::angle::angle_dist(theta3_on(man, b, t2), beta);
        let b = if d(Branch::S2) <= d(Branch::S1) {
            Branch::S2
        } else {
            Branch::S1
        };
        if d(b) < 1e-6 {
            out.push((b, t2));
        }
    }
    out
}

/// A sampled branch: parameter values and their image points, θ2 increasing
/// over `[−π, π]` (first and last points coincide: closed curve).
#[derive(Debug, Clone)]
pub struct SampledBranch {
    /// Branch index (0 = S2 outer, 1 = S1 inner).
    pub branch: Branch,
    /// θ2 samples, increasing from −π to π.
    pub theta2: Vec<f64>,
    /// Image points `(ρ, z)`.
    pub points: Vec<[f64; 2]>,
}

/// Joint-space polylines of a branch, θ3 wrapped to `[−π, π)`, split where
/// the wrap jumps; each piece is extended just past the seam so that drawing
/// clipped to the torus square shows no gap.
pub fn joint_polylines(man: &Manipulator, b: Branch, n: usize) -> Vec<Vec<[f64; 2]>> {
    let n = n.max(4);
    let mut out = Vec::new();
    let mut cur: Vec<[f64; 2]> = Vec::new();
    for i in 0..=n {
        let t2 = -PI + 2.0 * PI * i as f64 / n as f64;
        let t3 = crate::math::angle::wrap(theta3_on(man, b, t2));
        if let Some(&[p2, p3]) = cur.last() {
            if (t3 - p3).abs() > PI {
                let shift = if t3 > p3 { -2.0 * PI } else { 2.0 * PI };
                cur.push([t2, t3 + shift]);
                out.push(std::mem::take(&mut cur));
                cur.push([p2, p3 - shift]);
            }
        }
        cur.push([t2, t3]);
    }
    if cur.len() > 1 {
        out.push(cur);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{bracket, det_j};

    #[test]
    fn branches_zero_the_bracket() {
        for (d3, d4, r2) in [(2.0, 1.5, 1.0), (0.5, 2.0, 0.3), (3.0, 4.0, 2.5)] {
            let man = Manipulator::new(d3, d4, r2).unwrap();
            for i in 0..100 {
                let t2 = -3.1 + 0.062 * i as f64;
                for b in crate::singular::Branch::ALL {
                    let t3 = theta3_on(&man, b, t2);
                    assert!(bracket(&man, t2, t3).abs() < 1e-12);
                    assert!(det_j(&man, t2, t3).abs() < 1e-10);
                }
            }
        }
    }

    #[test]
    fn the_trig_free_image_matches_the_one_through_theta3() {
        for (d3, d4, r2) in [
            (2.0, 1.5, 1.0),
            (0.5, 2.0, 0.3),
            (3.0, 0.7, 0.0),
            (0.2, 4.0, 1e-4),
        ] {
            let man = Manipulator::new(d3, d4, r2).unwrap();
            for i in 0..400 {
                let t2 = -7.0 + 0.035 * i as f64;
                for b in Branch::ALL {
                    let (p, v) = image_and_velocity(&man, b, t2);
                    // forward kinematics at θ3 = theta3_on (atan2)
                    let fk = crate::kinematics::planar(&man, t2, theta3_on(&man, b, t2));
                    let p0 = [fk.rho(), fk.z];
                    let v0 = image_velocity(&man, b, t2);
                    assert!((image(&man, b, t2)[0] - p0[0]).abs() < 1e-12);
                    assert!((image(&man, b, t2)[1] - p0[1]).abs() < 1e-12);
                    for k in 0..2 {
                        assert!((p[k] - p0[k]).abs() < 1e-12, "{man:?} {b:?} {t2}");
                        assert!((v[k] - v0[k]).abs() < 1e-10 * (1.0 + v0[k].abs()));
                    }
                }
            }
        }
    }

    #[test]
    fn derivative_and_velocity_match_finite_differences() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let h = 1e-6;
        for i in 0..40 {
            let t2 = -3.0 + 0.15 * i as f64;
            let fd = (theta3_on(&man, crate::singular::Branch::S2, t2 + h)
                - theta3_on(&man, crate::singular::Branch::S2, t2 - h))
                / (2.0 * h);
            assert!((fd - dtheta3(&man, t2)).abs() < 1e-7);
            for b in crate::singular::Branch::ALL {
                let v = image_velocity(&man, b, t2);
                let p1 = image(&man, b, t2 + h);
                let p0 = image(&man, b, t2 - h);
                assert!((v[0] - (p1[0] - p0[0]) / (2.0 * h)).abs() < 1e-6);
                assert!((v[1] - (p1[1] - p0[1]) / (2.0 * h)).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn branch_zero_is_the_outer_curve() {
        let mut rng = ortho3r_testkit::rng(3);
        let mut rnd = || rng.unit();
        for _ in 0..200 {
            let man =
                Manipulator::new(0.05 + 5.0 * rnd(), 0.05 + 5.0 * rnd(), 4.0 * rnd()).unwrap();
            let rm = man.rho_max();
            assert!((image(&man, crate::singular::Branch::S2, 0.0)[0] - rm).abs() < 1e-9 * rm);
            let inner = (0..720)
                .map(|k| {
                    image(
                        &man,
                        crate::singular::Branch::S1,
                        -PI + k as f64 * PI / 360.0,
                    )[0]
                })
                .fold(0.0f64, f64::max);
            assert!(inner < rm, "{man:?}");
        }
    }

    #[test]
    fn line_crossings_are_on_both_curves() {
        let man = Manipulator::new(1.0, 2.0, 0.5).unwrap();
        for beta in crate::kinematics::axis2_lines(&man) {
            for (b, t2) in crossings_with_line(&man, beta) {
                assert!(crate::math::angle::angle_dist(theta3_on(&man, b, t2), beta) < 1e-9);
                assert!(crate::kinematics::axis2_factor(&man, beta).abs() < 1e-12);
            }
        }
    }
}
