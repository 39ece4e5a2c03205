//! The two largest eigenvalues of a symmetric 3×3 matrix, without
//! trigonometry.

/// `(λmid, λmax)` of a symmetric positive semi-definite 3×3 matrix without
/// trigonometry: Newton on the characteristic cubic
/// `λ³ − c2·λ² + c1·λ − c0` from `min(tr A, Gershgorin bound)` (an upper bound; Newton
/// then decreases monotonically to the largest root, the cubic being convex
/// there), and the middle root from the deflated quadratic. `det` is
/// `det A` (passed in because callers often know it in closed form).
pub fn sym3_top_two(a: [f64; 6], det: f64) -> (f64, f64) {
    sym3_top_two_from(a, det, f64::INFINITY)
}

/// [`sym3_top_two`] with a guess for `λmax` (a neighbouring sample's, on a
/// grid): Newton starts there when that is safe — the guess lies right of
/// the cubic's inflection point `c2/3` with `f' > 0`, i.e. right of the
/// larger critical point, where the cubic is convex and increasing and
/// Newton converges to the largest root from either side — and from the
/// upper bound otherwise (an infinite guess always falls back).
pub fn sym3_top_two_from(a: [f64; 6], det: f64, guess: f64) -> (f64, f64) {
    let [a11, a22, a33, a12, a13, a23] = a;
    let c2 = a11 + a22 + a33;
    let c1 = a11 * a22 + a11 * a33 + a22 * a33 - a12 * a12 - a13 * a13 - a23 * a23;
    let c0 = det;
    let dfun = |l: f64| (3.0 * l - 2.0 * c2) * l + c1;
    let mut l = if guess.is_finite() && guess > c2 / 3.0 && dfun(guess) > 0.0 {
        guess
    } else {
        // an upper bound: the smaller of the trace and Gershgorin's
        let gersh = (a11 + a12.abs() + a13.abs())
            .max(a22 + a12.abs() + a23.abs())
            .max(a33 + a13.abs() + a23.abs());
        c2.min(gersh)
    };
    for _ in 0..60 {
        let f = ((l - c2) * l + c1) * l - c0;
        let df = dfun(l);
        // at (or rounding-close to) a multiple root f and f' both vanish:
        // the current value is already the root
        if f.abs() <= 1e-15 * c2 * c2 * c2 || df <= 1e-15 * c2 * c2 {
            break;
        }
        let step = f / df;
        l -= step;
        // quadratic convergence: after a step of relative size 1e-8 the
        // remaining error is of order 1e-16 (a confirming step is skipped)
        if step.abs() <= 1e-8 * l.abs() {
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
        for k in 0..2000 {
            let mut j = nalgebra::Matrix3::from_fn(|_, _| rng.unit() - 0.5);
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
            // no guess, then guesses below, near and above λmax, and the
            // other eigenvalues (which must not capture Newton)
            let det2 = j.determinant().powi(2);
            let guesses = [
                f64::INFINITY,
                ev[2] * (0.5 + 1.5 * rng.unit()),
                ev[2] * (1.0 + 1e-3 * (rng.unit() - 0.5)),
                ev[1],
                ev[0],
                0.0,
            ];
            for guess in guesses {
                let (mid, max) = sym3_top_two_from(a, det2, guess);
                assert!(
                    (max - ev[2]).abs() < 1e-11 * (1.0 + ev[2]),
                    "{max} vs {} (guess {guess})",
                    ev[2]
                );
                assert!(
                    (mid - ev[1]).abs() < 1e-7 * (1.0 + ev[2]),
                    "{mid} vs {} (guess {guess})",
                    ev[1]
                );
            }
            assert_eq!(
                sym3_top_two(a, det2),
                sym3_top_two_from(a, det2, f64::INFINITY)
            );
        }
    }
}
