//! [`update`]: one arm per message.

use super::design_handlers::*;
use super::handlers::*;
use super::path_handlers::*;
use super::*;

/// Applies `msg` at time `now` (ms).
pub fn update(s: &mut PageState, msg: Msg, now: f64) -> Update {
    match msg {
        Msg::Hash(h) => {
            // a deep link to a tour step (`#tour=N` alone) sets the step's state
            let step = crate::tour::from_hash(&h);
            let asks_tour = h
                .trim_start_matches('#')
                .split('&')
                .any(|p| p.starts_with("tour="));
            if asks_tour && step.is_none() {
                s.error = format!(
                    "the tour has steps 1 to {} (the URL asks for another)",
                    crate::tour::STEPS.len()
                );
                if !h.contains("d3=") {
                    return Update::texts();
                }
            }
            if let (Some(k), false) = (step, h.contains("d3=")) {
                return tour_step(s, Some(k), now);
            }
            s.tour = step;
            let mut u = match hash::parse(&h) {
                Ok(man) => {
                    s.error.clear();
                    select(s, man, false, now)
                }
                Err(e) => {
                    let empty = h.trim_start_matches('#').is_empty();
                    if !empty {
                        s.error = format!("{e} — showing the last valid manipulator");
                    }
                    Update::texts()
                }
            };
            let d = design_from_hash(s, &h, now);
            u.redraw = u.redraw.or(d.redraw);
            u.effects.extend(d.effects);
            let p = path_from_hash(s, &h);
            u.redraw = u.redraw.or(p.redraw);
            u.effects.extend(p.effects);
            let v = view_from_hash(s, &h, now);
            u.redraw = u.redraw.or(v.redraw);
            u.effects.extend(v.effects);
            u
        }
        Msg::Apply { d3, d4, r2 } => {
            let vals = (
                hash::parse_number("d3", &d3),
                hash::parse_number("d4", &d4),
                hash::parse_number("r2", &r2),
            );
            // the field at fault is marked until a valid Apply
            let field = |e: &str| {
                ["d3", "d4", "r2"]
                    .into_iter()
                    .find(|f| e.starts_with(&format!("{f} ")))
            };
            let u = match vals {
                (Ok(d3), Ok(d4), Ok(r2)) => try_select(s, d3, d4, r2, true, now),
                (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => reject(s, e),
            };
            s.invalid = if s.error.is_empty() {
                None
            } else {
                field(&s.error)
            };
            u
        }
        Msg::R2Slider(v) => match hash::parse_number("r2", &v) {
            Ok(r2) => {
                let m = s.man();
                let u = try_select(s, m.d3(), m.d4(), r2, true, now);
                step_hash(s, u, now)
            }
            Err(e) => reject(s, e),
        },
        Msg::MapDown(d3, d4) => {
            s.dragging = true;
            s.drag_moved = false;
            let r2 = s.man().r2();
            try_select(s, round4(d3), round4(d4), r2, false, now)
        }
        Msg::MapMove(p) => {
            let mut u = hover_map(s, p);
            if let (true, Some((d3, d4))) = (s.dragging, p) {
                s.drag_moved = true;
                let r2 = s.man().r2();
                let sel = try_select(s, round4(d3), round4(d4), r2, false, now);
                u.redraw = u.redraw.or(sel.redraw);
                u.effects.extend(sel.effects);
            }
            u
        }
        Msg::MapUp(p) => {
            // a plain click selects on the press; a drag ends where released
            let moved = std::mem::take(&mut s.drag_moved);
            s.dragging = false;
            match p.filter(|_| moved) {
                Some((d3, d4)) => {
                    let r2 = s.man().r2();
                    try_select(s, round4(d3), round4(d4), r2, true, now)
                }
                None => write_hash(s),
            }
        }
        Msg::MapLeave => {
            s.hover[0].clear();
            if s.dragging {
                s.dragging = false;
                let mut u = write_hash(s);
                u.redraw = Redraw::TEXTS;
                u
            } else {
                Update::texts()
            }
        }
        Msg::Nudge { dx, dy, big } => {
            let m = s.man();
            let step = (if big { 0.1 } else { 0.01 }) * (s.window.d3.1 - s.window.d3.0);
            let u = try_select(
                s,
                round4(m.d3() + dx as f64 * step),
                round4(m.d4() + dy as f64 * step),
                m.r2(),
                true,
                now,
            );
            step_hash(s, u, now)
        }
        Msg::Zoom(cx, cy, f) => {
            // to the hash's 4 decimals: the hash written back must not look
            // like another window (it restarted the overlay a second time)
            let w = s.window.zoom(cx, cy, f);
            let w = Window {
                d3: (round4(w.d3.0), round4(w.d3.1)),
                d4: (round4(w.d4.0), round4(w.d4.1)),
            };
            if w == s.window {
                return Update::default(); // at a zoom limit: nothing changes
            }
            s.window = w;
            let mut u = restart_overlay(s, now);
            u.redraw.map = true;
            u.effects.push(Effect::WriteHash(s.hash()));
            u
        }
        Msg::ResetView => {
            s.window = Window::DEFAULT;
            let mut u = restart_overlay(s, now);
            u.redraw.map = true;
            u.effects.push(Effect::WriteHash(s.hash()));
            u
        }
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
        Msg::WorkerDied(k) => {
            // no more map jobs for it; what it held is lost
            let why = "a web worker stopped (reload the page)".to_string();
            worker_failed(s, k, false, why.clone(), why)
        }
        Msg::WorkerGarbled { worker, error } => {
            // the job lost may have been either: both computations stop
            let design_why = format!("a worker failed ({error})");
            worker_failed(s, worker, true, error, design_why)
        }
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
        Msg::SectionClick(rho, z) => match ik::solve(&s.sel.man, [round4(rho), 0.0, round4(z)]) {
            Ok(solutions) => {
                let mut effects = stop_anim(s);
                effects.retain(|e| *e == Effect::StopTimer);
                s.posture_pair.clear();
                s.picked = Some(Picked {
                    point: (round4(rho), round4(z)),
                    solutions,
                });
                effects.push(Effect::WriteHash(s.hash()));
                Update {
                    redraw: Redraw::MANIPULATOR,
                    effects,
                }
            }
            Err(e) => reject(s, e.to_string()),
        },
        Msg::SectionHover(p) => {
            s.hover[1] = match p {
                Some((rho, z)) if rho >= 0.0 => {
                    let n = ik::solution_count(&s.sel.man, rho, z);
                    format!(
                        "ρ = {rho:.3}, z = {z:.3}: {n} inverse solution{}",
                        if n == 1 { "" } else { "s" }
                    )
                }
                _ => String::new(),
            };
            Update::texts()
        }
        Msg::JointHover(p) => {
            s.hover[2] = match p {
                Some((t2, t3)) => {
                    let a = &s.sel.analysis.aspect_map;
                    format!(
                        "θ2 = {:.1}°, θ3 = {:.1}°: aspect {} of {}, K⁻¹ = {:.4}",
                        t2.to_degrees(),
                        t3.to_degrees(),
                        a.label(t2, t3) + 1,
                        a.count(),
                        ortho3r_core::indices::kinv(&s.sel.man, t2, t3)
                    )
                }
                None => String::new(),
            };
            Update::texts()
        }
        Msg::PostureChange => start_posture_change(s),
        Msg::AnimTick => anim_tick(s),
        Msg::DesignRun(text) => design_run(s, text, now),
        Msg::DesignCancel => design_cancel(s),
        Msg::DesignWorker(k, r) => on_design_reply(s, k, r, now),
        Msg::DesignPick(k) => design_pick(s, k, now),
        Msg::DesignSort(col) => design_sort(s, col),
        Msg::DesignHover(k) => design_hover(s, k),
        Msg::DesignStep { vertical, forward } => design_step(s, vertical, forward),
        Msg::TaskDisc(d) => task_disc(s, d),
        Msg::PathDraw(on) => path_draw(s, on),
        Msg::PathPress { rho, z, tol } => path_press(s, rho, z, tol),
        Msg::PathDrag(rho, z) => path_drag(s, rho, z),
        Msg::PathRelease => path_release(s),
        Msg::PathEnd { rho, z, tol } => path_end(s, rho, z, tol),
        Msg::PathClosed(c) => path_closed(s, c),
        Msg::PathPreset(name) => path_preset(s, &name),
        Msg::PathText { text, closed } => path_text(s, &text, closed),
        Msg::PathClear => path_clear(s),
        Msg::PathPosture(k) => path_posture(s, k),
        Msg::PathAnimate => path_animate(s),
        Msg::PathCompare => path_compare(s, now),
        Msg::Tour(k) => tour_step(s, k, now),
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
        Msg::SectionNudge { dx, dy, big } => {
            let rm = s.man().rho_max();
            let (rho, z) = s
                .picked
                .as_ref()
                .map(|p| p.point)
                .unwrap_or((0.5 * rm, 0.0));
            let step = if big { 0.1 } else { 0.01 } * rm;
            let rho = (rho + dx as f64 * step).clamp(0.0, 1.08 * rm);
            let z = (z + dy as f64 * step).clamp(-1.08 * rm, 1.08 * rm);
            update(s, Msg::SectionClick(rho, z), now)
        }
        Msg::JointNudge { dx, dy, big } => {
            let step = if big { 10f64 } else { 1.0 }.to_radians();
            let (a, b) = s.joint_cursor;
            let w = ortho3r_core::math::angle::wrap;
            s.joint_cursor = (w(a + dx as f64 * step), w(b + dy as f64 * step));
            let c = s.joint_cursor;
            update(s, Msg::JointHover(Some(c)), now)
        }
    }
}

/// The view keys of a hash (overlay, window, heat map, clicked point):
/// applied when they differ from the page's, so our own hash coming back
/// changes nothing.
fn view_from_hash(s: &mut PageState, h: &str, now: f64) -> Update {
    let k = hash::view_keys(h);
    let mut u = Update::default();
    let overlay = k.overlay.as_deref().and_then(MapIndex::from_name);
    let window = k
        .window
        .map(|(d3, d4)| Window { d3, d4 })
        .unwrap_or(Window::DEFAULT);
    if overlay != s.overlay_choice || window != s.window {
        s.overlay_choice = overlay;
        s.window = window;
        u = restart_overlay(s, now);
        u.redraw.map = true;
    }
    if k.heat != s.heat {
        s.heat = k.heat;
        u.redraw.joint = true;
    }
    if k.fixed != s.fixed_scale {
        s.fixed_scale = k.fixed;
        u.redraw.map = true;
    }
    let picked = s.picked.as_ref().map(|p| p.point);
    if k.pick != picked {
        match k.pick {
            Some((rho, z)) => {
                if let Ok(solutions) = ik::solve(&s.sel.man, [rho, 0.0, z]) {
                    s.picked = Some(Picked {
                        point: (rho, z),
                        solutions,
                    });
                }
            }
            None => s.picked = None,
        }
        u.redraw = u.redraw.or(Redraw::MANIPULATOR);
    }
    u
}

/// Goes to tour step `k` (its state, its animation) or leaves the tour
/// (the state stays).
fn tour_step(s: &mut PageState, k: Option<usize>, now: f64) -> Update {
    let Some(k) = k.filter(|k| *k < crate::tour::STEPS.len()) else {
        s.tour = None;
        return Update {
            redraw: Redraw::TEXTS,
            effects: vec![Effect::WriteHash(s.hash())],
        };
    };
    let step = crate::tour::STEPS[k];
    let h = format!("#{}&tour={}", step.hash, k + 1);
    let mut u = update(s, Msg::Hash(h), now);
    s.tour = Some(k);
    if step.animate {
        let a = start_posture_change(s);
        u.redraw = u.redraw.or(a.redraw);
        u.effects.extend(a.effects);
    }
    u.redraw = u.redraw.or(Redraw::TEXTS);
    u.effects.push(Effect::WriteHash(s.hash()));
    u
}

/// A slider step or a nudge: the first of a run adds a history entry, the
/// next ones within a second replace it (the back button returns to before
/// the run, not through its every step).
fn step_hash(s: &mut PageState, mut u: Update, now: f64) -> Update {
    let within = now - s.last_step_hash < 1000.0;
    if u.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))) {
        s.last_step_hash = now;
        if within {
            for e in u.effects.iter_mut() {
                if let Effect::WriteHash(h) = e {
                    *e = Effect::ReplaceHash(std::mem::take(h));
                }
            }
        }
    }
    u
}

/// A worker lost a job of unknown kind (`garbled`: one it could not read or
/// compute, or an unreadable reply; else the worker itself stopped, and
/// gets no more map jobs): the map and the design study both stop, with
/// `why` and, for the study, `design_why`.
fn worker_failed(
    s: &mut PageState,
    worker: usize,
    garbled: bool,
    why: String,
    design_why: String,
) -> Update {
    if garbled {
        free_slot(s, worker);
    } else if let Some(l) = s.map_load.get_mut(worker) {
        *l = u8::MAX;
    }
    let mut u = overlay_failed(s, why);
    if s.design.is_some() {
        let d = design_failed(s, design_why);
        u.redraw = u.redraw.or(d.redraw);
    }
    u
}
