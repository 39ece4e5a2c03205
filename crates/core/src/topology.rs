//! The geometric analysis of one manipulator: cusps, nodes, aspects, regions.
//!
//! * **Cusps** are the zeros of the image velocity `γ'(θ2) = D·(1, f')` along
//!   a branch (three inverse solutions merge there). Found as zeros of
//!   `dz/dθ2` (or `dρ/dθ2`), refined by root bracketing to machine precision,
//!   at which the whole speed `|γ'|` is negligible (< 1e-4) against the speed
//!   1e-6 rad away — it grows linearly away from a cusp, while at a plain
//!   horizontal or vertical tangent it stays the same.
//! * **Nodes** are transversal crossings of the image curves (self and
//!   mutual), found on the adaptive polylines and refined by Newton on
//!   `γ_a(t) = γ_b(s)`. Convention (SPEC §3): the images `Q± = (ρ(±β), 0)` of
//!   the m = 0 lines count as one node each when the singular curves pass
//!   through them twice.
//! * **Aspects** come from [`crate::aspects`], regions from
//!   [`crate::regions`].
//!
//! `r2 = 0` is evaluated as the limit `r2 → 0⁺` (see
//! [`crate::singular::R2_FLOOR`]); such a manipulator is reported non-generic.

use crate::aspects::aspects;
use crate::kinematics::planar;
use crate::params::Manipulator;
use crate::regions::{pieces, z_critical_params, Region, Sweep};
use crate::singular::{
    axis2_lines, bracket_root, crossings_with_line, engine_manipulator, image, image_velocity,
    sample_branch, Branch, SampledBranch,
};
use serde::Serialize;

/// Number of uniform samples used to bracket the critical points of a branch.
pub const CRITICAL_SAMPLES: usize = 512;

/// A cusp of an image curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Cusp {
    /// Branch (0 = outer WS2, 1 = inner WS1).
    pub branch: Branch,
    /// θ2 of the cusp on its branch.
    pub theta2: f64,
    /// θ3 of the cusp.
    pub theta3: f64,
    /// Section point `(ρ, z)`.
    pub point: [f64; 2],
}

/// A node (crossing) of the image curves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Node {
    /// Section point `(ρ, z)`.
    pub point: [f64; 2],
    /// `true` for the image of an m = 0 line (end point on axis 2).
    pub axis2: bool,
}

/// Region triplet: (cavities, 2-solution regions, 4-solution regions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct RegionCounts {
    /// Toroidal cavities.
    pub cavities: usize,
    /// Regions with 2 inverse solutions.
    pub two: usize,
    /// Regions with 4 inverse solutions.
    pub four: usize,
}

/// Everything the geometric engine derives for one manipulator.
#[derive(Debug, Clone)]
pub struct Analysis {
    /// The manipulator analysed (as given; `r2 = 0` is evaluated at the floor).
    pub manipulator: Manipulator,
    /// Cusps, sorted by (z, ρ).
    pub cusps: Vec<Cusp>,
    /// Nodes, sorted by (z, ρ).
    pub nodes: Vec<Node>,
    /// Number of aspects.
    pub aspects: usize,
    /// Singular branches pairwise disjoint in joint space.
    pub generic: bool,
    /// Sampled image curves, indexed by branch: `[WS2 (outer), WS1 (inner)]`.
    pub curves: [SampledBranch; 2],
    /// The z-sweep of the section.
    pub sweep: Sweep,
}

/// The summary reported by `classify` (SPEC §5 `geometry`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Geometry {
    /// Number of cusps (half-plane ρ > 0, both signs of z).
    pub cusps: usize,
    /// Number of nodes (same convention).
    pub nodes: usize,
    /// Number of aspects.
    pub aspects: usize,
    /// A toroidal cavity exists.
    pub cavity: bool,
    /// An enclosed void touching the axis exists (not a torus).
    pub axial_void: bool,
    /// A 4-solution region exists (quaternary manipulator).
    pub four_solution_region: bool,
    /// Singular branches do not intersect in joint space.
    pub generic: bool,
    /// The region triplet.
    pub regions: RegionCounts,
    /// Cusp points `[ρ, z]`.
    pub cusp_points: Vec<[f64; 2]>,
    /// Node points `[ρ, z]`.
    pub node_points: Vec<[f64; 2]>,
}

impl Analysis {
    /// Runs the full geometric analysis.
    pub fn new(man: &Manipulator) -> Analysis {
        let given = *man;
        let man = engine_manipulator(man);
        // one parameter grid brackets both the z-critical points and the cusps
        let grid = crate::singular::parameter_grid(&man, CRITICAL_SAMPLES);
        let crit = [
            z_critical_params(&man, 0, &grid),
            z_critical_params(&man, 1, &grid),
        ];
        let cusps = find_cusps(&man, &crit, &grid);
        let curves = [
            sample_branch(&man, 0, 256, 4096),
            sample_branch(&man, 1, 256, 4096),
        ];
        let nodes = find_nodes(&man, &curves, &cusps);
        let (aspects, generic) = aspects(&given);
        let heights: Vec<f64> = nodes.iter().map(|n| n.point[1]).collect();
        let sweep = Sweep::new(&man, pieces(&man, &crit), &heights);
        Analysis {
            manipulator: given,
            cusps,
            nodes,
            aspects,
            generic: generic && given.r2 > 0.0,
            curves,
            sweep,
        }
    }

