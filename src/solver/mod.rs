//! Linear solvers and time integration.

mod cholesky;
mod newmark;

pub use cholesky::{CholeskyError, SparseCholesky};
pub use newmark::{Newmark, NewmarkError, NewmarkState, Rayleigh};
