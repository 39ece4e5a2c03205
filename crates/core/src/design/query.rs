//! What a design study asks: the objectives and their senses, the
//! constraints, the task disc and the parameter box.

use crate::classify::Topology;
use crate::error::{short, Error, Result};
use crate::limits::Limits;
use crate::params::{MAX_LENGTH, MIN_LENGTH};
use serde::{Deserialize, Serialize};

/// A quantity a design can be judged by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// Mean K⁻¹ over the joint torus.
    KinvMean,
    /// Maximum K⁻¹.
    KinvMax,
    /// Area ratio of the 4-solution region (quarter section).
    Prop4,
    /// Area ratio of the 2-solution region.
    Prop2,
    /// Area ratio of the reachable region.
    PropReachable,
    /// Volume ratio of the 4-solution solid.
    Vol4,
    /// Volume ratio of the 2-solution solid.
    Vol2,
    /// Volume ratio of the workspace.
    VolReachable,
    /// Relative distance to the nearest classification surface.
    Margin,
    /// `d3 + d4 + r2` (units of d2): a proxy for mass and cost.
    Length,
}

impl Objective {
    /// All objectives, in the order of the output columns.
    pub const ALL: [Objective; 10] = [
        Objective::KinvMean,
        Objective::KinvMax,
        Objective::Prop4,
        Objective::Prop2,
        Objective::PropReachable,
        Objective::Vol4,
        Objective::Vol2,
        Objective::VolReachable,
        Objective::Margin,
        Objective::Length,
    ];

    /// The name people read (axis labels, messages in a front end): the
    /// index and its unit, e.g. `mean K⁻¹`, `4-solution area`.
    pub fn label(self) -> &'static str {
        match self {
            Objective::KinvMean => "mean K⁻¹",
            Objective::KinvMax => "max K⁻¹",
            Objective::Prop4 => "4-solution area",
            Objective::Prop2 => "2-solution area",
            Objective::PropReachable => "reachable area",
            Objective::Vol4 => "4-solution volume",
            Objective::Vol2 => "2-solution volume",
            Objective::VolReachable => "reachable volume",
            Objective::Margin => "margin to the nearest surface",
            Objective::Length => "length d3 + d4 + r2",
        }
    }

    /// The name used on the command line, in JSON and CSV.
    pub fn name(self) -> &'static str {
        match self {
            Objective::KinvMean => "kinv_mean",
            Objective::KinvMax => "kinv_max",
            Objective::Prop4 => "prop4",
            Objective::Prop2 => "prop2",
            Objective::PropReachable => "prop_reachable",
            Objective::Vol4 => "vol4",
            Objective::Vol2 => "vol2",
            Objective::VolReachable => "vol_reachable",
            Objective::Margin => "margin",
            Objective::Length => "length",
        }
    }

    /// Parses a name (`kinv_mean`, also `kinv-mean`, in any letter case,
    /// like the topology names).
    pub fn from_name(s: &str) -> Result<Objective> {
        let s = s.trim().replace('-', "_").to_ascii_lowercase();
        Objective::ALL
            .into_iter()
            .find(|o| o.name() == s)
            .ok_or_else(|| {
                Error::InvalidQuery(format!(
                    "unknown objective '{s}' (one of {})",
                    Objective::ALL.map(|o| o.name()).join(", ")
                ))
            })
    }

    pub(crate) fn index(self) -> usize {
        Objective::ALL.iter().position(|&o| o == self).unwrap_or(0)
    }

    /// The accuracy of its reported value: K⁻¹ to 1e-4, the proportions
    /// to 1e-3, the margin and the length exactly (to rounding).
    pub fn accuracy(self) -> f64 {
        match self {
            Objective::KinvMean | Objective::KinvMax => crate::indices::KINV_TOL,
            Objective::Margin | Objective::Length => 1e-12,
            _ => crate::indices::PROP_TOL,
        }
    }

    /// Needs the geometric analysis (the proportions).
    pub(crate) fn needs_analysis(self) -> bool {
        !matches!(
            self,
            Objective::KinvMean | Objective::KinvMax | Objective::Margin | Objective::Length
        )
    }
}

/// Maximise or minimise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    /// Larger is better.
    Maximize,
    /// Smaller is better.
    Minimize,
}

