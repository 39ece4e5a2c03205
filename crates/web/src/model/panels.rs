//! The panels drawn from the page state with `ortho3r-plot` on any backend:
//! scenes, drawing (the joint stops over them), the export's legend strip, the
//! SVG document; the browser draws the same scenes (`crate::browser::view`).

use crate::model::general_panels::{joint_stops, section_stops};
use crate::model::state::PageState;
use ortho3r_core::kinematics::Joints;
use ortho3r_plot::arm::{self, ArmScene};
use ortho3r_plot::front::{self, FrontData, FrontPoint};
use ortho3r_plot::joint_space::{self, JointScene};
use ortho3r_plot::param_map::{self, MapScene, Overlay};
use ortho3r_plot::raster::{Background, Raster};
use ortho3r_plot::section::{self, SectionScene};
use ortho3r_plot::view::View;
use plotters::coord::Shift;
use plotters::prelude::*;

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

    /// The panel a `?embed=NAME` asks for: `map`, `section`, `joint`, `arm`
    /// (or the canvas ids `param-map`, `joint-space`); anything else is
    /// refused with what is accepted.
    pub fn embedded(name: &str) -> Result<Panel, String> {
        match name {
            "map" | "param-map" => Ok(Panel::Map),
            "section" => Ok(Panel::Section),
            "joint" | "joint-space" => Ok(Panel::Joint),
            "arm" => Ok(Panel::Arm),
            other => Err(format!(
                "?embed= takes map, section, joint or arm (not \"{}\"): showing the whole page",
                other.chars().take(40).collect::<String>()
            )),
        }
    }
}

pub(crate) fn map_scene<'a>(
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

/// The front plot's data (objective space) of the design study: its
/// points, and at most 4,000 evaluated feasible designs as a faint cloud.
pub fn front_data(s: &PageState) -> Option<FrontData> {
    let d = s.design.as_ref()?;
    Some(FrontData::new(
        &d.search.query,
        &d.front,
        &d.search.evals,
        4000,
    ))
}

/// The front plot's points (for hit-testing a pointer).
pub fn front_points(s: &PageState) -> Vec<FrontPoint> {
    front_data(s).map(|f| f.points).unwrap_or_default()
}

/// Draws the map without its selection ring (the page keeps this picture
/// and draws the ring on copies of it).
pub fn draw_map_base<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    cached: Option<&Raster>,
    bg: Background,
) -> Result<View, String> {
    let markers = s.design_markers();
    let scene = MapScene {
        selected: None,
        ..map_scene(s, cached, &markers)
    };
    param_map::draw(root, &scene, bg).map_err(|e| e.to_string())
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
        Panel::Map if s.shows_classes() => crate::model::class_panel::draw(root, s, bg),
        Panel::Map => param_map::draw(root, &map_scene(s, cached, &s.design_markers()), bg)
            .map(Some)
            .map_err(e),
        Panel::Front => match front_data(s) {
            Some(f) => {
                let selected = s.design_selected.or(s.design_hover);
                front::draw(root, &f.scene(selected, s.style()))
                    .map(Some)
                    .map_err(e)
            }
            None => {
                root.fill(&WHITE).map_err(|x| x.to_string())?;
                Ok(None)
            }
        },
        Panel::Section => section_stops(root, s, draw_section(root, s, bg)).map_err(e),
        Panel::Joint => joint_stops(root, s, draw_joint(root, s, bg)).map_err(e),
        Panel::Arm => draw_arm(root, s).map(|()| None).map_err(e),
    }
}

/// The section: curves, regions, the clicked point, the posture change's
/// trail, the task disc, the path lab's path and its events.
fn draw_section<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    bg: Background,
) -> ortho3r_plot::PlotResult<View> {
    if let Some(g) = &s.general {
        return crate::model::general_panels::section(root, s, g, bg);
    }
    let trail = s.trail();
    let lab = s.lab.drawing();
    let scene = SectionScene {
        picked: s.section_mark(),
        trail: &trail,
        disc: s.task_disc(),
        path: s.lab.marks(&lab),
        style: s.style(),
        window: s.section_view.window,
        ..SectionScene::of(&s.sel.analysis)
    };
    section::draw(root, &scene, bg)
}

