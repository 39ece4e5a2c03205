//! The design panel on screen: the front's table (sorted, the selected
//! row marked), the study's status attributes, the form filled from a study.

use crate::browser::dom::{elements, set_checked, set_field, set_select};
use crate::model::state::PageState;
use ortho3r_core::classify::Topology;
use ortho3r_core::design::syntax::QueryText;
use web_sys::Document;

/// The objective selects of the form (up to three), with their senses.
pub const GOALS: [(&str, &str); 3] = [
    ("design-obj-1", "design-sense-1"),
    ("design-obj-2", "design-sense-2"),
    ("design-obj-3", "design-sense-3"),
];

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
    set_field(doc, "design-bound-min", &value(&t.min));
    set_field(doc, "design-bound-max", &value(&t.max));
    let four = t.task.ends_with(",four");
    set_field(doc, "design-task", t.task.trim_end_matches(",four"));
    set_checked(doc, "design-task-four", four);
    set_field(doc, "design-d3", &t.d3);
    set_field(doc, "design-d4", &t.d4);
    set_field(doc, "design-r2", &t.r2);
}

/// Which robots the studio designs, and the margin (the family's surfaces)
/// greyed out in the objective lists for another robot. The topology boxes
/// stay as they are (a study refuses fewer than all nine ticked, saying
/// why; disabled, unticked ones could not be ticked again).
pub fn robots(doc: &Document, s: &PageState) {
    crate::browser::dom::set_text(
        doc,
        "design-robots",
        &crate::model::design_form::studied_robots(&s.twist),
    );
    let general = !s.twist.is_family();
    let selector = "#design-form option[value=margin]";
    for el in elements(doc, selector) {
        if general {
            let _ = el.set_attribute("disabled", "");
        } else {
            let _ = el.remove_attribute("disabled");
        }
    }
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
        let _ = el.set_attribute("data-stale", if s.design_stale { "1" } else { "0" });
    }
    if let Some(c) = doc.get_element_by_id("design-front") {
        let _ = c.class_list().toggle_with_force("stale", s.design_stale);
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
    let order = crate::model::design::order(&d.front, &d.search.query, &col, s.design_sort.1);
    let desc = crate::model::design::descending(&d.search.query, &col, s.design_sort.1);
    for th in elements(doc, "#design-table th[data-sort]") {
        if th.get_attribute("data-sort").as_deref() == Some(col.as_str()) {
            let _ = th.set_attribute("aria-sort", if desc { "descending" } else { "ascending" });
        } else {
            let _ = th.remove_attribute("aria-sort");
        }
    }
    let mut html = String::new();
    for (k, cells) in crate::model::design::rows(&d.front, &order) {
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
