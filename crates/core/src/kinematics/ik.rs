//! Inverse kinematics: every real solution `(θ1, θ2, θ3)` of a point (docs/model.md §4).
//!
//! With `K = (ρ² + z² − 1 − d3² − d4² − r2²)/2` and `P(θ3) = K − d3·d4·c3 − d4·r2·s3`
//! the position problem reduces to one equation in θ3,
//!
//! ```text
//! F(θ3) = P² + z² − m² = 0,        m = d3 + d4·c3,
//! ```
//!
//! a trigonometric polynomial of degree 2,
//! `F = A0 + A1·cos θ3 + B1·sin θ3 + A2·cos 2θ3 + B2·sin 2θ3`; then
//! `s2 = −z/m`, `c2 = P/m` and θ1 from the angle between `(x, y)` and `(X, Y)`.
//!
//! **Real roots, all of them.** With `t = tan((θ3 − φ)/2)`,
//! `(1 + t²)²·F(φ + 2·atan t)` is a quartic `q(t)`; the offset φ maximises
//! `|F(φ + π)| = |q4|` among eight candidates, which keeps the leading
//! coefficient away from zero (the classic θ3 = π trap of the half-angle
//! substitution). The real roots are *isolated* by the derivative sequence:
//! the roots of `q''` (a quadratic) split the line into intervals where `q'`
//! is monotone, which bracket the roots of `q'` (the critical points of `q`),
//! which split the line into intervals where `q` is monotone. Each sign
//! change of `q` between consecutive critical points brackets exactly one
//! root, polished to machine precision by the Illinois method. A critical
//! point where `|q|` is below its rounding noise is a **double root** (the
//! target is on a singular curve, within rounding) and is listed once. No
//! root can be lost between samples, and two close roots are never merged
//! by a polishing step.
//!
//! **Degenerate targets** (one joint free, a continuum of solutions) are
//! decided exactly and listed with one representative each
//! ([`Degenerate`]):
//!
//! * on axis 1 (`ρ <= 1e-9·L`, `L = 1 + d3 + d4 + r2`, the tolerance): `X = Y = 0`
//!   gives `s3 = −r2/d4`, `c2 = −1/m`, `s2 = −z/m`, so the axis is reached at
//!   most at four heights `z = ±sqrt(m² − 1)`; the pairs `(θ2, θ3)` are
//!   listed with `θ1 = 0` and θ1 is free;
//! * on axis 2 (`m = 0`, `z = 0`): θ2 is free; listed with `θ2 = 0`;
//! * `r2 = 0`, `d3 = d2`, `ρ = d4`, `z = 0`: axis 3 lies on axis 1 when
//!   `θ2 = π`, `F ≡ 0`, and θ3 is free (θ1 follows it); listed with `θ3 = 0`.
//!
//! **Near axis 1** (`ρ <= NEAR_AXIS·L`) two solutions differ by about π in θ1
//! but only by `O(ρ)` in `(θ2, θ3)`, a near-double root that `F` (whose terms
//! are of order `L⁴`) cannot separate. There the roots are found on
//! `h_σ(θ3) = X² + Y² − ρ²` along `s2 = −z/m`, `c2 = σ·sqrt(1 − s2²)`, whose
//! small terms are computed without cancellation (sampled, sign changes and
//! refined extrema, see the crate-private `roots` module).
//!
//! Every returned solution reproduces the target through forward kinematics
//! to `1e-9·L`.

use crate::error::{finite, Error, Result};
use crate::kinematics::{forward, Joints};
use crate::math::angle::{angle_dist, wrap};
use crate::math::roots::{bracket_root_with, sampled_roots_and_minima};
use crate::params::Manipulator;
use serde::Serialize;
use std::f64::consts::PI;

/// Largest coordinate magnitude accepted by [`solve`].
pub const MAX_COORD: f64 = 1.0e4;
/// Relative distance to axis 1 (in units of `L = 1 + d3 + d4 + r2`) below
/// which a target is on the axis: θ1 is free. It is the forward tolerance
/// [`FK_TOL`]: closer than that, turning θ1 moves the end point by less
/// than the tolerance, so the whole circle of θ1 reaches the target.
pub const AXIS1_TOL: f64 = FK_TOL;
/// Relative distance to axis 1 below which the near-axis solver is used.
pub const NEAR_AXIS: f64 = 1e-5;
/// Relative forward-kinematics residual a solution must meet.
pub const FK_TOL: f64 = 1e-9;

/// A joint of the arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Joint {
    /// θ1, about axis 1.
    Theta1,
    /// θ2, about axis 2.
    Theta2,
    /// θ3, about axis 3.
    Theta3,
}

/// The kind of a degenerate target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DegeneracyKind {
    /// The point is on axis 1 (`ρ = 0`): θ1 does not move it.
    Axis1,
    /// The end point is on axis 2 (`m = 0`): θ2 does not move it.
    Axis2,
    /// `r2 = 0`, `d3 = d2`, `θ2 = π`: axis 3 coincides with axis 1, so θ3
    /// and θ1 turn the arm about the same line.
    Axis3OnAxis1,
    /// A general robot whose every θ3 reaches the point (`F ≡ 0`): θ3 is
    /// free.
    Theta3Free,
}

/// A continuum of solutions in which one joint is free.
///
/// JSON: `{"kind": "axis1"|"axis2"|"axis3_on_axis1", "free": "theta1"|…,
/// "theta3": … (axis2 only), "representatives": [indices into solutions]}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Degenerate {
    /// Which degeneracy.
    pub kind: DegeneracyKind,
    /// The joint that is free along the continuum.
    pub free: Joint,
    /// For [`DegeneracyKind::Axis2`]: the θ3 (radians) of the m = 0 line.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub theta3: Option<f64>,
    /// Indices (into [`IkSolutions::solutions`]) of the listed
    /// representatives of the continuum.
    pub representatives: Vec<usize>,
}

