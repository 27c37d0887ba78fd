//! Global stiffness K and consistent mass M of the fold meshes, triangles (2D,
//! plane strain) and tetrahedra (3D), on one shared pattern per mesh.

use super::{DofMap, SparsePattern, SymMatrix};
use crate::element::{tet4, tri3};
use crate::material::TransverselyIsotropic;
use crate::mesh::{TetMesh, TriMesh};

/// 2D: plane strain with thickness `length`; with `ap_term`, each layer adds the
/// anterior–posterior string stiffness G_z (π/L)² ∫NᵀN dA (Alipour et al. 2000).
pub fn tri_matrices(
    mesh: &TriMesh,
    dofs: &DofMap,
    materials: &[TransverselyIsotropic; 3],
    length: f64,
    ap_term: bool,
) -> (SymMatrix, SymMatrix) {
    let elems: Vec<[Option<usize>; 6]> = mesh
        .triangles
        .iter()
        .map(|t| dofs.element_eqs::<6>(t))
        .collect();
    let pattern = SparsePattern::new(dofs, &elems);
    let d: Vec<_> = materials.iter().map(|m| m.plane_strain()).collect();
    let coords = |e: usize| mesh.triangles[e].map(|n| mesh.nodes[n]);
    let ap = (std::f64::consts::PI / length).powi(2);
    let k = pattern.assemble(&elems, |e| {
        let l = mesh.layers[e] as usize;
        let p = coords(e);
        let mut ke = tri3::stiffness(&p, &d[l], length);
        if ap_term {
            ke += tri3::mass_shaped(&p, length) * (materials[l].g_z * ap);
        }
        ke
    });
    let m = pattern.assemble(&elems, |e| {
        tri3::mass_shaped(&coords(e), length) * materials[mesh.layers[e] as usize].rho
    });
    (k, m)
}

/// 2.5D section, three DOFs (U, V, W) per node, with the z-functions `z`
/// (diaphragm or clamped ends); see `tri3::section_stiffness`.
pub fn tri_section_matrices(
    mesh: &TriMesh,
    dofs: &DofMap,
    materials: &[TransverselyIsotropic; 3],
    z: &tri3::ZModes,
) -> (SymMatrix, SymMatrix) {
    let elems: Vec<[Option<usize>; 9]> = mesh
        .triangles
        .iter()
        .map(|t| dofs.element_eqs::<9>(t))
        .collect();
    let pattern = SparsePattern::new(dofs, &elems);
    let d: Vec<_> = materials.iter().map(|m| m.stiffness_3d()).collect();
    let coords = |e: usize| mesh.triangles[e].map(|n| mesh.nodes[n]);
    let k = pattern.assemble(&elems, |e| {
        tri3::section_stiffness(&coords(e), &d[mesh.layers[e] as usize], z)
    });
    let m = pattern.assemble(&elems, |e| {
        tri3::mass_shaped_3(&coords(e), z.mass_weight) * materials[mesh.layers[e] as usize].rho
    });
    (k, m)
}

/// 3D: Bᵀ D B V with the transversely isotropic D of each tetrahedron's layer.
pub fn tet_matrices(
    mesh: &TetMesh,
    dofs: &DofMap,
    materials: &[TransverselyIsotropic; 3],
) -> (SymMatrix, SymMatrix) {
    let elems: Vec<[Option<usize>; 12]> = mesh
        .tets
        .iter()
        .map(|t| dofs.element_eqs::<12>(t))
        .collect();
    let pattern = SparsePattern::new(dofs, &elems);
    let d: Vec<_> = materials.iter().map(|m| m.stiffness_3d()).collect();
    let coords = |e: usize| mesh.tets[e].map(|n| mesh.nodes[n]);
    let k = pattern.assemble(&elems, |e| {
        tet4::stiffness(&coords(e), &d[mesh.layers[e] as usize])
    });
    let m = pattern.assemble(&elems, |e| {
        tet4::mass_shaped(&coords(e)) * materials[mesh.layers[e] as usize].rho
    });
    (k, m)
}
