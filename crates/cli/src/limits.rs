//! `--limits T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX` (degrees) on `classify`
//! and `ik`: the robot's stops (`ortho3r_core::limits`). `ik` lists the
//! solutions inside them and counts the others (`"outside_limits"`);
//! `classify` adds the box (`"limits"`) and whether a posture change
//! without singularity stays inside it (`"cuspidal_within_limits"`).

use crate::commands::{ik_json, ik_text, numbers};
use crate::general::Twists;
use crate::kind::Kind;
use ortho3r_core::limits::{posture::within_limits_scan, Limits};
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
        Kind::Indices => indices(params, as_json, tw, &limits),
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
            let scanned = (!limits.is_none()).then(|| within_limits_scan(&r, &limits));
            let change = scanned.and_then(|s| s.change);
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
                if let Some(s) = scanned {
                    j["aspects_within_limits"] = json!(s.aspects);
                }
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
                let pieces = scanned.map_or(String::new(), |s| {
                    format!("aspects within the limits: {}\n", s.aspects)
                });
                format!(
                    "{base}limits: theta1 [{}, {}], theta2 [{}, {}], theta3 [{}, {}] degrees\n\
                     {pieces}cuspidal within the limits: {}{example}\n",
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

/// `indices --limits`: K⁻¹ over the (θ2, θ3) box and the proportions by
/// the count of solutions inside the box; without limits the unlimited
/// command's output exactly.
fn indices(
    params: &[String],
    as_json: bool,
    tw: &Twists,
    limits: &Limits,
) -> Result<String, String> {
    use ortho3r_core::error::short;
    use ortho3r_core::limits::indices::{kinv_in_box, proportions_in_box};
    let v = numbers(params, &["d3", "d4", "r2"])?;
    let r = tw.robot(v[0], v[1], v[2])?;
    if limits.is_none() {
        return crate::general::run(Kind::Indices, params, as_json, tw);
    }
    let k = kinv_in_box(&r, limits);
    let p = proportions_in_box(&r, limits);
    Ok(if as_json {
        let mut j = json!({
            "d3": r.d3(), "d4": r.d4(), "r2": r.r2(),
            "kinv_mean": k.mean, "kinv_max": k.max, "kinv_max_at": k.max_at,
            "prop4": p.area[4], "prop3": p.area[3], "prop2": p.area[2], "prop1": p.area[1],
            "prop_reachable": p.area_reachable(),
            "vol4": p.volume[4], "vol3": p.volume[3], "vol2": p.volume[2], "vol1": p.volume[1],
            "vol_reachable": p.volume_reachable(),
            "limits": limits.degrees(),
        });
        if let (Some(o), Value::Object(extra)) = (j.as_object_mut(), crate::general::robot_keys(&r))
        {
            o.extend(extra);
        }
        format!("{j}\n")
    } else {
        let d = limits.degrees();
        let area: Vec<String> = (1..5)
            .rev()
            .map(|c| format!("{c} sol {:.4}", p.area[c]))
            .collect();
        let vol: Vec<String> = (1..5)
            .rev()
            .map(|c| format!("{c} sol {:.4}", p.volume[c]))
            .collect();
        format!(
            "robot alpha2={} alpha3={} d3={} d4={} r2={} r3={} within the limits theta1 [{}, {}], theta2 [{}, {}], theta3 [{}, {}] deg\n\
             K^-1 over the joint box: mean {:.4}, max {:.4} at (theta2, theta3) = ({:.2} deg, {:.2} deg)\n\
             area ratios (half-plane y = 0 / (pi rho_max^2 / 2)), solutions inside the box: {}, reachable {:.4}\n\
             volume ratios (/ (4/3 pi rho_max^3)): {}, reachable {:.4}\n",
            short((r.alpha2().to_degrees() * 1e9).round() / 1e9),
            short((r.alpha3().to_degrees() * 1e9).round() / 1e9),
            short(r.d3()),
            short(r.d4()),
            short(r.r2()),
            short(r.r3()),
            d[0][0], d[0][1], d[1][0], d[1][1], d[2][0], d[2][1],
            k.mean,
            k.max,
            k.max_at[0].to_degrees(),
            k.max_at[1].to_degrees(),
            area.join(", "),
            p.area_reachable(),
            vol.join(", "),
            p.volume_reachable(),
        )
    })
}
