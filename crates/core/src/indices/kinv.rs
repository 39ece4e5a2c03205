//! The inverse condition number K⁻¹ over the joint torus: its value, its mean
//! (kink-corrected trapezoidal grid, refined to [`super::KINV_TOL`]) and its
//! maximum (grid peaks refined by a compass search).
//!
//! `K⁻¹(θ2, θ3) = σmin/σmax = sqrt(λmin/λmax)` of `G = JᵀJ`, which does not
//! depend on θ1. `G` is also invariant (up to the congruence
//! `diag(1, −1, 1)`) under `θ2 → −θ2`, so the mean is integrated over
//! `θ2 ∈ [0, π]` only. The smallest eigenvalue is taken from
//! `λmin = det(J)²/(λmid·λmax)`, which keeps relative accuracy near
//! singularities.

use super::KINV_TOL;
use crate::kinematics::gram_sc;
use crate::math::eigen::sym3_top_two_from;
use crate::math::periodic::{bernoulli2, kink_correction};
use crate::params::Manipulator;
use serde::Serialize;
use std::f64::consts::PI;

/// `K⁻¹` at `(θ2, θ3)`, in `[0, 1]`.
pub fn kinv(man: &Manipulator, theta2: f64, theta3: f64) -> f64 {
    let (s2, c2) = theta2.sin_cos();
    let (s3, c3) = theta3.sin_cos();
    kinv_sc(man, s2, c2, s3, c3)
}

/// [`kinv`] from precomputed `sin`/`cos` of θ2 and θ3.
pub fn kinv_sc(man: &Manipulator, s2: f64, c2: f64, s3: f64, c3: f64) -> f64 {
    kinv_sc_from(man, s2, c2, s3, c3, f64::INFINITY).0
}

/// [`kinv_sc`] and `λmax`, Newton for `λmax` starting from `guess` (a
/// neighbouring sample's `λmax`, see [`crate::math::eigen::sym3_top_two_from`]).
pub fn kinv_sc_from(
    man: &Manipulator,
    s2: f64,
    c2: f64,
    s3: f64,
    c3: f64,
    guess: f64,
) -> (f64, f64) {
    let g = gram_sc(man, s2, c2, s3, c3);
    // det J = d4·m·[s3 + (d3·s3 − r2·c3)·c2]
    let d = man.d4 * (man.d3 + man.d4 * c3) * (s3 + (man.d3 * s3 - man.r2 * c3) * c2);
    let (l_mid, l_max) = sym3_top_two_from(g, d * d, guess);
    if l_max <= 0.0 || l_mid <= 0.0 {
        return (0.0, l_max);
    }
    // sqrt(λmin/λmax) with λmin = det²/(λmid·λmax)
    ((d.abs() / (l_max * l_mid.sqrt())).clamp(0.0, 1.0), l_max)
}

/// K⁻¹ sampled on an `n × n` periodic grid, rows `θ2 = i·h` for
/// `i = 0 ..= n/2` (the other half follows from the θ2 symmetry), columns
/// `θ3 = −π + j·h`, `h = 2π/n`; with the kinks of every row.
struct KGrid {
    n: usize,
    vals: Vec<f64>,
    /// Per row, the kinks `(θ3, J)` of K⁻¹ along θ3 (see [`row_kinks`]).
    kinks: Vec<Vec<(f64, f64)>>,
    /// The kink of the row mean along θ2 when `r2 = 0` (see
    /// [`singular_row_kink`]).
    row_kink: Option<(f64, f64)>,
}

