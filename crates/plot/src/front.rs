//! The Pareto front of a design search: two objectives on the axes, a third
//! (if any) as colour, every evaluated feasible design as a faint dot
//! behind.

use crate::chart::{frame, FrameStyle};
use crate::palette::{self, rgb};
use crate::view::View;
use crate::{pe, PlotResult};
use ortho3r_core::classify::Topology;
use ortho3r_core::design::{Evaluation, Objective, Query, Reported};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One reported design in objective space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontPoint {
    /// First objective (x).
    pub x: f64,
    /// Second objective (y; the first again for a single objective).
    pub y: f64,
    /// Third objective (colour), if any.
    pub c: Option<f64>,
    /// Its topology (the colour without a third objective; none outside
    /// the family, where [`FrontPoint::cuspidal`] colours it).
    pub wt: Option<Topology>,
    /// It has cusps.
    pub cuspidal: bool,
    /// On a face of the parameter box: drawn hollow.
    pub on_bound: bool,
}

/// What the panel shows.
#[derive(Debug, Clone, Copy)]
pub struct FrontScene<'a> {
    /// The front.
    pub points: &'a [FrontPoint],
    /// Every feasible evaluated design `(x, y)`, drawn faint.
    pub cloud: &'a [(f64, f64)],
    /// Index of the selected design.
    pub selected: Option<usize>,
    /// Axis descriptions.
    pub labels: (&'a str, &'a str),
    /// Range of the colour objective (when `c` is set).
    pub c_range: (f64, f64),
    /// Frame sizes.
    pub style: FrameStyle,
}

/// The axes of a study's front: the first two goals (a single one against
/// `length`, or `length` against mean K⁻¹), the third as colour.
pub fn axes(q: &Query) -> (Objective, Objective, Option<Objective>) {
    let g = &q.goals;
    let x = g[0].objective;
    let y = g.get(1).map_or(
        if x == Objective::Length {
            Objective::KinvMean
        } else {
            Objective::Length
        },
        |g| g.objective,
    );
    (x, y, g.get(2).map(|g| g.objective))
}

/// What a front panel needs from a study: its points in objective space,
/// the cloud of evaluated feasible designs (at most `max_cloud`, evenly
/// thinned) and the colour objective's range.
#[derive(Debug, Clone, PartialEq)]
pub struct FrontData {
    /// The reported designs.
    pub points: Vec<FrontPoint>,
    /// The feasible evaluated designs `(x, y)`.
    pub cloud: Vec<(f64, f64)>,
    /// The axes' objectives.
    pub axes: (Objective, Objective),
    /// Range of the colour objective (`(∞, −∞)` without one).
    pub c_range: (f64, f64),
}

impl FrontData {
    /// The front `front` of the query `q`, over its evaluations `evals`.
    pub fn new(q: &Query, front: &[Reported], evals: &[Evaluation], max_cloud: usize) -> FrontData {
        let (x, y, c) = axes(q);
        let points: Vec<FrontPoint> = front
            .iter()
            .map(|r| FrontPoint {
                x: r.eval.value(x),
                y: r.eval.value(y),
                c: c.map(|c| r.eval.value(c)),
                wt: r.eval.wt,
                cuspidal: r.eval.cuspidal,
                on_bound: !r.on_bound.is_empty(),
            })
            .collect();
        let feasible: Vec<(f64, f64)> = evals
            .iter()
            .filter(|e| e.feasible)
            .map(|e| (e.value(x), e.value(y)))
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        let step = feasible.len().div_ceil(max_cloud.max(1)).max(1);
        let cloud = feasible.into_iter().step_by(step).collect();
        let c_range = points
            .iter()
            .filter_map(|p| p.c)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        FrontData {
            points,
            cloud,
            axes: (x, y),
            c_range,
        }
    }

    /// The scene of this front, with a selected design and a frame style.
    pub fn scene(&self, selected: Option<usize>, style: FrameStyle) -> FrontScene<'_> {
        FrontScene {
            points: &self.points,
            cloud: &self.cloud,
            selected,
            labels: (self.axes.0.label(), self.axes.1.label()),
            c_range: self.c_range,
            style,
        }
    }
}

