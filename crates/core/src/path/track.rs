//! Continuation: every inverse branch followed along the path (see the
//! module documentation of [`crate::path`]).

use super::tracking::{Branch, Event, Sample, Tracking};
use super::waypoints::{dist3, Path};
use super::{DET_TOL, STEP_MIN};
use crate::error::Result;
use crate::kinematics::ik::IkSolutions;
use crate::kinematics::Joints;
use crate::limits::Limits;
use crate::math::angle::{angle_dist, wrap};
use crate::params::Manipulator;
use crate::robot::Robot;
use crate::singular::aspects::AspectMap;

/// What the continuation needs of a robot: every inverse solution of a
/// point, `det J`, the Jacobian, and its sizes. The family's
/// [`Manipulator`] and any [`Robot`] are chains; the tracking is written
/// once for both.
pub trait Chain {
    /// Every inverse solution of the end point `p`.
    fn inverse(&self, p: [f64; 3]) -> Result<IkSolutions>;
    /// `det J` at `(θ2, θ3)`.
    fn det(&self, theta2: f64, theta3: f64) -> f64;
    /// The Jacobian at `q`.
    fn jac(&self, q: Joints) -> [[f64; 3]; 3];
    /// The length scale `L` (the family's `1 + d3 + d4 + r2`; a robot's
    /// adds `|r3|`).
    fn length(&self) -> f64;
    /// d4.
    fn d4(&self) -> f64;
}

impl Chain for Manipulator {
    fn inverse(&self, p: [f64; 3]) -> Result<IkSolutions> {
        crate::kinematics::ik::solve(self, p)
    }
    fn det(&self, theta2: f64, theta3: f64) -> f64 {
        crate::kinematics::det_j(self, theta2, theta3)
    }
    fn jac(&self, q: Joints) -> [[f64; 3]; 3] {
        crate::kinematics::jacobian(self, q)
    }
    fn length(&self) -> f64 {
        1.0 + self.d3 + self.d4 + self.r2
    }
    fn d4(&self) -> f64 {
        self.d4
    }
}

impl Chain for Robot {
    fn inverse(&self, p: [f64; 3]) -> Result<IkSolutions> {
        crate::general::ik::solve(self, p)
    }
    fn det(&self, theta2: f64, theta3: f64) -> f64 {
        crate::general::det_j(self, theta2, theta3)
    }
    fn jac(&self, q: Joints) -> [[f64; 3]; 3] {
        crate::general::jacobian(self, q)
    }
    fn length(&self) -> f64 {
        self.length_scale()
    }
    fn d4(&self) -> f64 {
        Robot::d4(self)
    }
}

/// Absolute slack (radians) of a continuation match.
const MATCH_ABS: f64 = 1e-7;

/// Distance of two postures on the joint torus (radians).
pub fn joint_distance(a: Joints, b: Joints) -> f64 {
    let d = [
        angle_dist(a[0], b[0]),
        angle_dist(a[1], b[1]),
        angle_dist(a[2], b[2]),
    ];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

pub use crate::kinematics::ik::isolated;

/// Solves `J(q)·dq = dp` (`None` when `J` is singular).
fn joint_step<C: Chain>(c: &C, q: Joints, dp: [f64; 3]) -> Option<[f64; 3]> {
    crate::kinematics::ik::solve3(c.jac(q), dp)
}

/// The singular tolerance of a chain: `DET_TOL·d4·L²`.
pub(crate) fn det_tol<C: Chain>(c: &C) -> f64 {
    DET_TOL * c.d4() * c.length().powi(2)
}

/// A branch being followed.
struct Cursor {
    id: usize,
    q: Joints,
    det: f64,
    trace: Vec<Joints>,
}

/// The continuation engine of one chain.
struct Tracker<'a, C: Chain> {
    man: &'a C,
    limits: Limits,
    len: f64,
    det_tol: f64,
    steps: usize,
}

/// Where a branch stopped inside a segment, and why: [`Event::Singular`]
/// or [`Event::Limit`].
struct Stop {
    cursor: Cursor,
    at: [f64; 3],
    why: Event,
}

