//! Unit tests of the design search: names, dominance, the task disc.
use super::*;
use crate::classify::Topology;
use crate::design::pareto::dominated;
use crate::params::Manipulator;

fn goal(o: Objective, s: Sense) -> Goal {
    Goal {
        objective: o,
        sense: s,
    }
}

/// An evaluation with these objective values (the design itself does
/// not matter to dominance).
fn with_values(values: [f64; 10], feasible: bool) -> Evaluation {
    Evaluation {
        d3: 1.0,
        d4: 1.0,
        r2: 1.0,
        wt: Some(Topology::WT3),
        cuspidal: true,
        values,
        feasible,
        cuspidal_within_limits: None,
    }
}

#[test]
fn the_search_takes_prop4_from_the_maps_sweep_when_nothing_else_needs_the_analysis() {
    let q = Query::new(vec![
        goal(Objective::KinvMean, Sense::Maximize),
        goal(Objective::Prop4, Sense::Maximize),
    ]);
    assert!(q.needs_prop4_only());
    let mut rng = ortho3r_testkit::rng(11);
    for _ in 0..60 {
        let p = [
            rng.uniform(0.05, 5.0),
            rng.uniform(0.05, 5.0),
            rng.uniform(0.0, 4.0),
        ];
        let fast = evaluate(&q, p, false);
        let full = evaluate(&q, p, true);
        assert_eq!(fast.feasible, full.feasible);
        if !fast.feasible {
            // within 0.1 % of a surface: no class, nothing computed
            assert!(fast.value(Objective::Margin) < 1e-3);
            continue;
        }
        let (a, b) = (fast.value(Objective::Prop4), full.value(Objective::Prop4));
        assert!((a - b).abs() < 1e-5, "{p:?}: {a} vs {b}");
        assert!(
            fast.value(Objective::Prop2).is_nan(),
            "only what the query uses"
        );
        assert_eq!(fast.feasible, full.feasible);
    }
    // any other use of the analysis takes the full one
    let mut other = q.clone();
    other.bounds.push(Bound {
        objective: Objective::Prop2,
        at_least: true,
        limit: 0.1,
    });
    assert!(!other.needs_prop4_only());
    let mut void = q.clone();
    void.no_axial_void = true;
    assert!(!void.needs_prop4_only());
    assert!(!Query::new(vec![goal(Objective::KinvMean, Sense::Maximize)]).needs_prop4_only());
}

#[test]
fn names_round_trip_and_bad_queries_are_refused() {
    for o in Objective::ALL {
        assert_eq!(Objective::from_name(o.name()).unwrap(), o);
    }
    assert_eq!(
        Objective::from_name("kinv-mean").unwrap(),
        Objective::KinvMean
    );
    assert!(Objective::from_name("speed").is_err());
    assert!(Query::new(vec![]).validate().is_err());
    let g = goal(Objective::Prop4, Sense::Maximize);
    assert!(Query::new(vec![g, g]).validate().is_err());
    let mut q = Query::new(vec![g]);
    q.boxes[0] = (3.0, 2.0);
    assert!(q.validate().is_err());
    q.boxes[0] = (0.0, 2.0);
    assert!(q.validate().is_err(), "d3 = 0 is not a manipulator");
    let mut q = Query::new(vec![g]);
    q.task = Some(TaskDisc {
        rho: 1.0,
        z: 0.0,
        radius: 0.0,
        four: false,
    });
    assert!(q.validate().is_err());
}

