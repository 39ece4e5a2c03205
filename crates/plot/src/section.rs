//! The workspace half-section `(ρ, z)`: regions shaded by their number of
//! inverse solutions, WS1 and WS2, cusps ▲, nodes ●, the ρmax circle, a
//! picked point and an end-point trail.

use crate::chart::{frame, FrameStyle};
use crate::palette::{self, rgb};
use crate::raster::{lattice, paint, Background, Raster};
use crate::view::View;
use crate::{clip_polyline, pe, PlotResult};
use ortho3r_core::singular::Branch;
use ortho3r_core::topology::Analysis;
use plotters::coord::Shift;
use plotters::prelude::*;

/// What the panel shows.
#[derive(Debug, Clone, Copy)]
pub struct SectionScene<'a> {
    /// The manipulator's analysis.
    pub analysis: &'a Analysis,
    /// A picked section point `(ρ, z)`, drawn as ×.
    pub picked: Option<(f64, f64)>,
    /// An end-point trail (the posture-change animation, a path).
    pub trail: &'a [[f64; 2]],
    /// A task disc `(ρ, z, radius)` of a design study, drawn as a circle.
    pub disc: Option<(f64, f64, f64)>,
    /// The path of the path lab.
    pub path: PathMarks<'a>,
    /// The window `(ρ range, z range)` shown (`None`: [`ranges`]).
    pub window: Option<((f64, f64), (f64, f64))>,
    /// Frame sizes.
    pub style: FrameStyle,
}

/// A path drawn on the section: its line (the waypoints), the vertices a
/// person placed (squares, the first one larger), where branches end (✕)
/// and where new ones are born (○).
#[derive(Debug, Clone, Copy, Default)]
pub struct PathMarks<'a> {
    /// The waypoints `[ρ, z]`.
    pub line: &'a [[f64; 2]],
    /// Editable vertices `[ρ, z]`.
    pub vertices: &'a [[f64; 2]],
    /// Points where a branch meets a singularity.
    pub ends: &'a [[f64; 2]],
    /// Points where a branch is born.
    pub births: &'a [[f64; 2]],
}

