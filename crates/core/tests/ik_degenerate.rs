//! Inverse kinematics at every edge: targets made by forward kinematics from
//! random joints — including singular configurations (θ3 = π at r2 = 0,
//! θ2 ∈ {0, π}, the m = 0 lines, the axis-1 configurations), large and small
//! manipulators — must return their originating posture; targets on and
//! near axis 1, and the one-parameter families at r2 = 0, get the documented
//! degenerate answers (module doc of `ik`).

use ortho3r_core::kinematics::ik::{solve, DegeneracyKind, IkSolutions, Joint, FK_TOL};
use ortho3r_core::kinematics::{det_j, forward, Joints};
use ortho3r_core::math::angle::angle_dist;
use ortho3r_core::params::MAX_LENGTH;
use ortho3r_core::Manipulator;
use ortho3r_testkit::{rng, TestRng};
use std::f64::consts::PI;

const TEST_MAX: f64 = MAX_LENGTH;

fn random_manipulator(r: &mut TestRng) -> Manipulator {
    let hi = TEST_MAX;
    let d3 = r.log_uniform(1e-3, hi);
    let d4 = r.log_uniform(1e-3, hi);
    let r2 = if r.chance(0.2) {
        0.0
    } else {
        r.log_uniform(1e-3, hi)
    };
    Manipulator::new(d3, d4, r2).unwrap()
}

fn len(man: &Manipulator) -> f64 {
    1.0 + man.d3() + man.d4() + man.r2()
}

/// Every listed solution reproduces the target.
fn check_residuals(man: &Manipulator, p: [f64; 3], sol: &IkSolutions) {
    for s in &sol.solutions {
        let f = forward(man, *s);
        let err = ((f[0] - p[0]).powi(2) + (f[1] - p[1]).powi(2) + (f[2] - p[2]).powi(2)).sqrt();
        assert!(
            err <= FK_TOL * len(man),
            "{man:?} {p:?}: residual {err} of {s:?}"
        );
        assert!(s.iter().all(|a| *a > -PI && *a <= PI));
    }
}

/// `q` and the listed `s` are one posture to the solver's tolerance: the
/// straight joint path between them stays within a few FK_TOL·L of the
/// target (next to axis 2 or a fold, a whole stretch of postures does).
fn equivalent(man: &Manipulator, p: [f64; 3], q: Joints, s: &Joints) -> bool {
    (0..=10).all(|k| {
        let t = k as f64 / 10.0;
        let x: Joints =
            std::array::from_fn(|i| q[i] + t * ortho3r_core::math::angle::wrap(s[i] - q[i]));
        let f = forward(man, x);
        ((f[0] - p[0]).powi(2) + (f[1] - p[1]).powi(2) + (f[2] - p[2]).powi(2)).sqrt()
            <= 4.0 * FK_TOL * len(man)
    })
}

/// `q` is among the solutions, or belongs to a listed continuum.
fn contains(sol: &IkSolutions, q: Joints, tol: f64) -> bool {
    let close = |s: &Joints, joints: &[usize]| joints.iter().all(|&i| angle_dist(s[i], q[i]) < tol);
    if sol.solutions.iter().any(|s| close(s, &[0, 1, 2])) {
        return true;
    }
    sol.degenerate.iter().any(|d| {
        let reps = d.representatives.iter().map(|&i| &sol.solutions[i]);
        match d.kind {
            // θ1 free: the pair (θ2, θ3) is listed
            DegeneracyKind::Axis1 => reps.into_iter().any(|s| close(s, &[1, 2])),
            // θ2 free: θ3 is listed
            DegeneracyKind::Axis2 => reps.into_iter().any(|s| close(s, &[2])),
            // θ3 free (θ2 = π)
            DegeneracyKind::Axis3OnAxis1 => angle_dist(q[1], PI) < tol,
            // (a general robot's; the family never lists it)
            DegeneracyKind::Theta3Free => false,
        }
    })
}

