//! Regions of the section with 0, 2 or 4 inverse solutions, by an exact
//! sweep in z, and the areas/volumes they cover.
//!
//! Each image curve WS_b is cut at the zeros of `dz/dθ2` (horizontal tangents
//! and cusps) into *pieces* on which z is monotone, so a horizontal line meets
//! a piece at most once. The z-values of the piece ends, of the nodes and
//! `z = 0` are the *critical heights*; between two consecutive ones (a *slab*)
//! the list of pieces met by a horizontal line and their order in ρ are
//! constant. A slab is therefore a list of intervals `[ρ_i, ρ_{i+1}]` with a
//! constant number of solutions, evaluated once by the inverse kinematics.
//! Intervals of adjacent slabs are the same region when they overlap with
//! positive length at the common critical height. The result is exact on the
//! arrangement of the curves, up to the root-finding tolerance.
//!
//! Areas are integrated slab by slab over `z >= 0` with a cosine change of
//! variable (which removes the square-root behaviour at tangencies) and
//! Gauss–Legendre nodes.

use crate::ik::solution_count;
use crate::params::Manipulator;
use crate::roots::bracket_root;
use crate::singular::{image, Branch};
use crate::unionfind::UnionFind;
use serde::Serialize;
use std::f64::consts::PI;

/// A piece of an image curve on which z is monotone in θ2.
#[derive(Debug, Clone, Copy)]
pub struct Piece {
    /// Branch (0 = outer WS2, 1 = inner WS1).
    pub branch: Branch,
    /// θ2 at the start (θ2 increasing along the piece, may exceed π).
    pub t0: f64,
    /// θ2 at the end.
    pub t1: f64,
    /// z at `t0`.
    pub z0: f64,
    /// z at `t1`.
    pub z1: f64,
}

impl Piece {
    fn zmin(&self) -> f64 {
        self.z0.min(self.z1)
    }
    fn zmax(&self) -> f64 {
        self.z0.max(self.z1)
    }
    /// ρ where the piece meets the height `z` (clamped to the piece's range).
    pub fn rho_at(&self, man: &Manipulator, z: f64) -> f64 {
        // at (or within rounding of) an end height take the end itself: z is
        // flat there (a horizontal tangent or a cusp), so solving z(t) = z
        // would put t off by the square root of the rounding
        let tol = 1e-13 * (1.0 + self.z0.abs() + self.z1.abs());
        let t = if (z - self.z0).abs() <= tol {
            self.t0
        } else if (z - self.z1).abs() <= tol {
            self.t1
        } else if z <= self.zmin() {
            if self.z0 <= self.z1 {
                self.t0
            } else {
                self.t1
            }
        } else if z >= self.zmax() {
            if self.z0 >= self.z1 {
                self.t0
            } else {
                self.t1
            }
        } else {
            bracket_root(|t| image(man, self.branch, t)[1] - z, self.t0, self.t1)
        };
        image(man, self.branch, t)[0]
    }
}

/// Splits both image curves into z-monotone pieces.
pub fn pieces(man: &Manipulator, crit: &[Vec<f64>; 2]) -> Vec<Piece> {
    let mut out = Vec::new();
    for (b, c) in crate::singular::Branch::ALL.into_iter().zip(crit.iter()) {
        if c.is_empty() {
            continue;
        }
        for i in 0..c.len() {
            let t0 = c[i];
            let t1 = if i + 1 < c.len() {
                c[i + 1]
            } else {
                c[0] + 2.0 * PI
            };
            out.push(Piece {
                branch: b,
                t0,
                t1,
                z0: image(man, b, t0)[1],
                z1: image(man, b, t1)[1],
            });
        }
    }
    out
}

/// One interval of a slab.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// Left bound: a piece index, or `None` for the axis `ρ = 0`.
    pub left: Option<usize>,
    /// Right bound: a piece index, or `None` for `ρ = ∞`.
    pub right: Option<usize>,
    /// Number of inverse solutions inside.
    pub count: usize,
}

/// A slab `z ∈ (lo, hi)` between consecutive critical heights.
#[derive(Debug, Clone, Serialize)]
pub struct Slab {
    /// Lower critical height.
    pub lo: f64,
    /// Upper critical height.
    pub hi: f64,
    /// Intervals from the axis outwards.
    pub intervals: Vec<Interval>,
}

/// A connected region of constant solution count.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Region {
    /// Number of inverse solutions (0, 2, 4 generically).
    pub count: usize,
    /// The region reaches the axis `ρ = 0`.
    pub touches_axis: bool,
    /// The region is unbounded (the outside of the workspace).
    pub unbounded: bool,
}

