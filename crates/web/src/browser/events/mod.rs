//! The page's events, each turned into a [`Msg`] and dispatched: one
//! `attach` function per panel or feature. Handlers read what the event
//! carries (a position, a key, a field as typed) and never change the
//! state themselves.

mod controls;
mod design;
mod exports;
mod glossary;
mod joint;
mod map;
mod path_lab;
mod section;
mod tour;
mod workers;

use crate::browser::app::Shared;
use crate::model::gesture::{Phase, PixelMap, PointerInput};
use crate::model::panels::Panel;
use gloo_events::{EventListener, EventListenerOptions};
use wasm_bindgen::JsCast;
use web_sys::{KeyboardEvent, PointerEvent};

/// Attaches every listener of the page.
pub fn attach(app: &Shared) -> Result<(), String> {
    map::attach(app);
    section::attach(app);
    joint::attach(app);
    controls::attach(app)?;
    glossary::attach(app);
    tour::attach(app);
    path_lab::attach(app);
    design::attach(app);
    exports::attach(app);
    workers::attach(app);
    Ok(())
}

/// Listens to `name` on `target` for as long as the app lives; `passive`
/// listeners cannot prevent the default.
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

/// Listens to `name` on the element `#id`, if the page has it.
pub(crate) fn on(app: &Shared, id: &str, name: &'static str, f: fn(&Shared, &web_sys::Event)) {
    let el = app.borrow().screen.doc.get_element_by_id(id);
    if let Some(el) = el {
        listen(app, &el.into(), name, true, f);
    }
}

/// The panel's canvas as an event target.
fn target(app: &Shared, p: Panel) -> Option<web_sys::EventTarget> {
    app.borrow().screen.canvas(p).map(Into::into)
}

/// Client pixels → panel `p`'s values: its canvas's box and its last view.
pub(crate) fn pixel_map(app: &Shared, p: Panel) -> Option<PixelMap> {
    let b = measure(app, p)?;
    with_box(app, p, b)
}

/// [`pixel_map`] for a pointer event: from a press to its release the box
/// measured at the press is used (the canvas does not move under a held
/// pointer, and measuring after each redraw of a drag would force a layout
/// of the page each time).
pub(crate) fn pointer_pixel_map(app: &Shared, p: Panel, phase: Phase) -> Option<PixelMap> {
    let held = {
        let a = app.borrow();
        a.press_boxes.iter().find(|(q, _)| *q == p).map(|(_, b)| *b)
    };
    let b = match (phase, held) {
        (Phase::Move | Phase::Up | Phase::Cancel, Some(b)) => b,
        _ => {
            let b = measure(app, p)?;
            if phase == Phase::Down {
                let mut a = app.borrow_mut();
                a.press_boxes.retain(|(q, _)| *q != p);
                a.press_boxes.push((p, b));
            }
            b
        }
    };
    if matches!(phase, Phase::Up | Phase::Cancel | Phase::Leave) {
        app.borrow_mut().press_boxes.retain(|(q, _)| *q != p);
    }
    with_box(app, p, b)
}

/// The box of panel `p`'s canvas `[left, top, width, height]`, client px.
fn measure(app: &Shared, p: Panel) -> Option<[f64; 4]> {
    let r = app.borrow().screen.canvas(p)?.get_bounding_client_rect();
    Some([r.left(), r.top(), r.width(), r.height()])
}

fn with_box(app: &Shared, p: Panel, b: [f64; 4]) -> Option<PixelMap> {
    let a = app.borrow();
    let c = a.screen.canvas(p)?;
    Some(PixelMap {
        origin: (b[0], b[1]),
        scale: (
            c.width() as f64 / b[2].max(1.0),
            c.height() as f64 / b[3].max(1.0),
        ),
        view: a.screen.view(p)?,
    })
}

/// The value under a client point of panel `p`.
pub(crate) fn value_at(app: &Shared, p: Panel, x: f64, y: f64) -> Option<(f64, f64)> {
    pixel_map(app, p)?.value(x, y)
}

/// A pointer event as the model's input.
fn pointer_input(e: &web_sys::Event, phase: Phase) -> Option<PointerInput> {
    let p = e.dyn_ref::<PointerEvent>()?;
    Some(PointerInput {
        phase,
        id: p.pointer_id(),
        x: p.client_x() as f64,
        y: p.client_y() as f64,
        touch: p.pointer_type() == "touch",
    })
}

/// The steps of an arrow key `(right, up)`, and Shift.
fn arrows(e: &web_sys::Event) -> Option<(i32, i32, bool)> {
    let k = e.dyn_ref::<KeyboardEvent>()?;
    let (dx, dy) = match k.key().as_str() {
        "ArrowLeft" => (-1, 0),
        "ArrowRight" => (1, 0),
        "ArrowUp" => (0, 1),
        "ArrowDown" => (0, -1),
        _ => return None,
    };
    Some((dx, dy, k.shift_key()))
}

/// Whether the event is a press of `key`.
fn is_key(e: &web_sys::Event, key: &str) -> bool {
    e.dyn_ref::<KeyboardEvent>().is_some_and(|k| k.key() == key)
}

/// Client position of a mouse event.
fn client(e: &web_sys::Event) -> Option<(f64, f64)> {
    let m = e.dyn_ref::<web_sys::MouseEvent>()?;
    Some((m.client_x() as f64, m.client_y() as f64))
}
