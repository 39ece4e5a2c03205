//! The map panel when it shows a class map (other axes, or a robot outside
//! the family): the picture so far, the selected robot's ring, its legend
//! (the classes present) and its title.

use crate::model::state::PageState;
use ortho3r_plot::palette::Rgb;
use ortho3r_plot::raster::Background;
use ortho3r_plot::view::{View, Window};
use ortho3r_plot::{class_map, param_map};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Draws the class map on `root`: its picture and the ring of the selected
/// robot, or, before its first cells arrive, a line saying so (`None`: no
/// transform for the pointer yet).
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    bg: Background,
) -> Result<Option<View>, String> {
    let view = draw_base(root, s, bg)?;
    if let Some(v) = &view {
        draw_ring(root, s, v)?;
    }
    Ok(view)
}

/// The selected robot's ring on a drawn class map (`view`, its transform).
pub fn draw_ring<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    view: &View,
) -> Result<(), String> {
    let Some(map) = s.classes.as_ref().and_then(|c| c.picture()) else {
        return Ok(());
    };
    let (x, y) = (map.spec.x, map.spec.y);
    let p = s.robot_params();
    let win = Window {
        d3: (x.min, x.max),
        d4: (y.min, y.max),
    };
    param_map::draw_selection(root, view, win, (p.get(x.param), p.get(y.param)))
        .map_err(|e| e.to_string())
}

/// A key of the class map's picture without its ring: the picture's
/// version, the device pixel ratio and the style (equal keys on the same
/// canvas size draw the same picture, so a new selection is a copy of it
/// and a ring).
pub fn base_key(s: &PageState) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    s.classes.as_ref().map(|c| c.picture_version()).hash(&mut h);
    if let Some(o) = s.overlay.as_ref().filter(|o| o.over.is_some()) {
        let (lo, hi) = s.overlay_range();
        (o.gen, lo.to_bits(), hi.to_bits()).hash(&mut h);
        o.plan.values.iter().for_each(|v| v.to_bits().hash(&mut h));
    }
    (s.class_gen, s.dpr.to_bits(), format!("{:?}", s.style())).hash(&mut h);
    h.finish()
}

/// The class map without the selection's ring (or, before its first
/// level, what it is waiting for).
pub fn draw_base<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &PageState,
    bg: Background,
) -> Result<Option<View>, String> {
    let e = |e: ortho3r_plot::PlotError| e.to_string();
    let Some((map, colours)) = s
        .classes
        .as_ref()
        .and_then(|c| c.picture().map(|p| (p, c.colours())))
    else {
        root.fill(&WHITE).map_err(|x| x.to_string())?;
        let a = s.axes;
        let text = match &s.classes {
            Some(_) => format!(
                "classifying the first robots of the {} × {} map…",
                a.x.param.symbol(),
                a.y.param.symbol()
            ),
            None => s
                .class_off
                .as_ref()
                .map(|o| o.why.clone())
                .unwrap_or_default(),
        };
        let font = ("sans-serif", f64::from(s.style().font))
            .into_font()
            .color(&BLACK);
        root.draw(&Text::new(text, (12, 24), font))
            .map_err(|x| x.to_string())?;
        return Ok(None);
    };
    // an overlay over this map's axes in place of the classes' colours
    let overlay =
        s.overlay
            .as_ref()
            .filter(|o| o.over.is_some())
            .map(|o| ortho3r_plot::param_map::Overlay {
                grid: &o.plan.grid,
                values: &o.plan.values,
                range: s.overlay_range(),
            });
    let view = class_map::draw_plot_over(root, map, colours, overlay.as_ref(), s.style(), bg)
        .map_err(e)?;
    Ok(Some(view))
}

