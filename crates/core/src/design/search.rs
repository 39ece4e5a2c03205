//! The search state machine: a coarse lattice of the box, refined level by
//! level around the designs that are non-dominated within a slack, the
//! constraint boundaries bisected, the front re-evaluated at full accuracy.

use super::evaluate::{evaluate, Evaluation};
use super::pareto::{dominated, pareto};
use super::query::Query;
use super::report::Reported;
use crate::error::{Error, Result};
use std::collections::HashSet;

/// Levels of refinement after the coarse lattice.
const LEVELS: usize = 5;
/// Levels (from 1) whose refinement takes the diagonal neighbours too.
const DIAGONAL_LEVELS: usize = 3;
/// Largest number of designs refined per level: the first levels find the
/// regions of the front (breadth), the last ones sharpen it locally.
const MAX_CANDIDATES: [usize; LEVELS] = [400, 400, 400, 200, 150];
/// Bisections of a constraint boundary next to a front design (the
/// boundary is then known to `step/2^6` of the last level).
const POLISH_ROUNDS: usize = 6;
/// Rounds of the climb of each objective's extreme (see [`Climb`]).
const CLIMB_ROUNDS: usize = 40;
/// A climb stops when its step falls below the finest lattice step divided
/// by this.
const CLIMB_FINEST: f64 = 16.0;
/// Directions of a climb's round besides the 26 of the lattice: drawn at
/// random (seeded), so that a ridge at any slope is followed.
const CLIMB_RANDOM: usize = 12;

/// The climb of one objective's best design after the lattice levels: a
/// pattern search over the 26 directions of the lattice and
/// [`CLIMB_RANDOM`] directions drawn at random each round (a non-smooth
/// objective such as `margin`, a minimum of seven distances, rises only
/// inside a cone of directions along its ridges, at any slope), the step
/// doubled after a move and halved when no neighbour is better, every
/// neighbour feasible and inside the box. It finds the optima the lattice
/// only brackets (a maximum on a ridge, in a corner of the box) and keeps
/// each objective's extreme on the front.
#[derive(Debug, Clone)]
struct Climb {
    /// The goal climbed.
    goal: usize,
    /// The best design so far and its sense-signed value.
    at: [f64; 3],
    value: f64,
    /// The step per axis (0 on a fixed axis).
    step: [f64; 3],
    /// The last move, in units of the step (the ridge's direction once on
    /// it: the next round tries it again and directions around it).
    last: Option<[f64; 3]>,
    /// Rounds without a better neighbour since the last move.
    fails: usize,
    /// The neighbours of this round and their directions (their
    /// evaluations follow in order).
    tried: Vec<([f64; 3], [f64; 3])>,
    done: bool,
}

fn midpoint(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        0.5 * (a[0] + b[0]),
        0.5 * (a[1] + b[1]),
        0.5 * (a[2] + b[2]),
    ]
}

/// A small seeded generator (xorshift64*): the climbs' random directions,
/// the same on every run and machine.
struct XorShift(u64);

