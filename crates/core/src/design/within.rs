//! A design evaluated within joint stops (a [`Query`] with `limits`).
//!
//! With stops the query's words read inside the joint box
//! `[θ1min, θ1max] × [θ2min, θ2max] × [θ3min, θ3max]`:
//!
//! - **K⁻¹ mean / max** over the `(θ2, θ3)` box
//!   ([`crate::limits::indices::kinv_in_box`]);
//! - **prop4 / prop2 / prop_reachable** (and the volumes): the parts of the
//!   workspace with exactly 4, exactly 2, and at least 1 solution *inside
//!   the box* ([`crate::limits::indices`]; 1 and 3 occur — a stop can take
//!   one posture of a pair — and count only as reachable);
//! - **cuspidal** (`yes` / `no`): cuspidal *within the limits* — some point
//!   has two postures joined inside the box without a singularity
//!   ([`crate::limits::posture`]); only a cuspidal robot can be one;
//! - **the task disc**: besides lying in one region crossed by no singular
//!   curve ([`super::task_fits`]), every sampled point of the disc (its
//!   centre and rings at `R·j/8` of `4j + 4` points, in the plane y = 0)
//!   has at least 1 solution inside the box (`four`: all 4), with room to
//!   spare ([`disc_reached`]).
//!
//! During the search every one of these at a quicker resolution (K⁻¹ to
//! 1e-3, proportions on an 80 × 160 grid, posture changes on 160² cells and
//! 48 × 96 section points); the reported front at full resolution (a design
//! no longer feasible there is dropped, as for the unlimited search).

use super::query::{Objective, Query, TaskDisc};
use crate::limits::indices::{
    kinv_in_box, kinv_in_box_tol, proportions_in_box, proportions_on_grid,
};
use crate::limits::posture::{within_limits, within_limits_sampled};
use crate::limits::Limits;
use crate::maps::MAP_KINV_TOL;
use crate::robot::Robot;

/// Proportion grid (ρ cells) during the search.
pub const SEARCH_PROPORTION_GRID: usize = 80;
/// Box cells per side for posture changes during the search.
pub const SEARCH_BOX_CELLS: usize = 160;
/// Section samples along ρ for posture changes during the search.
pub const SEARCH_SECTION_SAMPLES: usize = 48;

/// The limit-dependent part of an evaluation: sets the indices the query
/// uses (`all`: every one) over the box into `values`, and returns whether
/// the cuspidality and task constraints hold, with the cuspidality within
/// the limits when it was decided (`None`: not needed).
pub(crate) fn evaluate_within(
    query: &Query,
    r: &Robot,
    cuspidal: bool,
    all: bool,
    values: &mut [f64; 10],
) -> (bool, Option<bool>) {
    let l = &query.limits;
    if l.is_none() && (all || query.uses(Objective::KinvMean) || query.uses(Objective::KinvMax)) {
        // a study outside the family without stops: the whole torus
        let k = crate::general::kinv::kinv_stats(r);
        values[Objective::KinvMean.index()] = k.mean;
        values[Objective::KinvMax.index()] = k.max;
    } else if all || query.uses(Objective::KinvMean) || query.uses(Objective::KinvMax) {
        let k = if all {
            kinv_in_box(r, l)
        } else {
            kinv_in_box_tol(r, l, MAP_KINV_TOL)
        };
        values[Objective::KinvMean.index()] = k.mean;
        values[Objective::KinvMax.index()] = k.max;
    }
    // without stops (a study outside the family) the proportions of a
    // reported design only when the study uses one: each takes a grid of
    // the section (about 0.3 s)
    if query.needs_proportions() || (all && !l.is_none()) {
        let (area, volume) = if all {
            let p = proportions_in_box(r, l);
            (p.area, p.volume)
        } else {
            proportions_on_grid(r, l, SEARCH_PROPORTION_GRID)
        };
        let reach = |a: [f64; 5]| a[1] + a[2] + a[3] + a[4];
        for (o, v) in [
            (Objective::Prop4, area[4]),
            (Objective::Prop2, area[2]),
            (Objective::PropReachable, reach(area)),
            (Objective::Vol4, volume[4]),
            (Objective::Vol2, volume[2]),
            (Objective::VolReachable, reach(volume)),
        ] {
            values[o.index()] = v;
        }
    }
    let mut ok = true;
    let mut within = None;
    // without stops the robot's cusps decide (in the caller)
    if !l.is_none() && (query.cuspidal.is_some() || all) {
        let w = cuspidal
            && if all {
                within_limits(r, l).is_some()
            } else {
                within_limits_sampled(r, l, SEARCH_BOX_CELLS, SEARCH_SECTION_SAMPLES).is_some()
            };
        within = Some(w);
        ok &= query.cuspidal.is_none_or(|c| c == w);
    }
    if let Some(t) = query.task {
        ok &= disc_reached(r, l, t);
    }
    (ok, within)
}

/// The task disc is reached inside the box: at every sample point (the
/// centre and rings at `R·j/8`, j = 1..8, of `4j + 4` points each) at least
/// 1 (`four`: all 4) solutions are inside the stops **with room to spare**:
/// every disc point is within `h = R/8` of a sample, and the disc is
/// crossed by no singular curve ([`super::task_fits`]), so each solution
/// extends over its part of the disc moving joint k by at most about
/// `h·‖row k of J⁻¹‖` (over the disc plane's x and z columns); a solution
/// counts only when each limited joint is twice that far from its stops.
/// Conservative: a disc that touches a stop's image is refused.
pub fn disc_reached(r: &Robot, limits: &Limits, t: TaskDisc) -> bool {
    let need = if t.four { 4 } else { 1 };
    let h = t.radius / 8.0;
    let mut points = vec![(t.rho, t.z)];
    for j in 1..=8 {
        let m = 4 * j + 4;
        for k in 0..m {
            let a = std::f64::consts::TAU * k as f64 / m as f64;
            let rad = t.radius * j as f64 / 8.0;
            points.push((t.rho + rad * a.cos(), t.z + rad * a.sin()));
        }
    }
    points.into_iter().all(|(rho, z)| {
        // the plane y = 0: a point with ρ < 0 (a disc across axis 1) is
        // at azimuth π, as the θ1 stops read it
        let Ok(s) = crate::general::ik::solve_robot(r, [rho, 0.0, z]) else {
            return false;
        };
        s.solutions
            .iter()
            .filter(|q| with_room(r, limits, **q, h))
            .count()
            >= need
    })
}

/// `q` is inside the stops, each limited joint at least `2·h·‖row of J⁻¹‖`
/// (x and z columns) from them; never at a singularity.
fn with_room(r: &Robot, limits: &Limits, q: crate::kinematics::Joints, h: f64) -> bool {
    if crate::general::kinematics::det_j(r, q[1], q[2]).abs() < 1e-12 {
        return false;
    }
    // the x and z columns of J⁻¹: the joints' rates for a unit motion of
    // the end point along x and along z
    let j = crate::general::kinematics::jacobian(r, q);
    let solve = |b| crate::kinematics::ik::solve3(j, b);
    let (Some(dx), Some(dz)) = (solve([1.0, 0.0, 0.0]), solve([0.0, 0.0, 1.0])) else {
        return false;
    };
    (0..3).all(|k| {
        let Some(g) = limits.joints[k] else {
            return true;
        };
        let Some(t) = g.unwrap(q[k]) else {
            return false;
        };
        let rate = dx[k].hypot(dz[k]);
        let room = 2.0 * h * rate;
        t - g.min >= room && g.max - t >= room
    })
}
