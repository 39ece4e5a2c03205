//! Tools for functions on the circle and the torus (angles in radians):
//! the Euler–Maclaurin correction of the periodic trapezoidal rule at the
//! kinks of its integrand, and a compass search for a local maximum on the
//! torus that moves by angle addition.

/// `B2(φ) = φ² − φ + 1/6`, the second Bernoulli polynomial.
pub(crate) fn bernoulli2(phi: f64) -> f64 {
    phi * phi - phi + 1.0 / 6.0
}

/// What to add to the periodic trapezoidal rule's integral over one period
/// (nodes `x0 + j·h`) of a function that is smooth but for kinks
/// `(s, J)`: a jump `J` of the derivative at `s`.
///
/// On the two smooth sides of each kink, Euler–Maclaurin gives the rule's
/// error as `−J·h²·B2(φ)/2 + O(h⁴)`, `φ = frac((s − x0)/h)`; adding it back
/// leaves the error of the smooth part, which is spectrally small.
pub(crate) fn kink_correction(kinks: &[(f64, f64)], x0: f64, h: f64) -> f64 {
    kinks
        .iter()
        .map(|&(s, jump)| {
            let phi = ((s - x0) / h).rem_euclid(1.0);
            0.5 * jump * h * h * bernoulli2(phi)
        })
        .sum()
}

/// Compass search for a local maximum of `f(sin a, cos a, sin b, cos b)`
/// on the torus from `p = [a, b]` (value `v`): poll the 8 neighbours at
/// distance `step` (the last successful direction first), move to the
/// first better one, halve the step when none is; stop below `stop` (or
/// after 2000 polls rounds). Works at conical maxima, where `f` is not
/// smooth. The sines and cosines move by the angle-addition formulas (no
/// `sin_cos` per poll: in wasm they are the larger part of a poll).
/// Returns the value and the point (not wrapped).
pub(crate) fn compass(
    f: impl Fn(f64, f64, f64, f64) -> f64,
    mut v: f64,
    mut p: [f64; 2],
    mut step: f64,
    stop: f64,
) -> (f64, [f64; 2]) {
    const H: f64 = std::f64::consts::FRAC_1_SQRT_2;
    // (sign of the first offset, of the second, diagonal)
    let dirs: [(f64, f64, bool); 8] = [
        (1.0, 0.0, false),
        (-1.0, 0.0, false),
        (0.0, 1.0, false),
        (0.0, -1.0, false),
        (1.0, 1.0, true),
        (-1.0, 1.0, true),
        (1.0, -1.0, true),
        (-1.0, -1.0, true),
    ];
    let (mut s2, mut c2) = p[0].sin_cos();
    let (mut s3, mut c3) = p[1].sin_cos();
    let rotate = |s: f64, c: f64, sign: f64, (sa, ca): (f64, f64)| {
        (s * ca + sign * c * sa, c * ca - sign * s * sa)
    };
    let mut last = 0;
    let mut iter = 0;
    let mut trig = (step.sin_cos(), (step * H).sin_cos());
    while step > stop && iter < 2000 {
        iter += 1;
        let mut moved = false;
        for k in 0..dirs.len() {
            let i = (last + k) % dirs.len();
            let (a, b, diag) = dirs[i];
            let (off, t) = if diag {
                (step * H, trig.1)
            } else {
                (step, trig.0)
            };
            let (ns2, nc2) = if a == 0.0 {
                (s2, c2)
            } else {
                rotate(s2, c2, a, t)
            };
            let (ns3, nc3) = if b == 0.0 {
                (s3, c3)
            } else {
                rotate(s3, c3, b, t)
            };
            let w = f(ns2, nc2, ns3, nc3);
            if w > v {
                v = w;
                p = [p[0] + off * a, p[1] + off * b];
                (s2, c2, s3, c3) = (ns2, nc2, ns3, nc3);
                last = i;
                moved = true;
                break;
            }
        }
        if !moved {
            step *= 0.5;
            trig = (step.sin_cos(), (step * H).sin_cos());
        }
    }
    (v, p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn the_correction_removes_the_h2_error_of_a_kink() {
        // f(x) = |sin x| has kinks at 0 and π (jumps +2 each); its mean is 2/π
        for n in [7usize, 16, 33] {
            let h = 2.0 * PI / n as f64;
            let x0 = -PI + 0.3 * h;
            let plain: f64 = (0..n).map(|j| (x0 + j as f64 * h).sin().abs()).sum::<f64>() * h;
            let fixed = plain + kink_correction(&[(0.0, 2.0), (PI, 2.0)], x0, h);
            let want = 4.0;
            assert!((plain - want).abs() > 1e-3 * (16.0 / n as f64).powi(2));
            assert!(
                (fixed - want).abs() < 0.05 * (plain - want).abs(),
                "n = {n}: {plain} → {fixed}"
            );
        }
    }

    #[test]
    fn the_compass_climbs_to_a_cone() {
        // a cone at (0.4, −1.1), its apex not on any poll lattice
        let f = |s2: f64, c2: f64, s3: f64, c3: f64| {
            let a = s2.atan2(c2) - 0.4;
            let b = s3.atan2(c3) + 1.1;
            1.0 - (a * a + 4.0 * b * b).sqrt()
        };
        let (v, p) = compass(f, f(0.0, 1.0, 0.0, 1.0), [0.0, 0.0], 0.1, 1e-9);
        assert!((v - 1.0).abs() < 1e-7, "{v}");
        assert!(
            (p[0] - 0.4).abs() < 1e-7 && (p[1] + 1.1).abs() < 1e-7,
            "{p:?}"
        );
    }
}
