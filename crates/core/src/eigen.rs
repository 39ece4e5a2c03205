//! The two largest eigenvalues of a symmetric 3×3 matrix, without
//! trigonometry.

/// `(λmid, λmax)` of a symmetric positive semi-definite 3×3 matrix without
/// trigonometry: Newton on the characteristic cubic
/// `λ³ − c2·λ² + c1·λ − c0` from `min(tr A, Gershgorin bound)` (an upper bound; Newton
/// then decreases monotonically to the largest root, the cubic being convex
/// there), and the middle root from the deflated quadratic. `det` is
/// `det A` (passed in because callers often know it in closed form).
pub fn sym3_top_two(a: [f64; 6], det: f64) -> (f64, f64) {
    let [a11, a22, a33, a12, a13, a23] = a;
    let c2 = a11 + a22 + a33;
    let c1 = a11 * a22 + a11 * a33 + a22 * a33 - a12 * a12 - a13 * a13 - a23 * a23;
    let c0 = det;
    // start from an upper bound: the smaller of the trace and Gershgorin's
    let gersh = (a11 + a12.abs() + a13.abs())
        .max(a22 + a12.abs() + a23.abs())
        .max(a33 + a13.abs() + a23.abs());
    let mut l = c2.min(gersh);
    for _ in 0..60 {
        let f = ((l - c2) * l + c1) * l - c0;
        let df = (3.0 * l - 2.0 * c2) * l + c1;
        // at (or rounding-close to) a multiple root f and f' both vanish:
        // the current value is already the root
        if f.abs() <= 1e-15 * c2 * c2 * c2 || df <= 1e-15 * c2 * c2 {
            break;
        }
        let step = f / df;
        l -= step;
        if step.abs() <= 1e-15 * l.abs() {
            break;
        }
    }
    // remaining roots: λ² − (c2 − λmax)·λ + c0/λmax
    let s = c2 - l;
    let p = if l > 0.0 { c0 / l } else { 0.0 };
    let disc = (s * s - 4.0 * p).max(0.0);
    let mid = 0.5 * (s + disc.sqrt());
    (mid, l)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_top_two_matches_nalgebra_on_gram_matrices() {
        let mut rng = ortho3r_testkit::rng(7);
        let mut rnd = || rng.unit() - 0.5;
        for k in 0..2000 {
            let mut j = nalgebra::Matrix3::from_fn(|_, _| rnd());
            if k % 5 == 0 {
                // rank-deficient: a singular configuration
                let c = j.column(0) * 0.7 + j.column(1) * 0.3;
                j.set_column(2, &c);
            }
            let g = j.transpose() * j;
            let a = [
                g[(0, 0)],
                g[(1, 1)],
                g[(2, 2)],
                g[(0, 1)],
                g[(0, 2)],
                g[(1, 2)],
            ];
            let mut ev: Vec<f64> = g.symmetric_eigenvalues().iter().copied().collect();
            ev.sort_by(f64::total_cmp);
            let (mid, max) = sym3_top_two(a, j.determinant().powi(2));
            assert!(
                (max - ev[2]).abs() < 1e-11 * (1.0 + ev[2]),
                "{max} vs {}",
                ev[2]
            );
            assert!(
                (mid - ev[1]).abs() < 1e-7 * (1.0 + ev[2]),
                "{mid} vs {}",
                ev[1]
            );
        }
    }
}
