//! The half-section's regions by their number of inverse solutions, for
//! any robot: solution counts on a grid around the singular curves' images,
//! joined into connected regions.
//!
//! The count changes only across the images of the singular curves (by 2),
//! so two side by side cells have one count unless an image passes between
//! their centres. The cells an image passes through and their neighbours
//! (the images sampled at most half a cell apart) are counted one by one;
//! every other cell takes the count of its connected piece of such cells,
//! flooded from a counted neighbour (a piece with none is counted once).
//! This counts about a tenth of the cells and gives the same counts as all
//! of them (tested on random robots).

use super::ik::Quartic;
use super::singular::Curve;
use super::SECTION_GRID;
use crate::robot::Robot;

/// The grid: `nr × nz` cells over `[0, rmax] × [−zmax, zmax]`, row-major
/// from `z = −zmax`, counts at the cell centres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionGrid {
    /// Cells along ρ.
    pub nr: usize,
    /// Cells along z.
    pub nz: usize,
    /// ρ of the far edge.
    pub rmax: f64,
    /// |z| of the top and bottom edges.
    pub zmax: f64,
}

impl SectionGrid {
    /// `nr × 2·nr` cells over the images' bounding box, 5 % wider.
    pub fn around(curves: &[Curve], nr: usize) -> SectionGrid {
        let (mut rmax, mut zmax) = (0.0f64, 0.0f64);
        for c in curves {
            for p in &c.image {
                rmax = rmax.max(p[0]);
                zmax = zmax.max(p[1].abs());
            }
        }
        SectionGrid {
            nr,
            nz: 2 * nr,
            rmax: 1.05 * rmax.max(1e-3),
            zmax: 1.05 * zmax.max(1e-3),
        }
    }

    /// The centre `(ρ, z)` of cell `(i, j)`.
    pub fn centre(&self, i: usize, j: usize) -> (f64, f64) {
        (
            self.rmax * (i as f64 + 0.5) / self.nr as f64,
            -self.zmax + 2.0 * self.zmax * (j as f64 + 0.5) / self.nz as f64,
        )
    }

    /// The count of every cell by solving each one (the reference).
    pub fn counts_everywhere(&self, r: &Robot) -> Vec<usize> {
        let q = Quartic::new(r);
        (0..self.nr * self.nz)
            .map(|k| {
                let (rho, z) = self.centre(k % self.nr, k / self.nr);
                q.roots(rho, z).len()
            })
            .collect()
    }

    /// The count of every cell, solving only the blocks the images of
    /// `curves` pass near (see the module doc).
    pub fn counts(&self, r: &Robot, curves: &[Curve]) -> Vec<usize> {
        self.counts_solving(r, curves).0
    }

    /// [`SectionGrid::counts`] and how many points it solved.
    pub fn counts_solving(&self, r: &Robot, curves: &[Curve]) -> (Vec<usize>, usize) {
        let (padded, solved) = self.padded_counts(r, curves);
        let w = self.nr + 2;
        let counts = (0..self.nz)
            .flat_map(|j| padded[(j + 1) * w + 1..(j + 1) * w + 1 + self.nr].iter())
            .map(|&c| c as usize)
            .collect();
        (counts, solved)
    }

    /// The counts on the padded grid (see [`Padded`]) and how many points
    /// were solved.
    fn padded_counts(&self, r: &Robot, curves: &[Curve]) -> (Vec<u8>, usize) {
        let (nr, nz) = (self.nr, self.nz);
        let near = self.near_cells(curves);
        let q = Quartic::new(r);
        let pad = Padded::new(nr, nz);
        let mut out = pad.cells(Padded::UNSET);
        let mut solved = 0;
        for j in 0..nz {
            for i in 0..nr {
                if near[j * nr + i] {
                    let (rho, z) = self.centre(i, j);
                    out[pad.index(i, j)] = q.count(rho, z) as u8;
                    solved += 1;
                }
            }
        }
        // the far cells: one count per connected piece, flooded from a
        // near neighbour's count (the only cells set beside an unset one)
        // or, for a piece with none, its first cell's
        let mut stack = Vec::new();
        for j0 in 0..nz {
            for i0 in 0..nr {
                let k0 = pad.index(i0, j0);
                if out[k0] != Padded::UNSET {
                    continue;
                }
                let n = match pad.beside(k0).into_iter().find(|&m| out[m] < Padded::AXIS) {
                    Some(m) => out[m],
                    None => {
                        let (rho, z) = self.centre(i0, j0);
                        solved += 1;
                        q.count(rho, z) as u8
                    }
                };
                out[k0] = n;
                stack.push(k0);
                while let Some(k) = stack.pop() {
                    for m in pad.beside(k) {
                        if out[m] == Padded::UNSET {
                            out[m] = n;
                            stack.push(m);
                        }
                    }
                }
            }
        }
        (out, solved)
    }

