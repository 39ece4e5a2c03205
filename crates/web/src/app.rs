//! Event wiring and the selection state of the page.

use crate::canvas::js_err;
use crate::hash;
use crate::param_map::{self, Window};
use crate::view::View;
use crate::{joint_space, section};
use ortho3r_core::classify::{classify, Class};
use ortho3r_core::ik;
use ortho3r_core::indices::{kinv_stats, proportions, Kinv, Proportions};
use ortho3r_core::topology::{Analysis, Geometry};
use ortho3r_core::Manipulator;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlCanvasElement, HtmlElement, HtmlInputElement, MouseEvent};

/// Everything computed for the selected manipulator.
pub struct Selection {
    man: Manipulator,
    class: Class,
    analysis: Analysis,
    geometry: Geometry,
    kinv: Kinv,
    props: Proportions,
}

impl Selection {
    fn compute(man: Manipulator) -> Selection {
        let analysis = Analysis::new(&man);
        let geometry = analysis.geometry();
        let props = proportions(&analysis);
        Selection {
            man,
            class: classify(&man),
            geometry,
            kinv: kinv_stats(&man),
            props,
            analysis,
        }
    }
}

pub struct App {
    doc: Document,
    map: HtmlCanvasElement,
    sec: HtmlCanvasElement,
    joint: HtmlCanvasElement,
    window: Window,
    cache: Option<param_map::Cache>,
    map_view: Option<View>,
    sec_view: Option<View>,
    sel: Option<Selection>,
    picked: Option<(f64, f64)>,
    marks: Vec<[f64; 2]>,
    dragging: bool,
}

type Shared = Rc<RefCell<App>>;

fn by_id<T: JsCast>(doc: &Document, id: &str) -> Result<T, String> {
    doc.get_element_by_id(id)
        .ok_or(format!("#{id} missing"))?
        .dyn_into::<T>()
        .map_err(|_| format!("#{id} has the wrong type"))
}

fn fmt4(v: f64) -> String {
    format!("{v:.4}")
}

impl App {
    pub fn install() -> Result<(), String> {
        let win = web_sys::window().ok_or("no window")?;
        let doc = win.document().ok_or("no document")?;
        let app = App {
            map: by_id(&doc, "param-map")?,
            sec: by_id(&doc, "section")?,
            joint: by_id(&doc, "joint-space")?,
            doc,
            window: Window::DEFAULT,
            cache: None,
            map_view: None,
            sec_view: None,
            sel: None,
            picked: None,
            marks: Vec::new(),
            dragging: false,
        };
        let shared: Shared = Rc::new(RefCell::new(app));
        wire(&shared)?;
        let h = win.location().hash().unwrap_or_default();
        shared.borrow_mut().load_hash(&h);
        Ok(())
    }

    fn set_text(&self, id: &str, text: &str) {
        if let Some(el) = self.doc.get_element_by_id(id) {
            el.set_text_content(Some(text));
        }
    }

    fn set_state(&self, s: &str) {
        if let Some(b) = self.doc.body() {
            let _ = b.dataset().set("state", s);
        }
    }

    fn error(&self, msg: &str) {
        self.set_text("error", msg);
        if let Some(e) = self.doc.get_element_by_id("error") {
            let _ = e.set_attribute("data-visible", if msg.is_empty() { "0" } else { "1" });
        }
    }

    /// Applies a hash: a valid one selects its manipulator, a bad one shows
    /// the reason and keeps (or falls back to) a valid state.
    fn load_hash(&mut self, h: &str) {
        match hash::parse(h) {
            Ok(man) => {
                self.error("");
                if self.sel.as_ref().map(|s| s.man) != Some(man) {
                    self.select(man, false);
                }
            }
            Err(e) => {
                let fallback = if h.trim_start_matches('#').is_empty() {
                    None
                } else {
                    Some(e)
                };
                if self.sel.is_none() {
                    let (a, b, c) = hash::DEFAULT;
                    let man = Manipulator::new(a, b, c).expect("default is valid");
                    self.select(man, false);
                }
                if let Some(e) = fallback {
                    self.error(&format!("{e} — showing the last valid manipulator"));
                }
            }
        }
    }

