//! The path lab's controls: drawing mode, presets, typed points (Apply or
//! Enter), closed, clear, the posture, animate, compare.

use super::{is_key, on};
use crate::browser::app::{dispatch, Shared};
use crate::browser::dom::{checked, field, select_value, set_select};
use crate::model::state::Msg;
use web_sys::Document;

fn path_text_msg(doc: &Document) -> Msg {
    Msg::PathText {
        text: field(doc, "path-points"),
        closed: checked(doc, "path-closed"),
    }
}

/// The path lab's listeners.
pub fn attach(app: &Shared) {
    on(app, "path-draw", "change", |app, _| {
        let on = checked(&app.borrow().screen.doc, "path-draw");
        dispatch(app, Msg::PathDraw(on));
    });
    on(app, "path-preset", "change", |app, _| {
        let doc = app.borrow().screen.doc.clone();
        let v = select_value(&doc, "path-preset");
        set_select(&doc, "path-preset", "");
        if !v.is_empty() {
            dispatch(app, Msg::PathPreset(v));
        }
    });
    on(app, "path-apply", "click", |app, _| {
        let m = path_text_msg(&app.borrow().screen.doc);
        dispatch(app, m);
    });
    on(app, "path-points", "keydown", |app, e| {
        if is_key(e, "Enter") {
            let m = path_text_msg(&app.borrow().screen.doc);
            dispatch(app, m);
        }
    });
    on(app, "path-closed", "change", |app, _| {
        // points typed but not applied yet go with the new closure
        let m = {
            let a = app.borrow();
            let doc = &a.screen.doc;
            let typed = field(doc, "path-points");
            if typed.trim() != a.state.lab.text().trim() && !typed.trim().is_empty() {
                path_text_msg(doc)
            } else {
                Msg::PathClosed(checked(doc, "path-closed"))
            }
        };
        dispatch(app, m);
    });
    on(app, "path-clear", "click", |app, _| {
        dispatch(app, Msg::PathClear)
    });
    on(app, "path-animate", "click", |app, _| {
        dispatch(app, Msg::PathAnimate)
    });
    on(app, "path-compare", "click", |app, _| {
        dispatch(app, Msg::PathCompare)
    });
    on(app, "path-posture", "change", |app, _| {
        let v = select_value(&app.borrow().screen.doc, "path-posture");
        if let Ok(k) = v.parse::<usize>() {
            dispatch(app, Msg::PathPosture(k));
        }
    });
}
