//! Cross-checks of the geometric engine against independent computations:
//! the analytic classification (docs/model.md §5 tables), brute-force IK sampling of
//! the section, and the algebraic cusp condition (triple root of F).

use ortho3r_core::classify::{classify, distance_to_surfaces, Topology};
use ortho3r_core::indices::proportions;
use ortho3r_core::kinematics::ik::{solution_count, trig_coefficients};
use ortho3r_core::topology::{geometry, Analysis};
use ortho3r_core::Manipulator;

#[test]
fn spec_reference_facts_from_the_geometry() {
    // (2, 1.5, 1): WT3 — 4 cusps, 0 nodes, no cavity, a 4-solution region, 2 aspects.
    let g = geometry(&Manipulator::new(2.0, 1.5, 1.0).unwrap());
    assert_eq!((g.cusps, g.nodes, g.aspects), (4, 0, 2));
    assert!(!g.cavity && g.four_solution_region && g.generic);
    for (d3, d4) in [(3.0, 1.7), (4.5, 2.9)] {
        let m = Manipulator::new(d3, d4, 1.0).unwrap();
        assert_eq!(classify(&m).wt, Topology::WT3);
        let g = geometry(&m);
        assert_eq!((g.cusps, g.nodes), (4, 0));
    }
}

/// Analytic (surfaces) against geometric (curves) on random manipulators
/// farther than 0.02 from every surface, for r2 from 0.25 to 4.
#[test]
fn analytic_class_agrees_with_geometry_away_from_surfaces() {
    let mut rng = ortho3r_testkit::rng(2024);
    let mut checked = 0;
    let mut bad = Vec::new();
    // r2 = 0 is evaluated as the limit r2 → 0⁺; small r2 make fast turns of
    // the branches that the parameter grid clusters on
    for r2 in [0.0, 0.001, 0.01, 0.1, 0.25, 0.5, 1.0, 2.0, 4.0] {
        let mut n = 0;
        while n < 250 {
            let d3 = 0.05 + 4.95 * rng.unit();
            let d4 = 0.05 + 4.95 * rng.unit();
            let m = Manipulator::new(d3, d4, r2).unwrap();
            if distance_to_surfaces(&m) < 0.02 {
                continue;
            }
            n += 1;
            let (c, nn) = classify(&m).wt.cusps_nodes();
            let g = geometry(&m);
            if (g.cusps as u32, g.nodes as u32) != (c, nn) {
                bad.push((d3, d4, r2, classify(&m).wt, g.cusps, g.nodes));
            }
        }
        checked += n;
    }
    assert!(
        bad.is_empty(),
        "{} of {checked} disagree: {bad:?}",
        bad.len()
    );
}

/// The table of topology properties derived by the engine, checked on
/// random members of every topology, at r2 = 1 (all nine must be met) and at
/// r2 = 0.25, 2, 4 (those present in the window): the properties do not
/// depend on r2.
#[test]
fn derived_topology_table_holds_for_several_r2() {
    for (r2, seed) in [(1.0, 77u64), (0.25, 78), (2.0, 79), (4.0, 80)] {
        let mut rng = ortho3r_testkit::rng(seed);
        let mut seen = [0usize; 9];
        let mut tries = 0;
        while seen.iter().any(|&s| s < 4) && tries < 20000 {
            tries += 1;
            let d3 = 0.03 + 4.97 * rng.unit();
            let d4 = 0.03 + 4.97 * rng.unit();
            let m = Manipulator::new(d3, d4, r2).unwrap();
            if distance_to_surfaces(&m) < 0.02 {
                continue;
            }
            let wt = classify(&m).wt;
            if seen[wt.index() - 1] >= 4 {
                continue;
            }
            seen[wt.index() - 1] += 1;
            let p = wt.properties();
            let g = geometry(&m);
            let got = (
                g.aspects,
                g.cavity,
                g.four_solution_region,
                (g.regions.cavities, g.regions.two, g.regions.four),
            );
            let want = (
                p.aspects,
                p.cavity,
                p.four_solution_region,
                (p.regions.cavities, p.regions.two, p.regions.four),
            );
            assert_eq!(got, want, "{wt:?} at ({d3}, {d4}, {r2})");
        }
        if r2 == 1.0 {
            assert!(
                seen.iter().all(|&s| s >= 4),
                "not all topologies sampled: {seen:?}"
            );
        }
    }
}

