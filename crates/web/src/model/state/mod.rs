//! The page as plain data: [`PageState`], every event as a [`Msg`], and
//! [`update`], which changes the state and says which panels to redraw and
//! which effects to run (write the URL hash, post worker jobs, start or
//! stop the animation timer). No DOM here: it is unit-tested natively.

use crate::model::design::{DesignReply, DesignRun};
use crate::model::gesture::Gesture;
use crate::model::hash;
use crate::model::overlay::{Job, Overlay, Reply};
use crate::model::path_lab::PathLab;
use crate::model::selection::Selection;
use ortho3r_core::design::syntax::QueryText;
use ortho3r_core::kinematics::ik::{self, IkSolutions};
use ortho3r_core::kinematics::Joints;
use ortho3r_core::maps::{Grid, MapIndex};
use ortho3r_core::posture::{posture_change_in, NoPostureChange};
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
    /// The arm view's caption while it runs (`None`: the posture change's).
    pub caption: Option<String>,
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
    /// Map jobs each worker has not answered yet, of any generation.
    pub map_load: Vec<u8>,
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
    /// The pointers on the map (presses, taps, drags, pinches).
    pub map_gesture: Gesture,
    /// The centre of the task disc being dragged on the section.
    pub task_anchor: Option<(f64, f64)>,
    /// A press on the section places the task disc (its checkbox).
    pub placing_task: bool,
    /// A drag on the map is in progress.
    pub dragging: bool,
    /// The pointer moved during the current drag.
    pub drag_moved: bool,
    /// The message of the last rejected input ("" = none).
    pub error: String,
    /// When a slider step or a nudge last wrote the hash (ms): steps within
    /// a second of it replace the history entry instead of adding one.
    pub last_step_hash: f64,
    /// The length field the last rejected input came from (`d3`, `d4`,
    /// `r2`), marked invalid on the page until a valid Apply.
    pub invalid: Option<&'static str>,
    /// The posture-change explanation.
    pub posture_msg: String,
    /// Hover read-outs: map, section, joint space.
    pub hover: [String; 3],
    /// The design search (running or done).
    pub design: Option<DesignRun>,
    /// Generation of the design search (bumped on every run or cancel).
    pub design_gen: u32,
    /// The design form as last run (or read from the hash).
    pub design_text: QueryText,
    /// The front design selected (index into the run's front).
    pub design_selected: Option<usize>,
    /// The table's sort: column and reversed.
    pub design_sort: (String, bool),
    /// The front design under the pointer.
    pub design_hover: Option<usize>,
    /// The message of the design panel ("" = none).
    pub design_error: String,
    /// The form was changed since the front shown was run: the front is
    /// marked stale until Run.
    pub design_stale: bool,
    /// The path lab.
    pub lab: PathLab,
    /// The tour step shown (`None`: no tour).
    pub tour: Option<usize>,
    /// The tour's text folded away.
    pub tour_folded: bool,
    /// The glossary open at a term (`Some("")`: open, no term), or closed.
    pub glossary: Option<String>,
    /// The keyboard's read-out cursor in joint space `(θ2, θ3)`, radians.
    pub joint_cursor: (f64, f64),
    /// The overlay's colour scale is the absolute 0–1 (comparable between
    /// r2 and views) instead of 0 to the largest value shown.
    pub fixed_scale: bool,
    /// Canvas pixels per CSS pixel (the device pixel ratio, 1 to 2): the
    /// panels' frames and fonts scale by it.
    pub dpr: f64,
    /// The section's zoom (the whole workspace by default).
    pub section_view: crate::model::section_view::SectionView,
    /// Two fingers on the section: its pinch.
    pub section_gesture: Gesture,
    /// PNG exports at this many times the panel's pixels (1 to 3: 2× and
    /// 3× for slides), frames and fonts scaled with them.
    pub png_scale: u32,
    /// The robot's twists and third offset (the family's by default).
    pub twist: crate::model::robot_edit::Twist,
    /// The general analysis of the selected lengths with `twist`, when
    /// `twist` is not the family's.
    pub general: Option<crate::model::robot_edit::General>,
    /// The robot's joint stops (none by default).
    pub limits: ortho3r_core::limits::Limits,
    /// What the stops do to the selected robot, when it has stops.
    pub stops: Option<crate::model::joint_stops::Stops>,
    /// The parameter map's axes (d3 × d4 by default).
    pub axes: crate::model::class_map::MapAxes,
    /// The class map shown instead of the family's map (other axes, or a
    /// robot outside the family), computed or being computed.
    pub classes: Option<crate::model::class_map::ClassRun>,
    /// Generation of the class map (bumped on every restart).
    pub class_gen: u32,
    /// Why the class map that should be shown is not (no workers, robots
    /// outside the domain), with the axes and the parameters it was for.
    pub class_off: Option<crate::model::class_map::ClassOff>,
}

/// Rows of the overlay grid for a width of 200 columns (the map panel's
/// aspect).
const OVERLAY_COLUMNS: usize = 200;

