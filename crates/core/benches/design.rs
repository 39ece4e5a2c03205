//! The default design study (maximise mean K⁻¹ and the 4-solution area over
//! the whole box) on both cores, as `ortho3r design` runs it (issue #11:
//! ≤ 5 s natively on 2 cores).
use criterion::{criterion_group, criterion_main, Criterion};
use ortho3r_core::design::{evaluate, Goal, Objective, Query, Search, Sense};
use rayon::prelude::*;

fn default_study() -> usize {
    let query = Query::new(vec![
        Goal {
            objective: Objective::KinvMean,
            sense: Sense::Maximize,
        },
        Goal {
            objective: Objective::Prop4,
            sense: Sense::Maximize,
        },
    ]);
    let mut s = Search::new(query.clone()).expect("valid query");
    while !s.is_done() {
        let evals = s
            .pending()
            .par_iter()
            .map(|&p| evaluate(&query, p, false))
            .collect();
        s.submit(evals).expect("submit");
    }
    let front = s.front();
    let reported: Vec<_> = front
        .par_iter()
        .map(|e| evaluate(&query, [e.d3, e.d4, e.r2], true))
        .collect();
    reported.len()
}

fn bench(c: &mut Criterion) {
    c.bench_function("design: default study (kinv_mean, prop4), rayon", |b| {
        b.iter(default_study)
    });
}

criterion_group! {
    name = design;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(design);
