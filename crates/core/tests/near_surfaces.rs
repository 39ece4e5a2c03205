//! The geometry right next to every classification surface: thousands of
//! manipulators at relative offsets from 1e-4 to 2e-2 on both sides of each
//! of the seven surfaces, for several r2, and manipulators with a very small
//! d3 — the geometric cusps and nodes must equal the analytic topology's.

use ortho3r_core::classify::surfaces::Surface;
use ortho3r_core::classify::{classify, nearest_surface, NEAR_SURFACE};
use ortho3r_core::params::{MAX_LENGTH, MIN_LENGTH};
use ortho3r_core::topology::geometry;
use ortho3r_core::Manipulator;
use ortho3r_testkit::rng;

/// (d3, d4, r2, WT, analytic (c, n), geometric (c, n)) of each disagreement.
type Bad = Vec<(f64, f64, f64, &'static str, (u32, u32), (usize, usize))>;

fn check(man: &Manipulator, bad: &mut Bad) {
    let wt = classify(man).wt;
    let want = wt.cusps_nodes();
    let g = geometry(man);
    if (g.cusps as u32, g.nodes as u32) != want {
        bad.push((
            man.d3(),
            man.d4(),
            man.r2(),
            wt.label(),
            want,
            (g.cusps, g.nodes),
        ));
    }
}

#[test]
fn topology_is_right_next_to_every_surface() {
    let mut r = rng(9_001);
    let mut bad: Bad = Vec::new();
    let mut checked = [0usize; 7];
    for (k, s) in Surface::ALL.into_iter().enumerate() {
        for r2 in [0.0, 1e-5, 0.01, 0.25, 0.5, 1.0, 2.0, 4.0, 10.0] {
            let mut n = 0;
            let mut tries = 0;
            while n < 40 && tries < 4000 {
                tries += 1;
                let d3 = match s {
                    Surface::C3 => r.uniform(1.0, 5.0),
                    Surface::C4 => r.uniform(0.0, 1.0),
                    _ => r.log_uniform(0.01, 5.0),
                };
                let Some(v) = s.d4(d3, r2) else { continue };
                let side = if r.chance(0.5) { 1.0 } else { -1.0 };
                let d4 = v * (1.0 + side * r.log_uniform(NEAR_SURFACE, 2e-2));
                let Ok(man) = Manipulator::new(d3, d4, r2) else {
                    continue;
                };
                if d4 > 20.0 || nearest_surface(&man).distance() < NEAR_SURFACE {
                    continue; // nearer still to another surface
                }
                n += 1;
                checked[k] += 1;
                check(&man, &mut bad);
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} of {} disagree: {bad:?}",
        bad.len(),
        checked.iter().sum::<usize>()
    );
    assert!(checked.iter().all(|&c| c >= 250), "{checked:?}");
}

#[test]
fn topology_is_right_for_very_small_d3() {
    let mut r = rng(9_002);
    let mut bad: Bad = Vec::new();
    let mut n = 0;
    while n < 600 {
        let d3 = r.log_uniform(1e-3, 0.05);
        let d4 = r.log_uniform(1e-3, 10.0);
        let r2 = if r.chance(0.1) {
            0.0
        } else {
            r.uniform(0.0, 4.0)
        };
        let man = Manipulator::new(d3, d4, r2).unwrap();
        if nearest_surface(&man).distance() < NEAR_SURFACE {
            continue;
        }
        n += 1;
        check(&man, &mut bad);
    }
    assert!(bad.is_empty(), "{} of {n} disagree: {bad:?}", bad.len());
}

/// Log-uniform lengths over the whole accepted range (relative distance to
/// every surface at least `NEAR_SURFACE`).
#[test]
fn topology_is_right_over_the_whole_domain() {
    let mut r = rng(9_003);
    let mut bad: Bad = Vec::new();
    let mut n = 0;
    while n < 1500 {
        let d3 = r.log_uniform(MIN_LENGTH, MAX_LENGTH);
        let d4 = r.log_uniform(MIN_LENGTH, MAX_LENGTH);
        let r2 = if r.chance(0.1) {
            0.0
        } else {
            r.log_uniform(MIN_LENGTH, MAX_LENGTH)
        };
        let man = Manipulator::new(d3, d4, r2).unwrap();
        if nearest_surface(&man).distance() < NEAR_SURFACE {
            continue;
        }
        n += 1;
        check(&man, &mut bad);
    }
    assert!(bad.is_empty(), "{} of {n} disagree: {bad:?}", bad.len());
}

/// The cases of the issue that found the bugs.
#[test]
fn reported_cases() {
    let g = geometry(&Manipulator::new(1.8849, 0.2183, 1.0).unwrap());
    assert_eq!((g.cusps, g.nodes), (4, 2));
    let g = geometry(&Manipulator::new(0.01056, 4.64137, 3.711).unwrap());
    assert_eq!((g.cusps, g.nodes), (0, 2));
}
