//! K⁻¹ of any 3R robot over the joint torus (docs/model.md §6 and §8): its
//! value, its mean (the kink-corrected periodic trapezoidal rule, refined
//! to [`KINV_TOL`]) and its maximum (the grid's local maxima polished by a
//! compass search).
//!
//! `K⁻¹ = σmin/σmax = sqrt(λmin/λmax)` of `G = JᵀJ`, which does not depend
//! on θ1. From `λmin·λmid·λmax = det²`, `K⁻¹ = |det J|·g` with
//! `g = 1/(λmax·√λmid)`, smooth where `λmid > 0`: K⁻¹ has kinks where
//! `det J = 0`. Along a row θ2 = const, `det J` is a trigonometric
//! polynomial of degree 2 in θ3 (module [`super::kinematics`]): its zeros
//! `s` are the real roots of one quartic, and at each the derivative of
//! K⁻¹ along the row jumps by `J = 2·|∂det/∂θ3|·g`. The trapezoidal rule
//! errs there by `−J·h²·B2(φ)/2` (Euler–Maclaurin, docs/model.md §8); adding
//! it back leaves the error of the smooth part. The same is done along
//! the columns (θ3 fixed), where det J is of degree 1 in θ2: each
//! correction misses a whole row (or column) nearly singular, which the
//! other sees, and the steadier of the two is kept when they agree (see
//! `TorusGrid::estimate`). Unlike the family's, a general robot's K⁻¹ has
//! no θ2 symmetry: the grid covers the torus.

use super::ik::fourier_of;
use super::kinematics::DetColumn;
use crate::kinematics::ik::roots_from;
use crate::math::eigen::sym3_top_two_from;
use crate::math::periodic::{compass, kink_correction};
use crate::robot::Robot;
use serde::Serialize;
use std::f64::consts::PI;

/// Accuracy of the K⁻¹ mean.
pub const KINV_TOL: f64 = 1e-4;

/// Final step of the maximum's compass search (rad). The maximum is then
/// within about 1e-7 of the local supremum where K⁻¹ is smooth or conical
/// (it changes by less than one per radian near its maxima); on a crest
/// where two singular values cross, which none of the compass's 8
/// directions climbs, it can stop short by a few 1e-7 (tested to 1e-6
/// against a scan of 1e-4 rad steps).
const COMPASS_STOP: f64 = 1e-7;

/// K⁻¹ and `λmax` on one θ3 column at `(sin θ2, cos θ2)`, Newton for `λmax`
/// starting from `guess` (a neighbouring sample's `λmax`, see
/// [`sym3_top_two_from`]).
fn kinv_on(col: &DetColumn, s2: f64, c2: f64, guess: f64) -> (f64, f64) {
    let (g, det) = col.gram_det(s2, c2);
    let (mid, max) = sym3_top_two_from(g, det * det, guess);
    if max <= 0.0 || mid <= 0.0 {
        return (0.0, max);
    }
    // sqrt(λmin/λmax) with λmin = det²/(λmid·λmax)
    ((det.abs() / (max * mid.sqrt())).clamp(0.0, 1.0), max)
}

/// K⁻¹ at `(θ2, θ3)`, in `[0, 1]`.
pub fn kinv(r: &Robot, theta2: f64, theta3: f64) -> f64 {
    let (s2, c2) = theta2.sin_cos();
    kinv_on(&DetColumn::new(r, theta3), s2, c2, f64::INFINITY).0
}

/// [`kinv`] from the sines and cosines of θ2 and θ3.
fn kinv_sc(r: &Robot, s2: f64, c2: f64, s3: f64, c3: f64) -> f64 {
    kinv_on(&DetColumn::from_sc(r, s3, c3), s2, c2, f64::INFINITY).0
}

/// K⁻¹'s mean and maximum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GeneralKinv {
    /// Mean over the torus.
    pub mean: f64,
    /// Maximum.
    pub max: f64,
    /// `[θ2, θ3]` of the maximum (radians).
    pub max_at: [f64; 2],
    /// The grid that met the tolerance.
    pub grid: usize,
}

