//! Maps over the `(d3, d4)` parameter plane for a fixed `r2`.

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
    /// Smallest d3.
    pub d3_min: f64,
    /// Largest d3.
    pub d3_max: f64,
    /// Smallest d4.
    pub d4_min: f64,
    /// Largest d4.
    pub d4_max: f64,
    /// Columns.
    pub w: usize,
    /// Rows.
    pub h: usize,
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

    /// `(d3, d4)` at the centre of pixel `(i, j)`.
    pub fn at(&self, i: usize, j: usize) -> (f64, f64) {
        let d3 = self.d3_min + (i as f64 + 0.5) * (self.d3_max - self.d3_min) / self.w as f64;
        let d4 = self.d4_max - (j as f64 + 0.5) * (self.d4_max - self.d4_min) / self.h as f64;
        (d3, d4)
    }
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
    use super::*;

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

/// Tolerance of the mean K⁻¹ in maps (SPEC §7: 1e-3).
pub const MAP_KINV_TOL: f64 = 1e-3;

impl MapIndex {
    /// All map indices.
    pub const ALL: [MapIndex; 3] = [MapIndex::KinvMean, MapIndex::KinvMax, MapIndex::Prop4];

    /// `kinv-mean`, `kinv-max`, `prop4` (the page's and the URL's name).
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

    /// Value of the index for one manipulator (`NaN` when invalid).
    pub fn value(self, d3: f64, d4: f64, r2: f64) -> f64 {
        let Ok(man) = Manipulator::new(d3, d4, r2) else {
            return f64::NAN;
        };
        match self {
            MapIndex::KinvMean => crate::indices::kinv_mean_tol(&man, MAP_KINV_TOL),
            MapIndex::KinvMax => crate::indices::kinv_max(&man, 32).0,
            MapIndex::Prop4 => {
                crate::indices::proportions(&crate::topology::Analysis::new(&man)).prop4
            }
        }
    }
}

/// An iso-value map filled progressively, coarse to fine.
///
/// Pass `k` computes the pixels on a lattice of stride `2^(L−k)` not computed
/// before and paints each over its `stride × stride` block, so a complete
/// (blocky) picture exists after the first pass and sharpens afterwards.
/// A caller (a web worker, a CLI loop) takes pixels from
/// [`Progressive::pending`] in bounded chunks, so it can report progress and
/// stop at any time: cancelling is simply not asking for more.
#[derive(Debug, Clone)]
pub struct Progressive {
    /// The grid.
    pub grid: Grid,
    /// Index computed.
    pub index: MapIndex,
    /// `r2` of the map.
    pub r2: f64,
    /// Values, row-major from the top-left (`NaN` = invalid manipulator or
    /// not yet painted).
    pub values: Vec<f64>,
    order: Vec<(u32, u32, u32)>,
    pos: usize,
}

impl Progressive {
    /// Prepares the map; nothing is computed yet.
    pub fn new(grid: Grid, index: MapIndex, r2: f64) -> Result<Progressive> {
        if !r2.is_finite() || r2 < 0.0 {
            return Err(Error::Negative {
                name: "r2",
                value: r2,
            });
        }
        let (w, h) = (grid.w, grid.h);
        let mut stride = 1usize;
        while stride * 2 <= w.max(h) / 4 {
            stride *= 2;
        }
        let mut order = Vec::with_capacity(w * h);
        let mut done = vec![false; w * h];
        let mut s = stride;
        loop {
            for j in (0..h).step_by(s) {
                for i in (0..w).step_by(s) {
                    if !done[j * w + i] {
                        done[j * w + i] = true;
                        order.push((i as u32, j as u32, s as u32));
                    }
                }
            }
            if s == 1 {
                break;
            }
            s /= 2;
        }
        Ok(Progressive {
            grid,
            index,
            r2,
            values: vec![f64::NAN; w * h],
            order,
            pos: 0,
        })
    }

    /// The pixels still to compute, in order: `(i, j, stride)`.
    pub fn pending(&self) -> &[(u32, u32, u32)] {
        &self.order[self.pos..]
    }

    /// Stores a computed value of pixel `(i, j)` painted over its block.
    pub fn paint(&mut self, i: usize, j: usize, stride: usize, v: f64) {
        let (w, h) = (self.grid.w, self.grid.h);
        for jj in j..(j + stride).min(h) {
            for ii in i..(i + stride).min(w) {
                self.values[jj * w + ii] = v;
            }
        }
    }

    /// Marks `n` pending pixels as done (after computing them elsewhere, e.g.
    /// in parallel, and storing them with [`Progressive::paint`]).
    pub fn advance(&mut self, n: usize) {
        self.pos = (self.pos + n).min(self.order.len());
    }

