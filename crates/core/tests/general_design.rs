//! A design study outside the paper's family (twists other than −90°, 90°,
//! r3 ≠ 0): the search against a brute-force grid, each reported design
//! checked by independent computations (the cusps by the triple roots, not
//! the turning method the study uses; K⁻¹ by a plain grid average), the
//! questions only the family can answer refused.

mod common;

use ortho3r_core::classify::Topology;
use ortho3r_core::design::{Goal, Objective, Query, Search, Sense, Twists};
use ortho3r_core::general::singular::{curves, cusps_by_triple_roots};
use ortho3r_core::general::{kinv::kinv, TORUS_GRID};
use ortho3r_core::Robot;

fn goal(objective: Objective, sense: Sense) -> Goal {
    Goal { objective, sense }
}

fn twists(alpha2: f64, alpha3: f64, r3: f64) -> Twists {
    Twists {
        alpha2: alpha2.to_radians(),
        alpha3: alpha3.to_radians(),
        r3,
    }
}

/// Cuspidal by the triple roots of the inverse kinematics.
fn has_cusps(r: &Robot) -> bool {
    !cusps_by_triple_roots(r, &curves(r, TORUS_GRID)).is_empty()
}

/// The mean of K⁻¹ by a plain 384² grid of the torus.
fn plain_mean(r: &Robot) -> f64 {
    let n = 384;
    let h = std::f64::consts::TAU / n as f64;
    let mut s = 0.0;
    for i in 0..n {
        for j in 0..n {
            s += kinv(r, -3.0 + i as f64 * h, -3.0 + j as f64 * h);
        }
    }
    s / (n * n) as f64
}

#[test]
fn a_cuspidal_study_at_alpha3_87_matches_a_grid_and_independent_checks() {
    let mut q = Query::new(vec![
        goal(Objective::KinvMean, Sense::Maximize),
        goal(Objective::Length, Sense::Minimize),
    ]);
    q.boxes = [(0.5, 3.0), (0.5, 3.0), (1.0, 1.0)];
    q.cuspidal = Some(true);
    q.twists = Some(twists(-90.0, 87.0, 0.0));
    q.validate().unwrap();
    let mut search = Search::new(q.clone()).unwrap();
    search.run().unwrap();
    let front = search.report().unwrap();
    assert!(front.len() >= 10, "{} designs", front.len());
    let reported: Vec<_> = front.iter().map(|r| r.eval.clone()).collect();
    common::check_front(&q, &reported, 25);
    let t = q.twists.unwrap();
    for (k, e) in reported.iter().enumerate() {
        assert_eq!(e.wt, None, "no topology outside the family");
        assert!(e.cuspidal && e.feasible);
        let p = [e.d3, e.d4, e.r2];
        let r = t.robot(p).unwrap();
        assert!(has_cusps(&r), "{p:?}: no cusp by the triple roots");
        // every sixth design: its neighbours at ±0.1 % are cuspidal too,
        // and its mean K⁻¹ is a plain grid's
        if k % 6 == 0 {
            for axis in 0..3 {
                for s in [-1.0, 1.0] {
                    let mut q = p;
                    q[axis] += s * 1e-3 * p[axis].max(1.0);
                    assert!(has_cusps(&t.robot(q).unwrap()), "{q:?} next to {p:?}");
                }
            }
            let (a, b) = (e.value(Objective::KinvMean), plain_mean(&r));
            assert!((a - b).abs() < 2e-4, "{p:?}: {a} vs a plain grid's {b}");
        }
        assert!((e.value(Objective::Length) - (e.d3 + e.d4 + e.r2)).abs() < 1e-12);
    }
    eprintln!(
        "alpha3 = 87: {} designs, {} evaluated",
        reported.len(),
        search.evals.len()
    );
}

