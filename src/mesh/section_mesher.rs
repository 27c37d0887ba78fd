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
    mesh_columns(profile, h, xs, false)
}

/// As `mesh_section_columns`, but in the body layer a column ends where it and
/// its neighbours are finer than the rows there: wherever the two columns on
/// either side of one are no farther apart than the row height, that column
/// stops at the row and the cell below spans both (three triangles join the
/// fine row to the coarse one, no hanging node), alternate columns at a time.
/// The polyp's refined columns then reach through the cover and the ligament,
/// where the footprint loads the fold, and not through the deep body, whose
/// rows are 1.5–2 h tall (the 3D fold with a polyp: its nodes are the
/// section's times the levels).
pub fn mesh_section_columns_graded(
    profile: &LayerProfile,
    h: f64,
    xs: &[f64],
) -> Result<TriMesh, MeshError> {
    mesh_columns(profile, h, xs, true)
}

fn mesh_columns(
    profile: &LayerProfile,
    h: f64,
    xs: &[f64],
    graded: bool,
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

    // Node positions of every column and row; j = 0 on the medial surface.
    let mut pos = vec![[0.0f64; 2]; (nx + 1) * (ny + 1)];
    for (i, &x) in xs.iter().enumerate() {
        let total = depth_at(x);
        let b = layer_bounds(x);
        let c = profile.medial(x);
        pos[i * (ny + 1)] = [x, c];
        let mut j = 0;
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
                j += 1;
                pos[i * (ny + 1) + j] = [x, c + d];
            }
        }
    }
    let at = |i: usize, j: usize| pos[i * (ny + 1) + j];
    // The columns present at each node row: all at the medial surface; graded,
    // a body row drops every other column whose neighbours are no farther
    // apart than the row below is tall.
    let first_body_row = rows[0] + rows[1];
    let mut active: Vec<Vec<usize>> = vec![(0..=nx).collect()];
    for j in 0..ny {
        let above = &active[j];
        let mut below = Vec::with_capacity(above.len());
        let mut k = 0;
        while k < above.len() {
            below.push(above[k]);
            let droppable = graded && j >= first_body_row && k + 2 < above.len();
            if droppable {
                let (l, i, r) = (above[k], above[k + 1], above[k + 2]);
                let width = at(r, j + 1)[0] - at(l, j + 1)[0];
                let height = at(i, j + 1)[1] - at(i, j)[1];
                if width <= height {
                    k += 2; // i ends at row j; l's cell below reaches r
                    continue;
                }
            }
            k += 1;
        }
        active.push(below);
    }
    // Nodes column by column, each column down to its last row.
    let mut index = vec![usize::MAX; (nx + 1) * (ny + 1)];
    let mut nodes = Vec::with_capacity((nx + 1) * (ny + 1));
    let last_row = |i: usize| {
        (0..=ny)
            .take_while(|&j| active[j].binary_search(&i).is_ok())
            .last()
    };
    for i in 0..=nx {
        for j in 0..=last_row(i).unwrap_or(0) {
            index[i * (ny + 1) + j] = nodes.len();
            nodes.push(at(i, j));
        }
    }
    let id = |i: usize, j: usize| index[i * (ny + 1) + j];
    let dist2 = |a: usize, b: usize| {
        let (p, q) = (nodes[a], nodes[b]);
        (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)
    };

    let mut triangles = Vec::with_capacity(2 * nx * ny);
    let mut layers = Vec::with_capacity(2 * nx * ny);
    // Column by column, row by row (the order of the ungraded mesh's cells).
    for l in 0..nx {
        for (j, &layer) in row_layer.iter().enumerate() {
            let below = &active[j + 1];
            let Ok(p) = below.binary_search(&l) else {
                continue;
            };
            let Some(&r) = below.get(p + 1) else {
                continue;
            };
            // Cell corners; x increases with the column, y with j, so (a, b, c, d) is
            // counter-clockwise in the (x, y) plane as a=(l,j), b=(r,j), c=(r,j+1), d=(l,j+1).
            let (a, b, c, d) = (id(l, j), id(r, j), id(r, j + 1), id(l, j + 1));
            let ending: Vec<usize> = active[j]
                .iter()
                .copied()
                .filter(|&i| i > l && i < r)
                .collect();
            let cell: Vec<[usize; 3]> = match ending.as_slice() {
                [] if dist2(a, c) <= dist2(b, d) => vec![[a, b, c], [a, c, d]],
                [] => vec![[a, b, d], [b, c, d]],
                // Column m ends at row j: (l,j), (m,j), (r,j) over (l,j+1), (r,j+1).
                &[m] => {
                    let e = id(m, j);
                    vec![[a, e, d], [e, c, d], [e, b, c]]
                }
                _ => unreachable!("alternate columns end at a row"),
            };
            for tri in cell {
                triangles.push(tri);
                layers.push(layer);
            }
        }
    }

    let fixed_nodes = active[ny].iter().map(|&i| id(i, ny)).collect();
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

    /// Columns refined over a footprint, as the 3D polyp's (0.19 mm over 3 mm).
    fn refined_columns(p: &LayerProfile, h: f64) -> Vec<f64> {
        let r = super::super::Refinement {
            from: 0.5 * p.thickness - 1.5e-3,
            to: 0.5 * p.thickness + 1.5e-3,
            spacing: 3e-3 / 16.0,
            cosine: false,
        };
        super::super::stations(0.0, p.thickness, h, Some(r))
    }

    #[test]
    fn the_graded_section_conforms_and_keeps_the_fine_cover() {
        let p = profile();
        let h = 4.5e-4;
        let xs = refined_columns(&p, h);
        let fine = mesh_section_columns(&p, h, &xs).unwrap();
        let graded = mesh_section_columns_graded(&p, h, &xs).unwrap();
        assert!(
            graded.nodes.len() < fine.nodes.len() * 3 / 4,
            "{} of {} nodes",
            graded.nodes.len(),
            fine.nodes.len()
        );
        // Conforming: every edge is shared by two triangles or lies on the outline,
        // and the outline is the ungraded mesh's (its length the same to round-off).
        let boundary = |m: &TriMesh| {
            let mut count = std::collections::HashMap::new();
            for t in &m.triangles {
                for k in 0..3 {
                    let (a, b) = (t[k], t[(k + 1) % 3]);
                    *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                }
            }
            assert!(
                count.values().all(|&c| c <= 2),
                "an edge in three triangles"
            );
            count
                .iter()
                .filter(|(_, &c)| c == 1)
                .map(|(&(a, b), _)| {
                    let (p, q) = (m.nodes[a], m.nodes[b]);
                    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt()
                })
                .sum::<f64>()
        };
        let (lf, lg) = (boundary(&fine), boundary(&graded));
        assert!((lf - lg).abs() < 1e-12 * lf, "outline {lg} against {lf}");
        // The area changes only by the chords of the body rows a column leaves.
        assert!((graded.area() - fine.area()).abs() < 1e-4 * fine.area());
        assert!(
            graded.min_angle_deg() > 10.0,
            "min angle {}",
            graded.min_angle_deg()
        );
        // Cover and ligament keep every column: their triangles are the same.
        let upper = |m: &TriMesh| {
            let mut v: Vec<[u64; 6]> = (0..m.triangles.len())
                .filter(|&t| m.layers[t] != Layer::Body)
                .map(|t| {
                    let mut c: Vec<[u64; 2]> = m.triangles[t]
                        .iter()
                        .map(|&n| m.nodes[n].map(f64::to_bits))
                        .collect();
                    c.sort_unstable();
                    [c[0][0], c[0][1], c[1][0], c[1][1], c[2][0], c[2][1]]
                })
                .collect();
            v.sort_unstable();
            v
        };
        assert_eq!(upper(&fine), upper(&graded));
        assert_eq!(graded.medial_nodes.len(), fine.medial_nodes.len());
        // Without refinement the ungraded and the graded meshes are one mesh.
        let plain: Vec<f64> = (0..=10).map(|i| p.thickness * i as f64 / 10.0).collect();
        let (a, b) = (
            mesh_section_columns(&p, h, &plain).unwrap(),
            mesh_section_columns_graded(&p, h, &plain).unwrap(),
        );
        assert_eq!(a.triangles, b.triangles);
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
