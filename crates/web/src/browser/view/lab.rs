//! The path lab's controls show the state: the points field (unless a
//! person is typing in it), the check boxes, the posture choices.

use crate::browser::dom::{by_id, set_checked};
use crate::model::state::PageState;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlInputElement};

/// Writes the path lab's controls.
pub fn render(doc: &Document, s: &PageState) {
    let lab = &s.lab;
    let focused = doc.active_element().map(|e| e.id());
    if let Ok(i) = by_id::<HtmlInputElement>(doc, "path-points") {
        if focused.as_deref() != Some("path-points") {
            i.set_value(&lab.text());
        }
    }
    set_checked(doc, "path-closed", lab.poly.closed);
    set_checked(doc, "path-draw", lab.drawing);
    let Ok(sel) = by_id::<web_sys::HtmlSelectElement>(doc, "path-posture") else {
        return;
    };
    let options: Vec<(String, String)> = match &lab.tracked {
        Some((_, t)) => t
            .branches
            .iter()
            .map(|b| {
                let what = if b.start_i == 0 {
                    format!("posture #{}", b.branch + 1)
                } else {
                    format!("branch #{} (appears on the way)", b.branch + 1)
                };
                let end = if b.completes {
                    "completes"
                } else {
                    "meets a singularity"
                };
                (b.branch.to_string(), format!("{what}: {end}"))
            })
            .collect(),
        None => Vec::new(),
    };
    let current: Vec<(String, String)> = (0..sel.length())
        .filter_map(|k| sel.item(k))
        .filter_map(|e| e.dyn_into::<web_sys::HtmlOptionElement>().ok())
        .map(|o| (o.value(), o.text()))
        .collect();
    if current != options {
        sel.set_inner_html("");
        for (v, t) in &options {
            if let Ok(o) = web_sys::HtmlOptionElement::new_with_text_and_value(t, v) {
                let _ = sel.add_with_html_option_element(&o);
            }
        }
    }
    sel.set_value(&lab.chosen.to_string());
}
