//! A class map read within joint stops: for every cell of a
//! [`ClassMap`], the most solutions a point keeps inside the box and
//! whether the robot is cuspidal within the limits
//! ([`crate::limits::posture::scan`]).
//!
//! Each cell is sampled exactly as the single robot's `classify --limits`
//! is ([`crate::limits::posture::BOX_GRID`] box cells per side,
//! [`crate::limits::posture::SECTION_SAMPLES`] section points along ρ), so
//! a map and `classify` give one answer per robot (about 50 ms a cell on
//! one core: a 40 × 30 map takes some 30 s on two). Near the robots where
//! the posture change within the limits appears or disappears, the change
//! lives in a thin part of the workspace and a thin channel of an aspect,
//! and the sampled answer can differ from a finer sampling's.

use super::classes::ClassMap;
use crate::limits::posture::{scan, BOX_GRID, SECTION_SAMPLES};
use crate::limits::Limits;
use serde::Serialize;

/// One cell within the limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub struct WithinCell {
    /// The most solutions inside the box at one point (0 to 4).
    pub max_solutions: usize,
    /// Two postures of a point joined inside the box without singularity.
    pub cuspidal: bool,
}

/// Every cell of `map` within `limits`, in the map's order (on all cores
/// with the `parallel` feature). Without limits the unlimited classes
/// exactly.
pub fn cells_within(map: &ClassMap, limits: &Limits) -> Vec<WithinCell> {
    let centres = map.spec.centres();
    let one = |(k, &(x, y)): (usize, &(f64, f64))| {
        let c = &map.cells[k];
        if limits.is_none() {
            return WithinCell {
                max_solutions: c.max_solutions,
                cuspidal: c.cuspidal,
            };
        }
        let Ok(r) = map.spec.params_at(x, y).robot() else {
            return WithinCell {
                max_solutions: 0,
                cuspidal: false,
            };
        };
        let s = scan(&r, limits, BOX_GRID, SECTION_SAMPLES, true);
        WithinCell {
            max_solutions: s.max_inside.min(c.max_solutions),
            // only a cuspidal robot can be one within limits
            cuspidal: c.cuspidal && s.change.is_some(),
        }
    };
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        centres.par_iter().enumerate().map(one).collect()
    }
    #[cfg(not(feature = "parallel"))]
    centres.iter().enumerate().map(one).collect()
}
