//! What the tracking found: every branch, its events and postures, the
//! loop's permutation, and the verdict in plain words.

use crate::kinematics::Joints;
use serde::Serialize;

/// What happens to a branch at a waypoint (CSV `event`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Event {
    /// A posture of the first waypoint.
    Start,
    /// The branch goes on.
    Ok,
    /// The branch meets a singularity after this waypoint (before the next)
    /// and ends: its last waypoint. (A branch with a single row keeps its
    /// `start` or `appear` event; a posture of the first waypoint that is
    /// itself singular is `singular` there.)
    Singular,
    /// The branch appears here: the path entered a region with more
    /// solutions since the previous waypoint (or, within joint limits,
    /// its posture entered the joint box).
    Appear,
    /// The branch reaches a joint stop after this waypoint (before the
    /// next) and ends: its last waypoint (tracking within limits only).
    Limit,
}

impl Event {
    /// The CSV name.
    pub fn name(self) -> &'static str {
        match self {
            Event::Start => "start",
            Event::Ok => "ok",
            Event::Singular => "singular",
            Event::Appear => "appear",
            Event::Limit => "limit",
        }
    }
}

/// A branch at one waypoint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Waypoint index.
    pub i: usize,
    /// The branch's posture, a solution of the full IK at the waypoint
    /// (radians, wrapped to `(−π, π]`).
    pub joints: Joints,
    /// `det J` of that posture.
    pub det_j: f64,
    /// Its aspect (0-based label of [`crate::singular::aspects::AspectMap`]).
    pub aspect: usize,
    /// The event.
    pub event: Event,
}

/// One inverse branch along the path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// Branch number (those of the first waypoint first, in the order of
    /// [`crate::kinematics::ik::solve`], then in order of appearance).
    pub branch: usize,
    /// First waypoint.
    pub start_i: usize,
    /// Last waypoint reached.
    pub end_i: usize,
    /// Whether the branch reaches the last waypoint without a singularity
    /// (for a closed path and a branch of the first waypoint: goes all the
    /// way round; a branch born on the way completes when it reaches the
    /// end).
    pub completes: bool,
    /// Posture at the first waypoint.
    pub start: Joints,
    /// Posture at the end: at the last waypoint, or where the branch met
    /// its singularity.
    pub end: Joints,
    /// For a branch that ends singular: the end point where it stopped.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub singular_at: Option<[f64; 3]>,
    /// For a branch that ends at a joint stop: the end point where it
    /// stopped.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limit_at: Option<[f64; 3]>,
    /// For a branch that appears: the end point where it was born (on the
    /// singular curve the path crossed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub born_at: Option<[f64; 3]>,
    /// Its postures at the waypoints it visits.
    #[serde(skip)]
    pub samples: Vec<Sample>,
    /// The joint curve for drawing: every accepted continuation step, from
    /// birth (or the first waypoint) to the end (wrapped angles).
    #[serde(skip)]
    pub trace: Vec<Joints>,
}

/// Every branch along a path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tracking {
    /// Whether the path is closed.
    pub closed: bool,
    /// Number of waypoints.
    pub waypoints: usize,
    /// The branches.
    pub branches: Vec<Branch>,
    /// For a closed path, per branch: the index (in the first waypoint's
    /// list of postures, ordered as [`crate::kinematics::ik::solve`] orders them) of the
    /// posture it ends as at the last waypoint (the first one again), `None`
    /// if it does not complete. For a branch of the first waypoint that is
    /// the posture it returns as after one turn. Empty for an open path.
    pub permutation: Vec<Option<usize>>,
    /// Continuation steps taken (each one a full IK).
    #[serde(skip)]
    pub steps: usize,
    /// The first waypoint is on a continuum (axis 1 or axis 2): its
    /// continuum's postures are singular and start no branch.
    #[serde(skip)]
    pub start_on_continuum: bool,
    /// Tracked inside a joint box (some joint limited).
    #[serde(skip)]
    pub limited: bool,
}

impl Tracking {
    /// The postures of the first waypoint (the branches that start there).
    pub fn start_postures(&self) -> Vec<Joints> {
        self.branches
            .iter()
            .filter(|b| b.start_i == 0)
            .map(|b| b.start)
            .collect()
    }

