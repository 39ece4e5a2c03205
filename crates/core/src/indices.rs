//! Performance indices (SPEC §4): the inverse condition number K⁻¹ over the
//! joint torus, and the workspace proportions.
//!
//! `K⁻¹(θ2, θ3) = σmin/σmax = sqrt(λmin/λmax)` of `G = JᵀJ`, which does not
//! depend on θ1. `G` is also invariant (up to the congruence
//! `diag(1, −1, 1)`) under `θ2 → −θ2`, so the mean is integrated over
//! `θ2 ∈ [0, π]` only. The smallest eigenvalue is taken from
//! `λmin = det(J)²/(λmid·λmax)`, which keeps relative accuracy near
//! singularities.

use crate::eigen::sym3_eigenvalues;
use crate::kinematics::{det_j, gram};
use crate::params::Manipulator;
use crate::topology::Analysis;
use serde::Serialize;
use std::f64::consts::PI;

/// Required accuracy of the K⁻¹ mean and max.
pub const KINV_TOL: f64 = 1e-4;
/// Required accuracy of the proportions.
pub const PROP_TOL: f64 = 1e-3;

/// `K⁻¹` at `(θ2, θ3)`, in `[0, 1]`.
pub fn kinv(man: &Manipulator, theta2: f64, theta3: f64) -> f64 {
    let g = gram(man, theta2, theta3);
    let (_, l_mid, l_max) = sym3_eigenvalues(g);
    if l_max <= 0.0 {
        return 0.0;
    }
    let d = det_j(man, theta2, theta3);
    let l_min = if l_mid > 0.0 {
        d * d / (l_mid * l_max)
    } else {
        0.0
    };
    (l_min / l_max).sqrt().clamp(0.0, 1.0)
}

/// Mean of K⁻¹ on an `n × n` periodic grid (trapezoidal rule, spectrally
/// accurate for smooth periodic integrands), using the θ2 symmetry.
pub fn kinv_mean_grid(man: &Manipulator, n: usize) -> f64 {
    let n = n.max(4) & !1; // even, so θ2 = π is a node
    let h = 2.0 * PI / n as f64;
    let half = n / 2;
    let mut sum = 0.0;
    for i in 0..=half {
        let t2 = i as f64 * h;
        let w = if i == 0 || i == half { 1.0 } else { 2.0 };
        let mut row = 0.0;
        for j in 0..n {
            row += kinv(man, t2, -PI + j as f64 * h);
        }
        sum += w * row;
    }
    sum / (n * n) as f64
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
/// The mean doubles the grid from 48×48 until halving the step changes it
/// by less than `KINV_TOL / 4`; the maximum starts from the best grid points
/// and is polished by a compass search down to a step of 1e-9 rad.
pub fn kinv_stats(man: &Manipulator) -> Kinv {
    let mut n = 48;
    let mut prev = kinv_mean_grid(man, n);
    let mut change = f64::INFINITY;
    while n < 1024 {
        let next = kinv_mean_grid(man, 2 * n);
        change = (next - prev).abs();
        n *= 2;
        prev = next;
        if change < KINV_TOL / 4.0 {
            break;
        }
    }
    let (max, max_at) = kinv_max(man, 48);
    Kinv {
        mean: prev,
        max,
        max_at,
        grid: n,
        mean_change: change,
    }
}

/// Maximum of K⁻¹: grid search on `n × n` over `θ2 ∈ [0, π]` (symmetry),
/// then compass-search refinement of the 6 best grid points.
pub fn kinv_max(man: &Manipulator, n: usize) -> (f64, [f64; 2]) {
    let n = n.max(8);
    let h = 2.0 * PI / n as f64;
    let mut cands: Vec<(f64, f64, f64)> = Vec::with_capacity(n * n / 2 + n);
    for i in 0..=n / 2 {
        let t2 = i as f64 * h;
        for j in 0..n {
            let t3 = -PI + j as f64 * h;
            cands.push((kinv(man, t2, t3), t2, t3));
        }
    }
    cands.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut best = (cands[0].0, [cands[0].1, cands[0].2]);
    for &(v0, t2, t3) in cands.iter().take(6) {
        let (v, p) = compass(man, v0, [t2, t3], h);
        if v > best.0 {
            best = (v, p);
        }
    }
    let p = best.1;
    (best.0, [crate::ik::wrap(p[0]), crate::ik::wrap(p[1])])
}

fn compass(man: &Manipulator, mut v: f64, mut p: [f64; 2], mut step: f64) -> (f64, [f64; 2]) {
    const H: f64 = std::f64::consts::FRAC_1_SQRT_2;
    let dirs = [
        [1.0, 0.0],
        [-1.0, 0.0],
        [0.0, 1.0],
        [0.0, -1.0],
        [H, H],
        [-H, H],
        [H, -H],
        [-H, -H],
    ];
    let mut iter = 0;
    while step > 1e-9 && iter < 2000 {
        iter += 1;
        let mut moved = false;
        for d in dirs {
            let q = [p[0] + step * d[0], p[1] + step * d[1]];
            let w = kinv(man, q[0], q[1]);
            if w > v {
                v = w;
                p = q;
                moved = true;
                break;
            }
        }
        if !moved {
            step *= 0.5;
        }
    }
    (v, p)
}

/// Workspace proportions (SPEC §4): paper's area ratios in the quarter
/// section and true volume ratios.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Proportions {
    /// Area of the 4-solution part of `{ρ, z >= 0}` over `π·ρmax²/4`.
    pub prop4: f64,
    /// Same for the 2-solution part.
    pub prop2: f64,
    /// Same for the reachable part.
    pub prop_reachable: f64,
    /// Volume of the 4-solution solid over `4/3·π·ρmax³`.
    pub vol4: f64,
    /// Same for the 2-solution solid.
    pub vol2: f64,
    /// Same for the whole workspace.
    pub vol_reachable: f64,
    /// Largest change of any ratio when the quadrature order doubles.
    pub change: f64,
}

