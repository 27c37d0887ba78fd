//! The tetrahedral fold mesh without supports, and the patch test in 3D.
//! * Free–free: exactly six zero-frequency (rigid-body) modes, then elastic ones
//!   (dense path, and the sparse path with a negative shift since K is singular).
//! * Patch test (residual form): a linear displacement field gives a constant
//!   stress, so K q vanishes at every interior node of a one-material mesh.

use vocalfold::assembly::{tet_matrices, DofMap, FoldMatrices};
use vocalfold::geometry::LayerProfile;
use vocalfold::mesh::{extrude, mesh_section};
use vocalfold::model::{Parameters, LEFT};
use vocalfold::solver::{dense_modes, lanczos_modes};

fn free_fold() -> (vocalfold::mesh::TetMesh, DofMap) {
    let section = mesh_section(&LayerProfile::default_profile(), 1.2e-3).unwrap();
    let mesh = extrude(&section, 0.014, 4);
    let dofs = DofMap::new(mesh.nodes.len(), 3, &[]);
    (mesh, dofs)
}

#[test]
fn an_unconstrained_fold_has_exactly_six_rigid_body_modes() {
    let (mesh, dofs) = free_fold();
    let p = Parameters::default();
    let FoldMatrices { k, m, .. } = tet_matrices(&mesh, &dofs, &p.region_materials(LEFT));
    let dense = dense_modes(&k, &m, 8).unwrap();
    let f = dense.frequencies_hz();
    eprintln!("free-free: {f:.4?} Hz ({} DOFs)", k.n());
    let elastic = dense.eigenvalues[6];
    assert!(elastic > 0.0);
    for l in &dense.eigenvalues[..6] {
        assert!(
            l.abs() < 1e-8 * elastic,
            "λ = {l} is not zero against the first elastic λ = {elastic}"
        );
    }
    assert!(dense.eigenvalues[7] >= elastic);
    // Sparse: shift-invert about σ < 0 (K − σM is positive definite).
    let sparse = lanczos_modes(&k, &m, 8, -0.01 * elastic).unwrap();
    for (i, (d, s)) in dense
        .eigenvalues
        .iter()
        .zip(&sparse.eigenvalues)
        .enumerate()
    {
        assert!(
            (d - s).abs() < 1e-8 * elastic,
            "mode {i}: dense {d} vs sparse {s}"
        );
    }
}

#[test]
fn linear_fields_are_in_equilibrium_at_interior_nodes() {
    let (mesh, dofs) = free_fold();
    let p = Parameters::default();
    let one = [p.material(LEFT, 0); 4]; // one material: a linear field is in equilibrium
    let k = tet_matrices(&mesh, &dofs, &one).k;
    // Interior: not on z = 0, z = L, nor on the section's boundary loop.
    let section = mesh_section(&LayerProfile::default_profile(), 1.2e-3).unwrap();
    let on_loop: std::collections::HashSet<usize> = vocalfold::modal::boundary_loop(&section)
        .into_iter()
        .collect();
    let interior: Vec<usize> = (0..mesh.nodes.len())
        .filter(|&n| {
            let (level, s) = (n / mesh.per_level, n % mesh.per_level);
            level > 0 && level + 1 < mesh.levels && !on_loop.contains(&s)
        })
        .collect();
    assert!(interior.len() > 50);
    let g = [
        [1e-3, -2e-3, 0.5e-3],
        [0.7e-3, 1.5e-3, -1e-3],
        [2e-3, 0.3e-3, -0.4e-3],
    ];
    let q: Vec<f64> = mesh
        .nodes
        .iter()
        .flat_map(|x| (0..3).map(move |i| (0..3).map(|j| g[i][j] * x[j]).sum::<f64>()))
        .collect();
    let mut f = vec![0.0; q.len()];
    k.mul_add(&q, 1.0, &mut f);
    let scale = f.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let worst = interior
        .iter()
        .flat_map(|&n| (0..3).map(move |c| 3 * n + c))
        .fold(0.0f64, |a, i| a.max(f[i].abs()));
    assert!(
        worst < 1e-10 * scale,
        "interior residual {worst:e} against {scale:e}"
    );
}