/// With `r2 = 0` and `d3 > 1` the whole row `1 + d3·c2 = 0` is singular
/// (`det J = d4·m·s3·(1 + d3·c2)`), and the row mean `R(θ2)` has a kink
/// there: `R = |1 + d3·c2|·H(θ2)` with `H` the row mean of
/// `|d4·m·s3|·g` (`g` as in [`row_kinks`]), so at `θ2* = acos(−1/d3)` the
/// jump of `R'` is `2·d3·sin θ2*·H(θ2*)`. `H` is integrated on the `n`
/// columns with its own kink corrections (at `s3 = 0` and `m = 0`).
///
/// For a small `r2 > 0` the row is nearly singular: `R` behaves like
/// `H·√((1 + d3·c2)² + (r2·c2)²)`, a kink rounded over a θ2-width
/// `w = (r2/d3)/(d3·sin θ2*)`. While `w < h/20` the kink model is used (its
/// error is of order `h·w·H`); above, the grid has to resolve the rounded
/// kink and the refinement test decides. Returns `(θ2*, jump)`.
fn singular_row_kink(man: &Manipulator, n: usize) -> Option<(f64, f64)> {
    if man.d3 <= 1.0 {
        return None;
    }
    let t2 = (-1.0 / man.d3).acos();
    let (s2, c2) = t2.sin_cos();
    let w = (man.r2 / man.d3) / (man.d3 * s2);
    if w >= (2.0 * PI / n as f64) / 20.0 {
        return None;
    }
    let g = |s3: f64, c3: f64| -> f64 {
        let (l_mid, l_max) = sym3_top_two_from(gram_sc(man, s2, c2, s3, c3), 0.0, f64::INFINITY);
        if l_mid > 0.0 && l_max > 0.0 {
            1.0 / (l_max * l_mid.sqrt())
        } else {
            0.0
        }
    };
    let h = 2.0 * PI / n as f64;
    let sum: f64 = (0..n)
        .map(|j| {
            let (s3, c3) = (-PI + j as f64 * h).sin_cos();
            (man.d4 * (man.d3 + man.d4 * c3) * s3).abs() * g(s3, c3)
        })
        .sum();
    // kinks of |d4·m·s3|: s3 = 0 (θ3 = 0, π) and m = 0 (θ3 = ±β)
    let mut at = vec![0.0, PI];
    if man.d3 < man.d4 {
        let beta = (-man.d3 / man.d4).acos();
        at.extend([beta, -beta]);
    }
    let corr: f64 = at
        .into_iter()
        .map(|t3: f64| {
            let (s3, c3) = t3.sin_cos();
            let m = man.d3 + man.d4 * c3;
            let dprod = man.d4 * (-man.d4 * s3 * s3 + m * c3);
            let jump = 2.0 * dprod.abs() * g(s3, c3);
            let phi = ((t3 + PI) / h).rem_euclid(1.0);
            0.5 * jump * h * h * bernoulli2(phi)
        })
        .sum();
    let h_mean = sum / n as f64 + corr / (2.0 * PI);
    Some((t2, 2.0 * man.d3 * s2 * h_mean))
}

/// The kinks of K⁻¹ along the row `θ2` (fixed), as `(s, J)`: the zeros `s`
/// of `det J` in θ3 — the branches `θ3 = f(θ2)`, `f(θ2) + π` and, when
/// `d3 < d4`, the lines `m = 0` (`θ3 = ±β`) — and the jumps `J` of
/// `∂K⁻¹/∂θ3` there.
///
/// `K⁻¹ = |det J|·g` with `g = 1/(λmax·√λmid)` smooth where `λmid > 0`
/// (from `λmin·λmid·λmax = det²`), so `J = 2·|∂det/∂θ3|·g` at `s`, with
/// `det = d4·m·b`, `m = d3 + d4·c3`, `b = s3·(1 + d3·c2) − r2·c2·c3`:
/// `∂det/∂θ3 = d4·(m'·b + m·b')`, `m' = −d4·s3`,
/// `b' = c3·(1 + d3·c2) + r2·c2·s3`.
fn row_kinks(man: &Manipulator, s2: f64, c2: f64) -> Vec<(f64, f64)> {
    let f = (man.r2 * c2).atan2(1.0 + man.d3 * c2);
    let mut at: Vec<f64> = vec![f, f + PI];
    if man.d3 < man.d4 {
        let beta = (-man.d3 / man.d4).acos();
        at.extend([beta, -beta]);
    }
    at.into_iter()
        .filter_map(|t3| {
            let (s3, c3) = t3.sin_cos();
            let m = man.d3 + man.d4 * c3;
            let b = s3 * (1.0 + man.d3 * c2) - man.r2 * c2 * c3;
            let dm = -man.d4 * s3;
            let db = c3 * (1.0 + man.d3 * c2) + man.r2 * c2 * s3;
            let ddet = man.d4 * (dm * b + m * db);
            let (l_mid, l_max) =
                sym3_top_two_from(gram_sc(man, s2, c2, s3, c3), 0.0, f64::INFINITY);
            (l_mid > 0.0 && l_max > 0.0).then(|| (t3, 2.0 * ddet.abs() / (l_max * l_mid.sqrt())))
        })
        .collect()
}

