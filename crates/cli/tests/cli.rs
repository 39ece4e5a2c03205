//! The `ortho3r` binary from the outside (docs/interfaces.md contracts).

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
    // the binary may refuse its arguments and exit before reading: a closed
    // pipe here is not the test's concern
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    child.wait_with_output().unwrap()
}

fn run_stdin_bytes(args: &[&str], input: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let _ = child.stdin.take().unwrap().write_all(input);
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
        vec!["figure", "fig3", "--out", "/nonexistent-dir/x.svg"],
        vec!["classify", "-1e-3", "1", "1"],
        vec!["classify", "2", "-inf", "1"],
        vec!["classify", "101", "1", "1"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!err.contains("panicked"), "{err}");
        assert!(!err.is_empty());
        // sentences, not debug dumps or parser noise
        assert!(
            !err.contains("Os {") && !err.contains("unexpected argument"),
            "{err}"
        );
    }
    // the messages of the issue
    let msg = |args: &[&str]| String::from_utf8_lossy(&run(args).stderr).to_string();
    assert_eq!(
        msg(&["classify", "-1e-3", "1", "1"]),
        "ortho3r: d3 must be > 0 (got -0.001)\n"
    );
    assert!(msg(&["figure", "fig3", "--out", "/nonexistent-dir/x.svg"])
        .starts_with("ortho3r: cannot write /nonexistent-dir/x.svg: No such file"));
    assert!(msg(&["classify", "1,5", "1", "1"]).contains("use a decimal point"));
    assert!(
        msg(&["classify", "101", "1", "1"]).contains("outside the validated range [0.001, 100]")
    );
}

fn csv_rows(o: &Output) -> Vec<csv::StringRecord> {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(&o.stdout[..])
        .records()
        .map(|r| r.unwrap())
        .collect()
}

#[test]
fn csv_batch_has_one_error_per_bad_row() {
    let o = run_stdin(
        &["classify", "--csv", "-"],
        "d3,d4,r2\n2,1.5,1\n1,-1,1\nx,1,1\n3,1.7,1\n",
    );
    let rows = csv_rows(&o);
    assert_eq!(
        rows[0].iter().collect::<Vec<_>>().join(","),
        "d3,d4,r2,domain,wt,cusps,nodes,aspects,cavity,four_solution_region,generic,error,\
         nearest_surface,surface_distance,near_boundary,surface_offset,axial_void"
    );
    assert_eq!(rows.len(), 5);
    assert_eq!(
        &rows[1].iter().take(12).collect::<Vec<_>>().join(","),
        "2,1.5,1,2,WT3,4,0,2,0,1,1,"
    );
    assert_eq!(&rows[1][12], "E2");
    assert_eq!(&rows[2][11], "row 2: d4 must be > 0 (got -1)");
    assert!(rows[3][11].contains("not a number"));
    assert_eq!(&rows[4][4], "WT3");
    for r in &rows {
        assert_eq!(r.len(), 17, "{r:?}");
    }
    let o = run_stdin(
        &["ik", "--csv", "-"],
        "d3,d4,r2,x,y,z\n2,1.5,1,2,0.5,0.3\n2,1.5,1,99,0,0\n0.5,2,1,0,0,-1.9955076566049248\n",
    );
    let rows = csv_rows(&o);
    assert_eq!(
        rows[0].iter().collect::<Vec<_>>().join(","),
        "d3,d4,r2,x,y,z,count,solutions,error,degenerate"
    );
    assert_eq!(&rows[1][6], "4");
    assert_eq!(rows[1][7].split('|').count(), 4);
    // the angles with the shortest decimals that read back the same, as
    // `ik --json` prints them
    let j = json(&run(&["ik", "2", "1.5", "1", "2", "0.5", "0.3", "--json"]));
    let first: Vec<String> = j["solutions"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| format!("{}", v.as_f64().unwrap()))
        .collect();
    assert_eq!(rows[1][7].split('|').next().unwrap(), first.join(";"));
    assert_eq!(&rows[2][6], "0");
    assert_eq!(&rows[3][6], "1");
    assert!(rows[3][9].contains("axis 1") && rows[3][9].contains("theta1 is free"));
    let o = run_stdin(&["indices", "--csv", "-"], "d3,d4,r2\n3,1.7,1\n-3,1,1\n");
    let rows = csv_rows(&o);
    assert!(rows[1][3].starts_with("0.2289"));
    assert_eq!(&rows[2][11], "row 2: d3 must be > 0 (got -3)");
}

