//! Aspects: the connected components of the torus minus the singular set.
//!
//! Every singular branch is a graph over θ2 (`θ3 = f(θ2)`, `f + π`, and the
//! constant lines `±β`), so the count is exact by a sweep in θ2: between two
//! consecutive crossing abscissae the cyclic order of the curves on each
//! vertical circle is constant, and the arcs between them are the traces of
//! the aspects. Arcs on both sides of a crossing abscissa belong to the same
//! aspect when they end on the same arc of that vertical circle; arcs pinched
//! to a point (between the two crossing curves) do not connect.
//!
//! `r2 = 0` is non-generic: S1, S2 become the lines θ3 ∈ {0, π} plus, when
//! `d3 >= 1`, the vertical lines `c2 = −1/d3`; the count is then the product
//! of the numbers of horizontal and vertical lines (exact).

use crate::kinematics::axis2_lines;
use crate::math::unionfind::UnionFind;
use crate::params::Manipulator;
use crate::singular::{crossings_with_line, theta3_on};
use std::f64::consts::PI;

/// The aspects of a manipulator as a labelling of the torus.
#[derive(Debug, Clone)]
pub struct AspectMap {
    man: Manipulator,
    lines: Vec<f64>,
    /// Sorted crossing abscissae θ2 (empty: the curves never cross).
    crit: Vec<f64>,
    /// Curve order (by θ3 mod 2π) in each θ2 interval.
    orders: Vec<Vec<usize>>,
    /// Aspect id (0-based, compact) of arc `j` of interval `i`: `ids[i][j]`.
    ids: Vec<Vec<usize>>,
    count: usize,
    /// The singular branches are pairwise disjoint.
    pub generic: bool,
    /// r2 = 0: horizontal lines and vertical lines θ2 = ±acos(−1/d3).
    degenerate: Option<(Vec<f64>, Vec<f64>)>,
}

/// θ3 mod 2π, in [0, 2π): a raster's θ3 ∈ [−π, π] needs no division (the
/// same value as `rem_euclid` there, which is a call to `fmod` in wasm).
fn turn(theta3: f64) -> f64 {
    if (0.0..2.0 * PI).contains(&theta3) {
        theta3
    } else if (-2.0 * PI..0.0).contains(&theta3) {
        theta3 + 2.0 * PI
    } else {
        theta3.rem_euclid(2.0 * PI)
    }
}

impl AspectMap {
    /// Builds the labelling (exact sweep, see the module doc).
    pub fn new(man: &Manipulator) -> AspectMap {
        let lines = axis2_lines(man);
        if man.r2 == 0.0 {
            let mut horiz = vec![0.0, PI];
            for l in &lines {
                if !horiz
                    .iter()
                    .any(|h: &f64| crate::math::angle::angle_dist(*h, *l) < 1e-12)
                {
                    horiz.push(*l);
                }
            }
            let vert: Vec<f64> = if man.d3 > 1.0 {
                let a = (-1.0 / man.d3).acos();
                vec![-a, a]
            } else if man.d3 == 1.0 {
                vec![PI]
            } else {
                vec![]
            };
            let count = horiz.len() * vert.len().max(1);
            let generic = vert.is_empty() && horiz.len() == 2 + lines.len();
            let mut h: Vec<f64> = horiz.iter().map(|v| v.rem_euclid(2.0 * PI)).collect();
            h.sort_by(f64::total_cmp);
            return AspectMap {
                man: *man,
                lines,
                crit: vec![],
                orders: vec![],
                ids: vec![],
                count,
                generic,
                degenerate: Some((h, vert)),
            };
        }
        let ncurves = 2 + lines.len();
        let mut crit: Vec<f64> = Vec::new();
        for &l in &lines {
            for (_, t2) in crossings_with_line(man, l) {
                crit.push(t2);
            }
        }
        let generic = crit.is_empty();
        crit.sort_by(f64::total_cmp);
        crit.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        let mut map = AspectMap {
            man: *man,
            lines,
            crit,
            orders: vec![],
            ids: vec![],
            count: 0,
            generic,
            degenerate: None,
        };
        let k = map.crit.len().max(1);
        for i in 0..k {
            let mid = map.interval_mid(i);
            let mut ord: Vec<usize> = (0..ncurves).collect();
            ord.sort_by(|&p, &q| map.value(p, mid).total_cmp(&map.value(q, mid)));
            map.orders.push(ord);
        }
        let id = |i: usize, j: usize| i * ncurves + j;
        let mut uf = UnionFind::new(k * ncurves);
        for i in 0..k {
            let next = (i + 1) % k;
            // boundary abscissa between interval i and the next one
            let t = if map.crit.is_empty() {
                PI
            } else {
                map.crit[(i + 1) % k]
            };
            let vals: Vec<f64> = (0..ncurves).map(|c| map.value(c, t)).collect();
            let same = |p: usize, q: usize| crate::math::angle::angle_dist(vals[p], vals[q]) < 1e-9;
            let key = |s: usize, e: usize| -> Option<usize> {
                if same(s, e) {
                    None
                } else {
                    (0..ncurves).find(|&c| same(c, s))
                }
            };
            for a in 0..ncurves {
                let oa = &map.orders[i];
                let Some(ka) = key(oa[a], oa[(a + 1) % ncurves]) else {
                    continue;
                };
                for b in 0..ncurves {
                    let ob = &map.orders[next];
                    if key(ob[b], ob[(b + 1) % ncurves]) == Some(ka) {
                        uf.union(id(i, a), id(next, b));
                    }
                }
            }
        }
        let mut roots: Vec<usize> = Vec::new();
        let mut ids = vec![vec![0; ncurves]; k];
        for (i, row) in ids.iter_mut().enumerate() {
            for (j, slot) in row.iter_mut().enumerate() {
                let r = uf.find(id(i, j));
                *slot = match roots.iter().position(|&x| x == r) {
                    Some(p) => p,
                    None => {
                        roots.push(r);
                        roots.len() - 1
                    }
                };
            }
        }
        map.ids = ids;
        map.count = roots.len();
        map
    }