/// K⁻¹ on the `n × n` periodic grid `θ2 = −π + i·h` (rows),
/// `θ3 = −π + j·h` (columns), `h = 2π/n`, with each row's kinks.
struct TorusGrid {
    n: usize,
    vals: Vec<f64>,
    /// Per row, the kinks `(θ3, J)` of K⁻¹ along θ3 (see [`row_kinks`]).
    kinks: Vec<Vec<(f64, f64)>>,
    /// Per column, the kinks `(θ2, J)` of K⁻¹ along θ2 (see [`column_kinks`]).
    col_kinks: Vec<Vec<(f64, f64)>>,
}

/// The kinks of K⁻¹ along the column `col` (θ3 fixed, `(sin θ3, cos θ3)`):
/// the zeros of `det J`, of degree 1 in θ2 ([`DetColumn::theta2_zeros`]),
/// with the jumps `2·|∂det/∂θ2|·g`.
fn column_kinks(col: &DetColumn) -> Vec<(f64, f64)> {
    col.theta2_zeros()
        .into_iter()
        .filter_map(|(t2, slope)| {
            let (s2, c2) = t2.sin_cos();
            let (g, _) = col.gram_det(s2, c2);
            let (mid, max) = sym3_top_two_from(g, 0.0, f64::INFINITY);
            (mid > 0.0 && max > 0.0).then(|| (t2, 2.0 * slope / (max * mid.sqrt())))
        })
        .collect()
}

/// The kinks of K⁻¹ along the row `(sin θ2, cos θ2)`: the simple zeros `s`
/// of `det J(θ3)` — the roots of its degree-2 trigonometric polynomial,
/// read off eight samples — with the jumps `2·|∂det/∂θ3|·g` there (a double
/// zero, where the row touches a singular curve, is no kink).
fn row_kinks(r: &Robot, samples: &[DetColumn; 8], s2: f64, c2: f64) -> Vec<(f64, f64)> {
    let c: [f64; 5] = fourier_of(std::array::from_fn(|k| samples[k].gram_det(s2, c2).1));
    // the size of the terms: the rounding-noise scale of the roots
    let len = 1.0 + r.d3 + r.d4 + r.r2.abs() + r.r3.abs();
    let roots = roots_from(&c, len * len * len);
    (0..roots.len())
        .filter(|&i| !roots.is_double(i))
        .filter_map(|i| {
            let s = roots.values()[i];
            let (ss, cs) = s.sin_cos();
            let (s2s, c2s) = (2.0 * ss * cs, cs * cs - ss * ss);
            let ddet = -c[1] * ss + c[2] * cs - 2.0 * c[3] * s2s + 2.0 * c[4] * c2s;
            let (g, _) = DetColumn::from_sc(r, ss, cs).gram_det(s2, c2);
            let (mid, max) = sym3_top_two_from(g, 0.0, f64::INFINITY);
            (mid > 0.0 && max > 0.0).then(|| (s, 2.0 * ddet.abs() / (max * mid.sqrt())))
        })
        .collect()
}

impl TorusGrid {
    fn new(r: &Robot, n: usize) -> TorusGrid {
        let n = n.max(8) & !1; // even, so the half grid is nested
        let h = 2.0 * PI / n as f64;
        let cols: Vec<DetColumn> = (0..n)
            .map(|j| DetColumn::new(r, -PI + j as f64 * h))
            .collect();
        let samples: [DetColumn; 8] =
            std::array::from_fn(|k| DetColumn::new(r, 2.0 * PI * k as f64 / 8.0));
        let mut vals = Vec::with_capacity(n * n);
        let mut kinks = Vec::with_capacity(n);
        for i in 0..n {
            let (s2, c2) = (-PI + i as f64 * h).sin_cos();
            // λmax of the previous column starts Newton for the next
            let mut guess = f64::INFINITY;
            vals.extend(cols.iter().map(|col| {
                let (v, l) = kinv_on(col, s2, c2, guess);
                guess = l;
                v
            }));
            kinks.push(row_kinks(r, &samples, s2, c2));
        }
        let col_kinks = cols.iter().map(column_kinks).collect();
        TorusGrid {
            n,
            vals,
            kinks,
            col_kinks,
        }
    }

