//! `--limits` on `classify` and `ik`: the stops filter the solutions and
//! decide whether a posture change stays inside them.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn ik_keeps_the_solutions_inside_the_stops_and_counts_the_others() {
    let all = json(&["ik", "2", "1.5", "1", "2", "0.5", "0.3", "--json"]);
    let lim = json(&[
        "ik",
        "2",
        "1.5",
        "1",
        "2",
        "0.5",
        "0.3",
        "--json",
        "--limits=,-90:90,",
    ]);
    let n = all["count"].as_u64().unwrap();
    let kept = lim["count"].as_u64().unwrap();
    assert_eq!(kept + lim["outside_limits"].as_u64().unwrap(), n);
    assert!(kept < n, "the stops remove some of the 4");
    for q in lim["solutions"].as_array().unwrap() {
        let t2 = q[1].as_f64().unwrap().to_degrees();
        assert!((-90.0..=90.0).contains(&t2), "{t2}");
    }
    // a stop box of a full turn or more is no limit: the same solutions
    let wide = json(&[
        "ik",
        "2",
        "1.5",
        "1",
        "2",
        "0.5",
        "0.3",
        "--json",
        "--limits",
        "-180:180,-200:200,0:360",
    ]);
    assert_eq!(wide["solutions"], all["solutions"]);
    assert_eq!(wide["outside_limits"], 0);
}

#[test]
fn classify_says_whether_the_posture_change_survives_the_stops() {
    let free = json(&[
        "classify",
        "2",
        "1.5",
        "1",
        "--json",
        "--limits",
        "-180:180,-180:180,-180:180",
    ]);
    assert_eq!(free["limits"], serde_json::Value::Null);
    assert_eq!(free["cuspidal_within_limits"], free["cuspidal"]);
    // the worked example: θ2 in [-90°, 90°] leaves no posture change
    let half = json(&["classify", "2", "1.5", "1", "--json", "--limits=,-90:90,"]);
    assert_eq!(half["cuspidal"], true);
    assert_eq!(half["cuspidal_within_limits"], false);
    assert_eq!(half["limits"][1], serde_json::json!([-90.0, 90.0]));
    // [-120°, 120°] with θ1 in [-120°, 60°] keeps one, and shows it
    let wider = json(&[
        "classify",
        "2",
        "1.5",
        "1",
        "--json",
        "--limits=-120:60,-120:120,",
    ]);
    assert_eq!(wider["cuspidal_within_limits"], true);
    let c = &wider["posture_change_within_limits"];
    for q in c["postures"].as_array().unwrap() {
        let deg: Vec<f64> = q
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap().to_degrees())
            .collect();
        assert!((-120.0 - 1e-6..=60.0 + 1e-6).contains(&deg[0]), "{deg:?}");
        assert!((-120.0 - 1e-6..=120.0 + 1e-6).contains(&deg[1]), "{deg:?}");
        // both postures reach the point: ik of the point lists them
        let p: Vec<String> = c["point"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.to_string())
            .collect();
        let ik = json(&["ik", "2", "1.5", "1", &p[0], &p[1], &p[2], "--json"]);
        let found = ik["solutions"].as_array().unwrap().iter().any(|s| {
            (0..3).all(|k| {
                let d = s[k].as_f64().unwrap() - q[k].as_f64().unwrap();
                (d - (d / std::f64::consts::TAU).round() * std::f64::consts::TAU).abs() < 1e-6
            })
        });
        assert!(found, "{q} among {}", ik["solutions"]);
    }
    // a non-cuspidal robot stays so under any stops
    let wt8 = json(&["classify", "0.5", "2", "1", "--json", "--limits=,-170:170,"]);
    assert_eq!(
        (
            wt8["cuspidal"].as_bool(),
            wt8["cuspidal_within_limits"].as_bool()
        ),
        (Some(false), Some(false))
    );
}

#[test]
fn bad_stops_are_refused_with_a_sentence() {
    for (l, says) in [
        ("5:1,,", "MIN < MAX"),
        ("a:1,,", "not a number"),
        ("1:2,3:4", "T1MIN:T1MAX"),
        ("nan:1,,", "finite"),
    ] {
        let o = run(&["classify", "2", "1.5", "1", &format!("--limits={l}")]);
        assert!(!o.status.success(), "{l}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(says) && e.lines().count() == 1, "{l}: {e}");
    }
    let o = run(&["indices", "2", "1.5", "1", "--limits=,-90:90,"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("classify and ik"));
}
