//! `ortho3r design` from the outside (issue #11 contract).

use ortho3r_core::design::{evaluate, Objective, Query};
use ortho3r_core::Manipulator;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

const KEYS: [&str; 15] = [
    "d3",
    "d4",
    "r2",
    "wt",
    "cuspidal",
    "kinv_mean",
    "kinv_max",
    "prop4",
    "prop2",
    "prop_reachable",
    "vol4",
    "vol2",
    "vol_reachable",
    "margin",
    "length",
];

#[test]
fn json_contract_and_constraints_hold_on_every_reported_design() {
    let v = json(&run(&[
        "design",
        "--maximize",
        "kinv_mean",
        "--minimize",
        "length",
        "--wt",
        "WT3,WT4",
        "--cuspidal",
        "yes",
        "--no-cavity",
        "--min",
        "prop4=0.1",
        "--r2",
        "1:1",
        "--d3",
        "0.5:4",
        "--json",
    ]));
    assert!(v["evaluated"].as_u64().unwrap() > 100);
    assert!(v["tolerance"].as_f64().unwrap() > 0.0);
    assert!(v["ms"].as_f64().unwrap() >= 0.0);
    let front = v["front"].as_array().unwrap();
    assert!(front.len() >= 3, "{} designs", front.len());
    for d in front {
        for k in KEYS {
            assert!(!d[k].is_null(), "missing {k} in {d}");
        }
        assert!(d["on_bound"].is_array());
        assert!(["WT3", "WT4"].contains(&d["wt"].as_str().unwrap()));
        assert_eq!(d["cuspidal"], true);
        assert!(d["prop4"].as_f64().unwrap() >= 0.1);
        assert_eq!(d["r2"].as_f64().unwrap(), 1.0);
        let d3 = d["d3"].as_f64().unwrap();
        assert!((0.5..=4.0).contains(&d3));
        // the values are those of the core at full accuracy
        let m = Manipulator::new(d3, d["d4"].as_f64().unwrap(), 1.0).unwrap();
        let q = Query::new(vec![]);
        let e = evaluate(&q, [m.d3(), m.d4(), m.r2()], true);
        for o in Objective::ALL {
            assert!(
                (e.value(o) - d[o.name()].as_f64().unwrap()).abs() < 1e-12,
                "{}",
                o.name()
            );
        }
    }
    // sorted by the first objective, best first; the length trade-off shows
    let means: Vec<f64> = front
        .iter()
        .map(|d| d["kinv_mean"].as_f64().unwrap())
        .collect();
    assert!(means.windows(2).all(|w| w[0] >= w[1]));
    let lengths: Vec<f64> = front
        .iter()
        .map(|d| d["length"].as_f64().unwrap())
        .collect();
    assert!(lengths.first() > lengths.last());
}

