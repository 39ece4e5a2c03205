//! The parameter map over any two of d3, d4, r2, r3, α2, α3: its axes as
//! the page and the URL hold them (`mx=NAME:MIN:MAX&my=NAME:MIN:MAX`,
//! absent: d3 × d4), and the class map computed in the web workers, coarse
//! first and refined where the class changes.
//!
//! The main thread keeps the plan (a core [`ClassPlan`]) and hands out
//! chunks of its order to the idle workers as [`ClassJob`]s; each worker
//! classifies its cells ([`answer`], core only) and replies with a
//! [`ClassReply`]. A generation number drops the replies of a cancelled
//! map (the axes or a parameter not mapped changed).
//!
//! The map is shown instead of the family's d3 × d4 map when its axes are
//! not the default or the robot is not of the family (its d3 × d4 plane is
//! then a class map too: the family's WT regions do not apply).

use crate::model::dealer::{deal, job_len, Dealer};
pub use crate::model::map_axes::{default_range, AxisRange, MapAxes, COLUMNS, ROWS};
use ortho3r_core::maps::class_plan::ClassPlan;
use ortho3r_core::maps::classes::{CellClass, ClassMap, MapSpec, RobotParams};
use serde::{Deserialize, Serialize};

/// Cells in a job after the first level (a few tens of milliseconds each).
const CHUNK: usize = 6;

/// A class map that cannot be shown: why, and what it was asked for (the
/// axes, the parameters not mapped), so that it is not asked again.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassOff {
    /// The axes and the parameters (the mapped ones zeroed).
    pub key: (MapAxes, RobotParams),
    /// Why.
    pub why: String,
}

/// A job for a worker: cells of a class map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClassJob {
    /// Generation of the map.
    pub gen: u32,
    /// Horizontal axis and its cells.
    pub x: (AxisRange, usize),
    /// Vertical axis and its cells.
    pub y: (AxisRange, usize),
    /// The parameters not mapped.
    pub fixed: RobotParams,
    /// Position of the chunk's first cell in the plan's order.
    pub start: usize,
    /// The cells as flattened `(column, row)` pairs.
    pub cells: Vec<u32>,
}

/// A worker's answer to a [`ClassJob`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClassReply {
    /// Generation of the job.
    pub gen: u32,
    /// Position of the chunk in the plan's order.
    pub start: usize,
    /// The cells' classes, or why there are none.
    pub classes: Result<Vec<CellClass>, String>,
}

/// The worker's side: classifies the job's cells (the spec validated
/// again: a job is data from outside the worker).
pub fn answer(job: &ClassJob) -> ClassReply {
    let classes = (|| {
        let spec = MapSpec::new(job.x.0.axis(job.x.1)?, job.y.0.axis(job.y.1)?, job.fixed)
            .map_err(|e| e.to_string())?;
        job.cells
            .chunks_exact(2)
            .map(|c| {
                let (i, j) = (c[0] as usize, c[1] as usize);
                if i >= spec.x.n || j >= spec.y.n {
                    return Err(format!("cell ({i}, {j}) is outside the map"));
                }
                let p = spec.params_at(spec.x.centre(i), spec.y.centre(j));
                let r = p.robot().map_err(|e| e.to_string())?;
                Ok(CellClass::of(&r))
            })
            .collect()
    })();
    ClassReply {
        gen: job.gen,
        start: job.start,
        classes,
    }
}

/// A class map being computed or computed.
#[derive(Debug, Clone)]
pub struct ClassRun {
    /// The plan and the classes.
    pub plan: ClassPlan,
    /// The axes.
    pub axes: MapAxes,
    /// Generation.
    pub gen: u32,
    next: usize,
    first: usize,
    received: usize,
    workers: usize,
    t0: f64,
    /// Time to the first picture (ms): the first level received.
    pub first_ms: Option<f64>,
    /// Time to the full map (ms).
    pub full_ms: Option<f64>,
    /// Why the map stopped, if it did.
    pub failed: Option<String>,
    /// The picture so far (kept between replies), and when it was built.
    picture: Option<ClassMap>,
    picture_at: f64,
    /// Its classes' colours, kept while it refines.
    colours: Vec<(CellClass, ortho3r_plot::palette::Rgb)>,
}

