//! The polyp on the fold's own mesh, tied to it. Instead of refining the whole
//! fold over the footprint (`fold_mesh`, node-matched: every z level and every
//! column of the section), each medial-surface face under the polyp is
//! subdivided n × n (barycentric grid: every sub-triangle lies inside one fold
//! face) and the polyp is stacked on the sub-triangles. A sub-node that is not
//! a fold node is tied: its displacement is the linear interpolation of the
//! fold face it lies on, so the displacement field is continuous across the
//! interface (a conforming discretisation with non-matching nodes; no element
//! straddles the region boundary). Sub-nodes on a fold edge are shared by both
//! faces and tied to the edge's two nodes only, so neighbouring stacks meet.

use super::polyp_mesh::stack_prism;
use super::{TetMesh, Tie};
use std::collections::{HashMap, HashSet};

/// A sub-node: the fold nodes it interpolates and their integer weights (sum n),
/// sorted by node, padded with (usize::MAX, 0): the same key from either face.
type SubKey = [(usize, u32); 3];

fn sub_key(face: [usize; 3], w: [u32; 3]) -> SubKey {
    let mut k: SubKey = [(usize::MAX, 0); 3];
    let mut j = 0;
    for (node, weight) in face.into_iter().zip(w) {
        if weight > 0 {
            k[j] = (node, weight);
            j += 1;
        }
    }
    k.sort_unstable();
    k
}

/// Adds the 3D polyp of height `height(x, z)` [m] to the fold `mesh`: each of
/// its medial-surface `faces` (node indices sorted) is subdivided `n` × `n`, and
/// each sub-triangle with a vertex of height > 0 carries a stack of `layers`
/// prisms (three tetrahedra each, as `attach_polyp_3d`). New base sub-nodes are
/// tied (`mesh.ties`); polyp nodes over a sub-node whose masters are all fixed
/// (a wall) are fixed. Returns the number of polyp tetrahedra.
pub fn attach_polyp_3d_tied(
    mesh: &mut TetMesh,
    faces: &[[usize; 3]],
    height: impl Fn(f64, f64) -> f64,
    n: usize,
    layers: usize,
) -> usize {
    let (n, layers) = (n.max(1), layers.max(1));
    let fixed: HashSet<usize> = mesh.fixed_nodes.iter().copied().collect();
    // Each sub-node's node column (index 0 = the base), created on first use.
    let mut columns: HashMap<SubKey, Vec<usize>> = HashMap::new();
    let before = mesh.tets.len();
    let nn = n as u32;
    for f in faces {
        let position = |mesh: &TetMesh, key: &SubKey| {
            let mut p = [0.0; 3];
            for &(node, w) in key.iter().filter(|(_, w)| *w > 0) {
                for (pc, xc) in p.iter_mut().zip(mesh.nodes[node]) {
                    *pc += w as f64 / n as f64 * xc;
                }
            }
            p
        };
        for i in 0..nn {
            for j in 0..nn - i {
                // The "up" sub-triangle at (i, j) and, where it fits, the "down" one.
                let mut tris = vec![[[i, j], [i + 1, j], [i, j + 1]]];
                if i + j + 2 <= nn {
                    tris.push([[i + 1, j], [i + 1, j + 1], [i, j + 1]]);
                }
                for tri in tris {
                    let keys = tri.map(|[a, b]| sub_key(*f, [a, b, nn - a - b]));
                    if keys.iter().all(|k| {
                        let p = position(mesh, k);
                        height(p[0], p[2]) <= 0.0
                    }) {
                        continue; // no polyp over this sub-triangle
                    }
                    let cols: Vec<Vec<usize>> = keys
                        .iter()
                        .map(|k| {
                            if !columns.contains_key(k) {
                                let p = position(mesh, k);
                                let col =
                                    new_column(mesh, k, p, height(p[0], p[2]), n, layers, &fixed);
                                columns.insert(*k, col);
                            }
                            columns[k].clone()
                        })
                        .collect();
                    // The vertex-index rule on the base nodes.
                    let mut order = [0, 1, 2];
                    order.sort_unstable_by_key(|&k| cols[k][0]);
                    stack_prism(mesh, order.map(|k| &cols[k]), layers);
                }
            }
        }
    }
    mesh.fixed_nodes.sort_unstable();
    mesh.fixed_nodes.dedup();
    mesh.tets.len() - before
}

/// The node column of sub-node `key` at `p` with polyp height `h`: its base (the
/// fold node itself, or a new node tied to the face) and `layers` nodes above
/// (none where h = 0: the column repeats the base, closing the stacks on the rim).
fn new_column(
    mesh: &mut TetMesh,
    key: &SubKey,
    p: [f64; 3],
    h: f64,
    n: usize,
    layers: usize,
    fixed: &HashSet<usize>,
) -> Vec<usize> {
    let masters: Vec<(usize, f64)> = key
        .iter()
        .filter(|(_, w)| *w > 0)
        .map(|&(node, w)| (node, w as f64 / n as f64))
        .collect();
    let base = if masters.len() == 1 {
        masters[0].0
    } else {
        mesh.nodes.push(p);
        let node = mesh.nodes.len() - 1;
        mesh.ties.push(Tie {
            node,
            masters: masters.clone(),
        });
        node
    };
    let on_wall = masters.iter().all(|(m, _)| fixed.contains(m));
    (0..=layers)
        .map(|k| {
            if k == 0 || h <= 0.0 {
                return base;
            }
            mesh.nodes
                .push([p[0], p[1] - h * k as f64 / layers as f64, p[2]]);
            if on_wall {
                mesh.fixed_nodes.push(mesh.nodes.len() - 1);
            }
            mesh.nodes.len() - 1
        })
        .collect()
}