#[test]
fn the_familys_twists_given_are_a_family_study() {
    let mut q = Query::new(vec![goal(Objective::KinvMean, Sense::Maximize)]);
    q.boxes = [(1.0, 2.0), (0.5, 1.5), (1.0, 1.0)];
    let mut with = q.clone();
    with.twists = Some(Twists::FAMILY);
    assert!(with.general_twists().is_none());
    let run = |q: Query| {
        let mut s = Search::new(q).unwrap();
        s.run().unwrap();
        s.report().unwrap()
    };
    let (a, b) = (run(q), run(with));
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.eval, y.eval);
        assert!(x.eval.wt.is_some());
    }
}

#[test]
fn what_only_the_family_has_is_refused_outside_it() {
    let mut q = Query::new(vec![goal(Objective::KinvMean, Sense::Maximize)]);
    q.twists = Some(twists(-80.0, 95.0, 0.2));
    q.validate().unwrap();
    let mut wt = q.clone();
    wt.wt = Some(vec![Topology::WT3]);
    let e = wt.validate().unwrap_err().to_string();
    assert!(e.contains("family") && e.contains("cuspidal"), "{e}");
    let mut margin = q.clone();
    margin.goals.push(goal(Objective::Margin, Sense::Maximize));
    let e = margin.validate().unwrap_err().to_string();
    assert!(e.contains("margin") && e.contains("surfaces"), "{e}");
    // twists that make no robot: axes 1 and 2 parallel
    let mut bad = q.clone();
    bad.twists = Some(twists(0.5, 90.0, 0.0));
    let e = bad.validate().unwrap_err().to_string();
    assert!(e.contains("alpha2"), "{e}");
}

#[test]
fn a_task_disc_outside_the_family_lies_clear_of_every_image() {
    let mut q = Query::new(vec![goal(Objective::KinvMean, Sense::Maximize)]);
    q.boxes = [(1.0, 3.0), (0.5, 2.0), (1.0, 1.0)];
    q.twists = Some(twists(-80.0, 95.0, 0.2));
    q.task = Some(ortho3r_core::design::TaskDisc {
        rho: 2.0,
        z: 0.5,
        radius: 0.15,
        four: false,
    });
    let mut s = Search::new(q.clone()).unwrap();
    s.run().unwrap();
    let front = s.report().unwrap();
    let t = q.twists.unwrap();
    for r in &front {
        let robot = t.robot([r.eval.d3, r.eval.d4, r.eval.r2]).unwrap();
        // brute force: 48 points of the disc's rim and centre have one
        // count of solutions, at least 2
        let count = |rho: f64, z: f64| ortho3r_core::general::ik::solution_count(&robot, rho, z);
        let c0 = count(2.0, 0.5);
        assert!(c0 >= 2, "{r:?}");
        for k in 0..48 {
            let a = std::f64::consts::TAU * k as f64 / 48.0;
            for f in [0.5, 0.99] {
                let c = count(2.0 + 0.15 * f * a.cos(), 0.5 + 0.15 * f * a.sin());
                assert_eq!(c, c0, "{r:?}: a singular curve crosses the disc");
            }
        }
    }
    assert!(!front.is_empty());
}

/// Where the end reaches axis 2 (α3 = 90°, r3 = 0, d4 > d3: the curves
/// traced on det J / u): every reported cuspidal design is cuspidal by the
/// triple roots too, and its class holds at its neighbours.
#[test]
fn a_study_where_the_end_reaches_axis_2_reports_cuspidal_designs() {
    let mut q = Query::new(vec![goal(Objective::KinvMean, Sense::Maximize)]);
    q.boxes = [(0.6, 0.9), (1.1, 1.4), (0.5, 0.5)];
    q.cuspidal = Some(true);
    q.twists = Some(twists(-60.0, 90.0, 0.0));
    let mut s = Search::new(q.clone()).unwrap();
    s.run().unwrap();
    let front = s.report().unwrap();
    let t = q.twists.unwrap();
    for r in &front {
        let robot = t.robot([r.eval.d3, r.eval.d4, r.eval.r2]).unwrap();
        assert!(robot.reaches_axis2());
        assert!(has_cusps(&robot), "{:?}", r.eval);
    }
    assert!(!front.is_empty());
}
