//! The parameter plane `(d3, d4)` for one r2: topology cells (or an
//! iso-value overlay with its iso-lines), the seven classification curves
//! with their labels, the `WTi(cusps, nodes)` labels, and the selection.

use crate::chart::{frame, Chart, FrameStyle};
use crate::iso::{iso_polylines, resolved};
use crate::labels::{
    fitting_label_points, label_points, labels_with_leaders, surface_label_fraction, Leader,
};
use crate::palette::{self, rgb, Rgb};
use crate::raster::{lattice, paint, Background, Raster};
use crate::view::{View, Window};
use crate::{clip_polyline, pe, PlotResult};
use ortho3r_core::classify::surfaces::Surface;
use ortho3r_core::classify::{classify, domain, Domain, Topology};
use ortho3r_core::maps::{classification_map, Grid};
use ortho3r_core::Manipulator;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// An iso-value map drawn instead of the topology colours.
#[derive(Debug, Clone, Copy)]
pub struct Overlay<'a> {
    /// The grid the values were computed on.
    pub grid: &'a Grid,
    /// Row-major values (`NaN` = not computed yet or not a manipulator).
    pub values: &'a [f64],
    /// The values mapped to the bottom and the top of the colour scale.
    pub range: (f64, f64),
}

impl Overlay<'_> {
    /// The grid column under `d3`, if on the grid.
    fn column(&self, d3: f64) -> Option<usize> {
        let g = self.grid;
        let gi = ((d3 - g.d3_min()) / (g.d3_max() - g.d3_min()) * g.w() as f64).floor();
        (gi >= 0.0 && gi < g.w() as f64).then_some(gi as usize)
    }

    /// The grid row under `d4` (row 0 at the top, `d4_max`), if on the grid.
    fn row(&self, d4: f64) -> Option<usize> {
        let g = self.grid;
        let gj = ((g.d4_max() - d4) / (g.d4_max() - g.d4_min()) * g.h() as f64).floor();
        (gj >= 0.0 && gj < g.h() as f64).then_some(gj as usize)
    }

    /// The grid cell (row-major index) under `(d3, d4)`, if on the grid.
    fn cell(&self, d3: f64, d4: f64) -> Option<usize> {
        Some(self.row(d4)? * self.grid.w() + self.column(d3)?)
    }

    /// The value under `(d3, d4)` (nearest grid cell), if computed.
    pub fn value_at(&self, d3: f64, d4: f64) -> Option<f64> {
        let v = self.values[self.cell(d3, d4)?];
        v.is_finite().then_some(v)
    }

    /// The colour of a value: the scale, or "pending" when not computed.
    fn color_of(&self, v: f64) -> Rgb {
        if v.is_finite() {
            let (lo, hi) = self.range;
            palette::scale((v - lo) / (hi - lo).max(1e-12))
        } else {
            palette::PENDING
        }
    }

    /// The colours of the lattice `xs × ys` (rows from the top), from
    /// `colors` (one per grid cell, see [`Overlay::color_of`]): off the
    /// grid, pending inside its bounds and invalid outside. Each lattice
    /// column and row finds its grid column and row once.
    fn colors_on(&self, colors: &[Rgb], xs: &[f64], ys: &[f64]) -> Vec<Rgb> {
        let g = self.grid;
        let within = |v: f64, (lo, hi): (f64, f64)| v >= lo && v <= hi;
        let cols: Vec<(Option<usize>, bool)> = xs
            .iter()
            .map(|&x| (self.column(x), within(x, (g.d3_min(), g.d3_max()))))
            .collect();
        let mut out = Vec::with_capacity(xs.len() * ys.len());
        for &y in ys {
            let row = self.row(y);
            let y_in = within(y, (g.d4_min(), g.d4_max()));
            out.extend(cols.iter().map(|&(col, x_in)| match (row, col) {
                (Some(j), Some(i)) => colors[j * g.w() + i],
                _ if x_in && y_in => palette::PENDING,
                _ => palette::INVALID,
            }));
        }
        out
    }

    /// The colour under `(d3, d4)`.
    #[cfg(test)]
    fn color_at(&self, d3: f64, d4: f64) -> Rgb {
        let colors: Vec<Rgb> = self.values.iter().map(|&v| self.color_of(v)).collect();
        self.colors_on(&colors, &[d3], &[d4])[0]
    }
}

