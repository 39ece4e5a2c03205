//! The page's set-up, once at start: the legends and the glossary from
//! their one source, the embed mode, the compact projector layout, canvases
//! at the device pixel ratio.

use crate::browser::dom::{elements, inner_size, js_err};
use crate::model::panels::Panel;
use ortho3r_plot::palette;
use web_sys::{Document, HtmlCanvasElement};

/// Canvas pixels per CSS pixel: the device pixel ratio, 1 to 2; the
/// canvases are sized to it (crisp on HiDPI screens and projectors).
pub fn device_pixels(win: &web_sys::Window, canvases: &[(Panel, HtmlCanvasElement)]) -> f64 {
    let dpr = win.device_pixel_ratio().clamp(1.0, 2.0);
    if dpr > 1.0 {
        for (_, c) in canvases {
            let (w, h) = (c.width(), c.height());
            let _ = c.set_attribute("style", &format!("width:{w}px;height:{h}px"));
            c.set_width((w as f64 * dpr).round() as u32);
            c.set_height((h as f64 * dpr).round() as u32);
        }
    }
    dpr
}

/// A projector-sized window (at most 1400 × 820 CSS px, e.g. 1280 × 720):
/// the map, the section and joint space at 70 % so that the map, the
/// section and the read-outs share the first screen (the canvases' text
/// keeps its pixel size); `body.compact` narrows the read-outs.
pub fn compact(win: &web_sys::Window, doc: &Document, canvases: &[(Panel, HtmlCanvasElement)]) {
    let (w, h) = inner_size(win, (1920.0, 1080.0));
    let embedded = doc.body().is_some_and(|b| b.class_list().contains("embed"));
    if embedded || w > 1400.0 || h > 820.0 || w < 700.0 {
        return;
    }
    for (p, c) in canvases {
        if matches!(p, Panel::Map | Panel::Section | Panel::Joint) {
            c.set_width((c.width() as f64 * 0.7).round() as u32);
            c.set_height((c.height() as f64 * 0.7).round() as u32);
        }
    }
    if let Some(b) = doc.body() {
        let _ = b.class_list().add_1("compact");
    }
}

/// `?embed=map|section|joint|arm`: that panel alone, its canvas at the
/// frame's size, with a link to the full app. The section keeps its
/// workspace's shape (a half-disc: about 3 tall for 2 wide) and leaves the
/// rest of the frame to its legend and the clicked point's solutions.
/// An unknown name is an error to show (the whole page loads).
pub fn embed(
    win: &web_sys::Window,
    doc: &Document,
    canvases: &[(Panel, HtmlCanvasElement)],
) -> Result<(), String> {
    let search = win.location().search().unwrap_or_default();
    let Some(name) = search
        .trim_start_matches('?')
        .split('&')
        .find_map(|p| p.strip_prefix("embed="))
    else {
        return Ok(());
    };
    let panel = Panel::embedded(name)?;
    let Some((_, c)) = canvases.iter().find(|(p, _)| *p == panel) else {
        return Ok(());
    };
    let (w, h) = inner_size(win, (600.0, 400.0));
    let w = if panel == Panel::Section {
        w.min(h * 0.62).max(200.0)
    } else {
        w
    };
    c.set_width(w.max(200.0) as u32);
    c.set_height(h.max(150.0) as u32);
    if let Some(b) = doc.body() {
        let _ = b.class_list().add_1("embed");
        let _ = b.set_attribute("data-embed", panel.id());
    }
    if let Some(p) = c.parent_element() {
        let _ = p.class_list().add_1("embed-panel");
    }
    if let Some(a) = doc.get_element_by_id("embed-link") {
        let _ = a.remove_attribute("hidden");
    }
    Ok(())
}

/// Fills the glossary and gives every `data-term` element its sentence as
/// a tooltip.
pub fn glossary(doc: &Document) -> Result<(), String> {
    if let Some(dl) = doc.get_element_by_id("glossary-list") {
        dl.set_inner_html("");
        for (key, term, def) in crate::model::glossary::TERMS {
            let dt = doc.create_element("dt").map_err(js_err)?;
            dt.set_id(&format!("term-{key}"));
            dt.set_text_content(Some(term));
            let dd = doc.create_element("dd").map_err(js_err)?;
            dd.set_text_content(Some(def));
            dl.append_child(&dt).map_err(js_err)?;
            dl.append_child(&dd).map_err(js_err)?;
        }
    }
    for e in elements(doc, "[data-term]") {
        if let Some(d) = e
            .get_attribute("data-term")
            .and_then(|t| crate::model::glossary::definition(&t))
        {
            let _ = e.set_attribute("title", d);
        }
    }
    Ok(())
}

/// The legends, built from the palette (one source of the colours).
pub fn legends(doc: &Document) -> Result<(), String> {
    for (id, entries) in palette::legend() {
        if let Some(ul) = doc.get_element_by_id(id) {
            fill_legend(doc, &ul, &entries)?;
        }
    }
    Ok(())
}

/// Writes a legend's swatches into its list.
pub fn fill_legend(
    doc: &Document,
    ul: &web_sys::Element,
    entries: &[(String, palette::Rgb)],
) -> Result<(), String> {
    ul.set_inner_html("");
    for (label, c) in entries {
        let li = doc.create_element("li").map_err(js_err)?;
        let i = doc.create_element("i").map_err(js_err)?;
        let _ = i.set_attribute("style", &format!("background:{}", palette::hex(*c)));
        let _ = i.set_attribute("data-color", &palette::hex(*c));
        li.append_child(&i).map_err(js_err)?;
        let span = doc.create_element("span").map_err(js_err)?;
        span.set_text_content(Some(label));
        li.append_child(&span).map_err(js_err)?;
        ul.append_child(&li).map_err(js_err)?;
    }
    Ok(())
}
