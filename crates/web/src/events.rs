//! The page's events, each turned into a [`Msg`] and dispatched.

use crate::canvas::js_err;
use crate::dom::{by_id, dispatch, render, Shared};
use crate::export::{export_png, export_svg};
use crate::wire::FromWorker;

use crate::panels::Panel;
use crate::state::{Msg, Redraw};
use gloo_events::{EventListener, EventListenerOptions};
use ortho3r_core::maps::MapIndex;
use wasm_bindgen::JsCast;
use web_sys::{
    Document, HtmlElement, HtmlInputElement, HtmlSelectElement, KeyboardEvent, MessageEvent,
    PointerEvent,
};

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

pub(crate) fn listen(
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

/// Opens the glossary, scrolled to `key`'s term (highlighted).
fn open_glossary(doc: &Document, key: Option<&str>) {
    if let Ok(d) = by_id::<web_sys::HtmlDialogElement>(doc, "glossary") {
        if !d.open() {
            let _ = d.show_modal();
        }
        if let Ok(old) = doc.query_selector_all("#glossary-list .current") {
            for k in 0..old.length() {
                if let Some(e) = old
                    .item(k)
                    .and_then(|n| n.dyn_into::<web_sys::Element>().ok())
                {
                    let _ = e.class_list().remove_1("current");
                }
            }
        }
        if let Some(t) = key.and_then(|k| doc.get_element_by_id(&format!("term-{k}"))) {
            let _ = t.class_list().add_1("current");
            t.scroll_into_view();
        }
    }
}

/// The steps of an arrow key `(right, up)`.
fn arrows(key: &str) -> Option<(i32, i32)> {
    match key {
        "ArrowLeft" => Some((-1, 0)),
        "ArrowRight" => Some((1, 0)),
        "ArrowUp" => Some((0, 1)),
        "ArrowDown" => Some((0, -1)),
        _ => None,
    }
}

fn checked(doc: &Document, id: &str) -> bool {
    by_id::<HtmlInputElement>(doc, id)
        .map(|i| i.checked())
        .unwrap_or(false)
}

/// The path lab's drawing mode is on.
fn drawing_path(doc: &Document) -> bool {
    checked(doc, "path-draw")
}

fn path_text_msg(doc: &Document) -> Msg {
    Msg::PathText {
        text: field(doc, "path-points"),
        closed: checked(doc, "path-closed"),
    }
}

/// The section point under the pointer and the pick radius of a vertex
/// (8 canvas pixels, in section units).
fn pick_at(app: &Shared, x: f64, y: f64) -> Option<(f64, f64, f64)> {
    let (rho, z) = value_at(app, Panel::Section, x, y)?;
    let tol = value_at(app, Panel::Section, x + 8.0, y)
        .map(|(r2, _)| (r2 - rho).abs())
        .filter(|t| *t > 0.0)
        .unwrap_or(0.05);
    Some((rho, z, tol))
}

fn as_pointer(e: &web_sys::Event) -> Option<PointerEvent> {
    e.dyn_ref::<PointerEvent>().cloned()
}

pub(crate) fn wire(app: &Shared) -> Result<(), String> {
    let doc = app.borrow().doc.clone();
    let canvas = |p: Panel| app.borrow().canvas(p);
    if let Some(map) = canvas(Panel::Map) {
        let t: web_sys::EventTarget = map.clone().into();
        let m2 = map.clone();
        listen(app, &t, "pointerdown", false, move |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let _ = m2.set_pointer_capture(p.pointer_id());
            let (x, y) = (p.client_x() as f64, p.client_y() as f64);
            let n = {
                let mut a = app.borrow_mut();
                a.pointers.retain(|q| q.0 != p.pointer_id());
                a.pointers.push((p.pointer_id(), x, y));
                a.pointers.len()
            };
            // a second finger starts a pinch, not a selection; a finger
            // selects only once it is a tap or a drag (it may become a pinch)
            if n == 1 && p.pointer_type() == "touch" {
                app.borrow_mut().touch_start = Some((x, y));
            } else if n == 1 {
                if let Some((d3, d4)) = value_at(app, Panel::Map, x, y) {
                    dispatch(app, Msg::MapDown(d3, d4));
                }
            } else {
                app.borrow_mut().touch_start = None;
            }
        });
        listen(app, &t, "pointermove", true, move |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let (x, y) = (p.client_x() as f64, p.client_y() as f64);
            // two fingers: zoom by the change of their distance, about their
            // middle (the reference moves only when a zoom is applied)
            let pinch = {
                let a = app.borrow();
                if a.pointers.len() == 2 && a.pointers.iter().any(|q| q.0 == p.pointer_id()) {
                    let mut moved = a.pointers.clone();
                    for q in moved.iter_mut().filter(|q| q.0 == p.pointer_id()) {
                        (q.1, q.2) = (x, y);
                    }
                    let d = |v: &[(i32, f64, f64)]| (v[0].1 - v[1].1).hypot(v[0].2 - v[1].2);
                    let f = d(&a.pointers) / d(&moved).max(1.0);
                    let mid = (
                        0.5 * (moved[0].1 + moved[1].1),
                        0.5 * (moved[0].2 + moved[1].2),
                    );
                    Some((f, mid, moved))
                } else {
                    None
                }
            };
            if let Some((f, mid, moved)) = pinch {
                if (f - 1.0).abs() > 0.02 {
                    app.borrow_mut().pointers = moved;
                    if let Some((cx, cy)) = value_at(app, Panel::Map, mid.0, mid.1) {
                        dispatch(app, Msg::Zoom(cx, cy, f.clamp(0.5, 2.0)));
                    }
                }
                return;
            }
            // a single finger that moved: a drag begins where it touched
            let start = app.borrow().touch_start;
            if let Some((sx, sy)) = start {
                if (x - sx).hypot(y - sy) < 6.0 {
                    return;
                }
                app.borrow_mut().touch_start = None;
                if let Some((d3, d4)) = value_at(app, Panel::Map, sx, sy) {
                    dispatch(app, Msg::MapDown(d3, d4));
                }
            }
            let v = value_at(app, Panel::Map, x, y);
            dispatch(app, Msg::MapMove(v));
        });
        listen(app, &t, "pointerup", true, move |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let n = {
                let mut a = app.borrow_mut();
                let before = a.pointers.len();
                a.pointers.retain(|q| q.0 != p.pointer_id());
                before
            };
            if n >= 2 {
                return; // the end of a pinch
            }
            let (x, y) = (p.client_x() as f64, p.client_y() as f64);
            // a tap: select where it touched
            let tap = app.borrow_mut().touch_start.take();
            if let Some((sx, sy)) = tap {
                if let Some((d3, d4)) = value_at(app, Panel::Map, sx, sy) {
                    dispatch(app, Msg::MapDown(d3, d4));
                }
            }
            let v = value_at(app, Panel::Map, x, y);
            dispatch(app, Msg::MapUp(v));
        });
        listen(app, &t, "pointercancel", true, move |app, e| {
            let Some(p) = as_pointer(e) else { return };
            let mut a = app.borrow_mut();
            a.pointers.retain(|q| q.0 != p.pointer_id());
            a.touch_start = None;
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
        let s2 = sec.clone();
        let t: web_sys::EventTarget = sec.into();
        // with "place the task disc" ticked: a press sets its centre, a drag
        // its radius
        let s3 = s2.clone();
        listen(app, &t, "pointerdown", true, move |app, e| {
            let Some(p) = as_pointer(e) else { return };
            if drawing_path(&app.borrow().doc) && !crate::design_dom::placing(&app.borrow().doc) {
                let _ = s3.set_pointer_capture(p.pointer_id());
                let (x, y) = (p.client_x() as f64, p.client_y() as f64);
                if let Some((rho, z, tol)) = pick_at(app, x, y) {
                    dispatch(app, Msg::PathPress { rho, z, tol });
                }
                return;
            }
            if !crate::design_dom::placing(&app.borrow().doc) {
                return;
            }
            let _ = s2.set_pointer_capture(p.pointer_id());
            if let Some((rho, z)) = value_at(
                app,
                Panel::Section,
                p.client_x() as f64,
                p.client_y() as f64,
            ) {
                app.borrow_mut().task_anchor = Some((rho, z));
                let r = app.borrow().state.task_disc().map(|d| d.2).unwrap_or(0.1);
                dispatch(app, Msg::TaskDisc(Some((rho, z, r))));
            }
        });
        listen(app, &t, "pointerup", true, |app, _| {
            app.borrow_mut().task_anchor = None;
            if app.borrow().state.lab.drag.is_some() {
                dispatch(app, Msg::PathRelease);
            }
        });
        listen(app, &t, "dblclick", true, |app, e| {
            let Some(m) = e.dyn_ref::<web_sys::MouseEvent>() else {
                return;
            };
            if !drawing_path(&app.borrow().doc) {
                return;
            }
            if let Some((rho, z, tol)) = pick_at(app, m.client_x() as f64, m.client_y() as f64) {
                dispatch(app, Msg::PathEnd { rho, z, tol });
            }
        });
        listen(app, &t, "click", true, |app, e| {
            let Some(m) = e.dyn_ref::<web_sys::MouseEvent>() else {
                return;
            };
            if crate::design_dom::placing(&app.borrow().doc) || drawing_path(&app.borrow().doc) {
                return;
            }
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
            if app.borrow().state.lab.drag.is_some() {
                if let Some((rho, z)) = v {
                    dispatch(app, Msg::PathDrag(rho, z));
                }
                return;
            }
            let anchor = app.borrow().task_anchor;
            if let (Some((rho, z)), Some((a, b))) = (anchor, v) {
                let r = (a - rho).hypot(b - z);
                if r > 1e-3 {
                    dispatch(app, Msg::TaskDisc(Some((rho, z, r))));
                }
                return;
            }
            dispatch(app, Msg::SectionHover(v));
        });
        listen(app, &t, "pointerleave", true, |app, _| {
            dispatch(app, Msg::SectionHover(None))
        });
        listen(app, &t, "keydown", false, |app, e| {
            let Some(k) = e.dyn_ref::<KeyboardEvent>() else {
                return;
            };
            let Some((dx, dy)) = arrows(&k.key()) else {
                return;
            };
            e.prevent_default();
            dispatch(
                app,
                Msg::SectionNudge {
                    dx,
                    dy,
                    big: k.shift_key(),
                },
            );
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
        listen(app, &t, "keydown", false, |app, e| {
            let Some(k) = e.dyn_ref::<KeyboardEvent>() else {
                return;
            };
            let Some((dx, dy)) = arrows(&k.key()) else {
                return;
            };
            e.prevent_default();
            dispatch(
                app,
                Msg::JointNudge {
                    dx,
                    dy,
                    big: k.shift_key(),
                },
            );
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
        // arrowing through the list fires a change per step: the choice is
        // applied once the keyboard has rested 300 ms
        let app2 = app.clone();
        let t = gloo_timers::callback::Timeout::new(300, move || {
            app2.borrow_mut().overlay_timer = None;
            dispatch(&app2, Msg::Overlay(MapIndex::from_name(&v)));
        });
        app.borrow_mut().overlay_timer = Some(t);
    });
    on("overlay-fixed", "change", |app, _| {
        let on = checked(&app.borrow().doc, "overlay-fixed");
        dispatch(app, Msg::FixedScale(on));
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
    // the glossary: the button, and a click (or Enter) on a defined term
    on("glossary-open", "click", |app, _| {
        open_glossary(&app.borrow().doc, None)
    });
    if let Ok(terms) = doc.query_selector_all("[data-term]") {
        for k in 0..terms.length() {
            let Some(el) = terms
                .item(k)
                .and_then(|n| n.dyn_into::<web_sys::Element>().ok())
            else {
                continue;
            };
            let key = el.get_attribute("data-term").unwrap_or_default();
            let key2 = key.clone();
            listen(app, &el.clone().into(), "click", true, move |app, e| {
                // the heat-map label's click belongs to its checkbox
                if e.target()
                    .and_then(|t| t.dyn_into::<HtmlInputElement>().ok())
                    .is_some()
                {
                    return;
                }
                if key == "heat" {
                    return;
                }
                open_glossary(&app.borrow().doc, Some(&key));
            });
            listen(app, &el.into(), "keydown", false, move |app, e| {
                let k = e
                    .dyn_ref::<KeyboardEvent>()
                    .map(|k| k.key())
                    .unwrap_or_default();
                if k == "Enter" || k == " " {
                    // else the key's default would press the dialog's Close
                    e.prevent_default();
                    open_glossary(&app.borrow().doc, Some(&key2));
                }
            });
        }
    }
    on("readouts-csv", "click", |app, _| {
        if let Err(e) = crate::export::export_readouts(app) {
            app.borrow_mut().state.error = e;
            render(app, Redraw::TEXTS, 0.0, 0.0);
        }
    });
    on("report", "click", |app, _| {
        if let Err(e) = crate::export::export_report(app) {
            app.borrow_mut().state.error = e;
            render(app, Redraw::TEXTS, 0.0, 0.0);
        }
    });
    // the tour
    on("tour-start", "click", |app, _| {
        dispatch(app, Msg::Tour(Some(0)))
    });
    on("tour-next", "click", |app, _| {
        let k = app.borrow().state.tour.map_or(0, |k| k + 1);
        dispatch(app, Msg::Tour(Some(k)));
    });
    on("tour-prev", "click", |app, _| {
        let k = app.borrow().state.tour.map_or(0, |k| k.saturating_sub(1));
        dispatch(app, Msg::Tour(Some(k)));
    });
    on("tour-leave", "click", |app, _| {
        dispatch(app, Msg::Tour(None))
    });
    // the explanation folds away (a small screen: the step and its buttons stay)
    on("tour-fold", "click", |app, _| {
        let doc = app.borrow().doc.clone();
        if let (Some(t), Some(b)) = (
            doc.get_element_by_id("tour"),
            doc.get_element_by_id("tour-fold"),
        ) {
            let folded = t.class_list().toggle("folded").unwrap_or(false);
            let _ = b.set_attribute("aria-expanded", if folded { "false" } else { "true" });
            b.set_text_content(Some(if folded { "Show text" } else { "Hide text" }));
        }
    });
    // Escape leaves the tour (the glossary, a modal dialog, closes itself first)
    let page: web_sys::EventTarget = app.borrow().doc.clone().into();
    listen(app, &page, "keydown", true, |app, e| {
        let escape = e.dyn_ref::<KeyboardEvent>().map(|k| k.key()) == Some("Escape".into());
        let glossary_open = by_id::<web_sys::HtmlDialogElement>(&app.borrow().doc, "glossary")
            .is_ok_and(|d| d.open());
        // (an Escape typed in a field is the field's, not the tour's)
        let in_field = e
            .target()
            .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
            .is_some_and(|el| matches!(el.tag_name().as_str(), "INPUT" | "TEXTAREA" | "SELECT"));
        if escape && !glossary_open && !in_field && app.borrow().state.tour.is_some() {
            dispatch(app, Msg::Tour(None));
        }
    });
    // the path lab
    on("path-draw", "change", |app, _| {
        let on = drawing_path(&app.borrow().doc);
        dispatch(app, Msg::PathDraw(on));
    });
    on("path-preset", "change", |app, _| {
        let doc = app.borrow().doc.clone();
        let Ok(sel) = by_id::<HtmlSelectElement>(&doc, "path-preset") else {
            return;
        };
        let v = sel.value();
        sel.set_value("");
        if !v.is_empty() {
            dispatch(app, Msg::PathPreset(v));
        }
    });
    on("path-apply", "click", |app, _| {
        let m = path_text_msg(&app.borrow().doc);
        dispatch(app, m);
    });
    on("path-points", "keydown", |app, e| {
        if e.dyn_ref::<KeyboardEvent>().map(|k| k.key()) == Some("Enter".into()) {
            let m = path_text_msg(&app.borrow().doc);
            dispatch(app, m);
        }
    });
    on("path-closed", "change", |app, _| {
        // points typed but not applied yet go with the new closure
        let (typed, shown) = {
            let a = app.borrow();
            (field(&a.doc, "path-points"), a.state.lab.text())
        };
        let m = if typed.trim() != shown.trim() && !typed.trim().is_empty() {
            path_text_msg(&app.borrow().doc)
        } else {
            Msg::PathClosed(checked(&app.borrow().doc, "path-closed"))
        };
        dispatch(app, m);
    });
    on("path-clear", "click", |app, _| {
        dispatch(app, Msg::PathClear)
    });
    on("path-animate", "click", |app, _| {
        dispatch(app, Msg::PathAnimate)
    });
    on("path-compare", "click", |app, _| {
        dispatch(app, Msg::PathCompare)
    });
    on("path-posture", "change", |app, _| {
        let v = by_id::<HtmlSelectElement>(&app.borrow().doc, "path-posture")
            .map(|s| s.value())
            .unwrap_or_default();
        if let Ok(k) = v.parse::<usize>() {
            dispatch(app, Msg::PathPosture(k));
        }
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
    crate::design_dom::wire(app)?;
    // worker replies
    let workers = app.borrow().workers.clone();
    for (k, w) in workers.iter().enumerate() {
        listen(app, &w.clone().into(), "message", true, move |app, e| {
            let Some(m) = e.dyn_ref::<MessageEvent>() else {
                return;
            };
            // a reply is a JSON string (see `wire`); one that cannot be read
            // stops what the worker was computing, with a message (its values
            // would never arrive)
            let reply = m
                .data()
                .as_string()
                .ok_or_else(|| "a worker reply that is not a string".to_string())
                .and_then(|s| FromWorker::from_wire(&s));
            let msg = match reply {
                Ok(FromWorker::Map(r)) => Msg::Worker(k, r),
                Ok(FromWorker::Design(r)) => Msg::DesignWorker(k, r),
                Ok(FromWorker::Failed(error)) | Err(error) => {
                    Msg::WorkerGarbled { worker: k, error }
                }
            };
            dispatch(app, msg);
        });
        // the worker's script failed to load or to run: it will not answer
        listen(app, &w.clone().into(), "error", true, move |app, _| {
            dispatch(app, Msg::WorkerDied(k));
        });
    }
    Ok(())
}
