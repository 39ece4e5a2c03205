//! The singular set of any 3R robot (docs/model.md §8): the curves
//! `det J = 0` on the (θ2, θ3) torus, their images in the (ρ, z)
//! half-section, the cusps and nodes of the images.
//!
//! **Curves.** `det J` is sampled on an `n × n` grid of the torus and
//! contoured (marching squares, saddle cells split by the cell's centre
//! value); every crossing is moved onto `det J = 0` by Newton steps along
//! the gradient. Each curve is a closed loop on the torus. For a robot
//! whose end point reaches axis 2 along whole lines of the torus
//! ([`Robot::axis2_lines`]: `det J = u·B`), `B` is contoured instead: the
//! lines are singular (they bound aspects, [`AspectGrid`]) but each maps to
//! one section point, and contouring `det J` across them would trace
//! stationary runs and corners at their crossings with `B = 0`, where the
//! image's velocity is noise.
//!
//! **Cusps, two ways.** Along a curve the image moves with velocity
//! `J₂·t` (`J₂ = ∂(ρ, z)/∂(θ2, θ3)`, `t` the curve's tangent); at a cusp it
//! stops and turns back: (1) the velocity reverses between consecutive
//! points. At a cusp three inverse solutions merge: (2) the double root θ3
//! of `F(·; ρ, z)` ([`super::ik`]) becomes triple, `F''(θ3)` changes sign.
//! The two methods share nothing but the curve's points; the tests ask them
//! to agree.
//!
//! **Nodes** are the transversal crossings of two pieces of the image away
//! from cusps and from axis 1 (`ρ > 1e-6·L`).

use super::ik::trig_coefficients;
use super::kinematics::{curve_with_gradient, section_point, DetColumn};
use crate::math::angle::wrap;
use crate::robot::Robot;
use serde::Serialize;
use std::f64::consts::PI;

/// One closed singular curve: its joint points `[θ2, θ3]` (radians,
/// wrapped) and their images `[ρ, z]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    /// Points on `det J = 0`, in order around the loop.
    pub joints: Vec<[f64; 2]>,
    /// Their section points.
    pub image: Vec<[f64; 2]>,
}

/// A cusp: where on the torus and in the section.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CuspPoint {
    /// `[θ2, θ3]`, radians.
    pub joints: [f64; 2],
    /// `[ρ, z]`.
    pub point: [f64; 2],
    /// The curve it is on (an index of the curves) and the curve point it
    /// follows.
    pub curve: usize,
    /// The curve point it follows.
    pub after: usize,
}

/// `det J` on the `n × n` torus grid `θ = −π + (i + offset/h)·h`,
/// `h = 2π/n`, row-major with θ2 along the rows and θ3 down the columns
/// (one [`DetColumn`] per θ3, one `sin_cos` per θ2).
pub fn det_grid(r: &Robot, n: usize, offset: f64) -> Vec<f64> {
    grid_of(r, n, offset, DetColumn::at)
}

/// [`DetColumn::curve_at`] on the grid of [`det_grid`]: what the curves
/// are contoured from.
fn curve_grid(r: &Robot, n: usize) -> Vec<f64> {
    grid_of(r, n, 0.0, DetColumn::curve_at)
}

fn grid_of<T>(r: &Robot, n: usize, offset: f64, f: fn(&DetColumn, f64, f64) -> T) -> Vec<T> {
    let h = 2.0 * PI / n as f64;
    let trig: Vec<(f64, f64)> = (0..n)
        .map(|i| (-PI + h * i as f64 + offset).sin_cos())
        .collect();
    let mut d = Vec::with_capacity(n * n);
    for j in 0..n {
        let col = DetColumn::new(r, -PI + h * j as f64 + offset);
        d.extend(trig.iter().map(|&(s2, c2)| f(&col, s2, c2)));
    }
    d
}