/// Which labels sit on the cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellLabels {
    /// None.
    None,
    /// `WTi(cusps, nodes)` at the deepest point of every cell (the paper's
    /// figures: all nine, even on a thin band).
    Topologies,
    /// `WTi(cusps, nodes)` only where the label fits inside its cell (the
    /// page: never on a curve; thin bands are named by the legend and the
    /// hover, and labelled once zoomed in).
    FittingTopologies,
    /// `domain k (c cusps)` (the figure of the five domains).
    Domains,
}

/// What the panel shows.
#[derive(Debug, Clone, Copy)]
pub struct MapScene<'a> {
    /// r2 of the plane.
    pub r2: f64,
    /// The visible window.
    pub window: Window,
    /// The selected manipulator `(d3, d4)`, drawn as a ring.
    pub selected: Option<(f64, f64)>,
    /// An iso-value overlay instead of the topology colours.
    pub overlay: Option<Overlay<'a>>,
    /// The cells coloured by topology (else white).
    pub fill: bool,
    /// The node surfaces E1–E3 too (else the cusp surfaces only).
    pub node_surfaces: bool,
    /// Labels on the cells.
    pub labels: CellLabels,
    /// Extra markers `(d3, d4)` (designs of a search).
    pub markers: &'a [(f64, f64)],
    /// A class raster already computed for this window, r2 and plot size
    /// ([`class_raster`]): used when its size matches, else recomputed.
    pub cached: Option<&'a Raster>,
    /// Frame sizes.
    pub style: FrameStyle,
}

impl<'a> MapScene<'a> {
    /// The page's map: topology cells, all seven curves, `WTi` labels.
    pub fn page(r2: f64, window: Window, selected: Option<(f64, f64)>) -> MapScene<'a> {
        MapScene {
            r2,
            window,
            selected,
            overlay: None,
            fill: true,
            node_surfaces: true,
            labels: CellLabels::FittingTopologies,
            markers: &[],
            cached: None,
            style: FrameStyle::PANEL,
        }
    }
}

/// The colour of every cell of a `w × h` lattice over `window`.
pub fn class_raster(window: Window, r2: f64, w: usize, h: usize) -> Raster {
    Raster::sample(w, h, window.d3, window.d4, |xs, ys| {
        let mut c = Vec::with_capacity(xs.len() * ys.len());
        for &d4 in ys {
            c.extend(xs.iter().map(|&d3| match Manipulator::new(d3, d4, r2) {
                Ok(m) => palette::topology(classify(&m).wt),
                Err(_) => palette::INVALID,
            }));
        }
        c
    })
}

/// The plot area the panel will have on a `w × h` drawing (to size a
/// cached [`class_raster`]).
pub fn plot_size(w: u32, h: u32, style: FrameStyle) -> (usize, usize) {
    let pw = w as i64 - 2 * style.margin as i64 - style.y_label_area as i64;
    let ph = h as i64 - 2 * style.margin as i64 - style.x_label_area as i64;
    (pw.max(1) as usize, ph.max(1) as usize)
}

/// Topology labels that fit for `window` and `r2` on the page's map (a
/// 580 × 470 px plot, 11 px text): `(topology, d3, d4)`.
pub fn topology_labels(window: Window, r2: f64) -> Vec<(Topology, f64, f64)> {
    let Some(grid) = label_grid(window) else {
        return Vec::new();
    };
    let (cw, ch) = (580.0 / grid.w() as f64, 470.0 / grid.h() as f64);
    let half_h = (5.5 / ch).ceil() as usize;
    let half_w = |_: &Topology| ((0.5 * 8.0 * 0.6 * 11.0) / cw).ceil() as usize;
    fitting_label_points(&grid, &classification_map(&grid, r2), half_w, half_h)
}

