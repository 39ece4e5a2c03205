//! The text of every read-out, message and hover line, from the state (pure:
//! the DOM layer only copies it into the page).

use crate::state::PageState;

fn fmt4(v: f64) -> String {
    format!("{v:.4}")
}

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

/// The overlay's status line: its progress, or why there is none.
pub fn overlay_status(s: &PageState) -> String {
    match (&s.overlay, s.overlay_choice) {
        (Some(o), _) => o.status(),
        // chosen but not computable: said where the map's progress goes
        (None, Some(_)) if !s.workers_available() => crate::state::NO_WORKERS.to_string(),
        _ => String::new(),
    }
}

/// `(element id, text)` of every read-out and message.
pub fn texts(s: &PageState) -> Vec<(&'static str, String)> {
    let sel = &s.sel;
    let g = &sel.geometry;
    let m = sel.man;
    let (c, n) = sel.class.wt.cusps_nodes();
    let agree = c as usize == g.cusps && n as usize == g.nodes;
    let near = sel.nearest.near_boundary();
    let agree_text = if near {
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
    };
    let ik = match &s.picked {
        Some(p) => {
            let list: Vec<String> = p
                .solutions
                .solutions
                .iter()
                .enumerate()
                .map(|(k, q)| {
                    format!(
                        "#{}: θ1 = {:.1}°, θ2 = {:.1}°, θ3 = {:.1}°",
                        k + 1,
                        q[0].to_degrees(),
                        q[1].to_degrees(),
                        q[2].to_degrees()
                    )
                })
                .collect();
            format!(
                "ρ = {:.3}, z = {:.3}: {} solution{}. {}",
                p.point.0,
                p.point.1,
                p.solutions.count(),
                if p.solutions.count() == 1 { "" } else { "s" },
                list.join("; ")
            )
        }
        None => "Click inside the section to see every inverse solution.".to_string(),
    };
    let overlay = overlay_status(s);
    let (overlay_name, overlay_max) = match &s.overlay {
        Some(o) => (
            o.plan.index.label().to_string(),
            // the top of the scale is the largest value so far: none yet
            // before the first values arrive
            if s.overlay_scale_known() {
                format!("{:.3}", s.overlay_range().1)
            } else {
                "…".to_string()
            },
        ),
        None => (String::new(), String::new()),
    };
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
        ("error", s.error.clone()),
        ("posture-msg", s.posture_msg.clone()),
        ("ik-out", ik),
        ("overlay-status", overlay),
        ("overlay-name", overlay_name),
        ("overlay-max", overlay_max),
        ("hover", s.hover[0].clone()),
        ("section-hover", s.hover[1].clone()),
        ("joint-hover", s.hover[2].clone()),
        (
            "design-status",
            s.design.as_ref().map(|d| d.status()).unwrap_or_default(),
        ),
        ("design-error", s.design_error.clone()),
        ("design-hover", design_hover(s)),
        ("path-verdict", path_verdict(s)),
        ("map-note", s.map_note()),
        (
            "tour-title",
            s.tour
                .map(|k| crate::tour::STEPS[k].title.to_string())
                .unwrap_or_default(),
        ),
        (
            "tour-text",
            s.tour
                .map(|k| crate::tour::STEPS[k].text.to_string())
                .unwrap_or_default(),
        ),
        (
            "tour-count",
            s.tour
                .map(|k| format!("step {} of {}", k + 1, crate::tour::STEPS.len()))
                .unwrap_or_default(),
        ),
        ("path-branches", path_branches(s)),
        ("path-msg", s.lab.message.clone()),
        ("path-compare", path_compare_label(s)),
    ]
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

/// The values of the front design under the pointer (or selected).
fn design_hover(s: &PageState) -> String {
    let Some(d) = &s.design else {
        return String::new();
    };
    let Some(r) = s
        .design_hover
        .or(s.design_selected)
        .and_then(|k| d.front.get(k))
    else {
        return "Hover over the front to read a design; click to select it.".into();
    };
    let e = &r.eval;
    let goals: Vec<String> = d
        .search
        .query
        .goals
        .iter()
        .map(|g| format!("{} = {:.4}", g.objective.name(), e.value(g.objective)))
        .collect();
    format!(
        "d3 = {:.4}, d4 = {:.4}, r2 = {:.4}: {}{}, {}{}",
        e.d3,
        e.d4,
        e.r2,
        e.wt.label(),
        if e.cuspidal { " (cuspidal)" } else { "" },
        goals.join(", "),
        if r.on_bound.is_empty() {
            String::new()
        } else {
            format!(" — on the box's {} (widen the box?)", r.on_bound.join(", "))
        }
    )
}

