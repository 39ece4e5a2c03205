//! Posture changes inside the joint box: can two inverse solutions of one
//! point be joined by a joint path that stays inside the stops and meets no
//! singularity?
//!
//! `det J` does not depend on θ1, so such a path exists exactly when the
//! two postures' `(θ2, θ3)` lie in one connected piece of the `(θ2, θ3)` box
//! cut by `det J = 0` (an **aspect within the limits**), and their θ1 can
//! both be inside the θ1 stops for one azimuth of the point (turning the
//! point about axis 1 adds the same angle to both; along the way θ1 moves
//! linearly between them, inside its interval).
//!
//! **Method (sampled).** The `(θ2, θ3)` box is cut into `n × n` cells, each
//! labelled by its connected sign region of `det J` (neighbours across a
//! joint's ±180° seam only when that joint is unlimited). The half-section
//! is sampled on a grid of points; at each, every inverse solution inside
//! the box and off the singular set is labelled by its cell, and two of one
//! label (with compatible θ1) are a posture change within the limits. With
//! no limits, the robot's own cuspidality is the answer (the tests check
//! the sampling finds it too).

use super::Limits;
use crate::general::ik::solve;
use crate::general::kinematics::{det_j, side};
use crate::kinematics::Joints;
use crate::math::angle::wrap;
use crate::robot::Robot;
use serde::Serialize;
use std::f64::consts::PI;

/// Cells per side of the `(θ2, θ3)` box.
pub const BOX_GRID: usize = 400;
/// Section points per side (ρ; z has twice as many).
pub const SECTION_SAMPLES: usize = 120;

/// Two postures of one point joined inside the box without a singularity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PostureChange {
    /// The point `(x, y, z)` (its azimuth chosen for the θ1 stops).
    pub point: [f64; 3],
    /// The two postures (radians, as the stops read them).
    pub postures: [Joints; 2],
}

/// The `(θ2, θ3)` box's aspects on a cell grid.
#[derive(Debug, Clone)]
pub struct BoxAspects {
    n: usize,
    /// `(low, width, wraps)` of θ2 and θ3.
    axes: [(f64, f64, bool); 2],
    sign: Vec<i8>,
    labels: Vec<usize>,
    /// Number of aspects within the limits.
    pub count: usize,
}

impl BoxAspects {
    /// The aspects of `r` in the box of `limits` on `n × n` cells.
    pub fn new(r: &Robot, limits: &Limits, n: usize) -> BoxAspects {
        let n = n.max(8);
        let axis = |k: usize| match limits.joints[k] {
            Some(g) => (g.min, g.width(), false),
            None => (-PI, 2.0 * PI, true),
        };
        let axes = [axis(1), axis(2)];
        let at = |a: (f64, f64, bool), i: usize| a.0 + a.1 * (i as f64 + 0.5) / n as f64;
        // the side of the singular set (det J's sign, or where the end
        // reaches axis 2 the signs of both factors: a sign grid would join
        // opposite quadrants through a crossing of a line and a curve)
        let sign: Vec<i8> = (0..n * n)
            .map(|k| side(r, at(axes[0], k % n), at(axes[1], k / n)))
            .collect();
        let mut uf = crate::math::unionfind::UnionFind::new(n * n);
        for j in 0..n {
            for i in 0..n {
                let k = j * n + i;
                let right = (i + 1 < n || axes[0].2).then(|| j * n + (i + 1) % n);
                let up = (j + 1 < n || axes[1].2).then(|| ((j + 1) % n) * n + i);
                for m in [right, up].into_iter().flatten() {
                    if sign[k] != 0 && sign[k] == sign[m] {
                        uf.union(k, m);
                    }
                }
            }
        }
        let mut names: std::collections::HashMap<usize, usize> = Default::default();
        let labels = (0..n * n)
            .map(|k| {
                if sign[k] == 0 {
                    return usize::MAX;
                }
                let next = names.len();
                *names.entry(uf.find(k)).or_insert(next)
            })
            .collect();
        BoxAspects {
            n,
            axes,
            sign,
            labels,
            count: names.len(),
        }
    }