/// A padded range of values (a point range gets a unit-free ±5 %).
fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.06).max(1e-3 * (1.0 + lo.abs()));
    (lo - pad, hi + pad)
}

/// Draws the panel on `root`; returns the plot area's transform (for
/// hit-testing a click).
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &FrontScene,
) -> PlotResult<View> {
    let xs = scene
        .points
        .iter()
        .map(|p| p.x)
        .chain(scene.cloud.iter().map(|p| p.0));
    let ys = scene
        .points
        .iter()
        .map(|p| p.y)
        .chain(scene.cloud.iter().map(|p| p.1));
    let (x, y) = (range(xs), range(ys));
    // objective values have up to five characters ("0.075"): a wider left
    // label area than the panels' keeps the y title off the tick labels
    let style = FrameStyle {
        y_label_area: scene.style.y_label_area + scene.style.font,
        ..scene.style
    };
    let (mut chart, view) = frame(root, x, y, scene.labels, style)?;
    chart
        .draw_series(
            scene
                .cloud
                .iter()
                .map(|&p| Circle::new(p, 1, rgb(palette::light(palette::GUIDE, 0.5)).filled())),
        )
        .map_err(pe)?;
    let mut line: Vec<(f64, f64)> = scene.points.iter().map(|p| (p.x, p.y)).collect();
    line.sort_by(|a, b| a.0.total_cmp(&b.0));
    chart
        .draw_series(LineSeries::new(line, rgb(palette::INK).stroke_width(1)))
        .map_err(pe)?;
    let (c0, c1) = scene.c_range;
    let r = (scene.style.font as i32 / 3).max(3);
    for p in scene.points {
        let col = match p.c {
            Some(c) => palette::scale(((c - c0) / (c1 - c0).max(1e-12)).clamp(0.0, 1.0)),
            None => class_colour(p),
        };
        // filled in its colour; a thick black outline when on a face of
        // the box, a thin grey one otherwise
        let outline = if p.on_bound {
            rgb(palette::INK).stroke_width(2)
        } else {
            rgb(palette::GUIDE).stroke_width(1)
        };
        chart
            .draw_series([
                Circle::new((p.x, p.y), r, rgb(col).filled()),
                Circle::new((p.x, p.y), r, outline),
            ])
            .map_err(pe)?;
    }
    legend(root, scene, &view, r)?;
    if let Some(p) = scene.selected.and_then(|k| scene.points.get(k)) {
        chart
            .draw_series(std::iter::once(Circle::new(
                (p.x, p.y),
                r + 4,
                rgb(palette::INK).stroke_width(2),
            )))
            .map_err(pe)?;
    }
    root.present().map_err(pe)?;
    Ok(view)
}

/// A design's colour without a colour objective: its topology's, or
/// outside the family whether it is cuspidal (two posture colours).
fn class_colour(p: &FrontPoint) -> palette::Rgb {
    match p.wt {
        Some(t) => palette::topology(t),
        None => palette::posture(if p.cuspidal { 1 } else { 0 }),
    }
}