/// The text alternative of each canvas: what it shows now.
pub fn canvas_labels(s: &PageState) -> Vec<(&'static str, String)> {
    let m = s.man();
    let g = &s.sel.geometry;
    let wt = s.sel.class.wt.label();
    let w = s.window;
    let colours = s
        .overlay
        .as_ref()
        .map(|o| format!("iso-values of {}", o.plan.index.label()))
        .unwrap_or_else(|| "the nine workspace topologies".into());
    let picked = match &s.picked {
        Some(p) => format!(
            " The picked point (ρ, z) = ({:.3}, {:.3}) has {} inverse solution{}.",
            p.point.0,
            p.point.1,
            p.solutions.count(),
            if p.solutions.count() == 1 { "" } else { "s" }
        ),
        None => String::new(),
    };
    let k = &s.sel.kinv;
    vec![
        (
            "param-map",
            format!(
                "Parameter plane for r2 = {}, d3 from {} to {}, d4 from {} to {}, coloured by {colours}, \
                 with the seven classification curves. The selected manipulator ({}, {}) has topology \
                 {wt}. Arrow keys move it, Shift for larger steps.",
                m.r2(),
                w.d3.0,
                w.d3.1,
                w.d4.0,
                w.d4.1,
                m.d3(),
                m.d4()
            ),
        ),
        (
            "section",
            format!(
                "Workspace half-section of ({}, {}, {}): {} cusps, {} nodes, regions (cavities, \
                 2-solution, 4-solution) = ({}, {}, {}), ρmax = {:.3}.{picked} Arrow keys move the \
                 picked point and list its solutions.",
                m.d3(),
                m.d4(),
                m.r2(),
                g.cusps,
                g.nodes,
                g.regions.cavities,
                g.regions.two,
                g.regions.four,
                m.rho_max()
            ),
        ),
        (
            "joint-space",
            format!(
                "Joint space (θ2, θ3) of ({}, {}, {}): the singular curves S1 and S2 cut it into {} \
                 aspects; max K⁻¹ = {:.4} at θ2 = {:.1}°, θ3 = {:.1}°. Arrow keys move a read-out cursor.",
                m.d3(),
                m.d4(),
                m.r2(),
                g.aspects,
                k.max,
                k.max_at[0].to_degrees(),
                k.max_at[1].to_degrees()
            ),
        ),
        (
            "arm",
            format!(
                "The arm ({}, {}, {}) in an oblique view, axis 1 vertical: {} posture{} shown.",
                m.d3(),
                m.d4(),
                m.r2(),
                s.postures().len().max(1),
                if s.postures().len() > 1 { "s" } else { "" }
            ),
        ),
    ]
}

/// The read-outs of the report: `(id, label)`.
pub const REPORT_ROWS: [(&str, &str); 22] = [
    ("val-d3", "d3"),
    ("val-d4", "d4"),
    ("val-r2", "r2"),
    ("val-wt", "topology"),
    ("val-domain", "domain"),
    ("val-generic", "generic"),
    ("val-surface", "nearest surface"),
    ("val-cusps", "cusps"),
    ("val-nodes", "nodes"),
    ("val-aspects", "aspects"),
    ("val-cavity", "toroidal cavity"),
    ("val-quaternary", "solutions"),
    ("val-triplet", "regions (cav, 2, 4)"),
    ("val-kinv-mean", "mean K⁻¹"),
    ("val-kinv-max", "max K⁻¹"),
    ("val-axial-void", "axial void"),
    ("val-prop4", "area 4 sol. (paper)"),
    ("val-prop2", "area 2 sol. (paper)"),
    ("val-prop-reach", "area reachable"),
    ("val-vol4", "volume 4 sol."),
    ("val-vol2", "volume 2 sol."),
    ("val-vol-reach", "volume reachable"),
];

