//! One-dimensional root finding on smooth functions known at sample points.
//!
//! Every geometric feature of ortho3r (cusps, nodes, horizontal tangents, the
//! inverse-kinematic roots near the axis) is a zero of a smooth scalar
//! function along a curve. A zero is *bracketed* from the samples in one of
//! two ways:
//!
//! * a sign change between consecutive samples brackets one zero;
//! * a local minimum of `|f|` among the samples without a sign change may
//!   hide a pair of close zeros (two cusps of a small swallowtail, two nodes
//!   about to merge at a tangency): the extremum of `f` is refined by
//!   golden-section search, and if `f` has the other sign there, each side
//!   brackets one zero.
//!
//! Between two zeros of `f` lies a zero of `f'` (Rolle), and an extremum of
//! a smooth function is a broad feature even when the zeros beside it are
//! arbitrarily close, so a sampling that resolves the *shape* of `f` finds
//! every pair. Brackets are then polished to machine precision by the
//! Illinois method (regula falsi with the Illinois modification).

/// Illinois root of a continuous `f` on `[a, b]` with `f(a)·f(b) <= 0`,
/// the end values already known.
pub(crate) fn bracket_root_with(
    f: &mut impl FnMut(f64) -> f64,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
) -> f64 {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let mut side = 0i8;
    for _ in 0..200 {
        let c = if (fb - fa).abs() > 0.0 {
            (a * fb - b * fa) / (fb - fa)
        } else {
            0.5 * (a + b)
        };
        let c = if !(c > a.min(b) && c < a.max(b)) {
            0.5 * (a + b)
        } else {
            c
        };
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if fc.signum() == fb.signum() {
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
        if (b - a).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(1e-300) {
            break;
        }
    }
    0.5 * (a + b)
}

/// Minimum of `f` on `[a, b]` by golden-section search down to a bracket of
/// `tol`; returns `(x, f(x))`.
pub(crate) fn golden_min(
    mut f: impl FnMut(f64) -> f64,
    mut a: f64,
    mut b: f64,
    tol: f64,
) -> (f64, f64) {
    const R: f64 = 0.618_033_988_749_894_8;
    let mut x1 = b - R * (b - a);
    let mut x2 = a + R * (b - a);
    let mut f1 = f(x1);
    let mut f2 = f(x2);
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        if f1 <= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - R * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + R * (b - a);
            f2 = f(x2);
        }
    }
    if f1 <= f2 {
        (x1, f1)
    } else {
        (x2, f2)
    }
}

/// Every zero of `f` over the increasing samples `t` with values `v`
/// (`v[i] = f(t[i])`), sorted. See the module doc for the bracketing rules;
/// an end sample counts as a local minimum of `|f|` when its neighbour is
/// larger (for the even functions sampled on a half period, an end is a
/// point of symmetry).
pub(crate) fn sampled_roots(f: impl FnMut(f64) -> f64, t: &[f64], v: &[f64]) -> Vec<f64> {
    sampled_roots_and_minima(f, t, v).0
}

