//! Single-manipulator commands: parse, call the core, format the typed
//! results as text or JSON (docs/interfaces.md keys).

use ortho3r_core::classify::{classify as analytic, nearest_surface, Class, SurfaceOffset};
use ortho3r_core::indices::{indices as compute_indices, Indices};
use ortho3r_core::kinematics::ik::{solve, DegeneracyKind, Degenerate, IkSolutions, Joint};
use ortho3r_core::topology::{geometry, Geometry};
use ortho3r_core::Manipulator;
use serde_json::{json, Value};

pub use ortho3r_core::error::short;

/// Parses one number named `name`; the message is a sentence.
pub fn number(name: &str, text: &str) -> Result<f64, String> {
    let t = text.trim();
    t.parse::<f64>().map_err(|_| {
        if t.contains(',') && t.replace(',', ".").parse::<f64>().is_ok() {
            format!(
                "{name} = \"{t}\" is not a number (use a decimal point: {})",
                t.replace(',', ".")
            )
        } else {
            format!("{name} = \"{t}\" is not a number")
        }
    })
}

/// Parses `names.len()` numbers.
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
        .map(|(p, n)| number(n, p))
        .collect()
}

/// Validated manipulator from the first three numbers.
pub fn manipulator(v: &[f64]) -> Result<Manipulator, String> {
    Manipulator::new(v[0], v[1], v[2]).map_err(|e| e.to_string())
}

/// Everything `classify` reports.
pub struct Classified {
    pub man: Manipulator,
    pub class: Class,
    pub geometry: Geometry,
    pub nearest: SurfaceOffset,
}

impl Classified {
    pub fn of(man: Manipulator) -> Classified {
        Classified {
            class: analytic(&man),
            geometry: geometry(&man),
            nearest: nearest_surface(&man),
            man,
        }
    }

    /// JSON of `classify` (docs/interfaces.md, extended with the nearest surface).
    pub fn json(&self) -> Value {
        let (c, g, n) = (&self.class, &self.geometry, &self.nearest);
        json!({
            "d3": self.man.d3(), "d4": self.man.d4(), "r2": self.man.r2(),
            "surfaces": {"domain": c.domain, "wt": c.wt.label()},
            "geometry": g,
            "nearest_surface": n.surface.label(),
            "surface_distance": n.distance(),
            "surface_offset": n.offset,
            "near_boundary": n.near_boundary(),
            // any 3R's keys: the family's twists, cuspidal = has a cusp
            "cuspidal": g.cusps > 0,
            "alpha2": -90.0, "alpha3": 90.0, "r3": 0.0, "family": "orthogonal",
        })
    }

    /// The human-readable report.
    pub fn text(&self) -> String {
        let (m, c, g, n) = (&self.man, &self.class, &self.geometry, &self.nearest);
        let yes = |b: bool| if b { "yes" } else { "no" };
        let mut s = format!(
            "manipulator d3={} d4={} r2={}\n\
             surfaces: domain {} -> {}\n",
            short(m.d3()),
            short(m.d4()),
            short(m.r2()),
            c.domain,
            c.wt.label()
        );
        s.push_str(&format!("nearest surface: {n} (relative in d4)\n"));
        if n.near_boundary() {
            s.push_str(
                "  near a boundary: the cusp and node counts below may differ from the \
                 topology's\n",
            );
        }
        s.push_str(&format!(
            "geometry: {} cusps, {} nodes, {} aspects, cavity: {}, axial void: {}, {}, generic: {}\n\
             regions (cavities, 2-solution, 4-solution): ({}, {}, {})\n\
             cusps at (rho, z): {}\nnodes at (rho, z): {}\n",
            g.cusps,
            g.nodes,
            g.aspects,
            yes(g.cavity),
            yes(g.axial_void),
            if g.four_solution_region {
                "quaternary"
            } else {
                "binary"
            },
            yes(g.generic),
            g.regions.cavities,
            g.regions.two,
            g.regions.four,
            points(&g.cusp_points),
            points(&g.node_points),
        ));
        s
    }
}

fn points(v: &[[f64; 2]]) -> String {
    if v.is_empty() {
        return "none".into();
    }
    v.iter()
        .map(|p| format!("({:.4}, {:.4})", p[0], p[1]))
        .collect::<Vec<_>>()
        .join(" ")
}

