//! Panel `#param-map`: the (d3, d4) plane for the current r2, coloured by
//! topology, with the seven classification curves.

use crate::canvas::{blit, clear, image_data, raster};
use crate::palette::{light, WT};
use crate::plot::{clip_polyline, fill_area, frame, pe, svg_document, Target};
use crate::view::View;
use ortho3r_core::classify::{classify, Topology};
use ortho3r_core::maps::{classification_map, Grid};
use ortho3r_core::surfaces::Surface;
use ortho3r_core::Manipulator;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::{HtmlCanvasElement, ImageData};

/// The visible window of the parameter plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// d3 range.
    pub d3: (f64, f64),
    /// d4 range.
    pub d4: (f64, f64),
}

impl Window {
    /// The default window `[0, 5] × [0, 5]`.
    pub const DEFAULT: Window = Window {
        d3: (0.0, 5.0),
        d4: (0.0, 5.0),
    };

    /// Zooms by `factor` (< 1 zooms in) about `(cx, cy)`.
    pub fn zoom(&self, cx: f64, cy: f64, factor: f64) -> Window {
        let f = factor.clamp(0.1, 10.0);
        let sc = |(a, b): (f64, f64), c: f64| (c - (c - a) * f, c + (b - c) * f);
        let w = Window {
            d3: sc(self.d3, cx),
            d4: sc(self.d4, cy),
        };
        let span = w.d3.1 - w.d3.0;
        if !(0.01..=100.0).contains(&span) {
            *self
        } else {
            w
        }
    }
}

/// Fill of a map pixel: its topology's colour lightened, white where the
/// parameters are not a manipulator.
fn class_fill(t: Option<Topology>) -> (u8, u8, u8) {
    match t {
        Some(t) => light(WT[t.index() - 1], 0.35),
        None => (255, 255, 255),
    }
}

/// Cached classification raster (recomputed only when r2, the window or
/// the canvas size change).
pub struct Cache {
    key: (f64, Window, usize, usize),
    image: ImageData,
    labels: Vec<(Topology, f64, f64)>,
}

/// Where the topology labels go: the deepest point of each cell of a
/// 96×78 classification of the window.
fn label_points_for(win: Window, r2: f64) -> Result<Vec<(Topology, f64, f64)>, String> {
    let lg = Grid::new(win.d3, win.d4, 96, 78).map_err(|e| e.to_string())?;
    Ok(ortho3r_core::maps::label_points(
        &lg,
        &classification_map(&lg, r2),
    ))
}

/// Draws the panel; returns the pixel↔value transform of its plot area.
/// An iso-value overlay to draw instead of the topology colours: the grid
/// it was computed on, its values (`NaN` = not yet computed) and the top of
/// the colour scale.
pub struct OverlayData<'a> {
    /// Grid of the values.
    pub grid: &'a Grid,
    /// Row-major values.
    pub values: &'a [f64],
    /// Value mapped to the top of the colour scale.
    pub vmax: f64,
}

/// Draws the panel on its canvas (topology raster cached).
pub fn draw(
    canvas: &HtmlCanvasElement,
    r2: f64,
    win: Window,
    selected: (f64, f64),
    cache: &mut Option<Cache>,
    overlay: Option<OverlayData>,
) -> Result<View, String> {
    clear(canvas)?;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("canvas backend")?;
    let root = backend.into_drawing_area();
    draw_on(&root, Some((canvas, cache)), r2, win, selected, overlay)
}

/// The panel as an SVG document.
pub fn svg(
    r2: f64,
    win: Window,
    selected: (f64, f64),
    overlay: Option<OverlayData>,
    w: u32,
    h: u32,
) -> Result<String, String> {
    svg_document(w, h, |root| draw_on(root, None, r2, win, selected, overlay))
}

type CanvasAndCache<'a> = (&'a HtmlCanvasElement, &'a mut Option<Cache>);

