//! A design outside the paper's family: a [`Query`] with [`Twists`] other
//! than the family's, every design the robot `(α2, α3, r3)` of the study
//! with its own `(d3, d4, r2)`.
//!
//! - **Class** (cuspidal, cavity, axial void) by the sampled analysis of
//!   any 3R ([`crate::general`]): the cusps of the singular curves' images
//!   and the regions of the section. There is no topology WT and no
//!   `margin` (the family's surfaces) outside the family.
//! - **Robustness.** A design on the boundary between two classes belongs
//!   to neither. The family measures its distance to the surfaces; here a
//!   design's constrained class (the parts of it the query asks for) must
//!   also be that of its six neighbours at a relative change of
//!   [`NEIGHBOUR`] in d3, d4 and r2 ([`class_holds_nearby`]), checked on
//!   each reported design (six analyses: during the search it would
//!   quadruple the cost); one that fails is moved 0.2 % inward (see
//!   `nudged`) or, when no move holds, dropped from the front.
//! - **Indices** as within joint stops ([`super::within`]), over the whole
//!   torus when the study has none: K⁻¹ by [`crate::general::kinv::kinv_stats`]
//!   (to 1e-4), the proportions by the counts of solutions on a grid of
//!   the half-section (80 × 160 cells during the search, the full grid for
//!   a reported design).
//! - **Task disc**: its centre has 2 (`four`: 4) solutions, no singular
//!   curve's image (nor its mirror across axis 1) comes nearer the centre
//!   than the radius, and every sample point of the disc is reached
//!   ([`super::within::disc_reached`]).

use super::evaluation::{bounds_hold, cuspidal_may_hold, Evaluation};
use super::query::{Objective, Query, TaskDisc, Twists};
use crate::general::singular::{self, Curve};
use crate::general::{regions, TORUS_GRID};
use crate::robot::Robot;

/// The relative change of each length at which a design's class must
/// still hold (the family's smallest margin, [`super::query::DEFAULT_MIN_MARGIN`]).
pub const NEIGHBOUR: f64 = super::query::DEFAULT_MIN_MARGIN;

/// What a study can constrain of a robot's class.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Class {
    /// Has a cusp.
    pub cuspidal: bool,
    /// Has a toroidal cavity.
    pub cavity: bool,
    /// Has an enclosed void on axis 1.
    pub axial_void: bool,
}

impl Class {
    /// Whether `self` and `other` agree on the parts `asks` names (cuspidal,
    /// cavity, axial void, in that order).
    pub fn agrees(&self, other: &Class, asks: [bool; 3]) -> bool {
        let key = |c: &Class| [c.cuspidal, c.cavity, c.axial_void];
        let (a, b) = (key(self), key(other));
        (0..3).all(|k| !asks[k] || a[k] == b[k])
    }
}

/// The change of each length that makes a neighbour of design `p`:
/// `NEIGHBOUR` of d3 and of d4, `NEIGHBOUR·max(r2, 1)` of r2.
fn neighbour_steps(p: [f64; 3]) -> [f64; 3] {
    [
        NEIGHBOUR * p[0],
        NEIGHBOUR * p[1],
        NEIGHBOUR * p[2].max(1.0),
    ]
}

/// The [`Class`] of `r` from its singular curves.
pub fn class_of(r: &Robot, curves: &[Curve]) -> Class {
    let cusps = singular::cusps_by_turning(r, curves);
    let ((_, _, _, cavity, axial_void), _) = regions::section_regions(r, curves);
    Class {
        cuspidal: !cusps.is_empty(),
        cavity,
        axial_void,
    }
}

