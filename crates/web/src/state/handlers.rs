//! What each message does to the state (the bodies of [`super::update`]).

use super::*;

pub(super) fn round4(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}

pub(super) fn reject(s: &mut PageState, e: String) -> Update {
    s.error = format!("{e} — keeping the last valid manipulator");
    Update::texts()
}

pub(super) fn write_hash(s: &PageState) -> Update {
    Update {
        redraw: Redraw::default(),
        effects: vec![Effect::WriteHash(s.hash())],
    }
}

pub(super) fn hover_map(s: &mut PageState, p: Option<(f64, f64)>) -> Update {
    s.hover[0] = match p {
        Some((d3, d4)) => match Manipulator::new(d3, d4, s.man().r2()) {
            Ok(m) => {
                let wt = ortho3r_core::classify::classify(&m).wt.label();
                let value = s.overlay.as_ref().and_then(|o| {
                    let ov = ortho3r_plot::param_map::Overlay {
                        grid: &o.plan.grid,
                        values: &o.plan.values,
                        range: s.overlay_range(),
                    };
                    ov.value_at(d3, d4).map(|v| (o.plan.index.label(), v))
                });
                match value {
                    Some((label, v)) => {
                        // the map's value at the pixel (nearest cell; the
                        // read-outs give the selection's exact value)
                        format!("d3 = {d3:.3}, d4 = {d4:.3}: {wt}, {label} ≈ {v:.3} (map)")
                    }
                    None => format!("d3 = {d3:.3}, d4 = {d4:.3}: {wt}"),
                }
            }
            Err(_) => String::new(),
        },
        None => String::new(),
    };
    Update::texts()
}

pub(super) fn try_select(
    s: &mut PageState,
    d3: f64,
    d4: f64,
    r2: f64,
    hash: bool,
    now: f64,
) -> Update {
    match Manipulator::new(d3, d4, r2) {
        Ok(m) => {
            s.error.clear();
            let mut u = select(s, m, hash, now);
            u.redraw.texts = true;
            u
        }
        Err(e) => reject(s, e.to_string()),
    }
}

/// Selects a manipulator: recompute, redraw, update the hash. Selecting the
/// current one again (the pointer release after a press, a hash we wrote
/// ourselves) only writes the hash.
pub(super) fn select(s: &mut PageState, man: Manipulator, hash: bool, now: f64) -> Update {
    if s.sel.man == man {
        let mut u = if hash {
            write_hash(s)
        } else {
            Update::default()
        };
        u.redraw = Redraw::TEXTS;
        return u;
    }
    let same_r2 = s.sel.man.r2() == man.r2();
    let mut effects = stop_anim(s);
    s.picked = None;
    s.posture_pair.clear();
    s.posture_msg.clear();
    s.sel = Selection::compute(man);
    // a message about the path belongs to the manipulator it was said of
    s.lab.message.clear();
    if let Err(e) = s.lab.retrack(&s.sel.analysis) {
        s.lab.message = e;
    }
    if !same_r2 {
        let u = restart_overlay(s, now);
        effects.extend(u.effects);
    }
    if hash {
        effects.push(Effect::WriteHash(s.hash()));
    }
    Update {
        // the design panel does not depend on the selection (a pick redraws it)
        redraw: Redraw {
            front: false,
            ..Redraw::ALL
        },
        effects,
    }
}

