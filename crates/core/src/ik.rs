//! Inverse kinematics: every real solution `(θ1, θ2, θ3)` of a point (SPEC §2).
//!
//! With `K = (ρ² + z² − 1 − d3² − d4² − r2²)/2` the position problem reduces to
//!
//! ```text
//! F(θ3) = (K − d3·d4·c3 − d4·r2·s3)² + z² − (d3 + d4·c3)² = 0,
//! ```
//!
//! a trigonometric polynomial of degree 2 in θ3, written here as
//! `F = A0 + A1·cos θ3 + B1·sin θ3 + A2·cos 2θ3 + B2·sin 2θ3`. It is turned into
//! a quartic in `t = tan((θ3 − φ)/2)`; the offset `φ` is chosen so that
//! `θ3 = φ + π` is far from a root, which keeps the leading coefficient
//! `F(φ + π)` away from zero (the classic `θ3 = π` trap of the half-angle
//! substitution). Roots are found with Durand–Kerner, polished by Newton on
//! `F` itself, then `s2 = −z/m`, `c2 = (K − d3·d4·c3 − d4·r2·s3)/m` and θ1 from
//! the angle between `(x, y)` and `(X, Y)`. Every returned solution is checked
//! through forward kinematics.

use crate::error::{finite, Error, Result};
use crate::kinematics::{forward, Joints};
use crate::params::Manipulator;
use serde::Serialize;
use std::f64::consts::PI;

/// Largest coordinate magnitude accepted by [`solve`].
pub const MAX_COORD: f64 = 1.0e4;

/// A degenerate target where one joint does not move the end point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Degeneracy {
    /// The point is on axis 1 (`ρ = 0`): θ1 is free; solutions are listed
    /// with `θ1 = 0`.
    Axis1,
    /// The end point is on axis 2 (`m = d3 + d4·c3 = 0`) for this θ3:
    /// θ2 is free, so this θ3 is not listed among the isolated solutions.
    Axis2 {
        /// The θ3 (radians) for which θ2 is free.
        theta3: f64,
    },
}

/// All inverse-kinematic solutions of one point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IkSolutions {
    /// Isolated solutions `[θ1, θ2, θ3]`, radians in `(−π, π]`, sorted by θ3.
    pub solutions: Vec<Joints>,
    /// Degenerate families (free joints), if any.
    pub degenerate: Vec<Degeneracy>,
}

impl IkSolutions {
    /// Number of isolated solutions.
    pub fn count(&self) -> usize {
        self.solutions.len()
    }
}

/// Coefficients `[A0, A1, B1, A2, B2]` of `F(θ3)` for the point `(ρ, z)`.
pub fn trig_coefficients(man: &Manipulator, rho: f64, z: f64) -> [f64; 5] {
    let (d3, d4, r2) = (man.d3, man.d4, man.r2);
    let k = 0.5 * (rho * rho + z * z - 1.0 - d3 * d3 - d4 * d4 - r2 * r2);
    let a = d3 * d4;
    let b = d4 * r2;
    [
        k * k + 0.5 * (a * a + b * b) + z * z - d3 * d3 - 0.5 * d4 * d4,
        -2.0 * a * k - 2.0 * d3 * d4,
        -2.0 * b * k,
        0.5 * (a * a - b * b) - 0.5 * d4 * d4,
        a * b,
    ]
}

fn eval_trig(c: &[f64; 5], th: f64) -> (f64, f64) {
    let (s, co) = th.sin_cos();
    let (s2, c2) = (2.0 * th).sin_cos();
    let f = c[0] + c[1] * co + c[2] * s + c[3] * c2 + c[4] * s2;
    let df = -c[1] * s + c[2] * co - 2.0 * c[3] * s2 + 2.0 * c[4] * c2;
    (f, df)
}

#[derive(Clone, Copy, Debug)]
struct Cx(f64, f64);