    fn value(&self, c: usize, t2: f64) -> f64 {
        let v = if c < 2 {
            theta3_on(&self.man, crate::singular::Branch::ALL[c], t2)
        } else {
            self.lines[c - 2]
        };
        v.rem_euclid(2.0 * PI)
    }

    fn interval_mid(&self, i: usize) -> f64 {
        let k = self.crit.len();
        if k == 0 {
            return 0.0;
        }
        let a = self.crit[i];
        let b = if i + 1 < k {
            self.crit[i + 1]
        } else {
            self.crit[0] + 2.0 * PI
        };
        0.5 * (a + b)
    }

    /// Number of aspects.
    pub fn count(&self) -> usize {
        self.count
    }

    /// The labels along the vertical circle at θ2: `(θ3 start mod 2π, aspect)`
    /// of each arc, sorted by start; a θ3 belongs to the arc with the last
    /// start at or below it (cyclically). Cheap per-column labelling for
    /// rasters: see [`AspectMap::label_in_column`].
    pub fn column(&self, theta2: f64) -> Vec<(f64, usize)> {
        if let Some((h, _)) = &self.degenerate {
            // few lines: sample the labels between the horizontal lines
            return h
                .iter()
                .map(|&start| (start, self.label(theta2, start + 1e-9)))
                .collect();
        }
        let ncurves = 2 + self.lines.len();
        let mut starts: Vec<(f64, usize)> = (0..ncurves)
            .map(|c| {
                let v = self.value(c, theta2);
                (v, self.label(theta2, v + 1e-12))
            })
            .collect();
        starts.sort_by(|a, b| a.0.total_cmp(&b.0));
        starts
    }

    /// Label of θ3 in a column from [`AspectMap::column`].
    pub fn label_in_column(column: &[(f64, usize)], theta3: f64) -> usize {
        let t = turn(theta3);
        match column.iter().rposition(|&(s, _)| s <= t) {
            Some(k) => column[k].1,
            None => column.last().map(|c| c.1).unwrap_or(0),
        }
    }

