//! Event wiring and the selection state of the page.

use crate::canvas::js_err;
use crate::hash;
use crate::overlay::{Job, Overlay};
use crate::param_map::{self, Window};
use crate::view::View;
use crate::{arm, joint_space, section};
use ortho3r_core::aspects::AspectMap;
use ortho3r_core::classify::{classify, nearest_surface, Class, SurfaceOffset};
use ortho3r_core::ik;
use ortho3r_core::indices::{kinv_stats, proportions, Kinv, Proportions};
use ortho3r_core::kinematics::Joints;
use ortho3r_core::maps::Grid;
use ortho3r_core::posture::{posture_change_in, section_trajectory, NoPostureChange};
use ortho3r_core::topology::{Analysis, Geometry};
use ortho3r_core::Manipulator;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{
    Document, HtmlCanvasElement, HtmlElement, HtmlInputElement, HtmlSelectElement, MessageEvent,
    MouseEvent, Worker, WorkerOptions, WorkerType,
};

/// Everything computed for the selected manipulator.
pub struct Selection {
    man: Manipulator,
    class: Class,
    analysis: Analysis,
    geometry: Geometry,
    kinv: Kinv,
    props: Proportions,
    aspects: AspectMap,
    nearest: SurfaceOffset,
}

impl Selection {
    fn compute(man: Manipulator) -> Selection {
        let analysis = Analysis::new(&man);
        let geometry = analysis.geometry();
        let props = proportions(&analysis);
        Selection {
            man,
            class: classify(&man),
            geometry,
            kinv: kinv_stats(&man),
            props,
            aspects: AspectMap::new(&man),
            nearest: nearest_surface(&man),
            analysis,
        }
    }
}

pub struct App {
    doc: Document,
    map: HtmlCanvasElement,
    sec: HtmlCanvasElement,
    joint: HtmlCanvasElement,
    window: Window,
    cache: Option<param_map::Cache>,
    map_view: Option<View>,
    sec_view: Option<View>,
    joint_view: Option<View>,
    sel: Option<Selection>,
    picked: Option<(f64, f64)>,
    marks: Vec<[f64; 2]>,
    postures: Vec<Joints>,
    dragging: bool,
    arm: Option<HtmlCanvasElement>,
    workers: Vec<Worker>,
    overlay: Option<Overlay>,
    overlay_choice: String,
    gen: u32,
    last_overlay_draw: f64,
    heat: bool,
    anim: Option<Anim>,
    panel_ms: String,
}

/// A running posture-change animation.
pub struct Anim {
    path: Vec<Joints>,
    trajectory: Vec<[f64; 2]>,
    frame: usize,
    interval: i32,
}

type Shared = Rc<RefCell<App>>;

fn by_id<T: JsCast>(doc: &Document, id: &str) -> Result<T, String> {
    doc.get_element_by_id(id)
        .ok_or(format!("#{id} missing"))?
        .dyn_into::<T>()
        .map_err(|_| format!("#{id} has the wrong type"))
}

fn fmt4(v: f64) -> String {
    format!("{v:.4}")
}

impl App {
    pub fn install() -> Result<(), String> {
        let win = web_sys::window().ok_or("no window")?;
        let doc = win.document().ok_or("no document")?;
        let doc_clone = doc.clone();
        let app = App {
            map: by_id(&doc, "param-map")?,
            sec: by_id(&doc, "section")?,
            joint: by_id(&doc, "joint-space")?,
            doc,
            window: Window::DEFAULT,
            cache: None,
            map_view: None,
            sec_view: None,
            joint_view: None,
            sel: None,
            picked: None,
            marks: Vec::new(),
            postures: Vec::new(),
            dragging: false,
            arm: by_id(&doc_clone, "arm").ok(),
            workers: Vec::new(),
            overlay: None,
            overlay_choice: "none".into(),
            gen: 0,
            last_overlay_draw: 0.0,
            heat: false,
            anim: None,
            panel_ms: String::new(),
        };
        let shared: Shared = Rc::new(RefCell::new(app));
        wire(&shared)?;
        start_workers(&shared);
        let h = win.location().hash().unwrap_or_default();
        shared.borrow_mut().load_hash(&h);
        Ok(())
    }

    fn set_text(&self, id: &str, text: &str) {
        if let Some(el) = self.doc.get_element_by_id(id) {
            el.set_text_content(Some(text));
        }
    }

    fn set_state(&self, s: &str) {
        if let Some(b) = self.doc.body() {
            let _ = b.dataset().set("state", s);
        }
    }

