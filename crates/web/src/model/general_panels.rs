//! The panels of a robot outside the family: the section and the joint
//! space as its general analysis finds them ([`ortho3r_plot::robot`]), with
//! the page's marks (the section's zoom, the clicked point, its postures),
//! and the title of their exports; the joint stops over either robot's
//! section and joint space ([`ortho3r_plot::limits`]).

use crate::model::robot_edit::General;
use crate::model::state::PageState;
use ortho3r_core::Manipulator;
use ortho3r_plot::raster::Background;
use ortho3r_plot::robot::{self, RobotMarks};
use ortho3r_plot::view::View;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The section: regions, images, cusps, nodes, the clicked point ×, the
/// path lab's path and its events, the animation's trail, in the
/// section's zoom window.
pub fn section<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    g: &General,
    bg: Background,
) -> ortho3r_plot::PlotResult<View> {
    let trail = s.trail();
    let lab = s.lab.drawing();
    let marks = RobotMarks {
        window: s.section_view.window,
        picked: s.section_mark(),
        trail: &trail,
        path: s.lab.marks(&lab),
        ..Default::default()
    };
    robot::section(root, &g.scene, s.style(), marks, bg)
}

/// The joint space: aspects, curves, cusps' postures, the postures shown ×
/// (a clicked point's, a path's first point's, an animated branch's) and
/// the path lab's branches.
pub fn joint<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    g: &General,
    bg: Background,
) -> ortho3r_plot::PlotResult<View> {
    let postures: Vec<[f64; 2]> = s.postures().iter().map(|q| [q[1], q[2]]).collect();
    let branches = s.lab.branch_curves();
    let path = s.joint_path();
    let marks = RobotMarks {
        postures: &postures,
        mark_offset: s.lab.animated.unwrap_or(0),
        branches: &branches,
        joint_path: &path,
        ..Default::default()
    };
    robot::joint_space(root, &g.scene, s.style(), marks, bg)
}

/// The title of an exported panel of the robot: its lengths, twists and
/// what was found (no WT label: it is the family's).
pub fn export_title(what: &str, m: Manipulator, g: &General) -> String {
    let geo = &g.scene.geometry;
    format!(
        "ortho3r — {what} — (d3, d4, r2) = ({}, {}, {}), α2 = {}°, α3 = {}°, r3 = {}: {}",
        m.d3(),
        m.d4(),
        m.r2(),
        g.twist.alpha2,
        g.twist.alpha3,
        g.twist.r3,
        if geo.cuspidal {
            format!("cuspidal, {} cusps", geo.cusps)
        } else {
            "not cuspidal".to_string()
        }
    )
}

/// Over a drawn section (`drawn`, its transform): the veil of the
/// solutions lost to the stops and the images of the stops' faces
/// (nothing more without stops).
pub fn section_stops<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    drawn: ortho3r_plot::PlotResult<View>,
) -> ortho3r_plot::PlotResult<Option<View>> {
    let view = drawn?;
    if let Some(t) = &s.stops {
        ortho3r_plot::limits::section_veil(root, &view, &t.veil)?;
        let w = (2.0 * s.dpr).round().max(1.0) as u32;
        ortho3r_plot::limits::lines(root, &view, &t.faces, w)?;
        if let Some((_, tr)) = &s.lab.tracked {
            let at = ortho3r_plot::path_lab::limit_points(tr);
            ortho3r_plot::limits::marks(root, &view, &at, (9.0 * s.dpr) as i32)?;
        }
    }
    Ok(Some(view))
}

/// Over a drawn joint space: the veil outside the (θ2, θ3) box and its
/// edges.
pub fn joint_stops<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    drawn: ortho3r_plot::PlotResult<View>,
) -> ortho3r_plot::PlotResult<Option<View>> {
    let view = drawn?;
    if let Some(t) = &s.stops {
        ortho3r_plot::limits::joint_box(root, &view, t.box23())?;
    }
    Ok(Some(view))
}