/// The singular curves of `r` from an `n × n` grid of the torus.
pub fn curves(r: &Robot, n: usize) -> Vec<Curve> {
    let n = n.max(16);
    let h = 2.0 * PI / n as f64;
    let at = |i: usize| -PI + h * (i % n) as f64;
    let d = curve_grid(r, n);
    let val = |i: usize, j: usize| d[(j % n) * n + (i % n)];
    // crossing ids: horizontal edge (i, j)-(i+1, j) is 2(j·n + i), vertical
    // edge (i, j)-(i, j+1) is 2(j·n + i) + 1
    let hid = |i: usize, j: usize| 2 * ((j % n) * n + (i % n));
    let vid = |i: usize, j: usize| 2 * ((j % n) * n + (i % n)) + 1;
    let cut = |a: f64, b: f64| (a < 0.0) != (b < 0.0);
    // each crossing joins at most two others (one per cell of its edge)
    // (u32 ids: half the memory to clear)
    assert!(
        2 * n * n < u32::MAX as usize,
        "a torus grid of {n}² is too large"
    );
    const NONE: u32 = u32::MAX;
    let mut links: Vec<[u32; 2]> = vec![[NONE; 2]; 2 * n * n];
    // the crossings linked, in the order first met
    let mut touched: Vec<usize> = Vec::new();
    let mut link = |a: usize, b: usize| {
        for (x, y) in [(a, b), (b, a)] {
            let l = &mut links[x];
            if l[0] == NONE {
                l[0] = y as u32;
                touched.push(x);
            } else {
                l[1] = y as u32;
            }
        }
    };
    for j in 0..n {
        let j1 = if j + 1 == n { 0 } else { j + 1 };
        let (row0, row1) = (&d[j * n..(j + 1) * n], &d[j1 * n..(j1 + 1) * n]);
        for i in 0..n {
            let i1 = if i + 1 == n { 0 } else { i + 1 };
            let (v00, v10, v11, v01) = (row0[i], row0[i1], row1[i1], row1[i]);
            // most cells hold no crossing: one test for all four corners
            let negative =
                (v00 < 0.0) as u8 + (v10 < 0.0) as u8 + (v11 < 0.0) as u8 + (v01 < 0.0) as u8;
            if negative == 0 || negative == 4 {
                continue;
            }
            // the cell's crossings, counter-clockwise from the bottom edge
            let mut e = [0usize; 4];
            let mut ne = 0;
            for (cuts, id) in [
                (cut(v00, v10), hid(i, j)),
                (cut(v10, v11), vid(i1, j)),
                (cut(v11, v01), hid(i, j1)),
                (cut(v01, v00), vid(i, j)),
            ] {
                if cuts {
                    e[ne] = id;
                    ne += 1;
                }
            }
            match ne {
                2 => link(e[0], e[1]),
                4 => {
                    // a saddle: the centre's sign says which corners connect
                    let c = 0.25 * (v00 + v10 + v11 + v01);
                    if (c < 0.0) == (v00 < 0.0) {
                        link(e[0], e[1]);
                        link(e[2], e[3]);
                    } else {
                        link(e[0], e[3]);
                        link(e[1], e[2]);
                    }
                }
                _ => {}
            }
        }
    }
    let degree = |l: &[u32; 2]| l.iter().filter(|&&x| x != NONE).count();
    let point = |id: usize| -> [f64; 2] {
        let k = id / 2;
        let (i, j) = (k % n, k / n);
        let (a, b, di, dj) = if id.is_multiple_of(2) {
            (val(i, j), val(i + 1, j), 1.0, 0.0)
        } else {
            (val(i, j), val(i, j + 1), 0.0, 1.0)
        };
        let t = a / (a - b);
        [at(i) + t * h * di, at(j) + t * h * dj]
    };
    let mut seen = vec![false; 2 * n * n];
    let mut out = Vec::new();
    // every crossing once, by increasing id (the curves' order and starts)
    touched.sort_unstable();
    for &start in &touched {
        if seen[start] || degree(&links[start]) != 2 {
            continue;
        }
        let mut ids = vec![start];
        seen[start] = true;
        let (mut prev, mut cur) = (start, links[start][0] as usize);
        while cur != start && !seen[cur] && degree(&links[cur]) == 2 {
            seen[cur] = true;
            ids.push(cur);
            let next = if links[cur][0] as usize == prev {
                links[cur][1] as usize
            } else {
                links[cur][0] as usize
            };
            prev = cur;
            cur = next;
        }
        if ids.len() < 3 {
            continue;
        }
        let joints: Vec<[f64; 2]> = ids.iter().map(|&id| onto_curve(r, point(id))).collect();
        let image = joints
            .iter()
            .map(|p| section_point(r, p[0], p[1]))
            .collect();
        out.push(Curve { joints, image });
    }
    out
}

