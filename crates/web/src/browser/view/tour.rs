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

/// A new step: the page scrolls so that the panels holding what the step
/// names start at the top of the screen, titles included — or, when that
/// would push a named element below the screen, the named elements do.
fn bring_into_view(doc: &Document, k: usize) {
    let Some(win) = web_sys::window() else {
        return;
    };
    let named: Vec<_> = STEPS[k]
        .look_at
        .iter()
        .filter_map(|id| doc.get_element_by_id(id))
        .filter(|e| e.get_bounding_client_rect().width() > 0.0)
        .collect();
    let rects: Vec<_> = named.iter().map(|e| e.get_bounding_client_rect()).collect();
    let (Some(top), Some(bottom)) = (
        rects.iter().map(|r| r.top()).reduce(f64::min),
        rects.iter().map(|r| r.bottom()).reduce(f64::max),
    ) else {
        return;
    };
    let panels_top = named
        .iter()
        .filter_map(|e| e.closest(".panel").ok().flatten())
        .map(|p| p.get_bounding_client_rect().top())
        .reduce(f64::min)
        .unwrap_or(top);
    let height = win
        .inner_height()
        .ok()
        .and_then(|h| h.as_f64())
        .unwrap_or(720.0);
    // a small gap above, so that an outline is not cut
    let to = if bottom - panels_top <= height - 16.0 {
        panels_top
    } else {
        top
    };
    win.scroll_by_with_x_and_y(0.0, to - 8.0);
}
