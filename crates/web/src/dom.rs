//! The thin DOM layer: events become [`Msg`]s, [`update`] changes the
//! [`PageState`], and its [`Update`] becomes redraws and effects (URL hash,
//! worker jobs, the animation timer). Listeners and the timer are owned
//! (gloo), never leaked.

use crate::canvas::js_err;
use crate::overlay::Reply;
use crate::panels::{self, ClassCache, Panel};
use crate::readouts;
use crate::state::{update, Effect, Msg, PageState, Redraw};
use gloo_events::{EventListener, EventListenerOptions};
use gloo_timers::callback::Interval;
use ortho3r_core::maps::MapIndex;
use ortho3r_plot::palette;
use ortho3r_plot::view::View;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::JsCast;
use web_sys::{
    Document, HtmlCanvasElement, HtmlElement, HtmlInputElement, HtmlSelectElement, KeyboardEvent,
    MessageEvent, PointerEvent, Worker, WorkerOptions, WorkerType,
};

type Shared = Rc<RefCell<App>>;

/// The page: its state and the DOM handles.
pub struct App {
    doc: Document,
    state: PageState,
    canvases: Vec<(Panel, HtmlCanvasElement)>,
    views: Vec<(Panel, View)>,
    cache: Option<ClassCache>,
    workers: Vec<Worker>,
    listeners: Vec<EventListener>,
    timer: Option<Interval>,
}

fn by_id<T: JsCast>(doc: &Document, id: &str) -> Result<T, String> {
    doc.get_element_by_id(id)
        .ok_or(format!("#{id} missing"))?
        .dyn_into::<T>()
        .map_err(|_| format!("#{id} has the wrong type"))
}

fn now() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// Builds the page: state, legends, workers, listeners, then the hash.
pub fn install() -> Result<(), String> {
    let win = web_sys::window().ok_or("no window")?;
    let doc = win.document().ok_or("no document")?;
    let mut canvases = Vec::new();
    for p in Panel::ALL {
        if let Ok(c) = by_id::<HtmlCanvasElement>(&doc, p.id()) {
            canvases.push((p, c));
        }
    }
    legends(&doc)?;
    let workers = start_workers();
    let app: Shared = Rc::new(RefCell::new(App {
        state: PageState::new(workers.len()),
        doc,
        canvases,
        views: Vec::new(),
        cache: None,
        workers,
        listeners: Vec::new(),
        timer: None,
    }));
    wire(&app)?;
    let h = win.location().hash().unwrap_or_default();
    // the default manipulator first, then the hash (which may keep it)
    render(&app, Redraw::ALL, 0.0, 0.0);
    dispatch(&app, Msg::Hash(h));
    if let Some(b) = app.borrow().doc.body() {
        let _ = b.dataset().set("state", "ready");
    }
    Ok(())
}

/// One module worker per core (at most 4) running `worker.js`.
fn start_workers() -> Vec<Worker> {
    let n = web_sys::window()
        .map(|w| w.navigator().hardware_concurrency())
        .unwrap_or(2.0)
        .clamp(1.0, 4.0) as usize;
    let opts = WorkerOptions::new();
    opts.set_type(WorkerType::Module);
    (0..n)
        .filter_map(|_| Worker::new_with_options("./worker.js", &opts).ok())
        .collect()
}

/// The legends, built from the palette (one source of the colours).
fn legends(doc: &Document) -> Result<(), String> {
    for (id, entries) in palette::legend() {
        let Some(ul) = doc.get_element_by_id(id) else {
            continue;
        };
        ul.set_inner_html("");
        for (label, c) in entries {
            let li = doc.create_element("li").map_err(js_err)?;
            let i = doc.create_element("i").map_err(js_err)?;
            let _ = i.set_attribute("style", &format!("background:{}", palette::hex(c)));
            let _ = i.set_attribute("data-color", &palette::hex(c));
            li.append_child(&i).map_err(js_err)?;
            let span = doc.create_element("span").map_err(js_err)?;
            span.set_text_content(Some(&label));
            li.append_child(&span).map_err(js_err)?;
            ul.append_child(&li).map_err(js_err)?;
        }
    }
    Ok(())
}

/// Runs `msg` through the state and applies the result.
pub fn dispatch(app: &Shared, msg: Msg) {
    let t0 = now();
    let u = {
        let Ok(mut a) = app.try_borrow_mut() else {
            return; // re-entrant event (a handler's own effect): dropped
        };
        let busy = matches!(
            msg,
            Msg::Hash(_) | Msg::Apply { .. } | Msg::R2Slider(_) | Msg::MapDown(..) | Msg::MapUp(_)
        );
        if busy {
            if let Some(b) = a.doc.body() {
                let _ = b.dataset().set("state", "busy");
            }
        }
        update(&mut a.state, msg, t0)
    };
    let t1 = now();
    render(app, u.redraw, t0, t1);
    for e in u.effects {
        effect(app, e);
    }
    if let Ok(a) = app.try_borrow() {
        if let Some(b) = a.doc.body() {
            let _ = b.dataset().set("state", "ready");
        }
    }
}

