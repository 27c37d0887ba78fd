//! A structured, layer-conforming triangle mesher for the coronal section.
//!
//! Columns of nodes run along y at stations x_i; within each column the rows are
//! placed layer by layer (cover, ligament, body) so that every layer interface is
//! a mesh line, hence no triangle straddles two layers. Each quadrilateral cell
//! is split along its shorter diagonal. The size `h` is the edge length at the
//! medial surface; the rows grow linearly with depth to 2h at the lateral face,
//! so the mesh is finest where the flow loads the fold and contact happens.

use super::{Layer, TriMesh};
use crate::geometry::LayerProfile;
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub struct MeshError(pub String);

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "mesh: {}", self.0)
    }
}
impl std::error::Error for MeshError {}

/// Most nodes a section mesh may have (checked before anything is allocated).
pub const MAX_NODES: usize = 250_000;

/// Stretched depth coordinate ξ(d) = ∫₀ᵈ ds / s(d') for the size law
/// s(d) = h (1 + d/D); equal steps in ξ give rows of size s(d).
fn stretched(d: f64, h: f64, total: f64) -> f64 {
    total / h * (1.0 + d / total).ln()
}
fn unstretched(xi: f64, h: f64, total: f64) -> f64 {
    total * ((xi * h / total).exp() - 1.0)
}

/// Meshes the section with element size `h` [m] at the medial surface.
pub fn mesh_section(profile: &LayerProfile, h: f64) -> Result<TriMesh, MeshError> {
    check_size(profile, h)?;
    let t = profile.thickness;
    let nx = (t / h).ceil() as usize;
    let xs: Vec<f64> = (0..=nx).map(|i| t * i as f64 / nx as f64).collect();
    mesh_section_columns(profile, h, &xs)
}

/// The range of the element size `h` [m] at the medial surface.
pub(super) fn check_size(profile: &LayerProfile, h: f64) -> Result<(), MeshError> {
    let t = profile.thickness;
    if !(h.is_finite() && h > 0.0 && h <= t / 2.0) {
        return Err(MeshError(format!(
            "mesh_size = {h} m is out of range; it must be 0 < h ≤ thickness/2 = {} m",
            t / 2.0
        )));
    }
    if h < t / 400.0 {
        return Err(MeshError(format!(
            "mesh_size = {h} m is too fine; it must be ≥ thickness/400 = {} m",
            t / 400.0
        )));
    }
    Ok(())
}

