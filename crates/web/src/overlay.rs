//! Iso-value overlays computed in web workers, coarse first.
//!
//! The main thread keeps the plan (a core [`Progressive`] whose pixel order
//! both sides derive identically) and hands out chunks of that order to the
//! workers as typed [`Job`]s; each worker runs [`chunk_values`] (core only,
//! no drawing) and answers with a typed [`Reply`]. A generation number drops
//! the answers of a cancelled map (r2 or the window changed).

use ortho3r_core::maps::{Grid, MapIndex, Progressive};
use serde::{Deserialize, Serialize};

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
    /// Position of the chunk's first pixel in the map's progressive order
    /// (the main thread maps the answer back with it).
    pub start: usize,
    /// The chunk's pixels as flattened `(i, j)` pairs.
    pub pixels: Vec<u32>,
}

/// A worker's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reply {
    /// Generation of the job.
    pub gen: u32,
    /// Position of the chunk in the progressive order.
    pub start: usize,
    /// The values, or why there are none.
    pub values: Result<Vec<f64>, String>,
}

/// The state of one overlay map.
#[derive(Debug, Clone)]
pub struct Overlay {
    /// The plan and the painted values.
    pub plan: Progressive,
    /// Generation.
    pub gen: u32,
    /// Next pixel of the order to hand out.
    pub next: usize,
    /// Pixels received.
    pub received: usize,
    /// Length of the coarse pass.
    pub coarse: usize,
    /// Start time (ms).
    pub t0: f64,
    /// Time to the complete coarse picture (ms).
    pub coarse_ms: Option<f64>,
    /// Time to the full map (ms).
    pub full_ms: Option<f64>,
    /// Chunk size.
    pub chunk: usize,
}

impl Overlay {
    /// A new overlay of `index` over `grid`.
    pub fn new(index: MapIndex, r2: f64, grid: Grid, gen: u32, t0: f64) -> Result<Overlay, String> {
        let plan = Progressive::new(grid, index, r2).map_err(|e| e.to_string())?;
        let coarse = plan.coarse_len();
        let chunk = match index {
            MapIndex::Prop4 => 4,
            _ => 48,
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
            chunk,
        })
    }

    /// The next job, if any pixel is left to hand out.
    pub fn next_job(&mut self) -> Option<Job> {
        let total = self.plan.pending().len();
        if self.next >= total {
            return None;
        }
        // the coarse pass goes out in small pieces so it arrives early
        let n = if self.next < self.coarse {
            (self.coarse - self.next).min(self.chunk.max(8) / 2 + 1)
        } else {
            self.chunk
        }
        .min(total - self.next);
        let pixels = self.plan.pending()[self.next..self.next + n]
            .iter()
            .flat_map(|&(i, j, _)| [i, j])
            .collect();
        let job = Job {
            gen: self.gen,
            index: self.plan.index,
            r2: self.plan.r2,
            grid: self.plan.grid,
            start: self.next,
            pixels,
        };
        self.next += n;
        Some(job)
    }

    /// Stores the values of a job starting at `start`; returns `true` when
    /// the coarse pass or the whole map just completed. Values that do not
    /// fit the plan are refused.
    pub fn receive(&mut self, start: usize, values: &[f64], now: f64) -> Result<bool, String> {
        let pending = self.plan.pending();
        if start + values.len() > pending.len() {
            return Err(format!(
                "a reply for pixels {start}..{} of a {}-pixel map",
                start + values.len(),
                pending.len()
            ));
        }
        let cells: Vec<(u32, u32, u32)> = pending[start..start + values.len()].to_vec();
        for (&(i, j, s), &v) in cells.iter().zip(values) {
            self.plan.paint(i as usize, j as usize, s as usize, v);
        }
        self.received += values.len();
        let total = self.plan.pending().len();
        let mut milestone = false;
        if self.coarse_ms.is_none() && self.received >= self.coarse {
            self.coarse_ms = Some(now - self.t0);
            milestone = true;
        }
        if self.full_ms.is_none() && self.received >= total {
            self.full_ms = Some(now - self.t0);
            milestone = true;
        }
        Ok(milestone)
    }

    /// `true` when every pixel has arrived.
    pub fn done(&self) -> bool {
        self.full_ms.is_some()
    }

    /// Fraction of the pixels received, in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        self.received as f64 / self.plan.pending().len().max(1) as f64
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

    /// The status line: progress and timings.
    pub fn status(&self) -> String {
        match (self.coarse_ms, self.full_ms) {
            (_, Some(f)) => format!(
                "done in {:.1} s (coarse picture after {:.0} ms)",
                f / 1e3,
                self.coarse_ms.unwrap_or(f)
            ),
            (Some(c), None) => format!(
                "{:.0} % (coarse picture after {c:.0} ms)",
                100.0 * self.progress()
            ),
            _ => format!("{:.0} %", 100.0 * self.progress()),
        }
    }
}

/// Values of a job's pixels, in order (the worker side).
pub fn chunk_values(job: &Job) -> Result<Vec<f64>, String> {
    let (w, h) = (job.grid.w as u32, job.grid.h as u32);
    job.pixels
        .chunks_exact(2)
        .map(|p| {
            if p[0] >= w || p[1] >= h {
                return Err(format!(
                    "pixel ({}, {}) outside the {w}x{h} map",
                    p[0], p[1]
                ));
            }
            let (d3, d4) = job.grid.at(p[0] as usize, p[1] as usize);
            Ok(job.index.value(d3, d4, job.r2))
        })
        .collect()
}

/// The worker's answer to a job.
pub fn answer(job: &Job) -> Reply {
    Reply {
        gen: job.gen,
        start: job.start,
        values: chunk_values(job),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jobs_cover_the_map_and_chunks_match_direct_values() {
        let g = Grid::new((0.5, 4.5), (0.5, 4.5), 20, 20).unwrap();
        let mut o = Overlay::new(MapIndex::KinvMax, 1.0, g, 1, 0.0).unwrap();
        let mut jobs = Vec::new();
        while let Some(j) = o.next_job() {
            jobs.push(j);
        }
        let total: usize = jobs.iter().map(|j| j.pixels.len() / 2).sum();
        assert_eq!(total, 400);
        for j in &jobs {
            let r = answer(j);
            let v = r.values.unwrap();
            assert_eq!(v.len(), j.pixels.len() / 2);
            o.receive(j.start, &v, 1.0).unwrap();
        }
        assert!(o.done() && o.coarse_ms.is_some());
        assert!(o.plan.values.iter().all(|v| v.is_finite()));
        let (d3, d4) = g.at(3, 4);
        assert_eq!(
            o.plan.values[4 * 20 + 3],
            MapIndex::KinvMax.value(d3, d4, 1.0)
        );
        let mut bad = jobs[0].clone();
        bad.pixels = vec![20, 0];
        assert!(chunk_values(&bad).is_err());
        assert!(o.receive(399, &[0.0, 1.0], 2.0).is_err());
    }
}
