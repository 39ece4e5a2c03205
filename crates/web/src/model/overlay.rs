//! Iso-value overlays computed in web workers, coarse first.
//!
//! The main thread keeps the plan (a core [`Progressive`]: adaptive, level
//! by level) and hands out chunks of its pixel order to the idle workers as
//! typed [`Job`]s; each worker runs [`chunk_values`] (core only, no drawing)
//! and answers with a typed [`Reply`]. When the last pixel of a level
//! arrives the plan grows and every idle worker gets work again. A
//! generation number drops the answers of a cancelled map (r2 or the window
//! changed). A job and its reply travel as one JSON string
//! ([`crate::model::wire`]). A map over other axes (a class map's) carries
//! them in its jobs ([`crate::model::map_axes::MapOver`]).

use crate::model::dealer::{deal, job_len, Dealer};
use ortho3r_core::maps::{Grid, MapIndex, Progressive};
use serde::{Deserialize, Serialize};

/// Local maxima of K⁻¹ on the joint torus, `(θ2, θ3)` (hints between pixels).
pub type Maxima = Vec<[f64; 2]>;

/// A job for a worker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Job {
    /// Generation of the map this job belongs to.
    pub gen: u32,
    /// The index to compute.
    pub index: MapIndex,
    /// r2 of the map.
    pub r2: f64,
    /// The map's grid.
    pub grid: Grid,
    /// Position of the chunk's first pixel in the plan's order (the main
    /// thread maps the answer back with it).
    pub start: usize,
    /// The chunk's pixels as flattened `(i, j)` pairs.
    pub pixels: Vec<u32>,
    /// Per pixel, where its evaluation may start (max K⁻¹: the maxima of
    /// its computed neighbours, see [`Progressive::hints`]); empty: none.
    #[serde(default)]
    pub hints: Vec<Maxima>,
    /// The axes of a map not of the family's d3 × d4 plane at r2.
    #[serde(default)]
    pub over: Option<crate::model::map_axes::MapOver>,
}

/// A worker's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reply {
    /// Generation of the job.
    pub gen: u32,
    /// Position of the chunk in the plan's order.
    pub start: usize,
    /// The values, or why there are none (`NaN`: outside the domain; `null`
    /// on the wire, and so is an infinity, which comes back as `NaN`).
    #[serde(with = "crate::model::wire::nan_values")]
    pub values: Result<Vec<f64>, String>,
    /// Per pixel, the maxima found (max K⁻¹; the hints of the next level).
    #[serde(default)]
    pub peaks: Vec<Maxima>,
}

/// The state of one overlay map.
#[derive(Debug, Clone)]
pub struct Overlay {
    /// The plan and the values.
    pub plan: Progressive,
    /// Generation.
    pub gen: u32,
    /// Next position of the plan's order to hand out.
    pub next: usize,
    /// Values received.
    pub received: usize,
    /// Length of the coarse level.
    pub coarse: usize,
    /// Start time (ms).
    pub t0: f64,
    /// Time to the complete coarse picture (ms): its last value received,
    /// then (see [`Overlay::drawn`]) its drawing done.
    pub coarse_ms: Option<f64>,
    /// Time to the full map (ms), likewise.
    pub full_ms: Option<f64>,
    /// The coarse picture and the full map drawn (their times final).
    drawn: (bool, bool),
    /// Chunk size.
    pub chunk: usize,
    /// Workers the coarse level is split over.
    workers: usize,
    /// Why the map stopped (a worker's error), if it did.
    pub failed: Option<String>,
    /// The axes of a class map it is drawn on (`None`: the family's map).
    pub over: Option<crate::model::map_axes::MapOver>,
}

