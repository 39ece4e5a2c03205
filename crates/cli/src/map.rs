//! `ortho3r map`: the classes of robots over any two of their parameters
//! (`ortho3r_core::maps::classes`), as CSV rows, JSON with the traced
//! boundaries, or the picture (`ortho3r_plot::class_map`).

use crate::general::Twists;
use clap::Args;
use ortho3r_core::limits::Limits;
use ortho3r_core::maps::classes::{Axis, CellClass, ClassMap, MapSpec, Param, RobotParams};
use ortho3r_core::maps::within::{cells_within, WithinCell};
use ortho3r_plot::chart::FrameStyle;
use ortho3r_plot::raster::Background;
use plotters::prelude::*;
use serde_json::{json, Value};

/// The arguments of `ortho3r map`.
#[derive(Args)]
#[command(group(clap::ArgGroup::new("output").required(true).args(["csv", "json", "plot"])))]
pub struct MapArgs {
    /// The horizontal axis, NAME:MIN:MAX with NAME one of d3, d4, r2, r3,
    /// alpha2, alpha3 (twists in degrees).
    #[arg(long, value_name = "NAME:MIN:MAX", allow_hyphen_values = true)]
    x: String,
    /// The vertical axis, NAME:MIN:MAX.
    #[arg(long, value_name = "NAME:MIN:MAX", allow_hyphen_values = true)]
    y: String,
    /// Cells along x (default 40).
    #[arg(long, value_name = "N", default_value_t = 40)]
    nx: usize,
    /// Cells along y (default 30).
    #[arg(long, value_name = "M", default_value_t = 30)]
    ny: usize,
    /// d3 where it is not mapped (default 2).
    #[arg(long, allow_negative_numbers = true)]
    d3: Option<f64>,
    /// d4 where it is not mapped (default 1.5).
    #[arg(long, allow_negative_numbers = true)]
    d4: Option<f64>,
    /// r2 where it is not mapped (default 1).
    #[arg(long, allow_negative_numbers = true)]
    r2: Option<f64>,
    /// α2, α3 (degrees) and r3 where they are not mapped.
    #[command(flatten)]
    twists: Twists,
    /// Joint stops T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX in degrees, the same
    /// for every cell: each cell also gets the most solutions inside the box
    /// and whether it is cuspidal within the limits (--csv, --json).
    #[arg(
        long,
        value_name = "T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX",
        allow_hyphen_values = true
    )]
    limits: Option<String>,
    /// One CSV row per cell: x,y,cusps,nodes,max_solutions,cavity,cuspidal,wt
    /// (with --limits also max_solutions_within_limits,cuspidal_within_limits).
    #[arg(long)]
    csv: bool,
    /// JSON: the axes, the fixed parameters, the cells, the classes and the
    /// boundaries as polylines.
    #[arg(long)]
    json: bool,
    /// Draw the map to FILE, `.svg` or `.png`.
    #[arg(long, value_name = "FILE")]
    plot: Option<std::path::PathBuf>,
    /// Size of the picture in pixels, `WxH`.
    #[arg(long, default_value = "900x760")]
    size: String,
}

