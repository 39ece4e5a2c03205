//! The app: the page state, its screen and the browser's handles, and
//! [`dispatch`], which runs a message through the model's `update` and
//! applies the result — redraws through [`crate::browser::view`], effects as
//! calls (the URL hash after the frame, worker jobs, the animation timer).
//! Listeners and timers are owned (gloo), never leaked.

use crate::browser::dom::now;
use crate::browser::view::{self, Rendered, Screen};
use crate::model::state::{update, Effect, Msg, PageState, Redraw, Update};
use crate::model::wire::ToWorker;
use gloo_events::EventListener;
use gloo_timers::callback::{Interval, Timeout};
use std::cell::RefCell;
use std::rc::Rc;
use web_sys::Worker;

/// The app, shared by the listeners.
pub type Shared = Rc<RefCell<App>>;

/// The page: its state, its screen and the browser's handles.
pub struct App {
    /// The page state (changed only by `update`).
    pub state: PageState,
    /// The document, the canvases and what they last showed.
    pub screen: Screen,
    /// The web workers.
    pub workers: Vec<Worker>,
    /// Every listener (dropped with the app).
    pub listeners: Vec<EventListener>,
    /// The animation timer (ticks send [`Msg::AnimTick`]).
    pub(crate) timer: Option<Interval>,
    /// The overlay choice waits for the keyboard to settle (arrowing
    /// through the list must not start a computation at each step).
    pub overlay_timer: Option<Timeout>,
    /// The boxes of the canvases a pointer is held on, measured at the
    /// press (`[left, top, width, height]`, client px): reading a box after
    /// a redraw forces the browser to lay the page out again.
    pub(crate) press_boxes: Vec<(crate::model::panels::Panel, [f64; 4])>,
    /// The messages dispatched so far (the engine's warm-up stops at the
    /// first one after it started).
    pub(crate) messages: u64,
    /// The pending round of the engine's warm-up (dropped: cancelled).
    pub(crate) warm_timer: Option<Timeout>,
    /// Which workers' warm-ups are over.
    pub(crate) warm_workers: Vec<bool>,
    /// The URL's write, after the frame.
    pub(crate) url: crate::browser::url::Shared,
}

/// `body[data-state]`: `busy` while a selection is computed and its URL
/// not yet written (see [`crate::browser::url`]), `ready` after.
pub(crate) fn set_ready(app: &Shared, ready: bool) {
    if let Ok(a) = app.try_borrow() {
        if let Some(b) = a.screen.doc.body() {
            let ready = ready && a.url.try_borrow().is_ok_and(|u| u.idle());
            let _ = b
                .dataset()
                .set("state", if ready { "ready" } else { "busy" });
        }
    }
}

/// Runs `msg` through the state and applies the result.
pub fn dispatch(app: &Shared, msg: Msg) {
    let t0 = now();
    if let Ok(mut a) = app.try_borrow_mut() {
        a.messages += 1;
    }
    let path_edit = msg.is_path();
    let busy = matches!(
        msg,
        Msg::Hash(_) | Msg::Apply { .. } | Msg::R2Slider(_) | Msg::MapDown(..) | Msg::MapUp(_)
    ) || matches!(msg, Msg::MapPointer { .. });
    let u = {
        let Ok(mut a) = app.try_borrow_mut() else {
            return; // re-entrant event (a handler's own effect): dropped
        };
        if busy {
            if let Some(b) = a.screen.doc.body() {
                let _ = b.dataset().set("state", "busy");
            }
        }
        update(&mut a.state, msg, t0)
    };
    let t1 = now();
    let section = u.redraw.section;
    apply(app, u, (t0, t1));
    if path_edit && section {
        path_timing(app, t0, t1);
    }
    set_ready(app, true);
}

/// Applies an update: worker jobs first (they compute while this thread
/// draws), then the redraws, then the other effects; what the drawing
/// learned (errors, when the map was drawn) goes back through `update`.
pub(crate) fn apply(app: &Shared, u: Update, times: (f64, f64)) {
    let (posts, rest): (Vec<Effect>, Vec<Effect>) = u.effects.into_iter().partition(|e| {
        matches!(
            e,
            Effect::Post { .. } | Effect::PostDesign { .. } | Effect::PostClasses { .. }
        )
    });
    for e in posts {
        effect(app, e);
    }
    let learned = render(app, u.redraw, times);
    for e in rest {
        effect(app, e);
    }
    let mut msgs: Vec<Msg> = learned.errors.into_iter().map(Msg::DrawFailed).collect();
    if let Some(t) = learned.map_drawn {
        msgs.push(Msg::MapDrawn(t));
    }
    for m in msgs {
        let follow = match app.try_borrow_mut() {
            Ok(mut a) => update(&mut a.state, m, now()),
            Err(_) => continue,
        };
        // (a follow-up redraws texts at most: it cannot loop)
        let redraw = Redraw {
            map: false,
            section: false,
            joint: false,
            arm: false,
            front: false,
            ..follow.redraw
        };
        render(app, redraw, times);
    }
}

/// Redraws what `r` names.
fn render(app: &Shared, r: Redraw, times: (f64, f64)) -> Rendered {
    let Ok(mut a) = app.try_borrow_mut() else {
        return Rendered::default();
    };
    let a = &mut *a;
    let pending = a.overlay_timer.is_some();
    view::render(&mut a.screen, &a.state, r, pending, times)
}

fn effect(app: &Shared, e: Effect) {
    match e {
        // after the frame that shows the change (see `browser::url`)
        Effect::WriteHash(h) => url_write(app, h, true),
        Effect::ReplaceHash(h) => url_write(app, h, false),
        Effect::Post { worker, job } => post(app, worker, ToWorker::Map(job)),
        Effect::PostDesign { worker, job } => post(app, worker, ToWorker::Design(job)),
        Effect::PostClasses { worker, job } => post(app, worker, ToWorker::Classes(job)),
        Effect::StartTimer => {
            let app2 = app.clone();
            let t = Interval::new(30, move || dispatch(&app2, Msg::AnimTick));
            app.borrow_mut().timer = Some(t);
        }
        Effect::StopTimer => {
            app.borrow_mut().timer = None;
        }
    }
}

fn url_write(app: &Shared, hash: String, push: bool) {
    let url = app.borrow().url.clone();
    crate::browser::url::write(&url, hash, push);
}

/// Posts a job to worker `worker` as its wire string.
fn post(app: &Shared, worker: usize, job: ToWorker) {
    let a = app.borrow();
    if let Some(w) = a.workers.get(worker) {
        let _ = w.post_message(&job.to_wire().into());
    }
}

/// The path lab reports how long an edit took, tracking and redraw.
fn path_timing(app: &Shared, t0: f64, t1: f64) {
    let Ok(a) = app.try_borrow() else {
        return;
    };
    if let Some(el) = a.screen.doc.get_element_by_id("path-status") {
        let ms = now() - t0;
        let _ = el.set_attribute("data-ms", &format!("{ms:.1}"));
        let _ = el.set_attribute("data-track-ms", &format!("{:.2}", t1 - t0));
        el.set_text_content(Some(&format!(
            "tracked and redrawn in {ms:.0} ms (tracking {:.1} ms)",
            t1 - t0
        )));
    }
}
