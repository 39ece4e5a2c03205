//! Everything the page shows about the selected manipulator, computed once
//! by the core when it is selected.

use ortho3r_core::classify::{classify, nearest_surface, Class, SurfaceOffset};
use ortho3r_core::indices::{kinv_stats, proportions, Kinv, Proportions};
use ortho3r_core::topology::{Analysis, Geometry};
use ortho3r_core::Manipulator;

/// The selected manipulator and its analysis.
#[derive(Debug, Clone)]
pub struct Selection {
    /// The manipulator.
    pub man: Manipulator,
    /// Its analytic class.
    pub class: Class,
    /// Curves, cusps, nodes, aspects, regions.
    pub analysis: Analysis,
    /// The summary of the analysis.
    pub geometry: Geometry,
    /// K⁻¹ mean and max.
    pub kinv: Kinv,
    /// Workspace proportions.
    pub props: Proportions,
    /// The nearest classification surface.
    pub nearest: SurfaceOffset,
}

impl Selection {
    /// Computes everything for `man` (a few milliseconds).
    pub fn compute(man: Manipulator) -> Selection {
        let analysis = Analysis::new(&man);
        Selection {
            man,
            class: classify(&man),
            geometry: analysis.geometry(),
            kinv: kinv_stats(&man),
            props: proportions(&analysis),
            nearest: nearest_surface(&man),
            analysis,
        }
    }
}