    fn error(&self, msg: &str) {
        self.set_text("error", msg);
        if let Some(e) = self.doc.get_element_by_id("error") {
            let _ = e.set_attribute("data-visible", if msg.is_empty() { "0" } else { "1" });
        }
    }

    /// Applies a hash: a valid one selects its manipulator, a bad one shows
    /// the reason and keeps (or falls back to) a valid state.
    fn load_hash(&mut self, h: &str) {
        match hash::parse(h) {
            Ok(man) => {
                self.error("");
                self.select(man, false);
            }
            Err(e) => {
                let fallback = if h.trim_start_matches('#').is_empty() {
                    None
                } else {
                    Some(e)
                };
                if self.sel.is_none() {
                    let (a, b, c) = hash::DEFAULT;
                    let man = Manipulator::new(a, b, c).expect("default is valid");
                    self.select(man, false);
                }
                if let Some(e) = fallback {
                    self.error(&format!("{e} — showing the last valid manipulator"));
                }
            }
        }
    }

    /// Selects a manipulator: recompute, redraw every panel, update hash.
    /// Selecting the current manipulator again (the mouseup after a
    /// mousedown, a hash we wrote ourselves) only writes the hash.
    fn select(&mut self, man: Manipulator, write_hash: bool) {
        if self.sel.as_ref().map(|s| s.man) == Some(man) {
            if write_hash {
                self.write_hash(&man);
            }
            return;
        }
        self.set_state("busy");
        let t0 = now();
        let same_r2 = self.sel.as_ref().map(|s| s.man.r2) == Some(man.r2);
        self.marks.clear();
        self.postures.clear();
        self.picked = None;
        self.stop_anim();
        self.set_text("posture-msg", "");
        let sel = Selection::compute(man);
        self.sel = Some(sel);
        let t_compute = now() - t0;
        if !same_r2 {
            self.restart_overlay();
        }
        self.refresh();
        if let Some(el) = self.doc.get_element_by_id("val-time") {
            let _ = el.set_attribute("data-compute-ms", &format!("{t_compute:.2}"));
            let _ = el.set_attribute("data-panels", &self.panel_ms.clone());
        }
        self.readouts();
        if write_hash {
            self.write_hash(&man);
        }
        self.set_text("val-time", &format!("{:.1}", now() - t0));
        self.set_state("ready");
    }

    /// Redraws every panel, reporting a drawing failure in `#error`.
    fn refresh(&mut self) {
        if let Err(e) = self.redraw() {
            self.error(&e);
        }
    }

    /// Writes the manipulator into the URL hash (a history entry).
    fn write_hash(&self, man: &Manipulator) {
        if let Some(w) = web_sys::window() {
            let _ = w.location().set_hash(&hash::format(man)[1..]);
        }
    }

    fn redraw(&mut self) -> Result<(), String> {
        let Some(sel) = self.sel.as_ref() else {
            return Ok(());
        };
        let man = sel.man;
        let t0 = now();
        self.draw_map()?;
        let Some(sel) = self.sel.as_ref() else {
            return Ok(());
        };
        let (picked, marks, postures) = match &self.anim {
            Some(a) => {
                let q = a.path[a.frame.min(a.path.len() - 1)];
                let t = a.trajectory[a.frame.min(a.trajectory.len() - 1)];
                (Some((t[0], t[1])), vec![[q[1], q[2]]], vec![q])
            }
            None => (self.picked, self.marks.clone(), self.postures.clone()),
        };
        let t1 = now();
        let trail: Vec<[f64; 2]> = self
            .anim
            .as_ref()
            .map(|a| a.trajectory[..=a.frame.min(a.trajectory.len() - 1)].to_vec())
            .unwrap_or_default();
        self.sec_view = Some(section::draw(&self.sec, &sel.analysis, picked, &trail)?);
        let t2 = now();
        let path: Vec<[f64; 2]> = self
            .anim
            .as_ref()
            .map(|a| a.path.iter().map(|q| [q[1], q[2]]).collect())
            .unwrap_or_default();
        let jm = joint_space::Marks {
            max_at: sel.kinv.max_at,
            marks: &marks,
            path: &path,
            heat: self.heat,
        };
        self.joint_view = Some(joint_space::draw(&self.joint, &man, &sel.aspects, &jm)?);
        let t3 = now();
        if let Some(c) = &self.arm {
            if postures.is_empty() {
                // by default, the best-conditioned posture
                let q = [0.0, sel.kinv.max_at[0], sel.kinv.max_at[1]];
                arm::draw(
                    c,
                    &man,
                    &[q],
                    "posture of max K⁻¹ (click the section for others)",
                )?;
            } else {
                arm::draw(
                    c,
                    &man,
                    &postures,
                    &format!("{} posture(s)", postures.len()),
                )?;
            }
        }
        self.panel_ms = format!(
            "map={:.1} section={:.1} joint={:.1} arm={:.1}",
            t1 - t0,
            t2 - t1,
            t3 - t2,
            now() - t3
        );
        Ok(())
    }

