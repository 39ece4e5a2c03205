//! Small DOM helpers, written once: elements by id, field values, check
//! boxes, selects, the clock, JS errors as text.

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Document, Element, HtmlInputElement, HtmlSelectElement};

/// The element `#id` as a `T`.
pub fn by_id<T: JsCast>(doc: &Document, id: &str) -> Result<T, String> {
    doc.get_element_by_id(id)
        .ok_or(format!("#{id} missing"))?
        .dyn_into::<T>()
        .map_err(|_| format!("#{id} has the wrong type"))
}

/// The value of the input `#id` as typed ("" when missing).
pub fn field(doc: &Document, id: &str) -> String {
    by_id::<HtmlInputElement>(doc, id)
        .map(|i| i.value())
        .unwrap_or_default()
}

/// Whether the check box `#id` is ticked.
pub fn checked(doc: &Document, id: &str) -> bool {
    by_id::<HtmlInputElement>(doc, id)
        .map(|i| i.checked())
        .unwrap_or(false)
}

/// The value of the select `#id` ("" when missing).
pub fn select_value(doc: &Document, id: &str) -> String {
    by_id::<HtmlSelectElement>(doc, id)
        .map(|s| s.value())
        .unwrap_or_default()
}

/// Sets the input `#id` to `v` (left alone when it already shows it: the
/// caret stays where it is).
pub fn set_field(doc: &Document, id: &str, v: &str) {
    if let Ok(i) = by_id::<HtmlInputElement>(doc, id) {
        if i.value() != v {
            i.set_value(v);
        }
    }
}

/// Ticks or unticks the check box `#id`.
pub fn set_checked(doc: &Document, id: &str, v: bool) {
    if let Ok(i) = by_id::<HtmlInputElement>(doc, id) {
        i.set_checked(v);
    }
}

/// Sets the select `#id` to `v`.
pub fn set_select(doc: &Document, id: &str, v: &str) {
    if let Ok(s) = by_id::<HtmlSelectElement>(doc, id) {
        if s.value() != v {
            s.set_value(v);
        }
    }
}

/// Shows or hides `#id` (the `hidden` attribute).
pub fn set_hidden(doc: &Document, id: &str, hidden: bool) {
    if let Some(el) = doc.get_element_by_id(id) {
        if hidden {
            let _ = el.set_attribute("hidden", "");
        } else {
            let _ = el.remove_attribute("hidden");
        }
    }
}

/// Sets the text of `#id` when it differs (no needless layout).
pub fn set_text(doc: &Document, id: &str, text: &str) {
    if let Some(el) = doc.get_element_by_id(id) {
        if el.text_content().as_deref() != Some(text) {
            el.set_text_content(Some(text));
        }
    }
}

/// Every element matching a CSS selector.
pub fn elements(doc: &Document, selector: &str) -> Vec<Element> {
    let Ok(list) = doc.query_selector_all(selector) else {
        return Vec::new();
    };
    (0..list.length())
        .filter_map(|k| list.item(k))
        .filter_map(|n| n.dyn_into::<Element>().ok())
        .collect()
}

/// The page's clock, ms.
pub fn now() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// The window's inner size, CSS px (`fallback` when unknown).
pub fn inner_size(win: &web_sys::Window, fallback: (f64, f64)) -> (f64, f64) {
    let get = |v: Result<JsValue, JsValue>, d: f64| v.ok().and_then(|v| v.as_f64()).unwrap_or(d);
    (
        get(win.inner_width(), fallback.0),
        get(win.inner_height(), fallback.1),
    )
}

/// Text of a JS error.
pub fn js_err(e: JsValue) -> String {
    e.as_string().unwrap_or_else(|| format!("{e:?}"))
}