#[test]
fn csv_has_the_columns_and_flags_designs_on_the_box() {
    let o = run(&[
        "design",
        "--maximize",
        "kinv_mean",
        "--d3",
        "1:2",
        "--d4",
        "1:2",
        "--r2",
        "1:1",
        "--csv",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    let mut rows = text.lines();
    let head: Vec<&str> = rows.next().unwrap().split(',').collect();
    let mut want: Vec<&str> = KEYS.to_vec();
    want.push("on_bound");
    assert_eq!(head, want);
    // one objective: one design; the best mean K⁻¹ of this small box sits
    // on its d3 = 2 face
    let rows: Vec<Vec<&str>> = rows.map(|r| r.split(',').collect()).collect();
    assert_eq!(rows.len(), 1);
    assert!(rows[0][15].contains("d3_max"), "{:?}", rows[0]);
}

#[test]
fn a_task_disc_in_the_four_solution_region_is_respected() {
    let v = json(&run(&[
        "design",
        "--maximize",
        "kinv_max,prop4",
        "--task",
        "2.0,0.2,0.1,four",
        "--r2",
        "1:1",
        "--json",
    ]));
    for d in v["front"].as_array().unwrap() {
        let m =
            Manipulator::new(d["d3"].as_f64().unwrap(), d["d4"].as_f64().unwrap(), 1.0).unwrap();
        // the disc's centre and 16 points of its rim have 4 solutions
        for k in 0..=16 {
            let (rho, z) = if k == 16 {
                (2.0, 0.2)
            } else {
                let a = std::f64::consts::PI * k as f64 / 8.0;
                (2.0 + 0.1 * a.cos(), 0.2 + 0.1 * a.sin())
            };
            assert_eq!(
                ortho3r_core::kinematics::ik::solution_count(&m, rho, z),
                4,
                "{d} at ({rho}, {z})"
            );
        }
    }
}

#[test]
fn bad_queries_are_one_sentence_with_status_2() {
    for (args, want) in [
        (
            vec!["design", "--maximize", "speed"],
            "unknown objective 'speed'",
        ),
        (vec!["design", "--wt", "WT10"], "unknown topology 'WT10'"),
        (vec!["design", "--cuspidal", "maybe"], "expected yes or no"),
        (vec!["design", "--min", "prop4"], "expected NAME=VALUE"),
        (vec!["design", "--d3", "3:1"], "d3 range"),
        (vec!["design", "--task", "1,2"], "expected RHO,Z,RADIUS"),
        (vec!["design", "--maximize", "prop4,prop4"], "given twice"),
        (
            vec![
                "design", "--wt", "WT7", "--d3", "0.1:0.3", "--d4", "0.1:0.3", "--r2", "1:1",
            ],
            "no design satisfies topology in WT7",
        ),
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(want), "{args:?}: {e}");
        assert_eq!(e.trim().lines().count(), 1, "{args:?}: {e}");
    }
}

/// stderr of a run that must fail with exit status 2.
fn refused(args: &[&str]) -> String {
    let o = run(args);
    assert_eq!(o.status.code(), Some(2), "{args:?} should be refused");
    let e = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(!e.contains("panicked"), "{e}");
    e
}

#[test]
fn arguments_as_users_type_them() {
    // signed ranges reach the validation (not the parser's "unexpected argument")
    let e = refused(&["design", "--r2", "-1:1"]);
    assert!(e.contains("r2 range -1:1 must satisfy 0 <= min"), "{e}");
    let e = refused(&["design", "--d3", "-1e-3:1"]);
    assert!(e.contains("d3 range -0.001:1"), "{e}");
    // an empty list is a mistake, not the defaults
    for flag in ["--maximize", "--minimize", "--wt"] {
        let e = refused(&["design", flag, ""]);
        assert!(e.contains(&format!("{flag} is empty")), "{e}");
    }
    // names in any letter case, like the topologies
    let v = json(&run(&[
        "design",
        "--maximize",
        "KINV_MEAN",
        "--wt",
        "wt3",
        "--r2",
        "1:1",
        "--d3",
        "1:2",
        "--d4",
        "1:2",
        "--json",
    ]));
    assert_eq!(v["front"][0]["wt"], "WT3");
    // huge numbers are echoed short
    let e = refused(&[
        "design",
        "--min",
        "prop4=1e300",
        "--r2",
        "1:1",
        "--d3",
        "1:2",
    ]);
    assert!(
        e.contains("prop4 >= 1e300") && !e.contains("000000000"),
        "{e}"
    );
    // the tolerance floor, said
    let e = refused(&["design", "--tolerance", "1e-7"]);
    assert!(
        e.contains("below the accuracy") && e.contains("0.001"),
        "{e}"
    );
    // a negative ρ in the task disc is refused, not mirrored
    let e = refused(&["design", "--task", "-2,0,0.1"]);
    assert!(e.contains("ρ = -2 is negative"), "{e}");
}

#[test]
fn an_unwritable_plot_is_refused_before_the_search() {
    let t0 = std::time::Instant::now();
    let e = refused(&["design", "--plot", "/nonexistent-dir/front.png"]);
    assert!(e.contains("cannot write /nonexistent-dir/front.png"), "{e}");
    // (the default study takes seconds: the path was checked first)
    assert!(t0.elapsed().as_secs_f64() < 30.0);
}

#[test]
fn a_class_constraint_reports_only_designs_that_keep_their_class() {
    let v = json(&run(&[
        "design",
        "--maximize",
        "kinv_mean",
        "--wt",
        "WT4",
        "--json",
    ]));
    for d in v["front"].as_array().unwrap() {
        let m = d["margin"].as_f64().unwrap();
        assert!(m >= 1e-3, "{d}: margin {m}");
        let (d3, d4, r2) = (
            d["d3"].as_f64().unwrap(),
            d["d4"].as_f64().unwrap(),
            d["r2"].as_f64().unwrap(),
        );
        for f in [1.0 - 1e-4, 1.0 + 1e-4] {
            let c = json(&run(&[
                "classify",
                &d3.to_string(),
                &(d4 * f).to_string(),
                &r2.to_string(),
                "--json",
            ]));
            assert_eq!(c["surfaces"]["wt"], "WT4", "{d} with d4 × {f}");
        }
    }
}