fn escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The report of a state as one self-contained HTML document: every
/// read-out, the panels (SVG documents given), the arm (a PNG data URL),
/// the URL of the state and the date.
pub fn report_html(
    s: &PageState,
    panels: &[(crate::panels::Panel, String)],
    arm_png: &str,
    url: &str,
    date: &str,
) -> String {
    let m = s.man();
    let t: std::collections::HashMap<_, _> = texts(s).into_iter().collect();
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">");
    h.push_str(&format!(
        "<title>ortho3r report ({}, {}, {})</title>",
        m.d3(),
        m.d4(),
        m.r2()
    ));
    h.push_str("<style>body{font-family:system-ui,sans-serif;margin:1.5rem;color:#222}table{border-collapse:collapse}th{text-align:right;font-weight:normal;color:#555;padding:2px 8px}td{font-weight:600;padding:2px 8px}figure{display:inline-block;margin:0 1rem 1rem 0;vertical-align:top}figcaption{font-size:0.9rem;color:#555}</style></head><body>");
    h.push_str(&format!(
        "<h1>ortho3r report: (d3, d4, r2) = ({}, {}, {})</h1>",
        m.d3(),
        m.d4(),
        m.r2()
    ));
    h.push_str(&format!(
        "<p>Made on {} from <a href=\"{}\">{}</a> (the link restores this state).</p>",
        escape(date),
        escape(url),
        escape(url)
    ));
    h.push_str("<h2>Read-outs</h2><table>");
    for (id, label) in REPORT_ROWS {
        h.push_str(&format!(
            "<tr><th>{}</th><td id=\"{id}\">{}</td></tr>",
            escape(label),
            escape(t.get(id).map(String::as_str).unwrap_or(""))
        ));
    }
    h.push_str("</table>");
    h.push_str(&format!("<p>{}.</p>", escape(&t["val-agree"])));
    if s.picked.is_some() {
        h.push_str(&format!("<p>{}</p>", escape(&t["ik-out"])));
    }
    if s.lab.tracked.is_some() {
        h.push_str(&format!(
            "<h2>Path lab</h2><p>{}</p><p style=\"white-space:pre-line\">{}</p>",
            escape(&t["path-verdict"]),
            escape(&t["path-branches"])
        ));
    }
    h.push_str("<h2>Panels</h2>");
    for (p, svg) in panels {
        let caption = match p {
            crate::panels::Panel::Map => "Parameter plane (d3, d4) for the current r2",
            crate::panels::Panel::Section => "Workspace half-section (ρ, z)",
            crate::panels::Panel::Joint => "Joint space (θ2, θ3)",
            _ => "",
        };
        h.push_str(&format!(
            "<figure>{svg}<figcaption>{caption}</figcaption></figure>"
        ));
    }
    if !arm_png.is_empty() {
        h.push_str(&format!(
            "<figure><img alt=\"the arm\" src=\"{arm_png}\"><figcaption>The arm</figcaption></figure>"
        ));
    }
    h.push_str("</body></html>\n");
    h
}

/// The read-outs as CSV (`quantity,value`, one row each, the manipulator's
/// lengths first, then the clicked point's solutions and the URL state),
/// for a spreadsheet.
pub fn readouts_csv(s: &PageState) -> String {
    let t: std::collections::HashMap<_, _> = texts(s).into_iter().collect();
    let q = |v: &str| {
        if v.contains([',', '"', '\n']) {
            format!("\"{}\"", v.replace('"', "\"\""))
        } else {
            v.to_string()
        }
    };
    let mut out = String::from("quantity,value\n");
    for (id, label) in REPORT_ROWS {
        out.push_str(&format!(
            "{},{}\n",
            q(label),
            q(t.get(id).map(String::as_str).unwrap_or(""))
        ));
    }
    if let Some(p) = &s.picked {
        out.push_str(&format!(
            "picked rho,{}\npicked z,{}\n",
            p.point.0, p.point.1
        ));
        for (k, sol) in p.solutions.solutions.iter().enumerate() {
            out.push_str(&format!(
                "{},{}\n",
                q(&format!("posture {} (theta1 theta2 theta3, deg)", k + 1)),
                q(&format!(
                    "{:.4} {:.4} {:.4}",
                    sol[0].to_degrees(),
                    sol[1].to_degrees(),
                    sol[2].to_degrees()
                ))
            ));
        }
    }
    out.push_str(&format!("state,{}\n", q(&s.hash())));
    out
}

