//! Every event of the page as a [`Msg`], and what [`super::update`] answers:
//! the panels to redraw ([`Redraw`]) and the effects to run ([`Effect`]).

use crate::model::design::{DesignJob, DesignReply};
use crate::model::gesture::{PixelMap, PointerInput};
use crate::model::overlay::{Job, Reply};
use ortho3r_core::design::syntax::QueryText;
use ortho3r_core::maps::MapIndex;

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
        /// The α2, α3 (degrees) and r3 fields (empty: the family's).
        twist: [String; 3],
        /// The joint stops' fields `MIN:MAX` (degrees; empty: free).
        limits: [String; 3],
    },
    /// Back to the orthogonal family (the twists −90°, 90°, r3 = 0), the
    /// lengths kept.
    Family,
    /// The map's axes as typed: for each axis its parameter's name, MIN
    /// and MAX (the map's Apply or Enter in its fields).
    MapAxes {
        /// Horizontal: name, min, max.
        x: [String; 3],
        /// Vertical: name, min, max.
        y: [String; 3],
    },
    /// The map's axes back to d3 × d4.
    MapAxesDefault,
    /// A worker's answer to a class-map job.
    ClassWorker(usize, crate::model::class_map::ClassReply),
    /// The r2 slider moved (d3 and d4 stay).
    R2Slider(String),
    /// A pointer event on the map, in client pixels, with the map's
    /// transform at the time (the gesture becomes presses, drags, taps
    /// and pinches: [`crate::model::gesture`]).
    MapPointer {
        /// The event.
        input: PointerInput,
        /// Client px → `(d3, d4)`.
        map: PixelMap,
    },
    /// A pointer event on the section (presses and drags of the path lab
    /// and the task disc, hovers).
    SectionPointer {
        /// The event.
        input: PointerInput,
        /// Client px → `(ρ, z)`.
        map: PixelMap,
    },
    /// "Place the task disc on the section" ticked or not.
    PlaceTask(bool),
    /// A download could not be made (the message says why).
    ExportFailed(String),
    /// A sentence for the page's message line (e.g. an unknown `?embed=`).
    Notice(String),
    /// Zoom the section: the window drawn, `current`, scaled by `factor`
    /// (> 1 out) about `at` (`None`: its centre) — the wheel, a button.
    SectionZoom {
        /// A point `(ρ, z)` that stays put.
        at: Option<(f64, f64)>,
        /// Span multiplier.
        factor: f64,
        /// The window drawn now.
        current: crate::model::section_view::Window2,
    },
    /// The whole workspace in the section again.
    SectionZoomReset,
    /// The PNG exports' resolution, times the panel's (clamped to 1–3).
    PngScale(u32),
    /// The design front's CSV could not be made.
    DesignCsvFailed(String),
    /// A panel could not be drawn (the message says why).
    DrawFailed(String),
    /// The map was drawn at `now` (an overlay's coarse picture or full map
    /// is timed to its drawing).
    MapDrawn(f64),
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
    /// Worker `k` failed to load or stopped (its `error` event): it will
    /// answer nothing more.
    WorkerDied(usize),
    /// Worker `k` could not read or compute a job, or sent something the
    /// page could not read (which job it was is unknown), and why.
    WorkerGarbled {
        /// The worker.
        worker: usize,
        /// Why.
        error: String,
    },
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
    /// Run the design search of a query (the URL's, a test's).
    DesignRun(QueryText),
    /// Run the design form as typed (refused with a sentence if it cannot
    /// mean one query).
    DesignForm(crate::model::design_form::DesignForm),
    /// A field of the design form changed (the front shown may be stale).
    DesignEdited(crate::model::design_form::DesignForm),
    /// Cancel the design search.
    DesignCancel,
    /// Worker `k` answered a design job.
    DesignWorker(usize, DesignReply),
    /// A front design picked (the plot or the table): select it.
    DesignPick(usize),
    /// Sort the table by a column (again: reverse).
    DesignSort(String),
    /// The front design under the pointer (`None`: none).
    DesignHover(Option<usize>),
    /// The keyboard on the front plot: move the highlighted design to the
    /// next one along the plot's x axis (`vertical`: its y axis), forwards
    /// (towards larger values) or backwards.
    DesignStep { vertical: bool, forward: bool },
    /// The task disc placed or dragged on the section (`None`: cleared).
    TaskDisc(Option<(f64, f64, f64)>),
    /// The path lab's drawing mode (its checkbox).
    PathDraw(bool),
    /// A press on the section in drawing mode at `(ρ, z)`; `tol` is the
    /// radius (section units) within which a vertex is picked.
    PathPress {
        /// ρ.
        rho: f64,
        /// z.
        z: f64,
        /// Pick radius.
        tol: f64,
    },
    /// The pointer moved while pressed (drags the picked vertex).
    PathDrag(f64, f64),
    /// The press ended.
    PathRelease,
    /// A double-click on the section: ends the path, closing it when on
    /// the first vertex.
    PathEnd {
        /// ρ.
        rho: f64,
        /// z.
        z: f64,
        /// Pick radius.
        tol: f64,
    },
    /// The "closed" checkbox.
    PathClosed(bool),
    /// A preset by name (`cusp`, `node`, `free`).
    PathPreset(String),
    /// Points typed as `ρ,z; ρ,z; …` and the "closed" box (Enter or Apply).
    PathText {
        /// The points field.
        text: String,
        /// The "closed" checkbox.
        closed: bool,
    },
    /// Clear the path.
    PathClear,
    /// The posture (branch index) chosen for the animation.
    PathPosture(usize),
    /// Animate the chosen posture along the path.
    PathAnimate,
    /// Compare with the nearest non-cuspidal manipulator (again: back).
    PathCompare,
    /// Fold or unfold the tour's text (a small screen keeps the step and
    /// its buttons).
    TourFold,
    /// Open the glossary at a term (`Some("")`: at its top), or it closed
    /// (`None`).
    Glossary(Option<String>),
    /// Go to a tour step (from 0), or leave the tour (`None`).
    Tour(Option<usize>),
    /// The overlay's fixed-scale checkbox.
    FixedScale(bool),
    /// Arrow keys on the section: move the picked point by 1 % of ρmax
    /// (10 % with Shift) and list its solutions.
    SectionNudge {
        /// Steps in ρ.
        dx: i32,
        /// Steps in z.
        dy: i32,
        /// Shift held.
        big: bool,
    },
    /// Arrow keys on the joint space: move the read-out cursor by 1° (10°
    /// with Shift).
    JointNudge {
        /// Steps in θ2.
        dx: i32,
        /// Steps in θ3.
        dy: i32,
        /// Shift held.
        big: bool,
    },
}

