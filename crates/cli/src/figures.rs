//! `ortho3r figure NAME`: the paper's figures as SVG or PNG (plotters).
//!
//! | name | content |
//! |---|---|
//! | fig2 | joint-space branches S1, S2 and workspace section of (2, 1.5, 1), or of `--d3 --d4 --r2` |
//! | fig3 | cusp surfaces C1–C4 and the five domains (0, 4, 2, 4, 0 cusps) |
//! | fig4 | the seven curves and the nine topologies `WTi(cusps, nodes)` |
//! | fig6 | iso-values of mean K⁻¹ over (d3, d4) with the classification curves |
//! | fig7 | iso-values of max K⁻¹ |
//! | fig8 | iso-values of the 4-solution area ratio (prop4) |

use indicatif::{ProgressBar, ProgressStyle};
use ortho3r_core::classify::{domain, Topology};
use ortho3r_core::maps::{
    classification_map, iso_segments, label_points, Grid, MapIndex, Progressive,
};
use ortho3r_core::singular::{axis2_lines, joint_polylines};
use ortho3r_core::surfaces::Surface;
use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::io::IsTerminal;
use std::path::Path;

/// The figure names.
pub const NAMES: [&str; 6] = ["fig2", "fig3", "fig4", "fig6", "fig7", "fig8"];

type R = Result<(), String>;

fn pe<E: std::fmt::Display>(e: E) -> String {
    format!("drawing the figure failed: {e}")
}

/// Registers a TrueType font for text (plotters' `ab_glyph` backend needs
/// one): the first of the usual Debian paths, or `ORTHO3R_FONT`.
fn register_font() -> R {
    let mut candidates: Vec<String> = std::env::var("ORTHO3R_FONT").into_iter().collect();
    candidates.extend(
        [
            "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
            "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
            "/usr/share/fonts/truetype/freefont/FreeSans.ttf",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    for c in candidates {
        if let Ok(bytes) = std::fs::read(&c) {
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                return Ok(());
            }
        }
    }
    Err("no TrueType font found (install fonts-dejavu-core or set ORTHO3R_FONT)".into())
}

/// Renders figure `name` to `out` (`.svg` or `.png`).
/// `pick` = `(d3, d4)` of fig2's manipulator (default (2, 1.5)), with `r2`.
pub fn render(name: &str, out: &Path, size: (u32, u32), r2: f64, pick: Option<(f64, f64)>) -> R {
    if !NAMES.contains(&name) {
        return Err(format!(
            "unknown figure {name}; one of {}",
            NAMES.join(", ")
        ));
    }
    if !(0.0..=1e3).contains(&r2) {
        return Err(format!("r2 = {r2} must be in [0, 1000]"));
    }
    if size.0 < 200 || size.1 < 150 || size.0 > 8000 || size.1 > 8000 {
        return Err(format!(
            "size {}x{} outside 200x150 ..= 8000x8000",
            size.0, size.1
        ));
    }
    register_font()?;
    let ext = out
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    if ext == "svg" || ext == "png" {
        // a file that cannot be written is said plainly before any drawing
        std::fs::File::create(out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    }
    match ext.as_str() {
        "svg" => {
            let root = SVGBackend::new(out, size).into_drawing_area();
            draw(name, &root, r2, pick)?;
            root.present().map_err(pe)
        }
        "png" => {
            let root = BitMapBackend::new(out, size).into_drawing_area();
            draw(name, &root, r2, pick)?;
            root.present().map_err(pe)
        }
        _ => Err(format!(
            "{}: the output must end in .svg or .png",
            out.display()
        )),
    }
}

fn draw<DB: DrawingBackend>(
    name: &str,
    root: &DrawingArea<DB, Shift>,
    r2: f64,
    pick: Option<(f64, f64)>,
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(pe)?;
    match name {
        "fig2" => {
            let (d3, d4) = pick.unwrap_or((2.0, 1.5));
            fig2(
                root,
                Manipulator::new(d3, d4, r2).map_err(|e| e.to_string())?,
            )
        }
        "fig3" => plane(root, r2, false),
        "fig4" => plane(root, r2, true),
        "fig6" => iso(root, r2, MapIndex::KinvMean),
        "fig7" => iso(root, r2, MapIndex::KinvMax),
        _ => iso(root, r2, MapIndex::Prop4),
    }
}

fn fig2<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, man: Manipulator) -> R
where
    DB::ErrorType: 'static,
{
    let (left, right) = root.split_horizontally(root.dim_in_pixel().0 / 2);
    let mut c = ChartBuilder::on(&left)
        .caption(
            format!("joint space ({}, {}, {})", man.d3, man.d4, man.r2),
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(48)
        .build_cartesian_2d(-180.0..180.0, -180.0..180.0)
        .map_err(pe)?;
    c.configure_mesh()
        .disable_mesh()
        .x_desc("θ2 (deg)")
        .y_desc("θ3 (deg)")
        .draw()
        .map_err(pe)?;
    // branch 0 (extended arm) is the outer S2/WS2, branch 1 the inner S1/WS1
    const COLORS: [RGBColor; 2] = [BLUE, RED];
    for (b, col) in COLORS.iter().enumerate() {
        for (k, line) in joint_polylines(&man, b, 720).into_iter().enumerate() {
            let series = c
                .draw_series(LineSeries::new(
                    line.iter()
                        .map(|p| (p[0].to_degrees(), p[1].to_degrees().clamp(-180.0, 180.0))),
                    col.stroke_width(2),
                ))
                .map_err(pe)?;
            if k == 0 {
                series
                    .label(if b == 0 { "S2" } else { "S1" })
                    .legend(move |(x, y)| {
                        PathElement::new([(x, y), (x + 16, y)], col.stroke_width(2))
                    });
            }
        }
    }
    for l in axis2_lines(&man) {
        let d = l.to_degrees();
        c.draw_series(LineSeries::new(
            [(-180.0, d), (180.0, d)],
            GREEN.stroke_width(2),
        ))
        .map_err(pe)?;
    }
    c.configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()
        .map_err(pe)?;
    let a = Analysis::new(&man);
    let rm = man.rho_max();
    let mut s = ChartBuilder::on(&right)
        .caption("workspace section (ρ, z)", ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(48)
        .build_cartesian_2d(0.0..1.05 * rm, -1.05 * rm..1.05 * rm)
        .map_err(pe)?;
    s.configure_mesh()
        .disable_mesh()
        .x_desc("ρ")
        .y_desc("z")
        .draw()
        .map_err(pe)?;
    for (b, col) in COLORS.iter().enumerate() {
        s.draw_series(LineSeries::new(
            a.curves[b].points.iter().map(|p| (p[0], p[1])),
            col.stroke_width(2),
        ))
        .map_err(pe)?
        .label(if b == 0 { "WS2" } else { "WS1" })
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], col.stroke_width(2)));
    }
    s.draw_series(
        a.cusps
            .iter()
            .map(|c| TriangleMarker::new((c.point[0], c.point[1]), 6, BLACK.filled())),
    )
    .map_err(pe)?
    .label("cusps")
    .legend(|(x, y)| TriangleMarker::new((x + 8, y), 5, BLACK.filled()));
    s.configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()
        .map_err(pe)?;
    Ok(())
}