impl KGrid {
    fn new(man: &Manipulator, n: usize) -> KGrid {
        KGrid::build(man, n, true)
    }

    /// The values only, without the kink corrections of the mean (the
    /// maximum needs none).
    fn values_only(man: &Manipulator, n: usize) -> KGrid {
        KGrid::build(man, n, false)
    }

    fn build(man: &Manipulator, n: usize, with_kinks: bool) -> KGrid {
        let n = (n.max(8) + 3) & !3; // divisible by 4, so the half-grid is nested
        let h = 2.0 * PI / n as f64;
        let cols: Vec<(f64, f64)> = (0..n).map(|j| (-PI + j as f64 * h).sin_cos()).collect();
        let mut vals = Vec::with_capacity((n / 2 + 1) * n);
        let mut kinks = Vec::with_capacity(n / 2 + 1);
        for i in 0..=n / 2 {
            let (s2, c2) = (i as f64 * h).sin_cos();
            // λmax of the previous column starts Newton for the next
            let mut guess = f64::INFINITY;
            vals.extend(cols.iter().map(|&(s3, c3)| {
                let (v, l) = kinv_sc_from(man, s2, c2, s3, c3, guess);
                guess = l;
                v
            }));
            if with_kinks {
                kinks.push(row_kinks(man, s2, c2));
            }
        }
        let row_kink = if with_kinks {
            singular_row_kink(man, n)
        } else {
            None
        };
        KGrid {
            n,
            vals,
            kinks,
            row_kink,
        }
    }

    fn rows(&self) -> usize {
        self.n / 2 + 1
    }

    /// Periodic trapezoidal mean using every `step`-th node (1 or 2), each
    /// row corrected for its kinks.
    ///
    /// For a periodic function with a jump `J` of the derivative at `s`, the
    /// trapezoidal rule of step `h` on the nodes `x0 + j·h` errs by
    /// `−J·h²·B2(φ)/2 + O(h⁴)`, `φ = frac((s − x0)/h)` (Euler–Maclaurin on
    /// the two smooth sides); adding it back leaves the error of the smooth
    /// part, which is spectrally small.
    fn mean(&self, step: usize) -> f64 {
        let n = self.n;
        let half = n / 2;
        let m = n / step;
        let hs = 2.0 * PI / m as f64;
        let mut sum = 0.0;
        for i in (0..=half).step_by(step) {
            let w = if i == 0 || i == half { 1.0 } else { 2.0 };
            let row: f64 = self.vals[i * n..(i + 1) * n].iter().step_by(step).sum();
            let corr = kink_correction(&self.kinks[i], -PI, hs);
            sum += w * (row / m as f64 + corr / (2.0 * PI));
        }
        // the same correction along θ2 for a singular row (at ±θ2*)
        let outer: f64 = self.row_kink.map_or(0.0, |(t2, jump)| {
            kink_correction(&[(t2, jump), (-t2, jump)], 0.0, hs) / (2.0 * PI)
        });
        sum / m as f64 + outer
    }

    /// The kink-corrected mean and its change against the nested half grid;
    /// the mean is clamped to `[0, 1]`, the range of K⁻¹ (the correction
    /// assumes K⁻¹ smooth on the grid scale away from its kinks; for extreme
    /// manipulators, e.g. `d4 ≪ d3` where K⁻¹ is tiny and sharp everywhere,
    /// it can overshoot until the grid refines).
    ///
    /// (Choosing, per grid, whichever of the corrected and the plain rule
    /// changed less was tried and dropped: the plain rule's change is
    /// sometimes small by chance — 9e-5 on a 32-grid whose error is 1.6e-3.)
    fn estimate(&self) -> (f64, f64) {
        let (c1, c2) = (self.mean(1), self.mean(2));
        (c1.clamp(0.0, 1.0), (c1 - c2).abs())
    }

