//! Where labels go: the topology labels of the parameter plane at the
//! deepest point of each cell, and the surface labels along their curves.

use ortho3r_core::classify::surfaces::Surface;
use ortho3r_core::maps::Grid;

/// Where along its visible polyline a surface label reads best (fraction of
/// the points), chosen so that the seven labels do not collide at r2 = 1.
pub fn surface_label_fraction(s: Surface) -> f64 {
    match s {
        Surface::C1 => 0.97,
        Surface::C2 => 0.55,
        Surface::C3 => 0.35,
        Surface::C4 => 0.9,
        Surface::E1 => 0.97,
        Surface::E2 => 0.8,
        Surface::E3 => 0.65,
    }
}

/// For each class present in `classes` (row-major over `grid`, e.g. from
/// [`ortho3r_core::maps::classification_map`]), the point of its cells
/// farthest from any other class (a good place for a label):
/// `(class, d3, d4)`. Works for any class type (topologies, domains).
pub fn label_points<T: Copy + PartialEq + Ord>(
    grid: &Grid,
    classes: &[Option<T>],
) -> Vec<(T, f64, f64)> {
    label_points_with_depth(grid, classes)
        .into_iter()
        .map(|(t, x, y, _)| (t, x, y))
        .collect()
}

/// [`label_points`] with each point's depth: its distance (in grid cells,
/// 4-connected) to the nearest cell of another class or the grid's edge.
/// A label that is wider than twice its depth would sit on a curve.
pub fn label_points_with_depth<T: Copy + PartialEq + Ord>(
    grid: &Grid,
    classes: &[Option<T>],
) -> Vec<(T, f64, f64, u32)> {
    let (w, h) = (grid.w(), grid.h());
    let dist = depths(w, h, classes);
    let mut best: Vec<(T, u32, usize)> = Vec::new();
    for (k, c) in classes.iter().enumerate() {
        let Some(t) = c else { continue };
        match best.iter_mut().find(|b| b.0 == *t) {
            Some(b) if dist[k] > b.1 => {
                b.1 = dist[k];
                b.2 = k;
            }
            Some(_) => {}
            None => best.push((*t, dist[k], k)),
        }
    }
    best.sort_by_key(|b| b.0);
    best.into_iter()
        .map(|(t, depth, k)| {
            let (d3, d4) = grid.at(k % w, k / w);
            (t, d3, d4, depth)
        })
        .collect()
}

/// For each class, the deepest of its cells where a label of
/// `half_w(class) × half_h` cells (half sizes) fits entirely inside the
/// class — never on a curve or another cell; classes where no label fits
/// get none: `(class, d3, d4)`.
pub fn fitting_label_points<T: Copy + PartialEq + Ord>(
    grid: &Grid,
    classes: &[Option<T>],
    half_w: impl Fn(&T) -> usize,
    half_h: usize,
) -> Vec<(T, f64, f64)> {
    let (w, h) = (grid.w(), grid.h());
    let depth = depths(w, h, classes);
    let mut order: Vec<usize> = (0..w * h).filter(|&k| classes[k].is_some()).collect();
    order.sort_by_key(|&k| std::cmp::Reverse(depth[k]));
    let mut out: Vec<(T, f64, f64)> = Vec::new();
    for k in order {
        let Some(t) = classes[k] else { continue };
        if out.iter().any(|o| o.0 == t) {
            continue;
        }
        let (i, j) = (k % w, k / w);
        let hw = half_w(&t);
        if i < hw || i + hw >= w || j < half_h || j + half_h >= h {
            continue;
        }
        let fits = (j - half_h..=j + half_h)
            .all(|y| (i - hw..=i + hw).all(|x| classes[y * w + x] == Some(t)));
        if fits {
            let (d3, d4) = grid.at(i, j);
            out.push((t, d3, d4));
        }
    }
    out.sort_by_key(|o| o.0);
    out
}

/// A label inside its cell: `(class, d3, d4)` of its centre.
pub type Placed<T> = (T, f64, f64);

/// A label too big for its cell, set beside it with a leader line: the
/// label's centre `at` and the point of the cell it names, `anchor`, both
/// `(d3, d4)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Leader<T> {
    /// The class named.
    pub class: T,
    /// The deepest point of the class's cells (where the line ends).
    pub anchor: (f64, f64),
    /// The label's centre.
    pub at: (f64, f64),
}

