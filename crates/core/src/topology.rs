//! The geometric analysis of one manipulator: cusps, nodes, aspects, regions.
//!
//! * **Cusps** are the zeros of `F''(θ0)` along each branch and **nodes** the
//!   zeros of the discriminant `Δ` of the remaining quadratic (see
//!   [`crate::singular::features`]): roots of their defining equations, bracketed on an
//!   adaptive sampling of the branch and polished to machine precision. Each
//!   node is met by two passes, which are paired by their common image
//!   point. Convention (docs/model.md §5): the images `Q± = (ρ(±β), 0)` of the m = 0
//!   lines count as one node each when the singular curves pass through them
//!   twice.
//! * **Aspects** come from [`crate::singular::aspects`], regions from
//!   [`crate::singular::regions`].
//!
//! `r2 = 0` is evaluated as the limit `r2 → 0⁺` (see
//! [`crate::singular::R2_FLOOR`]); such a manipulator is reported non-generic.

use crate::kinematics::axis2_lines;
use crate::kinematics::planar;
use crate::params::Manipulator;
use crate::singular::aspects::AspectMap;
use crate::singular::features::{half_branch, half_branch_with, Feature, HalfBranch};
use crate::singular::regions::{pieces, Region, Sweep};
use crate::singular::{crossings_with_line, engine_manipulator, image, Branch, SampledBranch};
use serde::Serialize;
use std::f64::consts::PI;

/// Image chord limit (× ρmax) of the branch sampling for
/// [`Analysis::prop4_only`] (the full analysis samples at 0.01; the joint
/// step limit, which brackets the cusps and nodes, is the same).
const PROP4_CHORD: f64 = 0.02;

/// Equal-z parts of a piece's quadrature for [`Analysis::prop4_only`] (the
/// full analysis: 8; with 2 the area ratio stays within 3.4e-6 of the full
/// analysis on the test manipulators, r2 = 0 included — the same as with 4).
pub(crate) const PROP4_PARTS: usize = 2;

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
    /// The aspects as a labelling of the joint torus.
    pub aspect_map: AspectMap,
    /// Singular branches pairwise disjoint in joint space.
    pub generic: bool,
    /// Sampled image curves, indexed by branch: `[WS2 (outer), WS1 (inner)]`.
    pub curves: [SampledBranch; 2],
    /// The z-sweep of the section.
    pub sweep: Sweep,
}

/// The summary reported by `classify` (docs/interfaces.md, `geometry`).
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
        let half = Branch::ALL.map(|b| half_branch(&man, b));
        let (cusps, crit, nodes) = features(&man, &half);
        let curves = Branch::ALL.map(|b| full_curve(b, &half[b.index()]));
        let aspect_map = AspectMap::new(&given);
        let (aspects, generic) = (aspect_map.count(), aspect_map.generic);
        let sweep = Sweep::new(&man, pieces(&man, &crit), &node_heights(&nodes));
        Analysis {
            manipulator: given,
            cusps,
            nodes,
            aspects,
            aspect_map,
            generic: generic && given.r2 > 0.0,
            curves,
            sweep,
        }
    }

    /// The sweep of `z >= 0` of the manipulator (the full analysis's
    /// cusps, nodes and pieces, no aspects or regions): what the
    /// proportions integrate (see [`crate::indices::proportions_of`]).
    pub fn upper_sweep(man: &Manipulator) -> Sweep {
        let man = engine_manipulator(man);
        upper_sweep_of(&man, &Branch::ALL.map(|b| half_branch(&man, b)))
    }

    /// The 4-solution area ratio alone, `prop4` of
    /// [`crate::indices::Proportions`] (what the area-ratio maps need): the
    /// same cusps, nodes and z-monotone pieces as [`Analysis::new`], but the
    /// sweep of `z >= 0` only (the section is symmetric in z), no aspects,
    /// no regions, and only the pieces that bound 4-solution intervals
    /// integrated, each segment to `tol·ρmax²`; the branches sampled with
    /// image chords of 0.02·ρmax (the joint-step limit that brackets the
    /// cusps and nodes unchanged) and each piece cut into 2 equal z-parts.
    pub fn prop4_only(man: &Manipulator, tol: f64) -> f64 {
        let rm = man.rho_max(); // of the manipulator given, as in `proportions`
        let man = engine_manipulator(man);
        let half = Branch::ALL.map(|b| half_branch_with(&man, b, PROP4_CHORD));
        let (integrals, _) = upper_sweep_of(&man, &half).integrals_from(tol, 4, PROP4_PARTS);
        integrals.area4 / (PI * rm * rm / 4.0)
    }

    /// The sweep of `z >= 0` with the branches sampled as coarsely as
    /// [`Analysis::prop4_only`] samples them (image chords of 0.02·ρmax):
    /// what [`crate::indices::proportions_search`] integrates.
    pub fn upper_sweep_coarse(man: &Manipulator) -> Sweep {
        let man = engine_manipulator(man);
        let half = Branch::ALL.map(|b| half_branch_with(&man, b, PROP4_CHORD));
        upper_sweep_of(&man, &half)
    }

    /// Regions of the sweep.
    pub fn regions(&self) -> &[Region] {
        &self.sweep.regions
    }

    /// The summary of docs/interfaces.md.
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

