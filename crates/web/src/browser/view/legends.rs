//! The section's, the joint space's and the map's legends follow what they draw
//! ([`crate::model::legends`]): rewritten only when their entries change.

use crate::browser::view::setup::fill_legend;
use crate::model::class_panel::sketches;
use crate::model::legends::shown;
use crate::model::state::PageState;
use web_sys::Document;

/// Rewrites the legends whose entries changed.
pub fn render(doc: &Document, s: &PageState) {
    for id in ["section-legend", "joint-legend", "wt-legend"] {
        let Some(ul) = doc.get_element_by_id(id) else {
            continue;
        };
        let entries = shown(id, s);
        let mut sig: String = entries
            .iter()
            .map(|(l, _)| l.as_str())
            .collect::<Vec<_>>()
            .join("|");
        // a complete class map's legend has its classes' sketches
        let sketched =
            id == "wt-legend" && s.shows_classes() && s.classes.as_ref().is_some_and(|c| c.done());
        if sketched {
            sig.push_str("|sketched");
        }
        if ul.get_attribute("data-entries").as_deref() != Some(sig.as_str()) {
            let _ = fill_legend(doc, &ul, &entries);
            if sketched {
                let _ = add_sketches(doc, &ul, &sketches(s, SKETCH_PX));
            }
            let _ = ul.set_attribute("data-entries", &sig);
        }
    }
}

/// The side of a class's sketch in the legend (CSS pixels).
const SKETCH_PX: u32 = 44;

/// Appends each entry's sketch (an SVG document) to its item.
fn add_sketches(
    doc: &Document,
    ul: &web_sys::Element,
    sketches: &[Option<String>],
) -> Result<(), wasm_bindgen::JsValue> {
    let mut item = ul.first_element_child();
    for svg in sketches {
        let Some(li) = item else {
            break;
        };
        if let Some(svg) = svg {
            let span = doc.create_element("span")?;
            span.set_class_name("class-sketch");
            span.set_inner_html(svg);
            li.append_child(&span)?;
        }
        item = li.next_element_sibling();
    }
    Ok(())
}
