//! Design search: the Pareto set of manipulators for 1–3 objectives under
//! constraints, by adaptive lattice refinement.
//!
//! A [`Query`] names the objectives (each maximised or minimised), the
//! constraints (allowed topologies, cuspidal or not, no cavity, no axial
//! void, bounds on any objective, a task disc in the section) and the
//! parameter box. The [`Search`] evaluates a coarse lattice of the box
//! (17 × 17 × 9 points, fewer on a fixed axis), then repeatedly refines
//! around the designs that are non-dominated up to a slack `δ` (halving
//! the step each level, `δ` shrinking to the tolerance): every lattice
//! neighbour at half the step of such a design is evaluated. After the
//! last level the constraint boundaries next to front designs are bisected
//! (an optimum often sits on one: the shortest manipulator of a topology).
//! Every reported design is re-evaluated with every index at full accuracy
//! (during the search only the indices a query needs are computed, K⁻¹ to
//! the maps' 1e-3).
//!
//! Like [`crate::progressive::Progressive`], the search is a state machine —
//! [`Search::pending`] points to evaluate, [`Search::submit`] their
//! [`Evaluation`]s — so a caller can evaluate a round in parallel (rayon,
//! web workers) and stop at any time.
//!
//! Objective values are compared in "larger is better" form (`sense·value`).
//! A design `a` *dominates `b` by more than `t`* when it is better by more
//! than `t` in every objective. The reported front is checked against a
//! brute-force grid in the tests: no grid design dominates a reported one
//! by more than the tolerance, and every non-dominated grid design is
//! matched within the tolerance by a reported one.

use crate::classify::{classify, nearest_surface, Topology};
use crate::error::{Error, Result};
use crate::indices::{kinv_max_map, kinv_mean_tol, kinv_stats, proportions};
use crate::maps::{MAP_KINV_TOL, MAP_QUAD_TOL};
use crate::params::{Manipulator, MAX_LENGTH, MIN_LENGTH};
use crate::topology::Analysis;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;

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

    /// Parses a name (`kinv_mean`, also `kinv-mean`).
    pub fn from_name(s: &str) -> Result<Objective> {
        let s = s.trim().replace('-', "_");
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

    fn index(self) -> usize {
        Objective::ALL.iter().position(|&o| o == self).unwrap_or(0)
    }

    /// Needs the geometric analysis (the proportions).
    fn needs_analysis(self) -> bool {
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
    fn sign(self) -> f64 {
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
}

/// The default box of the page and the paper: d3, d4 ∈ (0, 5], r2 ∈ [0, 4]
/// (lengths start at the smallest valid one).
pub const DEFAULT_BOX: [(f64, f64); 3] = [(MIN_LENGTH, 5.0), (MIN_LENGTH, 5.0), (0.0, 4.0)];

/// The default objective tolerance.
pub const DEFAULT_TOLERANCE: f64 = 5e-3;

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
        }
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
                    "{name} range {lo}:{hi} must satisfy {min} <= min <= max <= {MAX_LENGTH}"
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
        }
        if !(self.tolerance > 0.0 && self.tolerance.is_finite()) {
            return bad(format!(
                "tolerance must be positive, not {}",
                self.tolerance
            ));
        }
        if self.wt.as_ref().is_some_and(|w| w.is_empty()) {
            return bad("the topology list is empty".into());
        }
        Ok(())
    }

    /// `o` is a goal or bounded.
    fn uses(&self, o: Objective) -> bool {
        self.goals.iter().any(|g| g.objective == o) || self.bounds.iter().any(|b| b.objective == o)
    }

    fn needs_analysis(&self) -> bool {
        Objective::ALL
            .iter()
            .any(|&o| o.needs_analysis() && self.uses(o))
            || self.no_axial_void
            || self.task.is_some()
    }

    /// Of the analysis, the query uses the 4-solution area ratio alone (no
    /// other proportion, no axial-void or task constraint).
    fn needs_prop4_only(&self) -> bool {
        self.uses(Objective::Prop4)
            && Objective::ALL
                .iter()
                .all(|&o| o == Objective::Prop4 || !o.needs_analysis() || !self.uses(o))
            && !self.no_axial_void
            && self.task.is_none()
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
        match self.cuspidal {
            Some(true) => parts.push("cuspidal".into()),
            Some(false) => parts.push("non-cuspidal".into()),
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
                b.limit
            ));
        }
        if let Some(t) = self.task {
            parts.push(format!(
                "task disc ({}, {}) radius {}{}",
                t.rho,
                t.z,
                t.radius,
                if t.four {
                    " in the 4-solution region"
                } else {
                    ""
                }
            ));
        }
        let b = self.boxes;
        parts.push(format!(
            "d3 in {}:{}, d4 in {}:{}, r2 in {}:{}",
            b[0].0, b[0].1, b[1].0, b[1].1, b[2].0, b[2].1
        ));
        parts.join(", ")
    }
}

