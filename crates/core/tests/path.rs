//! Path tracking (issue #12) against independent computations: the full IK
//! at every waypoint, forward kinematics, a dense nearest-neighbour
//! continuation, the aspects, and the meaning of cuspidality.
use ortho3r_core::classify::classify;
use ortho3r_core::kinematics::ik::{solution_count, solve};
use ortho3r_core::kinematics::{det_j, forward, Joints};
use ortho3r_core::math::angle::angle_dist;
use ortho3r_core::params::Manipulator;
use ortho3r_core::path::{joint_distance, plan, track, Event, NoPlan, Path, Tracking, DET_TOL};
use ortho3r_core::topology::Analysis;
use ortho3r_testkit::rng as new_rng;

fn len(man: &Manipulator) -> f64 {
    1.0 + man.d3() + man.d4() + man.r2()
}

/// Every waypoint's branch postures are exactly the full IK's regular
/// solutions there (counts and values), and reproduce the waypoint.
fn check_against_ik(man: &Manipulator, path: &Path, t: &Tracking) {
    let tol = DET_TOL * man.d4() * len(man).powi(2);
    for (i, p) in path.points().iter().enumerate() {
        let sol = solve(man, *p).unwrap();
        // the continua's representatives (det J = 0) are not postures to follow
        let reps: Vec<Joints> = sol
            .degenerate
            .iter()
            .flat_map(|d| d.representatives.iter().map(|&k| sol.solutions[k]))
            .collect();
        let regular: Vec<Joints> = sol
            .solutions
            .iter()
            .copied()
            .filter(|q| !reps.contains(q) && det_j(man, q[1], q[2]).abs() > tol)
            .collect();
        let here: Vec<Joints> = t
            .branches
            .iter()
            .flat_map(|b| b.samples.iter())
            .filter(|s| s.i == i)
            .map(|s| s.joints)
            .collect();
        assert_eq!(
            here.len(),
            regular.len(),
            "waypoint {i} {p:?}: {here:?} vs {regular:?}"
        );
        for q in &regular {
            let k = here
                .iter()
                .filter(|h| joint_distance(**h, *q) < 1e-9)
                .count();
            assert_eq!(k, 1, "waypoint {i}: IK solution {q:?} tracked {k} times");
        }
        for h in &here {
            let f = forward(man, *h);
            let e = ((f[0] - p[0]).powi(2) + (f[1] - p[1]).powi(2) + (f[2] - p[2]).powi(2)).sqrt();
            assert!(e < 1e-8 * len(man), "waypoint {i}: FK residual {e}");
        }
    }
}

/// A branch keeps its aspect and its sign of det J, its samples are at
/// consecutive waypoints, and it ends (or is born) only on a singular curve:
/// |det J| there is small, so no branch is lost and found again.
fn check_branches(man: &Manipulator, t: &Tracking) {
    let small = 1e-3 * man.d4() * len(man).powi(2);
    for b in &t.branches {
        if b.singular_at.is_some() {
            let d = det_j(man, b.end[1], b.end[2]).abs();
            assert!(d < small, "branch {} ends with |det J| = {d}", b.branch);
        }
        if b.samples[0].event == Event::Appear {
            assert!(
                b.born_at.is_some(),
                "branch {} appears from nowhere",
                b.branch
            );
            let q = b.trace[0];
            let d = det_j(man, q[1], q[2]).abs();
            assert!(d < small, "branch {} is born with |det J| = {d}", b.branch);
        }
        assert_eq!(b.samples.len(), b.end_i - b.start_i + 1);
        for w in b.samples.windows(2) {
            assert_eq!(w[1].i, w[0].i + 1);
            assert_eq!(
                w[0].aspect, w[1].aspect,
                "branch {} changes aspect",
                b.branch
            );
            assert_eq!(w[0].det_j.signum(), w[1].det_j.signum());
        }
        let last = b.samples.last().unwrap();
        if b.samples.len() > 1 {
            assert_eq!(last.event == Event::Singular, b.singular_at.is_some());
        }
        assert_eq!(b.samples[0].event == Event::Appear, b.start_i > 0);
        assert_eq!(
            b.completes,
            b.end_i == t.waypoints - 1 && b.singular_at.is_none()
        );
    }
}

