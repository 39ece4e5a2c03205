//! Maps over the `(d3, d4)` parameter plane for a fixed `r2`; over any two
//! parameters in [`classes`] (read within joint stops in [`within`]); the
//! progressive engine of the page's overlays in [`progressive`].

pub mod class_plan;
pub mod classes;
pub mod progressive;
pub mod within;

use crate::classify::{classify, Topology};
use crate::error::{Error, Result};
use crate::params::Manipulator;
use serde::{Deserialize, Serialize};

/// A rectangular window of the `(d3, d4)` plane sampled on a `w × h` grid.
///
/// Pixel `(i, j)` (column `i` from the left, row `j` from the top) is the
/// centre `d3 = d3_min + (i + ½)·Δ3`, `d4 = d4_max − (j + ½)·Δ4`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GridSpec")]
pub struct Grid {
    d3_min: f64,
    d3_max: f64,
    d4_min: f64,
    d4_max: f64,
    w: usize,
    h: usize,
}

/// The unvalidated fields a [`Grid`] is deserialised from.
#[derive(Deserialize)]
struct GridSpec {
    d3_min: f64,
    d3_max: f64,
    d4_min: f64,
    d4_max: f64,
    w: usize,
    h: usize,
}

impl TryFrom<GridSpec> for Grid {
    type Error = Error;
    fn try_from(g: GridSpec) -> Result<Grid> {
        Grid::new((g.d3_min, g.d3_max), (g.d4_min, g.d4_max), g.w, g.h)
    }
}

impl Grid {
    /// Validated constructor (finite, increasing bounds, 1 ≤ w, h ≤ 8192).
    pub fn new(d3: (f64, f64), d4: (f64, f64), w: usize, h: usize) -> Result<Grid> {
        let ok = [d3.0, d3.1, d4.0, d4.1].iter().all(|v| v.is_finite());
        if !ok || d3.1 <= d3.0 || d4.1 <= d4.0 {
            return Err(Error::InvalidGrid(
                "bounds must be finite and increasing".into(),
            ));
        }
        if w == 0 || h == 0 || w > 8192 || h > 8192 {
            return Err(Error::InvalidGrid(format!("size {w}x{h} outside 1..=8192")));
        }
        Ok(Grid {
            d3_min: d3.0,
            d3_max: d3.1,
            d4_min: d4.0,
            d4_max: d4.1,
            w,
            h,
        })
    }

    /// Smallest d3 (left edge).
    pub fn d3_min(&self) -> f64 {
        self.d3_min
    }

    /// Largest d3 (right edge).
    pub fn d3_max(&self) -> f64 {
        self.d3_max
    }

    /// Smallest d4 (bottom edge).
    pub fn d4_min(&self) -> f64 {
        self.d4_min
    }

    /// Largest d4 (top edge).
    pub fn d4_max(&self) -> f64 {
        self.d4_max
    }

    /// Columns.
    pub fn w(&self) -> usize {
        self.w
    }

    /// Rows.
    pub fn h(&self) -> usize {
        self.h
    }

    /// `(d3, d4)` at the centre of pixel `(i, j)`.
    pub fn at(&self, i: usize, j: usize) -> (f64, f64) {
        let d3 = self.d3_min + (i as f64 + 0.5) * (self.d3_max - self.d3_min) / self.w as f64;
        let d4 = self.d4_max - (j as f64 + 0.5) * (self.d4_max - self.d4_min) / self.h as f64;
        (d3, d4)
    }
}

/// What a plane map of the packages shows: the topology number, or an index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlaneIndex {
    /// The topology number 1–9 (0 where the parameters are invalid).
    Wt,
    /// An iso-value index (NaN where invalid).
    Index(MapIndex),
}

