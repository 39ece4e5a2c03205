//! `ortho3r map`: classes over any two parameters, checked against
//! `ortho3r classify` at sampled cells and against the cells themselves
//! for the traced boundaries.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ortho3r"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn stdout(args: &[&str]) -> String {
    let o = run(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&stdout(args)).unwrap()
}

#[test]
fn a_d3_by_alpha3_map_agrees_with_classify_at_its_cells() {
    let csv = stdout(&[
        "map",
        "--x",
        "d3:1:3",
        "--y",
        "alpha3:80:100",
        "--nx",
        "6",
        "--ny",
        "5",
        "--csv",
    ]);
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("x,y,cusps,nodes,max_solutions,cavity,cuspidal,wt")
    );
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    assert_eq!(rows.len(), 30, "one row per cell");
    // the centres: y ascending, x ascending within a row
    assert_eq!(
        (rows[0][0].as_str(), rows[0][1].as_str()),
        ("1.166666667", "82")
    );
    assert_eq!(
        (rows[29][0].as_str(), rows[29][1].as_str()),
        ("2.833333333", "98")
    );
    let mut family = 0;
    for row in rows.iter().step_by(4) {
        let c = json(&[
            "classify", &row[0], "1.5", "1", "--alpha3", &row[1], "--json",
        ]);
        let g = &c["geometry"];
        if row[1] == "90" {
            // the row on the family: its WT by the closed form
            assert_eq!(c["family"], "orthogonal");
            assert_eq!(row[7], c["surfaces"]["wt"].as_str().unwrap(), "{row:?}");
            family += 1;
            continue;
        }
        assert_eq!(c["family"], "general");
        assert_eq!(row[2], g["cusps"].to_string(), "{row:?}");
        assert_eq!(row[3], g["nodes"].to_string(), "{row:?}");
        assert_eq!(row[4], g["max_solutions"].to_string(), "{row:?}");
        assert_eq!(
            row[5],
            if g["cavity"] == true { "1" } else { "0" },
            "{row:?}"
        );
        assert_eq!(
            row[6],
            if c["cuspidal"] == true { "1" } else { "0" },
            "{row:?}"
        );
        assert_eq!(row[7], "", "no WT outside the family");
    }
    assert!(family > 0, "a sampled cell on the family");
}

