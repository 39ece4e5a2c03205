//! Joint limits: a real robot's stops, `[θ1min, θ1max] × [θ2min, θ2max] ×
//! [θ3min, θ3max]` (degrees at the edges, radians inside), and what they do
//! to the inverse solutions and to posture changes.
//!
//! **Conventions.** A joint without a range, or with a range of 360° or
//! more, is unlimited (exactly: every answer equals the unlimited one). A
//! range `[a, b]` (a < b, both finite) holds the angle θ when some `θ + 2πk`
//! lies in it: the solutions' angles are reported in `(−π, π]`, the stops
//! may be anywhere (`[100°, 300°]` is the stop box of a joint that turns
//! from 100° through 180° to 300°, i.e. −60°).
//!
//! The modules: this one (the box, its validation, the inverse solutions
//! filtered), [`posture`] (whether two postures of a point can be joined
//! without singularity inside the box), [`mod@indices`] (K⁻¹ over the box,
//! the proportions of the workspace within the limits).

pub mod indices;
pub mod posture;

use crate::error::{Error, Result};
use crate::kinematics::ik::{Degenerate, IkSolutions};
use crate::kinematics::Joints;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One joint's stops, radians `min < max < min + 2π`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Range {
    /// Lower stop.
    pub min: f64,
    /// Upper stop.
    pub max: f64,
}

impl Range {
    /// Whether `theta` (any representative) is inside `[min, max]`.
    pub fn holds(&self, theta: f64) -> bool {
        // the representative of θ at or above min
        let t = self.min + (theta - self.min).rem_euclid(2.0 * PI);
        // the stop itself, to rounding
        t <= self.max + 1e-12 || (t - 2.0 * PI - self.min).abs() <= 1e-12
    }

    /// `theta` moved by whole turns into `[min, max]`, if it can be.
    pub fn unwrap(&self, theta: f64) -> Option<f64> {
        let t = self.min + (theta - self.min).rem_euclid(2.0 * PI);
        if t <= self.max + 1e-12 {
            Some(t.min(self.max))
        } else if (t - 2.0 * PI - self.min).abs() <= 1e-12 {
            Some(self.min)
        } else {
            None
        }
    }

    /// The width, radians.
    pub fn width(&self) -> f64 {
        self.max - self.min
    }
}

/// A robot's joint box: a [`Range`] per joint, `None` = unlimited.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Limits {
    /// θ1, θ2, θ3.
    pub joints: [Option<Range>; 3],
}

impl Limits {
    /// No limits.
    pub const NONE: Limits = Limits {
        joints: [None, None, None],
    };

    /// The box of three `(min, max)` pairs in **degrees**; a pair spanning
    /// 360° or more is unlimited. Errors: NaN or infinite stops, `min ≥ max`.
    pub fn from_degrees(pairs: [(f64, f64); 3]) -> Result<Limits> {
        let mut joints = [None; 3];
        for (k, (a, b)) in pairs.into_iter().enumerate() {
            let name = ["theta1", "theta2", "theta3"][k];
            if !a.is_finite() || !b.is_finite() {
                return Err(Error::InvalidLimits(format!(
                    "the stops of {name} must be finite numbers (got {}:{})",
                    crate::error::short(a),
                    crate::error::short(b)
                )));
            }
            if a >= b {
                return Err(Error::InvalidLimits(format!(
                    "the stops of {name} need MIN < MAX (got {}:{})",
                    crate::error::short(a),
                    crate::error::short(b)
                )));
            }
            if b - a < 360.0 {
                let (min, max) = (a.to_radians(), b.to_radians());
                if min >= max {
                    return Err(Error::InvalidLimits(format!(
                        "the stops of {name} are too close to tell apart (got {}:{})",
                        crate::error::short(a),
                        crate::error::short(b)
                    )));
                }
                joints[k] = Some(Range { min, max });
            }
        }
        Ok(Limits { joints })
    }

    /// `T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX` in degrees (the command line's
    /// and the URL's form); an empty pair (`,`, `:`) or `-` is unlimited.
    pub fn parse(text: &str) -> Result<Limits> {
        let parts: Vec<&str> = text.split(',').collect();
        if parts.len() != 3 {
            return Err(Error::InvalidLimits(format!(
                "limits are T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX in degrees (got \"{}\")",
                text.chars().take(80).collect::<String>()
            )));
        }
        let mut pairs = [(-180.0, 180.0); 3];
        for (k, p) in parts.iter().enumerate() {
            let p = p.trim();
            if p.is_empty() || p == "-" || p == ":" {
                continue;
            }
            // a leading minus belongs to the number: split at the ':' that
            // is not the first character
            let cut = p
                .char_indices()
                .skip(1)
                .find(|(_, c)| *c == ':')
                .map(|(i, _)| i);
            let Some(i) = cut else {
                return Err(Error::InvalidLimits(format!(
                    "\"{p}\": each joint's stops are MIN:MAX in degrees"
                )));
            };
            let num = |t: &str| {
                t.trim()
                    .replace('\u{2212}', "-")
                    .parse::<f64>()
                    .map_err(|_| {
                        Error::InvalidLimits(format!("\"{}\" in \"{p}\" is not a number", t.trim()))
                    })
            };
            pairs[k] = (num(&p[..i])?, num(&p[i + 1..])?);
        }
        Limits::from_degrees(pairs)
    }

