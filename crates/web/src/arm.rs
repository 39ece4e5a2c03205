//! Panel `#arm`: the arm's postures in a simple 3-D projection.

use crate::canvas::clear;
use crate::plot::pe;
use ortho3r_core::kinematics::{arm_points, Joints};
use ortho3r_core::Manipulator;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

/// Oblique projection: azimuth 35°, elevation 25° (x right, z up).
pub fn project(p: [f64; 3]) -> (f64, f64) {
    let (sa, ca) = 35f64.to_radians().sin_cos();
    let (se, ce) = 25f64.to_radians().sin_cos();
    let x = ca * p[0] - sa * p[1];
    let depth = sa * p[0] + ca * p[1];
    (x, ce * p[2] + se * depth)
}

/// Colours of up to four postures.
pub const POSTURES: [RGBColor; 4] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
];

/// Draws the postures `qs` of `man` (all reach the same end point).
pub fn draw(
    canvas: &HtmlCanvasElement,
    man: &Manipulator,
    qs: &[Joints],
    caption: &str,
) -> Result<(), String> {
    clear(canvas)?;
    let r = man.rho_max() * 1.05;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("canvas backend")?;
    let root = backend.into_drawing_area();
    let (w, h) = root.dim_in_pixel();
    let aspect = w as f64 / h.max(1) as f64;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 13))
        .margin(8)
        .build_cartesian_2d(-r * aspect..r * aspect, -r..r)
        .map_err(pe)?;
    // axis 1 and the base
    let axis = [project([0.0, 0.0, -r]), project([0.0, 0.0, r])];
    chart
        .draw_series(LineSeries::new(
            axis,
            RGBColor(170, 170, 170).stroke_width(1),
        ))
        .map_err(pe)?;
    for (k, q) in qs.iter().enumerate() {
        let pts: Vec<(f64, f64)> = arm_points(man, *q).iter().map(|p| project(*p)).collect();
        let col = POSTURES[k % POSTURES.len()];
        chart
            .draw_series(LineSeries::new(pts.clone(), col.stroke_width(3)))
            .map_err(pe)?;
        chart
            .draw_series(
                pts.iter()
                    .map(|p| Circle::new(*p, 3, ShapeStyle::from(&BLACK).filled())),
            )
            .map_err(pe)?;
    }
    root.present().map_err(pe)?;
    Ok(())
}
