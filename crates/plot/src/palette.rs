//! The one palette: every colour of the panels, the figures and the page's
//! legends (which are generated from [`legend`], so a swatch is exactly what
//! the panel shows).
//!
//! Topologies use the Okabe–Ito palette plus a wine (colour-blind safe),
//! lightened for the map cells so the curves and labels on top stay
//! readable; continuous indices use viridis (plotters' colour map:
//! perceptually ordered, colour-blind safe).

use ortho3r_core::classify::Topology;
use ortho3r_core::singular::Branch;
use plotters::style::colors::colormaps::ColorMap;
use plotters::style::colors::colormaps::ViridisRGB;
use plotters::style::RGBColor;

/// An 8-bit RGB colour.
pub type Rgb = (u8, u8, u8);

/// The full-strength colour of WT1 … WT9 (index 0 = WT1).
pub const WT: [Rgb; 9] = [
    (230, 159, 0),   // WT1 orange
    (86, 180, 233),  // WT2 sky blue
    (0, 158, 115),   // WT3 bluish green
    (240, 228, 66),  // WT4 yellow
    (0, 114, 178),   // WT5 blue
    (213, 94, 0),    // WT6 vermillion
    (204, 121, 167), // WT7 reddish purple
    (153, 153, 153), // WT8 grey
    (136, 34, 85),   // WT9 wine
];

/// How much the map cells are lightened towards white.
const CELL_LIGHTEN: f64 = 0.35;

/// A colour blended with white (`t` = 0 → colour, 1 → white).
pub fn light(c: Rgb, t: f64) -> Rgb {
    let mix = |v: u8| (v as f64 + (255.0 - v as f64) * t).round() as u8;
    (mix(c.0), mix(c.1), mix(c.2))
}

/// The map cell of a topology (also its legend swatch).
pub fn topology(t: Topology) -> Rgb {
    light(WT[t.index() - 1], CELL_LIGHTEN)
}

/// Map cells where the parameters are not a manipulator.
pub const INVALID: Rgb = (255, 255, 255);

/// A singular branch in joint space and its image in the section: S2/WS2
/// (extended arm, outer) blue, S1/WS1 (folded arm, inner) red.
pub fn branch(b: Branch) -> Rgb {
    match b {
        Branch::S2 => (20, 60, 160),
        Branch::S1 => (200, 30, 30),
    }
}

/// The m = 0 lines (end point on axis 2).
pub const AXIS2_LINES: Rgb = (0, 130, 0);
/// Cusp markers ▲.
pub const CUSP: Rgb = (0, 0, 0);
/// Node markers ●.
pub const NODE: Rgb = (230, 120, 0);
/// Cusp surfaces C1–C4 on the map.
pub const CUSP_SURFACE: Rgb = (0, 0, 0);
/// Node surfaces E1–E3 on the map.
pub const NODE_SURFACE: Rgb = (90, 90, 90);
/// The ρmax circle, axes of the arm view.
pub const GUIDE: Rgb = (150, 150, 150);
/// Text and marks.
pub const INK: Rgb = (30, 30, 30);
/// Overlay pixels not computed yet.
pub const PENDING: Rgb = (235, 235, 235);
/// The task disc of a design study.
pub const TASK: Rgb = (204, 0, 204);

/// Fill of a section region by its number of inverse solutions.
pub fn solutions(count: usize) -> Rgb {
    match count {
        0 => (255, 255, 255),
        1 | 2 => (189, 215, 238),
        _ => (66, 146, 198),
    }
}

/// Pastel fills of up to 8 aspects (cycled beyond).
pub const ASPECTS: [Rgb; 8] = [
    (253, 224, 221),
    (222, 235, 247),
    (229, 245, 224),
    (255, 247, 188),
    (239, 230, 246),
    (254, 230, 206),
    (224, 243, 248),
    (240, 240, 240),
];

/// The fill of aspect `k` (0-based).
pub fn aspect(k: usize) -> Rgb {
    ASPECTS[k % ASPECTS.len()]
}