    /// The kink-corrected periodic trapezoidal mean on every `step`-th
    /// node (1 or 2) of both axes, by rows (corrected at the kinks along
    /// θ3) and by columns (along θ2): `(rows, columns)`. Both sum the same
    /// nodes; each correction misses what runs along its own lines — a
    /// whole row (or column) nearly singular, as with `r2 = 0` near the
    /// family (or on the family's m = 0 lines) — which the other sees.
    fn means(&self, step: usize) -> (f64, f64) {
        let n = self.n;
        let m = n / step;
        let hs = 2.0 * PI / m as f64;
        let plain: f64 = (0..n)
            .step_by(step)
            .map(|i| {
                self.vals[i * n..(i + 1) * n]
                    .iter()
                    .step_by(step)
                    .sum::<f64>()
            })
            .sum::<f64>()
            / (m * m) as f64;
        let fix = |kinks: &[Vec<(f64, f64)>]| {
            (0..n)
                .step_by(step)
                .map(|i| kink_correction(&kinks[i], -PI, hs))
                .sum::<f64>()
                / (2.0 * PI * m as f64)
        };
        (plain + fix(&self.kinks), plain + fix(&self.col_kinks))
    }

    /// The row or the column estimate, whichever changes less against its
    /// nested half grid, clamped to `[0, 1]` (K⁻¹'s range), and how far it
    /// can be off: the larger of that change and of twice the two
    /// estimates' difference (so that a change small by chance — the
    /// leftover error swings with the kinks' phases — is not enough: the
    /// other estimate must agree within half the tolerance).
    fn estimate(&self) -> (f64, f64) {
        let ((a1, b1), (a2, b2)) = (self.means(1), self.means(2));
        let (ca, cb) = ((a1 - a2).abs(), (b1 - b2).abs());
        let (best, change) = if ca <= cb { (a1, ca) } else { (b1, cb) };
        (best.clamp(0.0, 1.0), change.max(2.0 * (a1 - b1).abs()))
    }

    /// Local maxima `(value, θ2, θ3)`, best first: nodes no lower than
    /// their 8 neighbours on the torus.
    fn peaks(&self) -> Vec<(f64, f64, f64)> {
        let n = self.n;
        let h = 2.0 * PI / n as f64;
        let at = |i: usize, j: usize| self.vals[(i % n) * n + j % n];
        let mut peaks = Vec::new();
        for i in 0..n {
            for j in 0..n {
                let v = at(i, j);
                let higher = [(n - 1, n - 1), (n - 1, 0), (n - 1, 1), (0, n - 1)]
                    .iter()
                    .chain(&[(0, 1), (1, n - 1), (1, 0), (1, 1)])
                    .any(|&(di, dj)| at(i + di, j + dj) > v);
                if !higher {
                    peaks.push((v, -PI + i as f64 * h, -PI + j as f64 * h));
                }
            }
        }
        peaks.sort_by(|a, b| b.0.total_cmp(&a.0));
        peaks
    }
}

/// The first grid of 64, 96, 192, 384, 768 whose corrected mean changes by
/// less than `tol` against its nested half, with its mean (the last grid
/// when none does).
fn converged_grid(r: &Robot, tol: f64) -> (TorusGrid, f64) {
    let mut grid = TorusGrid::new(r, 64);
    let (mut mean, mut change) = grid.estimate();
    for n in [96, 192, 384, 768] {
        if change < tol {
            break;
        }
        grid = TorusGrid::new(r, n);
        (mean, change) = grid.estimate();
    }
    (grid, mean)
}

