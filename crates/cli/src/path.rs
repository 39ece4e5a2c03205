//! `ortho3r path`: every inverse branch of a manipulator along a path
//! (issue #12). The tracking is `ortho3r_core::path`; this file parses the
//! path and formats the result.

use crate::commands::{manipulator, number, numbers};
use clap::Args;
use ortho3r_core::path::{Path, Tracking, DEFAULT_SAMPLES};
use serde_json::json;
use std::io::Read;

/// The arguments of `ortho3r path`.
#[derive(Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["csv", "circle", "line"])))]
pub struct PathArgs {
    /// D3 D4 R2 (lengths in units of d2).
    #[arg(allow_negative_numbers = true, num_args = 3, required = true, value_names = ["D3", "D4", "R2"])]
    params: Vec<String>,
    /// Waypoints from CSV (FILE or `-` for stdin) with the header `x,y,z`;
    /// the path is closed when the last row repeats the first.
    #[arg(long, value_name = "FILE")]
    csv: Option<String>,
    /// A closed circle in the half-plane y = 0, x = ρ >= 0: RHO,Z,RADIUS.
    #[arg(long, value_name = "RHO,Z,RADIUS", allow_hyphen_values = true)]
    circle: Option<String>,
    /// An open segment in the half-plane y = 0, x = ρ >= 0: RHO0,Z0,RHO1,Z1.
    #[arg(long, value_name = "RHO0,Z0,RHO1,Z1", allow_hyphen_values = true)]
    line: Option<String>,
    /// Number of waypoints of --circle / --line (default 200; a circle's
    /// last waypoint repeats its first).
    #[arg(long, value_name = "N")]
    samples: Option<String>,
    /// Print the JSON summary instead of the CSV rows.
    #[arg(long)]
    json: bool,
    /// Also draw the section with the path and the branches in joint space
    /// to FILE, `.svg` or `.png` (the family's robots only, for now).
    #[arg(long, value_name = "FILE")]
    plot: Option<std::path::PathBuf>,
    /// The robot's twists and third offset (any 3R; absent: the family's).
    #[command(flatten)]
    twists: crate::general::Twists,
    /// Joint stops T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX in degrees (a range
    /// of 360 or more, or an empty pair, is unlimited): only the postures
    /// inside start, and a branch that reaches a stop ends (event `limit`).
    #[arg(
        long,
        value_name = "T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX",
        allow_hyphen_values = true
    )]
    limits: Option<String>,
}

fn list(flag: &str, text: &str, names: &[&str]) -> Result<Vec<f64>, String> {
    let parts: Vec<String> = text.split(',').map(|s| s.trim().to_string()).collect();
    if parts.len() != names.len() {
        return Err(format!(
            "{flag} takes {} comma-separated numbers {} (got \"{text}\")",
            names.len(),
            names.join(",")
        ));
    }
    numbers(&parts, names)
}

fn samples(text: Option<&str>) -> Result<usize, String> {
    let Some(t) = text else {
        return Ok(DEFAULT_SAMPLES);
    };
    match t.trim().parse::<usize>() {
        Ok(n) if (2..=ortho3r_core::path::MAX_WAYPOINTS).contains(&n) => Ok(n),
        _ => Err(format!(
            "--samples must be a whole number from 2 to {} (got \"{t}\")",
            ortho3r_core::path::MAX_WAYPOINTS
        )),
    }
}

