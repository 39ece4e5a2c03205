//! # ortho3r-web
//!
//! The browser face of ortho3r: a thin wasm-bindgen adapter. It reads the
//! URL hash and the controls, asks `ortho3r-core` for every number, and
//! draws the three panels with plotters on `<canvas>` elements.
//!
//! **Architecture invariant:** no kinematics here; only translation between
//! DOM events, core calls and pixels. Degrees appear only in labels.

pub mod arm;
pub mod canvas;
pub mod hash;
pub mod joint_space;
pub mod overlay;
pub mod palette;
pub mod param_map;
pub mod plot;
pub mod section;
pub mod view;

mod app;

use wasm_bindgen::prelude::*;

/// Entry point, run by the generated JS glue when the module loads.
#[wasm_bindgen(start)]
pub fn start() -> Result<(), JsValue> {
    std::panic::set_hook(Box::new(|info| {
        let msg = format!("internal error: {info}");
        web_sys::console::error_1(&msg.clone().into());
        if let Some(el) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("error"))
        {
            el.set_text_content(Some(&msg));
        }
    }));
    // In the test harness there is no page: do nothing.
    let has_page = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("param-map"))
        .is_some();
    if has_page {
        app::App::install().map_err(|e| JsValue::from_str(&e))?;
    }
    Ok(())
}

/// Worker entry: the values of one chunk of an iso-value map. `job` is an
/// [`overlay::Job`]; returns a `Float64Array` in the map's progressive order.
#[wasm_bindgen]
pub fn map_chunk(job: JsValue) -> Result<Vec<f64>, JsValue> {
    let job: overlay::Job = serde_wasm_bindgen::from_value(job)?;
    overlay::chunk_values(&job).map_err(|e| JsValue::from_str(&e))
}
