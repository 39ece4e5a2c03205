//! A design search run in the web workers: the main thread keeps the core
//! [`Search`] (a state machine) and hands the points of each round to the
//! idle workers as typed [`DesignJob`]s; each worker evaluates them with
//! [`answer`] (core only) and replies with a [`DesignReply`]. When a round
//! is complete the search plans the next one and the front is redrawn: a
//! first front after the coarse lattice, refined round by round; a new
//! generation cancels a run.

use ortho3r_core::design::{evaluate, Evaluation, Objective, Query, Reported, Search, Sense};
use serde::{Deserialize, Serialize};

/// A chunk of design points for a worker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignJob {
    /// Generation of the run.
    pub gen: u32,
    /// Position of the chunk's first point in the round.
    pub start: usize,
    /// The query (its constraints decide what is computed).
    pub query: Query,
    /// `[d3, d4, r2]` points.
    pub points: Vec<[f64; 3]>,
}

/// A worker's answer to a [`DesignJob`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignReply {
    /// Generation of the job.
    pub gen: u32,
    /// Position in the round.
    pub start: usize,
    /// The evaluations, or why there are none (the objectives not computed,
    /// `NaN`, are `null` on the wire).
    #[serde(with = "crate::model::wire::nan_evaluations")]
    pub evals: Result<Vec<Evaluation>, String>,
}

/// The worker side: evaluates a job's points.
pub fn answer(job: &DesignJob) -> DesignReply {
    let evals = match job.query.validate() {
        Ok(()) => Ok(job
            .points
            .iter()
            .map(|&p| evaluate(&job.query, p, false))
            .collect()),
        Err(e) => Err(e.to_string()),
    };
    DesignReply {
        gen: job.gen,
        start: job.start,
        evals,
    }
}

/// One run of the search.
#[derive(Debug, Clone)]
pub struct DesignRun {
    /// The search.
    pub search: Search,
    /// Generation.
    pub gen: u32,
    /// Points of the current round handed out.
    next: usize,
    /// Evaluations of the current round received so far.
    got: Vec<Option<Evaluation>>,
    busy: Vec<bool>,
    /// Start time (ms).
    pub t0: f64,
    /// Time to the first front (ms).
    pub first_ms: Option<f64>,
    /// Time to the final front (ms).
    pub full_ms: Option<f64>,
    /// The front shown: the current one while searching, then the reported
    /// designs (every index at full accuracy).
    pub front: Vec<Reported>,
    /// Evaluations done.
    pub evaluated: usize,
    /// Cancelled by the person (the front is the search's so far).
    pub cancelled: bool,
    chunk: usize,
}

impl DesignRun {
    /// A new run of `query` over `workers` workers.
    pub fn new(query: Query, gen: u32, t0: f64, workers: usize) -> Result<DesignRun, String> {
        let search = Search::new(query).map_err(|e| crate::model::design_form::plain_error(&e))?;
        let n = search.pending().len();
        Ok(DesignRun {
            search,
            gen,
            next: 0,
            got: vec![None; n],
            busy: vec![false; workers.max(1)],
            t0,
            first_ms: None,
            full_ms: None,
            front: Vec::new(),
            evaluated: 0,
            cancelled: false,
            chunk: 24,
        })
    }

    /// Jobs for every idle worker: `(worker, job)`.
    pub fn dispatch(&mut self) -> Vec<(usize, DesignJob)> {
        let mut out = Vec::new();
        for k in 0..self.busy.len() {
            if self.busy[k] || self.search.is_done() {
                continue;
            }
            let pending = self.search.pending();
            if self.next >= pending.len() {
                break;
            }
            let n = self.chunk.min(pending.len() - self.next);
            let job = DesignJob {
                gen: self.gen,
                start: self.next,
                query: self.search.query.clone(),
                points: pending[self.next..self.next + n].to_vec(),
            };
            self.next += n;
            self.busy[k] = true;
            out.push((k, job));
        }
        out
    }