    /// The aspect of `(θ2, θ3)` (inside the box) on side `want` of the
    /// singular set ([`crate::general::kinematics::side`]): its cell's, or
    /// the nearest cell's of that side (the posture is then within a cell
    /// or two of a singular curve).
    pub fn label(&self, theta2: f64, theta3: f64, want: i8) -> Option<usize> {
        let n = self.n as i64;
        let cell = |a: (f64, f64, bool), t: f64| {
            let u = (t - a.0).rem_euclid(2.0 * PI) / a.1;
            ((u * self.n as f64).floor() as i64).clamp(0, n - 1)
        };
        let (i, j) = (cell(self.axes[0], theta2), cell(self.axes[1], theta3));
        for ring in 0..=2i64 {
            for dj in -ring..=ring {
                for di in -ring..=ring {
                    if di.abs().max(dj.abs()) != ring {
                        continue;
                    }
                    let (a, b) = (i + di, j + dj);
                    let ok = |v: i64, w: bool| w || (0..n).contains(&v);
                    if !ok(a, self.axes[0].2) || !ok(b, self.axes[1].2) {
                        continue;
                    }
                    let k = (b.rem_euclid(n) * n + a.rem_euclid(n)) as usize;
                    if self.sign[k] == want {
                        return Some(self.labels[k]);
                    }
                }
            }
        }
        None
    }
}

/// A posture change of `r` inside `limits` (see the module doc), if the
/// sampling finds one.
pub fn within_limits(r: &Robot, limits: &Limits) -> Option<PostureChange> {
    within_limits_sampled(r, limits, BOX_GRID, SECTION_SAMPLES)
}

/// [`within_limits`] with `cells` per side of the box and `samples` section
/// points along ρ (twice as many along z).
pub fn within_limits_sampled(
    r: &Robot,
    limits: &Limits,
    cells: usize,
    samples: usize,
) -> Option<PostureChange> {
    scan(r, limits, cells, samples, false).change
}

/// What the section's sampling finds within the limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Scan {
    /// The most solutions inside the box of one workspace point (over the
    /// sampled points, with θ1 stops at the azimuth that keeps the most).
    pub max_inside: usize,
    /// A posture change inside the box, if one was found.
    pub change: Option<PostureChange>,
    /// The aspects within the limits: the pieces of the `(θ2, θ3)` box
    /// cut by `det J = 0` ([`BoxAspects`]).
    pub aspects: usize,
}

/// [`within_limits`]'s sampling, with the aspects it labelled: one pass
/// for a caller that reports both.
pub fn within_limits_scan(r: &Robot, limits: &Limits) -> Scan {
    scan(r, limits, BOX_GRID, SECTION_SAMPLES, false)
}

/// The sampling of [`within_limits_sampled`], which stops at the first
/// posture change unless `count` asks for [`Scan::max_inside`] too (then
/// it stops only once a change is found and some point keeps 4 solutions).
pub fn scan(r: &Robot, limits: &Limits, cells: usize, samples: usize, count: bool) -> Scan {
    let aspects = BoxAspects::new(r, limits, cells);
    let tol = crate::kinematics::DET_TOL * r.d4() * r.length_scale().powi(2);
    let rm = crate::general::indices::rho_max(r);
    let (nr, nz) = (samples.max(2), 2 * samples.max(2));
    let inside23 = |q: Joints| {
        [1, 2]
            .into_iter()
            .all(|k| limits.joints[k].is_none_or(|g| g.holds(q[k])))
    };
    let mut out = Scan {
        max_inside: 0,
        change: None,
        aspects: aspects.count,
    };
    for j in 0..nz {
        for i in 0..nr {
            let rho = rm * (i as f64 + 0.5) / nr as f64;
            let z = -rm + 2.0 * rm * (j as f64 + 0.5) / nz as f64;
            let Ok(s) = solve(r, [rho, 0.0, z]) else {
                continue;
            };
            if !s.degenerate.is_empty() {
                continue;
            }
            let kept: Vec<Joints> = s
                .solutions
                .iter()
                .copied()
                .filter(|q| inside23(*q))
                .collect();
            if count {
                out.max_inside = out.max_inside.max(most_inside(limits, &kept));
            }
            if out.change.is_none() {
                out.change = change_among(r, limits, &aspects, tol, rho, z, &kept);
            }
            if out.change.is_some() && (!count || out.max_inside >= 4) {
                return out;
            }
        }
    }
    if out.change.is_none() {
        out.change = near_cusps(r, limits, &aspects, tol);
    }
    out
}

