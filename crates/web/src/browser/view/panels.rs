//! The panels on their canvases: the model's scenes drawn through a
//! plotters canvas backend, raster backgrounds blitted as one `ImageData`;
//! the map's topology raster cached per r2, window and size.

use crate::browser::canvas::{blit, clear};
use crate::model::panels::{draw_on, export_legend, Panel};
use crate::model::state::PageState;
use ortho3r_plot::param_map;
use ortho3r_plot::raster::{Background, Raster};
use ortho3r_plot::view::{View, Window};
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

/// The cached topology raster of the map, keyed by what it depends on.
#[derive(Debug, Clone)]
pub struct ClassCache {
    key: (u64, Window, usize, usize),
    raster: Raster,
}

/// Draws a panel on its canvas; the map's topology raster is cached.
pub fn draw_canvas(
    canvas: &HtmlCanvasElement,
    panel: Panel,
    s: &PageState,
    cache: &mut Option<ClassCache>,
) -> Result<Option<View>, String> {
    clear(canvas)?;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no canvas backend")?;
    let root = backend.into_drawing_area();
    let mut painter = |r: &Raster, at: (i32, i32)| blit(canvas, r, at);
    let cached = if panel == Panel::Map && s.overlay.is_none() {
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
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no canvas backend")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (top, bottom) = root.split_vertically(h);
    let mut painter = |r: &Raster, at: (i32, i32)| blit(canvas, r, at);
    draw_on(&top, panel, s, None, Background::Painter(&mut painter))?;
    ortho3r_plot::legend::draw_strip(&bottom, &title, &entries, font).map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}