fn effect(app: &Shared, e: Effect) {
    match e {
        Effect::WriteHash(h) => {
            if let Some(w) = web_sys::window() {
                let _ = w.location().set_hash(&h[1..]);
            }
        }
        Effect::Post { worker, job } => {
            let a = app.borrow();
            if let (Some(w), Ok(v)) = (a.workers.get(worker), serde_wasm_bindgen::to_value(&job)) {
                let _ = w.post_message(&v);
            }
        }
        Effect::StartTimer => {
            let app2 = app.clone();
            let t = Interval::new(30, move || dispatch(&app2, Msg::AnimTick));
            app.borrow_mut().timer = Some(t);
        }
        Effect::StopTimer => {
            app.borrow_mut().timer = None;
        }
    }
}

/// Redraws what `r` names and copies the texts.
fn render(app: &Shared, r: Redraw, t0: f64, t1: f64) {
    let mut a = app.borrow_mut();
    let a = &mut *a;
    let mut ms = Vec::new();
    for (panel, canvas) in &a.canvases {
        let want = match panel {
            Panel::Map => r.map,
            Panel::Section => r.section,
            Panel::Joint => r.joint,
            Panel::Arm => r.arm,
        };
        if !want {
            continue;
        }
        let t = now();
        match panels::draw_canvas(canvas, *panel, &a.state, &mut a.cache) {
            Ok(Some(v)) => {
                a.views.retain(|(p, _)| p != panel);
                a.views.push((*panel, v));
                let _ = canvas.set_attribute("data-view", &v.to_attribute());
            }
            Ok(None) => {}
            Err(e) => a.state.error = e,
        }
        ms.push(format!("{}={:.1}", panel.id(), now() - t));
    }
    if r.texts {
        let doc = &a.doc;
        for (id, text) in readouts::texts(&a.state) {
            if let Some(el) = doc.get_element_by_id(id) {
                if el.text_content().as_deref() != Some(text.as_str()) {
                    el.set_text_content(Some(&text));
                }
            }
        }
        if let Some(e) = doc.get_element_by_id("error") {
            let _ = e.set_attribute(
                "data-visible",
                if a.state.error.is_empty() { "0" } else { "1" },
            );
        }
        let near = a.state.sel.nearest.near_boundary();
        for id in readouts::NEAR_BOUNDARY_IDS {
            if let Some(e) = doc.get_element_by_id(id) {
                let _ = e.class_list().toggle_with_force("near-boundary", near);
            }
        }
        if let Some(el) = doc.get_element_by_id("overlay-scale") {
            if a.state.overlay.is_some() {
                let _ = el.remove_attribute("hidden");
            } else {
                let _ = el.set_attribute("hidden", "");
            }
        }
        if let (Some(el), Some(o)) = (doc.get_element_by_id("overlay-status"), &a.state.overlay) {
            for (k, v) in [("data-coarse-ms", o.coarse_ms), ("data-full-ms", o.full_ms)] {
                match v {
                    Some(v) => {
                        let _ = el.set_attribute(k, &format!("{v:.0}"));
                    }
                    None => {
                        let _ = el.remove_attribute(k);
                    }
                }
            }
        }
    }
    // a new selection: the inputs show it, and the timings
    if r.map && r.section {
        for (id, v) in readouts::inputs(&a.state) {
            if let Ok(i) = by_id::<HtmlInputElement>(&a.doc, id) {
                i.set_value(&v);
            }
        }
        if let Some(el) = a.doc.get_element_by_id("val-time") {
            el.set_text_content(Some(&format!("{:.1}", now() - t0)));
            let _ = el.set_attribute("data-compute-ms", &format!("{:.2}", t1 - t0));
            let _ = el.set_attribute("data-panels", &ms.join(" "));
        }
    }
}

impl App {
    fn view(&self, p: Panel) -> Option<View> {
        self.views.iter().find(|(q, _)| *q == p).map(|(_, v)| *v)
    }

    fn canvas(&self, p: Panel) -> Option<HtmlCanvasElement> {
        self.canvases
            .iter()
            .find(|(q, _)| *q == p)
            .map(|(_, c)| c.clone())
    }
}

/// Pointer position in canvas pixels (accounts for CSS scaling), and the
/// value under it in the panel's last view.
fn value_at(app: &Shared, p: Panel, x: f64, y: f64) -> Option<(f64, f64)> {
    let a = app.borrow();
    let c = a.canvas(p)?;
    let r = c.get_bounding_client_rect();
    let sx = c.width() as f64 / r.width().max(1.0);
    let sy = c.height() as f64 / r.height().max(1.0);
    a.view(p)?.to_value((x - r.left()) * sx, (y - r.top()) * sy)
}