/// All inverse-kinematic solutions of one point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IkSolutions {
    /// Solutions `[θ1, θ2, θ3]`, radians in `(−π, π]`, sorted by θ3, then
    /// θ2, then θ1; a continuum appears through its representatives.
    pub solutions: Vec<Joints>,
    /// Degenerate continua (free joints), if any.
    pub degenerate: Vec<Degenerate>,
}

impl IkSolutions {
    /// Number of listed solutions (isolated ones and representatives).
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

/// A bound on the rounding noise of `F` at `(ρ, z)`, in units of one ulp:
/// `K` is a difference of terms of total size `k'`, so it carries an error
/// `ε·k'` that `F` amplifies by `2·(|K| + d3·d4 + d4·r2)`; the other terms
/// carry their own relative rounding.
fn noise_scale(man: &Manipulator, rho: f64, z: f64, c: &[f64; 5]) -> f64 {
    let (d3, d4, r2) = (man.d3, man.d4, man.r2);
    let kp = 0.5 * (rho * rho + z * z + 1.0 + d3 * d3 + d4 * d4 + r2 * r2);
    let k = 0.5 * (rho * rho + z * z - 1.0 - d3 * d3 - d4 * d4 - r2 * r2);
    let (a, b) = (d3 * d4, d4 * r2);
    2.0 * kp * (k.abs() + a + b)
        + c.iter().map(|v| v.abs()).sum::<f64>()
        + k * k
        + a * a
        + b * b
        + z * z
        + d3 * d3
        + d4 * d4
}

/// `(F(θ), F'(θ))`.
#[cfg(test)]
pub(crate) fn eval_trig(c: &[f64; 5], th: f64) -> (f64, f64) {
    let (s, co) = th.sin_cos();
    let (s2, c2) = (2.0 * s * co, co * co - s * s);
    let f = c[0] + c[1] * co + c[2] * s + c[3] * c2 + c[4] * s2;
    let df = -c[1] * s + c[2] * co - 2.0 * c[3] * s2 + 2.0 * c[4] * c2;
    (f, df)
}

/// The real roots of `F(θ3)` at one section point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Theta3Roots {
    values: [f64; 4],
    double: [bool; 4],
    len: usize,
    vanishes: bool,
    /// Local extrema of `F` that approach zero without reaching it: where a
    /// target just outside a singular curve (within rounding) touches it.
    near: [f64; 3],
    nnear: usize,
}

impl Theta3Roots {
    /// The distinct roots, radians in `(−π, π]`, sorted.
    pub fn values(&self) -> &[f64] {
        &self.values[..self.len]
    }
    /// Whether root `i` is double (a point on a singular curve).
    pub fn is_double(&self, i: usize) -> bool {
        self.double[i]
    }
    /// Number of distinct roots.
    pub fn len(&self) -> usize {
        self.len
    }
    /// No root at all.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// `F ≡ 0` within rounding: every θ3 is a root (see the module doc).
    pub fn vanishes(&self) -> bool {
        self.vanishes
    }
    /// The θ3 of the local extrema of `F` where it approaches zero without
    /// changing sign (candidates for a target within rounding of a singular
    /// curve, to be verified by forward kinematics).
    pub fn near_misses(&self) -> &[f64] {
        &self.near[..self.nnear]
    }
}

/// The real roots of `F(θ3) = 0` at the section point `(ρ, z)` (see the
/// module doc for the method).
pub fn roots(man: &Manipulator, rho: f64, z: f64) -> Theta3Roots {
    let c = trig_coefficients(man, rho, z);
    roots_from(&c, noise_scale(man, rho, z, &c))
}

/// Distinct real roots θ3 ∈ (−π, π] of `F(θ3) = 0` at `(ρ, z)`, sorted; a
/// double root (a point on a singular curve) appears once. Returns at most 4
/// values; `len` is the count.
pub fn theta3_roots(man: &Manipulator, rho: f64, z: f64) -> ([f64; 4], usize) {
    let r = roots(man, rho, z);
    (r.values, r.len)
}

/// Number of distinct real θ3 roots at `(ρ, z)`: the number of inverse
/// solutions of a generic point of the section (0, 2 or 4).
pub fn solution_count(man: &Manipulator, rho: f64, z: f64) -> usize {
    roots(man, rho, z).len
}

/// Horner value and rounding-noise bound of the monic quartic
/// `t⁴ + a0·t³ + a1·t² + a2·t + a3`.
fn monic4(a: &[f64; 4], t: f64) -> (f64, f64) {
    let v = (((t + a[0]) * t + a[1]) * t + a[2]) * t + a[3];
    let at = t.abs();
    let mag = (((at + a[0].abs()) * at + a[1].abs()) * at + a[2].abs()) * at + a[3].abs();
    (v, mag)
}

