//! Linear solvers and time integration.

pub mod bounded_eigen;
mod cholesky;
pub mod dense;
mod modal;
mod modal_newmark;
mod nearby_modes;
mod newmark;
mod ordering;
mod tridiagonal;

pub use cholesky::{CholeskyError, SparseCholesky};
pub use modal::{
    backward_error, dense_modes, lanczos_modes, lanczos_modes_kept, lanczos_modes_ordered,
    lowest_modes, lowest_modes_ordered, KeptLanczos, ModalError, Modes, DENSE_LIMIT,
};
pub use modal_newmark::ModalNewmark;
pub use nearby_modes::nearby_modes;
pub use newmark::{Newmark, NewmarkError, NewmarkState, Rayleigh};
pub use ordering::nested_dissection;

/// The same values bit for bit (−0 and +0 differ, a NaN equals nothing): the two
/// folds of a symmetric pair in mirror-symmetric motion, whose work is then done once.
/// Sixteen values at a time, branch-free inside (the bits' XOR, OR-ed; a NaN by its
/// bits), so that the compiler vectorises it: it runs on the states and surfaces of
/// every step.
pub fn same_bits(a: &[f64], b: &[f64]) -> bool {
    const ABS: u64 = !(1 << 63);
    const INF: u64 = 0x7ff0_0000_0000_0000;
    a.len() == b.len()
        && a.chunks(16).zip(b.chunks(16)).all(|(p, q)| {
            let (mut diff, mut nan) = (0u64, false);
            for (x, y) in p.iter().zip(q) {
                diff |= x.to_bits() ^ y.to_bits();
                nan |= (x.to_bits() & ABS) > INF;
            }
            diff == 0 && !nan
        })
}

/// Whether every value is finite, eight at a time (as `same_bits`).
pub fn all_finite(a: &[f64]) -> bool {
    a.chunks(8)
        .all(|p| p.iter().fold(true, |ok, x| ok & x.is_finite()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_bits_tells_every_difference_a_signed_zero_and_a_nan() {
        for n in [0usize, 1, 7, 16, 17, 40] {
            let a: Vec<f64> = (0..n).map(|k| (k as f64 * 0.3).sin()).collect();
            assert!(same_bits(&a, &a.clone()));
            for k in 0..n {
                let mut b = a.clone();
                b[k] = f64::from_bits(b[k].to_bits() ^ 1); // one ulp
                assert!(!same_bits(&a, &b), "n {n}, k {k}");
                let mut z = a.clone();
                z[k] = f64::NAN;
                assert!(!same_bits(&z, &z.clone()), "a NaN equals nothing");
            }
        }
        assert!(!same_bits(&[0.0], &[-0.0]));
        assert!(!same_bits(&[1.0], &[1.0, 2.0]));
        assert!(same_bits(&[f64::INFINITY], &[f64::INFINITY]));
        assert!(all_finite(&[1.0; 20]) && !all_finite(&[1.0, f64::INFINITY]));
    }
}
