//! 200×200 iso-value maps of every index on both cores (issue #10: ≤ 0.5 s).
use criterion::{criterion_group, criterion_main, Criterion};
use ortho3r_core::maps::{Grid, MapIndex, Progressive};
use std::sync::atomic::AtomicBool;

fn bench(c: &mut Criterion) {
    let grid = Grid::new((0.05, 5.0), (0.05, 5.0), 200, 200).unwrap();
    for index in MapIndex::ALL {
        c.bench_function(
            &format!("iso map 200x200 {} (adaptive), rayon", index.name()),
            |b| {
                b.iter(|| {
                    let mut p = Progressive::new(grid, index, 1.0).unwrap();
                    p.run_parallel(&AtomicBool::new(false), |_, _| {});
                    p
                })
            },
        );
    }
}

criterion_group! {
    name = maps;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(maps);