impl<C: Chain> Tracker<'_, C> {
    fn new(man: &C, limits: Limits) -> Tracker<'_, C> {
        let len = man.length();
        Tracker {
            man,
            limits,
            len,
            det_tol: det_tol(man),
            steps: 0,
        }
    }

    /// The isolated solutions of `p`: a continuum's representatives (on
    /// axis 1 or axis 2, where `det J = 0`) are left out, the other
    /// solutions of the point kept.
    fn solutions(&mut self, p: [f64; 3]) -> Vec<Joints> {
        self.steps += 1;
        match self.man.inverse(p) {
            Ok(s) => isolated(&s),
            Err(_) => Vec::new(),
        }
    }

    fn regular(&self, q: Joints) -> bool {
        self.man.det(q[1], q[2]).abs() > self.det_tol
    }

    /// Follows `live` from `a` to `b`; returns the branches that ended on
    /// the way and the solutions of `b`.
    fn segment(
        &mut self,
        a: [f64; 3],
        b: [f64; 3],
        live: &mut Vec<Cursor>,
    ) -> (Vec<Stop>, Vec<Joints>) {
        let mut stops = Vec::new();
        let seg = dist3(a, b);
        if seg == 0.0 {
            return (stops, self.solutions(b));
        }
        let h_min = (STEP_MIN * self.len / seg).min(1.0);
        let (mut s, mut h) = (0.0f64, 1.0f64);
        let mut p_cur = a;
        let mut last: Option<Vec<Joints>> = None;
        while s < 1.0 && !live.is_empty() {
            let h_try = h.min(1.0 - s);
            let s_new = if s + h_try >= 1.0 { 1.0 } else { s + h_try };
            let p = if s_new == 1.0 {
                b
            } else {
                [
                    a[0] + s_new * (b[0] - a[0]),
                    a[1] + s_new * (b[1] - a[1]),
                    a[2] + s_new * (b[2] - a[2]),
                ]
            };
            let sols = self.solutions(p);
            let dp = [p[0] - p_cur[0], p[1] - p_cur[1], p[2] - p_cur[2]];
            let matches = self.match_all(live, &sols, dp);
            // a match outside the box, or one reached across a stop, is a
            // branch at its stop
            let inside: Vec<bool> = live
                .iter()
                .zip(&matches)
                .map(|(c, m)| m.is_none_or(|j| self.limits.moves_within(c.q, sols[j])))
                .collect();
            if matches.iter().all(Option::is_some) && inside.iter().all(|&k| k) {
                for (c, m) in live.iter_mut().zip(&matches) {
                    let q = sols[m.unwrap_or(0)];
                    c.q = q;
                    c.det = self.man.det(q[1], q[2]);
                    c.trace.push(q);
                }
                s = s_new;
                p_cur = p;
                h = (2.0 * h_try).min(1.0);
                if s_new == 1.0 {
                    last = Some(sols);
                }
            } else if h_try > h_min {
                h = 0.5 * h_try;
            } else {
                // the smallest step fails: those branches end here
                let mut idx = 0;
                live.retain_mut(|c| {
                    let keep = matches[idx].is_some() && inside[idx];
                    let why = if matches[idx].is_some() {
                        Event::Limit
                    } else {
                        Event::Singular
                    };
                    idx += 1;
                    if !keep {
                        let cursor = Cursor {
                            id: c.id,
                            q: c.q,
                            det: c.det,
                            trace: std::mem::take(&mut c.trace),
                        };
                        stops.push(Stop {
                            cursor,
                            at: p_cur,
                            why,
                        });
                    }
                    keep
                });
                h = h_try;
            }
        }
        let sols = match last {
            Some(s) => s,
            None => self.solutions(b),
        };
        (stops, sols)
    }

    /// The exclusive, unambiguous matches of the live branches among `sols`
    /// for an end-point step `dp` (see the module doc).
    fn match_all(&self, live: &[Cursor], sols: &[Joints], dp: [f64; 3]) -> Vec<Option<usize>> {
        let mut out: Vec<Option<usize>> = live
            .iter()
            .map(|c| {
                let dq = joint_step(self.man, c.q, dp)?;
                let pred = [c.q[0] + dq[0], c.q[1] + dq[1], c.q[2] + dq[2]];
                let step = (dq[0] * dq[0] + dq[1] * dq[1] + dq[2] * dq[2]).sqrt();
                let (mut j1, mut d1, mut d2) = (usize::MAX, f64::INFINITY, f64::INFINITY);
                for (j, &q) in sols.iter().enumerate() {
                    let d = joint_distance(pred, q);
                    if d < d1 {
                        (j1, d2, d1) = (j, d1, d);
                    } else if d < d2 {
                        d2 = d;
                    }
                }
                if j1 == usize::MAX || d1 > 0.3 * step + MATCH_ABS || d1 > 0.25 * d2 || d1 > 0.3 {
                    return None;
                }
                let q = sols[j1];
                let det = self.man.det(q[1], q[2]);
                if det.abs() <= self.det_tol || det.signum() != c.det.signum() {
                    return None;
                }
                Some(j1)
            })
            .collect();
        for i in 0..out.len() {
            for j in i + 1..out.len() {
                if out[i].is_some() && out[i] == out[j] {
                    out[i] = None;
                    out[j] = None;
                }
            }
        }
        out
    }
}

