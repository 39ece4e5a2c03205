//! Installs the page: the screen (legends, glossary, embed mode, compact
//! layout, device pixels), the state, the workers, every listener, then the
//! URL hash.

use crate::browser::app::{apply, dispatch, set_ready, App, Shared};
use crate::browser::dom::by_id;
use crate::browser::view::{setup, Screen};
use crate::model::panels::Panel;
use crate::model::state::{Msg, PageState, Redraw, Update};
use std::cell::RefCell;
use std::rc::Rc;
use web_sys::{HtmlCanvasElement, Worker, WorkerOptions, WorkerType};

/// Builds the page: screen, state, workers, listeners, then the hash.
pub fn install() -> Result<(), String> {
    let win = web_sys::window().ok_or("no window")?;
    let doc = win.document().ok_or("no document")?;
    let canvases: Vec<(Panel, HtmlCanvasElement)> = Panel::ALL
        .into_iter()
        .filter_map(|p| {
            by_id::<HtmlCanvasElement>(&doc, p.id())
                .ok()
                .map(|c| (p, c))
        })
        .collect();
    setup::legends(&doc)?;
    setup::glossary(&doc)?;
    let embed = setup::embed(&win, &doc, &canvases);
    setup::compact(&win, &doc, &canvases);
    let dpr = setup::device_pixels(&win, &canvases);
    let workers = start_workers();
    let mut state = PageState::new(workers.len());
    state.dpr = dpr;
    let app: Shared = Rc::new(RefCell::new(App {
        state,
        screen: Screen::new(doc, canvases),
        workers,
        listeners: Vec::new(),
        timer: None,
        overlay_timer: None,
        press_boxes: Vec::new(),
        messages: 0,
        warm_timer: None,
        warm_workers: Vec::new(),
        url: crate::browser::url::Url::new(),
    }));
    // once the URL is written the page is ready again
    let app2 = app.clone();
    let written: Rc<dyn Fn()> = Rc::new(move || set_ready(&app2, true));
    if let Ok(mut u) = app.borrow().url.try_borrow_mut() {
        u.on_written(written);
    }
    crate::browser::events::attach(&app)?;
    let h = win.location().hash().unwrap_or_default();
    // the default manipulator first, then the hash (which may keep it)
    apply(
        &app,
        Update {
            redraw: Redraw::ALL,
            effects: vec![],
        },
        (0.0, 0.0),
    );
    dispatch(&app, Msg::Hash(h));
    if let Err(e) = embed {
        dispatch(&app, Msg::Notice(e));
    }
    set_ready(&app, true);
    // the engine warms up once the page is drawn (the workers from their start)
    crate::browser::warm::start(&app);
    Ok(())
}

/// One module worker per core (at most 4) running `worker.js`.
fn start_workers() -> Vec<Worker> {
    let n = web_sys::window()
        .map(|w| w.navigator().hardware_concurrency())
        .unwrap_or(2.0)
        .clamp(1.0, 4.0) as usize;
    let opts = WorkerOptions::new();
    opts.set_type(WorkerType::Module);
    (0..n)
        .filter_map(|_| Worker::new_with_options("./worker.js", &opts).ok())
        .collect()
}
