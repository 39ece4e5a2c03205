//! Joint stops drawn over the panels: in joint space the `(θ2, θ3)` box
//! (a veil over what lies outside it, its edges), in the section a veil
//! over the points that lose solutions to the stops and the images of the
//! stops' faces. The data come computed (`ortho3r_core::limits`); this
//! module only draws them, in the pixels of a panel's [`View`].

use crate::palette::{rgb, Rgb};
use crate::view::View;
use crate::{pe, PlotResult};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The stops' ink (faces, the box's edges).
pub const STOP: Rgb = (200, 80, 0);

/// The section's cells by what the stops take from them.
#[derive(Debug, Clone, PartialEq)]
pub struct Veil {
    /// ρ range of the grid.
    pub rho: (f64, f64),
    /// z range of the grid.
    pub z: (f64, f64),
    /// Cells along ρ.
    pub nr: usize,
    /// Cells along z.
    pub nz: usize,
    /// Per cell, row by row from the bottom: 0 nothing taken, 1 some
    /// solutions outside the stops, 2 every solution outside them.
    pub shade: Vec<u8>,
}

/// A pixel rectangle of the value rectangle, clamped to the plot area.
fn rect(view: &View, x: (f64, f64), y: (f64, f64)) -> Option<[(i32, i32); 2]> {
    let (a, b) = (view.to_pixel(x.0, y.1), view.to_pixel(x.1, y.0));
    let cx = |u: f64| (u.round() as i32).clamp(view.px.0, view.px.1);
    let cy = |v: f64| (v.round() as i32).clamp(view.py.0, view.py.1);
    let r = [(cx(a.0), cy(a.1)), (cx(b.0), cy(b.1))];
    (r[0].0 < r[1].0 && r[0].1 < r[1].1).then_some(r)
}

/// The section's veil: light where the stops take some solutions, dark
/// where they take all.
pub fn section_veil<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    view: &View,
    veil: &Veil,
) -> PlotResult<()> {
    let (dr, dz) = (
        (veil.rho.1 - veil.rho.0) / veil.nr as f64,
        (veil.z.1 - veil.z.0) / veil.nz as f64,
    );
    let light = RGBColor(90, 90, 90).mix(0.28).filled();
    let dark = RGBColor(40, 40, 40).mix(0.55).filled();
    let mut cells = Vec::new();
    for j in 0..veil.nz {
        for i in 0..veil.nr {
            let style = match veil.shade[j * veil.nr + i] {
                1 => light,
                2 => dark,
                _ => continue,
            };
            let x = (veil.rho.0 + dr * i as f64, veil.rho.0 + dr * (i + 1) as f64);
            let y = (veil.z.0 + dz * j as f64, veil.z.0 + dz * (j + 1) as f64);
            if let Some(r) = rect(view, x, y) {
                cells.push(Rectangle::new(r, style));
            }
        }
    }
    draw_all(root, cells)
}

/// Polylines of values (the images of the stops' faces) in the stops' ink,
/// cut where they leave the plot area.
pub fn lines<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    view: &View,
    polylines: &[Vec<[f64; 2]>],
    width: u32,
) -> PlotResult<()> {
    let style = rgb(STOP).stroke_width(width);
    for line in polylines {
        for run in crate::clip_polyline(line, view.x, view.y) {
            let px: Vec<(i32, i32)> = run
                .iter()
                .map(|&(x, y)| {
                    let (u, v) = view.to_pixel(x, y);
                    (u.round() as i32, v.round() as i32)
                })
                .collect();
            root.draw(&PathElement::new(px, style)).map_err(pe)?;
        }
    }
    Ok(())
}