/// Mean and max of K⁻¹ (see the module doc): the mean to [`KINV_TOL`], the
/// maximum from the grid's local maxima (at most 4) within `2h` of the
/// best one — K⁻¹ changes by less than one per radian near its maxima, so
/// a peak sampled lower than that cannot be the highest — each polished
/// by a compass search down to a step of 1e-7 rad.
pub fn kinv_stats(r: &Robot) -> GeneralKinv {
    let (grid, mean) = converged_grid(r, KINV_TOL);
    let h = 2.0 * PI / grid.n as f64;
    let peaks = grid.peaks();
    let floor = peaks[0].0 - 2.0 * h;
    let mut best = (peaks[0].0, [peaks[0].1, peaks[0].2]);
    for &(v0, t2, t3) in peaks.iter().take(4).filter(|p| p.0 >= floor) {
        let f = |s2, c2, s3, c3| kinv_sc(r, s2, c2, s3, c3);
        let (v, p) = compass(f, v0, [t2, t3], 0.5 * h, COMPASS_STOP);
        if v > best.0 {
            best = (v, p);
        }
    }
    // once more from the best with a fresh step: a compass search can stall
    // on a crest (1.1e-6 short on a test robot; 2e-7 after this)
    let f = |s2, c2, s3, c3| kinv_sc(r, s2, c2, s3, c3);
    let (v, p) = compass(f, best.0, best.1, 0.05 * h, COMPASS_STOP);
    if v > best.0 {
        best = (v, p);
    }
    GeneralKinv {
        mean,
        max: best.0,
        max_at: [
            crate::math::angle::wrap(best.1[0]),
            crate::math::angle::wrap(best.1[1]),
        ],
        grid: grid.n,
    }
}

#[cfg(test)]
mod tests {
    use super::super::kinematics::{det_j, jacobian, tests::robots};
    use super::*;

