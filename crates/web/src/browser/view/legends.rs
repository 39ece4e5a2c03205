//! The section's, the joint space's and the map's legends follow what they draw
//! ([`crate::model::legends`]): rewritten only when their entries change.

use crate::browser::view::setup::fill_legend;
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
        let sig: String = entries
            .iter()
            .map(|(l, _)| l.as_str())
            .collect::<Vec<_>>()
            .join("|");
        if ul.get_attribute("data-entries").as_deref() != Some(sig.as_str()) {
            let _ = fill_legend(doc, &ul, &entries);
            let _ = ul.set_attribute("data-entries", &sig);
        }
    }
}
