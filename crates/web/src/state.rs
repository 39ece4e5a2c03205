//! The page as plain data: [`PageState`], every event as a [`Msg`], and
//! [`update`], which changes the state and says which panels to redraw and
//! which effects to run (write the URL hash, post worker jobs, start or
//! stop the animation timer). No DOM here: it is unit-tested natively.

use crate::hash;
use crate::overlay::{Job, Overlay, Reply};
use crate::selection::Selection;
use ortho3r_core::ik::{self, IkSolutions};
use ortho3r_core::kinematics::Joints;
use ortho3r_core::maps::{Grid, MapIndex};
use ortho3r_core::posture::{posture_change_in, section_trajectory, NoPostureChange};
use ortho3r_core::Manipulator;
use ortho3r_plot::view::Window;

/// The manipulator shown when the hash is missing or rejected.
pub fn default_manipulator() -> Manipulator {
    let (a, b, c) = hash::DEFAULT;
    Manipulator::new(a, b, c).expect("the default manipulator is valid")
}

/// A clicked section point and its inverse solutions.
#[derive(Debug, Clone)]
pub struct Picked {
    /// `(ρ, z)`.
    pub point: (f64, f64),
    /// Every inverse solution.
    pub solutions: IkSolutions,
}

/// A running posture-change animation.
#[derive(Debug, Clone)]
pub struct Anim {
    /// The joint path.
    pub path: Vec<Joints>,
    /// The end point's section trajectory, one point per path point.
    pub trajectory: Vec<[f64; 2]>,
    /// The frame shown.
    pub frame: usize,
}

impl Anim {
    fn last(&self) -> usize {
        self.path.len().saturating_sub(1)
    }
}

/// Everything the page shows.
#[derive(Debug, Clone)]
pub struct PageState {
    /// The selected manipulator and its analysis.
    pub sel: Selection,
    /// The visible window of the parameter plane.
    pub window: Window,
    /// The overlay chosen (None: topology colours).
    pub overlay_choice: Option<MapIndex>,
    /// The overlay being computed or computed.
    pub overlay: Option<Overlay>,
    /// Generation of the overlay (bumped on every restart).
    pub gen: u32,
    /// Number of web workers.
    pub workers: usize,
    /// When the map was last redrawn for overlay progress (ms).
    pub last_overlay_draw: f64,
    /// K⁻¹ heat map in joint space.
    pub heat: bool,
    /// A clicked section point.
    pub picked: Option<Picked>,
    /// The final postures of a finished posture change (shown until the
    /// next click).
    pub posture_pair: Vec<Joints>,
    /// The posture-change animation.
    pub anim: Option<Anim>,
    /// A drag on the map is in progress.
    pub dragging: bool,
    /// The pointer moved during the current drag.
    pub drag_moved: bool,
    /// The message of the last rejected input ("" = none).
    pub error: String,
    /// The posture-change explanation.
    pub posture_msg: String,
    /// Hover read-outs: map, section, joint space.
    pub hover: [String; 3],
}

