//! The joint torus `(θ2, θ3)`: aspects (or a K⁻¹ heat map), the singular
//! branches S1 and S2, the m = 0 lines, the configuration of max K⁻¹ ○,
//! marked postures × and an animated path. Degrees on the axes, radians in
//! the core.

use crate::chart::{frame, FrameStyle};
use crate::palette::{self, rgb};
use crate::raster::{lattice, paint, Background, Raster};
use crate::view::View;
use crate::{pe, PlotResult};
use ortho3r_core::indices::kinv;
use ortho3r_core::kinematics::axis2_lines;
use ortho3r_core::math::angle::wrap;
use ortho3r_core::singular::aspects::AspectMap;
use ortho3r_core::singular::{joint_polylines, Branch};
use ortho3r_core::topology::Analysis;
use plotters::coord::Shift;
use plotters::prelude::*;

/// What the panel shows.
#[derive(Debug, Clone, Copy)]
pub struct JointScene<'a> {
    /// The manipulator's analysis (its aspect map colours the cells).
    pub analysis: &'a Analysis,
    /// Configuration of max K⁻¹ `[θ2, θ3]` (radians), drawn as ○.
    pub max_at: Option<[f64; 2]>,
    /// Postures to mark `[θ2, θ3]` (radians), × in the posture colours.
    pub marks: &'a [[f64; 2]],
    /// Added to each mark's colour index (an animated posture keeps the
    /// colour of its number).
    pub mark_offset: usize,
    /// A joint path (radians, unwrapped), drawn folded into the square.
    pub path: &'a [[f64; 2]],
    /// The branches of the path lab.
    pub branches: &'a [BranchCurve],
    /// K⁻¹ heat map instead of the aspects.
    pub heat: bool,
    /// A legend of the curves inside the plot (the figures).
    pub legend: bool,
    /// Frame sizes.
    pub style: FrameStyle,
}

/// One inverse branch along a path: its joint curve `[θ2, θ3]` (radians,
/// wrapped), its colour, where it was born (○) and where it met a
/// singularity (■).
#[derive(Debug, Clone, PartialEq)]
pub struct BranchCurve {
    /// The joint curve.
    pub curve: Vec<[f64; 2]>,
    /// Its colour (the starting posture's).
    pub color: palette::Rgb,
    /// Drawn thicker (the chosen posture).
    pub chosen: bool,
    /// Born on the way at its first point.
    pub born: bool,
    /// Ends singular at its last point.
    pub ends: bool,
}

/// Draws the path lab's branches (the chosen one thicker, ▵ where one is
/// born, ■ where one ends) and a joint path in black, any robot's
/// (radians in, degrees drawn).
pub(crate) fn lab_lines<
    DB: DrawingBackend,
    CT: plotters::coord::CoordTranslate<From = (f64, f64)>,
>(
    chart: &mut ChartContext<DB, CT>,
    branches: &[BranchCurve],
    path: &[[f64; 2]],
) -> PlotResult<()> {
    for b in branches {
        let c = rgb(b.color);
        let w = if b.chosen { 4 } else { 2 };
        torus_line(chart, &b.curve, ShapeStyle::from(&c).stroke_width(w))?;
        let deg = |p: &[f64; 2]| (wrap(p[0]).to_degrees(), wrap(p[1]).to_degrees());
        // a birth: a hollow triangle (○ is the max of K⁻¹ in this panel)
        if let (true, Some(p)) = (b.born, b.curve.first()) {
            chart
                .draw_series([TriangleMarker::new(
                    deg(p),
                    6,
                    ShapeStyle::from(&BLACK).stroke_width(2),
                )])
                .map_err(pe)?;
        }
        if let (true, Some(p)) = (b.ends, b.curve.last()) {
            chart
                .draw_series([EmptyElement::at(deg(p))
                    + Rectangle::new([(-4, -4), (4, 4)], ShapeStyle::from(&BLACK).filled())])
                .map_err(pe)?;
        }
    }
    if path.len() > 1 {
        torus_line(chart, path, ShapeStyle::from(&BLACK).stroke_width(1))?;
    }
    Ok(())
}

