//! The aspects within joint stops — the connected pieces of the (θ2, θ3)
//! box cut by det J = 0 — against a brute-force count: a breadth-first
//! flood fill of det J's sign on a 700 × 700 grid of the box (across a free
//! joint's ±180° seam only), independent of the core's union-find on its
//! 400 × 400 cells.
use ortho3r_core::general::kinematics::det_j;
use ortho3r_core::limits::posture::{BoxAspects, BOX_GRID};
use ortho3r_core::limits::Limits;
use ortho3r_core::Robot;
use std::collections::VecDeque;
use std::f64::consts::PI;

/// Pieces of the box of θ2 in `b2`, θ3 in `b3` (degrees; `None`: free).
fn flood_count(r: &Robot, b2: Option<(f64, f64)>, b3: Option<(f64, f64)>) -> usize {
    let n = 700;
    let axis = |b: Option<(f64, f64)>| match b {
        Some((a, c)) => (a.to_radians(), (c - a).to_radians(), false),
        None => (-PI, 2.0 * PI, true),
    };
    let (a2, a3) = (axis(b2), axis(b3));
    let at = |a: (f64, f64, bool), i: usize| a.0 + a.1 * (i as f64 + 0.5) / n as f64;
    let pos: Vec<bool> = (0..n * n)
        .map(|k| det_j(r, at(a2, k % n), at(a3, k / n)) > 0.0)
        .collect();
    let mut seen = vec![false; n * n];
    let mut pieces = 0;
    for k0 in 0..n * n {
        if seen[k0] {
            continue;
        }
        pieces += 1;
        seen[k0] = true;
        let mut q = VecDeque::from([k0]);
        while let Some(k) = q.pop_front() {
            let (i, j) = ((k % n) as i64, (k / n) as i64);
            for (di, dj) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
                let (x, y) = (i + di, j + dj);
                if (!a2.2 && !(0..n as i64).contains(&x)) || (!a3.2 && !(0..n as i64).contains(&y))
                {
                    continue;
                }
                let m = (y.rem_euclid(n as i64) as usize) * n + x.rem_euclid(n as i64) as usize;
                if !seen[m] && pos[m] == pos[k] {
                    seen[m] = true;
                    q.push_back(m);
                }
            }
        }
    }
    pieces
}

#[test]
fn the_aspects_within_the_stops_match_a_flood_fill_of_the_box() {
    let family = Robot::new(-90f64.to_radians(), 90f64.to_radians(), 2.0, 1.5, 1.0, 0.0).unwrap();
    let twisted = Robot::new(-80f64.to_radians(), 87f64.to_radians(), 1.2, 1.8, 0.5, 0.2).unwrap();
    let mut counts = Vec::new();
    for r in [family, twisted] {
        for (b2, b3) in [
            (None, None),
            (Some((-90.0, 90.0)), None),
            (None, Some((-90.0, 90.0))),
            (Some((-120.0, 120.0)), Some((-170.0, 170.0))),
            (Some((30.0, 200.0)), Some((-150.0, 60.0))),
        ] {
            let l = Limits::from_degrees([
                (-180.0, 180.0),
                b2.unwrap_or((-180.0, 180.0)),
                b3.unwrap_or((-180.0, 180.0)),
            ])
            .unwrap();
            let core = BoxAspects::new(&r, &l, BOX_GRID).count;
            let brute = flood_count(&r, b2, b3);
            assert_eq!(core, brute, "{b2:?} × {b3:?}");
            counts.push(core);
        }
        // without stops: the robot's own aspects
        assert_eq!(
            counts[counts.len() - 5],
            ortho3r_core::general::analyse(&r).aspects
        );
    }
    // the stops do cut aspects into pieces
    assert!(counts.iter().any(|&c| c > 2), "{counts:?}");
}

/// Where the end reaches axis 2 (the family with d3 < d4: the lines
/// θ3 = ±acos(−d3/d4) cross S1 and S2), stops on θ1 alone cut no aspect:
/// the box's count is the family's closed form's. A sign grid of det J
/// joins opposite quadrants at each crossing (4 for (1, 2, 0.5) instead of
/// 5) — what the box's aspects were before they took both factors' signs.
#[test]
fn stops_on_theta1_alone_keep_the_familys_aspects_where_the_end_reaches_axis_2() {
    let limits = Limits::parse("-10:10,,").unwrap();
    let mut crossings = 0;
    for (d3, d4, r2) in [
        (1.0, 2.0, 0.5),
        (0.5, 1.5, 1.0),
        (0.3, 0.4, 1.38),
        (1.5, 2.5, 0.3),
        (0.8, 3.0, 2.0),
    ] {
        let m = ortho3r_core::Manipulator::new(d3, d4, r2).unwrap();
        let want = ortho3r_core::topology::geometry(&m).aspects;
        let r = Robot::family(&m);
        assert_eq!(r.axis2_lines().len(), 2);
        let got = BoxAspects::new(&r, &limits, BOX_GRID).count;
        assert_eq!(got, want, "({d3}, {d4}, {r2})");
        crossings += usize::from(flood_count(&r, None, None) != want);
    }
    assert!(
        crossings > 0,
        "the sign flood differs somewhere: the test can fail"
    );
}