    /// No joint is limited.
    pub fn is_none(&self) -> bool {
        self.joints.iter().all(Option::is_none)
    }

    /// Whether the posture `q` is inside the box.
    pub fn holds(&self, q: Joints) -> bool {
        self.joints
            .iter()
            .zip(q)
            .all(|(r, t)| r.is_none_or(|r| r.holds(t)))
    }

    /// Whether a short move from `from` (inside the box) to `to` stays
    /// inside it all the way: each limited joint turns the short way
    /// (`to − from` wrapped into `(−π, π]`, a continuation step) and must not
    /// pass a stop — `to` alone may be inside modulo a turn after jumping
    /// across the gap between `max` and `min + 2π`.
    pub fn moves_within(&self, from: Joints, to: Joints) -> bool {
        self.joints.iter().enumerate().all(|(k, r)| {
            r.is_none_or(|r| match r.unwrap(from[k]) {
                Some(a) => {
                    let b = a + crate::math::angle::wrap(to[k] - from[k]);
                    b >= r.min - 1e-12 && b <= r.max + 1e-12
                }
                None => false,
            })
        })
    }

    /// The box in degrees (to 1e-9°: the radians' round trip), unlimited
    /// joints as `[-180, 180]`.
    pub fn degrees(&self) -> [[f64; 2]; 3] {
        let deg = |v: f64| (v.to_degrees() * 1e9).round() / 1e9 + 0.0;
        self.joints.map(|r| match r {
            Some(r) => [deg(r.min), deg(r.max)],
            None => [-180.0, 180.0],
        })
    }