/// The legend: the topologies on the front (without a colour objective),
/// what a black ring means and what the faint dots are, in the corner of
/// the plot area that covers the fewest designs (the front itself is never
/// under it).
fn legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &FrontScene,
    view: &View,
    r: i32,
) -> PlotResult<()> {
    // (fill, outline, radius, text)
    let mut entries: Vec<(RGBColor, ShapeStyle, i32, String)> = Vec::new();
    if scene.points.iter().all(|p| p.c.is_none()) {
        let mut classes: Vec<(Option<Topology>, bool)> = scene
            .points
            .iter()
            .map(|p| (p.wt, p.wt.is_none() && p.cuspidal))
            .collect();
        classes.sort();
        classes.dedup();
        for (wt, cuspidal) in classes {
            let label = match wt {
                Some(t) => t.label(),
                None if cuspidal => "cuspidal",
                None => "not cuspidal",
            };
            let p = FrontPoint {
                x: 0.0,
                y: 0.0,
                c: None,
                wt,
                cuspidal,
                on_bound: false,
            };
            entries.push((
                rgb(class_colour(&p)),
                rgb(palette::GUIDE).stroke_width(1),
                r,
                label.to_string(),
            ));
        }
    }
    if scene.points.iter().any(|p| p.on_bound) {
        entries.push((
            WHITE,
            rgb(palette::INK).stroke_width(2),
            r,
            "on a face of the box".into(),
        ));
    }
    if !scene.cloud.is_empty() {
        let faint = rgb(palette::light(palette::GUIDE, 0.5));
        entries.push((
            faint,
            faint.stroke_width(1),
            1,
            "other designs evaluated".into(),
        ));
    }
    if entries.is_empty() {
        return Ok(());
    }
    let font = scene.style.font as i32;
    let row_h = font + 4;
    let chars = entries
        .iter()
        .map(|e| e.3.chars().count())
        .max()
        .unwrap_or(0) as i32;
    let (w, h) = (24 + chars * font * 6 / 10, entries.len() as i32 * row_h + 8);
    let (x, y) = legend_place(scene.points, view, r, (w, h));
    for (k, (fill, outline, radius, text)) in entries.into_iter().enumerate() {
        let cy = y + 4 + k as i32 * row_h + row_h / 2;
        let cx = x + 10;
        root.draw(&Circle::new((cx, cy), radius, fill.filled()))
            .map_err(pe)?;
        root.draw(&Circle::new((cx, cy), radius, outline))
            .map_err(pe)?;
        root.draw(&Text::new(
            text,
            (cx + 10, cy - font / 2),
            ("sans-serif", font),
        ))
        .map_err(pe)?;
    }
    Ok(())
}

/// Where a legend of `size` (pixels) goes: the corner of the plot area
/// (bottom left, bottom right, top left, top right: the first of the
/// least covered) whose box covers the fewest of `points` drawn with
/// radius `r`. Returns the box's top-left pixel.
pub fn legend_place(points: &[FrontPoint], view: &View, r: i32, size: (i32, i32)) -> (i32, i32) {
    let (w, h) = size;
    let (px0, px1, py0, py1) = (view.px.0, view.px.1, view.py.0, view.py.1);
    let corners = [
        (px0 + 4, py1 - h),
        (px1 - w - 4, py1 - h),
        (px0 + 4, py0 + 4),
        (px1 - w - 4, py0 + 4),
    ];
    let m = f64::from(r + 2);
    let covered = |&(x, y): &(i32, i32)| {
        points
            .iter()
            .filter(|p| {
                let (u, v) = view.to_pixel(p.x, p.y);
                u + m >= f64::from(x)
                    && u - m <= f64::from(x + w)
                    && v + m >= f64::from(y)
                    && v - m <= f64::from(y + h)
            })
            .count()
    };
    corners
        .iter()
        .min_by_key(|c| covered(c))
        .copied()
        .unwrap_or(corners[0])
}

