//! The performance indices of any 3R robot (docs/model.md §6 and §8): K⁻¹
//! over the joint torus (module [`super::kinv`], re-exported here) or a box
//! of it, the workspace's proportions.
//!
//! Over a box of joint stops, K⁻¹'s mean is the midpoint rule on an
//! `n × n` grid, `n` doubled from 64 until the mean changes by less than
//! the tolerance (the box's edges and K⁻¹'s kinks make it converge as
//! `h²`), its max the grid's best point polished by a compass search
//! kept inside the box. The proportions count the inverse solutions on a
//! grid of the half-section `[0, ρmax] × [−ρmax, ρmax]` (the section of a
//! general robot is not symmetric in z): areas over `π·ρmax²/2`, volumes of
//! revolution over `4/3·π·ρmax³`, `ρmax` the radius of the smallest sphere
//! about the base holding the workspace (the family's normalisation).

use super::ik::solution_count;
use super::kinematics::frame2;
pub use super::kinv::{kinv, kinv_stats, GeneralKinv, KINV_TOL};
use crate::indices::proportions::Proportions;
use crate::robot::Robot;
use std::f64::consts::PI;

/// Cells of the proportions' grid along ρ (z has twice as many).
pub const PROPORTION_GRID: usize = 400;

/// K⁻¹ over the `(θ2, θ3)` rectangle from `lo` of sides `width`: the mean
/// on `n × n` points `lo + width·(i + offset)/n` (n from 64 doubled until
/// the mean moves by less than `tol`, at most 1024; `offset` 0 on the
/// periodic torus, ½ for the midpoint rule on a box), the max the best
/// point polished by a compass search whose points `clamp` keeps inside
/// the rectangle (the identity on the torus). Angles of the max wrapped
/// into `(−π, π]`.
pub(crate) fn kinv_over(
    r: &Robot,
    lo: [f64; 2],
    width: [f64; 2],
    offset: f64,
    tol: f64,
    clamp: impl Fn([f64; 2]) -> [f64; 2],
) -> GeneralKinv {
    let at = |n: usize, k: usize| {
        let (h2, h3) = (width[0] / n as f64, width[1] / n as f64);
        [
            lo[0] + h2 * ((k % n) as f64 + offset),
            lo[1] + h3 * ((k / n) as f64 + offset),
        ]
    };
    let values = |n: usize| -> Vec<f64> {
        (0..n * n)
            .map(|k| {
                let p = at(n, k);
                kinv(r, p[0], p[1])
            })
            .collect()
    };
    let mut n = 64;
    let mut v = values(n);
    let mut mean = v.iter().sum::<f64>() / (n * n) as f64;
    while n < 1024 {
        let w = values(2 * n);
        let m2 = w.iter().sum::<f64>() / (4 * n * n) as f64;
        let change = (m2 - mean).abs();
        n *= 2;
        v = w;
        mean = m2;
        if change < tol {
            break;
        }
    }
    let best = (0..v.len())
        .max_by(|&a, &b| v[a].total_cmp(&v[b]))
        .unwrap_or(0);
    let mut at = at(n, best);
    let mut max = v[best];
    let mut step = (width[0] / n as f64).max(width[1] / n as f64);
    while step > 1e-7 {
        let mut moved = false;
        for d in [
            [1.0, 0.0],
            [-1.0, 0.0],
            [0.0, 1.0],
            [0.0, -1.0],
            [1.0, 1.0],
            [-1.0, -1.0],
            [1.0, -1.0],
            [-1.0, 1.0],
        ] {
            let p = clamp([at[0] + step * d[0], at[1] + step * d[1]]);
            let k = kinv(r, p[0], p[1]);
            if k > max {
                max = k;
                at = p;
                moved = true;
            }
        }
        if !moved {
            step *= 0.5;
        }
    }
    GeneralKinv {
        mean,
        max,
        max_at: [
            crate::math::angle::wrap(at[0]),
            crate::math::angle::wrap(at[1]),
        ],
        grid: n,
    }
}

/// `ρmax`: the largest distance from the base, `sqrt(max g)` with
/// `g = G0(θ3) + 2·sqrt(u² + v²)` at its best θ2 (sampled in θ3, then
/// refined by golden sections).
pub fn rho_max(r: &Robot) -> f64 {
    let g = |th: f64| {
        let ([u, v, w], _) = frame2(r, th);
        let g0 = 1.0
            + r.d3 * r.d3
            + r.d4 * r.d4
            + r.r3 * r.r3
            + r.r2 * r.r2
            + 2.0 * r.d3 * r.d4 * th.cos()
            + 2.0 * r.r2 * w;
        g0 + 2.0 * (u * u + v * v).sqrt()
    };
    let n = 720;
    let best = (0..n)
        .map(|k| -PI + 2.0 * PI * k as f64 / n as f64)
        .max_by(|a, b| g(*a).total_cmp(&g(*b)))
        .unwrap_or(0.0);
    let (mut a, mut b) = (best - 2.0 * PI / n as f64, best + 2.0 * PI / n as f64);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..60 {
        let (c, d) = (b - phi * (b - a), a + phi * (b - a));
        if g(c) > g(d) {
            b = d;
        } else {
            a = c;
        }
    }
    g(0.5 * (a + b)).max(0.0).sqrt()
}

