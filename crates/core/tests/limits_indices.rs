//! The indices over a joint box against independent computations: the
//! family's θ2 → −θ2 symmetry of K⁻¹, the unlimited maximum, Monte Carlo
//! volumes from the IK of 3-D points (no azimuth arcs), and the reachable
//! area as the image of a dense joint grid inside the box.
use ortho3r_core::general::indices::{kinv_stats, rho_max};
use ortho3r_core::general::{forward, ik::solve_robot};
use ortho3r_core::limits::indices::{kinv_in_box, proportions_in_box};
use ortho3r_core::limits::Limits;
use ortho3r_core::path::isolated;
use ortho3r_core::Robot;
use std::f64::consts::PI;

fn robot(a2: f64, a3: f64, d3: f64, d4: f64, r2: f64, r3: f64) -> Robot {
    Robot::new(a2.to_radians(), a3.to_radians(), d3, d4, r2, r3).unwrap()
}

/// Whether `theta` (radians) is inside `[a, b]` degrees (any turn).
fn inside_deg(theta: f64, (a, b): (f64, f64)) -> bool {
    b - a >= 360.0 || a + (theta.to_degrees() - a).rem_euclid(360.0) <= b
}

#[test]
fn kinv_mean_over_half_the_torus_is_the_whole_mean_by_symmetry() {
    // the family's K⁻¹ is even in θ2: the mean over θ2 ∈ [0°, 180°] is the
    // torus mean
    for (d3, d4, r2) in [(2.0, 1.5, 1.0), (3.0, 1.7, 1.0), (0.7, 0.6, 0.3)] {
        let r = robot(-90.0, 90.0, d3, d4, r2, 0.0);
        let half = Limits::from_degrees([(-180.0, 180.0), (0.0, 180.0), (-180.0, 180.0)]).unwrap();
        let b = kinv_in_box(&r, &half);
        let all = kinv_stats(&r);
        assert!(
            (b.mean - all.mean).abs() < 2e-4,
            "{} vs {}",
            b.mean,
            all.mean
        );
        // the box holds a maximiser (K⁻¹ even in θ2): the same max
        assert!((b.max - all.max).abs() < 1e-6, "{} vs {}", b.max, all.max);
        assert!((0.0..=PI).contains(&b.max_at[0]));
    }
}

#[test]
fn kinv_max_in_a_box_is_at_most_the_torus_max_and_inside_the_box() {
    let r = robot(-85.0, 80.0, 1.2, 0.9, 0.4, 0.2);
    let all = kinv_stats(&r);
    for (lo, hi) in [(-30.0, 30.0), (100.0, 170.0), (-170.0, -60.0)] {
        let l = Limits::from_degrees([(-180.0, 180.0), (-180.0, 180.0), (lo, hi)]).unwrap();
        let b = kinv_in_box(&r, &l);
        assert!(b.max <= all.max + 1e-9);
        assert!(inside_deg(b.max_at[1], (lo, hi)));
        // the mean is a mean of values in [0, max]
        assert!(b.mean > 0.0 && b.mean <= b.max);
        // and agrees with a plain 300² midpoint rule
        let n = 300;
        let mut s = 0.0;
        for i in 0..n {
            for j in 0..n {
                let t2 = -PI + 2.0 * PI * (i as f64 + 0.5) / n as f64;
                let t3 = (lo + (hi - lo) * (j as f64 + 0.5) / n as f64).to_radians();
                s += ortho3r_core::general::indices::kinv(&r, t2, t3);
            }
        }
        let m = s / (n * n) as f64;
        assert!((b.mean - m).abs() < 5e-4, "{} vs {m}", b.mean);
    }
}

/// A deterministic uniform sampler.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn volumes_within_limits_match_monte_carlo_in_three_dimensions() {
    let cases = [
        (
            robot(-90.0, 90.0, 2.0, 1.5, 1.0, 0.0),
            [(-90.0, 90.0), (-180.0, 180.0), (-180.0, 180.0)],
        ),
        (
            robot(-90.0, 90.0, 2.0, 1.5, 1.0, 0.0),
            [(-120.0, 60.0), (-120.0, 120.0), (-150.0, 150.0)],
        ),
        (
            robot(-80.0, 95.0, 1.5, 1.0, 0.5, 0.2),
            [(0.0, 200.0), (-90.0, 90.0), (-180.0, 180.0)],
        ),
    ];
    for (r, boxed) in cases {
        let p = proportions_in_box(&r, &Limits::from_degrees(boxed).unwrap());
        let rm = rho_max(&r);
        let mut rng = Lcg(7);
        let (mut hits, mut n) = ([0usize; 5], 0usize);
        while n < 40_000 {
            let q = [
                2.0 * rng.next() - 1.0,
                2.0 * rng.next() - 1.0,
                2.0 * rng.next() - 1.0,
            ];
            if q[0] * q[0] + q[1] * q[1] + q[2] * q[2] > 1.0 {
                continue;
            }
            n += 1;
            let pt = q.map(|v| v * rm);
            let sols = isolated(&solve_robot(&r, pt).unwrap());
            let k = sols
                .iter()
                .filter(|s| (0..3).all(|j| inside_deg(s[j], boxed[j])))
                .count();
            hits[k.min(4)] += 1;
        }
        for (k, &h) in hits.iter().enumerate().skip(1) {
            let mc = h as f64 / n as f64;
            assert!(
                (p.volume[k] - mc).abs() < 0.012,
                "{boxed:?}: {k} solutions: {} vs Monte Carlo {mc}",
                p.volume[k]
            );
        }
    }
}

#[test]
fn the_reachable_area_is_the_image_of_the_joint_box() {
    let r = robot(-90.0, 90.0, 2.0, 1.5, 1.0, 0.0);
    let boxed = [(-60.0, 60.0), (-90.0, 90.0), (-150.0, 150.0)];
    let p = proportions_in_box(&r, &Limits::from_degrees(boxed).unwrap());
    let rm = rho_max(&r);
    // image cells of a dense joint grid: θ1 is the one that brings the
    // point into the half-plane y = 0, x >= 0; kept when inside its stops
    let nr = 200;
    let nz = 2 * nr;
    let mut hit = vec![false; nr * nz];
    let m = 1500;
    for i in 0..m {
        let t2 = (boxed[1].0 + (boxed[1].1 - boxed[1].0) * i as f64 / (m - 1) as f64).to_radians();
        for j in 0..m {
            let t3 =
                (boxed[2].0 + (boxed[2].1 - boxed[2].0) * j as f64 / (m - 1) as f64).to_radians();
            let e = forward(&r, [0.0, t2, t3]);
            let t1 = -e[1].atan2(e[0]);
            if !inside_deg(t1, boxed[0]) {
                continue;
            }
            let rho = e[0].hypot(e[1]);
            let (a, b) = (
                (rho / rm * nr as f64) as usize,
                ((e[2] + rm) / (2.0 * rm) * nz as f64) as usize,
            );
            if a < nr && b < nz {
                hit[b * nr + a] = true;
            }
        }
    }
    let cells = hit.iter().filter(|&&h| h).count();
    let area = cells as f64 * (rm / nr as f64) * (2.0 * rm / nz as f64) / (0.5 * PI * rm * rm);
    assert!(
        (p.area_reachable() - area).abs() < 0.02,
        "{} vs the joint grid's image {area}",
        p.area_reachable()
    );
}
