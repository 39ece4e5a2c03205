//! Iso-lines of a map by marching squares on the pixel centres, joined
//! into polylines.
//!
//! A crossing is computed once per lattice edge, from the edge's two
//! corners in a fixed order, so the two cells sharing an edge share the
//! point exactly and the segments join by edge number: one polyline (one
//! canvas path) per line instead of one path per cell.

use ortho3r_core::maps::Grid;

/// No segment.
const NONE: u32 = u32::MAX;

/// Iso-lines of `values` (row-major, `grid`) at `level`: polylines of
/// `(d3, d4)` points, closed ones ending where they start. Cells with a
/// non-finite corner have no line; a saddle cell pairs its crossings in
/// edge order (bottom–right, top–left).
pub fn iso_polylines(grid: &Grid, values: &[f64], level: f64) -> Vec<Vec<(f64, f64)>> {
    let (w, h) = (grid.w(), grid.h());
    if w < 2 || h < 2 || values.len() != w * h {
        return Vec::new();
    }
    let v = |i: usize, j: usize| values[j * w + i];
    // horizontal edges (i, j)–(i + 1, j) first, then vertical (i, j)–(i, j + 1)
    let nh = (w - 1) * h;
    let hid = |i: usize, j: usize| (j * (w - 1) + i) as u32;
    let vid = |i: usize, j: usize| (nh + j * w + i) as u32;
    let mut segs: Vec<[u32; 2]> = Vec::new();
    for j in 0..h - 1 {
        for i in 0..w - 1 {
            let vals = [v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)];
            if vals.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let edges = [hid(i, j), vid(i + 1, j), hid(i, j + 1), vid(i, j)];
            let mut cross = [NONE; 4];
            let mut n = 0;
            for e in 0..4 {
                if (vals[e] < level) != (vals[(e + 1) % 4] < level) {
                    cross[n] = edges[e];
                    n += 1;
                }
            }
            // n is even: the corners' sides change an even number of times
            for pair in cross[..n].chunks_exact(2) {
                segs.push([pair[0], pair[1]]);
            }
        }
    }
    let point = |edge: u32| {
        let e = edge as usize;
        let (a, b) = if e < nh {
            let (i, j) = (e % (w - 1), e / (w - 1));
            ((i, j), (i + 1, j))
        } else {
            let (i, j) = ((e - nh) % w, (e - nh) / w);
            ((i, j), (i, j + 1))
        };
        let (va, vb) = (v(a.0, a.1), v(b.0, b.1));
        let t = ((level - va) / (vb - va)).clamp(0.0, 1.0);
        let (pa, pb) = (grid.at(a.0, a.1), grid.at(b.0, b.1));
        (pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1))
    };
    // the (at most two) segments at each edge
    let mut at = vec![[NONE; 2]; nh + w * (h - 1)];
    for (k, s) in segs.iter().enumerate() {
        for &e in s {
            let slot = &mut at[e as usize];
            let free = usize::from(slot[0] != NONE);
            slot[free] = k as u32;
        }
    }
    let open = |e: u32| at[e as usize][1] == NONE;
    let mut used = vec![false; segs.len()];
    let mut lines = Vec::new();
    // open lines from one of their ends first, then the closed ones
    for closed in [false, true] {
        for s0 in 0..segs.len() {
            if used[s0] {
                continue;
            }
            let start = match (closed, open(segs[s0][0]), open(segs[s0][1])) {
                (true, _, _) => segs[s0][0],
                (false, true, _) => segs[s0][0],
                (false, false, true) => segs[s0][1],
                (false, false, false) => continue,
            };
            let mut line = vec![point(start)];
            let (mut s, mut e) = (s0, start);
            loop {
                used[s] = true;
                let other = if segs[s][0] == e {
                    segs[s][1]
                } else {
                    segs[s][0]
                };
                line.push(point(other));
                let pair = at[other as usize];
                let next = if pair[0] == s as u32 {
                    pair[1]
                } else {
                    pair[0]
                };
                if next == NONE || used[next as usize] {
                    break;
                }
                (s, e) = (next as usize, other);
            }
            lines.push(line);
        }
    }
    lines
}

/// A closed iso-line spanning less than this many lattice cells both ways
/// is below the map's resolution (see [`resolved`]).
pub const MIN_LOOP_CELLS: f64 = 2.5;