    /// Stores worker `worker`'s evaluations starting at `start` of the
    /// round. Returns `true` when a round completed (the front changed).
    pub fn receive(
        &mut self,
        worker: usize,
        start: usize,
        evals: Vec<Evaluation>,
        now: f64,
    ) -> Result<bool, String> {
        if let Some(b) = self.busy.get_mut(worker) {
            *b = false;
        }
        if start + evals.len() > self.got.len() {
            return Err(format!(
                "a reply for designs {start}..{} of a {}-design round",
                start + evals.len(),
                self.got.len()
            ));
        }
        self.evaluated += evals.len();
        for (k, e) in evals.into_iter().enumerate() {
            self.got[start + k] = Some(e);
        }
        if self.got.iter().any(|g| g.is_none()) {
            return Ok(false);
        }
        let round: Vec<Evaluation> = std::mem::take(&mut self.got)
            .into_iter()
            .flatten()
            .collect();
        self.search.submit(round).map_err(|e| e.to_string())?;
        self.next = 0;
        self.got = vec![None; self.search.pending().len()];
        if self.search.is_done() {
            // the reported designs, every index at full accuracy
            self.front = match self.search.report() {
                Ok(r) => r,
                Err(e) => return Err(e.to_string()),
            };
            self.full_ms = Some(now - self.t0);
        } else {
            self.front = self
                .search
                .front()
                .into_iter()
                .map(|e| self.search.reported(e.clone()))
                .collect();
        }
        if self.first_ms.is_none() {
            self.first_ms = Some(now - self.t0);
        }
        Ok(true)
    }

    /// `true` once the final front is known.
    pub fn done(&self) -> bool {
        self.full_ms.is_some()
    }

    /// The status line.
    pub fn status(&self) -> String {
        let (round, rounds) = self.search.level();
        if self.cancelled && self.full_ms.is_none() {
            return format!(
                "cancelled after {} evaluations: {} designs on the front so far",
                self.evaluated,
                self.front.len()
            );
        }
        match self.full_ms {
            Some(f) => format!(
                "{} designs on the front ({} evaluated in {:.1} s, tolerance {}){}",
                self.front.len(),
                self.evaluated,
                f / 1e3,
                self.search.query.tolerance,
                self.tiny_lengths_note() + &self.stops_note()
            ),
            None => format!(
                "searching: round {} of at most {rounds}, {} evaluated, {} designs on the front so far",
                round + 1,
                self.evaluated,
                self.front.len()
            ),
        }
    }
}

impl DesignRun {
    /// With the robot's joint stops: what the study read within them.
    pub fn stops_note(&self) -> String {
        let l = &self.search.query.limits;
        if l.is_none() {
            return String::new();
        }
        let d = l.degrees();
        format!(
            "; within the robot's stops θ1 [{}, {}]°, θ2 [{}, {}]°, θ3 [{}, {}]°: the indices \
             over the joint box, “cuspidal” within the stops, the task disc reached inside them",
            d[0][0], d[0][1], d[1][0], d[1][1], d[2][0], d[2][1]
        )
    }

    /// A word on designs at a tiny lower face of the box (d3 or d4 below
    /// 0.05): what such an arm is, and that its "best" is the box's edge.
    pub fn tiny_lengths_note(&self) -> String {
        let b = &self.search.query.boxes;
        let mut out = String::new();
        for (k, face, what) in [
            (
                0,
                "d3_min",
                "axes 2 and 3 almost meet (at d3 = 0 they intersect: the arm is no longer generic)",
            ),
            (
                1,
                "d4_min",
                "the end point is almost on axis 3 (at d4 = 0 it does not move with θ3)",
            ),
        ] {
            let n = self
                .front
                .iter()
                .filter(|r| r.on_bound.contains(&face))
                .count();
            if n > 0 && b[k].0 < 0.05 {
                out += &format!(
                    "; {n} on the face {} = {}: {what}, so that optimum is the box's edge, not a design to build",
                    &face[..2],
                    ortho3r_core::error::short(b[k].0)
                );
            }
        }
        out
    }
}

/// The faces of the box a design is on, as the page says them (`d3 min,
/// r2 min`; the CSV keeps `d3_min r2_min`).
pub fn faces<S: AsRef<str>>(on_bound: &[S]) -> String {
    on_bound
        .iter()
        .map(|f| f.as_ref().replace('_', " "))
        .collect::<Vec<_>>()
        .join(", ")
}

/// One cell of the page's table: a value to `digits` decimals, `—` for one
/// not computed (outside the family the proportions a study does not use,
/// and the margin). The CSV export has its own fields (empty there).
fn cell(r: &Reported, col: &str, digits: usize) -> String {
    let e = &r.eval;
    let num = |v: f64| {
        if v.is_finite() {
            format!("{v:.digits$}")
        } else {
            "—".to_string()
        }
    };
    match col {
        "d3" => num(e.d3),
        "d4" => num(e.d4),
        "r2" => num(e.r2),
        "wt" => e.wt.map_or("—", |t| t.label()).into(),
        "cuspidal" => if e.cuspidal { "yes" } else { "no" }.into(),
        "on_bound" => faces(&r.on_bound),
        o => Objective::from_name(o)
            .map(|o| num(e.value(o)))
            .unwrap_or_default(),
    }
}