impl Region {
    /// A toroidal cavity: a bounded 0-solution region away from the axis.
    pub fn is_cavity(&self) -> bool {
        self.count == 0 && !self.unbounded && !self.touches_axis
    }
    /// An axial void: a bounded 0-solution region touching the axis.
    pub fn is_axial_void(&self) -> bool {
        self.count == 0 && !self.unbounded && self.touches_axis
    }
}

/// The z-sweep of a manipulator's section.
#[derive(Debug, Clone)]
pub struct Sweep {
    man: Manipulator,
    /// The z-monotone pieces of WS1 and WS2.
    pub pieces: Vec<Piece>,
    /// Slabs from the lowest to the highest critical height (the unbounded
    /// slabs below and above are implicit).
    pub slabs: Vec<Slab>,
    /// Regions found.
    pub regions: Vec<Region>,
    /// Intervals whose neighbours disagreed on the count (should be 0;
    /// non-zero flags a numerically degenerate manipulator).
    pub inconsistencies: usize,
}

impl Sweep {
    /// Builds the sweep from the pieces and the extra critical heights
    /// (node heights).
    pub fn new(man: &Manipulator, pieces: Vec<Piece>, extra_heights: &[f64]) -> Sweep {
        let scale = man.rho_max();
        let mut heights: Vec<f64> = pieces.iter().flat_map(|p| [p.z0, p.z1]).collect();
        heights.extend_from_slice(extra_heights);
        heights.push(0.0);
        heights.sort_by(f64::total_cmp);
        heights.dedup_by(|a, b| (*a - *b).abs() < 1e-11 * scale);
        let mut slabs = Vec::with_capacity(heights.len());
        for w in heights.windows(2) {
            let (lo, hi) = (w[0], w[1]);
            let zm = 0.5 * (lo + hi);
            let tol = 1e-12 * scale;
            let mut active: Vec<(f64, usize)> = pieces
                .iter()
                .enumerate()
                .filter(|(_, p)| p.zmin() <= lo + tol && p.zmax() >= hi - tol)
                .map(|(i, p)| (p.rho_at(man, zm), i))
                .collect();
            active.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut intervals = Vec::with_capacity(active.len() + 1);
            let mut left: Option<usize> = None;
            let mut left_rho = 0.0;
            for k in 0..=active.len() {
                let (right, right_rho) = if k < active.len() {
                    (Some(active[k].1), active[k].0)
                } else {
                    (None, left_rho + 1.0 + scale)
                };
                let mut count = solution_count(man, 0.5 * (left_rho + right_rho), zm);
                if right.is_some()
                    && (right_rho - left_rho < 0.05 * scale || !count.is_multiple_of(2))
                {
                    // a thin or odd interval at mid-height (a curve passing
                    // close by, where the roots are nearly double): count
                    // where the interval is widest
                    count = widest_count(man, &pieces, left, right, lo, hi).unwrap_or(count);
                }
                intervals.push(Interval { left, right, count });
                left = right;
                left_rho = right_rho;
            }
            slabs.push(Slab { lo, hi, intervals });
        }
        let mut sweep = Sweep {
            man: *man,
            pieces,
            slabs,
            regions: Vec::new(),
            inconsistencies: 0,
        };
        sweep.connect();
        sweep
    }

    fn extent(&self, iv: &Interval, z: f64) -> (f64, f64) {
        let l = iv
            .left
            .map(|p| self.pieces[p].rho_at(&self.man, z))
            .unwrap_or(0.0);
        let r = iv
            .right
            .map(|p| self.pieces[p].rho_at(&self.man, z))
            .unwrap_or(f64::INFINITY);
        (l, r)
    }

