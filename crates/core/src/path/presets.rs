//! The path lab's polylines in the half-plane `(ρ, z)` and its presets: a
//! loop around a cusp, a segment through a node, a loop in one region.

use super::track::track;
use super::waypoints::Path;
use super::MAX_WAYPOINTS;
use crate::error::{Error, Result};
use crate::params::Manipulator;
use std::f64::consts::PI;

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
    /// The name used by the front ends and in URLs (`cusp`, `node`, `free`).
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
    disc_in_one_region_by(
        &|rho, z| crate::kinematics::ik::solution_count(man, rho, z),
        c,
        r,
    )
}

/// [`disc_in_one_region`] for the solution count `count(ρ, z)`.
fn disc_in_one_region_by(count: &dyn Fn(f64, f64) -> usize, c: [f64; 2], r: f64) -> bool {
    let n0 = count(c[0], c[1]);
    (1..=12).all(|i| {
        let rr = r * i as f64 / 12.0;
        (0..48).all(|k| {
            let a = 2.0 * PI * k as f64 / 48.0;
            count(c[0] + rr * a.cos(), c[1] + rr * a.sin()) == n0
        })
    })
}

/// What a preset needs of a robot: its cusps and nodes in the section, its
/// reach `ρmax`, its solution count at a section point, and whether a
/// closed path makes it change posture.
pub struct PresetSite<'a> {
    /// The cusps' section points.
    pub cusps: Vec<[f64; 2]>,
    /// The nodes' section points.
    pub nodes: Vec<[f64; 2]>,
    /// The radius of the smallest sphere about the base holding the workspace.
    pub rho_max: f64,
    /// The number of inverse solutions at `(ρ, z)`.
    pub count: &'a dyn Fn(f64, f64) -> usize,
    /// Whether some branch along the path returns as another posture.
    pub changes: &'a dyn Fn(&Path) -> bool,
}

/// The preset path of an analysed manipulator, or why there is none
/// ([`Error::NoPreset`], a sentence): [`preset_at`] with the family's
/// closed forms.
pub fn preset(a: &crate::topology::Analysis, p: Preset) -> Result<Polyline> {
    let man = &a.manipulator;
    let count = |rho, z| crate::kinematics::ik::solution_count(man, rho, z);
    let changes = |path: &Path| track(man, &a.aspect_map, path).changes_posture();
    preset_at(
        &PresetSite {
            cusps: a.cusps.iter().map(|c| c.point).collect(),
            nodes: a.nodes.iter().map(|n| n.point).collect(),
            rho_max: man.rho_max(),
            count: &count,
            changes: &changes,
        },
        p,
    )
}

/// The preset path of any robot from its general analysis `g` and its
/// aspects' labels on the torus (`label(θ2, θ3)`): [`preset_at`], each
/// posture change tracked by the general chain. For a robot of the family
/// it is [`preset`]'s.
pub fn preset_robot(
    r: &crate::Robot,
    g: &crate::general::GeneralGeometry,
    label: &dyn Fn(f64, f64) -> usize,
    p: Preset,
) -> Result<Polyline> {
    if let Some(man) = r.as_family() {
        return preset(&crate::topology::Analysis::new(&man), p);
    }
    let count = |rho, z| crate::general::ik::solution_count(r, rho, z);
    let changes = |path: &Path| super::track::track_chain(r, label, path).changes_posture();
    preset_at(
        &PresetSite {
            cusps: g.cusp_points.clone(),
            nodes: g.node_points.clone(),
            rho_max: crate::general::indices::rho_max(r),
            count: &count,
            changes: &changes,
        },
        p,
    )
}

/// The preset path at a robot's site, or why there is none
/// ([`Error::NoPreset`], a sentence).
///
/// * [`Preset::AroundCusp`]: a 32-gon centred on a cusp, of radius
///   8 %, 5 %, 3 % or 2 % of ρmax (the largest enclosing no other cusp and
///   no node), the first along which a branch returns as another posture;
/// * [`Preset::ThroughNode`]: a vertical segment of length 0.3·ρmax
///   through the first node;
/// * [`Preset::NoCusp`]: a 32-gon of radius 5 % of ρmax (or less) in one
///   region, the 4-solution region when there is one.
pub fn preset_at(site: &PresetSite, p: Preset) -> Result<Polyline> {
    let rm = site.rho_max;
    let count = site.count;
    match p {
        Preset::AroundCusp => {
            if site.cusps.is_empty() {
                return Err(Error::NoPreset(
                    "this manipulator has no cusp (it is not cuspidal)".into(),
                ));
            }
            // the largest radius that encloses one cusp and no node
            let near = |p: [f64; 2], q: [f64; 2], r: f64| (p[0] - q[0]).hypot(p[1] - q[1]) < r;
            for f in [0.08, 0.05, 0.03, 0.02] {
                for c in &site.cusps {
                    let r = (f * rm).min(0.9 * c[0]);
                    let others = site.cusps.iter().filter(|k| near(**k, *c, 1.2 * r)).count();
                    if r <= 0.0 || others > 1 || site.nodes.iter().any(|n| near(*n, *c, 1.2 * r)) {
                        continue;
                    }
                    let poly = Polyline::circle(*c, r, 32);
                    let Ok(path) = poly.path(120) else { continue };
                    if (site.changes)(&path) {
                        return Ok(poly);
                    }
                }
            }
            let c = site.cusps[0];
            Ok(Polyline::circle(c, (0.03 * rm).min(0.9 * c[0]), 32))
        }
        Preset::ThroughNode => {
            let Some(&n) = site.nodes.first() else {
                return Err(Error::NoPreset("this manipulator has no node".into()));
            };
            // the direction whose ends see the most solutions, starting
            // in the workspace when one does
            let h = 0.1 * rm;
            let c = n;
            let mut best: Option<((usize, usize), Polyline)> = None;
            for k in 0..8 {
                let a = PI * k as f64 / 8.0;
                for sgn in [1.0, -1.0] {
                    let (dx, dz) = (sgn * h * a.sin(), sgn * h * a.cos());
                    let (s, e) = ([c[0] - dx, c[1] - dz], [c[0] + dx, c[1] + dz]);
                    if s[0] < 0.0 || e[0] < 0.0 {
                        continue;
                    }
                    let ns = count(s[0], s[1]);
                    let ne = count(e[0], e[1]);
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
            best.map(|b| b.1).ok_or_else(|| {
                Error::NoPreset("the node is too close to the axis for a segment".into())
            })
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
                        let n = count(c[0], c[1]);
                        if n == 0 || best.is_some_and(|b| b.0 >= n) {
                            continue;
                        }
                        if disc_in_one_region_by(count, c, r) {
                            best = Some((n, c, r));
                        }
                    }
                }
                if best.is_some() {
                    break;
                }
            }
            best.map(|(_, c, r)| Polyline::circle(c, r, 32))
                .ok_or_else(|| Error::NoPreset("no disc of one region was found".into()))
        }
    }
}
