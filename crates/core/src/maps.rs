//! Maps over the `(d3, d4)` parameter plane for a fixed `r2`.

use crate::classify::{classify, Topology};
use crate::error::{Error, Result};
use crate::params::Manipulator;
use serde::Serialize;

/// A rectangular window of the `(d3, d4)` plane sampled on a `w × h` grid.
///
/// Pixel `(i, j)` (column `i` from the left, row `j` from the top) is the
/// centre `d3 = d3_min + (i + ½)·Δ3`, `d4 = d4_max − (j + ½)·Δ4`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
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

/// The index drawn by an iso-value map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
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
/// [`Progressive::step`] does a bounded amount of work, so a caller (a web
/// worker, a CLI loop) can report progress and stop at any time: cancelling
/// is simply not calling `step` again.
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

    /// Computes up to `budget` pixels; returns `true` when the map is complete.
    pub fn step(&mut self, budget: usize) -> bool {
        let end = (self.pos + budget).min(self.order.len());
        for k in self.pos..end {
            let (i, j, s) = self.order[k];
            let (d3, d4) = self.grid.at(i as usize, j as usize);
            let v = self.index.value(d3, d4, self.r2);
            self.paint(i as usize, j as usize, s as usize, v);
        }
        self.pos = end;
        self.is_done()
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

/// The colour scale of the iso-value maps: a 5-stop piecewise-linear
/// approximation of viridis (perceptually ordered, colour-blind safe),
/// `t ∈ [0, 1]` (clamped; non-finite → 0), as 8-bit RGB. Shared by the page
/// and the command line so both draw the same colours.
pub fn viridis(t: f64) -> [u8; 3] {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    } * 4.0;
    let k = (t.floor() as usize).min(3);
    let f = t - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let mix = |i: usize| (a[i] + f * (b[i] - a[i])).round() as u8;
    [mix(0), mix(1), mix(2)]
}

/// Iso-lines of `values` (row-major, `grid`) at `level`, by marching squares
/// on the pixel centres; returns segments `[(d3, d4); 2]`.
pub fn iso_segments(grid: &Grid, values: &[f64], level: f64) -> Vec<[(f64, f64); 2]> {
    let (w, h) = (grid.w, grid.h);
    let mut out = Vec::new();
    if w < 2 || h < 2 || values.len() != w * h {
        return out;
    }
    let v = |i: usize, j: usize| values[j * w + i];
    let lerp = |a: (f64, f64), b: (f64, f64), va: f64, vb: f64| {
        let t = ((level - va) / (vb - va)).clamp(0.0, 1.0);
        (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
    };
    for j in 0..h - 1 {
        for i in 0..w - 1 {
            let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let vals: Vec<f64> = c.iter().map(|&(a, b)| v(a, b)).collect();
            if vals.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let pts: Vec<(f64, f64)> = c.iter().map(|&(a, b)| grid.at(a, b)).collect();
            let mut cross = Vec::with_capacity(4);
            for e in 0..4 {
                let (a, b) = (e, (e + 1) % 4);
                if (vals[a] < level) != (vals[b] < level) {
                    cross.push(lerp(pts[a], pts[b], vals[a], vals[b]));
                }
            }
            if cross.len() == 2 {
                out.push([cross[0], cross[1]]);
            } else if cross.len() == 4 {
                out.push([cross[0], cross[1]]);
                out.push([cross[2], cross[3]]);
            }
        }
    }
    out
}

/// For each topology present in `classes` (from [`classification_map`]),
/// the point of its largest cell farthest from any other class (a good
/// place for a label): `(WT, d3, d4)`.
pub fn label_points(grid: &Grid, classes: &[Option<Topology>]) -> Vec<(Topology, f64, f64)> {
    let (w, h) = (grid.w, grid.h);
    let mut dist = vec![u32::MAX; w * h];
    let mut queue = std::collections::VecDeque::new();
    for j in 0..h {
        for i in 0..w {
            let k = j * w + i;
            let me = classes[k];
            let border = i == 0
                || j == 0
                || i + 1 == w
                || j + 1 == h
                || [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .any(|&(a, b)| {
                        let (x, y) = (i as i64 + a, j as i64 + b);
                        classes[(y as usize) * w + x as usize] != me
                    });
            if border {
                dist[k] = 0;
                queue.push_back(k);
            }
        }
    }
    while let Some(k) = queue.pop_front() {
        let (i, j) = (k % w, k / w);
        for (a, b) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
            let (x, y) = (i as i64 + a, j as i64 + b);
            if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                continue;
            }
            let n = y as usize * w + x as usize;
            if classes[n] == classes[k] && dist[n] == u32::MAX {
                dist[n] = dist[k] + 1;
                queue.push_back(n);
            }
        }
    }
    let mut best: Vec<(Topology, u32, usize)> = Vec::new();
    for (k, c) in classes.iter().enumerate() {
        let Some(t) = c else { continue };
        match best.iter_mut().find(|b| b.0 == *t) {
            Some(b) if dist[k] > b.1 => {
                b.1 = dist[k];
                b.2 = k;
            }
            Some(_) => {}
            None => best.push((*t, dist[k], k)),
        }
    }
    best.sort_by_key(|b| b.0);
    best.into_iter()
        .map(|(t, _, k)| {
            let (d3, d4) = grid.at(k % w, k / w);
            (t, d3, d4)
        })
        .collect()
}

#[cfg(test)]
mod progressive_tests {
    use super::*;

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
        assert!(!p.step(c));
        assert!(p.values.iter().all(|v| v.is_finite()));
        while !p.step(50) {}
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
        while !a.step(17) {}
        let mut calls = 0;
        assert!(b.run_parallel(&AtomicBool::new(false), |_, _| calls += 1));
        assert_eq!(a.values, b.values);
        assert!(calls >= 1);
        let mut c = Progressive::new(g, MapIndex::KinvMean, 1.0).unwrap();
        assert!(!c.run_parallel(&AtomicBool::new(true), |_, _| {}));
        assert!(!c.is_done());
    }

    #[test]
    fn viridis_ends_and_monotone_lightness() {
        assert_eq!(viridis(0.0), [68, 1, 84]);
        assert_eq!(viridis(1.0), [253, 231, 37]);
        assert_eq!(viridis(f64::NAN), viridis(0.0));
        let luma = |c: [u8; 3]| 0.3 * c[0] as f64 + 0.59 * c[1] as f64 + 0.11 * c[2] as f64;
        for k in 0..100 {
            assert!(luma(viridis(k as f64 / 100.0)) <= luma(viridis((k + 1) as f64 / 100.0)));
        }
    }

    #[test]
    fn iso_segments_of_a_linear_field_lie_on_the_level() {
        let g = Grid::new((0.0, 1.0), (0.0, 1.0), 20, 20).unwrap();
        let vals: Vec<f64> = (0..400).map(|k| g.at(k % 20, k / 20).0).collect();
        let segs = iso_segments(&g, &vals, 0.5);
        assert!(!segs.is_empty());
        for s in segs {
            assert!((s[0].0 - 0.5).abs() < 1e-12 && (s[1].0 - 0.5).abs() < 1e-12);
        }
    }

    #[test]
    fn label_points_fall_in_their_cell() {
        let g = Grid::new((0.0, 5.0), (0.0, 5.0), 120, 120).unwrap();
        let cls = classification_map(&g, 1.0);
        let pts = label_points(&g, &cls);
        assert_eq!(pts.len(), 9);
        for (t, d3, d4) in pts {
            let m = Manipulator::new(d3, d4, 1.0).unwrap();
            assert_eq!(classify(&m).wt, t);
        }
    }
}
