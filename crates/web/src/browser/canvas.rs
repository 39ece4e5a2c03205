//! Small helpers around a `<canvas>`: the 2-D context and raster blits.

use super::dom::js_err;
use ortho3r_plot::raster::Raster;
use wasm_bindgen::JsCast;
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

/// A raster as `ImageData`.
///
/// The bytes are copied into a JS-owned array: an `ImageData` viewing wasm
/// memory directly is detached as soon as that memory grows, which breaks a
/// cached image later ("the source data has been detached").
pub fn image_data(r: &Raster) -> Result<ImageData, String> {
    let rgba = r.rgba();
    let arr = js_sys::Uint8ClampedArray::new_with_length(rgba.len() as u32);
    arr.copy_from(&rgba);
    ImageData::new_with_js_u8_clamped_array_and_sh(&arr, r.w as u32, r.h as u32).map_err(js_err)
}

/// Blits a raster at `(x, y)` in one `putImageData`.
pub fn blit(canvas: &HtmlCanvasElement, r: &Raster, at: (i32, i32)) -> Result<(), String> {
    context(canvas)?
        .put_image_data(&image_data(r)?, at.0 as f64, at.1 as f64)
        .map_err(js_err)
}
