//! The `ortho3r` binary from the outside (SPEC §5 contracts).

use ortho3r_core::classify::{distance_to_surfaces, Topology};
use ortho3r_core::kinematics::forward;
use ortho3r_core::Manipulator;
use std::io::Write;
use std::process::{Command, Output, Stdio};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn run_stdin(args: &[&str], input: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

#[test]
fn classify_json_contract() {
    let v = json(&run(&["classify", "2", "1.5", "1", "--json"]));
    assert_eq!(v["surfaces"]["wt"], "WT3");
    assert_eq!(v["surfaces"]["domain"], 2);
    let g = &v["geometry"];
    assert_eq!(g["cusps"], 4);
    assert_eq!(g["nodes"], 0);
    assert_eq!(g["aspects"], 2);
    assert_eq!(g["cavity"], false);
    assert_eq!(g["four_solution_region"], true);
    assert_eq!(g["cusp_points"].as_array().unwrap().len(), 4);
    assert!(g["regions"]["two"].is_number());
}

#[test]
fn indices_json_contract() {
    let v = json(&run(&["indices", "3", "1.7", "1", "--json"]));
    for k in [
        "kinv_mean",
        "kinv_max",
        "prop4",
        "prop2",
        "prop_reachable",
        "vol4",
        "vol2",
        "vol_reachable",
    ] {
        assert!(v[k].is_f64(), "{k}");
    }
    assert!((v["kinv_mean"].as_f64().unwrap() - 0.2289).abs() < 1e-4);
    assert_eq!(v["kinv_max_at"].as_array().unwrap().len(), 2);
}

#[test]
fn ik_solutions_reproduce_the_point() {
    let v = json(&run(&["ik", "2", "1.5", "1", "2", "0.5", "0.3", "--json"]));
    let n = v["count"].as_u64().unwrap();
    assert_eq!(n, 4);
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    for s in v["solutions"].as_array().unwrap() {
        let q: Vec<f64> = s
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_f64().unwrap())
            .collect();
        for a in &q {
            assert!(*a > -std::f64::consts::PI && *a <= std::f64::consts::PI);
        }
        let p = forward(&man, [q[0], q[1], q[2]]);
        assert!((p[0] - 2.0).abs() + (p[1] - 0.5).abs() + (p[2] - 0.3).abs() < 1e-9);
    }
}

#[test]
fn bad_input_exits_2_without_panic() {
    for args in [
        vec!["classify", "2", "abc", "1"],
        vec!["classify", "2", "-1", "1"],
        vec!["indices", "0", "1", "1"],
        vec!["ik", "2", "1.5", "1", "nan", "0", "0"],
        vec!["classify", "2", "1.5"],
        vec!["figure", "fig99", "--out", "/tmp/x.svg"],
        vec!["figure", "fig2", "--out", "/tmp/x.txt"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!err.contains("panicked"), "{err}");
        assert!(!err.is_empty());
    }
}

#[test]
fn csv_batch_has_one_error_per_bad_row() {
    let o = run_stdin(
        &["classify", "--csv", "-"],
        "d3,d4,r2\n2,1.5,1\n1,-1,1\nx,1,1\n3,1.7,1\n",
    );
    assert!(o.status.success());
    let out = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines[0],
        "d3,d4,r2,domain,wt,cusps,nodes,aspects,cavity,four_solution_region,generic,error"
    );
    assert_eq!(lines.len(), 5);
    assert!(lines[1].starts_with("2,1.5,1,2,WT3,4,0,2,0,1,1,") && lines[1].ends_with(','));
    assert!(lines[2].ends_with("d4 must be > 0 (got -1)"));
    assert!(lines[3].contains("not a number"));
    assert!(lines[4].contains("WT3"));
    for l in &lines {
        assert_eq!(l.matches(',').count(), 11, "{l}");
    }
    let o = run_stdin(&["ik", "--csv", "-"], "2,1.5,1,2,0.5,0.3\n2,1.5,1,99,0,0\n");
    let out = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "d3,d4,r2,x,y,z,count,solutions,error");
    assert_eq!(lines[1].split(',').nth(6), Some("4"));
    assert_eq!(lines[1].split(',').nth(7).unwrap().split('|').count(), 4);
    assert_eq!(lines[2].split(',').nth(6), Some("0"));
    let o = run_stdin(&["indices", "--csv", "-"], "3,1.7,1\n-3,1,1\n");
    let out = String::from_utf8(o.stdout).unwrap();
    assert!(out.lines().nth(1).unwrap().starts_with("3,1.7,1,0.2289"));
    assert!(out
        .lines()
        .nth(2)
        .unwrap()
        .ends_with("d3 must be > 0 (got -3)"));
}

