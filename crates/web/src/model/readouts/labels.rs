//! The text alternative of each canvas.

use crate::model::state::PageState;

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
    let picked = picked_sentence(s);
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

/// The picked point's sentence of the section's label ("" without one).
fn picked_sentence(s: &PageState) -> String {
    let Some(p) = &s.picked else {
        return String::new();
    };
    let n = p.solutions.count();
    format!(
        " The picked point (ρ, z) = ({:.3}, {:.3}) has {n} inverse solution{}.",
        p.point.0,
        p.point.1,
        if n == 1 { "" } else { "s" }
    )
}
