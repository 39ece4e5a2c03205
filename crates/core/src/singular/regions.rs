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
//! Areas and moments are integrated along the curves, not across the slabs:
//! on a z-monotone piece `∫ ρ dz = ∫ ρ(θ2)·z'(θ2) dθ2` has a smooth integrand
//! (no square-root ends at tangencies, no root finding at quadrature nodes),
//! and each piece is integrated once, cumulatively, through all the slabs it
//! crosses (see [`Sweep::integrals`]).

use crate::kinematics::ik::solution_count;
pub use crate::math::quadrature::gauss_legendre;
use crate::math::quadrature::kronrod15;
use crate::math::unionfind::UnionFind;
use crate::params::Manipulator;
use crate::singular::{image, Branch};
use serde::Serialize;
use std::f64::consts::PI;

/// Cumulative integrals `(z, [∫ ρ dz, ∫ ρ²/2 dz])` of a piece at the
/// critical heights, ascending in z (see [`Sweep::integrals`]).
type Profile = Vec<(f64, [f64; 2])>;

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
    /// The piece's ends in the order of increasing z: `(θ2 at the lower
    /// end, θ2 at the upper end)`.
    fn rising(&self) -> (f64, f64) {
        if self.z0 < self.z1 {
            (self.t0, self.t1)
        } else {
            (self.t1, self.t0)
        }
    }

    /// θ2 at `z` (inside the piece's z-range) by linear interpolation between
    /// the ends: the start of the root finders.
    fn linear_guess(&self, z: f64) -> f64 {
        let (a, b) = self.rising();
        a + (b - a) * (z - self.zmin()) / (self.zmax() - self.zmin())
    }

    /// ρ where the piece meets the height `z` (clamped to the piece's range).
    pub fn rho_at(&self, man: &Manipulator, z: f64) -> f64 {
        image(man, self.branch, self.t_at(man, z))[0]
    }

    /// Cut points θ2 (ascending, inside the piece) for quadrature along
    /// the piece:
    /// - where z crosses the `parts − 1` heights that cut the piece's
    ///   z-range into equal parts (8 for single values): a piece can
    ///   cover most of its z-range in a short stretch of θ2 (z' grows like
    ///   1/r2 near the axis when r2 is small);
    /// - where the curve crosses or comes closest to the plane `x = 0` of
    ///   the arm (zeros and local minima of |x|): there `ρ = hypot(x, y)`
    ///   turns within a θ2-width of order |y|, a kink when `r2 → 0`.
    ///
    /// Quadrature in θ2 resolves such stretches only when they are cut out.
    fn breaks(&self, man: &Manipulator, parts: usize) -> Vec<f64> {
        let equal_z: Vec<f64> = (1..parts)
            .map(|k| self.t_at(man, self.z0 + (self.z1 - self.z0) * k as f64 / parts as f64))
            .collect();
        let uniform = 2 * parts;
        let mut t: Vec<f64> = equal_z
            .iter()
            .copied()
            .chain((0..=uniform).map(|k| self.t0 + (self.t1 - self.t0) * k as f64 / uniform as f64))
            .collect();
        t.sort_by(f64::total_cmp);
        t.dedup();
        let x = |t: f64| {
            let t3 = crate::singular::theta3_on(man, self.branch, t);
            crate::kinematics::planar(man, t, t3).x
        };
        let v: Vec<f64> = t.iter().map(|&t| x(t)).collect();
        let (roots, minima) = crate::math::roots::sampled_roots_and_minima(x, &t, &v);
        let (lo, hi) = (self.t0.min(self.t1), self.t0.max(self.t1));
        let mut out: Vec<f64> = equal_z
            .into_iter()
            .chain(roots)
            .chain(minima.into_iter().map(|m| m.0))
            .filter(|&u| u > lo && u < hi)
            .collect();
        out.sort_by(f64::total_cmp);
        out.dedup();
        out
    }

    /// The parameter θ2 where the piece meets the height `z` (clamped to the
    /// piece's range): safeguarded Newton on `z(t) − z` inside the piece's
    /// bracket (z is monotone there), from the linear guess.
    pub fn t_at(&self, man: &Manipulator, z: f64) -> f64 {
        // at (or within rounding of) an end height take the end itself: z is
        // flat there (a horizontal tangent or a cusp), so solving z(t) = z
        // would put t off by the square root of the rounding
        let tol = 1e-13 * (1.0 + self.z0.abs() + self.z1.abs());
        if (z - self.z0).abs() <= tol {
            return self.t0;
        }
        if (z - self.z1).abs() <= tol {
            return self.t1;
        }
        if z <= self.zmin() {
            return if self.z0 <= self.z1 { self.t0 } else { self.t1 };
        }
        if z >= self.zmax() {
            return if self.z0 >= self.z1 { self.t0 } else { self.t1 };
        }
        // bracket [a, b] with fa < 0 < fb in the direction of increasing z
        let (mut a, mut b) = self.rising();
        let mut t = self.linear_guess(z);
        // Newton only while it stays in the bracket and at least halves the
        // step of the iteration before (rtsafe): near the axis z' has a
        // spike, where a tiny Newton step does not mean a nearby root
        let mut step_before = (b - a).abs();
        let f_tol = 1e-13 * (1.0 + self.z0.abs() + self.z1.abs());
        for _ in 0..200 {
            let ([_, zt], [_, df]) = crate::singular::image_and_velocity(man, self.branch, t);
            let f = zt - z;
            if f == 0.0 {
                return t;
            }
            if f < 0.0 {
                a = t;
            } else {
                b = t;
            }
            let (lo, hi) = (a.min(b), a.max(b));
            if hi - lo <= 4.0 * f64::EPSILON * (1.0 + t.abs()) {
                break;
            }
            let step = f / df;
            let newton = t - step;
            if step.is_finite() && newton > lo && newton < hi && 2.0 * step.abs() < step_before {
                step_before = step.abs();
                t = newton;
                if step.abs() <= 1e-15 * (1.0 + t.abs()) && f.abs() <= f_tol {
                    return t;
                }
            } else {
                step_before = hi - lo;
                t = 0.5 * (a + b);
            }
        }
        t
    }

    /// ρ where the piece meets the height `z` to a drawing's accuracy: the
    /// root of `z(t) − z` from the guess `start` (a θ2 inside the piece; the
    /// linear guess when there is none or it is not a number), stopped once
    /// `|z(t) − z| ≤ tol`; returns `(ρ, t, dz/dθ2)` at that t. Newton steps
    /// are kept inside the piece's bracket (bisection otherwise), as in
    /// [`Piece::t_at`]. From the root of a nearby height (the row above),
    /// one or two evaluations.
    fn rho_near(&self, man: &Manipulator, z: f64, start: Option<f64>, tol: f64) -> (f64, f64, f64) {
        if z <= self.zmin() || z >= self.zmax() {
            let t = self.t_at(man, z);
            let ([rho, _], [_, dz]) = crate::singular::image_and_velocity(man, self.branch, t);
            return (rho, t, dz);
        }
        let (mut a, mut b) = self.rising();
        let mut t = start
            .filter(|s| s.is_finite())
            .unwrap_or_else(|| self.linear_guess(z));
        for _ in 0..100 {
            let ([rho, zt], [_, dz]) = crate::singular::image_and_velocity(man, self.branch, t);
            let f = zt - z;
            if f.abs() <= tol {
                return (rho, t, dz);
            }
            if f < 0.0 {
                a = t;
            } else {
                b = t;
            }
            let (lo, hi) = (a.min(b), a.max(b));
            let newton = t - f / dz;
            t = if newton.is_finite() && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (a + b)
            };
        }
        (image(man, self.branch, t)[0], t, 0.0)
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
        let mut sweep = Sweep::slabs_only(man, pieces, extra_heights, false);
        sweep.connect();
        sweep
    }

    /// The slabs in `z >= 0` only, without regions (`regions` is empty):
    /// enough for [`Sweep::integrals`], which covers the quarter section,
    /// at about half the cost (the section is symmetric in z).
    pub fn upper_half(man: &Manipulator, pieces: Vec<Piece>, extra_heights: &[f64]) -> Sweep {
        Sweep::slabs_only(man, pieces, extra_heights, true)
    }

    fn slabs_only(
        man: &Manipulator,
        pieces: Vec<Piece>,
        extra_heights: &[f64],
        upper: bool,
    ) -> Sweep {
        let scale = man.rho_max();
        let mut heights: Vec<f64> = pieces.iter().flat_map(|p| [p.z0, p.z1]).collect();
        heights.extend_from_slice(extra_heights);
        heights.push(0.0);
        if upper {
            heights.retain(|&z| z >= 0.0);
        }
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
            // ρ of the active pieces at the 7 probe heights `lo + k/8·(hi − lo)`,
            // on demand (NaN = not computed yet); the middle one is known
            let mut probes: Vec<[f64; 7]> = vec![[f64::NAN; 7]; pieces.len()];
            for &(r, p) in &active {
                probes[p][3] = r;
            }
            let mut intervals = Vec::with_capacity(active.len() + 1);
            let mut left: Option<usize> = None;
            let mut left_rho = 0.0;
            for k in 0..=active.len() {
                let (right, right_rho) = if k < active.len() {
                    (Some(active[k].1), active[k].0)
                } else {
                    (None, left_rho + 1.0 + scale)
                };
                // the upper half sweep (no regions to check the counts
                // against) takes the count of the same pair of pieces in the
                // slab below: the interval continues across their common
                // height, one region
                let known = if upper {
                    slabs.last().and_then(|s: &Slab| {
                        s.intervals
                            .iter()
                            .find(|iv| iv.left == left && iv.right == right)
                            .map(|iv| iv.count)
                    })
                } else {
                    None
                };
                if let Some(count) = known {
                    intervals.push(Interval { left, right, count });
                    left = right;
                    left_rho = right_rho;
                    continue;
                }
                let mut count = solution_count(man, 0.5 * (left_rho + right_rho), zm);
                if right.is_some()
                    && (right_rho - left_rho < 0.05 * scale || !count.is_multiple_of(2))
                {
                    // a thin or odd interval at mid-height (a curve passing
                    // close by, where the roots are nearly double): count
                    // where the interval is widest
                    let mut rho = |p: usize, k: usize| {
                        let v = &mut probes[p][k];
                        if v.is_nan() {
                            *v = pieces[p].rho_at(man, lo + (hi - lo) * (k + 1) as f64 / 8.0);
                        }
                        *v
                    };
                    count = widest_count(man, &mut rho, left, right, lo, hi).unwrap_or(count);
                }
                intervals.push(Interval { left, right, count });
                left = right;
                left_rho = right_rho;
            }
            slabs.push(Slab { lo, hi, intervals });
        }
        Sweep {
            man: *man,
            pieces,
            slabs,
            regions: Vec::new(),
            inconsistencies: 0,
        }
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
            // the extents at the common height, ρ once per piece
            let mut at: Vec<Option<f64>> = vec![None; self.pieces.len()];
            let mut rho =
                |p: usize| *at[p].get_or_insert_with(|| self.pieces[p].rho_at(&self.man, z));
            let mut extent = |iv: &Interval| {
                (
                    iv.left.map(&mut rho).unwrap_or(0.0),
                    iv.right.map(&mut rho).unwrap_or(f64::INFINITY),
                )
            };
            let ea: Vec<(f64, f64)> = below.intervals.iter().map(&mut extent).collect();
            let eb: Vec<(f64, f64)> = slab.intervals.iter().map(&mut extent).collect();
            for (ka, a) in below.intervals.iter().enumerate() {
                let (al, ar) = ea[ka];
                if ar - al <= tol {
                    continue;
                }
                for (kb, b) in slab.intervals.iter().enumerate() {
                    let (bl, br) = eb[kb];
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

    /// [`Sweep::intervals_at`] for every height of `zs`, to a drawing's
    /// accuracy: the curves' heights within `1e-9·ρmax` of each row, so ρ
    /// is off by about `1e-9·ρmax·|dρ/dz|` — at most ~`√(1e-9)·ρmax ≈
    /// 3e-5·ρmax` where a row grazes a horizontal tangent, a hundredth of a
    /// pixel. A piece met by a row is solved once (an
    /// interval's right end is the next one's left end), from its root on
    /// the row before — `zs` in order (a raster's rows) take one or two
    /// evaluations of the curve per piece and row, against about six for
    /// a height alone.
    pub fn rows(&self, zs: &[f64]) -> Vec<Vec<(f64, f64, usize)>> {
        let tol = 1e-9 * self.man.rho_max();
        // the last root of each piece: (its z, θ2, dz/dθ2)
        let mut last: Vec<Option<(f64, f64, f64)>> = vec![None; self.pieces.len()];
        let rho_of = |p: usize, z: f64, last: &mut Vec<Option<(f64, f64, f64)>>| {
            let piece = &self.pieces[p];
            let (lo, hi) = (piece.t0.min(piece.t1), piece.t0.max(piece.t1));
            // a Newton step from the last root
            let start = last[p].map(|(zl, t, dz)| {
                if dz != 0.0 {
                    (t + (z - zl) / dz).clamp(lo, hi)
                } else {
                    t
                }
            });
            let (rho, t, dz) = piece.rho_near(&self.man, z, start, tol);
            // (a root that is not a number is not a start for the next row)
            last[p] = t.is_finite().then_some((z, t, dz));
            rho
        };
        zs.iter()
            .map(|&z| {
                let slab = self
                    .slabs
                    .iter()
                    .find(|s| z >= s.lo && z < s.hi)
                    .or_else(|| self.slabs.last().filter(|s| z == s.hi));
                let Some(s) = slab else {
                    return vec![(0.0, f64::INFINITY, 0)];
                };
                let mut left_rho = 0.0;
                s.intervals
                    .iter()
                    .map(|iv| {
                        let l = match iv.left {
                            Some(_) => left_rho,
                            None => 0.0,
                        };
                        let r = match iv.right {
                            Some(p) => rho_of(p, z, &mut last),
                            None => f64::INFINITY,
                        };
                        left_rho = r;
                        (l, r, iv.count)
                    })
                    .collect()
            })
            .collect()
    }

    /// Integrals over the quarter section `ρ >= 0, z >= 0` (see
    /// [`Integrals`]) and an error estimate (the summed |K15 − G7|).
    ///
    /// The area between two pieces over a slab is `∫ (ρ_r − ρ_l) dz`. Each
    /// piece is integrated once along θ2 (`∫ ρ z' dθ2`), cut at every
    /// critical height it crosses and at its fast stretches
    /// (`Piece::breaks`); every segment is integrated by adaptive
    /// Gauss–Kronrod 7/15 to `tol·ρmax²`. The cumulative values at the
    /// critical heights give each slab's `∫ ρ dz` by a difference, and the
    /// intervals of the slab add and subtract those.
    pub fn integrals(&self, tol: f64) -> (Integrals, f64) {
        self.integrals_from(tol, 1, 8)
    }

    /// [`Sweep::integrals`] of the intervals with at least `min_count`
    /// solutions only (the others are left out of every sum: with
    /// `min_count = 4`, `area_reachable` is `area4`), each piece cut into `parts`
    /// equal z-parts (see `Piece::breaks`; 8 in `integrals`): `min_count
    /// = 4` integrates only the pieces that bound 4-solution intervals (the
    /// area-ratio maps).
    pub fn integrals_from(&self, tol: f64, min_count: usize, parts: usize) -> (Integrals, f64) {
        let rm = self.man.rho_max();
        let abs_tol = tol * rm * rm;
        // every slab boundary in z >= 0, ascending
        let mut heights: Vec<f64> = self
            .slabs
            .iter()
            .flat_map(|s| [s.lo.max(0.0), s.hi.max(0.0)])
            .collect();
        heights.sort_by(f64::total_cmp);
        heights.dedup();
        let mut err = 0.0f64;
        let mut profiles: Vec<Option<Profile>> = vec![None; self.pieces.len()];
        let mut acc = [0.0; 6];
        for slab in &self.slabs {
            let (lo, hi) = (slab.lo.max(0.0), slab.hi);
            if hi <= lo {
                continue;
            }
            // [∫ ρ dz, ∫ ρ²/2 dz] over [lo, hi] of the piece p
            let mut over_slab = |p: usize| -> [f64; 2] {
                let prof = profiles[p].get_or_insert_with(|| {
                    let (prof, e) = self.profile(&self.pieces[p], &heights, abs_tol, parts);
                    err += e;
                    prof
                });
                let at = |z: f64| {
                    let i = prof.partition_point(|q| q.0 < z).min(prof.len() - 1);
                    prof[i].1
                };
                let (a, b) = (at(lo), at(hi));
                [b[0] - a[0], b[1] - a[1]]
            };
            for iv in &slab.intervals {
                if iv.count == 0 || iv.count < min_count {
                    continue;
                }
                let Some(right) = iv.right else { continue };
                let r = over_slab(right);
                let l = iv.left.map(&mut over_slab).unwrap_or([0.0, 0.0]);
                let (len, mom) = ((r[0] - l[0]).max(0.0), (r[1] - l[1]).max(0.0));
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
        let integrals = Integrals {
            area4: acc[0],
            area2: acc[1],
            area_reachable: acc[2],
            moment4: acc[3],
            moment2: acc[4],
            moment_reachable: acc[5],
        };
        (integrals, err)
    }

    /// The cumulative integrals `G(z) = [∫ ρ dz, ∫ ρ²/2 dz]` of a piece from
    /// the bottom of its part in `z >= 0`, at every height of `heights`
    /// (ascending) inside its z-range, as `(z, G(z))` ascending in z; and
    /// the summed error estimate. The piece is integrated once along θ2,
    /// cut at those heights and at its [`Piece::breaks`].
    fn profile(
        &self,
        piece: &Piece,
        heights: &[f64],
        tol: f64,
        parts: usize,
    ) -> (Vec<(f64, [f64; 2])>, f64) {
        let (zlo, zhi) = (piece.zmin().max(0.0), piece.zmax());
        let mut out = Vec::new();
        if zhi < zlo {
            return (out, 0.0);
        }
        // cut points as (t, Some(z) for a recorded height), ordered by z
        let rising = piece.z1 >= piece.z0;
        let mut cuts: Vec<(f64, Option<f64>)> = heights
            .iter()
            .filter(|&&z| z >= zlo && z <= zhi)
            .map(|&z| (piece.t_at(&self.man, z), Some(z)))
            .collect();
        let (t_first, t_last) = match (cuts.first(), cuts.last()) {
            (Some(f), Some(l)) => (f.0, l.0),
            _ => return (out, 0.0),
        };
        let (t_lo, t_hi) = (t_first.min(t_last), t_first.max(t_last));
        cuts.extend(
            piece
                .breaks(&self.man, parts)
                .into_iter()
                .filter(|&t| t > t_lo && t < t_hi)
                .map(|t| (t, None)),
        );
        cuts.sort_by(|a, b| {
            let o = a.0.total_cmp(&b.0);
            if rising {
                o
            } else {
                o.reverse()
            }
        });
        let mut g = [0.0; 2];
        let mut err = 0.0;
        for (i, &(t, z)) in cuts.iter().enumerate() {
            if i > 0 {
                let (v, e) = self.along(piece, cuts[i - 1].0, t, tol, 0);
                g = [g[0] + v[0], g[1] + v[1]];
                err += e;
            }
            if let Some(z) = z {
                out.push((z, g));
            }
        }
        (out, err)
    }

    /// `[∫ ρ z' dt, ∫ ρ²/2 z' dt]` over `[ta, tb]` of a piece: K15 with the
    /// G7 estimate, bisected (the tolerance halving) while they differ by
    /// more than `tol`; returns the value and the summed estimate.
    fn along(&self, piece: &Piece, ta: f64, tb: f64, tol: f64, depth: u32) -> ([f64; 2], f64) {
        let (k, g) = kronrod15(
            |t| {
                let ([rho, _], [_, dz]) =
                    crate::singular::image_and_velocity(&self.man, piece.branch, t);
                [rho * dz, 0.5 * rho * rho * dz]
            },
            ta,
            tb,
        );
        let d = (k[0] - g[0])
            .abs()
            .max((k[1] - g[1]).abs() / self.man.rho_max());
        if d > tol && depth < 30 {
            let m = 0.5 * (ta + tb);
            let (l, el) = self.along(piece, ta, m, tol * 0.5, depth + 1);
            let (r, er) = self.along(piece, m, tb, tol * 0.5, depth + 1);
            ([l[0] + r[0], l[1] + r[1]], el + er)
        } else {
            (k, d)
        }
    }
}

/// The solution count of the interval between pieces `left` (or the axis)
/// and `right` of the slab `(lo, hi)`, taken at the height among seven
/// where the interval is widest (an even count preferred).
fn widest_count(
    man: &Manipulator,
    rho: &mut impl FnMut(usize, usize) -> f64,
    left: Option<usize>,
    right: Option<usize>,
    lo: f64,
    hi: f64,
) -> Option<usize> {
    let right = right?;
    let mut best: Option<(f64, usize)> = None;
    // three probes first (2/8, 4/8, 6/8 of the slab); the other four only
    // when none of them gives an even count
    for ks in [&[1usize, 3, 5][..], &[0, 1, 2, 3, 4, 5, 6][..]] {
        let mut heights: Vec<(f64, f64, f64)> = ks
            .iter()
            .map(|&k| {
                let z = lo + (hi - lo) * (k + 1) as f64 / 8.0;
                let l = left.map_or(0.0, |p| rho(p, k));
                let r = rho(right, k);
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