/// Meshes the section with node columns at the stations `xs` (strictly
/// increasing from 0 to the thickness) and row size `h` [m] at the medial surface.
pub fn mesh_section_columns(
    profile: &LayerProfile,
    h: f64,
    xs: &[f64],
) -> Result<TriMesh, MeshError> {
    check_size(profile, h)?;
    let t = profile.thickness;
    if xs.len() < 2
        || xs[0] != 0.0
        || (xs[xs.len() - 1] - t).abs() > 1e-12 * t
        || xs.windows(2).any(|w| w[1] <= w[0])
    {
        return Err(MeshError(format!(
            "column stations must increase strictly from 0 to the thickness {t} m"
        )));
    }
    let nx = xs.len() - 1;

    // Row counts per layer from the thickest column, so no row is coarser than the size law.
    let depth_at = |x: f64| profile.depth - profile.medial(x);
    let layer_bounds = |x: f64| {
        let c = profile.medial(x);
        [
            0.0,
            profile.ligament(x) - c,
            profile.body(x) - c,
            profile.depth - c,
        ]
    };
    let mut rows = [1usize; 3];
    for &x in xs {
        let total = depth_at(x);
        let b = layer_bounds(x);
        for l in 0..3 {
            let n = (stretched(b[l + 1], h, total) - stretched(b[l], h, total)).ceil() as usize;
            rows[l] = rows[l].max(n);
        }
    }
    let ny = rows.iter().sum::<usize>(); // cells per column
    let n_nodes = (nx + 1) * (ny + 1);
    if n_nodes > MAX_NODES {
        return Err(MeshError(format!(
            "the section would have {n_nodes} nodes ({} columns × {} rows), more than {MAX_NODES}; \
             use a larger mesh_size or a smaller profile",
            nx + 1,
            ny + 1
        )));
    }
    let row_layer: Vec<Layer> = [Layer::Cover, Layer::Ligament, Layer::Body]
        .iter()
        .zip(rows)
        .flat_map(|(&l, n)| std::iter::repeat_n(l, n))
        .collect();

    // Nodes column by column; node (i, j) has index i*(ny+1) + j, j = 0 on the medial surface.
    let mut nodes = Vec::with_capacity((nx + 1) * (ny + 1));
    for &x in xs {
        let total = depth_at(x);
        let b = layer_bounds(x);
        let c = profile.medial(x);
        nodes.push([x, c]);
        for l in 0..3 {
            let (xi0, xi1) = (stretched(b[l], h, total), stretched(b[l + 1], h, total));
            for k in 1..=rows[l] {
                let xi = xi0 + (xi1 - xi0) * k as f64 / rows[l] as f64;
                // Snap the layer's far boundary exactly onto the interface curve.
                let d = if k == rows[l] {
                    b[l + 1]
                } else {
                    unstretched(xi, h, total)
                };
                nodes.push([x, c + d]);
            }
        }
    }
    let id = |i: usize, j: usize| i * (ny + 1) + j;
    let dist2 = |a: usize, b: usize| {
        let (p, q) = (nodes[a], nodes[b]);
        (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)
    };

    let mut triangles = Vec::with_capacity(2 * nx * ny);
    let mut layers = Vec::with_capacity(2 * nx * ny);
    for i in 0..nx {
        for (j, &layer) in row_layer.iter().enumerate() {
            // Cell corners; x increases with i, y with j, so (a, b, c, d) is counter-clockwise
            // in the (x, y) plane when listed as a=(i,j), b=(i+1,j), c=(i+1,j+1), d=(i,j+1).
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            let pair = if dist2(a, c) <= dist2(b, d) {
                [[a, b, c], [a, c, d]]
            } else {
                [[a, b, d], [b, c, d]]
            };
            for tri in pair {
                triangles.push(tri);
                layers.push(layer);
            }
        }
    }

    let fixed_nodes = (0..=nx).map(|i| id(i, ny)).collect();
    let medial_nodes: Vec<usize> = (0..=nx).map(|i| id(i, 0)).collect();
    let mesh = TriMesh {
        nodes,
        triangles,
        layers,
        fixed_nodes,
        medial_nodes,
    };
    if let Some(bad) = (0..mesh.triangles.len()).find(|&e| mesh.twice_area(e) <= 0.0) {
        return Err(MeshError(format!(
            "triangle {bad} is inverted; the profile is too irregular for h = {h} m"
        )));
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile() -> LayerProfile {
        LayerProfile::default_profile()
    }

    #[test]
    fn area_matches_the_integral_of_the_profile() {
        let p = profile();
        // Independent answer: ∫₀ᵀ (depth − y_C(x)) dx by the composite Simpson rule.
        let n = 2000;
        let f = |x: f64| p.depth - p.medial(x);
        let hx = p.thickness / n as f64;
        let simpson: f64 = (0..n)
            .map(|k| {
                let x0 = k as f64 * hx;
                hx / 6.0 * (f(x0) + 4.0 * f(x0 + hx / 2.0) + f(x0 + hx))
            })
            .sum();
        for h in [0.06e-2, 0.03e-2, 0.015e-2] {
            let m = mesh_section(&p, h).unwrap();
            // The straight chords of the curved medial surface lose O(h²) of the area.
            let rel = (m.area() - simpson).abs() / simpson;
            assert!(
                rel < 0.5 * (h / p.thickness).powi(2),
                "h = {h}: rel = {rel}"
            );
        }
    }

    #[test]
    fn triangles_conform_to_the_layer_interfaces() {
        let p = profile();
        let m = mesh_section(&p, 0.03e-2).unwrap();
        for (t, tri) in m.triangles.iter().enumerate() {
            // Every vertex of a triangle lies inside (or on the boundary of) its layer.
            for &n in tri {
                let [x, y] = m.nodes[n];
                let (lo, hi) = match m.layers[t] {
                    Layer::Cover => (p.medial(x), p.ligament(x)),
                    Layer::Ligament => (p.ligament(x), p.body(x)),
                    Layer::Body => (p.body(x), p.depth),
                    Layer::Polyp => unreachable!("no polyp here"),
                };
                assert!(
                    y >= lo - 1e-12 && y <= hi + 1e-12,
                    "triangle {t} leaves its layer"
                );
            }
        }
        assert!(m.layers.contains(&Layer::Cover) && m.layers.contains(&Layer::Ligament));
    }

    #[test]
    fn node_sets_are_where_they_belong() {
        let p = profile();
        let m = mesh_section(&p, 0.03e-2).unwrap();
        assert!(m
            .fixed_nodes
            .iter()
            .all(|&n| (m.nodes[n][1] - p.depth).abs() < 1e-15));
        let xs: Vec<f64> = m.medial_nodes.iter().map(|&n| m.nodes[n][0]).collect();
        assert!(
            xs.windows(2).all(|w| w[1] > w[0]),
            "medial nodes ordered inferior → superior"
        );
        assert!(m
            .medial_nodes
            .iter()
            .all(|&n| (m.nodes[n][1] - p.medial(m.nodes[n][0])).abs() < 1e-15));
        assert!(m.min_angle_deg() > 15.0, "min angle {}", m.min_angle_deg());
    }

    #[test]
    fn bad_sizes_are_rejected() {
        let p = profile();
        for h in [0.0, -1.0, f64::NAN, 1.0, 1e-9] {
            let e = mesh_section(&p, h).unwrap_err();
            assert!(e.0.contains("mesh_size"), "{e}");
        }
    }
}