/// The lines of [`iso_polylines`] the lattice resolves: closed lines
/// narrower than [`MIN_LOOP_CELLS`] cells in both directions are dropped.
/// Such loops sit on one or two samples: where a sharp crest of the index
/// (a switch of max K⁻¹'s maximising posture) runs obliquely across the
/// lattice at about the level, its samples fall alternately just above and
/// below it, and each becomes a diamond of its own — islands the index does
/// not have (its crest varies smoothly along the ridge).
pub fn resolved(grid: &Grid, lines: Vec<Vec<(f64, f64)>>) -> Vec<Vec<(f64, f64)>> {
    let cell = (
        (grid.d3_max() - grid.d3_min()) / (grid.w().max(2) - 1) as f64,
        (grid.d4_max() - grid.d4_min()) / (grid.h().max(2) - 1) as f64,
    );
    lines
        .into_iter()
        .filter(|l| {
            if l.len() < 2 || l.first() != l.last() {
                return true;
            }
            let span = |f: fn(&(f64, f64)) -> f64| {
                let (lo, hi) = l
                    .iter()
                    .map(f)
                    .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
                hi - lo
            };
            span(|p| p.0) >= MIN_LOOP_CELLS * cell.0 || span(|p| p.1) >= MIN_LOOP_CELLS * cell.1
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loops_on_a_sample_or_two_are_dropped_larger_ones_kept() {
        let g = Grid::new((0.0, 1.0), (0.0, 1.0), 41, 41).unwrap();
        // a ridge crossing the lattice obliquely at the level: isolated
        // samples above it, and one real bump 5 cells wide
        let vals: Vec<f64> = (0..41 * 41)
            .map(|k| {
                let (i, j) = (k % 41, k / 41);
                let (x, y) = g.at(i, j);
                let bump = 1.0 - ((x - 0.7).powi(2) + (y - 0.7).powi(2)) / 0.125f64.powi(2);
                let spike: f64 = if i == j && i % 4 == 0 && i > 0 && i < 20 {
                    0.6
                } else {
                    0.4
                };
                spike.max(bump)
            })
            .collect();
        let all = iso_polylines(&g, &vals, 0.5);
        assert_eq!(all.len(), 5, "four single-sample diamonds and the bump");
        let kept = resolved(&g, all);
        assert_eq!(kept.len(), 1, "only the bump");
        let xs: Vec<f64> = kept[0].iter().map(|p| p.0).collect();
        assert!(xs.iter().all(|x| (x - 0.7).abs() < 0.13), "{xs:?}");
    }

    /// Marching-squares segments counted cell by cell, without joining.
    fn cell_segments(g: &Grid, vals: &[f64], level: f64) -> usize {
        let mut n = 0;
        for j in 0..g.h() - 1 {
            for i in 0..g.w() - 1 {
                let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
                    .map(|(a, b)| vals[b * g.w() + a]);
                if c.iter().all(|x| x.is_finite()) {
                    n += (0..4)
                        .filter(|&e| (c[e] < level) != (c[(e + 1) % 4] < level))
                        .count()
                        / 2;
                }
            }
        }
        n
    }

    #[test]
    fn a_linear_field_gives_one_straight_line_on_the_level() {
        let g = Grid::new((0.0, 1.0), (0.0, 1.0), 20, 20).unwrap();
        let vals: Vec<f64> = (0..400).map(|k| g.at(k % 20, k / 20).0).collect();
        let lines = iso_polylines(&g, &vals, 0.5);
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert_eq!(lines[0].len(), 20, "one point per row of the lattice");
        for p in &lines[0] {
            assert!((p.0 - 0.5).abs() < 1e-12);
        }
        // from one side of the map to the other, in order
        let ys: Vec<f64> = lines[0].iter().map(|p| p.1).collect();
        assert!(ys.windows(2).all(|w| w[1] > w[0]) || ys.windows(2).all(|w| w[1] < w[0]));
        assert!(
            (ys[0] - ys[19]).abs() > 0.9,
            "first and last row of pixel centres"
        );
    }

    #[test]
    fn circles_close_and_every_cell_segment_is_used_once() {
        let g = Grid::new((-1.0, 1.0), (-1.0, 1.0), 41, 37).unwrap();
        let mut vals: Vec<f64> = (0..41 * 37)
            .map(|k| {
                let (x, y) = g.at(k % 41, k / 41);
                // two bumps: two closed lines at low levels, one at high
                ((x - 0.4).powi(2) + y * y).min((x + 0.4).powi(2) + y * y)
            })
            .collect();
        for level in [0.04, 0.1, 0.3] {
            let lines = iso_polylines(&g, &vals, level);
            let joined: usize = lines.iter().map(|l| l.len() - 1).sum();
            assert_eq!(joined, cell_segments(&g, &vals, level), "level {level}");
            let want = if level < 0.16 { 2 } else { 1 };
            assert_eq!(lines.len(), want, "level {level}");
            for l in &lines {
                assert_eq!(l.first(), l.last(), "closed");
                for w in l.windows(2) {
                    let step = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
                    assert!(step <= 0.08, "consecutive points are in one cell: {step}");
                }
            }
        }
        // a hole (NaN pixels) cuts the lines open: both ends at the hole
        for (k, v) in vals.iter_mut().enumerate() {
            let (x, y) = g.at(k % 41, k / 41);
            if x > 0.3 && x < 0.5 && y > 0.0 {
                *v = f64::NAN;
            }
        }
        let lines = iso_polylines(&g, &vals, 0.04);
        assert_eq!(
            lines.iter().map(|l| l.len() - 1).sum::<usize>(),
            cell_segments(&g, &vals, 0.04)
        );
        assert!(lines.iter().any(|l| l.first() != l.last()), "an open line");
    }
}