    fn draw_map(&mut self) -> Result<(), String> {
        let Some(sel) = self.sel.as_ref() else {
            return Ok(());
        };
        let man = sel.man;
        let vmax = self.overlay.as_ref().map(|o| o.vmax()).unwrap_or(1.0);
        if let Some(el) = self.doc.get_element_by_id("overlay-scale") {
            match &self.overlay {
                Some(o) => {
                    let _ = el.remove_attribute("hidden");
                    let label = o.plan.index.label();
                    self.set_text("overlay-name", label);
                    self.set_text("overlay-max", &format!("{vmax:.3}"));
                }
                None => {
                    let _ = el.set_attribute("hidden", "");
                }
            }
        }
        let data = self.overlay.as_ref().map(|o| param_map::OverlayData {
            grid: &o.plan.grid,
            values: &o.plan.values,
            vmax,
        });
        self.map_view = Some(param_map::draw(
            &self.map,
            man.r2,
            self.window,
            (man.d3, man.d4),
            &mut self.cache,
            data,
        )?);
        Ok(())
    }

    /// Cancels the running overlay (if any) and starts the chosen one for
    /// the current r2 and window.
    fn restart_overlay(&mut self) {
        self.gen = self.gen.wrapping_add(1);
        self.overlay = None;
        if self.overlay_choice == "none" {
            self.set_text("overlay-status", "");
            return;
        }
        if self.workers.is_empty() {
            self.error("web workers are unavailable: iso-value overlays are off");
            return;
        }
        let r2 = self.current().r2;
        let n = if self.overlay_choice == "prop4" {
            64
        } else {
            200
        };
        let w = self.window;
        let grid = match Grid::new(w.d3, w.d4, n, n * 52 / 64) {
            Ok(g) => g,
            Err(e) => return self.error(&e.to_string()),
        };
        match Overlay::new(&self.overlay_choice, r2, grid, self.gen, now()) {
            Ok(o) => self.overlay = Some(o),
            Err(e) => return self.error(&e),
        }
        self.set_text("overlay-status", "computing…");
        if let Some(el) = self.doc.get_element_by_id("overlay-status") {
            let _ = el.remove_attribute("data-coarse-ms");
            let _ = el.remove_attribute("data-full-ms");
        }
        for k in 0..self.workers.len() {
            self.dispatch(k);
        }
    }

    fn dispatch(&mut self, k: usize) {
        let Some(job) = self.overlay.as_mut().and_then(|o| o.next_job()) else {
            return;
        };
        post(&self.workers[k], &job);
    }

    fn on_chunk(&mut self, k: usize, data: JsValue) {
        let get = |key: &str| js_sys::Reflect::get(&data, &JsValue::from_str(key)).ok();
        let gen = get("gen").and_then(|v| v.as_f64()).unwrap_or(-1.0) as i64;
        if gen != self.gen as i64 || self.overlay.is_none() {
            return; // a cancelled map
        }
        if let Some(err) = get("error").and_then(|v| v.as_string()) {
            self.error(&format!("worker: {err}"));
            return;
        }
        let start = get("start").and_then(|v| v.as_f64()).unwrap_or(0.0) as usize;
        let values = get("values")
            .map(|v| js_sys::Float64Array::from(v).to_vec())
            .unwrap_or_default();
        let t = now();
        let (milestone, done, coarse, full) = {
            let Some(o) = self.overlay.as_mut() else {
                return;
            };
            let m = o.receive(start, &values, t);
            (m, o.done(), o.coarse_ms, o.full_ms)
        };
        self.dispatch(k);
        if milestone || done || t - self.last_overlay_draw > 200.0 {
            self.last_overlay_draw = t;
            if let Err(e) = self.draw_map() {
                self.error(&e);
            }
        }
        if let Some(el) = self.doc.get_element_by_id("overlay-status") {
            if let Some(c) = coarse {
                let _ = el.set_attribute("data-coarse-ms", &format!("{c:.0}"));
            }
            if let Some(f) = full {
                let _ = el.set_attribute("data-full-ms", &format!("{f:.0}"));
            }
            let o = self.overlay.as_ref();
            let pct = o.map(|o| 100.0 * o.received as f64 / o.plan.pending().len().max(1) as f64);
            let txt = match (coarse, full) {
                (_, Some(f)) => format!(
                    "done in {:.1} s (coarse picture after {:.0} ms)",
                    f / 1e3,
                    coarse.unwrap_or(f)
                ),
                (Some(c), None) => format!(
                    "{:.0} % (coarse picture after {c:.0} ms)",
                    pct.unwrap_or(0.0)
                ),
                _ => format!("{:.0} %", pct.unwrap_or(0.0)),
            };
            el.set_text_content(Some(&txt));
        }
    }