/// Newton steps along the gradient from `p` onto the curves
/// ([`DetColumn::curve_at`] = 0).
fn onto_curve(r: &Robot, mut p: [f64; 2]) -> [f64; 2] {
    for _ in 0..4 {
        let (d, g) = curve_with_gradient(r, p[0], p[1]);
        let gg = g[0] * g[0] + g[1] * g[1];
        if gg == 0.0 || !gg.is_finite() {
            break;
        }
        let step = [d * g[0] / gg, d * g[1] / gg];
        // |step| > 0.05: too far to trust; < 1e-13: there
        let len2 = step[0] * step[0] + step[1] * step[1];
        if len2 > 0.05 * 0.05 {
            break;
        }
        p = [p[0] - step[0], p[1] - step[1]];
        if len2 < 1e-26 {
            break;
        }
    }
    [wrap(p[0]), wrap(p[1])]
}

/// The image velocities `J₂·t` along curve `c`, `t` the unit tangent of
/// the curve along the loop's order. Where the curve's image passes
/// through axis 1, `ρ = |(x1, y1)|` folds back although nothing turns in
/// space: ρ is taken with a sign that flips there (where the direction of
/// `(x1, y1)` jumps by more than a right angle), so that only cusps
/// reverse the velocity. Also returns the sign ρ has at the first point
/// when it is reached again around the loop (the image may cross the axis
/// between the last point and the first).
fn image_velocities(r: &Robot, c: &Curve) -> (Vec<[f64; 2]>, f64) {
    let n = c.joints.len();
    let mut prev: Option<[f64; 2]> = None;
    let mut out = Vec::with_capacity(n);
    let mut sign = 1.0;
    let mut last_phi: Option<f64> = None;
    let mut first_phi = 0.0;
    for k in 0..n {
        let p = c.joints[k];
        let (s2, c2) = p[0].sin_cos();
        let col = DetColumn::new(r, p[1]);
        let (x1, y1) = col.planar_xy(s2, c2);
        let phi = y1.atan2(x1);
        if last_phi.is_some_and(|q| wrap(phi - q).abs() > 0.5 * PI) {
            sign = -sign;
        }
        if k == 0 {
            first_phi = phi;
        }
        last_phi = Some(phi);
        let g = col.curve_gradient(s2, c2);
        let nt = (g[0] * g[0] + g[1] * g[1]).sqrt().max(1e-300);
        let mut t = [-g[1] / nt, g[0] / nt];
        // along the loop's order: the central step (the points are in order)
        let (a, b) = (c.joints[(k + n - 1) % n], c.joints[(k + 1) % n]);
        let step = [wrap(b[0] - a[0]), wrap(b[1] - a[1])];
        let along = t[0] * step[0] + t[1] * step[1];
        let flip = if along.abs() > 1e-3 * (step[0] * step[0] + step[1] * step[1]).sqrt() {
            along < 0.0
        } else {
            prev.is_some_and(|q| t[0] * q[0] + t[1] * q[1] < 0.0)
        };
        if flip {
            t = [-t[0], -t[1]];
        }
        prev = Some(t);
        let j = col.section_jacobian(s2, c2);
        out.push([
            sign * (j[0][0] * t[0] + j[0][1] * t[1]),
            j[1][0] * t[0] + j[1][1] * t[1],
        ]);
    }
    let seam = last_phi.is_some_and(|q| wrap(first_phi - q).abs() > 0.5 * PI);
    (out, if seam { -sign } else { sign })
}

