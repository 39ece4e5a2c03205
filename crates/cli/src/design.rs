//! `ortho3r design`: the Pareto front of a design question (core
//! `design::Search`), evaluated round by round on all cores.

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use ortho3r_core::design::syntax::QueryText;
use ortho3r_core::design::{Objective, Query, Reported, Search, Sense};
use std::io::IsTerminal;
use std::time::Instant;

/// The flags of `ortho3r design` (the contract of issue #11).
#[derive(Args)]
pub struct DesignArgs {
    /// Objectives to maximise, comma-separated (kinv_mean, kinv_max, prop4,
    /// prop2, prop_reachable, vol4, vol2, vol_reachable, margin, length).
    /// Without --maximize and --minimize: kinv_mean,prop4.
    #[arg(long, value_name = "LIST")]
    maximize: Option<String>,
    /// Objectives to minimise, comma-separated (same names).
    #[arg(long, value_name = "LIST")]
    minimize: Option<String>,
    /// Allowed topologies, comma-separated (WT1 … WT9).
    #[arg(long, value_name = "LIST")]
    wt: Option<String>,
    /// Cuspidal (yes) or non-cuspidal (no) designs only.
    #[arg(long, value_name = "yes|no")]
    cuspidal: Option<String>,
    /// No toroidal cavity.
    #[arg(long)]
    no_cavity: bool,
    /// No enclosed void on the axis.
    #[arg(long)]
    no_axial_void: bool,
    /// A lower bound on an objective, NAME=VALUE (repeatable).
    #[arg(long, value_name = "NAME=VALUE", allow_negative_numbers = true)]
    min: Vec<String>,
    /// An upper bound on an objective, NAME=VALUE (repeatable).
    #[arg(long, value_name = "NAME=VALUE", allow_negative_numbers = true)]
    max: Vec<String>,
    /// A task disc of the section, RHO,Z,RADIUS (units of d2), optionally
    /// `,four` for the 4-solution region: it must lie in one region with no
    /// singular curve crossing it.
    #[arg(long, value_name = "RHO,Z,RADIUS[,four]", allow_hyphen_values = true)]
    task: Option<String>,
    /// Range of d3, A:B (default 0.001:5).
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    d3: Option<String>,
    /// Range of d4, A:B (default 0.001:5).
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    d4: Option<String>,
    /// Range of r2, A:B (default 0:4; `1:1` fixes r2).
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    r2: Option<String>,
    /// Joint stops T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX in degrees, the same
    /// for every design: the indices over the joint box, --cuspidal within
    /// the limits, the task disc reached inside the box.
    #[arg(
        long,
        value_name = "T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX",
        allow_hyphen_values = true
    )]
    limits: Option<String>,
    /// The twists and offset of every design (absent: the family's):
    /// outside the family no --wt and no margin; a class constraint
    /// (--cuspidal, --no-cavity, --no-axial-void) must hold at each
    /// design's neighbours at ±0.1 % of d3, d4, r2 too.
    #[command(flatten)]
    twists: crate::general::Twists,
    /// Objective tolerance of the front (default 0.005).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    tolerance: Option<f64>,
    /// Also draw the front (first two objectives, a third as colour) to
    /// FILE, `.svg` or `.png`.
    #[arg(long, value_name = "FILE")]
    plot: Option<std::path::PathBuf>,
    /// Print JSON.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print CSV, one row per design.
    #[arg(long)]
    csv: bool,
}

impl DesignArgs {
    /// The core query of these flags (the syntax of
    /// `ortho3r_core::design::syntax`).
    pub fn query(&self) -> Result<Query, String> {
        let text = QueryText {
            maximize: self.maximize.clone().unwrap_or_default(),
            minimize: self.minimize.clone().unwrap_or_default(),
            wt: self.wt.clone().unwrap_or_default(),
            cuspidal: self.cuspidal.clone().unwrap_or_default(),
            no_cavity: self.no_cavity,
            no_axial_void: self.no_axial_void,
            min: self.min.clone(),
            max: self.max.clone(),
            task: self.task.clone().unwrap_or_default(),
            d3: self.d3.clone().unwrap_or_default(),
            d4: self.d4.clone().unwrap_or_default(),
            r2: self.r2.clone().unwrap_or_default(),
            tolerance: self.tolerance.map(|t| t.to_string()).unwrap_or_default(),
        };
        if self.cuspidal.as_deref() == Some("") {
            return Err("--cuspidal: expected yes or no".into());
        }
        // a list given empty is a mistake, not a request for the defaults
        for (flag, v, what) in [
            ("--maximize", &self.maximize, "objective names"),
            ("--minimize", &self.minimize, "objective names"),
            ("--wt", &self.wt, "topologies WT1 … WT9"),
        ] {
            if v.as_deref()
                .is_some_and(|s| s.split(',').all(|p| p.trim().is_empty()))
            {
                return Err(format!("{flag} is empty: give {what}, comma-separated"));
            }
        }
        let mut q = text.query().map_err(|e| e.to_string())?;
        if let Some(l) = &self.limits {
            q.limits = ortho3r_core::limits::Limits::parse(l).map_err(|e| e.to_string())?;
        }
        if self.twists.given() {
            let t = &self.twists;
            let deg = ortho3r_core::robot::degrees;
            q.twists = Some(ortho3r_core::design::Twists {
                alpha2: deg(t.alpha2.unwrap_or(-90.0)),
                alpha3: deg(t.alpha3.unwrap_or(90.0)),
                r3: t.r3.unwrap_or(0.0),
            });
            q.validate().map_err(|e| e.to_string())?;
        }
        Ok(q)
    }
}

