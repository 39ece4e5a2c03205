//! Any 3R robot on the command line: `--alpha2 DEG`, `--alpha3 DEG`,
//! `--r3 R3` on `classify`, `ik` and `indices` (absent: the family's −90,
//! 90, 0). A robot that is exactly of the family answers as the family
//! does, byte for byte; another is analysed by the core's general path.

use crate::commands::{ik_json, ik_text, numbers, short, Classified};
use crate::kind::Kind;
use clap::Args;
use ortho3r_core::general::{analyse, ik::solve, GeneralGeometry};
use ortho3r_core::Robot;
use serde_json::{json, Value};

/// The twists and the third offset of a robot.
#[derive(Args, Debug, Clone, Default)]
pub struct Twists {
    /// Twist α2 between axes 1 and 2, degrees (default −90, the family's;
    /// |α2| in [1, 179]).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub alpha2: Option<f64>,
    /// Twist α3 between axes 2 and 3, degrees (default 90).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub alpha3: Option<f64>,
    /// Offset r3 along axis 3, units of d2 (default 0).
    #[arg(long, value_name = "R3", allow_negative_numbers = true)]
    pub r3: Option<f64>,
}

impl Twists {
    /// Some flag was given.
    pub fn given(&self) -> bool {
        self.alpha2.is_some() || self.alpha3.is_some() || self.r3.is_some()
    }

    /// The robot of these twists and lengths.
    pub fn robot(&self, d3: f64, d4: f64, r2: f64) -> Result<Robot, String> {
        Robot::from_degrees(
            self.alpha2.unwrap_or(-90.0),
            self.alpha3.unwrap_or(90.0),
            d3,
            d4,
            r2,
            self.r3.unwrap_or(0.0),
        )
        .map_err(|e| e.to_string())
    }
}

/// Runs `kind` for the robot of `params` and `tw`.
pub fn run(kind: Kind, params: &[String], as_json: bool, tw: &Twists) -> Result<String, String> {
    match kind {
        Kind::Classify => {
            let v = numbers(params, &["d3", "d4", "r2"])?;
            let r = tw.robot(v[0], v[1], v[2])?;
            match r.as_family() {
                Some(man) => {
                    let c = Classified::of(man);
                    Ok(if as_json {
                        format!("{}\n", c.json())
                    } else {
                        c.text()
                    })
                }
                None => {
                    let g = analyse(&r);
                    Ok(if as_json {
                        format!("{}\n", classify_json(&r, &g))
                    } else {
                        classify_text(&r, &g)
                    })
                }
            }
        }
        Kind::Ik => {
            let v = numbers(params, &["d3", "d4", "r2", "x", "y", "z"])?;
            let r = tw.robot(v[0], v[1], v[2])?;
            if r.as_family().is_some() {
                return crate::commands::ik(params, as_json);
            }
            let s = solve(&r, [v[3], v[4], v[5]]).map_err(|e| e.to_string())?;
            Ok(if as_json {
                format!("{}\n", ik_json(&s))
            } else {
                ik_text(&s)
            })
        }
        Kind::Indices => {
            let v = numbers(params, &["d3", "d4", "r2"])?;
            let r = tw.robot(v[0], v[1], v[2])?;
            if r.as_family().is_some() {
                return crate::commands::indices(params, as_json);
            }
            let k = ortho3r_core::general::indices::kinv_stats(&r);
            let p = ortho3r_core::general::indices::proportions(&r);
            Ok(if as_json {
                let mut j = json!({
                    "d3": r.d3(), "d4": r.d4(), "r2": r.r2(),
                    "kinv_mean": k.mean, "kinv_max": k.max, "kinv_max_at": k.max_at,
                    "prop4": p.prop4, "prop2": p.prop2, "prop_reachable": p.prop_reachable,
                    "vol4": p.vol4, "vol2": p.vol2, "vol_reachable": p.vol_reachable,
                });
                if let (Some(o), Value::Object(extra)) = (j.as_object_mut(), robot_keys(&r)) {
                    o.extend(extra);
                }
                format!("{j}\n")
            } else {
                indices_text(&r, &k, &p)
            })
        }
    }
}

/// The twists (degrees, to 1e-9°: the radians' round trip) and the
/// offset a general robot's `classify --json` carries.
pub fn robot_keys(r: &Robot) -> Value {
    let deg = |a: f64| (a.to_degrees() * 1e9).round() / 1e9;
    json!({
        "alpha2": deg(r.alpha2()),
        "alpha3": deg(r.alpha3()),
        "r3": r.r3(),
        "family": if r.as_family().is_some() { "orthogonal" } else { "general" },
    })
}