pub(super) fn stop_anim(s: &mut PageState) -> Vec<Effect> {
    s.lab.animated = None;
    if s.anim.take().is_some() {
        vec![Effect::StopTimer]
    } else {
        vec![]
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
    // every overlay at the panel's full resolution (the plan is adaptive)
    let n = OVERLAY_COLUMNS;
    let w = s.window;
    let grid = match Grid::new(w.d3, w.d4, n, n * 52 / 64) {
        Ok(g) => g,
        Err(e) => return reject(s, e.to_string()),
    };
    match Overlay::new(index, s.man().r2(), grid, s.gen, now, s.workers) {
        Ok(mut o) => {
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
        return Update::default();
    };
    if r.gen != o.gen {
        // a cancelled map
        return Update {
            redraw: Redraw::default(),
            effects: posts(o.dispatch(&mut s.map_load)),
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
    // a worker has at most IN_FLIGHT jobs out; a completed level gives work to every
    // idle worker
    let effects = posts(o.dispatch(&mut s.map_load));
    let redraw_map = milestone || o.done() || now - s.last_overlay_draw > 400.0;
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
    Update {
        redraw: Redraw {
            map: true,
            ..Redraw::TEXTS
        },
        effects: Vec::new(),
    }
}

/// A posture change between two postures of the clicked point, when two
/// of them share an aspect: `(i, j, aspect, joint path)`.
fn clicked_pair(s: &PageState) -> Option<(usize, usize, usize, Vec<Joints>)> {
    let p = s.picked.as_ref()?;
    let a = &s.sel.analysis.aspect_map;
    let q = &p.solutions.solutions;
    if !p.solutions.degenerate.is_empty() {
        return None;
    }
    for i in 0..q.len() {
        for j in i + 1..q.len() {
            if a.label(q[i][1], q[i][2]) != a.label(q[j][1], q[j][2]) {
                continue;
            }
            if let Ok(path) = ortho3r_core::path::plan(&s.sel.man, a, q[i], q[j]) {
                return Some((i, j, a.label(q[i][1], q[i][2]), path));
            }
        }
    }
    None
}

pub(super) fn start_posture_change(s: &mut PageState) -> Update {
    let mut effects = stop_anim(s);
    // the clicked point first, as the help text promises
    if let Some((i, j, aspect, path)) = clicked_pair(s) {
        let (rho, z) = s.picked.as_ref().map(|p| p.point).unwrap_or_default();
        let trajectory = section_trajectory(&s.sel.man, &path);
        s.posture_msg = format!(
            "Cuspidal: postures #{} and #{} of the clicked point (ρ, z) = ({rho:.3}, {z:.3}) \
             lie in aspect {}; the joint path joins them without meeting det J = 0.",
            i + 1,
            j + 1,
            aspect + 1
        );
        // the clicked point stays (its postures come back when the
        // animation ends); the moving arm has posture #i's colour
        s.posture_pair.clear();
        s.lab.animated = Some(i);
        s.anim = Some(Anim {
            path,
            trajectory,
            frame: 0,
            caption: None,
        });
        effects.push(Effect::StartTimer);
        return Update {
            redraw: Redraw::MANIPULATOR,
            effects,
        };
    }
    let note = match &s.picked {
        Some(p) if !s.sel.analysis.cusps.is_empty() => format!(
            "The clicked point ({:.3}, {:.3}) has no two postures in one aspect (changing \
             posture there needs a singularity); here is a point near a cusp instead. ",
            p.point.0, p.point.1
        ),
        _ => String::new(),
    };
    match posture_change_in(&s.sel.analysis) {
        Ok(pc) => {
            let trajectory = section_trajectory(&s.sel.man, &pc.path);
            s.posture_msg = format!(
                "{note}Cuspidal: two postures of (ρ, z) = ({:.3}, {:.3}) lie in aspect {}; the \
                 path joins them without meeting det J = 0 (the end point loops around a cusp).",
                pc.target[0],
                pc.target[1],
                pc.aspect + 1
            );
            s.picked = None;
            s.posture_pair.clear();
            s.anim = Some(Anim {
                path: pc.path,
                trajectory,
                frame: 0,
                caption: None,
            });
            effects.push(Effect::StartTimer);
        }
        Err(NoPostureChange::NotCuspidal) => {
            s.posture_msg = "Not cuspidal: the workspace has no cusp, so every aspect holds at \
                             most one posture of each point — changing posture requires crossing \
                             a singularity."
                .into();
        }
        Err(NoPostureChange::NotFound) => {
            s.posture_msg =
                "Cuspidal, but no singularity-free path was found at this resolution.".into();
        }
    }
    Update {
        redraw: Redraw::MANIPULATOR,
        effects,
    }
}

pub(super) fn anim_tick(s: &mut PageState) -> Update {
    let Some(a) = s.anim.as_mut() else {
        return Update {
            redraw: Redraw::default(),
            effects: vec![Effect::StopTimer],
        };
    };
    // about 4 s for the whole path, whatever its length
    let step = (a.path.len() / 130).max(1);
    a.frame = (a.frame + step).min(a.last());
    let mut effects = vec![];
    if a.frame >= a.last() {
        // keep the two final postures on screen (a path's: its last one)
        let a = s.anim.take().expect("animating");
        if s.picked.is_some() {
            // a change between postures of the clicked point: its postures
            // are shown again, in their own colours
            s.posture_pair.clear();
            s.lab.animated = None;
        } else if s.lab.animated.is_some() {
            s.posture_pair = vec![a.path[a.last()]];
        } else {
            s.posture_pair = vec![a.path[0], a.path[a.last()]];
        }
        effects.push(Effect::StopTimer);
    }
    Update {
        redraw: Redraw {
            section: true,
            joint: true,
            arm: true,
            ..Redraw::default()
        },
        effects,
    }
}
