//! Single-manipulator commands: parse, call the core, format.

use ortho3r_core::classify::classify as analytic;
use ortho3r_core::ik::solve;
use ortho3r_core::indices::indices as compute_indices;
use ortho3r_core::topology::geometry;
use ortho3r_core::Manipulator;
use serde_json::{json, Value};

/// Parses `n` numbers named `names`.
pub fn numbers(params: &[String], names: &[&str]) -> Result<Vec<f64>, String> {
    if params.len() != names.len() {
        return Err(format!(
            "expected {} numbers ({}), got {}",
            names.len(),
            names.join(" "),
            params.len()
        ));
    }
    params
        .iter()
        .zip(names)
        .map(|(p, n)| {
            p.trim()
                .parse::<f64>()
                .map_err(|_| format!("{n} = \"{p}\" is not a number"))
        })
        .collect()
}

/// Validated manipulator from the first three numbers.
pub fn manipulator(v: &[f64]) -> Result<Manipulator, String> {
    Manipulator::new(v[0], v[1], v[2]).map_err(|e| e.to_string())
}

/// JSON of `classify` (SPEC §5).
pub fn classify_json(man: &Manipulator) -> Value {
    let c = analytic(man);
    let g = geometry(man);
    json!({
        "d3": man.d3, "d4": man.d4, "r2": man.r2,
        "surfaces": {"domain": c.domain, "wt": c.wt.label()},
        "geometry": {
            "cusps": g.cusps, "nodes": g.nodes, "aspects": g.aspects,
            "cavity": g.cavity, "axial_void": g.axial_void,
            "four_solution_region": g.four_solution_region, "generic": g.generic,
            "regions": {"cavities": g.regions.cavities, "two": g.regions.two, "four": g.regions.four},
            "cusp_points": g.cusp_points, "node_points": g.node_points,
        }
    })
}

/// JSON of `indices` (SPEC §5).
pub fn indices_json(man: &Manipulator) -> Value {
    let i = compute_indices(man);
    let p = i.proportions;
    json!({
        "d3": man.d3, "d4": man.d4, "r2": man.r2,
        "kinv_mean": i.kinv.mean, "kinv_max": i.kinv.max, "kinv_max_at": i.kinv.max_at,
        "prop4": p.prop4, "prop2": p.prop2, "prop_reachable": p.prop_reachable,
        "vol4": p.vol4, "vol2": p.vol2, "vol_reachable": p.vol_reachable,
    })
}

/// JSON of `ik` (SPEC §5).
pub fn ik_json(man: &Manipulator, target: [f64; 3]) -> Result<Value, String> {
    let s = solve(man, target).map_err(|e| e.to_string())?;
    Ok(json!({"count": s.count(), "solutions": s.solutions, "degenerate": s.degenerate}))
}

pub fn classify(params: &[String], as_json: bool) -> Result<String, String> {
    let man = manipulator(&numbers(params, &["D3", "D4", "R2"])?)?;
    let v = classify_json(&man);
    if as_json {
        return Ok(format!("{v}\n"));
    }
    let g = &v["geometry"];
    Ok(format!(
        "manipulator d3={} d4={} r2={}\n\
         surfaces: domain {} -> {}\n\
         geometry: {} cusps, {} nodes, {} aspects, cavity: {}, {}, generic: {}\n\
         regions (cavities, 2-solution, 4-solution): ({}, {}, {})\n\
         cusps at (rho, z): {}\nnodes at (rho, z): {}\n",
        man.d3,
        man.d4,
        man.r2,
        v["surfaces"]["domain"],
        v["surfaces"]["wt"].as_str().unwrap_or(""),
        g["cusps"],
        g["nodes"],
        g["aspects"],
        yes(&g["cavity"]),
        if g["four_solution_region"].as_bool() == Some(true) {
            "quaternary"
        } else {
            "binary"
        },
        yes(&g["generic"]),
        g["regions"]["cavities"],
        g["regions"]["two"],
        g["regions"]["four"],
        points(&g["cusp_points"]),
        points(&g["node_points"]),
    ))
}

fn yes(v: &Value) -> &'static str {
    if v.as_bool() == Some(true) {
        "yes"
    } else {
        "no"
    }
}

fn points(v: &Value) -> String {
    let Some(a) = v.as_array() else {
        return String::new();
    };
    if a.is_empty() {
        return "none".into();
    }
    a.iter()
        .map(|p| {
            format!(
                "({:.4}, {:.4})",
                p[0].as_f64().unwrap_or(f64::NAN),
                p[1].as_f64().unwrap_or(f64::NAN)
            )
        })
        .collect::<Vec<_>>()
        .join(" ")
}

pub fn indices(params: &[String], as_json: bool) -> Result<String, String> {
    let man = manipulator(&numbers(params, &["D3", "D4", "R2"])?)?;
    let v = indices_json(&man);
    if as_json {
        return Ok(format!("{v}\n"));
    }
    let f = |k: &str| v[k].as_f64().unwrap_or(f64::NAN);
    Ok(format!(
        "manipulator d3={} d4={} r2={}\n\
         K^-1 mean {:.4}, max {:.4} at (theta2, theta3) = ({:.2} deg, {:.2} deg)\n\
         area ratios (paper, quarter section / (pi rho_max^2 / 4)): 4 sol {:.4}, 2 sol {:.4}, reachable {:.4}\n\
         volume ratios (solids / (4/3 pi rho_max^3)): 4 sol {:.4}, 2 sol {:.4}, reachable {:.4}\n",
        man.d3,
        man.d4,
        man.r2,
        f("kinv_mean"),
        f("kinv_max"),
        v["kinv_max_at"][0].as_f64().unwrap_or(0.0).to_degrees(),
        v["kinv_max_at"][1].as_f64().unwrap_or(0.0).to_degrees(),
        f("prop4"),
        f("prop2"),
        f("prop_reachable"),
        f("vol4"),
        f("vol2"),
        f("vol_reachable"),
    ))
}

pub fn ik(params: &[String], as_json: bool) -> Result<String, String> {
    let v = numbers(params, &["D3", "D4", "R2", "X", "Y", "Z"])?;
    let man = manipulator(&v)?;
    let out = ik_json(&man, [v[3], v[4], v[5]])?;
    if as_json {
        return Ok(format!("{out}\n"));
    }
    let mut s = format!(
        "{} solutions (theta1, theta2, theta3 in degrees)\n",
        out["count"]
    );
    for q in out["solutions"].as_array().into_iter().flatten() {
        let d = |i: usize| q[i].as_f64().unwrap_or(f64::NAN).to_degrees();
        s.push_str(&format!("  ({:.4}, {:.4}, {:.4})\n", d(0), d(1), d(2)));
    }
    for d in out["degenerate"].as_array().into_iter().flatten() {
        s.push_str(&format!("  degenerate: {d}\n"));
    }
    Ok(s)
}
