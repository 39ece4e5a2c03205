//! Posture change without meeting a singularity (the meaning of "cuspidal").
//!
//! A cuspidal manipulator has points with two inverse solutions in the same
//! aspect. Near a cusp three solutions merge, so a point of a 4-solution
//! region close to a cusp has such a pair; a singularity-free joint path
//! joining them (inside their aspect) is found by a breadth-first search on
//! a grid of the torus, then verified: both factors of `det J` keep their
//! sign at every sub-sample of the path.
//!
//! A non-cuspidal manipulator has at most one solution of each point in each
//! aspect, so no such path exists.

use crate::general::singular::AspectGrid;
use crate::kinematics::ik::solve;
use crate::kinematics::{axis2_factor, bracket, forward, Joints};
use crate::params::Manipulator;
use crate::robot::Robot;
use crate::singular::aspects::AspectMap;
use crate::topology::Analysis;
use serde::Serialize;
use std::f64::consts::PI;

/// A posture change inside one aspect.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PostureChange {
    /// The section point `(ρ, z)` both postures reach (with θ1 as given).
    pub target: [f64; 2],
    /// Aspect of both postures.
    pub aspect: usize,
    /// The joint path, from one solution to the other (θ2, θ3 unwrapped so
    /// the path is continuous; θ1 interpolated).
    pub path: Vec<Joints>,
}

/// Why no posture change is returned.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum NoPostureChange {
    /// The workspace has no cusp: each aspect holds at most one solution of
    /// each point, so changing posture needs a singularity.
    NotCuspidal,
    /// A cusp exists but the search did not find a verified path.
    NotFound,
}

fn signature(man: &Manipulator, t2: f64, t3: f64) -> (bool, bool) {
    (axis2_factor(man, t3) > 0.0, bracket(man, t2, t3) > 0.0)
}

/// What the search needs of a robot: its aspects' labels on the torus, the
/// signs that must hold along a path (the family's two factors of `det J`;
/// any robot's `det J`), `det J`, and its inverse solutions.
trait Aspects {
    fn label(&self, t2: f64, t3: f64) -> usize;
    fn signature(&self, t2: f64, t3: f64) -> (bool, bool);
    fn det(&self, t2: f64, t3: f64) -> f64;
    /// The inverse solutions of `(ρ, 0, z)`, when it has 4.
    fn four(&self, rho: f64, z: f64) -> Option<Vec<Joints>>;
}

/// The family's closed forms.
struct FamilyAspects<'a>(&'a Manipulator, &'a AspectMap);

impl Aspects for FamilyAspects<'_> {
    fn label(&self, t2: f64, t3: f64) -> usize {
        self.1.label(t2, t3)
    }
    fn signature(&self, t2: f64, t3: f64) -> (bool, bool) {
        signature(self.0, t2, t3)
    }
    fn det(&self, t2: f64, t3: f64) -> f64 {
        crate::kinematics::det_j(self.0, t2, t3)
    }
    fn four(&self, rho: f64, z: f64) -> Option<Vec<Joints>> {
        let sol = solve(self.0, [rho, 0.0, z]).ok()?;
        (sol.count() == 4).then_some(sol.solutions)
    }
}

/// Any robot, its aspects labelled on a torus grid.
struct RobotAspects<'a>(&'a Robot, &'a AspectGrid);

impl Aspects for RobotAspects<'_> {
    fn label(&self, t2: f64, t3: f64) -> usize {
        self.1.label(self.0, t2, t3)
    }
    fn signature(&self, t2: f64, t3: f64) -> (bool, bool) {
        (true, self.det(t2, t3) > 0.0)
    }
    fn det(&self, t2: f64, t3: f64) -> f64 {
        crate::general::det_j(self.0, t2, t3)
    }
    fn four(&self, rho: f64, z: f64) -> Option<Vec<Joints>> {
        let sol = crate::general::ik::solve(self.0, [rho, 0.0, z]).ok()?;
        (sol.count() == 4).then_some(sol.solutions)
    }
}

/// Finds a posture change for `man` (see the module doc).
pub fn posture_change(man: &Manipulator) -> Result<PostureChange, NoPostureChange> {
    posture_change_in(&Analysis::new(man))
}

/// [`posture_change`] from an analysis already computed for the
/// manipulator (a front end keeps one for its selection).
pub fn posture_change_in(analysis: &Analysis) -> Result<PostureChange, NoPostureChange> {
    let man = &analysis.manipulator;
    let cusps: Vec<[f64; 2]> = analysis.cusps.iter().map(|c| c.point).collect();
    search(
        &FamilyAspects(man, &analysis.aspect_map),
        &cusps,
        man.rho_max(),
    )
}

