//! Dominance between evaluated designs and the Pareto front of a set.

use super::evaluate::Evaluation;
use super::query::Goal;

/// `a` is better than `b` by more than `t` in every goal.
pub fn dominates_by(goals: &[Goal], a: &Evaluation, b: &Evaluation, t: f64) -> bool {
    goals.iter().all(|g| {
        let s = g.sense.sign();
        s * a.value(g.objective) > s * b.value(g.objective) + t
    })
}

/// `a` is at least as good as `b` in every goal and better in one (Pareto
/// dominance).
pub fn dominates(goals: &[Goal], a: &Evaluation, b: &Evaluation) -> bool {
    let mut better = false;
    for g in goals {
        let s = g.sense.sign();
        let (x, y) = (s * a.value(g.objective), s * b.value(g.objective));
        if x < y {
            return false;
        }
        better |= x > y;
    }
    better
}

/// The non-dominated feasible evaluations among `evals` (indices, in
/// order).
pub fn pareto(goals: &[Goal], evals: &[Evaluation]) -> Vec<usize> {
    let feasible: Vec<usize> = (0..evals.len()).filter(|&k| evals[k].feasible).collect();
    let out = dominated(goals, evals, &feasible, None);
    feasible
        .into_iter()
        .zip(out)
        .filter_map(|(k, d)| (!d).then_some(k))
        .collect()
}

/// For each evaluation `idx[i]`: is another of `idx` better — Pareto
/// dominance ([`dominates`]), or with `slack` better by more than it in
/// every goal ([`dominates_by`])?
///
/// One pass in lexicographic order of the goals (best first): a dominator
/// always comes before what it dominates, and it suffices to compare with
/// the Pareto front of the points before (whatever beats a point, a front
/// point at least as good as it in every goal beats it too). The front is
/// small, so this is far below the n² comparisons of the direct test on
/// the ten thousands of evaluations of a search; the answers are the same
/// (test).
pub(crate) fn dominated(
    goals: &[Goal],
    evals: &[Evaluation],
    idx: &[usize],
    slack: Option<f64>,
) -> Vec<bool> {
    let score = |k: usize| -> Vec<f64> {
        goals
            .iter()
            .map(|g| g.sense.sign() * evals[k].value(g.objective))
            .collect()
    };
    let scores: Vec<Vec<f64>> = idx.iter().map(|&k| score(k)).collect();
    let mut order: Vec<usize> = (0..idx.len()).collect();
    order.sort_by(|&a, &b| {
        scores[b]
            .iter()
            .zip(&scores[a])
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let plain = |a: usize, b: usize| dominates(goals, &evals[idx[a]], &evals[idx[b]]);
    let beats = |a: usize, b: usize| match slack {
        Some(t) => dominates_by(goals, &evals[idx[a]], &evals[idx[b]], t),
        None => plain(a, b),
    };
    let mut front: Vec<usize> = Vec::new();
    let mut out = vec![false; idx.len()];
    for &i in &order {
        out[i] = front.iter().any(|&f| beats(f, i));
        // the Pareto front of the points so far (a later point never
        // dominates an earlier one in this order)
        let on_front = match slack {
            None => !out[i],
            Some(_) => !front.iter().any(|&f| plain(f, i)),
        };
        if on_front {
            front.push(i);
        }
    }
    out
}