impl Sense {
    pub(crate) fn sign(self) -> f64 {
        match self {
            Sense::Maximize => 1.0,
            Sense::Minimize => -1.0,
        }
    }
}

/// One objective with its sense.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Goal {
    /// The objective.
    pub objective: Objective,
    /// Its sense.
    pub sense: Sense,
}

/// A lower or upper bound on an objective.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bound {
    /// The objective bounded.
    pub objective: Objective,
    /// `true`: `value >= limit`; `false`: `value <= limit`.
    pub at_least: bool,
    /// The limit.
    pub limit: f64,
}

/// A disc of the section `(ρ, z)` (units of d2) that must lie in one region
/// of the workspace crossed by no singular curve: a reachable one, or with
/// `four` a 4-solution one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TaskDisc {
    /// Centre ρ.
    pub rho: f64,
    /// Centre z.
    pub z: f64,
    /// Radius.
    pub radius: f64,
    /// Inside the 4-solution region (otherwise: at least 2 solutions).
    pub four: bool,
}

/// Radians as degrees rounded to 1e-9 (a typed −60° reads back as −60).
fn deg(v: f64) -> f64 {
    (v.to_degrees() * 1e9).round() / 1e9 + 0.0
}

/// What a study keeps fixed besides its box of `(d3, d4, r2)`: the twists
/// α2, α3 (radians) and the offset r3 of every design. The family's
/// (`−π/2`, `π/2`, 0) is a family study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Twists {
    /// Twist between axes 1 and 2, radians.
    pub alpha2: f64,
    /// Twist between axes 2 and 3, radians.
    pub alpha3: f64,
    /// Offset along axis 3 (units of d2).
    pub r3: f64,
}

impl Twists {
    /// The paper's family: `α2 = −π/2`, `α3 = π/2`, `r3 = 0`.
    pub const FAMILY: Twists = Twists {
        alpha2: -std::f64::consts::FRAC_PI_2,
        alpha3: std::f64::consts::FRAC_PI_2,
        r3: 0.0,
    };

    /// The robot of these twists with lengths `p = [d3, d4, r2]`.
    pub fn robot(&self, p: [f64; 3]) -> Result<crate::robot::Robot> {
        crate::robot::Robot::new(self.alpha2, self.alpha3, p[0], p[1], p[2], self.r3)
    }
}

/// A design question: objectives, constraints and the parameter box.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Query {
    /// 1 to 3 objectives.
    pub goals: Vec<Goal>,
    /// Allowed topologies (`None`: all).
    pub wt: Option<Vec<Topology>>,
    /// Required cuspidality (`None`: either).
    pub cuspidal: Option<bool>,
    /// No toroidal cavity.
    pub no_cavity: bool,
    /// No enclosed void on the axis.
    pub no_axial_void: bool,
    /// Bounds on objectives.
    pub bounds: Vec<Bound>,
    /// A task disc.
    pub task: Option<TaskDisc>,
    /// The box: `(min, max)` of d3, d4, r2 (a fixed axis has `min = max`).
    pub boxes: [(f64, f64); 3],
    /// Objective tolerance of the reported front.
    pub tolerance: f64,
    /// The robots' joint stops (none: unlimited). With stops the indices
    /// are taken over the joint box, `cuspidal` reads "cuspidal within the
    /// limits" and the task disc must be reached inside the box
    /// ([`super::within`]).
    #[serde(default, skip_serializing_if = "Limits::is_none")]
    pub limits: Limits,
    /// The twists and offset of every design (none: the family's). Outside
    /// the family a design is analysed by the sampled analysis of any 3R
    /// ([`super::general`]): no topology WT, no `margin` (the family's
    /// surfaces), and a class constraint must hold at the design's
    /// neighbours too.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twists: Option<Twists>,
}

/// The default box of a study (the paper's range): d3, d4 ∈ (0, 5], r2 ∈ [0, 4]
/// (lengths start at the smallest valid one).
pub const DEFAULT_BOX: [(f64, f64); 3] = [(MIN_LENGTH, 5.0), (MIN_LENGTH, 5.0), (0.0, 4.0)];

/// The default objective tolerance.
pub const DEFAULT_TOLERANCE: f64 = 5e-3;

/// The smallest tolerance a study accepts: during the search the indices
/// are computed to the maps' accuracy, 1e-3 (mean K⁻¹; the area ratio to
/// 1e-5), so a front cannot be promised finer than that.
pub const MIN_TOLERANCE: f64 = 1e-3;

