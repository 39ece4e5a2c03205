//! Analytic classification: domain 1–5 and topology WT1–WT9 from the
//! surfaces of [`crate::classify::surfaces`] (docs/model.md §5 tables).
//!
//! The tables are stated for `r2 = 1`. This module applies them literally
//! (inequalities between `d4` and the surface values); where the ordering of
//! the surfaces changes with `r2`, the geometric engine
//! ([`crate::topology`]) is the reference and the tests document the
//! disagreement zones.

pub mod surfaces;

use crate::classify::surfaces::Surface;
use crate::params::Manipulator;
use serde::Serialize;

/// The workspace topology WT1 … WT9.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, serde::Deserialize, PartialOrd, Ord,
)]
pub enum Topology {
    /// Domain 1: 0 cusps, 0 nodes.
    WT1,
    /// Domain 2, `d4 < E1`: 4 cusps, 2 nodes.
    WT2,
    /// Domain 2, `E1 < d4 < E2`: 4 cusps, 0 nodes.
    WT3,
    /// Domain 2, `d4 > E2`: 4 cusps, 2 nodes.
    WT4,
    /// Domain 3, `d4 < E3`: 2 cusps, 1 node.
    WT5,
    /// Domain 3, `d4 > E3`: 2 cusps, 3 nodes.
    WT6,
    /// Domain 4: 4 cusps, 4 nodes.
    WT7,
    /// Domain 5, `d4 < E3`: 0 cusps, 0 nodes.
    WT8,
    /// Domain 5, `d4 > E3`: 0 cusps, 2 nodes.
    WT9,
}

impl Topology {
    /// All nine, in order.
    pub const ALL: [Topology; 9] = [
        Topology::WT1,
        Topology::WT2,
        Topology::WT3,
        Topology::WT4,
        Topology::WT5,
        Topology::WT6,
        Topology::WT7,
        Topology::WT8,
        Topology::WT9,
    ];

    /// `1 ..= 9`.
    pub fn index(self) -> usize {
        self as usize + 1
    }

    /// `"WT1"` … `"WT9"`.
    pub fn label(self) -> &'static str {
        [
            "WT1", "WT2", "WT3", "WT4", "WT5", "WT6", "WT7", "WT8", "WT9",
        ][self as usize]
    }

    /// Parses `"WT1"` … `"WT9"`.
    pub fn from_label(s: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|t| t.label() == s)
    }

    /// `(cusps, nodes)` as listed in docs/model.md §5.
    pub fn cusps_nodes(self) -> (u32, u32) {
        match self {
            Topology::WT1 => (0, 0),
            Topology::WT2 => (4, 2),
            Topology::WT3 => (4, 0),
            Topology::WT4 => (4, 2),
            Topology::WT5 => (2, 1),
            Topology::WT6 => (2, 3),
            Topology::WT7 => (4, 4),
            Topology::WT8 => (0, 0),
            Topology::WT9 => (0, 2),
        }
    }

    /// The cusp domain the topology belongs to.
    pub fn domain(self) -> Domain {
        match self {
            Topology::WT1 => Domain::D1,
            Topology::WT2 | Topology::WT3 | Topology::WT4 => Domain::D2,
            Topology::WT5 | Topology::WT6 => Domain::D3,
            Topology::WT7 => Domain::D4,
            Topology::WT8 | Topology::WT9 => Domain::D5,
        }
    }
}

/// The five cusp domains cut by the surfaces C1–C4 (docs/model.md §5); serialised
/// as the number 1 … 5.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(into = "u8")]
pub enum Domain {
    /// `d4 < C1`: 0 cusps.
    D1,
    /// `C1 < d4 < C2`: 4 cusps.
    D2,
    /// Between C2 and C3 (d3 > 1) or C4 (d3 < 1): 2 cusps.
    D3,
    /// `d3 > 1`, `d4 > C3`: 4 cusps.
    D4,
    /// `d3 < 1`, `d4 > C4`: 0 cusps.
    D5,
}

impl Domain {
    /// All five, in order.
    pub const ALL: [Domain; 5] = [Domain::D1, Domain::D2, Domain::D3, Domain::D4, Domain::D5];

    /// `1 ..= 5`.
    pub fn number(self) -> u8 {
        self as u8 + 1
    }

