//! The guided tour: the paper's story told on the live page, one step at a
//! time. Each step is a URL state (manipulator, overlay, clicked point,
//! path), the panels to look at and a few sentences; `#tour=N` links to
//! step N (from 1). Leaving the tour keeps the state of the step.

/// One step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// The title.
    pub title: &'static str,
    /// Two to four sentences.
    pub text: &'static str,
    /// The page state, as URL keys (without `tour`).
    pub hash: &'static str,
    /// Ids of the elements to look at (outlined).
    pub look_at: &'static [&'static str],
    /// Start the posture-change animation at the step's clicked point.
    pub animate: bool,
}

/// The steps.
pub const STEPS: [Step; 11] = [
    Step {
        title: "The family: 3R orthogonal manipulators",
        text: "Three revolute joints whose successive axes are at right angles, no offset on \
               the last link. All lengths are in units of d2 (the distance between axes 1 and \
               2): d3 between axes 2 and 3, d4 from axis 3 to the end point, r2 the offset along \
               axis 2. The sketch names them; the arm view shows the arm (2, 1.5, 1).",
        hash: "d3=2&d4=1.5&r2=1",
        look_at: &["tour-sketch", "arm"],
        animate: false,
    },
    Step {
        title: "Joint space and the singular curves",
        text: "θ1 never changes the singularities, so the joint space that matters is the torus \
               (θ2, θ3). On the curves S1 and S2 the Jacobian's determinant vanishes; they cut \
               the torus into aspects (shaded), the regions where the arm can move without \
               meeting a singularity. This manipulator has 2 aspects.",
        hash: "d3=2&d4=1.5&r2=1",
        look_at: &["joint-space"],
        animate: false,
    },
    Step {
        title: "The workspace section: 0, 2 or 4 postures",
        text: "The workspace is a solid of revolution about axis 1; this is its half-section \
               (ρ, z). The images WS1 and WS2 of the singular curves bound regions where a point \
               is reached by 0, 2 or 4 postures. The clicked point × lies in the 4-solution \
               region: its four postures are listed, drawn in the arm view and marked × in \
               joint space, each in its colour.",
        hash: "d3=2&d4=1.5&r2=1&pick=2.2,0.3",
        look_at: &["section", "ik-out", "arm", "joint-space"],
        animate: false,
    },
    Step {
        title: "A cusp: changing posture without a singularity",
        text: "Where the section's curves end in a point ▲ (a cusp), three postures merge. A \
               manipulator with cusps is cuspidal: two postures of one point can lie in the \
               same aspect and the arm can go from one to the other without meeting a \
               singularity. The animation does it for the clicked point, well inside the \
               4-solution region: watch det J keep its sign in joint space.",
        hash: "d3=2&d4=1.5&r2=1&pick=2.2,0.3",
        look_at: &["section", "joint-space", "arm", "posture-msg"],
        animate: true,
    },
    Step {
        title: "Nodes and the toroidal cavity",
        text: "(3, 0.5, 1) has topology WT2: besides its 4 cusps the curves cross at 2 nodes ● \
               (two pairs of postures merge at once), and a hole inside the workspace, a \
               toroidal cavity, is unreachable although it is surrounded by reachable points. \
               Look for the white region in the section.",
        hash: "d3=3&d4=0.5&r2=1",
        look_at: &["section", "val-cavity", "val-nodes"],
        animate: false,
    },
    Step {
        title: "The parameter plane and its seven surfaces",
        text: "Each point of the map is a manipulator (d3, d4) for the current r2. The four cusp \
               surfaces C1–C4 (black) and the three node surfaces E1–E3 (grey) are where the \
               number of cusps or nodes changes. Click or drag on the map to select a \
               manipulator; every panel follows.",
        hash: "d3=2&d4=1.5&r2=1",
        look_at: &["param-map"],
        animate: false,
    },
    Step {
        title: "The nine workspace topologies",
        text: "The surfaces cut the plane into the topologies WT1–WT9, named by their numbers of \
               cusps and nodes. Two with the same numbers differ in their regions: WT2 has a \
               toroidal cavity, WT4 has not; WT1 has no 4-solution region, WT8 has one. The \
               legend under the map lists them; the read-outs name the current one.",
        hash: "d3=2&d4=1.5&r2=1",
        look_at: &["param-map", "wt-legend", "val-wt"],
        animate: false,
    },
    Step {
        title: "What the performance indices say",
        text: "The inverse condition number K⁻¹ (0 at a singularity, 1 for an isotropic \
               posture: higher is better) averaged over joint space measures dexterity. The \
               overlay colours the map by mean K⁻¹: (3, 1.7, 1), a WT3, reaches 0.229. The \
               4- and 2-solution area ratios tell how much of the sphere of radius ρmax each \
               region fills.",
        hash: "d3=3&d4=1.7&r2=1&ov=kinv-mean",
        look_at: &["param-map", "val-kinv-mean", "val-prop4"],
        animate: false,
    },
    Step {
        title: "Which manipulator should I build?",
        text: "The paper concludes that the best manipulators have topology WT3. The design \
               study tests it: press Run for the Pareto front of mean K⁻¹ and the 4-solution \
               area over the whole box. The best-conditioned designs are WT3 (cuspidal); the \
               largest 4-solution regions are WT8 and WT9.",
        hash: "d3=2&d4=1.5&r2=1",
        look_at: &["design-run", "design-front"],
        animate: false,
    },
    Step {
        title: "What cuspidality does to motion",
        text: "Follow a loop around a cusp with every posture: one posture comes back as \
               another, without meeting a singularity, so a controller that repeats the loop \
               changes posture. Choose a posture and animate it, then press Compare: a \
               non-cuspidal manipulator keeps every posture on the same loop.",
        hash: "d3=2&d4=1.5&r2=1&path=1.75,-0.5;1.355,-0.1;0.95,-0.5;1.355,-0.9&pclosed=1",
        look_at: &[
            "section",
            "joint-space",
            "path-verdict",
            "path-posture",
            "path-animate",
            "path-compare",
            "path-branches",
        ],
        animate: false,
    },
    Step {
        title: "When the axes are not exactly orthogonal",
        text: "A real robot's axes are never exactly at right angles: this one has α3 = 87° \
               instead of 90°. The WT labels and the surfaces belong to the family, so there is \
               none here, but it still has 4 cusps: it is still cuspidal. The map now runs over \
               its neighbours, d3 × α3 from 80° to 100° (the other parameters its own), coloured \
               by class, the black lines where the class changes: cuspidal throughout, with 2 \
               cusps below d3 ≈ 1.2–1.4 and 4 above (in a thin band along the change, and at \
               α3 = 90° where the family's lines open, the counts vary: hover to read them).",
        hash: "d3=2&d4=1.5&r2=1&a2=-90&a3=87&r3=0&mx=d3:1:3&my=alpha3:80:100",
        look_at: &["param-map", "val-cuspidal", "val-cusps"],
        animate: false,
    },
];