/// Relative radii (of the length scale) of the circles searched round a
/// cusp's image.
const CUSP_RADII: [f64; 12] = [
    3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9,
];

/// A posture change next to a cusp whose posture is inside the θ2 and θ3
/// stops. Near a cusp three postures of a point merge; the two on one side
/// of `det J = 0` are joined there without a singularity, and their θ1
/// differ by as little as the point is close to the cusp — so such a robot
/// keeps a posture change within any θ1 range, however narrow, that a
/// grid of the section may never sample. Searched on circles round the
/// cusp's image ([`CUSP_RADII`], 24 points each); a pair is joined when
/// the sampling's aspects say so or, closer to the cusp than the cells
/// resolve, when `det J` keeps its sign along the straight segment between
/// their `(θ2, θ3)` inside the stops ([`joined_straight`]).
fn near_cusps(r: &Robot, limits: &Limits, aspects: &BoxAspects, tol: f64) -> Option<PostureChange> {
    use crate::general::singular::{curves, cusps_by_turning};
    let inside23 = |t2: f64, t3: f64| {
        [(1, t2), (2, t3)]
            .into_iter()
            .all(|(k, t)| limits.joints[k].is_none_or(|g| g.holds(t)))
    };
    let l = r.length_scale();
    for c in cusps_by_turning(r, &curves(r, crate::general::TORUS_GRID)) {
        if !inside23(c.joints[0], c.joints[1]) {
            continue;
        }
        // circles round the sampled cusp, then its refined axis, where
        // the wedge of more solutions is too thin for a circle's points
        let axis = refined_cusp(r, c.joints);
        let mut points = Vec::new();
        for f in CUSP_RADII {
            for k in 0..24 {
                let a = 2.0 * PI * k as f64 / 24.0;
                points.push((c.point[0] + f * l * a.cos(), c.point[1] + f * l * a.sin()));
            }
            if let Some((p, u)) = axis {
                points.push((p[0] + f * l * u[0], p[1] + f * l * u[1]));
            }
        }
        for (rho, z) in points {
            {
                let Ok(s) = solve(r, [rho, 0.0, z]) else {
                    continue;
                };
                if rho <= 0.0 || !s.degenerate.is_empty() {
                    continue;
                }
                let kept: Vec<Joints> = s
                    .solutions
                    .iter()
                    .copied()
                    .filter(|q| inside23(q[1], q[2]))
                    .collect();
                if let Some(ch) = change_among(r, limits, aspects, tol, rho, z, &kept) {
                    return Some(ch);
                }
                for a in 0..kept.len() {
                    for b in a + 1..kept.len() {
                        // next to the cusp |det J| is small but its sign is
                        // sure far below the singular tolerance
                        if !joined_straight(r, limits, kept[a], kept[b], 1e-6 * tol) {
                            continue;
                        }
                        if let Some(ch) = turned(limits, rho, z, kept[a], kept[b]) {
                            return Some(ch);
                        }
                    }
                }
            }
        }
    }
    None
}

