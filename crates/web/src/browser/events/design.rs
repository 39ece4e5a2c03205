//! The design panel's events: Run (the form read as typed), Cancel, the
//! CSV download, the table (sort, pick), the front plot (hover, pick, the
//! keyboard).

use super::{listen, pixel_map};
use crate::browser::app::{dispatch, Shared};
use crate::browser::dom::{checked, field, select_value};
use crate::browser::view::design::GOALS;
use crate::model::design_form::DesignForm;
use crate::model::panels::Panel;
use crate::model::state::Msg;
use ortho3r_core::classify::Topology;
use wasm_bindgen::JsCast;
use web_sys::Document;

/// The form as typed.
pub fn read_form(doc: &Document) -> DesignForm {
    DesignForm {
        goals: GOALS
            .iter()
            .map(|(obj, sense)| (select_value(doc, obj), select_value(doc, sense)))
            .collect(),
        wt: Topology::ALL
            .iter()
            .map(|t| t.label())
            .filter(|l| checked(doc, &format!("design-wt-{l}")))
            .map(String::from)
            .collect(),
        cuspidal: select_value(doc, "design-cuspidal"),
        no_cavity: checked(doc, "design-no-cavity"),
        no_axial_void: checked(doc, "design-no-axial-void"),
        bound_on: select_value(doc, "design-bound-obj"),
        bound_min: field(doc, "design-bound-min"),
        bound_max: field(doc, "design-bound-max"),
        task: field(doc, "design-task"),
        task_four: checked(doc, "design-task-four"),
        d3: field(doc, "design-d3"),
        d4: field(doc, "design-d4"),
        r2: field(doc, "design-r2"),
    }
}

/// The front design under a pointer at client `(x, y)` (within 10 px).
fn front_hit(app: &Shared, x: f64, y: f64) -> Option<usize> {
    let m = pixel_map(app, Panel::Front)?;
    let a = app.borrow();
    let pts = crate::model::panels::front_points(&a.state);
    let (u, v) = ((x - m.origin.0) * m.scale.0, (y - m.origin.1) * m.scale.1);
    ortho3r_plot::front::hit(&m.view, &pts, u, v, 10.0)
}

/// The events of the design panel.
pub fn attach(app: &Shared) {
    let doc = app.borrow().screen.doc.clone();
    let el =
        |id: &str| -> Option<web_sys::EventTarget> { doc.get_element_by_id(id).map(Into::into) };
    if let Some(t) = el("design-form") {
        // Run (a submit button) and Enter in any field run the search; the
        // form itself never submits
        listen(app, &t, "submit", false, |app, e| {
            e.prevent_default();
            let form = read_form(&app.borrow().screen.doc);
            dispatch(app, Msg::DesignForm(form));
        });
        // any edit: the front shown may no longer be the form's
        for name in ["input", "change"] {
            listen(app, &t, name, true, |app, _| {
                let form = read_form(&app.borrow().screen.doc);
                dispatch(app, Msg::DesignEdited(form));
            });
        }
    }
    if let Some(t) = el("design-cancel") {
        listen(app, &t, "click", true, |app, _| {
            dispatch(app, Msg::DesignCancel)
        });
    }
    if let Some(t) = el("design-csv") {
        listen(app, &t, "click", true, |app, _| {
            let r = crate::browser::export::design_csv(app);
            if let Err(e) = r {
                dispatch(app, Msg::DesignCsvFailed(e));
            }
        });
    }
    attach_table(app, el("design-table"));
    attach_front(app);
}