    fn stop_anim(&mut self) {
        if let Some(a) = self.anim.take() {
            if let Some(w) = web_sys::window() {
                w.clear_interval_with_handle(a.interval);
            }
        }
    }

    fn start_posture_change(&mut self, app: &Shared) {
        self.stop_anim();
        let Some(sel) = self.sel.as_ref() else { return };
        let man = sel.man;
        match posture_change_in(&sel.analysis, &sel.aspects) {
            Ok(pc) => {
                let trajectory = section_trajectory(&man, &pc.path);
                let a = app.clone();
                let cb = Closure::<dyn FnMut()>::new(move || {
                    if let Ok(mut s) = a.try_borrow_mut() {
                        s.anim_step();
                    }
                });
                let interval = web_sys::window()
                    .and_then(|w| {
                        w.set_interval_with_callback_and_timeout_and_arguments_0(
                            cb.as_ref().unchecked_ref(),
                            30,
                        )
                        .ok()
                    })
                    .unwrap_or(0);
                cb.forget();
                self.set_text(
                    "posture-msg",
                    &format!(
                        "Cuspidal: two postures of (ρ, z) = ({:.3}, {:.3}) lie in aspect {}; the \
                         path joins them without meeting det J = 0 (the end point loops around a cusp).",
                        pc.target[0],
                        pc.target[1],
                        pc.aspect + 1
                    ),
                );
                self.anim = Some(Anim {
                    path: pc.path,
                    trajectory,
                    frame: 0,
                    interval,
                });
            }
            Err(NoPostureChange::NotCuspidal) => self.set_text(
                "posture-msg",
                "Not cuspidal: the workspace has no cusp, so every aspect holds at most one \
                 posture of each point — changing posture requires crossing a singularity.",
            ),
            Err(NoPostureChange::NotFound) => self.set_text(
                "posture-msg",
                "Cuspidal, but no singularity-free path was found at this resolution.",
            ),
        }
    }

    fn anim_step(&mut self) {
        let Some(a) = self.anim.as_mut() else { return };
        let n = a.path.len();
        // about 4 s for the whole path, whatever its length
        let step = (n / 130).max(1);
        a.frame += step;
        let finished = a.frame >= n - 1;
        if finished {
            a.frame = n - 1;
        }
        self.refresh();
        if finished {
            if let Some(a) = self.anim.take() {
                if let Some(w) = web_sys::window() {
                    w.clear_interval_with_handle(a.interval);
                }
                // keep the final postures on screen
                self.postures = vec![a.path[0], a.path[n - 1]];
                self.marks = self.postures.iter().map(|q| [q[1], q[2]]).collect();
                let t = a.trajectory[n - 1];
                self.picked = Some((t[0], t[1]));
            }
        }
    }

