//! Iso-lines of a map by marching squares on the pixel centres.

use ortho3r_core::maps::Grid;

/// Iso-lines of `values` (row-major, `grid`) at `level`, by marching squares
/// on the pixel centres; returns segments `[(d3, d4); 2]`.
pub fn iso_segments(grid: &Grid, values: &[f64], level: f64) -> Vec<[(f64, f64); 2]> {
    let (w, h) = (grid.w, grid.h);
    let mut out = Vec::new();
    if w < 2 || h < 2 || values.len() != w * h {
        return out;
    }
    let v = |i: usize, j: usize| values[j * w + i];
    let lerp = |a: (f64, f64), b: (f64, f64), va: f64, vb: f64| {
        let t = ((level - va) / (vb - va)).clamp(0.0, 1.0);
        (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
    };
    for j in 0..h - 1 {
        for i in 0..w - 1 {
            let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let vals: Vec<f64> = c.iter().map(|&(a, b)| v(a, b)).collect();
            if vals.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let pts: Vec<(f64, f64)> = c.iter().map(|&(a, b)| grid.at(a, b)).collect();
            let mut cross = Vec::with_capacity(4);
            for e in 0..4 {
                let (a, b) = (e, (e + 1) % 4);
                if (vals[a] < level) != (vals[b] < level) {
                    cross.push(lerp(pts[a], pts[b], vals[a], vals[b]));
                }
            }
            if cross.len() == 2 {
                out.push([cross[0], cross[1]]);
            } else if cross.len() == 4 {
                out.push([cross[0], cross[1]]);
                out.push([cross[2], cross[3]]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iso_segments_of_a_linear_field_lie_on_the_level() {
        let g = Grid::new((0.0, 1.0), (0.0, 1.0), 20, 20).unwrap();
        let vals: Vec<f64> = (0..400).map(|k| g.at(k % 20, k / 20).0).collect();
        let segs = iso_segments(&g, &vals, 0.5);
        assert!(!segs.is_empty());
        for s in segs {
            assert!((s[0].0 - 0.5).abs() < 1e-12 && (s[1].0 - 0.5).abs() < 1e-12);
        }
    }
}
