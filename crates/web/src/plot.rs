//! Plotting helpers shared by the panels.

use crate::view::View;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

/// Where a panel is drawn: on its canvas (backgrounds blitted as one
/// `ImageData`) or into a vector document (backgrounds as run-length
/// rectangles on a `cells`-row lattice).
pub enum Target<'a> {
    /// The page's canvas.
    Canvas(&'a HtmlCanvasElement),
    /// An SVG document.
    Vector {
        /// Rows of the background lattice.
        cells: usize,
    },
}

/// The chart type every panel uses.
pub type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The frame shared by the panels: 10 px margin, axis label areas of 36 px
/// (bottom) and 44 px (left), no grid, the axis descriptions; returns the
/// chart and the pixel↔value transform of its plot area.
pub fn frame<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: &str,
    y_desc: &str,
) -> Result<(Chart<'a, DB>, View), String>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(root)
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(44)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(pe)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(pe)?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let view = View {
        x,
        y,
        px: (xr.start, xr.end),
        py: (yr.start, yr.end),
    };
    Ok((chart, view))
}

/// Fills the plot area with `colors(xs, ys)` (row-major, `ys` from the top)
/// sampled at pixel centres (canvas) or on a coarse lattice merged into
/// horizontal runs (vector).
pub fn fill_area<DB: DrawingBackend>(
    target: &Target,
    chart: &mut Chart<DB>,
    view: &View,
    colors: impl Fn(&[f64], &[f64]) -> Vec<(u8, u8, u8)>,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (pw, ph) = view.size();
    let (w, h) = match target {
        Target::Canvas(_) => (pw, ph),
        Target::Vector { cells } => {
            let h = (*cells).max(2);
            (
                ((h as f64) * pw as f64 / ph.max(1) as f64).round().max(2.0) as usize,
                h,
            )
        }
    };
    let (x, y) = (view.x, view.y);
    let xs: Vec<f64> = (0..w)
        .map(|i| x.0 + (i as f64 + 0.5) * (x.1 - x.0) / w as f64)
        .collect();
    let ys: Vec<f64> = (0..h)
        .map(|j| y.1 - (j as f64 + 0.5) * (y.1 - y.0) / h as f64)
        .collect();
    let c = colors(&xs, &ys);
    match target {
        Target::Canvas(canvas) => {
            let buf = crate::canvas::raster(w, h, |i, j| c[j * w + i]);
            crate::canvas::blit(
                canvas,
                &crate::canvas::image_data(&buf, w, h)?,
                view.px.0,
                view.py.0,
            )
        }
        Target::Vector { .. } => {
            let (dx, dy) = ((x.1 - x.0) / w as f64, (y.1 - y.0) / h as f64);
            let mut rects = Vec::new();
            for j in 0..h {
                let mut i0 = 0;
                for i in 1..=w {
                    if i == w || c[j * w + i] != c[j * w + i0] {
                        let (r, g, b) = c[j * w + i0];
                        let top = y.1 - j as f64 * dy;
                        rects.push(Rectangle::new(
                            [(x.0 + i0 as f64 * dx, top), (x.0 + i as f64 * dx, top - dy)],
                            RGBColor(r, g, b).filled(),
                        ));
                        i0 = i;
                    }
                }
            }
            chart.draw_series(rects).map_err(pe)?;
            Ok(())
        }
    }
}

/// An SVG document of `w × h` pixels on a white background, drawn by `draw`
/// (the panels' own `draw_on`, so the export is the same picture).
pub fn svg_document(
    w: u32,
    h: u32,
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<View, String>,
) -> Result<String, String> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(pe)?;
        draw(&root)?;
        root.present().map_err(pe)?;
    }
    Ok(out)
}

/// Debug text of a plotters error.
pub fn pe<E: std::fmt::Debug>(e: E) -> String {
    format!("drawing failed: {e:?}")
}

/// Splits a polyline into the runs of points inside `[x0, x1] × [y0, y1]`.
pub fn clip_polyline(pts: &[[f64; 2]], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: &[f64; 2]| p[0] >= x.0 && p[0] <= x.1 && p[1] >= y.0 && p[1] <= y.1;
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for p in pts {
        if inside(p) {
            cur.push((p[0], p[1]));
        } else if !cur.is_empty() {
            if cur.len() > 1 {
                out.push(std::mem::take(&mut cur));
            }
            cur.clear();
        }
    }
    if cur.len() > 1 {
        out.push(cur);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_splits_runs() {
        let pts = [[0.0, 0.0], [1.0, 1.0], [5.0, 5.0], [1.0, 2.0], [2.0, 2.0]];
        let r = clip_polyline(&pts, (0.0, 3.0), (0.0, 3.0));
        assert_eq!(r.len(), 2);
        assert_eq!(r[0], vec![(0.0, 0.0), (1.0, 1.0)]);
    }
}