/// Counts from the sweep equal IK counts at brute-force sample points, and
/// areas agree with brute-force counting on a fine grid.
#[test]
fn regions_and_areas_match_brute_force_sampling() {
    for (d3, d4, r2) in [
        (2.0, 1.5, 1.0),
        (4.5, 2.9, 1.0),
        (2.132, 2.818, 1.0),
        (2.491, 4.781, 1.0),
        (0.451, 4.802, 1.0),
        (1.173, 0.363, 1.0),
        (0.507, 1.028, 1.0),
        (0.2, 2.4, 1.0),
        (0.071, 0.923, 1.0),
        (3.0, 4.0, 0.25),
        (1.0, 2.0, 4.0),
    ] {
        let m = Manipulator::new(d3, d4, r2).unwrap();
        let a = Analysis::new(&m);
        let rm = m.rho_max();
        let n = 300;
        let mut agree = 0;
        let mut total = 0;
        let mut c4 = 0usize;
        let mut c2 = 0usize;
        for j in 0..n {
            let z = (j as f64 + 0.5) / n as f64 * rm;
            let ivs = a.sweep.intervals_at(z);
            for i in 0..n {
                let rho = (i as f64 + 0.5) / n as f64 * rm;
                let brute = solution_count(&m, rho, z);
                let swept = ivs
                    .iter()
                    .find(|(l, r, _)| rho >= *l && rho < *r)
                    .map(|t| t.2)
                    .unwrap();
                total += 1;
                if brute == swept {
                    agree += 1;
                }
                if brute == 4 {
                    c4 += 1;
                } else if brute == 2 {
                    c2 += 1;
                }
            }
        }
        // disagreements only on the curves themselves (measure zero)
        assert!(
            total - agree <= total / 2000,
            "({d3}, {d4}, {r2}): {} of {total} differ",
            total - agree
        );
        let cell = (rm / n as f64).powi(2);
        let quarter = std::f64::consts::PI * rm * rm / 4.0;
        let p = proportions(&a);
        let b4 = c4 as f64 * cell / quarter;
        let b2 = c2 as f64 * cell / quarter;
        assert!(
            (p.prop4 - b4).abs() < 4e-3,
            "prop4 {} vs brute {b4}",
            p.prop4
        );
        assert!(
            (p.prop2 - b2).abs() < 4e-3,
            "prop2 {} vs brute {b2}",
            p.prop2
        );
        assert!(p.change < 1e-3, "quadrature not converged: {}", p.change);
    }
}

/// A cusp is a triple root of F(θ3) at its section point.
#[test]
fn cusps_are_triple_roots() {
    for (d3, d4, r2) in [(2.0, 1.5, 1.0), (2.491, 4.781, 1.0), (2.132, 2.818, 1.0)] {
        let m = Manipulator::new(d3, d4, r2).unwrap();
        let a = Analysis::new(&m);
        assert!(!a.cusps.is_empty());
        for c in &a.cusps {
            let k = trig_coefficients(&m, c.point[0], c.point[1]);
            let t = c.theta3;
            let scale = k.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            let f = k[0]
                + k[1] * t.cos()
                + k[2] * t.sin()
                + k[3] * (2.0 * t).cos()
                + k[4] * (2.0 * t).sin();
            let f1 = -k[1] * t.sin() + k[2] * t.cos() - 2.0 * k[3] * (2.0 * t).sin()
                + 2.0 * k[4] * (2.0 * t).cos();
            let f2 = -k[1] * t.cos()
                - k[2] * t.sin()
                - 4.0 * k[3] * (2.0 * t).cos()
                - 4.0 * k[4] * (2.0 * t).sin();
            assert!(f.abs() < 1e-9 * scale, "F = {f}");
            assert!(f1.abs() < 1e-7 * scale, "F' = {f1}");
            assert!(f2.abs() < 1e-5 * scale, "F'' = {f2}");
        }
    }
}

