//! The panels' legends as drawn now: each lists only what its panel shows
//! for the selected manipulator and view (no "node" swatch for a
//! manipulator without nodes, the K⁻¹ scale only with the heat map, the
//! aspects' pastels only without it, the m = 0 lines only where they
//! exist). The page and the exports build their swatches from here.

use crate::model::state::PageState;
use ortho3r_core::kinematics::axis2_lines;
use ortho3r_plot::palette::{self, Rgb};

/// The entries `(label, colour)` of legend `id` (`wt-legend`,
/// `section-legend`, `joint-legend`, `posture-legend`) for the state.
pub fn shown(id: &str, s: &PageState) -> Vec<(String, Rgb)> {
    if id == "wt-legend" && s.shows_classes() {
        return crate::model::class_panel::legend(s);
    }
    let mut out = unlimited(id, s);
    if let Some(t) = &s.stops {
        let stop = ortho3r_plot::limits::STOP;
        // θ1's stops depend on the azimuth: the section is the plane y = 0
        let at = if t.limits.joints[0].is_some() {
            " in this plane (y = 0, x ≥ 0)"
        } else {
            ""
        };
        match id {
            "section-legend" => out.extend([
                (
                    format!("grey: solutions lost to the stops{at} (dark: all)"),
                    (150, 150, 150),
                ),
                ("images of the stops (θ2, θ3 at a stop)".to_string(), stop),
            ]),
            "joint-legend" => out.extend([("the stops' box (grey: outside it)".to_string(), stop)]),
            _ => {}
        }
    }
    out
}

/// The entries without the stops' marks.
fn unlimited(id: &str, s: &PageState) -> Vec<(String, Rgb)> {
    let all: Vec<(String, Rgb)> = palette::legend()
        .into_iter()
        .find(|(k, _)| *k == id)
        .map(|(_, e)| e)
        .unwrap_or_default();
    if let (Some(g), "section-legend" | "joint-legend") = (&s.general, id) {
        return general(id, g);
    }
    match id {
        "section-legend" => {
            let g = &s.sel.geometry;
            all.into_iter()
                .filter(|(_, c)| *c != palette::NODE || g.nodes > 0)
                .filter(|(_, c)| *c != palette::solutions(4) || g.four_solution_region)
                .collect()
        }
        "joint-legend" => {
            let m0 = !axis2_lines(&s.sel.man).is_empty();
            let scale = [
                palette::scale(0.0),
                palette::scale(0.5),
                palette::scale(1.0),
            ];
            all.into_iter()
                .filter(|(_, c)| *c != palette::AXIS2_LINES || m0)
                .filter(|(_, c)| *c != palette::aspect(0) || !s.heat)
                .filter(|(_, c)| !scale.contains(c) || s.heat)
                .map(
                    |(l, c)| match l.strip_prefix("with the heat map ticked: ") {
                        Some(rest) => (rest.to_string(), c),
                        None => (l, c),
                    },
                )
                .collect()
        }
        _ => all,
    }
}

/// The legends of a robot outside the family: its curves by number (the
/// family's S1/S2 and WS1/WS2 are the family's branches), the counts its
/// section shows, ▲ and ● only when found.
fn general(id: &str, g: &crate::model::robot_edit::General) -> Vec<(String, Rgb)> {
    let geo = &g.scene.geometry;
    let curves = (0..g.scene.curves.len())
        .map(|k| (format!("singular curve {}", k + 1), palette::posture(k)));
    if id == "joint-legend" {
        let mut out: Vec<(String, Rgb)> = curves.collect();
        if g.scene.robot.reaches_axis2() {
            out.push(("m = 0 lines (end on axis 2)".into(), palette::AXIS2_LINES));
        }
        out.push(("aspects: one pastel each".into(), palette::aspect(0)));
        if geo.cusps > 0 {
            out.push(("▲ cusp postures".into(), palette::CUSP));
        }
        return out;
    }
    let mut out: Vec<(String, Rgb)> = vec![
        ("0 solutions".into(), palette::solutions(0)),
        ("2 solutions".into(), palette::solutions(2)),
    ];
    if geo.four_solution_region {
        out.push(("4 solutions".into(), palette::solutions(4)));
    }
    out.extend(curves.map(|(l, c)| (format!("image of {l}"), c)));
    if geo.cusps > 0 {
        out.push(("▲ cusp".into(), palette::CUSP));
    }
    if geo.nodes > 0 {
        out.push(("● node".into(), palette::NODE));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::state::{update, Msg};

    fn labels(id: &str, s: &PageState) -> Vec<String> {
        shown(id, s).into_iter().map(|e| e.0).collect()
    }

    #[test]
    fn a_legend_lists_what_its_panel_draws() {
        // (2, 1.5, 1) is a WT3: cusps, no node, a 4-solution region
        let mut s = PageState::new(0);
        assert_eq!(s.sel.geometry.nodes, 0);
        let sec = labels("section-legend", &s);
        assert!(!sec.contains(&"node".to_string()), "{sec:?}");
        assert!(sec.contains(&"4 solutions".to_string()));
        // aspects without the heat map, the K⁻¹ scale with it
        let j = labels("joint-legend", &s);
        assert!(
            j.iter().any(|l| l.starts_with("aspects")) && !j.iter().any(|l| l.contains("K⁻¹")),
            "{j:?}"
        );
        update(&mut s, Msg::Heat(true), 0.0);
        let j = labels("joint-legend", &s);
        assert!(
            !j.iter().any(|l| l.starts_with("aspects")) && j.contains(&"K⁻¹ = 0".to_string()),
            "{j:?}"
        );
        // d3 > d4: no m = 0 line; (3, 0.5, 1), a WT2, has nodes
        assert!(!j.contains(&"m = 0 lines".to_string()));
        let mut w = PageState::new(0);
        update(&mut w, Msg::Hash("#d3=3&d4=0.5&r2=1".into()), 0.0);
        assert!(w.sel.geometry.nodes > 0);
        assert!(labels("section-legend", &w).contains(&"node".to_string()));
        // d3 < d4: the m = 0 lines are drawn and listed
        update(&mut w, Msg::Hash("#d3=1&d4=1.5&r2=1".into()), 0.0);
        assert!(labels("joint-legend", &w).contains(&"m = 0 lines".to_string()));
        // a robot outside the family: its curves by number, not S1/S2
        update(&mut w, Msg::Hash("#d3=2&d4=1.5&r2=1&a3=87".into()), 0.0);
        let sec = labels("section-legend", &w);
        assert!(
            sec.contains(&"▲ cusp".to_string()) && !sec.iter().any(|l| l.contains("WS1")),
            "{sec:?}"
        );
        let j = labels("joint-legend", &w);
        assert!(
            j.contains(&"singular curve 1".to_string()) && !j.contains(&"S1".to_string()),
            "{j:?}"
        );
    }
}
