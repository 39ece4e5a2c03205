//! Property tests of the inverse kinematics.

use ortho3r_core::kinematics::ik::solve;
use ortho3r_core::kinematics::{det_j, forward};
use ortho3r_core::math::angle::angle_dist;
use ortho3r_core::Manipulator;
use proptest::prelude::*;
use std::f64::consts::PI;

fn manipulator() -> impl Strategy<Value = Manipulator> {
    (0.05f64..5.0, 0.05f64..5.0, 0.0f64..4.0)
        .prop_map(|(a, b, c)| Manipulator::new(a, b, c).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// IK(FK(q)) contains q, and every returned solution reproduces the point.
    #[test]
    fn ik_of_fk_contains_q(man in manipulator(), t1 in -PI..PI, t2 in -PI..PI, t3 in -PI..PI) {
        // stay away from singular configurations, where q is a double root
        let scale = man.d4() * (man.d3() + man.d4()) * (1.0 + man.d3() + man.r2());
        prop_assume!(det_j(&man, t2, t3).abs() > 1e-4 * scale);
        let p = forward(&man, [t1, t2, t3]);
        let sol = solve(&man, p).unwrap();
        for s in &sol.solutions {
            let f = forward(&man, *s);
            let err = ((f[0]-p[0]).powi(2) + (f[1]-p[1]).powi(2) + (f[2]-p[2]).powi(2)).sqrt();
            prop_assert!(err < 1e-9 * (1.0 + p[0].abs() + p[1].abs() + p[2].abs()), "residual {err}");
            for a in s { prop_assert!(*a > -PI && *a <= PI); }
        }
        let found = sol.solutions.iter().any(|s| {
            angle_dist(s[0], t1) < 1e-6 && angle_dist(s[1], t2) < 1e-6 && angle_dist(s[2], t3) < 1e-6
        });
        prop_assert!(found, "q = {:?} not in {:?}", [t1, t2, t3], sol);
        prop_assert!(sol.count().is_multiple_of(2) && sol.count() <= 4, "count {}", sol.count());
    }

    /// Arbitrary targets: never a panic; solutions always reproduce them.
    #[test]
    fn any_target_is_safe(man in manipulator(), x in -12.0f64..12.0, y in -12.0f64..12.0, z in -12.0f64..12.0) {
        let sol = solve(&man, [x, y, z]).unwrap();
        for s in &sol.solutions {
            let f = forward(&man, *s);
            prop_assert!((f[0]-x).abs() + (f[1]-y).abs() + (f[2]-z).abs() < 1e-8);
        }
    }

    /// Bad manipulators and targets are typed errors.
    #[test]
    fn bad_input_is_an_error(v in prop::num::f64::ANY, w in prop::num::f64::ANY) {
        let r = Manipulator::new(v, w, 1.0);
        if !(v.is_finite() && w.is_finite() && (1e-3..=1e2).contains(&v) && (1e-3..=1e2).contains(&w)) {
            prop_assert!(r.is_err());
        } else {
            prop_assert!(r.is_ok());
        }
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let s = solve(&man, [v, w, 0.0]);
        if !(v.is_finite() && w.is_finite() && v.abs() <= 1e4 && w.abs() <= 1e4) {
            prop_assert!(s.is_err());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The whole geometric and index pipeline never panics over the entire
    /// accepted parameter range (log-uniform lengths from 1e-3 to 1e2).
    #[test]
    fn analysis_never_panics(a in -3.0f64..2.0, b in -3.0f64..2.0, c in -3.0f64..2.0, zero_r2 in any::<bool>()) {
        let r2 = if zero_r2 { 0.0 } else { 10f64.powf(c) };
        let man = Manipulator::new(10f64.powf(a), 10f64.powf(b), r2).unwrap();
        let g = ortho3r_core::topology::geometry(&man);
        prop_assert!(g.cusps <= 8 && g.aspects >= 1);
        let _ = ortho3r_core::classify::classify(&man);
        let k = ortho3r_core::indices::kinv_stats(&man);
        prop_assert!((0.0..=1.0).contains(&k.mean) && (0.0..=1.0).contains(&k.max));
        let p = ortho3r_core::indices::proportions(&ortho3r_core::topology::Analysis::new(&man));
        prop_assert!(p.prop_reachable.is_finite() && p.prop_reachable >= 0.0 && p.prop_reachable <= 1.0 + 1e-9);
    }
}
