//! The path lab's part of the page state: the polyline a person draws (or a
//! preset), its tracking by the core, the chosen posture, and its URL hash
//! keys `path=ρ,z;ρ,z;…`, `pclosed=1`, `pposture=K` (K from 1, as the page
//! numbers postures).

use crate::model::robot_edit::General;
use ortho3r_core::limits::Limits;
use ortho3r_core::path::{track_within, Path, Polyline, Preset, Tracking};
use ortho3r_core::topology::Analysis;

/// The robot whose branches the lab follows: the family's analysed
/// manipulator, or a robot outside the family with its aspects.
#[derive(Debug, Clone, Copy)]
pub enum LabRobot<'a> {
    /// The family's closed forms.
    Family(&'a Analysis),
    /// The general chain.
    General(&'a General),
}

impl<'a> LabRobot<'a> {
    /// The robot shown: the general one when there is one.
    pub fn of(a: &'a Analysis, g: Option<&'a General>) -> LabRobot<'a> {
        g.map_or(LabRobot::Family(a), LabRobot::General)
    }

    /// Every branch along `path` inside the stops `limits`.
    fn track(&self, path: &Path, limits: &Limits) -> Tracking {
        match self {
            LabRobot::Family(a) => {
                let label = |t2, t3| a.aspect_map.label(t2, t3);
                track_within(&a.manipulator, label, path, limits)
            }
            LabRobot::General(g) => {
                let label = |t2, t3| g.scene.aspects.label(&g.robot, t2, t3);
                track_within(&g.robot, label, path, limits)
            }
        }
    }

    /// The preset `p` of this robot.
    fn preset(&self, p: Preset) -> ortho3r_core::Result<Polyline> {
        match self {
            LabRobot::Family(a) => ortho3r_core::path::preset(a, p),
            LabRobot::General(g) => {
                let label = |t2, t3| g.scene.aspects.label(&g.robot, t2, t3);
                ortho3r_core::path::preset_robot(&g.robot, &g.scene.geometry, &label, p)
            }
        }
    }

    /// The section point `(ρ, z)` of each posture of `path`.
    pub fn trajectory(&self, path: &[ortho3r_core::kinematics::Joints]) -> Vec<[f64; 2]> {
        match self {
            LabRobot::Family(a) => ortho3r_core::posture::section_trajectory(&a.manipulator, path),
            LabRobot::General(g) => path
                .iter()
                .map(|q| ortho3r_core::general::section_point(&g.robot, q[1], q[2]))
                .collect(),
        }
    }
}

/// Waypoints of the resampled path (the CLI presets' default).
pub const SAMPLES: usize = ortho3r_core::path::DEFAULT_SAMPLES;
/// Most vertices a person may place.
pub const MAX_VERTICES: usize = 64;

/// A manipulator as `(d3, d4, r2)`.
pub type Lengths = (f64, f64, f64);

/// A path from the URL: its points, closed, the chosen posture's index
/// (`None`: not named, the lab's default choice).
pub type HashPath = (Vec<[f64; 2]>, bool, Option<usize>);

/// The lab.
#[derive(Debug, Clone, Default)]
pub struct PathLab {
    /// Drawing mode: presses on the section edit the path.
    pub drawing: bool,
    /// The vertices `[ρ, z]` and whether the path is closed.
    pub poly: Polyline,
    /// The path is finished (a double-click ended it): presses no longer
    /// add vertices, they only move them.
    pub finished: bool,
    /// The vertex being dragged.
    pub drag: Option<usize>,
    /// The last press added a vertex (so a double-click whose second press
    /// added one was two clicks at two places, not a double-click).
    pub last_press_added: bool,
    /// The resampled path and every branch along it.
    pub tracked: Option<(Path, Tracking)>,
    /// The branch chosen for the animation.
    pub chosen: usize,
    /// The person (or the URL) chose it; else it is the default choice,
    /// [`default_posture`], and follows the path's edits.
    pub pinned: bool,
    /// The branch being animated (its colour in the arm view).
    pub animated: Option<usize>,
    /// A comparison: the manipulator it came from and the non-cuspidal
    /// one it went to, `(d3, d4, r2)` each.
    pub compared_from: Option<(Lengths, Lengths)>,
    /// The lab's message ("" = none).
    pub message: String,
    /// The robot's joint stops: a branch that reaches one ends there.
    pub limits: ortho3r_core::limits::Limits,
}

