//! The glossary dialog shows the state: open or closed, the term asked
//! for highlighted and scrolled to (the list from its top otherwise).

use crate::browser::dom::{by_id, elements};
use crate::model::state::PageState;
use web_sys::{Document, HtmlDialogElement};

/// Opens or closes the dialog as the state says.
pub fn render(doc: &Document, s: &PageState) {
    let Ok(d) = by_id::<HtmlDialogElement>(doc, "glossary") else {
        return;
    };
    let Some(key) = &s.glossary else {
        if d.open() {
            d.close();
        }
        return;
    };
    let opening = !d.open();
    if opening {
        let _ = d.show_modal();
    }
    for e in elements(doc, "#glossary-list .current") {
        let _ = e.class_list().remove_1("current");
    }
    let term = doc.get_element_by_id(&format!("term-{key}"));
    if let Some(t) = &term {
        let _ = t.class_list().add_1("current");
        let opts = web_sys::ScrollIntoViewOptions::new();
        opts.set_block(web_sys::ScrollLogicalPosition::Center);
        t.scroll_into_view_with_scroll_into_view_options(&opts);
    } else if opening {
        // no term asked for: the list from its top (title and first terms)
        if let Some(l) = doc.get_element_by_id("glossary-list") {
            l.set_scroll_top(0);
        }
        d.set_scroll_top(0);
    }
}