fn listen(
    app: &Shared,
    target: &web_sys::EventTarget,
    name: &'static str,
    passive: bool,
    f: impl Fn(&Shared, &web_sys::Event) + 'static,
) {
    let app2 = app.clone();
    let opts = if passive {
        EventListenerOptions::default()
    } else {
        EventListenerOptions::enable_prevent_default()
    };
    let l = EventListener::new_with_options(target, name, opts, move |e| f(&app2, e));
    app.borrow_mut().listeners.push(l);
}

fn field(doc: &Document, id: &str) -> String {
    by_id::<HtmlInputElement>(doc, id)
        .map(|i| i.value())
        .unwrap_or_default()
}

fn apply_msg(doc: &Document) -> Msg {
    Msg::Apply {
        d3: field(doc, "d3-input"),
        d4: field(doc, "d4-input"),
        r2: field(doc, "r2-input"),
    }
}

fn as_pointer(e: &web_sys::Event) -> Option<PointerEvent> {
    e.dyn_ref::<PointerEvent>().cloned()
}

fn wire(app: &Shared) -> Result<(), String> {
    let doc = app.borrow().doc.clone();
    let canvas = |p: Panel| app.borrow().canvas(p);
    if let Some(map) = canvas(Panel::Map) {
        let t: web_sys::EventTarget = map.clone().into();
        let m2 = map.clone();
        listen(app, &t, "pointerdown", false, move |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let _ = m2.set_pointer_capture(p.pointer_id());
            if let Some((d3, d4)) =
                value_at(app, Panel::Map, p.client_x() as f64, p.client_y() as f64)
            {
                dispatch(app, Msg::MapDown(d3, d4));
            }
        });
        listen(app, &t, "pointermove", true, move |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let v = value_at(app, Panel::Map, p.client_x() as f64, p.client_y() as f64);
            dispatch(app, Msg::MapMove(v));
        });
        listen(app, &t, "pointerup", true, move |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let v = value_at(app, Panel::Map, p.client_x() as f64, p.client_y() as f64);
            dispatch(app, Msg::MapUp(v));
        });
        listen(app, &t, "pointerleave", true, |app, _| {
            dispatch(app, Msg::MapLeave)
        });
        listen(app, &t, "wheel", false, |app, e| {
            let Some(w) = e.dyn_ref::<web_sys::WheelEvent>() else {
                return;
            };
            e.prevent_default();
            if let Some((cx, cy)) =
                value_at(app, Panel::Map, w.client_x() as f64, w.client_y() as f64)
            {
                let f = if w.delta_y() > 0.0 { 1.25 } else { 0.8 };
                dispatch(app, Msg::Zoom(cx, cy, f));
            }
        });
        listen(app, &t, "keydown", false, |app, e| {
            let Some(k) = e.dyn_ref::<KeyboardEvent>() else {
                return;
            };
            let (dx, dy) = match k.key().as_str() {
                "ArrowLeft" => (-1, 0),
                "ArrowRight" => (1, 0),
                "ArrowUp" => (0, 1),
                "ArrowDown" => (0, -1),
                _ => return,
            };
            e.prevent_default();
            dispatch(
                app,
                Msg::Nudge {
                    dx,
                    dy,
                    big: k.shift_key(),
                },
            );
        });
    }
    if let Some(sec) = canvas(Panel::Section) {
        let t: web_sys::EventTarget = sec.into();
        listen(app, &t, "click", true, |app, e| {
            let Some(m) = e.dyn_ref::<web_sys::MouseEvent>() else {
                return;
            };
            if let Some((rho, z)) = value_at(
                app,
                Panel::Section,
                m.client_x() as f64,
                m.client_y() as f64,
            ) {
                dispatch(app, Msg::SectionClick(rho, z));
            }
        });
        listen(app, &t, "pointermove", true, |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let v = value_at(
                app,
                Panel::Section,
                p.client_x() as f64,
                p.client_y() as f64,
            );
            dispatch(app, Msg::SectionHover(v));
        });
        listen(app, &t, "pointerleave", true, |app, _| {
            dispatch(app, Msg::SectionHover(None))
        });
    }
    if let Some(j) = canvas(Panel::Joint) {
        let t: web_sys::EventTarget = j.into();
        listen(app, &t, "pointermove", true, |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let v = value_at(app, Panel::Joint, p.client_x() as f64, p.client_y() as f64)
                .map(|(a, b)| (a.to_radians(), b.to_radians()));
            dispatch(app, Msg::JointHover(v));
        });
        listen(app, &t, "pointerleave", true, |app, _| {
            dispatch(app, Msg::JointHover(None))
        });
    }
    let win: web_sys::EventTarget = web_sys::window().ok_or("no window")?.into();
    listen(app, &win, "hashchange", true, |app, _| {
        let h = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        dispatch(app, Msg::Hash(h));
    });
    let on = |id: &str, name: &'static str, f: fn(&Shared, &web_sys::Event)| {
        if let Some(el) = doc.get_element_by_id(id) {
            listen(app, &el.into(), name, true, f);
        }
    };
    on("apply", "click", |app, _| {
        let m = apply_msg(&app.borrow().doc);
        dispatch(app, m);
    });
    for id in ["d3-input", "d4-input", "r2-input"] {
        on(id, "keydown", |app, e| {
            if e.dyn_ref::<KeyboardEvent>().map(|k| k.key()) == Some("Enter".into()) {
                let m = apply_msg(&app.borrow().doc);
                dispatch(app, m);
            }
        });
    }
    on("r2-slider", "input", |app, _| {
        let v = field(&app.borrow().doc, "r2-slider");
        dispatch(app, Msg::R2Slider(v));
    });
    on("reset-view", "click", |app, _| {
        dispatch(app, Msg::ResetView)
    });
    on("overlay", "change", |app, _| {
        let v = by_id::<HtmlSelectElement>(&app.borrow().doc, "overlay")
            .map(|s| s.value())
            .unwrap_or_default();
        dispatch(app, Msg::Overlay(MapIndex::from_name(&v)));
    });
    on("kinv-heat", "change", |app, _| {
        let on = by_id::<HtmlInputElement>(&app.borrow().doc, "kinv-heat")
            .map(|i| i.checked())
            .unwrap_or(false);
        dispatch(app, Msg::Heat(on));
    });
    on("posture", "click", |app, _| {
        dispatch(app, Msg::PostureChange)
    });
    // exports
    let buttons = doc
        .query_selector_all("button[data-export], button[data-export-svg]")
        .map_err(js_err)?;
    for k in 0..buttons.length() {
        let Some(btn) = buttons
            .item(k)
            .and_then(|n| n.dyn_into::<HtmlElement>().ok())
        else {
            continue;
        };
        let (svg, target) = match (
            btn.get_attribute("data-export-svg"),
            btn.get_attribute("data-export"),
        ) {
            (Some(t), _) => (true, t),
            (None, Some(t)) => (false, t),
            _ => continue,
        };
        listen(app, &btn.into(), "click", true, move |app, _| {
            let r = if svg {
                export_svg(app, &target)
            } else {
                export_png(app, &target)
            };
            if let Err(e) = r {
                app.borrow_mut().state.error = e;
                render(app, Redraw::TEXTS, 0.0, 0.0);
            }
        });
    }
    // worker replies
    let workers = app.borrow().workers.clone();
    for (k, w) in workers.iter().enumerate() {
        listen(app, &w.clone().into(), "message", true, move |app, e| {
            let Some(m) = e.dyn_ref::<MessageEvent>() else {
                return;
            };
            match serde_wasm_bindgen::from_value::<Reply>(m.data()) {
                Ok(r) => dispatch(app, Msg::Worker(k, r)),
                Err(e) => web_sys::console::error_1(&format!("worker reply: {e}").into()),
            }
        });
    }
    Ok(())
}

