//! Test support shared by every ortho3r crate: one seeded random generator
//! (so every random test is reproducible and independent of the others'
//! order) and the samplers the tests draw parameters with.
//!
//! It does not depend on `ortho3r-core` (so that the core's own unit tests
//! can use it without a second copy of the core's types): it hands out
//! numbers, and each test builds its manipulators from them.
#![forbid(unsafe_code)]

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

/// The seeded generator of the tests.
pub struct TestRng(StdRng);

/// A generator seeded with `seed` (same seed, same numbers, on every machine).
///
/// `ORTHO3R_SEED=n` in the environment shifts every seed by `n`, to run the
/// random tests on other samples (a soak run); unset, the seeds are fixed.
pub fn rng(seed: u64) -> TestRng {
    let shift = std::env::var("ORTHO3R_SEED")
        .ok()
        .and_then(|s| s.parse::<u64>().ok())
        .unwrap_or(0);
    TestRng(StdRng::seed_from_u64(
        seed.wrapping_add(shift.wrapping_mul(0x9E37_79B9_7F4A_7C15)),
    ))
}

impl TestRng {
    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        self.0.random::<f64>()
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Log-uniform in `[lo, hi)` (`0 < lo < hi`).
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }

    /// Uniform integer in `0..n`.
    pub fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n.saturating_sub(1))
    }

    /// `true` with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// An angle uniform in `[−π, π)`.
    pub fn angle(&mut self) -> f64 {
        self.uniform(-std::f64::consts::PI, std::f64::consts::PI)
    }

    /// One of `items`, uniformly.
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_numbers_and_ranges_hold() {
        let (mut a, mut b) = (rng(7), rng(7));
        for _ in 0..100 {
            assert_eq!(a.unit().to_bits(), b.unit().to_bits());
        }
        let mut r = rng(1);
        for _ in 0..1000 {
            let v = r.log_uniform(1e-3, 1e2);
            assert!((1e-3..1e2).contains(&v));
            assert!(r.below(3) < 3);
        }
        assert_ne!(rng(1).unit(), rng(2).unit());
    }
}
