//! Meshing the polyp onto a fold's mesh. The polyp is laid on the medial
//! surface along −y (see `geometry::polyp`): every medial node of height h > 0
//! gets a column of `layers` new nodes at h·k/layers toward the midline, and
//! each medial-surface element (segment in 2D, triangle in 3D) under the polyp
//! is stacked into triangles or prisms → tetrahedra between those columns.
//! Nodes of height 0 are shared by all layers, so the stacks close on the
//! footprint's rim; the degenerate elements that leaves are dropped. The polyp
//! elements share the fold's surface nodes and faces (conforming; no element
//! straddles the boundary), carry their own region tag, and the wetted
//! (medial) node lists move to the polyp's outer surface.

use super::{Layer, TetMesh, TriMesh};
use std::collections::HashMap;

/// Node columns: for each surface node, its nodes at layers 0..=layers (0 = itself).
fn columns(
    surface: &[usize],
    height: impl Fn(usize) -> f64,
    layers: usize,
    push: &mut impl FnMut(usize, f64) -> usize,
) -> HashMap<usize, Vec<usize>> {
    surface
        .iter()
        .map(|&n| {
            let h = height(n);
            let col = (0..=layers)
                .map(|k| {
                    if k == 0 || h <= 0.0 {
                        n
                    } else {
                        push(n, h * k as f64 / layers as f64)
                    }
                })
                .collect();
            (n, col)
        })
        .collect()
}

/// Adds the 2D polyp of height `height(x)` [m] to a section mesh, in `layers`
/// rows. Returns the number of polyp triangles.
pub fn attach_polyp_section(
    mesh: &mut TriMesh,
    height: impl Fn(f64) -> f64,
    layers: usize,
) -> usize {
    let layers = layers.max(1);
    let surface = mesh.medial_nodes.clone();
    let nodes = &mut mesh.nodes;
    let heights: Vec<f64> = surface.iter().map(|&n| height(nodes[n][0])).collect();
    let h_of: HashMap<usize, f64> = surface.iter().copied().zip(heights).collect();
    let mut push = |n: usize, dh: f64| {
        let p = nodes[n];
        nodes.push([p[0], p[1] - dh]);
        nodes.len() - 1
    };
    let col = columns(&surface, |n| h_of[&n], layers, &mut push);
    let before = mesh.triangles.len();
    for w in surface.windows(2) {
        let (ci, cj) = (&col[&w[0]], &col[&w[1]]);
        if ci[layers] == w[0] && cj[layers] == w[1] {
            continue; // no polyp over this segment
        }
        for k in 0..layers {
            let quad = [ci[k], cj[k], cj[k + 1], ci[k + 1]];
            for tri in [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]] {
                if tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] {
                    continue;
                }
                let mut t = tri;
                let [a, b, c] = t.map(|i| mesh.nodes[i]);
                if super::twice_signed_area(a, b, c) < 0.0 {
                    t.swap(1, 2);
                }
                mesh.triangles.push(t);
                mesh.layers.push(Layer::Polyp);
            }
        }
    }
    mesh.medial_nodes = surface.iter().map(|n| col[n][layers]).collect();
    mesh.triangles.len() - before
}

/// Adds the 3D polyp of height `height(x, z)` [m] to a tetrahedral fold, in
/// `layers` layers of prisms, each split into three tetrahedra by the same
/// vertex-index rule as the extrusion (so neighbouring stacks share their side
/// faces). Polyp nodes over a fixed surface node (the footprint cut by a wall)
/// are fixed too. Returns the number of polyp tetrahedra.
pub fn attach_polyp_3d(
    mesh: &mut TetMesh,
    height: impl Fn(f64, f64) -> f64,
    layers: usize,
) -> usize {
    let layers = layers.max(1);
    let surface: Vec<usize> = mesh.medial.iter().flatten().copied().collect();
    let wetted = wetted_faces(mesh);

    let fixed: std::collections::HashSet<usize> = mesh.fixed_nodes.iter().copied().collect();
    let nodes = &mut mesh.nodes;
    let h_of: HashMap<usize, f64> = surface
        .iter()
        .map(|&n| (n, height(nodes[n][0], nodes[n][2])))
        .collect();
    let mut new_fixed = Vec::new();
    let mut push = |n: usize, dh: f64| {
        let p = nodes[n];
        nodes.push([p[0], p[1] - dh, p[2]]);
        if fixed.contains(&n) {
            new_fixed.push(nodes.len() - 1);
        }
        nodes.len() - 1
    };
    let col = columns(&surface, |n| h_of[&n], layers, &mut push);
    mesh.fixed_nodes.extend(new_fixed);
    mesh.fixed_nodes.sort_unstable();

    let before = mesh.tets.len();
    for f in &wetted {
        // f is sorted by node index: the vertex-index rule.
        let [a, b, c] = f.map(|n| &col[&n]);
        if a[layers] == f[0] && b[layers] == f[1] && c[layers] == f[2] {
            continue;
        }
        stack_prism(mesh, [a, b, c], layers);
    }
    for level in &mut mesh.medial {
        for n in level.iter_mut() {
            *n = col[n][layers];
        }
    }
    mesh.tets.len() - before
}

/// The fold's boundary faces on the medial surface (node indices sorted).
pub(super) fn wetted_faces(mesh: &TetMesh) -> Vec<[usize; 3]> {
    let on_surface: std::collections::HashSet<usize> =
        mesh.medial.iter().flatten().copied().collect();
    let mut faces: HashMap<[usize; 3], usize> = HashMap::new();
    for t in &mesh.tets {
        for skip in 0..4 {
            let mut f = [0; 3];
            let mut j = 0;
            for (i, &n) in t.iter().enumerate() {
                if i != skip {
                    f[j] = n;
                    j += 1;
                }
            }
            f.sort_unstable();
            *faces.entry(f).or_default() += 1;
        }
    }
    let mut wetted: Vec<[usize; 3]> = faces
        .into_iter()
        .filter(|(f, count)| *count == 1 && f.iter().all(|n| on_surface.contains(n)))
        .map(|(f, _)| f)
        .collect();
    wetted.sort_unstable();
    wetted
}

/// Stacks the prisms between the node columns `a`, `b`, `c` (layer 0 = the
/// base face, whose nodes are in increasing index order: the extrusion's
/// vertex-index rule, so that neighbouring stacks share their side faces), each
/// split into three tetrahedra; degenerate ones (over the rim) are dropped.
pub(super) fn stack_prism(mesh: &mut TetMesh, [a, b, c]: [&Vec<usize>; 3], layers: usize) {
    for k in 0..layers {
        let (a0, b0, c0, a1, b1, c1) = (a[k], b[k], c[k], a[k + 1], b[k + 1], c[k + 1]);
        for mut t in [[a0, b0, c0, c1], [a0, b0, b1, c1], [a0, a1, b1, c1]] {
            let mut distinct = t.to_vec();
            distinct.sort_unstable();
            distinct.dedup();
            if distinct.len() < 4 {
                continue;
            }
            let v = super::signed_volume(&t.map(|i| mesh.nodes[i]));
            if v == 0.0 {
                continue;
            }
            if v < 0.0 {
                t.swap(0, 1);
            }
            mesh.tets.push(t);
            mesh.layers.push(Layer::Polyp);
        }
    }
}
