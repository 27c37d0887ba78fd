//! Global sparse assembly: the DOF numbering with fixed DOFs eliminated, the
//! sparsity pattern built once, then values summed into it.

mod dof_map;
mod pattern;

pub use dof_map::DofMap;
pub use pattern::{SparsePattern, SymMatrix};