/// The features of the sampled half branches: cusps, the z-critical
/// parameters of each branch (the ends of the sweep's pieces) and nodes.
fn features(man: &Manipulator, half: &[HalfBranch; 2]) -> (Vec<Cusp>, [Vec<f64>; 2], Vec<Node>) {
    let cusps = find_cusps(man, half);
    let crit = Branch::ALL.map(|b| z_critical(man, &half[b.index()], &cusps));
    let nodes = find_nodes(man, half);
    (cusps, crit, nodes)
}

/// The heights of the nodes (extra critical heights of the sweep).
fn node_heights(nodes: &[Node]) -> Vec<f64> {
    nodes.iter().map(|n| n.point[1]).collect()
}

/// The sweep of `z >= 0` from the sampled half branches of the engine's
/// manipulator.
fn upper_sweep_of(man: &Manipulator, half: &[HalfBranch; 2]) -> Sweep {
    let (_, crit, nodes) = features(man, half);
    Sweep::upper_half(man, pieces(man, &crit), &node_heights(&nodes))
}

/// Cusps: zeros of `F''` along each branch in `(0, π)` and their mirrors.
fn find_cusps(man: &Manipulator, half: &[HalfBranch; 2]) -> Vec<Cusp> {
    let mut out = Vec::new();
    for h in half {
        let b = h.branch;
        for t2 in h.zeros(man, Feature::Cusp) {
            for t2 in [t2, -t2] {
                out.push(Cusp {
                    branch: b,
                    theta2: t2,
                    theta3: crate::math::angle::wrap(crate::singular::theta3_on(man, b, t2)),
                    point: image(man, b, t2),
                });
            }
        }
    }
    out.sort_by(|a, b| {
        a.point[1]
            .total_cmp(&b.point[1])
            .then(a.point[0].total_cmp(&b.point[0]))
    });
    out
}

/// θ2 in `(−π, π]` where `dz/dθ2 = 0` on branch `b` (horizontal tangents
/// and cusps), sorted: the ends of the z-monotone pieces of the sweep.
fn z_critical(man: &Manipulator, half: &HalfBranch, cusps: &[Cusp]) -> Vec<f64> {
    let b = half.branch;
    let mut pos: Vec<f64> = half.zeros(man, Feature::Dz);
    // the cusps are zeros of the velocity: use their exact parameters
    for c in cusps.iter().filter(|c| c.branch == b && c.theta2 > 0.0) {
        match pos.iter_mut().find(|t| (**t - c.theta2).abs() < 1e-9) {
            Some(t) => *t = c.theta2,
            None => pos.push(c.theta2),
        }
    }
    let mut all: Vec<f64> = pos.iter().flat_map(|&t| [t, -t]).collect();
    all.sort_by(f64::total_cmp);
    all.dedup_by(|a, b| (*a - *b).abs() < 1e-13);
    all
}