/// Proportions from the region sweep of an [`Analysis`].
///
/// Quadrature: Gauss–Legendre per slab after a cosine change of variable;
/// orders 8 and 16 are compared and the 16-point result returned.
pub fn proportions(analysis: &Analysis) -> Proportions {
    let man = analysis.manipulator;
    let rm = man.rho_max();
    let quarter = PI * rm * rm / 4.0;
    let half_ball_moment = rm * rm * rm / 3.0; // (2/3 π ρ³) / (2π)
    let ratios = |g: usize| {
        let i = analysis.sweep.integrals(g);
        [
            i[0] / quarter,
            i[1] / quarter,
            i[2] / quarter,
            i[3] / half_ball_moment,
            i[4] / half_ball_moment,
            i[5] / half_ball_moment,
        ]
    };
    let a = ratios(8);
    let b = ratios(16);
    let change = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    Proportions {
        prop4: b[0],
        prop2: b[1],
        prop_reachable: b[2],
        vol4: b[3],
        vol2: b[4],
        vol_reachable: b[5],
        change,
    }
}

/// All indices of one manipulator (SPEC §5 `indices`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Indices {
    /// K⁻¹ statistics.
    pub kinv: Kinv,
    /// Workspace proportions.
    pub proportions: Proportions,
}

/// Computes every index of a manipulator.
pub fn indices(man: &Manipulator) -> Indices {
    let a = Analysis::new(man);
    Indices {
        kinv: kinv_stats(man),
        proportions: proportions(&a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinv_is_one_at_the_derived_isotropic_configuration() {
        // θ2 = π, m = d4, X = 1 − d4, Y² = 2·d4 − 1, Y·s3 = X·c3 (see README):
        // d4 = 2, θ3 = 150° gives d3 = 2 + √3, r2 = √3 − 1.
        let s3 = 3f64.sqrt();
        let man = Manipulator::new(2.0 + s3, 2.0, s3 - 1.0).unwrap();
        let t3 = 150f64.to_radians();
        let g = gram(&man, PI, t3);
        assert!((g[0] - g[1]).abs() < 1e-12 && (g[1] - g[2]).abs() < 1e-12);
        assert!(g[3].abs() < 1e-12 && g[4].abs() < 1e-12 && g[5].abs() < 1e-12);
        assert!((kinv(&man, PI, t3) - 1.0).abs() < 1e-12);
        let (mx, _) = kinv_max(&man, 48);
        assert!((mx - 1.0).abs() < 1e-8, "{mx}");
    }

    #[test]
    fn kinv_zero_on_singularities() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        for i in 0..20 {
            let t2 = -3.0 + 0.3 * i as f64;
            let t3 = crate::singular::theta3_on(&man, 0, t2);
            assert!(kinv(&man, t2, t3) < 1e-6);
        }
    }
}
