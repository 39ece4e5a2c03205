//! The read-outs, the messages and the canvases' text alternatives.

use crate::browser::dom::{by_id, now, set_text};
use crate::model::readouts;
use crate::model::state::PageState;
use web_sys::{Document, HtmlInputElement};

/// Every read-out and message of the state.
pub fn render(doc: &Document, s: &PageState) {
    for (id, text) in readouts::texts(s) {
        set_text(doc, id, &text);
    }
    if let Some(e) = doc.get_element_by_id("error") {
        let _ = e.set_attribute("data-visible", if s.error.is_empty() { "0" } else { "1" });
    }
    let near = s.sel.nearest.near_boundary();
    for id in readouts::NEAR_BOUNDARY_IDS {
        if let Some(e) = doc.get_element_by_id(id) {
            let _ = e.class_list().toggle_with_force("near-boundary", near);
        }
    }
    crate::browser::dom::set_hidden(doc, "overlay-scale", s.overlay.is_none());
    // each canvas says what it shows
    for (id, label) in readouts::canvas_labels(s) {
        if let Some(c) = doc.get_element_by_id(id) {
            if c.get_attribute("aria-label").as_deref() != Some(label.as_str()) {
                let _ = c.set_attribute("aria-label", &label);
            }
        }
    }
    // an embedded panel links to the full app in the same state
    if let Some(l) = doc.get_element_by_id("embed-link") {
        let _ = l.set_attribute("href", &format!("./{}", s.hash()));
    }
}

/// A new selection: the length fields show it, and how long it took
/// (`#val-time`, with the compute time and each panel's drawing time).
pub fn selection_inputs(doc: &Document, s: &PageState, (t0, t1): (f64, f64), ms: &[String]) {
    for (id, v) in readouts::inputs(s) {
        if let Ok(i) = by_id::<HtmlInputElement>(doc, id) {
            i.set_value(&v);
        }
    }
    if let Some(el) = doc.get_element_by_id("val-time") {
        el.set_text_content(Some(&format!("{:.1}", now() - t0)));
        let _ = el.set_attribute("data-compute-ms", &format!("{:.2}", t1 - t0));
        let _ = el.set_attribute("data-panels", &ms.join(" "));
    }
}
