//! Design studies of two objectives on both cores, as `ortho3r design`
//! runs them (target: every two-objective study ≤ 3 s natively on 2
//! cores): the default study and the slowest ones found.
use criterion::{criterion_group, criterion_main, Criterion};
use ortho3r_core::design::syntax::QueryText;
use ortho3r_core::design::Search;

/// The studies timed: a name and the query in the CLI's syntax.
const STUDIES: [(&str, &str, &str, &str, &str); 5] = [
    // (name, maximize, minimize, task, r2 range)
    (
        "default (max kinv_mean, prop4)",
        "kinv_mean,prop4",
        "",
        "",
        "",
    ),
    (
        "max prop_reachable, min length",
        "prop_reachable",
        "length",
        "",
        "",
    ),
    (
        "max kinv_mean, min length, task disc, r2 0.5:2",
        "kinv_mean",
        "length",
        "2.5,-1,0.5",
        "0.5:2",
    ),
    ("max kinv_max, prop4", "kinv_max,prop4", "", "", ""),
    ("max margin, kinv_mean", "margin,kinv_mean", "", "", ""),
];

fn study(maximize: &str, minimize: &str, task: &str, r2: &str) -> usize {
    let q = QueryText {
        maximize: maximize.into(),
        minimize: minimize.into(),
        task: task.into(),
        r2: r2.into(),
        ..QueryText::default()
    }
    .query()
    .expect("valid query");
    let mut s = Search::new(q).expect("valid query");
    s.run_parallel(|_| {}).expect("a front").len()
}

fn bench(c: &mut Criterion) {
    for (name, max, min, task, r2) in STUDIES {
        c.bench_function(&format!("design: {name}"), |b| {
            b.iter(|| study(max, min, task, r2))
        });
    }
}

criterion_group! {
    name = design;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(design);