    /// Selects a manipulator: recompute, redraw every panel, update hash.
    fn select(&mut self, man: Manipulator, write_hash: bool) {
        self.set_state("busy");
        let t0 = now();
        let same_r2 = self.sel.as_ref().map(|s| s.man.r2) == Some(man.r2);
        if !same_r2 {
            self.picked = None;
        }
        self.marks.clear();
        self.picked = None;
        let sel = Selection::compute(man);
        self.sel = Some(sel);
        if let Err(e) = self.redraw() {
            self.error(&e);
        }
        self.readouts();
        if write_hash {
            if let Some(w) = web_sys::window() {
                let _ = w.location().set_hash(&hash::format(&man)[1..]);
            }
        }
        self.set_text("val-time", &format!("{:.1}", now() - t0));
        self.set_state("ready");
    }

    fn redraw(&mut self) -> Result<(), String> {
        let Some(sel) = self.sel.as_ref() else {
            return Ok(());
        };
        let man = sel.man;
        self.map_view = Some(param_map::draw(
            &self.map,
            man.r2,
            self.window,
            (man.d3, man.d4),
            &mut self.cache,
        )?);
        self.sec_view = Some(section::draw(&self.sec, &sel.analysis, self.picked)?);
        joint_space::draw(&self.joint, &man, sel.kinv.max_at, &self.marks)?;
        Ok(())
    }

    fn readouts(&self) {
        let Some(s) = self.sel.as_ref() else { return };
        let g = &s.geometry;
        self.set_text("val-d3", &fmt4(s.man.d3));
        self.set_text("val-d4", &fmt4(s.man.d4));
        self.set_text("val-r2", &fmt4(s.man.r2));
        self.set_text("val-wt", s.class.wt.label());
        self.set_text("val-domain", &s.class.domain.to_string());
        self.set_text("val-cusps", &g.cusps.to_string());
        self.set_text("val-nodes", &g.nodes.to_string());
        self.set_text("val-aspects", &g.aspects.to_string());
        self.set_text("val-cavity", if g.cavity { "yes" } else { "no" });
        self.set_text(
            "val-quaternary",
            if g.four_solution_region {
                "quaternary"
            } else {
                "binary"
            },
        );
        self.set_text(
            "val-triplet",
            &format!(
                "({}, {}, {})",
                g.regions.cavities, g.regions.two, g.regions.four
            ),
        );
        self.set_text("val-kinv-mean", &fmt4(s.kinv.mean));
        self.set_text("val-kinv-max", &fmt4(s.kinv.max));
        self.set_text("val-prop4", &fmt4(s.props.prop4));
        self.set_text("val-prop2", &fmt4(s.props.prop2));
        self.set_text("val-prop-reach", &fmt4(s.props.prop_reachable));
        self.set_text("val-vol4", &fmt4(s.props.vol4));
        self.set_text("val-vol2", &fmt4(s.props.vol2));
        self.set_text("val-vol-reach", &fmt4(s.props.vol_reachable));
        let (c, n) = s.class.wt.cusps_nodes();
        let agree = c as usize == g.cusps && n as usize == g.nodes;
        self.set_text(
            "val-agree",
            if agree {
                "surfaces and geometry agree"
            } else {
                "near a surface: analytic class and computed geometry differ"
            },
        );
        if let (Ok(r2s), Ok(r2n)) = (
            by_id::<HtmlInputElement>(&self.doc, "r2-slider"),
            by_id::<HtmlInputElement>(&self.doc, "r2-input"),
        ) {
            r2s.set_value(&fmt4(s.man.r2));
            r2n.set_value(&fmt4(s.man.r2));
        }
        for (id, v) in [("d3-input", s.man.d3), ("d4-input", s.man.d4)] {
            if let Ok(i) = by_id::<HtmlInputElement>(&self.doc, id) {
                i.set_value(&fmt4(v));
            }
        }
    }

    fn current(&self) -> Manipulator {
        self.sel.as_ref().map(|s| s.man).unwrap_or(Manipulator {
            d3: hash::DEFAULT.0,
            d4: hash::DEFAULT.1,
            r2: hash::DEFAULT.2,
        })
    }