/// Labels for every class present in `classes`: those of
/// [`fitting_label_points`], and for each class where no label fits (a thin
/// band) a [`Leader`]: the label box (half sizes `half_w × half_h` cells,
/// and a cell of padding) on the nearest free spot around the class's deepest cell — inside the
/// grid, clear of every other label by a cell and of the anchor — preferring
/// spots that lie on one class (not across a curve), then the least of the
/// distance (rows) plus 4 per band and 8 per other leader line the line
/// crosses. A class with no free spot
/// within a third of the grid gets none.
pub fn labels_with_leaders<T: Copy + PartialEq + Ord>(
    grid: &Grid,
    classes: &[Option<T>],
    half_w: impl Fn(&T) -> usize,
    half_h: usize,
) -> (Vec<Placed<T>>, Vec<Leader<T>>) {
    let (w, h) = (grid.w(), grid.h());
    let fitted = fitting_label_points(grid, classes, &half_w, half_h);
    // boxes taken, in cells: (i0, i1, j0, j1) inclusive
    let cell_of = |d3: f64, d4: f64| -> (usize, usize) {
        let (x0, y0) = grid.at(0, 0);
        let (x1, y1) = grid.at(w - 1, h - 1);
        let i = if w > 1 {
            (d3 - x0) / (x1 - x0) * (w - 1) as f64
        } else {
            0.0
        };
        let j = if h > 1 {
            (d4 - y0) / (y1 - y0) * (h - 1) as f64
        } else {
            0.0
        };
        (i.round().max(0.0) as usize, j.round().max(0.0) as usize)
    };
    let mut taken: Vec<(i64, i64, i64, i64)> = fitted
        .iter()
        .map(|(t, x, y)| {
            let (i, j) = cell_of(*x, *y);
            let (hw, hh) = (half_w(t) as i64, half_h as i64);
            (i as i64 - hw, i as i64 + hw, j as i64 - hh, j as i64 + hh)
        })
        .collect();
    let mut leaders = Vec::new();
    let mut lines: Vec<((i64, i64), (i64, i64))> = Vec::new();
    let deepest = label_points_with_depth(grid, classes);
    let reach = (w.max(h) / 3).max(4) as i64;
    for (t, ax, ay, _) in deepest {
        if fitted.iter().any(|f| f.0 == t) {
            continue;
        }
        let (ai, aj) = cell_of(ax, ay);
        let (ai, aj) = (ai as i64, aj as i64);
        // one cell more each way: the box drawn around the text
        let (hw, hh) = (half_w(&t) as i64 + 1, half_h as i64 + 1);
        let free = |c: (i64, i64), taken: &[(i64, i64, i64, i64)]| {
            let b = (c.0 - hw, c.0 + hw, c.1 - hh, c.1 + hh);
            let inside = b.0 >= 0 && b.2 >= 0 && b.1 < w as i64 && b.3 < h as i64;
            let clear = taken
                .iter()
                .all(|o| b.1 + 1 < o.0 || o.1 + 1 < b.0 || b.3 + 1 < o.2 || o.3 + 1 < b.2);
            let off_anchor = ai + 1 < b.0 || b.1 + 1 < ai || aj + 1 < b.2 || b.3 + 1 < aj;
            inside && clear && off_anchor
        };
        let uniform = |c: (i64, i64)| {
            let first = classes[(c.1 * w as i64 + c.0) as usize];
            (c.1 - hh..=c.1 + hh).all(|y| {
                (c.0 - hw..=c.0 + hw).all(|x| classes[(y * w as i64 + x) as usize] == first)
            })
        };
        // the class changes met along the leader line (fewer: a line that
        // does not cross other bands on its way)
        let crossings = |c: (i64, i64)| {
            let n = 2 * ((c.0 - ai).abs().max((c.1 - aj).abs()) as usize).max(1);
            let mut last = classes[(aj * w as i64 + ai) as usize];
            let mut changes = 0;
            for k in 1..=n {
                let f = k as f64 / n as f64;
                let x = (ai as f64 + f * (c.0 - ai) as f64).round() as i64;
                let y = (aj as f64 + f * (c.1 - aj) as f64).round() as i64;
                let here = classes[(y * w as i64 + x) as usize];
                if here != last {
                    changes += 1;
                    last = here;
                }
            }
            changes
        };
        let mut found = None;
        for pass in 0..2 {
            let mut best: Option<(usize, (i64, i64))> = None;
            for r in 1..=reach {
                for k in 0..24 {
                    let a = k as f64 * std::f64::consts::PI / 12.0;
                    let c = (
                        ai + (r as f64 * a.cos() * (hw + 1) as f64 / (hh + 1) as f64).round()
                            as i64,
                        aj + (r as f64 * a.sin()).round() as i64,
                    );
                    if free(c, &taken) && (pass == 1 || uniform(c)) {
                        let cross = lines
                            .iter()
                            .filter(|l: &&((i64, i64), (i64, i64))| {
                                segments_cross(((ai, aj), c), **l)
                            })
                            .count();
                        // (in rows: a band crossed weighs 4 rows of distance)
                        let cost = r as usize + 4 * crossings(c) + 8 * cross;
                        if best.is_none_or(|b| cost < b.0) {
                            best = Some((cost, c));
                        }
                    }
                }
            }
            if let Some(b) = best {
                found = Some(b.1);
                break;
            }
        }
        if let Some(c) = found {
            taken.push((c.0 - hw, c.0 + hw, c.1 - hh, c.1 + hh));
            lines.push(((ai, aj), c));
            leaders.push(Leader {
                class: t,
                anchor: (ax, ay),
                at: grid.at(c.0 as usize, c.1 as usize),
            });
        }
    }
    (fitted, leaders)
}

