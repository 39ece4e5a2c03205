//! Path tracking: every inverse-kinematic branch along a path of end points.
//!
//! A path is a polyline of waypoints `p_0 … p_{N−1}` in the base frame
//! (lengths in units of d2); it is **closed** when its last waypoint repeats
//! its first. Along each segment the end point moves linearly,
//! `p(s) = (1 − s)·p_i + s·p_{i+1}`, and every inverse solution is followed
//! by **continuation**: a step `s → s + h` predicts each branch's joints by
//! the linearised motion `q + J(q)⁻¹·Δp`, then takes the full inverse
//! kinematics ([`crate::ik::solve`]) at `p(s + h)` and accepts the step only
//! if every live branch has exactly one unambiguous match — its nearest
//! solution is within `0.3·|Δq| + 1e-7` rad of the prediction, at most a
//! quarter of the distance to the second nearest, claimed by no other
//! branch, and has the same sign of `det J` above the singular tolerance.
//! Otherwise the step is halved (down to `1e-10·L` of end-point motion,
//! `L = 1 + d3 + d4 + r2`) and doubled again after each success, so steps
//! are long in the open and fine near the singular curves. The joint values
//! reported at waypoints are therefore the full IK's own solutions: no
//! branch is lost (each waypoint's solutions are all accounted for), swapped
//! (every step is unambiguous) or duplicated (matches are exclusive).
//!
//! **Singular events.** A branch whose continuation fails at the smallest
//! step (its solution ceases to exist: the path crosses a fold of the
//! singular curves, where it merges with another branch), whose `det J`
//! would change sign, or whose `|det J|` falls below
//! [`DET_TOL`]`·d4·L²`, **ends** there. A solution at a waypoint that no
//! live branch reaches **appears** there (the path entered a region with
//! more solutions); its joint curve is traced back to where it was born.
//! A point with a continuum of solutions (on axis 1 or axis 2, where
//! `det J = 0`) ends every branch that reaches it.
//!
//! For a closed path the **permutation** says, for each branch that goes
//! all the way round, which posture of the start point it returns as. A
//! non-cuspidal manipulator has at most one solution per aspect, so a loop
//! inside one region gives the identity; a loop around a cusp of a cuspidal
//! manipulator can exchange postures (a posture change without singularity).

use crate::aspects::AspectMap;
use crate::error::{finite, Error, Result};
use crate::ik::{angle_dist, solve, wrap, MAX_COORD};
use crate::kinematics::{det_j, forward, jacobian, Joints};
use crate::params::Manipulator;
use serde::Serialize;
use std::f64::consts::PI;

/// Relative singular tolerance: a posture with
/// `|det J| <= DET_TOL·d4·L²` is on a singular curve.
pub const DET_TOL: f64 = 1e-7;
/// Smallest continuation step, as end-point motion relative to `L`.
pub const STEP_MIN: f64 = 1e-10;
/// Most waypoints accepted in one path.
pub const MAX_WAYPOINTS: usize = 100_000;
/// Default number of waypoints of the presets.
pub const DEFAULT_SAMPLES: usize = 200;
/// Absolute slack (radians) of a continuation match.
const MATCH_ABS: f64 = 1e-7;

/// A path of end points.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    points: Vec<[f64; 3]>,
    closed: bool,
}