/// Follows every inverse branch of `man` along `path` (see the module doc);
/// `aspects` labels the postures (callers and [`track_path`] pass the
/// manipulator's own map).
pub fn track(man: &Manipulator, aspects: &AspectMap, path: &Path) -> Tracking {
    track_chain(man, |t2, t3| aspects.label(t2, t3), path)
}

/// [`track`] for any chain; `label(θ2, θ3)` names the aspect of a posture.
pub fn track_chain<C: Chain>(man: &C, label: impl Fn(f64, f64) -> usize, path: &Path) -> Tracking {
    track_within(man, label, path, &Limits::NONE)
}

/// [`track_chain`] inside the joint box `limits`: only the postures inside
/// the box start or appear, and a branch that reaches a stop ends there
/// with the event [`Event::Limit`] (located like a singularity: to the
/// smallest step). Without limits the answer is [`track_chain`]'s exactly.
pub fn track_within<C: Chain>(
    man: &C,
    label: impl Fn(f64, f64) -> usize,
    path: &Path,
    limits: &Limits,
) -> Tracking {
    let mut tr = Tracker::new(man, *limits);
    let pts = &path.points;
    let aspect = |q: Joints| label(q[1], q[2]);
    let mut branches: Vec<Branch> = Vec::new();
    let mut live: Vec<Cursor> = Vec::new();
    let s0 = man.inverse(pts[0]);
    tr.steps += 1;
    let start_on_continuum = s0.as_ref().is_ok_and(|s| !s.degenerate.is_empty());
    let first: Vec<Joints> = s0
        .map(|s| isolated(&s))
        .unwrap_or_default()
        .into_iter()
        .filter(|q| limits.holds(*q))
        .collect();
    for q in &first {
        let id = branches.len();
        let det = man.det(q[1], q[2]);
        branches.push(Branch {
            branch: id,
            start_i: 0,
            end_i: 0,
            completes: false,
            start: *q,
            end: *q,
            singular_at: None,
            limit_at: None,
            born_at: None,
            samples: vec![Sample {
                i: 0,
                joints: *q,
                det_j: det,
                aspect: aspect(*q),
                event: Event::Start,
            }],
            trace: vec![*q],
        });
        if tr.regular(*q) {
            live.push(Cursor {
                id,
                q: *q,
                det,
                trace: Vec::new(),
            });
        } else {
            let b = &mut branches[id];
            b.samples[0].event = Event::Singular;
            b.singular_at = Some(pts[0]);
        }
    }
    for i in 1..pts.len() {
        let (a, b) = (pts[i - 1], pts[i]);
        let (stops, sols) = tr.segment(a, b, &mut live);
        for stop in stops {
            let br = &mut branches[stop.cursor.id];
            br.trace.extend(stop.cursor.trace);
            br.end = stop.cursor.q;
            if stop.why == Event::Limit {
                br.limit_at = Some(stop.at);
            } else {
                br.singular_at = Some(stop.at);
            }
            // a branch's only row keeps its `start` or `appear` event (its
            // end is in `singular_at` or `limit_at`)
            if br.samples.len() > 1 {
                if let Some(s) = br.samples.last_mut() {
                    s.event = stop.why;
                }
            }
        }
        for c in live.iter_mut() {
            let br = &mut branches[c.id];
            br.trace.append(&mut c.trace);
            br.end = c.q;
            br.end_i = i;
            br.samples.push(Sample {
                i,
                joints: c.q,
                det_j: c.det,
                aspect: aspect(c.q),
                event: Event::Ok,
            });
        }
        // solutions nobody reached appear here
        for q in sols {
            if live.iter().any(|c| joint_distance(c.q, q) < 1e-9)
                || !tr.regular(q)
                || !limits.holds(q)
            {
                continue;
            }
            let id = branches.len();
            let det = man.det(q[1], q[2]);
            // trace it back to where it was born
            let mut back = vec![Cursor {
                id,
                q,
                det,
                trace: Vec::new(),
            }];
            let (stops, _) = tr.segment(b, a, &mut back);
            let (mut trace, born) = match stops.into_iter().next() {
                Some(st) => (st.cursor.trace, Some(st.at)),
                None => (back.pop().map(|c| c.trace).unwrap_or_default(), None),
            };
            trace.reverse();
            trace.push(q);
            branches.push(Branch {
                branch: id,
                start_i: i,
                end_i: i,
                completes: false,
                start: q,
                end: q,
                singular_at: None,
                limit_at: None,
                born_at: born,
                samples: vec![Sample {
                    i,
                    joints: q,
                    det_j: det,
                    aspect: aspect(q),
                    event: Event::Appear,
                }],
                trace,
            });
            live.push(Cursor {
                id,
                q,
                det,
                trace: Vec::new(),
            });
        }
    }
    let n = pts.len();
    for c in &live {
        branches[c.id].completes = true;
    }
    let permutation = if path.closed {
        branches
            .iter()
            .map(|b| {
                if !b.completes {
                    return None;
                }
                first
                    .iter()
                    .enumerate()
                    .map(|(j, q)| (j, joint_distance(*q, b.end)))
                    .filter(|&(_, d)| d < 1e-6)
                    .min_by(|x, y| x.1.total_cmp(&y.1))
                    .map(|(j, _)| j)
            })
            .collect()
    } else {
        Vec::new()
    };
    for b in branches.iter_mut() {
        b.start = [wrap(b.start[0]), wrap(b.start[1]), wrap(b.start[2])];
    }
    Tracking {
        closed: path.closed,
        waypoints: n,
        branches,
        permutation,
        steps: tr.steps,
        start_on_continuum,
        limited: !limits.is_none(),
    }
}

