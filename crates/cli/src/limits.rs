//! `--limits T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX` (degrees) on `classify`
//! and `ik`: the robot's stops (`ortho3r_core::limits`). `ik` lists the
//! solutions inside them and counts the others (`"outside_limits"`);
//! `classify` adds the box (`"limits"`) and whether a posture change
//! without singularity stays inside it (`"cuspidal_within_limits"`).

use crate::commands::{ik_json, ik_text, numbers};
use crate::general::Twists;
use crate::kind::Kind;
use ortho3r_core::limits::{posture::within_limits, Limits};
use serde_json::{json, Value};

/// Runs `kind` for one robot with the stops of `text`.
pub fn run(
    kind: Kind,
    params: &[String],
    as_json: bool,
    tw: &Twists,
    text: &str,
) -> Result<String, String> {
    let limits = Limits::parse(text).map_err(|e| e.to_string())?;
    match kind {
        Kind::Indices => {
            Err("--limits applies to classify and ik (indices over the joint box: not yet)".into())
        }
        Kind::Ik => {
            let v = numbers(params, &["d3", "d4", "r2", "x", "y", "z"])?;
            let r = tw.robot(v[0], v[1], v[2])?;
            let p = [v[3], v[4], v[5]];
            let all = ortho3r_core::general::ik::solve_robot(&r, p).map_err(|e| e.to_string())?;
            let (inside, outside) = limits.filter(&all);
            Ok(if as_json {
                let mut j = ik_json(&inside);
                j["outside_limits"] = json!(outside);
                format!("{j}\n")
            } else {
                format!(
                    "{}{outside} solution{} outside the limits\n",
                    ik_text(&inside),
                    if outside == 1 { "" } else { "s" }
                )
            })
        }
        Kind::Classify => {
            let v = numbers(params, &["d3", "d4", "r2"])?;
            let r = tw.robot(v[0], v[1], v[2])?;
            let base = crate::general::run(kind, params, as_json, tw)?;
            let cuspidal = ortho3r_core::general::analyse(&r).cuspidal;
            let change = if limits.is_none() {
                None
            } else {
                within_limits(&r, &limits)
            };
            let within = if limits.is_none() {
                cuspidal
            } else {
                change.is_some()
            };
            Ok(if as_json {
                let mut j: Value = serde_json::from_str(&base).map_err(|e| e.to_string())?;
                j["limits"] = if limits.is_none() {
                    Value::Null
                } else {
                    json!(limits.degrees())
                };
                j["cuspidal_within_limits"] = json!(within);
                if let Some(c) = change {
                    j["posture_change_within_limits"] = json!({
                        "point": c.point,
                        "postures": c.postures,
                    });
                }
                format!("{j}\n")
            } else {
                let d = limits.degrees();
                let example = change.map_or(String::new(), |c| {
                    let deg = |q: [f64; 3]| q.map(|v| format!("{:.1}", v.to_degrees())).join(", ");
                    format!(
                        " (e.g. ({}) to ({}) at ({:.3}, {:.3}, {:.3}))",
                        deg(c.postures[0]),
                        deg(c.postures[1]),
                        c.point[0],
                        c.point[1],
                        c.point[2]
                    )
                });
                format!(
                    "{base}limits: theta1 [{}, {}], theta2 [{}, {}], theta3 [{}, {}] degrees\n\
                     cuspidal within the limits: {}{example}\n",
                    d[0][0],
                    d[0][1],
                    d[1][0],
                    d[1][1],
                    d[2][0],
                    d[2][1],
                    if within { "yes" } else { "no" }
                )
            })
        }
    }
}
