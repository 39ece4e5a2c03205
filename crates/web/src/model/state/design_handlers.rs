//! The design study's messages (the bodies of [`super::update`]).

use super::handlers::round4;
use super::select::try_select;
use super::*;

fn front_redraw() -> Redraw {
    Redraw {
        map: true,
        texts: true,
        front: true,
        ..Redraw::default()
    }
}

/// A form that asks for no query: its sentence, nothing runs (a running
/// study goes on).
pub(super) fn design_refused(s: &mut PageState, why: String) -> Update {
    s.design_error = why;
    Update {
        redraw: Redraw {
            texts: true,
            front: true,
            ..Redraw::default()
        },
        effects: vec![],
    }
}

/// A field of the form changed: the front shown is stale when the form no
/// longer asks for its query (an unreadable form asks for none).
pub(super) fn design_edited(
    s: &mut PageState,
    form: &crate::model::design_form::DesignForm,
) -> Update {
    let Some(run) = s.design.as_ref().map(|d| QueryText::of(&d.search.query)) else {
        return Update::default();
    };
    // the form has no tolerance field: the run's goes with it
    let same = form
        .text()
        .ok()
        .map(|t| QueryText {
            tolerance: run.tolerance.clone(),
            ..t
        })
        .and_then(|t| t.query().ok())
        .is_some_and(|q| QueryText::of(&q) == run);
    let stale = !same;
    if stale == s.design_stale {
        return Update::default();
    }
    s.design_stale = stale;
    Update {
        redraw: Redraw {
            texts: true,
            front: true,
            ..Redraw::default()
        },
        effects: vec![],
    }
}

/// Starts a run of `text`'s query (cancelling any), writes the hash.
pub(super) fn design_run(s: &mut PageState, text: QueryText, now: f64) -> Update {
    let mut q = match text.query() {
        Ok(q) => q,
        Err(e) => return design_refused(s, crate::model::design_form::plain_error(&e)),
    };
    // the robot's stops and twists go with its study
    q.limits = s.limits;
    q.twists = s.twist.study();
    s.design_error.clear();
    s.design_stale = false;
    s.design_text = QueryText::of(&q);
    s.design_gen = s.design_gen.wrapping_add(1);
    s.design_selected = None;
    s.design_hover = None;
    if s.workers == 0 {
        s.design_error = "web workers are unavailable: the design search is off".into();
        s.design = None;
        return Update {
            redraw: front_redraw(),
            effects: vec![],
        };
    }
    match DesignRun::new(q, s.design_gen, now, s.workers) {
        Ok(mut run) => {
            let mut effects: Vec<Effect> = run
                .dispatch()
                .into_iter()
                .map(|(worker, job)| Effect::PostDesign { worker, job })
                .collect();
            s.design = Some(run);
            effects.push(Effect::WriteHash(s.hash()));
            Update {
                redraw: Redraw {
                    section: true,
                    ..front_redraw()
                },
                effects,
            }
        }
        Err(e) => {
            s.design_error = e;
            Update {
                redraw: front_redraw(),
                effects: vec![],
            }
        }
    }
}

/// Stops the run: its late answers are dropped; the front so far stays
/// shown (a cancelled run says so).
pub(super) fn design_cancel(s: &mut PageState) -> Update {
    s.design_gen = s.design_gen.wrapping_add(1);
    if let Some(d) = &mut s.design {
        if !d.done() {
            d.gen = s.design_gen;
            d.cancelled = true;
            s.design_error = "cancelled: the front shown is the search's so far".into();
        }
    }
    Update {
        redraw: front_redraw(),
        effects: vec![],
    }
}

/// A worker failed on a job of the run (or its reply was unreadable): the
/// run ends with the message (its jobs would never all arrive).
pub(super) fn design_failed(s: &mut PageState, why: String) -> Update {
    if s.design.take().is_some() {
        s.design_error = format!("the design study stopped: {why}");
    }
    Update {
        redraw: front_redraw(),
        effects: vec![],
    }
}

/// A worker's design answer: store it, hand out more work.
pub(super) fn on_design_reply(
    s: &mut PageState,
    worker: usize,
    r: DesignReply,
    now: f64,
) -> Update {
    let gen = s.design_gen;
    let Some(run) = s.design.as_mut() else {
        return Update::default();
    };
    if r.gen != run.gen || run.gen != gen {
        return Update::default(); // a cancelled run
    }
    let evals = match r.evals {
        Ok(v) => v,
        Err(e) => return design_failed(s, format!("a worker failed ({e})")),
    };
    let changed = match run.receive(worker, r.start, evals, now) {
        Ok(c) => c,
        Err(e) => {
            // an empty feasible set ends the run with its message
            s.design_error = e;
            s.design = None;
            return Update {
                redraw: front_redraw(),
                effects: vec![],
            };
        }
    };
    let effects = run
        .dispatch()
        .into_iter()
        .map(|(worker, job)| Effect::PostDesign { worker, job })
        .collect();
    Update {
        redraw: if changed {
            front_redraw()
        } else {
            Redraw::TEXTS
        },
        effects,
    }
}

