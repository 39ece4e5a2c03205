//! Any 3R positioning robot ([`Robot`]): forward and inverse kinematics,
//! the singular curves with their cusps and nodes, the aspects and the
//! section's regions by number of solutions (docs/model.md §8).
//!
//! The orthogonal family keeps its closed forms: [`analyse`] answers with
//! the family's analysis when the robot is exactly one of the family
//! ([`Robot::as_family`]), and with the sampled general analysis otherwise.
//! Near the family the two agree (tested).
//!
//! **The m = 0 lines.** When `d3 ≤ d4` the family's end point reaches
//! axis 2 along two whole lines of the torus (`u = v = 0`), each mapped to
//! one section point that the family counts as a node; so does any robot
//! with `α3 = ±90°`, `r3 = 0` ([`Robot::axis2_lines`]), whose curves are
//! then traced on `det J / u` (see [`singular`]) — the family's counts are
//! found (tested for `d3 < d4` too). Any other twist or offset (`v ≠ 0`)
//! opens each line into a curve hugging it, whose image is a small closed
//! curve about that point: the sampled analysis then counts what it finds
//! there, which need not be the family's node.
//!
//! **Cuspidal** means having a cusp (for a generic robot, the existence of
//! a cusp point is necessary and sufficient for the robot to change
//! posture without meeting a singularity). For a non-generic robot
//! (`generic` false: two singular curves touch or cross in joint space) the
//! counts are reported as found and may change under any perturbation.

pub mod ik;
pub mod indices;
pub mod kinematics;
pub mod kinv;
pub mod nearest;
pub mod regions;
pub mod singular;

pub use kinematics::{det_j, forward, jacobian, section_point};

use crate::robot::Robot;
use serde::Serialize;
use singular::CuspPoint;

/// Grid of the torus for the curves and the aspects (per side).
pub const TORUS_GRID: usize = 256;
/// Grid of the half-section for the regions (ρ cells; z has twice as many).
pub const SECTION_GRID: usize = 120;

/// What the analysis of a robot finds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GeneralGeometry {
    /// Number of cusps of the section.
    pub cusps: usize,
    /// Number of nodes (ρ > 0).
    pub nodes: usize,
    /// The cusps' section points `[ρ, z]`.
    pub cusp_points: Vec<[f64; 2]>,
    /// The nodes' section points `[ρ, z]`.
    pub node_points: Vec<[f64; 2]>,
    /// Number of aspects (connected regions of the torus off the singular
    /// set; where the end reaches axis 2 the lines `u = 0` bound them too).
    pub aspects: usize,
    /// The section's regions: `[toroidal cavities, 2-solution,
    /// 4-solution]` connected regions (the family's triplet).
    pub regions: [usize; 3],
    /// Some point has 4 solutions.
    pub four_solution_region: bool,
    /// A toroidal cavity: an unreachable region enclosed by the workspace,
    /// away from axis 1.
    pub cavity: bool,
    /// An unreachable region enclosed by the workspace touching axis 1, as
    /// the section grid sees it (where the workspace touches the axis at
    /// isolated heights the grid may close or open it: not reported by the
    /// CLI, not compared with the family's).
    pub axial_void: bool,
    /// The most solutions a point has (2 or 4).
    pub max_solutions: usize,
    /// The singular curves are smooth and apart (no point where the
    /// gradient of det J — of `det J / u` where the end reaches axis 2 —
    /// vanishes on them).
    pub generic: bool,
    /// Cuspidal: has a cusp.
    pub cuspidal: bool,
}

/// The general analysis of `r` (sampled; see the module doc of
/// [`singular`] for the methods and the grids' sizes).
pub fn analyse(r: &Robot) -> GeneralGeometry {
    if let Some(man) = r.as_family() {
        return of_family(&man);
    }
    sampled(r)
}

