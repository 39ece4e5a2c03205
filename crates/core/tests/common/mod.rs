//! What the design tests share: a reported front against a brute-force
//! dense grid.

use ortho3r_core::design::{dominates_by, evaluate, pareto, Evaluation, Query, Sense};

/// Checks `reported` (the front of `query`) against a grid of `n` points
/// per free axis of d3 and d4 (5 for a free r2): every reported design is
/// feasible and no grid design dominates it by more than the tolerance;
/// every non-dominated grid design is matched within the tolerance by a
/// reported one. Returns the grid's size.
pub fn check_front(query: &Query, reported: &[Evaluation], n: usize) -> usize {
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
    for r in reported {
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
    grid.len()
}
