//! The glossary: its button, a click (or Enter, Space) on a defined term,
//! and the dialog closing itself (its button, Escape).

use super::{is_key, listen, on};
use crate::browser::app::{dispatch, Shared};
use crate::browser::dom::elements;
use crate::model::state::Msg;
use wasm_bindgen::JsCast;
use web_sys::HtmlInputElement;

/// The glossary's listeners.
pub fn attach(app: &Shared) {
    on(app, "glossary-open", "click", |app, _| {
        dispatch(app, Msg::Glossary(Some(String::new())))
    });
    // the dialog closed itself (its Close button, Escape): the state follows
    on(app, "glossary", "close", |app, _| {
        dispatch(app, Msg::Glossary(None))
    });
    let terms = elements(&app.borrow().screen.doc, "[data-term]");
    for el in terms {
        let key = el.get_attribute("data-term").unwrap_or_default();
        let key2 = key.clone();
        listen(app, &el.clone().into(), "click", true, move |app, e| {
            // the heat-map label's click belongs to its checkbox
            let on_input = e
                .target()
                .and_then(|t| t.dyn_into::<HtmlInputElement>().ok())
                .is_some();
            if on_input || key == "heat" {
                return;
            }
            dispatch(app, Msg::Glossary(Some(key.clone())));
        });
        listen(app, &el.into(), "keydown", false, move |app, e| {
            if is_key(e, "Enter") || is_key(e, " ") {
                // else the key's default would press the dialog's Close
                e.prevent_default();
                dispatch(app, Msg::Glossary(Some(key2.clone())));
            }
        });
    }
}
