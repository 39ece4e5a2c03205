//! One design evaluated: the values of every objective a query needs and
//! whether it satisfies the constraints.

pub use super::evaluation::Evaluation;
use super::evaluation::{bounds_hold, cuspidal_may_hold};
use super::query::{Objective, Query, TaskDisc};
use crate::classify::{classify, nearest_surface, Topology};
use crate::indices::{kinv_max_map, kinv_mean_tol, kinv_stats, proportions, proportions_search};
use crate::maps::{MAP_KINV_TOL, MAP_QUAD_TOL};
use crate::params::Manipulator;
use crate::topology::Analysis;

/// Evaluates the design `p = [d3, d4, r2]` for `query`: the indices the
/// query needs, K⁻¹ to the maps' 1e-3 (`all`: every index, K⁻¹ to 1e-4),
/// and the constraints.
pub fn evaluate(query: &Query, p: [f64; 3], all: bool) -> Evaluation {
    if let Some(t) = query.general_twists() {
        return super::general::evaluate_general(query, t, p, all);
    }
    let [d3, d4, r2] = p;
    let mut values = [f64::NAN; 10];
    let infeasible = |wt, values| Evaluation {
        d3,
        d4,
        r2,
        wt: Some(wt),
        cuspidal: false,
        values,
        feasible: false,
        cuspidal_within_limits: None,
    };
    let Ok(man) = Manipulator::new(d3, d4, r2) else {
        return infeasible(Topology::WT1, values);
    };
    let wt = classify(&man).wt;
    let cuspidal = wt.cusps_nodes().0 > 0;
    let margin = nearest_surface(&man).distance();
    values[Objective::Margin.index()] = margin;
    values[Objective::Length.index()] = d3 + d4 + r2;
    // the robustness rule: a design on (or next to) a surface is of no class
    let mut feasible = margin >= query.min_margin()
        && query.wt.as_ref().is_none_or(|w| w.contains(&wt))
        && cuspidal_may_hold(query, cuspidal)
        && !(query.no_cavity && wt.properties().cavity);
    let mut cuspidal_within_limits = None;
    // cheap constraints first: the expensive indices only where they matter
    if (feasible || all) && !query.limits.is_none() {
        let r = crate::robot::Robot::family(&man);
        let (ok, within) = super::within::evaluate_within(query, &r, cuspidal, all, &mut values);
        feasible &= ok && constraints(query, &man);
        cuspidal_within_limits = within;
        feasible &= bounds_hold(query, &values);
    } else if feasible || all {
        if all {
            let k = kinv_stats(&man);
            values[Objective::KinvMean.index()] = k.mean;
            values[Objective::KinvMax.index()] = k.max;
        } else {
            // during the search, to the maps' accuracy (1e-3, well inside
            // the tolerance); only what the query uses
            if query.uses(Objective::KinvMean) {
                values[Objective::KinvMean.index()] = kinv_mean_tol(&man, MAP_KINV_TOL);
            }
            if query.uses(Objective::KinvMax) {
                values[Objective::KinvMax.index()] = kinv_max_map(&man);
            }
        }
        feasible &= geometry(query, &man, all, &mut values);
        feasible &= bounds_hold(query, &values);
    }
    Evaluation {
        d3,
        d4,
        r2,
        wt: Some(wt),
        cuspidal,
        values,
        feasible,
        cuspidal_within_limits,
    }
}

/// The constraints that do not depend on the stops: no axial void, the
/// task disc in one region crossed by no singular curve.
fn constraints(query: &Query, man: &Manipulator) -> bool {
    let void = query.no_axial_void
        && Analysis::new(man)
            .regions()
            .iter()
            .any(|r| r.is_axial_void());
    !void && query.task.is_none_or(|t| task_fits(man, t))
}

/// The geometric part of an evaluation, each part the cheapest way the
/// query allows: the proportions it uses (`all`: every one), the axial-void
/// and task-disc constraints. Returns whether those constraints hold.
///
/// The full [`Analysis`] (its regions) only for an axial-void constraint or
/// a full evaluation; during the search the proportions from the sweep of
/// `z >= 0` at the maps' accuracy ([`proportions_search`], or for
/// the 4-solution area ratio alone [`Analysis::prop4_only`]: within 1e-4
/// and 1e-5 of the full analysis, tested); the task disc from the curves' distance
/// alone ([`task_fits`]).
fn geometry(query: &Query, man: &Manipulator, all: bool, values: &mut [f64; 10]) -> bool {
    let mut set = |pr: crate::indices::Proportions| {
        for (o, v) in [
            (Objective::Prop4, pr.prop4),
            (Objective::Prop2, pr.prop2),
            (Objective::PropReachable, pr.prop_reachable),
            (Objective::Vol4, pr.vol4),
            (Objective::Vol2, pr.vol2),
            (Objective::VolReachable, pr.vol_reachable),
        ] {
            values[o.index()] = v;
        }
    };
    let mut ok = true;
    if all || query.no_axial_void {
        let a = Analysis::new(man);
        set(proportions(&a));
        if query.no_axial_void && a.regions().iter().any(|r| r.is_axial_void()) {
            ok = false;
        }
    } else if query.needs_prop4_only() {
        values[Objective::Prop4.index()] = Analysis::prop4_only(man, MAP_QUAD_TOL);
    } else if query.needs_proportions() {
        set(proportions_search(man, MAP_QUAD_TOL));
    }
    if let Some(t) = query.task {
        ok &= task_fits(man, t);
    }
    ok
}

/// The task disc lies in one region crossed by no singular curve, with at
/// least 2 (or, `four`, 4) solutions: the centre's count, and the singular
/// curves (and their mirror images across axis 1, for a disc across it)
/// farther from the centre than the radius
/// ([`crate::singular::distance::distance_to_curves`]).
pub fn task_fits(man: &Manipulator, t: TaskDisc) -> bool {
    let count = crate::kinematics::ik::solution_count(man, t.rho.abs(), t.z);
    if count < if t.four { 4 } else { 2 } {
        return false;
    }
    let d = crate::singular::distance::distance_to_curves(man, [t.rho, t.z]);
    let mirror = crate::singular::distance::distance_to_curves(man, [-t.rho, t.z]);
    d.min(mirror) >= t.radius
}