    /// Fraction done, in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        self.pos as f64 / self.order.len().max(1) as f64
    }

    /// `true` once every pixel is computed.
    pub fn is_done(&self) -> bool {
        self.pos >= self.order.len()
    }

    /// Number of pixels in the first (coarse) pass.
    pub fn coarse_len(&self) -> usize {
        let s0 = self.order.first().map(|o| o.2).unwrap_or(1);
        self.order.iter().take_while(|o| o.2 == s0).count()
    }
}

#[cfg(feature = "parallel")]
impl Progressive {
    /// Computes the whole map on all cores (rayon), pass by pass (coarse
    /// first), calling `progress(done, total)` after each chunk and stopping
    /// early (returning `false`) when `cancel` becomes true.
    pub fn run_parallel(
        &mut self,
        cancel: &std::sync::atomic::AtomicBool,
        mut progress: impl FnMut(usize, usize),
    ) -> bool {
        use rayon::prelude::*;
        let total = self.order.len();
        while !self.is_done() {
            if cancel.load(std::sync::atomic::Ordering::Relaxed) {
                return false;
            }
            let chunk: Vec<(u32, u32, u32)> = self.pending().iter().take(1024).copied().collect();
            let (grid, index, r2) = (self.grid, self.index, self.r2);
            let vals: Vec<f64> = chunk
                .par_iter()
                .map(|&(i, j, _)| {
                    let (d3, d4) = grid.at(i as usize, j as usize);
                    index.value(d3, d4, r2)
                })
                .collect();
            for (&(i, j, s), v) in chunk.iter().zip(vals) {
                self.paint(i as usize, j as usize, s as usize, v);
            }
            self.advance(chunk.len());
            progress(self.pos, total);
        }
        true
    }
}

#[cfg(test)]
mod progressive_tests {
    use super::*;

    /// Computes up to `budget` pending pixels in order, as a caller does.
    fn step(p: &mut Progressive, budget: usize) -> bool {
        let chunk: Vec<(u32, u32, u32)> = p.pending().iter().take(budget).copied().collect();
        for &(i, j, s) in &chunk {
            let (d3, d4) = p.grid.at(i as usize, j as usize);
            let v = p.index.value(d3, d4, p.r2);
            p.paint(i as usize, j as usize, s as usize, v);
        }
        p.advance(chunk.len());
        p.is_done()
    }

    #[test]
    fn progressive_visits_every_pixel_once_coarse_first() {
        let g = Grid::new((0.5, 4.5), (0.5, 4.5), 37, 23).unwrap();
        let p = Progressive::new(g, MapIndex::KinvMax, 1.0).unwrap();
        let mut seen = vec![0u8; 37 * 23];
        for &(i, j, _) in p.pending() {
            seen[j as usize * 37 + i as usize] += 1;
        }
        assert!(seen.iter().all(|&s| s == 1));
        let strides: Vec<u32> = p.pending().iter().map(|o| o.2).collect();
        assert!(strides.windows(2).all(|w| w[0] >= w[1]));
        assert!(p.coarse_len() < 37 * 23 / 4);
    }

    #[test]
    fn coarse_pass_paints_the_whole_map_and_steps_finish() {
        let g = Grid::new((1.0, 4.0), (0.5, 3.0), 16, 16).unwrap();
        let mut p = Progressive::new(g, MapIndex::KinvMax, 1.0).unwrap();
        let c = p.coarse_len();
        assert!(!step(&mut p, c));
        assert!(p.values.iter().all(|v| v.is_finite()));
        while !step(&mut p, 50) {}
        assert!((p.progress() - 1.0).abs() < 1e-12);
        // a value equals the direct computation
        let (d3, d4) = g.at(5, 7);
        assert_eq!(p.values[7 * 16 + 5], MapIndex::KinvMax.value(d3, d4, 1.0));
    }

    #[cfg(feature = "parallel")]
    #[test]
    fn parallel_run_equals_sequential_and_can_cancel() {
        use std::sync::atomic::AtomicBool;
        let g = Grid::new((1.0, 4.0), (0.5, 3.0), 12, 10).unwrap();
        let mut a = Progressive::new(g, MapIndex::KinvMean, 1.0).unwrap();
        let mut b = a.clone();
        while !step(&mut a, 17) {}
        let mut calls = 0;
        assert!(b.run_parallel(&AtomicBool::new(false), |_, _| calls += 1));
        assert_eq!(a.values, b.values);
        assert!(calls >= 1);
        let mut c = Progressive::new(g, MapIndex::KinvMean, 1.0).unwrap();
        assert!(!c.run_parallel(&AtomicBool::new(true), |_, _| {}));
        assert!(!c.is_done());
    }
}
