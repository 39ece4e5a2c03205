//! `ortho3r`: the command-line face of ortho3r-core (docs/interfaces.md).
//!
//! Errors go to stderr with exit status 2, never a panic trace.

mod batch;
mod commands;
mod design;
mod figures;
mod general;
mod kind;
mod limits;
mod map;
mod paper;
mod path;

use clap::{Args, Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "ortho3r",
    version,
    about = "3R orthogonal manipulators: classification, inverse kinematics, performance indices"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

/// The input of `classify`, `indices` and `ik`: numbers on the command
/// line, or a CSV batch.
#[derive(Args)]
struct Input {
    /// The numbers (see the command's description).
    #[arg(allow_negative_numbers = true, num_args = 0..=6)]
    params: Vec<String>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Batch mode: CSV from FILE or `-` (stdin), with a header row
    /// (`d3,d4,r2`, or `d3,d4,r2,x,y,z` for ik).
    #[arg(long, value_name = "FILE", conflicts_with_all = ["json", "params"])]
    csv: Option<String>,
    /// The robot's twists and third offset (any 3R; absent: the family's).
    #[command(flatten)]
    twists: general::Twists,
    /// Joint stops T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX in degrees (a range
    /// of 360 or more, or an empty pair, is unlimited): the solutions, the
    /// posture changes, the indices within them (docs/cli.md).
    #[arg(
        long,
        value_name = "T1MIN:T1MAX,T2MIN:T2MAX,T3MIN:T3MAX",
        allow_hyphen_values = true
    )]
    limits: Option<String>,
}

/// The message of a closed output pipe (`ortho3r … | head`): not an error.
pub const BROKEN_PIPE: &str = "broken pipe";

impl Input {
    /// Runs the single-manipulator command `one`, or the batch of `kind`
    /// (which writes its output as it goes).
    fn run(
        self,
        kind: batch::Kind,
        one: fn(&[String], bool) -> Result<String, String>,
    ) -> Result<String, String> {
        if let Some(l) = &self.limits {
            if self.csv.is_some() {
                return Err(
                    "--limits applies to one robot on the command line, not to --csv".into(),
                );
            }
            return limits::run(kind, &self.params, self.json, &self.twists, l);
        }
        match (self.csv, self.twists.given()) {
            (Some(_), true) => Err(
                "--alpha2, --alpha3 and --r3 apply to one robot on the command line; \
                 in --csv give them as columns alpha2, alpha3, r3"
                    .into(),
            ),
            (Some(f), false) => batch::run(&f, kind).map(|()| String::new()),
            (None, true) => general::run(kind, &self.params, self.json, &self.twists),
            (None, false) => one(&self.params, self.json),
        }
    }
}

/// Rewrites negative numbers that clap would take for flags (`-1e-3`,
/// `-.5`, `-inf`) into a form it accepts as values (`-0.001`, `-0.5`,
/// `-1e999`), so that they reach the validation and get its message.
fn normalize_negative_numbers(
    args: impl Iterator<Item = std::ffi::OsString>,
) -> Vec<std::ffi::OsString> {
    args.map(|a| {
        let Some(s) = a.to_str() else { return a };
        let Some(rest) = s.strip_prefix('-') else {
            return a;
        };
        let numeric_start = rest.starts_with(|c: char| c.is_ascii_digit() || c == '.');
        let lower = rest.to_ascii_lowercase();
        if lower == "inf" || lower == "infinity" {
            return "-1e999".into();
        }
        if lower == "nan" {
            return "nan".into();
        }
        match s.parse::<f64>() {
            Ok(v) if numeric_start && v.is_finite() => format!("{v}").into(),
            _ => a,
        }
    })
    .collect()
}

