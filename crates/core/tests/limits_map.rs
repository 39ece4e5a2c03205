//! A class map within joint stops against brute force: at every cell, the
//! most solutions inside the box found by sampling the joint box (random
//! postures inside the stops, their points' inverse solutions counted
//! inside the stops in degrees here) never exceeds the map's, and matches
//! it at most cells; cuspidality within the limits agrees with a finer
//! sampling's away from the cells where it changes.
use ortho3r_core::general::forward;
use ortho3r_core::general::ik::solve_robot;
use ortho3r_core::limits::{posture::within_limits_sampled, Limits};
use ortho3r_core::maps::classes::{Axis, ClassMap, MapSpec, Param, RobotParams};
use ortho3r_core::maps::within::cells_within;
use ortho3r_core::path::isolated;

fn inside_deg(theta: f64, (a, b): (f64, f64)) -> bool {
    if b - a >= 360.0 {
        return true;
    }
    let t = a + (theta.to_degrees() - a).rem_euclid(360.0);
    t <= b + 1e-7
}

/// A small deterministic generator (xorshift), values in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn map() -> ClassMap {
    let spec = MapSpec::new(
        Axis::new(Param::D3, 0.5, 3.5, 6).unwrap(),
        Axis::new(Param::D4, 0.5, 3.0, 5).unwrap(),
        RobotParams::DEFAULT,
    )
    .unwrap();
    ClassMap::compute(spec).unwrap()
}

#[test]
fn without_limits_a_map_within_them_is_the_map() {
    let m = map();
    for (c, w) in m.cells.iter().zip(cells_within(&m, &Limits::NONE)) {
        assert_eq!((c.max_solutions, c.cuspidal), (w.max_solutions, w.cuspidal));
    }
    // stops of a full turn are none
    let wide = Limits::parse("-200:200,-180:180,0:360").unwrap();
    assert!(wide.is_none());
}

#[test]
fn the_most_solutions_inside_the_box_match_a_sampling_of_the_joint_box() {
    let m = map();
    let stops = [(-180.0, 180.0), (-90.0, 90.0), (-150.0, 150.0)];
    let limits = Limits::parse(",-90:90,-150:150").unwrap();
    let within = cells_within(&m, &limits);
    let mut rng = Rng(0x9e3779b97f4a7c15);
    let mut equal = 0;
    for (k, (x, y)) in m.spec.centres().into_iter().enumerate() {
        let r = m.spec.params_at(x, y).robot().unwrap();
        let mut most = 0;
        for _ in 0..3000 {
            let q = [0, 1, 2].map(|j| {
                let (a, b) = stops[j];
                (a + (b - a) * rng.next()).to_radians()
            });
            let p = forward(&r, q);
            let sols = isolated(&solve_robot(&r, p).unwrap());
            let n = sols
                .iter()
                .filter(|s| (0..3).all(|j| inside_deg(s[j], stops[j])))
                .count();
            most = most.max(n);
        }
        let got = within[k].max_solutions;
        assert!(
            most <= got,
            "({x}, {y}): the joint box reaches {most} > {got}"
        );
        assert!(got <= m.cells[k].max_solutions);
        equal += usize::from(most == got);
    }
    assert!(
        equal * 10 >= 8 * within.len(),
        "{equal} of {}",
        within.len()
    );
}

#[test]
fn cuspidality_within_the_limits_agrees_with_a_finer_sampling_away_from_changes() {
    let m = map();
    let limits = Limits::parse(",0:180,").unwrap();
    let within = cells_within(&m, &limits);
    let (nx, ny) = (m.spec.x.n, m.spec.y.n);
    let mut checked = 0;
    for j in 0..ny {
        for i in 0..nx {
            let k = j * nx + i;
            let same_around = [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)]
                .iter()
                .all(|&(di, dj)| {
                    let (a, b) = (i as i64 + di, j as i64 + dj);
                    a < 0
                        || b < 0
                        || a >= nx as i64
                        || b >= ny as i64
                        || within[(b as usize) * nx + a as usize].cuspidal == within[k].cuspidal
                });
            if !same_around {
                continue;
            }
            let (x, y) = m.spec.centres()[k];
            let r = m.spec.params_at(x, y).robot().unwrap();
            // a finer sampling of the box and the section than the map's
            let full = within_limits_sampled(&r, &limits, 800, 240).is_some();
            assert_eq!(within[k].cuspidal, full, "({x}, {y})");
            checked += 1;
        }
    }
    assert!(checked >= 20, "{checked}");
}