/// Whether a sort on `col` runs descending: the objectives maximised
/// (best first), unless reversed.
pub fn descending(q: &Query, col: &str, reverse: bool) -> bool {
    let desc = q
        .goals
        .iter()
        .any(|g| g.objective.name() == col && g.sense == Sense::Maximize);
    desc != reverse
}

/// The order of the front's rows for a sort on `col` (descending for the
/// objectives maximised, ascending otherwise; [`descending`]).
pub fn order(front: &[Reported], q: &Query, col: &str, reverse: bool) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..front.len()).collect();
    let key = |r: &Reported| -> f64 {
        let e = &r.eval;
        match col {
            "d3" => e.d3,
            "d4" => e.d4,
            "r2" => e.r2,
            "wt" => e.wt.map_or(-1.0, |t| t as u8 as f64),
            "cuspidal" => f64::from(u8::from(e.cuspidal)),
            "on_bound" => r.on_bound.len() as f64,
            o => Objective::from_name(o).map(|o| e.value(o)).unwrap_or(0.0),
        }
    };
    let desc = descending(q, col, reverse);
    idx.sort_by(|&a, &b| {
        let o = key(&front[a]).total_cmp(&key(&front[b]));
        if desc {
            o.reverse()
        } else {
            o
        }
    });
    idx
}

/// The table rows (display precision) in `order`.
pub fn rows(front: &[Reported], order: &[usize]) -> Vec<(usize, Vec<String>)> {
    order
        .iter()
        .map(|&k| {
            (
                k,
                Reported::COLUMNS
                    .iter()
                    .map(|c| cell(&front[k], c, 4))
                    .collect(),
            )
        })
        .collect()
}

/// The front as CSV (full precision), the command line's columns.
pub fn csv(front: &[Reported]) -> String {
    let mut out = Reported::COLUMNS.join(",") + "\n";
    for r in front {
        out += &(r.fields().join(",") + "\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use ortho3r_core::design::Goal;

    fn small() -> Query {
        let mut q = Query::new(vec![
            Goal {
                objective: Objective::KinvMean,
                sense: Sense::Maximize,
            },
            Goal {
                objective: Objective::Length,
                sense: Sense::Minimize,
            },
        ]);
        q.boxes = [(0.5, 3.0), (0.5, 3.0), (1.0, 1.0)];
        q
    }

    #[test]
    fn a_run_through_two_workers_ends_with_the_search_front() {
        let mut run = DesignRun::new(small(), 3, 0.0, 2).unwrap();
        let mut out = run.dispatch();
        assert_eq!(out.len(), 2);
        let mut rounds = 0;
        while !out.is_empty() {
            while let Some((k, job)) = out.pop() {
                let r = answer(&job);
                if run.receive(k, r.start, r.evals.unwrap(), 10.0).unwrap() {
                    rounds += 1;
                    assert!(!run.front.is_empty(), "a front after every round");
                }
            }
            out = run.dispatch();
        }
        assert!(run.done() && rounds >= 2 && run.first_ms.is_some());
        // the same as the search run on one thread
        let mut s = Search::new(small()).unwrap();
        s.run().unwrap();
        let direct = s.report().unwrap();
        assert_eq!(run.front, direct);
        assert!(run.status().contains("designs on the front"));
        // sorted by the first goal; the CSV has a row per design
        let ord = order(&run.front, &run.search.query, "kinv_mean", false);
        let means: Vec<f64> = ord
            .iter()
            .map(|&k| run.front[k].eval.value(Objective::KinvMean))
            .collect();
        assert!(means.windows(2).all(|w| w[0] >= w[1]));
        assert_eq!(csv(&run.front).lines().count(), run.front.len() + 1);
        assert_eq!(rows(&run.front, &ord)[0].1.len(), Reported::COLUMNS.len());
    }

    #[test]
    fn replies_that_do_not_fit_are_refused() {
        let mut run = DesignRun::new(small(), 1, 0.0, 1).unwrap();
        let (_, job) = run.dispatch().pop().unwrap();
        let r = answer(&job);
        let n = run.got.len();
        assert!(run.receive(0, n, r.evals.clone().unwrap(), 1.0).is_err());
        let mut bad = job.clone();
        bad.query.goals.clear();
        assert!(answer(&bad).evals.is_err());
    }

    #[test]
    fn faces_read_as_words() {
        assert_eq!(faces(&["d3_min", "r2_min"]), "d3 min, r2 min");
        assert_eq!(faces::<&str>(&[]), "");
    }
}