    /// Regions of the sweep.
    pub fn regions(&self) -> &[Region] {
        &self.sweep.regions
    }

    /// The summary of SPEC §5.
    pub fn geometry(&self) -> Geometry {
        let regs = self.regions();
        let counts = RegionCounts {
            cavities: regs.iter().filter(|r| r.is_cavity()).count(),
            two: regs.iter().filter(|r| r.count == 2).count(),
            four: regs.iter().filter(|r| r.count == 4).count(),
        };
        Geometry {
            cusps: self.cusps.len(),
            nodes: self.nodes.len(),
            aspects: self.aspects,
            cavity: counts.cavities > 0,
            axial_void: regs.iter().any(|r| r.is_axial_void()),
            four_solution_region: counts.four > 0,
            generic: self.generic,
            regions: counts,
            cusp_points: self.cusps.iter().map(|c| c.point).collect(),
            node_points: self.nodes.iter().map(|n| n.point).collect(),
        }
    }
}

fn find_cusps(man: &Manipulator, zcrit: &[Vec<f64>; 2], grid: &[f64]) -> Vec<Cusp> {
    let mut out: Vec<Cusp> = Vec::new();
    for (b, zc) in zcrit.iter().enumerate() {
        let speed = |t: f64| {
            let v = image_velocity(man, b, t);
            v[0].hypot(v[1])
        };
        // A cusp is a zero of the whole velocity: at a root of one component
        // the speed must be negligible against the speed a little way off
        // (which grows linearly away from a cusp), not merely small.
        let is_cusp = |t: f64| {
            let d = 1e-6;
            speed(t) < 1e-4 * speed(t - d).max(speed(t + d)).max(1e-300)
        };
        let mut cands: Vec<f64> = zc.iter().copied().filter(|&t| is_cusp(t)).collect();
        // zeros of dρ/dθ2 where dz/dθ2 also vanishes (cusps with a
        // horizontal tangent)
        let dr = |t: f64| image_velocity(man, b, t)[0];
        let mut prev_t = grid[0];
        let mut prev = dr(prev_t);
        for &t in &grid[1..] {
            let v = dr(t);
            if prev * v < 0.0 {
                let r = bracket_root(dr, prev_t, t);
                if is_cusp(r) {
                    cands.push(r);
                }
            }
            prev = v;
            prev_t = t;
        }
        for t in cands {
            let t = crate::ik::wrap(t);
            if out
                .iter()
                .any(|c| c.branch == b && crate::ik::angle_dist(c.theta2, t) < 1e-7)
            {
                continue;
            }
            let t3 = crate::ik::wrap(crate::singular::theta3_on(man, b, t));
            out.push(Cusp {
                branch: b,
                theta2: t,
                theta3: t3,
                point: image(man, b, t),
            });
        }
    }
    out.sort_by(|a, b| {
        a.point[1]
            .total_cmp(&b.point[1])
            .then(a.point[0].total_cmp(&b.point[0]))
    });
    out
}

fn seg_intersect(p: [f64; 2], q: [f64; 2], r: [f64; 2], s: [f64; 2]) -> Option<(f64, f64)> {
    let d1 = [q[0] - p[0], q[1] - p[1]];
    let d2 = [s[0] - r[0], s[1] - r[1]];
    let den = d1[0] * d2[1] - d1[1] * d2[0];
    if den == 0.0 {
        return None;
    }
    let w = [r[0] - p[0], r[1] - p[1]];
    let a = (w[0] * d2[1] - w[1] * d2[0]) / den;
    let b = (w[0] * d1[1] - w[1] * d1[0]) / den;
    if (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b) {
        Some((a, b))
    } else {
        None
    }
}

/// Newton on `γ_a(t) − γ_b(s) = 0`.
fn refine_node(
    man: &Manipulator,
    ba: Branch,
    bb: Branch,
    mut t: f64,
    mut s: f64,
) -> Option<(f64, f64)> {
    for _ in 0..50 {
        let pa = image(man, ba, t);
        let pb = image(man, bb, s);
        let f = [pa[0] - pb[0], pa[1] - pb[1]];
        if f[0].abs() + f[1].abs() < 1e-14 * (1.0 + pa[0].abs()) {
            return Some((t, s));
        }
        let va = image_velocity(man, ba, t);
        let vb = image_velocity(man, bb, s);
        // J = [va, −vb]
        let det = va[0] * (-vb[1]) - (-vb[0]) * va[1];
        if det.abs() < 1e-300 {
            return None;
        }
        let dt = (f[0] * (-vb[1]) - (-vb[0]) * f[1]) / det;
        let ds = (va[0] * f[1] - va[1] * f[0]) / det;
        t -= dt.clamp(-0.05, 0.05);
        s -= ds.clamp(-0.05, 0.05);
    }
    let pa = image(man, ba, t);
    let pb = image(man, bb, s);
    if (pa[0] - pb[0]).abs() + (pa[1] - pb[1]).abs() < 1e-10 * (1.0 + pa[0].abs()) {
        Some((t, s))
    } else {
        None
    }
}

