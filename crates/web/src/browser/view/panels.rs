//! The panels on their canvases: the model's scenes drawn through a
//! plotters canvas backend, raster backgrounds blitted as one `ImageData`;
//! the map's topology raster cached per r2, window and size, and its whole
//! picture without the selection ring kept while nothing under the ring
//! changes (a new selection is a copy of it plus the ring).

use crate::browser::canvas::{blit, clear, context};
use crate::browser::dom::js_err;
use crate::browser::text_canvas::PageCanvas;
use crate::model::class_panel;
use crate::model::map_base::map_base_key;
use crate::model::panels::{draw_map_base, draw_on, export_legend, Panel};
use crate::model::state::PageState;
use ortho3r_plot::param_map;
use ortho3r_plot::raster::{Background, Raster};
use ortho3r_plot::view::{View, Window};
use plotters::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

/// The cached topology raster of the map, keyed by what it depends on.
#[derive(Debug, Clone)]
pub struct ClassCache {
    key: (u64, Window, usize, usize),
    raster: Raster,
}

/// The map's picture without the ring, on a canvas of its own, with the
/// key it was drawn for ([`map_base_key`], the canvas size) and its view.
pub struct MapBase {
    key: (u64, u32, u32),
    image: HtmlCanvasElement,
    view: View,
}

/// Draws the map on its canvas: the kept picture plus the ring when its
/// key is unchanged, else the whole picture (kept, then the ring).
pub fn draw_map(
    canvas: &HtmlCanvasElement,
    s: &PageState,
    cache: &mut Option<ClassCache>,
    base: &mut Option<MapBase>,
) -> Result<Option<View>, String> {
    // a class map's picture changes as it refines: its key says which
    let key = if s.shows_classes() {
        (class_panel::base_key(s), canvas.width(), canvas.height())
    } else {
        (map_base_key(s), canvas.width(), canvas.height())
    };
    if base.as_ref().map(|b| b.key) != Some(key) {
        *base = None;
        let Some(view) = draw_canvas(canvas, Panel::Map, s, cache)? else {
            return Ok(None);
        };
        let doc = web_sys::window()
            .and_then(|w| w.document())
            .ok_or("no document")?;
        let image: HtmlCanvasElement = doc
            .create_element("canvas")
            .map_err(js_err)?
            .dyn_into()
            .map_err(|_| "not a canvas".to_string())?;
        image.set_width(key.1);
        image.set_height(key.2);
        context(&image)?
            .draw_image_with_html_canvas_element(canvas, 0.0, 0.0)
            .map_err(js_err)?;
        *base = Some(MapBase { key, image, view });
    } else if let Some(b) = base.as_ref() {
        context(canvas)?
            .draw_image_with_html_canvas_element(&b.image, 0.0, 0.0)
            .map_err(js_err)?;
    }
    let Some(b) = base.as_ref() else {
        return Ok(None);
    };
    let m = s.man();
    let backend = PageCanvas::new(canvas).ok_or("no canvas backend")?;
    if s.shows_classes() {
        class_panel::draw_ring(&backend.into_drawing_area(), s, &b.view)?;
        return Ok(Some(b.view));
    }
    param_map::draw_selection(
        &backend.into_drawing_area(),
        &b.view,
        s.window,
        (m.d3(), m.d4()),
    )
    .map_err(|e| e.to_string())?;
    Ok(Some(b.view))
}

/// Draws a panel on its canvas (the map without its ring); the map's
/// topology raster is cached.
pub fn draw_canvas(
    canvas: &HtmlCanvasElement,
    panel: Panel,
    s: &PageState,
    cache: &mut Option<ClassCache>,
) -> Result<Option<View>, String> {
    clear(canvas)?;
    let backend = PageCanvas::new(canvas).ok_or("no canvas backend")?;
    let root = backend.into_drawing_area();
    let mut painter = |r: &Raster, at: (i32, i32)| blit(canvas, r, at);
    let cached = if panel == Panel::Map && s.overlay.is_none() && !s.shows_classes() {
        let (w, h) = param_map::plot_size(canvas.width(), canvas.height(), s.style());
        let key = (s.man().r2().to_bits(), s.window, w, h);
        if cache.as_ref().map(|c| c.key) != Some(key) {
            *cache = Some(ClassCache {
                key,
                // classified at CSS pixels, enlarged to the device pixels
                raster: if s.dpr > 1.0 {
                    let css = |v: usize| ((v as f64 / s.dpr).ceil() as usize).max(1);
                    param_map::class_raster(s.window, s.man().r2(), css(w), css(h)).resized(w, h)
                } else {
                    param_map::class_raster(s.window, s.man().r2(), w, h)
                },
            });
        }
        cache.as_ref().map(|c| &c.raster)
    } else {
        None
    };
    if panel == Panel::Map && s.shows_classes() {
        return class_panel::draw_base(&root, s, Background::Painter(&mut painter));
    }
    if panel == Panel::Map {
        return draw_map_base(&root, s, cached, Background::Painter(&mut painter)).map(Some);
    }
    draw_on(&root, panel, s, cached, Background::Painter(&mut painter))
}

/// Draws a panel with its legend strip on `canvas` (sized here to the
/// panel's `w × h` plus the strip): the PNG export.
pub fn draw_with_legend(
    canvas: &HtmlCanvasElement,
    panel: Panel,
    s: &PageState,
    w: u32,
    h: u32,
) -> Result<(), String> {
    let (title, entries) = export_legend(panel, s);
    let font = s.style().font;
    let strip = ortho3r_plot::legend::strip_height(&title, &entries, w, font);
    canvas.set_width(w);
    canvas.set_height(h + strip);
    let backend = PageCanvas::new(canvas).ok_or("no canvas backend")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (top, bottom) = root.split_vertically(h);
    let mut painter = |r: &Raster, at: (i32, i32)| blit(canvas, r, at);
    draw_on(&top, panel, s, None, Background::Painter(&mut painter))?;
    ortho3r_plot::legend::draw_strip(&bottom, &title, &entries, font).map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}
