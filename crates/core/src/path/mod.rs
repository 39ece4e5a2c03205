//! Path tracking: every inverse-kinematic branch along a path of end points.
//!
//! A path is a polyline of waypoints `p_0 … p_{N−1}` in the base frame
//! (lengths in units of d2); it is **closed** when its last waypoint repeats
//! its first. Along each segment the end point moves linearly,
//! `p(s) = (1 − s)·p_i + s·p_{i+1}`, and every inverse solution is followed
//! by **continuation**: a step `s → s + h` predicts each branch's joints by
//! the linearised motion `q + J(q)⁻¹·Δp`, then takes the full inverse
//! kinematics ([`crate::kinematics::ik::solve`]) at `p(s + h)` and accepts the step only
//! if every live branch has exactly one unambiguous match — its nearest
//! solution is within `0.3·|Δq| + 1e-7` rad of the prediction, at most a
//! quarter of the distance to the second nearest, claimed by no other
//! branch, and has the same sign of `det J` above the singular tolerance.
//! Otherwise the step is halved (down to `1e-10·L` of end-point motion,
//! `L = 1 + d3 + d4 + r2`) and doubled again after each success, so steps
//! are long in the open and fine near the singular curves. The joint values
//! reported at waypoints are therefore the full IK's own solutions: no
//! branch is lost (each waypoint's solutions are all accounted for), swapped
//! (every step is unambiguous) or duplicated (matches are exclusive).
//!
//! **Singular events.** A branch whose continuation fails at the smallest
//! step (its solution ceases to exist: the path crosses a fold of the
//! singular curves, where it merges with another branch), whose `det J`
//! would change sign, or whose `|det J|` falls below
//! [`DET_TOL`]`·d4·L²`, **ends** there. A solution at a waypoint that no
//! live branch reaches **appears** there (the path entered a region with
//! more solutions); its joint curve is traced back to where it was born.
//! A point with a continuum of solutions (on axis 1 or axis 2, where
//! `det J = 0`) ends every branch that reaches it.
//!
//! **Joint limits** ([`track_within`]). Inside a joint box
//! ([`crate::limits::Limits`]) only the postures inside the box start or
//! appear, and a branch whose next posture would leave the box ends at the
//! stop with its own event, `limit` (located like a singularity, to the
//! smallest step); a posture that enters the box on the way appears there.
//! Without limits the answer is the unlimited one exactly.
//!
//! For a closed path the **permutation** says, for each branch that goes
//! all the way round, which posture of the start point it returns as. A
//! non-cuspidal manipulator has at most one solution per aspect, so a loop
//! inside one region gives the identity; a loop around a cusp of a cuspidal
//! manipulator can exchange postures (a posture change without singularity).
//!
//! The modules follow a path's life: [`waypoints`] (the path of end
//! points), [`mod@track`] (the continuation), [`tracking`] (what it found and
//! the verdict in words), [`mod@plan`] (a singularity-free joint path between
//! two postures) and [`presets`] (the path lab's polylines and presets).

pub mod plan;
pub mod presets;
pub mod track;
pub mod tracking;
pub mod waypoints;

pub use plan::{end_points, plan, NoPlan};
pub use presets::{
    disc_in_one_region, preset, preset_at, preset_robot, Polyline, Preset, PresetSite,
};
pub use track::{
    isolated, joint_distance, track, track_chain, track_path, track_robot, track_robot_within,
    track_within, Chain,
};
pub use tracking::{Branch, Event, Sample, Tracking};
pub use waypoints::Path;

pub use crate::kinematics::DET_TOL;
/// Smallest continuation step, as end-point motion relative to `L`.
pub const STEP_MIN: f64 = 1e-10;
/// Most waypoints accepted in one path.
pub const MAX_WAYPOINTS: usize = 100_000;
/// Default number of waypoints of the presets.
pub const DEFAULT_SAMPLES: usize = 200;