impl PathLab {
    /// Follows the path's branches for the analysed manipulator (clears the
    /// tracking below two vertices). Returns the error of a bad path.
    pub fn retrack(&mut self, robot: LabRobot) -> Result<(), String> {
        if self.poly.vertices.len() < 2 {
            self.tracked = None;
            return Ok(());
        }
        let path = self.poly.path(SAMPLES).map_err(|e| e.to_string())?;
        let t = robot.track(&path, &self.limits);
        if !self.pinned || self.chosen >= t.branches.len() {
            self.chosen = default_posture(&t);
            self.pinned = false;
        }
        self.tracked = Some((path, t));
        Ok(())
    }

    /// The vertex within `tol` of `(ρ, z)`, the nearest.
    pub fn vertex_near(&self, rho: f64, z: f64, tol: f64) -> Option<usize> {
        self.poly
            .vertices
            .iter()
            .enumerate()
            .map(|(k, v)| (k, (v[0] - rho).hypot(v[1] - z)))
            .filter(|&(_, d)| d <= tol)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(k, _)| k)
    }

    /// Sets a preset of the analysed manipulator.
    pub fn set_preset(&mut self, robot: LabRobot, p: Preset) -> Result<(), String> {
        let poly = robot.preset(p).map_err(|e| e.to_string())?;
        self.poly = poly;
        self.finished = true;
        self.drag = None;
        self.pinned = false;
        self.retrack(robot)
    }

    /// The hash keys of the path (empty without one).
    pub fn hash(&self) -> String {
        if self.poly.vertices.len() < 2 {
            return String::new();
        }
        let pts: Vec<String> = self
            .poly
            .vertices
            .iter()
            .map(|v| format!("{},{}", short(v[0]), short(v[1])))
            .collect();
        let mut h = format!("path={}", pts.join(";"));
        if self.poly.closed {
            h.push_str("&pclosed=1");
        }
        if self.pinned {
            h.push_str(&format!("&pposture={}", self.chosen + 1));
        }
        h
    }

    /// The vertices as the text field shows them (`ρ,z; ρ,z; …`).
    pub fn text(&self) -> String {
        self.poly
            .vertices
            .iter()
            .map(|v| format!("{},{}", short(v[0]), short(v[1])))
            .collect::<Vec<_>>()
            .join("; ")
    }
}

/// The arm view's caption for branch `branch` animated along the path:
/// while it moves (`finished` false) and once it has arrived — for a loop
/// that changes posture, which posture it came back as.
pub fn animation_caption(t: &Tracking, branch: usize, finished: bool) -> String {
    let Some(b) = t.branches.iter().find(|b| b.branch == branch) else {
        return String::new();
    };
    let a = branch + 1;
    let returns = t.permutation.get(branch).copied().flatten();
    match (b.completes, returns, finished) {
        (false, _, false) => format!("posture #{a} until it meets a singularity"),
        (false, _, true) => format!("posture #{a} stopped by a singularity"),
        (true, Some(j), false) if j != branch => {
            format!(
                "posture #{a} going round the loop (it comes back as posture #{})",
                j + 1
            )
        }
        (true, Some(j), true) if j != branch => format!(
            "posture #{a} → #{}: one turn changed the posture, without a singularity",
            j + 1
        ),
        (true, Some(_), false) => format!("posture #{a} going round the loop"),
        (true, Some(_), true) => format!("posture #{a} back as itself after one turn"),
        (true, None, false) => format!("posture #{a} along the whole path"),
        (true, None, true) => format!("posture #{a} at the end of the path"),
    }
}

/// The posture the lab chooses when nobody has: the first that goes all
/// the way round a loop and returns as another posture (what the lab is
/// for), else the first posture.
pub fn default_posture(t: &Tracking) -> usize {
    t.branches
        .iter()
        .filter(|b| b.start_i == 0)
        .find(|b| matches!(t.permutation.get(b.branch), Some(Some(j)) if *j != b.branch))
        .map_or(0, |b| b.branch)
}

fn short(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-" || s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// Parses typed or hashed points `ρ,z; ρ,z; …` (a decimal comma is not
/// possible here: the comma separates ρ from z; spaces are free).
pub fn parse_points(text: &str) -> Result<Vec<[f64; 2]>, String> {
    let mut out = Vec::new();
    for (k, part) in text
        .split(';')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .enumerate()
    {
        let Some((a, b)) = part.split_once(',') else {
            return Err(format!("point {} \"{part}\" must be ρ,z", k + 1));
        };
        let num = |name: &str, t: &str| {
            t.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    format!("point {}: {name} = \"{}\" is not a number", k + 1, t.trim())
                })
        };
        let (rho, z) = (num("ρ", a)?, num("z", b)?);
        if rho < 0.0 {
            return Err(format!("point {}: ρ must be >= 0 (got {rho})", k + 1));
        }
        if rho.abs() > 1e4 || z.abs() > 1e4 {
            return Err(format!("point {} is too far (|ρ|, |z| <= 10000)", k + 1));
        }
        out.push([rho, z]);
    }
    if out.len() > MAX_VERTICES {
        return Err(format!("at most {MAX_VERTICES} points (got {})", out.len()));
    }
    Ok(out)
}

