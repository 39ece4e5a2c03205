//! The tour: start, next, previous, leave, fold its text; Escape leaves
//! it (not while the glossary is open over it, nor from a field).

use super::{is_key, listen, on};
use crate::browser::app::{dispatch, Shared};
use crate::model::state::Msg;
use wasm_bindgen::JsCast;

/// The tour's listeners.
pub fn attach(app: &Shared) {
    on(app, "tour-start", "click", |app, _| {
        dispatch(app, Msg::Tour(Some(0)))
    });
    on(app, "tour-next", "click", |app, _| {
        let k = app.borrow().state.tour.map_or(0, |k| k + 1);
        dispatch(app, Msg::Tour(Some(k)));
    });
    on(app, "tour-prev", "click", |app, _| {
        let k = app.borrow().state.tour.map_or(0, |k| k.saturating_sub(1));
        dispatch(app, Msg::Tour(Some(k)));
    });
    on(app, "tour-leave", "click", |app, _| {
        dispatch(app, Msg::Tour(None))
    });
    // the explanation folds away (a small screen: the step and its buttons stay)
    on(app, "tour-fold", "click", |app, _| {
        dispatch(app, Msg::TourFold)
    });
    let page: web_sys::EventTarget = app.borrow().screen.doc.clone().into();
    listen(app, &page, "keydown", true, |app, e| {
        // (an Escape typed in a field is the field's, not the tour's)
        let in_field = e
            .target()
            .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
            .is_some_and(|el| matches!(el.tag_name().as_str(), "INPUT" | "TEXTAREA" | "SELECT"));
        // (the state read in its own block: dispatch needs the app mutably)
        let leave = {
            let s = &app.borrow().state;
            is_key(e, "Escape") && s.glossary.is_none() && !in_field && s.tour.is_some()
        };
        if leave {
            dispatch(app, Msg::Tour(None));
        }
    });
}