/// Draws a wrapped polyline on the torus (radians in, degrees drawn).
/// Where it leaves the square it is drawn to the edge and goes on from the
/// opposite edge, both edge points marked ◦: one point of the torus, so a
/// path that wraps at θ3 = ±180° visibly crosses nothing there.
fn torus_line<DB: DrawingBackend, CT: plotters::coord::CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<DB, CT>,
    pts: &[[f64; 2]],
    style: ShapeStyle,
) -> PlotResult<()> {
    let fold = |v: f64| wrap(v).to_degrees();
    let mut run: Vec<(f64, f64)> = Vec::new();
    let mut edges: Vec<(f64, f64)> = Vec::new();
    for p in pts {
        let q = (fold(p[0]), fold(p[1]));
        if let Some(&l) = run.last() {
            if let Some((exit, entry)) = edge_crossing(l, q) {
                run.push(exit);
                chart
                    .draw_series(LineSeries::new(std::mem::take(&mut run), style))
                    .map_err(pe)?;
                edges.extend([exit, entry]);
                run.push(entry);
            }
        }
        run.push(q);
    }
    chart.draw_series(LineSeries::new(run, style)).map_err(pe)?;
    chart
        .draw_series(
            edges
                .into_iter()
                .map(|e| Circle::new(e, 3, style.stroke_width(1))),
        )
        .map_err(pe)?;
    Ok(())
}

/// A step from `l` to `q` (degrees, each in [−180°, 180°]) that crosses an
/// edge of the square: the points where it leaves and where it comes back
/// on the opposite edge (the step taken the short way round the torus).
pub fn edge_crossing(l: (f64, f64), q: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
    let short = |d: f64| {
        if d > 180.0 {
            d - 360.0
        } else if d < -180.0 {
            d + 360.0
        } else {
            d
        }
    };
    let d = (short(q.0 - l.0), short(q.1 - l.1));
    let jumps = ((q.0 - l.0).abs() > 180.0, (q.1 - l.1).abs() > 180.0);
    // the fraction of the step at which each wrapping axis hits its edge
    let hit = |from: f64, step: f64, wraps: bool| -> Option<(f64, f64)> {
        (wraps && step != 0.0).then(|| {
            let b = if step > 0.0 { 180.0 } else { -180.0 };
            (((b - from) / step).clamp(0.0, 1.0), b)
        })
    };
    let (t, axis, b) = match (hit(l.0, d.0, jumps.0), hit(l.1, d.1, jumps.1)) {
        (Some((t0, b0)), Some((t1, _))) if t0 <= t1 => (t0, 0, b0),
        (_, Some((t1, b1))) => (t1, 1, b1),
        (Some((t0, b0)), None) => (t0, 0, b0),
        (None, None) => return None,
    };
    let exit = (l.0 + t * d.0, l.1 + t * d.1);
    let entry = if axis == 0 {
        (-b, exit.1)
    } else {
        (exit.0, -b)
    };
    Some((exit, entry))
}

