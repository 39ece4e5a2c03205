//! Panel `#section`: the (ρ, z) half-section with WS1, WS2, cusps, nodes and
//! regions shaded by their number of inverse solutions.

use crate::canvas::clear;
use crate::palette::count_fill;
use crate::plot::{clip_polyline, fill_area, frame, pe, svg_document, Target};
use crate::view::View;
use ortho3r_core::topology::Analysis;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

/// Draws the section of `a` on its canvas; `picked` is a clicked section
/// point, `trail` an end-point trajectory (posture-change animation).
pub fn draw(
    canvas: &HtmlCanvasElement,
    a: &Analysis,
    picked: Option<(f64, f64)>,
    trail: &[[f64; 2]],
) -> Result<View, String> {
    clear(canvas)?;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("canvas backend")?;
    let root = backend.into_drawing_area();
    draw_on(&root, &Target::Canvas(canvas), a, picked, trail)
}

/// The section as an SVG document of `w × h` pixels.
pub fn svg(a: &Analysis, w: u32, h: u32, picked: Option<(f64, f64)>) -> Result<String, String> {
    svg_document(w, h, |root| {
        draw_on(root, &Target::Vector { cells: 240 }, a, picked, &[])
    })
}

/// Draws the section on any plotters drawing area.
pub fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    target: &Target,
    a: &Analysis,
    picked: Option<(f64, f64)>,
    trail: &[[f64; 2]],
) -> Result<View, String>
where
    DB::ErrorType: 'static,
{
    let rm = a.manipulator.rho_max();
    let (x, y) = ((0.0, 1.08 * rm), (-1.08 * rm, 1.08 * rm));
    let (mut chart, view) = frame(root, x, y, "ρ / d2", "z / d2")?;
    fill_area(target, &mut chart, &view, |xs, ys| {
        let mut c = Vec::with_capacity(xs.len() * ys.len());
        for &z in ys {
            let row = a.sweep.intervals_at(z);
            c.extend(xs.iter().map(|&rho| {
                let n = row
                    .iter()
                    .find(|(l, r, _)| rho >= *l && rho < *r)
                    .map(|t| t.2)
                    .unwrap_or(0);
                count_fill(n)
            }));
        }
        c
    })?;
    // ρmax circle
    let circle: Vec<[f64; 2]> = (0..=180)
        .map(|k| {
            let t = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / 180.0;
            [rm * t.cos(), rm * t.sin()]
        })
        .collect();
    for piece in clip_polyline(&circle, x, y) {
        chart
            .draw_series(LineSeries::new(piece, RGBColor(150, 150, 150)))
            .map_err(pe)?;
    }
    // branch 0 (extended arm) is the outer WS2 (blue), branch 1 the inner WS1 (red)
    let colors = [RGBColor(20, 60, 160), RGBColor(200, 30, 30)];
    for (b, c) in a.curves.iter().enumerate() {
        for piece in clip_polyline(&c.points, x, y) {
            chart
                .draw_series(LineSeries::new(piece, colors[b].stroke_width(2)))
                .map_err(pe)?;
        }
    }
    chart
        .draw_series(a.cusps.iter().map(|c| {
            TriangleMarker::new(
                (c.point[0], c.point[1]),
                6,
                ShapeStyle::from(&BLACK).filled(),
            )
        }))
        .map_err(pe)?;
    chart
        .draw_series(a.nodes.iter().map(|n| {
            Circle::new(
                (n.point[0], n.point[1]),
                5,
                ShapeStyle::from(&RGBColor(230, 120, 0)).filled(),
            )
        }))
        .map_err(pe)?;
    if trail.len() > 1 {
        chart
            .draw_series(LineSeries::new(
                trail.iter().map(|p| (p[0], p[1])),
                RGBColor(0, 0, 0).stroke_width(1),
            ))
            .map_err(pe)?;
    }
    if let Some(p) = picked {
        chart
            .draw_series([Cross::new(p, 6, ShapeStyle::from(&BLACK).stroke_width(2))])
            .map_err(pe)?;
    }
    root.present().map_err(pe)?;
    Ok(view)
}
