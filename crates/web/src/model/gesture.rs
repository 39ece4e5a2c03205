//! Pointer gestures on a panel as plain data: presses, drags, taps and
//! two-finger pinches, from the pointer events a browser sends.
//!
//! A mouse or pen press selects at once; a touch becomes a selection only
//! once it is a tap (released where it began) or a drag (moved by at least
//! [`TOUCH_SLOP`] px) — it may still become a pinch when a second finger
//! lands. With two pointers down, their distance ratio zooms about their
//! middle once it changes by more than [`PINCH_STEP`]; the reference
//! positions move only when a zoom is applied, so a slow pinch still zooms.
//! Coordinates are client pixels; [`PixelMap`] turns them into the panel's
//! values.

use ortho3r_plot::view::View;

/// A touch that moved less than this (client px) is still a tap.
pub const TOUCH_SLOP: f64 = 6.0;
/// Relative change of the finger distance that applies a pinch zoom.
pub const PINCH_STEP: f64 = 0.02;

/// Client pixels → a panel's values: the canvas's box on screen and the
/// panel's last drawn [`View`] (canvas pixels ↔ values).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelMap {
    /// The canvas's left and top edges (client px).
    pub origin: (f64, f64),
    /// Canvas pixels per client pixel, horizontally and vertically (the
    /// device pixel ratio and any CSS scaling).
    pub scale: (f64, f64),
    /// The panel's transform in canvas pixels.
    pub view: View,
}

impl PixelMap {
    /// The value under the client point `(x, y)`, `None` outside the plot.
    pub fn value(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        self.view.to_value(
            (x - self.origin.0) * self.scale.0,
            (y - self.origin.1) * self.scale.1,
        )
    }

    /// The horizontal value span of `px` client pixels (a pick radius).
    pub fn span(&self, px: f64) -> f64 {
        let (w, _) = self.view.size();
        (self.view.x.1 - self.view.x.0).abs() / w as f64 * px * self.scale.0
    }
}

/// What a pointer did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Pressed.
    Down,
    /// Moved (pressed or not).
    Move,
    /// Released.
    Up,
    /// The browser took the pointer away (a scroll, a lost capture).
    Cancel,
    /// Left the panel.
    Leave,
}

/// One pointer event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointerInput {
    /// What happened.
    pub phase: Phase,
    /// The pointer's id (a finger, the mouse).
    pub id: i32,
    /// Client position, px.
    pub x: f64,
    /// Client position, px.
    pub y: f64,
    /// A finger (else a mouse or a pen).
    pub touch: bool,
}

/// What a gesture means for the panel, in client pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GestureOut {
    /// Select here (a press, a tap, the start of a drag).
    Press(f64, f64),
    /// The pointer is here (a drag goes on, or a hover).
    Move(f64, f64),
    /// Released here.
    Release(f64, f64),
    /// Zoom by `factor` (< 1 zooms in) about the client point `mid`.
    Pinch {
        /// The zoom factor, in `[0.5, 2]`.
        factor: f64,
        /// The fingers' middle.
        mid: (f64, f64),
    },
    /// The pointer left the panel.
    Leave,
}

/// The pointers down on a panel and a touch not yet a tap, drag or pinch.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Gesture {
    /// Pointers down `(id, x, y)`; for a pinch, the positions of the last
    /// applied zoom.
    pointers: Vec<(i32, f64, f64)>,
    /// Where a single touch began, until it is a tap or a drag.
    touch_start: Option<(f64, f64)>,
}

impl Gesture {
    /// Pointers down.
    pub fn pointers(&self) -> usize {
        self.pointers.len()
    }

    /// Feeds one pointer event; returns what it means, in order.
    pub fn step(&mut self, p: PointerInput) -> Vec<GestureOut> {
        match p.phase {
            Phase::Down => self.down(p),
            Phase::Move => self.moved(p),
            Phase::Up => self.up(p),
            Phase::Cancel => {
                self.pointers.retain(|q| q.0 != p.id);
                self.touch_start = None;
                vec![]
            }
            Phase::Leave => vec![GestureOut::Leave],
        }
    }