/// One evaluated design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// d3.
    pub d3: f64,
    /// d4.
    pub d4: f64,
    /// r2.
    pub r2: f64,
    /// Analytic topology.
    pub wt: Topology,
    /// The topology has cusps.
    pub cuspidal: bool,
    /// Objective values in [`Objective::ALL`] order (`NaN`: not computed).
    pub values: [f64; 10],
    /// Every constraint holds.
    pub feasible: bool,
}

impl Evaluation {
    /// Value of an objective (`NaN` when not computed).
    pub fn value(&self, o: Objective) -> f64 {
        self.values[o.index()]
    }
}

/// Evaluates the design `p = [d3, d4, r2]` for `query`: the indices the
/// query needs, K⁻¹ to the maps' 1e-3 (`all`: every index, K⁻¹ to 1e-4),
/// and the constraints.
pub fn evaluate(query: &Query, p: [f64; 3], all: bool) -> Evaluation {
    let [d3, d4, r2] = p;
    let mut values = [f64::NAN; 10];
    let infeasible = |wt, values| Evaluation {
        d3,
        d4,
        r2,
        wt,
        cuspidal: false,
        values,
        feasible: false,
    };
    let Ok(man) = Manipulator::new(d3, d4, r2) else {
        return infeasible(Topology::WT1, values);
    };
    let wt = classify(&man).wt;
    let cuspidal = wt.cusps_nodes().0 > 0;
    values[Objective::Margin.index()] = nearest_surface(&man).distance();
    values[Objective::Length.index()] = d3 + d4 + r2;
    let mut feasible = query.wt.as_ref().is_none_or(|w| w.contains(&wt))
        && query.cuspidal.is_none_or(|c| c == cuspidal)
        && !(query.no_cavity && wt.properties().cavity);
    // cheap constraints first: the expensive indices only where they matter
    if feasible || all {
        if all {
            let k = kinv_stats(&man);
            values[Objective::KinvMean.index()] = k.mean;
            values[Objective::KinvMax.index()] = k.max;
        } else {
            // during the search, to the maps' accuracy (1e-3, well inside
            // the tolerance); only what the query uses
            if query.uses(Objective::KinvMean) {
                values[Objective::KinvMean.index()] = kinv_mean_tol(&man, MAP_KINV_TOL);
            }
            if query.uses(Objective::KinvMax) {
                values[Objective::KinvMax.index()] = kinv_max_map(&man);
            }
        }
        if !all && query.needs_prop4_only() {
            // the area-ratio maps' sweep (z ≥ 0, 4-solution pieces only):
            // within 1e-5 of the full analysis, 2× cheaper
            values[Objective::Prop4.index()] = Analysis::prop4_only(&man, MAP_QUAD_TOL);
        } else if all || query.needs_analysis() {
            let a = Analysis::new(&man);
            let pr = proportions(&a);
            for (o, v) in [
                (Objective::Prop4, pr.prop4),
                (Objective::Prop2, pr.prop2),
                (Objective::PropReachable, pr.prop_reachable),
                (Objective::Vol4, pr.vol4),
                (Objective::Vol2, pr.vol2),
                (Objective::VolReachable, pr.vol_reachable),
            ] {
                values[o.index()] = v;
            }
            if query.no_axial_void && a.regions().iter().any(|r| r.is_axial_void()) {
                feasible = false;
            }
            if let Some(t) = query.task {
                feasible &= task_fits(&a, t);
            }
        }
        feasible &= query.bounds.iter().all(|b| {
            let v = values[b.objective.index()];
            if b.at_least {
                v >= b.limit
            } else {
                v <= b.limit
            }
        });
    }
    Evaluation {
        d3,
        d4,
        r2,
        wt,
        cuspidal,
        values,
        feasible,
    }
}

