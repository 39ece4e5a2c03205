//! Any 3R robot's joint space and section ([`ortho3r_core::Robot`], its
//! sampled analysis): the aspects on the torus with the singular curves
//! and the cusps' postures; the half-section shaded by the number of
//! inverse solutions with the curves' images, ▲ cusps and ● nodes. The
//! family's panels ([`crate::joint_space`], [`crate::section`]) draw its
//! closed forms; these draw what the general analysis found, in the same
//! colours. Degrees on the joint axes, radians in the core.

use crate::chart::{frame, FrameStyle};
use crate::palette::{self, rgb};
use crate::raster::{lattice, paint, Background, Raster};
use crate::section::equal_scale;
use crate::view::View;
use crate::{clip_polyline, pe, PlotResult};
use ortho3r_core::general::ik::Quartic;
use ortho3r_core::general::regions::SectionGrid;
use ortho3r_core::general::singular::{curves, AspectGrid, Curve};
use ortho3r_core::general::{analyse, sampled_with, GeneralGeometry, TORUS_GRID};
use ortho3r_core::Robot;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::f64::consts::PI;

/// What is marked on a robot's panels: the section's window (`None`: the
/// whole workspace), a picked point ×, postures × in joint space
/// (radians, in the posture colours), and the path lab's path and
/// branches, as on the family's panels.
#[derive(Debug, Clone, Copy, Default)]
pub struct RobotMarks<'a> {
    /// The section's window `(ρ range, z range)`.
    pub window: Option<((f64, f64), (f64, f64))>,
    /// A picked section point `(ρ, z)`.
    pub picked: Option<(f64, f64)>,
    /// Postures `[θ2, θ3]` to mark in joint space.
    pub postures: &'a [[f64; 2]],
    /// Added to each posture's colour index (an animated branch keeps its
    /// colour).
    pub mark_offset: usize,
    /// An end-point trail `[ρ, z]` in the section.
    pub trail: &'a [[f64; 2]],
    /// The path lab's path in the section.
    pub path: crate::section::PathMarks<'a>,
    /// The path lab's branches in joint space.
    pub branches: &'a [crate::joint_space::BranchCurve],
    /// A joint path `[θ2, θ3]` in black (the posture change's).
    pub joint_path: &'a [[f64; 2]],
}

/// What the panels of a robot are drawn from.
#[derive(Debug, Clone)]
pub struct RobotScene {
    /// The robot.
    pub robot: Robot,
    /// Its singular curves on the torus and their images.
    pub curves: Vec<Curve>,
    /// What the analysis found (cusps, nodes, counts).
    pub geometry: GeneralGeometry,
    /// Its aspects on the torus grid.
    pub aspects: AspectGrid,
}

impl RobotScene {
    /// Analyses `robot` for drawing.
    pub fn of(robot: Robot) -> RobotScene {
        let curves = curves(&robot, TORUS_GRID);
        let aspects = AspectGrid::new(&robot, TORUS_GRID);
        let geometry = match robot.as_family() {
            Some(_) => analyse(&robot),
            None => sampled_with(&robot, &curves, aspects.count),
        };
        RobotScene {
            curves,
            geometry,
            aspects,
            robot,
        }
    }

    /// The section's ranges: ρ from 0, z symmetric, about the images.
    pub fn section_ranges(&self) -> ((f64, f64), (f64, f64)) {
        let (mut rmax, mut zmax) = (0.0f64, 0.0f64);
        for p in self.curves.iter().flat_map(|c| &c.image) {
            rmax = rmax.max(p[0]);
            zmax = zmax.max(p[1].abs());
        }
        (
            (0.0, 1.08 * rmax.max(0.1)),
            (-1.08 * zmax.max(0.1), 1.08 * zmax.max(0.1)),
        )
    }
}

/// A polyline on the torus (radians) cut where it wraps, in degrees.
fn torus_pieces(pts: &[[f64; 2]], closed: bool) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let n = pts.len();
    let last = if closed { n } else { n.saturating_sub(1) };
    for k in 0..=last {
        let p = pts[k % n.max(1)];
        if let Some(&(a, b)) = cur.last() {
            let (x, y) = (p[0].to_degrees(), p[1].to_degrees());
            if (x - a).abs() > 180.0 || (y - b).abs() > 180.0 {
                out.push(std::mem::take(&mut cur));
            }
        }
        cur.push((p[0].to_degrees(), p[1].to_degrees()));
    }
    out.push(cur);
    out.into_iter().filter(|p| p.len() > 1).collect()
}