    fn down(&mut self, p: PointerInput) -> Vec<GestureOut> {
        self.pointers.retain(|q| q.0 != p.id);
        self.pointers.push((p.id, p.x, p.y));
        match self.pointers.len() {
            // a finger selects only once it is a tap or a drag
            1 if p.touch => {
                self.touch_start = Some((p.x, p.y));
                vec![]
            }
            1 => vec![GestureOut::Press(p.x, p.y)],
            // a second finger starts a pinch, not a selection
            _ => {
                self.touch_start = None;
                vec![]
            }
        }
    }

    fn moved(&mut self, p: PointerInput) -> Vec<GestureOut> {
        if self.pointers.len() == 2 && self.pointers.iter().any(|q| q.0 == p.id) {
            let mut moved = self.pointers.clone();
            for q in moved.iter_mut().filter(|q| q.0 == p.id) {
                (q.1, q.2) = (p.x, p.y);
            }
            let d = |v: &[(i32, f64, f64)]| (v[0].1 - v[1].1).hypot(v[0].2 - v[1].2);
            let factor = d(&self.pointers) / d(&moved).max(1.0);
            if (factor - 1.0).abs() <= PINCH_STEP {
                return vec![];
            }
            let mid = (
                0.5 * (moved[0].1 + moved[1].1),
                0.5 * (moved[0].2 + moved[1].2),
            );
            self.pointers = moved;
            return vec![GestureOut::Pinch {
                factor: factor.clamp(0.5, 2.0),
                mid,
            }];
        }
        let mut out = Vec::new();
        if let Some((sx, sy)) = self.touch_start {
            if (p.x - sx).hypot(p.y - sy) < TOUCH_SLOP {
                return out;
            }
            // a drag begins where the finger touched
            self.touch_start = None;
            out.push(GestureOut::Press(sx, sy));
        }
        out.push(GestureOut::Move(p.x, p.y));
        out
    }

