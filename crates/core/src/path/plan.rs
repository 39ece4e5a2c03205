//! A singularity-free joint path between two postures, or why there is none.

use super::track::det_tol;
use crate::kinematics::{det_j, forward, Joints};
use crate::params::Manipulator;
use crate::singular::aspects::AspectMap;
use serde::Serialize;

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
