//! The distance from a point of the section to the singular curves WS1 and
//! WS2, without the rest of the analysis (a task disc is crossed by no
//! singular curve when its radius is below it).
//!
//! The curves are the images `γ_b(θ2)` of the branches; by the symmetry
//! `z → −z` (θ2 → −θ2) the distance from `(ρ, z)` over `θ2 ∈ [−π, π]` is
//! the smaller of the distances from `(ρ, z)` and `(ρ, −z)` over
//! `[0, π]`. Each half curve is sampled with image chords of at most
//! [`CHORD`]`·ρmax` (bisecting the parameter where a chord is longer); the
//! nearest chord's parameter bracket is then refined by golden-section
//! search on the true distance, so the answer is the curve's, not the
//! polyline's.

use super::{branch_point, engine_manipulator, Branch};
use crate::params::Manipulator;
use std::f64::consts::PI;

/// Longest image chord of the sampling, relative to ρmax.
pub const CHORD: f64 = 0.01;

/// `(θ2, image point)` samples of branch `b` over `[0, π]`, chords at most
/// `CHORD·ρmax`.
fn samples(man: &Manipulator, b: Branch) -> Vec<(f64, [f64; 2])> {
    let max2 = (CHORD * man.rho_max()).powi(2);
    let at = |t: f64| (t, branch_point(man, b, t).point);
    let mut s: Vec<(f64, [f64; 2])> = (0..=128).map(|i| at(PI * i as f64 / 128.0)).collect();
    for _ in 0..30 {
        let mut out = Vec::with_capacity(s.len() * 2);
        let mut split = false;
        for w in s.windows(2) {
            out.push(w[0]);
            let (a, c) = (w[0].1, w[1].1);
            if (a[0] - c[0]).powi(2) + (a[1] - c[1]).powi(2) > max2 && w[1].0 - w[0].0 > 1e-12 {
                out.push(at(0.5 * (w[0].0 + w[1].0)));
                split = true;
            }
        }
        out.push(s[s.len() - 1]);
        s = out;
        if !split {
            break;
        }
    }
    s
}

/// Squared distance from `c` to the segment `p q`.
fn dist2_segment(c: [f64; 2], p: [f64; 2], q: [f64; 2]) -> f64 {
    let d = [q[0] - p[0], q[1] - p[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let u = if len2 > 0.0 {
        (((c[0] - p[0]) * d[0] + (c[1] - p[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let e = [p[0] + u * d[0] - c[0], p[1] + u * d[1] - c[1]];
    e[0] * e[0] + e[1] * e[1]
}

/// The smallest `|γ_b(θ2) − c|²` on `[a, b]` by golden-section search.
fn golden(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..60 {
        if f1 < f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - g * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + g * (b - a);
            f2 = f(x2);
        }
        if b - a < 1e-13 {
            break;
        }
    }
    f1.min(f2)
}

/// The distance from the section point `c = (ρ, z)` (any ρ: a point at
/// negative ρ is measured to the curves' mirror images, the other half of
/// the plane of axis 1) to the singular curves WS1 ∪ WS2 of `man` (the
/// engine's manipulator: at r2 = 0 the limit r2 → 0⁺).
pub fn distance_to_curves(man: &Manipulator, c: [f64; 2]) -> f64 {
    let man = engine_manipulator(man);
    let rho = c[0].abs();
    let mut best = f64::INFINITY;
    for b in Branch::ALL {
        let s = samples(&man, b);
        for z in [c[1], -c[1]] {
            let q = [rho, z];
            // the nearest chord, then the true curve around it
            let (k, d2) = s
                .windows(2)
                .enumerate()
                .map(|(k, w)| (k, dist2_segment(q, w[0].1, w[1].1)))
                .fold((0, f64::INFINITY), |m, x| if x.1 < m.1 { x } else { m });
            if d2.sqrt() > best + CHORD * man.rho_max() {
                continue;
            }
            let (lo, hi) = (s[k.saturating_sub(1)].0, s[(k + 2).min(s.len() - 1)].0);
            let f = |t: f64| {
                let p = branch_point(&man, b, t).point;
                (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)
            };
            best = best.min(golden(f, lo, hi).min(d2).sqrt());
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::topology::Analysis;

    /// The distance to the analysis's sampled curves (dense polylines).
    fn to_polylines(a: &Analysis, c: [f64; 2]) -> f64 {
        let mut best = f64::INFINITY;
        for curve in &a.curves {
            for w in curve.points.windows(2) {
                for s in [1.0, -1.0] {
                    let p = [s * w[0][0], w[0][1]];
                    let q = [s * w[1][0], w[1][1]];
                    best = best.min(dist2_segment(c, p, q).sqrt());
                }
            }
        }
        best
    }

    #[test]
    fn the_distance_equals_the_analysis_polylines_and_touches_the_curves() {
        let mut rng = ortho3r_testkit::rng(77);
        for _ in 0..200 {
            let man = Manipulator::new(
                0.1 + 4.0 * rng.unit(),
                0.1 + 4.0 * rng.unit(),
                3.0 * rng.unit(),
            )
            .unwrap();
            let a = Analysis::new(&man);
            let rm = man.rho_max();
            let c = [rm * rng.unit(), rm * (2.0 * rng.unit() - 1.0)];
            let d = distance_to_curves(&man, c);
            let p = to_polylines(&a, c);
            // the polylines' chords are shorter than 2 % of ρmax: their
            // distance is the curve's to within their sagitta
            assert!(d <= p + 1e-9, "{man:?} {c:?}: {d} > polylines {p}");
            assert!(p - d < 2e-3 * rm, "{man:?} {c:?}: {d} vs polylines {p}");
        }
        // on a curve the distance is 0
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let q = crate::singular::image(&man, Branch::S1, 0.7);
        assert!(distance_to_curves(&man, q) < 1e-9);
        let q = crate::singular::image(&man, Branch::S2, -2.0);
        assert!(distance_to_curves(&man, q) < 1e-9);
    }
}