    /// The plain periodic trapezoidal mean of K⁻¹ on `n × n` nodes offset
    /// by a third of a step (no kink correction: an independent reference).
    fn plain_mean(r: &Robot, n: usize) -> f64 {
        let h = 2.0 * PI / n as f64;
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                sum += kinv(r, -PI + (i as f64 + 0.3) * h, -PI + (j as f64 + 0.7) * h);
            }
        }
        sum / (n * n) as f64
    }

    #[test]
    fn the_mean_agrees_with_a_fine_plain_grid() {
        // the plain rule errs by O(h²) at the kinks: at 1536² about 1e-5
        let mut worst = 0.0f64;
        // random robots, one near the family with a nearly singular row
        // (r2 = 0: the family's row 1 + d3·c2 = 0), the benchmark's robot
        let mut all = robots(8);
        all.push(Robot::from_degrees(-90.0, 89.99, 2.5, 1.5, 0.0, 1e-4).unwrap());
        all.push(Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.0).unwrap());
        // (a review's: r2 = 0 and d4 small near the family, where the rows
        // alone missed the nearly singular row by 1.2e-4 to 1.6e-4)
        for (d3, d4) in [(1.5, 0.05), (3.0, 0.2), (2.0, 0.05)] {
            all.push(Robot::from_degrees(-90.0, 90.001, d3, d4, 0.0, 1e-6).unwrap());
        }
        for r in all {
            let k = kinv_stats(&r);
            let want = plain_mean(&r, 1536);
            worst = worst.max((k.mean - want).abs());
            eprintln!("grid {} diff {:.2e}", k.grid, k.mean - want);
            assert!(
                (k.mean - want).abs() < 1e-4,
                "{r:?}: {} vs {want} (grid {})",
                k.mean,
                k.grid
            );
        }
        eprintln!("worst difference from the 1536² plain grid: {worst:.2e}");
    }

    #[test]
    fn the_correction_brings_a_coarse_row_to_the_fine_rows_mean() {
        // rows of 64 nodes, against 100,000 nodes (plain error ~1e-8)
        let mut plain_err = 0.0;
        let mut fixed_err = 0.0;
        for r in robots(6) {
            let samples: [DetColumn; 8] =
                std::array::from_fn(|k| DetColumn::new(&r, 2.0 * PI * k as f64 / 8.0));
            for t2 in [-2.0, -0.5, 1.0, 2.5] {
                let row = |n: usize| {
                    let h = 2.0 * PI / n as f64;
                    (0..n)
                        .map(|j| kinv(&r, t2, -PI + j as f64 * h))
                        .sum::<f64>()
                        / n as f64
                };
                let h = 2.0 * PI / 64.0;
                let plain = row(64);
                let kinks = row_kinks(&r, &samples, t2.sin(), t2.cos());
                let fixed = plain + kink_correction(&kinks, -PI, h) / (2.0 * PI);
                let want = row(100_000);
                plain_err += (plain - want).abs();
                fixed_err += (fixed - want).abs();
            }
        }
        assert!(fixed_err < 0.2 * plain_err, "{fixed_err} vs {plain_err}");
    }

    #[test]
    fn kinks_sit_where_det_j_vanishes_with_its_slope() {
        for r in robots(10) {
            let samples: [DetColumn; 8] =
                std::array::from_fn(|k| DetColumn::new(&r, 2.0 * PI * k as f64 / 8.0));
            for t2 in [-2.5, -1.0, 0.3, 1.7, 3.0] {
                let (s2, c2) = f64::sin_cos(t2);
                for (s, jump) in row_kinks(&r, &samples, s2, c2) {
                    assert!(det_j(&r, t2, s).abs() < 1e-9, "{r:?} at ({t2}, {s})");
                    // the jump of K⁻¹'s slope, by one-sided differences
                    let d = 1e-6;
                    let right = (kinv(&r, t2, s + 2.0 * d) - kinv(&r, t2, s + d)) / d;
                    let left = (kinv(&r, t2, s - d) - kinv(&r, t2, s - 2.0 * d)) / d;
                    assert!(
                        (right - left - jump).abs() < 1e-4 * (1.0 + jump),
                        "{r:?} at ({t2}, {s}): {} vs {jump}",
                        right - left
                    );
                }
                // the column through (t2, t2): its kinks, by the same checks
                let col = DetColumn::new(&r, t2);
                for (s, jump) in column_kinks(&col) {
                    assert!(det_j(&r, s, t2).abs() < 1e-9, "{r:?} at ({s}, {t2})");
                    let d = 1e-6;
                    let right = (kinv(&r, s + 2.0 * d, t2) - kinv(&r, s + d, t2)) / d;
                    let left = (kinv(&r, s - d, t2) - kinv(&r, s - 2.0 * d, t2)) / d;
                    assert!(
                        (right - left - jump).abs() < 1e-4 * (1.0 + jump),
                        "{r:?} at ({s}, {t2}): {} vs {jump}",
                        right - left
                    );
                }
                // and every sign change of det J along the row is a kink
                let m = 2000;
                let changes = (0..m)
                    .filter(|&j| {
                        let a = -PI + 2.0 * PI * j as f64 / m as f64;
                        let b = -PI + 2.0 * PI * (j + 1) as f64 / m as f64;
                        det_j(&r, t2, a) * det_j(&r, t2, b) < 0.0
                    })
                    .count();
                assert_eq!(
                    changes,
                    row_kinks(&r, &samples, s2, c2).len(),
                    "{r:?} at {t2}"
                );
            }
        }
    }

    #[test]
    fn the_gram_matrix_is_the_jacobians() {
        for r in robots(10) {
            for k in 0..12 {
                let (t2, t3) = (0.55 * k as f64 - 3.0, 0.8 * k as f64 - 2.5);
                let j = jacobian(&r, [0.4, t2, t3]);
                let (g, det) = DetColumn::new(&r, t3).gram_det(t2.sin(), t2.cos());
                let dot = |a: usize, b: usize| (0..3).map(|i| j[i][a] * j[i][b]).sum::<f64>();
                let want = [
                    dot(0, 0),
                    dot(1, 1),
                    dot(2, 2),
                    dot(0, 1),
                    dot(0, 2),
                    dot(1, 2),
                ];
                for (a, b) in g.iter().zip(want) {
                    assert!(
                        (a - b).abs() < 1e-12 * (1.0 + b.abs()),
                        "{r:?}: {g:?} vs {want:?}"
                    );
                }
                assert!((det - det_j(&r, t2, t3)).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn the_maximum_is_not_beaten_by_a_dense_scan() {
        // random robots and two (from a review) whose maximum is on a ridge
        let mut all = robots(6);
        all.push(Robot::from_degrees(1.0, 1.0, 1.0, 1.0, 0.0, 0.0).unwrap());
        all.push(Robot::from_degrees(-60.0, 45.0, 1.0, 1.0, 0.0, 100.0).unwrap());
        for r in all {
            let k = kinv_stats(&r);
            let at = kinv(&r, k.max_at[0], k.max_at[1]);
            // (the compass moves sines by angle addition: its point drifts by ~1e-9)
            assert!((at - k.max).abs() < 1e-8, "{r:?}: {at} vs {k:?}");
            let n = 400;
            let h = 2.0 * PI / n as f64;
            let scan = (0..n * n)
                .map(|q| kinv(&r, -PI + (q / n) as f64 * h, -PI + (q % n) as f64 * h))
                .fold(0.0f64, f64::max);
            assert!(k.max >= scan - 1e-9, "{r:?}: {} < {scan}", k.max);
            // and a fine scan round it (steps of 1e-4 rad)
            let local = (0..n * n)
                .map(|q| {
                    let d = |i: usize| -0.02 + 1e-4 * i as f64;
                    kinv(&r, k.max_at[0] + d(q / n), k.max_at[1] + d(q % n))
                })
                .fold(0.0f64, f64::max);
            // (a crest where two singular values cross, climbed by none of
            // the compass's 8 directions, can stop it short by 2e-7)
            assert!(k.max >= local - 1e-6, "{r:?}: {} < {local} nearby", k.max);
        }
    }

    #[test]
    fn k_inverse_is_one_over_the_condition_number() {
        for r in robots(10) {
            for k in 0..10 {
                let (t2, t3) = (0.6 * k as f64 - 3.0, 0.9 * k as f64 - 2.0);
                // the singular values from JᵀJ by power iteration, independently
                let j = jacobian(&r, [0.0, t2, t3]);
                let mut g = [[0.0; 3]; 3];
                for a in 0..3 {
                    for b in 0..3 {
                        g[a][b] = (0..3).map(|i| j[i][a] * j[i][b]).sum();
                    }
                }
                // cyclic Jacobi rotations: the eigenvalues of G, independently
                let mut a = g;
                for _ in 0..50 {
                    for (p, q) in [(0, 1), (0, 2), (1, 2)] {
                        if a[p][q].abs() < 1e-300 {
                            continue;
                        }
                        let th = 0.5 * (2.0 * a[p][q]).atan2(a[q][q] - a[p][p]);
                        let (sn, cs) = th.sin_cos();
                        let mut b = a;
                        for k in 0..3 {
                            b[k][p] = cs * a[k][p] - sn * a[k][q];
                            b[k][q] = sn * a[k][p] + cs * a[k][q];
                        }
                        let mut c = b;
                        for k in 0..3 {
                            c[p][k] = cs * b[p][k] - sn * b[q][k];
                            c[q][k] = sn * b[p][k] + cs * b[q][k];
                        }
                        a = c;
                    }
                }
                let ev = [a[0][0], a[1][1], a[2][2]];
                let lmax = ev.iter().copied().fold(f64::MIN, f64::max);
                let lmin = ev.iter().copied().fold(f64::MAX, f64::min).max(0.0);
                let want = (lmin / lmax).sqrt();
                assert!(
                    (kinv(&r, t2, t3) - want).abs() < 1e-6,
                    "{r:?} at ({t2}, {t3})"
                );
            }
        }
    }
}
#[cfg(test)]
mod tmp {
    #[test]
    fn grids() {
        let mut h = std::collections::BTreeMap::new();
        for r in super::super::kinematics::tests::robots(200) {
            *h.entry(super::kinv_stats(&r).grid).or_insert(0) += 1;
        }
        eprintln!("{h:?}");
    }
}
