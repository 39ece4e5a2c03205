//! The paper's published numbers (docs/model.md §6) and the converged references.

use ortho3r_core::indices::{kinv, kinv_stats, proportions, KINV_TOL, PROP_TOL};
use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;
use ortho3r_testkit::rng;
use std::f64::consts::PI;

/// Independent reference for the mean: the plain trapezoidal rule on an
/// `n × n` grid of [`kinv`] over the whole torus (no symmetry, no kink
/// correction). Its error is O(h²) from the kinks at the singular curves:
/// about 5e-7 at n = 1024 (checked against n = 2048).
fn plain_mean(m: &Manipulator, n: usize) -> f64 {
    let h = 2.0 * PI / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        for j in 0..n {
            sum += kinv(m, -PI + i as f64 * h, -PI + j as f64 * h);
        }
    }
    sum / (n * n) as f64
}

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
    let mut cases = vec![
        (3.0, 1.7, 1.0),
        (2.0, 1.5, 1.0),
        (0.5, 2.0, 0.3),
        (2.5, 4.7, 2.0),
        // r2 = 0: a whole row of the torus is singular (d3 > 1)
        (1.7113, 1.29, 0.0),
        (4.082, 1.127, 0.0),
        // small r2: that row is nearly singular (the correction does not
        // apply, the grid refines)
        (3.0, 1.0, 0.001),
        (3.0, 1.0, 0.02),
        // d3 ≈ d4: the m = 0 lines merge
        (2.0, 2.001, 0.3),
        (2.0, 1.999, 0.3),
    ];
    let mut r = rng(20_001);
    for _ in 0..6 {
        cases.push((
            r.uniform(0.05, 5.0),
            r.uniform(0.05, 5.0),
            r.uniform(0.0, 4.0),
        ));
    }
    for (d3, d4, r2) in cases {
        let m = Manipulator::new(d3, d4, r2).unwrap();
        let fine = plain_mean(&m, 1024);
        let k = kinv_stats(&m);
        assert!(
            (k.mean - fine).abs() < KINV_TOL,
            "({d3},{d4},{r2}): {} vs {fine}",
            k.mean
        );
        assert!(k.mean_change < KINV_TOL);
        // the refined maximum is not below any value of a fine raw grid, not
        // far above it (the grid step is 0.7°; near a conical peak K⁻¹
        // changes by up to ~0.2 per radian), and no point of a fine local
        // grid around it (step 1e-5 rad) is higher
        let n = 512;
        let mut raw = 0.0f64;
        for i in 0..n {
            for j in 0..n {
                let t2 = -PI + 2.0 * PI * i as f64 / n as f64;
                let t3 = -PI + 2.0 * PI * j as f64 / n as f64;
                raw = raw.max(kinv(&m, t2, t3));
            }
        }
        assert!(
            k.max >= raw - 1e-9,
            "({d3},{d4},{r2}): {} < grid {raw}",
            k.max
        );
        assert!(
            k.max - raw < 5e-3,
            "({d3},{d4},{r2}): {} vs grid {raw}",
            k.max
        );
        let [a, b] = k.max_at;
        for i in -20..=20 {
            for j in -20..=20 {
                let v = kinv(&m, a + 1e-5 * i as f64, b + 1e-5 * j as f64);
                assert!(
                    v <= k.max + 1e-9,
                    "({d3},{d4},{r2}): {v} near the max {}",
                    k.max
                );
            }
        }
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
    let mut r = rng(20_002);
    let mut worst = 0.0f64;
    for k in 0..150 {
        let r2 = if k % 10 == 0 {
            0.0
        } else {
            r.uniform(0.0, 4.0)
        };
        let m = Manipulator::new(r.uniform(0.05, 5.0), r.uniform(0.05, 5.0), r2).unwrap();
        let fine = plain_mean(&m, 512);
        let v = kinv_mean_tol(&m, 1e-3);
        worst = worst.max((v - fine).abs());
        assert!((v - fine).abs() < 1e-3, "{m:?}: {v} vs {fine}");
    }
    eprintln!("map mean K^-1: worst error {worst:.2e} over 150 random manipulators");
}