/// Runs the search on all cores, a progress bar on a terminal.
pub fn search(q: Query) -> Result<(Search, Vec<Reported>, f64), String> {
    let t0 = Instant::now();
    let mut s = Search::new(q).map_err(|e| e.to_string())?;
    let bar = if std::io::stderr().is_terminal() {
        let b = ProgressBar::new(s.level().1 as u64);
        b.set_style(
            ProgressStyle::with_template("design search [{bar:30}] round {pos}/{len} {msg}")
                .map_err(|e| e.to_string())?,
        );
        b
    } else {
        ProgressBar::hidden()
    };
    let reported = s
        .run_parallel(|s| {
            bar.set_position(s.level().0 as u64);
            bar.set_message(format!("{} evaluated", s.evals.len()));
        })
        .map_err(|e| e.to_string());
    bar.finish_and_clear();
    let reported = reported?;
    Ok((s, reported, t0.elapsed().as_secs_f64() * 1e3))
}

/// The command: text, JSON or CSV.
pub fn run(args: DesignArgs) -> Result<String, String> {
    let q = args.query()?;
    if let Some(p) = &args.plot {
        // before seconds of search: the plot must be writable
        plot_format(p)?;
        std::fs::File::create(p).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    let (s, front, ms) = search(q)?;
    if let Some(p) = &args.plot {
        plot(&s, &front, p)?;
    }
    if args.json {
        let rows: Vec<serde_json::Value> = front.iter().map(row_json).collect();
        let v = serde_json::json!({
            "front": rows,
            "evaluated": s.evals.len(),
            "tolerance": s.query.tolerance,
            "ms": ms.round(),
            "query": s.query,
        });
        // the stops in degrees, at the top, as every command writes them
        let mut v = v;
        if let Some(q) = v["query"].as_object_mut() {
            q.remove("limits");
            q.remove("twists");
        }
        if !s.query.limits.is_none() {
            v["limits"] = serde_json::json!(s.query.limits.degrees());
        }
        // the twists in degrees, as every command writes them
        if let Some(t) = s.query.general_twists() {
            v["alpha2"] = t.alpha2.to_degrees().into();
            v["alpha3"] = t.alpha3.to_degrees().into();
            v["r3"] = t.r3.into();
        }
        return Ok(format!(
            "{}\n",
            serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?
        ));
    }
    if args.csv {
        let limited = !s.query.limits.is_none();
        let mut w = csv::Writer::from_writer(Vec::new());
        let mut head: Vec<&str> = Reported::COLUMNS.to_vec();
        if limited {
            head.push("cuspidal_within_limits");
        }
        w.write_record(head).map_err(|e| e.to_string())?;
        for r in &front {
            let mut f = r.fields();
            if limited {
                f.push(bool_field(r.eval.cuspidal_within_limits));
            }
            w.write_record(f).map_err(|e| e.to_string())?;
        }
        let bytes = w.into_inner().map_err(|e| e.to_string())?;
        return String::from_utf8(bytes).map_err(|e| e.to_string());
    }
    Ok(text(&s, &front, ms))
}

/// `true`/`false` as the CSV writes `cuspidal`, "" when not decided.
fn bool_field(b: Option<bool>) -> String {
    b.map_or(String::new(), |b| b.to_string())
}

fn row_json(r: &Reported) -> serde_json::Value {
    let e = &r.eval;
    let mut m = serde_json::Map::new();
    m.insert("d3".into(), e.d3.into());
    m.insert("d4".into(), e.d4.into());
    m.insert("r2".into(), e.r2.into());
    // null outside the family
    m.insert("wt".into(), e.wt.map(|t| t.label()).into());
    m.insert("cuspidal".into(), e.cuspidal.into());
    for o in Objective::ALL {
        m.insert(o.name().into(), e.value(o).into());
    }
    if let Some(w) = e.cuspidal_within_limits {
        m.insert("cuspidal_within_limits".into(), w.into());
    }
    m.insert("on_bound".into(), r.on_bound.clone().into());
    serde_json::Value::Object(m)
}

fn text(s: &Search, front: &[Reported], ms: f64) -> String {
    let goals: Vec<String> = s
        .query
        .goals
        .iter()
        .map(|g| {
            format!(
                "{} {}",
                match g.sense {
                    Sense::Maximize => "max",
                    Sense::Minimize => "min",
                },
                g.objective.name()
            )
        })
        .collect();
    let mut out = format!(
        "Pareto front of {} under {}: {} designs ({} evaluated in {:.1} s, tolerance {})\n",
        goals.join(", "),
        s.query.describe_constraints(),
        front.len(),
        s.evals.len(),
        ms / 1e3,
        ortho3r_core::error::short(s.query.tolerance)
    );
    let limited = !s.query.limits.is_none();
    out += &format!(
        "{:>8} {:>8} {:>8}  {:<4} {:<5} {}{}  on a face of the box\n",
        "d3",
        "d4",
        "r2",
        "WT",
        "cusp",
        if limited { "in-box " } else { "" },
        s.query
            .goals
            .iter()
            .map(|g| format!("{:>14}", g.objective.name()))
            .collect::<Vec<_>>()
            .join(" ")
    );
    let mut bound_hit = false;
    for r in front {
        let e = &r.eval;
        bound_hit |= !r.on_bound.is_empty();
        let in_box = match (limited, e.cuspidal_within_limits) {
            (false, _) => String::new(),
            (true, w) => format!("{:<7}", w.map_or("?", |w| if w { "yes" } else { "no" })),
        };
        out += &format!(
            "{:>8.4} {:>8.4} {:>8.4}  {:<4} {:<5} {}{}  {}\n",
            e.d3,
            e.d4,
            e.r2,
            e.wt.map_or("—", |t| t.label()),
            if e.cuspidal { "yes" } else { "no" },
            in_box,
            s.query
                .goals
                .iter()
                .map(|g| format!("{:>14.4}", e.value(g.objective)))
                .collect::<Vec<_>>()
                .join(" "),
            r.on_bound.join(",")
        );
    }
    if limited {
        out += "Within the joint stops: the indices over the joint box, prop2/vol2 exactly 2 \
                solutions inside it, in-box = cuspidal within the limits.\n";
    }
    if bound_hit {
        out += "Designs on a face of the box may be an edge of the search, not an optimum: widen \
                the box (--d3, --d4, --r2) to see whether they move.\n";
    }
    out
}

/// `true` for `.svg`, `false` for `.png`; an error otherwise.
pub fn plot_format(p: &std::path::Path) -> Result<bool, String> {
    match p
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .as_deref()
    {
        Some("svg") => Ok(true),
        Some("png") => Ok(false),
        _ => Err(format!(
            "{}: the plot must end in .svg or .png",
            p.display()
        )),
    }
}

fn plot(s: &Search, front: &[Reported], out: &std::path::Path) -> Result<(), String> {
    use ortho3r_plot::chart::FrameStyle;
    use ortho3r_plot::front::{draw, FrontData};
    use plotters::prelude::*;
    let data = FrontData::new(&s.query, front, &s.evals, usize::MAX);
    let scene = data.scene(None, FrameStyle::PANEL.scaled(1.3));
    ortho3r_plot::register_system_font()?;
    std::fs::File::create(out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    let size = (820, 600);
    let e = |e: ortho3r_plot::PlotError| e.to_string();
    if plot_format(out)? {
        let root = SVGBackend::new(out, size).into_drawing_area();
        root.fill(&WHITE).map_err(|x| x.to_string())?;
        draw(&root, &scene).map_err(e)?;
        root.present()
            .map_err(|x| format!("cannot write {}: {x}", out.display()))
    } else {
        let root = BitMapBackend::new(out, size).into_drawing_area();
        root.fill(&WHITE).map_err(|x| x.to_string())?;
        draw(&root, &scene).map_err(e)?;
        root.present()
            .map_err(|x| format!("cannot write {}: {x}", out.display()))
    }
}
