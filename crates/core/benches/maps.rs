//! The 200×200 iso-value map of mean K⁻¹ on both cores (SPEC §7: ≤ 2 s).
use criterion::{criterion_group, criterion_main, Criterion};
use ortho3r_core::maps::{Grid, MapIndex, Progressive};
use std::sync::atomic::AtomicBool;

fn bench(c: &mut Criterion) {
    let grid = Grid::new((0.05, 5.0), (0.05, 5.0), 200, 200).unwrap();
    c.bench_function("iso map 200x200 mean K^-1 (1e-3), rayon", |b| {
        b.iter(|| {
            let mut p = Progressive::new(grid, MapIndex::KinvMean, 1.0).unwrap();
            p.run_parallel(&AtomicBool::new(false), |_, _| {});
            p
        })
    });
}

criterion_group! {
    name = maps;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(maps);