/// A cusp of the section refined from `(θ2, θ3)` near it: Newton on
/// `det J = 0` and `∇det J · v = 0` (`v` the null vector of the section's
/// Jacobian: the curve's image stops there), returning its image and the
/// unit direction of its axis (both branches leave the cusp along it; the
/// wedge between them is the side with two more solutions).
pub fn refined_cusp(r: &Robot, start: [f64; 2]) -> Option<([f64; 2], [f64; 2])> {
    use crate::general::kinematics::{det_gradient, section_jacobian, section_point};
    let null = |t2: f64, t3: f64| {
        let j = section_jacobian(r, t2, t3);
        let (a, b) = ([-j[0][1], j[0][0]], [-j[1][1], j[1][0]]);
        if a[0].hypot(a[1]) >= b[0].hypot(b[1]) {
            a
        } else {
            b
        }
    };
    let f = |t: [f64; 2]| {
        let g = det_gradient(r, t[0], t[1]);
        let v = null(t[0], t[1]);
        [det_j(r, t[0], t[1]), g[0] * v[0] + g[1] * v[1]]
    };
    let mut t = start;
    for _ in 0..30 {
        let f0 = f(t);
        let h = 1e-7;
        let fa = f([t[0] + h, t[1]]);
        let fb = f([t[0], t[1] + h]);
        let m = [
            [(fa[0] - f0[0]) / h, (fb[0] - f0[0]) / h],
            [(fa[1] - f0[1]) / h, (fb[1] - f0[1]) / h],
        ];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        if !det.is_finite() || det.abs() < 1e-300 {
            return None;
        }
        let dx = [
            (f0[0] * m[1][1] - f0[1] * m[0][1]) / det,
            (m[0][0] * f0[1] - m[1][0] * f0[0]) / det,
        ];
        t = [t[0] - dx[0], t[1] - dx[1]];
        if dx[0].hypot(dx[1]) < 1e-13 {
            break;
        }
    }
    if (t[0] - start[0]).hypot(t[1] - start[1]) > 0.1 || !t.iter().all(|v| v.is_finite()) {
        return None;
    }
    let p = section_point(r, t[0], t[1]);
    let v = null(t[0], t[1]);
    let n = v[0].hypot(v[1]);
    let s = 1e-3 / n.max(1e-300);
    let pa = section_point(r, t[0] + s * v[0], t[1] + s * v[1]);
    let pb = section_point(r, t[0] - s * v[0], t[1] - s * v[1]);
    let u = [pa[0] + pb[0] - 2.0 * p[0], pa[1] + pb[1] - 2.0 * p[1]];
    let un = u[0].hypot(u[1]);
    (un > 0.0).then(|| (p, [u[0] / un, u[1] / un]))
}

/// Points checked along a straight joint segment.
pub const SEGMENT_POINTS: usize = 256;

/// Two postures whose `(θ2, θ3)` are joined by the straight segment (each
/// joint the short way) inside the θ2 and θ3 stops with `|det J| > tol` and
/// one sign all along it (checked at [`SEGMENT_POINTS`] points).
pub fn joined_straight(r: &Robot, limits: &Limits, qa: Joints, qb: Joints, tol: f64) -> bool {
    let free1 = Limits {
        joints: [None, limits.joints[1], limits.joints[2]],
    };
    if !free1.holds(qa) || !free1.moves_within(qa, qb) {
        return false;
    }
    let d2 = wrap(qb[1] - qa[1]);
    let d3 = wrap(qb[2] - qa[2]);
    let d0 = det_j(r, qa[1], qa[2]);
    if d0.abs() <= tol {
        return false;
    }
    (1..=SEGMENT_POINTS).all(|i| {
        let t = i as f64 / SEGMENT_POINTS as f64;
        let d = det_j(r, qa[1] + t * d2, qa[2] + t * d3);
        d.abs() > tol && (d > 0.0) == (d0 > 0.0)
    })
}

/// The most of `kept` (solutions with θ2, θ3 inside their stops) whose θ1
/// is inside its stops at one azimuth of the point.
fn most_inside(limits: &Limits, kept: &[Joints]) -> usize {
    match limits.joints[0] {
        None => kept.len(),
        Some(g) => {
            let starts: Vec<f64> = kept.iter().map(|q| g.min - q[0]).collect();
            let m = super::indices::arc_counts(&starts, g.width());
            (0..5).rev().find(|&k| m[k] > 1e-12).unwrap_or(0)
        }
    }
}