/// Distance in joint space from `q` to the zero set of det J (first order:
/// `|det J| / |∇ det J|`, the gradient by central differences).
fn distance_to_singular_set(man: &Manipulator, q: Joints) -> f64 {
    let g = |a: f64, b: f64| det_j(man, a, b);
    let h = 1e-7;
    let d2 = (g(q[1] + h, q[2]) - g(q[1] - h, q[2])) / (2.0 * h);
    let d3 = (g(q[1], q[2] + h) - g(q[1], q[2] - h)) / (2.0 * h);
    g(q[1], q[2]).abs() / d2.hypot(d3).max(1e-300)
}

/// Joints with the special values that break naive solvers.
fn special_joints(r: &mut TestRng, man: &Manipulator) -> Joints {
    let mut q = [r.angle(), r.angle(), r.angle()];
    match r.below(8) {
        0 => q[2] = PI,
        1 => q[2] = 0.0,
        2 => q[1] = *r.pick(&[0.0, PI]),
        3 => {
            q[1] = *r.pick(&[0.0, PI]);
            q[2] = *r.pick(&[0.0, PI]);
        }
        4 if man.d3() <= man.d4() => {
            // on an m = 0 line
            let b = (-man.d3() / man.d4()).acos();
            q[2] = *r.pick(&[b, -b]);
        }
        5 => {
            // on a singular branch S1 or S2
            let c2 = q[1].cos();
            q[2] = (man.r2() * c2).atan2(1.0 + man.d3() * c2) + *r.pick(&[0.0, PI]);
        }
        _ => {}
    }
    q
}

#[test]
fn forward_then_inverse_returns_the_posture_everywhere() {
    let mut r = rng(8_001);
    let mut counts = [0usize; 5];
    for _ in 0..20_000 {
        let man = random_manipulator(&mut r);
        let q = special_joints(&mut r, &man);
        let p = forward(&man, q);
        let sol = solve(&man, p).unwrap();
        check_residuals(&man, p, &sol);
        // a posture within δ of the singular set has a twin within 2δ; the
        // two are one double root below the rounding of F, so the listed
        // one may sit between them
        let tol = 1e-6 + 2.5 * distance_to_singular_set(&man, q);
        assert!(
            contains(&sol, q, tol) || sol.solutions.iter().any(|s| equivalent(&man, p, q, s)),
            "{man:?}: q = {q:?} (target {p:?}) not in {sol:?}"
        );
        counts[sol.count().min(4)] += 1;
    }
    // most targets are generic (2 or 4 solutions); the singular ones (a
    // double root, listed once) give 1 or 3
    assert!(counts[2] + counts[4] > 12_000, "{counts:?}");
}

#[test]
fn points_on_axis_one_list_every_pair_with_theta1_free() {
    let mut r = rng(8_002);
    let (mut reachable, mut unreachable) = (0, 0);
    for _ in 0..3_000 {
        let man = random_manipulator(&mut r);
        if man.r2() > man.d4() {
            // Y = r2 + d4·s3 never vanishes: the axis is out of reach
            let sol = solve(&man, [0.0, 0.0, r.uniform(-5.0, 5.0)]).unwrap();
            assert_eq!(sol.count(), 0);
            assert!(sol.degenerate.is_empty());
            unreachable += 1;
            continue;
        }
        // an axis configuration: s3 = −r2/d4, c2 = −1/m
        let a = (-man.r2() / man.d4()).asin();
        let t3 = *r.pick(&[a, PI - a]);
        let m = man.d3() + man.d4() * t3.cos();
        if m.abs() < 1.0 + 1e-6 {
            continue;
        }
        let c2 = -1.0 / m;
        let t2 = *r.pick(&[c2.acos(), -c2.acos()]);
        let q = [r.angle(), t2, t3];
        let p = forward(&man, q);
        let on_axis = [0.0, 0.0, p[2]];
        let sol = solve(&man, on_axis).unwrap();
        check_residuals(&man, on_axis, &sol);
        let d = sol
            .degenerate
            .iter()
            .find(|d| d.kind == DegeneracyKind::Axis1)
            .unwrap_or_else(|| panic!("{man:?} {on_axis:?}: {sol:?}"));
        assert_eq!(d.free, Joint::Theta1);
        assert!(contains(&sol, q, 1e-6), "{man:?}: {q:?} not in {sol:?}");
        for &i in &d.representatives {
            assert_eq!(sol.solutions[i][0], 0.0);
        }
        reachable += 1;
        // an axis point at another height is out of reach: no entry
        let off = [0.0, 0.0, p[2] + 0.1 * len(&man)];
        let s = solve(&man, off).unwrap();
        check_residuals(&man, off, &s);
        assert!(s.degenerate.is_empty() || s.count() > 0, "{s:?}");
    }
    assert!(
        reachable > 500 && unreachable > 500,
        "{reachable} {unreachable}"
    );
}

