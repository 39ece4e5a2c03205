//! The page's engine warmed up while the page is idle, right after it is
//! drawn: a few rounds of what a click on the map does — the update of a
//! copy of the state (thrown away), the page drawn again as it is.
//!
//! Why: the browser compiles wasm in two tiers, a quick first one and an
//! optimised one for the functions that have run enough. Without the
//! rounds the optimising compiler starts at about the tenth click, on the
//! page's two cores, and clicks 10–16 took 30–100 ms instead of 10–20. The
//! rounds run between events, 10–15 ms each, 25 ms apart (≈ 1.3 s in all),
//! and stop at the first message the page receives or the first key,
//! press, wheel or scroll (a click warms the engine itself). When they are
//! over `body[data-engine]` is `warm`; the workers warm their own engines from
//! their start (`body[data-workers]` once all have: with both, a settled
//! page, for the latency test).

use crate::browser::app::{App, Shared};
use crate::browser::dom::now;
use crate::model::state::{update, Msg, PageState, Redraw};
use gloo_timers::callback::Timeout;

/// Rounds of the warm-up (the optimised code came after about ten clicks).
const ROUNDS: u32 = 32;

/// Pause between two rounds, ms: the optimising compiler works on a
/// background thread meanwhile.
const PAUSE_MS: u32 = 25;

/// The warm-up's copy of the state, its round, and the number of messages
/// the page had when it started.
struct WarmUp {
    state: PageState,
    round: u32,
    messages: u64,
}

/// Starts the warm-up (nothing for a class map: its clicks compute another
/// robot's analysis, which the workers' warm-up covers; nothing with the
/// glossary open).
pub fn start(app: &Shared) {
    let warm = {
        let Ok(a) = app.try_borrow() else {
            return;
        };
        // (nor under the glossary: its term is scrolled to at each drawing)
        let plain = !a.state.shows_classes() && a.state.glossary.is_none();
        plain.then(|| WarmUp {
            state: a.state.clone(),
            round: 0,
            messages: a.messages,
        })
    };
    match warm {
        Some(w) => {
            // input that sends no message (typing in a field, scrolling, the
            // wheel off the map) stops the warm-up too
            if let Some(win) = web_sys::window() {
                let win: web_sys::EventTarget = win.into();
                for name in ["keydown", "pointerdown", "wheel", "scroll"] {
                    crate::browser::events::listen(app, &win, name, true, |app, _| {
                        if let Ok(mut a) = app.try_borrow_mut() {
                            a.messages += 1;
                        }
                    });
                }
            }
            schedule(app, w);
        }
        None => done(app),
    }
}

fn schedule(app: &Shared, w: WarmUp) {
    let app2 = app.clone();
    let t = Timeout::new(PAUSE_MS, move || round(&app2, w));
    if let Ok(mut a) = app.try_borrow_mut() {
        a.warm_timer = Some(t);
    }
}

/// One round: a click's update of the copy (another robot each round),
/// then the page as it is drawn again, panels and texts (the same pixels
/// and words: the drawing and text code of a click runs too). A message
/// since the start ends the warm-up (the page is in use).
fn round(app: &Shared, mut w: WarmUp) {
    let more = {
        let Ok(mut a) = app.try_borrow_mut() else {
            return;
        };
        let App {
            state,
            screen,
            overlay_timer,
            messages,
            ..
        } = &mut *a;
        if *messages != w.messages {
            false
        } else {
            let t = f64::from(w.round) / f64::from(ROUNDS);
            // points spread over the default window (other topologies,
            // other numbers of cusps and regions)
            let (d3, d4) = (0.4 + 3.8 * t, 0.3 + 3.6 * (t * 7.0).fract());
            let _ = update(&mut w.state, Msg::MapDown(d3, d4), now());
            let _ = update(&mut w.state, Msg::MapUp(None), now());
            let pending = overlay_timer.is_some();
            // (the section apart: with the map it would also rewrite the
            // selection's timing)
            for r in [
                Redraw {
                    section: true,
                    ..Redraw::default()
                },
                Redraw {
                    map: true,
                    joint: true,
                    arm: true,
                    texts: true,
                    ..Redraw::default()
                },
            ] {
                let _ = crate::browser::view::render(screen, state, r, pending, (0.0, 0.0));
            }
            w.round += 1;
            w.round < ROUNDS
        }
    };
    if more {
        schedule(app, w);
    } else {
        if let Ok(mut a) = app.try_borrow_mut() {
            a.warm_timer = None;
        }
        done(app);
    }
}

/// The page's thread is warm: `body[data-engine]`.
fn done(app: &Shared) {
    if let Ok(a) = app.try_borrow() {
        if let Some(b) = a.screen.doc.body() {
            let _ = b.dataset().set("engine", "warm");
        }
    }
}
