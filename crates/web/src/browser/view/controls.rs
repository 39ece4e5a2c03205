//! The controls show the state (a shared link or the tour sets them): the
//! length fields marked invalid, the overlay select, the check boxes.

use crate::browser::dom::{set_checked, set_field, set_select};
use crate::model::state::PageState;
use web_sys::Document;

/// Writes the controls from the state; the overlay select is left alone
/// while a choice waits for the keyboard to rest (`overlay_pending`).
pub fn render(doc: &Document, s: &PageState, overlay_pending: bool) {
    // a rejected length field is marked until a valid Apply
    for f in ["d3", "d4", "r2", "a2", "a3", "r3", "lim1", "lim2", "lim3"] {
        if let Some(e) = doc.get_element_by_id(&format!("{f}-input")) {
            let bad = s.invalid == Some(f);
            let _ = e.set_attribute("aria-invalid", if bad { "true" } else { "false" });
        }
    }
    // the fields of a refused axis
    for (axis, ids) in [
        ("mx", ["mx-param", "mx-min", "mx-max"]),
        ("my", ["my-param", "my-min", "my-max"]),
    ] {
        for id in ids {
            if let Some(e) = doc.get_element_by_id(id) {
                let bad = s.invalid == Some(axis);
                let _ = e.set_attribute("aria-invalid", if bad { "true" } else { "false" });
            }
        }
    }
    if !overlay_pending {
        set_select(
            doc,
            "overlay",
            s.overlay_choice.map_or("none", |i| i.name()),
        );
    }
    set_checked(doc, "kinv-heat", s.heat);
    set_checked(doc, "overlay-fixed", s.fixed_scale);
    set_checked(doc, "design-place-task", s.placing_task);
}

/// Writes the axis controls from the state's axes.
pub fn axes(doc: &Document, s: &PageState) {
    let short = |v: f64| ortho3r_core::error::short((v * 1e6).round() / 1e6);
    for (id, a) in [("mx", s.axes.x), ("my", s.axes.y)] {
        set_select(doc, &format!("{id}-param"), a.param.name());
        set_field(doc, &format!("{id}-min"), &short(a.min));
        set_field(doc, &format!("{id}-max"), &short(a.max));
    }
}
