//! `ortho3r figure NAME`: the paper's figures as SVG or PNG, drawn by
//! `ortho3r-plot` (the same code as the page's panels); this module only
//! computes the iso-value maps (with a progress bar) and picks the backend.

use clap::ValueEnum;
use indicatif::{ProgressBar, ProgressStyle};
use ortho3r_core::maps::{Grid, MapIndex, Progressive};
use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;
use ortho3r_plot::figures::{self, Figure};
use ortho3r_plot::raster::Background;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::io::IsTerminal;
use std::path::Path;

/// The figure names of the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FigureName {
    /// Joint space and section of (2, 1.5, 1), or of --d3 --d4 --r2.
    Fig2,
    /// Cusp surfaces C1–C4 and the five domains.
    Fig3,
    /// The seven curves and the nine topologies WTi(cusps, nodes).
    Fig4,
    /// Iso-values of mean K⁻¹.
    Fig6,
    /// Iso-values of max K⁻¹.
    Fig7,
    /// Iso-values of the 4-solution area ratio.
    Fig8,
}

impl From<FigureName> for Figure {
    fn from(f: FigureName) -> Figure {
        match f {
            FigureName::Fig2 => Figure::Fig2,
            FigureName::Fig3 => Figure::Fig3,
            FigureName::Fig4 => Figure::Fig4,
            FigureName::Fig6 => Figure::Fig6,
            FigureName::Fig7 => Figure::Fig7,
            FigureName::Fig8 => Figure::Fig8,
        }
    }
}

/// Output formats.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Format {
    Svg,
    Png,
}

/// Renders `figure` to `out` (`.svg` or `.png`); `pick` = `(d3, d4)` of
/// fig2's manipulator (default (2, 1.5)), with `r2`.
pub fn render(
    figure: Figure,
    out: &Path,
    size: (u32, u32),
    r2: f64,
    pick: Option<(f64, f64)>,
    twists: &crate::general::Twists,
) -> Result<(), String> {
    if !r2.is_finite() {
        return Err("r2 is not a finite number".into());
    }
    if !(0.0..=ortho3r_core::params::MAX_LENGTH).contains(&r2) {
        return Err(format!(
            "r2 = {} is outside the validated range [0, {}] (lengths in units of d2)",
            ortho3r_core::error::short(r2),
            ortho3r_core::params::MAX_LENGTH
        ));
    }
    if size.0 < 200 || size.1 < 150 || size.0 > 8000 || size.1 > 8000 {
        return Err(format!(
            "the size {}x{} is outside 200x150 … 8000x8000",
            size.0, size.1
        ));
    }
    let format = match out
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .as_deref()
    {
        Some("svg") => Format::Svg,
        Some("png") => Format::Png,
        _ => {
            return Err(format!(
                "{}: the output must end in .svg or .png",
                out.display()
            ))
        }
    };
    // the data first (a bad manipulator is refused before any file exists)
    let data = Data::compute(figure, r2, pick, twists)?;
    ortho3r_plot::register_system_font()?;
    // a file that cannot be written is said plainly before any drawing
    std::fs::File::create(out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    let e = |e: ortho3r_plot::PlotError| e.to_string();
    match format {
        Format::Svg => {
            let root = SVGBackend::new(out, size).into_drawing_area();
            draw(&root, figure, r2, &data, Format::Svg).map_err(e)?;
            root.present()
                .map_err(|x| format!("cannot write {}: {x}", out.display()))
        }
        Format::Png => {
            let root = BitMapBackend::new(out, size).into_drawing_area();
            draw(&root, figure, r2, &data, Format::Png).map_err(e)?;
            root.present()
                .map_err(|x| format!("cannot write {}: {x}", out.display()))
        }
    }
}

/// Side of the iso-value maps of fig6–fig8 (pixels of the parameter grid).
const MAP_SIZE: usize = 200;

/// What a figure is drawn from.
enum Data {
    Manipulator(Box<Analysis>),
    Robot(Box<ortho3r_plot::robot::RobotScene>),
    Plane,
    Map(MapIndex, Grid, Vec<f64>),
}

impl Data {
    fn compute(
        figure: Figure,
        r2: f64,
        pick: Option<(f64, f64)>,
        twists: &crate::general::Twists,
    ) -> Result<Data, String> {
        Ok(match figure {
            Figure::Fig2 => {
                let (d3, d4) = pick.unwrap_or((2.0, 1.5));
                let robot = twists.robot(d3, d4, r2)?;
                if robot.as_family().is_none() {
                    return Ok(Data::Robot(Box::new(ortho3r_plot::robot::RobotScene::of(
                        robot,
                    ))));
                }
                let man = Manipulator::new(d3, d4, r2).map_err(|e| e.to_string())?;
                Data::Manipulator(Box::new(Analysis::new(&man)))
            }
            Figure::Fig3 | Figure::Fig4 => Data::Plane,
            Figure::Fig6 | Figure::Fig7 | Figure::Fig8 => {
                let index = figure.map_index().expect("an iso-value figure");
                // full resolution for every index (the map is adaptive)
                let (grid, values) = compute_map(index, r2, MAP_SIZE, MAP_SIZE)?;
                Data::Map(index, grid, values)
            }
        })
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: Figure,
    r2: f64,
    data: &Data,
    format: Format,
) -> ortho3r_plot::PlotResult<()> {
    root.fill(&WHITE)
        .map_err(|e| ortho3r_plot::PlotError(e.to_string()))?;
    let bg = |cells: usize| match format {
        Format::Svg => Background::Cells(cells),
        Format::Png => Background::Pixels,
    };
    match data {
        Data::Manipulator(a) => match format {
            Format::Svg => figures::fig2(root, a, || Background::Cells(160)),
            Format::Png => figures::fig2(root, a, || Background::Pixels),
        },
        Data::Robot(s) => match format {
            Format::Svg => figures::fig2_robot(root, s, || Background::Cells(160)),
            Format::Png => figures::fig2_robot(root, s, || Background::Pixels),
        },
        Data::Plane => figures::plane(root, r2, figure == Figure::Fig4),
        Data::Map(index, grid, values) => {
            figures::iso(root, r2, *index, grid, values, bg(grid.h()))
        }
    }
}

/// Computes an iso-value map with rayon, adaptively and coarse first (see
/// [`Progressive`]), with a progress bar on a terminal.
pub fn compute_map(
    index: MapIndex,
    r2: f64,
    w: usize,
    h: usize,
) -> Result<(Grid, Vec<f64>), String> {
    let grid = Grid::new((0.05, 5.0), (0.05, 5.0), w, h).map_err(|e| e.to_string())?;
    let mut p = Progressive::new(grid, index, r2).map_err(|e| e.to_string())?;
    let total = (w * h) as u64;
    let bar = if std::io::stderr().is_terminal() {
        let b = ProgressBar::new(total);
        b.set_style(
            ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} ({eta})")
                .map_err(|e| e.to_string())?,
        );
        b.set_message(index.label());
        b
    } else {
        ProgressBar::hidden()
    };
    let cancel = std::sync::atomic::AtomicBool::new(false);
    p.run_parallel(&cancel, |done, _| bar.set_position(done as u64));
    bar.finish_and_clear();
    Ok((grid, p.values))
}
