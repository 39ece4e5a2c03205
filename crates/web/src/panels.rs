//! The four panels drawn from the page state with `ortho3r-plot`: on their
//! canvases (raster backgrounds blitted as one `ImageData`) or as SVG
//! documents for export (the same drawing, backgrounds as rectangles).

use crate::canvas::{blit, clear};
use crate::state::PageState;
use ortho3r_plot::arm::{self, ArmScene};
use ortho3r_plot::front::{self, FrontPoint, FrontScene};
use ortho3r_plot::joint_space::{self, JointScene};
use ortho3r_plot::param_map::{self, MapScene, Overlay};
use ortho3r_plot::raster::{Background, Raster};
use ortho3r_plot::section::{self, PathMarks, SectionScene};
use ortho3r_plot::view::{View, Window};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

/// The panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// `#param-map`.
    Map,
    /// `#section`.
    Section,
    /// `#joint-space`.
    Joint,
    /// `#arm`.
    Arm,
    /// `#design-front`: the Pareto front of the design study.
    Front,
}

impl Panel {
    /// All five.
    pub const ALL: [Panel; 5] = [
        Panel::Map,
        Panel::Section,
        Panel::Joint,
        Panel::Arm,
        Panel::Front,
    ];

    /// The canvas id.
    pub fn id(self) -> &'static str {
        match self {
            Panel::Map => "param-map",
            Panel::Section => "section",
            Panel::Joint => "joint-space",
            Panel::Arm => "arm",
            Panel::Front => "design-front",
        }
    }

    /// The panel of a canvas id.
    pub fn from_id(id: &str) -> Option<Panel> {
        Panel::ALL.into_iter().find(|p| p.id() == id)
    }
}

/// The cached topology raster of the map, keyed by what it depends on.
#[derive(Debug, Clone)]
pub struct ClassCache {
    key: (u64, Window, usize, usize),
    raster: Raster,
}

fn map_scene<'a>(
    s: &'a PageState,
    cached: Option<&'a Raster>,
    markers: &'a [(f64, f64)],
) -> MapScene<'a> {
    let m = s.man();
    MapScene {
        overlay: s.overlay.as_ref().map(|o| Overlay {
            grid: &o.plan.grid,
            values: &o.plan.values,
            range: s.overlay_range(),
        }),
        cached,
        markers,
        style: s.style(),
        ..MapScene::page(m.r2(), s.window, Some((m.d3(), m.d4())))
    }
}

/// The front plot's points (objective space) of the design study.
pub fn front_points(s: &PageState) -> Vec<FrontPoint> {
    let Some(d) = &s.design else {
        return Vec::new();
    };
    let (x, y, c) = crate::design::axes(&d.search.query);
    d.front
        .iter()
        .map(|r| FrontPoint {
            x: r.eval.value(x),
            y: r.eval.value(y),
            c: c.map(|c| r.eval.value(c)),
            wt: r.eval.wt,
            on_bound: !r.on_bound.is_empty(),
        })
        .collect()
}

