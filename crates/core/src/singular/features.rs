//! The singular branches sampled adaptively, and the scalar functions along
//! them whose zeros are the features of the workspace section.
//!
//! Along branch `b` (θ3 = f_b(θ2), see [`crate::singular`]) the image point
//! `γ(θ2) = (ρ, z)` is a point where `F(θ3) = 0` (the inverse-kinematic
//! equation of [`crate::kinematics::ik`]) has the **double root** `θ0 = f_b(θ2)`. Writing
//! `F(θ0 + u)` as the quartic `q(t)`, `t = tan(u/2)` (so `q0 = q1 = 0`), the
//! other roots are those of `Q(t) = q4·t² + q3·t + q2`, and:
//!
//! * a **cusp** is a triple root: `q2 = 2·(a0 − 3·a2) = 2·F''(θ0) = 0`;
//! * a **node** (the curve passes a second time) is a second double root:
//!   the discriminant `Δ = q3² − 4·q4·q2` of `Q` vanishes.
//!
//! Both are smooth functions of θ2 (through the trigonometric coefficients
//! of `F` at `γ(θ2)` and θ0), so cusps and nodes are found as their zeros
//! (`roots`: sign changes and refined extrema of a sampling that
//! resolves the branch), polished to machine precision — not as events that
//! a polyline happens to show. Each node is met once per pass: the zeros of
//! `Δ` over both branches come in pairs with a common image point.
//!
//! The image is symmetric in z (`f_b` depends on `cos θ2` only and
//! `z(−θ2) = −z(θ2)`), and `F''`, `Δ`, `dz/dθ2` are even in θ2, so every
//! function is sampled on `θ2 ∈ [0, π]` only; a zero at `t` has its mirror
//! at `−t` (zeros at 0 or π would be double, a non-generic event).

use crate::kinematics::ik::trig_coefficients;
use crate::params::Manipulator;
use crate::singular::{branch_point, Branch, BranchPoint};
use std::f64::consts::PI;

/// Largest joint-space step between samples (radians, `|Δθ2| + |Δθ3|`).
const MAX_JOINT_STEP: f64 = 0.05;
/// Largest image chord between samples, relative to ρmax.
const MAX_IMAGE_CHORD: f64 = 0.01;
/// Largest turn of the joint-space polyline between consecutive chords.
const MAX_TURN: f64 = 0.2;
/// Cap on the samples of one half branch.
const MAX_SAMPLES: usize = 8192;

/// The rotated coefficients of `F(θ0 + u)` at the image of `(b, θ2)`:
/// `(a0, a1, b1, a2, b2)` with `F = a0 + a1·cos u + b1·sin u + a2·cos 2u +
/// b2·sin 2u`.
fn rotated(man: &Manipulator, b: Branch, theta2: f64) -> [f64; 5] {
    let p = crate::singular::branch_point(man, b, theta2);
    rotated_at(man, p.point, p.cs3)
}

/// [`rotated`] from the image point and `(cos θ0, sin θ0)` already known.
fn rotated_at(man: &Manipulator, point: [f64; 2], cs0: [f64; 2]) -> [f64; 5] {
    let [rho, z] = point;
    let c = trig_coefficients(man, rho, z);
    let [c1, s1] = cs0;
    let (s2, c2) = (2.0 * s1 * c1, c1 * c1 - s1 * s1);
    [
        c[0],
        c[1] * c1 + c[2] * s1,
        c[2] * c1 - c[1] * s1,
        c[3] * c2 + c[4] * s2,
        c[4] * c2 - c[3] * s2,
    ]
}

/// `F''(θ0)` at the image of `(b, θ2)`: zero exactly at the cusps.
pub fn cusp_function(man: &Manipulator, b: Branch, theta2: f64) -> f64 {
    cusp_of(&rotated(man, b, theta2))
}

fn cusp_of(r: &[f64; 5]) -> f64 {
    let [a0, _, _, a2, _] = *r;
    // F''(θ0) = −a1 − 4·a2 = a0 − 3·a2 since F(θ0) = a0 + a1 + a2 = 0
    a0 - 3.0 * a2
}

/// The discriminant `Δ = q3² − 4·q4·q2` of the quadratic left when the
/// double root θ0 is divided out: zero exactly where the curve passes a
/// second time (a node, or a tangency of two arcs).
pub fn node_function(man: &Manipulator, b: Branch, theta2: f64) -> f64 {
    node_of(&rotated(man, b, theta2))
}

fn node_of(r: &[f64; 5]) -> f64 {
    let [a0, a1, b1, a2, b2] = *r;
    let q4 = a0 - a1 + a2;
    let q3 = 2.0 * b1 - 4.0 * b2;
    let q2 = 2.0 * a0 - 6.0 * a2;
    q3 * q3 - 4.0 * q4 * q2
}

