//! Every inverse solution of any 3R robot (docs/model.md §8).
//!
//! For a section point `(ρ, z)` put `g = ρ² + z²`. The two equations of
//! [`super::kinematics`] linear in `(c2, s2)` give
//!
//! ```text
//! P = c2·u − s2·v = (g − G0(θ3))/2 =: A(θ3)
//! Q = s2·u + c2·v = (z − cα2·(w + r2))/sα2 =: B(θ3)
//! ```
//!
//! and `P² + Q² = u² + v²` leaves one equation in θ3,
//! `F(θ3) = A² + B² − u² − v² = 0`. `A`, `B` are trigonometric polynomials of
//! degree 1 in θ3 and `u² + v²` of degree 2, so `F` has degree 2: its five
//! coefficients are read exactly from eight samples, and its real roots are
//! found by the family's isolating quartic solver (at most four). Each root
//! gives `c2 = (u·A + v·B)/(u² + v²)`, `s2 = (u·B − v·A)/(u² + v²)`, and θ1
//! turns `(x1, y1)` onto `(x, y)`.
//!
//! **Degenerate targets**, listed with one representative each (as the
//! family's): on axis 1 (`ρ ≤ 1e-9·L`) θ1 is free; where `u² + v² = 0` the
//! end point is on axis 2 and θ2 is free; `F ≡ 0` (every θ3) is a free θ3.
//! Every listed solution reproduces the target to `1e-9·L` through the
//! forward map (after Newton polishing), else it is dropped.

use super::kinematics::{forward, frame2, jacobian, planar};
use crate::error::{finite, Error, Result};
use crate::kinematics::ik::{
    root_count_from, roots_from, solve3, DegeneracyKind, Degenerate, IkSolutions, Joint,
    Theta3Roots, FK_TOL, MAX_COORD,
};
use crate::math::angle::{angle_dist, wrap};
use crate::robot::Robot;
use std::f64::consts::PI;

/// The trigonometric coefficients `[c0, c1, s1]` (degree 1) or
/// `[c0, c1, s1, c2, s2]` (degree 2) of `f(θ)` from its values at the
/// eight angles `2πk/8` (exact for these degrees).
pub(crate) fn fourier<const N: usize>(f: impl Fn(f64) -> f64) -> [f64; N] {
    fourier_of(std::array::from_fn(|k| f(2.0 * PI * k as f64 / 8.0)))
}

/// [`fourier`] from the values `f(2πk/8)`, `k = 0..8`.
pub(crate) fn fourier_of<const N: usize>(values: [f64; 8]) -> [f64; N] {
    let mut c = [0.0; N];
    for (k, value) in values.iter().enumerate() {
        let th = 2.0 * PI * k as f64 / 8.0;
        let v = value / 8.0;
        let (s1, c1) = th.sin_cos();
        let (s2, c2) = (2.0 * th).sin_cos();
        let basis = [1.0, 2.0 * c1, 2.0 * s1, 2.0 * c2, 2.0 * s2];
        for (ci, b) in c.iter_mut().zip(basis) {
            *ci += v * b;
        }
    }
    c
}

/// The product of two trigonometric polynomials of degree 1, `[c0, c1, s1]`
/// each, as `[c0, c1, s1, c2, s2]`.
fn product(p: [f64; 3], q: [f64; 3]) -> [f64; 5] {
    [
        p[0] * q[0] + 0.5 * (p[1] * q[1] + p[2] * q[2]),
        p[0] * q[1] + p[1] * q[0],
        p[0] * q[2] + p[2] * q[0],
        0.5 * (p[1] * q[1] - p[2] * q[2]),
        0.5 * (p[1] * q[2] + p[2] * q[1]),
    ]
}

/// `F(θ3)` of one robot for any section point, its θ3-dependence read once.
///
/// With `G0(θ3)` and `w(θ3)` of degree 1 and `n = u² + v²` of degree 2 (their
/// coefficients read from eight samples), `A = (g − G0)/2` and
/// `B = (z − cα2·(w + r2))/sα2` are of degree 1 with coefficients affine in
/// `g` and `z`, and `F = A² + B² − n` follows by products of coefficients:
/// no trigonometric call per point. (The maps and the section's regions
/// count the solutions of tens of thousands of points of one robot.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quartic {
    g0: [f64; 3],
    w: [f64; 3],
    n: [f64; 5],
    sa: f64,
    ca: f64,
    r2: f64,
    /// `cos, sin` of `θ` and `2θ` at the eight sample angles.
    basis: [[f64; 4]; 8],
}