/// The leader labels of the thin bands on the same map (see
/// [`labels_with_leaders`]).
pub fn topology_leaders(window: Window, r2: f64) -> Vec<Leader<Topology>> {
    let Some(grid) = label_grid(window) else {
        return Vec::new();
    };
    let (cw, ch) = (580.0 / grid.w() as f64, 470.0 / grid.h() as f64);
    let half_h = (5.5 / ch).ceil() as usize;
    let half_w = |_: &Topology| ((0.5 * 8.0 * 0.6 * 11.0) / cw).ceil() as usize;
    labels_with_leaders(&grid, &classification_map(&grid, r2), half_w, half_h).1
}

fn label_grid(window: Window) -> Option<Grid> {
    Grid::new(window.d3, window.d4, 96, 78).ok()
}

/// Draws the panel on `root`; returns the transform of its plot area.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &MapScene,
    mut bg: Background,
) -> PlotResult<View> {
    let win = scene.window;
    let (mut chart, view) = frame(root, win.d3, win.d4, ("d3 / d2", "d4 / d2"), scene.style)?;
    let (w, h) = lattice(&bg, &view);
    if let Some(o) = &scene.overlay {
        paint_overlay(
            &mut chart,
            &mut bg,
            &view,
            o,
            win,
            scene.selected,
            scene.style,
        )?;
    } else if scene.fill {
        match scene.cached.filter(|r| (r.w, r.h) == (w, h)) {
            Some(r) => paint(&mut bg, &mut chart, &view, r)?,
            None => paint(
                &mut bg,
                &mut chart,
                &view,
                &class_raster(win, scene.r2, w, h),
            )?,
        }
    }
    surfaces(&mut chart, scene)?;
    if scene.overlay.is_none() {
        cell_labels(&mut chart, scene)?;
    }
    for &(x, y) in scene.markers {
        if win.contains(x, y) {
            chart
                .draw_series([TriangleMarker::new(
                    (x, y),
                    5,
                    ShapeStyle::from(&rgb(palette::INK)).filled(),
                )])
                .map_err(pe)?;
        }
    }
    if let Some(p) = scene.selected {
        draw_selection(root, &view, win, p)?;
    }
    root.present().map_err(pe)?;
    Ok(view)
}

/// Draws the selection ring of `(d3, d4)` on `root` at the pixel `view`
/// gives it (nothing when it is outside `win`). The page draws the map
/// without it once, keeps that image and puts the ring on a copy at each
/// new selection.
pub fn draw_selection<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    view: &View,
    win: Window,
    (x, y): (f64, f64),
) -> PlotResult<()> {
    if !win.contains(x, y) {
        return Ok(());
    }
    let (u, v) = view.to_pixel(x, y);
    let at = (u.round() as i32, v.round() as i32);
    root.draw(&Circle::new(at, 7, ShapeStyle::from(&WHITE).filled()))
        .map_err(pe)?;
    root.draw(&Circle::new(
        at,
        7,
        ShapeStyle::from(&BLACK).stroke_width(2),
    ))
    .map_err(pe)?;
    root.present().map_err(pe)
}

/// Paints the overlay `o` over the plot `win` (one colour per grid cell:
/// the canvas has a few pixels a cell) and its iso-lines, labelled away
/// from `selected`: the family's map and a class map alike.
pub(crate) fn paint_overlay<DB: DrawingBackend>(
    chart: &mut Chart<DB>,
    bg: &mut Background,
    view: &View,
    o: &Overlay,
    win: Window,
    selected: Option<(f64, f64)>,
    style: FrameStyle,
) -> PlotResult<()> {
    let (w, h) = lattice(bg, view);
    let colors: Vec<Rgb> = o.values.iter().map(|&v| o.color_of(v)).collect();
    let r = Raster::sample(w, h, win.d3, win.d4, |xs, ys| o.colors_on(&colors, xs, ys));
    paint(bg, chart, view, &r)?;
    iso_lines(chart, o, win, selected, style)
}

