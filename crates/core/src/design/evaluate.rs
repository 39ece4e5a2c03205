//! One design evaluated: the values of every objective a query needs and
//! whether it satisfies the constraints.

use super::query::{Objective, Query, TaskDisc};
use crate::classify::{classify, nearest_surface, Topology};
use crate::indices::{kinv_max_map, kinv_mean_tol, kinv_stats, proportions};
use crate::maps::{MAP_KINV_TOL, MAP_QUAD_TOL};
use crate::params::Manipulator;
use crate::topology::Analysis;
use serde::{Deserialize, Serialize};

/// One evaluated design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// d3.
    pub d3: f64,
    /// d4.
    pub d4: f64,
    /// r2.
    pub r2: f64,
    /// Analytic topology.
    pub wt: Topology,
    /// The topology has cusps.
    pub cuspidal: bool,
    /// Objective values in [`Objective::ALL`] order (`NaN`: not computed).
    pub values: [f64; 10],
    /// Every constraint holds.
    pub feasible: bool,
}

impl Evaluation {
    /// Value of an objective (`NaN` when not computed).
    pub fn value(&self, o: Objective) -> f64 {
        self.values[o.index()]
    }
}

/// Evaluates the design `p = [d3, d4, r2]` for `query`: the indices the
/// query needs, K⁻¹ to the maps' 1e-3 (`all`: every index, K⁻¹ to 1e-4),
/// and the constraints.
pub fn evaluate(query: &Query, p: [f64; 3], all: bool) -> Evaluation {
    let [d3, d4, r2] = p;
    let mut values = [f64::NAN; 10];
    let infeasible = |wt, values| Evaluation {
        d3,
        d4,
        r2,
        wt,
        cuspidal: false,
        values,
        feasible: false,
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
        && query.cuspidal.is_none_or(|c| c == cuspidal)
        && !(query.no_cavity && wt.properties().cavity);
    // cheap constraints first: the expensive indices only where they matter
    if feasible || all {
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
        if !all && query.needs_prop4_only() {
            // the area-ratio maps' sweep (z ≥ 0, 4-solution pieces only):
            // within 1e-5 of the full analysis, 2× cheaper
            values[Objective::Prop4.index()] = Analysis::prop4_only(&man, MAP_QUAD_TOL);
        } else if all || query.needs_analysis() {
            let a = Analysis::new(&man);
            let pr = proportions(&a);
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
            if query.no_axial_void && a.regions().iter().any(|r| r.is_axial_void()) {
                feasible = false;
            }
            if let Some(t) = query.task {
                feasible &= task_fits(&a, t);
            }
        }
        feasible &= query.bounds.iter().all(|b| {
            let v = values[b.objective.index()];
            if b.at_least {
                v >= b.limit
            } else {
                v <= b.limit
            }
        });
    }
    Evaluation {
        d3,
        d4,
        r2,
        wt,
        cuspidal,
        values,
        feasible,
    }
}

/// The task disc lies in one region crossed by no singular curve, with at
/// least 2 (or, `four`, 4) solutions: the centre's count, and no image
/// curve (nor its mirror `ρ → −ρ`, for a disc across the axis) closer to
/// the centre than the radius.
pub fn task_fits(a: &Analysis, t: TaskDisc) -> bool {
    let man = &a.manipulator;
    let count = crate::kinematics::ik::solution_count(man, t.rho.abs(), t.z);
    if count < if t.four { 4 } else { 2 } {
        return false;
    }
    let c = [t.rho, t.z];
    let r2 = t.radius * t.radius;
    for curve in &a.curves {
        for w in curve.points.windows(2) {
            for s in [1.0, -1.0] {
                let p = [s * w[0][0], w[0][1]];
                let q = [s * w[1][0], w[1][1]];
                if dist2_to_segment(c, p, q) < r2 {
                    return false;
                }
            }
        }
    }
    true
}

fn dist2_to_segment(c: [f64; 2], p: [f64; 2], q: [f64; 2]) -> f64 {
    let d = [q[0] - p[0], q[1] - p[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let u = if len2 > 0.0 {
        (((c[0] - p[0]) * d[0] + (c[1] - p[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let e = [p[0] + u * d[0] - c[0], p[1] + u * d[1] - c[1]];
    e[0] * e[0] + e[1] * e[1]
}