/// Whether two segments (grid cells) cross properly (a shared end point or
/// a touch does not count).
fn segments_cross(a: ((i64, i64), (i64, i64)), b: ((i64, i64), (i64, i64))) -> bool {
    let orient = |p: (i64, i64), q: (i64, i64), r: (i64, i64)| {
        ((q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0)).signum()
    };
    let (d1, d2) = (orient(b.0, b.1, a.0), orient(b.0, b.1, a.1));
    let (d3, d4) = (orient(a.0, a.1, b.0), orient(a.0, a.1, b.1));
    d1 * d2 < 0 && d3 * d4 < 0
}

/// The distance (cells, 4-connected) of every cell to another class or the
/// edge.
fn depths<T: PartialEq>(w: usize, h: usize, classes: &[Option<T>]) -> Vec<u32> {
    let mut dist = vec![u32::MAX; w * h];
    let mut queue = std::collections::VecDeque::new();
    for j in 0..h {
        for i in 0..w {
            let k = j * w + i;
            let border = i == 0
                || j == 0
                || i + 1 == w
                || j + 1 == h
                || [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .any(|&(a, b)| {
                        let (x, y) = (i as i64 + a, j as i64 + b);
                        classes[(y as usize) * w + x as usize] != classes[k]
                    });
            if border {
                dist[k] = 0;
                queue.push_back(k);
            }
        }
    }
    while let Some(k) = queue.pop_front() {
        let (i, j) = (k % w, k / w);
        for (a, b) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
            let (x, y) = (i as i64 + a, j as i64 + b);
            if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                continue;
            }
            let n = y as usize * w + x as usize;
            if classes[n] == classes[k] && dist[n] == u32::MAX {
                dist[n] = dist[k] + 1;
                queue.push_back(n);
            }
        }
    }
    dist
}

#[cfg(test)]
mod tests {
    use super::*;
    use ortho3r_core::classify::classify;
    use ortho3r_core::maps::classification_map;
    use ortho3r_core::Manipulator;

    #[test]
    fn crossing_segments_are_told_from_touching_and_parallel_ones() {
        assert!(segments_cross(((0, 0), (4, 4)), ((0, 4), (4, 0))));
        assert!(
            !segments_cross(((0, 0), (4, 4)), ((4, 4), (8, 0))),
            "a shared end"
        );
        assert!(
            !segments_cross(((0, 0), (4, 0)), ((0, 1), (4, 1))),
            "parallel"
        );
        assert!(
            !segments_cross(((0, 0), (1, 1)), ((3, 0), (0, 3))),
            "short of it"
        );
    }

    #[test]
    fn label_points_fall_in_their_cell() {
        let g = Grid::new((0.0, 5.0), (0.0, 5.0), 120, 120).unwrap();
        let cls = classification_map(&g, 1.0);
        let pts = label_points(&g, &cls);
        assert_eq!(pts.len(), 9);
        for (t, d3, d4) in pts {
            let m = Manipulator::new(d3, d4, 1.0).unwrap();
            assert_eq!(classify(&m).wt, t);
        }
    }
}