/// [`track`] with the manipulator's aspect map built here.
///
/// ```
/// use ortho3r_core::{path::{track_path, Path}, Manipulator};
/// let m = Manipulator::new(2.0, 1.5, 1.0).unwrap();
/// // a loop around the cusp at (1.355, -0.505)
/// let t = track_path(&m, &Path::circle(1.3555, -0.5047, 0.4, 200).unwrap());
/// assert!(t.closed && t.changes_posture());
/// println!("{}", t.verdict());
/// ```
pub fn track_path(man: &Manipulator, path: &Path) -> Tracking {
    track(man, &AspectMap::new(man), path)
}

/// [`track_path`] for any robot: the family's tracking when `r` is of the
/// family (the same answer to the last digit), else the general chain with
/// its aspects labelled on the torus grid
/// ([`crate::general::singular::AspectGrid`]).
pub fn track_robot(r: &Robot, path: &Path) -> Tracking {
    track_robot_within(r, path, &Limits::NONE)
}

/// [`track_robot`] inside the joint box `limits` ([`track_within`]).
pub fn track_robot_within(r: &Robot, path: &Path, limits: &Limits) -> Tracking {
    if let Some(man) = r.as_family() {
        let aspects = AspectMap::new(&man);
        return track_within(&man, |t2, t3| aspects.label(t2, t3), path, limits);
    }
    let grid = crate::general::singular::AspectGrid::new(r, crate::general::TORUS_GRID);
    track_within(r, |t2, t3| grid.label(r, t2, t3), path, limits)
}
