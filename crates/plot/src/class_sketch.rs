//! A class's sample sketch, for the class map's legend: the images of the
//! singular curves of one robot of the class in its half-section (ρ to the
//! right, z up, one scale), its cusps ▲ and nodes ●, as a small SVG
//! document (`<polygon class="cusp">`, `<circle class="node">`), which any
//! SVG reader shows and the page puts beside the class's words.

use crate::palette::{self, hex};
use ortho3r_core::general::section_sketch;
use ortho3r_core::Robot;

/// The sketch of `r`, `size` pixels square (its curves, cusps and nodes:
/// [`section_sketch`], the family's closed forms for a robot of the family).
pub fn sketch(r: &Robot, size: u32) -> String {
    let sk = section_sketch(r);
    let s = size as f64;
    // the half-disc ρ ≤ ρmax, |z| ≤ ρmax, its height filling the square
    let rm = sk.rho_max.max(1e-9);
    let k = 0.46 * s / rm;
    let x0 = 0.5 * (s - rm * k);
    let at = |p: [f64; 2]| (x0 + p[0] * k, 0.5 * s - p[1] * k);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{size}\" height=\"{size}\" \
         viewBox=\"0 0 {size} {size}\" aria-hidden=\"true\">"
    );
    // axis 1 and the reach about the base
    let (ax, top) = at([0.0, rm]);
    let (_, bottom) = at([0.0, -rm]);
    out += &format!(
        "<path d=\"M{ax:.1} {top:.1} A{:.1} {:.1} 0 0 1 {ax:.1} {bottom:.1}\" fill=\"none\" \
         stroke=\"{}\" stroke-width=\"0.8\"/>",
        rm * k,
        rm * k,
        hex(palette::GUIDE)
    );
    for (i, c) in sk.images.iter().enumerate() {
        let pts: Vec<String> = c
            .iter()
            .map(|&p| {
                let (x, y) = at(p);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        out += &format!(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.4\"/>",
            pts.join(" "),
            hex(palette::posture(i))
        );
    }
    for &c in &sk.cusps {
        let (x, y) = at(c);
        out += &format!(
            "<polygon class=\"cusp\" points=\"{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}\" fill=\"{}\"/>",
            x,
            y - 3.5,
            x - 3.0,
            y + 2.0,
            x + 3.0,
            y + 2.0,
            hex(palette::CUSP)
        );
    }
    for &n in &sk.nodes {
        let (x, y) = at(n);
        out += &format!(
            "<circle class=\"node\" cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"2.5\" fill=\"{}\"/>",
            hex(palette::NODE)
        );
    }
    out + "</svg>"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sketch_marks_the_robots_cusps_and_nodes() {
        // general robots, and family ones (WT9, WT5, WT4, WT7 of the
        // (d3, r2) plane: drawn by their closed forms)
        for (a3, d3, r2) in [
            (87.0, 2.0, 1.0),
            (60.0, 0.55, 1.0),
            (90.0, 0.55, 1.0),
            (90.0, 1.2, 0.3),
            (90.0, 0.8, 0.2),
            (90.0, 3.5, 2.5),
        ] {
            let r = Robot::from_degrees(-90.0, a3, d3, 1.5, r2, 0.0).unwrap();
            let svg = sketch(&r, 48);
            let g = ortho3r_core::general::analyse(&r);
            assert_eq!(svg.matches("class=\"cusp\"").count(), g.cusps, "{r:?}");
            assert_eq!(svg.matches("class=\"node\"").count(), g.nodes, "{r:?}");
            assert!(svg.starts_with("<svg") && svg.ends_with("</svg>"));
            // every point drawn inside the square
            for num in svg
                .split(['"', ' ', ','])
                .filter_map(|t| t.parse::<f64>().ok())
            {
                assert!((-0.5..=48.5).contains(&num), "{num} in {svg}");
            }
        }
    }
}