#[derive(Subcommand)]
enum Cmd {
    /// Analytic class and computed geometry of a manipulator: D3 D4 R2
    /// (lengths in units of d2), or CSV rows `d3,d4,r2`.
    Classify(Input),
    /// Performance indices (K⁻¹ mean/max, workspace proportions): D3 D4 R2,
    /// or CSV rows `d3,d4,r2`.
    Indices(Input),
    /// Every inverse-kinematic solution of a point: D3 D4 R2 X Y Z, or CSV
    /// rows `d3,d4,r2,x,y,z`.
    Ik(Input),
    /// Renders one of the paper's figures (fig2, fig3, fig4, fig6, fig7, fig8).
    Figure {
        /// Figure name.
        #[arg(value_enum)]
        name: figures::FigureName,
        /// Output file, `.svg` or `.png`.
        #[arg(long)]
        out: std::path::PathBuf,
        /// r2 of the parameter-plane figures.
        #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
        r2: f64,
        /// Size in pixels, `WxH`.
        #[arg(long, default_value = "900x700")]
        size: String,
        /// d3 of fig2's manipulator (with --d4; default 2).
        #[arg(long, requires = "d4", allow_negative_numbers = true)]
        d3: Option<f64>,
        /// d4 of fig2's manipulator (with --d3; default 1.5).
        #[arg(long, requires = "d3", allow_negative_numbers = true)]
        d4: Option<f64>,
        /// fig2 of any 3R robot: its twists and third offset.
        #[command(flatten)]
        twists: general::Twists,
    },
    /// The Pareto front of 1–3 objectives under constraints, over a box of
    /// (d3, d4, r2): `--maximize kinv_mean,prop4` by default.
    Design(design::DesignArgs),
    /// Follows every inverse-kinematic branch along a path: D3 D4 R2 and
    /// `--csv FILE|-` (header x,y,z), `--circle RHO,Z,RADIUS` or
    /// `--line RHO0,Z0,RHO1,Z1`; CSV rows per waypoint and branch, or
    /// `--json` for the summary (branches, loop permutation, verdict).
    Path(path::PathArgs),
    /// The classes of robots over any two parameters (`--x NAME:MIN:MAX
    /// --y NAME:MIN:MAX`, NAME one of d3, d4, r2, r3, alpha2, alpha3):
    /// `--csv` rows per cell, `--json` with the traced boundaries, or
    /// `--plot FILE`.
    Map(map::MapArgs),
    /// Prints every number the paper gives next to ours, with the difference.
    Paper {
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or(format!("size \"{s}\" must be WxH"))?;
    let p = |v: &str| {
        v.trim()
            .parse::<u32>()
            .map_err(|_| format!("size \"{s}\" must be WxH"))
    };
    Ok((p(w)?, p(h)?))
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse_from(normalize_negative_numbers(std::env::args_os())) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
            }
            // one sentence, like every other error
            let text = e.render().to_string();
            let mut lines = text.lines();
            let first = lines.next().unwrap_or("").trim();
            let mut first = first.strip_prefix("error: ").unwrap_or(first).to_string();
            // "the following required arguments were not provided:" names
            // them on the next, indented lines
            if first.ends_with(':') {
                let named: Vec<&str> = lines
                    .take_while(|l| l.starts_with(' '))
                    .map(str::trim)
                    .collect();
                first = format!("{} {}", first, named.join(", "));
            }
            eprintln!("ortho3r: {first} (see ortho3r --help)");
            return ExitCode::from(2);
        }
    };
    let res = match cli.cmd {
        Cmd::Classify(i) => i.run(batch::Kind::Classify, commands::classify),
        Cmd::Indices(i) => i.run(batch::Kind::Indices, commands::indices),
        Cmd::Ik(i) => i.run(batch::Kind::Ik, commands::ik),
        Cmd::Figure {
            name,
            out,
            r2,
            size,
            d3,
            d4,
            twists,
        } => if name != figures::FigureName::Fig2
            && (d3.is_some() || d4.is_some() || twists.given())
        {
            Err("--d3, --d4 and the twists choose the robot of fig2 only".to_string())
        } else {
            parse_size(&size)
        }
        .and_then(|sz| figures::render(name.into(), &out, sz, r2, d3.zip(d4), &twists))
        .map(|_| format!("wrote {}\n", out.display())),
        Cmd::Design(a) => design::run(a),
        Cmd::Path(a) => path::run(a),
        Cmd::Map(a) => map::run(a),
        Cmd::Paper { json } => Ok(paper::table(json)),
    };
    match res {
        Ok(out) => {
            // a closed pipe (`ortho3r … | head`) is not an error worth a trace
            use std::io::Write;
            let mut so = std::io::stdout().lock();
            match so.write_all(out.as_bytes()).and_then(|_| so.flush()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("ortho3r: writing the output failed: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Err(e) if e == BROKEN_PIPE => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("ortho3r: {e}");
            ExitCode::from(2)
        }
    }
}
