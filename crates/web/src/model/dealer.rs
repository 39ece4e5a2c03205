//! Handing a map's jobs to the web workers, shared by the iso-value
//! overlay and the class map: how many jobs a worker may have out, how
//! large a job is, and the round-robin dealing over a [`Dealer`].

/// Jobs a worker may have out at once: the second waits in its queue
/// while the main thread answers the first (the worker never idles).
pub const IN_FLIGHT: u8 = 2;

/// Jobs a worker gets of the coarse level, all at the start.
pub const COARSE_JOBS: u8 = 4;

/// A map computed by the workers in jobs: the overlay's and the class
/// map's plans hand out their jobs alike ([`deal`]).
pub(crate) trait Dealer {
    /// What a worker gets.
    type Job;
    /// The coarse level is still being handed out.
    fn coarse_left(&self) -> bool;
    /// The next job, if the plan has work to hand out now.
    fn next_job(&mut self) -> Option<Self::Job>;
}

/// The pixels of the next job from position `next` of a plan with
/// `total` available and a coarse level of `coarse`: the coarse level goes
/// out whole at the start, [`COARSE_JOBS`] pieces a worker (the workers
/// compute it while the main thread redraws the map; pieces small enough
/// that the costly corners spread over all workers), then `chunk` at a time.
pub(crate) fn job_len(
    next: usize,
    coarse: usize,
    total: usize,
    chunk: usize,
    workers: usize,
) -> usize {
    if next < coarse {
        (coarse - next).min(coarse.div_ceil(COARSE_JOBS as usize * workers))
    } else {
        chunk
    }
    .min(total - next)
}

/// Jobs for every worker with fewer than [`IN_FLIGHT`] map jobs out (while
/// the coarse level lasts: [`COARSE_JOBS`]), as far as `d` has work:
/// `(worker, job)`, round robin; `load` is raised for each job.
pub(crate) fn deal<D: Dealer>(d: &mut D, load: &mut [u8]) -> Vec<(usize, D::Job)> {
    let mut out = Vec::new();
    loop {
        let mut gave = false;
        for (k, l) in load.iter_mut().enumerate() {
            let limit = if d.coarse_left() {
                COARSE_JOBS
            } else {
                IN_FLIGHT
            };
            if *l >= limit {
                continue;
            }
            let Some(job) = d.next_job() else {
                return out;
            };
            *l += 1;
            out.push((k, job));
            gave = true;
        }
        if !gave {
            return out;
        }
    }
}
