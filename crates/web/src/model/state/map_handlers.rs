//! The parameter map's messages: presses, drags, nudges, zooms, the r2
//! slider, and the view keys of a hash.

use super::class_handlers::{self, hover_text, select_at};
use super::handlers::*;
use super::overlay_handlers::restart_overlay;
use super::select::try_select;
use super::*;

/// Routes a map message.
pub(super) fn map_msg(s: &mut PageState, msg: Msg, now: f64) -> Update {
    match msg {
        Msg::R2Slider(v) => match hash::parse_number("r2", &v) {
            Ok(r2) => {
                let m = s.man();
                let u = try_select(s, m.d3(), m.d4(), r2, true, now);
                step_hash(s, u, now)
            }
            Err(e) => reject(s, e),
        },
        Msg::MapDown(x, y) if s.shows_classes() => {
            s.dragging = true;
            s.drag_moved = false;
            // the class under a press (a tap's only read-out on a phone)
            s.hover[0] = hover_text(s, x, y);
            select_at(s, x, y, false, now)
        }
        Msg::MapMove(p) if s.shows_classes() => {
            s.hover[0] = p.map(|(x, y)| hover_text(s, x, y)).unwrap_or_default();
            let mut u = Update::texts();
            if let (true, Some((x, y))) = (s.dragging, p) {
                s.drag_moved = true;
                let sel = select_at(s, x, y, false, now);
                u.redraw = u.redraw.or(sel.redraw);
                u.effects.extend(sel.effects);
            }
            u
        }
        Msg::MapUp(p) if s.shows_classes() => {
            let moved = std::mem::take(&mut s.drag_moved);
            s.dragging = false;
            match p.filter(|_| moved) {
                Some((x, y)) => select_at(s, x, y, true, now),
                None => write_hash(s),
            }
        }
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
        m @ (Msg::Nudge { .. } | Msg::Zoom(..) | Msg::ResetView) => view_msg(s, m, now),
        other => unreachable!("not a map message: {other:?}"),
    }
}

/// The map's view: nudges of the selection, zooms, the default window.
fn view_msg(s: &mut PageState, msg: Msg, now: f64) -> Update {
    if s.shows_classes() {
        return match msg {
            Msg::Nudge { dx, dy, big } => {
                let u = class_handlers::nudge(s, dx, dy, big, now);
                // the keyboard has no hover: the read-out is the selection's
                let (a, p) = (s.axes, s.robot_params());
                s.hover[0] = hover_text(s, p.get(a.x.param), p.get(a.y.param));
                step_hash(s, u, now)
            }
            Msg::Zoom(cx, cy, f) => class_handlers::zoom(s, cx, cy, f, now),
            _ => update(s, Msg::MapAxesDefault, now),
        };
    }
    match msg {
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
            // the keyboard has no hover: the read-out is the selection's
            let m = s.man();
            hover_map(s, Some((m.d3(), m.d4())));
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
        other => unreachable!("not a view message: {other:?}"),
    }
}

/// The view keys of a hash (overlay, window, heat map, clicked point):
/// applied when they differ from the page's, so our own hash coming back
/// changes nothing.
pub(super) fn view_from_hash(s: &mut PageState, h: &str, now: f64) -> Update {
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
    // the section's zoom (a window of this manipulator's workspace)
    // (the whole view's ρ span as drawn, else the plot's unwidened range)
    let whole = match s.section_view.whole_span {
        w if w > 0.0 => w,
        _ => 1.08 * s.man().rho_max(),
    };
    let sw = crate::model::section_view::from_hash(h, whole);
    if sw != s.section_view.window {
        s.section_view = crate::model::section_view::SectionView {
            window: sw,
            whole_span: whole,
        };
        u.redraw.section = true;
    }
    let picked = s.picked.as_ref().map(|p| p.point);
    if k.pick != picked {
        match k.pick {
            Some((rho, z)) => {
                let solved = match &s.general {
                    Some(g) => ortho3r_core::general::ik::solve(&g.robot, [rho, 0.0, z]),
                    None => ik::solve(&s.sel.man, [rho, 0.0, z]),
                };
                if let Ok(solutions) = solved {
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
