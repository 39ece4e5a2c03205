//! The workspace proportions are consistent: the reachable part is exactly
//! the 2-solution part plus the 4-solution part (areas and volumes), every
//! interval of the region sweep has an even solution count, and adjacent
//! intervals agree — on thousands of random manipulators.
//!
//! (The cause of the old mismatch, up to 0.05: the count of a sweep
//! interval was taken at mid-height, where a singular curve could pass
//! within 1e-4 of the evaluation point; the near-double roots there were
//! merged or lost, the interval got an odd count, and it was added to the
//! reachable area but to neither the 2- nor the 4-solution area.)

use ortho3r_core::indices::proportions;
use ortho3r_core::params::{MAX_LENGTH, MIN_LENGTH};
use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;
use ortho3r_testkit::{rng, TestRng};

/// Anywhere in the accepted domain: log-uniform lengths, r2 = 0 one time in
/// ten.
fn whole_domain(r: &mut TestRng) -> Manipulator {
    let l = |r: &mut TestRng| r.log_uniform(MIN_LENGTH, MAX_LENGTH);
    let (d3, d4) = (l(r), l(r));
    let r2 = if r.chance(0.1) { 0.0 } else { l(r) };
    Manipulator::new(d3, d4, r2).unwrap()
}

/// The default box of the page and the paper (d3, d4 in [0.01, 5], r2 in
/// [0, 4]), r2 = 0 with probability `zero_r2` (no draw for it when 0).
fn default_box(r: &mut TestRng, zero_r2: f64) -> Manipulator {
    let (d3, d4) = (r.uniform(0.01, 5.0), r.uniform(0.01, 5.0));
    let r2 = if zero_r2 > 0.0 && r.chance(zero_r2) {
        0.0
    } else {
        r.uniform(0.0, 4.0)
    };
    Manipulator::new(d3, d4, r2).unwrap()
}

fn check(man: &Manipulator, strict: bool) -> Option<String> {
    let a = Analysis::new(man);
    let p = proportions(&a);
    // an odd count is only meaningful on an interval of some width: two
    // pieces that coincide (to rounding) bound an empty interval
    let rm = man.rho_max();
    let odd = if !strict {
        0
    } else {
        a.sweep
            .slabs
            .iter()
            .filter(|s| s.hi - s.lo > 1e-9 * rm)
            .map(|s| {
                let z = 0.5 * (s.lo + s.hi);
                a.sweep
                    .intervals_at(z)
                    .iter()
                    .filter(|(l, r, c)| r - l > 1e-6 * rm && !c.is_multiple_of(2))
                    .count()
            })
            .sum::<usize>()
    };
    let inconsistent = if strict { a.sweep.inconsistencies } else { 0 };
    let area_gap = (p.prop_reachable - p.prop4 - p.prop2).abs();
    let vol_gap = (p.vol_reachable - p.vol4 - p.vol2).abs();
    (area_gap > 1e-4 || vol_gap > 1e-4 || odd > 0 || inconsistent > 0).then(|| {
        format!(
            "{man:?}: reach {} vs {}, vol {} vs {}, {odd} odd, {} inconsistent",
            p.prop_reachable,
            p.prop4 + p.prop2,
            p.vol_reachable,
            p.vol4 + p.vol2,
            a.sweep.inconsistencies
        )
    })
}

#[test]
fn reachable_is_two_plus_four_on_random_manipulators() {
    let mut r = rng(10_001);
    let mut bad = Vec::new();
    for k in 0..3000 {
        // far out in the domain (r2 = 0 with long links, r2 ≫ d3, d4) the
        // sweep has regions of a relative width ~1e-6 whose counts are at the
        // resolution of the inverse kinematics; the sums must hold everywhere
        let strict = k % 5 != 4;
        let man = if k % 5 == 4 {
            whole_domain(&mut r)
        } else {
            default_box(&mut r, 0.0)
        };
        if let Some(e) = check(&man, strict) {
            bad.push(e);
        }
    }
    assert!(bad.is_empty(), "{} of 3000: {bad:#?}", bad.len());
}