impl XorShift {
    fn new(seed: u64) -> XorShift {
        XorShift(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in `[0, 1)`.
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The search state machine (see the module documentation).
#[derive(Debug, Clone)]
pub struct Search {
    /// The query.
    pub query: Query,
    /// Every evaluation so far.
    pub evals: Vec<Evaluation>,
    pending: Vec<[f64; 3]>,
    /// Finest lattice keys seen.
    seen: HashSet<[i64; 3]>,
    /// Step of the coarse lattice per axis (0 on a fixed axis).
    coarse: [f64; 3],
    /// Current level (0 = coarse lattice).
    level: usize,
    /// Change of the objectives over one coarse step (90th percentile of
    /// the neighbour differences, largest over the goals).
    variation: f64,
    /// Constraint-boundary polish: `(feasible, infeasible)` point pairs
    /// being bisected, and the rounds done.
    polish: Vec<([f64; 3], [f64; 3])>,
    polish_rounds: usize,
    /// The climbs of each goal's extreme, and the rounds done.
    climbs: Vec<Climb>,
    climb_rounds: usize,
    done: bool,
}

impl Search {
    /// Plans the coarse lattice (nothing is evaluated yet).
    pub fn new(query: Query) -> Result<Search> {
        query.validate()?;
        let counts = [17usize, 17, 9];
        let mut coarse = [0.0; 3];
        let mut axes: Vec<Vec<f64>> = Vec::new();
        for k in 0..3 {
            let (lo, hi) = query.boxes[k];
            if hi > lo {
                coarse[k] = (hi - lo) / (counts[k] - 1) as f64;
                axes.push((0..counts[k]).map(|i| lo + coarse[k] * i as f64).collect());
            } else {
                axes.push(vec![lo]);
            }
        }
        let mut s = Search {
            query,
            evals: Vec::new(),
            pending: Vec::new(),
            seen: HashSet::new(),
            coarse,
            level: 0,
            variation: 0.0,
            polish: Vec::new(),
            polish_rounds: 0,
            climbs: Vec::new(),
            climb_rounds: 0,
            done: false,
        };
        for &a in &axes[0] {
            for &b in &axes[1] {
                for &c in &axes[2] {
                    s.push([a, b, c]);
                }
            }
        }
        Ok(s)
    }

    /// Lattice key of a point at the finest step.
    fn key(&self, p: [f64; 3]) -> [i64; 3] {
        let mut k = [0i64; 3];
        for (a, kk) in k.iter_mut().enumerate() {
            let fine = self.coarse[a] / (1u64 << LEVELS) as f64;
            *kk = if fine > 0.0 {
                ((p[a] - self.query.boxes[a].0) / fine).round() as i64
            } else {
                0
            };
        }
        k
    }

    fn push(&mut self, p: [f64; 3]) {
        let key = self.key(p);
        if self.seen.insert(key) {
            self.pending.push(p);
        }
    }

    /// The points to evaluate this round, `[d3, d4, r2]`.
    pub fn pending(&self) -> &[[f64; 3]] {
        &self.pending
    }

    /// The current round (0 = the coarse lattice) and the number of rounds
    /// (levels and boundary polish).
    pub fn level(&self) -> (usize, usize) {
        (
            self.level + self.polish_rounds + self.climb_rounds,
            LEVELS + 1 + POLISH_ROUNDS + CLIMB_ROUNDS,
        )
    }

    /// `true` when the search has finished.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// Stores the evaluations of [`Search::pending`] (in order) and plans
    /// the next round. Refuses a wrong count.
    pub fn submit(&mut self, evals: Vec<Evaluation>) -> Result<()> {
        if evals.len() != self.pending.len() {
            return Err(Error::InvalidQuery(format!(
                "{} evaluations for {} pending designs",
                evals.len(),
                self.pending.len()
            )));
        }
        self.pending.clear();
        let first = self.evals.len();
        self.evals.extend(evals);
        if !self.climbs.is_empty() {
            self.climb_round(first);
            return Ok(());
        }
        if self.level >= LEVELS {
            self.polish_round();
            if self.done {
                // the boundaries are known: climb each objective's extreme
                self.done = false;
                self.start_climbs();
            }
            return Ok(());
        }
        // refine around the designs non-dominated up to the level's slack:
        // the change of the objectives over one step of this level (from
        // the coarse lattice's neighbour differences), at least the tolerance
        if self.level == 0 {
            self.variation = self.coarse_variation();
        }
        let slack = (self.variation / (1u64 << self.level) as f64).max(self.query.tolerance);
        let goals = self.query.goals.clone();
        let feasible: Vec<usize> = (0..self.evals.len())
            .filter(|&k| self.evals[k].feasible)
            .collect();
        let beaten = dominated(&goals, &self.evals, &feasible, Some(slack));
        let mut cands: Vec<usize> = feasible
            .iter()
            .zip(beaten)
            .filter_map(|(&k, b)| (!b).then_some(k))
            .collect();
        // one candidate per cell of objective space of side slack/2 (the
        // best in the first goal), at most MAX_CANDIDATES
        let cell = (slack / 2.0).max(self.query.tolerance);
        let g0 = goals[0];
        cands.sort_by(|&a, &b| {
            let s = g0.sense.sign();
            (s * self.evals[b].value(g0.objective))
                .total_cmp(&(s * self.evals[a].value(g0.objective)))
        });
        let mut cells: HashSet<Vec<i64>> = HashSet::new();
        cands.retain(|&k| {
            let key: Vec<i64> = goals
                .iter()
                .map(|g| (self.evals[k].value(g.objective) / cell).floor() as i64)
                .collect();
            cells.insert(key)
        });
        // at most MAX_CANDIDATES, spread evenly along the front (sorted by
        // the first goal: a truncation would refine one end only)
        let max = MAX_CANDIDATES[self.level];
        if cands.len() > max {
            let n = cands.len();
            cands = (0..max).map(|i| cands[i * (n - 1) / (max - 1)]).collect();
        }
        self.level += 1;
        let h: Vec<f64> = (0..3)
            .map(|a| self.coarse[a] / (1u64 << self.level) as f64)
            .collect();
        for k in cands {
            let e = &self.evals[k];
            let c = [e.d3, e.d4, e.r2];
            // the lattice neighbours at the new step: the diagonals too at
            // the first levels (a feasible band can run across the axes),
            // the axis neighbours at the finer ones
            let diagonals = self.level <= DIAGONAL_LEVELS;
            for da in -1..=1 {
                for db in -1..=1 {
                    for dc in -1..=1 {
                        let d = [da as f64, db as f64, dc as f64];
                        let axis = d.iter().filter(|v| **v != 0.0).count() == 1;
                        if d == [0.0; 3]
                            || (!diagonals && !axis)
                            || (0..3).any(|a| h[a] == 0.0 && d[a] != 0.0)
                        {
                            continue;
                        }
                        let mut p = c;
                        let mut inside = true;
                        for a in 0..3 {
                            p[a] += d[a] * h[a];
                            let (lo, hi) = self.query.boxes[a];
                            inside &= p[a] >= lo - 1e-12 && p[a] <= hi + 1e-12;
                            p[a] = p[a].clamp(lo, hi);
                        }
                        if inside {
                            self.push(p);
                        }
                    }
                }
            }
        }
        if self.pending.is_empty() {
            self.done = true;
        }
        Ok(())
    }

    /// After the last level: where a front design has an infeasible axis
    /// neighbour (an optimum on a constraint boundary, e.g. the smallest
    /// length of a topology), the boundary is bisected [`POLISH_ROUNDS`]
    /// times between them, one round per midpoint.
    fn polish_round(&mut self) {
        if self.polish_rounds == 0 && self.polish.is_empty() {
            let h: Vec<f64> = (0..3)
                .map(|a| self.coarse[a] / (1u64 << LEVELS) as f64)
                .collect();
            let mut by_key: std::collections::HashMap<[i64; 3], usize> =
                std::collections::HashMap::new();
            for (k, e) in self.evals.iter().enumerate() {
                by_key.insert(self.key([e.d3, e.d4, e.r2]), k);
            }
            for k in pareto(&self.query.goals, &self.evals) {
                let e = &self.evals[k];
                let c = [e.d3, e.d4, e.r2];
                for a in 0..3 {
                    if h[a] == 0.0 {
                        continue;
                    }
                    for d in [-1.0, 1.0] {
                        let mut p = c;
                        p[a] += d * h[a];
                        if let Some(&j) = by_key.get(&self.key(p)) {
                            if !self.evals[j].feasible {
                                let q = &self.evals[j];
                                self.polish.push((c, [q.d3, q.d4, q.r2]));
                            }
                        }
                    }
                }
            }
            self.polish.truncate(MAX_CANDIDATES[0]);
        } else {
            // the last round's midpoints replace one end of their pair
            let n = self.polish.len();
            let results: Vec<bool> = self.evals[self.evals.len() - n..]
                .iter()
                .map(|e| e.feasible)
                .collect();
            for (pair, ok) in self.polish.iter_mut().zip(results) {
                let m = midpoint(pair.0, pair.1);
                if ok {
                    pair.0 = m;
                } else {
                    pair.1 = m;
                }
            }
        }
        if self.polish.is_empty() || self.polish_rounds == POLISH_ROUNDS {
            self.done = true;
            return;
        }
        self.polish_rounds += 1;
        // midpoints are off the lattice: pushed directly, not through `seen`
        self.pending = self.polish.iter().map(|&(a, b)| midpoint(a, b)).collect();
    }

    /// The best feasible design of goal `g` (ties broken by the other goals
    /// in order), as an index into the evaluations.
    fn best_in(&self, g: usize) -> Option<usize> {
        let goals = &self.query.goals;
        let key = |e: &Evaluation| -> Vec<f64> {
            std::iter::once(g)
                .chain((0..goals.len()).filter(|&h| h != g))
                .map(|h| goals[h].sense.sign() * e.value(goals[h].objective))
                .collect()
        };
        (0..self.evals.len())
            .filter(|&k| {
                self.evals[k].feasible && key(&self.evals[k]).iter().all(|v| v.is_finite())
            })
            .max_by(|&a, &b| {
                key(&self.evals[a])
                    .iter()
                    .zip(&key(&self.evals[b]))
                    .map(|(x, y)| x.total_cmp(y))
                    .find(|o| o.is_ne())
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
    }

    /// Starts a climb from each goal's best design (see [`Climb`]).
    fn start_climbs(&mut self) {
        let h: [f64; 3] = std::array::from_fn(|a| self.coarse[a] / (1u64 << LEVELS) as f64);
        for g in 0..self.query.goals.len() {
            if let Some(k) = self.best_in(g) {
                let e = &self.evals[k];
                let o = self.query.goals[g];
                self.climbs.push(Climb {
                    goal: g,
                    at: [e.d3, e.d4, e.r2],
                    value: o.sense.sign() * e.value(o.objective),
                    step: h,
                    last: None,
                    fails: 0,
                    tried: Vec::new(),
                    done: false,
                });
            }
        }
        self.plan_climbs();
    }

    /// The neighbours of every live climb become the pending designs.
    fn plan_climbs(&mut self) {
        let finest: [f64; 3] =
            std::array::from_fn(|a| self.coarse[a] / (1u64 << LEVELS) as f64 / CLIMB_FINEST);
        let boxes = self.query.boxes;
        let round = self.climb_rounds as u64;
        for c in self.climbs.iter_mut() {
            c.tried.clear();
            if c.done || (0..3).all(|a| c.step[a] <= finest[a]) {
                c.done = true;
                continue;
            }
            let mut dirs: Vec<[f64; 3]> = Vec::new();
            for da in -1..=1 {
                for db in -1..=1 {
                    for dc in -1..=1 {
                        dirs.push([da as f64, db as f64, dc as f64]);
                    }
                }
            }
            let mut rng = XorShift::new(round * 31 + c.goal as u64 + 1);
            let mut random = || -> [f64; 3] { std::array::from_fn(|_| 2.0 * rng.unit() - 1.0) };
            for _ in 0..CLIMB_RANDOM {
                let d = random();
                let n = d.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-9);
                dirs.push(d.map(|v| v / n));
            }
            if let Some(l) = c.last {
                // along the last move, farther, and around it
                dirs.push(l);
                dirs.push(l.map(|v| 2.0 * v));
                for _ in 0..CLIMB_RANDOM {
                    let r = random();
                    dirs.push(std::array::from_fn(|a| l[a] + 0.3 * r[a]));
                }
            }
            for d in dirs {
                if d == [0.0; 3] {
                    continue;
                }
                let p: [f64; 3] = std::array::from_fn(|a| {
                    (c.at[a] + d[a] * c.step[a]).clamp(boxes[a].0, boxes[a].1)
                });
                if p != c.at && !c.tried.iter().any(|t| t.0 == p) {
                    c.tried.push((p, d));
                }
            }
            self.pending.extend(c.tried.iter().map(|t| t.0));
        }
        if self.pending.is_empty() || self.climb_rounds >= CLIMB_ROUNDS {
            self.pending.clear();
            self.climbs.clear();
            self.done = true;
            return;
        }
        self.climb_rounds += 1;
    }

    /// Each climb moves to its best better neighbour (and doubles its step)
    /// or halves its step; then the next round is planned.
    fn climb_round(&mut self, first: usize) {
        let mut k = first;
        let goals = self.query.goals.clone();
        for c in self.climbs.iter_mut() {
            let o = goals[c.goal];
            let mut best: Option<([f64; 3], [f64; 3], f64)> = None;
            for &(p, d) in &c.tried {
                let e = &self.evals[k];
                k += 1;
                let v = o.sense.sign() * e.value(o.objective);
                if e.feasible && v > c.value + 1e-12 && best.is_none_or(|b| v > b.2) {
                    best = Some((p, d, v));
                }
            }
            match best {
                Some((p, d, v)) => {
                    c.at = p;
                    c.value = v;
                    c.last = Some(d);
                    c.fails = 0;
                    for (a, s) in c.step.iter_mut().enumerate() {
                        *s = (*s * 2.0).min(self.coarse[a]);
                    }
                }
                None => {
                    // a ridge's cone of ascent can be missed by one round's
                    // directions: the step halves after two rounds in vain
                    c.fails += 1;
                    if c.fails >= 2 {
                        c.fails = 0;
                        c.last = None;
                        c.step.iter_mut().for_each(|s| *s *= 0.5);
                    }
                }
            }
        }
        self.plan_climbs();
    }

    /// The 90th percentile of `|Δ objective|` between coarse-lattice
    /// neighbours (both feasible), largest over the goals.
    fn coarse_variation(&self) -> f64 {
        let mut by_key: std::collections::HashMap<[i64; 3], usize> =
            std::collections::HashMap::new();
        for (k, e) in self.evals.iter().enumerate() {
            by_key.insert(self.key([e.d3, e.d4, e.r2]), k);
        }
        let stride = 1i64 << LEVELS;
        let mut worst = 0.0f64;
        for g in &self.query.goals {
            let mut diffs = Vec::new();
            for (key, &k) in &by_key {
                for a in 0..3 {
                    let mut n = *key;
                    n[a] += stride;
                    if let Some(&j) = by_key.get(&n) {
                        let (x, y) = (&self.evals[k], &self.evals[j]);
                        if x.feasible && y.feasible {
                            let d = (x.value(g.objective) - y.value(g.objective)).abs();
                            if d.is_finite() {
                                diffs.push(d);
                            }
                        }
                    }
                }
            }
            if !diffs.is_empty() {
                diffs.sort_by(f64::total_cmp);
                worst = worst.max(diffs[diffs.len() * 9 / 10]);
            }
        }
        worst
    }

    /// Runs the whole search on this thread.
    pub fn run(&mut self) -> Result<()> {
        while !self.is_done() {
            let evals = self
                .pending
                .iter()
                .map(|&p| evaluate(&self.query, p, false))
                .collect();
            self.submit(evals)?;
        }
        Ok(())
    }

    /// The current front: non-dominated feasible designs, sorted by the
    /// first objective, best first, thinned so that no two are within the
    /// tolerance of each other in every goal (each dropped design is matched
    /// within the tolerance by a kept one).
    pub fn front(&self) -> Vec<&Evaluation> {
        let mut f: Vec<&Evaluation> = pareto(&self.query.goals, &self.evals)
            .into_iter()
            .map(|k| &self.evals[k])
            .collect();
        let g = self.query.goals[0];
        f.sort_by(|a, b| {
            (g.sense.sign() * b.value(g.objective))
                .total_cmp(&(g.sense.sign() * a.value(g.objective)))
        });
        // each goal's extreme is kept (thinning must not cut the ends of
        // the front); then a design is kept unless a kept one is within the
        // tolerance of it in every goal
        let t = self.query.tolerance;
        let goals = &self.query.goals;
        let mut kept: Vec<&Evaluation> = Vec::new();
        for g in 0..goals.len() {
            if let Some(e) = self.best_in(g).map(|k| &self.evals[k]) {
                if !kept.iter().any(|k| std::ptr::eq(*k, e)) {
                    kept.push(e);
                }
            }
        }
        for e in f {
            if kept.iter().any(|k| std::ptr::eq(*k, e)) {
                continue;
            }
            let matched = kept.iter().any(|k| {
                goals.iter().all(|g| {
                    let s = g.sense.sign();
                    s * k.value(g.objective) >= s * e.value(g.objective) - t
                })
            });
            if !matched {
                kept.push(e);
            }
        }
        kept.sort_by(|a, b| {
            (g.sense.sign() * b.value(g.objective))
                .total_cmp(&(g.sense.sign() * a.value(g.objective)))
        });
        kept
    }

    /// Runs the whole search on every core (rayon) and reports the front,
    /// re-evaluated at full accuracy in parallel too; `progress` is called
    /// before each round.
    #[cfg(feature = "parallel")]
    pub fn run_parallel(&mut self, mut progress: impl FnMut(&Search)) -> Result<Vec<Reported>> {
        use rayon::prelude::*;
        while !self.is_done() {
            progress(self);
            let q = &self.query;
            let evals = self
                .pending
                .par_iter()
                .map(|&p| evaluate(q, p, false))
                .collect();
            self.submit(evals)?;
        }
        let q = &self.query;
        let full = self
            .front()
            .par_iter()
            .map(|e| evaluate(q, [e.d3, e.d4, e.r2], true))
            .collect();
        self.finish(full)
    }

    /// The reported designs: the front re-evaluated with every index, with
    /// the box faces they lie on. An empty front is
    /// [`Error::NoFeasibleDesign`].
    pub fn report(&self) -> Result<Vec<Reported>> {
        let full = self
            .front()
            .into_iter()
            .map(|e| evaluate(&self.query, [e.d3, e.d4, e.r2], true))
            .collect();
        self.finish(full)
    }

    /// The reported front from the full re-evaluations of [`Search::front`]
    /// (in any order, computed on any thread): the designs still feasible
    /// at full accuracy, without those another one dominates beyond the
    /// accuracy — at least as good in every goal and better by more than the
    /// goal's accuracy in one (a difference within the accuracy is not a
    /// reason to drop a design: along a flat stretch of a front each design
    /// is within it of the next) — sorted by the first goal. An empty front
    /// is [`Error::NoFeasibleDesign`].
    pub fn finish(&self, full: Vec<Evaluation>) -> Result<Vec<Reported>> {
        let goals = &self.query.goals;
        let full: Vec<Evaluation> = full.into_iter().filter(|e| e.feasible).collect();
        let beats = |a: &Evaluation, b: &Evaluation| {
            let mut better = false;
            for g in goals {
                let s = g.sense.sign();
                let (x, y) = (s * a.value(g.objective), s * b.value(g.objective));
                if x < y {
                    return false;
                }
                better |= x > y + g.objective.accuracy();
            }
            better
        };
        let mut out: Vec<Reported> = full
            .iter()
            .filter(|b| !full.iter().any(|a| beats(a, b)))
            .map(|e| self.reported(e.clone()))
            .collect();
        if out.is_empty() {
            return Err(Error::NoFeasibleDesign(self.query.describe_constraints()));
        }
        let g = goals[0];
        out.sort_by(|a, b| {
            (g.sense.sign() * b.eval.value(g.objective))
                .total_cmp(&(g.sense.sign() * a.eval.value(g.objective)))
        });
        Ok(out)
    }

    /// Wraps a full evaluation with its box faces.
    pub fn reported(&self, eval: Evaluation) -> Reported {
        let mut on_bound = Vec::new();
        let names = [
            ("d3_min", "d3_max"),
            ("d4_min", "d4_max"),
            ("r2_min", "r2_max"),
        ];
        let p = [eval.d3, eval.d4, eval.r2];
        for a in 0..3 {
            let (lo, hi) = self.query.boxes[a];
            if hi > lo {
                let tol = 1e-9 * (hi - lo);
                if (p[a] - lo).abs() <= tol {
                    on_bound.push(names[a].0);
                }
                if (p[a] - hi).abs() <= tol {
                    on_bound.push(names[a].1);
                }
            }
        }
        Reported { eval, on_bound }
    }
}
