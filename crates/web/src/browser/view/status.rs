//! The overlay's status line and its attributes: the timings, the
//! generation (computations started) and the workers able to compute.

use crate::browser::dom::set_text;
use crate::model::readouts;
use crate::model::state::PageState;
use web_sys::Document;

/// Writes `#overlay-status` (the e2e test reads its attributes).
pub fn render(doc: &Document, s: &PageState) {
    let Some(el) = doc.get_element_by_id("overlay-status") else {
        return;
    };
    let _ = el.set_attribute("data-gen", &s.gen.to_string());
    let _ = el.set_attribute("data-workers", &s.live_workers().to_string());
    set_text(doc, "overlay-status", &readouts::overlay_status(s));
    // the class map's progress (the e2e test reports its timings)
    let class = s.classes.as_ref();
    let attrs = [
        ("data-class-gen", class.map(|c| c.gen.to_string())),
        (
            "data-class-computed",
            class.map(|c| c.plan.computed().to_string()),
        ),
        (
            "data-class-first-ms",
            class.and_then(|c| c.first_ms).map(|t| format!("{t:.0}")),
        ),
        (
            "data-class-full-ms",
            class.and_then(|c| c.full_ms).map(|t| format!("{t:.0}")),
        ),
    ];
    for (k, v) in attrs {
        let _ = match v {
            Some(v) => el.set_attribute(k, &v),
            None => el.remove_attribute(k),
        };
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
