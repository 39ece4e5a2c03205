//! The design search within joint stops: the front against a brute-force
//! grid (as for the unlimited search), the task disc reached inside the box
//! at densely sampled points (each solution forward-checked and its angles
//! compared with the stops in degrees here), and "cuspidal within the
//! limits" of every front design backed by a posture change found again.
mod common;

use ortho3r_core::design::{evaluate, Evaluation, Goal, Objective, Query, Search, Sense, TaskDisc};
use ortho3r_core::general::ik::solve_robot;
use ortho3r_core::general::{forward, kinematics::det_j};
use ortho3r_core::limits::{posture::within_limits, Limits};
use ortho3r_core::Robot;

fn goal(objective: Objective, sense: Sense) -> Goal {
    Goal { objective, sense }
}

fn family(d3: f64, d4: f64, r2: f64) -> Robot {
    Robot::new(-90f64.to_radians(), 90f64.to_radians(), d3, d4, r2, 0.0).unwrap()
}

/// Whether `theta` (radians, any turn) is inside `[a, b]` degrees.
fn inside_deg(theta: f64, (a, b): (f64, f64)) -> bool {
    if b - a >= 360.0 {
        return true;
    }
    let t = a + (theta.to_degrees() - a).rem_euclid(360.0);
    t <= b + 1e-7
}

fn search(q: &Query) -> (Vec<Evaluation>, usize) {
    let mut s = Search::new(q.clone()).unwrap();
    #[cfg(feature = "parallel")]
    let reported = s.run_parallel(|_| {}).unwrap();
    #[cfg(not(feature = "parallel"))]
    let reported = {
        s.run().unwrap();
        s.report().unwrap()
    };
    let front = reported.into_iter().map(|r| r.eval).collect();
    (front, s.evals.len())
}

#[test]
fn the_search_resolution_is_within_the_tolerance_of_the_full_one() {
    let mut q = Query::new(vec![
        goal(Objective::KinvMean, Sense::Maximize),
        goal(Objective::PropReachable, Sense::Maximize),
    ]);
    q.limits = Limits::parse(",0:180,-150:150").unwrap();
    for p in [
        [2.0, 1.5, 1.0],
        [0.7, 2.2, 1.0],
        [3.0, 1.0, 0.5],
        [1.2, 0.6, 2.0],
    ] {
        let fast = evaluate(&q, p, false);
        let full = evaluate(&q, p, true);
        assert!(fast.feasible && full.feasible, "{p:?}");
        for o in [Objective::KinvMean, Objective::PropReachable] {
            let (a, b) = (fast.value(o), full.value(o));
            eprintln!("{p:?} {}: search {a:.5} full {b:.5}", o.name());
            assert!(
                (a - b).abs() < 0.5 * q.tolerance,
                "{p:?} {}: {a} vs {b}",
                o.name()
            );
        }
    }
}

#[test]
fn a_limited_front_matches_a_dense_grid() {
    let mut q = Query::new(vec![
        goal(Objective::KinvMean, Sense::Maximize),
        goal(Objective::PropReachable, Sense::Maximize),
    ]);
    q.boxes = [(0.5, 3.0), (0.5, 3.0), (1.0, 1.0)];
    q.limits = Limits::parse(",0:180,").unwrap();
    let (front, evaluated) = search(&q);
    // the same check as the unlimited search's, on 21 × 21 designs
    common::check_front(&q, &front, 21);
    eprintln!("front of {} designs, {evaluated} evaluated", front.len());
}

#[test]
fn every_front_design_reaches_the_task_disc_inside_the_box() {
    let mut q = Query::new(vec![goal(Objective::KinvMean, Sense::Maximize)]);
    q.boxes = [(0.5, 3.0), (0.5, 3.0), (1.0, 1.0)];
    let stops = [(-180.0, 180.0), (0.0, 180.0), (-150.0, 150.0)];
    q.limits = Limits::parse(",0:180,-150:150").unwrap();
    let disc = TaskDisc {
        rho: 2.0,
        z: 0.5,
        radius: 0.3,
        four: false,
    };
    q.task = Some(disc);
    let (front, _) = search(&q);
    assert!(!front.is_empty());
    for e in &front {
        let r = family(e.d3, e.d4, e.r2);
        // 400 points over the disc (rings of 20): each reached by a
        // solution inside the stops
        for ring in 0..=19 {
            for k in 0..20 {
                let (rad, a) = (
                    disc.radius * ring as f64 / 19.0,
                    std::f64::consts::TAU * k as f64 / 20.0,
                );
                let p = [disc.rho + rad * a.cos(), 0.0, disc.z + rad * a.sin()];
                let s = solve_robot(&r, p).unwrap();
                let reached = s.solutions.iter().any(|q| {
                    let f = forward(&r, *q);
                    (0..3).all(|k| (f[k] - p[k]).abs() < 1e-8)
                        && (0..3).all(|k| inside_deg(q[k], stops[k]))
                });
                assert!(
                    reached,
                    "({}, {}, {}) does not reach {p:?} inside the stops",
                    e.d3, e.d4, e.r2
                );
            }
        }
    }
}

#[test]
fn cuspidal_within_the_limits_is_backed_by_a_posture_change_in_the_box() {
    let mut q = Query::new(vec![
        goal(Objective::KinvMean, Sense::Maximize),
        goal(Objective::PropReachable, Sense::Maximize),
    ]);
    q.boxes = [(0.5, 3.0), (0.5, 3.0), (1.0, 1.0)];
    q.cuspidal = Some(true);
    let stops = [(-180.0, 180.0), (0.0, 180.0), (-180.0, 180.0)];
    q.limits = Limits::parse(",0:180,").unwrap();
    let (front, _) = search(&q);
    assert!(!front.is_empty());
    for e in &front {
        assert_eq!(e.cuspidal_within_limits, Some(true));
        let r = family(e.d3, e.d4, e.r2);
        let c = within_limits(&r, &q.limits).expect("a posture change");
        // two distinct postures of one point, inside the stops, on the same
        // side of det J = 0
        let [a, b] = c.postures;
        for p in [a, b] {
            let f = forward(&r, p);
            assert!((0..3).all(|k| (f[k] - c.point[k]).abs() < 1e-8));
            assert!((0..3).all(|k| inside_deg(p[k], stops[k])));
        }
        assert!((0..3).any(|k| (a[k] - b[k]).abs() > 1e-3));
        assert!(det_j(&r, a[1], a[2]) * det_j(&r, b[1], b[2]) > 0.0);
    }
    // and at θ2 in [-45°, 45°] no cuspidal design among these WT3 robots
    // (2 ≤ d3 ≤ 3, 1 ≤ d4 ≤ 2: their posture changes need θ2 beyond ±45°)
    q.boxes = [(2.0, 3.0), (1.0, 2.0), (1.0, 1.0)];
    q.limits = Limits::parse(",-45:45,").unwrap();
    let mut s = Search::new(q).unwrap();
    s.run().unwrap();
    assert!(s.report().is_err());
}