/// Documented answers at the boundaries: no panic, and a defined class.
#[test]
fn boundary_cases_have_documented_answers() {
    // d3 = 1: C3, C4 undefined; above C2 is domain 3.
    let m = Manipulator::new(1.0, 3.0, 1.0).unwrap();
    assert_eq!(classify(&m).domain, ortho3r_core::classify::Domain::D3);
    let _ = geometry(&m);
    // r2 = 0: evaluated as r2 -> 0+, reported non-generic.
    for (d3, d4) in [(0.5, 1.0), (2.0, 1.5), (1.0, 1.0), (3.0, 4.0)] {
        let m = Manipulator::new(d3, d4, 0.0).unwrap();
        let g = geometry(&m);
        assert!(!g.generic, "r2 = 0 is non-generic");
        let _ = classify(&m);
    }
    // d3 = d4 (on E2): the class goes to the cell above; the m = 0 set is
    // the single line θ3 = π.
    let m = Manipulator::new(1.5, 1.5, 1.0).unwrap();
    assert_eq!(
        ortho3r_core::kinematics::axis2_lines(&m),
        vec![std::f64::consts::PI]
    );
    let _ = geometry(&m);
    // exactly on a surface: no panic, class of the cell above.
    for s in ortho3r_core::classify::surfaces::Surface::ALL {
        if let Some(d4) = s.d4(2.0, 1.0) {
            let m = Manipulator::new(2.0, d4, 1.0).unwrap();
            let _ = geometry(&m);
            let _ = classify(&m);
        }
    }
}

/// Region triplets from the sweep against a brute-force flood fill of IK
/// counts on a fine (ρ, z) grid. Regions that only touch at a node are
/// distinct (their interiors do not meet), which a pixel grid cannot see: the
/// pixels within 1.5 % of ρmax of a node are left out of the fill.
#[test]
fn region_triplets_match_a_flood_fill_of_ik_counts() {
    for (d3, d4, r2) in [
        (2.0, 1.5, 1.0),     // WT3
        (2.491, 4.781, 1.0), // WT7
        (2.132, 2.818, 1.0), // WT6
        (2.234, 0.119, 1.0), // WT1, with a toroidal cavity
        (0.451, 4.802, 1.0), // WT9
    ] {
        let m = Manipulator::new(d3, d4, r2).unwrap();
        let g = geometry(&m);
        let rm = m.rho_max() * 1.02;
        let (nw, nh) = (300usize, 600usize);
        const BLOCKED: usize = usize::MAX - 1;
        let counts: Vec<usize> = (0..nw * nh)
            .map(|k| {
                let rho = (k % nw) as f64 / nw as f64 * rm + 0.5 * rm / nw as f64;
                let z = rm - (k / nw) as f64 / nh as f64 * 2.0 * rm - rm / nh as f64;
                let near_node = g
                    .node_points
                    .iter()
                    .any(|n| (n[0] - rho).hypot(n[1] - z) < 0.015 * rm);
                if near_node {
                    BLOCKED
                } else {
                    solution_count(&m, rho, z)
                }
            })
            .collect();
        let mut label = vec![usize::MAX; nw * nh];
        let (mut two, mut four, mut cav) = (0, 0, 0);
        for s in 0..nw * nh {
            if label[s] != usize::MAX {
                continue;
            }
            let c = counts[s];
            if c == BLOCKED {
                continue;
            }
            let (mut size, mut border, mut axis) = (0usize, false, false);
            let mut stack = vec![s];
            label[s] = s;
            while let Some(p) = stack.pop() {
                size += 1;
                let (i, j) = (p % nw, p / nw);
                axis |= i == 0;
                border |= i + 1 == nw || j == 0 || j + 1 == nh;
                let mut push = |q: usize| {
                    if label[q] == usize::MAX && counts[q] == c {
                        label[q] = s;
                        stack.push(q);
                    }
                };
                if i > 0 {
                    push(p - 1);
                }
                if i + 1 < nw {
                    push(p + 1);
                }
                if j > 0 {
                    push(p - nw);
                }
                if j + 1 < nh {
                    push(p + nw);
                }
            }
            if size < 4 {
                continue; // pixels on a curve
            }
            match c {
                2 => two += 1,
                4 => four += 1,
                0 if !border && !axis => cav += 1,
                _ => {}
            }
        }
        assert_eq!(
            (g.regions.cavities, g.regions.two, g.regions.four),
            (cav, two, four),
            "({d3}, {d4}, {r2})"
        );
    }
}

/// In the limit r2 → 0⁺ (r2 = 0 and r2 below the engine's floor) the region
/// triplets, cavities and 4-solution regions are those of the table (the
/// aspects at r2 = 0 are counted exactly, so they differ: S1 and S2 meet).
#[test]
fn region_triplets_hold_in_the_limit_r2_to_zero() {
    let mut rng = ortho3r_testkit::rng(81);
    for r2 in [0.0, 1e-6, 1e-3] {
        let mut n = 0;
        while n < 60 {
            let d3 = rng.uniform(0.05, 5.0);
            let d4 = rng.uniform(0.05, 5.0);
            let m = Manipulator::new(d3, d4, r2).unwrap();
            if ortho3r_core::classify::nearest_surface(&m).distance() < 0.02 {
                continue;
            }
            n += 1;
            let wt = classify(&m).wt;
            let p = wt.properties();
            let g = geometry(&m);
            assert_eq!(
                (g.cavity, g.four_solution_region, g.regions),
                (p.cavity, p.four_solution_region, p.regions),
                "{wt:?} at ({d3}, {d4}, {r2})"
            );
        }
    }
}

