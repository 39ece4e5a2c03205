//! PNG and SVG downloads of the panels.

use crate::canvas::js_err;
use crate::dom::Shared;
use crate::panels::{self, Panel};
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

pub(crate) fn export_svg(app: &Shared, id: &str) -> Result<(), String> {
    let a = app.borrow();
    let p = Panel::from_id(id).ok_or(format!("no panel {id}"))?;
    let c = a.canvas(p).ok_or(format!("#{id} missing"))?;
    let svg = panels::svg(p, &a.state, c.width(), c.height())?;
    if let Some(el) = a.doc.get_element_by_id("last-svg") {
        let _ = el.set_attribute("data-bytes", &svg.len().to_string());
        let _ = el.set_attribute("data-panel", id);
    }
    let parts = js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(&svg));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type("image/svg+xml");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts).map_err(js_err)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js_err)?;
    download(&a.doc, &url, &format!("{id}.svg"))?;
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

pub(crate) fn export_png(app: &Shared, id: &str) -> Result<(), String> {
    let a = app.borrow();
    let p = Panel::from_id(id).ok_or(format!("no panel {id}"))?;
    let c = a.canvas(p).ok_or(format!("#{id} missing"))?;
    let url = c.to_data_url_with_type("image/png").map_err(js_err)?;
    download(&a.doc, &url, &format!("{id}.png"))
}
