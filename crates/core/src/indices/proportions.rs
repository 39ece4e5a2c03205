//! Workspace proportions (docs/model.md §6): the paper's area ratios of the
//! quarter section and the true volume ratios of the solids of revolution,
//! integrated along the singular curves of the region sweep.

use super::QUAD_TOL;
use crate::params::Manipulator;
use crate::topology::Analysis;
use serde::Serialize;
use std::f64::consts::PI;

/// Workspace proportions (docs/model.md §6): paper's area ratios in the quarter
/// section and true volume ratios.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Proportions {
    /// Area of the 4-solution part of `{ρ, z >= 0}` over `π·ρmax²/4`.
    pub prop4: f64,
    /// Same for the 2-solution part.
    pub prop2: f64,
    /// Same for the reachable part.
    pub prop_reachable: f64,
    /// Volume of the 4-solution solid over `4/3·π·ρmax³`.
    pub vol4: f64,
    /// Same for the 2-solution solid.
    pub vol2: f64,
    /// Same for the whole workspace.
    pub vol_reachable: f64,
    /// Largest change of any ratio when the quadrature order doubles.
    pub change: f64,
}

/// Proportions from the region sweep of an [`Analysis`].
///
/// Quadrature: `∫ ρ dz` along each image-curve piece in θ2, adaptive
/// Gauss–Legendre (8 vs 16 points) to [`QUAD_TOL`] per segment (see
/// [`crate::singular::regions::Sweep::integrals`]); `change` is the summed |I16 − I8|
/// of the accepted segments, normalised like the ratios (an error bound in
/// practice).
pub fn proportions(analysis: &Analysis) -> Proportions {
    proportions_from(&analysis.manipulator, &analysis.sweep)
}

/// [`proportions`] without the rest of the analysis: from the sweep of
/// `z >= 0` alone ([`Analysis::upper_sweep`]; the same numbers, in about
/// two thirds of the time).
pub fn proportions_of(man: &Manipulator) -> Proportions {
    proportions_from(man, &Analysis::upper_sweep(man))
}

/// Every proportion as cheaply as [`Analysis::prop4_only`] makes the
/// 4-solution one: the sweep of `z >= 0` with coarser branch samples
/// ([`Analysis::upper_sweep_coarse`]), every piece integrated to
/// `tol·ρmax²` and cut into 2 z-parts. What a design search needs (to the
/// maps' accuracy: within 1e-4 of [`proportions`], tested).
pub fn proportions_search(man: &Manipulator, tol: f64) -> Proportions {
    let sweep = Analysis::upper_sweep_coarse(man);
    proportions_with(man, &sweep, tol, crate::topology::PROP4_PARTS)
}

fn proportions_from(man: &Manipulator, sweep: &crate::singular::regions::Sweep) -> Proportions {
    proportions_with(man, sweep, QUAD_TOL, 8)
}

/// The proportions of `man` from a sweep of `z >= 0`, each segment
/// integrated to `tol·ρmax²` and each piece cut into `parts` z-parts (see
/// [`crate::singular::regions::Sweep::integrals_from`]).
fn proportions_with(
    man: &Manipulator,
    sweep: &crate::singular::regions::Sweep,
    tol: f64,
    parts: usize,
) -> Proportions {
    let rm = man.rho_max();
    let quarter = PI * rm * rm / 4.0;
    let half_ball_moment = rm * rm * rm / 3.0; // (2/3 π ρ³) / (2π)
    let (i, err) = sweep.integrals_from(tol, 1, parts);
    Proportions {
        prop4: i.area4 / quarter,
        prop2: i.area2 / quarter,
        prop_reachable: i.area_reachable / quarter,
        vol4: i.moment4 / half_ball_moment,
        vol2: i.moment2 / half_ball_moment,
        vol_reachable: i.moment_reachable / half_ball_moment,
        change: (err / quarter).max(err / half_ball_moment),
    }
}
