//! Global sparse assembly: the DOF numbering with fixed DOFs eliminated, the
//! sparsity pattern built once, then values summed into it.

mod dof_map;
mod fold_matrices;
mod pattern;
mod tie;

pub use dof_map::DofMap;
pub use fold_matrices::{
    tet_matrices, tet_region_stiffness, tri_matrices, tri_section_matrices, FoldMatrices,
    RegionMaterials,
};
pub use pattern::{SparsePattern, SymMatrix};
pub use tie::{condense_ties, tet_matrices_tied};