/// [`sampled_roots`], and the refined local minima of `|f|` that do not
/// change sign, as `(x, |f(x)|)`.
pub(crate) fn sampled_roots_and_minima(
    mut f: impl FnMut(f64) -> f64,
    t: &[f64],
    v: &[f64],
) -> (Vec<f64>, Vec<(f64, f64)>) {
    let n = t.len();
    let mut out = Vec::new();
    let mut minima = Vec::new();
    if n < 2 {
        return (out, minima);
    }
    // Split points: sample indices where a refined interior extremum of the
    // other sign was found, inserted between samples.
    let mut extra: Vec<(usize, f64, f64)> = Vec::new(); // (after sample i, x, f(x))
    for i in 0..n {
        let vi = v[i];
        if vi == 0.0 {
            continue;
        }
        let left = if i > 0 { Some(v[i - 1]) } else { None };
        let right = if i + 1 < n { Some(v[i + 1]) } else { None };
        let same = |w: Option<f64>| w.is_none_or(|w| w.signum() == vi.signum());
        if !(same(left) && same(right)) {
            continue;
        }
        let smaller = |w: Option<f64>| w.is_none_or(|w| vi.abs() <= w.abs());
        if !(smaller(left) && smaller(right)) {
            continue;
        }
        let a = if i > 0 { t[i - 1] } else { t[i] };
        let b = if i + 1 < n { t[i + 1] } else { t[i] };
        if b <= a {
            continue;
        }
        let s = vi.signum();
        let (x, fx) = golden_min(|x| s * f(x), a, b, 1e-14 * (1.0 + a.abs().max(b.abs())));
        if fx < 0.0 {
            // the extremum has the other sign: it lies either side of t[i]
            let after = if x >= t[i] { i } else { i - 1 };
            extra.push((after, x, s * fx));
        } else {
            minima.push((x, fx));
        }
    }
    // Merge samples and split points, then bracket every sign change.
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(n + extra.len());
    let mut e = 0;
    extra.sort_by(|p, q| p.0.cmp(&q.0).then(p.1.total_cmp(&q.1)));
    for i in 0..n {
        pts.push((t[i], v[i]));
        while e < extra.len() && extra[e].0 == i {
            pts.push((extra[e].1, extra[e].2));
            e += 1;
        }
    }
    pts.sort_by(|p, q| p.0.total_cmp(&q.0));
    for (k, w) in pts.windows(2).enumerate() {
        let ((a, fa), (b, fb)) = (w[0], w[1]);
        if fa == 0.0 {
            if k == 0 || pts[k - 1].1 != 0.0 {
                out.push(a);
            }
            continue;
        }
        if fa * fb < 0.0 {
            out.push(bracket_root_with(&mut f, a, fa, b, fb));
        }
    }
    if let Some(&(b, fb)) = pts.last() {
        if fb == 0.0 {
            out.push(b);
        }
    }
    (out, minima)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_close_pair_between_samples() {
        // f = (x − 1)² − 1e-12: zeros 1 ± 1e-6, samples every 0.1
        let f = |x: f64| (x - 1.0).powi(2) - 1e-12;
        let t: Vec<f64> = (0..=20).map(|i| i as f64 * 0.1 + 0.03).collect();
        let v: Vec<f64> = t.iter().map(|&x| f(x)).collect();
        let r = sampled_roots(f, &t, &v);
        assert_eq!(r.len(), 2, "{r:?}");
        assert!((r[0] - (1.0 - 1e-6)).abs() < 1e-12 && (r[1] - (1.0 + 1e-6)).abs() < 1e-12);
    }

    #[test]
    fn no_roots_for_a_positive_dip() {
        let f = |x: f64| (x - 1.0).powi(2) + 1e-12;
        let t: Vec<f64> = (0..=20).map(|i| i as f64 * 0.1 + 0.03).collect();
        let v: Vec<f64> = t.iter().map(|&x| f(x)).collect();
        assert!(sampled_roots(f, &t, &v).is_empty());
    }

    #[test]
    fn simple_roots_and_exact_zeros() {
        let f = |x: f64| x.sin();
        let t: Vec<f64> = (0..=70).map(|i| i as f64 * 0.1).collect();
        let v: Vec<f64> = t.iter().map(|&x| f(x)).collect();
        let r = sampled_roots(f, &t, &v);
        assert_eq!(r.len(), 3, "{r:?}"); // 0, π, 2π
        assert_eq!(r[0], 0.0);
        assert!((r[1] - std::f64::consts::PI).abs() < 1e-14);
        assert!((r[2] - 2.0 * std::f64::consts::PI).abs() < 1e-14);
    }

    #[test]
    fn golden_section_finds_the_minimum() {
        let (x, fx) = golden_min(|x| (x - 0.3).powi(2) + 2.0, -1.0, 1.0, 1e-12);
        assert!((x - 0.3).abs() < 1e-6 && (fx - 2.0).abs() < 1e-12);
    }
}