    /// The number of cusps of its manipulators.
    pub fn cusps(self) -> u32 {
        match self {
            Domain::D1 | Domain::D5 => 0,
            Domain::D2 | Domain::D4 => 4,
            Domain::D3 => 2,
        }
    }
}

impl From<Domain> for u8 {
    fn from(d: Domain) -> u8 {
        d.number()
    }
}

impl std::fmt::Display for Domain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.number())
    }
}

/// Result of the analytic classification.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Class {
    /// Cusp domain.
    pub domain: Domain,
    /// Workspace topology.
    pub wt: Topology,
}

/// The cusp domain of `(d3, d4, r2)`.
///
/// Boundary conventions (documented, tested): a point exactly on a surface
/// belongs to the cell above it (`d4 >= C` counts as above); at `d3 = 1`
/// neither C3 nor C4 exists (both go to infinity), so every `d4 >= C2` is
/// domain 3.
#[inline]
pub fn domain(d3: f64, d4: f64, r2: f64) -> Domain {
    let c1 = Surface::C1.d4(d3, r2).unwrap_or(0.0);
    let c2 = Surface::C2.d4(d3, r2).unwrap_or(0.0);
    if d4 < c1 {
        return Domain::D1;
    }
    if d4 < c2 {
        return Domain::D2;
    }
    if d3 > 1.0 {
        match Surface::C3.d4(d3, r2) {
            Some(c3) if d4 >= c3 => Domain::D4,
            _ => Domain::D3,
        }
    } else if d3 < 1.0 {
        match Surface::C4.d4(d3, r2) {
            Some(c4) if d4 >= c4 => Domain::D5,
            _ => Domain::D3,
        }
    } else {
        Domain::D3
    }
}

/// Analytic class of a manipulator (docs/model.md §5 tables, `>=` goes up).
///
/// `r2 = 0` (and any r2 below the engine's floor) is classified in the limit
/// `r2 → 0⁺`, like the geometry ([`crate::singular::R2_FLOOR`]): at r2 = 0
/// exactly the surfaces degenerate (C1, C2, C3/C4 and E2 all become d4 = d3,
/// and at d3 = 1 C1 is undefined while its limit is 1/√2).
#[inline]
pub fn classify(man: &Manipulator) -> Class {
    let (d3, d4, r2) = (man.d3, man.d4, crate::singular::engine_manipulator(man).r2);
    let dom = domain(d3, d4, r2);
    let e = |s: Surface| s.d4(d3, r2).unwrap_or(f64::INFINITY);
    let wt = match dom {
        Domain::D1 => Topology::WT1,
        Domain::D2 => {
            if d4 < e(Surface::E1) {
                Topology::WT2
            } else if d4 < e(Surface::E2) {
                Topology::WT3
            } else {
                Topology::WT4
            }
        }
        Domain::D3 => {
            if d4 < e(Surface::E3) {
                Topology::WT5
            } else {
                Topology::WT6
            }
        }
        Domain::D4 => Topology::WT7,
        Domain::D5 => {
            if d4 < e(Surface::E3) {
                Topology::WT8
            } else {
                Topology::WT9
            }
        }
    };
    Class { domain: dom, wt }
}

/// Distance in `d4` from the manipulator to the nearest of the seven
/// surfaces (at the same `d3`, `r2`); used to stay away from boundaries.
pub fn distance_to_surfaces(man: &Manipulator) -> f64 {
    Surface::ALL
        .iter()
        .filter_map(|s| s.d4(man.d3, man.r2))
        .map(|v| (v - man.d4).abs())
        .fold(f64::INFINITY, f64::min)
}

/// Relative distance below which a manipulator is reported *near a
/// boundary*: closer than this to a classification surface, the geometric
/// cusp and node counts are not guaranteed to equal the analytic topology's
/// (the tests check them from this distance on, on both sides of every
/// surface).
pub const NEAR_SURFACE: f64 = 1e-4;

/// The nearest classification surface and the relative offset from it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SurfaceOffset {
    /// The nearest of the seven surfaces (at the same `d3`, `r2`).
    pub surface: Surface,
    /// Signed relative offset in `d4`: `(d4 − S(d3, r2)) / S(d3, r2)`;
    /// positive above the surface.
    pub offset: f64,
}

impl SurfaceOffset {
    /// The relative distance `|offset|`.
    pub fn distance(&self) -> f64 {
        self.offset.abs()
    }

