//! Patch test on the real section mesh (Irons' test, residual form): for a
//! linear displacement field the constant-strain triangles carry a constant
//! stress, so the assembled internal forces K q vanish at every interior node;
//! rigid-body motions give no force at all.

use std::collections::HashMap;
use vocalfold::assembly::{tri_matrices, DofMap};
use vocalfold::geometry::LayerProfile;
use vocalfold::mesh::mesh_section;
use vocalfold::model::{Parameters, LEFT};

#[test]
fn linear_fields_are_in_equilibrium_at_interior_nodes() {
    let profile = LayerProfile::default_profile();
    let mesh = mesh_section(&profile, 3e-4).unwrap();
    let dofs = DofMap::new(mesh.nodes.len(), 2, &[]); // unconstrained
    let defaults = Parameters::default();
    let mats = [0, 1, 2].map(|layer| defaults.material(LEFT, layer));
    // One material for a single-material patch: a linear field is only in equilibrium
    // across an interface when the stress is continuous, i.e. the same material.
    let one = [mats[0]; 4];
    let k = tri_matrices(&mesh, &dofs, &one, 0.014, 0.014, false).k;

    // Boundary nodes: those on an edge used by one triangle only.
    let mut edges: HashMap<(usize, usize), usize> = HashMap::new();
    for t in &mesh.triangles {
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            *edges.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut boundary = vec![false; mesh.nodes.len()];
    for ((a, b), count) in edges {
        if count == 1 {
            boundary[a] = true;
            boundary[b] = true;
        }
    }
    let interior: Vec<usize> = (0..mesh.nodes.len()).filter(|&n| !boundary[n]).collect();
    assert!(interior.len() > 100);

    let fields: [(&str, [f64; 4]); 4] = [
        ("stretch x", [1e-3, 0.0, 0.0, 0.0]),
        ("stretch y", [0.0, 0.0, 0.0, 1e-3]),
        ("shear", [0.0, 1e-3, 1e-3, 0.0]),
        ("general", [2e-3, -1e-3, 0.5e-3, 1.5e-3]),
    ];
    for (name, [a, b, c, d]) in fields {
        let q: Vec<f64> = mesh
            .nodes
            .iter()
            .flat_map(|&[x, y]| [a * x + b * y, c * x + d * y])
            .collect();
        let mut f = vec![0.0; q.len()];
        k.mul_add(&q, 1.0, &mut f);
        let scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = interior
            .iter()
            .flat_map(|&n| [f[2 * n], f[2 * n + 1]])
            .fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(scale > 0.0);
        assert!(
            worst < 1e-10 * scale,
            "{name}: interior residual {worst:e} against boundary forces {scale:e}"
        );
    }
    // Rigid motions: translations and an infinitesimal rotation give no force anywhere.
    for rigid in [[1e-4, 0.0, 0.0], [0.0, 1e-4, 0.0], [0.0, 0.0, 1e-2]] {
        let q: Vec<f64> = mesh
            .nodes
            .iter()
            .flat_map(|&[x, y]| [rigid[0] - rigid[2] * y, rigid[1] + rigid[2] * x])
            .collect();
        let mut f = vec![0.0; q.len()];
        k.mul_add(&q, 1.0, &mut f);
        let worst = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            worst < 1e-12 * k.values().iter().fold(0.0f64, |m, v| m.max(v.abs())) * 1e-2,
            "rigid {rigid:?}: {worst:e}"
        );
    }
}