/// The CSV rules (docs/cli.md): quotes, CRLF / CR / LF, a UTF-8 BOM, spaces,
/// comments and blank lines; a required header; bad bytes in one row only.
#[test]
fn csv_reader_follows_the_rules() {
    let mut input = b"\xef\xbb\xbfd3, D4 ,r2\r\n".to_vec();
    input.extend_from_slice(b"\"2\",\"1.5\",\"1\"\r\n");
    input.extend_from_slice(b"# a comment\n\n");
    input.extend_from_slice(b"3,1.7,1\r");
    input.extend_from_slice(b"2\xff,1.5,1\n");
    input.extend_from_slice(b"d3,1.5,1\n");
    input.extend_from_slice(b" 4.5 , 2.9 , 1 \n");
    let o = run_stdin_bytes(&["classify", "--csv", "-"], &input);
    let rows = csv_rows(&o);
    let wt: Vec<&str> = rows.iter().skip(1).map(|r| &r[4]).collect();
    assert_eq!(wt, ["WT3", "WT3", "", "", "WT3"], "{rows:?}");
    assert!(rows[3][11].contains("not valid UTF-8"), "{rows:?}");
    // a data row starting with "d3" is a row (with an error), not dropped
    assert!(
        rows[4][11].contains("d3 = \"d3\" is not a number"),
        "{rows:?}"
    );
    // no header, a wrong header, an empty input: one exact error, exit 2
    for (input, needle) in [
        (
            "2,1.5,1\n",
            "the first row must be the header d3,d4,r2 (got \"2,1.5,1\")",
        ),
        (
            "d3,d4\n2,1.5\n",
            "the first row must be the header d3,d4,r2 (got \"d3,d4\")",
        ),
        ("", "the input is empty"),
    ] {
        let o = run_stdin(&["classify", "--csv", "-"], input);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            String::from_utf8_lossy(&o.stderr).contains(needle),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let o = run_stdin(&["ik", "--csv", "-"], "d3,d4,r2\n");
    assert!(String::from_utf8_lossy(&o.stderr).contains("d3,d4,r2,x,y,z"));
    // conflicting flags are refused
    for args in [
        vec!["classify", "2", "1.5", "1", "--csv", "-"],
        vec!["classify", "--csv", "-", "--json"],
    ] {
        let o = run_stdin(&args, "d3,d4,r2\n2,1.5,1\n");
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("cannot be used with"));
    }
}

/// A few rows and a pause: they are answered before the input ends (the
/// writer does not wait for a full chunk).
#[test]
fn csv_batch_answers_a_paused_input() {
    use std::io::{BufRead, BufReader};
    let mut child = Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(["ik", "--csv", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let mut out = BufReader::new(child.stdout.take().unwrap());
    stdin
        .write_all(b"d3,d4,r2,x,y,z\n2,1.5,1,2,0.5,0.3\n")
        .unwrap();
    stdin.flush().unwrap();
    let mut line = String::new();
    out.read_line(&mut line).unwrap();
    line.clear();
    // stdin stays open: the row must come anyway
    out.read_line(&mut line).unwrap();
    assert!(line.starts_with("2,1.5,1,2,0.5,0.3,4,"), "{line}");
    drop(stdin);
    assert!(child.wait().unwrap().success());
}

/// Results come out while the input is still being written (streaming):
/// the first rows are read back before stdin is closed.
#[test]
fn csv_batch_streams() {
    use std::io::{BufRead, BufReader};
    let mut child = Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(["classify", "--csv", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let mut out = BufReader::new(child.stdout.take().unwrap());
    stdin.write_all(b"d3,d4,r2\n").unwrap();
    // more than one chunk, then wait for output without closing stdin
    for k in 0..600 {
        writeln!(stdin, "{},1.5,1", 0.5 + (k % 40) as f64 * 0.1).unwrap();
    }
    stdin.flush().unwrap();
    let mut line = String::new();
    out.read_line(&mut line).unwrap();
    assert!(line.starts_with("d3,d4,r2,domain"));
    line.clear();
    out.read_line(&mut line).unwrap();
    assert!(line.starts_with("0.5,1.5,1,"), "{line}");
    drop(stdin);
    let rest: Vec<String> = out.lines().map(|l| l.unwrap()).collect();
    assert_eq!(rest.len(), 599);
    assert!(child.wait().unwrap().success());
}

/// Issue 3 acceptance: 5,000 random manipulators through `classify --csv`;
/// on every one farther than 0.02 from a surface the computed geometry
/// (cusps, nodes) equals the analytic class.
#[test]
fn csv_5000_random_manipulators_agree_away_from_surfaces() {
    let mut rng = ortho3r_testkit::rng(99);
    let mut rnd = || rng.unit();
    let mut input = String::from("d3,d4,r2\n");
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
    let mut input = String::from("d3,d4,r2\n");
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
