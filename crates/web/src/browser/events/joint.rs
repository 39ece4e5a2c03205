//! The joint space: hovers and the arrow keys' read-out cursor.

use super::{arrows, listen, pointer_input, target, value_at};
use crate::browser::app::{dispatch, Shared};
use crate::model::gesture::Phase;
use crate::model::panels::Panel;
use crate::model::state::Msg;

/// The joint space's listeners.
pub fn attach(app: &Shared) {
    let Some(t) = target(app, Panel::Joint) else {
        return;
    };
    listen(app, &t, "pointermove", true, |app, e| {
        let Some(p) = pointer_input(e, Phase::Move) else {
            return;
        };
        // the panel's axes are in degrees
        let v =
            value_at(app, Panel::Joint, p.x, p.y).map(|(a, b)| (a.to_radians(), b.to_radians()));
        dispatch(app, Msg::JointHover(v));
    });
    listen(app, &t, "pointerleave", true, |app, _| {
        dispatch(app, Msg::JointHover(None))
    });
    listen(app, &t, "keydown", false, |app, e| {
        let Some((dx, dy, big)) = arrows(e) else {
            return;
        };
        e.prevent_default();
        dispatch(app, Msg::JointNudge { dx, dy, big });
    });
}