/// The joint space: curves, aspects (or the heat map), the postures, the
/// posture change's path, the path lab's branches.
fn draw_joint<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    bg: Background,
) -> ortho3r_plot::PlotResult<View> {
    if let Some(g) = &s.general {
        return crate::model::general_panels::joint(root, s, g, bg);
    }
    let marks: Vec<[f64; 2]> = s.postures().iter().map(|q| [q[1], q[2]]).collect();
    let path = s.joint_path();
    let branches = s.lab.branch_curves();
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
    joint_space::draw(root, &scene, bg)
}

/// The postures the arm view shows and its caption saying which.
pub fn arm_postures(s: &PageState) -> (Vec<Joints>, String) {
    let mut postures = s.postures();
    let plural = |n: usize| if n == 1 { "" } else { "s" };
    let caption = if postures.is_empty() {
        // by default, the best-conditioned posture
        let m = match &s.general {
            Some(g) => g.kinv.max_at,
            None => s.sel.kinv.max_at,
        };
        postures = vec![[0.0, m[0], m[1]]];
        "the posture of max K⁻¹ (click the section for others)".to_string()
    } else if let Some(a) = &s.anim {
        a.caption
            .clone()
            .unwrap_or_else(|| "changing posture without meeting a singularity".into())
    } else if let (Some(b), None, Some((_, t))) = (s.lab.animated, &s.picked, &s.lab.tracked) {
        // a branch animated along the path has arrived
        crate::model::path_lab::animation_caption(t, b, true)
    } else if s.picked.is_none() && s.posture_pair.is_empty() && s.lab.tracked.is_some() {
        let n = postures.len();
        format!("{n} posture{} of the path's first point", plural(n))
    } else {
        let n = postures.len();
        format!("{n} posture{} of the point", plural(n))
    };
    (postures, caption)
}

/// The arm in every posture shown, with a caption saying which.
fn draw_arm<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
) -> ortho3r_plot::PlotResult<()> {
    let (postures, caption) = arm_postures(s);
    let robot = match &s.general {
        Some(g) => g.robot,
        None => ortho3r_core::Robot::family(&s.sel.man),
    };
    arm::draw(
        root,
        &ArmScene {
            robot: &robot,
            postures: &postures,
            color_offset: s.lab.animated.unwrap_or(0),
            caption: &caption,
            font: s.style().font,
        },
    )
}

/// The legend strip of an exported panel: a title (the panel, the
/// manipulator, its topology) and the panel's colour keys.
pub fn export_legend(
    panel: Panel,
    s: &PageState,
) -> (String, Vec<(String, ortho3r_plot::palette::Rgb)>) {
    use ortho3r_plot::palette;
    let m = s.man();
    let classes = crate::model::class_panel::export_what(s);
    let what = match panel {
        Panel::Map if s.shows_classes() => classes.as_str(),
        Panel::Map => "parameter plane (d3, d4)",
        Panel::Section => "workspace half-section (ρ, z)",
        Panel::Joint => "joint space (θ2, θ3)",
        Panel::Arm => "arm",
        Panel::Front => "design study: Pareto front",
    };
    let title = match &s.general {
        Some(g) => crate::model::general_panels::export_title(what, m, g),
        None => format!(
            "ortho3r — {what} — (d3, d4, r2) = ({}, {}, {}), {}",
            m.d3(),
            m.d4(),
            m.r2(),
            s.sel.class.wt.label()
        ),
    };
    let id = match panel {
        Panel::Map => "wt-legend",
        Panel::Section => "section-legend",
        Panel::Joint => "joint-legend",
        Panel::Arm => "posture-legend",
        Panel::Front => "",
    };
    let mut entries = crate::model::legends::shown(id, s);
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

#[cfg(test)]
mod embed_tests {
    use super::Panel;

    #[test]
    fn an_embed_name_is_a_panel_or_a_sentence() {
        assert_eq!(Panel::embedded("section"), Ok(Panel::Section));
        assert_eq!(Panel::embedded("joint-space"), Ok(Panel::Joint));
        let e = Panel::embedded("bogus").unwrap_err();
        assert!(
            e.contains("map, section, joint or arm") && e.contains("\"bogus\""),
            "{e}"
        );
    }
}
