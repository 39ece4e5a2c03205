//! Downloads: the panels as PNG and SVG (with their legend strip), the
//! report, the read-outs and the design front as CSV.

use crate::browser::app::{App, Shared};
use crate::browser::dom::js_err;
use crate::browser::view::panels::draw_with_legend;
use crate::model::panels::{self, Panel};
use wasm_bindgen::JsCast;
use web_sys::Document;

/// Downloads `url` as `name`.
fn download(doc: &Document, url: &str, name: &str) -> Result<(), String> {
    let a: web_sys::HtmlAnchorElement = doc
        .create_element("a")
        .map_err(js_err)?
        .dyn_into()
        .map_err(|_| "not an anchor".to_string())?;
    a.set_href(url);
    a.set_download(name);
    a.click();
    Ok(())
}

/// The file name of an export: what it shows and the manipulator,
/// `ortho3r-section-d3_2-d4_1.5-r2_1.svg`.
pub fn file_name(what: &str, s: &crate::model::state::PageState, ext: &str) -> String {
    let m = s.man();
    let n = |v: f64| {
        let t = format!("{v:.4}");
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    let t = s.twist;
    let twist = if t.is_family() {
        String::new()
    } else {
        format!("-a2_{}-a3_{}-r3_{}", n(t.alpha2), n(t.alpha3), n(t.r3))
    };
    format!(
        "ortho3r-{what}-d3_{}-d4_{}-r2_{}{twist}.{ext}",
        n(m.d3()),
        n(m.d4()),
        n(m.r2())
    )
}

pub(crate) fn blob_download(
    doc: &Document,
    text: &str,
    mime: &str,
    name: &str,
) -> Result<(), String> {
    let parts = js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(text));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts).map_err(js_err)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js_err)?;
    download(doc, &url, name)?;
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

/// Downloads the report of the current state: one self-contained HTML
/// file (panels as SVG, the arm as PNG, every read-out, the URL, the date).
pub(crate) fn export_report(app: &Shared) -> Result<(), String> {
    let a = app.borrow();
    let s = &a.state;
    let mut panels_svg = Vec::new();
    for p in [Panel::Map, Panel::Section, Panel::Joint] {
        let c = a.screen.canvas(p).ok_or(format!("#{} missing", p.id()))?;
        panels_svg.push((p, panels::svg_with_legend(p, s, c.width(), c.height())?));
    }
    let arm = match a.screen.canvas(Panel::Arm) {
        Some(c) => legend_png(&a, Panel::Arm, c.width(), c.height())?,
        None => String::new(),
    };
    let url = web_sys::window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default();
    let date = String::from(js_sys::Date::new_0().to_iso_string());
    let html = crate::model::readouts::report_html(s, &panels_svg, &arm, &url, &date);
    if let Some(el) = a.screen.doc.get_element_by_id("report") {
        let _ = el.set_attribute("data-bytes", &html.len().to_string());
    }
    blob_download(
        &a.screen.doc,
        &html,
        "text/html",
        &file_name("report", s, "html"),
    )
}

/// Downloads the read-outs as CSV.
pub(crate) fn export_readouts(app: &Shared) -> Result<(), String> {
    let a = app.borrow();
    let csv = crate::model::readouts::readouts_csv(&a.state);
    blob_download(
        &a.screen.doc,
        &csv,
        "text/csv",
        &file_name("readouts", &a.state, "csv"),
    )
}

pub(crate) fn export_svg(app: &Shared, id: &str) -> Result<(), String> {
    let a = app.borrow();
    let p = Panel::from_id(id).ok_or(format!("no panel {id}"))?;
    let c = a.screen.canvas(p).ok_or(format!("#{id} missing"))?;
    let svg = panels::svg_with_legend(p, &a.state, c.width(), c.height())?;
    if let Some(el) = a.screen.doc.get_element_by_id("last-svg") {
        let _ = el.set_attribute("data-bytes", &svg.len().to_string());
        let _ = el.set_attribute("data-panel", id);
    }
    blob_download(
        &a.screen.doc,
        &svg,
        "image/svg+xml",
        &file_name(id, &a.state, "svg"),
    )
}

pub(crate) fn export_png(app: &Shared, id: &str) -> Result<(), String> {
    let a = app.borrow();
    let p = Panel::from_id(id).ok_or(format!("no panel {id}"))?;
    let c = a.screen.canvas(p).ok_or(format!("#{id} missing"))?;
    let k = a.state.png_scale.clamp(1, 3);
    let url = if k == 1 {
        legend_png(&a, p, c.width(), c.height())?
    } else {
        // the panel redrawn at k times its pixels: frames and fonts scaled
        // with it (not an enlarged bitmap)
        let mut big = a.state.clone();
        big.dpr *= f64::from(k);
        scaled_png(&a, &big, p, c.width() * k, c.height() * k)?
    };
    download(&a.screen.doc, &url, &file_name(id, &a.state, "png"))
}

/// A panel drawn on an offscreen canvas of `w × h` with its legend strip
/// below, as a PNG data URL (the PNG export and the report's arm).
fn legend_png(a: &App, p: Panel, w: u32, h: u32) -> Result<String, String> {
    scaled_png(a, &a.state, p, w, h)
}

/// [`legend_png`] of the state `s` (the page's, or a copy at a larger
/// pixel ratio).
fn scaled_png(
    a: &App,
    s: &crate::model::state::PageState,
    p: Panel,
    w: u32,
    h: u32,
) -> Result<String, String> {
    let tmp: web_sys::HtmlCanvasElement = a
        .screen
        .doc
        .create_element("canvas")
        .map_err(js_err)?
        .dyn_into()
        .map_err(|_| "not a canvas".to_string())?;
    draw_with_legend(&tmp, p, s, w, h)?;
    if let Some(el) = a.screen.doc.get_element_by_id("last-svg") {
        let _ = el.set_attribute("data-png-width", &tmp.width().to_string());
        let _ = el.set_attribute("data-png-height", &tmp.height().to_string());
    }
    tmp.to_data_url_with_type("image/png").map_err(js_err)
}

/// Downloads the front as `ortho3r-design-front-d3_…-d4_…-r2_….csv`.
pub(crate) fn design_csv(app: &Shared) -> Result<(), String> {
    let a = app.borrow();
    let Some(d) = &a.state.design else {
        return Err("no design front to export yet: run a search".into());
    };
    let text = crate::model::design::csv(&d.front);
    blob_download(
        &a.screen.doc,
        &text,
        "text/csv",
        &file_name("design-front", &a.state, "csv"),
    )
}