/// `Piece::t_at` inverts z along every z-monotone piece, also where the
/// curve races past the axis (r2 → 0, z' ~ 1/r2: a tiny Newton step there
/// once ended the iteration far from the root).
#[test]
fn piece_parameters_reproduce_their_heights() {
    let mut r = ortho3r_testkit::rng(30_001);
    let mut bad = Vec::new();
    let mut cases = vec![(1.073202909063584, 0.18837488264835056, 0.0)];
    for k in 0..200 {
        let r2 = match k % 3 {
            0 => 0.0,
            1 => r.log_uniform(1e-4, 1e-2),
            _ => r.uniform(0.0, 4.0),
        };
        cases.push(if k % 4 == 0 {
            // d3 near 1 and a short d4: the outer curve grazes the axis
            (r.uniform(0.9, 1.2), r.uniform(0.05, 0.5), r2)
        } else {
            (r.uniform(0.05, 5.0), r.uniform(0.05, 5.0), r2)
        });
    }
    for (d3, d4, r2) in cases {
        let m = Manipulator::new(d3, d4, r2).unwrap();
        let a = Analysis::new(&m);
        let engine = ortho3r_core::singular::engine_manipulator(&m);
        for p in &a.sweep.pieces {
            for j in 1..400 {
                let z = p.z0 + (p.z1 - p.z0) * j as f64 / 400.0;
                let t = p.t_at(&engine, z);
                let back = ortho3r_core::singular::image(&engine, p.branch, t)[1];
                let inside = t >= p.t0.min(p.t1) && t <= p.t0.max(p.t1);
                if (back - z).abs() > 1e-9 * m.rho_max() || !inside {
                    bad.push(format!(
                        "{m:?} {:?}: z {z} -> t {t}, z(t) = {back}",
                        p.branch
                    ));
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} misses: {:#?}",
        bad.len(),
        &bad[..bad.len().min(5)]
    );
}

/// The raster's rows (`Sweep::rows`: warm-started, to a drawing's
/// accuracy) are the sweep's exact intervals (`Sweep::intervals_at`, each
/// height solved alone to rounding): the same intervals and counts, the
/// ends within 4e-5·ρmax (the bound at a grazed horizontal tangent; a pixel
/// is ~3e-3·ρmax), also on the critical heights themselves and on rows in
/// no particular order.
#[test]
fn raster_rows_are_the_sweeps_intervals() {
    for (d3, d4, r2) in [
        (2.0, 1.5, 1.0),
        (0.55, 1.5, 1.0),
        (1.0, 2.0, 0.5),
        (0.304, 0.397, 1.383),
        (0.071, 0.923, 1.0),
        (3.0, 4.0, 0.25),
        (1.0, 2.0, 4.0),
        (2.5, 0.3, 0.05),
    ] {
        let m = Manipulator::new(d3, d4, r2).unwrap();
        let a = Analysis::new(&m);
        let rm = m.rho_max();
        let mut zs: Vec<f64> = (0..700)
            .map(|j| 1.08 * rm - (j as f64 + 0.5) * 2.16 * rm / 700.0)
            .collect();
        let critical: Vec<f64> = a.sweep.slabs.iter().flat_map(|s| [s.lo, s.hi]).collect();
        zs.extend(&critical);
        zs.extend((0..50).map(|k| rm * (((k * 37) % 50) as f64 / 25.0 - 1.0)));
        let rows = a.sweep.rows(&zs);
        assert_eq!(rows.len(), zs.len());
        for (z, row) in zs.iter().zip(&rows) {
            let exact = a.sweep.intervals_at(*z);
            assert_eq!(row.len(), exact.len(), "({d3}, {d4}, {r2}) z = {z}");
            for (f, e) in row.iter().zip(&exact) {
                assert_eq!(f.2, e.2, "({d3}, {d4}, {r2}) z = {z}: counts");
                for (u, v) in [(f.0, e.0), (f.1, e.1)] {
                    assert!(
                        u == v || (u - v).abs() <= 4e-5 * rm,
                        "({d3}, {d4}, {r2}) z = {z}: ρ {u} against {v}"
                    );
                }
            }
        }
    }
}
