//! The maximum of K⁻¹ dominates every sample of a dense grid of the torus
//! (an independent, one-sided check: a maximum can never be below a value
//! the function takes), for random manipulators and for those whose maximum
//! is a sharp conical peak on the symmetry line θ2 = 0 (found short by up
//! to 8e-3 before the line search).
use ortho3r_core::indices::{kinv, kinv_max_map, kinv_stats};
use ortho3r_core::Manipulator;
use ortho3r_testkit::rng;

fn dense_max(m: &Manipulator, n: usize) -> f64 {
    let h = 2.0 * std::f64::consts::PI / n as f64;
    let mut best = 0.0f64;
    // θ2 ∈ [0, π] (the symmetry θ2 → −θ2), θ3 over the circle
    for i in 0..=n / 2 {
        for j in 0..n {
            best = best.max(kinv(m, i as f64 * h, -std::f64::consts::PI + j as f64 * h));
        }
    }
    best
}

#[test]
fn the_maximum_dominates_a_dense_grid() {
    let mut r = rng(11);
    let mut mans = vec![
        (2.4224, 3.1028, 1.9848),
        (3.5422, 3.5896, 2.0856),
        (3.0062, 3.8579, 2.7532),
        (2.4452, 3.1858, 2.1081),
        (3.675, 4.4535, 3.3017),
        (4.0093, 4.1295, 2.5281),
        (3.0, 1.7, 1.0),
        (2.0, 1.5, 0.0),
    ];
    for _ in 0..30 {
        mans.push((
            r.uniform(0.05, 5.0),
            r.uniform(0.05, 5.0),
            r.uniform(0.0, 4.0),
        ));
    }
    for (d3, d4, r2) in mans {
        let m = Manipulator::new(d3, d4, r2).unwrap();
        let dense = dense_max(&m, 512);
        let stats = kinv_stats(&m).max;
        let map = kinv_max_map(&m);
        assert!(
            stats >= dense - 1e-9,
            "({d3}, {d4}, {r2}): max {stats} below a sample {dense}"
        );
        assert!(
            map >= dense - 1e-9,
            "({d3}, {d4}, {r2}): map max {map} below a sample {dense}"
        );
        assert!(
            map <= stats + 1e-9 && stats - map < 1e-4,
            "({d3}, {d4}, {r2}): {map} vs {stats}"
        );
    }
}