/// Draws a panel on any backend; `bg` says how rasters reach it.
pub fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panel: Panel,
    s: &PageState,
    cached: Option<&Raster>,
    bg: Background,
) -> Result<Option<View>, String> {
    let e = |e: ortho3r_plot::PlotError| e.to_string();
    match panel {
        Panel::Map => {
            let markers = s.design_markers();
            param_map::draw(root, &map_scene(s, cached, &markers), bg)
                .map(Some)
                .map_err(e)
        }
        Panel::Front => {
            let points = front_points(s);
            let Some(d) = &s.design else {
                root.fill(&WHITE).map_err(|x| x.to_string())?;
                return Ok(None);
            };
            let (x, y, _) = crate::design::axes(&d.search.query);
            // the evaluated feasible designs, faint (at most 4,000)
            let feasible: Vec<(f64, f64)> = d
                .search
                .evals
                .iter()
                .filter(|e| e.feasible)
                .map(|e| (e.value(x), e.value(y)))
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect();
            let step = feasible.len().div_ceil(4000).max(1);
            let cloud: Vec<(f64, f64)> = feasible.into_iter().step_by(step).collect();
            let c_range = points
                .iter()
                .filter_map(|p| p.c)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            let scene = FrontScene {
                points: &points,
                cloud: &cloud,
                selected: s.design_selected.or(s.design_hover),
                labels: (x.name(), y.name()),
                c_range,
                style: s.style(),
            };
            front::draw(root, &scene).map(Some).map_err(e)
        }
        Panel::Section => {
            let trail = s.trail();
            let line = s
                .lab
                .tracked
                .as_ref()
                .map(|(p, _)| ortho3r_plot::path_lab::section_line(p))
                .unwrap_or_default();
            let (ends, births) = s
                .lab
                .tracked
                .as_ref()
                .map(|(_, t)| ortho3r_plot::path_lab::event_points(t))
                .unwrap_or_default();
            let scene = SectionScene {
                picked: s.section_mark(),
                trail: &trail,
                disc: s.task_disc(),
                path: PathMarks {
                    line: &line,
                    vertices: &s.lab.poly.vertices,
                    ends: &ends,
                    births: &births,
                },
                style: s.style(),
                ..SectionScene::of(&s.sel.analysis)
            };
            section::draw(root, &scene, bg).map(Some).map_err(e)
        }
        Panel::Joint => {
            let marks: Vec<[f64; 2]> = s.postures().iter().map(|q| [q[1], q[2]]).collect();
            let path = s.joint_path();
            let branches = s
                .lab
                .tracked
                .as_ref()
                .map(|(_, t)| ortho3r_plot::path_lab::branch_curves(t, Some(s.lab.chosen)))
                .unwrap_or_default();
            let scene = JointScene {
                max_at: Some(s.sel.kinv.max_at),
                marks: &marks,
                mark_offset: s.lab.animated.unwrap_or(0),
                path: &path,
                branches: &branches,
                heat: s.heat,
                style: s.style(),
                ..JointScene::of(&s.sel.analysis)
            };
            joint_space::draw(root, &scene, bg).map(Some).map_err(e)
        }
        Panel::Arm => {
            let mut postures = s.postures();
            let caption = if postures.is_empty() {
                // by default, the best-conditioned posture
                let m = s.sel.kinv.max_at;
                postures = vec![[0.0, m[0], m[1]]];
                "the posture of max K⁻¹ (click the section for others)".to_string()
            } else if let Some(a) = &s.anim {
                a.caption
                    .clone()
                    .unwrap_or_else(|| "changing posture without meeting a singularity".into())
            } else if s.picked.is_none() && s.posture_pair.is_empty() && s.lab.tracked.is_some() {
                format!(
                    "{} posture{} of the path's first point",
                    postures.len(),
                    if postures.len() == 1 { "" } else { "s" }
                )
            } else {
                format!(
                    "{} posture{} of the point",
                    postures.len(),
                    if postures.len() == 1 { "" } else { "s" }
                )
            };
            arm::draw(
                root,
                &ArmScene {
                    manipulator: &s.sel.man,
                    postures: &postures,
                    color_offset: s.lab.animated.unwrap_or(0),
                    caption: &caption,
                    font: s.style().font,
                },
            )
            .map(|()| None)
            .map_err(e)
        }
    }
}

/// Draws a panel on its canvas; the map's topology raster is cached.
pub fn draw_canvas(
    canvas: &HtmlCanvasElement,
    panel: Panel,
    s: &PageState,
    cache: &mut Option<ClassCache>,
) -> Result<Option<View>, String> {
    clear(canvas)?;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no canvas backend")?;
    let root = backend.into_drawing_area();
    let mut painter = |r: &Raster, at: (i32, i32)| blit(canvas, r, at);
    let cached = if panel == Panel::Map && s.overlay.is_none() {
        let (w, h) = param_map::plot_size(canvas.width(), canvas.height(), s.style());
        let key = (s.man().r2().to_bits(), s.window, w, h);
        if cache.as_ref().map(|c| c.key) != Some(key) {
            *cache = Some(ClassCache {
                key,
                // classified at CSS pixels, enlarged to the device pixels
                raster: if s.dpr > 1.0 {
                    let css = |v: usize| ((v as f64 / s.dpr).ceil() as usize).max(1);
                    param_map::class_raster(s.window, s.man().r2(), css(w), css(h)).resized(w, h)
                } else {
                    param_map::class_raster(s.window, s.man().r2(), w, h)
                },
            });
        }
        cache.as_ref().map(|c| &c.raster)
    } else {
        None
    };
    draw_on(&root, panel, s, cached, Background::Painter(&mut painter))
}

