//! `ortho3r paper`: every number of the source paper next to ours.

use ortho3r_core::classify::classify;
use ortho3r_core::indices::indices;
use ortho3r_core::topology::geometry;
use ortho3r_core::Manipulator;
use serde_json::json;

struct Row {
    what: String,
    paper: f64,
    ours: f64,
}

fn rows() -> Vec<Row> {
    let mut out = Vec::new();
    let m = Manipulator::new(3.0, 1.7, 1.0).expect("valid");
    let i = indices(&m);
    out.push(Row {
        what: "(3, 1.7, 1) mean K^-1".into(),
        paper: 0.23,
        ours: i.kinv.mean,
    });
    out.push(Row {
        what: "(3, 1.7, 1) max K^-1".into(),
        paper: 0.81,
        ours: i.kinv.max,
    });
    let m = Manipulator::new(4.5, 2.9, 1.0).expect("valid");
    let p = indices(&m).proportions;
    for (w, paper, ours) in [
        ("4-solution ratio", 0.26, p.prop4),
        ("2-solution ratio", 0.48, p.prop2),
        ("reachable ratio", 0.74, p.prop_reachable),
    ] {
        out.push(Row {
            what: format!("(4.5, 2.9, 1) {w}"),
            paper,
            ours,
        });
    }
    let m = Manipulator::new(2.0, 1.5, 1.0).expect("valid");
    let g = geometry(&m);
    for (w, paper, ours) in [
        ("cusps", 4.0, g.cusps as f64),
        ("nodes", 0.0, g.nodes as f64),
        ("aspects", 2.0, g.aspects as f64),
        ("WT index", 3.0, classify(&m).wt.index() as f64),
    ] {
        out.push(Row {
            what: format!("(2, 1.5, 1) {w}"),
            paper,
            ours,
        });
    }
    out
}

/// The table, as text or JSON.
pub fn table(as_json: bool) -> String {
    let rows = rows();
    if as_json {
        let v: Vec<_> = rows
            .iter()
            .map(|r| json!({"what": r.what, "paper": r.paper, "ours": r.ours, "diff": r.ours - r.paper}))
            .collect();
        return format!("{}\n", serde_json::Value::Array(v));
    }
    let mut s = format!(
        "{:<34} {:>8} {:>9} {:>9}\n",
        "quantity", "paper", "ours", "diff"
    );
    for r in rows {
        s.push_str(&format!(
            "{:<34} {:>8.4} {:>9.4} {:>+9.4}\n",
            r.what,
            r.paper,
            r.ours,
            r.ours - r.paper
        ));
    }
    s.push_str("\nThe paper's ratios are area ratios of the quarter section (see README);\nits grid was coarse, ours converge to 1e-3 (areas) and 1e-4 (K^-1).\n");
    s
}