/// Independent continuation: many small steps, nearest neighbour in joint
/// space. Where the nearest neighbour is clear (second nearest ≥ 4× farther
/// at every sub-step), it must land on the tracked posture of the next
/// waypoint. Returns (segments checked, segments skipped as ambiguous).
fn dense_check(man: &Manipulator, path: &Path, t: &Tracking) -> (usize, usize) {
    let pts = path.points();
    let (mut checked, mut skipped) = (0, 0);
    for b in &t.branches {
        for w in b.samples.windows(2) {
            let (a, c) = (pts[w[0].i], pts[w[1].i]);
            let mut q = w[0].joints;
            let mut clear = true;
            let steps = 400;
            for k in 1..=steps {
                let s = k as f64 / steps as f64;
                let p = [
                    a[0] + s * (c[0] - a[0]),
                    a[1] + s * (c[1] - a[1]),
                    a[2] + s * (c[2] - a[2]),
                ];
                let sol = solve(man, p).unwrap().solutions;
                let mut d: Vec<(f64, Joints)> =
                    sol.iter().map(|x| (joint_distance(q, *x), *x)).collect();
                d.sort_by(|x, y| x.0.total_cmp(&y.0));
                if d.is_empty() || (d.len() > 1 && d[1].0 < 4.0 * d[0].0) {
                    clear = false;
                    break;
                }
                q = d[0].1;
            }
            if clear {
                checked += 1;
                assert!(
                    joint_distance(q, w[1].joints) < 1e-9,
                    "branch {} between waypoints {} and {}: tracked {:?}, dense {:?}",
                    b.branch,
                    w[0].i,
                    w[1].i,
                    w[1].joints,
                    q
                );
            } else {
                skipped += 1;
            }
        }
    }
    (checked, skipped)
}

fn random_circle(rng: &mut ortho3r_testkit::TestRng, man: &Manipulator, samples: usize) -> Path {
    let rmax = man.rho_max();
    loop {
        let rho = rng.uniform(0.1, rmax);
        let z = rng.uniform(-rmax, rmax);
        let r = rng.uniform(0.02, 0.5) * rmax;
        if let Ok(p) = Path::circle(rho, z, r.min(rho * 0.99), samples) {
            return p;
        }
    }
}

#[test]
fn every_waypoint_matches_the_full_ik_and_a_dense_continuation() {
    let mut rng = new_rng(12);
    let (mut checked, mut skipped, mut events) = (0, 0, 0);
    let mut mans = vec![
        Manipulator::new(2.0, 1.5, 1.0).unwrap(),
        Manipulator::new(0.5, 2.0, 0.5).unwrap(),
        Manipulator::new(2.491, 4.781, 1.0).unwrap(),
        Manipulator::new(1.5, 0.8, 0.0).unwrap(),
    ];
    for _ in 0..4 {
        mans.push(
            Manipulator::new(
                rng.uniform(0.2, 4.0),
                rng.uniform(0.2, 4.0),
                rng.uniform(0.0, 3.0),
            )
            .unwrap(),
        );
    }
    for man in &mans {
        let a = Analysis::new(man);
        for k in 0..4 {
            let path = if k % 2 == 0 {
                random_circle(&mut rng, man, 60)
            } else {
                let r = man.rho_max();
                Path::line(
                    rng.uniform(0.05, r),
                    rng.uniform(-r, r),
                    rng.uniform(0.05, r),
                    rng.uniform(-r, r),
                    60,
                )
                .unwrap()
            };
            let t = track(man, &a.aspect_map, &path);
            check_against_ik(man, &path, &t);
            check_branches(man, &t);
            events += t
                .branches
                .iter()
                .filter(|b| b.singular_at.is_some())
                .count();
            let (c, s) = dense_check(man, &path, &t);
            checked += c;
            skipped += s;
        }
    }
    // the paths do cross singular curves, and most segments are checkable
    assert!(events > 10, "only {events} singular events");
    assert!(
        checked > 5 * skipped,
        "checked {checked}, skipped {skipped}"
    );
    eprintln!("dense continuation: {checked} segments checked, {skipped} ambiguous, {events} singular events");
}