impl Overlay {
    /// A new overlay of `index` over `grid`, for `workers` workers.
    pub fn new(
        index: MapIndex,
        r2: f64,
        grid: Grid,
        gen: u32,
        t0: f64,
        workers: usize,
    ) -> Result<Overlay, String> {
        let plan = Progressive::new(grid, index, r2).map_err(|e| e.to_string())?;
        let coarse = plan.coarse_len();
        let chunk = match index {
            MapIndex::Prop4 => 16,
            _ => 32,
        };
        Ok(Overlay {
            plan,
            gen,
            next: 0,
            received: 0,
            coarse,
            t0,
            coarse_ms: None,
            full_ms: None,
            drawn: (false, false),
            chunk,
            workers: workers.max(1),
            failed: None,
            over: None,
        })
    }

    /// Jobs for every worker with fewer than [`IN_FLIGHT`](crate::model::dealer::IN_FLIGHT) map jobs out
    /// (while the coarse level lasts: [`COARSE_JOBS`](crate::model::dealer::COARSE_JOBS)), as far as the plan
    /// has pixels to hand out: `(worker, job)`, round robin. `load` counts
    /// each worker's map jobs out, of any generation (a cancelled map's jobs
    /// still occupy the worker until answered); it is raised here and
    /// lowered by the page for every reply.
    pub fn dispatch(&mut self, load: &mut [u8]) -> Vec<(usize, Job)> {
        if self.failed.is_some() {
            return Vec::new();
        }
        deal(self, load)
    }

    /// Stops the map: a worker failed on one of its jobs (the values so far
    /// stay; the status says why).
    pub fn fail(&mut self, why: String) {
        self.failed.get_or_insert(why);
    }

    /// Stores the values of the job starting at `start`; returns `true`
    /// when the coarse picture or the whole map just completed. Values that
    /// do not fit the plan are refused.
    pub fn receive(
        &mut self,
        start: usize,
        values: &[f64],
        peaks: Vec<Maxima>,
        now: f64,
    ) -> Result<bool, String> {
        if start + values.len() > self.next {
            return Err(format!(
                "a reply for pixels {start}..{} of {} handed out",
                start + values.len(),
                self.next
            ));
        }
        let mut peaks = peaks.into_iter();
        for (k, &v) in values.iter().enumerate() {
            let found = peaks.next().unwrap_or_default();
            self.plan
                .set_with_peaks(start + k, v, found)
                .map_err(|e| e.to_string())?;
        }
        self.received += values.len();
        let mut milestone = false;
        if self.coarse_ms.is_none() && self.received >= self.coarse {
            self.coarse_ms = Some(now - self.t0);
            milestone = true;
        }
        if self.full_ms.is_none() && self.plan.is_done() {
            self.full_ms = Some(now - self.t0);
            milestone = true;
        }
        Ok(milestone)
    }

    /// The map was just drawn at `now`: a coarse picture or full map
    /// completed but not drawn yet takes its time from now (what a person
    /// sees); returns `true` when a time changed.
    pub fn drawn(&mut self, now: f64) -> bool {
        let mut changed = false;
        if self.coarse_ms.is_some() && !self.drawn.0 {
            self.coarse_ms = Some(now - self.t0);
            self.drawn.0 = true;
            changed = true;
        }
        if self.full_ms.is_some() && !self.drawn.1 {
            self.full_ms = Some(now - self.t0);
            self.drawn.1 = true;
            changed = true;
        }
        changed
    }

    /// `true` when every pixel is final.
    pub fn done(&self) -> bool {
        self.full_ms.is_some()
    }

    /// Whole percent of the pixels final, rounded down (100 only when done).
    pub fn percent(&self) -> u32 {
        (100.0 * self.progress()).floor() as u32
    }

    /// Fraction of the pixels final, in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        self.plan.progress()
    }

    /// The colour scale's range: from 0 to the largest value so far (at
    /// least 1e-6).
    pub fn range(&self) -> (f64, f64) {
        let top = self
            .plan
            .values
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(1e-6, f64::max);
        (0.0, top)
    }

    /// The status line: progress, timings and the evaluations saved.
    pub fn status(&self) -> String {
        let total = self.plan.grid.w() * self.plan.grid.h();
        if let Some(why) = &self.failed {
            return format!("stopped at {} %: {why}", self.percent());
        }
        match (self.coarse_ms, self.full_ms) {
            (_, Some(f)) => format!(
                "done in {:.1} s (coarse picture after {:.0} ms; {} of {total} pixels computed, \
                 the rest interpolated)",
                f / 1e3,
                self.coarse_ms.unwrap_or(f),
                self.received
            ),
            (Some(c), None) => format!("{} % (coarse picture after {c:.0} ms)", self.percent()),
            _ => format!("{} %", self.percent()),
        }
    }
}