/// The legend strip of an exported panel: a title (the panel, the
/// manipulator, its topology) and the panel's colour keys.
pub fn export_legend(
    panel: Panel,
    s: &PageState,
) -> (String, Vec<(String, ortho3r_plot::palette::Rgb)>) {
    use ortho3r_plot::palette;
    let m = s.man();
    let what = match panel {
        Panel::Map => "parameter plane (d3, d4)",
        Panel::Section => "workspace half-section (ρ, z)",
        Panel::Joint => "joint space (θ2, θ3)",
        Panel::Arm => "arm",
        Panel::Front => "design study: Pareto front",
    };
    let title = format!(
        "ortho3r — {what} — (d3, d4, r2) = ({}, {}, {}), {}",
        m.d3(),
        m.d4(),
        m.r2(),
        s.sel.class.wt.label()
    );
    let id = match panel {
        Panel::Map => "wt-legend",
        Panel::Section => "section-legend",
        Panel::Joint => "joint-legend",
        Panel::Arm => "posture-legend",
        Panel::Front => "",
    };
    let mut entries: Vec<(String, palette::Rgb)> = palette::legend()
        .into_iter()
        .find(|(k, _)| *k == id)
        .map(|(_, e)| e)
        .unwrap_or_default();
    if let (Panel::Map, Some(o)) = (panel, &s.overlay) {
        let (lo, hi) = s.overlay_range();
        // the scale's values once there are values (the page says "…")
        let known = s.overlay_scale_known();
        let value = |v: f64| {
            if known {
                format!("{v:.3}")
            } else {
                "…".into()
            }
        };
        entries = vec![
            (
                format!("{} = {}", o.plan.index.label(), value(lo)),
                palette::scale(0.0),
            ),
            (value(0.5 * (lo + hi)), palette::scale(0.5)),
            (value(hi), palette::scale(1.0)),
        ];
        // an image of a map not finished says so
        let pct = o.percent();
        match (&o.failed, o.done()) {
            (Some(_), _) => entries.push((
                format!("map stopped at {pct} % (grey: not computed)"),
                palette::PENDING,
            )),
            (None, false) => entries.push((
                format!("map in progress: {pct} % (grey: not computed yet)"),
                palette::PENDING,
            )),
            (None, true) => {}
        }
    }
    (title, entries)
}

/// A panel as an SVG document of `w × h` pixels with its legend strip
/// below (the export: the parameters and the colour keys in the image).
pub fn svg_with_legend(panel: Panel, s: &PageState, w: u32, h: u32) -> Result<String, String> {
    let (title, entries) = export_legend(panel, s);
    let font = s.style().font;
    let strip = ortho3r_plot::legend::strip_height(&title, &entries, w, font);
    let cells = match panel {
        Panel::Map => 160,
        Panel::Section => 240,
        _ => 180,
    };
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (w, h + strip)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (top, bottom) = root.split_vertically(h);
        // the strip first: the panel's drawing ends by presenting the
        // document (the SVG backend writes it once)
        ortho3r_plot::legend::draw_strip(&bottom, &title, &entries, font)
            .map_err(|e| e.to_string())?;
        draw_on(&top, panel, s, None, Background::Cells(cells))?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// Draws a panel with its legend strip on `canvas` (sized here to the
/// panel's `w × h` plus the strip): the PNG export.
pub fn draw_with_legend(
    canvas: &HtmlCanvasElement,
    panel: Panel,
    s: &PageState,
    w: u32,
    h: u32,
) -> Result<(), String> {
    let (title, entries) = export_legend(panel, s);
    let font = s.style().font;
    let strip = ortho3r_plot::legend::strip_height(&title, &entries, w, font);
    canvas.set_width(w);
    canvas.set_height(h + strip);
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no canvas backend")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (top, bottom) = root.split_vertically(h);
    let mut painter = |r: &Raster, at: (i32, i32)| blit(canvas, r, at);
    draw_on(&top, panel, s, None, Background::Painter(&mut painter))?;
    ortho3r_plot::legend::draw_strip(&bottom, &title, &entries, font).map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}
