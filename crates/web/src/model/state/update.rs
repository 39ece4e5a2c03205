//! [`update`]: the one place the page state changes. It routes each
//! message to the handlers of its feature.

use super::class_handlers::{class_msg, sync_classes};
use super::compare::path_compare;
use super::design_handlers::*;
use super::gestures::{map_pointer, section_pointer};
use super::handlers::*;
use super::map_handlers::{map_msg, view_from_hash};
use super::overlay_handlers::{free_slot, overlay_failed, overlay_msg};
use super::panel_handlers::{panel_msg, start_posture_change};
use super::path_handlers::*;
use super::select::{select, try_select};
use super::*;

/// Back to the orthogonal family, the lengths kept.
fn to_family(s: &mut PageState, now: f64) -> Update {
    s.twist = Default::default();
    s.invalid = None;
    // a d3 × d4 class map (zoomed or not) gives way to the family's plane
    use ortho3r_core::maps::classes::Param;
    if (s.axes.x.param, s.axes.y.param) == (Param::D3, Param::D4) {
        s.axes = crate::model::class_map::MapAxes::DEFAULT;
    }
    let m = s.sel.man;
    try_select(s, m.d3(), m.d4(), m.r2(), true, now)
}

/// Applies `msg` at time `now` (ms); the class map follows.
pub fn update(s: &mut PageState, msg: Msg, now: f64) -> Update {
    let mut u = route(s, msg, now);
    let c = sync_classes(s, now);
    u.redraw = u.redraw.or(c.redraw);
    u.effects.extend(c.effects);
    u
}

/// A setting that redraws nothing: placing the task disc, the PNG scale.
fn setting(s: &mut PageState, m: Msg) -> Update {
    match m {
        Msg::PlaceTask(on) => {
            s.placing_task = on;
            s.task_anchor = None;
        }
        Msg::PngScale(k) => s.png_scale = k.clamp(1, 3),
        _ => {}
    }
    Update::default()
}

/// Routes `msg` to its feature's handlers.
fn route(s: &mut PageState, msg: Msg, now: f64) -> Update {
    match msg {
        Msg::Hash(h) => on_hash(s, &h, now),
        m @ Msg::Apply { .. } => apply(s, m, now),
        Msg::Family => to_family(s, now),
        m @ (Msg::MapAxes { .. } | Msg::MapAxesDefault | Msg::ClassWorker(..)) => {
            class_msg(s, m, now)
        }
        Msg::MapPointer { input, map } => map_pointer(s, input, map, now),
        Msg::SectionPointer { input, map } => section_pointer(s, input, map, now),
        m @ (Msg::PlaceTask(_) | Msg::PngScale(_)) => setting(s, m),
        Msg::SectionZoom {
            at,
            factor,
            current,
        } => section_zoom(s, s.section_view.zoom(current, at, factor)),
        Msg::SectionZoomReset => section_zoom(s, Default::default()),
        Msg::ExportFailed(e) | Msg::Notice(e) | Msg::DrawFailed(e) => {
            s.error = e;
            Update::texts()
        }
        Msg::DesignCsvFailed(e) => {
            s.design_error = e;
            Update::texts()
        }
        m @ (Msg::R2Slider(_)
        | Msg::MapDown(..)
        | Msg::MapMove(_)
        | Msg::MapUp(_)
        | Msg::MapLeave
        | Msg::Nudge { .. }
        | Msg::Zoom(..)
        | Msg::ResetView) => map_msg(s, m, now),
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
        m @ (Msg::Overlay(_)
        | Msg::Worker(..)
        | Msg::Heat(_)
        | Msg::FixedScale(_)
        | Msg::MapDrawn(_)) => overlay_msg(s, m, now),
        m @ (Msg::SectionClick(..)
        | Msg::SectionHover(_)
        | Msg::JointHover(_)
        | Msg::SectionNudge { .. }
        | Msg::JointNudge { .. }
        | Msg::PostureChange
        | Msg::AnimTick) => panel_msg(s, m, now),
        Msg::DesignRun(text) => design_run(s, text, now),
        Msg::DesignForm(form) => match form.text() {
            Ok(text) => design_run(s, text, now),
            Err(e) => design_refused(s, e),
        },
        Msg::DesignEdited(form) => design_edited(s, &form),
        Msg::DesignCancel => design_cancel(s),
        Msg::DesignWorker(k, r) => on_design_reply(s, k, r, now),
        Msg::DesignPick(k) => design_pick(s, k, now),
        Msg::DesignSort(col) => design_sort(s, col),
        Msg::DesignHover(k) => design_hover(s, k),
        Msg::DesignStep { vertical, forward } => design_step(s, vertical, forward),
        Msg::TaskDisc(d) => task_disc(s, d),
        m => path_msg(s, m, now),
    }
}

/// The path lab's messages.
fn path_msg(s: &mut PageState, msg: Msg, now: f64) -> Update {
    match msg {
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
        Msg::TourFold => {
            s.tour_folded = !s.tour_folded;
            Update::texts()
        }
        Msg::Glossary(key) => {
            s.glossary = key;
            Update::texts()
        }
        other => unreachable!("routed elsewhere: {other:?}"),
    }
}

