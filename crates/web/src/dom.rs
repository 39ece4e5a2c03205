//! The thin DOM layer: events become [`Msg`]s, [`update`] changes the
//! [`PageState`], and its [`Update`] becomes redraws and effects (URL hash,
//! worker jobs, the animation timer). Listeners and the timer are owned
//! (gloo), never leaked.

use crate::canvas::js_err;
use crate::panels::{self, ClassCache, Panel};
use crate::readouts;
use crate::state::{update, Effect, Msg, PageState, Redraw};
use crate::wire::ToWorker;
use gloo_events::EventListener;
use gloo_timers::callback::Interval;
use ortho3r_plot::palette;
use ortho3r_plot::view::View;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlCanvasElement, HtmlInputElement, Worker, WorkerOptions, WorkerType};

pub(crate) type Shared = Rc<RefCell<App>>;

/// The page: its state and the DOM handles.
pub struct App {
    pub(crate) doc: Document,
    pub(crate) state: PageState,
    canvases: Vec<(Panel, HtmlCanvasElement)>,
    views: Vec<(Panel, View)>,
    cache: Option<ClassCache>,
    pub(crate) workers: Vec<Worker>,
    pub(crate) listeners: Vec<EventListener>,
    timer: Option<Interval>,
    /// The overlay choice waits for the keyboard to settle (arrowing
    /// through the list must not start a computation at each step).
    pub(crate) overlay_timer: Option<gloo_timers::callback::Timeout>,
    /// The centre of the task disc being dragged on the section.
    pub(crate) task_anchor: Option<(f64, f64)>,
    /// Pointers down on the map `(id, x, y)` (client px): two make a pinch.
    pub(crate) pointers: Vec<(i32, f64, f64)>,
    /// A touch on the map not yet a tap, a drag or a pinch: where it began.
    pub(crate) touch_start: Option<(f64, f64)>,
    /// The tour step last brought into view.
    tour_shown: Option<usize>,
    /// The design form shows this text of the state.
    form: ortho3r_core::design::syntax::QueryText,
}

