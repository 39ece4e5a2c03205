//! The performance indices over a joint box: K⁻¹ over the limited joint
//! space and the proportions of the workspace reachable within the limits.
//!
//! **K⁻¹** does not depend on θ1: its mean is over the (θ2, θ3) box, the
//! midpoint rule on cells of side `(θmax − θmin)/n` (n from 64 doubled until
//! the mean changes by less than [`crate::general::indices::KINV_TOL`], at
//! most 1024), its max the best cell centre polished by a compass search
//! kept inside the box.
//!
//! **Proportions.** The count of inverse solutions *inside the box* is 0 to
//! 4 (1 and 3 happen: a stop can remove one posture of a pair). At the
//! section's half-plane (y = 0, x = ρ ≥ 0) the counts are taken on a grid
//! of `[0, ρmax] × [−ρmax, ρmax]` (`ρmax` the unlimited robot's, so the
//! ratios compare with the unlimited ones): areas by count over `π·ρmax²/2`.
//! A volume is a solid of revolution only when θ1 is free. Turning the end
//! point by φ about axis 1 turns every solution's θ1 by φ, so a solution of
//! the section point whose θ2, θ3 are inside their stops is inside the box
//! for the azimuths `φ ∈ [θ1min − θ1, θ1max − θ1]`: the volume of each count
//! is `Σ cells ρ·dρ·dz·|{φ : count(φ) = k}|`, the arcs measured exactly, over
//! `4/3·π·ρmax³`. Without limits every answer is the unlimited robot's
//! ([`crate::general::indices`]) exactly.

use super::Limits;
use crate::general::ik::solve_robot;
use crate::general::indices::{rho_max, KINV_TOL, PROPORTION_GRID};
use crate::kinematics::ik::isolated;
use crate::robot::Robot;
use serde::Serialize;
use std::f64::consts::PI;

/// K⁻¹ over the (θ2, θ3) box: its mean and max, where the max is (inside
/// the box), the grid that met the tolerance.
pub use crate::general::indices::GeneralKinv as BoxKinv;

/// The proportions of the workspace within the limits, indexed by the
/// count of solutions inside the box (0 to 4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoxProportions {
    /// Area of the half-plane's points with `k` solutions inside the box,
    /// over `π·ρmax²/2` (`area[0]` is the unreachable part within
    /// `[0, ρmax] × [−ρmax, ρmax]`).
    pub area: [f64; 5],
    /// Volume of the points with `k` solutions inside the box over
    /// `4/3·π·ρmax³`.
    pub volume: [f64; 5],
    /// Largest change of an area or volume ratio from the grid of half the
    /// resolution.
    pub change: f64,
}

impl BoxProportions {
    /// The area reachable within the limits (one solution or more).
    pub fn area_reachable(&self) -> f64 {
        self.area[1..].iter().sum()
    }
    /// The volume reachable within the limits.
    pub fn volume_reachable(&self) -> f64 {
        self.volume[1..].iter().sum()
    }
}

/// The (θ2, θ3) box: `[min, max]` per joint, a free joint `[−π, π]`.
fn box23(limits: &Limits) -> [[f64; 2]; 2] {
    [1, 2].map(|k| limits.joints[k].map_or([-PI, PI], |r| [r.min, r.max]))
}

/// K⁻¹'s mean and max over the box (see the module doc).
pub fn kinv_in_box(r: &Robot, limits: &Limits) -> BoxKinv {
    kinv_in_box_tol(r, limits, KINV_TOL)
}

/// [`kinv_in_box`] with the grid doubled until the mean changes by less
/// than `tol` (the design search's 1e-3).
pub fn kinv_in_box_tol(r: &Robot, limits: &Limits, tol: f64) -> BoxKinv {
    let b = box23(limits);
    let clamp = |p: [f64; 2]| [p[0].clamp(b[0][0], b[0][1]), p[1].clamp(b[1][0], b[1][1])];
    let (lo, width) = ([b[0][0], b[1][0]], [b[0][1] - b[0][0], b[1][1] - b[1][0]]);
    crate::general::indices::kinv_over(r, lo, width, 0.5, tol, clamp)
}

