//! Meshes of the fold: linear triangles of the coronal section (2D), the section
//! extruded into tetrahedra (3D), their node sets, and VTU output for ParaView.

mod extrude;
mod fold_mesh;
mod polyp_mesh;
mod rectangle;
mod section_mesher;
mod stations;
mod tied_polyp;
mod vtu;

pub use extrude::{extrude, extrude_levels, signed_volume, TetMesh, Tie};
pub use fold_mesh::{fold_section, fold_tets, PolypJoint, PolypMeshing, DEFAULT_POLYP_INTERVALS};
pub use polyp_mesh::{attach_polyp_3d, attach_polyp_section};
pub use rectangle::rectangle;
pub use section_mesher::{
    mesh_section, mesh_section_columns, mesh_section_columns_graded, MeshError,
};
pub use stations::{stations, Refinement};
pub use tied_polyp::attach_polyp_3d_tied;
pub use vtu::{write_tet_vtu, write_vtu, VtuField};

/// The material regions of a fold: the three tissue layers of the body–cover
/// model (thesis §2.2) and a polyp (thesis ch. 4). Each element has one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Layer {
    Cover = 0,
    Ligament = 1,
    Body = 2,
    Polyp = 3,
}

impl Layer {
    /// Number of regions (the length of a material table).
    pub const COUNT: usize = 4;
}

/// A triangle mesh of one fold's coronal section, coordinates in metres.
#[derive(Debug, Clone)]
pub struct TriMesh {
    pub nodes: Vec<[f64; 2]>,
    /// Node indices, counter-clockwise.
    pub triangles: Vec<[usize; 3]>,
    /// The layer of each triangle; no triangle straddles two layers.
    pub layers: Vec<Layer>,
    /// Nodes on the lateral face y = depth (fixed to the thyroid cartilage).
    pub fixed_nodes: Vec<usize>,
    /// Nodes of the medial (wetted) surface, ordered inferior → superior.
    pub medial_nodes: Vec<usize>,
}

/// Twice the signed area of the triangle (a, b, c) (positive when counter-clockwise).
pub fn twice_signed_area(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
}

impl TriMesh {
    /// Twice the signed area of triangle `t` (positive when counter-clockwise).
    pub fn twice_area(&self, t: usize) -> f64 {
        let [a, b, c] = self.triangles[t].map(|i| self.nodes[i]);
        twice_signed_area(a, b, c)
    }

    /// The smallest interior angle of all triangles, in degrees.
    pub fn min_angle_deg(&self) -> f64 {
        let mut min = f64::INFINITY;
        for tri in &self.triangles {
            let p = tri.map(|i| self.nodes[i]);
            for k in 0..3 {
                let (o, a, b) = (p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
                let u = [a[0] - o[0], a[1] - o[1]];
                let v = [b[0] - o[0], b[1] - o[1]];
                let cos = (u[0] * v[0] + u[1] * v[1]) / (u[0].hypot(u[1]) * v[0].hypot(v[1]));
                min = min.min(cos.clamp(-1.0, 1.0).acos().to_degrees());
            }
        }
        min
    }

    /// Total area [m²].
    pub fn area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| 0.5 * self.twice_area(t))
            .sum()
    }
}