const WINDOW: ((f64, f64), (f64, f64)) = ((0.0, 5.0), (0.0, 5.0));

fn curves<DB: DrawingBackend, CT>(c: &mut ChartContext<DB, CT>, r2: f64, nodes_too: bool) -> R
where
    DB::ErrorType: 'static,
    CT: CoordTranslate<From = (f64, f64)>,
{
    for s in Surface::ALL {
        if !nodes_too && !s.is_cusp() {
            continue;
        }
        let style = if s.is_cusp() {
            BLACK.stroke_width(2)
        } else {
            RGBColor(80, 80, 80).stroke_width(1)
        };
        for line in s.sample(r2, 1e-3, WINDOW.0 .1, 500) {
            let pts: Vec<(f64, f64)> = line
                .iter()
                .filter(|p| p[1] <= WINDOW.1 .1 && p[1] >= 0.0)
                .map(|p| (p[0], p[1]))
                .collect();
            if pts.len() < 2 {
                continue;
            }
            let k = ((pts.len() - 1) as f64 * s.label_fraction()) as usize;
            let last = (pts[k].0 + 0.04, pts[k].1 - 0.04);
            c.draw_series(LineSeries::new(pts, style)).map_err(pe)?;
            c.draw_series([Text::new(s.label(), last, ("sans-serif", 14))])
                .map_err(pe)?;
        }
    }
    Ok(())
}

/// The (d3, d4) chart of the parameter-plane figures, over [`WINDOW`].
fn plane_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: String,
) -> Result<ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, String>
where
    DB::ErrorType: 'static,
{
    let mut c = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 20))
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(48)
        .build_cartesian_2d(WINDOW.0 .0..WINDOW.0 .1, WINDOW.1 .0..WINDOW.1 .1)
        .map_err(pe)?;
    c.configure_mesh()
        .disable_mesh()
        .x_desc("d3")
        .y_desc("d4")
        .draw()
        .map_err(pe)?;
    Ok(c)
}