#[test]
fn pareto_keeps_exactly_the_non_dominated() {
    let goals = [
        goal(Objective::KinvMean, Sense::Maximize),
        goal(Objective::Length, Sense::Minimize),
    ];
    let mk = |m: f64, l: f64, feasible: bool| {
        let mut values = [f64::NAN; 10];
        values[Objective::KinvMean.index()] = m;
        values[Objective::Length.index()] = l;
        with_values(values, feasible)
    };
    let evals = vec![
        mk(0.2, 3.0, true),
        mk(0.1, 2.0, true),
        mk(0.1, 3.0, true),  // dominated by both
        mk(0.3, 1.0, false), // infeasible
        mk(0.25, 4.0, true),
    ];
    let mut f = pareto(&goals, &evals);
    f.sort();
    assert_eq!(f, vec![0, 1, 4]);
    // better in both by 0.1 and 0.5: dominates by any slack below 0.1
    let worse = mk(0.1, 3.5, true);
    assert!(dominates_by(&goals, &evals[0], &worse, 0.05));
    assert!(!dominates_by(&goals, &evals[0], &worse, 0.2));
    // equal in one objective: dominates, but not by any slack
    assert!(dominates(&goals, &evals[0], &evals[2]));
    assert!(!dominates_by(&goals, &evals[0], &evals[2], 0.0));
}

#[test]
fn the_one_pass_dominance_equals_the_direct_test() {
    let mut rng = ortho3r_testkit::rng(21);
    let objectives = [Objective::KinvMean, Objective::Prop4, Objective::Length];
    for trial in 0..60 {
        let n_goals = 1 + trial % 3;
        let goals: Vec<Goal> = (0..n_goals)
            .map(|i| {
                let sense = if rng.unit() < 0.5 {
                    Sense::Maximize
                } else {
                    Sense::Minimize
                };
                goal(objectives[i], sense)
            })
            .collect();
        // coarse values: many ties and exact duplicates
        let levels = [3.0, 10.0, 1000.0][trial % 3];
        let evals: Vec<Evaluation> = (0..300)
            .map(|_| {
                let mut values = [f64::NAN; 10];
                for o in objectives {
                    values[o.index()] = (rng.unit() * levels).floor() / levels;
                }
                with_values(values, rng.unit() < 0.9)
            })
            .collect();
        let feasible: Vec<usize> = (0..evals.len()).filter(|&k| evals[k].feasible).collect();
        let direct: Vec<usize> = feasible
            .iter()
            .copied()
            .filter(|&k| {
                !feasible
                    .iter()
                    .any(|&j| j != k && dominates(&goals, &evals[j], &evals[k]))
            })
            .collect();
        assert_eq!(pareto(&goals, &evals), direct, "trial {trial}");
        for slack in [0.0, 0.05, 0.3] {
            let direct: Vec<bool> = feasible
                .iter()
                .map(|&k| {
                    feasible
                        .iter()
                        .any(|&j| j != k && dominates_by(&goals, &evals[j], &evals[k], slack))
                })
                .collect();
            assert_eq!(
                dominated(&goals, &evals, &feasible, Some(slack)),
                direct,
                "trial {trial}, slack {slack}"
            );
        }
    }
}

#[test]
fn the_task_disc_is_checked_against_the_curves() {
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let a = &man;
    // a point with 2 solutions and one with 4 (brute force)
    let (mut two, mut four) = (None, None);
    for i in 1..60 {
        for j in 0..60 {
            let (rho, z) = (0.07 * i as f64, 0.07 * j as f64 - 2.0);
            match crate::kinematics::ik::solution_count(&man, rho, z) {
                2 if two.is_none() => two = Some((rho, z)),
                4 if four.is_none() => four = Some((rho, z)),
                _ => {}
            }
        }
    }
    let (r4, z4) = four.unwrap();
    let tiny = |rho, z, four| TaskDisc {
        rho,
        z,
        radius: 1e-6,
        four,
    };
    assert!(task_fits(a, tiny(r4, z4, true)));
    let (r2_, z2) = two.unwrap();
    assert!(task_fits(a, tiny(r2_, z2, false)));
    assert!(!task_fits(a, tiny(r2_, z2, true)), "2 solutions, not 4");
    // a huge disc crosses a curve
    assert!(!task_fits(
        a,
        TaskDisc {
            rho: r4,
            z: z4,
            radius: 10.0,
            four: false
        }
    ));
    // outside the workspace
    assert!(!task_fits(a, tiny(100.0, 0.0, false)));
}
