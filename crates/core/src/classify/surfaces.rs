//! The seven classification surfaces of the parameter space (docs/model.md §5), as
//! functions `d4 = f(d3, r2)` with `d2 = 1`.
//!
//! `A = sqrt((d3 + 1)² + r2²)`, `B = sqrt((d3 − 1)² + r2²)`.
//!
//! * cusp surfaces `C1 … C4` bound the five domains with 0, 4, 2, 4, 0 cusps;
//! * node surfaces `E1 … E3` split them into the topologies WT1 … WT9.

use serde::Serialize;

/// Names of the seven surfaces, in the order of [`Surface::ALL`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum Surface {
    /// `C1: d4 = sqrt(½(d3² + r2² − ((d3² + r2²)² − d3² + r2²)/(A·B)))`.
    C1,
    /// `C2: d4 = d3·A/(1 + d3)`.
    C2,
    /// `C3: d4 = d3·B/(d3 − 1)`, defined for `d3 > 1`.
    C3,
    /// `C4: d4 = d3·B/(1 − d3)`, defined for `d3 < 1`.
    C4,
    /// `E1: d4 = (A − B)/2`.
    E1,
    /// `E2: d4 = d3`.
    E2,
    /// `E3: d4 = (A + B)/2`.
    E3,
}

impl Surface {
    /// All seven surfaces.
    pub const ALL: [Surface; 7] = [
        Surface::C1,
        Surface::C2,
        Surface::C3,
        Surface::C4,
        Surface::E1,
        Surface::E2,
        Surface::E3,
    ];