/// Nodes: zeros of `Δ` along each branch (one per pass), their mirrors,
/// paired by image point (never with their own mirror), each pair polished
/// by Newton on `γ_a(t) = γ_b(s)`; then the m = 0 convention.
fn find_nodes(man: &Manipulator, half: &[HalfBranch; 2]) -> Vec<Node> {
    let scale = man.rho_max();
    // (branch, θ2, image point)
    let mut passes: Vec<(Branch, f64, [f64; 2])> = Vec::new();
    for h in half {
        let b = h.branch;
        for t2 in h.zeros(man, Feature::Node) {
            for t2 in [t2, -t2] {
                passes.push((b, t2, image(man, b, t2)));
            }
        }
    }
    let dist = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
    let mut found: Vec<Node> = Vec::new();
    let mut used = vec![false; passes.len()];
    for i in 0..passes.len() {
        if used[i] {
            continue;
        }
        let (bi, ti, pi) = passes[i];
        let mirror = |j: usize| passes[j].0 == bi && (passes[j].1 + ti).abs() < 1e-12;
        let best = (0..passes.len())
            .filter(|&j| j != i && !used[j] && !mirror(j))
            .min_by(|&a, &b| dist(pi, passes[a].2).total_cmp(&dist(pi, passes[b].2)));
        let Some(j) = best else { continue };
        let (bj, tj, pj) = passes[j];
        if dist(pi, pj) > 1e-3 * scale {
            continue;
        }
        used[i] = true;
        used[j] = true;
        let p = match refine_node(man, bi, bj, ti, tj) {
            Some((t, _)) => image(man, bi, t),
            None => [0.5 * (pi[0] + pj[0]), 0.5 * (pi[1] + pj[1])],
        };
        found.push(Node {
            point: p,
            axis2: false,
        });
    }
    // The m = 0 convention: a point Q_β passed twice is one node.
    for beta in axis2_lines(man) {
        let passes = crossings_with_line(man, beta);
        if passes.len() >= 2 {
            let q = planar(man, 0.0, beta);
            let p = [q.rho(), 0.0];
            // (Δ does not vanish at Q: the two passes share the double root
            // β there; a crossing node that tends to Q as r2 → 0 stays a
            // separate node)
            found.push(Node {
                point: p,
                axis2: true,
            });
        }
    }
    found.sort_by(|a, b| {
        a.point[1]
            .total_cmp(&b.point[1])
            .then(a.point[0].total_cmp(&b.point[0]))
    });
    found
}

/// Newton on `γ_a(t) − γ_b(s) = 0` from `(t, s)`, steps clamped to 0.05 rad.
fn refine_node(
    man: &Manipulator,
    ba: Branch,
    bb: Branch,
    mut t: f64,
    mut s: f64,
) -> Option<(f64, f64)> {
    let scale = man.rho_max();
    for _ in 0..60 {
        let pa = image(man, ba, t);
        let pb = image(man, bb, s);
        let f = [pa[0] - pb[0], pa[1] - pb[1]];
        if f[0].abs() + f[1].abs() <= 4.0 * f64::EPSILON * scale {
            return Some((t, s));
        }
        let va = crate::singular::image_velocity(man, ba, t);
        let vb = crate::singular::image_velocity(man, bb, s);
        // J = [va, −vb]
        let det = -va[0] * vb[1] + vb[0] * va[1];
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let dt = (-f[0] * vb[1] + vb[0] * f[1]) / det;
        let ds = (va[0] * f[1] - va[1] * f[0]) / det;
        t -= dt.clamp(-0.05, 0.05);
        s -= ds.clamp(-0.05, 0.05);
    }
    let pa = image(man, ba, t);
    let pb = image(man, bb, s);
    ((pa[0] - pb[0]).abs() + (pa[1] - pb[1]).abs() < 1e-12 * scale).then_some((t, s))
}

/// The whole closed image curve of branch `b` for drawing, θ2 from −π to π,
/// from the half samples and their mirrors.
fn full_curve(b: Branch, half: &HalfBranch) -> SampledBranch {
    // the mirror z → −z of the half for θ2 ∈ [−π, 0]
    let mut theta2: Vec<f64> = half.t.iter().rev().map(|&t| -t).collect();
    theta2.extend(half.t.iter().skip(1).copied());
    if let Some(first) = theta2.first_mut() {
        *first = -PI;
    }
    let mut points: Vec<[f64; 2]> = half.points.iter().rev().map(|p| [p[0], -p[1]]).collect();
    points.extend(half.points.iter().skip(1).copied());
    SampledBranch {
        branch: b,
        theta2,
        points,
    }
}

/// Convenience: the geometry summary of docs/interfaces.md of a manipulator.
pub fn geometry(man: &Manipulator) -> Geometry {
    Analysis::new(man).geometry()
}