fn iso_lines<DB: DrawingBackend>(
    chart: &mut Chart<DB>,
    o: &Overlay,
    win: Window,
    selected: Option<(f64, f64)>,
    style: FrameStyle,
) -> PlotResult<()> {
    let (lo, hi) = o.range;
    let step = if hi - lo > 0.5 { 0.1 } else { 0.05 };
    let mut level = (lo / step).floor() * step + step;
    // per level, the points of its lines in view (where its label may go)
    let (mut levels, mut points) = (Vec::new(), Vec::new());
    while level < hi {
        let lines: Vec<Vec<[f64; 2]>> = resolved(o.grid, iso_polylines(o.grid, o.values, level))
            .into_iter()
            .map(|l| l.into_iter().map(|(x, y)| [x, y]).collect())
            .collect();
        let pieces: Vec<Vec<(f64, f64)>> = lines
            .iter()
            .flat_map(|l| clip_polyline(l, win.d3, win.d4))
            .filter(|p| p.len() >= 2)
            .collect();
        chart
            .draw_series(
                pieces
                    .iter()
                    .map(|p| PathElement::new(p.clone(), WHITE.stroke_width(1))),
            )
            .map_err(pe)?;
        levels.push(level);
        points.push(pieces.concat());
        level += step;
    }
    let avoid: Vec<(f64, f64)> = selected.into_iter().collect();
    let font = style.font.saturating_sub(2).max(8);
    let (pw, ph) = chart.plotting_area().dim_in_pixel();
    // "0.40": four glyphs of about 0.6 em
    let text = (2.4 * f64::from(font), f64::from(font));
    let plot = (f64::from(pw), f64::from(ph));
    for (level, at) in levels
        .iter()
        .zip(iso_label_points(&points, win, &avoid, plot, text))
    {
        if let Some(p) = at {
            chart
                .draw_series([Text::new(
                    format!("{level:.2}"),
                    p,
                    ("sans-serif", font).into_font().color(&WHITE),
                )])
                .map_err(pe)?;
        }
    }
    Ok(())
}

/// Where the value labels of the iso-lines go: per level (its lines'
/// points), the point whose text box (`text` pixels, hanging right and
/// down from the point, plotters' default anchor) lies inside the plot
/// (`plot` pixels), overlaps no label already placed (6 px apart) and keeps
/// 12 px from each point of `avoid` (the selection marker, a 7 px disc),
/// the one nearest to the plot's middle; `None` when no point does.
fn iso_label_points(
    levels: &[Vec<(f64, f64)>],
    win: Window,
    avoid: &[(f64, f64)],
    plot: (f64, f64),
    text: (f64, f64),
) -> Vec<Option<(f64, f64)>> {
    let (pw, ph) = plot;
    let (tw, th) = text;
    let px = |p: &(f64, f64)| {
        (
            (p.0 - win.d3.0) / (win.d3.1 - win.d3.0) * pw,
            (win.d4.1 - p.1) / (win.d4.1 - win.d4.0) * ph,
        )
    };
    // distance from a point to the box with top-left corner `b`
    let to_box = |q: (f64, f64), b: (f64, f64)| {
        let dx = (b.0 - q.0).max(q.0 - (b.0 + tw)).max(0.0);
        let dy = (b.1 - q.1).max(q.1 - (b.1 + th)).max(0.0);
        dx.hypot(dy)
    };
    let marks: Vec<(f64, f64)> = avoid.iter().map(px).collect();
    let mut placed: Vec<(f64, f64)> = Vec::new();
    levels
        .iter()
        .map(|pts| {
            let fits = |b: (f64, f64)| {
                b.0 >= 2.0
                    && b.0 + tw <= pw - 2.0
                    && b.1 >= 2.0
                    && b.1 + th <= ph - 2.0
                    && placed
                        .iter()
                        .all(|&q| (b.0 - q.0).abs() >= tw + 6.0 || (b.1 - q.1).abs() >= th + 6.0)
                    && marks.iter().all(|&m| to_box(m, b) >= 12.0)
            };
            let centre =
                |b: (f64, f64)| (b.0 + tw / 2.0 - pw / 2.0).hypot(b.1 + th / 2.0 - ph / 2.0);
            let best = pts
                .iter()
                .map(|p| (*p, px(p)))
                .filter(|&(_, b)| b.0.is_finite() && b.1.is_finite() && fits(b))
                .min_by(|a, b| centre(a.1).total_cmp(&centre(b.1)));
            best.map(|(p, b)| {
                placed.push(b);
                p
            })
        })
        .collect()
}