    /// The cells an image passes through and their eight neighbours (the
    /// images sampled at most half a cell apart): no image crosses the
    /// segment between two side by side centres unless both are near.
    fn near_cells(&self, curves: &[Curve]) -> Vec<bool> {
        let (nr, nz) = (self.nr, self.nz);
        let cell = (self.rmax / nr as f64, 2.0 * self.zmax / nz as f64);
        let mut near = vec![false; nr * nz];
        let mut mark = |rho: f64, z: f64| {
            let i = (rho / cell.0).floor();
            let j = ((z + self.zmax) / cell.1).floor();
            if !(i > -2.0 && j > -2.0 && i < nr as f64 + 1.0 && j < nz as f64 + 1.0) {
                return;
            }
            let (i, j) = (i as i64, j as i64);
            for jj in (j - 1).max(0)..=(j + 1).min(nz as i64 - 1) {
                for ii in (i - 1).max(0)..=(i + 1).min(nr as i64 - 1) {
                    near[jj as usize * nr + ii as usize] = true;
                }
            }
        };
        for c in curves {
            let n = c.image.len();
            for k in 0..n {
                let (a, b) = (c.image[k], c.image[(k + 1) % n]);
                let steps = ((b[0] - a[0]).abs() / cell.0)
                    .max((b[1] - a[1]).abs() / cell.1)
                    .mul_add(2.0, 1.0)
                    .min(1e5) as usize;
                for s in 0..=steps {
                    let t = s as f64 / steps as f64;
                    mark(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
                }
            }
        }
        near
    }
}

/// The section grid with a frame of marker cells: cell `(i, j)` at
/// `(j + 1)·(nr + 2) + i + 1`, the column left of the grid (axis 1)
/// holding [`Padded::AXIS`], the other frame cells [`Padded::OUTSIDE`], so
/// that every grid cell has four neighbours and a flood needs no bounds
/// test. Counts (at most 4) and markers share one byte.
#[derive(Debug, Clone, Copy)]
struct Padded {
    nr: usize,
    nz: usize,
}

impl Padded {
    /// A cell not counted yet.
    const UNSET: u8 = u8::MAX;
    /// The frame beyond `ρ = rmax` and `|z| = zmax`.
    const OUTSIDE: u8 = u8::MAX - 1;
    /// The frame at `ρ < 0`: axis 1.
    const AXIS: u8 = u8::MAX - 2;

    fn new(nr: usize, nz: usize) -> Padded {
        Padded { nr, nz }
    }

    /// Every grid cell set to `value`, the frame to its markers.
    fn cells(&self, value: u8) -> Vec<u8> {
        let w = self.nr + 2;
        let mut v = vec![Padded::OUTSIDE; w * (self.nz + 2)];
        for j in 0..self.nz {
            v[(j + 1) * w] = Padded::AXIS;
            v[(j + 1) * w + 1..(j + 1) * w + 1 + self.nr].fill(value);
        }
        v
    }

    fn index(&self, i: usize, j: usize) -> usize {
        (j + 1) * (self.nr + 2) + i + 1
    }

