//! Linear solvers and time integration.

mod cholesky;
pub mod dense;
mod modal;
mod modal_newmark;
mod newmark;
mod ordering;
mod tridiagonal;

pub use cholesky::{CholeskyError, SparseCholesky};
pub use modal::{
    backward_error, dense_modes, lanczos_modes, lanczos_modes_ordered, lowest_modes,
    lowest_modes_ordered, ModalError, Modes, DENSE_LIMIT,
};
pub use modal_newmark::ModalNewmark;
pub use newmark::{Newmark, NewmarkError, NewmarkState, Rayleigh};
pub use ordering::nested_dissection;