/// Real roots of the monic cubic `t³ + b0·t² + b1·t + b2`, sorted; a double
/// root (within rounding) is listed once.
fn cubic_real_roots(b: [f64; 3]) -> ([f64; 3], usize) {
    let f = |t: f64| ((t + b[0]) * t + b[1]) * t + b[2];
    let noise = |t: f64| {
        let at = t.abs();
        16.0 * f64::EPSILON * (((at + b[0].abs()) * at + b[1].abs()) * at + b[2].abs())
    };
    let bound = 1.0 + b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // critical points: 3t² + 2·b0·t + b1 = 0
    let disc = b[0] * b[0] - 3.0 * b[1];
    let mut xs = [-bound, 0.0, 0.0, bound];
    let mut nx = 1;
    if disc > 0.0 {
        let s = disc.sqrt();
        let sg = if b[0] >= 0.0 { 1.0 } else { -1.0 };
        let q = -(b[0] + sg * s);
        let (r1, r2) = if q != 0.0 {
            (q / 3.0, b[1] / q)
        } else {
            (-s / 3.0, s / 3.0)
        };
        let (lo, hi) = if r1 < r2 { (r1, r2) } else { (r2, r1) };
        xs[1] = lo.clamp(-bound, bound);
        xs[2] = hi.clamp(-bound, bound);
        nx = 3;
    }
    xs[nx] = bound;
    let pts = &xs[..=nx];
    let mut out = [0.0; 3];
    let mut n = 0;
    let mut vals = [0.0; 4];
    for (i, &x) in pts.iter().enumerate() {
        let v = f(x);
        vals[i] = if i > 0 && i < nx && v.abs() <= noise(x) {
            0.0
        } else {
            v
        };
    }
    let mut g = f;
    for i in 0..nx {
        let (a, fa, c, fc) = (pts[i], vals[i], pts[i + 1], vals[i + 1]);
        if fa == 0.0 && i > 0 {
            out[n] = a;
            n += 1;
        }
        if fa * fc < 0.0 {
            out[n] = bracket_root_with(&mut g, a, fa, c, fc);
            n += 1;
        }
    }
    (out, n)
}

/// One candidate φ = kπ/4 of the half-angle substitution, its sines and
/// cosines (of φ and 2φ) and those of φ + π (the point t = ∞), computed
/// once.
#[derive(Clone, Copy)]
struct PhiCandidate {
    phi: f64,
    sc1: (f64, f64),
    sc2: (f64, f64),
    /// `(sin, cos, sin 2θ, cos 2θ)` at θ = φ + π, as `F` is evaluated
    /// at θ (sin 2θ and cos 2θ formed from sin θ and cos θ).
    at_opposite: [f64; 4],
}

/// The eight candidates (the same numbers `sin_cos` gives on each call:
/// the roots are unchanged, bit for bit, from evaluating them per call).
fn phi_table() -> &'static [PhiCandidate; 8] {
    static TABLE: std::sync::OnceLock<[PhiCandidate; 8]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        std::array::from_fn(|k| {
            let phi = k as f64 * PI / 4.0;
            let (s, co) = (phi + PI).sin_cos();
            PhiCandidate {
                phi,
                sc1: phi.sin_cos(),
                sc2: (2.0 * phi).sin_cos(),
                at_opposite: [s, co, 2.0 * s * co, co * co - s * s],
            }
        })
    })
}

/// `F(θ)` from the tabulated `[sin θ, cos θ, sin 2θ, cos 2θ]`.
fn trig_value(c: &[f64; 5], t: [f64; 4]) -> f64 {
    let [s, co, s2, c2] = t;
    c[0] + c[1] * co + c[2] * s + c[3] * c2 + c[4] * s2
}

/// The half-angle quartic of `F` bracketed: `t = tan((θ3 − φ)/2)` with φ
/// chosen so that θ3 = φ + π (t = ∞) is far from a root, the monic quartic
/// `a`, and its values `vs` at `xs`: −bound, its critical points (values
/// within rounding of zero set to 0) and +bound.
struct Bracketed {
    phi: f64,
    a: [f64; 4],
    xs: [f64; 5],
    vs: [f64; 5],
    is_crit: [bool; 5],
    nx: usize,
}

/// The half-angle substitution of `F`: `t = tan((θ3 − φ)/2)` with the φ
/// of the eight candidates farthest from a root at t = ∞, the monic quartic
/// `t⁴ + a0·t³ + a1·t² + a2·t + a3` it gives, and `F`'s rounding scale over
/// its leading coefficient.
#[derive(Clone, Copy)]
struct Rotated {
    phi: f64,
    a: [f64; 4],
    rel: f64,
}

impl Rotated {
    /// `None` when `F ≡ 0` within rounding (every θ3 is a root).
    fn new(c: &[f64; 5], natural: f64) -> Option<Rotated> {
        // φ maximising |F(φ + π)| among 8 candidates
        let table = phi_table();
        let mut best_k = 0;
        let mut best = -1.0;
        for (k, p) in table.iter().enumerate() {
            let v = trig_value(c, p.at_opposite).abs();
            if v > best {
                best = v;
                best_k = k;
            }
        }
        if best <= 16.0 * f64::EPSILON * natural {
            // a degree-2 trigonometric polynomial vanishing at 8 points is ≡ 0
            return None;
        }
        let PhiCandidate {
            phi,
            sc1: (s1, c1),
            sc2: (s2, c2),
            ..
        } = table[best_k];
        let a0 = c[0];
        let a1 = c[1] * c1 + c[2] * s1;
        let b1 = c[2] * c1 - c[1] * s1;
        let a2 = c[3] * c2 + c[4] * s2;
        let b2 = c[4] * c2 - c[3] * s2;
        let q4 = a0 - a1 + a2;
        let a = [
            (2.0 * b1 - 4.0 * b2) / q4,
            (2.0 * a0 - 6.0 * a2) / q4,
            (2.0 * b1 + 4.0 * b2) / q4,
            (a0 + a1 + a2) / q4,
        ];
        // rounding noise of q(t)/q4: F's terms are of order `natural`
        let rel = natural / q4.abs();
        Some(Rotated { phi, a, rel })
    }