/// `classify --json` of a general robot: the family's keys, `null` where
/// only the family has an answer (the surfaces, the WT label).
fn classify_json(r: &Robot, g: &GeneralGeometry) -> Value {
    let mut j = json!({
        "d3": r.d3(), "d4": r.d4(), "r2": r.r2(),
        "surfaces": {"domain": null, "wt": null},
        "geometry": {
            "cusps": g.cusps, "nodes": g.nodes,
            "cusp_points": g.cusp_points, "node_points": g.node_points,
            "aspects": g.aspects,
            "regions": {"cavities": g.regions[0], "two": g.regions[1], "four": g.regions[2]},
            "four_solution_region": g.four_solution_region,
            "cavity": g.cavity,
            "generic": g.generic, "max_solutions": g.max_solutions,
        },
        "nearest_surface": null, "surface_distance": null, "surface_offset": null,
        "near_boundary": null,
        "cuspidal": g.cuspidal,
    });
    if let (Some(o), Value::Object(k)) = (j.as_object_mut(), robot_keys(r)) {
        o.extend(k);
    }
    j
}

fn indices_text(
    r: &Robot,
    k: &ortho3r_core::general::indices::GeneralKinv,
    p: &ortho3r_core::indices::proportions::Proportions,
) -> String {
    let deg = |a: f64| (a.to_degrees() * 1e9).round() / 1e9;
    format!(
        "robot alpha2={} alpha3={} d3={} d4={} r2={} r3={}\n\
         K^-1 mean {:.4}, max {:.4} at (theta2, theta3) = ({:.2} deg, {:.2} deg)\n\
         area ratios (half section / (pi rho_max^2 / 2)): 4 sol {:.4}, 2 sol {:.4}, reachable {:.4}\n\
         volume ratios (solids / (4/3 pi rho_max^3)): 4 sol {:.4}, 2 sol {:.4}, reachable {:.4}\n",
        short(deg(r.alpha2())),
        short(deg(r.alpha3())),
        short(r.d3()),
        short(r.d4()),
        short(r.r2()),
        short(r.r3()),
        k.mean,
        k.max,
        k.max_at[0].to_degrees(),
        k.max_at[1].to_degrees(),
        p.prop4,
        p.prop2,
        p.prop_reachable,
        p.vol4,
        p.vol2,
        p.vol_reachable,
    )
}

fn classify_text(r: &Robot, g: &GeneralGeometry) -> String {
    let yes = |b: bool| if b { "yes" } else { "no" };
    let pts = |v: &[[f64; 2]]| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.iter()
                .map(|p| format!("({:.4}, {:.4})", p[0], p[1]))
                .collect::<Vec<_>>()
                .join(" ")
        }
    };
    let deg = |a: f64| (a.to_degrees() * 1e9).round() / 1e9;
    format!(
        "robot alpha2={} alpha3={} d3={} d4={} r2={} r3={} (a general 3R: no WT label)\n\
         cuspidal: {}\n\
         geometry: {} cusps, {} nodes, {} aspects, cavity: {}, {}, generic: {}\n\
         regions (cavities, 2-solution, 4-solution): ({}, {}, {})\n\
         cusps at (rho, z): {}\nnodes at (rho, z): {}\n",
        short(deg(r.alpha2())),
        short(deg(r.alpha3())),
        short(r.d3()),
        short(r.d4()),
        short(r.r2()),
        short(r.r3()),
        yes(g.cuspidal),
        g.cusps,
        g.nodes,
        g.aspects,
        yes(g.cavity),
        if g.four_solution_region {
            "quaternary"
        } else {
            "binary"
        },
        yes(g.generic),
        g.regions[0],
        g.regions[1],
        g.regions[2],
        pts(&g.cusp_points),
        pts(&g.node_points),
    )
}

/// A batch row of a general robot: the family's columns, empty where only
/// the family has an answer (the domain, the WT, the surfaces, the axial
/// void), `width` cells with the `error` column at `err_col` empty.
pub fn batch_row(
    kind: Kind,
    r: &Robot,
    vals: &[f64],
    width: usize,
    err_col: usize,
) -> Result<Vec<String>, String> {
    let b = |v: bool| if v { "1" } else { "0" }.to_string();
    let mut cells: Vec<String> = vals.iter().map(|&v| short(v)).collect();
    match kind {
        Kind::Classify => {
            let g = analyse(r);
            cells.extend([
                String::new(),
                String::new(),
                g.cusps.to_string(),
                g.nodes.to_string(),
                g.aspects.to_string(),
                b(g.cavity),
                b(g.four_solution_region),
                b(g.generic),
            ]);
        }
        Kind::Indices => {
            let k = ortho3r_core::general::indices::kinv_stats(r);
            let p = ortho3r_core::general::indices::proportions(r);
            for v in [
                k.mean,
                k.max,
                p.prop4,
                p.prop2,
                p.prop_reachable,
                p.vol4,
                p.vol2,
                p.vol_reachable,
            ] {
                cells.push(v.to_string());
            }
        }
        Kind::Ik => {
            let s = solve(r, [vals[3], vals[4], vals[5]]).map_err(|e| e.to_string())?;
            let sols: Vec<String> = s
                .solutions
                .iter()
                .map(|q| format!("{};{};{}", q[0], q[1], q[2]))
                .collect();
            let deg: Vec<String> = s
                .degenerate
                .iter()
                .map(crate::commands::degenerate_words)
                .collect();
            cells.extend([s.count().to_string(), sols.join("|")]);
            cells.resize(err_col + 1, String::new());
            cells.push(deg.join("|"));
        }
    }
    cells.resize(width, String::new());
    debug_assert!(cells[err_col].is_empty());
    Ok(cells)
}
