//! Path tracking inside a joint box: limits of a full turn are no limits
//! (the same tracking exactly); every posture tracked is inside the box
//! (checked here in degrees, not by the core's `Limits::holds`); a branch
//! that ends with the event `limit` ends with a joint at its stop, where
//! the unlimited branch from the same posture leaves the box.
use ortho3r_core::general::ik::solve_robot;
use ortho3r_core::limits::Limits;
use ortho3r_core::path::{isolated, track_robot, track_robot_within, Event, Path, Tracking};
use ortho3r_core::Robot;

/// Whether `theta` (radians, any turn) is inside `[a, b]` degrees.
fn inside_deg(theta: f64, (a, b): (f64, f64)) -> bool {
    if b - a >= 360.0 {
        return true;
    }
    let t = a + (theta.to_degrees() - a).rem_euclid(360.0);
    t <= b + 1e-7
}

fn inside(q: [f64; 3], boxed: [(f64, f64); 3]) -> bool {
    (0..3).all(|k| inside_deg(q[k], boxed[k]))
}

/// The degrees from a stop of the nearest limited joint.
fn from_stop(q: [f64; 3], boxed: [(f64, f64); 3]) -> f64 {
    (0..3)
        .filter(|&k| boxed[k].1 - boxed[k].0 < 360.0)
        .flat_map(|k| {
            let t = q[k].to_degrees();
            [boxed[k].0, boxed[k].1].map(|s| {
                let d = (t - s).rem_euclid(360.0);
                d.min(360.0 - d)
            })
        })
        .fold(f64::INFINITY, f64::min)
}

fn family() -> Robot {
    Robot::new(-90f64.to_radians(), 90f64.to_radians(), 2.0, 1.5, 1.0, 0.0).unwrap()
}

fn twisted() -> Robot {
    Robot::new(-90f64.to_radians(), 87f64.to_radians(), 2.0, 1.5, 1.0, 0.05).unwrap()
}

/// The loop about the family robot's cusp at (1.355, −0.505).
fn cusp_loop() -> Path {
    Path::circle(1.3555, -0.5047, 0.4, 200).unwrap()
}

#[test]
fn limits_of_a_full_turn_are_no_limits_exactly() {
    let wide = Limits::from_degrees([(-200.0, 200.0), (-180.0, 180.0), (0.0, 720.0)]).unwrap();
    for r in [family(), twisted()] {
        let p = cusp_loop();
        let a: Tracking = track_robot(&r, &p);
        let b = track_robot_within(&r, &p, &wide);
        assert_eq!(a, b);
        assert_eq!(a.verdict(), b.verdict());
    }
}

#[test]
fn a_branch_at_a_stop_ends_there_with_the_event_limit() {
    let boxed = [(-180.0, 180.0), (-120.0, 120.0), (-150.0, 150.0)];
    let limits = Limits::from_degrees(boxed).unwrap();
    let mut seen_limit = 0;
    for r in [family(), twisted()] {
        let p = cusp_loop();
        let free = track_robot(&r, &p);
        let t = track_robot_within(&r, &p, &limits);
        // the start postures are the IK's inside the box
        let first: Vec<[f64; 3]> = isolated(&solve_robot(&r, p.points()[0]).unwrap())
            .into_iter()
            .filter(|q| inside(*q, boxed))
            .collect();
        assert_eq!(t.start_postures().len(), first.len());
        for b in &t.branches {
            for s in &b.samples {
                assert!(inside(s.joints, boxed), "branch {} at {}", b.branch, s.i);
            }
            assert!(inside(b.end, boxed));
            let Some(_) = b.limit_at else { continue };
            seen_limit += 1;
            assert!(!b.completes);
            assert!(b.singular_at.is_none());
            if b.samples.len() > 1 {
                assert_eq!(b.samples.last().unwrap().event, Event::Limit);
            }
            // a joint is at its stop (the stop is located to the smallest step)
            let d = from_stop(b.end, boxed);
            assert!(d < 1e-4, "branch {} ends {d}° from a stop", b.branch);
            // the unlimited branch from the same posture leaves the box
            // between the limited branch's last waypoint and the next
            if b.start_i == 0 {
                let u = free
                    .branches
                    .iter()
                    .find(|u| u.start_i == 0 && u.start == b.start)
                    .expect("the same start posture without limits");
                let at = |i: usize| u.samples.iter().find(|s| s.i == i).map(|s| s.joints);
                let last = at(b.end_i).expect("the unlimited branch reaches it");
                assert!(inside(last, boxed));
                if let Some(next) = at(b.end_i + 1) {
                    assert!(!inside(next, boxed), "the unlimited branch stays inside");
                }
            }
        }
        assert!(t.verdict().contains("at a joint stop"), "{}", t.verdict());
    }
    assert!(seen_limit >= 2, "the loop meets a stop for both robots");
}