/// Every event of the page, from a person or from a worker.
#[derive(Debug, Clone, PartialEq)]
pub enum Msg {
    /// The URL hash (on load, typed, back button).
    Hash(String),
    /// Apply (the button or Enter in a field): the three fields as typed.
    Apply {
        /// d3 field.
        d3: String,
        /// d4 field.
        d4: String,
        /// r2 field.
        r2: String,
    },
    /// The r2 slider moved (d3 and d4 stay).
    R2Slider(String),
    /// Pointer pressed on the map at `(d3, d4)`.
    MapDown(f64, f64),
    /// Pointer moved on the map (`None` outside the plot area).
    MapMove(Option<(f64, f64)>),
    /// Pointer released on the map.
    MapUp(Option<(f64, f64)>),
    /// Pointer left the map.
    MapLeave,
    /// Arrow keys on the map: steps of 1 % of the window (10 % with Shift).
    Nudge {
        /// Steps right (negative: left).
        dx: i32,
        /// Steps up (negative: down).
        dy: i32,
        /// Shift held.
        big: bool,
    },
    /// Wheel zoom about `(d3, d4)`.
    Zoom(f64, f64, f64),
    /// The default window.
    ResetView,
    /// The overlay select.
    Overlay(Option<MapIndex>),
    /// Worker `k` answered.
    Worker(usize, Reply),
    /// The heat-map checkbox.
    Heat(bool),
    /// A click on the section at `(ρ, z)`.
    SectionClick(f64, f64),
    /// Pointer over the section (`None` outside).
    SectionHover(Option<(f64, f64)>),
    /// Pointer over the joint space at `(θ2, θ3)` in radians.
    JointHover(Option<(f64, f64)>),
    /// The posture-change button.
    PostureChange,
    /// A tick of the animation timer.
    AnimTick,
}

/// Panels and texts to redraw.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Redraw {
    /// `#param-map`.
    pub map: bool,
    /// `#section`.
    pub section: bool,
    /// `#joint-space`.
    pub joint: bool,
    /// `#arm`.
    pub arm: bool,
    /// The read-outs, inputs and messages.
    pub texts: bool,
}

impl Redraw {
    /// Everything.
    pub const ALL: Redraw = Redraw {
        map: true,
        section: true,
        joint: true,
        arm: true,
        texts: true,
    };
    /// Texts only.
    pub const TEXTS: Redraw = Redraw {
        map: false,
        section: false,
        joint: false,
        arm: false,
        texts: true,
    };
    /// The panels of one manipulator (not the map) and the texts.
    pub const MANIPULATOR: Redraw = Redraw {
        map: false,
        section: true,
        joint: true,
        arm: true,
        texts: true,
    };

    fn or(self, o: Redraw) -> Redraw {
        Redraw {
            map: self.map || o.map,
            section: self.section || o.section,
            joint: self.joint || o.joint,
            arm: self.arm || o.arm,
            texts: self.texts || o.texts,
        }
    }
}

/// What the DOM layer does besides redrawing.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Write the URL hash (a history entry).
    WriteHash(String),
    /// Post a job to worker `worker`.
    Post {
        /// Worker index.
        worker: usize,
        /// The job.
        job: Job,
    },
    /// Start the animation timer (ticks send [`Msg::AnimTick`]).
    StartTimer,
    /// Stop it.
    StopTimer,
}

/// The result of [`update`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Update {
    /// What to redraw.
    pub redraw: Redraw,
    /// What to do.
    pub effects: Vec<Effect>,
}

impl Update {
    fn texts() -> Update {
        Update {
            redraw: Redraw::TEXTS,
            effects: vec![],
        }
    }
}

/// Rows of the overlay grid for a width of 200 columns (the map panel's
/// aspect).
const OVERLAY_COLUMNS: usize = 200;

impl PageState {
    /// The page at start-up (the default manipulator), with `workers` web
    /// workers for the overlays.
    pub fn new(workers: usize) -> PageState {
        PageState {
            sel: Selection::compute(default_manipulator()),
            window: Window::DEFAULT,
            overlay_choice: None,
            overlay: None,
            gen: 0,
            workers,
            last_overlay_draw: 0.0,
            heat: false,
            picked: None,
            posture_pair: Vec::new(),
            anim: None,
            dragging: false,
            drag_moved: false,
            error: String::new(),
            posture_msg: String::new(),
            hover: Default::default(),
        }
    }

    /// The selected manipulator.
    pub fn man(&self) -> Manipulator {
        self.sel.man
    }

    /// The postures shown in the arm view and as × in joint space: the
    /// animated one, the clicked point's, or a finished posture change's.
    pub fn postures(&self) -> Vec<Joints> {
        if let Some(a) = &self.anim {
            return vec![a.path[a.frame.min(a.last())]];
        }
        if let Some(p) = &self.picked {
            return p.solutions.solutions.clone();
        }
        self.posture_pair.clone()
    }

