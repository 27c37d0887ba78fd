//! Global stiffness K and consistent mass M of the fold meshes, triangles (2D,
//! plane strain) and tetrahedra (3D), on one shared pattern per mesh.

use super::{DofMap, SparsePattern, SymMatrix};
use crate::element::{tet4, tri3};
use crate::material::TransverselyIsotropic;
use crate::mesh::{TetMesh, TriMesh};
use nalgebra::SMatrix;

/// K and M of elements with `V` nodes and `N` DOFs each on one pattern, from
/// the element kernels `ke(e)` and `me(e)`.
fn stiffness_and_mass<const V: usize, const N: usize>(
    connectivity: &[[usize; V]],
    dofs: &DofMap,
    ke: impl FnMut(usize) -> SMatrix<f64, N, N>,
    me: impl FnMut(usize) -> SMatrix<f64, N, N>,
) -> (SymMatrix, SymMatrix) {
    let elems: Vec<[Option<usize>; N]> = connectivity
        .iter()
        .map(|c| dofs.element_eqs::<N>(c))
        .collect();
    let pattern = SparsePattern::new(dofs, &elems);
    (pattern.assemble(&elems, ke), pattern.assemble(&elems, me))
}

/// 2D: plane strain with thickness `length`; with `ap_term`, each layer adds the
/// anterior–posterior string stiffness G_z (π/L)² ∫NᵀN dA (Alipour et al. 2000).
pub fn tri_matrices(
    mesh: &TriMesh,
    dofs: &DofMap,
    materials: &[TransverselyIsotropic; 3],
    length: f64,
    ap_term: bool,
) -> (SymMatrix, SymMatrix) {
    let d: Vec<_> = materials.iter().map(|m| m.plane_strain()).collect();
    let coords = |e: usize| mesh.triangles[e].map(|n| mesh.nodes[n]);
    let ap = (std::f64::consts::PI / length).powi(2);
    stiffness_and_mass(
        &mesh.triangles,
        dofs,
        |e| {
            let l = mesh.layers[e] as usize;
            let p = coords(e);
            let mut ke = tri3::stiffness(&p, &d[l], length);
            if ap_term {
                ke += tri3::mass_shaped(&p, length) * (materials[l].g_z * ap);
            }
            ke
        },
        |e| tri3::mass_shaped(&coords(e), length) * materials[mesh.layers[e] as usize].rho,
    )
}

/// 2.5D section, three DOFs (U, V, W) per node, with the z-functions `z`
/// (diaphragm or clamped ends); see `tri3::section_stiffness`.
pub fn tri_section_matrices(
    mesh: &TriMesh,
    dofs: &DofMap,
    materials: &[TransverselyIsotropic; 3],
    z: &tri3::ZModes,
) -> (SymMatrix, SymMatrix) {
    let d: Vec<_> = materials.iter().map(|m| m.stiffness_3d()).collect();
    let coords = |e: usize| mesh.triangles[e].map(|n| mesh.nodes[n]);
    stiffness_and_mass(
        &mesh.triangles,
        dofs,
        |e| tri3::section_stiffness(&coords(e), &d[mesh.layers[e] as usize], z),
        |e| tri3::mass_shaped_3(&coords(e), z.mass_weight) * materials[mesh.layers[e] as usize].rho,
    )
}

/// 3D: Bᵀ D B V with the transversely isotropic D of each tetrahedron's layer.
pub fn tet_matrices(
    mesh: &TetMesh,
    dofs: &DofMap,
    materials: &[TransverselyIsotropic; 3],
) -> (SymMatrix, SymMatrix) {
    let d: Vec<_> = materials.iter().map(|m| m.stiffness_3d()).collect();
    let coords = |e: usize| mesh.tets[e].map(|n| mesh.nodes[n]);
    stiffness_and_mass(
        &mesh.tets,
        dofs,
        |e| tet4::stiffness(&coords(e), &d[mesh.layers[e] as usize]),
        |e| tet4::mass_shaped(&coords(e)) * materials[mesh.layers[e] as usize].rho,
    )
}