    fn readouts(&self) {
        let Some(s) = self.sel.as_ref() else { return };
        let g = &s.geometry;
        self.set_text("val-d3", &fmt4(s.man.d3));
        self.set_text("val-d4", &fmt4(s.man.d4));
        self.set_text("val-r2", &fmt4(s.man.r2));
        self.set_text("val-wt", s.class.wt.label());
        self.set_text("val-domain", &s.class.domain.to_string());
        self.set_text("val-cusps", &g.cusps.to_string());
        self.set_text("val-nodes", &g.nodes.to_string());
        self.set_text("val-aspects", &g.aspects.to_string());
        self.set_text("val-cavity", if g.cavity { "yes" } else { "no" });
        self.set_text("val-generic", if g.generic { "yes" } else { "no" });
        self.set_text("val-axial-void", if g.axial_void { "yes" } else { "no" });
        self.set_text(
            "val-quaternary",
            if g.four_solution_region {
                "quaternary"
            } else {
                "binary"
            },
        );
        self.set_text(
            "val-triplet",
            &format!(
                "({}, {}, {})",
                g.regions.cavities, g.regions.two, g.regions.four
            ),
        );
        self.set_text("val-kinv-mean", &fmt4(s.kinv.mean));
        self.set_text("val-kinv-max", &fmt4(s.kinv.max));
        self.set_text("val-prop4", &fmt4(s.props.prop4));
        self.set_text("val-prop2", &fmt4(s.props.prop2));
        self.set_text("val-prop-reach", &fmt4(s.props.prop_reachable));
        self.set_text("val-vol4", &fmt4(s.props.vol4));
        self.set_text("val-vol2", &fmt4(s.props.vol2));
        self.set_text("val-vol-reach", &fmt4(s.props.vol_reachable));
        let (c, n) = s.class.wt.cusps_nodes();
        let agree = c as usize == g.cusps && n as usize == g.nodes;
        let near = s.nearest.near_boundary();
        self.set_text("val-surface", &s.nearest.to_string());
        for id in ["val-cusps", "val-nodes", "val-wt", "val-surface"] {
            if let Some(e) = self.doc.get_element_by_id(id) {
                let _ = e.class_list().toggle_with_force("near-boundary", near);
            }
        }
        self.set_text(
            "val-agree",
            &if near {
                format!(
                    "near a boundary ({}): closer than 0.01 % to a surface the cusp and \
                     node counts are not certain{}",
                    s.nearest,
                    if agree {
                        ""
                    } else {
                        " (the computed geometry differs from the tables)"
                    }
                )
            } else if s.man.r2 == 0.0 {
                "r2 = 0 is non-generic (the singular branches meet): the geometry shown is the \
                 limit r2 → 0⁺"
                    .to_string()
            } else if agree {
                "surfaces and geometry agree".to_string()
            } else {
                "analytic class and computed geometry differ".to_string()
            },
        );
        if let (Ok(r2s), Ok(r2n)) = (
            by_id::<HtmlInputElement>(&self.doc, "r2-slider"),
            by_id::<HtmlInputElement>(&self.doc, "r2-input"),
        ) {
            r2s.set_value(&fmt4(s.man.r2));
            r2n.set_value(&fmt4(s.man.r2));
        }
        for (id, v) in [("d3-input", s.man.d3), ("d4-input", s.man.d4)] {
            if let Ok(i) = by_id::<HtmlInputElement>(&self.doc, id) {
                i.set_value(&fmt4(v));
            }
        }
    }

    fn current(&self) -> Manipulator {
        self.sel.as_ref().map(|s| s.man).unwrap_or(Manipulator {
            d3: hash::DEFAULT.0,
            d4: hash::DEFAULT.1,
            r2: hash::DEFAULT.2,
        })
    }

    fn try_select(&mut self, d3: f64, d4: f64, r2: f64, write_hash: bool) {
        match Manipulator::new(d3, d4, r2) {
            Ok(m) => {
                self.error("");
                self.select(m, write_hash);
            }
            Err(e) => self.error(&format!("{e} — keeping the last valid manipulator")),
        }
    }

    fn map_event(&mut self, ev: &MouseEvent, write_hash: bool) {
        let Some(v) = self.map_view else { return };
        let (u, w) = canvas_xy(&self.map, ev);
        if let Some((d3, d4)) = v.to_value(u, w) {
            let r2 = self.current().r2;
            self.try_select(round4(d3), round4(d4), r2, write_hash);
        }
    }

    fn hover(&self, ev: &MouseEvent) {
        let Some(v) = self.map_view else { return };
        let (u, w) = canvas_xy(&self.map, ev);
        let text = match v.to_value(u, w) {
            Some((d3, d4)) => match Manipulator::new(d3, d4, self.current().r2) {
                Ok(m) => format!("d3 = {d3:.3}, d4 = {d4:.3}: {}", classify(&m).wt.label()),
                Err(_) => String::new(),
            },
            None => String::new(),
        };
        self.set_text("hover", &text);
    }

    /// Hover on the section: the point and its number of inverse solutions.
    fn section_hover(&self, ev: &MouseEvent) {
        let (Some(v), Some(sel)) = (self.sec_view, self.sel.as_ref()) else {
            return;
        };
        let (u, w) = canvas_xy(&self.sec, ev);
        let text = match v.to_value(u, w) {
            Some((rho, z)) if rho >= 0.0 => format!(
                "ρ = {rho:.3}, z = {z:.3}: {} inverse solutions",
                ik::solution_count(&sel.man, rho, z)
            ),
            _ => String::new(),
        };
        self.set_text("section-hover", &text);
    }

