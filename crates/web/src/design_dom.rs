//! The design panel's DOM: the form ↔ [`QueryText`], the front table, the
//! CSV download, and its events (run, cancel, sort, pick, hover, the task
//! disc dragged on the section).

use crate::dom::{by_id, dispatch, Shared};
use crate::events::listen;
use crate::panels::Panel;
use crate::state::{Msg, PageState};
use ortho3r_core::classify::Topology;
use ortho3r_core::design::syntax::QueryText;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlInputElement, HtmlSelectElement};

/// The objective selects of the form (up to three).
const GOALS: [(&str, &str); 3] = [
    ("design-obj-1", "design-sense-1"),
    ("design-obj-2", "design-sense-2"),
    ("design-obj-3", "design-sense-3"),
];

fn select_value(doc: &Document, id: &str) -> String {
    by_id::<HtmlSelectElement>(doc, id)
        .map(|s| s.value())
        .unwrap_or_default()
}

fn input_value(doc: &Document, id: &str) -> String {
    by_id::<HtmlInputElement>(doc, id)
        .map(|i| i.value())
        .unwrap_or_default()
}

fn checked(doc: &Document, id: &str) -> bool {
    by_id::<HtmlInputElement>(doc, id)
        .map(|i| i.checked())
        .unwrap_or(false)
}

/// The form as typed.
pub fn read_form(doc: &Document) -> QueryText {
    let mut max = Vec::new();
    let mut min = Vec::new();
    for (obj, sense) in GOALS {
        let o = select_value(doc, obj);
        if o.is_empty() {
            continue;
        }
        if select_value(doc, sense) == "min" {
            min.push(o);
        } else {
            max.push(o);
        }
    }
    let wt: Vec<&str> = Topology::ALL
        .iter()
        .map(|t| t.label())
        .filter(|l| checked(doc, &format!("design-wt-{l}")))
        .collect();
    let bound_obj = select_value(doc, "design-bound-obj");
    let (lo, hi) = (
        input_value(doc, "design-bound-min"),
        input_value(doc, "design-bound-max"),
    );
    let bound = |v: &str| {
        if bound_obj.is_empty() || v.trim().is_empty() {
            vec![]
        } else {
            vec![format!("{bound_obj}={}", v.trim())]
        }
    };
    let mut task = input_value(doc, "design-task").trim().to_string();
    if !task.is_empty() && checked(doc, "design-task-four") && !task.ends_with(",four") {
        task.push_str(",four");
    }
    QueryText {
        maximize: max.join(","),
        minimize: min.join(","),
        // all nine ticked is no constraint
        wt: if wt.len() == 9 {
            String::new()
        } else {
            wt.join(",")
        },
        cuspidal: select_value(doc, "design-cuspidal"),
        no_cavity: checked(doc, "design-no-cavity"),
        no_axial_void: checked(doc, "design-no-axial-void"),
        min: bound(&lo),
        max: bound(&hi),
        task,
        d3: input_value(doc, "design-d3"),
        d4: input_value(doc, "design-d4"),
        r2: input_value(doc, "design-r2"),
        tolerance: String::new(),
    }
}

fn set_select(doc: &Document, id: &str, v: &str) {
    if let Ok(s) = by_id::<HtmlSelectElement>(doc, id) {
        s.set_value(v);
    }
}

fn set_input(doc: &Document, id: &str, v: &str) {
    if let Ok(i) = by_id::<HtmlInputElement>(doc, id) {
        if i.value() != v {
            i.set_value(v);
        }
    }
}

fn set_checked(doc: &Document, id: &str, v: bool) {
    if let Ok(i) = by_id::<HtmlInputElement>(doc, id) {
        i.set_checked(v);
    }
}

/// Shows `t` in the form (a study from the URL, the disc from a drag).
pub fn fill_form(doc: &Document, t: &QueryText) {
    let goals: Vec<(String, &str)> = t
        .maximize
        .split(',')
        .filter(|s| !s.is_empty())
        .map(|s| (s.to_string(), "max"))
        .chain(
            t.minimize
                .split(',')
                .filter(|s| !s.is_empty())
                .map(|s| (s.to_string(), "min")),
        )
        .collect();
    let defaults = [("kinv_mean", "max"), ("prop4", "max")];
    for (k, (obj, sense)) in GOALS.iter().enumerate() {
        let (o, s) = match goals.get(k) {
            Some((o, s)) => (o.as_str(), *s),
            None if goals.is_empty() && k < 2 => defaults[k],
            None => ("", "max"),
        };
        set_select(doc, obj, o);
        set_select(doc, sense, s);
    }
    let wts: Vec<&str> = t.wt.split(',').map(str::trim).collect();
    for l in Topology::ALL.map(|x| x.label()) {
        set_checked(
            doc,
            &format!("design-wt-{l}"),
            t.wt.is_empty() || wts.contains(&l),
        );
    }
    set_select(doc, "design-cuspidal", &t.cuspidal);
    set_checked(doc, "design-no-cavity", t.no_cavity);
    set_checked(doc, "design-no-axial-void", t.no_axial_void);
    let bound = t
        .min
        .first()
        .or(t.max.first())
        .and_then(|b| b.split_once('='));
    set_select(doc, "design-bound-obj", bound.map(|b| b.0).unwrap_or(""));
    let value = |list: &Vec<String>| {
        list.first()
            .and_then(|b| b.split_once('='))
            .map(|b| b.1.to_string())
            .unwrap_or_default()
    };
    set_input(doc, "design-bound-min", &value(&t.min));
    set_input(doc, "design-bound-max", &value(&t.max));
    let four = t.task.ends_with(",four");
    set_input(doc, "design-task", t.task.trim_end_matches(",four"));
    set_checked(doc, "design-task-four", four);
    set_input(doc, "design-d3", &t.d3);
    set_input(doc, "design-d4", &t.d4);
    set_input(doc, "design-r2", &t.r2);
}

