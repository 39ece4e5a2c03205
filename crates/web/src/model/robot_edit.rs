//! The robot beyond the family: the twists α2, α3 (degrees, as typed) and
//! the offset r3 next to the lengths, in the URL as `a2`, `a3`, `r3`
//! (absent: the family's −90, 90, 0), and what the core's general analysis
//! finds for the selected lengths with them.
//!
//! With the family's twists everything is the family's closed forms, as
//! before; with others the section and the joint space draw the general
//! analysis ([`ortho3r_plot::robot`]), the read-outs give its counts and
//! say *cuspidal* or not (no WT label, no surfaces), the arm draws its
//! links in the postures shown, the path lab and the posture change follow
//! the robot's own kinematics, the design studio designs robots of these
//! twists (its picks keep them), and the path lab's comparison moves to the
//! nearest non-cuspidal robot of the same twists.

use crate::model::hash::parse_number;
use ortho3r_core::general::indices::{kinv_stats, GeneralKinv};
use ortho3r_core::{Manipulator, Robot};
use ortho3r_plot::robot::RobotScene;

/// The twists and the third offset (degrees for the angles).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Twist {
    /// α2, degrees.
    pub alpha2: f64,
    /// α3, degrees.
    pub alpha3: f64,
    /// r3, units of d2.
    pub r3: f64,
}

impl Default for Twist {
    fn default() -> Twist {
        Twist::FAMILY
    }
}

impl Twist {
    /// The family's −90°, 90°, 0.
    pub const FAMILY: Twist = Twist {
        alpha2: -90.0,
        alpha3: 90.0,
        r3: 0.0,
    };

    /// Exactly the family's.
    pub fn is_family(&self) -> bool {
        *self == Twist::FAMILY
    }

    /// The three fields as typed (a decimal comma too; an empty field is
    /// the family's value).
    pub fn parse(a2: &str, a3: &str, r3: &str) -> Result<Twist, String> {
        let num = |name: &str, t: &str, default: f64| {
            if t.trim().is_empty() {
                Ok(default)
            } else {
                parse_number(name, t)
            }
        };
        Ok(Twist {
            alpha2: turn(num("alpha2", a2, -90.0)?),
            alpha3: turn(num("alpha3", a3, 90.0)?),
            r3: num("r3", r3, 0.0)? + 0.0,
        })
    }

    /// The design studio's twists: `None` for the family's (a family
    /// study, WT labels and margins), else the core's radians.
    pub fn study(&self) -> Option<ortho3r_core::design::Twists> {
        let deg = ortho3r_core::robot::degrees;
        (!self.is_family()).then(|| ortho3r_core::design::Twists {
            alpha2: deg(self.alpha2),
            alpha3: deg(self.alpha3),
            r3: self.r3,
        })
    }

    /// The page's twists of a study's (`None`: the family's), in degrees
    /// rounded to 1e-9 (the radians of a typed 87° read back as 87).
    pub fn of_study(t: Option<ortho3r_core::design::Twists>) -> Twist {
        let round = |v: f64| (v * 1e9).round() / 1e9 + 0.0;
        t.map_or(Twist::FAMILY, |t| Twist {
            alpha2: round(t.alpha2.to_degrees()),
            alpha3: round(t.alpha3.to_degrees()),
            r3: t.r3,
        })
    }

    /// The robot of these twists and `man`'s lengths (validated).
    pub fn robot(&self, man: &Manipulator) -> Result<Robot, String> {
        Robot::from_degrees(
            self.alpha2,
            self.alpha3,
            man.d3(),
            man.d4(),
            man.r2(),
            self.r3,
        )
        .map_err(|e| e.to_string())
    }

    /// The hash keys `&a2=…&a3=…&r3=…` (nothing for the family).
    pub fn hash_part(&self) -> String {
        if self.is_family() {
            return String::new();
        }
        let f = |v: f64| ortho3r_core::error::short((v * 1e6).round() / 1e6);
        format!(
            "&a2={}&a3={}&r3={}",
            f(self.alpha2),
            f(self.alpha3),
            f(self.r3)
        )
    }

    /// The twists of a hash: `a2`, `a3`, `r3`, each absent = the family's.
    pub fn from_hash(h: &str) -> Result<Twist, String> {
        let mut t = Twist::FAMILY;
        for part in h.trim_start_matches('#').split('&') {
            let (k, v) = part.split_once('=').unwrap_or((part, ""));
            let slot = match k {
                "a2" => &mut t.alpha2,
                "a3" => &mut t.alpha3,
                "r3" => &mut t.r3,
                _ => continue,
            };
            *slot = v
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("{k} = \"{v}\" is not a number in the URL"))?;
        }
        t.alpha2 = turn(t.alpha2);
        t.alpha3 = turn(t.alpha3);
        Ok(t)
    }

    /// The field of the page an error names (`alpha2 …` → `a2`).
    pub fn field_of(error: &str) -> Option<&'static str> {
        [("alpha2 ", "a2"), ("alpha3 ", "a3"), ("r3 ", "r3")]
            .into_iter()
            .find(|(p, _)| error.starts_with(p))
            .map(|(_, f)| f)
    }
}

