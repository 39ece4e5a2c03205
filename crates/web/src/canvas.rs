//! Small helpers around a `<canvas>`: the 2-D context and raster blits.

use wasm_bindgen::{JsCast, JsValue};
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

/// An RGBA buffer of `w × h` pixels as `ImageData`.
///
/// The bytes are copied into a JS-owned array: an `ImageData` viewing wasm
/// memory directly is detached as soon as that memory grows, which breaks a
/// cached image later ("the source data has been detached").
pub fn image_data(rgba: &[u8], w: usize, h: usize) -> Result<ImageData, String> {
    let arr = js_sys::Uint8ClampedArray::new_with_length(rgba.len() as u32);
    arr.copy_from(rgba);
    ImageData::new_with_js_u8_clamped_array_and_sh(&arr, w as u32, h as u32).map_err(js_err)
}

/// Blits an `ImageData` at `(x, y)`.
pub fn blit(canvas: &HtmlCanvasElement, img: &ImageData, x: i32, y: i32) -> Result<(), String> {
    context(canvas)?
        .put_image_data(img, x as f64, y as f64)
        .map_err(js_err)
}

/// Text of a JS error.
pub fn js_err(e: JsValue) -> String {
    e.as_string().unwrap_or_else(|| format!("{e:?}"))
}

/// Fills the RGBA buffer from a per-pixel colour function.
pub fn raster(w: usize, h: usize, mut f: impl FnMut(usize, usize) -> (u8, u8, u8)) -> Vec<u8> {
    let mut buf = vec![0u8; w * h * 4];
    for j in 0..h {
        for i in 0..w {
            let (r, g, b) = f(i, j);
            let k = 4 * (j * w + i);
            buf[k] = r;
            buf[k + 1] = g;
            buf[k + 2] = b;
            buf[k + 3] = 255;
        }
    }
    buf
}
