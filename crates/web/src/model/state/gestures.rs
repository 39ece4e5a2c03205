//! Pointer events on the map and the section, through the page's
//! [`Gesture`] machine and the panels' [`PixelMap`]s, become the messages
//! of a press, a drag, a pinch, a task disc placed or a path vertex moved.

use super::*;
use crate::model::gesture::{GestureOut, Phase, PixelMap, PointerInput};

/// Pick radius of a path vertex on the section, client px.
const VERTEX_PICK_PX: f64 = 8.0;

/// Runs `msgs` through [`update`] in order; one update of them all.
fn all(s: &mut PageState, msgs: Vec<Msg>, now: f64) -> Update {
    let mut u = Update::default();
    for m in msgs {
        let v = update(s, m, now);
        u.redraw = u.redraw.or(v.redraw);
        u.effects.extend(v.effects);
    }
    u
}

/// A pointer event on the map: a press selects, a drag moves the
/// selection, two fingers zoom about their middle.
pub(super) fn map_pointer(s: &mut PageState, p: PointerInput, map: PixelMap, now: f64) -> Update {
    // a finger lifted off a class map keeps the read-out of what it tapped
    // (a touch screen has no hover)
    let keep_readout = p.touch && s.shows_classes() && !s.dragging;
    let msgs = s
        .map_gesture
        .step(p)
        .into_iter()
        .filter_map(|g| match g {
            GestureOut::Press(x, y) => map.value(x, y).map(|(a, b)| Msg::MapDown(a, b)),
            GestureOut::Move(x, y) => Some(Msg::MapMove(map.value(x, y))),
            GestureOut::Release(x, y) => Some(Msg::MapUp(map.value(x, y))),
            GestureOut::Pinch { factor, mid } => map
                .value(mid.0, mid.1)
                .map(|(cx, cy)| Msg::Zoom(cx, cy, factor)),
            GestureOut::Leave if keep_readout => None,
            GestureOut::Leave => Some(Msg::MapLeave),
        })
        .collect();
    all(s, msgs, now)
}

/// A pointer event on the section: with the path lab drawing, a press
/// adds or picks a vertex and a drag moves it; with the task disc being
/// placed, a press sets its centre and a drag its radius; otherwise a move
/// is a hover.
pub(super) fn section_pointer(
    s: &mut PageState,
    p: PointerInput,
    map: PixelMap,
    now: f64,
) -> Update {
    // two fingers zoom the section about their middle
    let current = (map.view.x, map.view.y);
    let pinch: Vec<Msg> = s
        .section_gesture
        .step(p)
        .into_iter()
        .filter_map(|g| match g {
            GestureOut::Pinch { factor, mid } => {
                map.value(mid.0, mid.1).map(|at| Msg::SectionZoom {
                    at: Some(at),
                    factor,
                    current,
                })
            }
            _ => None,
        })
        .collect();
    if !pinch.is_empty() {
        return all(s, pinch, now);
    }
    // while two fingers are down they zoom: nothing else (no path vertex,
    // no task disc) follows them
    if s.section_gesture.pointers() >= 2 {
        return Update::default();
    }
    let v = map.value(p.x, p.y);
    let msg = match p.phase {
        Phase::Down => section_press(s, v, map.span(VERTEX_PICK_PX)),
        Phase::Move => section_move(s, v),
        Phase::Up | Phase::Cancel => {
            s.task_anchor = None;
            s.lab.drag.is_some().then_some(Msg::PathRelease)
        }
        Phase::Leave => Some(Msg::SectionHover(None)),
    };
    match msg {
        Some(m) => update(s, m, now),
        None => Update::default(),
    }
}

fn section_press(s: &mut PageState, v: Option<(f64, f64)>, tol: f64) -> Option<Msg> {
    let (rho, z) = v?;
    if s.placing_task {
        s.task_anchor = Some((rho, z));
        let r = s.task_disc().map(|d| d.2).unwrap_or(0.1);
        return Some(Msg::TaskDisc(Some((rho, z, r))));
    }
    if s.lab.drawing {
        let tol = if tol > 0.0 { tol } else { 0.05 };
        return Some(Msg::PathPress { rho, z, tol });
    }
    None
}

