//! The report (one HTML file) and the read-outs as CSV.

use super::texts;
use crate::model::state::PageState;

/// The read-outs of the report: `(id, label)`.
pub const REPORT_ROWS: [(&str, &str); 23] = [
    ("val-d3", "d3"),
    ("val-d4", "d4"),
    ("val-r2", "r2"),
    ("val-wt", "topology"),
    ("val-domain", "domain"),
    ("val-generic", "generic"),
    ("val-surface", "nearest surface"),
    ("val-cuspidal", "cuspidal"),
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
    panels: &[(crate::model::panels::Panel, String)],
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
    let twist = if s.twist.is_family() {
        String::new()
    } else {
        format!(
            ", α2 = {}°, α3 = {}°, r3 = {} (not of the orthogonal family)",
            s.twist.alpha2, s.twist.alpha3, s.twist.r3
        )
    };
    h.push_str(&format!(
        "<h1>ortho3r report: (d3, d4, r2) = ({}, {}, {}){}</h1>",
        m.d3(),
        m.d4(),
        m.r2(),
        escape(&twist)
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
    let heading = t["map-heading"].clone();
    for (p, svg) in panels {
        let caption = match p {
            crate::model::panels::Panel::Map => heading.as_str(),
            crate::model::panels::Panel::Section => "Workspace half-section (ρ, z)",
            crate::model::panels::Panel::Joint => "Joint space (θ2, θ3)",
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