    /// Label as printed in the paper.
    pub fn label(self) -> &'static str {
        match self {
            Surface::C1 => "C1",
            Surface::C2 => "C2",
            Surface::C3 => "C3",
            Surface::C4 => "C4",
            Surface::E1 => "E1",
            Surface::E2 => "E2",
            Surface::E3 => "E3",
        }
    }

    /// `true` for the cusp surfaces C1–C4.
    pub fn is_cusp(self) -> bool {
        matches!(self, Surface::C1 | Surface::C2 | Surface::C3 | Surface::C4)
    }

    /// `d4` on this surface at `(d3, r2)`, or `None` where it is not defined
    /// (C3 for `d3 <= 1`, C4 for `d3 >= 1`, C1 where its radicand is negative).
    #[inline]
    pub fn d4(self, d3: f64, r2: f64) -> Option<f64> {
        let a = ((d3 + 1.0).powi(2) + r2 * r2).sqrt();
        let b = ((d3 - 1.0).powi(2) + r2 * r2).sqrt();
        let v = match self {
            Surface::C1 => {
                let s = d3 * d3 + r2 * r2;
                if a * b == 0.0 {
                    return None;
                }
                let rad = 0.5 * (s - (s * s - d3 * d3 + r2 * r2) / (a * b));
                if rad < 0.0 {
                    return None;
                }
                rad.sqrt()
            }
            Surface::C2 => d3 * a / (1.0 + d3),
            Surface::C3 => {
                if d3 <= 1.0 {
                    return None;
                }
                d3 * b / (d3 - 1.0)
            }
            Surface::C4 => {
                if d3 >= 1.0 {
                    return None;
                }
                d3 * b / (1.0 - d3)
            }
            Surface::E1 => 0.5 * (a - b),
            Surface::E2 => d3,
            Surface::E3 => 0.5 * (a + b),
        };
        if v.is_finite() {
            Some(v)
        } else {
            None
        }
    }

    /// The surface sampled over `d3 ∈ [lo, hi]` (`n` points) for drawing;
    /// undefined stretches are skipped, so the result may have gaps: it is
    /// returned as a list of polylines `[(d3, d4)]`.
    pub fn sample(self, r2: f64, lo: f64, hi: f64, n: usize) -> Vec<Vec<[f64; 2]>> {
        let mut out: Vec<Vec<[f64; 2]>> = Vec::new();
        let mut cur = Vec::new();
        let n = n.max(2);
        for i in 0..n {
            let d3 = lo + (hi - lo) * i as f64 / (n - 1) as f64;
            match self.d4(d3, r2) {
                Some(v) => cur.push([d3, v]),
                None => {
                    if cur.len() > 1 {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                }
            }
        }
        if cur.len() > 1 {
            out.push(cur);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ordering_at_r2_one_matches_the_tables() {
        // For r2 = 1 the cells of docs/model.md §5: C1 < E1 < E2 < C2 ... checked at a
        // few d3 where the tables list every cell.
        let r2 = 1.0;
        for d3 in [1.5, 2.0, 3.0, 4.5] {
            let c1 = Surface::C1.d4(d3, r2).unwrap();
            let c2 = Surface::C2.d4(d3, r2).unwrap();
            let c3 = Surface::C3.d4(d3, r2).unwrap();
            let e3 = Surface::E3.d4(d3, r2).unwrap();
            assert!(c1 < c2 && c2 < c3, "d3={d3}: {c1} {c2} {c3}");
            assert!(c2 < e3, "d3={d3}");
        }
    }

    /// Where the ordering of the seven curves changes with r2: for
    /// r2 ∈ [0.25, 4] and d3 ∈ (0, 5) the only crossing is C4 ∩ E3, at d3
    /// from 0.75 (r2 = 0.25, where C4 = E3 = 1.0607 exactly at d3 = 0.75)
    /// down to 0.51 (r2 = 4). It already exists at r2 = 1 (d3 ≈ 0.577), so the
    /// tables' cells cover both orders and no other pair ever swaps.
    #[test]
    fn only_c4_and_e3_cross_for_r2_from_quarter_to_four() {
        for r2 in [0.25, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0] {
            let mut crossings = Vec::new();
            for a in 0..7 {
                for b in a + 1..7 {
                    let (sa, sb) = (Surface::ALL[a], Surface::ALL[b]);
                    let mut prev: Option<f64> = None;
                    for i in 1..5000 {
                        let d3 = i as f64 * 0.001 + 0.0003;
                        match (sa.d4(d3, r2), sb.d4(d3, r2)) {
                            (Some(x), Some(y)) => {
                                let d = x - y;
                                if prev.is_some_and(|p| p * d < 0.0) {
                                    crossings.push((sa, sb, d3));
                                }
                                prev = Some(d);
                            }
                            _ => prev = None,
                        }
                    }
                }
            }
            assert_eq!(crossings.len(), 1, "r2 = {r2}: {crossings:?}");
            let (sa, sb, d3) = crossings[0];
            assert_eq!((sa, sb), (Surface::C4, Surface::E3));
            assert!((0.5..0.76).contains(&d3), "r2 = {r2}: d3 = {d3}");
        }
        let (c4, e3) = (
            Surface::C4.d4(0.75, 0.25).unwrap(),
            Surface::E3.d4(0.75, 0.25).unwrap(),
        );
        assert!((c4 - e3).abs() < 1e-12);
    }

    #[test]
    fn undefined_branches() {
        assert!(Surface::C3.d4(0.5, 1.0).is_none());
        assert!(Surface::C4.d4(1.5, 1.0).is_none());
        assert!(Surface::C3.d4(1.0, 1.0).is_none());
        assert!(Surface::C4.d4(1.0, 1.0).is_none());
    }

    #[test]
    fn c2_and_e_values_by_hand() {
        // d3 = 2, r2 = 1: A = sqrt(10), B = sqrt(2).
        let (a, b) = (10f64.sqrt(), 2f64.sqrt());
        assert!((Surface::C2.d4(2.0, 1.0).unwrap() - 2.0 * a / 3.0).abs() < 1e-15);
        assert!((Surface::C3.d4(2.0, 1.0).unwrap() - 2.0 * b).abs() < 1e-15);
        assert!((Surface::E1.d4(2.0, 1.0).unwrap() - (a - b) / 2.0).abs() < 1e-15);
        assert!((Surface::E3.d4(2.0, 1.0).unwrap() - (a + b) / 2.0).abs() < 1e-15);
    }
}