#[test]
fn points_near_axis_one_get_both_solutions() {
    let mut r = rng(8_003);
    let mut checked = 0;
    while checked < 2_000 {
        let man = random_manipulator(&mut r);
        if man.r2() > man.d4() {
            continue;
        }
        let a = (-man.r2() / man.d4()).asin();
        let t3 = *r.pick(&[a, PI - a]);
        let m = man.d3() + man.d4() * t3.cos();
        if m.abs() < 1.0 + 1e-3 {
            continue;
        }
        let c2 = -1.0 / m;
        let t2 = *r.pick(&[c2.acos(), -c2.acos()]);
        // move off the axis configuration by a tiny joint offset: the target
        // is then between 1e-10 and 1e-5 (relative) from the axis
        let eps = r.log_uniform(1e-9, 1e-5) * len(&man) / (1.0 + man.d4() + m.abs());
        let ang = r.angle();
        let q = [r.angle(), t2 + eps * ang.cos(), t3 + eps * ang.sin()];
        let p = forward(&man, q);
        let rho = p[0].hypot(p[1]);
        if rho <= 2.0 * FK_TOL * len(&man) {
            continue; // on the axis to the tolerance: the continuum (tested above)
        }
        let sol = solve(&man, p).unwrap();
        check_residuals(&man, p, &sol);
        if man.r2() == 0.0 {
            // the axis configurations lie on the singular lines θ3 ∈ {0, π},
            // where θ3 enters the target only through (d4·θ3)² next to ρ²:
            // the target's own rounding leaves θ3 undetermined to ~1e-5
            assert!(
                sol.solutions
                    .iter()
                    .any(|s| angle_dist(s[1], q[1]) < 1e-6 && angle_dist(s[2], q[2]) < 1e-4),
                "{man:?} rho {rho:e}: {q:?} not in {sol:?}"
            );
            checked += 1;
            continue;
        }
        // θ1 = atan2(y, x) − atan2(Y, X) is only known to ε·L/ρ so close to
        // the axis (the target's own rounding)
        // (and X = 1 + c2·m to ε·L/|c2|: c2 = ±sqrt(1 − (z/m)²)); near a
        // tangency of the z-level curve with the circle |(X, Y)| = ρ the
        // target fixes (θ2, θ3) only to ~1e-11, which turns (X, Y) by
        // ~1e-11·L/ρ at no cost in position
        let tol = 1e-6 + (1e-13 * (1.0 + 1.0 / q[1].cos().abs()) + 1e-11) * len(&man) / rho;
        assert!(
            sol.solutions.iter().any(|s| angle_dist(s[0], q[0]) < tol
                && angle_dist(s[1], q[1]) < 1e-6
                && angle_dist(s[2], q[2]) < 1e-6),
            "{man:?} rho {rho:e}: {q:?} not in {sol:?}"
        );
        // the twin solution: the same (θ2, θ3) to O(ρ), another θ1
        // the twin is O(ρ) away in (θ2, θ3): ρ/d4 through Y = r2 + d4·s3
        let w = 1e-3 + 10.0 * rho / man.d4().min(1.0);
        let near = sol
            .solutions
            .iter()
            .filter(|s| angle_dist(s[1], q[1]) < w && angle_dist(s[2], q[2]) < w)
            .count();
        assert!(
            near >= 2,
            "{man:?} rho {rho:e}: no twin of {q:?} in {sol:?}"
        );
        checked += 1;
    }
}