fn cusp_loop(man: &Manipulator) -> (Analysis, Path) {
    let a = Analysis::new(man);
    let c = a
        .cusps
        .iter()
        .find(|c| c.point[1] < 0.0 && c.point[0] < 2.0)
        .expect("a cusp")
        .point;
    // centred near the cusp, on the 4-solution side
    (
        a,
        Path::circle(c[0] + 0.04, c[1] + 0.015, 0.1, 200).unwrap(),
    )
}

#[test]
fn a_loop_around_a_cusp_returns_in_another_posture() {
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let (a, path) = cusp_loop(&man);
    let t = track(&man, &a.aspect_map, &path);
    check_against_ik(&man, &path, &t);
    assert!(t.closed);
    assert!(t.changes_posture(), "{:?}\n{}", t.permutation, t.verdict());
    let start = t.start_postures();
    let b = t
        .branches
        .iter()
        .find(|b| b.start_i == 0 && matches!(t.permutation[b.branch], Some(j) if j != b.branch))
        .unwrap();
    let j = t.permutation[b.branch].unwrap();
    // same point, another posture, the same aspect, never singular
    assert!(b.completes);
    assert!(joint_distance(b.end, start[b.branch]) > 0.1);
    assert!(joint_distance(b.end, start[j]) < 1e-9);
    assert_eq!(a.aspect_map.label(b.end[1], b.end[2]), b.samples[0].aspect);
    let sign = det_j(&man, b.start[1], b.start[2]).signum();
    for q in &b.trace {
        assert_eq!(det_j(&man, q[1], q[2]).signum(), sign);
    }
    // the dense trace follows the path: each of its postures is near the circle
    let c = [path.points()[0][0] - 0.1, path.points()[0][2]];
    for q in &b.trace {
        let f = forward(&man, *q);
        let r = (f[0].hypot(f[1]) - c[0]).hypot(f[2] - c[1]);
        assert!((r - 0.1).abs() < 2e-3, "trace off the circle: {r}");
    }
    assert!(t.verdict().contains("changes posture"), "{}", t.verdict());
}

/// A circle is inside one region when the solution count is constant on a
/// dense sampling of the disc it bounds (so it crosses no singular curve
/// and encloses no cusp).
fn disc_in_one_region_dense(man: &Manipulator, c: [f64; 2], r: f64) -> bool {
    let n0 = solution_count(man, c[0], c[1]);
    for i in 0..24 {
        for k in 0..=64 {
            let rr = r * (i as f64 + 1.0) / 24.0;
            let a = std::f64::consts::TAU * k as f64 / 64.0;
            if solution_count(man, c[0] + rr * a.cos(), c[1] + rr * a.sin()) != n0 {
                return false;
            }
        }
    }
    n0 > 0
}