    /// Local maxima `(value, θ2, θ3)`, best first: nodes no lower than
    /// their 8 neighbours (θ2 reflected through 0 and π, θ3 wrapped).
    fn peaks(&self) -> Vec<(f64, f64, f64)> {
        let (n, rows) = (self.n, self.rows());
        let h = 2.0 * PI / n as f64;
        // row indices of the neighbours above and below, reflected
        let reflect = |i: isize| -> usize {
            if i < 0 {
                (-i) as usize
            } else if i as usize >= rows {
                2 * (rows - 1) - i as usize
            } else {
                i as usize
            }
        };
        let mut peaks = Vec::new();
        for i in 0..rows {
            let row = |r: usize| &self.vals[r * n..(r + 1) * n];
            let (up, mid, down) = (
                row(reflect(i as isize - 1)),
                row(i),
                row(reflect(i as isize + 1)),
            );
            for j in 0..n {
                let v = mid[j];
                let (l, r) = ((j + n - 1) % n, (j + 1) % n);
                if mid[l] <= v
                    && mid[r] <= v
                    && up[l] <= v
                    && up[j] <= v
                    && up[r] <= v
                    && down[l] <= v
                    && down[j] <= v
                    && down[r] <= v
                {
                    peaks.push((v, i as f64 * h, -PI + j as f64 * h));
                }
            }
        }
        peaks.sort_by(|a, b| b.0.total_cmp(&a.0));
        peaks
    }
}

/// Mean of K⁻¹ on an `n × n` periodic grid (trapezoidal rule), using the θ2
/// symmetry.
pub fn kinv_mean_grid(man: &Manipulator, n: usize) -> f64 {
    KGrid::new(man, n).estimate().0
}

/// Result of the K⁻¹ computation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Kinv {
    /// Mean of K⁻¹ over the torus.
    pub mean: f64,
    /// Maximum of K⁻¹.
    pub max: f64,
    /// `[θ2, θ3]` (radians) where the maximum is reached.
    pub max_at: [f64; 2],
    /// Grid size that met the tolerance for the mean.
    pub grid: usize,
    /// Change of the mean on the last halving of the step.
    pub mean_change: f64,
}

/// Mean and maximum of K⁻¹, both to [`KINV_TOL`].
///
/// The mean is the kink-corrected trapezoidal rule (see `KGrid::mean`) on
/// a 64×64 grid, compared with its nested 32×32 subgrid; while halving the
/// step changes it by `KINV_TOL` or more, the next grid of the sequence
/// 96, 192, 384, 768 is tried (each against its own nested half). The
/// maximum starts from the grid's best local maxima and is polished by a
/// compass search down to a step of 1e-7 rad.
pub fn kinv_stats(man: &Manipulator) -> Kinv {
    let (grid, mean, change) = converged_grid(man, 64, KINV_TOL);
    let (max, max_at) = refine_max(man, &grid);
    Kinv {
        mean,
        max,
        max_at,
        grid: grid.n,
        mean_change: change,
    }
}

/// The first grid of `first, 64, 96, 192, 384, 768` (sizes above `first`) whose
/// mean changes by less than `tol` against its nested half, its mean and
/// that change (the last grid when none does); see [`KGrid::estimate`].
fn converged_grid(man: &Manipulator, first: usize, tol: f64) -> (KGrid, f64, f64) {
    let mut grid = KGrid::new(man, first);
    let (mut mean, mut change) = grid.estimate();
    for n in [64, 96, 192, 384, 768] {
        if change < tol {
            break;
        }
        if n <= grid.n {
            continue;
        }
        grid = KGrid::new(man, n);
        (mean, change) = grid.estimate();
    }
    (grid, mean, change)
}

/// Mean of K⁻¹ to the tolerance `tol`, for maps: as [`kinv_stats`] from a
/// 32×32 grid (against its nested 16×16).
///
/// (A Richardson extrapolation of two plain trapezoidal grids was tried and
/// rejected: on some manipulators the coarse grids under-sample a narrow
/// valley of K⁻¹ and the extrapolated value was off by 1e-3 with a
/// confident estimate. The kink correction removes the leading error term
/// where it comes from, at the singular curves.) Accuracy is checked
/// against plain 512×512 references on random manipulators.
pub fn kinv_mean_tol(man: &Manipulator, tol: f64) -> f64 {
    converged_grid(man, 32, tol).1
}

