//! The robot's joint stops on the page: three fields `MIN:MAX` (degrees,
//! empty = a free joint), the URL key `lim=a:b,c:d,e:f` (an empty pair is a
//! free joint; absent = no stops), and what the core finds within them for
//! the selected robot ([`ortho3r_core::limits`]): whether it is still
//! cuspidal within the stops (a posture change inside the box), the
//! section's points that lose solutions to the stops (at the section's
//! azimuth, the half-plane y = 0), the images of the stops' faces, and the
//! `(θ2, θ3)` box for joint space.

use crate::model::hash::parse_number;
use ortho3r_core::general::ik::solve_robot;
use ortho3r_core::general::kinematics::section_point;
use ortho3r_core::kinematics::ik::IkSolutions;
use ortho3r_core::limits::posture::{within_limits_scan, PostureChange};
use ortho3r_core::limits::Limits;
use ortho3r_core::Robot;
use ortho3r_plot::limits::Veil;
use std::f64::consts::PI;

/// Cells of the section's veil along ρ (twice as many along z).
pub const VEIL_CELLS: usize = 90;
/// Points per image of a face.
const FACE_POINTS: usize = 240;

/// The field ids of the three joints' stops.
pub const FIELDS: [&str; 3] = ["lim1-input", "lim2-input", "lim3-input"];

/// The stops of the three fields as typed: each `MIN:MAX` in degrees (a
/// decimal comma and a pasted minus sign read), empty or `free` for a free
/// joint; a range of 360° or more is free.
pub fn parse_fields(f: &[String; 3]) -> Result<Limits, String> {
    let mut pairs = [(-180.0, 180.0); 3];
    for (k, text) in f.iter().enumerate() {
        let t = text.trim();
        if t.is_empty() || t.eq_ignore_ascii_case("free") {
            continue;
        }
        let name = format!("theta{} stops", k + 1);
        let Some((a, b)) = t.split_once(':') else {
            return Err(format!(
                "{name} = \"{t}\" must be MIN:MAX in degrees (e.g. -90:90), or empty for a free joint"
            ));
        };
        pairs[k] = (
            parse_number(&format!("{name} min"), a)?,
            parse_number(&format!("{name} max"), b)?,
        );
    }
    Limits::from_degrees(pairs).map_err(|e| e.to_string())
}

/// The field of the page an error names (`theta2 …` → `lim2-input`'s
/// short name `lim2`).
pub fn field_of(error: &str) -> Option<&'static str> {
    let e = error.trim_start_matches("invalid joint limits: ");
    [("theta1", "lim1"), ("theta2", "lim2"), ("theta3", "lim3")]
        .into_iter()
        .find(|(n, _)| e.starts_with(n) || e.contains(&format!("of {n} ")))
        .map(|(_, f)| f)
}

/// The fields' texts of `l` (empty for a free joint).
pub fn fields(l: &Limits) -> [String; 3] {
    // to the 1e-9° of `degrees` (narrow stops survive the URL)
    let d = l.degrees();
    let f = ortho3r_core::error::short;
    [0, 1, 2].map(|k| match l.joints[k] {
        None => String::new(),
        Some(_) => format!("{}:{}", f(d[k][0]), f(d[k][1])),
    })
}

/// The hash key `&lim=…` (nothing without stops).
pub fn hash_part(l: &Limits) -> String {
    if l.is_none() {
        return String::new();
    }
    format!("&lim={}", fields(l).join(","))
}

/// The stops of a hash: `lim` (absent = none).
pub fn from_hash(h: &str) -> Result<Limits, String> {
    for part in h.trim_start_matches('#').split('&') {
        if let Some(v) = part.strip_prefix("lim=") {
            return Limits::parse(v).map_err(|e| format!("lim in the URL: {e}"));
        }
    }
    Ok(Limits::NONE)
}

/// What the stops do to the selected robot.
#[derive(Debug, Clone)]
pub struct Stops {
    /// The box.
    pub limits: Limits,
    /// A posture change inside the box, if the sampling finds one (the
    /// robot is then cuspidal within the stops).
    pub change: Option<PostureChange>,
    /// The aspects within the stops: the pieces of the (θ2, θ3) box cut by
    /// det J = 0.
    pub aspects: usize,
    /// The section's cells by what the stops take (azimuth 0).
    pub veil: Veil,
    /// Images in the section of the faces θ2 = a stop and θ3 = a stop.
    pub faces: Vec<Vec<[f64; 2]>>,
}

