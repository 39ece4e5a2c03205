//! The state on screen: one call per view. [`render`] draws the panels a
//! [`Redraw`] names on their canvases and writes the texts and controls
//! from the [`PageState`]; it never changes the state (what it learns — a
//! drawing error, when the map was drawn — it returns for the app to send
//! through `update`).

pub mod controls;
pub mod design;
pub mod glossary;
pub mod lab;
pub mod legends;
pub mod panels;
pub mod setup;
pub mod status;
pub mod texts;
pub mod tour;

use crate::browser::dom::now;
use crate::model::panels::Panel;
use crate::model::state::{PageState, Redraw};
use ortho3r_core::design::syntax::QueryText;
use ortho3r_plot::view::View;
use web_sys::{Document, HtmlCanvasElement};

/// What the screen shows besides the state: the canvases, the transforms
/// of their last drawings, the map's cached topology raster, the tour step
/// last scrolled to and the design form last filled.
pub struct Screen {
    /// The document.
    pub doc: Document,
    /// The panels' canvases.
    pub canvases: Vec<(Panel, HtmlCanvasElement)>,
    views: Vec<(Panel, View)>,
    cache: Option<panels::ClassCache>,
    map_base: Option<panels::MapBase>,
    tour_shown: Option<usize>,
    form: QueryText,
    /// The map's axes the axis controls last showed.
    axes: Option<crate::model::class_map::MapAxes>,
}

/// What a render learned for the state.
#[derive(Debug, Default)]
pub struct Rendered {
    /// Panels that could not be drawn, and why.
    pub errors: Vec<String>,
    /// When the map was drawn (ms), if it was.
    pub map_drawn: Option<f64>,
}

impl Screen {
    /// The screen of `doc` with these canvases.
    pub fn new(doc: Document, canvases: Vec<(Panel, HtmlCanvasElement)>) -> Screen {
        Screen {
            doc,
            canvases,
            views: Vec::new(),
            cache: None,
            map_base: None,
            tour_shown: None,
            axes: None,
            form: QueryText::default(),
        }
    }

    /// The transform of panel `p`'s last drawing.
    pub fn view(&self, p: Panel) -> Option<View> {
        self.views.iter().find(|(q, _)| *q == p).map(|(_, v)| *v)
    }

    /// The canvas of panel `p`.
    pub fn canvas(&self, p: Panel) -> Option<HtmlCanvasElement> {
        self.canvases
            .iter()
            .find(|(q, _)| *q == p)
            .map(|(_, c)| c.clone())
    }
}

/// Redraws what `r` names; `t0`, `t1`: when the message came and when the
/// update ended (the selection's timings); `overlay_pending`: an overlay
/// choice waits for the keyboard to rest (its select is left alone).
pub fn render(
    sc: &mut Screen,
    s: &PageState,
    r: Redraw,
    overlay_pending: bool,
    (t0, t1): (f64, f64),
) -> Rendered {
    let mut out = Rendered::default();
    let ms = draw_panels(sc, s, r, &mut out);
    if r.texts {
        texts::render(&sc.doc, s);
        tour::render(&sc.doc, s, &mut sc.tour_shown);
        glossary::render(&sc.doc, s);
        controls::render(&sc.doc, s, overlay_pending);
        // the axis controls show the state's axes when they changed (a
        // link, Back, the reset; what is being typed stays otherwise)
        if sc.axes != Some(s.axes) {
            controls::axes(&sc.doc, s);
            sc.axes = Some(s.axes);
        }
    }
    if r.section || r.joint || r.map {
        legends::render(&sc.doc, s);
    }
    if r.texts || r.status {
        status::render(&sc.doc, s);
    }
    if r.texts {
        design::robots(&sc.doc, s);
    }
    if r.section {
        lab::render(&sc.doc, s);
    }
    if r.front {
        design::render(&sc.doc, s);
        // the form shows the study when the state's text changed (a run,
        // the URL, the disc dragged on the section)
        if sc.form != s.design_text {
            design::fill_form(&sc.doc, &s.design_text);
            sc.form = s.design_text.clone();
        }
    }
    // a new selection: the inputs show it, and the timings
    if r.map && r.section {
        texts::selection_inputs(&sc.doc, s, (t0, t1), &ms);
    }
    out
}

/// Draws the panels `r` names; their timings as `id=ms`.
fn draw_panels(sc: &mut Screen, s: &PageState, r: Redraw, out: &mut Rendered) -> Vec<String> {
    let mut ms = Vec::new();
    for (panel, canvas) in &sc.canvases {
        let want = match panel {
            Panel::Map => r.map,
            Panel::Section => r.section,
            Panel::Joint => r.joint,
            Panel::Arm => r.arm,
            Panel::Front => r.front,
        };
        if !want {
            continue;
        }
        let t = now();
        let drawn = if *panel == Panel::Map {
            panels::draw_map(canvas, s, &mut sc.cache, &mut sc.map_base)
        } else {
            panels::draw_canvas(canvas, *panel, s, &mut sc.cache)
        };
        match drawn {
            Ok(Some(v)) => {
                sc.views.retain(|(p, _)| p != panel);
                sc.views.push((*panel, v));
                let _ = canvas.set_attribute("data-view", &v.to_attribute());
            }
            Ok(None) => {}
            Err(e) => out.errors.push(e),
        }
        if *panel == Panel::Map {
            out.map_drawn = Some(now());
        }
        if *panel == Panel::Arm {
            // what the arm view's title says, for readers and tests
            let caption = crate::model::panels::arm_postures(s).1;
            let _ = canvas.set_attribute("data-caption", &caption);
        }
        ms.push(format!("{}={:.1}", panel.id(), now() - t));
    }
    ms
}