    fn connect(&mut self) {
        let offsets: Vec<usize> = self
            .slabs
            .iter()
            .scan(0, |acc, s| {
                let o = *acc;
                *acc += s.intervals.len();
                Some(o)
            })
            .collect();
        let total: usize = self.slabs.iter().map(|s| s.intervals.len()).sum();
        // node `total` = the outside (the implicit slabs above and below).
        let outside = total;
        let mut uf = UnionFind::new(total + 1);
        // overlaps below 1e-7·ρmax are under the resolution of the piece ends
        // (a cusp next to a horizontal tangent ends two pieces a few 1e-9 apart)
        let tol = 1e-7 * self.man.rho_max();
        let mut bad = 0;
        for (s, slab) in self.slabs.iter().enumerate() {
            for (k, iv) in slab.intervals.iter().enumerate() {
                if iv.right.is_none() {
                    uf.union(offsets[s] + k, outside);
                }
            }
            // The lowest and highest slabs border the outside along their
            // extreme heights: every interval of positive length there is
            // part of the outside.
            let last = self.slabs.len() - 1;
            for (edge, z) in [(0usize, slab.lo), (last, slab.hi)] {
                if s != edge {
                    continue;
                }
                for (k, iv) in slab.intervals.iter().enumerate() {
                    let (l, r) = self.extent(iv, z);
                    if r - l > tol {
                        uf.union(offsets[s] + k, outside);
                    }
                }
            }
            if s == 0 {
                continue;
            }
            let below = &self.slabs[s - 1];
            let z = slab.lo;
            for (ka, a) in below.intervals.iter().enumerate() {
                let (al, ar) = self.extent(a, z);
                if ar - al <= tol {
                    continue;
                }
                for (kb, b) in slab.intervals.iter().enumerate() {
                    let (bl, br) = self.extent(b, z);
                    if br - bl <= tol {
                        continue;
                    }
                    let ov = ar.min(br) - al.max(bl);
                    if ov > tol {
                        if a.count == b.count {
                            uf.union(offsets[s - 1] + ka, offsets[s] + kb);
                        } else {
                            bad += 1;
                        }
                    }
                }
            }
        }
        let mut roots: Vec<(usize, Region)> = Vec::new();
        for (s, slab) in self.slabs.iter().enumerate() {
            for (k, iv) in slab.intervals.iter().enumerate() {
                let r = uf.find(offsets[s] + k);
                let unbounded = r == uf.find(outside);
                let entry = roots.iter_mut().find(|(rr, _)| *rr == r);
                match entry {
                    Some((_, reg)) => {
                        reg.touches_axis |= iv.left.is_none();
                    }
                    None => roots.push((
                        r,
                        Region {
                            count: iv.count,
                            touches_axis: iv.left.is_none(),
                            unbounded,
                        },
                    )),
                }
            }
        }
        if !roots.iter().any(|(_, r)| r.unbounded) {
            roots.push((
                outside,
                Region {
                    count: 0,
                    touches_axis: true,
                    unbounded: true,
                },
            ));
        }
        self.regions = roots.into_iter().map(|(_, r)| r).collect();
        self.inconsistencies = bad;
    }

    /// Intervals `(ρ_left, ρ_right, count)` met by the horizontal line at
    /// height `z` (the last one extends to infinity). Lines exactly at a
    /// critical height take the slab above.
    pub fn intervals_at(&self, z: f64) -> Vec<(f64, f64, usize)> {
        let slab = self
            .slabs
            .iter()
            .find(|s| z >= s.lo && z < s.hi)
            .or_else(|| self.slabs.last().filter(|s| z == s.hi));
        match slab {
            None => vec![(0.0, f64::INFINITY, 0)],
            Some(s) => s
                .intervals
                .iter()
                .map(|iv| {
                    let (l, r) = self.extent(iv, z);
                    (l, r, iv.count)
                })
                .collect(),
        }
    }

    /// Integrals over the quarter section `ρ >= 0, z >= 0` (see
    /// [`Integrals`]) and an error estimate (largest component of
    /// |I16 − I8| summed over the accepted pieces).
    ///
    /// Each slab is integrated with 8- and 16-point Gauss–Legendre after the
    /// cosine change of variable; a piece whose two results differ by more
    /// than `tol` (relative to `ρmax²`) is halved, up to 8 times.
    pub fn integrals(&self, tol: f64) -> (Integrals, f64) {
        let g8 = gauss_legendre(8);
        let g16 = gauss_legendre(16);
        let scale = self.man.rho_max().powi(2);
        let mut acc = [0.0; 6];
        let mut err = [0.0f64; 6];
        for slab in &self.slabs {
            let (lo, hi) = (slab.lo.max(0.0), slab.hi);
            if hi <= lo {
                continue;
            }
            let mut stack = vec![(lo, hi, 0u32)];
            while let Some((a, b, depth)) = stack.pop() {
                let i8 = self.slab_rule(slab, a, b, &g8);
                let i16 = self.slab_rule(slab, a, b, &g16);
                let d = (0..6).map(|k| (i16[k] - i8[k]).abs()).fold(0.0, f64::max);
                if d > tol * scale * (b - a) / self.man.rho_max() && depth < 8 {
                    let m = 0.5 * (a + b);
                    stack.push((a, m, depth + 1));
                    stack.push((m, b, depth + 1));
                } else {
                    for k in 0..6 {
                        acc[k] += i16[k];
                        err[k] += (i16[k] - i8[k]).abs();
                    }
                }
            }
        }
        let integrals = Integrals {
            area4: acc[0],
            area2: acc[1],
            area_reachable: acc[2],
            moment4: acc[3],
            moment2: acc[4],
            moment_reachable: acc[5],
        };
        (integrals, err.iter().fold(0.0, |m, e| m.max(*e)))
    }

