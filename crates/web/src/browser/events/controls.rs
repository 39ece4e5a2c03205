//! The manipulator's controls: Apply and Enter in the length fields, the
//! r2 slider, the view's reset, the overlay select (once the keyboard
//! rests), the check boxes, the posture-change button, the URL hash.

use super::{is_key, listen, on};
use crate::browser::app::{dispatch, Shared};
use crate::browser::dom::{checked, field, select_value};
use crate::model::state::Msg;
use gloo_timers::callback::Timeout;
use ortho3r_core::maps::MapIndex;
use web_sys::Document;

/// How long the keyboard must rest on the overlay list before it computes.
const OVERLAY_REST_MS: u32 = 300;

fn apply_msg(doc: &Document) -> Msg {
    Msg::Apply {
        d3: field(doc, "d3-input"),
        d4: field(doc, "d4-input"),
        r2: field(doc, "r2-input"),
        twist: [
            field(doc, "a2-input"),
            field(doc, "a3-input"),
            field(doc, "r3-input"),
        ],
        limits: crate::model::joint_stops::FIELDS.map(|id| field(doc, id)),
    }
}

/// The controls' listeners.
pub fn attach(app: &Shared) -> Result<(), String> {
    let win: web_sys::EventTarget = web_sys::window().ok_or("no window")?.into();
    listen(app, &win, "hashchange", true, |app, _| {
        let h = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        dispatch(app, Msg::Hash(h));
    });
    on(app, "apply", "click", |app, _| {
        let m = apply_msg(&app.borrow().screen.doc);
        dispatch(app, m);
    });
    on(app, "family", "click", |app, _| dispatch(app, Msg::Family));
    for id in [
        "d3-input",
        "d4-input",
        "r2-input",
        "a2-input",
        "a3-input",
        "r3-input",
        "lim1-input",
        "lim2-input",
        "lim3-input",
    ] {
        on(app, id, "keydown", |app, e| {
            if is_key(e, "Enter") {
                let m = apply_msg(&app.borrow().screen.doc);
                dispatch(app, m);
            }
        });
    }
    on(app, "r2-slider", "input", |app, _| {
        let v = field(&app.borrow().screen.doc, "r2-slider");
        dispatch(app, Msg::R2Slider(v));
    });
    on(app, "reset-view", "click", |app, _| {
        dispatch(app, Msg::ResetView)
    });
    on(app, "overlay", "change", |app, _| {
        let v = select_value(&app.borrow().screen.doc, "overlay");
        // arrowing through the list fires a change per step: the choice is
        // applied once the keyboard has rested
        let app2 = app.clone();
        let t = Timeout::new(OVERLAY_REST_MS, move || {
            app2.borrow_mut().overlay_timer = None;
            dispatch(&app2, Msg::Overlay(MapIndex::from_name(&v)));
        });
        app.borrow_mut().overlay_timer = Some(t);
    });
    on(app, "overlay-fixed", "change", |app, _| {
        let on = checked(&app.borrow().screen.doc, "overlay-fixed");
        dispatch(app, Msg::FixedScale(on));
    });
    on(app, "kinv-heat", "change", |app, _| {
        let on = checked(&app.borrow().screen.doc, "kinv-heat");
        dispatch(app, Msg::Heat(on));
    });
    on(app, "posture", "click", |app, _| {
        dispatch(app, Msg::PostureChange)
    });
    on(app, "design-place-task", "change", |app, _| {
        let on = checked(&app.borrow().screen.doc, "design-place-task");
        dispatch(app, Msg::PlaceTask(on));
    });
    Ok(())
}