/// Method 1: the curve points after which the image velocity reverses.
pub fn cusps_by_turning(r: &Robot, curves: &[Curve]) -> Vec<CuspPoint> {
    let mut out = Vec::new();
    for (ci, c) in curves.iter().enumerate() {
        let n = c.joints.len();
        let (v, seam_sign) = image_velocities(r, c);
        for k in 0..n {
            let a = v[k];
            // around the seam the first point's ρ carries the loop's sign
            let b = if k + 1 == n {
                [seam_sign * v[0][0], v[0][1]]
            } else {
                v[k + 1]
            };
            if a[0] * b[0] + a[1] * b[1] < 0.0 {
                out.push(between(r, c, ci, k));
            }
        }
    }
    out
}

/// `F''(θ3)` of the section point of curve point `p`.
fn f_second(r: &Robot, p: [f64; 2]) -> f64 {
    let [rho, z] = section_point(r, p[0], p[1]);
    let (c, _) = trig_coefficients(r, rho, z);
    let th = p[1];
    let (s1, c1) = th.sin_cos();
    let (s2, c2) = (2.0 * th).sin_cos();
    -c[1] * c1 - c[2] * s1 - 4.0 * c[3] * c2 - 4.0 * c[4] * s2
}

/// Method 2: the curve points after which `F''` changes sign (the double
/// root becomes triple).
pub fn cusps_by_triple_roots(r: &Robot, curves: &[Curve]) -> Vec<CuspPoint> {
    let mut out = Vec::new();
    for (ci, c) in curves.iter().enumerate() {
        let n = c.joints.len();
        let f: Vec<f64> = c.joints.iter().map(|&p| f_second(r, p)).collect();
        for k in 0..n {
            if (f[k] < 0.0) != (f[(k + 1) % n] < 0.0) {
                out.push(between(r, c, ci, k));
            }
        }
    }
    out
}

/// The point halfway between curve points `k` and `k + 1`.
fn between(r: &Robot, c: &Curve, curve: usize, k: usize) -> CuspPoint {
    let p = c.joints[k];
    let q = c.joints[(k + 1) % c.joints.len()];
    let m = [
        wrap(p[0] + 0.5 * wrap(q[0] - p[0])),
        wrap(p[1] + 0.5 * wrap(q[1] - p[1])),
    ];
    let m = onto_curve(r, m);
    CuspPoint {
        joints: m,
        point: section_point(r, m[0], m[1]),
        curve,
        after: k,
    }
}