/// The workspace's proportions (see the module doc), to about 1e-3; their
/// `change` is the largest difference from the same count on the grid of
/// half the resolution.
pub fn proportions(r: &Robot) -> Proportions {
    let fine = proportions_on(r, PROPORTION_GRID);
    let coarse = proportions_on(r, PROPORTION_GRID / 2);
    let change = [
        (fine.prop4, coarse.prop4),
        (fine.prop2, coarse.prop2),
        (fine.vol4, coarse.vol4),
        (fine.vol2, coarse.vol2),
    ]
    .iter()
    .map(|(a, b)| (a - b).abs())
    .fold(0.0, f64::max);
    Proportions { change, ..fine }
}

/// Cells along ρ of [`prop4_map`]'s grid.
pub const PROP4_MAP_GRID: usize = 160;

/// The 4-solution area ratio for a map: the 4-solution cells of a
/// [`PROP4_MAP_GRID`]` × 2·`[`PROP4_MAP_GRID`] grid around the images
/// ([`super::regions::four_solution_area`], solving about a tenth of the
/// cells) over `π·ρmax²/2`. Within 2.5e-3 of [`proportions`] (tested), in
/// a few milliseconds instead of about 0.4 s.
pub fn prop4_map(r: &Robot) -> f64 {
    let curves = super::singular::curves(r, super::TORUS_GRID);
    let rm = r.rho_max();
    super::regions::four_solution_area(r, &curves, PROP4_MAP_GRID) / (0.5 * PI * rm * rm)
}

fn proportions_on(r: &Robot, nr: usize) -> Proportions {
    let rm = rho_max(r);
    let nz = 2 * nr;
    let (dr, dz) = (rm / nr as f64, 2.0 * rm / nz as f64);
    let (mut a4, mut a2, mut v4, mut v2) = (0.0, 0.0, 0.0, 0.0);
    for j in 0..nz {
        let z = -rm + dz * (j as f64 + 0.5);
        for i in 0..nr {
            let rho = dr * (i as f64 + 0.5);
            let cell = dr * dz;
            match solution_count(r, rho, z) {
                4 => {
                    a4 += cell;
                    v4 += 2.0 * PI * rho * cell;
                }
                2 => {
                    a2 += cell;
                    v2 += 2.0 * PI * rho * cell;
                }
                _ => {}
            }
        }
    }
    let (area, vol) = (0.5 * PI * rm * rm, 4.0 / 3.0 * PI * rm * rm * rm);
    Proportions {
        prop4: a4 / area,
        prop2: a2 / area,
        prop_reachable: (a4 + a2) / area,
        vol4: v4 / vol,
        vol2: v2 / vol,
        vol_reachable: (v4 + v2) / vol,
        change: 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Manipulator;

    /// The map's quick 4-solution ratio against the solved 400 × 800 grid
    /// of [`proportions`] (every cell solved), on random robots and on the
    /// family (whose closed-form ratio is a third reference).
    #[test]
    fn the_maps_prop4_is_the_solved_grids() {
        let mut worst: f64 = 0.0;
        let mut some_four = 0;
        for r in super::super::kinematics::tests::robots(14) {
            let (a, b) = (prop4_map(&r), proportions(&r).prop4);
            worst = worst.max((a - b).abs());
            some_four += usize::from(b > 0.01);
            assert!((a - b).abs() < 2.5e-3, "{r:?}: {a} vs {b}");
        }
        for (d3, d4, r2) in [(2.0, 1.5, 1.0), (3.0, 1.7, 1.0), (1.0, 2.0, 0.5)] {
            let m = Manipulator::new(d3, d4, r2).unwrap();
            let f = crate::indices::indices(&m).proportions.prop4;
            let a = prop4_map(&Robot::family(&m));
            worst = worst.max((a - f).abs());
            assert!(
                (a - f).abs() < 2.5e-3,
                "{m:?}: {a} vs the closed form's {f}"
            );
        }
        assert!(some_four >= 4, "robots with a 4-solution region among them");
        eprintln!("prop4 for maps: worst difference {worst:.2e}");
    }

    #[test]
    fn on_the_family_the_indices_are_the_familys() {
        for (d3, d4, r2) in [
            (2.0, 1.5, 1.0),
            (3.0, 1.7, 1.0),
            (3.0, 0.5, 1.0),
            (1.0, 2.0, 0.5),
            (0.7, 0.4, 1.2),
        ] {
            let m = Manipulator::new(d3, d4, r2).unwrap();
            let r = Robot::family(&m);
            assert!(
                (rho_max(&r) - m.rho_max()).abs() < 1e-9 * m.rho_max(),
                "{m:?}"
            );
            let f = crate::indices::indices(&m);
            let k = kinv_stats(&r);
            assert!(
                (k.mean - f.kinv.mean).abs() < 2e-4,
                "{m:?}: {} vs {}",
                k.mean,
                f.kinv.mean
            );
            assert!(
                (k.max - f.kinv.max).abs() < 1e-6,
                "{m:?}: {} vs {}",
                k.max,
                f.kinv.max
            );
            let p = proportions(&r);
            let q = f.proportions;
            for (a, b, what) in [
                (p.prop4, q.prop4, "prop4"),
                (p.prop2, q.prop2, "prop2"),
                (p.vol4, q.vol4, "vol4"),
                (p.vol_reachable, q.vol_reachable, "vol_reachable"),
            ] {
                assert!((a - b).abs() < 3e-3, "{m:?} {what}: {a} vs {b}");
            }
        }
    }
}