/// Downloads `url` as `name`.
fn download(doc: &Document, url: &str, name: &str) -> Result<(), String> {
    let a: web_sys::HtmlAnchorElement = doc
        .create_element("a")
        .map_err(js_err)?
        .dyn_into()
        .map_err(|_| "not an anchor".to_string())?;
    a.set_href(url);
    a.set_download(name);
    a.click();
    Ok(())
}

fn export_svg(app: &Shared, id: &str) -> Result<(), String> {
    let a = app.borrow();
    let p = Panel::from_id(id).ok_or(format!("no panel {id}"))?;
    let c = a.canvas(p).ok_or(format!("#{id} missing"))?;
    let svg = panels::svg(p, &a.state, c.width(), c.height())?;
    if let Some(el) = a.doc.get_element_by_id("last-svg") {
        let _ = el.set_attribute("data-bytes", &svg.len().to_string());
        let _ = el.set_attribute("data-panel", id);
    }
    let parts = js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(&svg));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type("image/svg+xml");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts).map_err(js_err)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js_err)?;
    download(&a.doc, &url, &format!("{id}.svg"))?;
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

fn export_png(app: &Shared, id: &str) -> Result<(), String> {
    let a = app.borrow();
    let p = Panel::from_id(id).ok_or(format!("no panel {id}"))?;
    let c = a.canvas(p).ok_or(format!("#{id} missing"))?;
    let url = c.to_data_url_with_type("image/png").map_err(js_err)?;
    download(&a.doc, &url, &format!("{id}.png"))
}