#[test]
fn a_loop_inside_one_region_gives_the_identity() {
    let mut rng = new_rng(7);
    let mut tried = 0;
    for man in [
        Manipulator::new(2.0, 1.5, 1.0).unwrap(),
        Manipulator::new(0.5, 2.0, 0.5).unwrap(),
        Manipulator::new(3.0, 1.7, 1.0).unwrap(),
    ] {
        let a = Analysis::new(&man);
        let mut found = 0;
        while found < 6 {
            let rmax = man.rho_max();
            let c = [rng.uniform(0.1, rmax), rng.uniform(-rmax, rmax)];
            let r = rng.uniform(0.02, 0.3) * rmax;
            if c[0] - r <= 0.0 || !disc_in_one_region_dense(&man, c, r) {
                continue;
            }
            found += 1;
            let path = Path::circle(c[0], c[1], r, 80).unwrap();
            let t = track(&man, &a.aspect_map, &path);
            check_against_ik(&man, &path, &t);
            assert!(t.branches.iter().all(|b| b.completes && b.start_i == 0));
            let id: Vec<Option<usize>> = (0..t.branches.len()).map(Some).collect();
            assert_eq!(t.permutation, id, "{man:?} circle {c:?} {r}");
            assert!(!t.changes_posture());
            tried += 1;
        }
    }
    assert_eq!(tried, 18);
}

#[test]
fn a_non_cuspidal_manipulator_never_changes_posture_on_a_loop() {
    let mut rng = new_rng(3);
    let mut loops_with_events = 0;
    for man in [
        Manipulator::new(0.5, 2.0, 0.5).unwrap(),
        Manipulator::new(0.3, 3.0, 3.0).unwrap(),
        Manipulator::new(1.0, 0.3, 0.5).unwrap(),
    ] {
        assert_eq!(classify(&man).wt.cusps_nodes().0, 0, "{man:?}");
        let a = Analysis::new(&man);
        for _ in 0..10 {
            let path = random_circle(&mut rng, &man, 120);
            let t = track(&man, &a.aspect_map, &path);
            check_against_ik(&man, &path, &t);
            check_branches(&man, &t);
            for b in &t.branches {
                if let Some(j) = t.permutation[b.branch] {
                    // returns as the start posture of its own aspect
                    let s = t.branches[j].start;
                    assert_eq!(a.aspect_map.label(s[1], s[2]), b.samples[0].aspect);
                    if b.start_i == 0 {
                        assert_eq!(j, b.branch, "{man:?}: {}", t.verdict());
                    }
                }
            }
            assert!(!t.changes_posture());
            if t.branches.iter().any(|b| b.singular_at.is_some()) {
                loops_with_events += 1;
            }
        }
    }
    assert!(loops_with_events > 3);
}

#[test]
fn appearing_branches_are_born_on_a_singular_curve() {
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let (a, path) = cusp_loop(&man);
    let t = track(&man, &a.aspect_map, &path);
    let tol = 1e-4;
    let mut born = 0;
    for b in t
        .branches
        .iter()
        .filter(|b| b.samples[0].event == Event::Appear)
    {
        let p = b.born_at.expect("born on the way");
        // the first posture of its trace is nearly singular, and the birth
        // point is where the solution count changes
        let q = b.trace[0];
        let f = forward(&man, q);
        assert!((f[0] - p[0]).hypot(f[2] - p[2]) < tol);
        let d = det_j(&man, q[1], q[2]).abs();
        assert!(d < 1e-3, "|det J| = {d} at birth");
        born += 1;
    }
    for b in t.branches.iter().filter(|b| b.singular_at.is_some()) {
        let d = det_j(&man, b.end[1], b.end[2]).abs();
        assert!(d < 1e-3, "branch {} ends with |det J| = {d}", b.branch);
    }
    assert!(born >= 2);
}

