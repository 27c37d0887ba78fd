//! The 3D fold: the 2D three-layer section extruded along z (anterior →
//! posterior) into linear tetrahedra. Each triangular prism is split into three
//! tetrahedra by the vertex-index rule (every quadrilateral face is cut from its
//! lower-numbered bottom vertex to its higher-numbered top vertex), so that
//! neighbouring prisms share the same diagonal and the mesh is conforming; the
//! layer of each tetrahedron is its triangle's, so no element straddles two layers.

use super::{Layer, TriMesh};

/// A tetrahedral mesh, coordinates in metres.
#[derive(Debug, Clone)]
pub struct TetMesh {
    pub nodes: Vec<[f64; 3]>,
    /// Node indices, positively oriented (positive volume).
    pub tets: Vec<[usize; 4]>,
    pub layers: Vec<Layer>,
    /// Lateral face and the anterior (z = 0) and posterior (z = L) planes.
    pub fixed_nodes: Vec<usize>,
    /// Medial-surface nodes, `medial[k][i]`: z-level k, inferior → superior i.
    pub medial: Vec<Vec<usize>>,
    /// Number of node levels along z (nz + 1) and nodes per level.
    pub levels: usize,
    pub per_level: usize,
    /// z of each node level [m].
    pub zs: Vec<f64>,
    /// Nodes without DOFs of their own (a tied polyp's base, `tied_polyp`);
    /// empty for a node-matched mesh.
    pub ties: Vec<Tie>,
}

/// A node whose displacement is Σ w_k u(master_k): the linear interpolation of
/// the fold's surface face it lies on (weights ≥ 0, summing to 1).
#[derive(Debug, Clone, PartialEq)]
pub struct Tie {
    pub node: usize,
    pub masters: Vec<(usize, f64)>,
}

impl TetMesh {
    /// Signed volume of tetrahedron `t`.
    pub fn volume(&self, t: usize) -> f64 {
        signed_volume(&self.tets[t].map(|i| self.nodes[i]))
    }

    /// The node level nearest to `z` [m].
    pub fn level_nearest(&self, z: f64) -> usize {
        (0..self.levels)
            .min_by(|&a, &b| (self.zs[a] - z).abs().total_cmp(&(self.zs[b] - z).abs()))
            .unwrap_or(0)
    }

    /// Sets the tied nodes of a nodal field (3 components per node) from their masters.
    pub fn fill_tied(&self, u: &mut [f64]) {
        for t in &self.ties {
            for c in 0..3 {
                u[3 * t.node + c] = t.masters.iter().map(|&(m, w)| w * u[3 * m + c]).sum();
            }
        }
    }

    /// The node of 2D node `n` on z-level `k`.
    pub fn node_at(&self, k: usize, n: usize) -> usize {
        k * self.per_level + n
    }
}

pub fn signed_volume(p: &[[f64; 3]; 4]) -> f64 {
    let d = |a: usize| [p[a][0] - p[0][0], p[a][1] - p[0][1], p[a][2] - p[0][2]];
    let (a, b, c) = (d(1), d(2), d(3));
    (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0]))
        / 6.0
}

/// Extrudes `section` over 0 ≤ z ≤ `length` in `nz` equal layers.
pub fn extrude(section: &TriMesh, length: f64, nz: usize) -> TetMesh {
    assert!(nz >= 1 && length > 0.0);
    let zs: Vec<f64> = (0..=nz).map(|k| length * k as f64 / nz as f64).collect();
    extrude_levels(section, &zs)
}

/// Extrudes `section` through the node levels `zs` (strictly increasing; the
/// first and last are the fixed anterior and posterior planes).
pub fn extrude_levels(section: &TriMesh, zs: &[f64]) -> TetMesh {
    assert!(zs.len() >= 2 && zs.windows(2).all(|w| w[1] > w[0]));
    let nz = zs.len() - 1;
    let per_level = section.nodes.len();
    let levels = nz + 1;
    let nodes: Vec<[f64; 3]> = zs
        .iter()
        .flat_map(|&z| section.nodes.iter().map(move |p| [p[0], p[1], z]))
        .collect();
    let mut tets = Vec::with_capacity(3 * nz * section.triangles.len());
    let mut layers = Vec::with_capacity(tets.capacity());
    for k in 0..nz {
        let (bot, top) = (k * per_level, (k + 1) * per_level);
        for (tri, &layer) in section.triangles.iter().zip(&section.layers) {
            let mut v = *tri;
            v.sort_unstable();
            let [a, b, c] = v;
            for mut t in [
                [bot + a, bot + b, bot + c, top + c],
                [bot + a, bot + b, top + b, top + c],
                [bot + a, top + a, top + b, top + c],
            ] {
                if signed_volume(&t.map(|i| nodes[i])) < 0.0 {
                    t.swap(0, 1);
                }
                tets.push(t);
                layers.push(layer);
            }
        }
    }
    let mut fixed: Vec<usize> = (0..levels)
        .flat_map(|k| section.fixed_nodes.iter().map(move |&n| k * per_level + n))
        .collect();
    fixed.extend(0..per_level);
    fixed.extend(nz * per_level..levels * per_level);
    fixed.sort_unstable();
    fixed.dedup();
    let medial = (0..levels)
        .map(|k| {
            section
                .medial_nodes
                .iter()
                .map(|&n| k * per_level + n)
                .collect()
        })
        .collect();
    TetMesh {
        nodes,
        tets,
        layers,
        fixed_nodes: fixed,
        medial,
        levels,
        per_level,
        zs: zs.to_vec(),
        ties: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::LayerProfile;
    use crate::mesh::mesh_section;
    use std::collections::HashMap;

    #[test]
    fn extrusion_is_conforming_and_fills_the_prism_volume() {
        let p = LayerProfile::default_profile();
        let s = mesh_section(&p, 6e-4).unwrap();
        let m = extrude(&s, 0.014, 5);
        let vol: f64 = (0..m.tets.len()).map(|t| m.volume(t)).sum();
        assert!((0..m.tets.len()).all(|t| m.volume(t) > 0.0));
        assert!((vol - s.area() * 0.014).abs() < 1e-12 * vol);
        // Conforming: every interior triangular face is shared by exactly two tetrahedra,
        // and no face by more.
        let mut faces: HashMap<[usize; 3], usize> = HashMap::new();
        for t in &m.tets {
            for skip in 0..4 {
                let mut f: Vec<usize> = (0..4).filter(|&i| i != skip).map(|i| t[i]).collect();
                f.sort_unstable();
                *faces.entry([f[0], f[1], f[2]]).or_default() += 1;
            }
        }
        assert!(faces.values().all(|&c| c <= 2));
        // Boundary faces = 2 × triangles (ends) + 2 × nz × boundary edges (sides).
        let boundary = faces.values().filter(|&&c| c == 1).count();
        let mut edges: HashMap<(usize, usize), usize> = HashMap::new();
        for t in &s.triangles {
            for i in 0..3 {
                let (a, b) = (t[i], t[(i + 1) % 3]);
                *edges.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        let boundary_edges = edges.values().filter(|&&c| c == 1).count();
        assert_eq!(boundary, 2 * s.triangles.len() + 2 * 5 * boundary_edges);
    }
}