impl ClassRun {
    /// A new run of `spec` (of `axes`) for `workers` workers.
    pub fn new(axes: MapAxes, spec: MapSpec, gen: u32, t0: f64, workers: usize) -> ClassRun {
        let plan = ClassPlan::new(spec);
        ClassRun {
            first: plan.available(),
            plan,
            axes,
            gen,
            next: 0,
            received: 0,
            workers: workers.max(1),
            t0,
            first_ms: None,
            full_ms: None,
            failed: None,
            picture: None,
            picture_at: f64::NEG_INFINITY,
            colours: Vec::new(),
        }
    }

    /// Jobs for every worker with room (see `Overlay::dispatch`: the same
    /// limits, the same shared `load`).
    pub fn dispatch(&mut self, load: &mut [u8]) -> Vec<(usize, ClassJob)> {
        if self.failed.is_some() {
            return Vec::new();
        }
        deal(self, load)
    }

    /// Stores the classes of the job starting at `start`; `true` when the
    /// picture changed enough to redraw (a level completed).
    pub fn receive(
        &mut self,
        start: usize,
        classes: &[CellClass],
        now: f64,
    ) -> Result<bool, String> {
        if start + classes.len() > self.next {
            return Err(format!(
                "a reply for cells {start}..{} of {} handed out",
                start + classes.len(),
                self.next
            ));
        }
        let mut level = false;
        for (k, c) in classes.iter().enumerate() {
            level |= self.plan.set(start + k, *c).map_err(|e| e.to_string())?;
        }
        self.received += classes.len();
        if self.first_ms.is_none() && self.received >= self.first {
            self.first_ms = Some(now - self.t0);
        }
        if self.full_ms.is_none() && self.plan.is_done() {
            self.full_ms = Some(now - self.t0);
        }
        // the picture (32,400 cells and their classes' colours) is rebuilt
        // when a level completes, and at most every 300 ms between
        if level || self.plan.is_done() || self.picture.is_none() || now - self.picture_at > 300.0 {
            self.picture = self.plan.picture();
            self.picture_at = now;
            if let Some(p) = &self.picture {
                self.colours = ortho3r_plot::class_map::keep_colours(&self.colours, p);
            }
        }
        Ok(level)
    }

    /// Stops the map (the cells so far stay).
    pub fn fail(&mut self, why: String) {
        self.failed.get_or_insert(why);
    }

    /// The map as far as it is known (`None` before the first level).
    pub fn picture(&self) -> Option<&ClassMap> {
        self.picture.as_ref()
    }

    /// Which picture [`ClassRun::picture`] is: its generation and when it
    /// was built (equal versions, equal pictures).
    pub fn picture_version(&self) -> (u32, u64) {
        (self.gen, self.picture_at.to_bits())
    }

    /// The colours of the picture's classes (in the order of its classes;
    /// a class keeps its colour while the map refines).
    pub fn colours(&self) -> &[(CellClass, ortho3r_plot::palette::Rgb)] {
        &self.colours
    }

    /// Every cell final.
    pub fn done(&self) -> bool {
        self.full_ms.is_some()
    }

    /// The status line.
    pub fn status(&self) -> String {
        let total = self.plan.spec.x.n * self.plan.spec.y.n;
        let secs = |t: Option<f64>| t.map(|t| format!("{:.2} s", t / 1000.0));
        let (x, y) = (self.axes.x.param.symbol(), self.axes.y.param.symbol());
        let n = self.plan.computed();
        let first = secs(self.first_ms).map_or(String::new(), |t| format!(", first picture {t}"));
        match (secs(self.full_ms), &self.failed) {
            (_, Some(why)) => format!("class map {x} × {y} stopped ({n} robots classified): {why}"),
            (Some(t), None) => format!(
                "class map {x} × {y} complete in {t}{first} (adaptive: {n} of {total} cells \
                 classified, the others filled between them)"
            ),
            (None, None) => format!(
                "class map {x} × {y}: refining where the class changes… ({n} robots classified{first})"
            ),
        }
    }
}

