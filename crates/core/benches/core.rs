//! Criterion benchmarks of the hot operations, against the targets of docs/speed.md.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use ortho3r_core::classify::classify;
use ortho3r_core::indices::{indices, kinv_stats, proportions};
use ortho3r_core::kinematics::ik::solve;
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
    {
        // issue #12: a 200-waypoint loop around a cusp, every branch
        use ortho3r_core::path::{track, Path};
        let an = Analysis::new(&man);
        let cusp = an.cusps[1].point;
        let path = Path::circle(cusp[0] + 0.04, cusp[1] + 0.015, 0.1, 200).unwrap();
        c.bench_function("path: 200-waypoint loop around a cusp, all branches", |b| {
            b.iter(|| track(black_box(&man), &an.aspect_map, black_box(&path)))
        });
        let line = Path::line(0.5, -2.0, 3.0, 2.0, 200).unwrap();
        c.bench_function(
            "path: 200-waypoint line across the section, all branches",
            |b| b.iter(|| track(black_box(&man), &an.aspect_map, black_box(&line))),
        );
    }
    c.bench_function("full evaluation (geometry + K^-1 + proportions) WT3", |b| {
        b.iter(|| indices(black_box(&man)))
    });
    c.bench_function("full evaluation (geometry + K^-1 + proportions) WT7", |b| {
        b.iter(|| indices(black_box(&wt7)))
    });
    // what `ortho3r indices` does per row, over a spread of the default box
    let mut rng = 0x2545_f491_4f6c_dd1du64;
    let mut unit = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    let spread: Vec<Manipulator> = (0..32)
        .map(|_| {
            Manipulator::new(0.05 + 4.95 * unit(), 0.05 + 4.95 * unit(), 4.0 * unit()).unwrap()
        })
        .collect();
    c.bench_function("full evaluation, 32 manipulators of the default box", |b| {
        b.iter(|| spread.iter().map(indices).count())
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
