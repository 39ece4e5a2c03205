//! The design search against a brute-force dense grid: no grid design
//! dominates a reported one by more than the tolerance, and every
//! non-dominated grid design is matched within the tolerance by a reported
//! one.

use ortho3r_core::classify::Topology;
use ortho3r_core::design::{
    dominates_by, evaluate, pareto, Evaluation, Goal, Objective, Query, Search, Sense,
};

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
    let t = query.tolerance;
    let [b3, b4, br] = query.boxes;
    let axis = |(lo, hi): (f64, f64), n: usize| -> Vec<f64> {
        if hi > lo {
            (0..n)
                .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
                .collect()
        } else {
            vec![lo]
        }
    };
    let mut grid = Vec::new();
    for &a in &axis(b3, n) {
        for &b in &axis(b4, n) {
            for &c in &axis(br, 5) {
                grid.push(evaluate(query, [a, b, c], false));
            }
        }
    }
    for r in &reported {
        assert!(r.feasible, "a reported design is infeasible: {r:?}");
        if let Some(g) = grid
            .iter()
            .find(|g| g.feasible && dominates_by(&query.goals, g, r, t))
        {
            panic!("grid design {g:?} dominates reported {r:?} by more than {t}");
        }
    }
    let front = pareto(&query.goals, &grid);
    for &k in &front {
        let g = &grid[k];
        let matched = reported.iter().any(|r| {
            query.goals.iter().all(|q| {
                let s = match q.sense {
                    Sense::Maximize => 1.0,
                    Sense::Minimize => -1.0,
                };
                s * r.value(q.objective) >= s * g.value(q.objective) - t
            })
        });
        assert!(
            matched,
            "non-dominated grid design {g:?} not matched within {t}"
        );
    }
    (search.evals.len(), grid.len())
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
