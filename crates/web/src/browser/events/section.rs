//! The section: pointers (the path lab's vertices, the task disc, hovers),
//! clicks and double-clicks, the arrow keys, the zoom (wheel, buttons).

use super::{
    arrows, client, listen, on, pixel_map, pointer_input, pointer_pixel_map, target, value_at,
};
use crate::browser::app::{dispatch, Shared};
use crate::model::gesture::Phase;
use crate::model::panels::Panel;
use crate::model::state::Msg;
use wasm_bindgen::JsCast;

/// The section's listeners.
pub fn attach(app: &Shared) {
    let Some(t) = target(app, Panel::Section) else {
        return;
    };
    for (name, phase) in [
        ("pointerdown", Phase::Down),
        ("pointermove", Phase::Move),
        ("pointerup", Phase::Up),
        ("pointercancel", Phase::Cancel),
        ("pointerleave", Phase::Leave),
    ] {
        listen(app, &t, name, true, move |app, e| {
            let (Some(input), Some(map)) = (
                pointer_input(e, phase),
                pointer_pixel_map(app, Panel::Section, phase),
            ) else {
                return;
            };
            let (placing, drawing) = {
                let s = &app.borrow().state;
                (s.placing_task, s.lab.drawing)
            };
            if phase == Phase::Down && (placing || drawing) {
                if let Some(c) = e
                    .target()
                    .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
                {
                    let _ = c.set_pointer_capture(input.id);
                }
            }
            dispatch(app, Msg::SectionPointer { input, map });
        });
    }
    listen(app, &t, "click", true, |app, e| {
        // the flags copied: no borrow of the app may outlive this line
        // (dispatch needs it mutably)
        let busy = {
            let s = &app.borrow().state;
            s.placing_task || s.lab.drawing
        };
        if busy {
            return;
        }
        let Some((x, y)) = client(e) else { return };
        if let Some((rho, z)) = value_at(app, Panel::Section, x, y) {
            dispatch(app, Msg::SectionClick(rho, z));
        }
    });
    listen(app, &t, "dblclick", true, |app, e| {
        if !app.borrow().state.lab.drawing {
            return;
        }
        let (Some((x, y)), Some(m)) = (client(e), pixel_map(app, Panel::Section)) else {
            return;
        };
        if let Some((rho, z)) = m.value(x, y) {
            let tol = Some(m.span(8.0)).filter(|t| *t > 0.0).unwrap_or(0.05);
            dispatch(app, Msg::PathEnd { rho, z, tol });
        }
    });
    listen(app, &t, "keydown", false, |app, e| {
        let Some((dx, dy, big)) = arrows(e) else {
            return;
        };
        e.prevent_default();
        dispatch(app, Msg::SectionNudge { dx, dy, big });
    });
    attach_zoom(app, &t);
    on(app, "section-zoom-in", "click", |app, _| {
        zoom_button(app, 0.5)
    });
    on(app, "section-zoom-out", "click", |app, _| {
        zoom_button(app, 2.0)
    });
    on(app, "section-zoom-reset", "click", |app, _| {
        dispatch(app, Msg::SectionZoomReset)
    });
}

/// The zoom: the wheel about the pointer (the pinch goes through the
/// gesture machine with the other pointer events).
fn attach_zoom(app: &Shared, t: &web_sys::EventTarget) {
    listen(app, t, "wheel", false, |app, e| {
        let Some(w) = e.dyn_ref::<web_sys::WheelEvent>() else {
            return;
        };
        let Some(m) = pixel_map(app, Panel::Section) else {
            return;
        };
        let Some(at) = m.value(w.client_x() as f64, w.client_y() as f64) else {
            return; // outside the plot: the page scrolls
        };
        if w.delta_y() != 0.0 {
            e.prevent_default();
            let factor = if w.delta_y() > 0.0 { 1.25 } else { 0.8 };
            let current = (m.view.x, m.view.y);
            dispatch(
                app,
                Msg::SectionZoom {
                    at: Some(at),
                    factor,
                    current,
                },
            );
        }
    });
}

/// A zoom button: the window drawn scaled about its centre.
fn zoom_button(app: &Shared, factor: f64) {
    if let Some(m) = pixel_map(app, Panel::Section) {
        let current = (m.view.x, m.view.y);
        dispatch(
            app,
            Msg::SectionZoom {
                at: None,
                factor,
                current,
            },
        );
    }
}
