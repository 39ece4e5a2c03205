//! The iso-value overlay and the web workers: the overlay's choice and
//! scale, the workers' replies and failures, the heat map.

use super::handlers::*;
use super::*;

/// Routes an overlay or worker message.
pub(super) fn overlay_msg(s: &mut PageState, msg: Msg, now: f64) -> Update {
    match msg {
        Msg::Overlay(choice) => {
            if choice == s.overlay_choice && (choice.is_none() || s.overlay.is_some()) {
                return Update::default();
            }
            s.overlay_choice = choice;
            let mut u = restart_overlay(s, now);
            u.redraw.map = true;
            u.effects.push(Effect::WriteHash(s.hash()));
            u
        }
        Msg::Worker(k, r) => on_reply(s, k, r, now),
        Msg::Heat(on) => {
            s.heat = on;
            Update {
                redraw: Redraw {
                    joint: true,
                    ..Redraw::default()
                },
                effects: vec![Effect::WriteHash(s.hash())],
            }
        }
        Msg::FixedScale(on) => {
            s.fixed_scale = on;
            Update {
                redraw: Redraw {
                    map: true,
                    texts: true,
                    ..Redraw::default()
                },
                effects: vec![Effect::WriteHash(s.hash())],
            }
        }
        Msg::MapDrawn(t) => {
            // an overlay's coarse picture or full map is timed to its drawing
            if s.overlay.as_mut().is_some_and(|o| o.drawn(t)) {
                Update {
                    redraw: Redraw {
                        status: true,
                        ..Redraw::default()
                    },
                    effects: vec![],
                }
            } else {
                Update::default()
            }
        }
        other => unreachable!("not an overlay message: {other:?}"),
    }
}

/// Cancels the running overlay and starts the chosen one for the current
/// r2 and window.
pub(super) fn restart_overlay(s: &mut PageState, now: f64) -> Update {
    s.gen = s.gen.wrapping_add(1);
    s.overlay = None;
    let Some(index) = s.overlay_choice else {
        return Update::texts();
    };
    if !s.workers_available() {
        s.error = NO_WORKERS.into();
        return Update::texts();
    }
    // over a class map: its axes and cells (see MapIndex::value_of); else
    // the family's map at the panel's full resolution (the plan is adaptive)
    let (grid, over) = match (s.shows_classes(), &s.classes) {
        (true, None) => return Update::texts(),
        (true, Some(run)) => {
            let sp = run.plan.spec;
            let over = crate::model::map_axes::MapOver {
                x: sp.x.param,
                y: sp.y.param,
                fixed: sp.fixed,
            };
            let grid = Grid::new((sp.x.min, sp.x.max), (sp.y.min, sp.y.max), sp.x.n, sp.y.n);
            (grid, Some(over))
        }
        (false, _) => {
            let (n, w) = (OVERLAY_COLUMNS, s.window);
            (Grid::new(w.d3, w.d4, n, n * 52 / 64), None)
        }
    };
    let grid = match grid {
        Ok(g) => g,
        Err(e) => return reject(s, e.to_string()),
    };
    match Overlay::new(index, s.man().r2(), grid, s.gen, now, s.workers) {
        Ok(mut o) => {
            o.over = over;
            let effects = posts(o.dispatch(&mut s.map_load));
            s.overlay = Some(o);
            s.last_overlay_draw = now;
            Update {
                redraw: Redraw::TEXTS,
                effects,
            }
        }
        Err(e) => reject(s, e),
    }
}

/// The map jobs as effects.
fn posts(jobs: Vec<(usize, Job)>) -> Vec<Effect> {
    jobs.into_iter()
        .map(|(worker, job)| Effect::Post { worker, job })
        .collect()
}

/// Worker `worker` answered a map job (or lost one): one job less out.
pub(super) fn free_slot(s: &mut PageState, worker: usize) {
    if let Some(l) = s.map_load.get_mut(worker) {
        *l = l.saturating_sub(1);
    }
}

/// The worker that answered gets the next job (a cancelled map's reply
/// frees its slot for the current map).
pub(super) fn on_reply(s: &mut PageState, worker: usize, r: Reply, now: f64) -> Update {
    free_slot(s, worker);
    let Some(o) = s.overlay.as_mut() else {
        return Update {
            redraw: Redraw::default(),
            effects: refill(s),
        };
    };
    if r.gen != o.gen {
        // a cancelled map: its slot to the class map first, then the overlay
        return Update {
            redraw: Redraw::default(),
            effects: refill(s),
        };
    }
    let values = match r.values {
        Ok(v) => v,
        Err(e) => return overlay_failed(s, e),
    };
    let milestone = match o.receive(r.start, &values, r.peaks, now) {
        Ok(m) => m,
        Err(e) => return overlay_failed(s, e),
    };
    let (done, drawn_at) = (o.done(), s.last_overlay_draw);
    // a worker has at most IN_FLIGHT jobs out; a completed level gives work to
    // every idle worker (a class map shown with the overlay is served first)
    let effects = refill(s);
    let redraw_map = milestone || done || now - drawn_at > 400.0;
    if redraw_map {
        s.last_overlay_draw = now;
    }
    // the texts (the colour scale's range) with the map; between two map
    // redraws only the status line (the read-outs cost 1–6 ms a reply)
    Update {
        redraw: Redraw {
            map: redraw_map,
            texts: redraw_map,
            status: true,
            ..Redraw::default()
        },
        effects,
    }
}

/// A worker could not compute (or the page could not read) one of the
/// current map's jobs: the map stops where it is, the message says why
/// (the selection is untouched).
pub(super) fn overlay_failed(s: &mut PageState, why: String) -> Update {
    if let Some(o) = s.overlay.as_mut() {
        o.fail(format!("a worker failed ({why})"));
        s.error = format!("the iso-value map stopped: a worker failed ({why})");
    }
    if let Some(c) = s.classes.as_mut() {
        c.fail(format!("a worker failed ({why})"));
        s.error = format!("the class map stopped: a worker failed ({why})");
    }
    Update {
        redraw: Redraw {
            map: true,
            ..Redraw::TEXTS
        },
        effects: Vec::new(),
    }
}

/// The class-map jobs as effects.
pub(super) fn class_posts(jobs: Vec<(usize, crate::model::class_map::ClassJob)>) -> Vec<Effect> {
    jobs.into_iter()
        .map(|(worker, job)| Effect::PostClasses { worker, job })
        .collect()
}

/// Jobs for the workers' free slots, of whichever map is running.
pub(super) fn refill(s: &mut PageState) -> Vec<Effect> {
    let mut out = Vec::new();
    if let Some(run) = s.classes.as_mut() {
        out.extend(class_posts(run.dispatch(&mut s.map_load)));
    }
    if let Some(o) = s.overlay.as_mut() {
        out.extend(
            o.dispatch(&mut s.map_load)
                .into_iter()
                .map(|(worker, job)| Effect::Post { worker, job }),
        );
    }
    out
}

impl PageState {
    /// The overlay's colour range.
    pub fn overlay_range(&self) -> (f64, f64) {
        match (&self.overlay, self.fixed_scale) {
            (_, true) => (0.0, 1.0),
            (Some(o), false) => o.range(),
            (None, false) => (0.0, 1.0),
        }
    }

    /// The colour scale has values to show: fixed, or a value arrived.
    pub fn overlay_scale_known(&self) -> bool {
        self.fixed_scale
            || self
                .overlay
                .as_ref()
                .is_some_and(|o| o.plan.values.iter().any(|v| v.is_finite()))
    }
}