    /// [`AspectMap::label_in_column`] of every `θ3` of `theta3`, in order:
    /// the same labels, found by walking the column's starts when θ3
    /// descends (a raster's rows, top to bottom: a comparison or two per
    /// row) and by a search where it jumps up (the wrap at θ3 = 0).
    pub fn column_labels(column: &[(f64, usize)], theta3: &[f64]) -> Vec<usize> {
        let last = column.last().map_or(0, |c| c.1);
        // `k`: the last start at or below the previous row's t (None: below
        // every start, the label of the last arc)
        let mut k: Option<usize> = None;
        let mut before = f64::NEG_INFINITY;
        theta3
            .iter()
            .map(|&x| {
                let t = turn(x);
                // (a search after a θ3 that is not a number, too)
                if t > before || before.is_nan() || t.is_nan() {
                    k = column.iter().rposition(|&(s, _)| s <= t);
                } else {
                    while let Some(i) = k {
                        if column[i].0 <= t {
                            break;
                        }
                        k = i.checked_sub(1);
                    }
                }
                before = t;
                k.map_or(last, |i| column[i].1)
            })
            .collect()
    }

    /// The aspect (0-based) of the configuration `(θ2, θ3)`; points on the
    /// singular set get the aspect on one side.
    pub fn label(&self, theta2: f64, theta3: f64) -> usize {
        let t3 = theta3.rem_euclid(2.0 * PI);
        if let Some((h, v)) = &self.degenerate {
            let band = h.iter().filter(|&&x| x <= t3).count() % h.len();
            let vb = if v.is_empty() {
                0
            } else {
                let t2 = crate::math::angle::wrap(theta2);
                v.iter().filter(|&&x| x <= t2).count() % v.len()
            };
            return band * v.len().max(1) + vb;
        }
        let t2 = theta2.rem_euclid(2.0 * PI);
        // interval i = (crit[i], crit[i+1]): the crossing abscissa nearest
        // below θ2 on the circle (before crit[0] it is the last one)
        let mut i = 0;
        let mut gap = f64::INFINITY;
        for (idx, &ci) in self.crit.iter().enumerate() {
            let d = (t2 - ci).rem_euclid(2.0 * PI);
            if d < gap {
                gap = d;
                i = idx;
            }
        }
        let ord = &self.orders[i];
        let mut best = 0;
        let mut gap = f64::INFINITY;
        for (j, &c) in ord.iter().enumerate() {
            let d = (t3 - self.value(c, theta2)).rem_euclid(2.0 * PI);
            if d < gap {
                gap = d;
                best = j;
            }
        }
        self.ids[i][best]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flood(man: &Manipulator, n: usize) -> usize {
        flood_labels(man, n).1
    }

    /// Brute force: flood fill of the signs of the two factors of det J on a
    /// fine periodic grid; returns the cell labels and their number.
    fn flood_labels(man: &Manipulator, n: usize) -> (Vec<usize>, usize) {
        let sign: Vec<i8> = (0..n * n)
            .map(|k| {
                let t2 = -PI + 2.0 * PI * ((k % n) as f64 + 0.5) / n as f64;
                let t3 = -PI + 2.0 * PI * ((k / n) as f64 + 0.5) / n as f64;
                // signature (sign m, sign g): both factors of det J
                let m = crate::kinematics::axis2_factor(man, t3) > 0.0;
                let g = crate::kinematics::bracket(man, t2, t3) > 0.0;
                (m as i8) * 2 + g as i8
            })
            .collect();
        let mut lab = vec![usize::MAX; n * n];
        let mut count = 0;
        for s in 0..n * n {
            if lab[s] != usize::MAX {
                continue;
            }
            let mut stack = vec![s];
            lab[s] = count;
            while let Some(c) = stack.pop() {
                let (i, j) = (c % n, c / n);
                for (di, dj) in [(1, 0), (n - 1, 0), (0, 1), (0, n - 1)] {
                    let nb = (i + di) % n + ((j + dj) % n) * n;
                    if lab[nb] == usize::MAX && sign[nb] == sign[c] {
                        lab[nb] = count;
                        stack.push(nb);
                    }
                }
            }
            count += 1;
        }
        (lab, count)
    }

    #[test]
    fn labels_agree_with_the_flood_fill_partition() {
        // two grid points in the same flood-fill component get the same
        // label, and the labels take exactly `count` values
        for (d3, d4, r2) in [
            (0.5, 1.0, 1.0),
            (2.0, 3.0, 1.0),
            (2.0, 1.5, 1.0),
            (0.3, 2.5, 1.0),
        ] {
            let man = Manipulator::new(d3, d4, r2).unwrap();
            let map = AspectMap::new(&man);
            let n = 120;
            let (lab, _) = flood_labels(&man, n);
            let mut pairs = std::collections::HashMap::new();
            let mut used = std::collections::HashSet::new();
            for (k, &cell) in lab.iter().enumerate() {
                let t2 = -PI + 2.0 * PI * ((k % n) as f64 + 0.5) / n as f64;
                let t3 = -PI + 2.0 * PI * ((k / n) as f64 + 0.5) / n as f64;
                let a = map.label(t2, t3);
                used.insert(a);
                let e = pairs.entry(cell).or_insert(a);
                assert_eq!(*e, a, "({d3},{d4},{r2}) at ({t2}, {t3})");
            }
            assert_eq!(used.len(), map.count());
        }
    }

    #[test]
    fn column_labels_equal_point_labels() {
        for (d3, d4, r2) in [(0.5, 1.0, 1.0), (2.0, 3.0, 1.0), (2.0, 1.5, 0.0)] {
            let man = Manipulator::new(d3, d4, r2).unwrap();
            let map = AspectMap::new(&man);
            for i in 0..60 {
                let t2 = -PI + 2.0 * PI * (i as f64 + 0.5) / 60.0;
                let col = map.column(t2);
                for j in 0..60 {
                    let t3 = -PI + 2.0 * PI * (j as f64 + 0.37) / 60.0;
                    assert_eq!(AspectMap::label_in_column(&col, t3), map.label(t2, t3));
                }
            }
        }
    }

    #[test]
    fn a_columns_labels_at_once_are_its_labels_one_by_one() {
        for (d3, d4, r2) in [
            (0.5, 1.0, 1.0),
            (2.0, 3.0, 1.0),
            (2.0, 1.5, 0.0),
            (1.0, 2.0, 0.5),
        ] {
            let man = Manipulator::new(d3, d4, r2).unwrap();
            let map = AspectMap::new(&man);
            // a raster's rows (θ3 from π down to −π), rows going up, rows
            // in no order and beyond one turn
            let down: Vec<f64> = (0..397)
                .map(|j| PI - 2.0 * PI * (j as f64 + 0.5) / 397.0)
                .collect();
            let up: Vec<f64> = down.iter().rev().copied().collect();
            let mixed: Vec<f64> = (0..200)
                .map(|j| 3.0 * PI * (((j * 71) % 200) as f64 / 100.0 - 1.0))
                .collect();
            for i in 0..40 {
                let t2 = -PI + 2.0 * PI * (i as f64 + 0.5) / 40.0;
                let col = map.column(t2);
                for rows in [&down, &up, &mixed] {
                    let one_by_one: Vec<usize> = rows
                        .iter()
                        .map(|&t3| AspectMap::label_in_column(&col, t3))
                        .collect();
                    assert_eq!(
                        AspectMap::column_labels(&col, rows),
                        one_by_one,
                        "({d3},{d4},{r2}) θ2 = {t2}"
                    );
                }
                // ... and the point labels (an independent computation)
                for (t3, l) in down.iter().zip(AspectMap::column_labels(&col, &down)) {
                    assert_eq!(l, map.label(t2, *t3), "({d3},{d4},{r2}) at ({t2}, {t3})");
                }
            }
        }
    }

    #[test]
    fn wt3_reference_has_two_aspects() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        assert_eq!(AspectMap::new(&man).count(), 2);
    }

    #[test]
    fn sweep_matches_flood_fill() {
        // d3 < d4 cases, where the m = 0 lines exist (and det J changes sign
        // across them, except d3 = d4).
        for (d3, d4, r2) in [
            (0.5, 1.0, 1.0),
            (1.0, 2.0, 0.5),
            (0.3, 2.5, 1.0),
            (2.0, 3.0, 1.0),
            (1.5, 4.0, 2.0),
            (0.8, 0.9, 0.2),
            (2.0, 1.5, 1.0),
            (3.0, 1.7, 1.0),
        ] {
            let man = Manipulator::new(d3, d4, r2).unwrap();
            let a = AspectMap::new(&man).count();
            assert_eq!(a, flood(&man, 400), "({d3}, {d4}, {r2})");
        }
    }
}