/// Selects front design `k` in every panel (the map moves to its r2).
pub(super) fn design_pick(s: &mut PageState, k: usize, now: f64) -> Update {
    let Some(r) = s.design.as_ref().and_then(|d| d.front.get(k)) else {
        return Update::default();
    };
    let (d3, d4, r2) = (r.eval.d3, r.eval.d4, r.eval.r2);
    s.design_selected = Some(k);
    // a design is a robot of the study's twists (the family's, or those
    // the study was run with)
    let twists = s
        .design
        .as_ref()
        .and_then(|d| d.search.query.general_twists());
    s.twist = crate::model::robot_edit::Twist::of_study(twists);
    let mut u = try_select(s, d3, d4, r2, true, now);
    u.redraw = u.redraw.or(front_redraw());
    u
}

/// Sorts the table by `col` (the same column again: reversed).
pub(super) fn design_sort(s: &mut PageState, col: String) -> Update {
    s.design_sort = if s.design_sort.0 == col {
        (col, !s.design_sort.1)
    } else {
        (col, false)
    };
    Update {
        redraw: Redraw {
            front: true,
            ..Redraw::default()
        },
        effects: vec![],
    }
}

/// The front design under the pointer (its values in the hover line).
pub(super) fn design_hover(s: &mut PageState, k: Option<usize>) -> Update {
    if s.design_hover == k {
        return Update::default();
    }
    s.design_hover = k;
    Update {
        redraw: Redraw {
            texts: true,
            front: true,
            ..Redraw::default()
        },
        effects: vec![],
    }
}

/// The arrow keys on the front plot: the highlighted design (else the
/// selected one) moves to its neighbour in the order of the plot's x
/// (or y) values; from none, the first (or last) in that order.
pub(super) fn design_step(s: &mut PageState, vertical: bool, forward: bool) -> Update {
    let pts = crate::model::panels::front_points(s);
    if pts.is_empty() {
        return Update::default();
    }
    let key = |k: usize| if vertical { pts[k].y } else { pts[k].x };
    let mut order: Vec<usize> = (0..pts.len()).collect();
    order.sort_by(|&a, &b| key(a).total_cmp(&key(b)).then(a.cmp(&b)));
    let at = s
        .design_hover
        .or(s.design_selected)
        .and_then(|k| order.iter().position(|&o| o == k));
    let next = match (at, forward) {
        (None, true) => 0,
        (None, false) => order.len() - 1,
        (Some(i), true) => (i + 1).min(order.len() - 1),
        (Some(i), false) => i.saturating_sub(1),
    };
    design_hover(s, Some(order[next]))
}

/// The task disc from the section (placed by a press, sized by a drag).
pub(super) fn task_disc(s: &mut PageState, disc: Option<(f64, f64, f64)>) -> Update {
    s.design_text.task = match disc {
        Some((rho, z, r)) => {
            let four = s.design_text.task.ends_with(",four");
            format!(
                "{},{},{}{}",
                round4(rho),
                round4(z),
                round4(r.max(1e-3)),
                if four { ",four" } else { "" }
            )
        }
        None => String::new(),
    };
    // a disc other than the run's: its front is stale
    s.design_stale = s
        .design
        .as_ref()
        .is_some_and(|d| QueryText::of(&d.search.query).task != s.design_text.task);
    Update {
        redraw: Redraw {
            section: true,
            texts: true,
            front: true,
            ..Redraw::default()
        },
        effects: vec![],
    }
}

/// The design part of a hash: a study different from the current one is
/// run (the query is shared by its URL); a hash without one leaves the
/// panel alone. A bad study is reported in the panel.
pub(super) fn design_from_hash(s: &mut PageState, h: &str, now: f64) -> Update {
    match ortho3r_core::design::syntax::from_hash(h) {
        None => Update::default(),
        Some(Ok(mut q)) => {
            // the study's stops and twists are the robot's (the `lim`,
            // `a2`, `a3` and `r3` keys)
            q.limits = s.limits;
            q.twists = s.twist.study();
            let same = s.design.as_ref().is_some_and(|d| d.search.query == q);
            if same {
                Update::default()
            } else {
                let mut u = design_run(s, QueryText::of(&q), now);
                // the hash is already this one
                u.effects.retain(|e| !matches!(e, Effect::WriteHash(_)));
                u
            }
        }
        Some(Err(e)) => {
            s.design_error = format!("{e} (in the URL)");
            Update {
                redraw: Redraw {
                    texts: true,
                    front: true,
                    ..Redraw::default()
                },
                effects: vec![],
            }
        }
    }
}