/// The step of a `tour=N` key (N from 1), if any.
pub fn from_hash(h: &str) -> Option<usize> {
    h.trim_start_matches('#')
        .split('&')
        .find_map(|p| p.strip_prefix("tour="))
        .and_then(|v| v.parse::<usize>().ok())
        .filter(|n| (1..=STEPS.len()).contains(n))
        .map(|n| n - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_step_is_a_valid_state_and_says_enough() {
        assert!(STEPS.len() >= 8);
        for (k, s) in STEPS.iter().enumerate() {
            assert!(
                crate::model::hash::parse(s.hash).is_ok(),
                "step {k}: {}",
                s.hash
            );
            let sentences = s.text.matches(". ").count() + 1;
            assert!(
                (2..=5).contains(&sentences),
                "step {k}: {sentences} sentences"
            );
            assert!(!s.look_at.is_empty());
        }
        // every element a step names is on the page
        let page = include_str!("../../../../index.html");
        for s in &STEPS {
            for id in s.look_at {
                assert!(
                    page.contains(&format!("id=\"{id}\"")),
                    "{}: no #{id}",
                    s.title
                );
            }
        }
        assert_eq!(from_hash("#d3=2&d4=1.5&r2=1&tour=3"), Some(2));
        assert_eq!(from_hash("#tour=0"), None);
        assert_eq!(from_hash("#tour=99"), None);
    }
}