/// Maximum of K⁻¹: grid search on `n × n` over the torus, then
/// compass-search refinement from the best *local maxima* of the grid
/// (distinct peaks, not neighbouring points of one peak).
pub fn kinv_max(man: &Manipulator, n: usize) -> (f64, [f64; 2]) {
    refine_max(man, &KGrid::new(man, n))
}

/// Maximum of K⁻¹ for maps (to about 1e-5): [`kinv_max`] on a 48×48 grid
/// with the compass stopped at 1e-5 rad. (A 32×32 grid was tried and
/// dropped: with r2 = 0 the maximum can be a peak 0.1 rad wide next to the
/// singular row, which its samples missed by 1.6e-3. Known limit: a narrow
/// conical peak rising 2e-3 above a flat ridge, with r2 = 0, is still
/// missed on one pixel of the 200×162 map; seeding from the highest samples
/// as well did not find it — the apex is narrower than the grid step.)
pub fn kinv_max_map(man: &Manipulator) -> f64 {
    kinv_max_map_peaks(man).0
}

/// [`kinv_max_map`] and the local maxima it refined, `(θ2, θ3)` with
/// `θ2 ∈ [0, π]` (the θ2 → −θ2 symmetry), as hints for the neighbouring
/// pixels of a map (see [`kinv_max_map_from`]).
pub fn kinv_max_map_peaks(man: &Manipulator) -> (f64, Vec<[f64; 2]>) {
    let mut found = Vec::new();
    let (v, _) = refine_max_collect(man, &KGrid::values_only(man, 48), MAP_STOP, &mut found);
    (v, best_peaks(found, v))
}

/// Final compass step of the maps' maximum (rad).
const MAP_STOP: f64 = 1e-5;

/// First compass step from a hint (rad): the maxima of neighbouring pixels
/// of a map are this close to each other's (a pixel is 0.025 of d2 at
/// most apart in a 200-pixel map of the default window).
const HINT_STEP: f64 = 0.02;

/// Local maxima lower than the best by more than this are not passed on as
/// hints: between neighbouring pixels (≤ 0.1 of d2 apart) the heights of two
/// maxima change by a few 1e-2 at most, so such a peak cannot become the
/// highest there (one that rises on a symmetry line is found by the line
/// scans every pixel does).
const HINT_MARGIN: f64 = 0.05;

/// At most this many hints per pixel.
const MAX_HINTS: usize = 3;

/// The maximum of K⁻¹ for a map pixel from the local maxima `hints` of its
/// computed neighbours (positions move little from pixel to pixel), instead
/// of the 48×48 grid of [`kinv_max_map`]: a compass search from each hint
/// (first step 0.02 rad; a golden-section search along the line for a
/// hint on θ2 = 0 or π), and both symmetry lines scanned (48 nodes each,
/// golden section at their two highest local maxima), where the sharp conical maxima
/// sit that a compass search can miss. With no hints: [`kinv_max_map_peaks`].
/// Returns the maximum and the maxima found (the next hints).
pub fn kinv_max_map_from(man: &Manipulator, hints: &[[f64; 2]]) -> (f64, Vec<[f64; 2]>) {
    if hints.is_empty() {
        return kinv_max_map_peaks(man);
    }
    let mut found: Vec<(f64, [f64; 2])> = Vec::new();
    let mut best = 0.0f64;
    for &[t2, t3] in hints {
        let on_line = t2.sin().abs() < 1e-9;
        let (v, p) = if on_line {
            // (on a line a maximum can move fast: 0.2 rad per 0.1 of d3)
            let (v, t3) = golden_max(
                |t| kinv(man, t2, t),
                t3 - 8.0 * HINT_STEP,
                t3 + 8.0 * HINT_STEP,
                MAP_STOP,
            );
            (v, [t2, t3])
        } else {
            let v0 = kinv(man, t2, t3);
            compass(man, v0, [t2, t3], HINT_STEP, MAP_STOP)
        };
        best = best.max(v);
        found.push((v, p));
    }
    // the symmetry lines: their own scan, a new conical peak may rise there
    let n = 48;
    let h = 2.0 * PI / n as f64;
    // sin/cos of the nodes θ3 = −π + j·h by rotation from one sin_cos
    let (sh, ch) = h.sin_cos();
    let mut nodes = Vec::with_capacity(n);
    let (mut s3, mut c3) = (0.0f64, -1.0f64);
    for _ in 0..n {
        nodes.push((s3, c3));
        (s3, c3) = (s3 * ch + c3 * sh, c3 * ch - s3 * sh);
    }
    for t2 in [0.0, PI] {
        let (s2, c2) = t2.sin_cos();
        let vals: Vec<f64> = nodes
            .iter()
            .map(|&(s3, c3)| kinv_sc(man, s2, c2, s3, c3))
            .collect();
        if let Some((v, _)) = line_maxima(man, t2, &vals, best - 2.0 * h, MAP_STOP, &mut found) {
            best = best.max(v);
        }
    }
    (best, best_peaks(found, best))
}

