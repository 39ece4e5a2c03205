//! The text of every read-out, message and hover line, from the state (pure:
//! the browser only copies it into the page): the selection's read-outs
//! ([`selection`]), the path lab's ([`lab`]), the canvases' text
//! alternatives ([`labels`]), the report and the read-outs' CSV
//! ([`report`]).

mod lab;
mod labels;
mod report;
mod selection;

pub use labels::canvas_labels;
pub use report::{readouts_csv, report_html, REPORT_ROWS};

use crate::model::state::PageState;
use crate::model::tour::STEPS;

pub(crate) fn fmt4(v: f64) -> String {
    format!("{v:.4}")
}

pub(crate) fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

/// The overlay's status line: its progress, or why there is none.
pub fn overlay_status(s: &PageState) -> String {
    if let Some(c) = &s.classes {
        return c.status();
    }
    match (&s.overlay, s.overlay_choice) {
        (Some(o), _) => o.status(),
        // chosen but not computable: said where the map's progress goes
        (None, Some(_)) if !s.workers_available() => crate::model::state::NO_WORKERS.to_string(),
        _ => String::new(),
    }
}

/// The map panel's heading: the family's plane, or the class map's axes
/// and fixed parameters.
fn map_heading(s: &PageState) -> String {
    if s.shows_classes() {
        crate::model::class_panel::heading(s)
    } else {
        "Parameter plane (d3, d4) for the current r2".into()
    }
}

/// The map's "What am I looking at?" text.
fn map_help(s: &PageState) -> String {
    if s.shows_classes() {
        "Each point is a robot (d2 = 1) whose two mapped parameters are the point's and whose \
         others are the selected robot's. Its colour is its class: the number of cusps and \
         nodes of its workspace section, the most inverse solutions a point has, a toroidal \
         cavity — in a WT's colour when it has that topology's counts. Black lines trace where \
         the class changes. The map is computed coarse first, then refined where the class \
         changes; thin bands of other counts along a change are robots near a transition. \
         Click or drag to select a robot, the arrow keys to nudge it, the wheel to zoom."
            .into()
    } else {
        "Each point is a manipulator with d2 = 1. Black curves C1–C4 are the cusp surfaces, \
         grey curves E1–E3 the node surfaces; together they cut the plane into the nine \
         workspace topologies WTi (number of cusps, number of nodes). Click or drag to select \
         a manipulator, use the arrow keys to nudge it, the wheel to zoom."
            .into()
    }
}

/// `(element id, text)` of every read-out and message.
pub fn texts(s: &PageState) -> Vec<(&'static str, String)> {
    let mut t = selection::texts(s);
    t.extend(messages(s));
    t.extend(lab::texts(s));
    t
}

/// The messages, the hover lines, the overlay's and the design study's
/// status, the tour's texts.
fn messages(s: &PageState) -> Vec<(&'static str, String)> {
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
    let tour = |f: fn(usize) -> String| s.tour.map(f).unwrap_or_default();
    vec![
        ("error", s.error.clone()),
        ("posture-msg", s.posture_msg.clone()),
        ("overlay-status", overlay_status(s)),
        ("overlay-name", overlay_name),
        ("overlay-max", overlay_max),
        ("hover", s.hover[0].clone()),
        ("map-heading", map_heading(s)),
        ("map-help", map_help(s)),
        ("section-hover", s.hover[1].clone()),
        ("joint-hover", s.hover[2].clone()),
        (
            "design-status",
            match (&s.design, s.design_stale) {
                (Some(d), true) => format!(
                    "stale: the form has changed since this front was run (press Run) — {}",
                    d.status()
                ),
                (Some(d), false) => d.status(),
                (None, _) => String::new(),
            },
        ),
        ("design-error", s.design_error.clone()),
        (
            "section-zoom-level",
            match s.section_view.window {
                Some(_) => format!("zoomed ×{:.1}", s.section_view.level()),
                None => String::new(),
            },
        ),
        ("design-hover", design_hover(s)),
        (
            "map-note",
            if s.shows_classes() {
                crate::model::class_panel::note(s)
            } else {
                s.map_note()
            },
        ),
        ("tour-title", tour(|k| STEPS[k].title.to_string())),
        ("tour-text", tour(|k| STEPS[k].text.to_string())),
        (
            "tour-count",
            tour(|k| format!("step {} of {}", k + 1, STEPS.len())),
        ),
    ]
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
    let mut out = format!("d3 = {:.4}, d4 = {:.4}, r2 = {:.4}", e.d3, e.d4, e.r2);
    match e.wt {
        Some(t) => {
            out += &format!(": {}", t.label());
            if e.cuspidal {
                out += " (cuspidal)";
            }
        }
        None => {
            out += if e.cuspidal {
                ": cuspidal"
            } else {
                ": not cuspidal"
            }
        }
    }
    // the goals by the names people read (mean K⁻¹ = 0.2451, …)
    for g in &d.search.query.goals {
        out += &format!(", {} = {:.4}", g.objective.label(), e.value(g.objective));
    }
    if !r.on_bound.is_empty() {
        out += &format!(
            " — on the box's faces {} (widen the box?)",
            crate::model::design::faces(&r.on_bound)
        );
    }
    out
}

/// Ids that carry the `near-boundary` class when the manipulator is closer
/// than the certain-count margin to a surface.
pub const NEAR_BOUNDARY_IDS: [&str; 4] = ["val-cusps", "val-nodes", "val-wt", "val-surface"];

/// The values the input fields show for the selection.
pub fn inputs(s: &PageState) -> Vec<(&'static str, String)> {
    let m = s.man();
    let mut out = vec![
        ("d3-input", fmt4(m.d3())),
        ("d4-input", fmt4(m.d4())),
        ("r2-input", fmt4(m.r2())),
        ("r2-slider", fmt4(m.r2().min(4.0))),
        ("a2-input", short(s.twist.alpha2)),
        ("a3-input", short(s.twist.alpha3)),
        ("r3-input", short(s.twist.r3)),
    ];
    let lim = crate::model::joint_stops::fields(&s.limits);
    for (id, text) in crate::model::joint_stops::FIELDS.into_iter().zip(lim) {
        out.push((id, text));
    }
    out
}

/// A twist or offset as a field shows it (shortest form, to 1e-6).
fn short(v: f64) -> String {
    ortho3r_core::error::short((v * 1e6).round() / 1e6)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::state::{update, Msg};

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
        let svg = crate::model::panels::svg_with_legend(
            crate::model::panels::Panel::Section,
            &s,
            340,
            620,
        )
        .unwrap();
        let h = report_html(
            &s,
            &[(crate::model::panels::Panel::Section, svg)],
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