/// Redraws the table of the front (sorted) and the status attributes.
pub fn render(doc: &Document, s: &PageState) {
    if let Some(el) = doc.get_element_by_id("design-status") {
        let d = s.design.as_ref();
        for (k, v) in [
            ("data-first-ms", d.and_then(|d| d.first_ms)),
            ("data-full-ms", d.and_then(|d| d.full_ms)),
        ] {
            match v {
                Some(v) => {
                    let _ = el.set_attribute(k, &format!("{v:.0}"));
                }
                None => {
                    let _ = el.remove_attribute(k);
                }
            }
        }
        let n = d.map(|d| d.front.len()).unwrap_or(0);
        let _ = el.set_attribute("data-front", &n.to_string());
    }
    let Some(body) = doc.get_element_by_id("design-rows") else {
        return;
    };
    let Some(d) = &s.design else {
        body.set_inner_html("");
        return;
    };
    let col = if s.design_sort.0.is_empty() {
        d.search.query.goals[0].objective.name().to_string()
    } else {
        s.design_sort.0.clone()
    };
    let order = crate::design::order(&d.front, &d.search.query, &col, s.design_sort.1);
    let mut html = String::new();
    for (k, cells) in crate::design::rows(&d.front, &order) {
        let class = if Some(k) == s.design_selected {
            " class=\"selected\""
        } else {
            ""
        };
        html += &format!("<tr data-index=\"{k}\" tabindex=\"0\"{class}>");
        for c in cells {
            html += &format!("<td>{c}</td>");
        }
        html += "</tr>";
    }
    body.set_inner_html(&html);
}

/// Downloads the front as `ortho3r-design-front-d3_…-d4_…-r2_….csv`.
fn download_csv(app: &Shared) -> Result<(), String> {
    let a = app.borrow();
    let Some(d) = &a.state.design else {
        return Err("no design front to export yet: run a search".into());
    };
    let text = crate::design::csv(&d.front);
    crate::export::blob_download(
        &a.doc,
        &text,
        "text/csv",
        &crate::export::file_name("design-front", &a.state, "csv"),
    )
}

/// The front design under a pointer at client `(x, y)`.
fn front_hit(app: &Shared, x: f64, y: f64) -> Option<usize> {
    let a = app.borrow();
    let c = a.canvas(Panel::Front)?;
    let r = c.get_bounding_client_rect();
    let sx = c.width() as f64 / r.width().max(1.0);
    let sy = c.height() as f64 / r.height().max(1.0);
    let v = a.view(Panel::Front)?;
    let pts = crate::panels::front_points(&a.state);
    ortho3r_plot::front::hit(&v, &pts, (x - r.left()) * sx, (y - r.top()) * sy, 10.0)
}

/// The events of the design panel.
pub(crate) fn wire(app: &Shared) -> Result<(), String> {
    let doc = app.borrow().doc.clone();
    let el =
        |id: &str| -> Option<web_sys::EventTarget> { doc.get_element_by_id(id).map(Into::into) };
    if let Some(t) = el("design-form") {
        // Run (a submit button) and Enter in any field run the search; the
        // form itself never submits
        listen(app, &t, "submit", false, |app, e| {
            e.prevent_default();
            let text = read_form(&app.borrow().doc);
            dispatch(app, Msg::DesignRun(text));
        });
    }
    if let Some(t) = el("design-cancel") {
        listen(app, &t, "click", true, |app, _| {
            dispatch(app, Msg::DesignCancel)
        });
    }
    if let Some(t) = el("design-csv") {
        listen(app, &t, "click", true, |app, _| {
            if let Err(e) = download_csv(app) {
                app.borrow_mut().state.design_error = e;
                crate::dom::render(app, crate::state::Redraw::TEXTS, 0.0, 0.0);
            }
        });
    }
    if let Some(t) = el("design-table") {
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
    let front = app.borrow().canvas(Panel::Front);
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
                let active = a.doc.active_element().map(|e| e.id());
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
    Ok(())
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
    let doc = app.borrow().doc.clone();
    if let Some(m) = doc.get_element_by_id("param-map") {
        let opts = web_sys::ScrollIntoViewOptions::new();
        opts.set_block(web_sys::ScrollLogicalPosition::Nearest);
        opts.set_behavior(web_sys::ScrollBehavior::Smooth);
        m.scroll_into_view_with_scroll_into_view_options(&opts);
    }
}

/// Placing the task disc on the section is on (the checkbox).
pub(crate) fn placing(doc: &Document) -> bool {
    checked(doc, "design-place-task")
}
