//! The selection's read-outs: the manipulator, its class and geometry, its
//! indices, whether the analytic class and the geometry agree, the clicked
//! point's inverse solutions.

use super::{fmt4, yes};
use crate::model::state::PageState;

/// `(element id, text)` of the selection's read-outs.
pub fn texts(s: &PageState) -> Vec<(&'static str, String)> {
    if let Some(g) = &s.general {
        return general_texts(s, g);
    }
    let sel = &s.sel;
    let g = &sel.geometry;
    let m = sel.man;
    let agree_text = agreement(s);
    let ik = solutions(s);
    vec![
        ("val-d3", fmt4(m.d3())),
        ("val-d4", fmt4(m.d4())),
        ("val-r2", fmt4(m.r2())),
        ("val-wt", sel.class.wt.label().to_string()),
        ("val-domain", sel.class.domain.to_string()),
        ("val-surface", sel.nearest.to_string()),
        ("val-cusps", g.cusps.to_string()),
        ("val-nodes", g.nodes.to_string()),
        ("val-aspects", g.aspects.to_string()),
        ("val-cavity", yes(g.cavity).to_string()),
        ("val-generic", yes(g.generic).to_string()),
        ("val-axial-void", yes(g.axial_void).to_string()),
        (
            "val-quaternary",
            if g.four_solution_region {
                "quaternary"
            } else {
                "binary"
            }
            .to_string(),
        ),
        (
            "val-triplet",
            format!(
                "({}, {}, {})",
                g.regions.cavities, g.regions.two, g.regions.four
            ),
        ),
        ("val-kinv-mean", fmt4(sel.kinv.mean)),
        ("val-kinv-max", fmt4(sel.kinv.max)),
        ("val-prop4", fmt4(sel.props.prop4)),
        ("val-prop2", fmt4(sel.props.prop2)),
        ("val-prop-reach", fmt4(sel.props.prop_reachable)),
        ("val-vol4", fmt4(sel.props.vol4)),
        ("val-vol2", fmt4(sel.props.vol2)),
        ("val-vol-reach", fmt4(sel.props.vol_reachable)),
        ("val-agree", agree_text),
        ("ik-out", ik),
        ("val-cuspidal", yes(g.cusps > 0).to_string()),
        ("val-cuspidal-limits", within_stops(s)),
    ]
}

/// Whether the robot is cuspidal within its stops: `yes` / `no` (with the
/// posture change found), `—` without stops.
fn within_stops(s: &PageState) -> String {
    match &s.stops {
        None => "— (no stops)".to_string(),
        Some(t) => {
            let n = t.aspects;
            let pieces = format!(" · {n} aspect{} within them", if n == 1 { "" } else { "s" });
            stops_change(t) + &pieces
        }
    }
}

/// Whether a posture change is left within the stops, with the one found.
fn stops_change(t: &crate::model::joint_stops::Stops) -> String {
    match &t.change {
        Some(c) => {
            let deg = |q: [f64; 3]| q.map(|v| format!("{:.1}°", v.to_degrees())).join(", ");
            format!(
                "yes: ({}) to ({}) at ρ = {:.3}, z = {:.3}",
                deg(c.postures[0]),
                deg(c.postures[1]),
                c.point[0].hypot(c.point[1]),
                c.point[2]
            )
        }
        None => "no: every posture change meets a singularity or a stop".to_string(),
    }
}