impl Cx {
    fn add(self, o: Cx) -> Cx {
        Cx(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: Cx) -> Cx {
        Cx(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: Cx) -> Cx {
        Cx(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: Cx) -> Cx {
        let d = o.0 * o.0 + o.1 * o.1;
        Cx(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn norm(self) -> f64 {
        self.0.hypot(self.1)
    }
}

/// Roots of the monic quartic `t⁴ + p[0]t³ + p[1]t² + p[2]t + p[3]` by
/// Durand–Kerner (Weierstrass) iteration.
fn quartic_roots(p: [f64; 4]) -> [Cx; 4] {
    let bound = 1.0 + p.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    let seed = Cx(0.4, 0.9);
    let mut z = [Cx(1.0, 0.0); 4];
    let mut w = Cx(bound.clamp(0.5, 10.0), 0.0);
    for zi in z.iter_mut() {
        w = w.mul(seed);
        *zi = w;
    }
    let eval = |t: Cx| {
        let mut r = Cx(1.0, 0.0);
        for c in p {
            r = r.mul(t).add(Cx(c, 0.0));
        }
        r
    };
    for _ in 0..500 {
        let mut delta = 0.0f64;
        for i in 0..4 {
            let mut den = Cx(1.0, 0.0);
            for j in 0..4 {
                if i != j {
                    den = den.mul(z[i].sub(z[j]));
                }
            }
            if den.norm() == 0.0 {
                den = Cx(1e-300, 0.0);
            }
            let step = eval(z[i]).div(den);
            z[i] = z[i].sub(step);
            delta = delta.max(step.norm() / (1.0 + z[i].norm()));
        }
        if delta < 1e-15 {
            break;
        }
    }
    z
}

/// Distinct real roots θ3 ∈ (−π, π] of `F(θ3) = 0` for the section point
/// `(ρ, z)`, sorted. A double root (a point on a singular curve) appears once.
/// Returns at most 4 values; `len` is the count.
pub fn theta3_roots(man: &Manipulator, rho: f64, z: f64) -> ([f64; 4], usize) {
    let c = trig_coefficients(man, rho, z);
    theta3_roots_from(&c)
}

fn theta3_roots_from(c: &[f64; 5]) -> ([f64; 4], usize) {
    let scale = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut out = [0.0; 4];
    if scale == 0.0 {
        return (out, 0);
    }
    // Pick φ maximising |F(φ + π)| among 8 candidates.
    let mut phi = 0.0;
    let mut best = -1.0;
    for k in 0..8 {
        let cand = k as f64 * PI / 4.0;
        let v = eval_trig(c, cand + PI).0.abs();
        if v > best {
            best = v;
            phi = cand;
        }
    }
    // Rotate the coefficients: F(φ + u) in terms of u.
    let (s1, c1) = phi.sin_cos();
    let (s2, c2) = (2.0 * phi).sin_cos();
    let a0 = c[0];
    let a1 = c[1] * c1 + c[2] * s1;
    let b1 = c[2] * c1 - c[1] * s1;
    let a2 = c[3] * c2 + c[4] * s2;
    let b2 = c[4] * c2 - c[3] * s2;
    let q4 = a0 - a1 + a2;
    let q3 = 2.0 * b1 - 4.0 * b2;
    let q2 = 2.0 * a0 - 6.0 * a2;
    let q1 = 2.0 * b1 + 4.0 * b2;
    let q0 = a0 + a1 + a2;
    let roots = quartic_roots([q3 / q4, q2 / q4, q1 / q4, q0 / q4]);
    let mut n = 0;
    for r in roots {
        if r.1.abs() > 1e-5 * (1.0 + r.0.abs()) {
            continue;
        }
        let mut th = phi + 2.0 * r.0.atan();
        // Newton polish on F itself.
        for _ in 0..30 {
            let (f, df) = eval_trig(c, th);
            if df == 0.0 {
                break;
            }
            let step = f / df;
            let step = step.clamp(-0.1, 0.1);
            th -= step;
            if step.abs() < 1e-15 {
                break;
            }
        }
        let f = eval_trig(c, th).0;
        if f.abs() > 1e-9 * scale {
            continue;
        }
        let th = wrap(th);
        if out[..n].iter().any(|&o: &f64| angle_dist(o, th) < 1e-9) {
            continue;
        }
        out[n] = th;
        n += 1;
    }
    out[..n].sort_by(f64::total_cmp);
    (out, n)
}

/// Number of distinct real θ3 roots at `(ρ, z)`: the number of inverse
/// solutions of a generic point of the section (0, 2 or 4).
pub fn solution_count(man: &Manipulator, rho: f64, z: f64) -> usize {
    theta3_roots(man, rho, z).1
}

/// Wraps an angle to `(−π, π]`.
pub fn wrap(a: f64) -> f64 {
    let mut r = a % (2.0 * PI);
    if r <= -PI {
        r += 2.0 * PI;
    } else if r > PI {
        r -= 2.0 * PI;
    }
    r
}

/// Distance between two angles on the circle.
pub fn angle_dist(a: f64, b: f64) -> f64 {
    wrap(a - b).abs()
}

/// Every inverse-kinematic solution of the point `(x, y, z)`.
///
/// Errors: non-finite coordinates or `|coordinate| > MAX_COORD`.
/// Degenerate cases are reported in [`IkSolutions::degenerate`].
pub fn solve(man: &Manipulator, target: [f64; 3]) -> Result<IkSolutions> {
    let names = ["x", "y", "z"];
    for (i, &v) in target.iter().enumerate() {
        finite(names[i], v)?;
        if v.abs() > MAX_COORD {
            return Err(Error::OutOfRange {
                name: names[i],
                value: v,
                min: -MAX_COORD,
                max: MAX_COORD,
            });
        }
    }
    let [x, y, z] = target;
    let rho = x.hypot(y);
    let (d3, d4, r2) = (man.d3, man.d4, man.r2);
    let k = 0.5 * (rho * rho + z * z - 1.0 - d3 * d3 - d4 * d4 - r2 * r2);
    let (roots, n) = theta3_roots(man, rho, z);
    let scale = 1.0 + rho + z.abs();
    let axis1 = rho < 1e-12 * scale;
    let mut solutions = Vec::with_capacity(n);
    let mut degenerate = Vec::new();
    if axis1 {
        degenerate.push(Degeneracy::Axis1);
    }
    for &t3 in &roots[..n] {
        let (s3, c3) = t3.sin_cos();
        let m = d3 + d4 * c3;
        if m.abs() < 1e-6 * (d3 + d4) && z.abs() < 1e-6 * scale {
            // The end point sits on axis 2 (a double root of F): θ2 is free.
            let exact = (-d3 / d4).clamp(-1.0, 1.0).acos();
            let t3 = if t3 >= 0.0 { exact } else { -exact };
            if !degenerate.contains(&Degeneracy::Axis2 { theta3: t3 }) {
                degenerate.push(Degeneracy::Axis2 { theta3: t3 });
            }
            continue;
        }
        let c2m = k - d3 * d4 * c3 - d4 * r2 * s3;
        let t2 = (-z / m).atan2(c2m / m);
        let xx = 1.0 + t2.cos() * m;
        let yy = r2 + d4 * s3;
        let t1 = if axis1 {
            0.0
        } else {
            wrap(y.atan2(x) - yy.atan2(xx))
        };
        let q = [t1, wrap(t2), wrap(t3)];
        let p = forward(man, q);
        let err = ((p[0] - x).powi(2) + (p[1] - y).powi(2) + (p[2] - z).powi(2)).sqrt();
        if err <= 1e-9 * scale {
            solutions.push(q);
        }
    }
    Ok(IkSolutions {
        solutions,
        degenerate,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::planar;

    #[test]
    fn trig_form_equals_original_equation() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let (rho, z) = (2.3, -0.7);
        let c = trig_coefficients(&man, rho, z);
        let k = 0.5 * (rho * rho + z * z - 1.0 - 4.0 - 2.25 - 1.0);
        for i in 0..50 {
            let th = -3.0 + 0.12 * i as f64;
            let (s3, c3) = th.sin_cos();
            let orig = (k - 3.0 * c3 - 1.5 * s3).powi(2) + z * z - (2.0 + 1.5 * c3).powi(2);
            assert!((eval_trig(&c, th).0 - orig).abs() < 1e-12);
        }
    }

    #[test]
    fn theta3_equal_pi_is_found() {
        // Configurations with θ3 = π exactly: the naive half-angle quartic
        // loses this root (vanishing leading coefficient).
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        for t2 in [-2.0, -0.3, 0.0, 0.4, 1.9] {
            let q = [0.3, t2, PI];
            let p = forward(&man, q);
            let sol = solve(&man, p).unwrap();
            assert!(
                sol.solutions
                    .iter()
                    .any(|s| angle_dist(s[2], PI) < 1e-8 && angle_dist(s[1], t2) < 1e-8),
                "{sol:?}"
            );
        }
    }

    #[test]
    fn far_point_has_no_solution() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let sol = solve(&man, [10.0, 0.0, 0.0]).unwrap();
        assert_eq!(sol.count(), 0);
    }

    #[test]
    fn bad_targets_are_errors() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        assert!(solve(&man, [f64::NAN, 0.0, 0.0]).is_err());
        assert!(solve(&man, [0.0, 1e9, 0.0]).is_err());
    }

    #[test]
    fn axis1_target_reports_free_theta1() {
        // d4 > r2 lets the end point reach the axis: Y = 0 needs s3 = −r2/d4.
        let man = Manipulator::new(0.5, 2.0, 1.0).unwrap();
        let t3: f64 = -(0.5f64).asin();
        let t3 = PI - t3; // other branch too
        let q = [0.0, 0.7, t3];
        let p = planar(&man, q[1], q[2]);
        // choose θ2 so that X = 0: c2 = −1/m
        let c2 = -1.0 / p.m;
        if c2.abs() <= 1.0 {
            let q = [0.0, c2.acos(), t3];
            let pt = forward(&man, q);
            let sol = solve(&man, [0.0, 0.0, pt[2]]).unwrap();
            assert!(sol.degenerate.contains(&Degeneracy::Axis1));
            for s in &sol.solutions {
                let f = forward(&man, *s);
                assert!(f[0].hypot(f[1]) < 1e-9);
            }
        }
    }

    #[test]
    fn axis2_target_reports_free_theta2() {
        // d3 < d4: m = 0 at c3 = −d3/d4; the point (1, r2 + d4·s3, 0).
        let man = Manipulator::new(1.0, 2.0, 1.0).unwrap();
        let t3 = (-0.5f64).acos();
        let p = forward(&man, [0.0, 1.234, t3]);
        let sol = solve(&man, p).unwrap();
        assert!(sol
            .degenerate
            .iter()
            .any(|d| matches!(d, Degeneracy::Axis2 { theta3 } if angle_dist(*theta3, t3) < 1e-7)));
        for s in &sol.solutions {
            let f = forward(&man, *s);
            assert!((f[0] - p[0]).abs() + (f[1] - p[1]).abs() + (f[2] - p[2]).abs() < 1e-8);
        }
    }
}
