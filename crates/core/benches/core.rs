//! Criterion benchmarks of the hot operations, against SPEC §7 targets.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use ortho3r_core::classify::classify;
use ortho3r_core::ik::solve;
use ortho3r_core::indices::{kinv_stats, proportions};
use ortho3r_core::maps::{classification_map, Grid};
use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;

fn benches(c: &mut Criterion) {
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let wt7 = Manipulator::new(2.491, 4.781, 1.0).unwrap();
    c.bench_function("analytic class (one manipulator)", |b| {
        b.iter(|| classify(black_box(&man)))
    });
    c.bench_function("ik (one point, 4 solutions)", |b| {
        b.iter(|| solve(black_box(&man), black_box([2.0, 0.5, 0.3])))
    });
    c.bench_function("geometry: curves+cusps+nodes+regions WT3", |b| {
        b.iter(|| Analysis::new(black_box(&man)))
    });
    c.bench_function("geometry: curves+cusps+nodes+regions WT7", |b| {
        b.iter(|| Analysis::new(black_box(&wt7)))
    });
    let m317 = Manipulator::new(3.0, 1.7, 1.0).unwrap();
    c.bench_function("kinv mean+max to 1e-4 (3, 1.7, 1)", |b| {
        b.iter(|| kinv_stats(black_box(&m317)))
    });
    let a = Analysis::new(&m317);
    c.bench_function("proportions area+volume (sweep given)", |b| {
        b.iter(|| proportions(black_box(&a)))
    });
    let grid = Grid::new((0.0, 5.0), (0.0, 5.0), 800, 600).unwrap();
    c.bench_function("classification map 800x600", |b| {
        b.iter(|| classification_map(black_box(&grid), 1.0))
    });
}

criterion_group! {
    name = core;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = benches
}
criterion_main!(core);