    fn up(&mut self, p: PointerInput) -> Vec<GestureOut> {
        let before = self.pointers.len();
        self.pointers.retain(|q| q.0 != p.id);
        if before >= 2 {
            return vec![]; // the end of a pinch
        }
        let mut out = Vec::new();
        // a tap selects where it touched
        if let Some((sx, sy)) = self.touch_start.take() {
            out.push(GestureOut::Press(sx, sy));
        }
        out.push(GestureOut::Release(p.x, p.y));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(phase: Phase, id: i32, x: f64, y: f64, touch: bool) -> PointerInput {
        PointerInput {
            phase,
            id,
            x,
            y,
            touch,
        }
    }

    #[test]
    fn a_mouse_press_selects_at_once_and_drags() {
        let mut g = Gesture::default();
        assert_eq!(
            g.step(ev(Phase::Down, 1, 10.0, 20.0, false)),
            vec![GestureOut::Press(10.0, 20.0)]
        );
        assert_eq!(
            g.step(ev(Phase::Move, 1, 11.0, 20.0, false)),
            vec![GestureOut::Move(11.0, 20.0)]
        );
        assert_eq!(
            g.step(ev(Phase::Up, 1, 12.0, 20.0, false)),
            vec![GestureOut::Release(12.0, 20.0)]
        );
        assert_eq!(g.pointers(), 0);
    }

    #[test]
    fn a_tap_selects_where_it_touched_and_a_small_wobble_is_still_a_tap() {
        let mut g = Gesture::default();
        assert!(g.step(ev(Phase::Down, 7, 100.0, 100.0, true)).is_empty());
        // moved by less than the slop: nothing yet
        assert!(g.step(ev(Phase::Move, 7, 103.0, 102.0, true)).is_empty());
        assert_eq!(
            g.step(ev(Phase::Up, 7, 103.0, 102.0, true)),
            vec![
                GestureOut::Press(100.0, 100.0),
                GestureOut::Release(103.0, 102.0)
            ]
        );
    }

    #[test]
    fn a_touch_that_moves_is_a_drag_from_where_it_began() {
        let mut g = Gesture::default();
        g.step(ev(Phase::Down, 7, 100.0, 100.0, true));
        assert_eq!(
            g.step(ev(Phase::Move, 7, 110.0, 100.0, true)),
            vec![
                GestureOut::Press(100.0, 100.0),
                GestureOut::Move(110.0, 100.0)
            ]
        );
        assert_eq!(
            g.step(ev(Phase::Move, 7, 120.0, 100.0, true)),
            vec![GestureOut::Move(120.0, 100.0)]
        );
        assert_eq!(
            g.step(ev(Phase::Up, 7, 120.0, 100.0, true)),
            vec![GestureOut::Release(120.0, 100.0)]
        );
    }

    #[test]
    fn two_fingers_pinch_about_their_middle_and_select_nothing() {
        let mut g = Gesture::default();
        assert!(g.step(ev(Phase::Down, 11, 80.0, 50.0, true)).is_empty());
        assert!(g.step(ev(Phase::Down, 12, 120.0, 50.0, true)).is_empty());
        // spreading by 1 px of 40: below the step, no zoom
        assert!(g.step(ev(Phase::Move, 11, 79.5, 50.0, true)).is_empty());
        // spread to 60 px: zoom in by 40/60 about the middle
        let out = g.step(ev(Phase::Move, 11, 60.0, 50.0, true));
        let [GestureOut::Pinch { factor, mid }] = out[..] else {
            panic!("{out:?}")
        };
        assert!((factor - 40.0 / 60.0).abs() < 1e-12);
        assert_eq!(mid, (90.0, 50.0));
        // the reference moved: the same position again is no zoom
        assert!(g.step(ev(Phase::Move, 11, 60.0, 50.0, true)).is_empty());
        // lifting the fingers ends the pinch without a selection
        assert!(g.step(ev(Phase::Up, 11, 60.0, 50.0, true)).is_empty());
        assert_eq!(
            g.step(ev(Phase::Up, 12, 120.0, 50.0, true)),
            vec![GestureOut::Release(120.0, 50.0)]
        );
    }

    #[test]
    fn a_huge_pinch_is_capped_and_a_cancel_forgets_the_touch() {
        let mut g = Gesture::default();
        g.step(ev(Phase::Down, 1, 100.0, 100.0, true));
        g.step(ev(Phase::Down, 2, 101.0, 100.0, true));
        let out = g.step(ev(Phase::Move, 2, 400.0, 100.0, true));
        assert!(matches!(out[..], [GestureOut::Pinch { factor, .. }] if factor == 0.5));
        g.step(ev(Phase::Cancel, 1, 0.0, 0.0, true));
        g.step(ev(Phase::Cancel, 2, 0.0, 0.0, true));
        assert_eq!(g.pointers(), 0);
        // a cancelled touch is no tap
        g.step(ev(Phase::Down, 3, 10.0, 10.0, true));
        g.step(ev(Phase::Cancel, 3, 10.0, 10.0, true));
        assert_eq!(
            g.step(ev(Phase::Up, 3, 10.0, 10.0, true)),
            vec![GestureOut::Release(10.0, 10.0)]
        );
    }

    #[test]
    fn client_pixels_become_values_through_the_canvas_box() {
        let view = View {
            x: (0.0, 5.0),
            y: (0.0, 5.0),
            px: (50, 550),
            py: (10, 510),
        };
        // a canvas drawn at 2 device px per CSS px, placed at (100, 200)
        let m = PixelMap {
            origin: (100.0, 200.0),
            scale: (2.0, 2.0),
            view,
        };
        let (d3, d4) = m.value(100.0 + 25.0 + 125.0, 200.0 + 5.0 + 125.0).unwrap();
        assert!((d3 - 2.5).abs() < 1e-12 && (d4 - 2.5).abs() < 1e-12);
        assert!(m.value(100.0, 200.0).is_none(), "outside the plot area");
        assert!((m.span(8.0) - 8.0 * 2.0 * 5.0 / 500.0).abs() < 1e-12);
    }
}