#[test]
fn one_parameter_families_at_r2_zero() {
    let mut r = rng(8_004);
    for _ in 0..500 {
        // d3 = d2: θ2 = π puts axis 3 on axis 1; ρ = d4, z = 0 is reached by
        // every θ3
        let d4 = r.log_uniform(1e-3, TEST_MAX);
        let man = Manipulator::new(1.0, d4, 0.0).unwrap();
        let q = [r.angle(), PI, r.angle()];
        let p = forward(&man, q);
        let sol = solve(&man, p).unwrap();
        check_residuals(&man, p, &sol);
        let d = sol
            .degenerate
            .iter()
            .find(|d| d.kind == DegeneracyKind::Axis3OnAxis1)
            .unwrap_or_else(|| panic!("{man:?} {p:?}: {sol:?}"));
        assert_eq!(d.free, Joint::Theta3);
        // ρ = d4 is also the image Q± of the m = 0 lines when d3 = 1 < d4
        // (ρ(Q)² = 1 + d4² − d3²): the θ2-free continua meet there too
        assert!(
            sol.degenerate.len() == 1 || (d4 > 1.0 && sol.degenerate.len() == 3),
            "{sol:?}"
        );
        // d3 = d4: the single m = 0 line θ3 = π, θ2 free, at ρ = 1, z = 0
        let d = r.log_uniform(1e-3, TEST_MAX);
        let man = Manipulator::new(d, d, 0.0).unwrap();
        let q = [r.angle(), r.angle(), PI];
        let p = forward(&man, q);
        let sol = solve(&man, p).unwrap();
        check_residuals(&man, p, &sol);
        let e = sol
            .degenerate
            .iter()
            .find(|e| e.kind == DegeneracyKind::Axis2)
            .unwrap_or_else(|| panic!("{man:?} {p:?}: {sol:?}"));
        assert_eq!(e.free, Joint::Theta2);
        assert!(contains(&sol, q, 1e-6));
    }
}

/// Postures just off an m = 0 line (the end point near axis 2, targets near
/// Q±): both postures on either side of the line, which differ in θ2, are
/// found (a review found them dropped or merged).
#[test]
fn postures_next_to_the_m0_lines_are_all_found() {
    let mut r = rng(8_005);
    let mut checked = 0;
    while checked < 3_000 {
        let man = random_manipulator(&mut r);
        if man.d3() >= man.d4() {
            continue;
        }
        let b = (-man.d3() / man.d4()).acos();
        let d = r.log_uniform(1e-9, 1e-3) * if r.chance(0.5) { 1.0 } else { -1.0 };
        let q = [r.angle(), r.angle(), *r.pick(&[b, -b]) + d];
        let p = forward(&man, q);
        let m = man.d3() + man.d4() * q[2].cos();
        let sol = solve(&man, p).unwrap();
        check_residuals(&man, p, &sol);
        // θ2 moves the end point by only |m|·Δθ2: it is known to
        // FK_TOL·L/|m| (the other joints to 1e-6)
        let tol = 1e-6 + 2.5 * distance_to_singular_set(&man, q);
        let t2 = tol + 2.0 * FK_TOL * len(&man) / m.abs().max(1e-300);
        let found = sol.solutions.iter().any(|s| {
            (angle_dist(s[0], q[0]) < tol
                && angle_dist(s[1], q[1]) < t2
                && angle_dist(s[2], q[2]) < tol)
                || equivalent(&man, p, q, s)
        }) || contains(&sol, q, tol);
        assert!(
            found,
            "{man:?} m {m:e}: {q:?} (target {p:?}) not in {sol:?}"
        );
        // postures within the tolerance of one another along the fuzzy
        // stretch next to axis 2 of a long arm may be listed twice
        assert!(
            sol.count() <= 6 + sol.degenerate.len(),
            "{man:?} {q:?}: {sol:?}"
        );
        checked += 1;
    }
}

