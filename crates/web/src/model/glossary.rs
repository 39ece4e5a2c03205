//! The glossary: every term and read-out of the page in one sentence, with
//! its range and which way is better. Elements with `data-term="KEY"` get
//! the sentence as their tooltip and open the glossary at it.

/// `(key, term, definition)`.
pub const TERMS: [(&str, &str, &str); 33] = [
    ("d3", "d3", "Distance between axes 2 and 3, in units of d2 (> 0)."),
    ("d4", "d4", "Distance from axis 3 to the end point P, in units of d2 (> 0)."),
    ("r2", "r2", "Offset along axis 2 between the d2 and d3 links, in units of d2 (≥ 0); r2 = 0 is non-generic."),
    ("wt", "topology (WT1–WT9)", "The workspace topology, named in the paper by its numbers of cusps and nodes: WTi(cusps, nodes)."),
    ("domain", "domain", "One of the five regions into which the cusp surfaces C1–C4 cut the parameter space (the paper's figure 3)."),
    ("generic", "generic", "Yes when the singular curves S1 and S2 do not touch (r2 > 0 and off the surfaces); the counts are then stable."),
    ("surface", "nearest surface", "The classification surface closest to this manipulator and the relative change of d4 that would reach it: how far manufacturing error may go before the topology changes."),
    ("cuspidal", "cuspidal", "Having a cusp point: for a generic robot, exactly the robots that can move between two inverse solutions without meeting a singularity (any 3R, after Salunkhe et al. 2022)."),
    ("twists", "twists α2, α3 and offset r3", "The angles between axes 1 and 2 (α2) and axes 2 and 3 (α3), in degrees, and the offset r3 along axis 3: −90°, 90°, 0 is the orthogonal family of the paper; any other values make a general 3R robot, analysed by sampling."),
    ("stops", "joint stops", "A real robot's limits, θk in [MIN, MAX] degrees: within them a point keeps only the solutions inside the box, and the robot is cuspidal within the stops when two postures of a point are joined inside the box without a singularity (grey in the section: solutions lost to the stops; orange: the images of the stops)."),
    ("cusps", "cusp", "A point of the section where three inverse solutions merge; a manipulator with cusps is cuspidal: it can change posture without meeting a singularity."),
    ("nodes", "node", "A point of the section where two singular curves cross: two pairs of solutions merge at once."),
    ("aspects", "aspect", "A connected region of the joint torus without singularity (det J keeps its sign): the arm moves freely inside one."),
    ("cavity", "toroidal cavity", "A hole inside the workspace (0 solutions) surrounded by reachable points; yes or no."),
    ("quaternary", "quaternary / binary", "Quaternary: some points have 4 inverse solutions; binary: at most 2."),
    ("triplet", "regions (cav, 2, 4)", "How many regions of the section have 0 solutions inside the workspace (cavities), 2 solutions and 4 solutions."),
    ("kinv-mean", "mean K⁻¹", "The inverse condition number of the Jacobian (smallest over largest singular value, 0 at a singularity, 1 isotropic) averaged over joint space: dexterity; higher is better, the paper's best reach about 0.25."),
    ("kinv-max", "max K⁻¹", "The largest K⁻¹ over joint space (0 to 1, higher is better; 1 means an isotropic posture exists)."),
    ("axial-void", "axial void", "An unreachable region on axis 1 enclosed by the workspace; yes or no."),
    ("prop4", "area 4 sol.", "Area of the 4-solution region of the quarter section over π·ρmax²/4 (the paper's ratio; 0 to 1, higher means more points reachable in every posture)."),
    ("prop2", "area 2 sol.", "Area of the 2-solution region over π·ρmax²/4 (0 to 1)."),
    ("prop-reach", "area reachable", "Area of the reachable section over π·ρmax²/4: prop4 + prop2 (0 to 1, higher is better)."),
    ("vol", "volume ratios", "The same regions as solids of revolution about axis 1, over the ball 4/3·π·ρmax³ (0 to 1)."),
    ("m0", "m = 0 lines", "In joint space, the lines θ3 = ±acos(−d3/d4) where the end point lies on axis 2 (det J = 0 there too)."),
    ("agree", "surfaces and geometry agree", "The topology read from the surfaces (the tables) matches the cusps and nodes computed on this manipulator's curves."),
    ("rho-max", "ρmax", "Radius of the smallest sphere about the base containing the workspace: d4 + sqrt(r2² + (d3 + 1)²)."),
    ("s1-s2", "S1 / S2", "The two singular curves of joint space (det J = 0): S1 the folded arm (θ3 = f(θ2) + π, red), S2 the extended arm (θ3 = f(θ2), blue)."),
    ("ws1-ws2", "WS1 / WS2", "The images of S1 and S2 in the section: the inner singular curve WS1 (red) and the outer WS2 (blue), the boundaries between regions of 0, 2 and 4 solutions."),
    ("c-surfaces", "C1–C4 (cusp surfaces)", "The four surfaces of the (d3, d4, r2) space where the number of cusps changes; each gives d4 as a function of (d3, r2) and is drawn on the map as a curve."),
    ("e-surfaces", "E1–E3 (node surfaces)", "The three surfaces of the (d3, d4, r2) space where the number of nodes changes, drawn on the map as grey curves (C1–C4 black); together they cut the map into WT1–WT9."),
    ("pareto", "Pareto front", "The designs no other design beats in every goal at once: moving along the front trades one goal for another; the design studio shows it for the chosen goals and constraints."),
    ("margin", "margin", "The distance (relative change of d4) to the nearest classification surface: a design with a small margin may change topology under manufacturing error; the studio keeps ≥ 0.001."),
    ("heat", "K⁻¹ heat map", "Joint space coloured by K⁻¹ at each posture (viridis: dark 0, yellow 1) instead of by aspect."),
];

/// The definition of a key.
pub fn definition(key: &str) -> Option<&'static str> {
    TERMS.iter().find(|t| t.0 == key).map(|t| t.2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_read_out_is_defined_in_one_sentence() {
        // the read-outs of the table: val-KEY
        for key in [
            "d3",
            "d4",
            "r2",
            "wt",
            "domain",
            "generic",
            "surface",
            "cuspidal",
            "stops",
            "cusps",
            "nodes",
            "aspects",
            "cavity",
            "quaternary",
            "triplet",
            "kinv-mean",
            "kinv-max",
            "axial-void",
            "prop4",
            "prop2",
            "prop-reach",
        ] {
            let d = definition(key).unwrap_or_else(|| panic!("{key} undefined"));
            assert!(d.ends_with('.') && d.len() > 30, "{key}: {d}");
        }
        // the words the tour and the panels use before defining them
        for key in [
            "s1-s2",
            "ws1-ws2",
            "c-surfaces",
            "e-surfaces",
            "pareto",
            "margin",
        ] {
            assert!(definition(key).is_some_and(|d| d.ends_with('.')), "{key}");
        }
        let mut keys: Vec<_> = TERMS.iter().map(|t| t.0).collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), TERMS.len(), "unique keys");
    }
}
