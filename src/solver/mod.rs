//! Linear solvers and time integration.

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
pub fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| x.to_bits() == y.to_bits() && !x.is_nan())
}
