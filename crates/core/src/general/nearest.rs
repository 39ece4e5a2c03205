//! The nearest non-cuspidal robot with the same twists, offsets and r2:
//! the comparison of a cuspidal robot with one that cannot change posture
//! without meeting a singularity (the path lab's *Compare*).
//!
//! The candidates are the points of [`DIRECTIONS`] rays from `(d3, d4)` in
//! the (d3, d4) plane, every [`STEP`] out to [`REACH`] (valid lengths
//! only), tried in the order of how much they change the lengths in
//! relative terms; the first in which the sampled analysis finds no cusp
//! (the turning method on the curves, [`super::singular`]), and without one at `d3·(1 ± 2 %)` and
//! `d4·(1 ± 2 %)` either — a robust example, not one on the boundary of the
//! cuspidal robots (the family's rule is 2 % from every classification
//! surface) — is the answer. A region of non-cuspidal robots that no
//! candidate falls in is missed. For (2, 1.5, 1) at α3 = 87°: about 200
//! robots' cusps, 0.13–0.16 s (native; three robots of the tests); 0.28 s when
//! no candidate is accepted (every candidate tried).

use crate::robot::Robot;

/// Step along a ray (units of d2).
pub const STEP: f64 = 0.1;
/// How far a ray goes (units of d2).
pub const REACH: f64 = 2.5;
/// Rays.
pub const DIRECTIONS: usize = 16;
/// The relative change of d3 and d4 at which a found robot must still be
/// non-cuspidal.
pub const ROBUST: f64 = 0.02;

/// The nearest non-cuspidal robot to `r` (itself if it is one) among those
/// `accept` takes (say, those that reach every waypoint of a path), by the
/// rule of the module doc; `None` when no candidate is one.
pub fn nearest_non_cuspidal(r: &Robot, accept: impl Fn(&Robot) -> bool) -> Option<Robot> {
    let with = |d3: f64, d4: f64| Robot::new(r.alpha2, r.alpha3, d3, d4, r.r2, r.r3).ok();
    // the cusps alone (not the regions of the section): half an analysis
    let non_cuspidal = |q: &Robot| {
        let c = super::singular::curves(q, super::TORUS_GRID);
        super::singular::cusps_by_turning(q, &c).is_empty()
    };
    let robust = |q: &Robot| {
        [
            (1.0 - ROBUST, 1.0),
            (1.0 + ROBUST, 1.0),
            (1.0, 1.0 - ROBUST),
            (1.0, 1.0 + ROBUST),
        ]
        .iter()
        .all(|&(a, b)| with(q.d3 * a, q.d4 * b).is_some_and(|n| non_cuspidal(&n)))
    };
    if non_cuspidal(r) && accept(r) {
        return Some(*r);
    }
    let cost = |q: &Robot| ((q.d3 - r.d3) / r.d3).hypot((q.d4 - r.d4) / r.d4);
    let steps = (REACH / STEP).round() as usize;
    let mut candidates: Vec<(f64, Robot)> = (0..DIRECTIONS)
        .flat_map(|k| {
            let a = std::f64::consts::TAU * k as f64 / DIRECTIONS as f64;
            (1..=steps).filter_map(move |i| {
                let t = STEP * i as f64;
                with(r.d3 + t * a.cos(), r.d4 + t * a.sin())
            })
        })
        .map(|q| (cost(&q), q))
        .collect();
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    candidates
        .into_iter()
        .map(|(_, q)| q)
        .find(|q| non_cuspidal(q) && accept(q) && robust(q))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::general::singular::{curves, cusps_by_triple_roots};
    use crate::general::TORUS_GRID;

    fn cusps(r: &Robot) -> usize {
        cusps_by_triple_roots(r, &curves(r, TORUS_GRID)).len()
    }

    /// Checked by the other cusp method (the triple roots): the robot found
    /// and its four neighbours at ±2 % have no cusp, the robot asked about
    /// has some, and the twists and r2 are kept.
    #[test]
    fn a_cuspidal_robot_has_a_robust_non_cuspidal_neighbour() {
        for (a2, a3, d3, d4, r2, r3) in [
            (-90.0, 87.0, 2.0, 1.5, 1.0, 0.0),
            (-80.0, 95.0, 2.0, 1.5, 1.0, 0.2),
            (-60.0, 90.0, 2.5, 1.2, 0.6, 0.0),
        ] {
            let r = Robot::from_degrees(a2, a3, d3, d4, r2, r3).unwrap();
            assert!(cusps(&r) > 0, "{r:?} is cuspidal");
            let q = nearest_non_cuspidal(&r, |_| true).expect("a neighbour");
            assert_eq!(
                (q.alpha2, q.alpha3, q.r2, q.r3),
                (r.alpha2, r.alpha3, r.r2, r.r3)
            );
            assert_eq!(cusps(&q), 0, "{q:?}");
            for (a, b) in [(0.98, 1.0), (1.02, 1.0), (1.0, 0.98), (1.0, 1.02)] {
                let n = Robot::new(q.alpha2, q.alpha3, q.d3 * a, q.d4 * b, q.r2, q.r3).unwrap();
                assert_eq!(cusps(&n), 0, "{n:?} next to {q:?}");
            }
            let dist = (q.d3 - r.d3).hypot(q.d4 - r.d4);
            assert!(dist <= REACH + 1e-9);
        }
        // a non-cuspidal robot (the one found for (2, 1.5, 1) at 87°) is
        // its own answer; an impossible wish none
        let r = Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.0).unwrap();
        let q = nearest_non_cuspidal(&r, |_| true).unwrap();
        assert_eq!(nearest_non_cuspidal(&q, |_| true), Some(q));
        let r = Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.0).unwrap();
        assert_eq!(nearest_non_cuspidal(&r, |_| false), None);
    }
}
