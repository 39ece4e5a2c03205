//! `ortho3r path` from the outside (issue #12 contract), checked against
//! `ortho3r ik` and forward kinematics.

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
    let mut c = Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("binary runs");
    // a process that refuses its arguments may exit before reading
    let _ = c.stdin.take().unwrap().write_all(input.as_bytes());
    c.wait_with_output().unwrap()
}

fn ok(o: &Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn ik(p: [f64; 3]) -> Vec<[f64; 3]> {
    let (x, y, z) = (p[0].to_string(), p[1].to_string(), p[2].to_string());
    let v: serde_json::Value =
        serde_json::from_str(&ok(&run(&["ik", "2", "1.5", "1", &x, &y, &z, "--json"]))).unwrap();
    v["solutions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let a: Vec<f64> = s
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            [a[0], a[1], a[2]]
        })
        .collect()
}

fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    let d = |u: f64, v: f64| {
        let w = (u - v).rem_euclid(std::f64::consts::TAU);
        w.min(std::f64::consts::TAU - w)
    };
    d(a[0], b[0]) + d(a[1], b[1]) + d(a[2], b[2]) < 1e-9
}

#[test]
fn csv_rows_are_ik_solutions_of_their_waypoints() {
    let out = ok(&run(&[
        "path",
        "2",
        "1.5",
        "1",
        "--line",
        "0.5,-2,3,2",
        "--samples",
        "40",
    ]));
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "i,x,y,z,branch,theta1,theta2,theta3,detj,aspect,event"
    );
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let mut per_i = vec![Vec::new(); 40];
    let mut events = std::collections::BTreeSet::new();
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        assert_eq!(f.len(), 11, "{l}");
        let n = |k: usize| f[k].parse::<f64>().unwrap();
        let i: usize = f[0].parse().unwrap();
        let p = [n(1), n(2), n(3)];
        let q = [n(5), n(6), n(7)];
        let fk = forward(&man, q);
        assert!((fk[0] - p[0]).abs() + (fk[1] - p[1]).abs() + (fk[2] - p[2]).abs() < 1e-8);
        let det = ortho3r_core::kinematics::det_j(&man, q[1], q[2]);
        assert!((det - n(8)).abs() < 1e-9 * det.abs().max(1.0));
        events.insert(f[10].to_string());
        per_i[i].push(q);
    }
    // waypoints are 40 evenly spaced points of the line
    for (i, qs) in per_i.iter().enumerate() {
        let t = i as f64 / 39.0;
        let p = [0.5 + t * 2.5, 0.0, -2.0 + t * 4.0];
        let sol = ik(p);
        assert_eq!(qs.len(), sol.len(), "waypoint {i}");
        for s in &sol {
            assert!(
                qs.iter().any(|q| close(*q, *s)),
                "waypoint {i}: {s:?} not tracked"
            );
        }
    }
    for e in ["start", "ok", "singular", "appear"] {
        assert!(
            events.contains(e),
            "no {e} event on a line across the section"
        );
    }
}

