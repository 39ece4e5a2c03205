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

use crate::params::Manipulator;
use crate::singular::{axis2_lines, crossings_with_line, theta3_on};
use std::f64::consts::PI;

/// Number of aspects of the manipulator, and whether the singular branches
/// are pairwise disjoint (generic).
pub fn aspects(man: &Manipulator) -> (usize, bool) {
    let lines = axis2_lines(man);
    if man.r2 == 0.0 {
        let mut horiz = vec![0.0, PI];
        for l in &lines {
            if !horiz
                .iter()
                .any(|h: &f64| crate::ik::angle_dist(*h, *l) < 1e-12)
            {
                horiz.push(*l);
            }
        }
        let vertical = if man.d3 > 1.0 {
            2
        } else if man.d3 == 1.0 {
            1
        } else {
            0
        };
        let n = if vertical == 0 {
            horiz.len()
        } else {
            horiz.len() * vertical
        };
        return (n, vertical == 0 && horiz.len() == 2 + lines.len());
    }
    // Curves: 0 = S1, 1 = S2, 2.. = lines.
    let ncurves = 2 + lines.len();
    let value = |c: usize, t2: f64| -> f64 {
        let v = if c < 2 {
            theta3_on(man, c, t2)
        } else {
            lines[c - 2]
        };
        v.rem_euclid(2.0 * PI)
    };
    let mut crit: Vec<f64> = Vec::new();
    for &l in &lines {
        for (_, t2) in crossings_with_line(man, l) {
            crit.push(t2);
        }
    }
    let generic = crit.is_empty();
    crit.sort_by(f64::total_cmp);
    crit.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    if crit.is_empty() {
        return (ncurves, generic);
    }
    // Intervals: (crit[i], crit[i+1]) cyclically; interval i ends at crit[i+1].
    let k = crit.len();
    // order[i] = curves sorted by value at interval midpoint
    let mut orders: Vec<Vec<usize>> = Vec::with_capacity(k);
    for i in 0..k {
        let a = crit[i];
        let b = if i + 1 < k {
            crit[i + 1]
        } else {
            crit[0] + 2.0 * PI
        };
        let mid = 0.5 * (a + b);
        let mut ord: Vec<usize> = (0..ncurves).collect();
        ord.sort_by(|&p, &q| value(p, mid).total_cmp(&value(q, mid)));
        orders.push(ord);
    }
    // Union-find over arcs (interval i, arc j) where arc j starts at ord[j].
    let id = |i: usize, j: usize| i * ncurves + j;
    let mut parent: Vec<usize> = (0..k * ncurves).collect();
    fn find(p: &mut [usize], x: usize) -> usize {
        let mut r = x;
        while p[r] != r {
            r = p[r];
        }
        let mut y = x;
        while p[y] != r {
            let n = p[y];
            p[y] = r;
            y = n;
        }
        r
    }
    for i in 0..k {
        let next = (i + 1) % k;
        let t = crit[(i + 1) % k];
        let vals: Vec<f64> = (0..ncurves).map(|c| value(c, t)).collect();
        // cluster identity of each curve at t
        let same = |p: usize, q: usize| crate::ik::angle_dist(vals[p], vals[q]) < 1e-9;
        // boundary arc key for an arc (start curve s, end curve e): the
        // representative curve of its start cluster, or None if pinched.
        let key = |s: usize, e: usize| -> Option<usize> {
            if same(s, e) {
                None
            } else {
                // smallest-index curve in s's cluster
                (0..ncurves).find(|&c| same(c, s))
            }
        };
        for side_a in 0..ncurves {
            let oa = &orders[i];
            let ka = key(oa[side_a], oa[(side_a + 1) % ncurves]);
            if ka.is_none() {
                continue;
            }
            for side_b in 0..ncurves {
                let ob = &orders[next];
                let kb = key(ob[side_b], ob[(side_b + 1) % ncurves]);
                if ka == kb {
                    let ra = find(&mut parent, id(i, side_a));
                    let rb = find(&mut parent, id(next, side_b));
                    parent[ra] = rb;
                }
            }
        }
    }
    let mut roots: Vec<usize> = (0..k * ncurves).map(|x| find(&mut parent, x)).collect();
    roots.sort_unstable();
    roots.dedup();
    (roots.len(), generic)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: flood fill of the signs of the two factors of det J on a
    /// fine periodic grid.
    fn flood(man: &Manipulator, n: usize) -> usize {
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
        count
    }

    #[test]
    fn wt3_reference_has_two_aspects() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        assert_eq!(aspects(&man).0, 2);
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
            let (a, _) = aspects(&man);
            assert_eq!(a, flood(&man, 400), "({d3}, {d4}, {r2})");
        }
    }
}