fn plane<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, r2: f64, topologies: bool) -> R
where
    DB::ErrorType: 'static,
{
    let title = if topologies {
        format!("the nine workspace topologies, r2 = {r2}")
    } else {
        format!("cusp surfaces and the five domains, r2 = {r2}")
    };
    let mut c = plane_chart(root, title)?;
    curves(&mut c, r2, topologies)?;
    let grid = Grid::new(WINDOW.0, WINDOW.1, 250, 250).map_err(|e| e.to_string())?;
    let classes = classification_map(&grid, r2);
    if topologies {
        for (t, x, y) in label_points(&grid, &classes) {
            let (cu, no) = t.cusps_nodes();
            c.draw_series([Text::new(
                format!("{}({cu},{no})", t.label()),
                (x - 0.2, y),
                ("sans-serif", 14),
            )])
            .map_err(pe)?;
        }
    } else {
        // one label per domain at its deepest point
        let doms: Vec<Option<Topology>> = (0..grid.w * grid.h)
            .map(|k| {
                let (x, y) = grid.at(k % grid.w, k / grid.w);
                if x <= 0.0 || y <= 0.0 {
                    return None;
                }
                // encode the domain in a representative topology
                Some(match domain(x, y, r2) {
                    1 => Topology::WT1,
                    2 => Topology::WT2,
                    3 => Topology::WT5,
                    4 => Topology::WT7,
                    _ => Topology::WT8,
                })
            })
            .collect();
        for (t, x, y) in label_points(&grid, &doms) {
            let cusps = t.cusps_nodes().0;
            c.draw_series([Text::new(
                format!("domain {} ({cusps} cusps)", t.domain()),
                (x - 0.35, y),
                ("sans-serif", 14),
            )])
            .map_err(pe)?;
        }
    }
    Ok(())
}

/// Computes an iso-value map with rayon, coarse first, with a progress bar
/// on a terminal.
pub fn compute_map(
    index: MapIndex,
    r2: f64,
    w: usize,
    h: usize,
) -> Result<(Grid, Vec<f64>), String> {
    let grid = Grid::new((0.05, 5.0), (0.05, 5.0), w, h).map_err(|e| e.to_string())?;
    let mut p = Progressive::new(grid, index, r2).map_err(|e| e.to_string())?;
    let total = p.pending().len() as u64;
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

fn viridis(t: f64) -> RGBColor {
    let [r, g, b] = ortho3r_core::maps::viridis(t);
    RGBColor(r, g, b)
}

fn iso<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, r2: f64, index: MapIndex) -> R
where
    DB::ErrorType: 'static,
{
    let n = match index {
        MapIndex::Prop4 => 72,
        _ => 120,
    };
    let (grid, vals) = compute_map(index, r2, n, n)?;
    let finite: Vec<f64> = vals.iter().copied().filter(|v| v.is_finite()).collect();
    let vmax = finite.iter().copied().fold(0.0f64, f64::max).max(1e-9);
    let (main, bar) = root.split_horizontally(root.dim_in_pixel().0 * 88 / 100);
    let mut c = plane_chart(&main, format!("iso-values of {}, r2 = {r2}", index.label()))?;
    let dx = (grid.d3_max - grid.d3_min) / grid.w as f64;
    let dy = (grid.d4_max - grid.d4_min) / grid.h as f64;
    c.draw_series((0..grid.w * grid.h).filter_map(|k| {
        let v = vals[k];
        if !v.is_finite() {
            return None;
        }
        let (x, y) = grid.at(k % grid.w, k / grid.w);
        Some(Rectangle::new(
            [(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)],
            viridis(v / vmax).filled(),
        ))
    }))
    .map_err(pe)?;
    curves(&mut c, r2, true)?;
    let step = if vmax > 0.5 { 0.1 } else { 0.05 };
    let mut level = step;
    while level < vmax {
        let segs = iso_segments(&grid, &vals, level);
        c.draw_series(
            segs.iter()
                .map(|s| PathElement::new(vec![s[0], s[1]], WHITE.stroke_width(1))),
        )
        .map_err(pe)?;
        // label the iso-line at its segment nearest to the middle of the map
        if let Some(s) = segs.iter().min_by(|a, b| {
            let d = |p: &(f64, f64)| (p.0 - 3.5).powi(2) + (p.1 - 2.5).powi(2);
            d(&a[0]).total_cmp(&d(&b[0]))
        }) {
            c.draw_series([Text::new(
                format!("{level:.2}"),
                s[0],
                ("sans-serif", 12).into_font().color(&WHITE),
            )])
            .map_err(pe)?;
        }
        level += step;
    }
    // colour scale
    let mut b = ChartBuilder::on(&bar)
        .margin_top(50)
        .margin_bottom(50)
        .y_label_area_size(40)
        .build_cartesian_2d(0.0..1.0, 0.0..vmax)
        .map_err(pe)?;
    b.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .draw()
        .map_err(pe)?;
    b.draw_series((0..100).map(|k| {
        let v0 = vmax * k as f64 / 100.0;
        let v1 = vmax * (k + 1) as f64 / 100.0;
        Rectangle::new([(0.0, v0), (1.0, v1)], viridis(v0 / vmax).filled())
    }))
    .map_err(pe)?;
    Ok(())
}