/// The family's exact analysis in the general terms.
fn of_family(man: &crate::Manipulator) -> GeneralGeometry {
    let g = crate::topology::geometry(man);
    GeneralGeometry {
        cusps: g.cusps,
        nodes: g.nodes,
        cusp_points: g.cusp_points.clone(),
        node_points: g.node_points.clone(),
        aspects: g.aspects,
        regions: [g.regions.cavities, g.regions.two, g.regions.four],
        four_solution_region: g.four_solution_region,
        cavity: g.cavity,
        axial_void: g.axial_void,
        max_solutions: if g.four_solution_region { 4 } else { 2 },
        generic: g.generic,
        cuspidal: g.cusps > 0,
    }
}

/// What a class map asks of a robot outside the family: the counts of
/// [`GeneralGeometry`] that make its class, without the aspects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SectionClass {
    /// Cusps of the section.
    pub cusps: usize,
    /// Nodes (ρ > 0).
    pub nodes: usize,
    /// The most solutions a point has.
    pub max_solutions: usize,
    /// A toroidal cavity.
    pub cavity: bool,
}

/// The cusps, nodes, most solutions and cavity of `r` by the sampled
/// analysis — the same numbers as [`sampled`], a third faster (the aspects
/// are not counted).
pub fn section_class(r: &Robot) -> SectionClass {
    let curves = singular::curves(r, TORUS_GRID);
    let cusps = singular::cusps_by_turning(r, &curves);
    let nodes = singular::nodes(r, &curves, &cusps).len();
    let (regions, counts) = regions::section_regions(r, &curves);
    SectionClass {
        cusps: cusps.len(),
        nodes,
        max_solutions: counts.iter().copied().max().unwrap_or(0),
        cavity: regions.3,
    }
}

/// What a small drawing of a robot's section shows: the images of its
/// singular curves (`[ρ, z]` polylines), its cusps and nodes, and `ρmax` —
/// by the family's closed forms for a robot of the family (the counts of
/// [`analyse`]), else by the sampled analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionSketch {
    /// The images, each a polyline (closed ones end where they start).
    pub images: Vec<Vec<[f64; 2]>>,
    /// The cusps' section points.
    pub cusps: Vec<[f64; 2]>,
    /// The nodes' section points.
    pub nodes: Vec<[f64; 2]>,
    /// The radius of the smallest sphere about the base holding the workspace.
    pub rho_max: f64,
}

/// The [`SectionSketch`] of `r`.
pub fn section_sketch(r: &Robot) -> SectionSketch {
    if let Some(m) = r.as_family() {
        let a = crate::topology::Analysis::new(&m);
        return SectionSketch {
            images: a.curves.iter().map(|c| c.points.clone()).collect(),
            cusps: a.cusps.iter().map(|c| c.point).collect(),
            nodes: a.nodes.iter().map(|n| n.point).collect(),
            rho_max: m.rho_max(),
        };
    }
    let curves = singular::curves(r, TORUS_GRID);
    let cusps = singular::cusps_by_turning(r, &curves);
    let nodes = singular::nodes(r, &curves, &cusps);
    SectionSketch {
        images: curves
            .iter()
            .map(|c| c.image.iter().chain(c.image.first()).copied().collect())
            .collect(),
        cusps: cusps.iter().map(|c| c.point).collect(),
        nodes,
        rho_max: indices::rho_max(r),
    }
}

/// The sampled analysis of any robot (the family's too, for the tests).
pub fn sampled(r: &Robot) -> GeneralGeometry {
    let curves = singular::curves(r, TORUS_GRID);
    // the lines where the end is on axis 2 bound aspects too, and are not
    // among the curves
    let aspects = if r.reaches_axis2() {
        singular::AspectGrid::new(r, TORUS_GRID).count
    } else {
        singular::aspects_of_curves(&curves)
    };
    sampled_with(r, &curves, aspects)
}

