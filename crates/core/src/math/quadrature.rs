//! Quadrature rules on `[−1, 1]`: Gauss–Legendre of any order, and the
//! embedded Gauss–Kronrod pair G7/K15 used by the adaptive integrations.

use std::f64::consts::PI;

/// Gauss–Legendre nodes and weights on `[−1, 1]` (Newton on `P_n`).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let n = n.max(1);
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        let mut t = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (p, dp) = legendre(n, t);
            let dt = p / dp;
            t -= dt;
            if dt.abs() < 1e-16 {
                break;
            }
        }
        let (_, dp) = legendre(n, t);
        x[i] = t;
        w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
    (x, w)
}

/// `(P_n(t), P_n'(t))` by the three-term recurrence.
fn legendre(n: usize, t: f64) -> (f64, f64) {
    let mut p0 = 1.0;
    let mut p1 = t;
    for k in 2..=n {
        let p2 = ((2 * k - 1) as f64 * t * p1 - (k - 1) as f64 * p0) / k as f64;
        p0 = p1;
        p1 = p2;
    }
    let dp = n as f64 * (t * p1 - p0) / (t * t - 1.0);
    (p1, dp)
}

/// Non-negative Kronrod nodes of K15, descending; the odd-indexed ones
/// (`XK[1]`, `XK[3]`, `XK[5]`, `XK[7] = 0`) are the G7 nodes.
const XK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// K15 weights for [`XK`].
const WK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// G7 weights for `XK[1], XK[3], XK[5], XK[7]`.
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// `∫ f` over `[a, b]` of a vector-valued `f` by K15, and the G7 value of
/// the same 15 evaluations (their difference is the error estimate).
pub fn kronrod15<const N: usize>(
    mut f: impl FnMut(f64) -> [f64; N],
    a: f64,
    b: f64,
) -> ([f64; N], [f64; N]) {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut k = [0.0; N];
    let mut g = [0.0; N];
    for (i, (&x, &wk)) in XK.iter().zip(&WK).enumerate() {
        let points: &[f64] = if x == 0.0 {
            &[c]
        } else {
            &[c - h * x, c + h * x]
        };
        for &t in points {
            let v = f(t);
            for j in 0..N {
                k[j] += wk * h * v[j];
                if i % 2 == 1 {
                    g[j] += WG[i / 2] * h * v[j];
                }
            }
        }
    }
    (k, g)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn monomial_integral(deg: i32) -> f64 {
        if deg % 2 == 1 {
            0.0
        } else {
            2.0 / (deg as f64 + 1.0)
        }
    }

    #[test]
    fn gauss_legendre_integrates_polynomials() {
        let (x, w) = gauss_legendre(6);
        for deg in 0..12 {
            let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg)).sum();
            assert!((q - monomial_integral(deg)).abs() < 1e-13, "deg {deg}: {q}");
        }
    }

    #[test]
    fn kronrod_and_gauss_have_their_degrees_of_exactness() {
        for deg in 0..=24 {
            let (k, g) = kronrod15(|t| [t.powi(deg)], -1.0, 1.0);
            let exact = monomial_integral(deg);
            // K15 is exact to degree 22, G7 to degree 13 (odd degrees
            // vanish by symmetry)
            let odd = deg % 2 == 1;
            assert_eq!(
                (k[0] - exact).abs() < 1e-14,
                deg <= 22 || odd,
                "K15 deg {deg}: {}",
                k[0]
            );
            assert_eq!(
                (g[0] - exact).abs() < 1e-14,
                deg <= 13 || odd,
                "G7 deg {deg}: {}",
                g[0]
            );
        }
        // on an interval: ∫_1^3 t^5 dt = (3^6 − 1)/6
        let (k, _) = kronrod15(|t| [t.powi(5), 1.0], 1.0, 3.0);
        assert!((k[0] - (729.0 - 1.0) / 6.0).abs() < 1e-11 && (k[1] - 2.0).abs() < 1e-14);
    }
}
