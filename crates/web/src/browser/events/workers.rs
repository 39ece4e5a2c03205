//! The web workers' replies (one JSON string each) and failures.

use super::listen;
use crate::browser::app::{dispatch, App, Shared};
use crate::model::state::Msg;
use crate::model::wire::FromWorker;
use wasm_bindgen::JsCast;
use web_sys::MessageEvent;

/// The workers' listeners.
pub fn attach(app: &Shared) {
    let workers = app.borrow().workers.clone();
    // no workers (none could start): none to wait for
    publish_warm(&app.borrow());
    for (k, w) in workers.iter().enumerate() {
        listen(app, &w.clone().into(), "message", true, move |app, e| {
            let Some(m) = e.dyn_ref::<MessageEvent>() else {
                return;
            };
            // a reply that cannot be read stops what the worker was
            // computing, with a message (its values would never arrive)
            if m.data().as_string().as_deref() == Some(WARM) {
                one_warm(app, k);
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
            one_warm(app, k);
        });
    }
}

/// What a worker says when its warm-up (`web/worker.js`, from its start)
/// is over.
const WARM: &str = "warm";

/// Worker `k` is warm (or will never be: it stopped); once every one is,
/// `body[data-workers]` is `warm` (a settled page, for the latency test).
fn one_warm(app: &Shared, k: usize) {
    let Ok(mut a) = app.try_borrow_mut() else {
        return;
    };
    let n = a.workers.len();
    a.warm_workers.resize(n, false);
    if let Some(w) = a.warm_workers.get_mut(k) {
        *w = true;
    }
    publish_warm(&a);
}

/// `body[data-workers]` is `warm` once every worker's warm-up is over.
fn publish_warm(a: &App) {
    if a.warm_workers.len() == a.workers.len() && a.warm_workers.iter().all(|&w| w) {
        if let Some(b) = a.screen.doc.body() {
            let _ = b.dataset().set("workers", WARM);
        }
    }
}