    /// Hover on the joint space: the configuration, its aspect and K⁻¹.
    fn joint_hover(&self, ev: &MouseEvent) {
        let (Some(v), Some(sel)) = (self.joint_view, self.sel.as_ref()) else {
            return;
        };
        let (u, w) = canvas_xy(&self.joint, ev);
        let text = match v.to_value(u, w) {
            Some((t2, t3)) => {
                let (r2, r3) = (t2.to_radians(), t3.to_radians());
                format!(
                    "θ2 = {t2:.1}°, θ3 = {t3:.1}°: aspect {} of {}, K⁻¹ = {:.4}",
                    sel.aspects.label(r2, r3) + 1,
                    sel.aspects.count(),
                    ortho3r_core::indices::kinv(&sel.man, r2, r3)
                )
            }
            None => String::new(),
        };
        self.set_text("joint-hover", &text);
    }

    fn section_click(&mut self, ev: &MouseEvent) {
        let (Some(v), Some(sel)) = (self.sec_view, self.sel.as_ref()) else {
            return;
        };
        let (u, w) = canvas_xy(&self.sec, ev);
        let Some((rho, z)) = v.to_value(u, w) else {
            return;
        };
        let man = sel.man;
        match ik::solve(&man, [rho, 0.0, z]) {
            Ok(sol) => {
                self.stop_anim();
                self.marks = sol.solutions.iter().map(|q| [q[1], q[2]]).collect();
                self.postures = sol.solutions.clone();
                self.picked = Some((rho, z));
                let list: Vec<String> = sol
                    .solutions
                    .iter()
                    .map(|q| {
                        format!(
                            "({:.1}°, {:.1}°, {:.1}°)",
                            q[0].to_degrees(),
                            q[1].to_degrees(),
                            q[2].to_degrees()
                        )
                    })
                    .collect();
                self.set_text(
                    "ik-out",
                    &format!(
                        "ρ = {rho:.3}, z = {z:.3}: {} solutions {}",
                        sol.count(),
                        list.join(" ")
                    ),
                );
                self.refresh();
            }
            Err(e) => self.error(&e.to_string()),
        }
    }
}

fn post(worker: &Worker, job: &Job) {
    match serde_wasm_bindgen::to_value(job) {
        Ok(v) => {
            let _ = worker.post_message(&v);
        }
        Err(e) => web_sys::console::error_1(&e.into()),
    }
}

/// Starts one module worker per core (at most 4) running `worker.js`.
fn start_workers(app: &Shared) {
    let n = web_sys::window()
        .map(|w| w.navigator().hardware_concurrency())
        .unwrap_or(2.0)
        .clamp(1.0, 4.0) as usize;
    let opts = WorkerOptions::new();
    opts.set_type(WorkerType::Module);
    for k in 0..n {
        let Ok(w) = Worker::new_with_options("./worker.js", &opts) else {
            continue;
        };
        let a = app.clone();
        let cb = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
            if let Ok(mut s) = a.try_borrow_mut() {
                s.on_chunk(k, e.data());
            }
        });
        w.set_onmessage(Some(cb.as_ref().unchecked_ref()));
        cb.forget();
        app.borrow_mut().workers.push(w);
    }
}

fn round4(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}

fn now() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// Mouse position in canvas pixels (accounts for CSS scaling).
fn canvas_xy(c: &HtmlCanvasElement, ev: &MouseEvent) -> (f64, f64) {
    let r = c.get_bounding_client_rect();
    let sx = c.width() as f64 / r.width().max(1.0);
    let sy = c.height() as f64 / r.height().max(1.0);
    (
        (ev.client_x() as f64 - r.left()) * sx,
        (ev.client_y() as f64 - r.top()) * sy,
    )
}

fn listen<E: JsCast + 'static>(
    target: &web_sys::EventTarget,
    name: &str,
    app: &Shared,
    f: impl Fn(&mut App, E) + 'static,
) -> Result<(), String> {
    let app = app.clone();
    let cb = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
        if let Ok(e) = e.dyn_into::<E>() {
            if let Ok(mut a) = app.try_borrow_mut() {
                f(&mut a, e);
            }
        }
    });
    target
        .add_event_listener_with_callback(name, cb.as_ref().unchecked_ref())
        .map_err(js_err)?;
    cb.forget();
    Ok(())
}

