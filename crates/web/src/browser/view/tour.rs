//! The tour on screen: its box, the elements its step points at (outlined
//! and brought into view once per step, the box on the other side), its
//! buttons, its folded text.

use crate::browser::dom::{by_id, elements, inner_size, set_hidden};
use crate::model::state::PageState;
use crate::model::tour::STEPS;
use web_sys::{Document, HtmlButtonElement};

/// Writes the tour from the state; `shown` is the step last scrolled to.
pub fn render(doc: &Document, s: &PageState, shown: &mut Option<usize>) {
    set_hidden(doc, "tour", s.tour.is_none());
    for e in elements(doc, ".tour-look") {
        let _ = e.class_list().remove_1("tour-look");
    }
    let Some(k) = s.tour else {
        *shown = None;
        return;
    };
    for id in STEPS[k].look_at {
        if let Some(e) = doc.get_element_by_id(id) {
            let _ = e.class_list().add_1("tour-look");
        }
    }
    if *shown != Some(k) {
        *shown = Some(k);
        bring_into_view(doc, k);
    }
    let last = k + 1 == STEPS.len();
    if let Ok(b) = by_id::<HtmlButtonElement>(doc, "tour-next") {
        b.set_disabled(last);
    }
    if let Ok(b) = by_id::<HtmlButtonElement>(doc, "tour-prev") {
        b.set_disabled(k == 0);
    }
    if let (Some(t), Some(b)) = (
        doc.get_element_by_id("tour"),
        doc.get_element_by_id("tour-fold"),
    ) {
        let _ = t.class_list().toggle_with_force("folded", s.tour_folded);
        let _ = b.set_attribute(
            "aria-expanded",
            if s.tour_folded { "false" } else { "true" },
        );
        b.set_text_content(Some(if s.tour_folded {
            "Show text"
        } else {
            "Hide text"
        }));
    }
}

/// A new step: what it points at comes into view, and the tour box goes
/// to the other side of the screen.
fn bring_into_view(doc: &Document, k: usize) {
    let target = STEPS[k]
        .look_at
        .iter()
        .filter_map(|id| doc.get_element_by_id(id))
        .find(|e| e.get_bounding_client_rect().width() > 0.0);
    let Some(t) = target else {
        return;
    };
    let opts = web_sys::ScrollIntoViewOptions::new();
    opts.set_block(web_sys::ScrollLogicalPosition::Center);
    opts.set_inline(web_sys::ScrollLogicalPosition::Nearest);
    t.scroll_into_view_with_scroll_into_view_options(&opts);
    let r = t.get_bounding_client_rect();
    let (w, _) = web_sys::window()
        .map(|w| inner_size(&w, (1280.0, 720.0)))
        .unwrap_or((1280.0, 720.0));
    if let Some(b) = doc.get_element_by_id("tour") {
        let _ = b
            .class_list()
            .toggle_with_force("tour-left", r.left() + 0.5 * r.width() > 0.5 * w);
    }
}
