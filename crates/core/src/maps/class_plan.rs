//! Class maps computed coarse to fine: the cells are classified where the
//! class changes, and filled in where it does not.
//!
//! Level `k` is the lattice `L_k` of the cells whose column is a multiple of
//! the stride `s_k = FIRST_STRIDE/2^k` (or the last column), and likewise
//! for rows; each lattice refines the one before, so a *square* of `L_k`
//! (four neighbouring lattice cells) holds four squares of `L_{k+1}`. `L_0`
//! is classified whole. A square of `L_k` (its corners classified, or
//! filled by a settled neighbour) is
//! - *settled* when its corners and the lattice cells round it (its eight
//!   neighbour squares' corners, at strides of [`WIDE_STRIDE`] or more) are
//!   of one class: every cell inside takes that class, and nothing in it is
//!   classified again;
//! - *active* otherwise: the cells of `L_{k+1}` in it are classified next.
//!
//! At stride 1 every cell is classified or filled. A class region that lies
//! wholly between the lattice cells of a settled square is missed (a thin
//! sliver at the coarse strides): looking at the ring round a square at the
//! coarse strides catches a boundary that bends out between two lattice
//! cells, and the tests measure what is left against the direct map
//! ([`ClassMap::compute`]).
//!
//! A caller (the page's workers, a loop) hands out the cells of
//! [`ClassPlan::order`] up to [`ClassPlan::available`] and stores each class
//! with [`ClassPlan::set`]; when the last cell of a level arrives the next
//! level is planned and `available` grows. [`ClassPlan::picture`] is the
//! map as far as it is known (every cell shows the class of its nearest
//! classified lattice cell).

use super::classes::{CellClass, ClassMap, MapSpec};
use crate::error::{Error, Result};

/// Stride of the first level (cells).
pub const FIRST_STRIDE: usize = 32;

/// At this stride or more a square is active when the ring of lattice
/// cells round it is not of its class either. (At 8 instead of 4, a
/// 120 × 100 map of the family's d3 × d4 plane classified 1978 cells
/// instead of 2847, but 110 were wrong instead of none.)
pub const WIDE_STRIDE: usize = 4;

/// What is known of one cell.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Cell {
    /// Nothing yet.
    Unknown,
    /// Handed out, not arrived.
    Requested,
    /// Classified.
    Computed(CellClass),
    /// Inside a settled square: its class.
    Filled(CellClass),
}

impl Cell {
    fn class(&self) -> Option<CellClass> {
        match *self {
            Cell::Computed(c) | Cell::Filled(c) => Some(c),
            _ => None,
        }
    }
}

/// The lattice positions of stride `s` on `0..n`: the multiples of `s` and
/// the last position.
fn lattice(n: usize, s: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (0..n).step_by(s).collect();
    if v.last() != Some(&(n - 1)) {
        v.push(n - 1);
    }
    v
}

/// A class map being computed coarse to fine.
#[derive(Debug, Clone)]
pub struct ClassPlan {
    /// What the map is of.
    pub spec: MapSpec,
    cells: Vec<Cell>,
    order: Vec<(u32, u32)>,
    /// Stride of the level being computed.
    stride: usize,
    /// Cells of the current level not arrived yet.
    pending: usize,
    /// Cells classified so far.
    computed: usize,
}

impl ClassPlan {
    /// The plan of `spec`, its first level ready to hand out.
    pub fn new(spec: MapSpec) -> ClassPlan {
        let (nx, ny) = (spec.x.n, spec.y.n);
        let mut plan = ClassPlan {
            spec,
            cells: vec![Cell::Unknown; nx * ny],
            order: Vec::new(),
            stride: FIRST_STRIDE,
            pending: 0,
            computed: 0,
        };
        if nx < 2 || ny < 2 {
            // one row or column: no squares to refine, every cell at once
            plan.stride = 1;
            for j in 0..ny {
                for i in 0..nx {
                    plan.request(i, j);
                }
            }
            return plan;
        }
        for &j in &lattice(ny, FIRST_STRIDE) {
            for &i in &lattice(nx, FIRST_STRIDE) {
                plan.request(i, j);
            }
        }
        plan
    }

    fn idx(&self, i: usize, j: usize) -> usize {
        j * self.spec.x.n + i
    }

    fn request(&mut self, i: usize, j: usize) {
        let k = self.idx(i, j);
        if self.cells[k] == Cell::Unknown {
            self.cells[k] = Cell::Requested;
            self.order.push((i as u32, j as u32));
            self.pending += 1;
        }
    }