impl App {
    /// The SVG document of a panel (same drawing code, vector backend).
    fn panel_svg(&self, id: &str) -> Result<String, String> {
        let sel = self.sel.as_ref().ok_or("nothing selected")?;
        let man = sel.man;
        let size = |c: &HtmlCanvasElement| (c.width(), c.height());
        match id {
            "param-map" => {
                let (w, h) = size(&self.map);
                let vmax = self.overlay.as_ref().map(|o| o.vmax()).unwrap_or(1.0);
                let data = self.overlay.as_ref().map(|o| param_map::OverlayData {
                    grid: &o.plan.grid,
                    values: &o.plan.values,
                    vmax,
                });
                param_map::svg(man.r2, self.window, (man.d3, man.d4), data, w, h)
            }
            "section" => {
                let (w, h) = size(&self.sec);
                section::svg(&sel.analysis, w, h, self.picked)
            }
            "joint-space" => {
                let (w, h) = size(&self.joint);
                let jm = joint_space::Marks {
                    max_at: sel.kinv.max_at,
                    marks: &self.marks,
                    path: &[],
                    heat: self.heat,
                };
                joint_space::svg(&man, &sel.aspects, &jm, w, h)
            }
            _ => Err(format!("no SVG export for {id}")),
        }
    }
}

/// Wires every `<button data-KEY="target">` to `action(app, target)`;
/// an error goes to `#error`.
fn on_buttons(
    doc: &Document,
    app: &Shared,
    key: &str,
    action: fn(&mut App, &str) -> Result<(), String>,
) -> Result<(), String> {
    let buttons = doc
        .query_selector_all(&format!("button[data-{key}]"))
        .map_err(js_err)?;
    for k in 0..buttons.length() {
        let Some(btn) = buttons
            .item(k)
            .and_then(|n| n.dyn_into::<HtmlElement>().ok())
        else {
            continue;
        };
        let target = btn
            .get_attribute(&format!("data-{key}"))
            .unwrap_or_default();
        listen::<web_sys::Event>(&btn.into(), "click", app, move |a, _| {
            if let Err(e) = action(a, &target) {
                a.error(&e);
            }
        })?;
    }
    Ok(())
}

/// Downloads an SVG document as `<id>.svg`.
fn download_svg(doc: &Document, id: &str, svg: &str) -> Result<(), String> {
    let parts = js_sys::Array::of1(&JsValue::from_str(svg));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type("image/svg+xml");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts).map_err(js_err)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js_err)?;
    let a: web_sys::HtmlAnchorElement = doc
        .create_element("a")
        .map_err(js_err)?
        .dyn_into()
        .map_err(|_| "not an anchor".to_string())?;
    a.set_href(&url);
    a.set_download(&format!("{id}.svg"));
    a.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

/// Downloads a canvas as PNG (`<id>.png`).
fn export_png(doc: &Document, id: &str) -> Result<(), String> {
    let c: HtmlCanvasElement = by_id(doc, id)?;
    let url = c.to_data_url_with_type("image/png").map_err(js_err)?;
    let a: web_sys::HtmlAnchorElement = doc
        .create_element("a")
        .map_err(js_err)?
        .dyn_into()
        .map_err(|_| "not an anchor".to_string())?;
    a.set_href(&url);
    a.set_download(&format!("{id}.png"));
    a.click();
    Ok(())
}

fn input_value(doc: &Document, id: &str) -> Option<String> {
    by_id::<HtmlInputElement>(doc, id).ok().map(|i| i.value())
}

fn parse_field(doc: &Document, id: &str, name: &str) -> Result<f64, String> {
    let s = input_value(doc, id).unwrap_or_default();
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("{name} = \"{s}\" is not a number"))
}

