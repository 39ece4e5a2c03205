//! The tour on screen: its box docked beside the page, the panels its
//! step names (the others hidden meanwhile), the elements it names
//! (outlined, brought to the top of the screen once per step), its buttons,
//! its folded text.

use crate::browser::dom::{by_id, elements, set_hidden};
use crate::model::state::PageState;
use crate::model::tour::STEPS;
use web_sys::{Document, HtmlButtonElement};

/// Writes the tour from the state; `shown` is the step last scrolled to.
///
/// While a step is shown the body has the class `touring`: the tour box is
/// docked beside the page (at the bottom on a phone) and only the panels
/// holding what the step names (`tour-panel`) stay, so that everything the
/// text names fits one screen beside the box.
pub fn render(doc: &Document, s: &PageState, shown: &mut Option<usize>) {
    set_hidden(doc, "tour", s.tour.is_none());
    for class in ["tour-look", "tour-panel"] {
        for e in elements(doc, &format!(".{class}")) {
            let _ = e.class_list().remove_1(class);
        }
    }
    if let Some(b) = doc.body() {
        let _ = b
            .class_list()
            .toggle_with_force("touring", s.tour.is_some());
    }
    let Some(k) = s.tour else {
        *shown = None;
        return;
    };
    for id in STEPS[k].look_at {
        if let Some(e) = doc.get_element_by_id(id) {
            let _ = e.class_list().add_1("tour-look");
            if let Ok(Some(p)) = e.closest(".panel") {
                let _ = p.class_list().add_1("tour-panel");
            }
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

/// A new step: the page scrolls so that the box around everything the step
/// names starts at the top of the screen (or, taller than the screen, its
/// first element does).
fn bring_into_view(doc: &Document, k: usize) {
    let Some(win) = web_sys::window() else {
        return;
    };
    let rects: Vec<_> = STEPS[k]
        .look_at
        .iter()
        .filter_map(|id| doc.get_element_by_id(id))
        .map(|e| e.get_bounding_client_rect())
        .filter(|r| r.width() > 0.0)
        .collect();
    let Some(top) = rects.iter().map(|r| r.top()).reduce(f64::min) else {
        return;
    };
    // a small gap above, so that an outline is not cut
    win.scroll_by_with_x_and_y(0.0, top - 8.0);
}