    /// Closer than [`NEAR_SURFACE`]: the topology may change within the
    /// numerical margin of the geometry.
    pub fn near_boundary(&self) -> bool {
        self.distance() < NEAR_SURFACE
    }
}

impl std::fmt::Display for SurfaceOffset {
    /// `"0.31 % above C1"` (percent of the surface's `d4`; more digits when
    /// close).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let pct = 100.0 * self.offset.abs();
        let side = if self.offset >= 0.0 { "above" } else { "below" };
        let digits = if pct < 0.1 {
            4
        } else if pct < 10.0 {
            2
        } else {
            1
        };
        write!(f, "{pct:.digits$} % {side} {}", self.surface.label())
    }
}

/// The nearest surface in relative `d4` distance (E2 is defined
/// everywhere, so there always is one).
pub fn nearest_surface(man: &Manipulator) -> SurfaceOffset {
    // the surfaces where the classification reads them (the r2 → 0⁺ limit)
    let man = &crate::singular::engine_manipulator(man);
    let mut best = SurfaceOffset {
        surface: Surface::E2,
        offset: (man.d4 - man.d3) / man.d3,
    };
    for s in Surface::ALL {
        if let Some(v) = s.d4(man.d3, man.r2) {
            if v > 0.0 {
                let off = (man.d4 - v) / v;
                if off.abs() < best.offset.abs() {
                    best = SurfaceOffset {
                        surface: s,
                        offset: off,
                    };
                }
            }
        }
    }
    best
}

/// The nearest non-cuspidal manipulator with the same `r2`: rings of radius
/// 0.02, 0.04, … 5 around `(d3, d4)` in the (d3, d4) plane, 72 directions
/// each; the first ring with a non-cuspidal manipulator at least 2 % from
/// every classification surface gives the closest one of that ring (a
/// robust example, not a boundary case). `None` if the domain has none
/// within 5.
pub fn nearest_non_cuspidal(man: &Manipulator) -> Option<Manipulator> {
    nearest_non_cuspidal_with(man, |_| true)
}