#[test]
fn the_planner_joins_postures_of_one_aspect_and_explains_otherwise() {
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let a = Analysis::new(&man);
    let (rho, z) = (1.45, -0.49);
    let sol = solve(&man, [rho, 0.0, z]).unwrap().solutions;
    assert_eq!(sol.len(), 4);
    let mut joined = 0;
    let mut refused = 0;
    for i in 0..4 {
        for j in 0..4 {
            if i == j {
                continue;
            }
            let (s, g) = (sol[i], sol[j]);
            let same = a.aspect_map.label(s[1], s[2]) == a.aspect_map.label(g[1], g[2]);
            match plan(&man, &a.aspect_map, s, g) {
                Ok(p) => {
                    assert!(same);
                    assert!(joint_distance(p[0], s) < 1e-9);
                    assert!(joint_distance(*p.last().unwrap(), g) < 1e-9);
                    let sign = det_j(&man, s[1], s[2]).signum();
                    for w in p.windows(2) {
                        for k in 0..=20 {
                            let t = k as f64 / 20.0;
                            let q2 = w[0][1] + t * (w[1][1] - w[0][1]);
                            let q3 = w[0][2] + t * (w[1][2] - w[0][2]);
                            assert_eq!(det_j(&man, q2, q3).signum(), sign);
                        }
                    }
                    joined += 1;
                }
                Err(NoPlan::DifferentAspects { .. }) => {
                    assert!(!same);
                    refused += 1;
                }
                Err(e) => panic!("{e}"),
            }
        }
    }
    // WT3 is cuspidal: two postures of this point share each aspect
    assert_eq!(joined, 4);
    assert_eq!(refused, 8);
    // a non-cuspidal manipulator: one posture per aspect, never joined
    let man = Manipulator::new(0.5, 2.0, 0.5).unwrap();
    let a = Analysis::new(&man);
    let sol = solve(&man, [1.5, 0.0, 0.3]).unwrap().solutions;
    for i in 0..sol.len() {
        for j in 0..sol.len() {
            if i != j {
                assert!(matches!(
                    plan(&man, &a.aspect_map, sol[i], sol[j]),
                    Err(NoPlan::DifferentAspects { .. })
                ));
            }
        }
    }
    let _ = angle_dist;
}

#[test]
fn bad_paths_are_typed_errors() {
    assert!(Path::polyline(vec![[1.0, 0.0, 0.0]]).is_err());
    assert!(Path::polyline(vec![[1.0, 0.0, 0.0], [f64::NAN, 0.0, 0.0]]).is_err());
    assert!(Path::polyline(vec![[1.0, 0.0, 0.0], [1e9, 0.0, 0.0]]).is_err());
    assert!(Path::circle(0.1, 0.0, 0.2, 100).is_err());
    assert!(Path::circle(1.0, 0.0, 0.0, 100).is_err());
    assert!(Path::circle(1.0, 0.0, 0.1, 3).is_err());
    assert!(Path::line(-1.0, 0.0, 1.0, 0.0, 10).is_err());
    assert!(Path::line(1.0, 0.0, 1.0, 0.0, 1).is_err());
    let p = Path::polyline(vec![[1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, 0.0, 0.0]]).unwrap();
    assert!(p.is_closed());
    assert!(!Path::line(1.0, 0.0, 2.0, 0.0, 5).unwrap().is_closed());
    assert!(Path::circle(1.0, 0.0, 0.5, 5).unwrap().is_closed());
    // an unreachable path: nothing starts, nothing panics
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let far = Path::line(50.0, 0.0, 60.0, 0.0, 10).unwrap();
    let t = ortho3r_core::path::track_path(&man, &far);
    assert!(t.branches.is_empty());
    assert!(t.verdict().contains("unreachable"), "{}", t.verdict());
    // through axis 1 and through the axis-2 point: branches end there, no panic
    let t = ortho3r_core::path::track_path(&man, &Path::line(0.0, -3.0, 0.0, 3.0, 50).unwrap());
    assert_eq!(t.waypoints, 50);
    let _ = (solution_count(&man, 0.5, 0.0), angle_dist(0.0, 1.0));
}