/// Ids that carry the `near-boundary` class when the manipulator is closer
/// than the certain-count margin to a surface.
pub const NEAR_BOUNDARY_IDS: [&str; 4] = ["val-cusps", "val-nodes", "val-wt", "val-surface"];

/// The values the input fields show for the selection.
pub fn inputs(s: &PageState) -> Vec<(&'static str, String)> {
    let m = s.man();
    vec![
        ("d3-input", fmt4(m.d3())),
        ("d4-input", fmt4(m.d4())),
        ("r2-input", fmt4(m.r2())),
        ("r2-slider", fmt4(m.r2().min(4.0))),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{update, Msg};

    #[test]
    fn readouts_of_the_reference_manipulator() {
        let s = PageState::new(0);
        let t: std::collections::HashMap<_, _> = texts(&s).into_iter().collect();
        assert_eq!(t["val-wt"], "WT3");
        assert_eq!(t["val-cusps"], "4");
        assert_eq!(t["val-surface"], "25.0 % below E2");
        assert_eq!(t["val-agree"], "surfaces and geometry agree");
        assert_eq!(t["error"], "");
        assert!(t["ik-out"].starts_with("Click inside"));
    }

    #[test]
    fn the_report_holds_every_read_out_the_link_and_the_panels() {
        let mut s = PageState::new(0);
        update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
        let svg =
            crate::panels::svg_with_legend(crate::panels::Panel::Section, &s, 340, 620).unwrap();
        let h = report_html(
            &s,
            &[(crate::panels::Panel::Section, svg)],
            "data:image/png;base64,AAAA",
            "http://x/#d3=2&d4=1.5&r2=1",
            "2026-12-15",
        );
        assert!(h.starts_with("<!DOCTYPE html>"));
        assert!(h.contains("<td id=\"val-wt\">WT3</td>"));
        assert!(
            h.contains("<td id=\"val-kinv-mean\">0.2094</td>"),
            "{}",
            &h[..2000]
        );
        assert!(h.contains("href=\"http://x/#d3=2&amp;d4=1.5&amp;r2=1\""));
        assert!(h.contains("<svg") && h.contains("4 solutions"));
        // the panel carries its legend strip: the manipulator and its topology
        assert!(
            h.contains("ortho3r — workspace half-section")
                && h.contains("(d3, d4, r2) = (2, 1.5, 1), WT3"),
            "{h}"
        );
        assert_eq!(h.matches("<tr>").count(), REPORT_ROWS.len());
    }

    #[test]
    fn the_read_outs_export_as_csv() {
        let mut s = PageState::new(0);
        update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
        let csv = readouts_csv(&s);
        let mut rd = csv.lines();
        assert_eq!(rd.next(), Some("quantity,value"));
        assert!(csv.contains("\ntopology,WT3\n") && csv.contains("\nmean K⁻¹,0.2094\n"));
        assert!(
            csv.contains("\"regions (cav, 2, 4)\",\"(0, 1, 1)\"\n"),
            "{csv}"
        );
        assert!(csv.contains("posture 4 (theta1 theta2 theta3, deg)"));
        assert!(csv
            .trim_end()
            .ends_with("state,\"#d3=2&d4=1.5&r2=1&pick=2.2,0.3\""));
        // every row has two fields (quoted commas stay inside their field)
        for l in csv.lines() {
            let mut inq = false;
            let commas = l
                .chars()
                .filter(|&c| {
                    if c == '"' {
                        inq = !inq;
                    }
                    c == ',' && !inq
                })
                .count();
            assert_eq!(commas, 1, "{l}");
        }
    }

    #[test]
    fn the_ik_list_names_the_joints() {
        let mut s = PageState::new(0);
        update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
        let t: std::collections::HashMap<_, _> = texts(&s).into_iter().collect();
        assert!(t["ik-out"].contains("4 solutions") && t["ik-out"].contains("#4: θ1 = "));
    }
}