/// Squares in the stops' ink at values `points` (where a path's branch
/// ends at a stop), `size` pixels across, inside the plot area only.
pub fn marks<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    view: &View,
    points: &[[f64; 2]],
    size: i32,
) -> PlotResult<()> {
    let h = size / 2;
    for p in points {
        if !((view.x.0..=view.x.1).contains(&p[0]) && (view.y.0..=view.y.1).contains(&p[1])) {
            continue;
        }
        let (u, v) = view.to_pixel(p[0], p[1]);
        let (u, v) = (u.round() as i32, v.round() as i32);
        root.draw(&Rectangle::new(
            [(u - h, v - h), (u + h, v + h)],
            rgb(STOP).filled(),
        ))
        .map_err(pe)?;
        root.draw(&Rectangle::new(
            [(u - h, v - h), (u + h, v + h)],
            BLACK.stroke_width(1),
        ))
        .map_err(pe)?;
    }
    Ok(())
}

/// Joint space in degrees: a veil over the `(θ2, θ3)` outside the box and
/// the box's edges. `box23`: θ2's and θ3's stops in degrees (`None`:
/// free), any representative (`[100, 300]` is drawn as `[100, 180]` and
/// `[−180, −60]`).
pub fn joint_box<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    view: &View,
    box23: [Option<(f64, f64)>; 2],
) -> PlotResult<()> {
    let pieces = |r: Option<(f64, f64)>| -> Vec<(f64, f64)> {
        match r {
            None => vec![(-180.0, 180.0)],
            Some((a, b)) => {
                let a0 = (a + 180.0).rem_euclid(360.0) - 180.0;
                let b0 = a0 + (b - a);
                if b0 <= 180.0 {
                    vec![(a0, b0)]
                } else {
                    vec![(a0, 180.0), (-180.0, b0 - 360.0)]
                }
            }
        }
    };
    let (p2, p3) = (pieces(box23[0]), pieces(box23[1]));
    // the complement of each joint's pieces within [−180, 180]
    let gaps = |p: &[(f64, f64)]| -> Vec<(f64, f64)> {
        let mut v = p.to_vec();
        v.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut out = Vec::new();
        let mut at = -180.0;
        for (a, b) in v {
            if a > at {
                out.push((at, a));
            }
            at = f64::max(at, b);
        }
        if at < 180.0 {
            out.push((at, 180.0));
        }
        out
    };
    let veil = RGBColor(60, 60, 60).mix(0.45).filled();
    let full = (-180.0, 180.0);
    let mut shapes = Vec::new();
    // outside θ2's stops (every θ3), then outside θ3's within θ2's
    for g in gaps(&p2) {
        shapes.extend(rect(view, g, full));
    }
    for a in &p2 {
        for g in gaps(&p3) {
            shapes.extend(rect(view, *a, g));
        }
    }
    draw_all(
        root,
        shapes
            .into_iter()
            .map(|r| Rectangle::new(r, veil))
            .collect(),
    )?;
    // the edges: only where a stop is (a range across ±180° has none at
    // the seam)
    let edge = rgb(STOP).stroke_width(2);
    let wrap = |v: f64| (v + 180.0).rem_euclid(360.0) - 180.0;
    let stops = |r: Option<(f64, f64)>| -> Vec<f64> {
        // a max stop at ±180° is drawn at the right edge
        r.map_or(Vec::new(), |(a, b)| {
            let hi = wrap(b);
            vec![wrap(a), if hi == -180.0 { 180.0 } else { hi }]
        })
    };
    let seg = |p: (f64, f64), q: (f64, f64)| {
        let (a, b) = (view.to_pixel(p.0, p.1), view.to_pixel(q.0, q.1));
        PathElement::new(
            vec![
                (a.0.round() as i32, a.1.round() as i32),
                (b.0.round() as i32, b.1.round() as i32),
            ],
            edge,
        )
    };
    for t2 in stops(box23[0]) {
        for b in &p3 {
            root.draw(&seg((t2, b.0), (t2, b.1))).map_err(pe)?;
        }
    }
    for t3 in stops(box23[1]) {
        for a in &p2 {
            root.draw(&seg((a.0, t3), (a.1, t3))).map_err(pe)?;
        }
    }
    Ok(())
}

/// Draws the rectangles, the error converted.
fn draw_all<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    shapes: Vec<Rectangle<(i32, i32)>>,
) -> PlotResult<()> {
    for s in shapes {
        root.draw(&s).map_err(pe)?;
    }
    Ok(())
}
