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
        });
    }
}
