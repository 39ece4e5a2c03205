//! # ortho3r-web
//!
//! The browser face of ortho3r. Its logic is a pure page state
//! ([`state::PageState`], a [`state::Msg`] per event, [`state::update`]),
//! unit-tested natively; a thin DOM layer ([`dom`], wasm only) turns events
//! into messages and the update's redraws and effects into calls; every
//! panel is drawn by `ortho3r-plot` ([`panels`]).
//!
//! **Architecture invariant:** no kinematics here; numbers come from
//! `ortho3r-core`, pictures from `ortho3r-plot`. Degrees appear only in
//! labels.

pub mod design;
pub mod glossary;
pub mod hash;
pub mod overlay;
pub mod path_lab;
pub mod readouts;
pub mod selection;
pub mod state;
pub mod tour;
pub mod wire;

pub mod canvas;
mod design_dom;
pub mod dom;
mod events;
pub(crate) mod export;
pub mod panels;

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
    // in a worker or the test harness there is no page: do nothing
    let has_page = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("param-map"))
        .is_some();
    if has_page {
        dom::install().map_err(|e| JsValue::from_str(&e))?;
    }
    Ok(())
}

/// Worker entry: the answer to a job, both as their JSON wire strings
/// ([`wire::ToWorker`] in, [`wire::FromWorker`] out).
#[wasm_bindgen]
pub fn work(job: &str) -> String {
    wire::work(job)
}

/// Worker start-up, round `k` of `rounds`: one evaluation of every map
/// index at a point of the default box, so that the engine's JIT has its
/// optimised code before the first overlay (the first jobs ran 2–3×
/// slower without); the values are thrown away. worker.js runs the rounds
/// one by one between messages and stops at the first job.
#[wasm_bindgen]
pub fn warm_up(k: u32, rounds: u32) {
    let t = f64::from(k) / f64::from(rounds.max(1));
    let (d3, d4) = (0.3 + 4.4 * t, 4.7 - 4.2 * (t * 7.0).fract());
    for index in ortho3r_core::maps::MapIndex::ALL {
        let _ = index.value_from(d3, d4, 1.0, &[]);
    }
}