/// The lab's keys of a URL hash: `Some((points, closed, posture index))`
/// when it has a `path`.
pub fn from_hash(h: &str) -> Option<Result<HashPath, String>> {
    let body = h.trim_start_matches('#');
    let mut path = None;
    let mut closed = false;
    let mut posture = None;
    for part in body.split('&') {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        match k {
            "path" => path = Some(v.to_string()),
            "pclosed" => closed = v == "1",
            "pposture" => posture = Some(v.parse::<usize>().unwrap_or(1).max(1) - 1),
            _ => {}
        }
    }
    let path = path?;
    let decoded = path
        .replace("%20", " ")
        .replace("%3B", ";")
        .replace("%2C", ",");
    Some(
        parse_points(&decoded)
            .map_err(|e| format!("path in the URL: {e}"))
            .map(|p| (p, closed, posture)),
    )
}

/// What the section draws of the lab, for either robot: the path's line
/// and where its branches end and are born.
#[derive(Debug, Clone, Default)]
pub struct LabDrawing {
    /// The waypoints `[ρ, z]`.
    pub line: Vec<[f64; 2]>,
    /// Where branches end.
    pub ends: Vec<[f64; 2]>,
    /// Where branches are born.
    pub births: Vec<[f64; 2]>,
}

impl PathLab {
    /// The section's marks of the tracked path (empty without one).
    pub fn drawing(&self) -> LabDrawing {
        let Some((p, t)) = &self.tracked else {
            return LabDrawing::default();
        };
        let (ends, births) = ortho3r_plot::path_lab::event_points(t);
        LabDrawing {
            line: ortho3r_plot::path_lab::section_line(p),
            ends,
            births,
        }
    }

    /// The section's path marks of `d` (the vertices are the lab's).
    pub fn marks<'a>(&'a self, d: &'a LabDrawing) -> ortho3r_plot::section::PathMarks<'a> {
        ortho3r_plot::section::PathMarks {
            line: &d.line,
            vertices: &self.poly.vertices,
            ends: &d.ends,
            births: &d.births,
        }
    }

    /// The branches in joint space, the chosen one marked (none without a
    /// tracked path).
    pub fn branch_curves(&self) -> Vec<ortho3r_plot::joint_space::BranchCurve> {
        self.tracked.as_ref().map_or_else(Vec::new, |(_, t)| {
            ortho3r_plot::path_lab::branch_curves(t, Some(self.chosen))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_parse_and_round_trip_through_the_hash() {
        let p = parse_points(" 1.5,-0.5; 2, 0.25 ;3,1").unwrap();
        assert_eq!(p, vec![[1.5, -0.5], [2.0, 0.25], [3.0, 1.0]]);
        let mut lab = PathLab::default();
        lab.poly.vertices = p.clone();
        lab.poly.closed = true;
        lab.chosen = 2;
        lab.pinned = true;
        let h = lab.hash();
        assert_eq!(h, "path=1.5,-0.5;2,0.25;3,1&pclosed=1&pposture=3");
        let (q, closed, k) = from_hash(&format!("#d3=2&d4=1.5&r2=1&{h}"))
            .unwrap()
            .unwrap();
        assert_eq!((q, closed, k), (p, true, Some(2)));
        assert!(from_hash("#d3=2&d4=1.5&r2=1").is_none());
    }

    #[test]
    fn bad_points_are_sentences() {
        assert!(parse_points("1").unwrap_err().contains("must be ρ,z"));
        assert!(parse_points("1,x").unwrap_err().contains("z = \"x\""));
        assert!(parse_points("-1,0").unwrap_err().contains("ρ must be >= 0"));
        assert!(parse_points("1,1e9").unwrap_err().contains("too far"));
        assert!(parse_points("1,NaN").is_err());
        let many = vec!["1,1"; 65].join(";");
        assert!(parse_points(&many).unwrap_err().contains("at most"));
    }
}
