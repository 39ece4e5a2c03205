//! The design search against a brute-force dense grid: no grid design
//! dominates a reported one by more than the tolerance, and every
//! non-dominated grid design is matched within the tolerance by a reported
//! one.

use ortho3r_core::classify::Topology;
mod common;

use ortho3r_core::design::{evaluate, Evaluation, Goal, Objective, Query, Search, Sense};

fn goal(objective: Objective, sense: Sense) -> Goal {
    Goal { objective, sense }
}

fn check_against_grid(query: &Query, n: usize) -> (usize, usize) {
    let mut search = Search::new(query.clone()).unwrap();
    search.run().unwrap();
    let reported: Vec<Evaluation> = search
        .report()
        .unwrap()
        .into_iter()
        .map(|r| r.eval)
        .collect();
    let grid = common::check_front(query, &reported, n);
    (search.evals.len(), grid)
}

#[test]
fn two_objectives_at_fixed_r2_match_a_dense_grid() {
    let mut q = Query::new(vec![
        goal(Objective::KinvMean, Sense::Maximize),
        goal(Objective::Prop4, Sense::Maximize),
    ]);
    q.boxes = [(0.05, 5.0), (0.05, 5.0), (1.0, 1.0)];
    let (searched, grid) = check_against_grid(&q, 45);
    eprintln!("kinv_mean x prop4 at r2 = 1: {searched} evaluations, grid {grid}");
}

#[test]
fn constraints_and_a_minimised_length_match_a_dense_grid() {
    let mut q = Query::new(vec![
        goal(Objective::KinvMax, Sense::Maximize),
        goal(Objective::Length, Sense::Minimize),
    ]);
    q.boxes = [(0.2, 4.0), (0.2, 4.0), (0.5, 0.5)];
    q.wt = Some(vec![Topology::WT3, Topology::WT4]);
    q.no_cavity = true;
    let (searched, grid) = check_against_grid(&q, 41);
    eprintln!("kinv_max x length, WT3/WT4: {searched} evaluations, grid {grid}");
}

#[test]
fn an_empty_feasible_set_is_an_error() {
    let mut q = Query::new(vec![goal(Objective::Prop4, Sense::Maximize)]);
    q.boxes = [(0.1, 0.3), (0.1, 0.3), (1.0, 1.0)];
    // WT7 needs d4 well above d3 > 1
    q.wt = Some(vec![Topology::WT7]);
    let mut s = Search::new(q).unwrap();
    s.run().unwrap();
    let e = s.report().unwrap_err().to_string();
    assert!(e.starts_with("no design satisfies topology in WT7"), "{e}");
}

/// Runs a study over the default box with these goals and topologies.
fn study(goals: Vec<Goal>, wt: Option<Vec<Topology>>) -> Vec<ortho3r_core::design::Reported> {
    let mut q = Query::new(goals);
    q.wt = wt;
    let mut s = Search::new(q).unwrap();
    s.run().unwrap();
    s.report().unwrap()
}

#[test]
fn a_topology_constraint_gives_designs_that_keep_their_class() {
    use ortho3r_core::{classify::classify, topology::geometry, Manipulator};
    // the WT4 band between E2 (d4 = d3) and C2 is thin: the best of it used
    // to be on E2 itself, where the geometry is another class's
    for goals in [
        vec![
            goal(Objective::KinvMean, Sense::Maximize),
            goal(Objective::Prop4, Sense::Maximize),
        ],
        vec![goal(Objective::KinvMean, Sense::Maximize)],
    ] {
        let front = study(goals, Some(vec![Topology::WT4]));
        let p = Topology::WT4.properties();
        for r in &front {
            let e = &r.eval;
            assert!(
                e.value(Objective::Margin) >= 1e-3,
                "{e:?} is within 0.1 % of a surface"
            );
            let m = Manipulator::new(e.d3, e.d4, e.r2).unwrap();
            let g = geometry(&m);
            assert_eq!(
                (g.cusps, g.nodes, g.aspects),
                (4, 2, p.aspects),
                "the geometry of {e:?} is WT4's"
            );
            // a small change of d4 keeps the class
            for f in [1.0 - 1e-4, 1.0 + 1e-4] {
                let m = Manipulator::new(e.d3, e.d4 * f, e.r2).unwrap();
                assert_eq!(classify(&m).wt, Topology::WT4, "{e:?} × {f}");
            }
        }
    }
}