/// The legend's entries: the classes present, in their colours (none
/// before the first picture). With an overlay drawn in place of the
/// classes' colours the swatches are white (the map shows the classes only
/// as the regions between its black lines) and a first entry says so.
pub fn legend(s: &PageState) -> Vec<(String, Rgb)> {
    let rows = s
        .classes
        .as_ref()
        .and_then(|c| c.picture().map(|p| class_map::legend_with(p, c.colours())))
        .unwrap_or_default();
    let over = s.overlay.as_ref().filter(|o| o.over.is_some());
    match over {
        Some(o) if !rows.is_empty() => {
            let head = format!(
                "colours: {} (the scale under the map); the classes are the regions between the \
                 black lines",
                o.plan.index.label()
            );
            std::iter::once((head, ortho3r_plot::palette::INK))
                .chain(rows.into_iter().map(|(l, _)| (l, (255, 255, 255))))
                .collect()
        }
        _ => rows,
    }
}

/// Beside each legend entry of a complete class map, the sample sketch of
/// its class ([`ortho3r_plot::class_sketch`]): the robot of the cell
/// deepest inside the class ([`ClassMap::representative`]); `None` for the
/// rarer classes together, and every entry while the map is refining (a
/// sketch costs an analysis).
///
/// [`ClassMap::representative`]: ortho3r_core::maps::classes::ClassMap::representative
pub fn sketches(s: &PageState, size: u32) -> Vec<Option<String>> {
    let Some(c) = s.classes.as_ref() else {
        return Vec::new();
    };
    let Some(map) = c.picture() else {
        return Vec::new();
    };
    let done = c.done();
    // the legend's first entry, with an overlay drawn, has no sketch
    let head = s.overlay.as_ref().is_some_and(|o| o.over.is_some());
    let rows = class_map::legend_rows(map, c.colours());
    let first = (head && !rows.is_empty()).then_some(None);
    first
        .into_iter()
        .chain(rows.into_iter().map(|(_, _, class)| {
            let (i, j) = map.representative(&class.filter(|_| done)?)?;
            let spec = &map.spec;
            let robot = spec
                .params_at(spec.x.centre(i), spec.y.centre(j))
                .robot()
                .ok()?;
            Some(ortho3r_plot::class_sketch::sketch(&robot, size))
        }))
        .collect()
}

/// The panel's heading: the axes and what the other parameters are.
pub fn heading(s: &PageState) -> String {
    let a = s.axes;
    let p = s.robot_params();
    let others: Vec<String> = ortho3r_core::maps::classes::Param::ALL
        .into_iter()
        .filter(|q| *q != a.x.param && *q != a.y.param)
        .map(|q| match q {
            ortho3r_core::maps::classes::Param::Alpha2 => format!("α2 = {}°", p.alpha2),
            ortho3r_core::maps::classes::Param::Alpha3 => format!("α3 = {}°", p.alpha3),
            q => format!("{} = {}", q.name(), p.get(q)),
        })
        .collect();
    format!(
        "Classes over {} × {} ({})",
        a.x.param.label(),
        a.y.param.label(),
        others.join(", ")
    )
}

/// What an export of the class map is of: its heading, and "partial"
/// while it is still being computed.
pub fn export_what(s: &PageState) -> String {
    let h = heading(s).to_lowercase();
    match &s.classes {
        Some(c) if !c.done() => format!("{h} — partial, still being computed"),
        _ => h,
    }
}

/// The notes under a class map: the selected robot outside the axes'
/// ranges, an overlay chosen (overlays are of the family's map).
pub fn note(s: &PageState) -> String {
    let (a, p) = (s.axes, s.robot_params());
    let mut notes: Vec<String> = s.class_off.iter().map(|o| o.why.clone()).collect();
    let inside = |r: &crate::model::class_map::AxisRange| (r.min..=r.max).contains(&p.get(r.param));
    if !inside(&a.x) || !inside(&a.y) {
        notes.push(format!(
            "the selected robot ({} = {}, {} = {}) is outside the map's ranges",
            a.x.param.symbol(),
            p.get(a.x.param),
            a.y.param.symbol(),
            p.get(a.y.param)
        ));
    }
    if let Some(i) = s.overlay_choice {
        notes.push(format!(
            "colours: {} of each robot (the scale under the map); black lines: where the class \
             changes",
            i.label()
        ));
    }
    notes.join("; ")
}