    /// The cells to classify, `(column, row)`, in the order they are
    /// handed out (it grows level by level).
    pub fn order(&self) -> &[(u32, u32)] {
        &self.order
    }

    /// How many cells of [`ClassPlan::order`] can be handed out now.
    pub fn available(&self) -> usize {
        self.order.len()
    }

    /// Cells classified so far.
    pub fn computed(&self) -> usize {
        self.computed
    }

    /// Every cell is classified or filled.
    pub fn is_done(&self) -> bool {
        self.pending == 0 && self.stride == 1
    }

    /// The class of the `k`-th cell of the order has arrived; `Ok(true)`
    /// when it completed a level (the next one is planned: `available`
    /// may have grown, or the map is done).
    pub fn set(&mut self, k: usize, c: CellClass) -> Result<bool> {
        let &(i, j) = self.order.get(k).ok_or_else(|| {
            Error::InvalidMap(format!("cell {k} of a plan of {}", self.order.len()))
        })?;
        let idx = self.idx(i as usize, j as usize);
        if self.cells[idx] != Cell::Requested {
            return Ok(false);
        }
        self.cells[idx] = Cell::Computed(c);
        self.computed += 1;
        self.pending -= 1;
        let mut completed = false;
        while self.pending == 0 && self.stride > 1 {
            self.next_level();
            completed = true;
        }
        Ok(completed || self.is_done())
    }

    /// Settles or activates every square of the current level whose
    /// corners were classified, and requests the next level's cells.
    fn next_level(&mut self) {
        let s = self.stride;
        let (nx, ny) = (self.spec.x.n, self.spec.y.n);
        let (xs, ys) = (lattice(nx, s), lattice(ny, s));
        let (fx, fy) = (lattice(nx, s / 2), lattice(ny, s / 2));
        let mut to_request = Vec::new();
        for b in 0..ys.len().saturating_sub(1) {
            for a in 0..xs.len().saturating_sub(1) {
                let corners = [(a, b), (a + 1, b), (a + 1, b + 1), (a, b + 1)];
                let classes: Vec<Option<CellClass>> = corners
                    .iter()
                    .map(|&(p, q)| self.cells[self.idx(xs[p], ys[q])].class())
                    .collect();
                if classes.iter().any(|c| c.is_none()) {
                    continue; // not reached (every lattice cell is known by now)
                }
                let first = classes[0].expect("checked");
                let mut uniform = classes.iter().all(|c| *c == Some(first));
                if uniform && s >= WIDE_STRIDE {
                    uniform = self.ring_is(&xs, &ys, a, b, first);
                }
                let (x0, x1, y0, y1) = (xs[a], xs[a + 1], ys[b], ys[b + 1]);
                if uniform {
                    for j in y0..=y1 {
                        for i in x0..=x1 {
                            let k = self.idx(i, j);
                            if self.cells[k] == Cell::Unknown {
                                self.cells[k] = Cell::Filled(first);
                            }
                        }
                    }
                } else {
                    for &j in fy.iter().filter(|&&j| (y0..=y1).contains(&j)) {
                        for &i in fx.iter().filter(|&&i| (x0..=x1).contains(&i)) {
                            to_request.push((i, j));
                        }
                    }
                }
            }
        }
        for (i, j) in to_request {
            self.request(i, j);
        }
        self.stride = s / 2;
    }

    /// The lattice cells round square `(a, b)` (its neighbour squares'
    /// corners) that are known are all of class `c`.
    fn ring_is(&self, xs: &[usize], ys: &[usize], a: usize, b: usize, c: CellClass) -> bool {
        let (a0, a1) = (a.saturating_sub(1), (a + 2).min(xs.len() - 1));
        let (b0, b1) = (b.saturating_sub(1), (b + 2).min(ys.len() - 1));
        (b0..=b1).all(|q| {
            (a0..=a1).all(|p| {
                self.cells[self.idx(xs[p], ys[q])]
                    .class()
                    .is_none_or(|d| d == c)
            })
        })
    }