fn wire(app: &Shared) -> Result<(), String> {
    let a = app.borrow();
    let map: web_sys::EventTarget = a.map.clone().into();
    let sec: web_sys::EventTarget = a.sec.clone().into();
    let a_joint = a.joint.clone();
    let doc = a.doc.clone();
    drop(a);
    listen::<MouseEvent>(&map, "mousedown", app, |a, e| {
        a.dragging = true;
        a.map_event(&e, false);
    })?;
    listen::<MouseEvent>(&map, "mousemove", app, |a, e| {
        a.hover(&e);
        if a.dragging && e.buttons() & 1 == 1 {
            a.map_event(&e, false);
        }
    })?;
    listen::<MouseEvent>(&map, "mouseup", app, |a, e| {
        a.dragging = false;
        a.map_event(&e, true);
    })?;
    listen::<MouseEvent>(&map, "mouseleave", app, |a, _| {
        if a.dragging {
            a.dragging = false;
            a.write_hash(&a.current());
        }
    })?;
    listen::<web_sys::WheelEvent>(&map, "wheel", app, |a, e| {
        e.prevent_default();
        let Some(v) = a.map_view else { return };
        let (u, w) = canvas_xy(&a.map, &e);
        if let Some((cx, cy)) = v.to_value(u, w) {
            let f = if e.delta_y() > 0.0 { 1.25 } else { 0.8 };
            a.window = a.window.zoom(cx, cy, f);
            a.restart_overlay();
            a.refresh();
        }
    })?;
    listen::<MouseEvent>(&sec, "click", app, |a, e| a.section_click(&e))?;
    listen::<MouseEvent>(&sec, "mousemove", app, |a, e| a.section_hover(&e))?;
    let joint: web_sys::EventTarget = a_joint.into();
    listen::<MouseEvent>(&joint, "mousemove", app, |a, e| a.joint_hover(&e))?;
    let win: web_sys::EventTarget = web_sys::window().ok_or("no window")?.into();
    listen::<web_sys::Event>(&win, "hashchange", app, |a, _| {
        let h = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        a.load_hash(&h);
    })?;
    listen::<web_sys::KeyboardEvent>(&map, "keydown", app, |a, e| {
        let m = a.current();
        let step = 0.01 * (a.window.d3.1 - a.window.d3.0);
        let (d3, d4) = match e.key().as_str() {
            "ArrowLeft" => (m.d3 - step, m.d4),
            "ArrowRight" => (m.d3 + step, m.d4),
            "ArrowUp" => (m.d3, m.d4 + step),
            "ArrowDown" => (m.d3, m.d4 - step),
            _ => return,
        };
        e.prevent_default();
        a.try_select(round4(d3), round4(d4), m.r2, true);
    })?;
    if let Some(el) = doc.get_element_by_id("reset-view") {
        listen::<web_sys::Event>(&el.into(), "click", app, |a, _| {
            a.window = Window::DEFAULT;
            a.restart_overlay();
            a.refresh();
        })?;
    }
    for id in ["r2-slider", "r2-input"] {
        if let Some(el) = doc.get_element_by_id(id) {
            let event = if id == "r2-slider" { "input" } else { "change" };
            let id = id.to_string();
            listen::<web_sys::Event>(&el.into(), event, app, move |a, _| {
                match parse_field(&a.doc, &id, "r2") {
                    Ok(r2) => {
                        let m = a.current();
                        a.try_select(m.d3, m.d4, r2, true);
                    }
                    Err(e) => a.error(&format!("{e} — keeping the last valid manipulator")),
                }
            })?;
        }
    }
    if let Some(el) = doc.get_element_by_id("apply") {
        listen::<web_sys::Event>(&el.into(), "click", app, |a, _| {
            let vals = (
                parse_field(&a.doc, "d3-input", "d3"),
                parse_field(&a.doc, "d4-input", "d4"),
                parse_field(&a.doc, "r2-input", "r2"),
            );
            match vals {
                (Ok(d3), Ok(d4), Ok(r2)) => a.try_select(d3, d4, r2, true),
                (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => {
                    a.error(&format!("{e} — keeping the last valid manipulator"))
                }
            }
        })?;
    }
    if let Some(el) = doc.get_element_by_id("overlay") {
        listen::<web_sys::Event>(&el.into(), "change", app, |a, _| {
            if let Ok(sel) = by_id::<HtmlSelectElement>(&a.doc, "overlay") {
                a.overlay_choice = sel.value();
            }
            a.restart_overlay();
            a.refresh();
        })?;
    }
    if let Some(el) = doc.get_element_by_id("kinv-heat") {
        listen::<web_sys::Event>(&el.into(), "change", app, |a, _| {
            a.heat = by_id::<HtmlInputElement>(&a.doc, "kinv-heat")
                .map(|i| i.checked())
                .unwrap_or(false);
            a.refresh();
        })?;
    }
    if let Some(el) = doc.get_element_by_id("posture") {
        let shared = app.clone();
        listen::<web_sys::Event>(&el.into(), "click", app, move |a, _| {
            a.start_posture_change(&shared);
        })?;
    }
    on_buttons(&doc, app, "export-svg", |a, target| {
        let svg = a.panel_svg(target)?;
        if let Some(el) = a.doc.get_element_by_id("last-svg") {
            let _ = el.set_attribute("data-bytes", &svg.len().to_string());
            let _ = el.set_attribute("data-panel", target);
        }
        download_svg(&a.doc, target, &svg)
    })?;
    on_buttons(&doc, app, "export", |a, target| export_png(&a.doc, target))?;
    Ok(())
}
