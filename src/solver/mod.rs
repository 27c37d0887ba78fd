//! Linear solvers and time integration.

mod cholesky;
mod modal;
mod newmark;

pub use cholesky::{CholeskyError, SparseCholesky};
pub use modal::{
    backward_error, dense_modes, lanczos_modes, lowest_modes, ModalError, Modes, DENSE_LIMIT,
};
pub use newmark::{Newmark, NewmarkError, NewmarkState, Rayleigh};