/// [`posture_change`] for any robot, from its general analysis `g` and its
/// aspects on a torus grid: the same search, with its own inverse
/// solutions and `det J`. For a robot of the family it is the family's.
pub fn posture_change_robot(
    r: &Robot,
    g: &crate::general::GeneralGeometry,
    grid: &AspectGrid,
) -> Result<PostureChange, NoPostureChange> {
    if let Some(man) = r.as_family() {
        return posture_change(&man);
    }
    search(
        &RobotAspects(r, grid),
        &g.cusp_points,
        crate::general::indices::rho_max(r),
    )
}

/// Round each cusp, on circles of 0.2 %–2 % of `scale`, the first point
/// with 4 solutions two of which share an aspect and are joined by a
/// verified path.
fn search(
    asp: &impl Aspects,
    cusps: &[[f64; 2]],
    scale: f64,
) -> Result<PostureChange, NoPostureChange> {
    if cusps.is_empty() {
        return Err(NoPostureChange::NotCuspidal);
    }
    for cusp in cusps {
        for r in [0.02, 0.05, 0.1, 0.2] {
            for k in 0..16 {
                let a = 2.0 * PI * k as f64 / 16.0;
                let rho = cusp[0] + r * scale * a.cos() * 0.1;
                let z = cusp[1] + r * scale * a.sin() * 0.1;
                if rho <= 0.0 {
                    continue;
                }
                let Some(q) = asp.four(rho, z) else {
                    continue;
                };
                for i in 0..q.len() {
                    for j in i + 1..q.len() {
                        let ai = asp.label(q[i][1], q[i][2]);
                        if ai != asp.label(q[j][1], q[j][2]) {
                            continue;
                        }
                        if let Some(path) = search_path(asp, ai, q[i], q[j]) {
                            return Ok(PostureChange {
                                target: [rho, z],
                                aspect: ai,
                                path,
                            });
                        }
                    }
                }
            }
        }
    }
    Err(NoPostureChange::NotFound)
}

/// A verified joint path between `a` and `b` in `aspect` of the family's
/// manipulator (see [`search_path`]).
pub(crate) fn joint_path(
    man: &Manipulator,
    asp: &AspectMap,
    aspect: usize,
    a: Joints,
    b: Joints,
) -> Option<Vec<Joints>> {
    search_path(&FamilyAspects(man, asp), aspect, a, b)
}

/// A verified joint path between `a` and `b` in `aspect` of any robot, its
/// aspects on `grid` (the family's search, see [`posture_change_robot`]).
pub fn joint_path_robot(
    r: &Robot,
    grid: &AspectGrid,
    aspect: usize,
    a: Joints,
    b: Joints,
) -> Option<Vec<Joints>> {
    search_path(&RobotAspects(r, grid), aspect, a, b)
}