impl Dealer for Overlay {
    type Job = Job;

    fn coarse_left(&self) -> bool {
        self.next < self.coarse
    }

    /// The next job, if a pixel of the plan is left to hand out now.
    fn next_job(&mut self) -> Option<Job> {
        let total = self.plan.available();
        if self.next >= total {
            return None;
        }
        let n = job_len(self.next, self.coarse, total, self.chunk, self.workers);
        let pixels = self.plan.order()[self.next..self.next + n]
            .iter()
            .flat_map(|&(i, j)| [i, j])
            .collect();
        let hints = none_if_empty(
            (self.next..self.next + n)
                .map(|k| finite(self.plan.hints(k)))
                .collect(),
        );
        let job = Job {
            gen: self.gen,
            index: self.plan.index,
            r2: self.plan.r2,
            grid: self.plan.grid,
            start: self.next,
            pixels,
            hints,
            over: self.over,
        };
        self.next += n;
        Some(job)
    }
}

/// Values of a job's pixels, in order, each from its hints, with the
/// maxima found (the worker side).
pub fn chunk_values(job: &Job) -> Result<Vec<(f64, Maxima)>, String> {
    let (w, h) = (job.grid.w() as u32, job.grid.h() as u32);
    job.pixels
        .chunks_exact(2)
        .enumerate()
        .map(|(k, p)| {
            if p[0] >= w || p[1] >= h {
                return Err(format!(
                    "pixel ({}, {}) outside the {w}x{h} map",
                    p[0], p[1]
                ));
            }
            let (x, y) = job.grid.at(p[0] as usize, p[1] as usize);
            let hints = job.hints.get(k).map_or(&[][..], |v| &v[..]);
            Ok(match &job.over {
                Some(o) => job.index.value_of(&o.params(x, y), hints),
                None => job.index.value_from(x, y, job.r2, hints),
            })
        })
        .collect()
}

/// The maxima with finite coordinates (JSON has no `NaN`; a maximum
/// that is not a number is no help to a neighbour).
fn finite(mut m: Maxima) -> Maxima {
    m.retain(|p| p.iter().all(|x| x.is_finite()));
    m
}

/// Per-pixel maxima as sent: nothing at all when every pixel has none
/// (the mean K⁻¹ and area-ratio maps, the coarse levels).
fn none_if_empty(per_pixel: Vec<Maxima>) -> Vec<Maxima> {
    if per_pixel.iter().all(Vec::is_empty) {
        Vec::new()
    } else {
        per_pixel
    }
}