/// The task disc lies in one region crossed by no singular curve, with at
/// least 2 (or, `four`, 4) solutions: the centre's count, and no image
/// curve (nor its mirror `ρ → −ρ`, for a disc across the axis) closer to
/// the centre than the radius.
pub fn task_fits(a: &Analysis, t: TaskDisc) -> bool {
    let man = &a.manipulator;
    let count = crate::ik::solution_count(man, t.rho.abs(), t.z);
    if count < if t.four { 4 } else { 2 } {
        return false;
    }
    let c = [t.rho, t.z];
    let r2 = t.radius * t.radius;
    for curve in &a.curves {
        for w in curve.points.windows(2) {
            for s in [1.0, -1.0] {
                let p = [s * w[0][0], w[0][1]];
                let q = [s * w[1][0], w[1][1]];
                if dist2_to_segment(c, p, q) < r2 {
                    return false;
                }
            }
        }
    }
    true
}

fn dist2_to_segment(c: [f64; 2], p: [f64; 2], q: [f64; 2]) -> f64 {
    let d = [q[0] - p[0], q[1] - p[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let u = if len2 > 0.0 {
        (((c[0] - p[0]) * d[0] + (c[1] - p[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let e = [p[0] + u * d[0] - c[0], p[1] + u * d[1] - c[1]];
    e[0] * e[0] + e[1] * e[1]
}

/// `a` is better than `b` by more than `t` in every goal.
pub fn dominates_by(goals: &[Goal], a: &Evaluation, b: &Evaluation, t: f64) -> bool {
    goals.iter().all(|g| {
        let s = g.sense.sign();
        s * a.value(g.objective) > s * b.value(g.objective) + t
    })
}

/// `a` is at least as good as `b` in every goal and better in one (Pareto
/// dominance).
pub fn dominates(goals: &[Goal], a: &Evaluation, b: &Evaluation) -> bool {
    let mut better = false;
    for g in goals {
        let s = g.sense.sign();
        let (x, y) = (s * a.value(g.objective), s * b.value(g.objective));
        if x < y {
            return false;
        }
        better |= x > y;
    }
    better
}

/// The non-dominated feasible evaluations among `evals` (indices, in
/// order).
pub fn pareto(goals: &[Goal], evals: &[Evaluation]) -> Vec<usize> {
    let feasible: Vec<usize> = (0..evals.len()).filter(|&k| evals[k].feasible).collect();
    let out = dominated(goals, evals, &feasible, None);
    feasible
        .into_iter()
        .zip(out)
        .filter_map(|(k, d)| (!d).then_some(k))
        .collect()
}

/// For each evaluation `idx[i]`: is another of `idx` better — Pareto
/// dominance ([`dominates`]), or with `slack` better by more than it in
/// every goal ([`dominates_by`])?
///
/// One pass in lexicographic order of the goals (best first): a dominator
/// always comes before what it dominates, and it suffices to compare with
/// the Pareto front of the points before (whatever beats a point, a front
/// point at least as good as it in every goal beats it too). The front is
/// small, so this is far below the n² comparisons of the direct test on
/// the ten thousands of evaluations of a search; the answers are the same
/// (test).
fn dominated(goals: &[Goal], evals: &[Evaluation], idx: &[usize], slack: Option<f64>) -> Vec<bool> {
    let score = |k: usize| -> Vec<f64> {
        goals
            .iter()
            .map(|g| g.sense.sign() * evals[k].value(g.objective))
            .collect()
    };
    let scores: Vec<Vec<f64>> = idx.iter().map(|&k| score(k)).collect();
    let mut order: Vec<usize> = (0..idx.len()).collect();
    order.sort_by(|&a, &b| {
        scores[b]
            .iter()
            .zip(&scores[a])
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let plain = |a: usize, b: usize| dominates(goals, &evals[idx[a]], &evals[idx[b]]);
    let beats = |a: usize, b: usize| match slack {
        Some(t) => dominates_by(goals, &evals[idx[a]], &evals[idx[b]], t),
        None => plain(a, b),
    };
    let mut front: Vec<usize> = Vec::new();
    let mut out = vec![false; idx.len()];
    for &i in &order {
        out[i] = front.iter().any(|&f| beats(f, i));
        // the Pareto front of the points so far (a later point never
        // dominates an earlier one in this order)
        let on_front = match slack {
            None => !out[i],
            Some(_) => !front.iter().any(|&f| plain(f, i)),
        };
        if on_front {
            front.push(i);
        }
    }
    out
}

/// A reported design: every index at full accuracy, and the faces of the
/// box it lies on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reported {
    /// The evaluation (all values computed).
    pub eval: Evaluation,
    /// The box faces it lies on: `d3_min`, `d3_max`, …
    pub on_bound: Vec<&'static str>,
}

/// Levels of refinement after the coarse lattice.
const LEVELS: usize = 5;
/// Largest number of designs refined per level.
const MAX_CANDIDATES: usize = 400;
/// Bisections of a constraint boundary next to a front design (the
/// boundary is then known to `step/2^6` of the last level).
const POLISH_ROUNDS: usize = 6;

fn midpoint(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        0.5 * (a[0] + b[0]),
        0.5 * (a[1] + b[1]),
        0.5 * (a[2] + b[2]),
    ]
}

/// The search state machine (see the module documentation).
#[derive(Debug, Clone)]
pub struct Search {
    /// The query.
    pub query: Query,
    /// Every evaluation so far.
    pub evals: Vec<Evaluation>,
    pending: Vec<[f64; 3]>,
    /// Finest lattice keys seen.
    seen: HashSet<[i64; 3]>,
    /// Step of the coarse lattice per axis (0 on a fixed axis).
    coarse: [f64; 3],
    /// Current level (0 = coarse lattice).
    level: usize,
    /// Change of the objectives over one coarse step (90th percentile of
    /// the neighbour differences, largest over the goals).
    variation: f64,
    /// Constraint-boundary polish: `(feasible, infeasible)` point pairs
    /// being bisected, and the rounds done.
    polish: Vec<([f64; 3], [f64; 3])>,
    polish_rounds: usize,
    done: bool,
}

impl Search {
    /// Plans the coarse lattice (nothing is evaluated yet).
    pub fn new(query: Query) -> Result<Search> {
        query.validate()?;
        let counts = [17usize, 17, 9];
        let mut coarse = [0.0; 3];
        let mut axes: Vec<Vec<f64>> = Vec::new();
        for k in 0..3 {
            let (lo, hi) = query.boxes[k];
            if hi > lo {
                coarse[k] = (hi - lo) / (counts[k] - 1) as f64;
                axes.push((0..counts[k]).map(|i| lo + coarse[k] * i as f64).collect());
            } else {
                axes.push(vec![lo]);
            }
        }
        let mut s = Search {
            query,
            evals: Vec::new(),
            pending: Vec::new(),
            seen: HashSet::new(),
            coarse,
            level: 0,
            variation: 0.0,
            polish: Vec::new(),
            polish_rounds: 0,
            done: false,
        };
        for &a in &axes[0] {
            for &b in &axes[1] {
                for &c in &axes[2] {
                    s.push([a, b, c]);
                }
            }
        }
        Ok(s)
    }

    /// Lattice key of a point at the finest step.
    fn key(&self, p: [f64; 3]) -> [i64; 3] {
        let mut k = [0i64; 3];
        for (a, kk) in k.iter_mut().enumerate() {
            let fine = self.coarse[a] / (1u64 << LEVELS) as f64;
            *kk = if fine > 0.0 {
                ((p[a] - self.query.boxes[a].0) / fine).round() as i64
            } else {
                0
            };
        }
        k
    }

    fn push(&mut self, p: [f64; 3]) {
        let key = self.key(p);
        if self.seen.insert(key) {
            self.pending.push(p);
        }
    }

    /// The points to evaluate this round, `[d3, d4, r2]`.
    pub fn pending(&self) -> &[[f64; 3]] {
        &self.pending
    }

    /// The current round (0 = the coarse lattice) and the number of rounds
    /// (levels and boundary polish).
    pub fn level(&self) -> (usize, usize) {
        (self.level + self.polish_rounds, LEVELS + 1 + POLISH_ROUNDS)
    }

    /// `true` when the search has finished.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// Stores the evaluations of [`Search::pending`] (in order) and plans
    /// the next round. Refuses a wrong count.
    pub fn submit(&mut self, evals: Vec<Evaluation>) -> Result<()> {
        if evals.len() != self.pending.len() {
            return Err(Error::InvalidQuery(format!(
                "{} evaluations for {} pending designs",
                evals.len(),
                self.pending.len()
            )));
        }
        self.pending.clear();
        self.evals.extend(evals);
        if self.level >= LEVELS {
            self.polish_round();
            return Ok(());
        }
        // refine around the designs non-dominated up to the level's slack:
        // the change of the objectives over one step of this level (from
        // the coarse lattice's neighbour differences), at least the tolerance
        if self.level == 0 {
            self.variation = self.coarse_variation();
        }
        let slack = (self.variation / (1u64 << self.level) as f64).max(self.query.tolerance);
        let goals = self.query.goals.clone();
        let feasible: Vec<usize> = (0..self.evals.len())
            .filter(|&k| self.evals[k].feasible)
            .collect();
        let beaten = dominated(&goals, &self.evals, &feasible, Some(slack));
        let mut cands: Vec<usize> = feasible
            .iter()
            .zip(beaten)
            .filter_map(|(&k, b)| (!b).then_some(k))
            .collect();
        // one candidate per cell of objective space of side slack/2 (the
        // best in the first goal), at most MAX_CANDIDATES
        let cell = (slack / 2.0).max(self.query.tolerance);
        let g0 = goals[0];
        cands.sort_by(|&a, &b| {
            let s = g0.sense.sign();
            (s * self.evals[b].value(g0.objective))
                .total_cmp(&(s * self.evals[a].value(g0.objective)))
        });
        let mut cells: HashSet<Vec<i64>> = HashSet::new();
        cands.retain(|&k| {
            let key: Vec<i64> = goals
                .iter()
                .map(|g| (self.evals[k].value(g.objective) / cell).floor() as i64)
                .collect();
            cells.insert(key)
        });
        cands.truncate(MAX_CANDIDATES);
        self.level += 1;
        let h: Vec<f64> = (0..3)
            .map(|a| self.coarse[a] / (1u64 << self.level) as f64)
            .collect();
        for k in cands {
            let e = &self.evals[k];
            let c = [e.d3, e.d4, e.r2];
            // the lattice neighbours at the new step (diagonals too: a
            // feasible band can run across the axes)
            for da in -1..=1 {
                for db in -1..=1 {
                    for dc in -1..=1 {
                        let d = [da as f64, db as f64, dc as f64];
                        if d == [0.0; 3] || (0..3).any(|a| h[a] == 0.0 && d[a] != 0.0) {
                            continue;
                        }
                        let mut p = c;
                        let mut inside = true;
                        for a in 0..3 {
                            p[a] += d[a] * h[a];
                            let (lo, hi) = self.query.boxes[a];
                            inside &= p[a] >= lo - 1e-12 && p[a] <= hi + 1e-12;
                            p[a] = p[a].clamp(lo, hi);
                        }
                        if inside {
                            self.push(p);
                        }
                    }
                }
            }
        }
        if self.pending.is_empty() {
            self.done = true;
        }
        Ok(())
    }

    /// After the last level: where a front design has an infeasible axis
    /// neighbour (an optimum on a constraint boundary, e.g. the smallest
    /// length of a topology), the boundary is bisected [`POLISH_ROUNDS`]
    /// times between them, one round per midpoint.
    fn polish_round(&mut self) {
        if self.polish_rounds == 0 && self.polish.is_empty() {
            let h: Vec<f64> = (0..3)
                .map(|a| self.coarse[a] / (1u64 << LEVELS) as f64)
                .collect();
            let mut by_key: std::collections::HashMap<[i64; 3], usize> =
                std::collections::HashMap::new();
            for (k, e) in self.evals.iter().enumerate() {
                by_key.insert(self.key([e.d3, e.d4, e.r2]), k);
            }
            for k in pareto(&self.query.goals, &self.evals) {
                let e = &self.evals[k];
                let c = [e.d3, e.d4, e.r2];
                for a in 0..3 {
                    if h[a] == 0.0 {
                        continue;
                    }
                    for d in [-1.0, 1.0] {
                        let mut p = c;
                        p[a] += d * h[a];
                        if let Some(&j) = by_key.get(&self.key(p)) {
                            if !self.evals[j].feasible {
                                let q = &self.evals[j];
                                self.polish.push((c, [q.d3, q.d4, q.r2]));
                            }
                        }
                    }
                }
            }
            self.polish.truncate(MAX_CANDIDATES);
        } else {
            // the last round's midpoints replace one end of their pair
            let n = self.polish.len();
            let results: Vec<bool> = self.evals[self.evals.len() - n..]
                .iter()
                .map(|e| e.feasible)
                .collect();
            for (pair, ok) in self.polish.iter_mut().zip(results) {
                let m = midpoint(pair.0, pair.1);
                if ok {
                    pair.0 = m;
                } else {
                    pair.1 = m;
                }
            }
        }
        if self.polish.is_empty() || self.polish_rounds == POLISH_ROUNDS {
            self.done = true;
            return;
        }
        self.polish_rounds += 1;
        // midpoints are off the lattice: pushed directly, not through `seen`
        self.pending = self.polish.iter().map(|&(a, b)| midpoint(a, b)).collect();
    }

    /// The 90th percentile of `|Δ objective|` between coarse-lattice
    /// neighbours (both feasible), largest over the goals.
    fn coarse_variation(&self) -> f64 {
        let mut by_key: std::collections::HashMap<[i64; 3], usize> =
            std::collections::HashMap::new();
        for (k, e) in self.evals.iter().enumerate() {
            by_key.insert(self.key([e.d3, e.d4, e.r2]), k);
        }
        let stride = 1i64 << LEVELS;
        let mut worst = 0.0f64;
        for g in &self.query.goals {
            let mut diffs = Vec::new();
            for (key, &k) in &by_key {
                for a in 0..3 {
                    let mut n = *key;
                    n[a] += stride;
                    if let Some(&j) = by_key.get(&n) {
                        let (x, y) = (&self.evals[k], &self.evals[j]);
                        if x.feasible && y.feasible {
                            let d = (x.value(g.objective) - y.value(g.objective)).abs();
                            if d.is_finite() {
                                diffs.push(d);
                            }
                        }
                    }
                }
            }
            if !diffs.is_empty() {
                diffs.sort_by(f64::total_cmp);
                worst = worst.max(diffs[diffs.len() * 9 / 10]);
            }
        }
        worst
    }

    /// Runs the whole search on this thread.
    pub fn run(&mut self) -> Result<()> {
        while !self.is_done() {
            let evals = self
                .pending
                .iter()
                .map(|&p| evaluate(&self.query, p, false))
                .collect();
            self.submit(evals)?;
        }
        Ok(())
    }

    /// The current front: non-dominated feasible designs, sorted by the
    /// first objective, best first, thinned so that no two are within the
    /// tolerance of each other in every goal (each dropped design is matched
    /// within the tolerance by a kept one).
    pub fn front(&self) -> Vec<&Evaluation> {
        let mut f: Vec<&Evaluation> = pareto(&self.query.goals, &self.evals)
            .into_iter()
            .map(|k| &self.evals[k])
            .collect();
        let g = self.query.goals[0];
        f.sort_by(|a, b| {
            (g.sense.sign() * b.value(g.objective))
                .total_cmp(&(g.sense.sign() * a.value(g.objective)))
        });
        // an approximation of the front to the tolerance: a design is kept
        // unless a kept one is within the tolerance of it in every goal
        let t = self.query.tolerance;
        let goals = &self.query.goals;
        let mut kept: Vec<&Evaluation> = Vec::new();
        for e in f {
            let matched = kept.iter().any(|k| {
                goals.iter().all(|g| {
                    let s = g.sense.sign();
                    s * k.value(g.objective) >= s * e.value(g.objective) - t
                })
            });
            if !matched {
                kept.push(e);
            }
        }
        kept
    }

    /// The reported designs: the front re-evaluated with every index, with
    /// the box faces they lie on. An empty front is
    /// [`Error::NoFeasibleDesign`].
    pub fn report(&self) -> Result<Vec<Reported>> {
        let front = self.front();
        if front.is_empty() {
            return Err(Error::NoFeasibleDesign(self.query.describe_constraints()));
        }
        Ok(front
            .into_iter()
            .map(|e| self.reported(evaluate(&self.query, [e.d3, e.d4, e.r2], true)))
            .collect())
    }

    /// Wraps a full evaluation with its box faces.
    pub fn reported(&self, eval: Evaluation) -> Reported {
        let mut on_bound = Vec::new();
        let names = [
            ("d3_min", "d3_max"),
            ("d4_min", "d4_max"),
            ("r2_min", "r2_max"),
        ];
        let p = [eval.d3, eval.d4, eval.r2];
        for a in 0..3 {
            let (lo, hi) = self.query.boxes[a];
            if hi > lo {
                let tol = 1e-9 * (hi - lo);
                if (p[a] - lo).abs() <= tol {
                    on_bound.push(names[a].0);
                }
                if (p[a] - hi).abs() <= tol {
                    on_bound.push(names[a].1);
                }
            }
        }
        Reported { eval, on_bound }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn goal(o: Objective, s: Sense) -> Goal {
        Goal {
            objective: o,
            sense: s,
        }
    }

    /// An evaluation with these objective values (the design itself does
    /// not matter to dominance).
    fn with_values(values: [f64; 10], feasible: bool) -> Evaluation {
        Evaluation {
            d3: 1.0,
            d4: 1.0,
            r2: 1.0,
            wt: Topology::WT3,
            cuspidal: true,
            values,
            feasible,
        }
    }

    #[test]
    fn the_search_takes_prop4_from_the_maps_sweep_when_nothing_else_needs_the_analysis() {
        let q = Query::new(vec![
            goal(Objective::KinvMean, Sense::Maximize),
            goal(Objective::Prop4, Sense::Maximize),
        ]);
        assert!(q.needs_prop4_only());
        let mut rng = ortho3r_testkit::rng(11);
        for _ in 0..60 {
            let p = [
                rng.uniform(0.05, 5.0),
                rng.uniform(0.05, 5.0),
                rng.uniform(0.0, 4.0),
            ];
            let fast = evaluate(&q, p, false);
            let full = evaluate(&q, p, true);
            let (a, b) = (fast.value(Objective::Prop4), full.value(Objective::Prop4));
            assert!((a - b).abs() < 1e-5, "{p:?}: {a} vs {b}");
            assert!(
                fast.value(Objective::Prop2).is_nan(),
                "only what the query uses"
            );
            assert_eq!(fast.feasible, full.feasible);
        }
        // any other use of the analysis takes the full one
        let mut other = q.clone();
        other.bounds.push(Bound {
            objective: Objective::Prop2,
            at_least: true,
            limit: 0.1,
        });
        assert!(!other.needs_prop4_only());
        let mut void = q.clone();
        void.no_axial_void = true;
        assert!(!void.needs_prop4_only());
        assert!(!Query::new(vec![goal(Objective::KinvMean, Sense::Maximize)]).needs_prop4_only());
    }

    #[test]
    fn names_round_trip_and_bad_queries_are_refused() {
        for o in Objective::ALL {
            assert_eq!(Objective::from_name(o.name()).unwrap(), o);
        }
        assert_eq!(
            Objective::from_name("kinv-mean").unwrap(),
            Objective::KinvMean
        );
        assert!(Objective::from_name("speed").is_err());
        assert!(Query::new(vec![]).validate().is_err());
        let g = goal(Objective::Prop4, Sense::Maximize);
        assert!(Query::new(vec![g, g]).validate().is_err());
        let mut q = Query::new(vec![g]);
        q.boxes[0] = (3.0, 2.0);
        assert!(q.validate().is_err());
        q.boxes[0] = (0.0, 2.0);
        assert!(q.validate().is_err(), "d3 = 0 is not a manipulator");
        let mut q = Query::new(vec![g]);
        q.task = Some(TaskDisc {
            rho: 1.0,
            z: 0.0,
            radius: 0.0,
            four: false,
        });
        assert!(q.validate().is_err());
    }

    #[test]
    fn pareto_keeps_exactly_the_non_dominated() {
        let goals = [
            goal(Objective::KinvMean, Sense::Maximize),
            goal(Objective::Length, Sense::Minimize),
        ];
        let mk = |m: f64, l: f64, feasible: bool| {
            let mut values = [f64::NAN; 10];
            values[Objective::KinvMean.index()] = m;
            values[Objective::Length.index()] = l;
            with_values(values, feasible)
        };
        let evals = vec![
            mk(0.2, 3.0, true),
            mk(0.1, 2.0, true),
            mk(0.1, 3.0, true),  // dominated by both
            mk(0.3, 1.0, false), // infeasible
            mk(0.25, 4.0, true),
        ];
        let mut f = pareto(&goals, &evals);
        f.sort();
        assert_eq!(f, vec![0, 1, 4]);
        // better in both by 0.1 and 0.5: dominates by any slack below 0.1
        let worse = mk(0.1, 3.5, true);
        assert!(dominates_by(&goals, &evals[0], &worse, 0.05));
        assert!(!dominates_by(&goals, &evals[0], &worse, 0.2));
        // equal in one objective: dominates, but not by any slack
        assert!(dominates(&goals, &evals[0], &evals[2]));
        assert!(!dominates_by(&goals, &evals[0], &evals[2], 0.0));
    }

    #[test]
    fn the_one_pass_dominance_equals_the_direct_test() {
        let mut rng = ortho3r_testkit::rng(21);
        let objectives = [Objective::KinvMean, Objective::Prop4, Objective::Length];
        for trial in 0..60 {
            let n_goals = 1 + trial % 3;
            let goals: Vec<Goal> = (0..n_goals)
                .map(|i| {
                    let sense = if rng.unit() < 0.5 {
                        Sense::Maximize
                    } else {
                        Sense::Minimize
                    };
                    goal(objectives[i], sense)
                })
                .collect();
            // coarse values: many ties and exact duplicates
            let levels = [3.0, 10.0, 1000.0][trial % 3];
            let evals: Vec<Evaluation> = (0..300)
                .map(|_| {
                    let mut values = [f64::NAN; 10];
                    for o in objectives {
                        values[o.index()] = (rng.unit() * levels).floor() / levels;
                    }
                    with_values(values, rng.unit() < 0.9)
                })
                .collect();
            let feasible: Vec<usize> = (0..evals.len()).filter(|&k| evals[k].feasible).collect();
            let direct: Vec<usize> = feasible
                .iter()
                .copied()
                .filter(|&k| {
                    !feasible
                        .iter()
                        .any(|&j| j != k && dominates(&goals, &evals[j], &evals[k]))
                })
                .collect();
            assert_eq!(pareto(&goals, &evals), direct, "trial {trial}");
            for slack in [0.0, 0.05, 0.3] {
                let direct: Vec<bool> = feasible
                    .iter()
                    .map(|&k| {
                        feasible
                            .iter()
                            .any(|&j| j != k && dominates_by(&goals, &evals[j], &evals[k], slack))
                    })
                    .collect();
                assert_eq!(
                    dominated(&goals, &evals, &feasible, Some(slack)),
                    direct,
                    "trial {trial}, slack {slack}"
                );
            }
        }
    }

    #[test]
    fn the_task_disc_is_checked_against_the_curves() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let a = Analysis::new(&man);
        // a point with 2 solutions and one with 4 (brute force)
        let (mut two, mut four) = (None, None);
        for i in 1..60 {
            for j in 0..60 {
                let (rho, z) = (0.07 * i as f64, 0.07 * j as f64 - 2.0);
                match crate::ik::solution_count(&man, rho, z) {
                    2 if two.is_none() => two = Some((rho, z)),
                    4 if four.is_none() => four = Some((rho, z)),
                    _ => {}
                }
            }
        }
        let (r4, z4) = four.unwrap();
        let tiny = |rho, z, four| TaskDisc {
            rho,
            z,
            radius: 1e-6,
            four,
        };
        assert!(task_fits(&a, tiny(r4, z4, true)));
        let (r2_, z2) = two.unwrap();
        assert!(task_fits(&a, tiny(r2_, z2, false)));
        assert!(!task_fits(&a, tiny(r2_, z2, true)), "2 solutions, not 4");
        // a huge disc crosses a curve
        assert!(!task_fits(
            &a,
            TaskDisc {
                rho: r4,
                z: z4,
                radius: 10.0,
                four: false
            }
        ));
        // outside the workspace
        assert!(!task_fits(&a, tiny(100.0, 0.0, false)));
    }
}