/// BFS on an `n × n` torus grid restricted to `aspect`, then verification.
fn search_path(asp: &impl Aspects, aspect: usize, a: Joints, b: Joints) -> Option<Vec<Joints>> {
    let sig = asp.signature(a[1], a[2]);
    if asp.signature(b[1], b[2]) != sig {
        return None;
    }
    for n in [128usize, 256, 512] {
        let h = 2.0 * PI / n as f64;
        let cell = |t: f64| (((t + PI) / h).floor() as i64).rem_euclid(n as i64) as usize;
        let centre = |i: usize| -PI + (i as f64 + 0.5) * h;
        let free: Vec<bool> = (0..n * n)
            .map(|k| {
                let (i, j) = (k % n, k / n);
                asp.label(centre(i), centre(j)) == aspect
                    && asp.signature(centre(i), centre(j)) == sig
            })
            .collect();
        let start = cell(a[1]) + n * cell(a[2]);
        let goal = cell(b[1]) + n * cell(b[2]);
        if !free[start] || !free[goal] {
            continue;
        }
        let mut prev = vec![usize::MAX; n * n];
        prev[start] = start;
        let mut queue = std::collections::VecDeque::from([start]);
        while let Some(c) = queue.pop_front() {
            if c == goal {
                break;
            }
            let (i, j) = (c % n, c / n);
            for (di, dj) in [(1, 0), (n - 1, 0), (0, 1), (0, n - 1)] {
                let nb = (i + di) % n + n * ((j + dj) % n);
                if free[nb] && prev[nb] == usize::MAX {
                    prev[nb] = c;
                    queue.push_back(nb);
                }
            }
        }
        if prev[goal] == usize::MAX {
            continue;
        }
        let mut cells = vec![goal];
        while *cells.last()? != start {
            let c = *cells.last()?;
            cells.push(prev[c]);
        }
        cells.reverse();
        // unwrapped (θ2, θ3) polyline: a, cell centres, b
        let mut pts: Vec<[f64; 2]> = vec![[a[1], a[2]]];
        for &c in &cells[1..cells.len().saturating_sub(1)] {
            let p = [centre(c % n), centre(c / n)];
            let last = *pts.last()?;
            let unwrap = |v: f64, r: f64| v + 2.0 * PI * ((r - v) / (2.0 * PI)).round();
            pts.push([unwrap(p[0], last[0]), unwrap(p[1], last[1])]);
        }
        let last = *pts.last()?;
        let unwrap = |v: f64, r: f64| v + 2.0 * PI * ((r - v) / (2.0 * PI)).round();
        pts.push([unwrap(b[1], last[0]), unwrap(b[2], last[1])]);
        // a segment is free when its sub-samples stay in the aspect
        let free_segment = |p: [f64; 2], q: [f64; 2], samples: usize| {
            (0..=samples).all(|s| {
                let t = s as f64 / samples as f64;
                let q2 = p[0] + t * (q[0] - p[0]);
                let q3 = p[1] + t * (q[1] - p[1]);
                asp.signature(q2, q3) == sig
                    && asp.label(q2, q3) == aspect
                    && asp.det(q2, q3) != 0.0
            })
        };
        if !pts.windows(2).all(|w| free_segment(w[0], w[1], 16)) {
            continue;
        }
        // string pulling: keep the farthest visible point, so the path no
        // longer hugs the singular curves cell by cell
        let mut pulled = vec![pts[0]];
        let mut i = 0;
        while i + 1 < pts.len() {
            let mut j = i + 1;
            for k in (i + 2..pts.len()).rev() {
                let len = (pts[k][0] - pts[i][0]).hypot(pts[k][1] - pts[i][1]);
                if free_segment(pts[i], pts[k], ((len / h) as usize * 4).max(16)) {
                    j = k;
                    break;
                }
            }
            pulled.push(pts[j]);
            i = j;
        }
        // resample evenly (about one step per 0.5 cell) for a smooth animation
        let mut pts: Vec<[f64; 2]> = vec![pulled[0]];
        for w in pulled.windows(2) {
            let len = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
            let steps = ((len / (0.5 * h)).ceil() as usize).max(1);
            for s in 1..=steps {
                let t = s as f64 / steps as f64;
                pts.push([
                    w[0][0] + t * (w[1][0] - w[0][0]),
                    w[0][1] + t * (w[1][1] - w[0][1]),
                ]);
            }
        }
        let m = pts.len() - 1;
        let t1b = a[0] + crate::math::angle::wrap(b[0] - a[0]);
        let path = pts
            .iter()
            .enumerate()
            .map(|(k, p)| [a[0] + (t1b - a[0]) * k as f64 / m as f64, p[0], p[1]])
            .collect();
        return Some(path);
    }
    None
}

/// End-point trajectory `(ρ, z)` of a joint path.
pub fn section_trajectory(man: &Manipulator, path: &[Joints]) -> Vec<[f64; 2]> {
    path.iter()
        .map(|q| {
            let p = forward(man, *q);
            [p[0].hypot(p[1]), p[2]]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wt3_changes_posture_without_singularity() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let pc = posture_change(&man).unwrap();
        let first = pc.path[0];
        let last = *pc.path.last().unwrap();
        let pa = forward(&man, first);
        let pb = forward(&man, last);
        // same point, different postures
        assert!((pa[0] - pb[0]).abs() + (pa[1] - pb[1]).abs() + (pa[2] - pb[2]).abs() < 1e-9);
        assert!(
            crate::math::angle::angle_dist(first[1], last[1])
                + crate::math::angle::angle_dist(first[2], last[2])
                > 1e-3
        );
        // det J never vanishes along the path (dense check, independent of
        // the search's own verification)
        let sign = crate::kinematics::det_j(&man, first[1], first[2]).signum();
        for w in pc.path.windows(2) {
            for s in 0..=50 {
                let t = s as f64 / 50.0;
                let d = crate::kinematics::det_j(
                    &man,
                    w[0][1] + t * (w[1][1] - w[0][1]),
                    w[0][2] + t * (w[1][2] - w[0][2]),
                );
                assert_eq!(d.signum(), sign);
            }
        }
    }

    #[test]
    fn non_cuspidal_manipulators_cannot() {
        // WT1 and WT8 have no cusp
        for (d3, d4) in [(2.234, 0.119), (0.071, 0.923)] {
            let man = Manipulator::new(d3, d4, 1.0).unwrap();
            assert_eq!(posture_change(&man), Err(NoPostureChange::NotCuspidal));
        }
    }
}