/// The measure of the azimuths φ ∈ [0, 2π) at which exactly `k` of the
/// arcs `[a_i, a_i + w]` (mod 2π) hold φ, for k = 0..=4.
pub(crate) fn arc_counts(starts: &[f64], w: f64) -> [f64; 5] {
    let tau = 2.0 * PI;
    let mut events: Vec<(f64, i32)> = Vec::with_capacity(2 * starts.len());
    let mut at_zero = 0i32;
    for &a in starts {
        let s = a.rem_euclid(tau);
        let e = s + w;
        events.push((s, 1));
        if e >= tau {
            // the arc wraps: it holds φ = 0
            at_zero += 1;
            events.push((e - tau, -1));
        } else {
            events.push((e, -1));
        }
    }
    events.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut out = [0.0; 5];
    let (mut count, mut from) = (at_zero, 0.0);
    for (t, d) in events {
        out[count.clamp(0, 4) as usize] += t - from;
        count += d;
        from = t;
    }
    out[count.clamp(0, 4) as usize] += tau - from;
    out
}

/// The area and volume ratios by count (see [`BoxProportions`]) on an
/// `nr × 2nr` grid of the half-plane (the design search's quick form).
pub fn proportions_on_grid(r: &Robot, limits: &Limits, nr: usize) -> ([f64; 5], [f64; 5]) {
    proportions_on(r, limits, rho_max(r), nr.max(2))
}

/// Counts and volumes on an `nr × 2nr` grid of the half-plane.
fn proportions_on(r: &Robot, limits: &Limits, rm: f64, nr: usize) -> ([f64; 5], [f64; 5]) {
    let nz = 2 * nr;
    let (dr, dz) = (rm / nr as f64, 2.0 * rm / nz as f64);
    let free1 = limits.joints[0].is_none();
    let (a1, w1) = limits.joints[0].map_or((0.0, 2.0 * PI), |g| (g.min, g.width()));
    let (mut area, mut vol) = ([0.0; 5], [0.0; 5]);
    let mut starts = Vec::with_capacity(4);
    for j in 0..nz {
        let z = -rm + dz * (j as f64 + 0.5);
        for i in 0..nr {
            let rho = dr * (i as f64 + 0.5);
            let sols = solve_robot(r, [rho, 0.0, z]).map(|s| isolated(&s));
            let sols = sols.unwrap_or_default();
            // θ2, θ3 inside their stops: the θ1 arcs of those solutions
            starts.clear();
            let mut here = 0;
            for q in &sols {
                let in23 = (1..3).all(|k| limits.joints[k].is_none_or(|g| g.holds(q[k])));
                if in23 {
                    starts.push(a1 - q[0]);
                    if limits.joints[0].is_none_or(|g| g.holds(q[0])) {
                        here += 1;
                    }
                }
            }
            let cell = dr * dz;
            area[here.min(4)] += cell;
            if free1 {
                vol[starts.len().min(4)] += 2.0 * PI * rho * cell;
            } else {
                let m = arc_counts(&starts, w1);
                for k in 0..5 {
                    vol[k] += rho * cell * m[k];
                }
            }
        }
    }
    let (an, vn) = (0.5 * PI * rm * rm, 4.0 / 3.0 * PI * rm.powi(3));
    (area.map(|a| a / an), vol.map(|v| v / vn))
}

/// The proportions within the limits (see the module doc), on the
/// [`PROPORTION_GRID`]; `change` from the grid of half the resolution.
pub fn proportions_in_box(r: &Robot, limits: &Limits) -> BoxProportions {
    let rm = rho_max(r);
    let (area, volume) = proportions_on(r, limits, rm, PROPORTION_GRID);
    let (a2, v2) = proportions_on(r, limits, rm, PROPORTION_GRID / 2);
    let change = (1..5)
        .flat_map(|k| [(area[k] - a2[k]).abs(), (volume[k] - v2[k]).abs()])
        .fold(0.0, f64::max);
    BoxProportions {
        area,
        volume,
        change,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arcs_are_measured_exactly() {
        let tau = 2.0 * PI;
        // one arc of a quarter turn: a quarter with 1, the rest with 0
        let m = arc_counts(&[1.0], 0.25 * tau);
        assert!((m[1] - 0.25 * tau).abs() < 1e-12 && (m[0] - 0.75 * tau).abs() < 1e-12);
        // a wrapping arc counts the same
        let m = arc_counts(&[tau - 0.1], 0.25 * tau);
        assert!((m[1] - 0.25 * tau).abs() < 1e-12);
        // two half-turn arcs offset by a quarter: 1/2 with 2, 1/2 with 1
        let m = arc_counts(&[0.0, 0.25 * tau], 0.5 * tau);
        assert!((m[2] - 0.25 * tau).abs() < 1e-12, "{m:?}");
        assert!((m[1] - 0.5 * tau).abs() < 1e-12, "{m:?}");
        assert!((m.iter().sum::<f64>() - tau).abs() < 1e-12);
    }
}