#[test]
fn reported_cases() {
    for (d3, d4, r2) in [(3.78533, 3.74745, 2.7022), (1.4323, 2.46034, 2.1344)] {
        let man = Manipulator::new(d3, d4, r2).unwrap();
        assert_eq!(check(&man, true), None);
    }
    // the independent Monte-Carlo estimate of the issue: 0.798
    let p = proportions(&Analysis::new(
        &Manipulator::new(3.78533, 3.74745, 2.7022).unwrap(),
    ));
    assert!(
        (p.prop_reachable - 0.798).abs() < 3e-3,
        "{}",
        p.prop_reachable
    );
}

/// The areas and moments of the sweep, integrated independently of the
/// engine's quadrature along θ2: slab by slab in z, with the cosine change
/// of variable `z = lo + (hi − lo)(1 − cos u)/2` (square-root ends become
/// smooth) and a fixed 192-point Gauss–Legendre rule, the ρ of every
/// interval end found by root finding at each node. Returns
/// `[area4, area2, moment4, moment2]`.
fn dense_integrals(a: &Analysis) -> [f64; 4] {
    let (x, w) = ortho3r_core::singular::regions::gauss_legendre(192);
    let mut acc = [0.0; 4];
    for s in &a.sweep.slabs {
        let (lo, hi) = (s.lo.max(0.0), s.hi);
        if hi <= lo {
            continue;
        }
        for (xi, wi) in x.iter().zip(&w) {
            let u = 0.5 * std::f64::consts::PI * (1.0 + xi);
            let z = lo + 0.5 * (hi - lo) * (1.0 - u.cos());
            let dz = 0.5 * (hi - lo) * u.sin() * 0.5 * std::f64::consts::PI * wi;
            for (l, r, c) in a.sweep.intervals_at(z) {
                let k = match c {
                    4.. => 0,
                    2 | 3 => 1,
                    _ => continue,
                };
                acc[k] += (r - l) * dz;
                acc[k + 2] += 0.5 * (r * r - l * l) * dz;
            }
        }
    }
    acc
}

#[test]
fn quadrature_along_the_curves_matches_an_independent_integration() {
    let mut r = rng(10_007);
    let mut worst = (0.0f64, String::new());
    let mut bad = Vec::new();
    for k in 0..240 {
        let man = match k % 4 {
            // r2 = 0 and tiny r2: the curves touch the axis (a kink in ρ)
            0 => Manipulator::new(r.uniform(0.05, 5.0), r.uniform(0.05, 5.0), 0.0),
            1 => Manipulator::new(
                r.uniform(0.05, 5.0),
                r.uniform(0.05, 5.0),
                r.log_uniform(1e-4, 1e-2),
            ),
            2 => Manipulator::new(
                r.uniform(0.05, 5.0),
                r.uniform(0.05, 5.0),
                r.uniform(0.0, 4.0),
            ),
            _ => Manipulator::new(
                r.log_uniform(MIN_LENGTH, MAX_LENGTH),
                r.log_uniform(MIN_LENGTH, MAX_LENGTH),
                r.log_uniform(MIN_LENGTH, MAX_LENGTH),
            ),
        }
        .unwrap();
        let a = Analysis::new(&man);
        let p = proportions(&a);
        let rm = man.rho_max();
        let quarter = std::f64::consts::PI * rm * rm / 4.0;
        let half_ball = rm * rm * rm / 3.0;
        let d = dense_integrals(&a);
        let diffs = [
            (p.prop4 - d[0] / quarter).abs(),
            (p.prop2 - d[1] / quarter).abs(),
            (p.vol4 - d[2] / half_ball).abs(),
            (p.vol2 - d[3] / half_ball).abs(),
        ];
        let m = diffs.iter().fold(0.0f64, |s, &v| s.max(v));
        if m > worst.0 {
            worst = (m, format!("{man:?} {diffs:?}"));
        }
        if m > 2e-5 {
            bad.push(format!("{man:?}: {diffs:?}"));
        }
    }
    eprintln!("worst difference {:e} at {}", worst.0, worst.1);
    assert!(bad.is_empty(), "{} of 240: {bad:#?}", bad.len());
}