/// Draws the panel on any plotters drawing area (`canvas = None`: vector
/// output, backgrounds as rectangles).
pub fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    canvas: Option<CanvasAndCache>,
    r2: f64,
    win: Window,
    selected: (f64, f64),
    overlay: Option<OverlayData>,
) -> Result<View, String>
where
    DB::ErrorType: 'static,
{
    let (mut chart, view) = frame(root, win.d3, win.d4, "d3 / d2", "d4 / d2")?;
    let (w, h) = view.size();
    let target = match &canvas {
        Some((c, _)) => Target::Canvas(c),
        None => Target::Vector { cells: 160 },
    };
    let class_colors =
        |xs: &[f64], ys: &[f64]| {
            let mut c = Vec::with_capacity(xs.len() * ys.len());
            for &d4 in ys {
                c.extend(xs.iter().map(|&d3| {
                    class_fill(Manipulator::new(d3, d4, r2).ok().map(|m| classify(&m).wt))
                }));
            }
            c
        };
    let labels = match canvas {
        Some((cv, cache)) => {
            let key = (r2, win, w, h);
            if cache.as_ref().map(|c| c.key) != Some(key) {
                let grid = Grid::new(win.d3, win.d4, w, h).map_err(|e| e.to_string())?;
                let classes = classification_map(&grid, r2);
                let buf = raster(w, h, |i, j| class_fill(classes[j * w + i]));
                *cache = Some(Cache {
                    key,
                    image: image_data(&buf, w, h)?,
                    labels: label_points_for(win, r2)?,
                });
            }
            match cache.as_ref() {
                Some(c) => {
                    blit(cv, &c.image, view.px.0, view.py.0)?;
                    c.labels.clone()
                }
                None => Vec::new(),
            }
        }
        None => {
            fill_area(&target, &mut chart, &view, class_colors)?;
            label_points_for(win, r2)?
        }
    };
    if let Some(o) = &overlay {
        fill_area(&target, &mut chart, &view, |xs, ys| {
            let mut c = Vec::with_capacity(xs.len() * ys.len());
            for &d4 in ys {
                for &d3 in xs {
                    let gi = ((d3 - o.grid.d3_min) / (o.grid.d3_max - o.grid.d3_min)
                        * o.grid.w as f64)
                        .floor();
                    let gj = ((o.grid.d4_max - d4) / (o.grid.d4_max - o.grid.d4_min)
                        * o.grid.h as f64)
                        .floor();
                    c.push(
                        if gi < 0.0 || gj < 0.0 || gi >= o.grid.w as f64 || gj >= o.grid.h as f64 {
                            (255, 255, 255)
                        } else {
                            let v = o.values[gj as usize * o.grid.w + gi as usize];
                            if v.is_finite() {
                                crate::palette::viridis(v / o.vmax)
                            } else {
                                (235, 235, 235)
                            }
                        },
                    );
                }
            }
            c
        })?;
        let step = if o.vmax > 0.5 { 0.1 } else { 0.05 };
        let mut level = step;
        while level < o.vmax {
            let segs = ortho3r_core::maps::iso_segments(o.grid, o.values, level);
            chart
                .draw_series(segs.iter().filter_map(|sg| {
                    let inside = |p: &(f64, f64)| {
                        p.0 >= win.d3.0 && p.0 <= win.d3.1 && p.1 >= win.d4.0 && p.1 <= win.d4.1
                    };
                    (inside(&sg[0]) && inside(&sg[1]))
                        .then(|| PathElement::new(vec![sg[0], sg[1]], WHITE.stroke_width(1)))
                }))
                .map_err(pe)?;
            if let Some(sg) = segs.get(segs.len() / 2) {
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{level:.2}"),
                        sg[0],
                        ("sans-serif", 11).into_font().color(&WHITE),
                    )))
                    .map_err(pe)?;
            }
            level += step;
        }
    }
    for s in Surface::ALL {
        let color = if s.is_cusp() {
            RGBColor(0, 0, 0)
        } else {
            RGBColor(90, 90, 90)
        };
        for line in s.sample(r2, win.d3.0.max(1e-4), win.d3.1, 400) {
            for piece in clip_polyline(&line, win.d3, win.d4) {
                let style = ShapeStyle {
                    color: color.to_rgba(),
                    filled: false,
                    stroke_width: if s.is_cusp() { 2 } else { 1 },
                };
                chart
                    .draw_series(LineSeries::new(piece.iter().copied(), style))
                    .map_err(pe)?;
                let k = ((piece.len() - 1) as f64 * s.label_fraction()) as usize;
                if let Some(&(x, y)) = piece.get(k) {
                    chart
                        .draw_series(std::iter::once(Text::new(
                            s.label(),
                            (x, y),
                            ("sans-serif", 13).into_font().color(&color),
                        )))
                        .map_err(pe)?;
                }
            }
        }
    }
    // topology labels WTi(cusps, nodes) at the deepest point of each cell
    if overlay.is_none() {
        for (t, lx, ly) in labels {
            let (c, n) = t.cusps_nodes();
            // keep labels inside the plot: right-align near the right edge,
            // step down from the top edge
            let (sx, sy) = (win.d3.1 - win.d3.0, win.d4.1 - win.d4.0);
            let hpos = if lx > win.d3.0 + 0.88 * sx {
                plotters::style::text_anchor::HPos::Right
            } else {
                plotters::style::text_anchor::HPos::Center
            };
            let ly = ly.min(win.d4.1 - 0.03 * sy);
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{}({c},{n})", t.label()),
                    (lx, ly),
                    ("sans-serif", 11)
                        .into_font()
                        .color(&RGBColor(30, 30, 30))
                        .pos(plotters::style::text_anchor::Pos::new(
                            hpos,
                            plotters::style::text_anchor::VPos::Center,
                        )),
                )))
                .map_err(pe)?;
        }
    }
    let (x, y) = selected;
    if x >= win.d3.0 && x <= win.d3.1 && y >= win.d4.0 && y <= win.d4.1 {
        chart
            .draw_series([
                Circle::new((x, y), 7, ShapeStyle::from(&WHITE).filled()),
                Circle::new((x, y), 7, ShapeStyle::from(&BLACK).stroke_width(2)),
            ])
            .map_err(pe)?;
    }
    root.present().map_err(pe)?;
    Ok(view)
}
