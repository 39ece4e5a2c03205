//! The path lab's messages (the bodies of [`super::update`]).

use super::handlers::{stop_anim, write_hash};
use super::*;
use crate::model::path_lab::LabRobot;
use crate::model::path_lab::{parse_points, MAX_VERTICES};
use ortho3r_core::path::Preset;

/// A point with the page's 4 decimals (the URL's).
fn r4(p: [f64; 2]) -> [f64; 2] {
    [(p[0] * 1e4).round() / 1e4, (p[1] * 1e4).round() / 1e4]
}

/// Redraws the lab's panels; with `hash`, writes the URL.
fn lab_update(s: &PageState, hash: bool) -> Update {
    Update {
        redraw: Redraw::LAB,
        effects: if hash {
            vec![Effect::WriteHash(s.hash())]
        } else {
            vec![]
        },
    }
}

/// Retracks after an edit; a bad path becomes the lab's message.
fn retrack(s: &mut PageState) {
    s.lab.message.clear();
    if let Err(e) = s
        .lab
        .retrack(LabRobot::of(&s.sel.analysis, s.general.as_ref()))
    {
        s.lab.message = e;
    }
}

/// Any edit stops an animation and forgets a clicked point.
fn edit(s: &mut PageState) -> Vec<Effect> {
    // a new path: the lab chooses its posture again
    s.lab.pinned = false;
    s.picked = None;
    s.posture_pair.clear();
    stop_anim(s)
}

pub(super) fn path_draw(s: &mut PageState, on: bool) -> Update {
    s.lab.drawing = on;
    if on && s.lab.finished && s.lab.poly.vertices.is_empty() {
        s.lab.finished = false;
    }
    s.lab.message = if on && s.lab.poly.vertices.is_empty() {
        "click on the section to add points; double-click to end (on the first point: close the loop)".into()
    } else {
        String::new()
    };
    Update::texts()
}

pub(super) fn path_press(s: &mut PageState, rho: f64, z: f64, tol: f64) -> Update {
    if !s.lab.drawing {
        return Update::default();
    }
    if let Some(k) = s.lab.vertex_near(rho, z, tol) {
        s.lab.drag = Some(k);
        s.lab.last_press_added = false;
        return Update::default();
    }
    if s.lab.finished {
        s.lab.message = "the path is finished: drag its points, or Clear to draw another".into();
        return Update::texts();
    }
    if s.lab.poly.vertices.len() >= MAX_VERTICES {
        s.lab.message = format!("at most {MAX_VERTICES} points");
        return Update::texts();
    }
    let mut effects = edit(s);
    s.lab.last_press_added = true;
    s.lab.poly.vertices.push(r4([rho.max(0.0), z]));
    s.lab.drag = Some(s.lab.poly.vertices.len() - 1);
    retrack(s);
    let mut u = lab_update(s, false);
    u.effects.append(&mut effects);
    u
}

pub(super) fn path_drag(s: &mut PageState, rho: f64, z: f64) -> Update {
    let Some(k) = s.lab.drag else {
        return Update::default();
    };
    let Some(v) = s.lab.poly.vertices.get_mut(k) else {
        return Update::default();
    };
    let p = r4([rho.max(0.0), z]);
    if *v == p {
        return Update::default();
    }
    *v = p;
    let mut effects = edit(s);
    retrack(s);
    let mut u = lab_update(s, false);
    u.effects.append(&mut effects);
    u
}

pub(super) fn path_release(s: &mut PageState) -> Update {
    if s.lab.drag.take().is_some() && s.lab.poly.vertices.len() >= 2 {
        write_hash(s)
    } else {
        Update::default()
    }
}

pub(super) fn path_end(s: &mut PageState, rho: f64, z: f64, tol: f64) -> Update {
    // a double-click presses twice on one point: the second press picked
    // the vertex the first one placed (quick clicks at two places are not
    // a double-click)
    if !s.lab.drawing || s.lab.finished || s.lab.last_press_added {
        return Update::default();
    }
    let v = &mut s.lab.poly.vertices;
    // a double-click on the first point closes the loop (its presses
    // picked that vertex, they added none)
    let on_first = v.len() >= 3 && (v[0][0] - rho).hypot(v[0][1] - z) <= tol;
    if on_first {
        s.lab.poly.closed = true;
    }
    s.lab.finished = true;
    s.lab.drag = None;
    if s.lab.poly.vertices.len() < 2 {
        s.lab.message = "a path needs at least 2 points".into();
        return Update::texts();
    }
    let mut effects = edit(s);
    retrack(s);
    let mut u = lab_update(s, true);
    u.effects.append(&mut effects);
    u
}

pub(super) fn path_closed(s: &mut PageState, closed: bool) -> Update {
    if s.lab.poly.closed == closed {
        return Update::default();
    }
    s.lab.poly.closed = closed;
    let mut effects = edit(s);
    retrack(s);
    let mut u = lab_update(s, s.lab.poly.vertices.len() >= 2);
    u.effects.append(&mut effects);
    u
}