/// `dz/dθ2` along branch `b`: zero at the horizontal tangents and cusps.
pub fn dz_function(man: &Manipulator, b: Branch, theta2: f64) -> f64 {
    branch_point(man, b, theta2).velocity[1]
}

/// Increasing θ2 samples of branch `b` over `[0, π]` (both ends included),
/// refined by bisection until every step is short in joint space
/// (`MAX_JOINT_STEP`), short in the image (`MAX_IMAGE_CHORD·ρmax`) and
/// turns little in joint space (`MAX_TURN`, down to steps of 1e-9): where the
/// branch turns fast (small r2, near `c2 = −1/d3`, where θ3 sweeps about π
/// over a θ2 interval of width ~r2) the samples follow it.
pub fn half_samples(man: &Manipulator, b: Branch) -> Vec<f64> {
    half_branch(man, b).t
}

/// A half branch sampled, with its image points and the values of the three
/// feature functions at every sample.
#[derive(Debug, Clone)]
pub struct HalfBranch {
    /// The branch.
    pub branch: Branch,
    /// θ2 samples over `[0, π]`, increasing.
    pub t: Vec<f64>,
    /// Image points `(ρ, z)`.
    pub points: Vec<[f64; 2]>,
    /// [`cusp_function`] at the samples.
    pub cusp: Vec<f64>,
    /// [`node_function`] at the samples.
    pub node: Vec<f64>,
    /// [`dz_function`] at the samples.
    pub dz: Vec<f64>,
}

/// One of the three feature functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feature {
    /// `F''(θ0)`: cusps.
    Cusp,
    /// `Δ`: nodes.
    Node,
    /// `dz/dθ2`: horizontal tangents and cusps.
    Dz,
}

/// Samples branch `b` (see [`half_samples`]) and evaluates the features.
pub fn half_branch(man: &Manipulator, b: Branch) -> HalfBranch {
    half_branch_with(man, b, MAX_IMAGE_CHORD)
}

/// [`half_branch`] with image chords up to `chord·ρmax` (the joint-step
/// and turn limits, which bracket the cusps and nodes, unchanged).
pub fn half_branch_with(man: &Manipulator, b: Branch, chord: f64) -> HalfBranch {
    let rm = man.rho_max();
    let n0 = 64;
    // (θ2, joint point, branch point); new samples are computed once
    let eval = |x: f64| {
        let p = branch_point(man, b, x);
        ([x, p.uv[1].atan2(p.uv[0]) + b.offset()], p)
    };
    let mut samples: Vec<(f64, [f64; 2], BranchPoint)> = (0..=n0)
        .map(|i| {
            let x = PI * i as f64 / n0 as f64;
            let (j, p) = eval(x);
            (x, j, p)
        })
        .collect();
    // the angle between a and c exceeds MAX_TURN (without an atan2)
    let tan_max_turn = MAX_TURN.tan();
    let turns = |a: [f64; 2], c: [f64; 2]| {
        let cross = a[0] * c[1] - a[1] * c[0];
        let dot = a[0] * c[0] + a[1] * c[1];
        dot <= 0.0 || cross.abs() > tan_max_turn * dot
    };
    let chord_max2 = (chord * rm).powi(2);
    for _pass in 0..40 {
        let n = samples.len();
        let mut next = Vec::with_capacity(n * 2);
        let mut added = 0;
        for i in 0..n - 1 {
            let (t0, j0, p0) = samples[i];
            let (t1, j1, p1) = samples[i + 1];
            next.push(samples[i]);
            let dj = [j1[0] - j0[0], j1[1] - j0[1]];
            let step = dj[0].abs() + dj[1].abs();
            let (p0, p1) = (p0.point, p1.point);
            let chord2 = (p1[0] - p0[0]).powi(2) + (p1[1] - p0[1]).powi(2);
            let mut split = step > MAX_JOINT_STEP || chord2 > chord_max2;
            if !split && step > 1e-9 {
                // turning of the joint polyline at either end of the step
                if i > 0 {
                    let jp = samples[i - 1].1;
                    split |= turns([j0[0] - jp[0], j0[1] - jp[1]], dj);
                }
                if i + 2 < n {
                    let jn = samples[i + 2].1;
                    split |= turns(dj, [jn[0] - j1[0], jn[1] - j1[1]]);
                }
            }
            if split && n + added < MAX_SAMPLES {
                let tm = 0.5 * (t0 + t1);
                let (j, p) = eval(tm);
                next.push((tm, j, p));
                added += 1;
            }
        }
        next.push(samples[n - 1]);
        samples = next;
        if added == 0 {
            break;
        }
    }
    let mut h = HalfBranch {
        branch: b,
        t: Vec::with_capacity(samples.len()),
        points: Vec::with_capacity(samples.len()),
        cusp: Vec::with_capacity(samples.len()),
        node: Vec::with_capacity(samples.len()),
        dz: Vec::with_capacity(samples.len()),
    };
    for (t, _, p) in samples {
        let r = rotated_at(man, p.point, p.cs3);
        h.t.push(t);
        h.points.push(p.point);
        h.cusp.push(cusp_of(&r));
        h.node.push(node_of(&r));
        h.dz.push(p.velocity[1]);
    }
    h
}