/// What the page says when no worker can compute an overlay.
pub const NO_WORKERS: &str = "web workers are unavailable: iso-value overlays are off";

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
            map_load: vec![0; workers],
            last_overlay_draw: 0.0,
            heat: false,
            picked: None,
            posture_pair: Vec::new(),
            anim: None,
            map_gesture: Gesture::default(),
            task_anchor: None,
            placing_task: false,
            dragging: false,
            drag_moved: false,
            error: String::new(),
            invalid: None,
            last_step_hash: f64::NEG_INFINITY,
            posture_msg: String::new(),
            hover: Default::default(),
            design: None,
            design_gen: 0,
            design_text: QueryText::default(),
            design_selected: None,
            design_sort: (String::new(), false),
            design_hover: None,
            design_error: String::new(),
            design_stale: false,
            lab: PathLab::default(),
            tour: None,
            tour_folded: false,
            glossary: None,
            joint_cursor: (0.0, 0.0),
            dpr: 1.0,
            png_scale: 1,
            section_view: Default::default(),
            section_gesture: Default::default(),
            fixed_scale: false,
            twist: Default::default(),
            general: None,
            limits: Default::default(),
            stops: None,
            axes: crate::model::class_map::MapAxes::DEFAULT,
            classes: None,
            class_gen: 0,
            class_off: None,
        }
    }

    /// At least one web worker can compute (none at all, or every one
    /// stopped: the overlays are off).
    pub fn workers_available(&self) -> bool {
        self.live_workers() > 0
    }

    /// The number of web workers that have not stopped.
    pub fn live_workers(&self) -> usize {
        self.map_load.iter().filter(|&&l| l != u8::MAX).count()
    }

    /// The panels' frame style at this device pixel ratio.
    pub fn style(&self) -> ortho3r_plot::chart::FrameStyle {
        ortho3r_plot::chart::FrameStyle::PANEL.scaled(self.dpr)
    }

    /// The URL hash of the page: the manipulator and, during a design
    /// study, its query.
    pub fn hash(&self) -> String {
        let mut h = hash::format(&self.sel.man);
        h.push_str(&self.twist.hash_part());
        h.push_str(&crate::model::joint_stops::hash_part(&self.limits));
        h.push_str(&self.axes.hash_part());
        if let Some(d) = &self.design {
            h.push('&');
            h.push_str(&ortho3r_core::design::syntax::to_hash(&d.search.query));
        }
        let view = hash::format_view(&self.view_keys());
        if !view.is_empty() {
            h.push('&');
            h.push_str(&view);
        }
        let zoom = crate::model::section_view::to_hash(&self.section_view);
        if !zoom.is_empty() {
            h.push('&');
            h.push_str(&zoom);
        }
        let lab = self.lab.hash();
        if !lab.is_empty() {
            h.push('&');
            h.push_str(&lab);
        }
        if let Some(k) = self.tour {
            h.push_str(&format!("&tour={}", k + 1));
        }
        h
    }

    /// The view as URL keys: overlay, zoomed window, heat map, clicked point.
    pub fn view_keys(&self) -> hash::ViewKeys {
        hash::ViewKeys {
            overlay: self.overlay_choice.map(|i| i.name().to_string()),
            window: (self.window != Window::DEFAULT).then_some((self.window.d3, self.window.d4)),
            heat: self.heat,
            pick: self.picked.as_ref().map(|p| p.point),
            fixed: self.fixed_scale,
        }
    }

    /// Notes under the family's map: a selection outside the window, an r2
    /// beyond the slider (a class map's: `class_panel::note`).
    pub fn map_note(&self) -> String {
        let m = self.man();
        let w = self.window;
        let mut notes = Vec::new();
        if !(w.d3.0..=w.d3.1).contains(&m.d3()) || !(w.d4.0..=w.d4.1).contains(&m.d4()) {
            notes.push(format!(
                "(d3, d4) = ({}, {}) is outside the map's window: zoom out (wheel) or Reset view",
                m.d3(),
                m.d4()
            ));
        }
        if m.r2() > 4.0 {
            notes.push(format!(
                "r2 = {} is beyond the slider's range 0–4 (the slider shows 4)",
                m.r2()
            ));
        }
        notes.join("; ")
    }

    /// The `(d3, d4)` of the front designs at the current r2 (markers on
    /// the map).
    pub fn design_markers(&self) -> Vec<(f64, f64)> {
        let r2 = self.man().r2();
        self.design
            .iter()
            .flat_map(|d| d.front.iter())
            .filter(|r| (r.eval.r2 - r2).abs() < 1e-6)
            .map(|r| (r.eval.d3, r.eval.d4))
            .collect()
    }

    /// The task disc of the design query `(ρ, z, radius)`, if any.
    pub fn task_disc(&self) -> Option<(f64, f64, f64)> {
        ortho3r_core::design::syntax::parse_task(&self.design_text.task)
            .ok()
            .map(|t| (t.rho, t.z, t.radius))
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
        if let (Some(p), true) = (&self.picked, self.posture_pair.is_empty()) {
            return p.solutions.solutions.clone();
        }
        if self.posture_pair.is_empty() {
            if let Some((_, t)) = &self.lab.tracked {
                return t.start_postures();
            }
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

mod class_handlers;
mod compare;
mod design_handlers;
mod gestures;
mod map_handlers;
mod msg;
mod overlay_handlers;
mod panel_handlers;
mod select;
pub use msg::{Effect, Msg, Redraw, Update};
mod handlers;
mod path_handlers;
mod update;
pub use update::update;

#[cfg(test)]
mod tests;