/// Reads the waypoints of a CSV with the header `x,y,z`.
fn read_csv(file: &str) -> Result<Vec<[f64; 3]>, String> {
    let mut text = Vec::new();
    if file == "-" {
        std::io::stdin()
            .read_to_end(&mut text)
            .map_err(|e| format!("cannot read stdin: {e}"))?;
    } else {
        text = std::fs::read(file).map_err(|e| format!("cannot read {file}: {e}"))?;
    }
    let mut rd = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_slice());
    let mut header = true;
    let mut out = Vec::new();
    let mut row = 0usize;
    for rec in rd.byte_records() {
        let rec = rec.map_err(|e| format!("cannot read the CSV input: {e}"))?;
        let cells: Vec<String> = rec
            .iter()
            .map(|f| {
                String::from_utf8_lossy(f)
                    .trim_start_matches('\u{feff}')
                    .trim()
                    .to_string()
            })
            .collect();
        if cells.iter().all(|c| c.is_empty()) {
            continue;
        }
        if header {
            let lower: Vec<String> = cells.iter().map(|c| c.to_lowercase()).collect();
            if lower != ["x", "y", "z"] {
                return Err(format!(
                    "the first row must be the header x,y,z (got \"{}\")",
                    cells.join(",")
                ));
            }
            header = false;
            continue;
        }
        row += 1;
        if cells.len() != 3 {
            return Err(format!(
                "row {row}: expected 3 values x,y,z, got {}",
                cells.len()
            ));
        }
        let v: Result<Vec<f64>, String> = cells
            .iter()
            .zip(["x", "y", "z"])
            .map(|(c, n)| number(n, c.trim_matches('"')))
            .collect();
        let v = v.map_err(|e| format!("row {row}: {e}"))?;
        for (k, name) in ["x", "y", "z"].iter().enumerate() {
            if !v[k].is_finite() {
                return Err(format!("row {row}: {name} is not a finite number"));
            }
            if v[k].abs() > ortho3r_core::kinematics::ik::MAX_COORD {
                return Err(format!(
                    "row {row}: {name} = {} is beyond ±{}",
                    crate::commands::short(v[k]),
                    ortho3r_core::kinematics::ik::MAX_COORD
                ));
            }
        }
        out.push([v[0], v[1], v[2]]);
    }
    if header {
        return Err("the input is empty: the first row must be the header x,y,z".into());
    }
    Ok(out)
}

/// The path the arguments describe.
fn path(a: &PathArgs) -> Result<Path, String> {
    if a.csv.is_some() && a.samples.is_some() {
        return Err("--samples applies to --circle and --line, not to --csv".into());
    }
    let n = samples(a.samples.as_deref())?;
    let p = if let Some(f) = &a.csv {
        Path::polyline(read_csv(f)?)
    } else if let Some(c) = &a.circle {
        let v = list("--circle", c, &["rho", "z", "radius"])?;
        if n < 4 {
            return Err(format!(
                "--samples of a circle must be at least 4 (got {n})"
            ));
        }
        Path::circle(v[0], v[1], v[2], n)
    } else if let Some(l) = &a.line {
        let v = list("--line", l, &["rho0", "z0", "rho1", "z1"])?;
        Path::line(v[0], v[1], v[2], v[3], n)
    } else {
        return Err(
            "give the path: --csv FILE, --circle RHO,Z,RADIUS or --line RHO0,Z0,RHO1,Z1".into(),
        );
    };
    p.map_err(|e| e.to_string())
}

/// Runs `ortho3r path`.
pub fn run(a: PathArgs) -> Result<String, String> {
    let v = numbers(&a.params, &["D3", "D4", "R2"])?;
    let robot = a.twists.robot(v[0], v[1], v[2])?;
    let path = path(&a)?;
    let limits = match &a.limits {
        Some(t) => ortho3r_core::limits::Limits::parse(t).map_err(|e| e.to_string())?,
        None => ortho3r_core::limits::Limits::NONE,
    };
    if !limits.is_none() {
        if a.plot.is_some() {
            return Err(
                "--plot draws the path without limits (for now): drop --plot or --limits".into(),
            );
        }
        let t = ortho3r_core::path::track_robot_within(&robot, &path, &limits);
        return Ok(if a.json {
            summary(&t).to_string() + "\n"
        } else {
            rows(&path, &t)?
        });
    }
    let Some(man) = robot.as_family() else {
        // any 3R robot: the general chain (no figure yet)
        if a.plot.is_some() {
            return Err(
                "--plot draws the family's robots only (for now): drop --plot, or the twists"
                    .into(),
            );
        }
        let t = ortho3r_core::path::track_robot(&robot, &path);
        return Ok(if a.json {
            summary(&t).to_string() + "\n"
        } else {
            rows(&path, &t)?
        });
    };
    let _ = manipulator(&v)?;
    if let Some(out) = &a.plot {
        crate::design::plot_format(out)?;
    }
    let analysis = ortho3r_core::topology::Analysis::new(&man);
    let t = ortho3r_core::path::track(&man, &analysis.aspect_map, &path);
    if let Some(out) = &a.plot {
        plot(&analysis, &path, &t, out)?;
    }
    Ok(if a.json {
        summary(&t).to_string() + "\n"
    } else {
        rows(&path, &t)?
    })
}