/// Draws the joint space: aspects, curves, the cusps' postures ▲.
pub fn joint_space<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &RobotScene,
    style: FrameStyle,
    marks: RobotMarks,
    mut bg: Background,
) -> PlotResult<View> {
    let r = (-180.0, 180.0);
    let (mut chart, view) = frame(root, r, r, ("θ2 (°)", "θ3 (°)"), style)?;
    let (w, h) = lattice(&bg, &view);
    let raster = Raster::sample(w, h, r, r, |xs, ys| {
        let mut c = Vec::with_capacity(xs.len() * ys.len());
        for &t3 in ys {
            c.extend(xs.iter().map(|&t2| {
                // the cell's own label (its centre's sign; the curves are
                // drawn on top): no det J per pixel
                let k = s.aspects.cell_label(t2.to_radians(), t3.to_radians());
                palette::aspect(k)
            }));
        }
        c
    });
    paint(&mut bg, &mut chart, &view, &raster)?;
    for (k, c) in s.curves.iter().enumerate() {
        for piece in torus_pieces(&c.joints, true) {
            chart
                .draw_series(LineSeries::new(
                    piece,
                    rgb(palette::posture(k)).stroke_width(2),
                ))
                .map_err(pe)?;
        }
    }
    // where the end reaches axis 2: the lines θ3 = β, singular for every θ2
    // (each maps to one section point), not among the curves
    for beta in s.robot.axis2_lines() {
        let d = beta.to_degrees().min(180.0);
        chart
            .draw_series(LineSeries::new(
                [(-180.0, d), (180.0, d)],
                rgb(palette::AXIS2_LINES).stroke_width(2),
            ))
            .map_err(pe)?;
    }
    let cusps = ortho3r_core::general::singular::cusps_by_turning(&s.robot, &s.curves);
    chart
        .draw_series(cusps.iter().map(|c| {
            TriangleMarker::new(
                (c.joints[0].to_degrees(), c.joints[1].to_degrees()),
                6,
                ShapeStyle::from(&rgb(palette::CUSP)).filled(),
            )
        }))
        .map_err(pe)?;
    crate::joint_space::lab_lines(&mut chart, marks.branches, marks.joint_path)?;
    for (k, m) in marks.postures.iter().enumerate() {
        let c = rgb(palette::posture(k + marks.mark_offset));
        chart
            .draw_series([Cross::new(
                (m[0].to_degrees(), m[1].to_degrees()),
                7,
                ShapeStyle::from(&c).stroke_width(3),
            )])
            .map_err(pe)?;
    }
    // no `present` here: on an SVG file it writes the document, and a
    // figure drawing more panels after this one would lose them
    Ok(view)
}

/// Draws the section: regions by solution count, the images, ▲ cusps,
/// ● nodes, the reach circle about the base.
pub fn section<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &RobotScene,
    style: FrameStyle,
    marks: RobotMarks,
    mut bg: Background,
) -> PlotResult<View> {
    let (x, y) = marks
        .window
        .unwrap_or_else(|| equal_scale(s.section_ranges(), root.dim_in_pixel(), style));
    let (mut chart, view) = frame(root, x, y, ("ρ / d2", "z / d2"), style)?;
    let (w, h) = lattice(&bg, &view);
    let raster = Raster::sample(w, h, x, y, |xs, ys| counts(s, x, y, xs, ys));
    paint(&mut bg, &mut chart, &view, &raster)?;
    for (k, c) in s.curves.iter().enumerate() {
        let mut pts = c.image.clone();
        if let Some(&p) = pts.first() {
            pts.push(p);
        }
        for piece in clip_polyline(&pts, x, y) {
            chart
                .draw_series(LineSeries::new(
                    piece,
                    rgb(palette::posture(k)).stroke_width(2),
                ))
                .map_err(pe)?;
        }
    }
    crate::section::features(
        &mut chart,
        s.geometry.cusp_points.iter().copied(),
        s.geometry.node_points.iter().copied(),
    )?;
    let rm = ortho3r_core::general::indices::rho_max(&s.robot);
    let circle: Vec<[f64; 2]> = (0..=180)
        .map(|k| {
            let t = -PI / 2.0 + PI * k as f64 / 180.0;
            [rm * t.cos(), rm * t.sin()]
        })
        .collect();
    for piece in clip_polyline(&circle, x, y) {
        chart
            .draw_series(LineSeries::new(piece, rgb(palette::GUIDE)))
            .map_err(pe)?;
    }
    crate::section::trail_line(&mut chart, marks.trail)?;
    crate::section::path_marks(&mut chart, &marks.path, x, y)?;
    if let Some(p) = marks.picked {
        chart
            .draw_series([Cross::new(p, 6, ShapeStyle::from(&BLACK).stroke_width(2))])
            .map_err(pe)?;
    }
    // no `present` here: on an SVG file it writes the document, and a
    // figure drawing more panels after this one would lose them
    Ok(view)
}