/// A feature function `g(man, branch, θ2)` whose zeros are sought.
type FeatureFn = fn(&Manipulator, Branch, f64) -> f64;

impl HalfBranch {
    /// Zeros in `(0, π)` of a feature function along the branch.
    pub fn zeros(&self, man: &Manipulator, f: Feature) -> Vec<f64> {
        let (v, g): (&[f64], FeatureFn) = match f {
            Feature::Cusp => (&self.cusp, cusp_function),
            Feature::Node => (&self.node, node_function),
            Feature::Dz => (&self.dz, dz_function),
        };
        let b = self.branch;
        crate::math::roots::sampled_roots(|x| g(man, b, x), &self.t, v)
            .into_iter()
            .filter(|&x| x > 1e-12 && x < PI - 1e-12)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::ik::eval_trig;
    use crate::singular::{image, theta3_on};

    #[test]
    fn the_branch_point_is_a_double_root_and_the_functions_match_derivatives() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        for i in 1..40 {
            let t2 = i as f64 * PI / 40.0;
            for b in crate::singular::Branch::ALL {
                let [rho, z] = image(&man, b, t2);
                let c = trig_coefficients(&man, rho, z);
                let t0 = theta3_on(&man, b, t2);
                let scale = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let (f, df) = eval_trig(&c, t0);
                assert!(f.abs() < 1e-12 * scale && df.abs() < 1e-12 * scale);
                // F'' by central differences of F'
                let h = 1e-5;
                let fd = (eval_trig(&c, t0 + h).1 - eval_trig(&c, t0 - h).1) / (2.0 * h);
                assert!((fd - cusp_function(&man, b, t2)).abs() < 1e-6 * scale);
            }
        }
    }

    #[test]
    fn at_a_zero_of_the_node_function_f_has_a_second_double_root() {
        // WT7 (2.491, 4.781, 1) has 4 nodes; at each zero of Δ the double
        // root of Q, θ0 + 2·atan(−q3/(2·q4)), is a second root of F and F'
        let man = Manipulator::new(2.491, 4.781, 1.0).unwrap();
        let mut zeros = 0;
        for b in crate::singular::Branch::ALL {
            for t2 in half_branch(&man, b).zeros(&man, Feature::Node) {
                zeros += 1;
                let [a0, a1, b1, a2, b2] = rotated(&man, b, t2);
                let (q4, q3) = (a0 - a1 + a2, 2.0 * b1 - 4.0 * b2);
                let second = theta3_on(&man, b, t2) + 2.0 * (-q3 / (2.0 * q4)).atan();
                let [rho, z] = image(&man, b, t2);
                let c = trig_coefficients(&man, rho, z);
                let scale = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let (f, df) = eval_trig(&c, second);
                assert!(
                    f.abs() < 1e-10 * scale && df.abs() < 1e-6 * scale,
                    "{f} {df}"
                );
                assert!(crate::math::angle::angle_dist(second, theta3_on(&man, b, t2)) > 1e-3);
            }
        }
        // 4 nodes: the two images Q± of the m = 0 lines (by convention) and
        // one mirror pair of crossings, met by two passes each, half of the
        // passes in (0, π)
        assert_eq!(zeros, 2);
        let g = crate::topology::geometry(&man);
        assert_eq!(g.nodes, 4);
    }

    #[test]
    fn samples_follow_a_fast_turn() {
        // r2 = 1e-4, d3 = 2: θ3 sweeps ~π near c2 = −1/2 within ~1e-4 rad
        let man = Manipulator::new(2.0, 1.5, 1e-4).unwrap();
        let t = half_samples(&man, crate::singular::Branch::S2);
        for w in t.windows(2) {
            let d3 = (theta3_on(&man, crate::singular::Branch::S2, w[1])
                - theta3_on(&man, crate::singular::Branch::S2, w[0]))
            .abs();
            assert!((w[1] - w[0]).abs() + d3 <= MAX_JOINT_STEP + 1e-12, "{w:?}");
        }
        assert!(t.len() < MAX_SAMPLES);
    }
}