    /// The solutions of `s` inside the box and how many were removed. A
    /// continuum's representative whose free joint is outside its stops is
    /// moved along the continuum into them (to the middle of the free
    /// joint's range: the other joints do not move along a continuum), so a
    /// continuum that passes through the box stays listed.
    pub fn filter(&self, s: &IkSolutions) -> (IkSolutions, usize) {
        if self.is_none() {
            return (s.clone(), 0);
        }
        let mut candidates = s.solutions.clone();
        for d in &s.degenerate {
            let j = match d.free {
                crate::kinematics::ik::Joint::Theta1 => 0,
                crate::kinematics::ik::Joint::Theta2 => 1,
                crate::kinematics::ik::Joint::Theta3 => 2,
            };
            if let Some(r) = self.joints[j] {
                for &k in &d.representatives {
                    if !r.holds(candidates[k][j]) {
                        candidates[k][j] = crate::math::angle::wrap(0.5 * (r.min + r.max));
                    }
                }
            }
        }
        let keep: Vec<bool> = candidates.iter().map(|q| self.holds(*q)).collect();
        let mut index = vec![usize::MAX; candidates.len()];
        let mut solutions = Vec::new();
        for (k, q) in candidates.iter().enumerate() {
            if keep[k] {
                index[k] = solutions.len();
                solutions.push(*q);
            }
        }
        let degenerate: Vec<Degenerate> = s
            .degenerate
            .iter()
            .filter_map(|d| {
                let reps: Vec<usize> = d
                    .representatives
                    .iter()
                    .filter(|&&k| keep[k])
                    .map(|&k| index[k])
                    .collect();
                (!reps.is_empty()).then(|| Degenerate {
                    representatives: reps,
                    ..d.clone()
                })
            })
            .collect();
        let removed = s.solutions.len() - solutions.len();
        (
            IkSolutions {
                solutions,
                degenerate,
            },
            removed,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stops_are_read_validated_and_hold_angles_modulo_a_turn() {
        let l = Limits::parse("-170:170,-90:90,100:300").unwrap();
        let d = l.degrees();
        assert_eq!(d[1], [-90.0, 90.0]);
        assert!(l.holds([0.0, 0.5, 3.0]));
        assert!(!l.holds([0.0, 2.0, 3.0]), "θ2 = 115° is past the stop");
        // 100°..300° holds 180° and −60° (= 300°), not 0°
        let r = l.joints[2].unwrap();
        assert!(r.holds(PI) && r.holds((-60f64).to_radians()) && !r.holds(0.0));
        assert_eq!(
            r.unwrap((-60f64).to_radians())
                .map(|t| t.to_degrees().round()),
            Some(300.0)
        );
        // 360° or more is no limit; empty pairs too
        assert!(Limits::parse("-180:180,0:360,:").unwrap().is_none());
        for (bad, says) in [
            ("1:2,3:4", "T1MIN"),
            ("5:1,,", "MIN < MAX"),
            ("a:b,,", "not a number"),
            ("nan:1,,", "finite"),
            ("10,,", "MIN:MAX"),
        ] {
            let e = Limits::parse(bad).unwrap_err().to_string();
            assert!(e.contains(says), "{bad}: {e}");
        }
        assert!(Limits::from_degrees([(0.0, f64::NAN), (0.0, 1.0), (0.0, 1.0)]).is_err());
    }

    #[test]
    fn the_count_inside_the_stops_is_a_dense_scans() {
        // independent of the quartic: F(θ3) scanned densely over θ3's stops
        // (its sign changes), θ2 from the two linear equations, θ1 free
        use crate::general::ik::{f_value, solve};
        use crate::general::kinematics::frame2;
        let r = crate::Robot::from_degrees(-85.0, 80.0, 2.0, 1.5, 1.0, 0.1).unwrap();
        let l = Limits::parse(",-100:60,-150:120").unwrap();
        let (g2, g3) = (l.joints[1].unwrap(), l.joints[2].unwrap());
        let (sa, ca) = r.alpha2().sin_cos();
        let mut compared = 0;
        for k in 0..60 {
            let (rho, z) = (0.3 + 0.07 * k as f64, -2.0 + 0.067 * k as f64);
            let (kept, _) = l.filter(&solve(&r, [rho, 0.0, z]).unwrap());
            if !kept.degenerate.is_empty() {
                continue;
            }
            let n = 20_000;
            let mut count = 0;
            let at = |i: usize| g3.min + g3.width() * i as f64 / n as f64;
            for i in 0..n {
                let (a, b) = (f_value(&r, rho, z, at(i)), f_value(&r, rho, z, at(i + 1)));
                if (a < 0.0) == (b < 0.0) {
                    continue;
                }
                let t3 = at(i) - a * (at(i + 1) - at(i)) / (b - a);
                let ([u, v, w], _) = frame2(&r, t3);
                let g0 = 1.0
                    + 2.0 * r.d3() * r.d4() * t3.cos()
                    + 2.0 * r.r2() * w
                    + [r.d3(), r.d4(), r.r3(), r.r2()]
                        .iter()
                        .map(|x| x * x)
                        .sum::<f64>();
                let pa = 0.5 * (rho * rho + z * z - g0);
                let pb = (z - ca * (w + r.r2())) / sa;
                let t2 = (u * pb - v * pa).atan2(u * pa + v * pb);
                if g2.holds(t2) {
                    count += 1;
                }
            }
            assert_eq!(kept.count(), count, "({rho}, {z})");
            compared += 1;
        }
        assert!(compared > 40);
    }

    #[test]
    fn filtering_keeps_the_solutions_inside_and_counts_the_others() {
        let man = crate::Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let s = crate::kinematics::ik::solve(&man, [2.0, 0.5, 0.3]).unwrap();
        assert_eq!(s.count(), 4);
        let (all, removed) = Limits::NONE.filter(&s);
        assert_eq!((all, removed), (s.clone(), 0));
        let l = Limits::parse(",-90:90,").unwrap();
        let (kept, removed) = l.filter(&s);
        let inside = s
            .solutions
            .iter()
            .filter(|q| q[1].abs() <= PI / 2.0)
            .count();
        assert_eq!((kept.count(), removed), (inside, 4 - inside));
        assert!(kept.solutions.iter().all(|q| q[1].abs() <= PI / 2.0));
        // a continuum passing through the box stays, its representative moved
        // along it: on axis 1 θ1 is free
        let man = crate::Manipulator::new(2.0, 1.5, 0.0).unwrap();
        let target = [0.0, 0.0, 3.3541019662496847];
        let s = crate::kinematics::ik::solve(&man, target).unwrap();
        assert!(!s.degenerate.is_empty());
        let (kept, removed) = Limits::parse("10:20,,").unwrap().filter(&s);
        assert!(kept.count() >= 1 && removed < s.count(), "{kept:?}");
        for q in &kept.solutions {
            assert!((10.0..=20.0).contains(&q[0].to_degrees()));
            let p = crate::kinematics::forward(&man, *q);
            assert!((0..3).all(|k| (p[k] - target[k]).abs() < 1e-9), "{p:?}");
        }
    }
}