/// [`nearest_non_cuspidal`] among the manipulators `accept` takes (say,
/// those that reach every waypoint of a path).
pub fn nearest_non_cuspidal_with(
    man: &Manipulator,
    accept: impl Fn(&Manipulator) -> bool,
) -> Option<Manipulator> {
    if classify(man).wt.cusps_nodes().0 == 0 && accept(man) {
        return Some(*man);
    }
    for ring in 1..=250 {
        let r = 0.02 * ring as f64;
        let mut best: Option<(f64, Manipulator)> = None;
        for k in 0..72 {
            let a = std::f64::consts::TAU * k as f64 / 72.0;
            let (d3, d4) = (man.d3() + r * a.cos(), man.d4() + r * a.sin());
            let Ok(m) = Manipulator::new(d3, d4, man.r2()) else {
                continue;
            };
            if classify(&m).wt.cusps_nodes().0 == 0
                && nearest_surface(&m).distance() > 0.02
                && accept(&m)
            {
                // prefer directions that change d3, d4 least in relative terms
                let cost = ((d3 - man.d3()) / man.d3()).hypot((d4 - man.d4()) / man.d4());
                if best.is_none_or(|b| cost < b.0) {
                    best = Some((cost, m));
                }
            }
        }
        if let Some((_, m)) = best {
            return Some(m);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_points_are_wt3() {
        for (d3, d4) in [(2.0, 1.5), (3.0, 1.7), (4.5, 2.9)] {
            let c = classify(&Manipulator::new(d3, d4, 1.0).unwrap());
            assert_eq!(c.wt, Topology::WT3, "({d3}, {d4})");
            assert_eq!(c.domain, Domain::D2);
        }
    }

    #[test]
    fn d3_equal_one_is_domain_three_above_c2() {
        let c2 = Surface::C2.d4(1.0, 1.0).unwrap();
        assert_eq!(domain(1.0, c2 + 10.0, 1.0), Domain::D3);
        assert_eq!(domain(1.0, c2, 1.0), Domain::D3);
        assert_eq!(domain(1.0, c2 - 1e-9, 1.0), Domain::D2);
    }

    #[test]
    fn on_surface_goes_up() {
        let c1 = Surface::C1.d4(2.0, 1.0).unwrap();
        assert_eq!(domain(2.0, c1, 1.0), Domain::D2);
        let e2 = 2.0;
        let m = Manipulator::new(2.0, e2, 1.0).unwrap();
        // d4 = d3 exactly: above E2 inside domain 2 → WT4 if still domain 2.
        if classify(&m).domain == Domain::D2 {
            assert_eq!(classify(&m).wt, Topology::WT4);
        }
    }

    #[test]
    fn nearest_surface_and_its_words() {
        // (2, 1.5, 1): E2 is d4 = 2, 25 % above d4 = 1.5
        let n = nearest_surface(&Manipulator::new(2.0, 1.5, 1.0).unwrap());
        assert_eq!(n.surface, Surface::E2);
        assert!((n.offset + 0.25).abs() < 1e-15);
        assert_eq!(n.to_string(), "25.0 % below E2");
        let c1 = Surface::C1.d4(1.8849, 1.0).unwrap();
        let n = nearest_surface(&Manipulator::new(1.8849, c1 * 1.00003, 1.0).unwrap());
        assert_eq!(n.surface, Surface::C1);
        assert!(n.near_boundary());
        assert_eq!(n.to_string(), "0.0030 % above C1");
    }

    #[test]
    fn r2_zero_is_classified_in_the_limit() {
        // at d3 = 1, r2 = 0 C1 is undefined; its limit r2 → 0⁺ is 1/√2, so
        // d4 = 0.5 is below it: WT1, as the geometry says (0 cusps, 0 nodes)
        let m = Manipulator::new(1.0, 0.5, 0.0).unwrap();
        assert_eq!(classify(&m).wt, Topology::WT1);
        let g = crate::topology::geometry(&m);
        assert_eq!((g.cusps, g.nodes), (0, 0));
        assert_eq!(
            classify(&Manipulator::new(1.0, 0.8, 0.0).unwrap()).domain,
            Domain::D2
        );
    }

    #[test]
    fn labels_round_trip() {
        for t in Topology::ALL {
            assert_eq!(Topology::from_label(t.label()), Some(t));
            assert_eq!(t.index(), t.label()[2..].parse::<usize>().unwrap());
        }
    }
}

/// Properties of a topology derived by the geometric engine (the same at
/// r2 = 0.25, 1, 2, 4)
/// (see `tests/geometry.rs`, which re-derives them on random members).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct TopologyProperties {
    /// Number of aspects.
    pub aspects: usize,
    /// A toroidal cavity exists.
    pub cavity: bool,
    /// A 4-solution region exists (quaternary manipulator).
    pub four_solution_region: bool,
    /// The region triplet.
    pub regions: crate::topology::RegionCounts,
}

impl Topology {
    /// The derived table (r2 = 1):
    ///
    /// | WT | aspects | cavity | 4-solution region | (cav, 2, 4) |
    /// |---|---|---|---|---|
    /// | 1 | 2 | yes | no | (1, 1, 0) |
    /// | 2 | 2 | yes | yes | (1, 1, 2) |
    /// | 3 | 2 | no | yes | (0, 1, 1) |
    /// | 4 | 6 | no | yes | (0, 1, 3) |
    /// | 5 | 5 | no | yes | (0, 1, 2) |
    /// | 6 | 5 | no | yes | (0, 2, 2) |
    /// | 7 | 6 | no | yes | (0, 2, 3) |
    /// | 8 | 4 | no | yes | (0, 1, 1) |
    /// | 9 | 4 | no | yes | (0, 2, 1) |
    pub fn properties(self) -> TopologyProperties {
        let (aspects, cavity, four_solution_region, (cavities, two, four)) = match self {
            Topology::WT1 => (2, true, false, (1, 1, 0)),
            Topology::WT2 => (2, true, true, (1, 1, 2)),
            Topology::WT3 => (2, false, true, (0, 1, 1)),
            Topology::WT4 => (6, false, true, (0, 1, 3)),
            Topology::WT5 => (5, false, true, (0, 1, 2)),
            Topology::WT6 => (5, false, true, (0, 2, 2)),
            Topology::WT7 => (6, false, true, (0, 2, 3)),
            Topology::WT8 => (4, false, true, (0, 1, 1)),
            Topology::WT9 => (4, false, true, (0, 2, 1)),
        };
        TopologyProperties {
            aspects,
            cavity,
            four_solution_region,
            regions: crate::topology::RegionCounts {
                cavities,
                two,
                four,
            },
        }
    }
}
