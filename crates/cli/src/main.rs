//! `ortho3r`: the command-line face of ortho3r-core (SPEC §5).
//!
//! Errors go to stderr with exit status 2, never a panic trace.

mod batch;
mod commands;
mod figures;
mod paper;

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
    /// Batch mode: CSV rows from FILE or `-` (stdin).
    #[arg(long, value_name = "FILE")]
    csv: Option<String>,
}

impl Input {
    /// Runs the single-manipulator command `one`, or the batch of `kind`.
    fn run(
        self,
        kind: batch::Kind,
        one: fn(&[String], bool) -> Result<String, String>,
    ) -> Result<String, String> {
        match self.csv {
            Some(f) => batch::run(&f, kind),
            None => one(&self.params, self.json),
        }
    }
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
        name: String,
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
    },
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
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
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
        } => parse_size(&size)
            .and_then(|sz| figures::render(&name, &out, sz, r2, d3.zip(d4)))
            .map(|_| format!("wrote {}\n", out.display())),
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
        Err(e) => {
            eprintln!("ortho3r: {e}");
            ExitCode::from(2)
        }
    }
}
