//! Small helpers around a `<canvas>`: the 2-D context and raster blits.

use super::dom::js_err;
use ortho3r_plot::raster::Raster;
use wasm_bindgen::{Clamped, JsCast};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, ImageData};

/// The 2-D context of a canvas.
pub fn context(canvas: &HtmlCanvasElement) -> Result<CanvasRenderingContext2d, String> {
    canvas
        .get_context("2d")
        .map_err(js_err)?
        .ok_or("no 2d context")?
        .dyn_into::<CanvasRenderingContext2d>()
        .map_err(|_| "not a 2d context".to_string())
}

/// Clears the canvas to white.
pub fn clear(canvas: &HtmlCanvasElement) -> Result<(), String> {
    let ctx = context(canvas)?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, canvas.width() as f64, canvas.height() as f64);
    Ok(())
}

/// Blits a raster at `(x, y)` in one `putImageData`.
///
/// The `ImageData` views the raster's bytes in wasm memory (no copy into a
/// JS array: that copy cost as much as the put). It is used at once and
/// dropped: a view is detached as soon as the memory grows, so it must
/// never be kept.
pub fn blit(canvas: &HtmlCanvasElement, r: &Raster, at: (i32, i32)) -> Result<(), String> {
    let rgba = r.rgba();
    let image = ImageData::new_with_u8_clamped_array_and_sh(Clamped(&rgba), r.w as u32, r.h as u32)
        .map_err(js_err)?;
    context(canvas)?
        .put_image_data(&image, at.0 as f64, at.1 as f64)
        .map_err(js_err)
}