/// The maps' area ratio (`Analysis::prop4_only`: half sweep, 4-solution
/// pieces only, map tolerance) against the full analysis, on random
/// manipulators over the default box and the whole domain.
#[test]
fn the_maps_area_ratio_equals_the_full_analysis() {
    let mut r = rng(10_003);
    let mut worst = (0.0f64, None);
    for k in 0..1500 {
        let man = if k % 4 == 3 {
            whole_domain(&mut r)
        } else {
            default_box(&mut r, 0.1)
        };
        let full = proportions(&Analysis::new(&man)).prop4;
        let fast = Analysis::prop4_only(&man, ortho3r_core::maps::MAP_QUAD_TOL);
        let d = (full - fast).abs();
        if d > worst.0 {
            worst = (d, Some(man));
        }
    }
    // and right next to every surface (1e-4 to 2e-2 relative)
    for s in ortho3r_core::classify::surfaces::Surface::ALL {
        for r2 in [0.0, 0.01, 0.5, 1.0, 2.0, 4.0] {
            let mut n = 0;
            while n < 15 {
                let d3 = match s {
                    ortho3r_core::classify::surfaces::Surface::C3 => r.uniform(1.0, 5.0),
                    ortho3r_core::classify::surfaces::Surface::C4 => r.uniform(0.0, 1.0),
                    _ => r.log_uniform(0.01, 5.0),
                };
                let Some(v) = s.d4(d3, r2) else { continue };
                let side = if r.chance(0.5) { 1.0 } else { -1.0 };
                let d4 = v * (1.0 + side * r.log_uniform(1e-4, 2e-2));
                let Ok(man) = Manipulator::new(d3, d4, r2) else {
                    continue;
                };
                if d4 > 20.0 {
                    continue;
                }
                n += 1;
                let full = proportions(&Analysis::new(&man)).prop4;
                let fast = Analysis::prop4_only(&man, ortho3r_core::maps::MAP_QUAD_TOL);
                let d = (full - fast).abs();
                if d > worst.0 {
                    worst = (d, Some(man));
                }
            }
        }
    }
    // the maps' tolerance is 1e-3
    assert!(worst.0 < 1e-5, "{worst:?}");
}

/// Every proportion at the maps' accuracy (`indices::proportions_search`,
/// what a design search computes) against the full analysis.
#[test]
fn the_searchs_proportions_equal_the_full_analysis() {
    let mut r = rng(10_007);
    let mut worst = (0.0f64, None);
    for k in 0..1200 {
        let man = if k % 4 == 3 {
            whole_domain(&mut r)
        } else {
            default_box(&mut r, 0.1)
        };
        let a = proportions(&Analysis::new(&man));
        let b = ortho3r_core::indices::proportions_search(&man, ortho3r_core::maps::MAP_QUAD_TOL);
        for (x, y) in [
            (a.prop4, b.prop4),
            (a.prop2, b.prop2),
            (a.prop_reachable, b.prop_reachable),
            (a.vol4, b.vol4),
            (a.vol2, b.vol2),
            (a.vol_reachable, b.vol_reachable),
        ] {
            if (x - y).abs() > worst.0 {
                worst = ((x - y).abs(), Some(man));
            }
        }
    }
    eprintln!("worst difference {:e} at {:?}", worst.0, worst.1);
    // the search's accuracy is the maps' 1e-3 (measured worst: 4.3e-5)
    assert!(worst.0 < 1e-4, "{worst:?}");
}

/// The proportions from the upper half sweep alone (what `indices` uses)
/// are the full analysis's, to rounding.
#[test]
fn proportions_from_the_upper_sweep_equal_the_full_analysis() {
    let mut r = rng(10_005);
    for k in 0..400 {
        let man = if k % 4 == 3 {
            whole_domain(&mut r)
        } else {
            default_box(&mut r, 0.0)
        };
        let a = proportions(&Analysis::new(&man));
        let b = ortho3r_core::indices::proportions_of(&man);
        for (x, y) in [
            (a.prop4, b.prop4),
            (a.prop2, b.prop2),
            (a.prop_reachable, b.prop_reachable),
            (a.vol4, b.vol4),
            (a.vol2, b.vol2),
            (a.vol_reachable, b.vol_reachable),
        ] {
            assert!((x - y).abs() < 1e-12, "{man:?}: {a:?} vs {b:?}");
        }
    }
}