impl<'a> JointScene<'a> {
    /// The torus alone.
    pub fn of(analysis: &'a Analysis) -> JointScene<'a> {
        JointScene {
            analysis,
            max_at: None,
            marks: &[],
            mark_offset: 0,
            path: &[],
            branches: &[],
            heat: false,
            legend: false,
            style: FrameStyle::PANEL,
        }
    }
}

fn cell_colors(a: &Analysis, heat: bool, xs: &[f64], ys: &[f64]) -> Vec<palette::Rgb> {
    let man = &a.manipulator;
    let (w, h) = (xs.len(), ys.len());
    if heat {
        let mut c = Vec::with_capacity(w * h);
        for &t3d in ys {
            let t3 = t3d.to_radians();
            c.extend(
                xs.iter()
                    .map(|&t2d| palette::scale(kinv(man, t2d.to_radians(), t3))),
            );
        }
        return c;
    }
    // the aspects column by column (a column's labels at once: its rows
    // descend in θ3)
    let t3: Vec<f64> = ys.iter().map(|d| d.to_radians()).collect();
    let mut c = vec![palette::aspect(0); w * h];
    for (i, &t2d) in xs.iter().enumerate() {
        let column = a.aspect_map.column(t2d.to_radians());
        for (j, l) in AspectMap::column_labels(&column, &t3)
            .into_iter()
            .enumerate()
        {
            c[j * w + i] = palette::aspect(l);
        }
    }
    c
}

/// Draws the panel on `root`; returns the transform of its plot area.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &JointScene,
    mut bg: Background,
) -> PlotResult<View> {
    let a = scene.analysis;
    let man = &a.manipulator;
    let r = (-180.0, 180.0);
    let (mut chart, view) = frame(root, r, r, ("θ2 (deg)", "θ3 (deg)"), scene.style)?;
    let (w, h) = lattice(&bg, &view);
    let cells = Raster::sample(w, h, r, r, |xs, ys| cell_colors(a, scene.heat, xs, ys));
    paint(&mut bg, &mut chart, &view, &cells)?;
    for b in Branch::ALL {
        let color = rgb(palette::branch(b));
        for (k, line) in joint_polylines(man, b, 720).into_iter().enumerate() {
            let pts: Vec<(f64, f64)> = line
                .iter()
                .map(|p| (p[0].to_degrees(), p[1].to_degrees().clamp(-180.0, 180.0)))
                .collect();
            let series = chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .map_err(pe)?;
            if scene.legend && k == 0 {
                series.label(b.label()).legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 16, y)], color.stroke_width(2))
                });
            }
        }
    }
    let green = rgb(palette::AXIS2_LINES);
    for (k, l) in axis2_lines(man).into_iter().enumerate() {
        let d = l.to_degrees();
        let d = if d > 179.999 { 180.0 } else { d };
        let series = chart
            .draw_series(LineSeries::new(
                [(-180.0, d), (180.0, d)],
                ShapeStyle::from(&green).stroke_width(2),
            ))
            .map_err(pe)?;
        if scene.legend && k == 0 {
            series.label("m = 0").legend(move |(x, y)| {
                PathElement::new([(x, y), (x + 16, y)], green.stroke_width(2))
            });
        }
    }
    if let Some(m) = scene.max_at {
        chart
            .draw_series([Circle::new(
                (wrap(m[0]).to_degrees(), wrap(m[1]).to_degrees()),
                6,
                ShapeStyle::from(&BLACK).stroke_width(2),
            )])
            .map_err(pe)?;
    }
    lab_lines(&mut chart, scene.branches, scene.path)?;
    for (k, m) in scene.marks.iter().enumerate() {
        let c = rgb(palette::posture(k + scene.mark_offset));
        chart
            .draw_series([Cross::new(
                (wrap(m[0]).to_degrees(), wrap(m[1]).to_degrees()),
                7,
                ShapeStyle::from(&c).stroke_width(3),
            )])
            .map_err(pe)?;
    }
    if scene.legend {
        chart
            .configure_series_labels()
            .border_style(BLACK)
            .background_style(WHITE.mix(0.8))
            .draw()
            .map_err(pe)?;
    }
    // no `present` here: on an SVG file it writes the document, and a
    // figure drawing more panels after this one would lose them
    Ok(view)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_across_the_wrap_reaches_both_edges() {
        // θ3 from 170° to −170° the short way: through +180° = −180°
        let (exit, entry) = edge_crossing((10.0, 170.0), (20.0, -170.0)).unwrap();
        assert!((exit.1 - 180.0).abs() < 1e-12 && (entry.1 + 180.0).abs() < 1e-12);
        assert!(
            (exit.0 - 15.0).abs() < 1e-12 && exit.0 == entry.0,
            "halfway in θ2"
        );
        // θ2 across −180°
        let (exit, entry) = edge_crossing((-175.0, 0.0), (175.0, 10.0)).unwrap();
        assert_eq!((exit.0, entry.0), (-180.0, 180.0));
        assert!((exit.1 - 5.0).abs() < 1e-12);
        // an ordinary step crosses no edge
        assert_eq!(edge_crossing((0.0, 0.0), (10.0, -10.0)), None);
    }
    use crate::testing::{bitmap, pixel};
    use ortho3r_core::Manipulator;

    #[test]
    fn cells_carry_the_aspect_colours_and_the_heat_map_the_scale() {
        let a = Analysis::new(&Manipulator::new(2.0, 1.5, 1.0).unwrap());
        let (w, h) = (460, 520);
        for heat in [false, true] {
            let mut view = None;
            let scene = JointScene {
                heat,
                ..JointScene::of(&a)
            };
            let buf = bitmap(w, h, |root| {
                view = Some(draw(root, &scene, Background::Pixels).unwrap())
            });
            let v = view.unwrap();
            let mut labels = Vec::new();
            for (t2, t3) in [(10.0f64, 60.0f64), (-100.0, -120.0), (150.0, 20.0)] {
                let (u, y) = v.to_pixel(t2, t3);
                // the pixel centre's own angles (the raster samples centres)
                let (c2, c3) = v.to_value(u.floor() + 0.5, y.floor() + 0.5).unwrap();
                let want = if heat {
                    palette::scale(kinv(&a.manipulator, c2.to_radians(), c3.to_radians()))
                } else {
                    let l = a.aspect_map.label(c2.to_radians(), c3.to_radians());
                    labels.push(l);
                    palette::aspect(l)
                };
                assert_eq!(
                    pixel(&buf, w, u.floor(), y.floor()),
                    want,
                    "heat {heat} ({t2}, {t3})"
                );
            }
            if !heat {
                labels.sort();
                labels.dedup();
                assert_eq!(labels.len(), 2, "both aspects of WT3 sampled");
            }
        }
    }
}
