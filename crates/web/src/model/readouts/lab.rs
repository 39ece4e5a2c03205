//! The path lab's texts: the verdict, one line per branch, the compare
//! button.

use crate::model::state::PageState;

/// `(element id, text)` of the path lab.
pub fn texts(s: &PageState) -> Vec<(&'static str, String)> {
    vec![
        ("path-verdict", path_verdict(s)),
        ("path-branches", path_branches(s)),
        ("path-msg", s.lab.message.clone()),
        ("path-compare", path_compare_label(s)),
        ("section-path", section_path(s)),
    ]
}

/// Under the section, where the path is drawn: the verdict's key fact
/// (the lab's panel, with every branch, may be a screen away).
fn section_path(s: &PageState) -> String {
    match &s.lab.tracked {
        Some((_, t)) => {
            let v = t.verdict();
            let mut key = v.split("; ").next().unwrap_or_default().to_string();
            if !key.is_empty() {
                key[..1].make_ascii_uppercase();
            }
            format!("Path: {key}. Every branch in the path lab ↓")
        }
        None => String::new(),
    }
}

/// The lab's verdict, or how to start.
fn path_verdict(s: &PageState) -> String {
    match &s.lab.tracked {
        Some((p, t)) => {
            let mut v = t.verdict();
            v[..1].make_ascii_uppercase();
            format!(
                "{v}. ({} path, {} waypoints, {} branch{})",
                if p.is_closed() { "closed" } else { "open" },
                t.waypoints,
                t.branches.len(),
                if t.branches.len() == 1 { "" } else { "es" }
            )
        }
        None => {
            "Pick a preset, type points, or tick “draw a path” and click on the section.".into()
        }
    }
}

/// One line per branch: where it starts, how it ends, what it returns as.
fn path_branches(s: &PageState) -> String {
    let Some((_, t)) = &s.lab.tracked else {
        return String::new();
    };
    t.branches
        .iter()
        .map(|b| {
            let start = if b.start_i == 0 {
                format!("posture #{}", b.branch + 1)
            } else {
                format!(
                    "branch #{} (appears at waypoint {})",
                    b.branch + 1,
                    b.start_i
                )
            };
            let q = b.start;
            let angles = format!(
                "θ1 = {:.1}°, θ2 = {:.1}°, θ3 = {:.1}°",
                q[0].to_degrees(),
                q[1].to_degrees(),
                q[2].to_degrees()
            );
            let end = if let Some(p) = b.singular_at {
                format!(
                    "meets a singularity after waypoint {} at (ρ, z) = ({:.3}, {:.3})",
                    b.end_i,
                    p[0].hypot(p[1]),
                    p[2]
                )
            } else if let Some(p) = b.limit_at {
                format!(
                    "stops at a joint stop after waypoint {} at (ρ, z) = ({:.3}, {:.3})",
                    b.end_i,
                    p[0].hypot(p[1]),
                    p[2]
                )
            } else if t.closed && b.start_i > 0 {
                // born on the way: it does not go all the way round
                match t.permutation.get(b.branch).copied().flatten() {
                    Some(j) => format!("reaches the start point again as posture #{}", j + 1),
                    None => "reaches the end".to_string(),
                }
            } else if t.closed {
                match t.permutation.get(b.branch).copied().flatten() {
                    Some(j) if j == b.branch => "goes round and returns as itself".to_string(),
                    Some(j) => format!("goes round and returns as posture #{}", j + 1),
                    None => "goes round".to_string(),
                }
            } else {
                "follows the whole path".to_string()
            };
            format!(
                "{}{start} ({angles}): {end}",
                if b.branch == s.lab.chosen { "▶ " } else { "" }
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The compare button: to the nearest non-cuspidal manipulator, or back.
fn path_compare_label(s: &PageState) -> String {
    let m = s.man();
    match s.lab.compared_from {
        Some((from, to)) if to == (m.d3(), m.d4(), m.r2()) => {
            format!("Back to ({}, {}, {})", from.0, from.1, from.2)
        }
        _ => "Compare with a non-cuspidal manipulator".into(),
    }
}
