//! The manipulator's controls: Apply and Enter in the length fields, the
//! r2 slider, the view's reset, the overlay select (once the keyboard
//! rests), the check boxes, the posture-change button, the URL hash.

use super::{is_key, listen, on};
use crate::browser::app::{dispatch, Shared};
use crate::browser::dom::{checked, field, select_value, set_field};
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

/// The map axes' controls: Map, the reset, Enter in a range field, a
/// parameter chosen.
fn attach_axes(app: &Shared) {
    on(app, "map-axes-apply", "click", |app, _| {
        let m = axes_msg(&app.borrow().screen.doc);
        dispatch(app, m);
    });
    on(app, "map-axes-reset", "click", |app, _| {
        dispatch(app, Msg::MapAxesDefault)
    });
    for id in ["mx-min", "mx-max", "my-min", "my-max"] {
        on(app, id, "keydown", |app, e| {
            if is_key(e, "Enter") {
                let m = axes_msg(&app.borrow().screen.doc);
                dispatch(app, m);
            }
        });
    }
    // a parameter chosen: its range filled in, drawn on Map or Enter
    on(app, "mx-param", "change", |app, _| fill_range(app, "mx"));
    on(app, "my-param", "change", |app, _| fill_range(app, "my"));
}

/// The range fields of `axis` (`mx`, `my`) set to its new parameter's
/// default range.
fn fill_range(app: &Shared, axis: &str) {
    let a = app.borrow();
    let doc = &a.screen.doc;
    let name = select_value(doc, &format!("{axis}-param"));
    if let Ok(p) = ortho3r_core::maps::classes::Param::from_name(&name) {
        let v = a.state.robot_params().get(p);
        let (lo, hi) = crate::model::class_map::default_range(p, v);
        set_field(doc, &format!("{axis}-min"), &lo.to_string());
        set_field(doc, &format!("{axis}-max"), &hi.to_string());
    }
}

fn axes_msg(doc: &Document) -> Msg {
    let axis = |a: &str| {
        [
            select_value(doc, &format!("{a}-param")),
            field(doc, &format!("{a}-min")),
            field(doc, &format!("{a}-max")),
        ]
    };
    Msg::MapAxes {
        x: axis("mx"),
        y: axis("my"),
    }
}

/// The controls' listeners.
pub fn attach(app: &Shared) -> Result<(), String> {
    let win: web_sys::EventTarget = web_sys::window().ok_or("no window")?.into();
    listen(app, &win, "hashchange", true, |app, _| {
        let h = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        // the page's own write coming back changes nothing
        let url = app.borrow().url.clone();
        if !crate::browser::url::navigated(&url, &h) {
            dispatch(app, Msg::Hash(h));
        }
    });
    // a URL write still waiting for its frame is made before the page goes
    listen(app, &win, "pagehide", true, |app, _| {
        let url = app.borrow().url.clone();
        crate::browser::url::flush(&url);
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
    attach_axes(app);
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