    /// The number of distinct real roots from the quartic's discriminant
    /// Δ and the signs of `P = 8c − 3b²` and `D = 64e − 16c² + 16b²c −
    /// 16bd − 3b⁴` (monic `t⁴ + b t³ + c t² + d t + e`): Δ < 0, two; Δ > 0,
    /// four when P < 0 and D < 0, else none. `None` when the rounding of
    /// the coefficients could change the sign of Δ, P or D (a root nearly
    /// double, or coefficients at the rounding level: the bracketing
    /// decides).
    fn discriminant_count(&self) -> Option<usize> {
        let [b, c, d, e] = self.a;
        // each coefficient is known to η (F's rounding over its leading
        // coefficient, with a margin): a value is trusted when it exceeds
        // four times what η can move it by
        let eta = 64.0 * f64::EPSILON * (1.0 + self.rel);
        let up = [b.abs() + eta, c.abs() + eta, d.abs() + eta, e.abs() + eta];
        let at = [b.abs(), c.abs(), d.abs(), e.abs()];
        fn sure(v: f64, reach: f64, size: f64) -> bool {
            v.is_finite() && v.abs() > 4.0 * (reach - size) + 1e-12 * size
        }
        let delta = discriminant([b, c, d, e], 1.0);
        if !sure(delta, discriminant(up, -1.0), discriminant(at, -1.0)) {
            return None;
        }
        if delta < 0.0 {
            return Some(2);
        }
        let p = 8.0 * c - 3.0 * b * b;
        let dd = 64.0 * e - 16.0 * c * c + 16.0 * b * b * c - 16.0 * b * d - 3.0 * b * b * b * b;
        let p_size = |[b, c, ..]: [f64; 4]| 8.0 * c + 3.0 * b * b;
        let d_size = |[b, c, d, e]: [f64; 4]| {
            64.0 * e + 16.0 * c * c + 16.0 * b * b * c + 16.0 * b * d + 3.0 * b * b * b * b
        };
        if !sure(p, p_size(up), p_size(at)) || !sure(dd, d_size(up), d_size(at)) {
            return None;
        }
        Some(if p < 0.0 && dd < 0.0 { 4 } else { 0 })
    }
}

/// The discriminant of the monic quartic `t⁴ + b t³ + c t² + d t + e`
/// (`sign = 1`), or, for `sign = −1` and non-negative arguments, the sum
/// of its terms' sizes.
fn discriminant([b, c, d, e]: [f64; 4], sign: f64) -> f64 {
    let s = |k: f64| if sign < 0.0 { k.abs() } else { k };
    s(256.0) * e * e * e
        + s(-192.0) * b * d * e * e
        + s(-128.0) * c * c * e * e
        + s(144.0) * c * d * d * e
        + s(-27.0) * d * d * d * d
        + s(144.0) * b * b * c * e * e
        + s(-6.0) * b * b * d * d * e
        + s(-80.0) * b * c * c * d * e
        + s(18.0) * b * c * d * d * d
        + s(16.0) * c * c * c * c * e
        + s(-4.0) * c * c * c * d * d
        + s(-27.0) * b * b * b * b * e * e
        + s(18.0) * b * b * b * c * d * e
        + s(-4.0) * b * b * b * d * d * d
        + s(-4.0) * b * b * c * c * c * e
        + b * b * c * c * d * d
}

impl Bracketed {
    /// `None` when `F ≡ 0` within rounding (every θ3 is a root).
    fn new(c: &[f64; 5], natural: f64) -> Option<Bracketed> {
        Rotated::new(c, natural).map(Bracketed::of)
    }

    /// The bracket points of a rotated quartic.
    fn of(Rotated { phi, a, rel }: Rotated) -> Bracketed {
        let noise = |t: f64, mag: f64| 2.0 * f64::EPSILON * (mag + rel * (1.0 + t * t).powi(2));
        let (crit, nc) = cubic_real_roots([0.75 * a[0], 0.5 * a[1], 0.25 * a[2]]);
        let bound = 1.0 + a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut xs = [0.0; 5];
        let mut vs = [0.0; 5];
        let mut is_crit = [false; 5];
        xs[0] = -bound;
        vs[0] = monic4(&a, -bound).0;
        let mut nx = 1;
        for &x in &crit[..nc] {
            let (v, mag) = monic4(&a, x);
            xs[nx] = x;
            vs[nx] = if v.abs() <= noise(x, mag) { 0.0 } else { v };
            is_crit[nx] = true;
            nx += 1;
        }
        xs[nx] = bound;
        vs[nx] = monic4(&a, bound).0;
        nx += 1;
        Bracketed {
            phi,
            a,
            xs,
            vs,
            is_crit,
            nx,
        }
    }

    /// The number of distinct real roots: double roots at critical points
    /// and sign changes between the bracket points (at most 4).
    fn count(&self) -> usize {
        let vs = &self.vs;
        let doubles = (0..self.nx)
            .filter(|&i| self.is_crit[i] && vs[i] == 0.0)
            .count();
        let changes = (0..self.nx - 1)
            .filter(|&i| vs[i] * vs[i + 1] < 0.0)
            .count();
        (doubles + changes).min(4)
    }
}

/// The number of distinct real roots of `F` with coefficients `c` (what
/// [`roots_from`] would list, without refining them; 0 when `F ≡ 0`).
pub(crate) fn root_count_from(c: &[f64; 5], natural: f64) -> usize {
    let Some(r) = Rotated::new(c, natural) else {
        return 0;
    };
    r.discriminant_count()
        .unwrap_or_else(|| Bracketed::of(r).count())
}

/// The count by the bracketing alone, and whether the discriminant
/// decided it (the tests of [`root_count_from`]).
#[cfg(test)]
pub(crate) fn count_two_ways(c: &[f64; 5], natural: f64) -> (usize, bool) {
    Rotated::new(c, natural).map_or((0, false), |r| {
        let decided = r.discriminant_count().is_some();
        (Bracketed::of(r).count(), decided)
    })
}