#[test]
fn the_presets_show_what_they_promise() {
    use ortho3r_core::path::{preset, Preset};
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let a = Analysis::new(&man);
    // around a cusp: encloses one, and the loop changes posture
    let p = preset(&a, Preset::AroundCusp).unwrap();
    assert!(p.closed);
    let c = p
        .vertices
        .iter()
        .fold([0.0, 0.0], |s, v| [s[0] + v[0] / 32.0, s[1] + v[1] / 32.0]);
    assert!(a
        .cusps
        .iter()
        .any(|k| (k.point[0] - c[0]).hypot(k.point[1] - c[1]) < 1e-9));
    let path = p.path(200).unwrap();
    assert!(path.is_closed());
    let t = track(&man, &a.aspect_map, &path);
    check_against_ik(&man, &path, &t);
    assert!(t.changes_posture(), "{}", t.verdict());
    // no cusp: inside one region (independent dense check), the identity
    let p = preset(&a, Preset::NoCusp).unwrap();
    let c = p
        .vertices
        .iter()
        .fold([0.0, 0.0], |s, v| [s[0] + v[0] / 32.0, s[1] + v[1] / 32.0]);
    let r = (p.vertices[0][0] - c[0]).hypot(p.vertices[0][1] - c[1]);
    assert!(disc_in_one_region_dense(&man, c, r));
    assert_eq!(
        solution_count(&man, c[0], c[1]),
        4,
        "WT3 has a 4-solution region"
    );
    let t = track(&man, &a.aspect_map, &p.path(200).unwrap());
    assert_eq!(t.permutation, vec![Some(0), Some(1), Some(2), Some(3)]);
    // WT3 has no node; WT7 has
    assert!(preset(&a, Preset::ThroughNode)
        .unwrap_err()
        .to_string()
        .contains("no node"));
    let wt7 = Manipulator::new(2.491, 4.781, 1.0).unwrap();
    let a7 = Analysis::new(&wt7);
    let n = a7.nodes[0].point;
    let p = preset(&a7, Preset::ThroughNode).unwrap();
    assert!(!p.closed);
    assert!(p.vertices.iter().all(|v| (v[0] - n[0]).abs() < 1e-12));
    let path = p.path(200).unwrap();
    let t = track(&wt7, &a7.aspect_map, &path);
    check_against_ik(&wt7, &path, &t);
    // at a node two pairs of postures merge: at least 4 branches end there
    let ends = t
        .branches
        .iter()
        .filter(|b| {
            b.singular_at
                .is_some_and(|s| (s[0] - n[0]).hypot(s[2] - n[1]) < 1e-3)
        })
        .count();
    assert!(
        ends >= 4,
        "{ends} branches end at the node: {}",
        t.verdict()
    );
    assert!(
        t.branches.iter().any(|b| b.start_i == 0),
        "the segment starts in the workspace"
    );
}

#[test]
fn the_nearest_non_cuspidal_manipulator_is_one() {
    use ortho3r_core::classify::nearest_non_cuspidal;
    use ortho3r_core::topology::geometry;
    for (d3, d4, r2) in [
        (2.0, 1.5, 1.0),
        (3.0, 1.7, 1.0),
        (2.491, 4.781, 1.0),
        (1.2, 0.9, 0.3),
    ] {
        let man = Manipulator::new(d3, d4, r2).unwrap();
        let m = nearest_non_cuspidal(&man).unwrap();
        assert_eq!(m.r2(), r2);
        // independent: the computed geometry has no cusp
        assert_eq!(geometry(&m).cusps, 0, "{m:?}");
        assert!((m.d3() - d3).hypot(m.d4() - d4) < 3.0);
    }
}

#[test]
fn regular_postures_pass_through_the_axis_2_point() {
    // (1.5, 2, 0.5): the end point on axis 2 (a node of the section on
    // z = 0) is a continuum (θ2 free) and two isolated, regular postures
    let man = Manipulator::new(1.5, 2.0, 0.5).unwrap();
    let a = Analysis::new(&man);
    let q = 2.0791526292055362;
    let sol = solve(&man, [q, 0.0, 0.0]).unwrap();
    assert!(!sol.degenerate.is_empty());
    let path = Path::line(q, -0.3, q, 0.3, 61).unwrap();
    let t = track(&man, &a.aspect_map, &path);
    check_against_ik(&man, &path, &t);
    check_branches(&man, &t);
    let regular_through: Vec<_> = t
        .branches
        .iter()
        .filter(|b| b.start_i == 0 && b.completes)
        .collect();
    assert!(regular_through.len() >= 2, "{}", t.verdict());
    // the waypoint on the point itself has rows (its isolated postures)
    assert!(t
        .branches
        .iter()
        .any(|b| b.samples.iter().any(|s| s.i == 30)));
}