    /// The section point marked ×.
    pub fn section_mark(&self) -> Option<(f64, f64)> {
        if let Some(a) = &self.anim {
            let t = a.trajectory[a.frame.min(a.last())];
            return Some((t[0], t[1]));
        }
        self.picked.as_ref().map(|p| p.point)
    }

    /// The end-point trail of the animation.
    pub fn trail(&self) -> Vec<[f64; 2]> {
        self.anim
            .as_ref()
            .map(|a| a.trajectory[..=a.frame.min(a.last())].to_vec())
            .unwrap_or_default()
    }

    /// The animated joint path `[θ2, θ3]`.
    pub fn joint_path(&self) -> Vec<[f64; 2]> {
        self.anim
            .as_ref()
            .map(|a| a.path.iter().map(|q| [q[1], q[2]]).collect())
            .unwrap_or_default()
    }
}

/// Applies `msg` at time `now` (ms).
pub fn update(s: &mut PageState, msg: Msg, now: f64) -> Update {
    match msg {
        Msg::Hash(h) => match hash::parse(&h) {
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
        },
        Msg::Apply { d3, d4, r2 } => {
            let vals = (
                hash::parse_number("d3", &d3),
                hash::parse_number("d4", &d4),
                hash::parse_number("r2", &r2),
            );
            match vals {
                (Ok(d3), Ok(d4), Ok(r2)) => try_select(s, d3, d4, r2, true, now),
                (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => reject(s, e),
            }
        }
        Msg::R2Slider(v) => match hash::parse_number("r2", &v) {
            Ok(r2) => {
                let m = s.man();
                try_select(s, m.d3(), m.d4(), r2, true, now)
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
            try_select(
                s,
                round4(m.d3() + dx as f64 * step),
                round4(m.d4() + dy as f64 * step),
                m.r2(),
                true,
                now,
            )
        }
        Msg::Zoom(cx, cy, f) => {
            s.window = s.window.zoom(cx, cy, f);
            let mut u = restart_overlay(s, now);
            u.redraw.map = true;
            u
        }
        Msg::ResetView => {
            s.window = Window::DEFAULT;
            let mut u = restart_overlay(s, now);
            u.redraw.map = true;
            u
        }
        Msg::Overlay(choice) => {
            s.overlay_choice = choice;
            let mut u = restart_overlay(s, now);
            u.redraw.map = true;
            u
        }
        Msg::Worker(k, r) => on_reply(s, k, r, now),
        Msg::Heat(on) => {
            s.heat = on;
            Update {
                redraw: Redraw {
                    joint: true,
                    ..Redraw::default()
                },
                effects: vec![],
            }
        }
        Msg::SectionClick(rho, z) => match ik::solve(&s.sel.man, [rho, 0.0, z]) {
            Ok(solutions) => {
                let mut effects = stop_anim(s);
                effects.retain(|e| *e == Effect::StopTimer);
                s.posture_pair.clear();
                s.picked = Some(Picked {
                    point: (rho, z),
                    solutions,
                });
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
    }
}

fn round4(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}

fn reject(s: &mut PageState, e: String) -> Update {
    s.error = format!("{e} — keeping the last valid manipulator");
    Update::texts()
}

fn write_hash(s: &PageState) -> Update {
    Update {
        redraw: Redraw::default(),
        effects: vec![Effect::WriteHash(hash::format(&s.sel.man))],
    }
}

fn hover_map(s: &mut PageState, p: Option<(f64, f64)>) -> Update {
    s.hover[0] = match p {
        Some((d3, d4)) => match Manipulator::new(d3, d4, s.man().r2()) {
            Ok(m) => {
                let wt = ortho3r_core::classify::classify(&m).wt.label();
                let value = s.overlay.as_ref().and_then(|o| {
                    let ov = ortho3r_plot::param_map::Overlay {
                        grid: &o.plan.grid,
                        values: &o.plan.values,
                        range: o.range(),
                    };
                    ov.value_at(d3, d4).map(|v| (o.plan.index.label(), v))
                });
                match value {
                    Some((label, v)) => {
                        format!("d3 = {d3:.3}, d4 = {d4:.3}: {wt}, {label} = {v:.4}")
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

fn try_select(s: &mut PageState, d3: f64, d4: f64, r2: f64, hash: bool, now: f64) -> Update {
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
fn select(s: &mut PageState, man: Manipulator, hash: bool, now: f64) -> Update {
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
    if !same_r2 {
        let u = restart_overlay(s, now);
        effects.extend(u.effects);
    }
    if hash {
        effects.push(Effect::WriteHash(hash::format(&man)));
    }
    Update {
        redraw: Redraw::ALL,
        effects,
    }
}

fn stop_anim(s: &mut PageState) -> Vec<Effect> {
    if s.anim.take().is_some() {
        vec![Effect::StopTimer]
    } else {
        vec![]
    }
}

/// Cancels the running overlay and starts the chosen one for the current
/// r2 and window.
fn restart_overlay(s: &mut PageState, now: f64) -> Update {
    s.gen = s.gen.wrapping_add(1);
    s.overlay = None;
    let Some(index) = s.overlay_choice else {
        return Update::texts();
    };
    if s.workers == 0 {
        s.error = "web workers are unavailable: iso-value overlays are off".into();
        return Update::texts();
    }
    let n = match index {
        MapIndex::Prop4 => 64,
        _ => OVERLAY_COLUMNS,
    };
    let w = s.window;
    let grid = match Grid::new(w.d3, w.d4, n, n * 52 / 64) {
        Ok(g) => g,
        Err(e) => return reject(s, e.to_string()),
    };
    match Overlay::new(index, s.man().r2(), grid, s.gen, now) {
        Ok(mut o) => {
            let effects = (0..s.workers)
                .filter_map(|k| o.next_job().map(|job| Effect::Post { worker: k, job }))
                .collect();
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

/// The worker that answered gets the next job.
fn on_reply(s: &mut PageState, worker: usize, r: Reply, now: f64) -> Update {
    let Some(o) = s.overlay.as_mut() else {
        return Update::default();
    };
    if r.gen != o.gen {
        return Update::default(); // a cancelled map
    }
    let values = match r.values {
        Ok(v) => v,
        Err(e) => return reject(s, format!("worker: {e}")),
    };
    let milestone = match o.receive(r.start, &values, now) {
        Ok(m) => m,
        Err(e) => return reject(s, format!("worker: {e}")),
    };
    // a worker has one job at a time: the next one goes to it
    let mut effects = Vec::new();
    if let Some(job) = o.next_job() {
        effects.push(Effect::Post { worker, job });
    }
    let redraw_map = milestone || o.done() || now - s.last_overlay_draw > 200.0;
    if redraw_map {
        s.last_overlay_draw = now;
    }
    Update {
        redraw: Redraw {
            map: redraw_map,
            texts: true,
            ..Redraw::default()
        },
        effects,
    }
}

fn start_posture_change(s: &mut PageState) -> Update {
    let mut effects = stop_anim(s);
    match posture_change_in(&s.sel.analysis) {
        Ok(pc) => {
            let trajectory = section_trajectory(&s.sel.man, &pc.path);
            s.posture_msg = format!(
                "Cuspidal: two postures of (ρ, z) = ({:.3}, {:.3}) lie in aspect {}; the path \
                 joins them without meeting det J = 0 (the end point loops around a cusp).",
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

fn anim_tick(s: &mut PageState) -> Update {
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
        // keep the two final postures on screen
        let a = s.anim.take().expect("animating");
        s.posture_pair = vec![a.path[0], a.path[a.last()]];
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

#[cfg(test)]
mod tests {
    use super::*;

    fn apply(d3: &str, d4: &str, r2: &str) -> Msg {
        Msg::Apply {
            d3: d3.into(),
            d4: d4.into(),
            r2: r2.into(),
        }
    }

    #[test]
    fn apply_takes_all_three_typed_values() {
        let mut s = PageState::new(2);
        let u = update(&mut s, apply("2.5", "2,5", "1.2"), 0.0);
        let m = s.man();
        assert_eq!((m.d3(), m.d4(), m.r2()), (2.5, 2.5, 1.2));
        assert!(u.redraw.map && u.redraw.section && u.redraw.texts);
        assert!(u
            .effects
            .contains(&Effect::WriteHash("#d3=2.5&d4=2.5&r2=1.2".into())));
        assert_eq!(s.error, "");
    }

    #[test]
    fn bad_input_keeps_the_last_valid_state() {
        let mut s = PageState::new(2);
        let before = s.man();
        for (d3, want) in [
            ("banana", "not a number"),
            ("-2", "d3 must be > 0"),
            ("1e9", "outside the validated range"),
        ] {
            let u = update(&mut s, apply(d3, "1.5", "1"), 0.0);
            assert!(s.error.contains(want), "{}", s.error);
            assert_eq!(s.man(), before);
            assert_eq!(u.redraw, Redraw::TEXTS);
            assert!(u.effects.is_empty());
        }
        update(&mut s, Msg::Hash("#d3=1&d4=-1&r2=1".into()), 0.0);
        assert!(s.error.contains("showing the last valid manipulator"));
        assert_eq!(s.man(), before);
        update(&mut s, Msg::Hash("#d3=3&d4=1.7&r2=1".into()), 0.0);
        assert_eq!((s.man().d3(), s.error.as_str()), (3.0, ""));
    }

    #[test]
    fn a_drag_selects_without_history_entries_until_release() {
        let mut s = PageState::new(0);
        let u = update(&mut s, Msg::MapDown(1.0, 1.0), 0.0);
        assert!(s.dragging && u.redraw.map);
        assert!(!u.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
        let u = update(&mut s, Msg::MapMove(Some((4.0, 3.0))), 1.0);
        assert_eq!((s.man().d3(), s.man().d4()), (4.0, 3.0));
        assert!(!u.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
        assert!(s.hover[0].contains("d3 = 4.000"));
        let u = update(&mut s, Msg::MapUp(Some((4.0, 3.0))), 2.0);
        assert!(!s.dragging);
        assert_eq!(u.effects, vec![Effect::WriteHash("#d3=4&d4=3&r2=1".into())]);
        // a move without the button only hovers
        let u = update(&mut s, Msg::MapMove(Some((1.0, 1.0))), 3.0);
        assert_eq!((s.man().d3(), u.redraw), (4.0, Redraw::TEXTS));
    }

    #[test]
    fn nudges_step_by_one_or_ten_percent_of_the_window() {
        let mut s = PageState::new(0);
        update(
            &mut s,
            Msg::Nudge {
                dx: 1,
                dy: 0,
                big: false,
            },
            0.0,
        );
        assert!((s.man().d3() - 2.05).abs() < 1e-12);
        update(
            &mut s,
            Msg::Nudge {
                dx: 0,
                dy: -1,
                big: true,
            },
            0.0,
        );
        assert!((s.man().d4() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_overlay_runs_in_workers_and_drops_stale_replies() {
        let mut s = PageState::new(2);
        let u = update(&mut s, Msg::Overlay(Some(MapIndex::KinvMax)), 0.0);
        let jobs: Vec<Job> = u
            .effects
            .iter()
            .filter_map(|e| match e {
                Effect::Post { job, .. } => Some(job.clone()),
                _ => None,
            })
            .collect();
        assert_eq!(jobs.len(), 2);
        assert!(u.redraw.map);
        // a stale generation is ignored
        let mut stale = crate::overlay::answer(&jobs[0]);
        stale.gen = jobs[0].gen.wrapping_sub(1);
        assert_eq!(
            update(&mut s, Msg::Worker(0, stale), 10.0),
            Update::default()
        );
        // the real answers fill the map; each answer posts the next job to
        // the worker that answered
        let mut pending: Vec<(usize, Job)> = jobs.into_iter().enumerate().collect();
        let mut t = 10.0;
        while let Some((k, job)) = pending.pop() {
            t += 1.0;
            let u = update(&mut s, Msg::Worker(k, crate::overlay::answer(&job)), t);
            for e in u.effects {
                if let Effect::Post { worker, job } = e {
                    assert_eq!(worker, k);
                    pending.push((worker, job));
                }
            }
        }
        let o = s.overlay.as_ref().unwrap();
        assert!(o.done() && o.plan.values.iter().all(|v| v.is_finite()));
        assert!(o.status().starts_with("done in"));
        // changing r2 restarts it with a new generation
        let gen = s.gen;
        let u = update(&mut s, Msg::R2Slider("2".into()), t);
        assert_eq!(s.gen, gen + 1);
        assert_eq!(
            u.effects
                .iter()
                .filter(|e| matches!(e, Effect::Post { .. }))
                .count(),
            2
        );
        assert!(!s.overlay.as_ref().unwrap().done());
        // the hover shows the value where it is computed
        update(&mut s, Msg::Overlay(None), t);
        assert!(s.overlay.is_none());
    }

    #[test]
    fn animation_ticks_redraw_only_the_manipulator_panels() {
        let mut s = PageState::new(0);
        let u = update(&mut s, Msg::PostureChange, 0.0);
        assert!(u.effects.contains(&Effect::StartTimer));
        assert!(s.posture_msg.starts_with("Cuspidal"));
        let mut ticks = 0;
        loop {
            let u = update(&mut s, Msg::AnimTick, 0.0);
            assert!(!u.redraw.map, "an animation tick never redraws the map");
            assert!(u.redraw.section && u.redraw.joint && u.redraw.arm);
            ticks += 1;
            if u.effects.contains(&Effect::StopTimer) {
                break;
            }
            assert!(ticks < 1000);
        }
        assert_eq!(s.postures().len(), 2);
        // a non-cuspidal manipulator explains why not
        update(&mut s, Msg::Hash("#d3=2.234&d4=0.119&r2=1".into()), 0.0);
        let u = update(&mut s, Msg::PostureChange, 0.0);
        assert!(s.posture_msg.starts_with("Not cuspidal") && u.effects.is_empty());
    }

    #[test]
    fn a_section_click_lists_the_solutions_and_hovers_count_them() {
        let mut s = PageState::new(0);
        let u = update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
        assert_eq!(u.redraw, Redraw::MANIPULATOR);
        let p = s.picked.as_ref().unwrap();
        assert_eq!(p.solutions.count(), 4);
        assert_eq!(s.postures().len(), 4);
        update(&mut s, Msg::SectionHover(Some((2.2, 0.3))), 0.0);
        assert!(s.hover[1].ends_with("4 inverse solutions"));
        update(&mut s, Msg::JointHover(Some((0.1, 0.2))), 0.0);
        assert!(s.hover[2].contains("aspect") && s.hover[2].contains("K⁻¹"));
        // selecting another manipulator clears the clicked point
        update(&mut s, apply("3", "1.7", "1"), 0.0);
        assert!(s.picked.is_none());
    }

    #[test]
    fn reselecting_the_same_manipulator_only_writes_the_hash() {
        let mut s = PageState::new(0);
        let u = update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1".into()), 0.0);
        assert_eq!(u.redraw, Redraw::TEXTS);
        assert!(u.effects.is_empty());
    }
}