pub(crate) fn roots_from(c: &[f64; 5], natural: f64) -> Theta3Roots {
    let mut out = Theta3Roots {
        values: [0.0; 4],
        double: [false; 4],
        len: 0,
        vanishes: false,
        near: [0.0; 3],
        nnear: 0,
    };
    let Some(Bracketed {
        phi,
        a,
        xs,
        vs,
        is_crit,
        nx,
    }) = Bracketed::new(c, natural)
    else {
        out.vanishes = true;
        return out;
    };
    let mut g = |t: f64| monic4(&a, t).0;
    let push = |t: f64, double: bool, out: &mut Theta3Roots| {
        let th = wrap(phi + 2.0 * t.atan());
        if out.len < 4 {
            out.values[out.len] = th;
            out.double[out.len] = double;
            out.len += 1;
        }
    };
    for i in 0..nx {
        if is_crit[i] && vs[i] == 0.0 {
            push(xs[i], true, &mut out);
        }
        if is_crit[i]
            && vs[i] != 0.0
            && vs[i] * vs[i - 1] > 0.0
            && vs[i] * vs[i + 1] > 0.0
            && vs[i].abs() < vs[i - 1].abs().min(vs[i + 1].abs())
            && out.nnear < 3
        {
            out.near[out.nnear] = wrap(phi + 2.0 * xs[i].atan());
            out.nnear += 1;
        }
        if i + 1 < nx && vs[i] * vs[i + 1] < 0.0 {
            let t = bracket_root_with(&mut g, xs[i], vs[i], xs[i + 1], vs[i + 1]);
            push(t, false, &mut out);
        }
    }
    // sort by θ (wrapped), keeping the flags
    let n = out.len;
    let mut idx = [0usize, 1, 2, 3];
    idx[..n].sort_by(|&p, &q| out.values[p].total_cmp(&out.values[q]));
    let (v, d) = (out.values, out.double);
    for (k, &i) in idx[..n].iter().enumerate() {
        out.values[k] = v[i];
        out.double[k] = d[i];
    }
    out
}

/// The length scale `L = 1 + d3 + d4 + r2` of the tolerances.
fn length_scale(man: &Manipulator) -> f64 {
    1.0 + man.d3 + man.d4 + man.r2
}

/// Collects verified solutions and degenerate continua.
struct Collector<'a> {
    man: &'a Manipulator,
    target: [f64; 3],
    tol: f64,
    /// Joint distance under which two found postures are one.
    merge: f64,
    solutions: Vec<Joints>,
    degenerate: Vec<(Degenerate, Joints)>,
}

impl Collector<'_> {
    fn residual(&self, q: Joints) -> f64 {
        let p = forward(self.man, q);
        let t = self.target;
        ((p[0] - t[0]).powi(2) + (p[1] - t[1]).powi(2) + (p[2] - t[2]).powi(2)).sqrt()
    }

    /// θ1 that turns `(X, Y)` onto the target's `(x, y)`.
    fn theta1(&self, xx: f64, yy: f64) -> f64 {
        wrap(self.target[1].atan2(self.target[0]) - yy.atan2(xx))
    }

    /// Adds `q` if it reproduces the target to a fraction `k` of the
    /// tolerance (a minimum of h or F that does not reach zero: a target
    /// within rounding of a fold, not merely within the tolerance).
    fn push_touching(&mut self, q: Joints, k: f64) -> bool {
        let q = [wrap(q[0]), wrap(q[1]), wrap(q[2])];
        if self.residual(q) > k * self.tol {
            return false;
        }
        self.push(q)
    }

    /// Adds `q` if it reproduces the target and is not already listed.
    fn push(&mut self, q: Joints) -> bool {
        let mut q = [wrap(q[0]), wrap(q[1]), wrap(q[2])];
        let mut r = self.residual(q);
        if r > 1e-3 * self.tol && r < 1e3 * self.tol {
            // a root of F known only to its rounding (near-double roots of
            // long arms): a few damped Gauss–Newton steps on the position
            (q, r) = polish(self.man, self.target, q, r);
        }
        if r > self.tol {
            return false;
        }
        // two methods (F and h) may find one posture to slightly different
        // rounding (`merge`); next to axis 2 θ2 moves the end point by only
        // |m|·Δθ2, so postures that differ by less than the tolerance there
        // are one
        let merge = self.merge;
        let m = self.man.d3 + self.man.d4 * q[2].cos();
        let tol = self.tol;
        let same = |s: &Joints| {
            (0..3).all(|i| angle_dist(s[i], q[i]) < merge)
                || (angle_dist(s[0], q[0]) < 1e-7
                    && angle_dist(s[2], q[2]) < 1e-7
                    && m.abs() * angle_dist(s[1], q[1]) <= tol)
        };
        if !self.solutions.iter().any(same) && !self.degenerate.iter().any(|(_, r)| same(r)) {
            self.solutions.push(q);
        }
        true
    }

    /// Adds a representative of a continuum; `false` if it does not reach
    /// the target.
    fn push_degenerate(&mut self, d: Degenerate, q: Joints) -> bool {
        let q = [wrap(q[0]), wrap(q[1]), wrap(q[2])];
        if self.residual(q) > self.tol {
            return false;
        }
        self.degenerate.push((d, q));
        true
    }

    fn finish(mut self) -> IkSolutions {
        let mut all: Vec<(Joints, Option<usize>)> =
            self.solutions.drain(..).map(|q| (q, None)).collect();
        for (k, (_, q)) in self.degenerate.iter().enumerate() {
            all.push((*q, Some(k)));
        }
        all.sort_by(|a, b| {
            a.0[2]
                .total_cmp(&b.0[2])
                .then(a.0[1].total_cmp(&b.0[1]))
                .then(a.0[0].total_cmp(&b.0[0]))
        });
        let mut degenerate: Vec<Degenerate> = Vec::new();
        for (i, (_, d)) in all.iter().enumerate() {
            let Some(k) = d else { continue };
            let mut entry = self.degenerate[*k].0.clone();
            entry.representatives = vec![i];
            // one entry per continuum: axis 1 lists every pair under one entry
            if let Some(e) = degenerate
                .iter_mut()
                .find(|e| e.kind == entry.kind && e.theta3 == entry.theta3)
            {
                e.representatives.push(i);
            } else {
                degenerate.push(entry);
            }
        }
        IkSolutions {
            solutions: all.into_iter().map(|(q, _)| q).collect(),
            degenerate,
        }
    }
}

