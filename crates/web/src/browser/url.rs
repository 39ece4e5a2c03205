//! The URL hash, written after the frame that shows what it says.
//!
//! A history entry (`location.hash =`, `history.pushState` alike,
//! `history.replaceState`) costs this thread 1–12 ms on a loaded 2-core
//! machine, waiting on the browser (measured: not the page's layout).
//! Written in the click's task it delayed the click's pixels by as much;
//! here it waits for the next animation frame, then for the task after it
//! (at most 100 ms: a hidden page has no frames). Writes that come
//! meanwhile keep the latest hash: a new entry stays a new entry (with the
//! latest hash), a replacement before a new entry is written first.
//! `body[data-state]` stays `busy` until the URL is written (a test that
//! reads the URL once the page is ready reads what the page shows).

use gloo_timers::callback::Timeout;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};

/// The longest wait for a frame, ms (then the URL is written anyway).
const FALLBACK_MS: u32 = 100;

/// A URL write waiting for the frame.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Write {
    /// The hash, with its `#`.
    hash: String,
    /// A new history entry (else the current one replaced).
    push: bool,
}

/// The URL's writes (shared by the app and the callbacks that write).
pub(crate) type Shared = Rc<RefCell<Url>>;

/// The URL's pending write and the callbacks that will make it.
pub(crate) struct Url {
    pending: Option<Write>,
    /// Called once a write is made (the page is ready again).
    written: Rc<dyn Fn()>,
    /// The animation-frame callback (made once, kept: a closure cannot be
    /// dropped while it runs).
    frame: Option<Closure<dyn FnMut()>>,
    /// A frame is requested.
    requested: bool,
    /// The task that writes: after the frame, or `FALLBACK_MS` after the
    /// request.
    timer: Option<Timeout>,
    /// The hash last pushed, as the browser reads it back (its
    /// `hashchange` is the page's own echo).
    pushed: Option<String>,
}

impl Url {
    /// No write pending; nothing called after a write until
    /// [`Url::on_written`].
    pub(crate) fn new() -> Shared {
        Rc::new(RefCell::new(Url {
            pending: None,
            written: Rc::new(|| {}),
            frame: None,
            requested: false,
            timer: None,
            pushed: None,
        }))
    }

    /// Calls `f` after each write from now on.
    pub(crate) fn on_written(&mut self, f: Rc<dyn Fn()>) {
        self.written = f;
    }

    /// No write waits.
    pub(crate) fn idle(&self) -> bool {
        self.pending.is_none()
    }
}

/// A `hashchange` to `hash`: `true` when it is the page's own push coming
/// back (then nothing is to be done). Anything else is a navigation (Back,
/// Forward, a typed URL): a write still pending would undo it, and is
/// dropped (the state follows the navigation).
pub(crate) fn navigated(url: &Shared, hash: &str) -> bool {
    let Ok(mut a) = url.try_borrow_mut() else {
        return false;
    };
    if a.pushed.as_deref() == Some(hash) {
        a.pushed = None;
        return true;
    }
    a.pushed = None;
    a.pending = None;
    a.timer = None;
    false
}

/// Asks for `hash` in the URL: a new history entry when `push`, else the
/// current entry replaced.
pub(crate) fn write(url: &Shared, hash: String, push: bool) {
    let first = {
        let Ok(mut a) = url.try_borrow_mut() else {
            return;
        };
        let before = a.pending.take();
        let (now, next) = match before {
            // a replacement, then a new entry: the replacement first
            Some(b) if !b.push && push => (Some(b), Write { hash, push }),
            // a new entry, then more: the new entry with the latest hash
            Some(b) => (
                None,
                Write {
                    hash,
                    push: b.push || push,
                },
            ),
            None => (None, Write { hash, push }),
        };
        a.pending = Some(next);
        now
    };
    if let Some(w) = first {
        apply(url, &w);
    }
    request_frame(url);
}

/// Asks for the next frame (once), and for a task in `FALLBACK_MS` in case
/// no frame comes (a hidden page gets none).
fn request_frame(url: &Shared) {
    let Ok(mut a) = url.try_borrow_mut() else {
        return;
    };
    if a.timer.is_none() {
        let url2 = url.clone();
        a.timer = Some(Timeout::new(FALLBACK_MS, move || flush(&url2)));
    }
    if a.requested {
        return;
    }
    if a.frame.is_none() {
        let url2 = url.clone();
        a.frame = Some(Closure::<dyn FnMut()>::new(move || after_frame(&url2)));
    }
    let requested = match (web_sys::window(), a.frame.as_ref()) {
        (Some(w), Some(f)) => w
            .request_animation_frame(f.as_ref().unchecked_ref())
            .is_ok(),
        _ => false,
    };
    a.requested = requested;
}

/// The frame is on its way: the write in the task after it (if one is
/// still pending).
fn after_frame(url: &Shared) {
    let url2 = url.clone();
    let t = Timeout::new(0, move || flush(&url2));
    if let Ok(mut a) = url.try_borrow_mut() {
        a.requested = false;
        if a.pending.is_some() {
            a.timer = Some(t);
        }
    }
}

/// Writes the pending hash (also now, when the page is being left); the
/// page is ready again.
pub(crate) fn flush(url: &Shared) {
    let w = match url.try_borrow_mut() {
        Ok(mut a) => {
            a.timer = None;
            a.pending.take()
        }
        Err(_) => return,
    };
    if let Some(w) = w {
        apply(url, &w);
    }
    let written = url.try_borrow().map(|u| u.written.clone());
    if let Ok(f) = written {
        f();
    }
}

fn apply(url: &Shared, w: &Write) {
    let Some(window) = web_sys::window() else {
        return;
    };
    if w.push {
        let location = window.location();
        if location.hash().ok().as_deref() == Some(w.hash.as_str()) {
            return; // already there: no entry, no echo
        }
        let _ = location.set_hash(&w.hash[1..]);
        // as the browser spells it (percent-encoded): its echo will match
        let back = location.hash().ok();
        if let Ok(mut a) = url.try_borrow_mut() {
            a.pushed = back;
        }
    } else if let Ok(h) = window.history() {
        let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&w.hash));
    }
}
