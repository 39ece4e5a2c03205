//! Path tracking for any 3R robot: the family's answer on the family, the
//! full IK and forward kinematics at every waypoint, a posture change
//! around a cusp of a twisted robot, none for a robot without cusps.
use ortho3r_core::general::{self, forward, ik::solve};
use ortho3r_core::math::angle::angle_dist;
use ortho3r_core::path::{track_path, track_robot, Path, Tracking};
use ortho3r_core::{Manipulator, Robot};

/// Every waypoint's postures reproduce the waypoint and are among the full
/// IK's solutions there; each branch keeps its aspect.
fn check(r: &Robot, path: &Path, t: &Tracking) -> usize {
    let mut n = 0;
    for b in &t.branches {
        // a branch never meets det J = 0: one aspect all along
        assert!(
            b.samples.iter().all(|s| s.aspect == b.samples[0].aspect),
            "branch {} changes aspect",
            b.branch
        );
        for s in &b.samples {
            let p = path.points()[s.i];
            let f = forward(r, s.joints);
            let e = (0..3).map(|k| (f[k] - p[k]).abs()).fold(0.0, f64::max);
            assert!(
                e < 1e-8 * r.length_scale(),
                "branch {} at {}: {e}",
                b.branch,
                s.i
            );
            let sols = solve(r, p).unwrap();
            assert!(
                sols.solutions
                    .iter()
                    .any(|q| (0..3).all(|k| angle_dist(q[k], s.joints[k]) < 1e-9)),
                "a tracked posture is one of the IK's"
            );
            n += 1;
        }
    }
    n
}

#[test]
fn on_the_family_a_robot_tracks_as_the_family() {
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let r = Robot::family(&man);
    let path = Path::circle(1.3555, -0.5047, 0.4, 200).unwrap();
    assert_eq!(track_robot(&r, &path), track_path(&man, &path));
}

#[test]
fn a_twisted_robot_changes_posture_around_its_cusp() {
    // α3 = 87°: cuspidal (4 cusps), not of the family
    let r = Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.05).unwrap();
    assert!(r.as_family().is_none());
    let g = general::analyse(&r);
    assert!(g.cuspidal, "{g:?}");
    let mut changed = 0;
    for c in &g.cusp_points {
        // a loop that circles the cusp closely, inside the 4-solution side
        for radius in [0.1, 0.2] {
            let path = Path::circle(c[0] + 0.04, c[1], radius, 160).unwrap();
            let t = track_robot(&r, &path);
            assert!(check(&r, &path, &t) > 100);
            if t.changes_posture() {
                changed += 1;
                assert!(t.verdict().contains("returns as"), "{}", t.verdict());
            }
        }
    }
    assert!(changed > 0, "some loop about a cusp exchanges postures");
}

#[test]
fn without_cusps_no_loop_changes_posture() {
    // a twisted robot with no cusp (the family's WT8 side, d3 small)
    let r = Robot::from_degrees(-88.0, 92.0, 0.3, 1.2, 1.0, 0.0).unwrap();
    let g = general::analyse(&r);
    assert_eq!(g.cusps, 0, "{g:?}");
    let mut loops = 0;
    for k in 0..12 {
        let (rho, z) = (0.4 + 0.15 * k as f64, -1.2 + 0.2 * k as f64);
        let path = Path::circle(rho, z, 0.3, 120).unwrap();
        let t = track_robot(&r, &path);
        check(&r, &path, &t);
        assert!(!t.changes_posture(), "({rho}, {z}): {}", t.verdict());
        loops += usize::from(t.branches.iter().any(|b| b.completes));
    }
    assert!(loops > 4, "loops that some posture goes round: {loops}");
}
