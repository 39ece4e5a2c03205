//! The web workers' replies (one JSON string each) and failures.

use super::listen;
use crate::browser::app::{dispatch, Shared};
use crate::model::state::Msg;
use crate::model::wire::FromWorker;
use wasm_bindgen::JsCast;
use web_sys::MessageEvent;

/// The workers' listeners.
pub fn attach(app: &Shared) {
    let workers = app.borrow().workers.clone();
    for (k, w) in workers.iter().enumerate() {
        listen(app, &w.clone().into(), "message", true, move |app, e| {
            let Some(m) = e.dyn_ref::<MessageEvent>() else {
                return;
            };
            // a reply that cannot be read stops what the worker was
            // computing, with a message (its values would never arrive)
            if m.data().as_string().as_deref() == Some(WARM) {
                warm_next(app, k + 1);
                return;
            }
            let reply = m
                .data()
                .as_string()
                .ok_or_else(|| "a worker reply that is not a string".to_string())
                .and_then(|s| FromWorker::from_wire(&s));
            let msg = match reply {
                Ok(FromWorker::Map(r)) => Msg::Worker(k, r),
                Ok(FromWorker::Design(r)) => Msg::DesignWorker(k, r),
                Ok(FromWorker::Classes(r)) => Msg::ClassWorker(k, r),
                Ok(FromWorker::Failed(error)) | Err(error) => {
                    Msg::WorkerGarbled { worker: k, error }
                }
            };
            dispatch(app, msg);
        });
        // the worker's script failed to load or to run: it will not answer
        listen(app, &w.clone().into(), "error", true, move |app, _| {
            dispatch(app, Msg::WorkerDied(k));
            warm_next(app, k + 1);
        });
    }
}

/// The word of the workers' warm-up (`web/worker.js`): the page sends it
/// to a worker to start its warm-up rounds, the worker sends it back when
/// they are over.
const WARM: &str = "warm";

/// Starts the warm-up of worker `k`, the workers one after the other (the
/// page's thread keeps a core while one warms); after the last one,
/// `body[data-workers]` is `warm` (a settled page, for the latency test).
pub fn warm_next(app: &Shared, k: usize) {
    let Ok(a) = app.try_borrow() else {
        return;
    };
    match a.workers.get(k) {
        Some(w) => {
            let _ = w.post_message(&WARM.into());
        }
        None => {
            if let Some(b) = a.screen.doc.body() {
                let _ = b.dataset().set("workers", WARM);
            }
        }
    }
}