    fn slab_rule(&self, slab: &Slab, lo: f64, hi: f64, rule: &(Vec<f64>, Vec<f64>)) -> [f64; 6] {
        let mut acc = [0.0; 6];
        for (x, w) in rule.0.iter().zip(&rule.1) {
            // z = lo + (hi − lo)(1 − cos(π s))/2, s = (x + 1)/2
            let s = 0.5 * (x + 1.0);
            let z = lo + (hi - lo) * 0.5 * (1.0 - (PI * s).cos());
            let jac = (hi - lo) * 0.5 * PI * (PI * s).sin() * 0.5;
            for iv in &slab.intervals {
                if iv.count == 0 {
                    continue;
                }
                let (l, r) = self.extent(iv, z);
                if !r.is_finite() {
                    continue;
                }
                let len = (r - l).max(0.0) * jac * w;
                let mom = 0.5 * (r * r - l * l).max(0.0) * jac * w;
                if iv.count >= 4 {
                    acc[0] += len;
                    acc[3] += mom;
                } else if iv.count >= 2 {
                    acc[1] += len;
                    acc[4] += mom;
                }
                acc[2] += len;
                acc[5] += mom;
            }
        }
        acc
    }
}

/// The solution count of the interval between pieces `left` (or the axis)
/// and `right` of the slab `(lo, hi)`, taken at the height among seven
/// where the interval is widest (an even count preferred).
fn widest_count(
    man: &Manipulator,
    pieces: &[Piece],
    left: Option<usize>,
    right: Option<usize>,
    lo: f64,
    hi: f64,
) -> Option<usize> {
    let right = right?;
    let mut best: Option<(f64, usize)> = None;
    let mut heights: Vec<(f64, f64, f64)> = (1..8)
        .map(|k| {
            let z = lo + (hi - lo) * k as f64 / 8.0;
            let l = left.map(|p| pieces[p].rho_at(man, z)).unwrap_or(0.0);
            let r = pieces[right].rho_at(man, z);
            (r - l, z, 0.5 * (l + r))
        })
        .collect();
    heights.sort_by(|a, b| b.0.total_cmp(&a.0));
    for &(w, z, rho) in heights.iter().take(3) {
        if w <= 0.0 {
            break;
        }
        let c = solution_count(man, rho, z);
        if c.is_multiple_of(2) {
            return Some(c);
        }
        if best.is_none() {
            best = Some((w, c));
        }
    }
    best.map(|b| b.1)
}

/// Integrals of the quarter section `ρ >= 0, z >= 0`: areas `∫∫ dρ dz` and
/// volume moments `∫∫ ρ dρ dz` (the volume of the solid of revolution is
/// `2π` times the moment) of the 4-solution, 2-solution and reachable
/// (at least one solution) parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integrals {
    /// Area of the 4-solution part.
    pub area4: f64,
    /// Area of the 2-solution part.
    pub area2: f64,
    /// Area of the reachable part.
    pub area_reachable: f64,
    /// Moment of the 4-solution part.
    pub moment4: f64,
    /// Moment of the 2-solution part.
    pub moment2: f64,
    /// Moment of the reachable part.
    pub moment_reachable: f64,
}

/// Gauss–Legendre nodes and weights on `[−1, 1]` (Newton on `P_n`).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let n = n.max(1);
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        let mut t = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (p, dp) = legendre(n, t);
            let dt = p / dp;
            t -= dt;
            if dt.abs() < 1e-16 {
                break;
            }
        }
        let (_, dp) = legendre(n, t);
        x[i] = t;
        w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
    (x, w)
}

fn legendre(n: usize, t: f64) -> (f64, f64) {
    let mut p0 = 1.0;
    let mut p1 = t;
    for k in 2..=n {
        let p2 = ((2 * k - 1) as f64 * t * p1 - (k - 1) as f64 * p0) / k as f64;
        p0 = p1;
        p1 = p2;
    }
    let dp = n as f64 * (t * p1 - p0) / (t * t - 1.0);
    (p1, dp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials() {
        let (x, w) = gauss_legendre(6);
        for deg in 0..12 {
            let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg)).sum();
            let exact = if deg % 2 == 1 {
                0.0
            } else {
                2.0 / (deg as f64 + 1.0)
            };
            assert!((q - exact).abs() < 1e-13, "deg {deg}: {q}");
        }
    }
}