    /// The rows of the CSV output, ordered by waypoint, then branch.
    pub fn rows(&self) -> Vec<(usize, &Sample)> {
        let mut rows: Vec<(usize, &Sample)> = self
            .branches
            .iter()
            .flat_map(|b| b.samples.iter().map(move |s| (b.branch, s)))
            .collect();
        rows.sort_by_key(|&(b, s)| (s.i, b));
        rows
    }

    /// Whether the loop changes posture: some branch goes all the way round
    /// and returns as another posture of the start point.
    pub fn changes_posture(&self) -> bool {
        self.branches
            .iter()
            .filter(|b| b.start_i == 0)
            .any(|b| matches!(self.permutation.get(b.branch), Some(Some(j)) if *j != b.branch))
    }

    /// The verdict in plain words (postures numbered from 1, as the lists
    /// of postures number them).
    pub fn verdict(&self) -> String {
        let starting: Vec<&Branch> = self.branches.iter().filter(|b| b.start_i == 0).collect();
        let n = starting.len();
        if n == 0 {
            let appeared = self.branches.len();
            let done = self.branches.iter().filter(|b| b.completes).count();
            if self.start_on_continuum {
                return format!(
                    "the path starts on an axis, where the postures form a continuum with det J = 0: \
                     no posture starts there; {appeared} appear on the way, {done} of them reach the end"
                );
            }
            return if appeared == 0 && self.limited {
                "no posture inside the joint stops reaches any point of the path (without the \
                 stops some may)"
                    .into()
            } else if appeared == 0 {
                "the path is unreachable: no posture reaches any of its points".into()
            } else {
                format!(
                    "the path starts outside the workspace: {} on the way, {done} of them reach the end",
                    if appeared == 1 {
                        "1 posture appears".to_string()
                    } else {
                        format!("{appeared} postures appear")
                    }
                )
            };
        }
        let done = starting.iter().filter(|b| b.completes).count();
        // the key fact first: for a loop, whether repeating it changes
        // posture; then who goes round, who stops; then who appears
        let mut clauses = Vec::new();
        if self.closed {
            let moved: Vec<String> = starting
                .iter()
                .filter_map(|b| match self.permutation[b.branch] {
                    Some(j) if j != b.branch => Some(format!(
                        "posture #{} returns as posture #{}",
                        b.branch + 1,
                        j + 1
                    )),
                    _ => None,
                })
                .collect();
            if !moved.is_empty() {
                clauses.push(format!(
                    "repeating this loop changes posture: after one turn {}",
                    list(&moved)
                ));
            } else if done > 0 {
                clauses.push(
                    "repeating this loop keeps the posture: after one turn every posture that goes round returns as itself"
                        .to_string(),
                );
            }
        }
        clauses.push(if done == n {
            format!(
                "{} {} can follow the whole path without a singularity{}",
                if n == 1 { "the" } else { "all" },
                plural(n, "posture"),
                if self.limited { " or a joint stop" } else { "" }
            )
        } else {
            let named = |pick: &dyn Fn(&Branch) -> bool| -> Vec<String> {
                starting
                    .iter()
                    .filter(|b| !b.completes && pick(b))
                    .map(|b| format!("#{}", b.branch + 1))
                    .collect()
            };
            let at_stop = named(&|b| b.limit_at.is_some());
            let singular = named(&|b| b.limit_at.is_none());
            let mut why = Vec::new();
            for (who, what) in [(singular, "by a singularity"), (at_stop, "at a joint stop")] {
                if !who.is_empty() {
                    why.push(format!(
                        "{} {} {} stopped {what} on the way",
                        if who.len() == 1 {
                            "posture"
                        } else {
                            "postures"
                        },
                        list(&who),
                        if who.len() == 1 { "is" } else { "are" }
                    ));
                }
            }
            format!(
                "{done} of {} can follow the whole path; {}",
                plural(n, "posture"),
                why.join(", and ")
            )
        });
        let appeared = self.branches.iter().filter(|b| b.start_i > 0).count();
        if appeared > 0 {
            clauses.push(format!(
                "{} on the way (the path enters a region with more solutions{})",
                if appeared == 1 {
                    "1 new posture appears".to_string()
                } else {
                    format!("{appeared} new postures appear")
                },
                if self.limited {
                    ", or a posture enters the joint box"
                } else {
                    ""
                }
            ));
        }
        clauses.join("; ")
    }
}

fn plural(n: usize, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}

fn list(items: &[String]) -> String {
    match items.len() {
        0 => String::new(),
        1 => items[0].clone(),
        n => format!("{} and {}", items[..n - 1].join(", "), items[n - 1]),
    }
}