impl Stops {
    /// The stops `limits` of the robot `r` (`cuspidal`: the robot's own
    /// answer; only a cuspidal robot can be one within stops). About 0.1 s.
    pub fn compute(r: &Robot, limits: Limits, cuspidal: bool) -> Stops {
        use ortho3r_core::limits::posture::{BoxAspects, BOX_GRID};
        // one pass gives the change and the aspects; without a cusp there
        // is no change to look for
        let (change, aspects) = if cuspidal {
            let s = within_limits_scan(r, &limits);
            (s.change, s.aspects)
        } else {
            (None, BoxAspects::new(r, &limits, BOX_GRID).count)
        };
        Stops {
            limits,
            change,
            aspects,
            veil: veil(r, &limits),
            faces: faces(r, &limits),
        }
    }

    /// The solutions of `s` inside the stops.
    pub fn count_within(&self, s: &IkSolutions) -> usize {
        self.limits.filter(s).0.solutions.len()
    }

    /// θ2's and θ3's stops in degrees for joint space (`None`: free).
    pub fn box23(&self) -> [Option<(f64, f64)>; 2] {
        let d = self.limits.degrees();
        [1, 2].map(|k| self.limits.joints[k].map(|_| (d[k][0], d[k][1])))
    }
}

/// The veil: per cell of `[0, ρmax] × [−ρmax, ρmax]`, 1 where the stops
/// take some of the point's solutions, 2 where they take all.
fn veil(r: &Robot, limits: &Limits) -> Veil {
    let rm = ortho3r_core::general::indices::rho_max(r);
    let (nr, nz) = (VEIL_CELLS, 2 * VEIL_CELLS);
    let mut shade = Vec::with_capacity(nr * nz);
    for j in 0..nz {
        let z = -rm + 2.0 * rm * (j as f64 + 0.5) / nz as f64;
        for i in 0..nr {
            let rho = rm * (i as f64 + 0.5) / nr as f64;
            shade.push(match solve_robot(r, [rho, 0.0, z]) {
                Ok(s) if !s.solutions.is_empty() => {
                    let kept = limits.filter(&s).0.solutions.len();
                    if kept == 0 {
                        2
                    } else {
                        u8::from(kept < s.solutions.len())
                    }
                }
                _ => 0,
            });
        }
    }
    Veil {
        rho: (0.0, rm),
        z: (-rm, rm),
        nr,
        nz,
        shade,
    }
}