/// The robustness rule: every design of a study is at least this far
/// (relative distance in d4, the `margin` objective) from every
/// classification surface, so that its topology — and the cusps, nodes and
/// regions it stands for — survives a small change of its lengths. A
/// design on a surface belongs to neither class. A lower bound on `margin`
/// in the query replaces it (`margin=0` turns it off).
pub const DEFAULT_MIN_MARGIN: f64 = 1e-3;

impl Query {
    /// A query for `goals` over the default box, no constraint.
    pub fn new(goals: Vec<Goal>) -> Query {
        Query {
            goals,
            wt: None,
            cuspidal: None,
            no_cavity: false,
            no_axial_void: false,
            bounds: Vec::new(),
            task: None,
            boxes: DEFAULT_BOX,
            tolerance: DEFAULT_TOLERANCE,
            limits: Limits::NONE,
            twists: None,
        }
    }

    /// The twists of a study outside the family (`None` for the family's,
    /// given or not).
    pub fn general_twists(&self) -> Option<Twists> {
        self.twists.filter(|t| *t != Twists::FAMILY)
    }

    /// Checks the query: 1–3 distinct objectives, a valid box, finite
    /// bounds, a positive task radius, a positive tolerance.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::InvalidQuery(m));
        if self.goals.is_empty() || self.goals.len() > 3 {
            return bad(format!("1 to 3 objectives, not {}", self.goals.len()));
        }
        for (k, g) in self.goals.iter().enumerate() {
            if self.goals[..k].iter().any(|h| h.objective == g.objective) {
                return bad(format!("objective {} given twice", g.objective.name()));
            }
        }
        for (name, (lo, hi), min) in [
            ("d3", self.boxes[0], MIN_LENGTH),
            ("d4", self.boxes[1], MIN_LENGTH),
            ("r2", self.boxes[2], 0.0),
        ] {
            if !(lo.is_finite() && hi.is_finite()) || lo > hi || lo < min || hi > MAX_LENGTH {
                return bad(format!(
                    "{name} range {}:{} must satisfy {} <= min <= max <= {}",
                    short(lo),
                    short(hi),
                    short(min),
                    short(MAX_LENGTH)
                ));
            }
        }
        if let Some(b) = self.bounds.iter().find(|b| !b.limit.is_finite()) {
            return bad(format!("bound on {} is not a number", b.objective.name()));
        }
        if let Some(t) = self.task {
            if !(t.rho.is_finite() && t.z.is_finite() && t.radius.is_finite()) || t.radius <= 0.0 {
                return bad("task disc: finite centre and a positive radius".into());
            }
            if t.rho < 0.0 {
                return bad(format!(
                    "task disc: ρ = {} is negative; the section is the half-plane ρ >= 0 \
                     (the workspace turns about axis 1)",
                    short(t.rho)
                ));
            }
        }
        if !(self.tolerance.is_finite() && self.tolerance >= MIN_TOLERANCE) {
            return bad(format!(
                "tolerance {} is below the accuracy the search computes the indices to \
                 ({MIN_TOLERANCE}): use a tolerance of at least {MIN_TOLERANCE}",
                short(self.tolerance)
            ));
        }
        if self.wt.as_ref().is_some_and(|w| w.is_empty()) {
            return bad("the topology list is empty".into());
        }
        if let Some(t) = self.general_twists() {
            self.validate_general(t)?;
        }
        Ok(())
    }

    /// What a study outside the family cannot ask: topologies and the
    /// margin name the family's classes and surfaces; the twists must make
    /// a valid robot.
    fn validate_general(&self, t: Twists) -> Result<()> {
        let bad = |m: String| Err(Error::InvalidQuery(m));
        let robot = format!(
            "α2 = {}°, α3 = {}°, r3 = {}",
            short(deg(t.alpha2)),
            short(deg(t.alpha3)),
            short(t.r3)
        );
        if let Err(e) = t.robot([1.0, 1.0, 1.0]) {
            return bad(format!("the robots' twists: {e}"));
        }
        if self.wt.is_some() {
            return bad(format!(
                "topologies WT1–WT9 are the classes of the paper's family (α2 = −90°, α3 = 90°, \
                 r3 = 0); the robots of this study ({robot}) are outside it: constrain cuspidal, \
                 cavity or axial void instead"
            ));
        }
        if self.uses(Objective::Margin) {
            return bad(format!(
                "margin is the distance to the family's classification surfaces, which robots \
                 with {robot} do not have: outside the family a design's class is checked at its \
                 neighbours instead"
            ));
        }
        Ok(())
    }

    /// The smallest margin a design of this study may have: the query's own
    /// lower bound on `margin` if it has one, else [`DEFAULT_MIN_MARGIN`].
    pub fn min_margin(&self) -> f64 {
        self.bounds
            .iter()
            .filter(|b| b.objective == Objective::Margin && b.at_least)
            .map(|b| b.limit)
            .reduce(f64::max)
            .unwrap_or(DEFAULT_MIN_MARGIN)
    }

    /// `o` is a goal or bounded.
    pub(crate) fn uses(&self, o: Objective) -> bool {
        self.goals.iter().any(|g| g.objective == o) || self.bounds.iter().any(|b| b.objective == o)
    }

    /// The query uses a proportion (an objective or a bound).
    pub(crate) fn needs_proportions(&self) -> bool {
        Objective::ALL
            .iter()
            .any(|&o| o.needs_analysis() && self.uses(o))
    }

    /// Of the proportions, the query uses the 4-solution area ratio alone
    /// (and no axial-void constraint, which needs the full analysis).
    pub(crate) fn needs_prop4_only(&self) -> bool {
        self.uses(Objective::Prop4)
            && Objective::ALL
                .iter()
                .all(|&o| o == Objective::Prop4 || !o.needs_analysis() || !self.uses(o))
            && !self.no_axial_void
    }

    /// A short description of the constraints (for "no design satisfies …").
    pub fn describe_constraints(&self) -> String {
        let mut parts = Vec::new();
        if let Some(w) = &self.wt {
            parts.push(format!(
                "topology in {}",
                w.iter().map(|t| t.label()).collect::<Vec<_>>().join(",")
            ));
        }
        let within = if self.limits.is_none() {
            ""
        } else {
            " within the limits"
        };
        match self.cuspidal {
            Some(true) => parts.push(format!("cuspidal{within}")),
            Some(false) => parts.push(format!("non-cuspidal{within}")),
            None => {}
        }
        if self.no_cavity {
            parts.push("no cavity".into());
        }
        if self.no_axial_void {
            parts.push("no axial void".into());
        }
        for b in &self.bounds {
            parts.push(format!(
                "{} {} {}",
                b.objective.name(),
                if b.at_least { ">=" } else { "<=" },
                short(b.limit)
            ));
        }
        if self.general_twists().is_none()
            && !self
                .bounds
                .iter()
                .any(|b| b.objective == Objective::Margin && b.at_least)
        {
            parts.push(format!(
                "margin >= {DEFAULT_MIN_MARGIN} (every design keeps its class)"
            ));
        }
        if let Some(t) = self.task {
            parts.push(format!(
                "task disc ({}, {}) radius {}{}",
                short(t.rho),
                short(t.z),
                short(t.radius),
                if t.four {
                    " in the 4-solution region"
                } else {
                    ""
                }
            ));
            if !self.limits.is_none() {
                parts.push("the task disc reached inside the limits".into());
            }
        }
        if !self.limits.is_none() {
            let d = self.limits.degrees();
            parts.push(format!(
                "joint stops theta1 [{}, {}], theta2 [{}, {}], theta3 [{}, {}] deg",
                short(d[0][0]),
                short(d[0][1]),
                short(d[1][0]),
                short(d[1][1]),
                short(d[2][0]),
                short(d[2][1])
            ));
        }
        if let Some(t) = self.general_twists() {
            parts.push(format!(
                "robots with alpha2 = {}°, alpha3 = {}°, r3 = {} (class held at ±{} of the lengths)",
                short(deg(t.alpha2)),
                short(deg(t.alpha3)),
                short(t.r3),
                short(super::general::NEIGHBOUR),
            ));
        }
        let b = self.boxes;
        parts.push(format!(
            "d3 in {}:{}, d4 in {}:{}, r2 in {}:{}",
            short(b[0].0),
            short(b[0].1),
            short(b[1].0),
            short(b[1].1),
            short(b[2].0),
            short(b[2].1)
        ));
        parts.join(", ")
    }
}
