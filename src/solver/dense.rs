//! Dense matrix–vector products on column-major slices through faer's matmul,
//! which picks the machine's SIMD width at run time (the FMU is built for any
//! x86-64, so compile-time `target-cpu` flags are not an option). The reduced
//! fold's per-step work is these products.

use faer::{Accum, MatMut, MatRef, Par};

/// y ← A x for A (rows × x.len()) column-major.
pub fn mul(a: &[f64], rows: usize, x: &[f64], y: &mut [f64]) {
    let a = MatRef::from_column_major_slice(a, rows, x.len());
    let x = MatRef::from_column_major_slice(x, x.len(), 1);
    let y = MatMut::from_column_major_slice_mut(y, rows, 1);
    faer::linalg::matmul::matmul(y, Accum::Replace, a, x, 1.0, Par::Seq);
}

/// y ← y + Aᵀ x for A (x.len() × y.len()) column-major.
pub fn mul_transpose_add(a: &[f64], x: &[f64], y: &mut [f64]) {
    let (rows, cols) = (x.len(), y.len());
    let a = MatRef::from_column_major_slice(a, rows, cols);
    let x = MatRef::from_column_major_slice(x, rows, 1);
    let y = MatMut::from_column_major_slice_mut(y, cols, 1);
    faer::linalg::matmul::matmul(y, Accum::Add, a.transpose(), x, 1.0, Par::Seq);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_match_the_loops() {
        let (r, c) = (7, 5);
        let a: Vec<f64> = (0..r * c).map(|k| (k as f64 * 0.37).sin()).collect();
        let x: Vec<f64> = (0..c).map(|k| k as f64 - 2.0).collect();
        let mut y = vec![0.0; r];
        mul(&a, r, &x, &mut y);
        for i in 0..r {
            let e: f64 = (0..c).map(|j| a[j * r + i] * x[j]).sum();
            assert!((y[i] - e).abs() < 1e-14);
        }
        let z: Vec<f64> = (0..r).map(|k| 0.5 * k as f64).collect();
        let mut w = vec![1.0; c];
        mul_transpose_add(&a, &z, &mut w);
        for j in 0..c {
            let e: f64 = 1.0 + (0..r).map(|i| a[j * r + i] * z[i]).sum::<f64>();
            assert!((w[j] - e).abs() < 1e-13);
        }
    }
}