#[test]
fn random_boxes_keep_every_tracked_posture_inside() {
    // a deterministic scan of boxes about the loop's postures
    let r = family();
    let p = cusp_loop();
    let mut limited_ends = 0;
    for k in 0..12 {
        let c2 = -150.0 + 25.0 * k as f64;
        let c3 = 170.0 - 29.0 * k as f64;
        let boxed = [
            (-180.0, 180.0),
            (c2 - 80.0, c2 + 80.0),
            (c3 - 100.0, c3 + 100.0),
        ];
        let t = track_robot_within(&r, &p, &Limits::from_degrees(boxed).unwrap());
        for b in &t.branches {
            assert!(b.samples.iter().all(|s| inside(s.joints, boxed)));
            if b.limit_at.is_some() {
                limited_ends += 1;
                assert!(from_stop(b.end, boxed) < 1e-4);
            }
        }
    }
    assert!(limited_ends > 0);
}

/// A branch's θk along its dense trace, unwrapped (each step the short
/// way), in degrees from the representative of its first value in `[a, b]`.
fn unwrapped_deg(trace: &[[f64; 3]], k: usize, (a, _b): (f64, f64)) -> Vec<f64> {
    let mut out = Vec::with_capacity(trace.len());
    let first = a + (trace[0][k].to_degrees() - a).rem_euclid(360.0);
    out.push(first);
    for w in trace.windows(2) {
        let d = (w[1][k] - w[0][k]).to_degrees();
        let d = (d + 180.0).rem_euclid(360.0) - 180.0;
        out.push(out.last().unwrap() + d);
    }
    out
}

#[test]
fn a_branch_never_jumps_across_a_stop_between_samples() {
    // the point turned about axis 1 by 180° in 18° steps: θ1 must turn as
    // much, through θ1 = ±179° for every posture
    let pts: Vec<[f64; 3]> = (0..11)
        .map(|k| {
            let a = (9.0 + 18.0 * k as f64).to_radians();
            [2.5 * a.cos(), 2.5 * a.sin(), 0.3]
        })
        .collect();
    let path = Path::polyline(pts).unwrap();
    let boxed = [(-179.0, 179.0), (-180.0, 180.0), (-180.0, 180.0)];
    let limits = Limits::from_degrees([(-179.0, 179.0), (-180.0, 180.0), (-180.0, 180.0)]).unwrap();
    for r in [family(), twisted()] {
        let t = track_robot_within(&r, &path, &limits);
        let free = track_robot(&r, &path);
        for b in &t.branches {
            // the continuous θ1 stays inside the stops, step by step
            let th = unwrapped_deg(&b.trace, 0, boxed[0]);
            assert!(
                th.iter()
                    .all(|v| (-179.0 - 1e-6..=179.0 + 1e-6).contains(v)),
                "branch #{} passes a stop: {:?}",
                b.branch + 1,
                th.iter()
                    .cloned()
                    .fold((f64::MAX, f64::MIN), |m, v| (m.0.min(v), m.1.max(v)))
            );
        }
        // a turn about axis 1 meets no singularity: every free posture
        // follows it, θ1 turning by 180°; within the stops exactly those
        // whose free θ1 stays within ±179° all the way do
        assert!(free.branches.iter().all(|b| b.completes));
        let mut stopped = 0;
        for f in free.branches.iter().filter(|b| b.start_i == 0) {
            let th = unwrapped_deg(&f.trace, 0, boxed[0]);
            let stays = th.iter().all(|v| (-179.0..=179.0).contains(v));
            let l = t
                .branches
                .iter()
                .find(|b| b.start_i == 0 && (0..3).all(|k| (b.start[k] - f.start[k]).abs() < 1e-9))
                .expect("the same posture starts within the stops");
            assert_eq!(
                l.completes,
                stays,
                "posture #{}: {}",
                f.branch + 1,
                t.verdict()
            );
            assert_eq!(l.limit_at.is_some(), !stays);
            stopped += usize::from(!stays);
        }
        assert!(stopped > 0, "some posture meets the stop: {}", t.verdict());
    }
}
