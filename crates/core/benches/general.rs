//! Criterion benchmarks of the general 3R analysis (docs/speed.md), next to
//! the family's in `core.rs`.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use ortho3r_core::general::{self, ik, indices};
use ortho3r_core::Robot;

fn benches(c: &mut Criterion) {
    // (2, 1.5, 1) with α3 = 87°: cuspidal, 4 cusps
    let r = Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.0).unwrap();
    let off = Robot::from_degrees(-80.0, 95.0, 2.0, 1.5, 1.0, 0.2).unwrap();
    c.bench_function("general: full analysis, alpha3 = 87", |b| {
        b.iter(|| general::analyse(black_box(&r)))
    });
    c.bench_function("general: full analysis, (-80, 95, r3 = 0.2)", |b| {
        b.iter(|| general::analyse(black_box(&off)))
    });
    c.bench_function(
        "general: class of a map cell (section_class), alpha3 = 87",
        |b| b.iter(|| general::section_class(black_box(&r))),
    );
    c.bench_function("general: ik (one point)", |b| {
        b.iter(|| ik::solve(black_box(&r), black_box([2.0, 0.5, 0.3])))
    });
    let q = ik::Quartic::new(&r);
    c.bench_function(
        "general: solution count of one point (quartic read once)",
        |b| b.iter(|| q.roots(black_box(2.0), black_box(0.5)).len()),
    );
    c.bench_function("general: K⁻¹ mean and max", |b| {
        b.iter(|| indices::kinv_stats(black_box(&r)))
    });
    c.bench_function("general: K⁻¹ mean and max, (-80, 95, r3 = 0.2)", |b| {
        b.iter(|| indices::kinv_stats(black_box(&off)))
    });
}

criterion_group! {
    name = general;
    config = Criterion::default().sample_size(10).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = benches
}
criterion_main!(general);