/// JSON of `indices` (docs/interfaces.md).
pub fn indices_json(man: &Manipulator, i: &Indices) -> Value {
    let p = i.proportions;
    json!({
        "d3": man.d3(), "d4": man.d4(), "r2": man.r2(),
        "kinv_mean": i.kinv.mean, "kinv_max": i.kinv.max, "kinv_max_at": i.kinv.max_at,
        "prop4": p.prop4, "prop2": p.prop2, "prop_reachable": p.prop_reachable,
        "vol4": p.vol4, "vol2": p.vol2, "vol_reachable": p.vol_reachable,
    })
}

fn indices_text(man: &Manipulator, i: &Indices) -> String {
    let p = i.proportions;
    format!(
        "manipulator d3={} d4={} r2={}\n\
         K^-1 mean {:.4}, max {:.4} at (theta2, theta3) = ({:.2} deg, {:.2} deg)\n\
         area ratios (paper, quarter section / (pi rho_max^2 / 4)): 4 sol {:.4}, 2 sol {:.4}, reachable {:.4}\n\
         volume ratios (solids / (4/3 pi rho_max^3)): 4 sol {:.4}, 2 sol {:.4}, reachable {:.4}\n",
        short(man.d3()),
        short(man.d4()),
        short(man.r2()),
        i.kinv.mean,
        i.kinv.max,
        i.kinv.max_at[0].to_degrees(),
        i.kinv.max_at[1].to_degrees(),
        p.prop4,
        p.prop2,
        p.prop_reachable,
        p.vol4,
        p.vol2,
        p.vol_reachable,
    )
}

/// JSON of `ik` (docs/interfaces.md; `degenerate` lists the continua).
pub fn ik_json(s: &IkSolutions) -> Value {
    json!({"count": s.count(), "solutions": s.solutions, "degenerate": s.degenerate})
}

/// One sentence per continuum.
pub fn degenerate_words(d: &Degenerate) -> String {
    let joint = |j: Joint| match j {
        Joint::Theta1 => "theta1",
        Joint::Theta2 => "theta2",
        Joint::Theta3 => "theta3",
    };
    let which: Vec<String> = d
        .representatives
        .iter()
        .map(|i| format!("#{}", i + 1))
        .collect();
    let what = match d.kind {
        DegeneracyKind::Axis1 => "the point is on axis 1".to_string(),
        DegeneracyKind::Axis2 => format!(
            "the end point is on axis 2 (theta3 = {:.4} deg)",
            d.theta3.unwrap_or(0.0).to_degrees()
        ),
        DegeneracyKind::Axis3OnAxis1 => "axis 3 lies on axis 1 (theta2 = 180 deg)".to_string(),
        DegeneracyKind::Theta3Free => "every theta3 reaches the point".to_string(),
    };
    format!(
        "{what}: {} is free; solution {} {} one of a continuum",
        joint(d.free),
        which.join(", "),
        if which.len() > 1 {
            "each stand for"
        } else {
            "stands for"
        }
    )
}

pub fn ik_text(s: &IkSolutions) -> String {
    let mut out = format!(
        "{} solution{} (theta1, theta2, theta3 in degrees)\n",
        s.count(),
        if s.count() == 1 { "" } else { "s" }
    );
    for (k, q) in s.solutions.iter().enumerate() {
        out.push_str(&format!(
            "  #{} ({:.4}, {:.4}, {:.4})\n",
            k + 1,
            q[0].to_degrees(),
            q[1].to_degrees(),
            q[2].to_degrees()
        ));
    }
    for d in &s.degenerate {
        out.push_str(&format!("  {}\n", degenerate_words(d)));
    }
    out
}

pub fn classify(params: &[String], as_json: bool) -> Result<String, String> {
    let man = manipulator(&numbers(params, &["d3", "d4", "r2"])?)?;
    let c = Classified::of(man);
    Ok(if as_json {
        format!("{}\n", c.json())
    } else {
        c.text()
    })
}

pub fn indices(params: &[String], as_json: bool) -> Result<String, String> {
    let man = manipulator(&numbers(params, &["d3", "d4", "r2"])?)?;
    let i = compute_indices(&man);
    Ok(if as_json {
        format!("{}\n", indices_json(&man, &i))
    } else {
        indices_text(&man, &i)
    })
}

pub fn ik(params: &[String], as_json: bool) -> Result<String, String> {
    let v = numbers(params, &["d3", "d4", "r2", "x", "y", "z"])?;
    let man = manipulator(&v)?;
    let s = solve(&man, [v[3], v[4], v[5]]).map_err(|e| e.to_string())?;
    Ok(if as_json {
        format!("{}\n", ik_json(&s))
    } else {
        ik_text(&s)
    })
}
