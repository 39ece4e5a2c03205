//! The paper's published numbers (SPEC §4) and the converged references.

use ortho3r_core::indices::{kinv_mean_grid, kinv_stats, proportions, KINV_TOL, PROP_TOL};
use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;

#[test]
fn kinv_of_the_wt3_reference() {
    let m = Manipulator::new(3.0, 1.7, 1.0).unwrap();
    let k = kinv_stats(&m);
    // converged independent computation: 0.2289 and 0.8043
    assert!((k.mean - 0.2289).abs() < 1e-4, "mean {}", k.mean);
    assert!((k.max - 0.8043).abs() < 1e-4, "max {}", k.max);
    // the paper prints 0.23 and 0.81
    assert!((k.mean - 0.23).abs() < 0.015 && (k.max - 0.81).abs() < 0.015);
    assert!(k.mean_change < KINV_TOL);
}

#[test]
fn kinv_mean_converges_under_refinement() {
    for (d3, d4, r2) in [
        (3.0, 1.7, 1.0),
        (2.0, 1.5, 1.0),
        (0.5, 2.0, 0.3),
        (2.5, 4.7, 2.0),
    ] {
        let m = Manipulator::new(d3, d4, r2).unwrap();
        let fine = kinv_mean_grid(&m, 1024);
        let k = kinv_stats(&m);
        assert!(
            (k.mean - fine).abs() < KINV_TOL,
            "({d3},{d4},{r2}): {} vs {fine}",
            k.mean
        );
        // the refined maximum is not below any value of a fine raw grid, and
        // not far above it (the grid step is 0.7°)
        let n = 512;
        let mut raw = 0.0f64;
        for i in 0..n {
            for j in 0..n {
                let t2 = -std::f64::consts::PI + 2.0 * std::f64::consts::PI * i as f64 / n as f64;
                let t3 = -std::f64::consts::PI + 2.0 * std::f64::consts::PI * j as f64 / n as f64;
                raw = raw.max(ortho3r_core::indices::kinv(&m, t2, t3));
            }
        }
        assert!(
            k.max >= raw - 1e-9,
            "({d3},{d4},{r2}): {} < grid {raw}",
            k.max
        );
        assert!(
            k.max - raw < 1e-3,
            "({d3},{d4},{r2}): {} vs grid {raw}",
            k.max
        );
        let at = ortho3r_core::indices::kinv(&m, k.max_at[0], k.max_at[1]);
        assert!((at - k.max).abs() < 1e-12, "max_at reproduces the max");
    }
}

#[test]
fn proportions_of_the_wt3_reference() {
    let m = Manipulator::new(4.5, 2.9, 1.0).unwrap();
    let p = proportions(&Analysis::new(&m));
    // converged: 0.263 / 0.492 / 0.755; the paper prints 0.26 / 0.48 / 0.74
    assert!((p.prop4 - 0.263).abs() < PROP_TOL, "prop4 {}", p.prop4);
    assert!((p.prop2 - 0.492).abs() < PROP_TOL, "prop2 {}", p.prop2);
    assert!(
        (p.prop_reachable - 0.755).abs() < PROP_TOL,
        "reach {}",
        p.prop_reachable
    );
    assert!((p.prop4 - 0.26).abs() < 0.015 && (p.prop2 - 0.48).abs() < 0.015);
    assert!((p.prop_reachable - 0.74).abs() < 0.016);
    assert!(p.change < PROP_TOL);
    // the volume ratios weigh the outer parts more: they are larger here
    assert!(p.vol_reachable > p.prop_reachable);
}

/// The map's mean K⁻¹ (tolerance 1e-3) against 512×512 references on
/// random manipulators over the whole map window.
#[test]
fn map_tolerance_mean_is_within_its_tolerance() {
    use ortho3r_core::indices::kinv_mean_tol;
    let mut s = 5u64;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64) / ((1u64 << 53) as f64)
    };
    let mut worst = 0.0f64;
    for _ in 0..150 {
        let m = Manipulator::new(0.05 + 4.95 * rnd(), 0.05 + 4.95 * rnd(), 4.0 * rnd()).unwrap();
        let fine = kinv_mean_grid(&m, 512);
        let v = kinv_mean_tol(&m, 1e-3);
        worst = worst.max((v - fine).abs());
        assert!((v - fine).abs() < 1e-3, "{m:?}: {v} vs {fine}");
    }
    eprintln!("map mean K^-1: worst error {worst:.2e} over 150 random manipulators");
}