impl<'a> SectionScene<'a> {
    /// The section alone.
    pub fn of(analysis: &'a Analysis) -> SectionScene<'a> {
        SectionScene {
            analysis,
            picked: None,
            trail: &[],
            disc: None,
            path: PathMarks::default(),
            window: None,
            style: FrameStyle::PANEL,
        }
    }
}

/// The value ranges of the panel: `ρ ∈ [0, 1.08·ρmax]`, `z` symmetric.
pub fn ranges(a: &Analysis) -> ((f64, f64), (f64, f64)) {
    let rm = a.manipulator.rho_max();
    ((0.0, 1.08 * rm), (-1.08 * rm, 1.08 * rm))
}

/// The ranges widened so that one unit of ρ and of z take the same number
/// of pixels in the plot area of a `dims` panel (circles stay round): the
/// axis with room to spare grows (ρ to the right, z symmetrically).
pub fn equal_scale(
    (x, y): ((f64, f64), (f64, f64)),
    dims: (u32, u32),
    style: FrameStyle,
) -> ((f64, f64), (f64, f64)) {
    let pw = dims.0 as f64 - 2.0 * style.margin as f64 - style.y_label_area as f64;
    let ph = dims.1 as f64 - 2.0 * style.margin as f64 - style.x_label_area as f64;
    if pw <= 0.0 || ph <= 0.0 {
        return (x, y);
    }
    let (wx, wy) = (x.1 - x.0, y.1 - y.0);
    if wx / pw > wy / ph {
        // ρ needs more units per pixel: z grows
        let half = 0.5 * wx / pw * ph;
        let c = 0.5 * (y.0 + y.1);
        (x, (c - half, c + half))
    } else {
        // z needs more: ρ grows to the right
        ((x.0, x.0 + wy / ph * pw), y)
    }
}

/// Draws the section's cusps ▲ and nodes ● (`[ρ, z]`), the family's and
/// any robot's alike.
pub(crate) fn features<DB: DrawingBackend>(
    chart: &mut crate::chart::Chart<DB>,
    cusps: impl IntoIterator<Item = [f64; 2]>,
    nodes: impl IntoIterator<Item = [f64; 2]>,
) -> PlotResult<()> {
    chart
        .draw_series(cusps.into_iter().map(|p| {
            TriangleMarker::new(
                (p[0], p[1]),
                6,
                ShapeStyle::from(&rgb(palette::CUSP)).filled(),
            )
        }))
        .map_err(pe)?;
    chart
        .draw_series(nodes.into_iter().map(|p| {
            Circle::new(
                (p[0], p[1]),
                5,
                ShapeStyle::from(&rgb(palette::NODE)).filled(),
            )
        }))
        .map_err(pe)?;
    Ok(())
}

/// Draws the posture change's end-point trail (`[ρ, z]`), any robot's.
pub(crate) fn trail_line<DB: DrawingBackend>(
    chart: &mut crate::chart::Chart<DB>,
    trail: &[[f64; 2]],
) -> PlotResult<()> {
    if trail.len() > 1 {
        chart
            .draw_series(LineSeries::new(
                trail.iter().map(|p| (p[0], p[1])),
                rgb(palette::INK).stroke_width(1),
            ))
            .map_err(pe)?;
    }
    Ok(())
}

/// Draws the path lab's marks (clipped to the window `x × y`), any robot's.
pub(crate) fn path_marks<DB: DrawingBackend>(
    chart: &mut crate::chart::Chart<DB>,
    pm: &PathMarks,
    x: (f64, f64),
    y: (f64, f64),
) -> PlotResult<()> {
    let ink = rgb(palette::PATH);
    if pm.line.len() > 1 {
        for piece in clip_polyline(pm.line, x, y) {
            chart
                .draw_series(LineSeries::new(piece, ink.stroke_width(2)))
                .map_err(pe)?;
        }
    }
    chart
        .draw_series(pm.vertices.iter().enumerate().map(|(k, v)| {
            let r = if k == 0 { 5 } else { 3 };
            EmptyElement::at((v[0], v[1]))
                + Rectangle::new([(-r, -r), (r, r)], ShapeStyle::from(&ink).filled())
        }))
        .map_err(pe)?;
    chart
        .draw_series(
            pm.ends
                .iter()
                .map(|p| Cross::new((p[0], p[1]), 5, ShapeStyle::from(&BLACK).stroke_width(2))),
        )
        .map_err(pe)?;
    chart
        .draw_series(
            pm.births
                .iter()
                .map(|p| Circle::new((p[0], p[1]), 5, ShapeStyle::from(&BLACK).stroke_width(2))),
        )
        .map_err(pe)?;
    Ok(())
}

/// Draws the panel on `root`; returns the transform of its plot area.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &SectionScene,
    mut bg: Background,
) -> PlotResult<View> {
    let a = scene.analysis;
    let rm = a.manipulator.rho_max();
    let (x, y) = scene
        .window
        .unwrap_or_else(|| equal_scale(ranges(a), root.dim_in_pixel(), scene.style));
    let (mut chart, view) = frame(root, x, y, ("ρ / d2", "z / d2"), scene.style)?;
    let (w, h) = lattice(&bg, &view);
    let regions = Raster::sample(w, h, x, y, |xs, ys| {
        let mut c = Vec::with_capacity(xs.len() * ys.len());
        // every row at once (each curve solved from its root on the row
        // above); along a row ρ grows, and so does the interval
        for row in a.sweep.rows(ys) {
            let mut k = 0;
            c.extend(xs.iter().map(|&rho| {
                while k < row.len() && rho >= row[k].1 {
                    k += 1;
                }
                let n = row.get(k).filter(|t| rho >= t.0).map_or(0, |t| t.2);
                palette::solutions(n)
            }));
        }
        c
    });
    paint(&mut bg, &mut chart, &view, &regions)?;
    let circle: Vec<[f64; 2]> = (0..=180)
        .map(|k| {
            let t = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / 180.0;
            [rm * t.cos(), rm * t.sin()]
        })
        .collect();
    for piece in clip_polyline(&circle, x, y) {
        chart
            .draw_series(LineSeries::new(piece, rgb(palette::GUIDE)))
            .map_err(pe)?;
    }
    for b in Branch::ALL {
        let c = &a.curves[b.index()];
        for piece in clip_polyline(&c.points, x, y) {
            chart
                .draw_series(LineSeries::new(
                    piece,
                    rgb(palette::branch(b)).stroke_width(2),
                ))
                .map_err(pe)?;
        }
    }
    features(
        &mut chart,
        a.cusps.iter().map(|c| c.point),
        a.nodes.iter().map(|n| n.point),
    )?;
    trail_line(&mut chart, scene.trail)?;
    if let Some((rho, z, r)) = scene.disc {
        let circle: Vec<[f64; 2]> = (0..=96)
            .map(|k| {
                let t = 2.0 * std::f64::consts::PI * k as f64 / 96.0;
                [rho + r * t.cos(), z + r * t.sin()]
            })
            .collect();
        for piece in clip_polyline(&circle, x, y) {
            chart
                .draw_series(LineSeries::new(piece, rgb(palette::TASK).stroke_width(2)))
                .map_err(pe)?;
        }
        chart
            .draw_series([Cross::new((rho, z), 4, rgb(palette::TASK).stroke_width(1))])
            .map_err(pe)?;
    }
    path_marks(&mut chart, &scene.path, x, y)?;
    if let Some(p) = scene.picked {
        chart
            .draw_series([Cross::new(p, 6, ShapeStyle::from(&BLACK).stroke_width(2))])
            .map_err(pe)?;
    }
    // no `present` here: on an SVG file it writes the document, and a
    // figure drawing more panels after this one would lose them
    Ok(view)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{bitmap, pixel};
    use ortho3r_core::Manipulator;

    #[test]
    fn one_unit_takes_as_many_pixels_along_both_axes() {
        let a = Analysis::new(&Manipulator::new(2.0, 1.5, 1.0).unwrap());
        for (w, h) in [(340u32, 620u32), (238, 434), (600, 400)] {
            let mut view = None;
            bitmap(w, h, |root| {
                view = Some(draw(root, &SectionScene::of(&a), Background::Pixels).unwrap());
            });
            let v = view.unwrap();
            let (x0, y0) = v.to_pixel(1.0, 0.0);
            let (x1, y1) = v.to_pixel(2.0, 1.0);
            let (sx, sy) = ((x1 - x0).abs(), (y1 - y0).abs());
            assert!(
                (sx - sy).abs() < 0.02 * sx,
                "{w}x{h}: {sx} px per unit in ρ, {sy} in z"
            );
            // the whole section stays in view
            let (r0, r1) = ranges(&a);
            assert!(
                v.x.0 <= r0.0 && v.x.1 >= r0.1 - 1e-9,
                "{w}x{h}: ρ {:?}",
                v.x
            );
            assert!(
                v.y.0 <= r1.0 + 1e-9 && v.y.1 >= r1.1 - 1e-9,
                "{w}x{h}: z {:?}",
                v.y
            );
        }
    }

    #[test]
    fn regions_are_shaded_by_their_solution_count() {
        let a = Analysis::new(&Manipulator::new(2.0, 1.5, 1.0).unwrap());
        let (w, h) = (340, 620);
        let mut view = None;
        let buf = bitmap(w, h, |root| {
            view = Some(draw(root, &SectionScene::of(&a), Background::Pixels).unwrap());
        });
        let v = view.unwrap();
        // the shade under a point is its count by inverse kinematics (an
        // independent computation); the points cover 4, 2 and 0 solutions
        let mut seen = Vec::new();
        let far = |rho: f64, z: f64| {
            a.curves
                .iter()
                .flat_map(|c| c.points.iter())
                .all(|p| (p[0] - rho).hypot(p[1] - z) > 0.12)
                && (rho.hypot(z) - a.manipulator.rho_max()).abs() > 0.12
        };
        let pts: Vec<(f64, f64)> = (0..12)
            .flat_map(|i| (0..24).map(move |j| (0.2 + 0.4 * i as f64, -4.6 + 0.4 * j as f64)))
            .filter(|&(r, z)| far(r, z))
            .collect();
        assert!(pts.len() > 40);
        for (rho, z) in pts {
            let n = ortho3r_core::kinematics::ik::solution_count(&a.manipulator, rho, z);
            let (u, y) = v.to_pixel(rho, z);
            assert_eq!(pixel(&buf, w, u, y), palette::solutions(n), "({rho}, {z})");
            seen.push(n);
        }
        seen.sort();
        seen.dedup();
        assert_eq!(seen, [0, 2, 4]);
    }
}