impl MapArgs {
    /// The map asked for.
    fn spec(&self) -> Result<MapSpec, String> {
        let d = RobotParams::DEFAULT;
        let fixed = RobotParams {
            d3: self.d3.unwrap_or(d.d3),
            d4: self.d4.unwrap_or(d.d4),
            r2: self.r2.unwrap_or(d.r2),
            r3: self.twists.r3.unwrap_or(d.r3),
            alpha2: self.twists.alpha2.unwrap_or(d.alpha2),
            alpha3: self.twists.alpha3.unwrap_or(d.alpha3),
        };
        let e = |e: ortho3r_core::Error| e.to_string();
        let x = Axis::parse(&self.x, self.nx).map_err(e)?;
        let y = Axis::parse(&self.y, self.ny).map_err(e)?;
        // a flag for a mapped parameter would be ignored: say so
        for a in [x, y] {
            let given = match a.param {
                Param::D3 => self.d3.is_some(),
                Param::D4 => self.d4.is_some(),
                Param::R2 => self.r2.is_some(),
                Param::R3 => self.twists.r3.is_some(),
                Param::Alpha2 => self.twists.alpha2.is_some(),
                Param::Alpha3 => self.twists.alpha3.is_some(),
            };
            if given {
                return Err(format!(
                    "--{0} fixes a parameter the map runs along (--{1} {0}:…): drop one of them",
                    a.param.name(),
                    if a == x { "x" } else { "y" }
                ));
            }
        }
        if self.nx * self.ny > 250_000 {
            return Err(format!(
                "{} × {} cells is more than 250000: choose a smaller --nx or --ny",
                self.nx, self.ny
            ));
        }
        // the fixed parameters make a robot of their own
        fixed
            .robot()
            .map_err(|e| format!("the fixed parameters: {e}"))?;
        MapSpec::new(x, y, fixed).map_err(e)
    }
}

/// Runs `ortho3r map`.
pub fn run(a: MapArgs) -> Result<String, String> {
    let spec = a.spec()?;
    // a picture that cannot be drawn is refused before the computation
    let size = match &a.plot {
        Some(out) => {
            let ext = out
                .extension()
                .and_then(|e| e.to_str())
                .map(|e| e.to_ascii_lowercase());
            if !matches!(ext.as_deref(), Some("svg" | "png")) {
                return Err(format!(
                    "{}: the output must end in .svg or .png",
                    out.display()
                ));
            }
            Some(crate::parse_size(&a.size)?)
        }
        None => None,
    };
    let limits = match &a.limits {
        Some(l) => Limits::parse(l).map_err(|e| e.to_string())?,
        None => Limits::NONE,
    };
    // stops of a full turn (or empty pairs) are none: the unlimited output
    if !limits.is_none() && a.plot.is_some() {
        return Err(
            "--plot draws the map without limits (for now): use --csv or --json \
                    with --limits, or --plot without it"
                .into(),
        );
    }
    let map = ClassMap::compute(spec).map_err(|e| e.to_string())?;
    let within = (!limits.is_none()).then(|| cells_within(&map, &limits));
    if a.csv {
        return Ok(csv(&map, within.as_deref()));
    }
    if a.json {
        let mut j = json_of(&map);
        if let Some(w) = &within {
            add_within(&mut j, &map, w, &limits);
        }
        return Ok(format!("{j}\n"));
    }
    let out = a.plot.as_ref().expect("one output is required");
    plot(&map, out, size.unwrap_or((900, 760)))?;
    Ok(format!("wrote {}\n", out.display()))
}

/// A number as the outputs write it: to 1e-9, shortest form (huge values
/// as they are: rounding them would overflow).
fn num(v: f64) -> String {
    if v.abs() >= 1e9 {
        return ortho3r_core::error::short(v);
    }
    ortho3r_core::error::short((v * 1e9).round() / 1e9)
}

/// The CSV rows (with the two columns within the limits when given).
pub fn csv(map: &ClassMap, within: Option<&[WithinCell]>) -> String {
    let mut out = String::from("x,y,cusps,nodes,max_solutions,cavity,cuspidal,wt");
    if within.is_some() {
        out.push_str(",max_solutions_within_limits,cuspidal_within_limits");
    }
    out.push('\n');
    for (k, ((x, y), c)) in map.spec.centres().into_iter().zip(&map.cells).enumerate() {
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{}",
            num(x),
            num(y),
            c.cusps,
            c.nodes,
            c.max_solutions,
            u8::from(c.cavity),
            u8::from(c.cuspidal),
            c.wt.map(|t| t.label()).unwrap_or("")
        ));
        if let Some(w) = within {
            out.push_str(&format!(
                ",{},{}",
                w[k].max_solutions,
                u8::from(w[k].cuspidal)
            ));
        }
        out.push('\n');
    }
    out
}

