//! What an evaluation of one design holds: its lengths, class, the values
//! of the objectives and whether the constraints hold (family and general
//! studies alike).

use super::query::{Objective, Query};
use crate::classify::Topology;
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
    /// Analytic topology (none outside the family).
    pub wt: Option<Topology>,
    /// The topology has cusps.
    pub cuspidal: bool,
    /// Objective values in [`Objective::ALL`] order (`NaN`: not computed).
    pub values: [f64; 10],
    /// Every constraint holds.
    pub feasible: bool,
    /// For a query with joint stops: whether the design is cuspidal within
    /// them (when the query needed it; [`super::within`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cuspidal_within_limits: Option<bool>,
}

impl Evaluation {
    /// Value of an objective (`NaN` when not computed).
    pub fn value(&self, o: Objective) -> f64 {
        self.values[o.index()]
    }
}

/// Every bound of the query holds for `values`.
pub(crate) fn bounds_hold(query: &Query, values: &[f64; 10]) -> bool {
    query.bounds.iter().all(|b| {
        let v = values[b.objective.index()];
        if b.at_least {
            v >= b.limit
        } else {
            v <= b.limit
        }
    })
}

/// The cheap reading of the cuspidality constraint: the robot's own, or
/// with stops only what the limits cannot change (a robot with no cusp is
/// not cuspidal within any limits; the rest is decided in
/// [`super::within`]).
pub(crate) fn cuspidal_may_hold(query: &Query, cuspidal: bool) -> bool {
    match (query.cuspidal, query.limits.is_none()) {
        (None, _) => true,
        (Some(c), true) => c == cuspidal,
        (Some(true), false) => cuspidal,
        (Some(false), false) => true,
    }
}
