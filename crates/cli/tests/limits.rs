//! `--limits` on `classify`, `ik`, `indices` and `path`: the stops filter
//! the solutions, decide whether a posture change stays inside them, count
//! the workspace within them and end the branches that reach them.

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
    // the worked example: θ2 in [-60°, 60°] leaves no posture change;
    // [-90°, 90°] one, next to a cusp whose posture has θ2 ≈ −78.6°
    let narrow = json(&["classify", "2", "1.5", "1", "--json", "--limits=,-60:60,"]);
    assert_eq!(narrow["cuspidal"], true);
    assert_eq!(narrow["cuspidal_within_limits"], false);
    assert_eq!(narrow["limits"][1], serde_json::json!([-60.0, 60.0]));
    // stops on θ2 and θ3 cut the two aspects into five pieces
    let cut = json(&[
        "classify",
        "2",
        "1.5",
        "1",
        "--json",
        "--limits=-120:60,-120:120,-170:170",
    ]);
    assert_eq!(cut["aspects_within_limits"], 5);
    assert!(free.get("aspects_within_limits").is_none());
    let half = json(&["classify", "2", "1.5", "1", "--json", "--limits=,-90:90,"]);
    assert_eq!(half["cuspidal_within_limits"], true);
    let pt = &half["posture_change_within_limits"]["point"];
    let rho = pt[0].as_f64().unwrap().hypot(pt[1].as_f64().unwrap());
    assert!(
        (rho - 1.3555).abs() < 0.05 && (pt[2].as_f64().unwrap() - 0.5047).abs() < 0.05,
        "{pt}"
    );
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
    let o = run(&[
        "path",
        "2",
        "1.5",
        "1",
        "--circle",
        "1.3,-0.5,0.4",
        "--limits=5:1,,",
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("MIN < MAX"));
    let o = run(&["design", "--limits=,1:1,", "--r2", "1:1"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("MIN < MAX"));
}

#[test]
fn design_within_limits_reads_the_constraints_inside_the_box() {
    let small = [
        "--d3",
        "2:2.6",
        "--d4",
        "1.2:1.8",
        "--r2",
        "1:1",
        "--maximize",
        "kinv_mean",
    ];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut a = vec!["design"];
        a.extend_from_slice(&small);
        a.extend_from_slice(extra);
        a
    };
    // with θ2 in [-45°, 45°] no robot of this box keeps a posture change
    // (WT3 robots, whose cusps' postures have |θ2| beyond 45°)
    let o = run(&[
        "design",
        "--d3",
        "2:3",
        "--d4",
        "1:2",
        "--r2",
        "1:1",
        "--maximize",
        "kinv_mean",
        "--cuspidal",
        "yes",
        "--limits=,-45:45,",
    ]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("cuspidal within the limits") && e.contains("theta2 [-45, 45]"),
        "{e}"
    );
    // with θ2 in [0°, 180°] some do, and each is said to be
    let j = json(&with(&["--cuspidal", "yes", "--limits=,0:180,", "--json"]));
    assert_eq!(
        j["limits"],
        serde_json::json!([[-180.0, 180.0], [0.0, 180.0], [-180.0, 180.0]])
    );
    assert!(
        j["query"].get("limits").is_none(),
        "the stops are given once, in degrees"
    );
    let front = j["front"].as_array().unwrap();
    assert!(!front.is_empty());
    for d in front {
        assert_eq!(d["cuspidal_within_limits"], true, "{d}");
        // the values are the box's (K⁻¹'s mean over θ2 in [0°, 180°] is the
        // torus's by symmetry; the reachable part is about half)
        let (d3, d4) = (d["d3"].as_f64().unwrap(), d["d4"].as_f64().unwrap());
        let args = |lim: bool| {
            let mut a = vec!["indices".to_string(), d3.to_string(), d4.to_string()];
            a.extend(["1", "--json"].map(String::from));
            if lim {
                a.push("--limits=,0:180,".into());
            }
            a
        };
        let plain = json(&args(false).iter().map(|s| s.as_str()).collect::<Vec<_>>());
        let boxed = json(&args(true).iter().map(|s| s.as_str()).collect::<Vec<_>>());
        for key in ["kinv_mean", "prop4", "prop_reachable", "vol_reachable"] {
            let got = d[key].as_f64().unwrap();
            assert!(
                (got - boxed[key].as_f64().unwrap()).abs() < 1e-9,
                "{key} {d}"
            );
        }
        let reach = d["prop_reachable"].as_f64().unwrap();
        assert!(
            reach < plain["prop_reachable"].as_f64().unwrap() - 0.1,
            "{d}"
        );
    }
    // CSV: one more column, at the end
    let o = run(&with(&["--cuspidal", "yes", "--limits=,0:180,", "--csv"]));
    let text = String::from_utf8_lossy(&o.stdout);
    let head = text.lines().next().unwrap();
    assert!(head.starts_with("d3,d4,r2,wt,cuspidal,kinv_mean"), "{head}");
    assert!(head.ends_with(",on_bound,cuspidal_within_limits"), "{head}");
    assert!(text.lines().skip(1).all(|l| l.ends_with(",true")), "{text}");
}

