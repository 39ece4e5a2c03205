//! Closed-form eigenvalues of a symmetric 3×3 matrix (trigonometric method).

/// Eigenvalues `(λmin, λmid, λmax)` of the symmetric matrix given as
/// `[a11, a22, a33, a12, a13, a23]`, by Smith's trigonometric formula:
/// with `q = tr(A)/3`, `p = sqrt(‖A − qI‖²_F / 6)`, `B = (A − qI)/p`,
/// `φ = acos(det(B)/2)/3`, the eigenvalues are `q + 2p·cos(φ + 2πk/3)`.
pub fn sym3_eigenvalues(a: [f64; 6]) -> (f64, f64, f64) {
    let [a11, a22, a33, a12, a13, a23] = a;
    let p1 = a12 * a12 + a13 * a13 + a23 * a23;
    let q = (a11 + a22 + a33) / 3.0;
    let (b11, b22, b33) = (a11 - q, a22 - q, a33 - q);
    let p2 = b11 * b11 + b22 * b22 + b33 * b33 + 2.0 * p1;
    if p2 <= 1e-300 {
        return (q, q, q);
    }
    let p = (p2 / 6.0).sqrt();
    let det_b = b11 * (b22 * b33 - a23 * a23) - a12 * (a12 * b33 - a23 * a13)
        + a13 * (a12 * a23 - b22 * a13);
    let r = (det_b / (2.0 * p * p * p)).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let l_max = q + 2.0 * p * phi.cos();
    let l_min = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    let l_mid = 3.0 * q - l_max - l_min;
    (l_min, l_mid, l_max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_nalgebra() {
        let mut s = 99u64;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
        };
        for _ in 0..500 {
            let a = [rnd(), rnd(), rnd(), rnd(), rnd(), rnd()];
            let m = nalgebra::Matrix3::new(a[0], a[3], a[4], a[3], a[1], a[5], a[4], a[5], a[2]);
            let mut ev: Vec<f64> = m.symmetric_eigenvalues().iter().copied().collect();
            ev.sort_by(f64::total_cmp);
            let (l0, l1, l2) = sym3_eigenvalues(a);
            assert!(
                (ev[0] - l0).abs() < 1e-10
                    && (ev[1] - l1).abs() < 1e-10
                    && (ev[2] - l2).abs() < 1e-10
            );
        }
        assert_eq!(
            sym3_eigenvalues([2.0, 2.0, 2.0, 0.0, 0.0, 0.0]),
            (2.0, 2.0, 2.0)
        );
    }
}
