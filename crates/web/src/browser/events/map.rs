//! The parameter map: pointers (through the model's gesture machine), the
//! wheel, the arrow keys.

use super::{arrows, listen, pointer_input, pointer_pixel_map, target, value_at};
use crate::browser::app::{dispatch, Shared};
use crate::model::gesture::Phase;
use crate::model::panels::Panel;
use crate::model::state::Msg;
use wasm_bindgen::JsCast;

/// The map's listeners.
pub fn attach(app: &Shared) {
    let Some(t) = target(app, Panel::Map) else {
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
                pointer_pixel_map(app, Panel::Map, phase),
            ) else {
                return;
            };
            if phase == Phase::Down {
                // the drag goes on outside the canvas
                if let Some(c) = e
                    .target()
                    .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
                {
                    let _ = c.set_pointer_capture(input.id);
                }
            }
            dispatch(app, Msg::MapPointer { input, map });
        });
    }
    listen(app, &t, "wheel", false, |app, e| {
        let Some(w) = e.dyn_ref::<web_sys::WheelEvent>() else {
            return;
        };
        e.prevent_default();
        if let Some((cx, cy)) = value_at(app, Panel::Map, w.client_x() as f64, w.client_y() as f64)
        {
            let f = if w.delta_y() > 0.0 { 1.25 } else { 0.8 };
            dispatch(app, Msg::Zoom(cx, cy, f));
        }
    });
    listen(app, &t, "keydown", false, |app, e| {
        let Some((dx, dy, big)) = arrows(e) else {
            return;
        };
        e.prevent_default();
        dispatch(app, Msg::Nudge { dx, dy, big });
    });
}
