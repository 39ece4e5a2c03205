//! The three commands of one robot and of a CSV batch (classify, indices,
//! ik): their input columns, their output columns, their batch chunk.

/// The three batch commands.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Kind {
    Classify,
    Indices,
    Ik,
}

impl Kind {
    /// Input columns.
    pub fn input(self) -> &'static [&'static str] {
        match self {
            Kind::Classify | Kind::Indices => &["d3", "d4", "r2"],
            Kind::Ik => &["d3", "d4", "r2", "x", "y", "z"],
        }
    }

    /// Output header (docs/interfaces.md columns, then the extensions after `error`).
    pub fn header(self) -> &'static [&'static str] {
        match self {
            Kind::Classify => &[
                "d3",
                "d4",
                "r2",
                "domain",
                "wt",
                "cusps",
                "nodes",
                "aspects",
                "cavity",
                "four_solution_region",
                "generic",
                "error",
                "nearest_surface",
                "surface_distance",
                "near_boundary",
                "surface_offset",
                "axial_void",
            ],
            Kind::Indices => &[
                "d3",
                "d4",
                "r2",
                "kinv_mean",
                "kinv_max",
                "prop4",
                "prop2",
                "prop_reachable",
                "vol4",
                "vol2",
                "vol_reachable",
                "error",
            ],
            Kind::Ik => &[
                "d3",
                "d4",
                "r2",
                "x",
                "y",
                "z",
                "count",
                "solutions",
                "error",
                "degenerate",
            ],
        }
    }

    /// Rows per parallel chunk: about 50–200 ms of work on two cores.
    pub fn chunk(self) -> usize {
        match self {
            Kind::Classify => 256,
            Kind::Indices => 128,
            Kind::Ik => 8192,
        }
    }
}
