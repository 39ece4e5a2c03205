//! Selecting a manipulator: validated, analysed, shown everywhere; a new
//! r2 restarts the overlay.

use super::handlers::{reject, stop_anim, write_hash};
use super::overlay_handlers::restart_overlay;
use super::*;
use crate::model::path_lab::LabRobot;
use ortho3r_core::limits::Limits;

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
    let shown = s.general.as_ref().map(|g| g.twist);
    let wanted = (!s.twist.is_family()).then_some(s.twist);
    let stops_shown = s.stops.as_ref().map_or(Limits::NONE, |t| t.limits);
    if s.sel.man == man && shown == wanted && stops_shown == s.limits {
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
    if s.sel.man != man {
        s.sel = Selection::compute(man);
    }
    // the twists were validated with these lengths (Apply, the URL) or
    // keep a valid robot (the map moves the lengths: a refusal keeps the
    // family's answer and says so)
    s.general = match wanted {
        None => None,
        Some(t) => match crate::model::robot_edit::General::compute(t, &man) {
            Ok(g) => Some(g),
            Err(e) => {
                s.error = e;
                s.twist = Default::default();
                None
            }
        },
    };
    s.stops = stops_of(s);
    // a study of other stops no longer answers for this robot
    let restale = !s.design_stale
        && s.design
            .as_ref()
            .is_some_and(|d| d.search.query.limits != s.limits);
    s.design_stale |= restale;
    // a new workspace: the section shows all of it
    s.section_view = Default::default();
    // a message about the path belongs to the manipulator it was said of
    s.lab.message.clear();
    s.lab.limits = s.limits;
    if let Err(e) = s
        .lab
        .retrack(LabRobot::of(&s.sel.analysis, s.general.as_ref()))
    {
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
            front: restale,
            ..Redraw::ALL
        },
        effects,
    }
}

/// What the stops do to the selected robot (none without stops).
fn stops_of(s: &PageState) -> Option<crate::model::joint_stops::Stops> {
    if s.limits.is_none() {
        return None;
    }
    let (robot, cuspidal) = match &s.general {
        Some(g) => (g.robot, g.scene.geometry.cuspidal),
        None => (
            ortho3r_core::Robot::family(&s.sel.man),
            s.sel.geometry.cusps > 0,
        ),
    };
    Some(crate::model::joint_stops::Stops::compute(
        &robot, s.limits, cuspidal,
    ))
}