impl Quartic {
    /// The θ3-dependence of robot `r`.
    pub fn new(r: &Robot) -> Quartic {
        let g0 = |t: f64| {
            let ([_, _, w], _) = frame2(r, t);
            1.0 + r.d3 * r.d3
                + r.d4 * r.d4
                + r.r3 * r.r3
                + r.r2 * r.r2
                + 2.0 * r.d3 * r.d4 * t.cos()
                + 2.0 * r.r2 * w
        };
        let (sa, ca) = r.sc2;
        let mut basis = [[0.0; 4]; 8];
        for (k, b) in basis.iter_mut().enumerate() {
            let th = 2.0 * PI * k as f64 / 8.0;
            *b = [th.cos(), th.sin(), (2.0 * th).cos(), (2.0 * th).sin()];
        }
        Quartic {
            g0: fourier(g0),
            w: fourier(|t| frame2(r, t).0[2]),
            n: fourier(|t| {
                let ([u, v, _], _) = frame2(r, t);
                u * u + v * v
            }),
            sa,
            ca,
            r2: r.r2,
            basis,
        }
    }

    /// The coefficients `[c0, c1, s1, c2, s2]` of `F(θ3)` at `(ρ, z)` and the
    /// size of its terms (the largest `A² + B² + n` at the sample angles:
    /// the rounding-noise scale).
    pub fn coefficients(&self, rho: f64, z: f64) -> ([f64; 5], f64) {
        let g = rho * rho + z * z;
        let a = [0.5 * (g - self.g0[0]), -0.5 * self.g0[1], -0.5 * self.g0[2]];
        let k = -self.ca / self.sa;
        let b = [
            (z - self.ca * (self.w[0] + self.r2)) / self.sa,
            k * self.w[1],
            k * self.w[2],
        ];
        let (aa, bb) = (product(a, a), product(b, b));
        let mut c = [0.0; 5];
        for i in 0..5 {
            c[i] = aa[i] + bb[i] - self.n[i];
        }
        let at3 = |p: [f64; 3], t: [f64; 4]| p[0] + p[1] * t[0] + p[2] * t[1];
        let natural = self.basis.iter().fold(0.0f64, |m, &t| {
            let n = self.n[0]
                + self.n[1] * t[0]
                + self.n[2] * t[1]
                + self.n[3] * t[2]
                + self.n[4] * t[3];
            m.max(at3(a, t).powi(2) + at3(b, t).powi(2) + n)
        });
        (c, natural)
    }

    /// The real roots θ3 of `F` at `(ρ, z)`.
    pub fn roots(&self, rho: f64, z: f64) -> Theta3Roots {
        let (c, natural) = self.coefficients(rho, z);
        roots_from(&c, natural)
    }

    /// The number of real roots θ3 of `F` at `(ρ, z)` — `roots(ρ, z).len()`
    /// without refining the roots (the section's region counts).
    pub fn count(&self, rho: f64, z: f64) -> usize {
        let (c, natural) = self.coefficients(rho, z);
        root_count_from(&c, natural)
    }
}

/// `(A, B, u² + v²)` of the module doc at θ3 for `(g, z)`.
fn abn(r: &Robot, g: f64, z: f64, theta3: f64) -> (f64, f64, f64) {
    let ([u, v, w], _) = frame2(r, theta3);
    let c3 = theta3.cos();
    let g0 = 1.0
        + r.d3 * r.d3
        + r.d4 * r.d4
        + r.r3 * r.r3
        + r.r2 * r.r2
        + 2.0 * r.d3 * r.d4 * c3
        + 2.0 * r.r2 * w;
    let (sa, ca) = r.sc2;
    (0.5 * (g - g0), (z - ca * (w + r.r2)) / sa, u * u + v * v)
}

/// `F(θ3)` at the section point `(ρ, z)` (directly, from its definition).
pub fn f_value(r: &Robot, rho: f64, z: f64, theta3: f64) -> f64 {
    let (a, b, n) = abn(r, rho * rho + z * z, z, theta3);
    a * a + b * b - n
}

/// The coefficients `[A0, A1, B1, A2, B2]` of `F(θ3)` at `(ρ, z)` and the
/// size of its terms (the rounding-noise scale): [`Quartic::coefficients`].
pub fn trig_coefficients(r: &Robot, rho: f64, z: f64) -> ([f64; 5], f64) {
    Quartic::new(r).coefficients(rho, z)
}