/// The front point nearest to the pixel `(px, py)` within `radius` pixels.
pub fn hit(view: &View, points: &[FrontPoint], px: f64, py: f64, radius: f64) -> Option<usize> {
    points
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let (qx, qy) = view.to_pixel(p.x, p.y);
            (k, (qx - px).hypot(qy - py))
        })
        .filter(|&(_, d)| d <= radius)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(k, _)| k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{bitmap, pixel};

    #[test]
    fn the_legend_goes_where_no_design_is() {
        let view = View {
            x: (0.0, 1.0),
            y: (0.0, 1.0),
            px: (40, 440),
            py: (10, 310),
        };
        let at = |x: f64, y: f64| FrontPoint {
            x,
            y,
            c: None,
            wt: Some(Topology::WT3),
            cuspidal: true,
            on_bound: false,
        };
        let inside = |(lx, ly): (i32, i32), p: &FrontPoint| {
            let (u, v) = view.to_pixel(p.x, p.y);
            u >= f64::from(lx) - 5.0
                && u <= f64::from(lx + 120) + 5.0
                && v >= f64::from(ly) - 5.0
                && v <= f64::from(ly + 40) + 5.0
        };
        // a front along the bottom-left to top-right diagonal and one in
        // the bottom-left corner: the legend leaves both corners
        for pts in [
            vec![at(0.02, 0.02), at(0.05, 0.08), at(0.5, 0.5), at(0.97, 0.97)],
            (0..40)
                .map(|k| at(0.02 + 0.006 * f64::from(k), 0.02))
                .collect(),
        ] {
            let place = legend_place(&pts, &view, 3, (120, 40));
            assert!(pts.iter().all(|p| !inside(place, p)), "{place:?}");
        }
        // every corner taken: the least covered one
        let crowd: Vec<_> = [
            (0.05, 0.05),
            (0.95, 0.05),
            (0.05, 0.95),
            (0.95, 0.95),
            (0.9, 0.9),
        ]
        .into_iter()
        .map(|(x, y)| at(x, y))
        .collect();
        let place = legend_place(&crowd, &view, 3, (120, 40));
        assert_eq!(crowd.iter().filter(|p| inside(place, p)).count(), 1);
    }

    #[test]
    fn the_legend_names_the_faint_dots_when_there_are_some() {
        let pts = [FrontPoint {
            x: 0.1,
            y: 0.5,
            c: None,
            wt: Some(Topology::WT3),
            cuspidal: true,
            on_bound: false,
        }];
        let svg = |cloud: &[(f64, f64)]| {
            let mut out = String::new();
            {
                let root = SVGBackend::with_string(&mut out, (400, 300)).into_drawing_area();
                let scene = FrontScene {
                    points: &pts,
                    cloud,
                    selected: None,
                    labels: ("kinv_mean", "prop4"),
                    c_range: (0.0, 1.0),
                    style: FrameStyle::PANEL,
                };
                draw(&root, &scene).unwrap();
            }
            out
        };
        assert!(svg(&[(0.15, 0.2), (0.12, 0.3)]).contains("other designs evaluated"));
        assert!(!svg(&[]).contains("other designs evaluated"));
    }

    #[test]
    fn front_points_are_drawn_where_the_view_says_and_hit_back() {
        let pts = [
            FrontPoint {
                x: 0.1,
                y: 0.5,
                c: None,
                wt: Some(Topology::WT3),
                cuspidal: true,
                on_bound: false,
            },
            FrontPoint {
                x: 0.2,
                y: 0.3,
                c: None,
                wt: Some(Topology::WT8),
                cuspidal: true,
                on_bound: true,
            },
        ];
        let mut view = None;
        let buf = bitmap(400, 300, |root| {
            view = Some(
                draw(
                    root,
                    &FrontScene {
                        points: &pts,
                        cloud: &[(0.15, 0.2)],
                        selected: Some(0),
                        labels: ("kinv_mean", "prop4"),
                        c_range: (0.0, 1.0),
                        style: FrameStyle::PANEL,
                    },
                )
                .unwrap(),
            )
        });
        let v = view.unwrap();
        let (x, y) = v.to_pixel(0.1, 0.5);
        assert_eq!(pixel(&buf, 400, x, y), palette::topology(Topology::WT3));
        // the design on a face of the box has a black outline
        let (x, y) = v.to_pixel(0.2, 0.3);
        assert_eq!(pixel(&buf, 400, x, y), palette::topology(Topology::WT8));
        let r = (FrameStyle::PANEL.font as f64 / 3.0).max(3.0);
        let ring = [(x + r, y), (x - r, y), (x, y + r), (x, y - r)]
            .iter()
            .filter(|&&(a, b)| pixel(&buf, 400, a, b) == palette::INK)
            .count();
        assert!(ring >= 2, "outline of the design on a face: {ring}");
        assert_eq!(hit(&v, &pts, x + 2.0, y - 1.0, 8.0), Some(1));
        assert_eq!(hit(&v, &pts, x + 60.0, y, 8.0), None);
    }
}
