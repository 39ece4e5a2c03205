//! Performance indices (docs/model.md §6): the inverse condition number K⁻¹
//! over the joint torus ([`mod@kinv`]) and the workspace proportions
//! ([`mod@proportions`]), and both together for one manipulator.

pub mod kinv;
pub mod proportions;

pub use kinv::*;
pub use proportions::*;

use crate::params::Manipulator;
use serde::Serialize;

/// Required accuracy of the K⁻¹ mean and max.
pub const KINV_TOL: f64 = 1e-4;
/// Required accuracy of the proportions.
pub const PROP_TOL: f64 = 1e-3;
/// Tolerance of each quadrature segment of the proportions, relative to
/// `ρmax²`. Segments are many (every piece is cut at every critical height
/// and at its fast stretches), so the summed error of a proportion is about
/// `1e-6`, well inside [`PROP_TOL`]; measured against an independent
/// integration on random manipulators (tests/proportions.rs).
pub const QUAD_TOL: f64 = 1e-7;

/// All indices of one manipulator (docs/interfaces.md, `indices`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Indices {
    /// K⁻¹ statistics.
    pub kinv: Kinv,
    /// Workspace proportions.
    pub proportions: Proportions,
}

/// Computes every index of a manipulator.
///
/// ```
/// use ortho3r_core::{indices::indices, Manipulator};
/// let i = indices(&Manipulator::new(3.0, 1.7, 1.0).unwrap());
/// assert!((i.kinv.mean - 0.2289).abs() < 1e-4); // the paper: 0.23
/// assert!((i.kinv.max - 0.8043).abs() < 1e-4); // the paper: 0.81
/// ```
pub fn indices(man: &Manipulator) -> Indices {
    Indices {
        kinv: kinv_stats(man),
        proportions: proportions_of(man),
    }
}
