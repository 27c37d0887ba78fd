//! Global stiffness K, consistent mass M and the fibre-stress (geometric)
//! stiffness per layer of the fold meshes, triangles (2D, plane strain and 2.5D
//! sections) and tetrahedra (3D), on one shared pattern per mesh.

use super::{DofMap, SparsePattern, SymMatrix};
use crate::element::{tet4, tri3};
use crate::material::TransverselyIsotropic;
use crate::mesh::{Layer, TetMesh, TriMesh};
use nalgebra::SMatrix;

/// The material of each region, indexed by `Layer as usize` (cover, ligament,
/// body, polyp).
pub type RegionMaterials = [TransverselyIsotropic; Layer::COUNT];

/// The matrices of one fold on one pattern. A longitudinal prestress σ_l in
/// layer l adds σ_l G_l to the stiffness (`stiffness_with_prestress`).
#[derive(Debug, Clone)]
pub struct FoldMatrices {
    /// Elastic stiffness K [N/m].
    pub k: SymMatrix,
    /// Consistent mass M [kg].
    pub m: SymMatrix,
    /// Fibre-stress stiffness per unit stress of the cover, ligament and body
    /// layers, ∫ σ_zz ∂uᵀ/∂z ∂u/∂z dV / σ_zz [m³ … per Pa]: K_σ = Σ σ_l G_l.
    pub fibre: [SymMatrix; 3],
}

impl FoldMatrices {
    /// K + Σ σ_l G_l for the layer fibre stresses `sigma` [Pa].
    pub fn stiffness_with_prestress(&self, sigma: &[f64; 3]) -> SymMatrix {
        SymMatrix::combine(&[
            (1.0, &self.k),
            (sigma[0], &self.fibre[0]),
            (sigma[1], &self.fibre[1]),
            (sigma[2], &self.fibre[2]),
        ])
    }
}

/// K, M and the per-layer fibre matrices of elements with `V` nodes and `N`
/// DOFs each, from the element kernels, all on one pattern.
fn assemble_fold<const V: usize, const N: usize>(
    connectivity: &[[usize; V]],
    layers: &[Layer],
    dofs: &DofMap,
    ke: impl FnMut(usize) -> SMatrix<f64, N, N>,
    me: impl FnMut(usize) -> SMatrix<f64, N, N>,
    ge: impl Fn(usize) -> SMatrix<f64, N, N>,
) -> FoldMatrices {
    let elems: Vec<[Option<usize>; N]> = connectivity
        .iter()
        .map(|c| dofs.element_eqs::<N>(c))
        .collect();
    let pattern = SparsePattern::new(dofs, &elems);
    let fibre = [Layer::Cover, Layer::Ligament, Layer::Body].map(|l| {
        pattern.assemble(&elems, |e| {
            if layers[e] == l {
                ge(e)
            } else {
                SMatrix::zeros()
            }
        })
    });
    FoldMatrices {
        k: pattern.assemble(&elems, ke),
        m: pattern.assemble(&elems, me),
        fibre,
    }
}

/// 2D: plane strain with thickness `thickness`; with `ap_term`, each layer adds
/// the anterior–posterior string stiffness G_z (π/L)² ∫NᵀN dA (Alipour et al.
/// 2000). The section stands for a fold of length `length` whose motion is
/// ∝ sin(πz/L): its fibre matrices are (π/L)² ∫NᵀN dA × thickness.
pub fn tri_matrices(
    mesh: &TriMesh,
    dofs: &DofMap,
    materials: &RegionMaterials,
    length: f64,
    thickness: f64,
    ap_term: bool,
) -> FoldMatrices {
    let d: Vec<_> = materials.iter().map(|m| m.plane_strain()).collect();
    let coords = |e: usize| mesh.triangles[e].map(|n| mesh.nodes[n]);
    let ap = (std::f64::consts::PI / length).powi(2);
    assemble_fold(
        &mesh.triangles,
        &mesh.layers,
        dofs,
        |e| {
            let l = mesh.layers[e] as usize;
            let p = coords(e);
            let mut ke = tri3::stiffness(&p, &d[l], thickness);
            if ap_term {
                ke += tri3::mass_shaped(&p, thickness) * (materials[l].g_z * ap);
            }
            ke
        },
        |e| tri3::mass_shaped(&coords(e), thickness) * materials[mesh.layers[e] as usize].rho,
        |e| tri3::mass_shaped(&coords(e), thickness) * ap,
    )
}

/// 2.5D section, three DOFs (U, V, W) per node, with the z-functions `z`
/// (diaphragm or clamped ends); see `tri3::section_stiffness`.
pub fn tri_section_matrices(
    mesh: &TriMesh,
    dofs: &DofMap,
    materials: &RegionMaterials,
    z: &tri3::ZModes,
) -> FoldMatrices {
    let d: Vec<_> = materials.iter().map(|m| m.stiffness_3d()).collect();
    let coords = |e: usize| mesh.triangles[e].map(|n| mesh.nodes[n]);
    let w = z.fibre_weights();
    assemble_fold(
        &mesh.triangles,
        &mesh.layers,
        dofs,
        |e| tri3::section_stiffness(&coords(e), &d[mesh.layers[e] as usize], z),
        |e| tri3::mass_shaped_3(&coords(e), z.mass_weight) * materials[mesh.layers[e] as usize].rho,
        |e| tri3::fibre_shaped::<9>(&coords(e), &w),
    )
}

/// 3D: Bᵀ D B V with the transversely isotropic D of each tetrahedron's layer.
pub fn tet_matrices(mesh: &TetMesh, dofs: &DofMap, materials: &RegionMaterials) -> FoldMatrices {
    let d: Vec<_> = materials.iter().map(|m| m.stiffness_3d()).collect();
    let coords = |e: usize| mesh.tets[e].map(|n| mesh.nodes[n]);
    assemble_fold(
        &mesh.tets,
        &mesh.layers,
        dofs,
        |e| tet4::stiffness(&coords(e), &d[mesh.layers[e] as usize]),
        |e| tet4::mass_shaped(&coords(e)) * materials[mesh.layers[e] as usize].rho,
        |e| tet4::fibre_shaped(&coords(e)),
    )
}

/// 3D: the stiffness of the elements of `region` alone, made of `material`, on
/// the pattern of the whole mesh (`tet_matrices`'s): a region's share of K, so
/// that a sweep of its modulus adds multiples of it instead of assembling again
/// (K is linear in an isotropic region's E at fixed ν).
pub fn tet_region_stiffness(
    mesh: &TetMesh,
    dofs: &DofMap,
    material: &TransverselyIsotropic,
    region: Layer,
) -> SymMatrix {
    let d = material.stiffness_3d();
    let elems: Vec<[Option<usize>; 12]> = mesh
        .tets
        .iter()
        .map(|c| dofs.element_eqs::<12>(c))
        .collect();
    let pattern = SparsePattern::new(dofs, &elems);
    pattern.assemble(&elems, |e| {
        if mesh.layers[e] == region {
            tet4::stiffness(&mesh.tets[e].map(|n| mesh.nodes[n]), &d)
        } else {
            SMatrix::zeros()
        }
    })
}