    fn try_select(&mut self, d3: f64, d4: f64, r2: f64, write_hash: bool) {
        match Manipulator::new(d3, d4, r2) {
            Ok(m) => {
                self.error("");
                self.select(m, write_hash);
            }
            Err(e) => self.error(&format!("{e} — keeping the last valid manipulator")),
        }
    }

    fn map_event(&mut self, ev: &MouseEvent, write_hash: bool) {
        let Some(v) = self.map_view else { return };
        let (u, w) = canvas_xy(&self.map, ev);
        if let Some((d3, d4)) = v.to_value(u, w) {
            let r2 = self.current().r2;
            self.try_select(round4(d3), round4(d4), r2, write_hash);
        }
    }

    fn hover(&self, ev: &MouseEvent) {
        let Some(v) = self.map_view else { return };
        let (u, w) = canvas_xy(&self.map, ev);
        let text = match v.to_value(u, w) {
            Some((d3, d4)) => match Manipulator::new(d3, d4, self.current().r2) {
                Ok(m) => format!("d3 = {d3:.3}, d4 = {d4:.3}: {}", classify(&m).wt.label()),
                Err(_) => String::new(),
            },
            None => String::new(),
        };
        self.set_text("hover", &text);
    }

    fn section_click(&mut self, ev: &MouseEvent) {
        let (Some(v), Some(sel)) = (self.sec_view, self.sel.as_ref()) else {
            return;
        };
        let (u, w) = canvas_xy(&self.sec, ev);
        let Some((rho, z)) = v.to_value(u, w) else {
            return;
        };
        let man = sel.man;
        match ik::solve(&man, [rho, 0.0, z]) {
            Ok(sol) => {
                self.marks = sol.solutions.iter().map(|q| [q[1], q[2]]).collect();
                self.picked = Some((rho, z));
                let list: Vec<String> = sol
                    .solutions
                    .iter()
                    .map(|q| {
                        format!(
                            "({:.1}°, {:.1}°, {:.1}°)",
                            q[0].to_degrees(),
                            q[1].to_degrees(),
                            q[2].to_degrees()
                        )
                    })
                    .collect();
                self.set_text(
                    "ik-out",
                    &format!(
                        "ρ = {rho:.3}, z = {z:.3}: {} solutions {}",
                        sol.count(),
                        list.join(" ")
                    ),
                );
                if let Err(e) = self.redraw() {
                    self.error(&e);
                }
            }
            Err(e) => self.error(&e.to_string()),
        }
    }
}

fn round4(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}

fn now() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// Mouse position in canvas pixels (accounts for CSS scaling).
fn canvas_xy(c: &HtmlCanvasElement, ev: &MouseEvent) -> (f64, f64) {
    let r = c.get_bounding_client_rect();
    let sx = c.width() as f64 / r.width().max(1.0);
    let sy = c.height() as f64 / r.height().max(1.0);
    (
        (ev.client_x() as f64 - r.left()) * sx,
        (ev.client_y() as f64 - r.top()) * sy,
    )
}

fn listen<E: JsCast + 'static>(
    target: &web_sys::EventTarget,
    name: &str,
    app: &Shared,
    f: impl Fn(&mut App, E) + 'static,
) -> Result<(), String> {
    let app = app.clone();
    let cb = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
        if let Ok(e) = e.dyn_into::<E>() {
            if let Ok(mut a) = app.try_borrow_mut() {
                f(&mut a, e);
            }
        }
    });
    target
        .add_event_listener_with_callback(name, cb.as_ref().unchecked_ref())
        .map_err(js_err)?;
    cb.forget();
    Ok(())
}

fn input_value(doc: &Document, id: &str) -> Option<String> {
    by_id::<HtmlInputElement>(doc, id).ok().map(|i| i.value())
}

fn parse_field(doc: &Document, id: &str, name: &str) -> Result<f64, String> {
    let s = input_value(doc, id).unwrap_or_default();
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("{name} = \"{s}\" is not a number"))
}

