//! nalgebra's dense eigensolvers with a bound on their iterations. Its own
//! `SymmetricEigen::new` and `complex_eigenvalues` iterate without one, and a matrix
//! holding a NaN never converges: an analysis would hang instead of failing. Same
//! tolerance as nalgebra's defaults (f64::EPSILON), so the same bits.

use nalgebra::{Complex, DMatrix, DVector, Dyn, SymmetricEigen};

/// QR sweeps allowed per eigenvalue (the implicit shifts need two to four).
const ITERATIONS_PER_EIGENVALUE: usize = 100;

fn finite(m: &DMatrix<f64>) -> Result<(), String> {
    if m.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err("the matrix is not finite".into())
    }
}

/// The symmetric eigendecomposition of `m`, or why there is none.
pub fn symmetric_eigen(m: DMatrix<f64>) -> Result<SymmetricEigen<f64, Dyn>, String> {
    finite(&m)?;
    let bound = ITERATIONS_PER_EIGENVALUE * m.nrows().max(1);
    SymmetricEigen::try_new(m, f64::EPSILON, bound)
        .ok_or_else(|| "the eigenvalues did not converge".into())
}

/// The (complex) eigenvalues of the general square matrix `a`, or why there are none.
pub fn complex_eigenvalues(a: DMatrix<f64>) -> Result<DVector<Complex<f64>>, String> {
    finite(&a)?;
    let bound = ITERATIONS_PER_EIGENVALUE * a.nrows().max(1);
    nalgebra::linalg::Schur::try_new(a, f64::EPSILON, bound)
        .map(|s| s.complex_eigenvalues())
        .ok_or_else(|| "the eigenvalues did not converge".into())
}