/// Damped Gauss–Newton (Levenberg–Marquardt) on `FK(q) = target` from `q`
/// with residual `r`; returns the best point met and its residual.
fn polish(man: &Manipulator, target: [f64; 3], mut q: Joints, mut r: f64) -> (Joints, f64) {
    let res = |q: Joints| {
        let p = forward(man, q);
        [p[0] - target[0], p[1] - target[1], p[2] - target[2]]
    };
    let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let mut lambda = 1e-12;
    for _ in 0..20 {
        let e = res(q);
        let j = crate::kinematics::jacobian(man, q);
        // normal equations (JᵀJ + λ·tr·I)·δ = −Jᵀe
        let mut a = [[0.0; 3]; 3];
        let mut g = [0.0; 3];
        for i in 0..3 {
            for k in 0..3 {
                a[i][k] = (0..3).map(|l| j[l][i] * j[l][k]).sum();
            }
            g[i] = -(0..3).map(|l| j[l][i] * e[l]).sum::<f64>();
        }
        let tr = a[0][0] + a[1][1] + a[2][2];
        for (i, row) in a.iter_mut().enumerate() {
            row[i] += lambda * tr.max(1e-300);
        }
        let Some(d) = solve3(a, g) else { break };
        let cand = [q[0] + d[0], q[1] + d[1], q[2] + d[2]];
        let rc = norm(res(cand));
        if rc < r {
            q = cand;
            r = rc;
            lambda = (lambda * 0.1).max(1e-15);
        } else {
            lambda *= 100.0;
            if lambda > 1e6 {
                break;
            }
        }
    }
    ([wrap(q[0]), wrap(q[1]), wrap(q[2])], r)
}

/// Solves the 3×3 system `a·x = b` by Cramer's rule (`None` if singular).
pub(crate) fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    if d == 0.0 || !d.is_finite() {
        return None;
    }
    let mut x = [0.0; 3];
    for (c, xc) in x.iter_mut().enumerate() {
        let mut m = a;
        for r in 0..3 {
            m[r][c] = b[r];
        }
        *xc = det(m) / d;
    }
    Some(x)
}

/// Every inverse-kinematic solution of the point `(x, y, z)`.
///
/// ```
/// use ortho3r_core::{kinematics::{forward, ik::solve}, Manipulator};
/// let m = Manipulator::new(2.0, 1.5, 1.0).unwrap();
/// let s = solve(&m, [2.2, 0.0, 0.3]).unwrap();
/// assert_eq!(s.count(), 4); // a point of the 4-solution region
/// for q in &s.solutions {
///     let p = forward(&m, *q);
///     assert!((p[0] - 2.2).abs() + p[1].abs() + (p[2] - 0.3).abs() < 1e-9);
/// }
/// ```
///
/// Errors: non-finite coordinates or `|coordinate| > MAX_COORD`.
/// Degenerate continua are listed through representatives and described in
/// [`IkSolutions::degenerate`] (see the module doc).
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
    let len = length_scale(man);
    let mut col = Collector {
        man,
        target,
        tol: FK_TOL * len,
        merge: 1e-9,
        solutions: Vec::with_capacity(4),
        degenerate: Vec::new(),
    };
    if rho <= AXIS1_TOL * len {
        on_axis1(man, z, &mut col);
    } else {
        let skip = on_axis2(man, rho, z, &mut col);
        if rho <= NEAR_AXIS * len {
            near_axis1(man, rho, z, &mut col);
        } else if !on_axis3_circle(man, z, &mut col) {
            let (windows, clusters) = axis2_windows(man, rho, z);
            if !windows.is_empty() {
                h_solver(man, rho, z, &clusters, &skip, Some(&windows), &mut col);
                // F finds the same postures to another rounding
                col.merge = 1e-7;
            }
            general(man, rho, z, skip, &mut col);
        }
    }
    Ok(col.finish())
}

/// Targets on axis 2: the images `Q± = (sqrt(1 + (r2 + d4·sin(±β))²), 0)`
/// of the m = 0 lines `θ3 = ±β`, `β = acos(−d3/d4)` (when `d3 <= d4`).
/// Adds the continuum (θ2 free) and returns the θ3 of the lines met, whose
/// double roots of F are then not listed again as isolated solutions.
fn on_axis2(man: &Manipulator, rho: f64, z: f64, col: &mut Collector) -> Vec<f64> {
    let mut met = Vec::new();
    let Some(beta) = crate::kinematics::axis2_angle(man) else {
        return met;
    };
    for t3 in crate::kinematics::axis2_lines(man)
        .into_iter()
        .chain(std::iter::once(-beta))
    {
        if met.iter().any(|&m: &f64| angle_dist(m, t3) < 1e-12) {
            continue;
        }
        let yy = man.r2 + man.d4 * t3.sin();
        let xx = 1.0 + man.d3 + man.d4 * t3.cos();
        let q_rho = xx.hypot(yy);
        if (rho - q_rho).abs().hypot(z) <= col.tol {
            met.push(t3);
            let q = [col.theta1(xx, yy), 0.0, t3];
            col.push_degenerate(
                Degenerate {
                    kind: DegeneracyKind::Axis2,
                    free: Joint::Theta2,
                    theta3: Some(t3),
                    representatives: vec![],
                },
                q,
            );
        }
    }
    met
}