/// The read-outs of a robot outside the family: what the general analysis
/// found; no WT label, domain or surfaces (they are the family's), and the
/// workspace proportions are not computed for it on the page.
fn general_texts(
    s: &PageState,
    gen: &crate::model::robot_edit::General,
) -> Vec<(&'static str, String)> {
    let g = &gen.scene.geometry;
    let m = s.sel.man;
    let none = || "—".to_string();
    let t = gen.twist;
    vec![
        ("val-d3", fmt4(m.d3())),
        ("val-d4", fmt4(m.d4())),
        ("val-r2", fmt4(m.r2())),
        ("val-wt", none()),
        ("val-domain", none()),
        ("val-surface", none()),
        ("val-cusps", g.cusps.to_string()),
        ("val-nodes", g.nodes.to_string()),
        ("val-aspects", g.aspects.to_string()),
        ("val-cavity", yes(g.cavity).to_string()),
        ("val-generic", yes(g.generic).to_string()),
        // the grid's axial void is not checked for a general robot
        ("val-axial-void", none()),
        (
            "val-quaternary",
            if g.max_solutions >= 4 {
                "quaternary"
            } else {
                "binary"
            }
            .to_string(),
        ),
        (
            "val-triplet",
            format!("({}, {}, {})", g.regions[0], g.regions[1], g.regions[2]),
        ),
        ("val-kinv-mean", fmt4(gen.kinv.mean)),
        ("val-kinv-max", fmt4(gen.kinv.max)),
        ("val-prop4", none()),
        ("val-prop2", none()),
        ("val-prop-reach", none()),
        ("val-vol4", none()),
        ("val-vol2", none()),
        ("val-vol-reach", none()),
        (
            "val-agree",
            format!(
                "a robot outside the orthogonal family (α2 = {}°, α3 = {}°, r3 = {}): its sampled \
                 analysis — no WT label or surfaces (the family's); the map shows the \
                 classes of its neighbours",
                t.alpha2, t.alpha3, t.r3
            ),
        ),
        ("ik-out", solutions(s)),
        ("val-cuspidal", yes(g.cuspidal).to_string()),
        ("val-cuspidal-limits", within_stops(s)),
    ]
}

/// Whether the analytic class and the computed geometry agree, or why the
/// counts are not certain.
fn agreement(s: &PageState) -> String {
    let sel = &s.sel;
    let g = &sel.geometry;
    let m = sel.man;
    let (c, n) = sel.class.wt.cusps_nodes();
    let agree = c as usize == g.cusps && n as usize == g.nodes;
    let near = sel.nearest.near_boundary();
    if near {
        format!(
            "near a boundary ({}): closer than 0.01 % to a surface the cusp and node counts \
             are not certain{}",
            sel.nearest,
            if agree {
                ""
            } else {
                " (the computed geometry differs from the tables)"
            }
        )
    } else if m.r2() == 0.0 {
        "r2 = 0 is non-generic (the singular branches meet): the geometry shown is the limit \
         r2 → 0⁺"
            .to_string()
    } else if agree {
        "surfaces and geometry agree".to_string()
    } else {
        "analytic class and computed geometry differ".to_string()
    }
}

/// The clicked point's inverse solutions, or how to get them.
fn solutions(s: &PageState) -> String {
    match &s.picked {
        Some(p) => {
            let list: Vec<String> = p
                .solutions
                .solutions
                .iter()
                .enumerate()
                .map(|(k, q)| {
                    let out = s.stops.as_ref().is_some_and(|t| !t.limits.holds(*q));
                    format!(
                        "#{}: θ1 = {:.1}°, θ2 = {:.1}°, θ3 = {:.1}°{}",
                        k + 1,
                        q[0].to_degrees(),
                        q[1].to_degrees(),
                        q[2].to_degrees(),
                        if out { " (outside the stops)" } else { "" }
                    )
                })
                .collect();
            let within = s.stops.as_ref().map_or(String::new(), |t| {
                let k = t.count_within(&p.solutions);
                format!(" ({k} within the stops)")
            });
            format!(
                "ρ = {:.3}, z = {:.3}: {} solution{}{within}. {}",
                p.point.0,
                p.point.1,
                p.solutions.count(),
                if p.solutions.count() == 1 { "" } else { "s" },
                list.join("; ")
            )
        }
        None => "Click inside the section to see every inverse solution.".to_string(),
    }
}