fn wire(app: &Shared) -> Result<(), String> {
    let a = app.borrow();
    let map: web_sys::EventTarget = a.map.clone().into();
    let sec: web_sys::EventTarget = a.sec.clone().into();
    let doc = a.doc.clone();
    drop(a);
    listen::<MouseEvent>(&map, "mousedown", app, |a, e| {
        a.dragging = true;
        a.map_event(&e, false);
    })?;
    listen::<MouseEvent>(&map, "mousemove", app, |a, e| {
        a.hover(&e);
        if a.dragging && e.buttons() & 1 == 1 {
            a.map_event(&e, false);
        }
    })?;
    listen::<MouseEvent>(&map, "mouseup", app, |a, e| {
        a.dragging = false;
        a.map_event(&e, true);
    })?;
    listen::<MouseEvent>(&map, "mouseleave", app, |a, _| {
        if a.dragging {
            a.dragging = false;
            let m = a.current();
            if let Some(w) = web_sys::window() {
                let _ = w.location().set_hash(&hash::format(&m)[1..]);
            }
        }
    })?;
    listen::<web_sys::WheelEvent>(&map, "wheel", app, |a, e| {
        e.prevent_default();
        let Some(v) = a.map_view else { return };
        let (u, w) = canvas_xy(&a.map, &e);
        if let Some((cx, cy)) = v.to_value(u, w) {
            let f = if e.delta_y() > 0.0 { 1.25 } else { 0.8 };
            a.window = a.window.zoom(cx, cy, f);
            if let Err(err) = a.redraw() {
                a.error(&err);
            }
        }
    })?;
    listen::<MouseEvent>(&sec, "click", app, |a, e| a.section_click(&e))?;
    let win: web_sys::EventTarget = web_sys::window().ok_or("no window")?.into();
    listen::<web_sys::Event>(&win, "hashchange", app, |a, _| {
        let h = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        a.load_hash(&h);
    })?;
    listen::<web_sys::KeyboardEvent>(&map, "keydown", app, |a, e| {
        let m = a.current();
        let step = 0.01 * (a.window.d3.1 - a.window.d3.0);
        let (d3, d4) = match e.key().as_str() {
            "ArrowLeft" => (m.d3 - step, m.d4),
            "ArrowRight" => (m.d3 + step, m.d4),
            "ArrowUp" => (m.d3, m.d4 + step),
            "ArrowDown" => (m.d3, m.d4 - step),
            _ => return,
        };
        e.prevent_default();
        a.try_select(round4(d3), round4(d4), m.r2, true);
    })?;
    if let Some(el) = doc.get_element_by_id("reset-view") {
        listen::<web_sys::Event>(&el.into(), "click", app, |a, _| {
            a.window = Window::DEFAULT;
            if let Err(err) = a.redraw() {
                a.error(&err);
            }
        })?;
    }
    for id in ["r2-slider", "r2-input"] {
        if let Some(el) = doc.get_element_by_id(id) {
            let event = if id == "r2-slider" { "input" } else { "change" };
            let id = id.to_string();
            listen::<web_sys::Event>(&el.into(), event, app, move |a, _| {
                match parse_field(&a.doc, &id, "r2") {
                    Ok(r2) => {
                        let m = a.current();
                        a.try_select(m.d3, m.d4, r2, true);
                    }
                    Err(e) => a.error(&format!("{e} — keeping the last valid manipulator")),
                }
            })?;
        }
    }
    if let Some(el) = doc.get_element_by_id("apply") {
        listen::<web_sys::Event>(&el.into(), "click", app, |a, _| {
            let vals = (
                parse_field(&a.doc, "d3-input", "d3"),
                parse_field(&a.doc, "d4-input", "d4"),
                parse_field(&a.doc, "r2-input", "r2"),
            );
            match vals {
                (Ok(d3), Ok(d4), Ok(r2)) => a.try_select(d3, d4, r2, true),
                (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => {
                    a.error(&format!("{e} — keeping the last valid manipulator"))
                }
            }
        })?;
    }
    let _ = HtmlElement::focus;
    Ok(())
}