impl Path {
    /// A polyline through `points` (base frame, units of d2); closed when
    /// the last point repeats the first (to `1e-9·max(1, |p|)`).
    ///
    /// Errors: fewer than 2 points, more than [`MAX_WAYPOINTS`], a
    /// non-finite coordinate or one beyond [`MAX_COORD`].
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
        let closed = points.len() > 2 && dist3(a, b) <= 1e-9 * scale;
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
        if samples < 4 {
            return Err(Error::InvalidPath(format!(
                "a circle needs at least 4 waypoints (got {samples})"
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
        if samples < 2 {
            return Err(Error::InvalidPath(format!(
                "a line needs at least 2 waypoints (got {samples})"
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

    /// The waypoints.
    pub fn points(&self) -> &[[f64; 3]] {
        &self.points
    }

    /// Whether the last waypoint repeats the first.
    pub fn is_closed(&self) -> bool {
        self.closed
    }
}

/// What happens to a branch at a waypoint (CSV `event`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Event {
    /// A posture of the first waypoint.
    Start,
    /// The branch goes on.
    Ok,
    /// The branch meets a singularity after this waypoint (before the next)
    /// and ends: its last waypoint. (A branch with a single row keeps its
    /// `start` or `appear` event; a posture of the first waypoint that is
    /// itself singular is `singular` there.)
    Singular,
    /// The branch appears here: the path entered a region with more
    /// solutions since the previous waypoint.
    Appear,
}

impl Event {
    /// The CSV name.
    pub fn name(self) -> &'static str {
        match self {
            Event::Start => "start",
            Event::Ok => "ok",
            Event::Singular => "singular",
            Event::Appear => "appear",
        }
    }
}

/// A branch at one waypoint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Waypoint index.
    pub i: usize,
    /// The branch's posture, a solution of the full IK at the waypoint
    /// (radians, wrapped to `(−π, π]`).
    pub joints: Joints,
    /// `det J` of that posture.
    pub det_j: f64,
    /// Its aspect (0-based label of [`AspectMap`]).
    pub aspect: usize,
    /// The event.
    pub event: Event,
}

/// One inverse branch along the path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// Branch number (those of the first waypoint first, in the order of
    /// [`crate::ik::solve`], then in order of appearance).
    pub branch: usize,
    /// First waypoint.
    pub start_i: usize,
    /// Last waypoint reached.
    pub end_i: usize,
    /// Whether the branch reaches the last waypoint without a singularity
    /// (for a closed path and a branch of the first waypoint: goes all the
    /// way round; a branch born on the way completes when it reaches the
    /// end).
    pub completes: bool,
    /// Posture at the first waypoint.
    pub start: Joints,
    /// Posture at the end: at the last waypoint, or where the branch met
    /// its singularity.
    pub end: Joints,
    /// For a branch that ends singular: the end point where it stopped.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub singular_at: Option<[f64; 3]>,
    /// For a branch that appears: the end point where it was born (on the
    /// singular curve the path crossed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub born_at: Option<[f64; 3]>,
    /// Its postures at the waypoints it visits.
    #[serde(skip)]
    pub samples: Vec<Sample>,
    /// The joint curve for drawing: every accepted continuation step, from
    /// birth (or the first waypoint) to the end (wrapped angles).
    #[serde(skip)]
    pub trace: Vec<Joints>,
}

/// Every branch along a path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tracking {
    /// Whether the path is closed.
    pub closed: bool,
    /// Number of waypoints.
    pub waypoints: usize,
    /// The branches.
    pub branches: Vec<Branch>,
    /// For a closed path, per branch: the index (in the first waypoint's
    /// list of postures, ordered as [`crate::ik::solve`] orders them) of the
    /// posture it ends as at the last waypoint (the first one again), `None`
    /// if it does not complete. For a branch of the first waypoint that is
    /// the posture it returns as after one turn. Empty for an open path.
    pub permutation: Vec<Option<usize>>,
    /// Continuation steps taken (each one a full IK).
    #[serde(skip)]
    pub steps: usize,
    /// The first waypoint is on a continuum (axis 1 or axis 2): its
    /// continuum's postures are singular and start no branch.
    #[serde(skip)]
    pub start_on_continuum: bool,
}

impl Tracking {
    /// The postures of the first waypoint (the branches that start there).
    pub fn start_postures(&self) -> Vec<Joints> {
        self.branches
            .iter()
            .filter(|b| b.start_i == 0)
            .map(|b| b.start)
            .collect()
    }

    /// The rows of the CSV output, ordered by waypoint, then branch.
    pub fn rows(&self) -> Vec<(usize, &Sample)> {
        let mut rows: Vec<(usize, &Sample)> = self
            .branches
            .iter()
            .flat_map(|b| b.samples.iter().map(move |s| (b.branch, s)))
            .collect();
        rows.sort_by_key(|&(b, s)| (s.i, b));
        rows
    }

    /// Whether the loop changes posture: some branch goes all the way round
    /// and returns as another posture of the start point.
    pub fn changes_posture(&self) -> bool {
        self.branches
            .iter()
            .filter(|b| b.start_i == 0)
            .any(|b| matches!(self.permutation.get(b.branch), Some(Some(j)) if *j != b.branch))
    }

    /// The verdict in plain words (postures numbered from 1, as the page's
    /// list numbers them).
    pub fn verdict(&self) -> String {
        let starting: Vec<&Branch> = self.branches.iter().filter(|b| b.start_i == 0).collect();
        let n = starting.len();
        if n == 0 {
            let appeared = self.branches.len();
            let done = self.branches.iter().filter(|b| b.completes).count();
            if self.start_on_continuum {
                return format!(
                    "the path starts on an axis, where the postures form a continuum with det J = 0: \
                     no posture starts there; {appeared} appear on the way, {done} of them reach the end"
                );
            }
            return if appeared == 0 {
                "the path is unreachable: no posture reaches any of its points".into()
            } else {
                format!(
                    "the path starts outside the workspace: {} on the way, {done} of them reach the end",
                    if appeared == 1 {
                        "1 posture appears".to_string()
                    } else {
                        format!("{appeared} postures appear")
                    }
                )
            };
        }
        let done = starting.iter().filter(|b| b.completes).count();
        let mut s = if done == n {
            format!(
                "{} {} can follow the whole path without a singularity",
                if n == 1 { "the" } else { "all" },
                plural(n, "posture")
            )
        } else {
            format!(
                "{done} of {} can follow the whole path",
                plural(n, "posture")
            )
        };
        if done < n {
            let stopped: Vec<String> = starting
                .iter()
                .filter(|b| !b.completes)
                .map(|b| format!("#{}", b.branch + 1))
                .collect();
            s += &format!(
                "; {} {} {} a singularity",
                if stopped.len() == 1 {
                    "posture"
                } else {
                    "postures"
                },
                list(&stopped),
                if stopped.len() == 1 { "meets" } else { "meet" }
            );
        }
        let appeared = self.branches.iter().filter(|b| b.start_i > 0).count();
        if appeared > 0 {
            s += &format!(
                "; {} on the way (the path enters a region with more solutions)",
                if appeared == 1 {
                    "1 new posture appears".to_string()
                } else {
                    format!("{appeared} new postures appear")
                }
            );
        }
        if self.closed {
            let moved: Vec<String> = starting
                .iter()
                .filter_map(|b| match self.permutation[b.branch] {
                    Some(j) if j != b.branch => Some(format!(
                        "posture #{} returns as posture #{}",
                        b.branch + 1,
                        j + 1
                    )),
                    _ => None,
                })
                .collect();
            if moved.is_empty() {
                if done > 0 {
                    s += "; after one turn every posture that goes round returns as itself";
                }
            } else {
                s += &format!(
                    "; after one turn {}: repeating this loop changes posture",
                    list(&moved)
                );
            }
        }
        s
    }
}

fn plural(n: usize, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}

fn list(items: &[String]) -> String {
    match items.len() {
        0 => String::new(),
        1 => items[0].clone(),
        n => format!("{} and {}", items[..n - 1].join(", "), items[n - 1]),
    }
}

fn dist3(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Distance of two postures on the joint torus (radians).
pub fn joint_distance(a: Joints, b: Joints) -> f64 {
    let d = [
        angle_dist(a[0], b[0]),
        angle_dist(a[1], b[1]),
        angle_dist(a[2], b[2]),
    ];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

/// The isolated solutions of an IK answer: without the representatives of
/// its continua.
pub fn isolated(s: &crate::ik::IkSolutions) -> Vec<Joints> {
    let reps: Vec<usize> = s
        .degenerate
        .iter()
        .flat_map(|d| d.representatives.iter().copied())
        .collect();
    s.solutions
        .iter()
        .enumerate()
        .filter(|(k, _)| !reps.contains(k))
        .map(|(_, q)| *q)
        .collect()
}

/// Solves `J(q)·dq = dp` (`None` when `J` is singular).
fn joint_step(man: &Manipulator, q: Joints, dp: [f64; 3]) -> Option<[f64; 3]> {
    crate::ik::solve3(jacobian(man, q), dp)
}

/// The singular tolerance of `man`: `DET_TOL·d4·L²`, `L = 1 + d3 + d4 + r2`.
fn det_tol(man: &Manipulator) -> f64 {
    DET_TOL * man.d4 * (1.0 + man.d3 + man.d4 + man.r2).powi(2)
}

/// A branch being followed.
struct Cursor {
    id: usize,
    q: Joints,
    det: f64,
    trace: Vec<Joints>,
}

/// The continuation engine of one manipulator.
struct Tracker<'a> {
    man: &'a Manipulator,
    len: f64,
    det_tol: f64,
    steps: usize,
}

/// Where a branch stopped inside a segment.
struct Stop {
    cursor: Cursor,
    at: [f64; 3],
}

impl Tracker<'_> {
    fn new(man: &Manipulator) -> Tracker<'_> {
        let len = 1.0 + man.d3 + man.d4 + man.r2;
        Tracker {
            man,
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
        match solve(self.man, p) {
            Ok(s) => isolated(&s),
            Err(_) => Vec::new(),
        }
    }

    fn regular(&self, q: Joints) -> bool {
        det_j(self.man, q[1], q[2]).abs() > self.det_tol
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
            if matches.iter().all(Option::is_some) {
                for (c, m) in live.iter_mut().zip(&matches) {
                    let q = sols[m.unwrap_or(0)];
                    c.q = q;
                    c.det = det_j(self.man, q[1], q[2]);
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
                    let keep = matches[idx].is_some();
                    idx += 1;
                    if !keep {
                        let cursor = Cursor {
                            id: c.id,
                            q: c.q,
                            det: c.det,
                            trace: std::mem::take(&mut c.trace),
                        };
                        stops.push(Stop { cursor, at: p_cur });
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
                let det = det_j(self.man, q[1], q[2]);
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
/// `aspects` labels the postures (the page and [`track_path`] pass the
/// manipulator's own map).
pub fn track(man: &Manipulator, aspects: &AspectMap, path: &Path) -> Tracking {
    let mut tr = Tracker::new(man);
    let pts = &path.points;
    let aspect = |q: Joints| aspects.label(q[1], q[2]);
    let mut branches: Vec<Branch> = Vec::new();
    let mut live: Vec<Cursor> = Vec::new();
    let s0 = solve(man, pts[0]);
    tr.steps += 1;
    let start_on_continuum = s0.as_ref().is_ok_and(|s| !s.degenerate.is_empty());
    let first = s0.map(|s| isolated(&s)).unwrap_or_default();
    for q in &first {
        let id = branches.len();
        let det = det_j(man, q[1], q[2]);
        branches.push(Branch {
            branch: id,
            start_i: 0,
            end_i: 0,
            completes: false,
            start: *q,
            end: *q,
            singular_at: None,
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
            br.singular_at = Some(stop.at);
            // a branch's only row keeps its `start` or `appear` event (its
            // end is in `singular_at`)
            if br.samples.len() > 1 {
                if let Some(s) = br.samples.last_mut() {
                    s.event = Event::Singular;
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
            if live.iter().any(|c| joint_distance(c.q, q) < 1e-9) || !tr.regular(q) {
                continue;
            }
            let id = branches.len();
            let det = det_j(man, q[1], q[2]);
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

/// Why [`plan`] returns no path.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NoPlan {
    /// Start or goal is on a singular curve.
    Singular,
    /// The two postures are in different aspects: every joint path between
    /// them meets a singularity.
    DifferentAspects {
        /// Aspect of the start.
        start: usize,
        /// Aspect of the goal.
        goal: usize,
    },
    /// Same aspect, but the grid search found no verified path.
    NotFound,
}

impl std::fmt::Display for NoPlan {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NoPlan::Singular => write!(f, "the start or the goal posture is singular (det J = 0)"),
            NoPlan::DifferentAspects { start, goal } => write!(
                f,
                "the postures are in different aspects ({start} and {goal}): every joint path between them meets a singularity"
            ),
            NoPlan::NotFound => write!(f, "no singularity-free joint path was found"),
        }
    }
}

/// A singularity-free joint path from posture `start` to posture `goal`
/// (of the same point or of two points), if one exists: both must lie in
/// one aspect (the aspects are the connected components of the torus minus
/// the singular set, and θ1 never matters). The path is searched on a grid
/// of the torus inside the aspect, then verified sub-sample by sub-sample
/// (the posture-change machinery of [`crate::posture`]).
pub fn plan(
    man: &Manipulator,
    aspects: &AspectMap,
    start: Joints,
    goal: Joints,
) -> std::result::Result<Vec<Joints>, NoPlan> {
    let tol = det_tol(man);
    if det_j(man, start[1], start[2]).abs() <= tol || det_j(man, goal[1], goal[2]).abs() <= tol {
        return Err(NoPlan::Singular);
    }
    let (a, b) = (
        aspects.label(start[1], start[2]),
        aspects.label(goal[1], goal[2]),
    );
    if a != b {
        return Err(NoPlan::DifferentAspects { start: a, goal: b });
    }
    crate::posture::joint_path(man, aspects, a, start, goal).ok_or(NoPlan::NotFound)
}

/// The end point of each posture of a joint path (for drawing the motion).
pub fn end_points(man: &Manipulator, path: &[Joints]) -> Vec<[f64; 3]> {
    path.iter().map(|q| forward(man, *q)).collect()
}

/// The presets of the path lab.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// A small circle around a cusp (a cuspidal manipulator changes posture
    /// along it).
    AroundCusp,
    /// A segment through a node (two pairs of postures merge at once).
    ThroughNode,
    /// A loop inside one region: it encloses no cusp and crosses no
    /// singular curve.
    NoCusp,
}

impl Preset {
    /// The name used by the page and the URL (`cusp`, `node`, `free`).
    pub fn name(self) -> &'static str {
        match self {
            Preset::AroundCusp => "cusp",
            Preset::ThroughNode => "node",
            Preset::NoCusp => "free",
        }
    }

    /// The preset of a name.
    pub fn from_name(s: &str) -> Option<Preset> {
        [Preset::AroundCusp, Preset::ThroughNode, Preset::NoCusp]
            .into_iter()
            .find(|p| p.name() == s)
    }
}

/// A polyline of the half-plane `y = 0`, `x = ρ >= 0`: vertices `(ρ, z)`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Polyline {
    /// The vertices `[ρ, z]` (units of d2).
    pub vertices: Vec<[f64; 2]>,
    /// Closed: the last vertex joins the first.
    pub closed: bool,
}

impl Polyline {
    /// The path through the vertices, resampled to about `n` waypoints
    /// evenly by arc length (every vertex kept; a closed polyline ends on
    /// its first vertex).
    pub fn path(&self, n: usize) -> Result<Path> {
        let v = &self.vertices;
        if v.len() < 2 {
            return Err(Error::InvalidPath(format!(
                "a path needs at least 2 points (got {})",
                v.len()
            )));
        }
        if let Some(p) = v
            .iter()
            .find(|p| p[0].is_nan() || p[0] < 0.0 || !p[0].is_finite() || !p[1].is_finite())
        {
            return Err(Error::InvalidPath(format!(
                "every point must lie in ρ >= 0 (got ρ = {})",
                crate::error::short(p[0])
            )));
        }
        let mut ring: Vec<[f64; 2]> = v.clone();
        if self.closed {
            ring.push(v[0]);
        }
        let seg = |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]).hypot(b[1] - a[1]);
        let total: f64 = ring.windows(2).map(|w| seg(w[0], w[1])).sum();
        if ring.len() > MAX_WAYPOINTS {
            return Err(Error::InvalidPath(format!(
                "a path has at most {MAX_WAYPOINTS} points (got {})",
                ring.len()
            )));
        }
        let n = n.clamp(ring.len(), MAX_WAYPOINTS);
        let step = if total > 0.0 {
            total / (n - 1) as f64
        } else {
            1.0
        };
        let mut pts = vec![[ring[0][0], 0.0, ring[0][1]]];
        for w in ring.windows(2) {
            let k = ((seg(w[0], w[1]) / step).round() as usize).max(1);
            for j in 1..=k {
                let t = j as f64 / k as f64;
                pts.push([
                    w[0][0] + t * (w[1][0] - w[0][0]),
                    0.0,
                    w[0][1] + t * (w[1][1] - w[0][1]),
                ]);
            }
        }
        // rounding per segment may overshoot the cap: then the vertices only
        if pts.len() > MAX_WAYPOINTS {
            pts = ring.iter().map(|v| [v[0], 0.0, v[1]]).collect();
        }
        let mut p = Path::polyline(pts)?;
        p.closed = self.closed;
        Ok(p)
    }

    /// A circle of `k` vertices.
    fn circle(c: [f64; 2], r: f64, k: usize) -> Polyline {
        Polyline {
            vertices: (0..k)
                .map(|i| {
                    let a = 2.0 * PI * i as f64 / k as f64;
                    [c[0] + r * a.cos(), c[1] + r * a.sin()]
                })
                .collect(),
            closed: true,
        }
    }
}

/// Whether the disc of centre `c` and radius `r` lies in one region of the
/// section: the solution count is the same on a dense polar sampling (12
/// rings × 48 angles), so no singular curve crosses it.
pub fn disc_in_one_region(man: &Manipulator, c: [f64; 2], r: f64) -> bool {
    let n0 = crate::ik::solution_count(man, c[0], c[1]);
    (1..=12).all(|i| {
        let rr = r * i as f64 / 12.0;
        (0..48).all(|k| {
            let a = 2.0 * PI * k as f64 / 48.0;
            crate::ik::solution_count(man, c[0] + rr * a.cos(), c[1] + rr * a.sin()) == n0
        })
    })
}

/// The preset path of an analysed manipulator, or why there is none (a
/// sentence).
///
/// * [`Preset::AroundCusp`]: a 32-gon centred on a cusp, of radius
///   8 %, 5 %, 3 % or 2 % of ρmax (the largest enclosing no other cusp and
///   no node), the first along which a branch returns as another posture;
/// * [`Preset::ThroughNode`]: a vertical segment of length 0.3·ρmax
///   through the first node;
/// * [`Preset::NoCusp`]: a 32-gon of radius 5 % of ρmax (or less) in one
///   region, the 4-solution region when there is one.
pub fn preset(a: &crate::topology::Analysis, p: Preset) -> std::result::Result<Polyline, String> {
    let man = &a.manipulator;
    let rm = man.rho_max();
    match p {
        Preset::AroundCusp => {
            if a.cusps.is_empty() {
                return Err("this manipulator has no cusp (it is not cuspidal)".into());
            }
            // the largest radius that encloses one cusp and no node
            let near = |p: [f64; 2], q: [f64; 2], r: f64| (p[0] - q[0]).hypot(p[1] - q[1]) < r;
            for f in [0.08, 0.05, 0.03, 0.02] {
                for c in &a.cusps {
                    let r = (f * rm).min(0.9 * c.point[0]);
                    let others = a
                        .cusps
                        .iter()
                        .filter(|k| near(k.point, c.point, 1.2 * r))
                        .count();
                    if r <= 0.0
                        || others > 1
                        || a.nodes.iter().any(|n| near(n.point, c.point, 1.2 * r))
                    {
                        continue;
                    }
                    let poly = Polyline::circle(c.point, r, 32);
                    let Ok(path) = poly.path(120) else { continue };
                    if track(man, &a.aspect_map, &path).changes_posture() {
                        return Ok(poly);
                    }
                }
            }
            let c = a.cusps[0].point;
            Ok(Polyline::circle(c, (0.03 * rm).min(0.9 * c[0]), 32))
        }
        Preset::ThroughNode => {
            let Some(n) = a.nodes.first() else {
                return Err("this manipulator has no node".into());
            };
            // the direction whose ends see the most solutions, starting
            // in the workspace when one does
            let h = 0.1 * rm;
            let c = n.point;
            let mut best: Option<((usize, usize), Polyline)> = None;
            for k in 0..8 {
                let a = PI * k as f64 / 8.0;
                for sgn in [1.0, -1.0] {
                    let (dx, dz) = (sgn * h * a.sin(), sgn * h * a.cos());
                    let (s, e) = ([c[0] - dx, c[1] - dz], [c[0] + dx, c[1] + dz]);
                    if s[0] < 0.0 || e[0] < 0.0 {
                        continue;
                    }
                    let ns = crate::ik::solution_count(man, s[0], s[1]);
                    let ne = crate::ik::solution_count(man, e[0], e[1]);
                    let score = (ns + ne, ns);
                    if best.as_ref().is_none_or(|b| score > b.0) {
                        let poly = Polyline {
                            vertices: vec![s, e],
                            closed: false,
                        };
                        best = Some((score, poly));
                    }
                }
            }
            best.map(|b| b.1)
                .ok_or_else(|| "the node is too close to the axis for a segment".into())
        }
        Preset::NoCusp => {
            let mut best: Option<(usize, [f64; 2], f64)> = None;
            for f in [0.05, 0.03, 0.015] {
                let r = f * rm;
                for i in 1..16 {
                    for j in 0..16 {
                        let c = [rm * i as f64 / 16.0, rm * (j as f64 - 7.5) / 8.0];
                        if c[0] - r <= 0.0 || c[0].hypot(c[1]) + r >= rm {
                            continue;
                        }
                        let n = crate::ik::solution_count(man, c[0], c[1]);
                        if n == 0 || best.is_some_and(|b| b.0 >= n) {
                            continue;
                        }
                        if disc_in_one_region(man, c, r) {
                            best = Some((n, c, r));
                        }
                    }
                }
                if best.is_some() {
                    break;
                }
            }
            best.map(|(_, c, r)| Polyline::circle(c, r, 32))
                .ok_or_else(|| "no disc of one region was found".to_string())
        }
    }
}