impl Msg {
    /// A message of the path lab (the page reports its redraw time).
    pub fn is_path(&self) -> bool {
        matches!(
            self,
            Msg::PathPress { .. }
                | Msg::PathDrag(..)
                | Msg::PathEnd { .. }
                | Msg::PathClosed(_)
                | Msg::PathPreset(_)
                | Msg::PathText { .. }
                | Msg::PathClear
                | Msg::PathCompare
        )
    }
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
    /// `#design-front`, the table and the design form.
    pub front: bool,
    /// Only the overlay's status line (an overlay's progress; `texts`
    /// includes it).
    pub status: bool,
}

impl Redraw {
    /// Everything.
    pub const ALL: Redraw = Redraw {
        map: true,
        section: true,
        joint: true,
        arm: true,
        texts: true,
        front: true,
        status: false,
    };
    /// Texts only.
    pub const TEXTS: Redraw = Redraw {
        map: false,
        section: false,
        joint: false,
        arm: false,
        texts: true,
        front: false,
        status: false,
    };
    /// The path lab's panels: section, joint space, arm, texts.
    pub const LAB: Redraw = Redraw {
        map: false,
        section: true,
        joint: true,
        arm: true,
        texts: true,
        front: false,
        status: false,
    };
    /// The panels of one manipulator (not the map) and the texts.
    pub const MANIPULATOR: Redraw = Redraw {
        map: false,
        section: true,
        joint: true,
        arm: true,
        texts: true,
        front: false,
        status: false,
    };

    pub(crate) fn or(self, o: Redraw) -> Redraw {
        Redraw {
            map: self.map || o.map,
            section: self.section || o.section,
            joint: self.joint || o.joint,
            arm: self.arm || o.arm,
            texts: self.texts || o.texts,
            front: self.front || o.front,
            status: self.status || o.status,
        }
    }
}

/// What the DOM layer does besides redrawing.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Write the URL hash (a history entry).
    WriteHash(String),
    /// Replace the URL hash without a new history entry: the later steps
    /// of a slider drag or of a run of arrow presses (the back button
    /// skips them).
    ReplaceHash(String),
    /// Post a job to worker `worker`.
    Post {
        /// Worker index.
        worker: usize,
        /// The job.
        job: Job,
    },
    /// Post a class-map job to worker `worker`.
    PostClasses {
        /// Worker index.
        worker: usize,
        /// The job.
        job: crate::model::class_map::ClassJob,
    },
    /// Post a design job to worker `worker`.
    PostDesign {
        /// Worker index.
        worker: usize,
        /// The job.
        job: DesignJob,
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
    pub(crate) fn texts() -> Update {
        Update {
            redraw: Redraw::TEXTS,
            effects: vec![],
        }
    }
}