/// Targets on axis 1: `X = Y = 0` (see the module doc).
fn on_axis1(man: &Manipulator, z: f64, col: &mut Collector) {
    let s3 = -man.r2 / man.d4;
    if s3.abs() > 1.0 {
        return;
    }
    let a = s3.asin();
    for t3 in [a, PI - a] {
        let m = man.d3 + man.d4 * t3.cos();
        if m == 0.0 {
            continue;
        }
        let t2 = (-z / m).atan2(-1.0 / m);
        col.push_degenerate(
            Degenerate {
                kind: DegeneracyKind::Axis1,
                free: Joint::Theta1,
                theta3: None,
                representatives: vec![],
            },
            [0.0, t2, t3],
        );
    }
    // s3 = −1 (r2 = d4) gives the same θ3 twice: keep one
    col.degenerate
        .dedup_by(|p, q| (0..3).all(|i| angle_dist(p.1[i], q.1[i]) < 1e-12));
}

/// Targets near axis 1: the roots of `h_σ(θ3) = X² + Y² − ρ²` (module
/// doc), sampled densely at the scale `ρ/d4` around the axis
/// configurations (`s3 = −r2/d4`).
fn near_axis1(man: &Manipulator, rho: f64, z: f64, col: &mut Collector) {
    let mut clusters = Vec::new();
    if man.r2 <= man.d4 {
        let a = (-man.r2 / man.d4).asin();
        clusters.extend([(a, rho / man.d4), (PI - a, rho / man.d4)]);
    }
    h_solver(man, rho, z, &clusters, &[], None, col);
}

/// The roots of `h_σ(θ3) = X² + Y² − ρ²` along `s2 = −z/m`,
/// `c2 = σ·sqrt(1 − s2²)`, on the θ3 intervals where `|m| >= |z|`: sampled
/// uniformly (512 per turn), plus geometric clusters `(centre, scale)` where
/// the structure is small (near axis 1, at the ends `|m| = |z|` near axis
/// 2), bracketed by sign changes and refined extrema ([`crate::math::roots`]).
/// Its small terms are computed without the cancellation of `F`'s. Roots
/// within 1e-6 of a θ3 in `skip` (an axis-2 continuum already listed) are
/// left out.
fn h_solver(
    man: &Manipulator,
    rho: f64,
    z: f64,
    clusters: &[(f64, f64)],
    skip: &[f64],
    windows: Option<&[(f64, f64)]>,
    col: &mut Collector,
) {
    let (d3, d4, r2) = (man.d3, man.d4, man.r2);
    // θ3 where |m| = |z| (c2 = 0): the ends of the intervals where θ2 exists
    let mut ends: Vec<f64> = vec![-PI, PI];
    let mut clusters = clusters.to_vec();
    for m in [z, -z] {
        let c = (m - d3) / d4;
        if c.abs() <= 1.0 {
            let a = c.acos();
            ends.extend([a, -a]);
            // c2 grows from 0 over |m| ∈ [|z|, 2|z|]: a θ3 scale of |z|/d4
            let sc = (z.abs() / (d4 * a.sin().abs().max(1e-12))).max(1e-15);
            clusters.extend([(a, sc), (-a, sc)]);
        }
    }
    ends.sort_by(f64::total_cmp);
    ends.dedup();
    let valid = |t3: f64| (d3 + d4 * t3.cos()).abs() >= z.abs();
    for w in ends.windows(2) {
        let (lo, hi) = (w[0], w[1]);
        if hi - lo < 1e-15 || !valid(0.5 * (lo + hi)) {
            continue;
        }
        let n = ((hi - lo) / (2.0 * PI) * 512.0).ceil().max(8.0) as usize;
        let mut t: Vec<f64> = (0..=n)
            .map(|i| lo + (hi - lo) * i as f64 / n as f64)
            .collect();
        for &(centre, scale) in &clusters {
            for c in [centre, centre - 2.0 * PI, centre + 2.0 * PI] {
                for k in -14..=14 {
                    let off = scale * 2f64.powi(k);
                    for v in [c - off, c, c + off] {
                        if v > lo && v < hi {
                            t.push(v);
                        }
                    }
                }
            }
        }
        t.sort_by(f64::total_cmp);
        t.dedup();
        for sigma in [1.0, -1.0] {
            let parts = |t3: f64| {
                let (s3, c3) = t3.sin_cos();
                let m = d3 + d4 * c3;
                let s2 = if m == 0.0 {
                    0.0
                } else {
                    (-z / m).clamp(-1.0, 1.0)
                };
                let c2 = sigma * (1.0 - s2 * s2).max(0.0).sqrt();
                (s2, c2, 1.0 + c2 * m, r2 + d4 * s3)
            };
            let h = |t3: f64| {
                let (_, _, xx, yy) = parts(t3);
                xx * xx + yy * yy - rho * rho
            };
            let v: Vec<f64> = t.iter().map(|&a| h(a)).collect();
            let (roots, minima) = sampled_roots_and_minima(h, &t, &v);
            let q_of = |t3: f64| {
                let (s2, c2, xx, yy) = parts(t3);
                [col.theta1(xx, yy), s2.atan2(c2), t3]
            };
            let keep = |t3: &f64| {
                !skip.iter().any(|&b| angle_dist(b, *t3) < 1e-6)
                    && windows.is_none_or(|w| w.iter().any(|&(c, hw)| angle_dist(c, *t3) <= hw))
            };
            let found: Vec<Joints> = roots.into_iter().filter(keep).map(q_of).collect();
            // a minimum of h just above zero: a target within rounding of
            // a fold (the forward check, to a thousandth of the tolerance)
            let touching: Vec<Joints> = minima
                .into_iter()
                .filter(|&(t3, v)| v > 0.0 && keep(&t3))
                .map(|m| q_of(m.0))
                .collect();
            for q in found {
                col.push(q);
            }
            for q in touching {
                col.push_touching(q, 1e-3);
            }
        }
    }
}