/// The JSON additions within the limits: the stops (degrees), each cell's
/// two values, and the boundaries of the class read within the limits
/// (cusps, nodes, cavity as without them; the most solutions and the
/// cuspidality inside the box).
fn add_within(j: &mut Value, map: &ClassMap, within: &[WithinCell], limits: &Limits) {
    j["limits"] = json!(limits.degrees());
    if let Some(cells) = j["cells"].as_array_mut() {
        for (c, w) in cells.iter_mut().zip(within) {
            c["max_solutions_within_limits"] = json!(w.max_solutions);
            c["cuspidal_within_limits"] = json!(w.cuspidal);
        }
    }
    let read = ClassMap {
        spec: map.spec,
        cells: map
            .cells
            .iter()
            .zip(within)
            .map(|(c, w)| CellClass {
                max_solutions: w.max_solutions,
                cuspidal: w.cuspidal,
                ..*c
            })
            .collect(),
    };
    j["boundaries_within_limits"] = json!(read.boundaries());
    let cuspidal = within.iter().filter(|w| w.cuspidal).count();
    j["cuspidal_within_limits_cells"] = json!(cuspidal);
}

/// The JSON document.
pub fn json_of(map: &ClassMap) -> Value {
    let s = map.spec;
    let axis = |a: Axis| json!({"name": a.param.name(), "min": a.min, "max": a.max, "n": a.n});
    let cells: Vec<Value> = s
        .centres()
        .into_iter()
        .zip(&map.cells)
        .map(|((x, y), c)| {
            json!({
                "x": x, "y": y, "cusps": c.cusps, "nodes": c.nodes,
                "max_solutions": c.max_solutions, "cavity": c.cavity,
                "cuspidal": c.cuspidal, "wt": c.wt.map(|t| t.label()),
            })
        })
        .collect();
    let classes: Vec<Value> = map
        .classes()
        .into_iter()
        .map(|(c, n)| {
            json!({
                "cusps": c.cusps, "nodes": c.nodes, "max_solutions": c.max_solutions,
                "cavity": c.cavity, "cuspidal": c.cuspidal,
                "wt": c.wt.map(|t| t.label()), "cells": n, "label": c.describe(),
            })
        })
        .collect();
    json!({
        "x": axis(s.x),
        "y": axis(s.y),
        "fixed": {
            "d3": s.fixed.d3, "d4": s.fixed.d4, "r2": s.fixed.r2,
            "alpha2": s.fixed.alpha2, "alpha3": s.fixed.alpha3, "r3": s.fixed.r3,
        },
        "cells": cells,
        "classes": classes,
        "boundaries": map.boundaries(),
    })
}

/// Draws the map to `out` (`.svg` or `.png`).
fn plot(map: &ClassMap, out: &std::path::Path, size: (u32, u32)) -> Result<(), String> {
    if size.0 < 200 || size.1 < 150 || size.0 > 8000 || size.1 > 8000 {
        return Err(format!(
            "the size {}x{} is outside 200x150 … 8000x8000",
            size.0, size.1
        ));
    }
    let ext = out
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    ortho3r_plot::register_system_font()?;
    let e = |e: ortho3r_plot::PlotError| e.to_string();
    match ext.as_deref() {
        Some("svg") => {
            std::fs::File::create(out)
                .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
            let root = SVGBackend::new(out, size).into_drawing_area();
            ortho3r_plot::class_map::draw(
                &root,
                map,
                FrameStyle::PANEL,
                Background::Cells(map.spec.y.n.max(60)),
            )
            .map_err(e)?;
            root.present()
                .map_err(|x| format!("cannot write {}: {x}", out.display()))
        }
        Some("png") => {
            std::fs::File::create(out)
                .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
            let root = BitMapBackend::new(out, size).into_drawing_area();
            ortho3r_plot::class_map::draw(&root, map, FrameStyle::PANEL, Background::Pixels)
                .map_err(e)?;
            root.present()
                .map_err(|x| format!("cannot write {}: {x}", out.display()))
        }
        _ => Err(format!(
            "{}: the output must end in .svg or .png",
            out.display()
        )),
    }
}