/// An angle in degrees reduced to `(−180°, 180°]` (as the core reads it:
/// 200° is −160°); a non-finite value is left for the core to refuse.
fn turn(v: f64) -> f64 {
    if !v.is_finite() || (-180.0 < v && v <= 180.0) {
        return v + 0.0;
    }
    let r = v.rem_euclid(360.0);
    if r > 180.0 {
        r - 360.0
    } else {
        r
    }
}

/// What the page shows of a robot outside the family.
#[derive(Debug, Clone)]
pub struct General {
    /// Its twists.
    pub twist: Twist,
    /// The robot.
    pub robot: Robot,
    /// Curves, analysis, aspects, for the panels.
    pub scene: RobotScene,
    /// K⁻¹ mean and max.
    pub kinv: GeneralKinv,
}

impl General {
    /// Analyses the robot of `twist` and `man` (tens of milliseconds).
    pub fn compute(twist: Twist, man: &Manipulator) -> Result<General, String> {
        let robot = twist.robot(man)?;
        Ok(General {
            twist,
            robot,
            scene: RobotScene::of(robot),
            kinv: kinv_stats(&robot),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twists_read_as_typed_and_round_trip_through_the_hash() {
        let t = Twist::parse("-90", "87,5", "").unwrap();
        assert_eq!((t.alpha2, t.alpha3, t.r3), (-90.0, 87.5, 0.0));
        assert!(!t.is_family());
        assert_eq!(t.hash_part(), "&a2=-90&a3=87.5&r3=0");
        assert_eq!(Twist::from_hash(&format!("#d3=2{}", t.hash_part())), Ok(t));
        assert!(Twist::parse("", "", "").unwrap().is_family());
        assert_eq!(Twist::parse("200", "-270", "0").unwrap().alpha2, -160.0);
        assert_eq!(Twist::parse("200", "-270", "0").unwrap().alpha3, 90.0);
        assert_eq!(Twist::FAMILY.hash_part(), "");
        assert_eq!(Twist::from_hash("#d3=2&d4=1&r2=1"), Ok(Twist::FAMILY));
        let e = Twist::parse("abc", "90", "0").unwrap_err();
        assert_eq!(Twist::field_of(&e), Some("a2"), "{e}");
        assert!(Twist::from_hash("#a3=x").is_err());
        // a twist outside the validated domain is a sentence naming it
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let e = Twist::parse("0", "90", "0")
            .unwrap()
            .robot(&man)
            .unwrap_err();
        assert_eq!(Twist::field_of(&e), Some("a2"), "{e}");
    }

    fn apply(s: &mut crate::model::state::PageState, a2: &str, a3: &str, r3: &str) {
        let m = s.sel.man;
        let f = |v: f64| v.to_string();
        crate::model::state::update(
            s,
            crate::model::state::Msg::Apply {
                d3: f(m.d3()),
                d4: f(m.d4()),
                r2: f(m.r2()),
                twist: [a2.into(), a3.into(), r3.into()],
                limits: Default::default(),
            },
            0.0,
        );
    }

    #[test]
    fn a_typed_twist_shows_the_general_robot_and_family_returns() {
        use crate::model::state::{update, Msg, PageState};
        let read = |s: &PageState| -> std::collections::HashMap<&str, String> {
            crate::model::readouts::texts(s).into_iter().collect()
        };
        let mut s = PageState::new(0);
        assert_eq!(read(&s)["val-cuspidal"], "yes");
        apply(&mut s, "-90", "87", "0");
        let g = s.general.as_ref().expect("a general robot");
        let want = ortho3r_core::general::analyse(
            &Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.0).unwrap(),
        );
        assert_eq!(g.scene.geometry, want);
        let t = read(&s);
        assert_eq!(t["val-wt"], "—");
        assert_eq!(t["val-cusps"], want.cusps.to_string());
        assert_eq!(t["val-nodes"], want.nodes.to_string());
        assert_eq!(t["val-cuspidal"], if want.cuspidal { "yes" } else { "no" });
        assert!(s.hash().contains("&a2=-90&a3=87&r3=0"), "{}", s.hash());
        // the path lab follows the robot: its cusp loop changes posture
        update(&mut s, Msg::PathPreset("cusp".into()), 1.0);
        let (path, t) = s.lab.tracked.clone().expect("a tracked cusp loop");
        assert!(t.changes_posture(), "{}", read(&s)["path-verdict"]);
        let again = ortho3r_core::path::track_robot(&s.general.as_ref().unwrap().robot, &path);
        assert_eq!(again.changes_posture(), t.changes_posture());
        assert!(!read(&s)["path-verdict"].contains("orthogonal family"));
        // Compare: the nearest non-cuspidal robot of the same twists (no
        // cusp by the triple roots either), the same loop followed by it
        // keeps every posture; again: back
        update(&mut s, Msg::PathCompare, 1.2);
        let msg = read(&s)["path-msg"].clone();
        assert!(msg.contains("same twists"), "{msg}");
        assert_eq!(s.twist.alpha3, 87.0);
        let q = s.general.as_ref().expect("still a general robot").robot;
        assert_ne!((q.d3(), q.d4()), (2.0, 1.5));
        let c = ortho3r_core::general::singular::curves(&q, 256);
        assert!(ortho3r_core::general::singular::cusps_by_triple_roots(&q, &c).is_empty());
        assert!(msg.contains("reaches every point"), "{msg}");
        let (_, t) = s
            .lab
            .tracked
            .as_ref()
            .expect("the loop, followed by the neighbour");
        assert!(!t.changes_posture(), "{q:?}");
        update(&mut s, Msg::PathCompare, 1.25);
        assert_eq!((s.man().d3(), s.man().d4()), (2.0, 1.5));
        assert_eq!(s.twist.alpha3, 87.0);
        update(&mut s, Msg::PathClear, 1.3);
        // the arm draws the general robot's postures: by default its max K⁻¹
        let (postures, caption) = crate::model::panels::arm_postures(&s);
        let k = s.general.as_ref().unwrap().kinv;
        assert_eq!(postures, vec![[0.0, k.max_at[0], k.max_at[1]]]);
        assert!(caption.contains("max K⁻¹"), "{caption}");
        // a click on the section: the arm shows every posture of the point,
        // each reaching it by the DH chain of the general robot
        update(&mut s, Msg::SectionClick(2.2, 0.3), 1.5);
        let (postures, caption) = crate::model::panels::arm_postures(&s);
        assert!(postures.len() >= 2, "{postures:?}");
        assert!(
            caption.contains(&format!("{} postures", postures.len())),
            "{caption}"
        );
        let robot = s.general.as_ref().unwrap().robot;
        for q in postures {
            let p = ortho3r_core::general::kinematics::arm_points(&robot, q)[5];
            let rho = p[0].hypot(p[1]);
            assert!(
                (rho - 2.2).abs() < 1e-6 && (p[2] - 0.3).abs() < 1e-6,
                "{q:?}: {p:?}"
            );
        }
        // the posture change too: an animation between two postures of one
        // point, det J keeping its sign
        update(&mut s, Msg::PostureChange, 1.4);
        assert!(s.posture_msg.starts_with("Cuspidal"), "{}", s.posture_msg);
        let a = s.anim.as_ref().expect("an animation");
        let robot = s.general.as_ref().unwrap().robot;
        let sign = ortho3r_core::general::det_j(&robot, a.path[0][1], a.path[0][2]).signum();
        assert!(a
            .path
            .iter()
            .all(|q| ortho3r_core::general::det_j(&robot, q[1], q[2]).signum() == sign));
        let ends = [a.trajectory[0], *a.trajectory.last().unwrap()];
        assert!(
            (ends[0][0] - ends[1][0]).hypot(ends[0][1] - ends[1][1]) < 1e-9,
            "{ends:?}"
        );
        // a refused twist keeps the robot and marks its field
        apply(&mut s, "0", "87", "0");
        assert_eq!(s.invalid, Some("a2"));
        assert!(s.error.contains("alpha2"), "{}", s.error);
        assert_eq!(s.twist.alpha3, 87.0);
        // one click back to the family, the lengths kept
        update(&mut s, Msg::Family, 2.0);
        assert!(s.general.is_none() && s.twist.is_family());
        assert_eq!(read(&s)["val-wt"], "WT3");
        assert!(!s.hash().contains("a3="));
        // the URL sets the twists (absent: the family's)
        update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1&a3=80".into()), 3.0);
        assert_eq!(s.general.as_ref().map(|g| g.twist.alpha3), Some(80.0));
        update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1".into()), 4.0);
        assert!(s.general.is_none());
        update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1&a2=0".into()), 5.0);
        assert!(
            s.general.is_none() && s.error.contains("alpha2"),
            "{}",
            s.error
        );
    }
}