/// The nodes: transversal crossings of the images of the curves, away from
/// cusps (`cusps`) and from axis 1. Returns their section points.
pub fn nodes(r: &Robot, curves: &[Curve], cusps: &[CuspPoint]) -> Vec<[f64; 2]> {
    let l = r.length_scale();
    // segments (curve, index) with their endpoints
    let mut segs: Vec<(usize, usize, [f64; 2], [f64; 2])> = Vec::new();
    for (ci, c) in curves.iter().enumerate() {
        let n = c.image.len();
        for k in 0..n {
            segs.push((ci, k, c.image[k], c.image[(k + 1) % n]));
        }
    }
    // buckets of a coarse grid over the image
    let cell = l / 64.0;
    let key = |p: [f64; 2]| ((p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64);
    let mut grid: std::collections::HashMap<(i64, i64), Vec<usize>> =
        std::collections::HashMap::new();
    for (s, &(_, _, a, b)) in segs.iter().enumerate() {
        let (ka, kb) = (key(a), key(b));
        for x in ka.0.min(kb.0)..=ka.0.max(kb.0) {
            for y in ka.1.min(kb.1)..=ka.1.max(kb.1) {
                grid.entry((x, y)).or_default().push(s);
            }
        }
    }
    // the two arms of a cusp meet there: their first segments are not a node
    let by_cusp = |ci: usize, k: usize| {
        let n = curves[ci].image.len();
        cusps
            .iter()
            .filter(|c| c.curve == ci)
            .any(|c| k.abs_diff(c.after).min(n - k.abs_diff(c.after)) <= 3)
    };
    let mut found: Vec<[f64; 2]> = Vec::new();
    for list in grid.values() {
        for (x, &s) in list.iter().enumerate() {
            for &t in &list[x + 1..] {
                let (ca, ka, a0, a1) = segs[s];
                let (cb, kb, b0, b1) = segs[t];
                if ca == cb {
                    let n = curves[ca].image.len();
                    let d = ka.abs_diff(kb).min(n - ka.abs_diff(kb));
                    if d <= 2 {
                        continue;
                    }
                }
                if by_cusp(ca, ka) && by_cusp(cb, kb) {
                    continue;
                }
                if let Some(p) = crossing(a0, a1, b0, b1) {
                    if p[0] > 1e-6 * l
                        && !found
                            .iter()
                            .any(|q| (q[0] - p[0]).hypot(q[1] - p[1]) < 1e-6 * l)
                    {
                        found.push(p);
                    }
                }
            }
        }
    }
    found.sort_by(|a, b| a[1].total_cmp(&b[1]).then(a[0].total_cmp(&b[0])));
    found
}

/// Where segments `a0a1` and `b0b1` cross (transversally), if they do.
fn crossing(a0: [f64; 2], a1: [f64; 2], b0: [f64; 2], b1: [f64; 2]) -> Option<[f64; 2]> {
    let da = [a1[0] - a0[0], a1[1] - a0[1]];
    let db = [b1[0] - b0[0], b1[1] - b0[1]];
    let den = da[0] * db[1] - da[1] * db[0];
    let la = da[0].hypot(da[1]);
    let lb = db[0].hypot(db[1]);
    if den.abs() <= 1e-3 * la * lb || la == 0.0 || lb == 0.0 {
        return None;
    }
    let w = [b0[0] - a0[0], b0[1] - a0[1]];
    let s = (w[0] * db[1] - w[1] * db[0]) / den;
    let t = (w[0] * da[1] - w[1] * da[0]) / den;
    ((0.0..1.0).contains(&s) && (0.0..1.0).contains(&t))
        .then(|| [a0[0] + s * da[0], a0[1] + s * da[1]])
}

/// Number of aspects: the connected regions of the torus off the singular
/// set on an `n × n` cell grid ([`AspectGrid`]: by the sign of `det J`, or
/// of both factors where the end reaches axis 2).
pub fn aspects(r: &Robot, n: usize) -> usize {
    AspectGrid::new(r, n).count
}

/// The winding of a closed curve of the torus: how many times it turns
/// round in θ2 and in θ3 (the sum of its steps, each wrapped to (−π, π]:
/// consecutive points are a grid cell apart).
pub fn winding(c: &Curve) -> (i64, i64) {
    let n = c.joints.len();
    let mut sum = [0.0f64; 2];
    for k in 0..n {
        let (a, b) = (c.joints[k], c.joints[(k + 1) % n]);
        for (s, (x, y)) in sum.iter_mut().zip(a.into_iter().zip(b)) {
            *s += crate::math::angle::wrap(y - x);
        }
    }
    let turns = |v: f64| (v / (2.0 * PI)).round() as i64;
    (turns(sum[0]), turns(sum[1]))
}

/// The number of aspects from the singular curves alone, when they are
/// disjoint simple closed curves (a generic robot): the torus cut along
/// `m` curves that wind round it (disjoint ones are parallel) falls into
/// `m` pieces (one if `m ≤ 1`), and each curve that does not wind round
/// (it bounds a disc) adds one piece: `max(m, 1) + contractible`. Checked
/// against the sign regions of a grid ([`AspectGrid`]) on random robots.
pub fn aspects_of_curves(curves: &[Curve]) -> usize {
    let winding_ones = curves.iter().filter(|c| winding(c) != (0, 0)).count();
    winding_ones.max(1) + (curves.len() - winding_ones)
}

/// The aspects of a robot on an `n × n` cell grid of the torus: each cell
/// (sampled at its centre) labelled by its connected sign region of
/// `det J` (0-based, in the order of the cells; a cell exactly on
/// `det J = 0` is `usize::MAX`). For a robot whose end reaches axis 2
/// (`det J = u·B`) the regions are those of the pair of signs of `B` and
/// `u` ([`DetColumn::side`]): where a line `u = 0` crosses a curve `B = 0`
/// the opposite quadrants share the sign of `det J`, and a sign grid joins
/// them through the crossing's cells.
#[derive(Debug, Clone, PartialEq)]
pub struct AspectGrid {
    n: usize,
    labels: Vec<usize>,
    sign: Vec<i8>,
    /// Number of aspects.
    pub count: usize,
}

impl AspectGrid {
    /// The grid of `r` (`n` at least 16).
    pub fn new(r: &Robot, n: usize) -> AspectGrid {
        let n = n.max(16);
        let h = 2.0 * PI / n as f64;
        let sign: Vec<i8> = grid_of(r, n, 0.5 * h, DetColumn::side);
        let mut uf = crate::math::unionfind::UnionFind::new(n * n);
        for j in 0..n {
            for i in 0..n {
                let k = j * n + i;
                for m in [j * n + (i + 1) % n, ((j + 1) % n) * n + i] {
                    if sign[k] != 0 && sign[k] == sign[m] {
                        uf.union(k, m);
                    }
                }
            }
        }
        // each root's label, in the order the roots are first met
        let mut names = vec![usize::MAX; n * n];
        let mut count = 0;
        let labels = (0..n * n)
            .map(|k| {
                if sign[k] == 0 {
                    return usize::MAX;
                }
                let root = uf.find(k);
                if names[root] == usize::MAX {
                    names[root] = count;
                    count += 1;
                }
                names[root]
            })
            .collect();
        AspectGrid {
            n,
            labels,
            count,
            sign,
        }
    }

    /// The label of the cell holding `(θ2, θ3)` (by its centre's side of the
    /// singular set, [`DetColumn::side`]; a cell exactly on it takes a
    /// neighbour's): for
    /// pictures, where a cell-wide error along the curves is drawn over.
    pub fn cell_label(&self, theta2: f64, theta3: f64) -> usize {
        let n = self.n as i64;
        let h = 2.0 * PI / self.n as f64;
        let cell = |t: f64| (((t + PI) / h).floor() as i64).rem_euclid(n);
        let k = (cell(theta3) * n + cell(theta2)) as usize;
        match self.labels[k] {
            usize::MAX => {
                self.labels[(k + 1) % self.labels.len()].min(self.count.saturating_sub(1))
            }
            l => l,
        }
    }

    /// The aspect of the posture `(θ2, θ3)` of `r`: its cell's, or, when
    /// the cell's centre is on the other side of a singular curve (the
    /// posture is within a cell of it), the nearest cell of the posture's
    /// own sign of `det J`.
    pub fn label(&self, r: &Robot, theta2: f64, theta3: f64) -> usize {
        let n = self.n as i64;
        let h = 2.0 * PI / self.n as f64;
        let cell = |t: f64| (((t + PI) / h).floor() as i64).rem_euclid(n);
        let (i, j) = (cell(theta2), cell(theta3));
        let (s2, c2) = theta2.sin_cos();
        let want = DetColumn::new(r, theta3).side(s2, c2);
        let at = |i: i64, j: i64| (j.rem_euclid(n) * n + i.rem_euclid(n)) as usize;
        for ring in 0..=3i64 {
            for dj in -ring..=ring {
                for di in -ring..=ring {
                    if di.abs().max(dj.abs()) != ring {
                        continue;
                    }
                    let k = at(i + di, j + dj);
                    if self.sign[k] == want && want != 0 {
                        return self.labels[k];
                    }
                }
            }
        }
        self.labels[at(i, j)]
    }
}