/// The table: a click or Enter on a head sorts, on a row selects.
fn attach_table(app: &Shared, t: Option<web_sys::EventTarget>) {
    if let Some(t) = t {
        listen(app, &t, "click", true, |app, e| match table_action(e) {
            Some(TableAction::Sort(col)) => dispatch(app, Msg::DesignSort(col)),
            Some(TableAction::Pick(k)) => pick_from_table(app, k),
            None => {}
        });
        // the keyboard: Enter or Space on a focused row selects it, on a
        // column head sorts by it
        listen(app, &t, "keydown", false, |app, e| {
            let Some(k) = e.dyn_ref::<web_sys::KeyboardEvent>() else {
                return;
            };
            if k.key() != "Enter" && k.key() != " " {
                return;
            }
            match table_action(e) {
                Some(TableAction::Sort(col)) => {
                    e.prevent_default();
                    dispatch(app, Msg::DesignSort(col));
                }
                Some(TableAction::Pick(i)) => {
                    e.prevent_default();
                    pick_from_table(app, i);
                }
                None => {}
            }
        });
    }
}

/// The front plot: hover, click, the keyboard.
fn attach_front(app: &Shared) {
    let front = app.borrow().screen.canvas(Panel::Front);
    if let Some(c) = front {
        let t: web_sys::EventTarget = c.into();
        listen(app, &t, "click", true, |app, e| {
            let Some(m) = e.dyn_ref::<web_sys::MouseEvent>() else {
                return;
            };
            if let Some(k) = front_hit(app, m.client_x() as f64, m.client_y() as f64) {
                dispatch(app, Msg::DesignPick(k));
            }
        });
        listen(app, &t, "pointermove", true, |app, e| {
            let Some(m) = e.dyn_ref::<web_sys::MouseEvent>() else {
                return;
            };
            let k = front_hit(app, m.client_x() as f64, m.client_y() as f64);
            dispatch(app, Msg::DesignHover(k));
        });
        listen(app, &t, "pointerleave", true, |app, _| {
            // a design highlighted from the keyboard stays while the plot
            // has the focus
            let focused = {
                let a = app.borrow();
                let active = a.screen.doc.active_element().map(|e| e.id());
                active.as_deref() == Some("design-front")
            };
            if !focused {
                dispatch(app, Msg::DesignHover(None))
            }
        });
        // the keyboard: arrows move between designs, Enter or Space selects
        listen(app, &t, "keydown", false, |app, e| {
            let Some(k) = e.dyn_ref::<web_sys::KeyboardEvent>() else {
                return;
            };
            let step = |vertical, forward| Msg::DesignStep { vertical, forward };
            let msg = match k.key().as_str() {
                "ArrowRight" => step(false, true),
                "ArrowLeft" => step(false, false),
                "ArrowUp" => step(true, true),
                "ArrowDown" => step(true, false),
                "Enter" | " " => {
                    let s = &app.borrow().state;
                    match s.design_hover.or(s.design_selected) {
                        Some(i) => Msg::DesignPick(i),
                        None => return,
                    }
                }
                _ => return,
            };
            e.prevent_default();
            dispatch(app, msg);
        });
    }
}

/// What a click or Enter on the design table asks for.
enum TableAction {
    /// Sort by this column (a head with `data-sort`).
    Sort(String),
    /// Select front design `k` (the row with `data-index`, or a cell of it).
    Pick(usize),
}

/// The table action of an event's target.
fn table_action(e: &web_sys::Event) -> Option<TableAction> {
    let target = e.target()?.dyn_into::<web_sys::Element>().ok()?;
    if let Some(col) = target.get_attribute("data-sort") {
        return Some(TableAction::Sort(col));
    }
    let row = target.closest("tr[data-index]").ok().flatten()?;
    row.get_attribute("data-index")?
        .parse::<usize>()
        .ok()
        .map(TableAction::Pick)
}

/// Selects front design `k` from the table, and shows the map it moved.
fn pick_from_table(app: &Shared, k: usize) {
    dispatch(app, Msg::DesignPick(k));
    let doc = app.borrow().screen.doc.clone();
    if let Some(m) = doc.get_element_by_id("param-map") {
        let opts = web_sys::ScrollIntoViewOptions::new();
        opts.set_block(web_sys::ScrollLogicalPosition::Nearest);
        opts.set_behavior(web_sys::ScrollBehavior::Smooth);
        m.scroll_into_view_with_scroll_into_view_options(&opts);
    }
}
