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
    // Each sub-node evaluated once, and its node column (index 0 = the base),
    // created when a stack first uses it.
    let mut sub_nodes: HashMap<SubKey, SubNode> = HashMap::new();
    let mut columns: HashMap<SubKey, Vec<usize>> = HashMap::new();
    let before = mesh.tets.len();
    let nn = n as u32;
    for f in faces {
        for i in 0..nn {
            for j in 0..nn - i {
                // The "up" sub-triangle at (i, j) and, where it fits, the "down" one.
                let mut tris = vec![[[i, j], [i + 1, j], [i, j + 1]]];
                if i + j + 2 <= nn {
                    tris.push([[i + 1, j], [i + 1, j + 1], [i, j + 1]]);
                }
                for tri in tris {
                    let keys = tri.map(|[a, b]| sub_key(*f, [a, b, nn - a - b]));
                    for k in &keys {
                        sub_nodes
                            .entry(*k)
                            .or_insert_with(|| SubNode::new(mesh, k, n, &height));
                    }
                    if keys.iter().all(|k| sub_nodes[k].h <= 0.0) {
                        continue; // no polyp over this sub-triangle
                    }
                    for k in &keys {
                        if !columns.contains_key(k) {
                            let col = new_column(mesh, &sub_nodes[k], layers, &fixed);
                            columns.insert(*k, col);
                        }
                    }
                    // The vertex-index rule on the base nodes.
                    let mut order = [0, 1, 2];
                    order.sort_unstable_by_key(|&i| columns[&keys[i]][0]);
                    stack_prism(mesh, order.map(|i| &columns[&keys[i]]), layers);
                }
            }
        }
    }
    mesh.fixed_nodes.sort_unstable();
    mesh.fixed_nodes.dedup();
    mesh.tets.len() - before
}

/// A sub-node of the subdivided faces: the fold nodes it interpolates with
/// their weights (w/n), its position and the polyp's height there.
struct SubNode {
    masters: Vec<(usize, f64)>,
    p: [f64; 3],
    h: f64,
}

impl SubNode {
    fn new(mesh: &TetMesh, key: &SubKey, n: usize, height: impl Fn(f64, f64) -> f64) -> Self {
        let masters: Vec<(usize, f64)> = key
            .iter()
            .filter(|(_, w)| *w > 0)
            .map(|&(node, w)| (node, w as f64 / n as f64))
            .collect();
        let mut p = [0.0; 3];
        for &(node, w) in &masters {
            for (pc, xc) in p.iter_mut().zip(mesh.nodes[node]) {
                *pc += w * xc;
            }
        }
        Self {
            h: height(p[0], p[2]),
            masters,
            p,
        }
    }
}

/// The node column of sub-node `s`: its base (the fold node itself, or a new
/// node tied to the face) and `layers` nodes above (none where h = 0: the
/// column repeats the base, closing the stacks on the rim).
fn new_column(
    mesh: &mut TetMesh,
    s: &SubNode,
    layers: usize,
    fixed: &HashSet<usize>,
) -> Vec<usize> {
    let base = if s.masters.len() == 1 {
        s.masters[0].0
    } else {
        mesh.nodes.push(s.p);
        let node = mesh.nodes.len() - 1;
        mesh.ties.push(Tie {
            node,
            masters: s.masters.clone(),
        });
        node
    };
    let on_wall = s.masters.iter().all(|(m, _)| fixed.contains(m));
    let [x, y, z] = s.p;
    (0..=layers)
        .map(|k| {
            if k == 0 || s.h <= 0.0 {
                return base;
            }
            mesh.nodes.push([x, y - s.h * k as f64 / layers as f64, z]);
            if on_wall {
                mesh.fixed_nodes.push(mesh.nodes.len() - 1);
            }
            mesh.nodes.len() - 1
        })
        .collect()
}