/// The JSON summary (issue #12's keys, plus `verdict`, `singular_at`,
/// `limit_at` and `born_at`).
pub fn summary(t: &Tracking) -> serde_json::Value {
    // no "-0.0" in the output (CSV writes "0" too)
    let z = |q: [f64; 3]| q.map(|v| if v == 0.0 { 0.0 } else { v });
    let branches: Vec<serde_json::Value> = t
        .branches
        .iter()
        .map(|b| {
            let mut v = json!({
                "branch": b.branch,
                "start_i": b.start_i,
                "end_i": b.end_i,
                "completes": b.completes,
                "start": z(b.start),
                "end": z(b.end),
            });
            if let Some(p) = b.singular_at {
                v["singular_at"] = json!(p);
            }
            if let Some(p) = b.limit_at {
                v["limit_at"] = json!(p);
            }
            if let Some(p) = b.born_at {
                v["born_at"] = json!(p);
            }
            v
        })
        .collect();
    json!({
        "closed": t.closed,
        "waypoints": t.waypoints,
        "branches": branches,
        "permutation": t.permutation,
        "verdict": t.verdict(),
    })
}

/// A number for CSV: shortest round-trip form, `-0` as `0`.
fn num(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else {
        v.to_string()
    }
}

/// One CSV row per waypoint and branch.
fn rows(path: &Path, t: &Tracking) -> Result<String, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let err = |e: csv::Error| format!("writing the output failed: {e}");
    w.write_record([
        "i", "x", "y", "z", "branch", "theta1", "theta2", "theta3", "detj", "aspect", "event",
    ])
    .map_err(err)?;
    for (branch, s) in t.rows() {
        let p = path.points()[s.i];
        w.write_record([
            s.i.to_string(),
            num(p[0]),
            num(p[1]),
            num(p[2]),
            branch.to_string(),
            num(s.joints[0]),
            num(s.joints[1]),
            num(s.joints[2]),
            num(s.det_j),
            s.aspect.to_string(),
            s.event.name().to_string(),
        ])
        .map_err(err)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| format!("writing the output failed: {e}"))?;
    String::from_utf8(bytes).map_err(|e| e.to_string())
}

/// The path figure (section and joint space) to `out`.
fn plot(
    analysis: &ortho3r_core::topology::Analysis,
    path: &Path,
    t: &Tracking,
    out: &std::path::Path,
) -> Result<(), String> {
    use ortho3r_plot::path_lab::figure;
    use ortho3r_plot::raster::Background;
    use plotters::prelude::*;
    ortho3r_plot::register_system_font()?;
    std::fs::File::create(out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    let size = (1100, 620);
    let e = |e: ortho3r_plot::PlotError| e.to_string();
    let w = |x: plotters::drawing::DrawingAreaErrorKind<_>| {
        format!("cannot write {}: {x}", out.display())
    };
    if crate::design::plot_format(out)? {
        let root = SVGBackend::new(out, size).into_drawing_area();
        root.fill(&WHITE).map_err(w)?;
        figure(&root, analysis, path, t, || Background::Cells(240)).map_err(e)
    } else {
        let root = BitMapBackend::new(out, size).into_drawing_area();
        root.fill(&WHITE).map_err(|x| x.to_string())?;
        figure(&root, analysis, path, t, || Background::Pixels).map_err(e)
    }
}
