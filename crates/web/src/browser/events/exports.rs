//! The downloads: every panel's PNG and SVG button, the report, the
//! read-outs' CSV. A download that fails says why (through `update`).

use super::{listen, on};
use crate::browser::app::{dispatch, Shared};
use crate::browser::dom::elements;
use crate::browser::export;
use crate::model::state::Msg;

fn report(app: &Shared, r: Result<(), String>) {
    if let Err(e) = r {
        dispatch(app, Msg::ExportFailed(e));
    }
}

/// The export buttons' listeners.
pub fn attach(app: &Shared) {
    on(app, "readouts-csv", "click", |app, _| {
        report(app, export::export_readouts(app))
    });
    on(app, "report", "click", |app, _| {
        report(app, export::export_report(app))
    });
    on(app, "png-scale", "change", |app, _| {
        let v = crate::browser::dom::select_value(&app.borrow().screen.doc, "png-scale");
        dispatch(app, Msg::PngScale(v.parse().unwrap_or(1)));
    });
    let doc = app.borrow().screen.doc.clone();
    for btn in elements(&doc, "button[data-export], button[data-export-svg]") {
        let (svg, panel) = match (
            btn.get_attribute("data-export-svg"),
            btn.get_attribute("data-export"),
        ) {
            (Some(t), _) => (true, t),
            (None, Some(t)) => (false, t),
            _ => continue,
        };
        listen(app, &btn.into(), "click", true, move |app, _| {
            let r = if svg {
                export::export_svg(app, &panel)
            } else {
                export::export_png(app, &panel)
            };
            report(app, r);
        });
    }
}
