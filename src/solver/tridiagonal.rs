//! Eigenvalues of a symmetric tridiagonal matrix by the implicit QL method with
//! Wilkinson shifts (Bowdler, Martin, Reinsch & Wilkinson 1968, the EISPACK
//! tql2 procedure; Golub & Van Loan, Matrix Computations, §8.3), with only the
//! asked rows of the eigenvector matrix accumulated.
//!
//! Why: the Lanczos convergence test needs the eigenvalues of the Krylov
//! space's tridiagonal T and the last component of each eigenvector. A dense
//! eigensolver first reduces T to tridiagonal form (which it already is) and
//! accumulates every eigenvector, O(s³) per test; here the rotations update one
//! row, O(s²), for a 400-mode 3D basis (s up to 1,200) the difference between
//! minutes and a fraction of a second over all tests.

/// The eigenvalues of T = tridiag(off, diag, off) (`off.len() + 1 == diag.len()`,
/// unordered) and, for each index r in `rows`, row r of the orthonormal
/// eigenvector matrix Z (T = Z Λ Zᵀ): `z[k][j]` is component `rows[k]` of the
/// eigenvector of eigenvalue j. None if an eigenvalue takes more than 60 QL
/// sweeps (never seen for a symmetric tridiagonal; the iteration converges
/// cubically).
pub fn tridiagonal_eigen(
    diag: &[f64],
    off: &[f64],
    rows: &[usize],
) -> Option<(Vec<f64>, Vec<Vec<f64>>)> {
    let n = diag.len();
    assert!(n == 0 || off.len() + 1 == n, "off-diagonal of length n − 1");
    let mut d = diag.to_vec();
    // e[i] couples i and i + 1; e[n − 1] = 0 is the sentinel of the split test.
    let mut e: Vec<f64> = off.iter().copied().chain(std::iter::once(0.0)).collect();
    let mut z: Vec<Vec<f64>> = rows
        .iter()
        .map(|&r| (0..n).map(|j| if j == r { 1.0 } else { 0.0 }).collect())
        .collect();
    for l in 0..n {
        let mut sweeps = 0;
        loop {
            // The first negligible off-diagonal at or below l splits T there.
            let mut m = l;
            while m + 1 < n {
                let dd = d[m].abs() + d[m + 1].abs();
                if e[m].abs() <= f64::EPSILON * dd {
                    break;
                }
                m += 1;
            }
            if m == l {
                break; // d[l] is an eigenvalue
            }
            sweeps += 1;
            if sweeps > 60 {
                return None;
            }
            // Wilkinson shift from the leading 2 × 2 block.
            let mut g = (d[l + 1] - d[l]) / (2.0 * e[l]);
            let mut r = g.hypot(1.0);
            g = d[m] - d[l] + e[l] / (g + r.copysign(g));
            let (mut s, mut c, mut p) = (1.0, 1.0, 0.0);
            let mut deflated = false;
            // Chase the bulge from m − 1 up to l with Givens rotations.
            for i in (l..m).rev() {
                let f = s * e[i];
                let b = c * e[i];
                r = f.hypot(g);
                e[i + 1] = r;
                if r == 0.0 {
                    // Underflow: T splits at i + 1; restart the sweep there.
                    d[i + 1] -= p;
                    e[m] = 0.0;
                    deflated = true;
                    break;
                }
                s = f / r;
                c = g / r;
                g = d[i + 1] - p;
                r = (d[i] - g) * s + 2.0 * c * b;
                p = s * r;
                d[i + 1] = g + p;
                g = c * r - b;
                for row in z.iter_mut() {
                    let t = row[i + 1];
                    row[i + 1] = s * row[i] + c * t;
                    row[i] = c * row[i] - s * t;
                }
            }
            if deflated {
                continue;
            }
            d[l] -= p;
            e[l] = g;
            e[m] = 0.0;
        }
    }
    Some((d, z))
}

/// T = tridiag(off, diag, off) as a dense matrix.
pub(super) fn dense_tridiagonal(diag: &[f64], off: &[f64]) -> nalgebra::DMatrix<f64> {
    let n = diag.len();
    nalgebra::DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            diag[i]
        } else if i + 1 == j {
            off[i]
        } else if j + 1 == i {
            off[j]
        } else {
            0.0
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    /// Random tridiagonals (and one with a zero coupling and a repeated
    /// eigenvalue): every returned pair satisfies T z = λ z to round-off, Z is
    /// orthogonal, the eigenvalues are those of a dense solver, and asking for
    /// one row gives that row of the full Z.
    #[test]
    fn eigenpairs_of_tridiagonals_are_exact_and_one_row_is_the_full_row() {
        let mut seed = 7u64;
        let mut cases: Vec<(Vec<f64>, Vec<f64>)> = [1usize, 2, 5, 40, 150]
            .iter()
            .map(|&n| {
                let d = (0..n).map(|_| lcg(&mut seed) * 10.0).collect();
                let e = (0..n - 1).map(|_| lcg(&mut seed)).collect();
                (d, e)
            })
            .collect();
        cases.push((vec![2.0, 2.0, 1.0, 3.0], vec![0.0, 0.5, 0.0])); // splits, λ = 2 twice
        for (d, e) in cases {
            let n = d.len();
            let all: Vec<usize> = (0..n).collect();
            let (lam, z) = tridiagonal_eigen(&d, &e, &all).unwrap();
            let t = dense_tridiagonal(&d, &e);
            let zm = DMatrix::from_fn(n, n, |i, j| z[i][j]);
            let scale = t.norm().max(1.0);
            assert!((&zm.transpose() * &zm - DMatrix::identity(n, n)).norm() < 1e-13 * n as f64);
            for (j, &l) in lam.iter().enumerate() {
                let v = zm.column(j);
                assert!((&t * v - v * l).norm() < 1e-13 * scale * n as f64);
            }
            let mut ours = lam.clone();
            ours.sort_by(f64::total_cmp);
            let mut theirs: Vec<f64> = t.symmetric_eigen().eigenvalues.iter().copied().collect();
            theirs.sort_by(f64::total_cmp);
            for (a, b) in ours.iter().zip(&theirs) {
                assert!((a - b).abs() < 1e-12 * scale, "{a} vs {b}");
            }
            let (lam1, z1) = tridiagonal_eigen(&d, &e, &[n - 1]).unwrap();
            assert_eq!(lam1, lam, "the eigenvalues do not depend on the rows asked");
            assert_eq!(z1[0], z[n - 1]);
        }
    }
}