/// Two local maxima `(θ2, θ3)` (θ2 folded to `[0, π]`) within 1e-3 rad of
/// each other, θ3 on the circle: the same one.
pub(crate) fn same_maximum(a: &[f64; 2], b: &[f64; 2]) -> bool {
    (a[0] - b[0]).abs() < 1e-3 && crate::math::angle::wrap(a[1] - b[1]).abs() < 1e-3
}

/// The hints passed on: the maxima within [`HINT_MARGIN`] of `best`,
/// highest first, at most [`MAX_HINTS`], folded to `θ2 ∈ [0, π]`,
/// `θ3 ∈ (−π, π]`, without near-duplicates (within 1e-3 rad).
fn best_peaks(mut found: Vec<(f64, [f64; 2])>, best: f64) -> Vec<[f64; 2]> {
    found.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(MAX_HINTS);
    for (v, [t2, t3]) in found {
        if v < best - HINT_MARGIN || out.len() == MAX_HINTS {
            break;
        }
        let p = [
            crate::math::angle::wrap(t2).abs(),
            crate::math::angle::wrap(t3),
        ];
        if !out.iter().any(|q| same_maximum(q, &p)) {
            out.push(p);
        }
    }
    out
}

fn refine_max(man: &Manipulator, grid: &KGrid) -> (f64, [f64; 2]) {
    refine_max_collect(man, grid, COMPASS_STOP, &mut Vec::new())
}

/// Compass searches from the grid's local maxima (at most 4) whose value is
/// within `2h` of the best one — K⁻¹ changes by less than one per radian
/// near its maxima, so a peak sampled lower than that cannot be the
/// highest — down to a step of `stop`.
fn refine_max_collect(
    man: &Manipulator,
    grid: &KGrid,
    stop: f64,
    found: &mut Vec<(f64, [f64; 2])>,
) -> (f64, [f64; 2]) {
    let h = 2.0 * PI / grid.n as f64;
    let peaks = grid.peaks();
    let mut best = (peaks[0].0, [peaks[0].1, peaks[0].2]);
    let floor = peaks[0].0 - 2.0 * h;
    for &(v0, t2, t3) in peaks.iter().take(4).filter(|p| p.0 >= floor) {
        let (v, p) = compass(man, v0, [t2, t3], 0.5 * h, stop);
        found.push((v, p));
        if v > best.0 {
            best = (v, p);
        }
    }
    // the symmetry lines, from the grid's rows θ2 = 0 and θ2 = π
    for i in [0, grid.n / 2] {
        let t2 = i as f64 * h;
        let row = &grid.vals[i * grid.n..(i + 1) * grid.n];
        if let Some((v, t3)) = line_maxima(man, t2, row, floor, stop, found) {
            if v > best.0 {
                best = (v, [t2, t3]);
            }
        }
    }
    let p = best.1;
    (
        best.0,
        [
            crate::math::angle::wrap(p[0]),
            crate::math::angle::wrap(p[1]),
        ],
    )
}