/// [`sampled`] from the robot's curves ([`singular::curves`] on the
/// [`TORUS_GRID`]) and its number of aspects, already computed (a caller
/// that draws them too).
pub fn sampled_with(r: &Robot, curves: &[singular::Curve], aspects: usize) -> GeneralGeometry {
    let cusps: Vec<CuspPoint> = singular::cusps_by_turning(r, curves);
    let node_points = singular::nodes(r, curves, &cusps);
    let (regions, counts) = regions::section_regions(r, curves);
    let l = r.length_scale();
    // det J scales as L³; B = det J / u as L²
    let scale = if r.reaches_axis2() { l * l } else { l.powi(3) };
    let generic = curves.iter().all(|c| {
        c.joints.iter().all(|p| {
            let (_, g) = kinematics::curve_with_gradient(r, p[0], p[1]);
            g[0] * g[0] + g[1] * g[1] > (1e-6 * scale).powi(2)
        })
    });
    GeneralGeometry {
        cusps: cusps.len(),
        nodes: node_points.len(),
        cusp_points: cusps.iter().map(|c| c.point).collect(),
        node_points,
        aspects,
        regions: [regions.0, regions.1, regions.2],
        four_solution_region: counts.contains(&4),
        cavity: regions.3,
        axial_void: regions.4,
        max_solutions: counts.iter().copied().max().unwrap_or(0),
        generic,
        cuspidal: !cusps.is_empty(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Manipulator;

    /// Family manipulators at least `margin` from every surface, with
    /// d3 > d4 (no m = 0 lines: see [`super`]'s note on them).
    fn family_away(margin: f64, n: usize) -> Vec<Manipulator> {
        family_where(margin, n, |m| m.d3() > m.d4())
    }

    /// Family manipulators at least `margin` from every surface for which
    /// `keep` holds.
    fn family_where(margin: f64, n: usize, keep: fn(&Manipulator) -> bool) -> Vec<Manipulator> {
        let mut out = Vec::new();
        let mut k = 0u32;
        while out.len() < n && k < 10_000 {
            k += 1;
            let f = |a: u32, m: u32| ((a * 7919) % m) as f64 / m as f64;
            let m = Manipulator::new(
                0.2 + 3.5 * f(k, 101),
                0.2 + 3.5 * f(k + 37, 89),
                0.1 + 2.0 * f(k + 11, 53),
            )
            .unwrap();
            if keep(&m) && crate::classify::nearest_surface(&m).distance() >= margin {
                out.push(m);
            }
        }
        out
    }

    /// Asserts that the two cusp methods find as many cusps, each turning
    /// cusp within 1 % of the length scale of a triple root; their number.
    fn both_methods_agree(r: &Robot) -> usize {
        let c = singular::curves(r, TORUS_GRID);
        let a = singular::cusps_by_turning(r, &c);
        let b = singular::cusps_by_triple_roots(r, &c);
        assert_eq!(a.len(), b.len(), "{r:?}");
        for p in &a {
            let close = b.iter().any(|q| {
                (p.point[0] - q.point[0]).hypot(p.point[1] - q.point[1]) < 1e-2 * r.length_scale()
            });
            assert!(close, "{r:?}: cusp {p:?} not found by the triple roots");
        }
        a.len()
    }

    #[test]
    fn the_two_cusp_methods_agree_on_random_robots() {
        let (mut cuspidal, mut total) = (0, 0);
        for r in kinematics::tests::robots(40) {
            let n = both_methods_agree(&r);
            cuspidal += usize::from(n > 0);
            total += n;
        }
        // both kinds among the robots, and cusps to compare
        assert!(
            (5..40).contains(&cuspidal) && total >= 20,
            "{cuspidal} cuspidal, {total} cusps"
        );
    }

    /// Robots whose end point reaches axis 2 (`α3 = ±90°`, `r3 = 0`,
    /// `d4 > d3`, any α2): `det J` vanishes on whole lines θ3 = const, each
    /// mapped to one section point. Contouring `det J` itself, the turning
    /// method found 12–24 "cusps" there (noise along the lines and corners
    /// at their crossings) where the triple roots found 2–4.
    #[test]
    fn the_two_cusp_methods_agree_where_the_end_reaches_axis_2() {
        let mut total = 0;
        for r in kinematics::tests::robots(30) {
            let mut d3 = r.d3().min(2.0);
            if (d3 - 1.0).abs() < 0.1 {
                d3 += 0.2; // d3 = d2 is a crossing of the bracket's branches
            }
            let d4 = d3 * (1.1 + 0.4 * r.d4().fract());
            let a3 = if r.alpha3() > 0.0 { 0.5 } else { -0.5 } * std::f64::consts::PI;
            let r = Robot::new(r.alpha2(), a3, d3, d4, r.r2(), 0.0).unwrap();
            assert_eq!(r.axis2_lines().len(), 2, "{r:?}");
            total += both_methods_agree(&r);
        }
        assert!(total >= 10, "{total} cusps to compare");
    }

    #[test]
    fn the_curves_topology_counts_the_aspects_of_the_sign_grid() {
        let mut winding = 0;
        let robots = kinematics::tests::robots(40);
        let family = family_away(0.02, 15).into_iter().map(|m| Robot::family(&m));
        for r in robots.into_iter().chain(family) {
            let c = singular::curves(&r, TORUS_GRID);
            let grid = singular::aspects(&r, TORUS_GRID);
            assert_eq!(singular::aspects_of_curves(&c), grid, "{r:?}");
            winding += c.iter().filter(|c| singular::winding(c) != (0, 0)).count();
        }
        assert!(winding > 0, "curves that wind round the torus among them");
    }

    #[test]
    fn the_class_of_a_map_cell_is_the_full_analysiss() {
        for r in kinematics::tests::robots(30) {
            let (c, g) = (section_class(&r), sampled(&r));
            assert_eq!(
                (c.cusps, c.nodes, c.max_solutions, c.cavity),
                (g.cusps, g.nodes, g.max_solutions, g.cavity),
                "{r:?}"
            );
        }
    }

    #[test]
    fn on_the_family_the_sampled_analysis_finds_the_familys_counts() {
        for m in family_away(0.02, 25) {
            let g = crate::topology::geometry(&m);
            let a = sampled(&Robot::family(&m));
            assert_eq!(
                (a.cusps, a.nodes, a.aspects),
                (g.cusps, g.nodes, g.aspects),
                "{m:?}"
            );
            assert_eq!(a.four_solution_region, g.four_solution_region, "{m:?}");
            assert_eq!(a.cavity, g.cavity, "{m:?}");
        }
    }

    /// With d3 < d4 the family's end reaches axis 2 on the lines
    /// `θ3 = ±acos(−d3/d4)`: the closed forms (which factor `m` out and
    /// count each line's section point as a node) against the sampled
    /// analysis of `B = det J / u`.
    #[test]
    fn where_the_end_reaches_axis_2_the_sampled_analysis_finds_the_familys_counts() {
        let family = family_where(0.02, 25, |m| m.d3() < 0.97 * m.d4() && m.d3() > 0.1);
        assert_eq!(family.len(), 25);
        let mut cusps = 0;
        for m in family {
            let g = crate::topology::geometry(&m);
            let r = Robot::family(&m);
            assert_eq!(r.axis2_lines().len(), 2, "{m:?}");
            let a = sampled(&r);
            assert_eq!(
                (a.cusps, a.nodes, a.aspects),
                (g.cusps, g.nodes, g.aspects),
                "{m:?}"
            );
            assert_eq!(a.four_solution_region, g.four_solution_region, "{m:?}");
            assert_eq!(a.cavity, g.cavity, "{m:?}");
            cusps += a.cusps;
        }
        assert!(cusps >= 20, "{cusps} cusps");
    }

    #[test]
    fn near_the_family_the_counts_stay() {
        let mut n = 0;
        for (k, m) in family_away(0.02, 200).into_iter().enumerate() {
            let g = crate::topology::geometry(&m);
            let e = |j: usize| if (k + j).is_multiple_of(2) { 1.0 } else { -1.0 };
            let r = Robot::from_degrees(
                -90.0 + 0.01 * e(0),
                90.0 + 0.01 * e(1),
                m.d3(),
                m.d4(),
                m.r2(),
                1e-4 * e(2),
            )
            .unwrap();
            let a = analyse(&r);
            assert_eq!((a.cusps, a.nodes), (g.cusps, g.nodes), "{m:?} → {r:?}");
            n += 1;
        }
        assert_eq!(n, 200);
    }
}