fn surfaces<DB: DrawingBackend>(chart: &mut Chart<DB>, scene: &MapScene) -> PlotResult<()> {
    let win = scene.window;
    let (sx, sy) = (win.d3.1 - win.d3.0, win.d4.1 - win.d4.0);
    // labels already placed (window fractions): a label that would land on
    // one slides along its curve (at r2 = 0 the curves share lines)
    let mut placed: Vec<(f64, f64)> = Vec::new();
    for s in Surface::ALL {
        if !s.is_cusp() && !scene.node_surfaces {
            continue;
        }
        let color = rgb(if s.is_cusp() {
            palette::CUSP_SURFACE
        } else {
            palette::NODE_SURFACE
        });
        let style = ShapeStyle {
            color: color.to_rgba(),
            filled: false,
            stroke_width: if s.is_cusp() { 2 } else { 1 },
        };
        let mut labelled = false;
        for line in s.sample(scene.r2, win.d3.0.max(1e-4), win.d3.1, 400) {
            for piece in clip_polyline(&line, win.d3, win.d4) {
                chart
                    .draw_series(LineSeries::new(piece.iter().copied(), style))
                    .map_err(pe)?;
                // one label per surface, on its longest visible piece,
                // kept inside the plot
                if labelled || piece.len() < 8 {
                    continue;
                }
                labelled = true;
                let at = |f: f64| {
                    let k = ((piece.len() - 1) as f64 * f.clamp(0.0, 1.0)) as usize;
                    let (x, y) = piece[k];
                    (
                        x.clamp(win.d3.0 + 0.02 * sx, win.d3.1 - 0.06 * sx),
                        y.clamp(win.d4.0 + 0.04 * sy, win.d4.1 - 0.02 * sy),
                    )
                };
                let free = |(x, y): (f64, f64)| {
                    placed
                        .iter()
                        .all(|&(u, v)| ((x - u) / sx).abs() > 0.06 || ((y - v) / sy).abs() > 0.035)
                };
                let f0 = surface_label_fraction(s);
                let (x, y) = [0.0, -0.08, 0.08, -0.16, 0.16, -0.24, 0.24, -0.32, 0.32]
                    .iter()
                    .map(|d| at(f0 + d))
                    .find(|&p| free(p))
                    .unwrap_or_else(|| at(f0));
                placed.push((x, y));
                chart
                    .draw_series([Text::new(
                        s.label(),
                        (x, y),
                        ("sans-serif", scene.style.font).into_font().color(&color),
                    )])
                    .map_err(pe)?;
            }
        }
    }
    Ok(())
}

/// `WTi(cusps,nodes)`.
fn wt_label(t: Topology) -> String {
    let (c, n) = t.cusps_nodes();
    format!("{}({c},{n})", t.label())
}

