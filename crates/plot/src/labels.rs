//! Where labels go: the topology labels of the parameter plane at the
//! deepest point of each cell, and the surface labels along their curves.

use ortho3r_core::maps::Grid;
use ortho3r_core::surfaces::Surface;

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
    let (w, h) = (grid.w, grid.h);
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
    let (w, h) = (grid.w, grid.h);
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