/// The images of the faces of the `(θ2, θ3)` box: each stop of θ2 with θ3
/// over its range, each stop of θ3 with θ2 over its range.
fn faces(r: &Robot, limits: &Limits) -> Vec<Vec<[f64; 2]>> {
    let range = |k: usize| limits.joints[k].map_or((-PI, PI), |g| (g.min, g.max));
    let mut out = Vec::new();
    for (k, other) in [(1, 2), (2, 1)] {
        let Some(g) = limits.joints[k] else {
            continue;
        };
        let (a, b) = range(other);
        for stop in [g.min, g.max] {
            let line = (0..=FACE_POINTS)
                .map(|i| {
                    let t = a + (b - a) * i as f64 / FACE_POINTS as f64;
                    if k == 1 {
                        section_point(r, stop, t)
                    } else {
                        section_point(r, t, stop)
                    }
                })
                .collect();
            out.push(line);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(a: &str, b: &str, c: &str) -> [String; 3] {
        [a.into(), b.into(), c.into()]
    }

    #[test]
    fn the_fields_read_as_typed_and_round_trip_through_the_hash() {
        let l = parse_fields(&f("", "−90:90", "-150,5:150")).unwrap();
        assert!(l.joints[0].is_none());
        assert_eq!(fields(&l), f("", "-90:90", "-150.5:150"));
        assert_eq!(hash_part(&l), "&lim=,-90:90,-150.5:150");
        assert_eq!(
            from_hash("#d3=2&d4=1.5&r2=1&lim=,-90:90,-150.5:150").unwrap(),
            l
        );
        assert_eq!(from_hash("#d3=2&d4=1.5&r2=1").unwrap(), Limits::NONE);
        // free words and full turns are no stops
        let none = parse_fields(&f("free", "-180:180", "0:400")).unwrap();
        assert!(none.is_none() && hash_part(&none).is_empty());
    }

    #[test]
    fn bad_stops_name_their_field() {
        for (fields_, says, field) in [
            (f("", "90:-90", ""), "MIN < MAX", "lim2"),
            (f("a:1", "", ""), "not a number", "lim1"),
            (f("", "", "45"), "MIN:MAX", "lim3"),
        ] {
            let e = parse_fields(&fields_).unwrap_err();
            assert!(e.contains(says), "{e}");
            assert_eq!(field_of(&e), Some(field), "{e}");
        }
        assert!(from_hash("#lim=5:1,,").unwrap_err().contains("MIN < MAX"));
    }

    #[test]
    fn the_veil_and_the_faces_follow_the_stops() {
        let r = Robot::family(&ortho3r_core::Manipulator::new(2.0, 1.5, 1.0).unwrap());
        let l = Limits::parse(",-90:90,").unwrap();
        let s = Stops::compute(&r, l, true);
        // the worked example: within θ2 ∈ [−90°, 90°] a posture change is
        // left next to a cusp; within [−60°, 60°] none
        assert!(s.change.is_some());
        let narrow = Stops::compute(&r, Limits::parse(",-60:60,").unwrap(), true);
        assert!(narrow.change.is_none());
        assert_eq!(s.faces.len(), 2);
        // every face point is a point of the section at θ2 = ±90°
        for (line, t2) in s.faces.iter().zip([-PI / 2.0, PI / 2.0]) {
            for p in line.iter().step_by(40) {
                let hits = solve_robot(&r, [p[0], 0.0, p[1]]).unwrap();
                assert!(
                    hits.solutions.iter().any(|q| (q[1] - t2).abs() < 1e-6),
                    "{p:?}"
                );
            }
        }
        // some of the section loses solutions, some keeps them all
        let n = |v: u8| s.veil.shade.iter().filter(|&&x| x == v).count();
        assert!(n(1) > 100 && n(0) > 100, "{} {}", n(0), n(1));
        let free = Stops::compute(&r, Limits::NONE, true);
        assert!(free.change.is_some() && free.faces.is_empty());
        assert!(free.veil.shade.iter().all(|&x| x == 0));
    }

    #[test]
    fn apply_with_stops_shows_them_everywhere_and_back_removes_them() {
        use crate::model::state::{update, Msg, PageState};
        let read = |s: &PageState| -> std::collections::HashMap<&str, String> {
            crate::model::readouts::texts(s).into_iter().collect()
        };
        let apply = |lim: [&str; 3]| Msg::Apply {
            d3: "2".into(),
            d4: "1.5".into(),
            r2: "1".into(),
            twist: Default::default(),
            limits: lim.map(String::from),
        };
        let mut s = PageState::new(0);
        assert!(read(&s)["val-cuspidal-limits"].starts_with("—"));
        update(&mut s, apply(["", "-60:60", ""]), 0.0);
        assert!(s.error.is_empty(), "{}", s.error);
        assert!(s.hash().contains("&lim=,-60:60,"), "{}", s.hash());
        let t = read(&s);
        assert_eq!(t["val-cuspidal"], "yes");
        assert!(
            t["val-cuspidal-limits"].starts_with("no"),
            "{}",
            t["val-cuspidal-limits"]
        );
        // the pieces of the box (the core's count, checked against a
        // flood fill in its tests)
        let pieces = ortho3r_core::limits::posture::BoxAspects::new(
            &Robot::family(&s.sel.man),
            &s.limits,
            ortho3r_core::limits::posture::BOX_GRID,
        )
        .count;
        assert!(
            t["val-cuspidal-limits"].ends_with(&format!("· {pieces} aspects within them")),
            "{}",
            t["val-cuspidal-limits"]
        );
        let inputs: std::collections::HashMap<_, _> =
            crate::model::readouts::inputs(&s).into_iter().collect();
        assert_eq!(inputs["lim2-input"], "-60:60");
        // a click lists both counts
        update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
        let sols = &s.picked.as_ref().unwrap().solutions.solutions;
        let inside = sols
            .iter()
            .filter(|q| q[1].to_degrees().abs() <= 60.0)
            .count();
        assert!(sols.len() == 4 && (1..4).contains(&inside), "{sols:?}");
        let ik = read(&s)["ik-out"].clone();
        assert!(
            ik.contains(&format!("4 solutions ({inside} within the stops)")),
            "{ik}"
        );
        assert_eq!(
            ik.matches("(outside the stops)").count(),
            4 - inside,
            "{ik}"
        );
        update(&mut s, Msg::SectionHover(Some((2.2, 0.3))), 0.0);
        let want = format!("4 inverse solutions, {inside} within the stops");
        assert!(s.hover[1].ends_with(&want), "{}", s.hover[1]);
        // wider stops: cuspidal within them again
        update(&mut s, apply(["-120:60", "-120:120", ""]), 0.0);
        assert!(read(&s)["val-cuspidal-limits"].starts_with("yes"));
        // a bad field: refused whole, the field marked, the stops kept
        update(&mut s, apply(["", "90:-90", ""]), 0.0);
        assert!(s.error.contains("MIN < MAX"), "{}", s.error);
        assert_eq!(s.invalid, Some("lim2"));
        assert!(s.hash().contains("&lim=-120:60,-120:120,"));
        // Back to a link without stops: none
        update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1".into()), 0.0);
        assert!(s.stops.is_none() && s.limits.is_none());
        assert!(!s.hash().contains("lim="));
    }

    #[test]
    fn a_design_study_takes_the_robots_stops_and_goes_stale_when_they_change() {
        use crate::model::state::{update, Effect, Msg, PageState};
        use ortho3r_core::design::syntax::QueryText;
        let mut s = PageState::new(2);
        let stops = |l: &str| Msg::Apply {
            d3: "2".into(),
            d4: "1.5".into(),
            r2: "1".into(),
            twist: Default::default(),
            limits: ["".into(), l.into(), "".into()],
        };
        update(&mut s, stops("0:180"), 0.0);
        let text = QueryText {
            maximize: "kinv_mean".into(),
            cuspidal: "yes".into(),
            d3: "1.5:2.5".into(),
            d4: "1:2".into(),
            r2: "1:1".into(),
            ..QueryText::default()
        };
        let u = update(&mut s, Msg::DesignRun(text), 0.0);
        let jobs: Vec<_> = u
            .effects
            .iter()
            .filter_map(|e| match e {
                Effect::PostDesign { job, .. } => Some(job),
                _ => None,
            })
            .collect();
        assert!(!jobs.is_empty());
        assert!(jobs.iter().all(|j| j.query.limits == s.limits));
        assert!(!s.design_stale);
        // a hash of the same study and stops (Back from a click's entry)
        // does not run it again
        let gen = s.design_gen;
        let h = s.hash();
        assert!(h.contains("&lim=,0:180,") && h.contains("dmax="), "{h}");
        update(&mut s, Msg::Hash(h), 0.0);
        assert_eq!(s.design_gen, gen, "the study is not restarted");
        // other stops: the study no longer answers for the robot
        update(&mut s, stops("-90:90"), 0.0);
        assert!(s.design_stale);
    }

    #[test]
    fn a_path_lab_branch_ends_at_a_stop_and_says_so() {
        use crate::model::state::{update, Msg, PageState};
        // a closed 16-gon round (1.3555, -0.5047), radius 0.4
        let pts: Vec<String> = (0..16)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 16.0;
                format!(
                    "{:.4},{:.4}",
                    1.3555 + 0.4 * a.cos(),
                    -0.5047 + 0.4 * a.sin()
                )
            })
            .collect();
        let path = format!("path={}&pclosed=1", pts.join(";"));
        let mut s = PageState::new(0);
        update(&mut s, Msg::Hash(format!("#d3=2&d4=1.5&r2=1&{path}")), 0.0);
        let (_, free) = s.lab.tracked.clone().expect("tracked");
        assert!(free.branches.iter().all(|b| b.limit_at.is_none()));
        let lim = "&lim=,-120:120,-150:150";
        update(
            &mut s,
            Msg::Hash(format!("#d3=2&d4=1.5&r2=1{lim}&{path}")),
            0.0,
        );
        let (_, t) = s.lab.tracked.clone().expect("tracked within the stops");
        let stopped: Vec<_> = t.branches.iter().filter_map(|b| b.limit_at).collect();
        assert!(!stopped.is_empty(), "{:?}", t.branches);
        let texts: std::collections::HashMap<_, _> =
            crate::model::readouts::texts(&s).into_iter().collect();
        let all = texts.values().cloned().collect::<Vec<_>>().join("\n");
        assert!(all.contains("stops at a joint stop"), "{all}");
        assert!(all.contains("joint stop"), "{all}");
    }
}