/// Issue 3 acceptance: 5,000 random manipulators through `classify --csv`;
/// on every one farther than 0.02 from a surface the computed geometry
/// (cusps, nodes) equals the analytic class.
#[test]
fn csv_5000_random_manipulators_agree_away_from_surfaces() {
    let mut s = 99u64;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64) / ((1u64 << 53) as f64)
    };
    let mut input = String::new();
    let r2s = [0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0];
    for k in 0..5000 {
        let d3 = 0.05 + 4.95 * rnd();
        let d4 = 0.05 + 4.95 * rnd();
        input.push_str(&format!("{d3:.6},{d4:.6},{}\n", r2s[k % r2s.len()]));
    }
    let o = run_stdin(&["classify", "--csv", "-"], &input);
    assert!(o.status.success());
    let out = String::from_utf8(o.stdout).unwrap();
    let (mut far, mut bad) = (0, Vec::new());
    for line in out.lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        let (d3, d4, r2): (f64, f64, f64) = (
            c[0].parse().unwrap(),
            c[1].parse().unwrap(),
            c[2].parse().unwrap(),
        );
        let m = Manipulator::new(d3, d4, r2).unwrap();
        if distance_to_surfaces(&m) <= 0.02 {
            continue;
        }
        far += 1;
        let wt = Topology::from_label(c[4]).unwrap();
        let (cu, no) = wt.cusps_nodes();
        if (c[5].parse::<u32>().unwrap(), c[6].parse::<u32>().unwrap()) != (cu, no) {
            bad.push(line.to_string());
        }
    }
    eprintln!(
        "classify --csv: {far} of 5000 farther than 0.02 from a surface, {} disagree",
        bad.len()
    );
    assert!(far > 4000);
    assert!(bad.is_empty(), "{bad:?}");
}

#[test]
fn figures_are_written() {
    let dir = std::env::temp_dir().join(format!("ortho3r-fig-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, ext) in [
        ("fig2", "svg"),
        ("fig3", "png"),
        ("fig4", "svg"),
        ("fig7", "png"),
    ] {
        let out = dir.join(format!("{name}.{ext}"));
        let o = run(&[
            "figure",
            name,
            "--out",
            out.to_str().unwrap(),
            "--size",
            "800x600",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let bytes = std::fs::read(&out).unwrap();
        if ext == "png" {
            assert_eq!(&bytes[1..4], b"PNG");
        } else {
            let text = String::from_utf8(bytes).unwrap();
            assert!(text.contains("<svg") && text.contains("polyline"));
        }
    }
    // fig2 of another manipulator; a bad one is a typed error
    let out = dir.join("fig2-wt7.svg");
    let o = run(&[
        "figure",
        "fig2",
        "--out",
        out.to_str().unwrap(),
        "--d3",
        "2.491",
        "--d4",
        "4.781",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(std::fs::read_to_string(&out).unwrap().contains("2.491"));
    let o = run(&[
        "figure",
        "fig2",
        "--out",
        out.to_str().unwrap(),
        "--d3",
        "-1",
        "--d4",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["paper", "--json"]);
    let v = json(&o);
    for row in v.as_array().unwrap() {
        assert!(row["diff"].as_f64().unwrap().abs() < 0.015, "{row}");
    }
}

#[test]
fn closed_pipe_is_not_a_panic() {
    // write 3,000 rows into a reader that stops after the first line
    let mut input = String::new();
    for k in 0..3000 {
        input.push_str(&format!("{},1.5,1\n", 0.5 + (k % 40) as f64 * 0.1));
    }
    let mut child = Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(["classify", "--csv", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let mut out = child.stdout.take().unwrap();
    let mut first = [0u8; 16];
    std::io::Read::read_exact(&mut out, &mut first).unwrap();
    drop(out);
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
}