#[test]
fn indices_within_limits_count_the_solutions_inside_the_box() {
    let free = json(&["indices", "2", "1.5", "1", "--json"]);
    // a full turn is no limit: the unlimited output, byte for byte
    let a = run(&["indices", "2", "1.5", "1", "--json"]);
    let b = run(&[
        "indices",
        "2",
        "1.5",
        "1",
        "--json",
        "--limits=-200:200,,0:360",
    ]);
    assert_eq!(a.stdout, b.stdout);
    let l = json(&[
        "indices",
        "2",
        "1.5",
        "1",
        "--json",
        "--limits=-120:60,-120:120,",
    ]);
    let f = |j: &serde_json::Value, k: &str| j[k].as_f64().unwrap_or_else(|| panic!("{k}"));
    assert!(f(&l, "kinv_max") <= f(&free, "kinv_max") + 1e-9);
    let parts: f64 = ["prop1", "prop2", "prop3", "prop4"]
        .iter()
        .map(|k| f(&l, k))
        .sum();
    assert!((parts - f(&l, "prop_reachable")).abs() < 1e-12);
    let vols: f64 = ["vol1", "vol2", "vol3", "vol4"]
        .iter()
        .map(|k| f(&l, k))
        .sum();
    assert!((vols - f(&l, "vol_reachable")).abs() < 1e-12);
    // stops never add reach; θ1 limited to half a turn and a bit loses volume
    assert!(f(&l, "vol_reachable") < f(&free, "vol_reachable") - 0.05);
    assert!(f(&l, "prop4") < f(&free, "prop4"));
    assert_eq!(l["limits"][0], serde_json::json!([-120.0, 60.0]));
    assert_eq!(l["family"], "orthogonal");
    let text = run(&["indices", "2", "1.5", "1", "--limits=,-90:90,"]);
    let t = String::from_utf8_lossy(&text.stdout);
    assert!(
        t.contains("within the limits") && t.contains("theta2 [-90, 90]"),
        "{t}"
    );
}

#[test]
fn path_branches_end_at_a_stop_with_the_event_limit() {
    let args = ["path", "2", "1.5", "1", "--circle", "1.3555,-0.5047,0.4"];
    let free = run(&args);
    let mut wide = args.to_vec();
    wide.push("--limits=-180:180,-180:180,-180:180");
    assert_eq!(free.stdout, run(&wide).stdout, "a full turn is no limit");
    let mut lim = args.to_vec();
    lim.push("--limits=,-120:120,-150:150");
    let csv = run(&lim);
    let text = String::from_utf8_lossy(&csv.stdout);
    assert!(text.lines().any(|l| l.ends_with(",limit")), "{text}");
    for row in text.lines().skip(1) {
        let c: Vec<f64> = row
            .split(',')
            .take(10)
            .map(|v| v.parse().unwrap())
            .collect();
        assert!(c[6].to_degrees().abs() <= 120.0 + 1e-6 && c[7].to_degrees().abs() <= 150.0 + 1e-6);
    }
    lim.push("--json");
    let j = json(&lim);
    let stopped: Vec<&serde_json::Value> = j["branches"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|b| b.get("limit_at").is_some())
        .collect();
    assert!(!stopped.is_empty());
    // the stop: θ3 at -150° or 150°
    for b in stopped {
        let t3 = b["end"][2].as_f64().unwrap().to_degrees();
        assert!(
            (t3.abs() - 150.0).abs() < 1e-4
                || (b["end"][1].as_f64().unwrap().to_degrees().abs() - 120.0).abs() < 1e-4,
            "{b}"
        );
    }
    assert!(j["verdict"].as_str().unwrap().contains("at a joint stop"));
}

#[test]
fn map_within_limits_adds_two_columns_and_agrees_with_classify() {
    let base = [
        "map",
        "--x",
        "d3:1:3",
        "--y",
        "d4:0.8:2.4",
        "--nx",
        "4",
        "--ny",
        "3",
    ];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        a
    };
    let o = run(&with(&["--csv", "--limits=,-90:90,"]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout).to_string();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "x,y,cusps,nodes,max_solutions,cavity,cuspidal,wt,\
         max_solutions_within_limits,cuspidal_within_limits"
    );
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    assert_eq!(rows.len(), 12);
    // the same columns as without limits, then the two within them
    let plain = run(&with(&["--csv"]));
    for (row, p) in rows
        .iter()
        .zip(String::from_utf8_lossy(&plain.stdout).lines().skip(1))
    {
        assert_eq!(row[..8].join(","), p);
        let most: usize = row[8].parse().unwrap();
        assert!(most <= row[4].parse::<usize>().unwrap());
    }
    // a cell's cuspidality within the limits is classify's (these cells
    // are far from where it changes)
    for row in rows.iter().step_by(5) {
        let c = json(&[
            "classify",
            &row[0],
            &row[1],
            "1",
            "--json",
            "--limits=,-90:90,",
        ]);
        assert_eq!(
            c["cuspidal_within_limits"].as_bool().unwrap(),
            row[9] == "1",
            "{row:?}"
        );
    }
    let j = json(&with(&["--json", "--limits=,-90:90,"]));
    assert_eq!(j["limits"][1], serde_json::json!([-90.0, 90.0]));
    assert!(j["cells"][0]["max_solutions_within_limits"].is_u64());
    assert!(j["boundaries_within_limits"].is_array());
    let o = run(&with(&[
        "--plot",
        "/tmp/ortho3r-map-limits.svg",
        "--limits=,-90:90,",
    ]));
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--plot draws the map without limits"));
}