/// `r2 = 0`, `d3 = d2`: the circle `ρ = d4`, `z = 0` reached by the
/// continuum θ2 = π, θ3 free. Near it (`|z|` small) the bent continuum
/// `s2 = −z/m`, `c2 = −sqrt(1 − s2²)` stays within `z²/m` of the target for
/// every θ3: when its representative (θ3 = 0) reproduces the target to the
/// tolerance, the target is listed as on the continuum.
fn on_axis3_circle(man: &Manipulator, z: f64, col: &mut Collector) -> bool {
    let len = length_scale(man);
    if man.r2 > 1e-9 * len || (man.d3 - 1.0).abs() > 1e-6 {
        return false;
    }
    let m = man.d3 + man.d4;
    let s2 = -z / m;
    if s2.abs() >= 1.0 {
        return false;
    }
    let c2 = -(1.0 - s2 * s2).sqrt();
    let q = [col.theta1(1.0 + c2 * m, man.r2), s2.atan2(c2), 0.0];
    col.push_degenerate(
        Degenerate {
            kind: DegeneracyKind::Axis3OnAxis1,
            free: Joint::Theta3,
            theta3: None,
            representatives: vec![],
        },
        q,
    )
}

/// A stretch of θ3: `(centre, half width or scale)`.
type Window = (f64, f64);

/// The windows of θ3 around the m = 0 lines `±β` where `F`'s two roots are
/// nearly double because the target is near an axis-2 point Q± (within
/// `1e-3·L`): there the two postures differ in θ2 (the sign of m flips
/// across the line) and are found with the `h`-solver as well. Returns
/// `(centre, half width)` and the sampling clusters.
fn axis2_windows(man: &Manipulator, rho: f64, z: f64) -> (Vec<Window>, Vec<Window>) {
    let near = 1e-3 * length_scale(man);
    let (mut windows, mut clusters) = (Vec::new(), Vec::new());
    if z.abs() > near {
        return (windows, clusters);
    }
    let Some(beta) = crate::kinematics::axis2_angle(man) else {
        return (windows, clusters);
    };
    for t3 in [beta, -beta] {
        let q = (1.0 + man.d3 + man.d4 * t3.cos()).hypot(man.r2 + man.d4 * t3.sin());
        let off = z.abs() + (rho - q).abs();
        if off <= near {
            let sb = t3.sin().abs().max(1e-3);
            let hw = (100.0 * off / (man.d4 * sb)).clamp(1e-6, 0.1);
            windows.push((t3, hw));
            clusters.push((t3, (off / (man.d4 * sb)).max(1e-15)));
        }
    }
    (windows, clusters)
}

/// The general case: the roots of `F` (module doc); roots on the m = 0
/// lines in `skip` belong to an axis-2 continuum already listed.
fn general(man: &Manipulator, rho: f64, z: f64, skip: Vec<f64>, col: &mut Collector) {
    let (d3, d4, r2) = (man.d3, man.d4, man.r2);
    let roots = roots(man, rho, z);
    if roots.vanishes() {
        // r2 = 0, d3 = 1, ρ = d4, z = 0: θ2 = π, θ3 free, X = −d4·c3, Y = d4·s3
        let q = [col.theta1(-d4, 0.0), PI, 0.0];
        if col.push_degenerate(
            Degenerate {
                kind: DegeneracyKind::Axis3OnAxis1,
                free: Joint::Theta3,
                theta3: None,
                representatives: vec![],
            },
            q,
        ) {
            return;
        }
        // F is tiny but the target is not on the circle: its roots were
        // found by the h-solver (near_degenerate)
        return;
    }
    let kk = 0.5 * (rho * rho + z * z - 1.0 - d3 * d3 - d4 * d4 - r2 * r2);
    let n = roots.len();
    let mut candidates = [0.0; 7];
    candidates[..n].copy_from_slice(roots.values());
    let nm = roots.near_misses().len();
    candidates[n..n + nm].copy_from_slice(roots.near_misses());
    for (k, &t3) in candidates[..n + nm].iter().enumerate() {
        if skip.iter().any(|&b| angle_dist(b, t3) < 1e-4) {
            continue; // an axis-2 continuum
        }
        let (s3, c3) = t3.sin_cos();
        let m = d3 + d4 * c3;
        if m == 0.0 {
            continue;
        }
        let p = kk - d3 * d4 * c3 - d4 * r2 * s3;
        let t2 = (-z / m).atan2(p / m);
        let xx = 1.0 + t2.cos() * m;
        let yy = r2 + d4 * s3;
        let q = [col.theta1(xx, yy), t2, t3];
        if k < n {
            col.push(q);
        } else {
            col.push_touching(q, 1e-3);
        }
    }
}

/// The isolated solutions of an IK answer: without the representatives of
/// its continua.
pub fn isolated(s: &IkSolutions) -> Vec<Joints> {
    let reps: Vec<usize> = s
        .degenerate
        .iter()
        .flat_map(|d| d.representatives.iter().copied())
        .collect();
    s.solutions
        .iter()
        .enumerate()
        .filter(|(k, _)| !reps.contains(k))
        .map(|(_, q)| *q)
        .collect()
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
            assert!(sol
                .degenerate
                .iter()
                .any(|d| d.kind == DegeneracyKind::Axis1));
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
            .any(|d| d.kind == DegeneracyKind::Axis2
                && d.free == Joint::Theta2
                && angle_dist(d.theta3.unwrap(), t3) < 1e-7));
        for s in &sol.solutions {
            let f = forward(&man, *s);
            assert!((f[0] - p[0]).abs() + (f[1] - p[1]).abs() + (f[2] - p[2]).abs() < 1e-8);
        }
    }
}