/// The symmetry lines θ2 = 0 and θ2 = π (∂K⁻¹/∂θ2 = 0 there by the
/// θ2 → −θ2 symmetry) can hold a sharp conical maximum (an eigenvalue
/// crossing) narrower than a grid step, whose elongated flanks lead a
/// compass search astray: search the line itself. `vals` are K⁻¹ on the
/// line at `θ3 = −π + j·h` (`h = 2π/vals.len()`); each of its two highest
/// local maxima at or above `floor` is refined by golden section between
/// its neighbours, down to `stop`, and pushed to `found`. Returns the
/// highest `(K⁻¹, θ3)`.
fn line_maxima(
    man: &Manipulator,
    t2: f64,
    vals: &[f64],
    floor: f64,
    stop: f64,
    found: &mut Vec<(f64, [f64; 2])>,
) -> Option<(f64, f64)> {
    let n = vals.len();
    let h = 2.0 * PI / n as f64;
    let mut tops: Vec<usize> = (0..n)
        .filter(|&j| vals[j] >= vals[(j + n - 1) % n] && vals[j] >= vals[(j + 1) % n])
        .filter(|&j| vals[j] >= floor)
        .collect();
    tops.sort_by(|&a, &b| vals[b].total_cmp(&vals[a]));
    let (s2, c2) = t2.sin_cos();
    let line = |t: f64| {
        let (s3, c3) = t.sin_cos();
        kinv_sc(man, s2, c2, s3, c3)
    };
    let mut best: Option<(f64, f64)> = None;
    for &j in tops.iter().take(2) {
        let c = -PI + j as f64 * h;
        let (v, t3) = golden_max(line, c - h, c + h, stop.max(1e-9));
        found.push((v, [t2, t3]));
        if best.is_none_or(|b| v > b.0) {
            best = Some((v, t3));
        }
    }
    best
}

/// Golden-section search for the maximum of `f` on `[a, b]` (unimodal
/// there), down to a bracket of `tol`: `(f(x), x)`.
fn golden_max(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> (f64, f64) {
    const R: f64 = 0.618_033_988_749_894_8;
    let mut x1 = b - R * (b - a);
    let mut x2 = a + R * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    while b - a > tol {
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + R * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - R * (b - a);
            f1 = f(x1);
        }
    }
    if f1 > f2 {
        (f1, x1)
    } else {
        (f2, x2)
    }
}

/// Compass search for a local maximum of K⁻¹ from `p` (value `v`), see
/// [`crate::math::periodic::compass`].
fn compass(man: &Manipulator, v: f64, p: [f64; 2], step: f64, stop: f64) -> (f64, [f64; 2]) {
    crate::math::periodic::compass(
        |s2, c2, s3, c3| kinv_sc(man, s2, c2, s3, c3),
        v,
        p,
        step,
        stop,
    )
}

/// Final step of the compass search (rad): the maximum is then within
/// about `1e-7` of the local supremum (K⁻¹ changes by less than one per
/// radian near its maxima).
const COMPASS_STOP: f64 = 1e-7;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinv_is_one_at_the_derived_isotropic_configuration() {
        // θ2 = π, m = d4, X = 1 − d4, Y² = 2·d4 − 1, Y·s3 = X·c3 (see docs/accuracy.md):
        // d4 = 2, θ3 = 150° gives d3 = 2 + √3, r2 = √3 − 1.
        let s3 = 3f64.sqrt();
        let man = Manipulator::new(2.0 + s3, 2.0, s3 - 1.0).unwrap();
        let t3 = 150f64.to_radians();
        let g = crate::kinematics::gram(&man, PI, t3);
        assert!((g[0] - g[1]).abs() < 1e-12 && (g[1] - g[2]).abs() < 1e-12);
        assert!(g[3].abs() < 1e-12 && g[4].abs() < 1e-12 && g[5].abs() < 1e-12);
        // the deflated quadratic loses half the digits where λmid = λmax
        // (square root of a vanishing discriminant): 1e-7 is far below 1e-4
        assert!((kinv(&man, PI, t3) - 1.0).abs() < 1e-7);
        let (mx, _) = kinv_max(&man, 48);
        assert!((mx - 1.0).abs() < 1e-7, "{mx}");
    }

    #[test]
    fn kinv_zero_on_singularities() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        for i in 0..20 {
            let t2 = -3.0 + 0.3 * i as f64;
            let t3 = crate::singular::theta3_on(&man, crate::singular::Branch::S2, t2);
            assert!(kinv(&man, t2, t3) < 1e-6);
        }
    }
}
