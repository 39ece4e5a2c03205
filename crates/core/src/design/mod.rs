//! Design search: the Pareto set of manipulators for 1–3 objectives under
//! constraints, by adaptive lattice refinement.
//!
//! A [`Query`] names the objectives (each maximised or minimised), the
//! constraints (allowed topologies, cuspidal or not, no cavity, no axial
//! void, bounds on any objective, a task disc in the section) and the
//! parameter box. The [`Search`] evaluates a coarse lattice of the box
//! (17 × 17 × 9 points, fewer on a fixed axis), then repeatedly refines
//! around the designs that are non-dominated up to a slack `δ` (halving
//! the step each level, `δ` shrinking to the tolerance): every lattice
//! neighbour at half the step of such a design is evaluated. After the
//! last level the constraint boundaries next to front designs are bisected
//! (an optimum often sits on one: the shortest manipulator of a topology).
//! Every reported design is re-evaluated with every index at full accuracy
//! (during the search only the indices a query needs are computed, K⁻¹ to
//! the maps' 1e-3).
//!
//! Like [`crate::maps::progressive::Progressive`], the search is a state machine —
//! [`Search::pending`] points to evaluate, [`Search::submit`] their
//! [`Evaluation`]s — so a caller can evaluate a round in parallel (rayon,
//! a pool of workers) and stop at any time.
//!
//! Objective values are compared in "larger is better" form (`sense·value`).
//! A design `a` *dominates `b` by more than `t`* when it is better by more
//! than `t` in every objective. The reported front is checked against a
//! brute-force grid in the tests: no grid design dominates a reported one
//! by more than the tolerance, and every non-dominated grid design is
//! matched within the tolerance by a reported one.
//!
//! The modules: [`query`] (objectives, senses, constraints, the box),
//! [`syntax`] (the one text form of a query, for every front end),
//! [`mod@evaluate`] (one design's values and feasibility; [`evaluation`] what
//! they hold), [`within`] (the
//! same within joint stops), [`general`] (a study outside the family: any
//! twists α2, α3 and offset r3), [`mod@pareto`]
//! (dominance and fronts) and [`search`] (the state machine).

pub mod evaluate;
pub mod evaluation;
pub mod general;
pub mod pareto;
pub mod query;
pub mod report;
pub mod search;
pub mod syntax;
pub mod within;

pub use evaluate::{evaluate, task_fits, Evaluation};
pub use pareto::{dominates, dominates_by, pareto};
pub use query::{
    Bound, Goal, Objective, Query, Sense, TaskDisc, Twists, DEFAULT_BOX, DEFAULT_TOLERANCE,
};
pub use report::Reported;
pub use search::Search;

#[cfg(test)]
mod tests;