    /// The four cells side by side with the grid cell at index `k`.
    fn beside(&self, k: usize) -> [usize; 4] {
        let w = self.nr + 2;
        [k - 1, k + 1, k - w, k + w]
    }
}

/// The area of the half-section's 4-solution cells (units of d2²) on an
/// `nr × 2·nr` grid over the images' bounding box (the counts of
/// [`SectionGrid::counts`], about a tenth of the cells solved): the quick
/// form of the 4-solution area, for maps.
pub fn four_solution_area(r: &Robot, curves: &[Curve], nr: usize) -> f64 {
    let grid = SectionGrid::around(curves, nr);
    let fours = grid.counts(r, curves).iter().filter(|&&c| c == 4).count();
    fours as f64 * (grid.rmax / nr as f64) * (2.0 * grid.zmax / grid.nz as f64)
}

/// `((enclosed 0, 2-solution, 4-solution regions, cavity, axial void),
/// every count seen)` from a grid of the half-section around the images
/// ([`SECTION_GRID`] ρ cells, twice as many in z).
pub fn section_regions(
    r: &Robot,
    curves: &[Curve],
) -> ((usize, usize, usize, bool, bool), Vec<usize>) {
    let grid = SectionGrid::around(curves, SECTION_GRID);
    let (nr, nz) = (grid.nr, grid.nz);
    let (count, _) = grid.padded_counts(r, curves);
    let pad = Padded::new(nr, nz);
    // connected pieces of one count: (count, touches the outside, touches
    // axis 1), by flooding
    let mut comps: Vec<(u8, bool, bool)> = Vec::new();
    let mut seen = vec![false; count.len()];
    let mut stack = Vec::new();
    for j0 in 0..nz {
        for i0 in 0..nr {
            let k0 = pad.index(i0, j0);
            if seen[k0] {
                continue;
            }
            seen[k0] = true;
            stack.push(k0);
            let mut e = (count[k0], false, false);
            while let Some(k) = stack.pop() {
                for m in pad.beside(k) {
                    let c = count[m];
                    if c == Padded::OUTSIDE {
                        e.1 = true;
                    } else if c == Padded::AXIS {
                        e.2 = true;
                    } else if c == e.0 && !seen[m] {
                        seen[m] = true;
                        stack.push(m);
                    }
                }
            }
            comps.push(e);
        }
    }
    let (mut zero, mut two, mut four, mut cavity, mut void) = (0, 0, 0, false, false);
    for &(c, outside, axis) in &comps {
        match c {
            0 if !outside => {
                if axis {
                    void = true;
                } else {
                    zero += 1;
                    cavity = true;
                }
            }
            2 => two += 1,
            4 => four += 1,
            _ => {}
        }
    }
    // the counts seen (at most 4), ascending
    let mut present = [false; 5];
    for &c in count.iter().filter(|&&c| c <= 4) {
        present[c as usize] = true;
    }
    let seen = (0..5).filter(|&c| present[c]).collect();
    ((zero, two, four, cavity, void), seen)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::general::{kinematics, singular, TORUS_GRID};

    #[test]
    fn counting_near_the_images_only_gives_every_cells_count() {
        let mut solved = 0.0;
        let robots = kinematics::tests::robots(30);
        for r in &robots {
            let curves = singular::curves(r, TORUS_GRID);
            let (mut rmax, mut zmax) = (0.0f64, 0.0f64);
            for p in curves.iter().flat_map(|c| &c.image) {
                rmax = rmax.max(p[0]);
                zmax = zmax.max(p[1].abs());
            }
            let g = SectionGrid {
                nr: SECTION_GRID,
                nz: 2 * SECTION_GRID,
                rmax: 1.05 * rmax,
                zmax: 1.05 * zmax,
            };
            let ((fast, work), all) = (g.counts_solving(r, &curves), g.counts_everywhere(r));
            let differ = fast.iter().zip(&all).filter(|(a, b)| a != b).count();
            assert_eq!(differ, 0, "{r:?}: {differ} cells differ");
            assert!(
                all.iter().any(|&n| n > 0),
                "{r:?}: the grid sees the workspace"
            );
            solved += work as f64 / all.len() as f64 / robots.len() as f64;
        }
        assert!(solved < 0.5, "solved {:.0} % of the cells", 100.0 * solved);
        println!("solved {:.1} % of the cells", 100.0 * solved);
    }
}