/// Colours of the postures of one point (arm view, joint-space marks, IK
/// list), in the order `ortho3r ik` lists them.
pub const POSTURES: [Rgb; 4] = [(0, 114, 178), (213, 94, 0), (0, 158, 115), (204, 121, 167)];

/// A path of the path lab, and the branches that appear on the way.
pub const PATH: Rgb = (60, 60, 60);

/// The colour of posture `k`.
pub fn posture(k: usize) -> Rgb {
    POSTURES[k % POSTURES.len()]
}

/// The continuous colour scale (viridis), `t ∈ [0, 1]` (clamped; not a
/// number → the bottom of the scale).
pub fn scale(t: f64) -> Rgb {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let c: RGBColor = ViridisRGB.get_color(t as f32);
    (c.0, c.1, c.2)
}

/// As a plotters colour.
pub fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// `#rrggbb`.
pub fn hex(c: Rgb) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// Every legend of the page, as `(legend id, [(label, colour)])`: the page
/// builds its swatches from this list.
pub fn legend() -> Vec<(&'static str, Vec<(String, Rgb)>)> {
    let wt = Topology::ALL
        .iter()
        .map(|&t| {
            let (c, n) = t.cusps_nodes();
            // what tells apart topologies of equal counts (WT2/WT4, WT1/WT8)
            let p = t.properties();
            let extra = match (p.cavity, p.four_solution_region) {
                (true, false) => "; cavity, no 4-solution region",
                (true, true) => "; cavity",
                _ => "",
            };
            let s = |k: u32| if k == 1 { "" } else { "s" };
            (
                format!("{} ({c} cusp{}, {n} node{}{extra})", t.label(), s(c), s(n)),
                topology(t),
            )
        })
        .collect();
    let section = vec![
        ("0 solutions".to_string(), solutions(0)),
        ("2 solutions".to_string(), solutions(2)),
        ("4 solutions".to_string(), solutions(4)),
        (Branch::S1.image_label().to_string(), branch(Branch::S1)),
        (Branch::S2.image_label().to_string(), branch(Branch::S2)),
        ("node".to_string(), NODE),
    ];
    let joint = vec![
        (Branch::S1.label().to_string(), branch(Branch::S1)),
        (Branch::S2.label().to_string(), branch(Branch::S2)),
        ("m = 0 lines".to_string(), AXIS2_LINES),
        ("aspects: one pastel each".to_string(), aspect(0)),
        ("with the heat map ticked: K⁻¹ = 0".to_string(), scale(0.0)),
        ("0.5".to_string(), scale(0.5)),
        ("1 (isotropic)".to_string(), scale(1.0)),
    ];
    let postures = (0..4)
        .map(|k| (format!("posture {}", k + 1), posture(k)))
        .collect();
    vec![
        ("wt-legend", wt),
        ("section-legend", section),
        ("joint-legend", joint),
        ("posture-legend", postures),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_is_viridis_and_ordered_in_lightness() {
        assert_eq!(scale(0.0), (68, 1, 84));
        assert_eq!(scale(f64::NAN), scale(0.0));
        let luma = |c: Rgb| 0.3 * c.0 as f64 + 0.59 * c.1 as f64 + 0.11 * c.2 as f64;
        for k in 0..100 {
            assert!(luma(scale(k as f64 / 100.0)) <= luma(scale((k + 1) as f64 / 100.0)) + 0.5);
        }
        let top = scale(1.0);
        assert!(top.0 > 240 && top.1 > 220 && top.2 < 60, "{top:?}");
    }

    #[test]
    fn nine_distinct_topology_cells_and_hex() {
        let mut c: Vec<Rgb> = Topology::ALL.iter().map(|&t| topology(t)).collect();
        c.sort();
        c.dedup();
        assert_eq!(c.len(), 9);
        assert_eq!(hex((213, 94, 0)), "#d55e00");
        assert_eq!(legend()[0].1.len(), 9);
    }
}