pub(super) fn path_preset(s: &mut PageState, name: &str) -> Update {
    let Some(p) = Preset::from_name(name) else {
        s.lab.message = format!("unknown preset \"{name}\"");
        return Update::texts();
    };
    let mut effects = edit(s);
    match s
        .lab
        .set_preset(LabRobot::of(&s.sel.analysis, s.general.as_ref()), p)
    {
        Ok(()) => {
            s.lab.message.clear();
            let mut u = lab_update(s, true);
            u.effects.append(&mut effects);
            u
        }
        Err(e) => {
            s.lab.message = format!("{e}: no such preset here — keeping the last path");
            Update::texts()
        }
    }
}

pub(super) fn path_text(s: &mut PageState, text: &str, closed: bool) -> Update {
    match parse_points(text) {
        Ok(p) if p.len() >= 2 => {
            let mut effects = edit(s);
            s.lab.poly.vertices = p;
            s.lab.poly.closed = closed;
            s.lab.finished = true;
            s.lab.drag = None;
            retrack(s);
            let mut u = lab_update(s, true);
            u.effects.append(&mut effects);
            u
        }
        Ok(p) => {
            s.lab.message = format!(
                "a path needs at least 2 points (got {}) — keeping the last path",
                p.len()
            );
            Update::texts()
        }
        Err(e) => {
            s.lab.message = format!("{e} — keeping the last path");
            Update::texts()
        }
    }
}

pub(super) fn path_clear(s: &mut PageState) -> Update {
    let mut effects = edit(s);
    let drawing = s.lab.drawing;
    let compared = s.lab.compared_from;
    s.lab = crate::model::path_lab::PathLab {
        drawing,
        compared_from: compared,
        ..Default::default()
    };
    let mut u = lab_update(s, true);
    u.effects.append(&mut effects);
    u
}

pub(super) fn path_posture(s: &mut PageState, k: usize) -> Update {
    let n = s.lab.tracked.as_ref().map_or(0, |(_, t)| t.branches.len());
    if k >= n || (k == s.lab.chosen && s.lab.pinned) {
        return Update::default();
    }
    s.lab.chosen = k;
    s.lab.pinned = true;
    let mut effects = stop_anim(s);
    let mut u = lab_update(s, true);
    u.effects.append(&mut effects);
    u
}

pub(super) fn path_animate(s: &mut PageState) -> Update {
    let Some((_, t)) = &s.lab.tracked else {
        s.lab.message = "draw a path or pick a preset first".into();
        return Update::texts();
    };
    let Some(b) = t.branches.get(s.lab.chosen) else {
        return Update::default();
    };
    let path = b.trace.clone();
    let caption = crate::model::path_lab::animation_caption(t, b.branch, false);
    let branch = b.branch;
    // (not an edit of the path: the chosen posture stays pinned)
    let mut effects = stop_anim(s);
    s.picked = None;
    s.posture_pair.clear();
    s.lab.animated = Some(branch);
    let trajectory = LabRobot::of(&s.sel.analysis, s.general.as_ref()).trajectory(&path);
    s.anim = Some(Anim {
        path,
        trajectory,
        frame: 0,
        caption: Some(caption),
    });
    effects.push(Effect::StartTimer);
    Update {
        redraw: Redraw::LAB,
        effects,
    }
}

/// The lab's part of a URL hash: sets the path it names, clears the path
/// when it names none.
pub(super) fn path_from_hash(s: &mut PageState, h: &str) -> Update {
    match crate::model::path_lab::from_hash(h) {
        None => {
            if s.lab.poly.vertices.is_empty() {
                return Update::default();
            }
            let mut effects = edit(s);
            let drawing = s.lab.drawing;
            s.lab = crate::model::path_lab::PathLab {
                drawing,
                ..Default::default()
            };
            let mut u = lab_update(s, false);
            u.effects.append(&mut effects);
            u
        }
        Some(Ok((pts, closed, k))) => {
            // our own hash coming back (its numbers have 4 decimals): no change
            let ours = crate::model::path_lab::from_hash(&s.lab.hash()).and_then(Result::ok);
            if ours == Some((pts.clone(), closed, k)) {
                return Update::default();
            }
            let mut effects = edit(s);
            s.lab.poly.vertices = pts;
            s.lab.poly.closed = closed;
            s.lab.finished = true;
            s.lab.chosen = k.unwrap_or(0);
            s.lab.pinned = k.is_some();
            retrack(s);
            let mut u = lab_update(s, false);
            u.effects.append(&mut effects);
            u
        }
        Some(Err(e)) => {
            s.lab.message = format!("{e} — keeping the last path");
            Update::texts()
        }
    }
}