#[test]
fn a_branch_born_and_ended_in_one_segment_keeps_its_appear_event() {
    let man = Manipulator::new(0.5, 2.0, 0.2).unwrap();
    let a = Analysis::new(&man);
    let path = Path::line(
        2.126032986998411,
        1.3708300673791047,
        2.685051702017867,
        -1.6356860767991832,
        4,
    )
    .unwrap();
    let t = track(&man, &a.aspect_map, &path);
    check_branches(&man, &t);
    let born = t.branches.iter().filter(|b| b.start_i > 0).count();
    assert!(born >= 2);
    assert!(t
        .branches
        .iter()
        .filter(|b| b.start_i > 0)
        .all(|b| b.samples[0].event == Event::Appear));
    assert!(t.verdict().contains("appear"), "{}", t.verdict());
}

#[test]
fn the_comparison_manipulator_reaches_the_loop_and_keeps_every_posture() {
    use ortho3r_core::classify::nearest_non_cuspidal_with;
    use ortho3r_core::topology::geometry;
    let m = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let path = Path::circle(1.3555, -0.5047, 0.4, 200).unwrap();
    let reaches = |n: &Manipulator| {
        path.points()
            .iter()
            .all(|p| solution_count(n, p[0].hypot(p[1]), p[2]) > 0)
    };
    let n = nearest_non_cuspidal_with(&m, reaches).unwrap();
    assert_eq!(geometry(&n).cusps, 0);
    assert!(reaches(&n));
    let a = Analysis::new(&n);
    let t = track(&n, &a.aspect_map, &path);
    check_against_ik(&n, &path, &t);
    assert!(!t.changes_posture(), "{}", t.verdict());
    assert!(t
        .branches
        .iter()
        .filter(|b| b.start_i == 0)
        .all(|b| b.completes || b.singular_at.is_some()));
}

/// The presets of robots outside the family: the cusp loop changes posture
/// (tracked again, with the robot's own aspects), the node segment passes
/// through a node, the free loop keeps one count on a denser sampling.
#[test]
fn the_presets_of_a_general_robot_do_what_they_say() {
    use ortho3r_core::general::{self, singular::AspectGrid, TORUS_GRID};
    use ortho3r_core::path::{preset_robot, track_robot, Preset};
    use ortho3r_core::Robot;
    // (the third has 2 cusps and 2 nodes: the node segment is tried)
    for (a2, a3, r3, d3) in [
        (-90.0, 87.0, 0.0, 2.0),
        (-80.0, 95.0, 0.2, 2.0),
        (-90.0, 60.0, 0.0, 0.55),
    ] {
        let r = Robot::from_degrees(a2, a3, d3, 1.5, 1.0, r3).unwrap();
        let g = general::analyse(&r);
        assert!(g.cuspidal, "{r:?}");
        let grid = AspectGrid::new(&r, TORUS_GRID);
        let label = |t2: f64, t3: f64| grid.label(&r, t2, t3);
        let cusp = preset_robot(&r, &g, &label, Preset::AroundCusp).unwrap();
        let path = cusp.path(120).unwrap();
        // (for the third no loop of 2–8 % of ρmax round a cusp changes
        // posture: the preset falls back to a 3 % circle, as the family's does)
        if d3 == 2.0 {
            assert!(track_robot(&r, &path).changes_posture(), "{r:?}");
        }
        let free = preset_robot(&r, &g, &label, Preset::NoCusp).unwrap();
        let c = [
            free.vertices.iter().map(|v| v[0]).sum::<f64>() / free.vertices.len() as f64,
            free.vertices.iter().map(|v| v[1]).sum::<f64>() / free.vertices.len() as f64,
        ];
        let rad = (free.vertices[0][0] - c[0]).hypot(free.vertices[0][1] - c[1]);
        let n0 = general::ik::solution_count(&r, c[0], c[1]);
        assert!(n0 > 0);
        for i in 1..=30 {
            for k in 0..120 {
                let a = 2.0 * std::f64::consts::PI * k as f64 / 120.0;
                let rr = rad * i as f64 / 30.0;
                let n = general::ik::solution_count(&r, c[0] + rr * a.cos(), c[1] + rr * a.sin());
                assert_eq!(n, n0, "{r:?}: the free loop crosses a singular curve");
            }
        }
        match preset_robot(&r, &g, &label, Preset::ThroughNode) {
            Ok(seg) => {
                let [p, q] = [seg.vertices[0], seg.vertices[1]];
                let m = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
                assert!(
                    g.node_points
                        .iter()
                        .any(|n| (n[0] - m[0]).hypot(n[1] - m[1]) < 1e-9),
                    "{r:?}: the segment is centred on a node"
                );
            }
            Err(e) => assert!(g.nodes == 0, "{r:?}: {e}"),
        }
    }
}

