//! Element matrices. Kernels take node coordinates and return small fixed-size
//! matrices; assembly scatters them.

pub mod tet4;
pub mod tri3;

use nalgebra::SMatrix;

/// The consistent-mass shape of linear simplices: entry ((a, i), (b, j)) is
/// f (1 + δ_ab) δ_ij for nodes a, b and components i, j (DOFs node-major), i.e.
/// ∫ N_a N_b = f (1 + δ_ab) with f = A/12 (triangle) or V/20 (tetrahedron).
pub fn simplex_mass<const N: usize>(per_node: usize, f: f64) -> SMatrix<f64, N, N> {
    SMatrix::from_fn(|r, c| {
        if r % per_node != c % per_node {
            0.0
        } else if r / per_node == c / per_node {
            2.0 * f
        } else {
            f
        }
    })
}
