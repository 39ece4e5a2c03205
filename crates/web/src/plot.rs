//! Plotting helpers shared by the panels.

/// Debug text of a plotters error.
pub fn pe<E: std::fmt::Debug>(e: E) -> String {
    format!("drawing failed: {e:?}")
}

/// Splits a polyline into the runs of points inside `[x0, x1] × [y0, y1]`.
pub fn clip_polyline(pts: &[[f64; 2]], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: &[f64; 2]| p[0] >= x.0 && p[0] <= x.1 && p[1] >= y.0 && p[1] <= y.1;
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for p in pts {
        if inside(p) {
            cur.push((p[0], p[1]));
        } else if !cur.is_empty() {
            if cur.len() > 1 {
                out.push(std::mem::take(&mut cur));
            }
            cur.clear();
        }
    }
    if cur.len() > 1 {
        out.push(cur);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_splits_runs() {
        let pts = [[0.0, 0.0], [1.0, 1.0], [5.0, 5.0], [1.0, 2.0], [2.0, 2.0]];
        let r = clip_polyline(&pts, (0.0, 3.0), (0.0, 3.0));
        assert_eq!(r.len(), 2);
        assert_eq!(r[0], vec![(0.0, 0.0), (1.0, 1.0)]);
    }
}