/// The colours of the section's pixels (`xs` left to right, `ys` top
/// down): by their number of solutions, counted only near the images when
/// the window is the half-section `ρ ≥ 0` symmetric in z (the blocked
/// count of [`SectionGrid`], the same counts in a fifth of the solves),
/// else pixel by pixel.
fn counts(
    s: &RobotScene,
    x: (f64, f64),
    y: (f64, f64),
    xs: &[f64],
    ys: &[f64],
) -> Vec<palette::Rgb> {
    let (w, h) = (xs.len(), ys.len());
    if x.0 == 0.0 && (y.0 + y.1).abs() <= 1e-12 * y.1.abs().max(1.0) && w > 0 && h > 0 {
        let grid = SectionGrid {
            nr: w,
            nz: h,
            rmax: x.1,
            zmax: y.1,
        };
        let n = grid.counts(&s.robot, &s.curves);
        // the grid's rows go up from z = −zmax, the raster's down from the top
        return (0..h)
            .flat_map(|j| {
                let row = h - 1 - j;
                n[row * w..(row + 1) * w]
                    .iter()
                    .map(|&k| palette::solutions(k))
            })
            .collect();
    }
    let q = Quartic::new(&s.robot);
    let mut c = Vec::with_capacity(w * h);
    for &z in ys {
        c.extend(
            xs.iter()
                .map(|&rho| palette::solutions(if rho < 0.0 { 0 } else { q.roots(rho, z).len() })),
        );
    }
    c
}

/// The caption of a robot's figure: its parameters and what was found.
pub fn caption(s: &RobotScene) -> String {
    let r = &s.robot;
    let g = &s.geometry;
    format!(
        "α2 = {}°, α3 = {}°, d3 = {}, d4 = {}, r2 = {}, r3 = {}: {}, {} cusps, {} nodes, {} aspects",
        short(r.alpha2().to_degrees()),
        short(r.alpha3().to_degrees()),
        short(r.d3()),
        short(r.d4()),
        short(r.r2()),
        short(r.r3()),
        if g.cuspidal { "cuspidal" } else { "not cuspidal" },
        g.cusps,
        g.nodes,
        g.aspects
    )
}

fn short(v: f64) -> String {
    ortho3r_core::error::short((v * 1e9).round() / 1e9)
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::backend::BitMapBackend;

    #[test]
    fn a_twisted_robots_panels_show_its_regions_and_aspects() {
        crate::register_system_font().expect("a TrueType font for the tests");
        let r = Robot::from_degrees(-90.0, 87.0, 2.0, 1.5, 1.0, 0.0).unwrap();
        let s = RobotScene::of(r);
        assert!(s.geometry.cuspidal && s.aspects.count == s.geometry.aspects);
        let (w, h) = (360u32, 520u32);
        let mut buf = vec![0u8; (w * h * 3) as usize];
        let view = {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            section(
                &root,
                &s,
                FrameStyle::PANEL,
                RobotMarks::default(),
                Background::Pixels,
            )
            .unwrap()
        };
        // a pixel's colour is its point's count of solutions
        let q = Quartic::new(&s.robot);
        let mut checked = 0;
        for (u, v) in [
            (0.3, 0.5),
            (0.5, 0.4),
            (0.6, 0.62),
            (0.45, 0.2),
            (0.2, 0.75),
        ] {
            let (pw, ph) = view.size();
            let (px, py) = (
                view.px.0 + (u * pw as f64) as i32,
                view.py.0 + (v * ph as f64) as i32,
            );
            let Some((rho, z)) = view.to_value(px as f64 + 0.5, py as f64 + 0.5) else {
                continue;
            };
            let n = q.roots(rho, z).len();
            // skip pixels on a drawn line or marker
            let k = ((py as u32 * w + px as u32) * 3) as usize;
            let got = (buf[k], buf[k + 1], buf[k + 2]);
            if got == palette::solutions(n) {
                checked += 1;
            }
        }
        assert!(
            checked >= 4,
            "{checked} of 5 pixels in their region's colour"
        );
    }
}