/// The worker's answer to a job.
pub fn answer(job: &Job) -> Reply {
    let (values, peaks) = match chunk_values(job) {
        Ok(v) => {
            let (values, peaks): (Vec<f64>, Vec<Maxima>) =
                v.into_iter().map(|(v, m)| (v, finite(m))).unzip();
            (Ok(values), none_if_empty(peaks))
        }
        Err(e) => (Err(e), Vec::new()),
    };
    Reply {
        gen: job.gen,
        start: job.start,
        values,
        peaks,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::dealer::COARSE_JOBS;

    #[test]
    fn jobs_cover_the_map_and_chunks_match_direct_values() {
        let g = Grid::new((0.5, 4.5), (0.5, 4.5), 40, 30).unwrap();
        let mut o = Overlay::new(MapIndex::KinvMax, 1.0, g, 1, 0.0, 2).unwrap();
        let mut handed = 0;
        let mut rounds = 0;
        let mut hinted = false;
        // two workers answering in turn, in reverse order of dispatch
        let mut load = [0u8; 2];
        let mut out = o.dispatch(&mut load);
        assert!(out.len() >= 2, "a job for each worker");
        while !out.is_empty() {
            rounds += 1;
            while let Some((k, job)) = out.pop() {
                handed += job.pixels.len() / 2;
                let r = answer(&job);
                let v = r.values.unwrap();
                assert_eq!(v.len(), job.pixels.len() / 2);
                hinted |= !job.hints.is_empty();
                load[k] -= 1;
                o.receive(job.start, &v, r.peaks, 1.0).unwrap();
            }
            out = o.dispatch(&mut load);
        }
        assert_eq!(load, [0, 0], "every job answered");
        assert!(o.done() && o.coarse_ms.is_some(), "after {rounds} rounds");
        // the times count to the drawing of the picture, once
        assert_eq!((o.coarse_ms, o.full_ms), (Some(1.0), Some(1.0)));
        assert!(o.drawn(5.0));
        assert_eq!((o.coarse_ms, o.full_ms), (Some(5.0), Some(5.0)));
        assert!(!o.drawn(9.0));
        assert_eq!(o.full_ms, Some(5.0));
        assert_eq!(handed, o.plan.computed());
        assert!(handed < 40 * 30);
        assert!(o.plan.values.iter().all(|v| v.is_finite()));
        // the maxima travel with the jobs: the same map as the plan run in
        // one thread, hints and all
        assert!(
            hinted,
            "the fine levels start from their neighbours' maxima"
        );
        let mut alone = Progressive::new(g, MapIndex::KinvMax, 1.0).unwrap();
        alone.run();
        assert_eq!(alone.values, o.plan.values);
        // a computed pixel equals the direct value
        let (i, j) = o.plan.order()[3];
        let (d3, d4) = g.at(i as usize, j as usize);
        assert_eq!(
            o.plan.values[j as usize * 40 + i as usize],
            MapIndex::KinvMax.value(d3, d4, 1.0)
        );
        let mut bad = Job {
            gen: 1,
            index: MapIndex::KinvMax,
            r2: 1.0,
            grid: g,
            start: 0,
            pixels: vec![40, 0],
            hints: Vec::new(),
            over: None,
        };
        assert!(chunk_values(&bad).is_err());
        bad.pixels = vec![0, 0];
        assert!(o.receive(o.next, &[0.0, 1.0], Vec::new(), 2.0).is_err());
    }

    #[test]
    fn a_cancelled_maps_jobs_still_count_and_a_failure_stops_the_map() {
        let g = Grid::new((0.0, 5.0), (0.0, 5.0), 200, 162).unwrap();
        let mut load = [0u8; 2];
        let mut old = Overlay::new(MapIndex::KinvMean, 1.0, g, 1, 0.0, 2).unwrap();
        let first = old.dispatch(&mut load);
        assert_eq!(first.len(), 2 * COARSE_JOBS as usize);
        assert_eq!(load, [COARSE_JOBS; 2]);
        // a restart while the workers hold the old jobs: nothing more is
        // queued behind them until they answer
        let mut o = Overlay::new(MapIndex::KinvMean, 1.0, g, 2, 0.0, 2).unwrap();
        assert!(o.dispatch(&mut load).is_empty(), "the workers are full");
        load[1] -= 1; // an old job answered
        let next = o.dispatch(&mut load);
        assert_eq!(next.len(), 1);
        assert_eq!(next[0].0, 1, "to the worker that answered");
        // a failed job stops the map: no more jobs, the status says why
        o.fail("a worker failed".into());
        load = [0, 0];
        assert!(o.dispatch(&mut load).is_empty());
        assert!(
            o.status().starts_with("stopped at 0 %: a worker failed"),
            "{}",
            o.status()
        );
        assert!(!o.done());
        // maxima that are not numbers are not sent
        assert_eq!(finite(vec![[0.1, f64::NAN], [0.2, 0.3]]), vec![[0.2, 0.3]]);
    }
}