/// Two of `kept` in one aspect of the box, off the singular set, with
/// compatible θ1: a posture change at `(ρ, z)`.
fn change_among(
    r: &Robot,
    limits: &Limits,
    aspects: &BoxAspects,
    tol: f64,
    rho: f64,
    z: f64,
    kept: &[Joints],
) -> Option<PostureChange> {
    let labelled: Vec<(usize, Joints)> = kept
        .iter()
        .filter_map(|q| {
            let d = det_j(r, q[1], q[2]);
            if d.abs() <= tol {
                return None;
            }
            aspects
                .label(q[1], q[2], side(r, q[1], q[2]))
                .map(|l| (l, *q))
        })
        .collect();
    for a in 0..labelled.len() {
        for b in a + 1..labelled.len() {
            if labelled[a].0 != labelled[b].0 {
                continue;
            }
            if let Some(c) = turned(limits, rho, z, labelled[a].1, labelled[b].1) {
                return Some(c);
            }
        }
    }
    None
}

/// The point `(ρ, 0, z)` turned about axis 1 so that both postures' θ1
/// are inside the θ1 stops, with the postures read inside the box.
fn turned(limits: &Limits, rho: f64, z: f64, qa: Joints, qb: Joints) -> Option<PostureChange> {
    let read = |q: Joints, k: usize| match limits.joints[k] {
        Some(g) => g.unwrap(q[k]),
        None => Some(q[k]),
    };
    let psi = match limits.joints[0] {
        None => 0.0,
        Some(g) => {
            // θ1a + ψ at the lower stop, θ1b + ψ (some turn of it) inside
            let d = wrap(qb[0] - qa[0]);
            let spread = [d, d + 2.0 * PI, d - 2.0 * PI]
                .into_iter()
                .filter(|v| v.abs() <= g.width() + 1e-12)
                .min_by(|x, y| x.abs().total_cmp(&y.abs()))?;
            let lo = qa[0].min(qa[0] + spread);
            g.min - lo
        }
    };
    let q = |p: Joints| -> Option<Joints> {
        let p = [p[0] + psi, p[1], p[2]];
        Some([read(p, 0)?, read(p, 1)?, read(p, 2)?])
    };
    Some(PostureChange {
        point: [rho * psi.cos(), rho * psi.sin(), z],
        postures: [q(qa)?, q(qb)?],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::general::forward;

    fn robot(d3: f64, d4: f64, r2: f64) -> Robot {
        Robot::family(&crate::Manipulator::new(d3, d4, r2).unwrap())
    }

    #[test]
    fn without_limits_the_sampling_finds_the_cuspidal_robots() {
        for (d3, d4, r2, cuspidal) in [
            (2.0, 1.5, 1.0, true),  // WT3
            (3.0, 1.0, 2.0, true),  // cuspidal, 4 cusps
            (0.5, 2.0, 1.0, false), // WT8 side: no cusp
            (0.8, 0.3, 0.2, false), // WT1
        ] {
            let r = robot(d3, d4, r2);
            let found = within_limits(&r, &Limits::NONE);
            assert_eq!(found.is_some(), cuspidal, "({d3}, {d4}, {r2})");
            if let Some(c) = found {
                for q in c.postures {
                    let p = forward(&r, q);
                    assert!((0..3).all(|k| (p[k] - c.point[k]).abs() < 1e-8), "{q:?}");
                }
            }
        }
    }

    #[test]
    fn the_postures_found_are_inside_the_box_and_joined_by_a_regular_path() {
        let r = robot(2.0, 1.5, 1.0);
        // the worked example: with θ2 in [-60°, 60°] no posture change is
        // left; with [-90°, 90°] one is, next to the cusp near (1.355,
        // 0.505) whose posture has θ2 ≈ −78.6°; with [-120°, 120°] (and θ1
        // in [-120°, 60°]) a larger one
        assert_eq!(within_limits(&r, &Limits::parse(",-60:60,").unwrap()), None);
        for text in [",-90:90,", "-120:60,-120:120,"] {
            let l = Limits::parse(text).unwrap();
            let Some(c) = within_limits(&r, &l) else {
                panic!("(2, 1.5, 1) changes posture within {text}");
            };
            for q in c.postures {
                assert!(l.holds(q), "{q:?} is inside the stops");
                let p = forward(&r, q);
                assert!((0..3).all(|k| (p[k] - c.point[k]).abs() < 1e-8));
            }
            assert!(
                flood_joins(&r, &l, c.postures),
                "{text}: the flood fill joins them"
            );
        }
    }

    /// Brute force: a flood fill of det J's sign on a 600² grid of the
    /// (θ2, θ3) box (across a free joint's ±180° seam) joins the postures.
    fn flood_joins(r: &Robot, l: &Limits, postures: [Joints; 2]) -> bool {
        let n = 600;
        let full = super::super::Range { min: -PI, max: PI };
        let (g2, g3) = (l.joints[1].unwrap_or(full), l.joints[2].unwrap_or(full));
        let wraps = [l.joints[1].is_none(), l.joints[2].is_none()];
        let at = |g: super::super::Range, i: usize| g.min + g.width() * (i as f64 + 0.5) / n as f64;
        let cell = |g: super::super::Range, t: f64| {
            let u = (t - g.min).rem_euclid(2.0 * PI) / g.width();
            ((u * n as f64).floor() as usize).min(n - 1)
        };
        let sign = |i: usize, j: usize| det_j(r, at(g2, i), at(g3, j)) > 0.0;
        let [a, b] = postures;
        let start = (cell(g2, a[1]), cell(g3, a[2]));
        let goal = (cell(g2, b[1]), cell(g3, b[2]));
        let s0 = sign(start.0, start.1);
        if sign(goal.0, goal.1) != s0 {
            return false;
        }
        let mut seen = vec![false; n * n];
        let mut stack = vec![start];
        seen[start.1 * n + start.0] = true;
        while let Some((i, j)) = stack.pop() {
            if (i, j) == goal {
                return true;
            }
            for (di, dj) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                let (x, y) = (i as i64 + di, j as i64 + dj);
                let ok = |v: i64, w: bool| w || (0..n as i64).contains(&v);
                if !ok(x, wraps[0]) || !ok(y, wraps[1]) {
                    continue;
                }
                let (x, y) = (
                    x.rem_euclid(n as i64) as usize,
                    y.rem_euclid(n as i64) as usize,
                );
                if !seen[y * n + x] && sign(x, y) == s0 {
                    seen[y * n + x] = true;
                    stack.push((x, y));
                }
            }
        }
        false
    }

    #[test]
    fn a_cusp_inside_the_box_keeps_a_posture_change_within_narrow_theta1_stops() {
        let r = robot(2.0, 1.5, 1.0);
        for text in ["-10:10,,", "0:1,,", "0:0.1,,", "30:30.05,,"] {
            let l = Limits::parse(text).unwrap();
            let c = within_limits(&r, &l).unwrap_or_else(|| panic!("{text}"));
            // the point turned into the θ1 stops; both postures reach it,
            // inside them, on one side of det J = 0
            for q in c.postures {
                assert!(l.holds(q), "{text}: {q:?}");
                let p = forward(&r, q);
                assert!((0..3).all(|k| (p[k] - c.point[k]).abs() < 1e-8), "{text}");
            }
            let [a, b] = c.postures;
            assert!(
                (0..3).any(|k| (a[k] - b[k]).abs() > 1e-9),
                "{text}: two postures"
            );
            let (da, db) = (det_j(&r, a[1], a[2]), det_j(&r, b[1], b[2]));
            assert!(da * db > 0.0, "{text}");
            // joined without singularity: the straight joint segment (or the
            // flood fill, farther from the cusp) keeps det J's sign
            let seg = (0..=2000).all(|i| {
                let t = i as f64 / 2000.0;
                let d2 = crate::math::angle::wrap(b[1] - a[1]);
                let d3 = crate::math::angle::wrap(b[2] - a[2]);
                det_j(&r, a[1] + t * d2, a[2] + t * d3) * da > 0.0
            });
            assert!(seg || flood_joins(&r, &l, c.postures), "{text}");
        }
    }

    #[test]
    fn limits_of_a_full_turn_or_more_are_no_limits() {
        let r = robot(2.0, 1.5, 1.0);
        let wide = Limits::parse("-180:180,-200:200,0:720").unwrap();
        assert_eq!(wide, Limits::NONE);
        assert_eq!(within_limits(&r, &wide), within_limits(&r, &Limits::NONE));
    }
}