impl PlaneIndex {
    /// Parses `wt`, `kinv_mean`, `kinv_max`, `prop4` (or the `-` spellings).
    pub fn from_name(s: &str) -> Result<PlaneIndex> {
        match s {
            "wt" => Ok(PlaneIndex::Wt),
            other => MapIndex::from_name(other)
                .map(PlaneIndex::Index)
                .ok_or_else(|| {
                    Error::InvalidGrid(format!(
                        "unknown map index '{other}' (wt, kinv_mean, kinv_max, prop4)"
                    ))
                }),
        }
    }

    /// Its value at `(d3, d4, r2)`.
    pub fn value(self, d3: f64, d4: f64, r2: f64) -> f64 {
        match self {
            PlaneIndex::Index(i) => i.value(d3, d4, r2),
            PlaneIndex::Wt => Manipulator::new(d3, d4, r2)
                .map(|m| classify(&m).wt.index() as f64)
                .unwrap_or(0.0),
        }
    }
}

/// Most cells of one plane map of the packages (Python, npm): 4 million
/// (a 2000 × 2000 map).
pub const MAX_PLANE_CELLS: usize = 4_000_000;

/// A map's size as a program passes it: a whole number of cells from 1 to
/// [`MAX_PLANE_CELLS`] (a fraction, a negative or a non-finite size is
/// refused, not rounded).
pub fn plane_size(what: &'static str, v: f64) -> Result<usize> {
    if !(v.is_finite() && v >= 1.0 && v.fract() == 0.0 && v <= MAX_PLANE_CELLS as f64) {
        return Err(Error::InvalidGrid(format!(
            "{what} must be a whole number from 1 to {MAX_PLANE_CELLS} (got {})",
            crate::error::short(v)
        )));
    }
    Ok(v as usize)
}

/// The cell centres of a `w × h` plane map over `d3 × d4` (both
/// increasing: `values[j·w + i]` at `(d3[i], d4[j])`, rows by increasing
/// d4, as plotting libraries expect). Errors: non-finite or empty ranges, no
/// cell, more than [`MAX_PLANE_CELLS`] cells.
pub fn plane_cells(
    d3: (f64, f64),
    d4: (f64, f64),
    w: usize,
    h: usize,
) -> Result<(Vec<f64>, Vec<f64>)> {
    let ok = [d3.0, d3.1, d4.0, d4.1].iter().all(|v| v.is_finite());
    if !ok || d3.1 <= d3.0 || d4.1 <= d4.0 {
        return Err(Error::InvalidGrid(
            "a map needs finite ranges with min < max".into(),
        ));
    }
    if w == 0 || h == 0 || w.saturating_mul(h) > MAX_PLANE_CELLS {
        return Err(Error::InvalidGrid(format!(
            "a map of {w} x {h} cells: it needs 1 <= columns x rows <= {MAX_PLANE_CELLS}"
        )));
    }
    let centres = |(a, b): (f64, f64), n: usize| -> Vec<f64> {
        (0..n)
            .map(|i| a + (i as f64 + 0.5) * (b - a) / n as f64)
            .collect()
    };
    Ok((centres(d3, w), centres(d4, h)))
}