#[test]
fn the_margin_optimum_is_found_alone_and_on_a_front() {
    use ortho3r_core::{classify::nearest_surface, indices::kinv_stats, Manipulator};
    // a WT3 design on the box corner d3 = 5, r2 = 4, on the ridge E1 = E2
    let best = Manipulator::new(5.0, 1.345, 4.0).unwrap();
    let m_best = nearest_surface(&best).distance();
    let k_best = kinv_stats(&best).mean;
    assert!(m_best > 0.73, "{m_best}");
    let t = ortho3r_core::design::DEFAULT_TOLERANCE;
    let alone = study(
        vec![goal(Objective::Margin, Sense::Maximize)],
        Some(vec![Topology::WT3]),
    );
    let top = alone[0].eval.value(Objective::Margin);
    assert!(
        top >= m_best - 1e-3,
        "max margin {top}, but (5, 1.345, 4) has {m_best}"
    );
    let front = study(
        vec![
            goal(Objective::KinvMean, Sense::Maximize),
            goal(Objective::Margin, Sense::Maximize),
        ],
        Some(vec![Topology::WT3]),
    );
    let covered = front.iter().any(|r| {
        r.eval.value(Objective::Margin) >= m_best - t
            && r.eval.value(Objective::KinvMean) >= k_best - t
    });
    assert!(
        covered,
        "(5, 1.345, 4) is covered by no front design: {front:?}"
    );
}

#[test]
fn a_front_has_no_dominated_member_and_keeps_each_objectives_extreme() {
    let goals = vec![
        goal(Objective::KinvMean, Sense::Maximize),
        goal(Objective::Prop4, Sense::Maximize),
    ];
    // the default study
    let front = study(goals.clone(), None);
    for a in &front {
        for b in &front {
            let better_in_all = goals
                .iter()
                .all(|g| a.eval.value(g.objective) >= b.eval.value(g.objective));
            let better_in_one = goals.iter().any(|g| {
                a.eval.value(g.objective) > b.eval.value(g.objective) + g.objective.accuracy()
            });
            assert!(
                !(better_in_all && better_in_one),
                "{:?} dominates {:?} on the front",
                a.eval,
                b.eval
            );
        }
    }
    // r2 = 1 over [0.05, 5]²: each objective's best is the best of an 81² grid
    let mut q = Query::new(goals.clone());
    q.boxes = [(0.05, 5.0), (0.05, 5.0), (1.0, 1.0)];
    let mut s = Search::new(q.clone()).unwrap();
    s.run().unwrap();
    let front = s.report().unwrap();
    let n = 81;
    let grid: Vec<Evaluation> = (0..n * n)
        .map(|k| {
            let (i, j) = (k % n, k / n);
            let at = |i: usize| 0.05 + 4.95 * i as f64 / (n - 1) as f64;
            evaluate(&q, [at(i), at(j), 1.0], false)
        })
        .filter(|e| e.feasible)
        .collect();
    for g in &goals {
        let o = g.objective;
        let on_front = front
            .iter()
            .map(|r| r.eval.value(o))
            .fold(f64::MIN, f64::max);
        let on_grid = grid.iter().map(|e| e.value(o)).fold(f64::MIN, f64::max);
        // the grid's values are to the maps' 1e-3
        assert!(
            on_front >= on_grid - 1e-3,
            "best {} on the front {on_front}, on the grid {on_grid}",
            o.name()
        );
    }
}

#[test]
fn a_tolerance_below_the_accuracy_and_a_negative_task_radius_are_refused() {
    let mut q = Query::new(vec![goal(Objective::KinvMean, Sense::Maximize)]);
    q.tolerance = 1e-7;
    let e = q.validate().unwrap_err().to_string();
    assert!(
        e.contains("tolerance 1e-7 is below") && e.contains("0.001"),
        "{e}"
    );
    q.tolerance = 1e-3;
    assert!(q.validate().is_ok());
    q.task = Some(ortho3r_core::design::TaskDisc {
        rho: -2.0,
        z: 0.0,
        radius: 0.1,
        four: false,
    });
    let e = q.validate().unwrap_err().to_string();
    assert!(e.contains("ρ = -2 is negative"), "{e}");
}

#[test]
fn objective_names_are_read_in_any_letter_case_like_topologies() {
    assert_eq!(
        Objective::from_name("KINV_MEAN").unwrap(),
        Objective::KinvMean
    );
    assert_eq!(Objective::from_name("Prop4").unwrap(), Objective::Prop4);
    assert!(Objective::from_name("").is_err());
}
