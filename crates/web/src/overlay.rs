//! Iso-value overlays computed in web workers, coarse first.
//!
//! The main thread keeps the plan (a core [`Progressive`] whose pixel order
//! both sides derive identically) and hands out chunks `[start, start+n)` of
//! that order to the workers; each worker runs [`crate::map_chunk`] (core
//! only, no drawing: plotters needs `window`) and posts the values back. A
//! generation number drops the answers of a cancelled map (r2 or window
//! changed).

use ortho3r_core::maps::{Grid, MapIndex, Progressive};
use serde::{Deserialize, Serialize};

/// A job for a worker.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Job {
    /// Generation of the map this job belongs to.
    pub gen: u32,
    /// Index name (`kinv-mean`, `kinv-max`, `prop4`).
    pub index: String,
    /// r2.
    pub r2: f64,
    /// Grid bounds and size.
    pub d3min: f64,
    /// .
    pub d3max: f64,
    /// .
    pub d4min: f64,
    /// .
    pub d4max: f64,
    /// Columns.
    pub w: usize,
    /// Rows.
    pub h: usize,
    /// Position of the chunk's first pixel in the map's progressive order
    /// (the main thread maps the answer back with it).
    pub start: usize,
    /// The chunk's pixels as flattened `(i, j)` pairs, so the worker does
    /// not rebuild the whole plan for every chunk.
    pub pixels: Vec<u32>,
}

/// The state of one overlay map.
pub struct Overlay {
    /// Index name as sent to workers.
    pub name: String,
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
    pub fn new(name: &str, r2: f64, grid: Grid, gen: u32, t0: f64) -> Result<Overlay, String> {
        let index = MapIndex::from_name(name).ok_or(format!("unknown overlay {name}"))?;
        let plan = Progressive::new(grid, index, r2).map_err(|e| e.to_string())?;
        let coarse = plan.coarse_len();
        let chunk = match index {
            MapIndex::Prop4 => 4,
            _ => 48,
        };
        Ok(Overlay {
            name: name.to_string(),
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
        let g = self.plan.grid;
        let pixels = self.plan.pending()[self.next..self.next + n]
            .iter()
            .flat_map(|&(i, j, _)| [i, j])
            .collect();
        let job = Job {
            gen: self.gen,
            index: self.name.clone(),
            r2: self.plan.r2,
            d3min: g.d3_min,
            d3max: g.d3_max,
            d4min: g.d4_min,
            d4max: g.d4_max,
            w: g.w,
            h: g.h,
            start: self.next,
            pixels,
        };
        self.next += n;
        Some(job)
    }

    /// Stores the values of a job starting at `start`; returns `true` when
    /// the coarse pass or the whole map just completed.
    pub fn receive(&mut self, start: usize, values: &[f64], now: f64) -> bool {
        let pending: Vec<(u32, u32, u32)> =
            self.plan.pending()[start..start + values.len()].to_vec();
        for (&(i, j, s), &v) in pending.iter().zip(values) {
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
        milestone
    }

    /// `true` when every pixel has arrived.
    pub fn done(&self) -> bool {
        self.full_ms.is_some()
    }

    /// Top of the colour scale: the largest value so far (at least 1e-6).
    pub fn vmax(&self) -> f64 {
        self.plan
            .values
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(1e-6, f64::max)
    }
}

/// Values of a job's pixels, in order (the worker side).
pub fn chunk_values(job: &Job) -> Result<Vec<f64>, String> {
    let index = MapIndex::from_name(&job.index).ok_or(format!("unknown index {}", job.index))?;
    let grid = Grid::new((job.d3min, job.d3max), (job.d4min, job.d4max), job.w, job.h)
        .map_err(|e| e.to_string())?;
    let (w, h) = (job.w as u32, job.h as u32);
    job.pixels
        .chunks_exact(2)
        .map(|p| {
            if p[0] >= w || p[1] >= h {
                return Err(format!(
                    "pixel ({}, {}) outside the {w}x{h} map",
                    p[0], p[1]
                ));
            }
            let (d3, d4) = grid.at(p[0] as usize, p[1] as usize);
            Ok(index.value(d3, d4, job.r2))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jobs_cover_the_map_and_chunks_match_direct_values() {
        let g = Grid::new((0.5, 4.5), (0.5, 4.5), 20, 20).unwrap();
        let mut o = Overlay::new("kinv-max", 1.0, g, 1, 0.0).unwrap();
        let mut jobs = Vec::new();
        while let Some(j) = o.next_job() {
            jobs.push(j);
        }
        let total: usize = jobs.iter().map(|j| j.pixels.len() / 2).sum();
        assert_eq!(total, 400);
        for j in &jobs {
            let v = chunk_values(j).unwrap();
            assert_eq!(v.len(), j.pixels.len() / 2);
            o.receive(j.start, &v, 1.0);
        }
        assert!(o.done() && o.coarse_ms.is_some());
        assert!(o.plan.values.iter().all(|v| v.is_finite()));
        let (d3, d4) = g.at(3, 4);
        assert_eq!(
            o.plan.values[4 * 20 + 3],
            MapIndex::KinvMax.value(d3, d4, 1.0)
        );
        assert!(Overlay::new("nope", 1.0, g, 1, 0.0).is_err());
        let mut bad = jobs[0].clone();
        bad.pixels = vec![20, 0];
        assert!(chunk_values(&bad).is_err());
    }
}