impl Dealer for ClassRun {
    type Job = ClassJob;

    fn coarse_left(&self) -> bool {
        self.next < self.first
    }

    fn next_job(&mut self) -> Option<ClassJob> {
        let total = self.plan.available();
        if self.next >= total {
            return None;
        }
        let n = job_len(self.next, self.first, total, CHUNK, self.workers);
        let spec = self.plan.spec;
        let cells = self.plan.order()[self.next..self.next + n]
            .iter()
            .flat_map(|&(i, j)| [i, j])
            .collect();
        let job = ClassJob {
            gen: self.gen,
            x: (self.axes.x, spec.x.n),
            y: (self.axes.y, spec.y.n),
            fixed: spec.fixed,
            start: self.next,
            cells,
        };
        self.next += n;
        Some(job)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_round_trip_through_the_hash_and_refuse_nonsense() {
        let a = MapAxes::parse("d3:0.5:4", "alpha3:60:120").unwrap();
        let h = a.hash_part();
        assert_eq!(h, "&mx=d3:0.5:4&my=alpha3:60:120");
        assert_eq!(MapAxes::from_hash(&format!("#d3=2{h}")), Some(Ok(a)));
        assert_eq!(MapAxes::from_hash("#d3=2&d4=1"), None);
        assert_eq!(MapAxes::DEFAULT.hash_part(), "");
        for (x, y) in [
            ("d3:1:1", "d4:0:2"),
            ("d3:0:2", "d3:1:2"),
            ("q:0:1", "d4:0:1"),
            ("d3:0", "d4:0:1"),
            ("alpha3:1:1e6", "d4:0:1"),
        ] {
            assert!(MapAxes::parse(x, y).is_err(), "{x} {y}");
        }
        assert!(MapAxes::from_hash("#mx=d3:0:2").unwrap().is_err());
        // a colon escaped by the address bar
        assert_eq!(
            MapAxes::from_hash("#mx=d3%3A0.5%3A4&my=alpha3:60:120"),
            Some(Ok(a))
        );
    }

    #[test]
    fn a_run_hands_out_every_cell_once_and_its_classes_equal_the_cores() {
        let axes = MapAxes::parse("d3:0.5:4", "alpha3:40:140").unwrap();
        let spec = MapSpec::new(
            axes.x.axis(40).unwrap(),
            axes.y.axis(30).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap();
        let mut run = ClassRun::new(axes, spec, 7, 0.0, 2);
        let mut load = vec![0u8; 2];
        let mut queue: Vec<(usize, ClassJob)> = run.dispatch(&mut load);
        let mut t = 0.0;
        while let Some((w, job)) = queue.pop() {
            load[w] -= 1;
            let wire = crate::model::wire::ToWorker::Classes(job.clone()).to_wire();
            let reply =
                match crate::model::wire::FromWorker::from_wire(&crate::model::wire::work(&wire)) {
                    Ok(crate::model::wire::FromWorker::Classes(r)) => r,
                    other => panic!("{other:?}"),
                };
            assert_eq!((reply.gen, reply.start), (7, job.start));
            t += 10.0;
            run.receive(reply.start, &reply.classes.unwrap(), t)
                .unwrap();
            queue.extend(run.dispatch(&mut load));
        }
        assert!(run.done() && run.first_ms.is_some(), "{}", run.status());
        let mut direct = ClassPlan::new(spec);
        direct.run().unwrap();
        assert_eq!(run.picture(), direct.picture().as_ref());
        // a job from outside: cells off the map, a broken spec
        let mut job = run.next_job_for_test();
        job.cells = vec![999, 0];
        assert!(answer(&job).classes.is_err());
        job.x.0.min = f64::NAN;
        assert!(answer(&job).classes.is_err());
    }

    impl ClassRun {
        fn next_job_for_test(&self) -> ClassJob {
            ClassJob {
                gen: self.gen,
                x: (self.axes.x, self.plan.spec.x.n),
                y: (self.axes.y, self.plan.spec.y.n),
                fixed: self.plan.spec.fixed,
                start: 0,
                cells: vec![0, 0],
            }
        }
    }
}