pub(crate) fn by_id<T: JsCast>(doc: &Document, id: &str) -> Result<T, String> {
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
    glossary(&doc)?;
    embed(&win, &doc, &canvases);
    compact(&win, &doc, &canvases);
    // crisp on HiDPI screens and projectors: canvas pixels = CSS pixels × ratio
    let dpr = win.device_pixel_ratio().clamp(1.0, 2.0);
    if dpr > 1.0 {
        for (_, c) in &canvases {
            let (w, h) = (c.width(), c.height());
            let _ = c.set_attribute("style", &format!("width:{w}px;height:{h}px"));
            c.set_width((w as f64 * dpr).round() as u32);
            c.set_height((h as f64 * dpr).round() as u32);
        }
    }
    let workers = start_workers();
    let mut state = PageState::new(workers.len());
    state.dpr = dpr;
    let app: Shared = Rc::new(RefCell::new(App {
        state,
        doc,
        canvases,
        views: Vec::new(),
        cache: None,
        workers,
        listeners: Vec::new(),
        timer: None,
        overlay_timer: None,
        task_anchor: None,
        pointers: Vec::new(),
        touch_start: None,
        tour_shown: None,
        form: Default::default(),
    }));
    crate::events::wire(&app)?;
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
/// A projector-sized window (at most 1400 × 820 CSS px, e.g. 1280 × 720):
/// the map, the section and joint space at 70 % so that the map, the
/// section and the read-outs share the first screen (the canvases' text
/// keeps its pixel size); `body.compact` narrows the read-outs.
fn compact(win: &web_sys::Window, doc: &Document, canvases: &[(Panel, HtmlCanvasElement)]) {
    let w = win
        .inner_width()
        .ok()
        .and_then(|v| v.as_f64())
        .unwrap_or(1920.0);
    let h = win
        .inner_height()
        .ok()
        .and_then(|v| v.as_f64())
        .unwrap_or(1080.0);
    let embedded = doc.body().is_some_and(|b| b.class_list().contains("embed"));
    if embedded || w > 1400.0 || h > 820.0 || w < 700.0 {
        return;
    }
    for (p, c) in canvases {
        if matches!(p, Panel::Map | Panel::Section | Panel::Joint) {
            c.set_width((c.width() as f64 * 0.7).round() as u32);
            c.set_height((c.height() as f64 * 0.7).round() as u32);
        }
    }
    if let Some(b) = doc.body() {
        let _ = b.class_list().add_1("compact");
    }
}

/// `?embed=map|section|joint|arm`: that panel alone, its canvas at the
/// frame's size, with a link to the full app.
fn embed(win: &web_sys::Window, doc: &Document, canvases: &[(Panel, HtmlCanvasElement)]) {
    let search = win.location().search().unwrap_or_default();
    let Some(name) = search
        .trim_start_matches('?')
        .split('&')
        .find_map(|p| p.strip_prefix("embed="))
    else {
        return;
    };
    let panel = match name {
        "map" | "param-map" => Panel::Map,
        "section" => Panel::Section,
        "joint" | "joint-space" => Panel::Joint,
        "arm" => Panel::Arm,
        _ => return,
    };
    let Some((_, c)) = canvases.iter().find(|(p, _)| *p == panel) else {
        return;
    };
    let (w, h) = (
        win.inner_width()
            .ok()
            .and_then(|v| v.as_f64())
            .unwrap_or(600.0),
        win.inner_height()
            .ok()
            .and_then(|v| v.as_f64())
            .unwrap_or(400.0),
    );
    c.set_width(w.max(200.0) as u32);
    c.set_height(h.max(150.0) as u32);
    if let Some(b) = doc.body() {
        let _ = b.class_list().add_1("embed");
        let _ = b.set_attribute("data-embed", panel.id());
    }
    if let Some(p) = c.parent_element() {
        let _ = p.class_list().add_1("embed-panel");
    }
    if let Some(a) = doc.get_element_by_id("embed-link") {
        let _ = a.remove_attribute("hidden");
    }
}

/// Fills the glossary and gives every `data-term` element its sentence as
/// a tooltip.
fn glossary(doc: &Document) -> Result<(), String> {
    if let Some(dl) = doc.get_element_by_id("glossary-list") {
        dl.set_inner_html("");
        for (key, term, def) in crate::glossary::TERMS {
            let dt = doc.create_element("dt").map_err(js_err)?;
            dt.set_id(&format!("term-{key}"));
            dt.set_text_content(Some(term));
            let dd = doc.create_element("dd").map_err(js_err)?;
            dd.set_text_content(Some(def));
            dl.append_child(&dt).map_err(js_err)?;
            dl.append_child(&dd).map_err(js_err)?;
        }
    }
    let els = doc.query_selector_all("[data-term]").map_err(js_err)?;
    for k in 0..els.length() {
        let Some(e) = els
            .item(k)
            .and_then(|n| n.dyn_into::<web_sys::Element>().ok())
        else {
            continue;
        };
        if let Some(d) = e
            .get_attribute("data-term")
            .and_then(|t| crate::glossary::definition(&t))
        {
            let _ = e.set_attribute("title", d);
        }
    }
    Ok(())
}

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
    let path_edit = msg.is_path();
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
    // work for the workers goes out first: they compute while this thread
    // draws (an overlay's first jobs waited for the redraw, 30–60 ms)
    let (posts, rest): (Vec<Effect>, Vec<Effect>) = u
        .effects
        .into_iter()
        .partition(|e| matches!(e, Effect::Post { .. } | Effect::PostDesign { .. }));
    for e in posts {
        effect(app, e);
    }
    render(app, u.redraw, t0, t1);
    if u.redraw.map {
        // an overlay's coarse picture or full map is timed to its drawing
        if let Ok(mut a) = app.try_borrow_mut() {
            let t = now();
            let a = &mut *a;
            if a.state.overlay.as_mut().is_some_and(|o| o.drawn(t)) {
                render_status(&a.doc, &a.state);
            }
        }
    }
    for e in rest {
        effect(app, e);
    }
    // the path lab reports how long an edit took, tracking and redraw
    if path_edit && u.redraw.section {
        if let Ok(a) = app.try_borrow() {
            if let Some(el) = a.doc.get_element_by_id("path-status") {
                let ms = now() - t0;
                let _ = el.set_attribute("data-ms", &format!("{ms:.1}"));
                let _ = el.set_attribute("data-track-ms", &format!("{:.2}", t1 - t0));
                el.set_text_content(Some(&format!(
                    "tracked and redrawn in {ms:.0} ms (tracking {:.1} ms)",
                    t1 - t0
                )));
            }
        }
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
        Effect::ReplaceHash(h) => {
            if let Some(hist) = web_sys::window().and_then(|w| w.history().ok()) {
                let _ = hist.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&h));
            }
        }
        Effect::Post { worker, job } => post(app, worker, ToWorker::Map(job)),
        Effect::PostDesign { worker, job } => post(app, worker, ToWorker::Design(job)),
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