fn find_nodes(man: &Manipulator, curves: &[SampledBranch; 2], cusps: &[Cusp]) -> Vec<Node> {
    let scale = man.rho_max();
    // Segments bucketed on a uniform grid.
    struct Seg {
        b: Branch,
        i: usize,
    }
    let segs: Vec<Seg> = curves
        .iter()
        .flat_map(|c| (0..c.points.len() - 1).map(move |i| Seg { b: c.branch, i }))
        .collect();
    let g = 48usize;
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for c in curves {
        for p in &c.points {
            x0 = x0.min(p[0]);
            x1 = x1.max(p[0]);
            y0 = y0.min(p[1]);
            y1 = y1.max(p[1]);
        }
    }
    let cw = ((x1 - x0) / g as f64).max(1e-12);
    let ch = ((y1 - y0) / g as f64).max(1e-12);
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); g * g];
    let cell = |v: f64, lo: f64, w: f64| (((v - lo) / w).floor().max(0.0) as usize).min(g - 1);
    for (k, s) in segs.iter().enumerate() {
        let p = curves[s.b].points[s.i];
        let q = curves[s.b].points[s.i + 1];
        let (ia, ib) = (cell(p[0].min(q[0]), x0, cw), cell(p[0].max(q[0]), x0, cw));
        let (ja, jb) = (cell(p[1].min(q[1]), y0, ch), cell(p[1].max(q[1]), y0, ch));
        for i in ia..=ib {
            for j in ja..=jb {
                grid[i + g * j].push(k);
            }
        }
    }
    let mut found: Vec<Node> = Vec::new();
    let push = |found: &mut Vec<Node>, p: [f64; 2], axis2: bool| {
        if let Some(n) = found
            .iter_mut()
            .find(|n| (n.point[0] - p[0]).abs() + (n.point[1] - p[1]).abs() < 1e-7 * scale)
        {
            n.axis2 |= axis2;
        } else {
            found.push(Node { point: p, axis2 });
        }
    };
    let nseg = |b: Branch| curves[b].points.len() - 1;
    for bucket in &grid {
        for (u, &ka) in bucket.iter().enumerate() {
            for &kb in &bucket[u + 1..] {
                let (sa, sb) = (&segs[ka], &segs[kb]);
                if sa.b == sb.b {
                    let n = nseg(sa.b);
                    let d = sa.i.abs_diff(sb.i);
                    if d <= 1 || d >= n - 1 {
                        continue;
                    }
                }
                let ca = &curves[sa.b];
                let cb = &curves[sb.b];
                let Some((a, b)) = seg_intersect(
                    ca.points[sa.i],
                    ca.points[sa.i + 1],
                    cb.points[sb.i],
                    cb.points[sb.i + 1],
                ) else {
                    continue;
                };
                let t = ca.theta2[sa.i] + a * (ca.theta2[sa.i + 1] - ca.theta2[sa.i]);
                let s = cb.theta2[sb.i] + b * (cb.theta2[sb.i + 1] - cb.theta2[sb.i]);
                let Some((t, s)) = refine_node(man, sa.b, sb.b, t, s) else {
                    continue;
                };
                if sa.b == sb.b && crate::ik::angle_dist(t, s) < 1e-6 {
                    continue; // converged onto a cusp, not a crossing
                }
                let p = image(man, sa.b, t);
                if cusps
                    .iter()
                    .any(|c| (c.point[0] - p[0]).abs() + (c.point[1] - p[1]).abs() < 1e-7 * scale)
                {
                    continue;
                }
                // transversality: the two tangents must not be parallel
                let va = image_velocity(man, sa.b, t);
                let vb = image_velocity(man, sb.b, s);
                let cross = va[0] * vb[1] - va[1] * vb[0];
                if cross.abs() < 1e-9 * va[0].hypot(va[1]) * vb[0].hypot(vb[1]) {
                    continue;
                }
                push(&mut found, p, false);
            }
        }
    }
    // The m = 0 convention: a point Q_β passed twice is one node.
    for beta in axis2_lines(man) {
        let passes = crossings_with_line(man, beta);
        if passes.len() >= 2 {
            let p = planar(man, 0.0, beta);
            push(&mut found, [p.rho(), 0.0], true);
        }
    }
    found.sort_by(|a, b| {
        a.point[1]
            .total_cmp(&b.point[1])
            .then(a.point[0].total_cmp(&b.point[0]))
    });
    found
}

/// Convenience: the SPEC §5 geometry summary of a manipulator.
pub fn geometry(man: &Manipulator) -> Geometry {
    Analysis::new(man).geometry()
}
