//! # ortho3r-web
//!
//! The browser face of ortho3r, in two rooms:
//!
//! * [`model`]: the page as plain data — [`model::state::PageState`], a
//!   [`model::state::Msg`] per event, [`model::state::update`] (the only
//!   place the state changes), the worker wire, the tour, the texts, the
//!   panels' scenes. It never touches the DOM and is unit-tested natively.
//! * [`browser`]: the glue — it installs the page, turns DOM events into
//!   messages ([`browser::events`]), runs them through `update`
//!   ([`browser::app`]), and turns the result into DOM writes and canvas
//!   drawings ([`browser::view`]) and effects (the URL hash, worker jobs,
//!   the animation timer).
//!
//! Dependencies point one way: events → app → view → model.
//!
//! **Architecture invariant:** no kinematics here; numbers come from
//! `ortho3r-core`, pictures from `ortho3r-plot`. Degrees appear only in
//! labels.

pub mod browser;
pub mod model;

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
        browser::install::install().map_err(|e| JsValue::from_str(&e))?;
    }
    Ok(())
}

/// Worker entry: the answer to a job, both as their JSON wire strings
/// ([`model::wire::ToWorker`] in, [`model::wire::FromWorker`] out).
#[wasm_bindgen]
pub fn work(job: &str) -> String {
    model::wire::work(job)
}

/// Worker start-up, round `k` of `rounds`: one evaluation of every map
/// index at a point of the default box (and, in the first six rounds, the
/// class of a robot outside the family), so that the engine's JIT has its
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
    // the class map's cells (the general analysis), a few rounds only
    if k < 6 {
        if let Ok(r) = ortho3r_core::Robot::from_degrees(-90.0, 80.0 + 20.0 * t, d3, d4, 1.0, 0.0) {
            let _ = ortho3r_core::maps::classes::CellClass::of(&r);
        }
    }
}