/// Posts a job to worker `worker` as its wire string.
fn post(app: &Shared, worker: usize, job: ToWorker) {
    let a = app.borrow();
    if let Some(w) = a.workers.get(worker) {
        let _ = w.post_message(&job.to_wire().into());
    }
}

/// The overlay's status line, its timings and generation as attributes
/// (the e2e test reads them; a test counts the computations started).
fn render_status(doc: &Document, s: &PageState) {
    let Some(el) = doc.get_element_by_id("overlay-status") else {
        return;
    };
    let _ = el.set_attribute("data-gen", &s.gen.to_string());
    let _ = el.set_attribute("data-workers", &s.live_workers().to_string());
    let text = readouts::overlay_status(s);
    if el.text_content().as_deref() != Some(text.as_str()) {
        el.set_text_content(Some(&text));
    }
    let Some(o) = &s.overlay else {
        // no overlay: nothing is computed, nothing is done
        for k in ["data-index", "data-coarse-ms", "data-full-ms"] {
            let _ = el.remove_attribute(k);
        }
        return;
    };
    let _ = el.set_attribute("data-index", o.plan.index.name());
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

/// Redraws what `r` names and copies the texts.
pub(crate) fn render(app: &Shared, r: Redraw, t0: f64, t1: f64) {
    let mut a = app.borrow_mut();
    let a = &mut *a;
    let mut ms = Vec::new();
    for (panel, canvas) in &a.canvases {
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
        // each canvas says what it shows
        for (id, label) in readouts::canvas_labels(&a.state) {
            if let Some(c) = doc.get_element_by_id(id) {
                if c.get_attribute("aria-label").as_deref() != Some(label.as_str()) {
                    let _ = c.set_attribute("aria-label", &label);
                }
            }
        }
        // an embedded panel links to the full app in the same state
        if let Some(l) = doc.get_element_by_id("embed-link") {
            let _ = l.set_attribute("href", &format!("./{}", a.state.hash()));
        }
        // the tour: its panel and the elements it points at
        if a.state.tour.is_none() {
            a.tour_shown = None;
        }
        if let Some(el) = doc.get_element_by_id("tour") {
            if a.state.tour.is_some() {
                let _ = el.remove_attribute("hidden");
            } else {
                let _ = el.set_attribute("hidden", "");
            }
        }
        if let Ok(old) = doc.query_selector_all(".tour-look") {
            for k in 0..old.length() {
                if let Some(e) = old
                    .item(k)
                    .and_then(|n| n.dyn_into::<web_sys::Element>().ok())
                {
                    let _ = e.class_list().remove_1("tour-look");
                }
            }
        }
        if let Some(k) = a.state.tour {
            for id in crate::tour::STEPS[k].look_at {
                if let Some(e) = doc.get_element_by_id(id) {
                    let _ = e.class_list().add_1("tour-look");
                }
            }
            // a new step: bring what it points at into view, and keep the
            // tour box on the other side of the screen
            if a.tour_shown != Some(k) {
                a.tour_shown = Some(k);
                let target = crate::tour::STEPS[k]
                    .look_at
                    .iter()
                    .filter_map(|id| doc.get_element_by_id(id))
                    .find(|e| e.get_bounding_client_rect().width() > 0.0);
                if let Some(t) = target {
                    let opts = web_sys::ScrollIntoViewOptions::new();
                    opts.set_block(web_sys::ScrollLogicalPosition::Center);
                    opts.set_inline(web_sys::ScrollLogicalPosition::Nearest);
                    t.scroll_into_view_with_scroll_into_view_options(&opts);
                    let r = t.get_bounding_client_rect();
                    let w = web_sys::window()
                        .and_then(|w| w.inner_width().ok())
                        .and_then(|v| v.as_f64())
                        .unwrap_or(1280.0);
                    if let Some(b) = doc.get_element_by_id("tour") {
                        let _ = b
                            .class_list()
                            .toggle_with_force("tour-left", r.left() + 0.5 * r.width() > 0.5 * w);
                    }
                }
            }
            let last = k + 1 == crate::tour::STEPS.len();
            if let Ok(b) = by_id::<web_sys::HtmlButtonElement>(doc, "tour-next") {
                b.set_disabled(last);
            }
            if let Ok(b) = by_id::<web_sys::HtmlButtonElement>(doc, "tour-prev") {
                b.set_disabled(k == 0);
            }
        }
        // a rejected length field is marked until a valid Apply
        for f in ["d3", "d4", "r2"] {
            if let Some(e) = doc.get_element_by_id(&format!("{f}-input")) {
                let bad = a.state.invalid == Some(f);
                let _ = e.set_attribute("aria-invalid", if bad { "true" } else { "false" });
            }
        }
        // the controls show the state (a shared link sets them)
        if let Ok(sel) = by_id::<web_sys::HtmlSelectElement>(doc, "overlay") {
            let want = a.state.overlay_choice.map_or("none", |i| i.name());
            if sel.value() != want && a.overlay_timer.is_none() {
                sel.set_value(want);
            }
        }
        if let Ok(i) = by_id::<HtmlInputElement>(doc, "kinv-heat") {
            i.set_checked(a.state.heat);
        }
        if let Ok(i) = by_id::<HtmlInputElement>(doc, "overlay-fixed") {
            i.set_checked(a.state.fixed_scale);
        }
    }
    if r.texts || r.status {
        render_status(&a.doc, &a.state);
    }
    if r.section {
        sync_lab(&a.doc, &a.state);
    }
    if r.front {
        crate::design_dom::render(&a.doc, &a.state);
        // the form shows the study when the state's text changed (a run,
        // the URL, the disc dragged on the section)
        if a.form != a.state.design_text {
            crate::design_dom::fill_form(&a.doc, &a.state.design_text);
            a.form = a.state.design_text.clone();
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
    pub(crate) fn view(&self, p: Panel) -> Option<View> {
        self.views.iter().find(|(q, _)| *q == p).map(|(_, v)| *v)
    }

    pub(crate) fn canvas(&self, p: Panel) -> Option<HtmlCanvasElement> {
        self.canvases
            .iter()
            .find(|(q, _)| *q == p)
            .map(|(_, c)| c.clone())
    }
}

/// The path lab's controls show the state: the points field (unless a
/// person is typing in it), the checkboxes, the posture choices.
fn sync_lab(doc: &Document, s: &PageState) {
    let lab = &s.lab;
    let focused = doc.active_element().map(|e| e.id());
    if let Ok(i) = by_id::<HtmlInputElement>(doc, "path-points") {
        if focused.as_deref() != Some("path-points") {
            i.set_value(&lab.text());
        }
    }
    if let Ok(i) = by_id::<HtmlInputElement>(doc, "path-closed") {
        i.set_checked(lab.poly.closed);
    }
    if let Ok(i) = by_id::<HtmlInputElement>(doc, "path-draw") {
        i.set_checked(lab.drawing);
    }
    let Ok(sel) = by_id::<web_sys::HtmlSelectElement>(doc, "path-posture") else {
        return;
    };
    let options: Vec<(String, String)> = match &lab.tracked {
        Some((_, t)) => t
            .branches
            .iter()
            .map(|b| {
                let what = if b.start_i == 0 {
                    format!("posture #{}", b.branch + 1)
                } else {
                    format!("branch #{} (appears on the way)", b.branch + 1)
                };
                let end = if b.completes {
                    "completes"
                } else {
                    "meets a singularity"
                };
                (b.branch.to_string(), format!("{what}: {end}"))
            })
            .collect(),
        None => Vec::new(),
    };
    let current: Vec<(String, String)> = (0..sel.length())
        .filter_map(|k| sel.item(k))
        .filter_map(|e| e.dyn_into::<web_sys::HtmlOptionElement>().ok())
        .map(|o| (o.value(), o.text()))
        .collect();
    if current != options {
        sel.set_inner_html("");
        for (v, t) in &options {
            if let Ok(o) = web_sys::HtmlOptionElement::new_with_text_and_value(t, v) {
                let _ = sel.add_with_html_option_element(&o);
            }
        }
    }
    sel.set_value(&lab.chosen.to_string());
}