#[test]
fn the_familys_plane_carries_the_wt_labels_of_classify() {
    let j = json(&[
        "map", "--x", "d3:0:5", "--y", "d4:0:5", "--nx", "7", "--ny", "6", "--json",
    ]);
    let cells = j["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 42);
    assert_eq!(j["fixed"]["alpha3"], 90.0);
    for c in cells.iter().step_by(5) {
        let (x, y) = (c["x"].to_string(), c["y"].to_string());
        let k = json(&["classify", &x, &y, "1", "--json"]);
        assert_eq!(c["wt"], k["surfaces"]["wt"], "({x}, {y})");
    }
}

#[test]
fn traced_boundaries_lie_between_cells_of_different_classes() {
    let j = json(&[
        "map",
        "--x",
        "d3:0.5:4.5",
        "--y",
        "d4:0.5:4.5",
        "--nx",
        "16",
        "--ny",
        "14",
        "--json",
    ]);
    let (nx, ny) = (16usize, 14usize);
    let cells = j["cells"].as_array().unwrap();
    let key = |c: &serde_json::Value| c["wt"].to_string();
    let (dx, dy) = (4.0 / nx as f64, 4.0 / ny as f64);
    let lines = j["boundaries"].as_array().unwrap();
    assert!(lines.len() >= 3, "{}", lines.len());
    for l in lines {
        for p in l.as_array().unwrap() {
            let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
            // the cells within one cell of the point are not all one class
            let near: Vec<String> = cells
                .iter()
                .filter(|c| {
                    (c["x"].as_f64().unwrap() - x).abs() <= dx * 1.001
                        && (c["y"].as_f64().unwrap() - y).abs() <= dy * 1.001
                })
                .map(key)
                .collect();
            assert!(near.iter().any(|k| *k != near[0]), "({x}, {y}): {near:?}");
        }
    }
    // every change of class between neighbours is on a boundary
    let pts: Vec<(f64, f64)> = lines
        .iter()
        .flat_map(|l| {
            l.as_array()
                .unwrap()
                .iter()
                .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        })
        .collect();
    for jj in 0..ny {
        for i in 0..nx - 1 {
            let (a, b) = (&cells[jj * nx + i], &cells[jj * nx + i + 1]);
            if key(a) != key(b) {
                let mid = (
                    0.5 * (a["x"].as_f64().unwrap() + b["x"].as_f64().unwrap()),
                    a["y"].as_f64().unwrap(),
                );
                assert!(
                    pts.iter()
                        .any(|p| (p.0 - mid.0).abs() < 1e-9 && (p.1 - mid.1).abs() < 1e-9),
                    "{mid:?}"
                );
            }
        }
    }
}

#[test]
fn bad_maps_are_refused_with_a_sentence() {
    for (args, says) in [
        (
            vec!["--x", "theta:0:1", "--y", "d4:0:5", "--csv"],
            "unknown map parameter",
        ),
        (vec!["--x", "d3:0:5", "--y", "d3:0:5", "--csv"], "both d3"),
        (vec!["--x", "d3:5:0", "--y", "d4:0:5", "--csv"], "MIN < MAX"),
        (
            vec!["--x", "d3:-3:1", "--y", "d4:0:5", "--csv"],
            "d3 must be > 0",
        ),
        (
            vec!["--x", "d3:0:5", "--y", "d4:0:5", "--nx", "0", "--csv"],
            "cells",
        ),
        (
            vec!["--x", "d3:0:5", "--y", "d4:0:5", "--plot", "m.pdf"],
            ".svg or .png",
        ),
        (vec!["--x", "d3:0:5", "--y", "d4:0:5"], "--csv"),
    ] {
        let mut a = vec!["map"];
        a.extend(args.iter());
        let o = run(&a);
        assert!(!o.status.success(), "{a:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(says) && e.lines().count() == 1, "{a:?}: {e}");
    }
}

#[test]
fn the_plot_is_written() {
    let dir = std::env::temp_dir().join(format!("ortho3r-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("m.svg");
    let o = stdout(&[
        "map",
        "--x",
        "d3:0:5",
        "--y",
        "d4:0:5",
        "--nx",
        "20",
        "--ny",
        "16",
        "--plot",
        out.to_str().unwrap(),
    ]);
    assert!(o.starts_with("wrote "));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(
        svg.contains("WT3") && svg.contains("d3 / d2"),
        "legend and axis"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_flag_for_a_mapped_parameter_is_refused_and_one_row_maps_have_boundaries() {
    let o = run(&[
        "map", "--x", "d3:1:3", "--y", "d4:1:2", "--d3", "5", "--csv",
    ]);
    assert!(!o.status.success());
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("--d3 fixes a parameter the map runs along")
    );
    let j = json(&[
        "map", "--x", "d3:0.5:3", "--y", "d4:1:2", "--nx", "6", "--ny", "1", "--json",
    ]);
    let cells = j["cells"].as_array().unwrap();
    let changes = (0..5)
        .filter(|&k| cells[k]["wt"] != cells[k + 1]["wt"])
        .count();
    assert!(changes > 0);
    assert_eq!(j["boundaries"].as_array().unwrap().len(), changes);
    // huge twist values are written as they are, never inf (and reduced
    // exactly in degrees for the robot)
    let csv = stdout(&[
        "map",
        "--x",
        "alpha3:1e12:3e12",
        "--y",
        "d4:1:2",
        "--nx",
        "2",
        "--ny",
        "1",
        "--csv",
    ]);
    assert!(!csv.contains("inf") && csv.contains("1.5e12"), "{csv}");
}