#[test]
fn json_summary_and_the_loop_permutation_follow_ik_order() {
    let v: serde_json::Value = serde_json::from_str(&ok(&run(&[
        "path",
        "2",
        "1.5",
        "1",
        "--circle",
        "1.395,-0.49,0.1",
        "--json",
    ])))
    .unwrap();
    assert_eq!(v["closed"], true);
    assert_eq!(v["waypoints"], 200);
    let branches = v["branches"].as_array().unwrap();
    let perm = v["permutation"].as_array().unwrap();
    assert_eq!(perm.len(), branches.len());
    // the start point of the circle: its largest-ρ point
    let start = ik([1.495, 0.0, -0.49]);
    let mut moved = 0;
    for (k, b) in branches.iter().enumerate() {
        for key in ["branch", "start_i", "end_i", "completes", "start", "end"] {
            assert!(b.get(key).is_some(), "branch lacks {key}");
        }
        assert_eq!(b["branch"], k);
        let end: Vec<f64> = b["end"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        match perm[k].as_u64() {
            Some(j) => {
                assert_eq!(b["completes"], true);
                assert!(close([end[0], end[1], end[2]], start[j as usize]));
                if b["start_i"] == 0 && j as usize != k {
                    moved += 1;
                }
            }
            None => assert_eq!(b["completes"], false),
        }
        if b["start_i"] == 0 {
            let s: Vec<f64> = b["start"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            assert!(
                close([s[0], s[1], s[2]], start[k]),
                "branch {k} is not posture {k} of ik"
            );
        }
    }
    assert!(
        moved >= 1,
        "the loop around the cusp changes no posture: {v}"
    );
    assert!(v["verdict"].as_str().unwrap().contains("changes posture"));
}

#[test]
fn csv_input_closes_when_the_last_row_repeats_the_first() {
    let closed = "x,y,z\n2,0,0.5\n2.05,0.05,0.55\n1.97,0.02,0.56\n2,0,0.5\n";
    let v: serde_json::Value = serde_json::from_str(&ok(&run_stdin(
        &["path", "2", "1.5", "1", "--csv", "-", "--json"],
        closed,
    )))
    .unwrap();
    assert_eq!(v["closed"], true);
    assert_eq!(v["waypoints"], 4);
    assert_eq!(v["permutation"], serde_json::json!([0, 1, 2, 3]));
    let open = "X,Y,Z\n2,0,0.5\n2.1,0.3,0.6\n";
    let v: serde_json::Value = serde_json::from_str(&ok(&run_stdin(
        &["path", "2", "1.5", "1", "--csv", "-", "--json"],
        open,
    )))
    .unwrap();
    assert_eq!(v["closed"], false);
    assert_eq!(v["permutation"], serde_json::json!([]));
}

#[test]
fn bad_input_is_one_sentence_and_exit_2() {
    let cases: &[(&[&str], &str, &str)] = &[
        (&["path", "2", "1.5", "1"], "", "required"),
        (
            &["path", "2", "1.5", "1", "--circle", "1,0"],
            "",
            "--circle takes 3",
        ),
        (
            &["path", "2", "1.5", "1", "--circle", "0.1,0,0.5"],
            "",
            "ρ >= 0",
        ),
        (
            &["path", "2", "1.5", "1", "--circle", "1,0,-1"],
            "",
            "radius must be > 0",
        ),
        (
            &["path", "2", "1.5", "1", "--line", "1,0,x,1"],
            "",
            "rho1 = \"x\" is not a number",
        ),
        (
            &[
                "path",
                "2",
                "1.5",
                "1",
                "--line",
                "1,0,2,1",
                "--samples",
                "1",
            ],
            "",
            "--samples",
        ),
        (
            &[
                "path",
                "2",
                "1.5",
                "1",
                "--line",
                "1,0,2,1",
                "--samples",
                "1e9",
            ],
            "",
            "--samples",
        ),
        (
            &["path", "0", "1.5", "1", "--line", "1,0,2,1"],
            "",
            "d3 must be > 0",
        ),
        (
            &["path", "2", "1.5", "1", "--csv", "-"],
            "a,b,c\n1,2,3\n",
            "header x,y,z",
        ),
        (
            &["path", "2", "1.5", "1", "--csv", "-"],
            "x,y,z\n1,2,3\n1,nan?,3\n",
            "row 2",
        ),
        (
            &["path", "2", "1.5", "1", "--csv", "-"],
            "x,y,z\n1,2,3\n",
            "at least 2 waypoints",
        ),
        (&["path", "2", "1.5", "1", "--csv", "-"], "", "empty"),
        (
            &["path", "2", "1.5", "1", "--csv", "-"],
            "x,y,z\n1,0,0\n1,0,inf\n",
            "row 2: z is not a finite number",
        ),
        (
            &["path", "2", "1.5", "1", "--csv", "-"],
            "x,y,z\n1,0,0\n1e9,0,0\n",
            "row 2: x = 1e9 is beyond",
        ),
        (
            &["path", "2", "1.5", "1", "--csv", "-", "--samples", "5"],
            "x,y,z\n",
            "--samples applies",
        ),
        (
            &["path", "2", "1.5", "1", "--csv", "/nonexistent/file.csv"],
            "",
            "cannot read",
        ),
    ];
    for (args, input, msg) in cases {
        let o = run_stdin(args, input);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(msg), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(!err.contains("panicked"));
    }
}

#[test]
fn a_path_that_does_not_move_is_refused_and_a_repeated_first_row_closes() {
    let o = run_stdin(
        &["path", "2", "1.5", "1", "--csv", "-", "--json"],
        "x,y,z\n2,0,0.5\n2,0,0.5\n",
    );
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("the path does not move"), "{e}");
    let v: serde_json::Value = serde_json::from_str(&ok(&run_stdin(
        &["path", "2", "1.5", "1", "--csv", "-", "--json"],
        "x,y,z\n2,0,0.5\n2.05,0.05,0.55\n2,0,0.5\n",
    )))
    .unwrap();
    assert_eq!(v["closed"], true);
}
