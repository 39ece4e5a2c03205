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