/// Evaluates the design `p = [d3, d4, r2]` of a study with twists `t`
/// (see the module doc; `all`: every index at full accuracy).
pub(crate) fn evaluate_general(query: &Query, t: Twists, p: [f64; 3], all: bool) -> Evaluation {
    let [d3, d4, r2] = p;
    let mut values = [f64::NAN; 10];
    values[Objective::Length.index()] = d3 + d4 + r2;
    let mut e = Evaluation {
        d3,
        d4,
        r2,
        wt: None,
        cuspidal: false,
        values,
        feasible: false,
        cuspidal_within_limits: None,
    };
    let Ok(r) = t.robot(p) else {
        return e;
    };
    let curves = singular::curves(&r, TORUS_GRID);
    let class = class_of(&r, &curves);
    e.cuspidal = class.cuspidal;
    let mut feasible = cuspidal_may_hold(query, class.cuspidal)
        && !(query.no_cavity && class.cavity)
        && !(query.no_axial_void && class.axial_void)
        && query.task.is_none_or(|d| task_clear(&r, &curves, d));
    if feasible || all {
        let (ok, within) =
            super::within::evaluate_within(query, &r, class.cuspidal, all, &mut e.values);
        feasible &= ok && bounds_hold(query, &e.values);
        e.cuspidal_within_limits = within;
    }
    // the neighbours (six analyses) on a reported design only; one next to
    // a boundary is moved inward ([`nudged`]) or, if none of its moves
    // holds, dropped
    if all && feasible && !class_holds_nearby(query, t, p, class) {
        return nudged(query, t, p, class).unwrap_or(Evaluation {
            feasible: false,
            ..e
        });
    }
    e.feasible = feasible;
    e
}

/// A reported design next to a class boundary, moved inward: the first of
/// its six moves by `2·NEIGHBOUR` of a length (inside the box) of the same
/// constrained class whose own neighbours hold it, evaluated in full. An
/// optimum on a boundary is thus reported 0.2 % inside its class (the
/// family's designs keep a 0.1 % margin from every surface).
fn nudged(query: &Query, t: Twists, p: [f64; 3], class: Class) -> Option<Evaluation> {
    let steps = neighbour_steps(p);
    let asks = [
        query.cuspidal.is_some(),
        query.no_cavity,
        query.no_axial_void,
    ];
    (0..6).find_map(|k| {
        let (axis, sign) = (k / 2, if k % 2 == 0 { -2.0 } else { 2.0 });
        let mut q = p;
        q[axis] += sign * steps[axis];
        let (lo, hi) = query.boxes[axis];
        if !(lo..=hi).contains(&q[axis]) {
            return None;
        }
        let r = t.robot(q).ok()?;
        let c = class_of(&r, &singular::curves(&r, TORUS_GRID));
        (c.agrees(&class, asks) && class_holds_nearby(query, t, q, c))
            .then(|| evaluate_general(query, t, q, true))
            .filter(|e| e.feasible)
    })
}

/// The parts of `class` the query constrains are those of the six robots
/// at `d3·(1 ± NEIGHBOUR)`, `d4·(1 ± NEIGHBOUR)`, `r2 ± NEIGHBOUR·max(r2,
/// 1)`; a neighbour outside the domain (a length at its smallest, r2 = 0)
/// is not asked, the design is then judged by the others. With stops the
/// cuspidality asked for is *within* them ([`super::within`], sampled),
/// which a neighbour's unlimited class does not decide: only the cavity
/// and the axial void are asked then. True when nothing is asked.
pub fn class_holds_nearby(query: &Query, t: Twists, p: [f64; 3], class: Class) -> bool {
    let asks = [
        query.cuspidal.is_some() && query.limits.is_none(),
        query.no_cavity,
        query.no_axial_void,
    ];
    if !asks.iter().any(|&a| a) {
        return true;
    }
    let steps = neighbour_steps(p);
    (0..3).all(|axis| {
        [-1.0, 1.0].iter().all(|&sign| {
            let mut q = p;
            q[axis] += sign * steps[axis];
            match t.robot(q) {
                Ok(r) => class_of(&r, &singular::curves(&r, TORUS_GRID)).agrees(&class, asks),
                // outside the domain: no robot there to differ
                Err(_) => true,
            }
        })
    })
}

/// The task disc `d` lies in one region crossed by no singular curve, with
/// at least 2 (`four`: 4) solutions: the centre's count, and every image
/// (and its mirror across axis 1, for a disc across it) at least the
/// radius from the centre.
pub fn task_clear(r: &Robot, curves: &[Curve], d: TaskDisc) -> bool {
    let count = crate::general::ik::solution_count(r, d.rho.abs(), d.z);
    if count < if d.four { 4 } else { 2 } {
        return false;
    }
    let near = |c: [f64; 2]| {
        curves.iter().any(|curve| {
            let n = curve.image.len();
            (0..n).any(|k| {
                let (a, b) = (curve.image[k], curve.image[(k + 1) % n]);
                segment_distance(c, a, b) < d.radius
            })
        })
    };
    !near([d.rho, d.z]) && !near([-d.rho, d.z])
}

/// The distance from `p` to the segment `[a, b]`.
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = ux * ux + uy * uy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * ux).hypot(p[1] - a[1] - t * uy)
}