fn cell_labels<DB: DrawingBackend>(chart: &mut Chart<DB>, scene: &MapScene) -> PlotResult<()> {
    let win = scene.window;
    let Some(grid) = label_grid(win) else {
        return Ok(());
    };
    let (sx, sy) = (win.d3.1 - win.d3.0, win.d4.1 - win.d4.0);
    let place = |x: f64, y: f64| {
        let hpos = if x > win.d3.0 + 0.85 * sx {
            HPos::Right
        } else if x < win.d3.0 + 0.12 * sx {
            HPos::Left
        } else {
            HPos::Center
        };
        (hpos, y.clamp(win.d4.0 + 0.03 * sy, win.d4.1 - 0.03 * sy))
    };
    let mut leaders: Vec<Leader<Topology>> = Vec::new();
    let texts: Vec<(String, f64, f64)> = match scene.labels {
        CellLabels::None => return Ok(()),
        // a cell too thin for its label (a sliver like WT4 at the default
        // zoom) gets none: it would sit on the curves; the legend and the
        // hover name it, and zooming in brings it back
        CellLabels::Topologies => label_points(&grid, &classification_map(&grid, scene.r2))
            .into_iter()
            .map(|(t, x, y): (Topology, f64, f64)| {
                let (c, n) = t.cusps_nodes();
                (format!("{}({c},{n})", t.label()), x, y)
            })
            .collect(),
        CellLabels::FittingTopologies => {
            // the label's size in label-grid cells (text ~0.6 em per char)
            let (pw, ph) = chart.plotting_area().dim_in_pixel();
            let font = scene.style.font.saturating_sub(2).max(8) as f64;
            let (cw, chh) = (pw as f64 / grid.w() as f64, ph as f64 / grid.h() as f64);
            let half_h = ((0.5 * font) / chh).ceil() as usize;
            let half_w = |_: &Topology| ((0.5 * 8.0 * 0.6 * font) / cw).ceil() as usize;
            let (fitted, thin) =
                labels_with_leaders(&grid, &classification_map(&grid, scene.r2), half_w, half_h);
            leaders = thin;
            fitted
                .into_iter()
                .map(|(t, x, y): (Topology, f64, f64)| (wt_label(t), x, y))
                .collect()
        }
        CellLabels::Domains => {
            let doms: Vec<Option<Domain>> = (0..grid.w() * grid.h())
                .map(|k| {
                    let (x, y) = grid.at(k % grid.w(), k / grid.w());
                    (x > 0.0 && y > 0.0).then(|| domain(x, y, scene.r2))
                })
                .collect();
            label_points(&grid, &doms)
                .into_iter()
                .map(|(d, x, y)| (format!("domain {d} ({} cusps)", d.cusps()), x, y))
                .collect()
        }
    };
    let font = ("sans-serif", scene.style.font.saturating_sub(2).max(8)).into_font();
    // a thin band's label beside it on a light box, a line to the band
    for l in &leaders {
        let text = wt_label(l.class);
        // the text's size from its length (no font metrics: the same box on
        // every backend, and no font lookup that can fail)
        let px = scene.style.font.saturating_sub(2).max(8);
        let (tw, th) = ((0.6 * px as f64 * text.chars().count() as f64) as u32, px);
        let (pw, ph) = chart.plotting_area().dim_in_pixel();
        let (hx, hy) = (
            0.5 * (tw as f64 + 6.0) * sx / pw.max(1) as f64,
            0.5 * (th as f64 + 4.0) * sy / ph.max(1) as f64,
        );
        let (x, y) = l.at;
        chart
            .draw_series([PathElement::new(
                vec![l.anchor, (x, y)],
                rgb(palette::INK).stroke_width(1),
            )])
            .map_err(pe)?;
        chart
            .draw_series([Circle::new(
                l.anchor,
                2,
                ShapeStyle::from(&rgb(palette::INK)).filled(),
            )])
            .map_err(pe)?;
        chart
            .draw_series([Rectangle::new(
                [(x - hx, y - hy), (x + hx, y + hy)],
                ShapeStyle::from(&WHITE.mix(0.9)).filled(),
            )])
            .map_err(pe)?;
        chart
            .draw_series([Rectangle::new(
                [(x - hx, y - hy), (x + hx, y + hy)],
                rgb(palette::INK).stroke_width(1),
            )])
            .map_err(pe)?;
        chart
            .draw_series([Text::new(
                text,
                (x, y),
                font.clone()
                    .color(&rgb(palette::INK))
                    .pos(Pos::new(HPos::Center, VPos::Center)),
            )])
            .map_err(pe)?;
    }
    for (text, x, y) in texts {
        let (hpos, y) = place(x, y);
        chart
            .draw_series([Text::new(
                text,
                (x, y),
                ("sans-serif", scene.style.font.saturating_sub(2).max(8))
                    .into_font()
                    .color(&rgb(palette::INK))
                    .pos(Pos::new(hpos, VPos::Center)),
            )])
            .map_err(pe)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_sliver_too_thin_for_its_label_gets_none_until_zoomed_in() {
        let wt4 = |w: Window| topology_labels(w, 1.0).iter().any(|l| l.0 == Topology::WT4);
        let all = topology_labels(Window::DEFAULT, 1.0);
        assert!(all.iter().any(|l| l.0 == Topology::WT3) && all.len() >= 6);
        assert!(
            !wt4(Window::DEFAULT),
            "the thin WT4 band at r2 = 1 is not labelled"
        );
        // zoomed on the band it is wide enough
        let zoom = Window {
            d3: (3.0, 3.4),
            d4: (3.0, 3.4),
        };
        let c = classify(&Manipulator::new(3.2, 3.2, 1.0).unwrap()).wt;
        assert!(wt4(zoom) || c != Topology::WT4, "{c:?}");
    }

    use super::*;
    use crate::testing::{bitmap, pixel};

    #[test]
    fn a_thin_band_is_named_beside_it_with_a_leader_line() {
        for r2 in [1.0, 0.0, 0.5, 2.0] {
            let win = Window::DEFAULT;
            let fitted = topology_labels(win, r2);
            let leaders = topology_leaders(win, r2);
            // every topology of the label grid is named once, one way or the other
            let grid = label_grid(win).unwrap();
            let mut present: Vec<Topology> = classification_map(&grid, r2)
                .into_iter()
                .flatten()
                .collect();
            present.sort();
            present.dedup();
            let mut named: Vec<Topology> = fitted
                .iter()
                .map(|f| f.0)
                .chain(leaders.iter().map(|l| l.class))
                .collect();
            named.sort();
            assert_eq!(named, present, "r2 = {r2}");
            for l in &leaders {
                // the line ends on the band it names (an independent classify)
                let m = Manipulator::new(l.anchor.0, l.anchor.1, r2).unwrap();
                assert_eq!(classify(&m).wt, l.class, "r2 = {r2}: {l:?}");
                // the label is away from its anchor and from the other labels
                let (sx, sy) = (win.d3.1 - win.d3.0, win.d4.1 - win.d4.0);
                let (bw, bh) = (0.09 * sx, 0.025 * sy); // half a label, generously
                assert!(
                    (l.at.0 - l.anchor.0).abs() > bw || (l.at.1 - l.anchor.1).abs() > bh,
                    "{l:?}"
                );
                for f in &fitted {
                    assert!(
                        (l.at.0 - f.1).abs() > bw || (l.at.1 - f.2).abs() > bh,
                        "r2 = {r2}: {l:?} on {f:?}"
                    );
                }
            }
        }
        // the thin WT4 band at r2 = 1 gets a leader at the default zoom
        let leaders = topology_leaders(Window::DEFAULT, 1.0);
        assert!(
            leaders.iter().any(|l| l.class == Topology::WT4),
            "{leaders:?}"
        );
    }

    #[test]
    fn the_cell_under_a_point_has_its_topology_colour() {
        let (w, h) = (640, 520);
        let mut view = None;
        let buf = bitmap(w, h, |root| {
            view = Some(
                draw(
                    root,
                    &MapScene::page(1.0, Window::DEFAULT, Some((2.0, 1.5))),
                    Background::Pixels,
                )
                .unwrap(),
            );
        });
        let v = view.unwrap();
        // (3.5, 1.0) is WT3 at r2 = 1, (0.3, 4.5) is WT9
        for (d3, d4, t) in [(3.5, 1.0, Topology::WT3), (0.3, 4.5, Topology::WT9)] {
            let (u, y) = v.to_pixel(d3, d4);
            assert_eq!(pixel(&buf, w, u, y), palette::topology(t), "({d3}, {d4})");
        }
        assert_eq!(plot_size(w, h, FrameStyle::PANEL), v.size());
    }

    #[test]
    fn an_overlay_paints_the_scale_and_pending_cells() {
        let g = Grid::new((0.0, 5.0), (0.0, 5.0), 10, 10).unwrap();
        let mut values = vec![f64::NAN; 100];
        for (k, v) in values.iter_mut().enumerate().take(50) {
            *v = k as f64 / 50.0;
        }
        let o = Overlay {
            grid: &g,
            values: &values,
            range: (0.0, 1.0),
        };
        // top row, first cell: value 0 → bottom of the scale; last row: pending
        assert_eq!(o.color_at(0.2, 4.8), palette::scale(0.0));
        assert_eq!(o.color_at(0.2, 0.2), palette::PENDING);
        assert_eq!(o.value_at(0.2, 0.2), None);
        assert_eq!(o.color_at(6.0, 1.0), palette::INVALID);
        // drawn: each canvas pixel takes its grid cell's colour (two
        // blocks, so that the iso-lines run only between them)
        let values: Vec<f64> = (0..100)
            .map(|k| match (k % 10 < 5, k < 50) {
                (_, false) => f64::NAN,
                (true, true) => 0.25,
                (false, true) => 0.75,
            })
            .collect();
        let o = Overlay {
            values: &values,
            ..o
        };
        let (w, h) = (640, 520);
        let win = Window {
            d3: (0.0, 5.0),
            d4: (0.0, 5.0),
        };
        let mut view = None;
        let buf = bitmap(w, h, |root| {
            let scene = MapScene {
                overlay: Some(o),
                ..MapScene::page(1.0, win, None)
            };
            view = Some(draw(root, &scene, Background::Pixels).unwrap());
        });
        let v = view.unwrap();
        let cases = [
            (0.6, 4.6, 0.25),
            (1.8, 2.8, 0.25),
            (3.6, 4.8, 0.75),
            (4.4, 3.2, 0.75),
            (1.1, 0.4, f64::NAN),
        ];
        for (k, (d3, d4, value)) in cases.into_iter().enumerate() {
            let (u, y) = v.to_pixel(d3, d4);
            let want = if value.is_nan() {
                palette::PENDING
            } else {
                palette::scale(value)
            };
            assert_eq!(pixel(&buf, w, u, y), want, "point {k}: ({d3}, {d4})");
        }
    }

    #[test]
    fn iso_labels_keep_apart_clear_of_the_marker_and_inside_the_plot() {
        let win = Window::DEFAULT;
        let (plot, text) = ((500.0, 400.0), (26.0, 11.0));
        // three nearly coincident vertical lines through the middle, one at
        // d3 = 2.2 whose label would hang over the marker, one far left;
        // the marker sits in the middle
        let line = |x: f64| (0..=50).map(|k| (x, 0.1 * k as f64)).collect::<Vec<_>>();
        let levels = vec![line(2.5), line(2.55), line(2.2), line(2.6), line(0.3)];
        let marker = (2.5, 2.5);
        let at = iso_label_points(&levels, win, &[marker], plot, text);
        let placed: Vec<(f64, f64)> = at.iter().flatten().copied().collect();
        assert_eq!(placed.len(), 5, "{at:?}");
        let px = |p: (f64, f64)| (p.0 / 5.0 * 500.0, (5.0 - p.1) / 5.0 * 400.0);
        let m = px(marker);
        for (k, &p) in placed.iter().enumerate() {
            let b = px(p);
            assert!(
                b.0 >= 2.0 && b.0 + 26.0 <= 498.0 && b.1 >= 2.0 && b.1 + 11.0 <= 398.0,
                "{p:?}"
            );
            // the text box keeps 12 px from the marker's centre
            let dx = (b.0 - m.0).max(m.0 - b.0 - 26.0).max(0.0);
            let dy = (b.1 - m.1).max(m.1 - b.1 - 11.0).max(0.0);
            assert!(dx.hypot(dy) >= 12.0, "label {k} over the marker: {p:?}");
            for &q in &placed[..k] {
                let c = px(q);
                assert!(
                    (b.0 - c.0).abs() >= 32.0 || (b.1 - c.1).abs() >= 17.0,
                    "{p:?} on {q:?}"
                );
            }
        }
        // a line wholly at the bottom edge has no room for its text
        let bottom = vec![(0..50).map(|k| (0.1 * k as f64, 0.05)).collect::<Vec<_>>()];
        assert_eq!(iso_label_points(&bottom, win, &[], plot, text), vec![None]);
    }
}