/// The real roots θ3 of `F` at `(ρ, z)`.
pub fn roots(r: &Robot, rho: f64, z: f64) -> Theta3Roots {
    let (c, natural) = trig_coefficients(r, rho, z);
    roots_from(&c, natural)
}

/// Number of distinct real θ3 roots at `(ρ, z)` (0, 2 or 4 at a generic
/// point of the section).
pub fn solution_count(r: &Robot, rho: f64, z: f64) -> usize {
    roots(r, rho, z).len()
}

/// Newton steps on the full forward map from `q` towards `target`.
fn polish(r: &Robot, target: [f64; 3], mut q: [f64; 3]) -> ([f64; 3], f64) {
    let res = |q: [f64; 3]| {
        let p = forward(r, q);
        [p[0] - target[0], p[1] - target[1], p[2] - target[2]]
    };
    let norm = |e: [f64; 3]| (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
    let mut e = res(q);
    for _ in 0..6 {
        if norm(e) <= 1e-15 * r.length_scale() {
            break;
        }
        let Some(dq) = solve3(jacobian(r, q), e) else {
            break;
        };
        let next = [q[0] - dq[0], q[1] - dq[1], q[2] - dq[2]];
        let en = res(next);
        if norm(en) >= norm(e) {
            break;
        }
        q = next;
        e = en;
    }
    ([wrap(q[0]), wrap(q[1]), wrap(q[2])], norm(e))
}

/// Every inverse solution of `target` for `r` as the front ends answer:
/// the family's closed-form solver when `r` is exactly of the family (its
/// answers to the last digit), [`solve`] otherwise.
pub fn solve_robot(r: &Robot, target: [f64; 3]) -> Result<IkSolutions> {
    match r.as_family() {
        Some(m) => crate::kinematics::ik::solve(&m, target),
        None => solve(r, target),
    }
}

/// Every inverse solution of the point `(x, y, z)` of robot `r`.
///
/// ```
/// use ortho3r_core::{general::{forward, ik::solve}, Robot};
/// let r = Robot::from_degrees(-80.0, 95.0, 2.0, 1.5, 1.0, 0.2).unwrap();
/// let target = forward(&r, [0.3, -1.0, 2.0]);
/// let s = solve(&r, target).unwrap();
/// assert!(s.count() >= 2);
/// for q in &s.solutions {
///     let p = forward(&r, *q);
///     assert!((0..3).all(|i| (p[i] - target[i]).abs() < 1e-9));
/// }
/// ```
///
/// Errors: non-finite coordinates or `|coordinate| > MAX_COORD`.
pub fn solve(r: &Robot, target: [f64; 3]) -> Result<IkSolutions> {
    for (name, v) in ["x", "y", "z"].into_iter().zip(target) {
        let v = finite(name, v)?;
        if v.abs() > MAX_COORD {
            return Err(Error::OutOfRange {
                name,
                value: v,
                min: -MAX_COORD,
                max: MAX_COORD,
            });
        }
    }
    let l = r.length_scale();
    let rho = target[0].hypot(target[1]);
    let z = target[2];
    let on_axis1 = rho <= FK_TOL * l;
    let mut out = IkSolutions {
        solutions: Vec::new(),
        degenerate: Vec::new(),
    };
    let rts = roots(r, rho, z);
    let thetas: Vec<f64> = if rts.vanishes() {
        vec![0.0]
    } else {
        rts.values()
            .iter()
            .copied()
            .chain(rts.near_misses().iter().copied())
            .collect()
    };
    let g = rho * rho + z * z;
    let add = |q: [f64; 3], out: &mut IkSolutions| -> Option<usize> {
        let (q, e) = polish(r, target, q);
        if e > FK_TOL * l {
            return None;
        }
        let same = |p: &[f64; 3]| (0..3).all(|i| angle_dist(p[i], q[i]) < 1e-7);
        if let Some(k) = out.solutions.iter().position(same) {
            return Some(k);
        }
        out.solutions.push(q);
        Some(out.solutions.len() - 1)
    };
    for th3 in thetas {
        let ([u, v, _], _) = frame2(r, th3);
        let (a, b, n) = abn(r, g, z, th3);
        let on_axis2 = n <= 1e-24 * l * l;
        let th2s: Vec<f64> = if on_axis2 {
            vec![0.0]
        } else {
            vec![(u * b - v * a).atan2(u * a + v * b)]
        };
        for th2 in th2s {
            let [x1, y1, _] = planar(r, th2, th3);
            let th1 = if on_axis1 {
                0.0
            } else {
                wrap(target[1].atan2(target[0]) - y1.atan2(x1))
            };
            let Some(k) = add([th1, th2, th3], &mut out) else {
                continue;
            };
            let kind = if rts.vanishes() {
                Some((DegeneracyKind::Theta3Free, Joint::Theta3))
            } else if on_axis2 {
                Some((DegeneracyKind::Axis2, Joint::Theta2))
            } else if on_axis1 {
                Some((DegeneracyKind::Axis1, Joint::Theta1))
            } else {
                None
            };
            if let Some((kind, free)) = kind {
                match out.degenerate.iter_mut().find(|d| d.kind == kind) {
                    Some(d) if !d.representatives.contains(&k) => d.representatives.push(k),
                    Some(_) => {}
                    None => out.degenerate.push(Degenerate {
                        kind,
                        free,
                        theta3: (kind == DegeneracyKind::Axis2).then_some(th3),
                        representatives: vec![k],
                    }),
                }
            }
        }
    }
    // sorted by θ3, then θ2, then θ1 (the family's order); representatives follow
    let mut idx: Vec<usize> = (0..out.solutions.len()).collect();
    idx.sort_by(|&a, &b| {
        let (p, q) = (out.solutions[a], out.solutions[b]);
        p[2].total_cmp(&q[2])
            .then(p[1].total_cmp(&q[1]))
            .then(p[0].total_cmp(&q[0]))
    });
    let mut place = vec![0; idx.len()];
    for (new, &old) in idx.iter().enumerate() {
        place[old] = new;
    }
    out.solutions = idx.iter().map(|&k| out.solutions[k]).collect();
    for d in &mut out.degenerate {
        for k in &mut d.representatives {
            *k = place[*k];
        }
        d.representatives.sort_unstable();
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::general::kinematics::tests::robots;

    #[test]
    fn the_quartic_read_once_equals_f_from_its_definition() {
        for r in robots(40) {
            let q = Quartic::new(&r);
            for k in 0..30 {
                let (rho, z) = (
                    0.2 * k as f64,
                    1.7 * (k as f64 * 0.9).sin() * r.length_scale(),
                );
                let (c, natural) = q.coefficients(rho, z);
                for j in 0..13 {
                    let t = -PI + 0.5 * j as f64;
                    let from_c = c[0]
                        + c[1] * t.cos()
                        + c[2] * t.sin()
                        + c[3] * (2.0 * t).cos()
                        + c[4] * (2.0 * t).sin();
                    let direct = f_value(&r, rho, z, t);
                    assert!(
                        (from_c - direct).abs() <= 1e-12 * natural.max(1.0),
                        "{r:?} ({rho}, {z}) θ3 = {t}: {from_c} vs {direct}"
                    );
                }
            }
        }
    }

    #[test]
    fn every_posture_is_recovered_and_every_solution_reaches_the_target() {
        let mut checked = 0;
        for r in robots(60) {
            for k in 0..25 {
                let q = [
                    0.37 * k as f64 - 2.0,
                    0.83 * k as f64 - 3.0,
                    1.21 * k as f64 - 3.0,
                ];
                let target = forward(&r, q);
                let s = solve(&r, target).unwrap();
                for p in &s.solutions {
                    let f = forward(&r, *p);
                    let e = (0..3).map(|i| (f[i] - target[i]).abs()).fold(0.0, f64::max);
                    assert!(e <= FK_TOL * r.length_scale(), "{r:?} {q:?}: residual {e}");
                }
                // the posture it came from is among them (off singularities)
                let d = super::super::kinematics::det_j(&r, q[1], q[2]).abs();
                if d > 1e-3 * r.length_scale().powi(3) {
                    let found = s
                        .solutions
                        .iter()
                        .any(|p| (0..3).all(|i| angle_dist(p[i], wrap(q[i])) < 1e-6));
                    assert!(found, "{r:?}: {q:?} not among {:?}", s.solutions);
                    checked += 1;
                }
            }
        }
        assert!(checked > 1000, "{checked}");
    }

    #[test]
    fn the_count_is_the_sign_changes_of_a_dense_scan() {
        for r in robots(40) {
            for k in 0..15 {
                let q = [0.0, 0.71 * k as f64 - 3.0, 1.37 * k as f64 - 2.5];
                let [rho, z] = super::super::kinematics::section_point(&r, q[1], q[2]);
                let (rho, z) = (rho * (1.0 + 0.01 * k as f64), z + 0.05);
                let n = 20000;
                let mut changes = 0;
                let mut prev = f_value(&r, rho, z, -PI);
                for i in 1..=n {
                    let f = f_value(&r, rho, z, -PI + 2.0 * PI * i as f64 / n as f64);
                    if (f < 0.0) != (prev < 0.0) {
                        changes += 1;
                    }
                    prev = f;
                }
                assert_eq!(solution_count(&r, rho, z), changes, "{r:?} at ({rho}, {z})");
            }
        }
    }

    #[test]
    fn the_familys_points_have_the_familys_solutions() {
        let m = crate::Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let r = Robot::family(&m);
        let a = solve(&r, [2.2, 0.0, 0.3]).unwrap();
        let b = crate::kinematics::ik::solve(&m, [2.2, 0.0, 0.3]).unwrap();
        assert_eq!((a.count(), b.count()), (4, 4));
        for (p, q) in a.solutions.iter().zip(&b.solutions) {
            assert!(
                (0..3).all(|i| angle_dist(p[i], q[i]) < 1e-9),
                "{p:?} vs {q:?}"
            );
        }
    }

    #[test]
    fn degenerate_targets_are_said() {
        // the family's (2, 1.5, 1) reaches axis 1 at z = ±sqrt(m² − 1),
        // m = d3 + d4·c3 with s3 = −r2/d4: there θ1 is free
        let m = crate::Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let r = Robot::family(&m);
        let c3 = (1.0f64 - (1.0 / 1.5f64).powi(2)).sqrt();
        let z = ((2.0 + 1.5 * c3).powi(2) - 1.0).sqrt();
        let s = solve(&r, [0.0, 0.0, z]).unwrap();
        assert!(s.count() >= 1, "axis 1 is reached at z = {z}");
        assert!(!s.degenerate.is_empty());
        for d in &s.degenerate {
            assert_eq!((d.kind, d.free), (DegeneracyKind::Axis1, Joint::Theta1));
            assert!(!d.representatives.is_empty());
        }
        assert!(solve(&r, [f64::NAN, 0.0, 0.0]).is_err());
        assert!(solve(&r, [1e9, 0.0, 0.0]).is_err());
    }

    #[test]
    fn the_count_is_the_number_of_roots_found_even_next_to_the_images() {
        // (points, decided by the bracketing) on a grid and next to the images
        let (mut grid_n, mut near_n) = ((0, 0), (0, 0));
        for r in crate::general::kinematics::tests::robots(40) {
            let q = Quartic::new(&r);
            let curves = crate::general::singular::curves(&r, 128);
            let l = r.length_scale();
            let grid = (0..40 * 40).map(|k| {
                let (i, j) = ((k % 40) as f64, (k / 40) as f64);
                [l * (i + 0.5) / 40.0, l * (2.0 * (j + 0.5) / 40.0 - 1.0)]
            });
            let near = curves.iter().flat_map(|c| c.image.iter()).flat_map(|p| {
                [0.0, 1e-12, -1e-9, 1e-6, -1e-3].map(|e| [p[0] + e * l, p[1] - e * l])
            });
            let points = grid.map(|p| (p, false)).chain(near.map(|p| (p, true)));
            for (p, is_near) in points.filter(|(p, _)| p[0] >= 0.0) {
                let (c, natural) = q.coefficients(p[0], p[1]);
                let (slow, decided) = crate::kinematics::ik::count_two_ways(&c, natural);
                assert_eq!(
                    q.count(p[0], p[1]),
                    q.roots(p[0], p[1]).len(),
                    "{r:?} at {p:?}"
                );
                assert_eq!(q.count(p[0], p[1]), slow, "{r:?} at {p:?}");
                let n = if is_near { &mut near_n } else { &mut grid_n };
                n.0 += 1;
                n.1 += usize::from(!decided);
            }
        }
        // the discriminant decides nearly everywhere, the bracketing next to
        // the images
        println!("bracketing: grid {grid_n:?}, near the images {near_n:?}");
        assert!(grid_n.1 * 50 < grid_n.0, "grid {grid_n:?}");
        assert!(near_n.1 * 20 > near_n.0, "near {near_n:?}");
    }
}