    /// The map as far as it is known: a cell not classified or filled yet
    /// shows the class of the nearest classified lattice cell of the
    /// finest level that has one (the first level is always known once it
    /// arrived; before that, `None`).
    pub fn picture(&self) -> Option<ClassMap> {
        let (nx, ny) = (self.spec.x.n, self.spec.y.n);
        let mut cells = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                cells.push(self.shown(i, j)?);
            }
        }
        Some(ClassMap {
            spec: self.spec,
            cells,
        })
    }

    /// The class cell `(i, j)` shows (see [`ClassPlan::picture`]).
    fn shown(&self, i: usize, j: usize) -> Option<CellClass> {
        if let Some(c) = self.cells[self.idx(i, j)].class() {
            return Some(c);
        }
        let (nx, ny) = (self.spec.x.n, self.spec.y.n);
        let near = |v: usize, n: usize, s: usize| {
            let lo = v / s * s;
            let hi = (lo + s).min(n - 1);
            if v - lo <= hi - v {
                lo
            } else {
                hi
            }
        };
        let mut s = 1;
        while s <= FIRST_STRIDE {
            let (p, q) = (near(i, nx, s), near(j, ny, s));
            if let Some(c) = self.cells[self.idx(p, q)].class() {
                return Some(c);
            }
            s *= 2;
        }
        None
    }

    /// Classifies every cell in turn (a loop on one thread: tests, or a
    /// caller without workers).
    pub fn run(&mut self) -> Result<()> {
        let mut k = 0;
        while k < self.available() {
            let (i, j) = self.order[k];
            let (x, y) = (
                self.spec.x.centre(i as usize),
                self.spec.y.centre(j as usize),
            );
            let c = CellClass::of(&self.spec.params_at(x, y).robot()?);
            self.set(k, c)?;
            k += 1;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::maps::classes::{Axis, RobotParams};

    fn spec(x: &str, y: &str, nx: usize, ny: usize) -> MapSpec {
        MapSpec::new(
            Axis::parse(x, nx).unwrap(),
            Axis::parse(y, ny).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap()
    }

    #[test]
    fn lattices_hold_the_multiples_and_the_last_cell() {
        assert_eq!(lattice(10, 4), vec![0, 4, 8, 9]);
        assert_eq!(lattice(9, 4), vec![0, 4, 8]);
        assert_eq!(lattice(1, 32), vec![0]);
    }

    /// The refined map against every cell classified: the family's d3 × d4
    /// plane (closed-form cells, many boundaries) and a plane of twists.
    #[test]
    fn the_refined_map_is_the_direct_map_but_for_a_few_cells() {
        for (x, y, nx, ny, most_wrong) in [
            ("d3:0.5:4.5", "d4:0.5:4.5", 120, 100, 0.005),
            ("d3:0.5:4", "alpha3:2:178", 36, 30, 0.02),
        ] {
            let s = spec(x, y, nx, ny);
            let mut plan = ClassPlan::new(s);
            plan.run().unwrap();
            assert!(plan.is_done());
            let left = plan.cells.iter().filter(|c| c.class().is_none()).count();
            assert_eq!(left, 0, "{x} × {y}: every cell classified or filled");
            let (got, want) = (plan.picture().unwrap(), ClassMap::compute(s).unwrap());
            let wrong = got
                .cells
                .iter()
                .zip(&want.cells)
                .filter(|(a, b)| a != b)
                .count();
            let share = wrong as f64 / (nx * ny) as f64;
            println!(
                "{x} × {y}: {} of {} cells classified, {wrong} wrong",
                plan.computed(),
                nx * ny
            );
            assert!(share <= most_wrong, "{x} × {y}: {wrong} cells wrong");
            assert!(
                plan.computed() < nx * ny * 3 / 4,
                "{x} × {y}: {} cells classified",
                plan.computed()
            );
        }
    }

    #[test]
    fn the_picture_exists_once_the_first_level_arrived_and_levels_grow() {
        let mut plan = ClassPlan::new(spec("d3:0.5:4.5", "d4:0.5:4.5", 70, 50));
        let first = plan.available();
        assert_eq!(first, 4 * 3, "columns 0, 32, 64, 69; rows 0, 32, 49");
        assert!(plan.picture().is_none());
        let c = CellClass::of_topology(crate::classify::Topology::WT1);
        let mut grew = false;
        for k in 0..first {
            grew |= plan.set(k, c).unwrap();
        }
        // one class everywhere: every square settles, nothing more to do
        assert!(grew && plan.is_done() && plan.available() == first);
        assert!(plan.picture().unwrap().cells.iter().all(|d| *d == c));
        assert!(plan.set(99, c).is_err());
    }

    #[test]
    fn a_single_row_is_classified_cell_by_cell() {
        let mut plan = ClassPlan::new(spec("d3:0.5:4.5", "d4:1:1.2", 40, 1));
        assert_eq!(plan.available(), 40);
        plan.run().unwrap();
        let want = ClassMap::compute(plan.spec).unwrap();
        assert_eq!(plan.picture().unwrap(), want);
    }
}