/// Topology of every pixel of `grid` for `r2`, row-major from the top-left:
/// `Some(WT)` or `None` where the parameters are not a valid manipulator.
pub fn classification_map(grid: &Grid, r2: f64) -> Vec<Option<Topology>> {
    let mut out = Vec::with_capacity(grid.w * grid.h);
    for j in 0..grid.h {
        for i in 0..grid.w {
            let (d3, d4) = grid.at(i, j);
            out.push(Manipulator::new(d3, d4, r2).ok().map(|m| classify(&m).wt));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn plane_maps_have_increasing_cell_centres_and_name_their_index() {
        let (d3, d4) = plane_cells((0.0, 4.0), (1.0, 2.0), 4, 2).unwrap();
        assert_eq!(d3, vec![0.5, 1.5, 2.5, 3.5]);
        assert_eq!(d4, vec![1.25, 1.75]);
        assert!(plane_cells((0.0, 4.0), (1.0, 2.0), 2001, 2000).is_err());
        assert!(plane_cells((0.0, 4.0), (1.0, 2.0), 0, 2).is_err());
        assert!(plane_cells((1.0, 1.0), (1.0, 2.0), 2, 2).is_err());
        assert!(plane_cells((0.0, f64::NAN), (1.0, 2.0), 2, 2).is_err());
        assert_eq!(plane_size("rows", 3.0).unwrap(), 3);
        for bad in [2.5, -1.0, 0.0, f64::NAN, 1e7] {
            assert!(plane_size("rows", bad).is_err(), "{bad}");
        }
        assert_eq!(
            PlaneIndex::from_name("wt").unwrap().value(2.0, 1.5, 1.0),
            3.0
        );
        assert_eq!(
            PlaneIndex::from_name("wt").unwrap().value(-1.0, 1.5, 1.0),
            0.0
        );
        assert!(PlaneIndex::from_name("kinv-mean")
            .unwrap()
            .value(-1.0, 1.5, 1.0)
            .is_nan());
        assert!(PlaneIndex::from_name("banana")
            .unwrap_err()
            .to_string()
            .contains("unknown map index"));
    }

    use super::*;

    #[test]
    fn an_index_over_any_parameters_is_the_familys_on_the_family_and_the_general_one_off_it() {
        use classes::RobotParams;
        let fam = RobotParams::DEFAULT.with(classes::Param::D3, 2.5);
        let off = fam.with(classes::Param::Alpha3, 87.0);
        let r = off.robot().unwrap();
        let k = crate::general::kinv::kinv_stats(&r);
        for index in [MapIndex::KinvMean, MapIndex::KinvMax, MapIndex::Prop4] {
            assert_eq!(
                index.value_of(&fam, &[]),
                index.value_from(2.5, 1.5, 1.0, &[])
            );
            let v = index.value_of(&off, &[]).0;
            match index {
                MapIndex::KinvMean => assert_eq!(v, k.mean),
                MapIndex::KinvMax => assert_eq!(v, k.max),
                // against every cell of a finer grid solved
                MapIndex::Prop4 => {
                    let full = crate::general::indices::proportions(&r).prop4;
                    assert!((v - full).abs() < 2.5e-3, "{v} vs {full}");
                }
            }
            let bad = fam.with(classes::Param::Alpha2, 0.0);
            assert!(index.value_of(&bad, &[]).0.is_nan());
        }
    }

    #[test]
    fn map_contains_the_reference_point() {
        let g = Grid::new((0.0, 5.0), (0.0, 5.0), 100, 100).unwrap();
        let m = classification_map(&g, 1.0);
        // pixel of (2, 1.5): i = 2/0.05 − 0.5 ≈ 39.5, j = (5 − 1.5)/0.05 − 0.5 ≈ 69.5
        assert_eq!(m[69 * 100 + 40], Some(Topology::WT3));
        assert!(Grid::new((1.0, 0.0), (0.0, 1.0), 10, 10).is_err());
        assert!(Grid::new((0.0, 1.0), (0.0, 1.0), 0, 10).is_err());
    }
}

/// The index drawn by an iso-value map (serialised as its name:
/// `kinv-mean`, `kinv-max`, `prop4`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MapIndex {
    /// Mean of K⁻¹ over the joint torus (to [`MAP_KINV_TOL`]).
    KinvMean,
    /// Maximum of K⁻¹.
    KinvMax,
    /// Area ratio of the 4-solution region (paper's `prop4`).
    Prop4,
}

/// Tolerance of the mean K⁻¹ in maps (docs/model.md §6: maps to 1e-3).
pub const MAP_KINV_TOL: f64 = 1e-3;

/// Quadrature tolerance of the area-ratio maps (per segment, relative to
/// `ρmax²`; single values use [`crate::indices::QUAD_TOL`]).
pub const MAP_QUAD_TOL: f64 = 1e-6;

impl MapIndex {
    /// All map indices.
    pub const ALL: [MapIndex; 3] = [MapIndex::KinvMean, MapIndex::KinvMax, MapIndex::Prop4];

    /// `kinv-mean`, `kinv-max`, `prop4` (its name in every front end).
    pub fn name(self) -> &'static str {
        match self {
            MapIndex::KinvMean => "kinv-mean",
            MapIndex::KinvMax => "kinv-max",
            MapIndex::Prop4 => "prop4",
        }
    }

    /// Parses `kinv-mean`, `kinv-max`, `prop4`.
    pub fn from_name(s: &str) -> Option<MapIndex> {
        match s {
            "kinv-mean" | "kinv_mean" => Some(MapIndex::KinvMean),
            "kinv-max" | "kinv_max" => Some(MapIndex::KinvMax),
            "prop4" => Some(MapIndex::Prop4),
            _ => None,
        }
    }

    /// Human label.
    pub fn label(self) -> &'static str {
        match self {
            MapIndex::KinvMean => "mean K⁻¹",
            MapIndex::KinvMax => "max K⁻¹",
            MapIndex::Prop4 => "4-solution area ratio",
        }
    }

    /// [`MapIndex::value`] from `hints` (max K⁻¹: the local maxima of
    /// neighbouring pixels, see [`crate::indices::kinv_max_map_from`];
    /// ignored by the other indices), with the maxima found (max K⁻¹ only).
    pub fn value_from(self, d3: f64, d4: f64, r2: f64, hints: &[[f64; 2]]) -> (f64, Vec<[f64; 2]>) {
        match self {
            MapIndex::KinvMax => match Manipulator::new(d3, d4, r2) {
                Ok(man) => crate::indices::kinv_max_map_from(&man, hints),
                Err(_) => (f64::NAN, Vec::new()),
            },
            _ => (self.value(d3, d4, r2), Vec::new()),
        }
    }

    /// [`MapIndex::value_from`] for the robot of `p`, any 3R (a map over any
    /// two parameters): for a robot of the family exactly the family's
    /// value; for another, K⁻¹'s mean or max over its torus
    /// ([`crate::general::kinv::kinv_stats`], to [`crate::general::kinv::KINV_TOL`]),
    /// or its 4-solution area ratio on the section grid around its images
    /// ([`crate::general::indices::prop4_map`], within 2.5e-3). `NaN` when
    /// `p` is no valid robot.
    pub fn value_of(self, p: &classes::RobotParams, hints: &[[f64; 2]]) -> (f64, Vec<[f64; 2]>) {
        let Ok(r) = p.robot() else {
            return (f64::NAN, Vec::new());
        };
        if let Some(m) = r.as_family() {
            return self.value_from(m.d3(), m.d4(), m.r2(), hints);
        }
        match self {
            MapIndex::KinvMean => (crate::general::kinv::kinv_stats(&r).mean, Vec::new()),
            // (no hints: the family's neighbours fold theirs to θ2 ∈ [0, π])
            MapIndex::KinvMax => (crate::general::kinv::kinv_stats(&r).max, Vec::new()),
            MapIndex::Prop4 => (crate::general::indices::prop4_map(&r), Vec::new()),
        }
    }

    /// Value of the index for one manipulator (`NaN` when invalid).
    pub fn value(self, d3: f64, d4: f64, r2: f64) -> f64 {
        let Ok(man) = Manipulator::new(d3, d4, r2) else {
            return f64::NAN;
        };
        match self {
            MapIndex::KinvMean => crate::indices::kinv_mean_tol(&man, MAP_KINV_TOL),
            MapIndex::KinvMax => crate::indices::kinv_max_map(&man),
            MapIndex::Prop4 => crate::topology::Analysis::prop4_only(&man, MAP_QUAD_TOL),
        }
    }
}

pub use progressive::Progressive;