/// The examples of the issue that found the bugs.
#[test]
fn reported_cases() {
    // on axis 1, reachable
    let man = Manipulator::new(0.5, 2.0, 1.0).unwrap();
    let sol = solve(&man, [0.0, 0.0, -1.9955076566049248]).unwrap();
    assert!(contains(&sol, [0.0, 2.035344, -PI / 6.0], 1e-5), "{sol:?}");
    // 1.8e-9 from the axis is on it to the tolerance (4.5e-9): θ1 free
    let sol = solve(&man, [1.8e-9, 0.0, -1.9955076566049248]).unwrap();
    assert_eq!(sol.degenerate[0].kind, DegeneracyKind::Axis1, "{sol:?}");
    // 1.8e-7 from it: the two solutions, half a turn apart in θ1
    let sol = solve(&man, [1.8e-7, 0.0, -1.9955076566049248]).unwrap();
    assert_eq!(sol.count(), 2, "{sol:?}");
    assert!(angle_dist(sol.solutions[0][0], sol.solutions[1][0]) > 3.0);
    // an unreachable axis point: nothing
    let sol = solve(&Manipulator::new(2.0, 1.5, 1.0).unwrap(), [0.0, 0.0, 1.0]).unwrap();
    assert_eq!((sol.count(), sol.degenerate.len()), (0, 0));
    // θ3 = π at r2 = 0
    let man = Manipulator::new(3.9971, 3.996, 0.0).unwrap();
    let sol = solve(&man, [-0.8871559555205202, -0.4638485966179838, -0.0]).unwrap();
    assert!(contains(&sol, [-2.6598, 0.0, PI], 1e-4), "{sol:?}");
    // close roots of a large manipulator: the reported one is now outside
    // the validated domain (refused); a large one inside it keeps all four
    assert!(Manipulator::new(23.0889710555602, 274.51977974846744, 262.71492896389645).is_err());
    let man = Manipulator::new(23.0889710555602, 91.5, 87.6).unwrap();
    let q = [0.3, 2.2, -1.1];
    let sol = solve(&man, forward(&man, q)).unwrap();
    assert!(
        contains(&sol, q, 1e-9) && sol.count().is_multiple_of(2),
        "{sol:?}"
    );
    // near Q+ of (0.5, 1.5, 1): all four (a review found 2)
    let man = Manipulator::new(0.5, 1.5, 1.0).unwrap();
    let sol = solve(&man, [1.0, 2.414213562373095, 1e-7]).unwrap();
    assert_eq!(sol.count(), 4, "{sol:?}");
    let man = Manipulator::new(9.182067452686116, 15.993309834632269, 0.0).unwrap();
    let sol = solve(
        &man,
        [
            9.251271689612585,
            -9.321449887806859,
            -7.010626755492051e-06,
        ],
    )
    .unwrap();
    assert_eq!(sol.count(), 4, "{sol:?}");
    // within the tolerance of the axis-3-on-axis-1 circle: the continuum
    for (d4, z) in [(0.5, 1e-6), (2.0, 1e-6), (100.0, 1e-5)] {
        let man = Manipulator::new(1.0, d4, 0.0).unwrap();
        let sol = solve(&man, [d4, 0.0, z]).unwrap();
        assert_eq!(sol.degenerate.len(), 1, "{sol:?}");
        assert_eq!(sol.degenerate[0].kind, DegeneracyKind::Axis3OnAxis1);
    }
    // farther from it: the two isolated solutions (θ3 ≈ ±90°)
    let man = Manipulator::new(1.0, 0.5, 0.0).unwrap();
    let sol = solve(&man, [0.5, 0.0, 1e-3]).unwrap();
    assert_eq!((sol.count(), sol.degenerate.len()), (2, 0), "{sol:?}");
    // d3 = 1, r2 = 0: the family at ρ = d4, z = 0
    let man = Manipulator::new(1.0, 1.5, 0.0).unwrap();
    let sol = solve(&man, [1.5, 0.0, 0.0]).unwrap();
    let kinds: Vec<DegeneracyKind> = sol.degenerate.iter().map(|d| d.kind).collect();
    assert_eq!(
        kinds,
        [
            DegeneracyKind::Axis2,
            DegeneracyKind::Axis3OnAxis1,
            DegeneracyKind::Axis2
        ],
        "{sol:?}"
    );
}