fn section_move(s: &mut PageState, v: Option<(f64, f64)>) -> Option<Msg> {
    if s.lab.drag.is_some() {
        return v.map(|(rho, z)| Msg::PathDrag(rho, z));
    }
    if let (Some((rho, z)), Some((a, b))) = (s.task_anchor, v) {
        let r = (a - rho).hypot(b - z);
        return (r > 1e-3).then_some(Msg::TaskDisc(Some((rho, z, r))));
    }
    Some(Msg::SectionHover(v))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ortho3r_plot::view::View;

    /// The default map window on a 500-px plot at (100, 100) on screen.
    fn map() -> PixelMap {
        PixelMap {
            origin: (100.0, 100.0),
            scale: (1.0, 1.0),
            view: View {
                x: (0.0, 5.0),
                y: (0.0, 5.0),
                px: (0, 500),
                py: (0, 500),
            },
        }
    }

    fn at(phase: Phase, id: i32, d3: f64, d4: f64, touch: bool) -> PointerInput {
        PointerInput {
            phase,
            id,
            x: 100.0 + d3 * 100.0,
            y: 100.0 + (5.0 - d4) * 100.0,
            touch,
        }
    }

    fn send(s: &mut PageState, p: PointerInput) -> Update {
        update(
            s,
            Msg::MapPointer {
                input: p,
                map: map(),
            },
            0.0,
        )
    }

    #[test]
    fn a_tap_on_the_map_selects_where_it_touched() {
        let mut s = PageState::new(2);
        assert_eq!(
            send(&mut s, at(Phase::Down, 1, 3.0, 1.7, true)),
            Update::default()
        );
        assert_eq!(s.man().d3(), 2.0, "nothing yet: it may become a pinch");
        let u = send(&mut s, at(Phase::Up, 1, 3.0, 1.7, true));
        assert_eq!((s.man().d3(), s.man().d4()), (3.0, 1.7));
        assert!(u.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
    }

    #[test]
    fn a_pinch_zooms_the_map_and_selects_nothing() {
        let mut s = PageState::new(2);
        send(&mut s, at(Phase::Down, 1, 2.4, 2.5, true));
        send(&mut s, at(Phase::Down, 2, 2.6, 2.5, true));
        let u = send(&mut s, at(Phase::Move, 2, 2.9, 2.5, true));
        assert!(u.redraw.map, "zoomed");
        let span = s.window.d3.1 - s.window.d3.0;
        // 20 px spread to 50 px: 0.4, capped at a halving per step
        assert!((span - 2.5).abs() < 1e-9, "zoomed in: {span}");
        send(&mut s, at(Phase::Up, 1, 2.4, 2.5, true));
        send(&mut s, at(Phase::Up, 2, 2.9, 2.5, true));
        assert_eq!((s.man().d3(), s.man().d4()), (2.0, 1.5), "no selection");
    }

    #[test]
    fn a_mouse_drag_moves_the_selection_and_writes_the_hash_once_released() {
        let mut s = PageState::new(2);
        send(&mut s, at(Phase::Down, 1, 1.0, 1.0, false));
        assert_eq!(s.man().d3(), 1.0);
        send(&mut s, at(Phase::Move, 1, 1.5, 1.2, false));
        assert_eq!((s.man().d3(), s.man().d4()), (1.5, 1.2));
        let u = send(&mut s, at(Phase::Up, 1, 1.6, 1.2, false));
        assert_eq!(s.man().d3(), 1.6);
        assert!(u.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
    }

    #[test]
    fn on_the_section_a_press_places_the_task_disc_and_a_drag_sizes_it() {
        let mut s = PageState::new(2);
        let sec = PixelMap {
            origin: (0.0, 0.0),
            scale: (1.0, 1.0),
            view: View {
                x: (0.0, 5.0),
                y: (-5.0, 5.0),
                px: (0, 500),
                py: (0, 1000),
            },
        };
        let ev = |phase, rho: f64, z: f64| PointerInput {
            phase,
            id: 1,
            x: rho * 100.0,
            y: (5.0 - z) * 100.0,
            touch: false,
        };
        // not placing: a move is a hover
        update(
            &mut s,
            Msg::SectionPointer {
                input: ev(Phase::Move, 2.2, 0.3),
                map: sec,
            },
            0.0,
        );
        assert!(s.hover[1].contains("ρ = 2.200"), "{}", s.hover[1]);
        update(&mut s, Msg::PlaceTask(true), 0.0);
        update(
            &mut s,
            Msg::SectionPointer {
                input: ev(Phase::Down, 2.0, 0.0),
                map: sec,
            },
            0.0,
        );
        update(
            &mut s,
            Msg::SectionPointer {
                input: ev(Phase::Move, 2.3, 0.4),
                map: sec,
            },
            0.0,
        );
        let d = s.task_disc().expect("a disc");
        assert!(
            (d.0 - 2.0).abs() < 1e-9 && (d.2 - 0.5).abs() < 1e-9,
            "{d:?}"
        );
        update(
            &mut s,
            Msg::SectionPointer {
                input: ev(Phase::Up, 2.3, 0.4),
                map: sec,
            },
            0.0,
        );
        assert_eq!(s.task_anchor, None);
    }
}
