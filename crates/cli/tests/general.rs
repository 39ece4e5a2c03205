//! `--alpha2`, `--alpha3`, `--r3`: any 3R robot on the command line.

use ortho3r_core::general::forward;
use ortho3r_core::Robot;
use std::io::Write;
use std::process::{Command, Output, Stdio};

fn run_stdin(args: &[&str], input: &str) -> String {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    let o = child.wait_with_output().unwrap();
    String::from_utf8(o.stdout).unwrap()
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn the_familys_twists_answer_as_the_family_byte_for_byte() {
    for cmd in [
        vec!["classify", "2", "1.5", "1"],
        vec!["classify", "3", "0.5", "1", "--json"],
        vec!["ik", "2", "1.5", "1", "2.2", "0", "0.3", "--json"],
        vec!["indices", "2", "1.5", "1", "--json"],
    ] {
        let plain = run(&cmd);
        let mut with = cmd.clone();
        with.extend(["--alpha2", "-90", "--alpha3", "90", "--r3", "0"]);
        let twisted = run(&with);
        assert!(plain.status.success() && twisted.status.success());
        assert_eq!(plain.stdout, twisted.stdout, "{cmd:?}");
    }
    let j = json(&["classify", "2", "1.5", "1", "--json"]);
    assert_eq!(j["family"], "orthogonal");
    assert_eq!(j["cuspidal"], true);
    assert_eq!(
        (j["alpha2"].as_f64(), j["alpha3"].as_f64(), j["r3"].as_f64()),
        (Some(-90.0), Some(90.0), Some(0.0))
    );
    assert_eq!(j["surfaces"]["wt"], "WT3");
}

#[test]
fn a_general_robot_is_classified_without_a_wt_label() {
    let j = json(&["classify", "2", "1.5", "1", "--alpha3", "87", "--json"]);
    assert_eq!(j["family"], "general");
    assert!(j["surfaces"]["wt"].is_null());
    assert_eq!(j["alpha3"].as_f64(), Some(87.0));
    let g = &j["geometry"];
    let cusps = g["cusps"].as_u64().unwrap();
    assert_eq!(cusps as usize, g["cusp_points"].as_array().unwrap().len());
    assert_eq!(j["cuspidal"], cusps > 0);
    for key in [
        "nodes",
        "node_points",
        "aspects",
        "regions",
        "four_solution_region",
        "cavity",
        "generic",
    ] {
        assert!(!g[key].is_null(), "geometry.{key}");
    }
    // 3° off the family, (2, 1.5, 1) keeps its 4 cusps and no node
    assert_eq!((cusps, g["nodes"].as_u64()), (4, Some(0)));
    let text =
        String::from_utf8(run(&["classify", "2", "1.5", "1", "--alpha3", "87"]).stdout).unwrap();
    assert!(
        text.contains("cuspidal: yes") && text.contains("no WT label"),
        "{text}"
    );
}

#[test]
fn every_inverse_solution_of_a_general_robot_reaches_the_point() {
    let r = Robot::from_degrees(-75.0, 100.0, 2.0, 1.5, 1.0, 0.2).unwrap();
    let target = forward(&r, [0.4, -0.9, 2.1]);
    let (x, y, z) = (
        target[0].to_string(),
        target[1].to_string(),
        target[2].to_string(),
    );
    let j = json(&[
        "ik", "2", "1.5", "1", &x, &y, &z, "--alpha2", "-75", "--alpha3", "100", "--r3", "0.2",
        "--json",
    ]);
    let sols = j["solutions"].as_array().unwrap();
    assert_eq!(j["count"].as_u64().unwrap() as usize, sols.len());
    assert!(sols.len() >= 2);
    for s in sols {
        let q: Vec<f64> = s
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let p = forward(&r, [q[0], q[1], q[2]]);
        assert!(
            (0..3).all(|i| (p[i] - target[i]).abs() < 1e-9 * 5.7),
            "{q:?}"
        );
    }
}

#[test]
fn the_indices_of_a_general_robot_are_near_the_familys_for_a_small_twist() {
    let f = json(&["indices", "2", "1.5", "1", "--json"]);
    let g = json(&["indices", "2", "1.5", "1", "--alpha3", "89.5", "--json"]);
    assert_eq!(g["family"], "general");
    for key in [
        "kinv_mean",
        "kinv_max",
        "prop4",
        "prop2",
        "vol4",
        "vol_reachable",
    ] {
        let (a, b) = (f[key].as_f64().unwrap(), g[key].as_f64().unwrap());
        assert!((a - b).abs() < 0.02, "{key}: {a} vs {b}");
    }
}

#[test]
fn what_is_not_valid_says_so() {
    let o = run(&["classify", "2", "1.5", "1", "--alpha2", "0.5"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("axes 1 and 2"));
    let o = run(&["classify", "--csv", "-", "--r3", "0.1"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("give them as columns alpha2, alpha3, r3"));
}

#[test]
fn csv_batches_take_the_robot_columns_in_any_order_and_echo_them() {
    let out = run_stdin(
        &["classify", "--csv", "-"],
        "d3,d4,r2,r3,alpha3\n2,1.5,1,0,90\n2,1.5,1,0,87\n2,1.5,1,0,x\n",
    );
    let rows: Vec<Vec<&str>> = out.lines().map(|l| l.split(',').collect()).collect();
    let head = &rows[0];
    assert_eq!(&head[head.len() - 2..], ["r3", "alpha3"]);
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    // the family's row is the family's, echoing its columns
    assert_eq!(rows[1][col("wt")], "WT3");
    assert_eq!((rows[1][col("r3")], rows[1][col("alpha3")]), ("0", "90"));
    // a twisted one: the general counts, no WT
    assert_eq!(
        (
            rows[2][col("wt")],
            rows[2][col("cusps")],
            rows[2][col("nodes")]
        ),
        ("", "4", "0")
    );
    assert_eq!(rows[2][col("alpha3")], "87");
    // a bad value: its own error, the columns echoed
    assert!(rows[3][col("error")].contains("alpha3"), "{:?}", rows[3]);
    // ik: the same solutions as the command line
    let csv = run_stdin(
        &["ik", "--csv", "-"],
        "d3,d4,r2,x,y,z,alpha2\n2,1.5,1,2.2,0,0.3,-80\n",
    );
    let line: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
    let j = json(&[
        "ik", "2", "1.5", "1", "2.2", "0", "0.3", "--alpha2", "-80", "--json",
    ]);
    assert_eq!(line[6], j["count"].to_string());
    // an unknown extra column is refused in the header
    let o = Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(["classify", "--csv", "-"])
        .stdin(Stdio::piped())
        .stderr(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut o = o;
    let _ = o
        .stdin
        .take()
        .unwrap()
        .write_all(b"d3,d4,r2,beta\n1,1,1,1\n");
    let o = o.wait_with_output().unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains("any of alpha2, alpha3, r3 may follow it"));
}

#[test]
fn path_follows_a_twisted_robot_and_the_family_flags_change_nothing() {
    let circle = ["--circle", "1.40,-0.5074,0.2"];
    let mut plain = vec!["path", "2", "1.5", "1"];
    plain.extend(circle);
    let mut fam = plain.clone();
    fam.extend(["--alpha2", "-90", "--alpha3", "90", "--r3", "0"]);
    let (a, b) = (run(&plain), run(&fam));
    assert!(a.status.success() && b.status.success());
    assert_eq!(a.stdout, b.stdout, "the family's twists: the same rows");
    // α3 = 87°: the loop about a cusp exchanges postures
    let mut tw = plain.clone();
    tw.extend(["--alpha3", "87", "--r3", "0.05", "--json"]);
    let j = json(&tw);
    assert!(
        j["verdict"].as_str().unwrap().contains("changes posture"),
        "{j}"
    );
    let r = Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.05).unwrap();
    // every start and end posture reaches its waypoint (the circle's first)
    let p0 = [1.6, 0.0, -0.5074];
    for b in j["branches"].as_array().unwrap() {
        if b["start_i"] == 0 {
            let q: Vec<f64> = b["start"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let f = forward(&r, [q[0], q[1], q[2]]);
            assert!((0..3).all(|k| (f[k] - p0[k]).abs() < 1e-8), "{f:?}");
        }
    }
    let mut plot = plain.clone();
    plot.extend(["--alpha3", "87", "--plot", "x.svg"]);
    let o = run(&plot);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("family's robots only"));
}

#[test]
fn fig2_draws_a_twisted_robot_with_its_findings() {
    let dir = std::env::temp_dir().join(format!("ortho3r-fig2g-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("f.svg");
    let args = [
        "figure",
        "fig2",
        "--out",
        out.to_str().unwrap(),
        "--alpha3",
        "87",
    ];
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&out).unwrap();
    let c = json(&["classify", "2", "1.5", "1", "--alpha3", "87", "--json"]);
    let says = format!(
        "cuspidal, {} cusps, {} nodes",
        c["geometry"]["cusps"], c["geometry"]["nodes"]
    );
    assert!(
        svg.contains(&says),
        "the title says what classify says: {says}"
    );
    assert!(svg.contains("θ2 (°)") && svg.contains("ρ / d2"));
    // the family's fig2 and the path figure keep both panels in an SVG
    // (a panel presenting the SVG document lost the second one)
    let o = run(&["figure", "fig2", "--out", out.to_str().unwrap()]);
    assert!(o.status.success());
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(
        svg.contains("θ2 (deg)") && svg.contains("ρ / d2"),
        "both panels of fig2"
    );
    let o = run(&[
        "path",
        "2",
        "1.5",
        "1",
        "--circle",
        "1.3555,-0.5047,0.4",
        "--json",
        "--plot",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(
        svg.contains("θ2 (deg)") && svg.contains("ρ / d2"),
        "both panels of the path figure"
    );
    // the twists choose fig2's robot only
    let o = run(&[
        "figure",
        "fig4",
        "--out",
        out.to_str().unwrap(),
        "--alpha3",
        "87",
    ]);
    assert!(!o.status.success());
    let _ = std::fs::remove_dir_all(&dir);
}