/// The URL hash (on load, typed, the back button): the manipulator, the
/// tour step, the design study, the path and the view keys.
fn on_hash(s: &mut PageState, h: &str, now: f64) -> Update {
    // a deep link to a tour step (`#tour=N` alone) sets the step's state
    let step = crate::model::tour::from_hash(h);
    let asks_tour = h
        .trim_start_matches('#')
        .split('&')
        .any(|p| p.starts_with("tour="));
    if asks_tour && step.is_none() {
        s.error = format!(
            "the tour has steps 1 to {} (the URL asks for another)",
            crate::model::tour::STEPS.len()
        );
        if !h.contains("d3=") {
            return Update::texts();
        }
    }
    if let (Some(k), false) = (step, h.contains("d3=")) {
        return tour_step(s, Some(k), now);
    }
    s.tour = step;
    let twist = crate::model::robot_edit::Twist::from_hash(h)
        .and_then(|t| hash::parse(h).map_or(Ok(t), |m| t.robot(&m).map(|_| t)));
    let twist = crate::model::joint_stops::from_hash(h).and_then(|l| twist.map(|t| (t, l)));
    let mut u = match (hash::parse(h), twist) {
        (Ok(_), Err(e)) => {
            s.error = format!("{e} — showing the last valid robot");
            return Update::texts();
        }
        (Ok(man), Ok((t, l))) => {
            s.error.clear();
            s.twist = t;
            s.limits = l;
            select(s, man, false, now)
        }
        // no hash at all (Back to the page's first entry): the page as it
        // opens, the default manipulator
        (Err(_), _) if h.trim_start_matches('#').is_empty() => {
            s.error.clear();
            s.twist = Default::default();
            s.limits = Default::default();
            select(s, super::default_manipulator(), false, now)
        }
        (Err(e), _) => {
            s.error = format!("{e} — showing the last valid manipulator");
            Update::texts()
        }
    };
    s.axes = match crate::model::class_map::MapAxes::from_hash(h) {
        None => crate::model::class_map::MapAxes::DEFAULT,
        Some(Ok(a)) => a,
        Some(Err(e)) => {
            s.error = format!("{e} — showing the d3 × d4 map");
            crate::model::class_map::MapAxes::DEFAULT
        }
    };
    let d = design_from_hash(s, h, now);
    u.redraw = u.redraw.or(d.redraw);
    u.effects.extend(d.effects);
    let p = path_from_hash(s, h);
    u.redraw = u.redraw.or(p.redraw);
    u.effects.extend(p.effects);
    let v = view_from_hash(s, h, now);
    u.redraw = u.redraw.or(v.redraw);
    u.effects.extend(v.effects);
    u
}

/// The section's new zoom: redrawn, in the URL without a history entry
/// per wheel step or pinch move (no change: nothing).
fn section_zoom(s: &mut PageState, v: crate::model::section_view::SectionView) -> Update {
    if v.window == s.section_view.window {
        return Update::default();
    }
    s.section_view = v;
    Update {
        redraw: Redraw {
            section: true,
            texts: true,
            ..Redraw::default()
        },
        effects: vec![Effect::ReplaceHash(s.hash())],
    }
}

/// Apply (the button or Enter in a field): the fields as typed.
fn apply(s: &mut PageState, m: Msg, now: f64) -> Update {
    use crate::model::joint_stops;
    let Msg::Apply {
        d3,
        d4,
        r2,
        twist,
        limits,
    } = m
    else {
        return Update::default();
    };
    let (d3, d4, r2, limits) = (d3.as_str(), d4.as_str(), r2.as_str(), &limits);
    use crate::model::robot_edit::Twist;
    // the stops first: a box that is not one is refused whole
    let lim = match joint_stops::parse_fields(limits) {
        Ok(l) => l,
        Err(e) => {
            let u = reject(s, e);
            s.invalid = joint_stops::field_of(&s.error);
            return u;
        }
    };
    // the twists first: a robot outside the domain is refused whole
    let t = Twist::parse(&twist[0], &twist[1], &twist[2]).and_then(|t| {
        let lengths = (
            hash::parse_number("d3", d3),
            hash::parse_number("d4", d4),
            hash::parse_number("r2", r2),
        );
        if let (Ok(a), Ok(b), Ok(c)) = lengths {
            if let Ok(m) = ortho3r_core::Manipulator::new(a, b, c) {
                t.robot(&m)?;
            }
        }
        Ok(t)
    });
    let before = s.twist;
    match t {
        Ok(t) => s.twist = t,
        Err(e) => {
            let u = reject(s, e);
            s.invalid = Twist::field_of(&s.error);
            return u;
        }
    }
    let vals = (
        hash::parse_number("d3", d3),
        hash::parse_number("d4", d4),
        hash::parse_number("r2", r2),
    );
    // the field at fault is marked until a valid Apply
    let field = |e: &str| {
        ["d3", "d4", "r2"]
            .into_iter()
            .find(|f| e.starts_with(&format!("{f} ")))
    };
    let u = match vals {
        (Ok(d3), Ok(d4), Ok(r2)) => {
            // the stops go with a robot that is selected
            if ortho3r_core::Manipulator::new(d3, d4, r2).is_ok() {
                s.limits = lim;
            }
            try_select(s, d3, d4, r2, true, now)
        }
        (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => reject(s, e),
    };
    s.invalid = if s.error.is_empty() {
        None
    } else {
        // a refused robot keeps the twists shown with it (the class map
        // follows the twists)
        s.twist = before;
        field(&s.error)
    };
    u
}

/// Goes to tour step `k` (its state, its animation) or leaves the tour
/// (the state stays).
fn tour_step(s: &mut PageState, k: Option<usize>, now: f64) -> Update {
    let Some(k) = k.filter(|k| *k < crate::model::tour::STEPS.len()) else {
        s.tour = None;
        return Update {
            redraw: Redraw::TEXTS,
            effects: vec![Effect::WriteHash(s.hash())],
        };
    };
    let step = crate::model::tour::STEPS[k];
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