/// A robot outside the family changes posture without a singularity: the
/// path's ends are two distinct postures of one point, and det J keeps its
/// sign at 20 sub-samples of every step.
#[test]
fn a_general_robot_changes_posture_without_meeting_a_singularity() {
    use ortho3r_core::general::{self, singular::AspectGrid, TORUS_GRID};
    use ortho3r_core::posture::posture_change_robot;
    use ortho3r_core::Robot;
    for (a2, a3, r3) in [(-90.0, 87.0, 0.0), (-80.0, 95.0, 0.2)] {
        let r = Robot::from_degrees(a2, a3, 2.0, 1.5, 1.0, r3).unwrap();
        let g = general::analyse(&r);
        let grid = AspectGrid::new(&r, TORUS_GRID);
        let pc = posture_change_robot(&r, &g, &grid).expect("a cuspidal robot changes posture");
        let (a, b) = (pc.path[0], *pc.path.last().unwrap());
        for q in [a, b] {
            let p = general::forward(&r, q);
            assert!(
                (p[0].hypot(p[1]) - pc.target[0]).abs() < 1e-9
                    && (p[2] - pc.target[1]).abs() < 1e-9
            );
        }
        assert!(
            angle_dist(a[1], b[1]) + angle_dist(a[2], b[2]) > 1e-3,
            "two distinct postures: {a:?} {b:?}"
        );
        let sign = general::det_j(&r, a[1], a[2]).signum();
        for w in pc.path.windows(2) {
            for k in 0..=20 {
                let t = k as f64 / 20.0;
                let (t2, t3) = (
                    w[0][1] + t * (w[1][1] - w[0][1]),
                    w[0][2] + t * (w[1][2] - w[0][2]),
                );
                assert_eq!(
                    general::det_j(&r, t2, t3).signum(),
                    sign,
                    "{r:?} at ({t2}, {t3})"
                );
            }
        }
    }
    // a robot outside the family that is not cuspidal has none
    let r = Robot::from_degrees(-90.0, 85.0, 0.34375, 1.31875, 1.0, 0.0).unwrap();
    let g = general::analyse(&r);
    assert!(r.as_family().is_none() && !g.cuspidal, "{g:?}");
    let grid = AspectGrid::new(&r, TORUS_GRID);
    assert_eq!(
        posture_change_robot(&r, &g, &grid),
        Err(ortho3r_core::posture::NoPostureChange::NotCuspidal)
    );
}
