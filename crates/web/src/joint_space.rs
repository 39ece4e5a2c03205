//! Panel `#joint-space`: S1, S2 and the m = 0 lines on the (θ2, θ3) torus,
//! degrees at this edge, radians in the core.

use crate::canvas::clear;
use crate::palette::ASPECTS;
use crate::plot::{fill_area, frame, pe, svg_document, Target};
use crate::view::View;
use ortho3r_core::aspects::AspectMap;
use ortho3r_core::indices::kinv;
use ortho3r_core::singular::{axis2_lines, joint_polylines};
use ortho3r_core::Manipulator;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

/// Draws the torus of `man`; `max_at` is the configuration of max K⁻¹
/// (radians), `marks` are IK solutions to show (radians).
/// What the joint-space panel shows besides the curves.
pub struct Marks<'a> {
    /// Configuration of max K⁻¹ (radians).
    pub max_at: [f64; 2],
    /// IK solutions or the animated configuration (radians).
    pub marks: &'a [[f64; 2]],
    /// Animation path (radians, unwrapped).
    pub path: &'a [[f64; 2]],
    /// K⁻¹ heat map instead of aspects.
    pub heat: bool,
}

/// Draws the torus of `man` on its canvas.
pub fn draw(
    canvas: &HtmlCanvasElement,
    man: &Manipulator,
    aspects: &AspectMap,
    marks: &Marks,
) -> Result<View, String> {
    clear(canvas)?;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("canvas backend")?;
    let root = backend.into_drawing_area();
    draw_on(&root, &Target::Canvas(canvas), man, aspects, marks)
}

/// The joint-space panel as an SVG document.
pub fn svg(
    man: &Manipulator,
    aspects: &AspectMap,
    marks: &Marks,
    w: u32,
    h: u32,
) -> Result<String, String> {
    svg_document(w, h, |root| {
        draw_on(root, &Target::Vector { cells: 180 }, man, aspects, marks)
    })
}

/// Draws the torus on any plotters drawing area.
pub fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    target: &Target,
    man: &Manipulator,
    aspects: &AspectMap,
    m: &Marks,
) -> Result<View, String>
where
    DB::ErrorType: 'static,
{
    let (max_at, marks, path, heat) = (m.max_at, m.marks, m.path, m.heat);
    let r = (-180.0, 180.0);
    let (mut chart, view) = frame(root, r, r, "θ2 (deg)", "θ3 (deg)")?;
    fill_area(target, &mut chart, &view, |xs, ys| {
        let columns: Vec<Vec<(f64, usize)>> = xs
            .iter()
            .map(|t2| aspects.column(t2.to_radians()))
            .collect();
        let mut c = Vec::with_capacity(xs.len() * ys.len());
        for &t3d in ys {
            let t3 = t3d.to_radians();
            for (i, &t2d) in xs.iter().enumerate() {
                c.push(if heat {
                    crate::palette::viridis(kinv(man, t2d.to_radians(), t3))
                } else {
                    ASPECTS[AspectMap::label_in_column(&columns[i], t3) % ASPECTS.len()]
                });
            }
        }
        c
    })?;
    // branch 0 (extended arm) is the outer WS2 (blue), branch 1 the inner WS1 (red)
    let colors = [RGBColor(20, 60, 160), RGBColor(200, 30, 30)];
    for (b, color) in colors.iter().enumerate() {
        for line in joint_polylines(man, b, 720) {
            let pts: Vec<(f64, f64)> = line
                .iter()
                .map(|p| (p[0].to_degrees(), p[1].to_degrees().clamp(-180.0, 180.0)))
                .collect();
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .map_err(pe)?;
        }
    }
    for l in axis2_lines(man) {
        let d = l.to_degrees();
        let d = if d > 179.999 { 180.0 } else { d };
        chart
            .draw_series(LineSeries::new(
                [(-180.0, d), (180.0, d)],
                ShapeStyle::from(&RGBColor(0, 130, 0)).stroke_width(2),
            ))
            .map_err(pe)?;
    }
    chart
        .draw_series([Circle::new(
            (max_at[0].to_degrees(), max_at[1].to_degrees()),
            6,
            ShapeStyle::from(&BLACK).stroke_width(2),
        )])
        .map_err(pe)?;
    // animation path (unwrapped angles, folded back into the square)
    if path.len() > 1 {
        let fold = |v: f64| ortho3r_core::ik::wrap(v).to_degrees();
        let mut run: Vec<(f64, f64)> = Vec::new();
        for p in path {
            let q = (fold(p[0]), fold(p[1]));
            if let Some(l) = run.last() {
                if (l.0 - q.0).abs() > 180.0 || (l.1 - q.1).abs() > 180.0 {
                    chart
                        .draw_series(LineSeries::new(
                            std::mem::take(&mut run),
                            BLACK.stroke_width(1),
                        ))
                        .map_err(pe)?;
                }
            }
            run.push(q);
        }
        chart
            .draw_series(LineSeries::new(run, BLACK.stroke_width(1)))
            .map_err(pe)?;
    }
    chart
        .draw_series(marks.iter().map(|m| {
            Cross::new(
                (
                    ortho3r_core::ik::wrap(m[0]).to_degrees(),
                    ortho3r_core::ik::wrap(m[1]).to_degrees(),
                ),
                6,
                ShapeStyle::from(&BLACK).stroke_width(2),
            )
        }))
        .map_err(pe)?;
    root.present().map_err(pe)?;
    Ok(view)
}
