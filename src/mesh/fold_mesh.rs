//! The fold's meshes with or without a polyp: the section (2D) and the
//! extruded fold (3D). Without a polyp they are the plain structured meshes;
//! with one, the columns (x) and node levels (z) are refined to a uniform
//! spacing over the polyp's footprint and graded back to the base size
//! (`stations`), and the polyp is stacked onto the medial surface
//! (`polyp_mesh`).

use super::section_mesher::check_size;
use super::{
    attach_polyp_3d, attach_polyp_3d_tied, attach_polyp_section, extrude, extrude_levels,
    mesh_section, mesh_section_columns, mesh_section_columns_graded, stations, MeshError,
    Refinement, TetMesh, TriMesh,
};
use crate::geometry::{LayerProfile, PlacedPolyp, Polyp};

/// Intervals across the footprint's diameter (2B in x, 2A in z, or the part of
/// it on the fold). With 16, the piecewise-linear polyp keeps its volume to
/// within 1 % (`tests/polyp_mesh.rs`, against the exact integral; 12 leaves up
/// to 1.4 %): the √ at the rim limits the rate to about n^-1.5.
pub const DEFAULT_POLYP_INTERVALS: usize = 16;

/// Most nodes of a 3D fold (checked before it is extruded).
pub const MAX_NODES_3D: usize = 1_000_000;

/// How a 3D polyp's mesh joins the fold's (the 2D section is always matched).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PolypJoint {
    /// The fold's columns and node levels refined over the footprint and the
    /// polyp stacked on its surface faces, sharing their nodes. The fold in time
    /// needs it: its flow planes are the node levels.
    #[default]
    Matched,
    /// The fold's own mesh; the polyp stacked on a subdivision of the surface
    /// faces under it, its base nodes tied to those faces (`tied_polyp`): the
    /// same footprint resolution at a fraction of the DOFs, but the unrefined
    /// fold under a tall polyp is too stiff in rocking (README, The polyp): a
    /// check for small and flat polyps.
    Tied,
}

/// A polyp to mesh, and how finely.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolypMeshing {
    pub placed: PlacedPolyp,
    /// Intervals across each diameter of the footprint.
    pub intervals: usize,
    /// False: the fold's mesh only, without the polyp (the healthy fold on
    /// the same mesh, the reference of a polyp's frequency shifts).
    pub attach: bool,
    pub joint: PolypJoint,
}

impl PolypMeshing {
    /// `polyp` placed on the fold (checked against it) and meshed with
    /// `intervals` across its footprint; `attach` false: the healthy fold on its mesh.
    pub fn new(
        polyp: &Polyp,
        profile: &LayerProfile,
        length: f64,
        intervals: usize,
        attach: bool,
    ) -> Result<Self, String> {
        Ok(Self {
            placed: polyp.place(profile, length)?,
            intervals,
            attach,
            joint: PolypJoint::Matched,
        })
    }

    /// Refinement over [centre − r, centre + r], `intervals` across the part on
    /// the fold (`lo`..`hi`).
    fn refinement(&self, centre: f64, r: f64, lo: f64, hi: f64, cosine: bool) -> Refinement {
        let on_fold = (centre + r).min(hi) - (centre - r).max(lo);
        let n = self.intervals.max(2) as f64;
        Refinement {
            from: centre - r,
            to: centre + r,
            // Uniform: n intervals over the part on the fold; cosine: n over the diameter.
            spacing: if cosine { 2.0 * r / n } else { on_fold / n },
            cosine,
        }
    }

    fn x_refinement(&self, cosine: bool) -> Refinement {
        let p = &self.placed;
        self.refinement(p.x0, p.polyp.b, 0.0, p.thickness, cosine)
    }

    fn z_refinement(&self) -> Refinement {
        let p = &self.placed;
        self.refinement(p.z0, p.polyp.a, 0.0, p.length, false)
    }

    /// Layers through the polyp's height: about as thick as the footprint's
    /// spacing, 2 to 8.
    fn layers(&self, spacing: f64) -> usize {
        (self.placed.polyp.c / spacing).round().clamp(2.0, 8.0) as usize
    }
}

/// The section mesh of size `h` [m] at the medial surface, with the polyp's
/// section through its centre if given.
pub fn fold_section(
    profile: &LayerProfile,
    h: f64,
    polyp: Option<&PolypMeshing>,
) -> Result<TriMesh, MeshError> {
    let Some(pm) = polyp else {
        return mesh_section(profile, h);
    };
    check_size(profile, h)?;
    // A section's polyp is a semi-ellipse: cosine stations resolve its ends.
    let r = pm.x_refinement(true);
    let xs = stations(0.0, profile.thickness, h, Some(r));
    let mut mesh = mesh_section_columns(profile, h, &xs)?;
    if !pm.attach {
        return Ok(mesh);
    }
    let placed = pm.placed;
    attach_polyp_section(
        &mut mesh,
        |x| placed.section_height(x),
        pm.layers(r.spacing.min(h)),
    );
    Ok(mesh)
}

/// The 3D fold: the section (size `h`) extruded over `length` with element
/// length `z_size` (an even number of equal layers, so that z = L/2 is a node
/// level), or with a polyp, levels refined over its footprint (L/2 kept a level).
/// Returns the extruded section (without the polyp) and the fold.
pub fn fold_tets(
    profile: &LayerProfile,
    h: f64,
    length: f64,
    z_layers: usize,
    polyp: Option<&PolypMeshing>,
) -> Result<(TriMesh, TetMesh), MeshError> {
    let Some(pm) = polyp else {
        return plain_fold(profile, h, length, z_layers);
    };
    check_size(profile, h)?;
    // In 3D the rim crosses the tensor grid obliquely: uniform stations.
    let rx = pm.x_refinement(false);
    if pm.joint == PolypJoint::Tied {
        return tied_fold(profile, h, length, z_layers, pm, rx.spacing);
    }
    let xs = stations(0.0, profile.thickness, h, Some(rx));
    // The refined columns end in the body where they are finer than its rows:
    // every node of the section is repeated on every level.
    let section = mesh_section_columns_graded(profile, h, &xs)?;
    let rz = pm.z_refinement();
    let z_size = length / z_layers as f64;
    let mut zs = stations(0.0, 0.5 * length, z_size, Some(rz));
    zs.pop();
    zs.extend(stations(0.5 * length, length, z_size, Some(rz)));
    let nodes = section.nodes.len() * zs.len();
    if nodes > MAX_NODES_3D {
        return Err(MeshError(format!(
            "the 3D fold would have {nodes} nodes, more than {MAX_NODES_3D}; use fewer polyp \
             intervals or a larger mesh size"
        )));
    }
    let mut mesh = extrude_levels(&section, &zs);
    if !pm.attach {
        return Ok((section, mesh));
    }
    let placed = pm.placed;
    attach_polyp_3d(
        &mut mesh,
        |x, z| placed.height(x, z),
        pm.layers(rx.spacing.min(rz.spacing).min(h)),
    );
    Ok((section, mesh))
}

/// The section of size `h` extruded into `z_layers` equal layers over `length`,
/// its node count checked before the extrusion.
fn plain_fold(
    profile: &LayerProfile,
    h: f64,
    length: f64,
    z_layers: usize,
) -> Result<(TriMesh, TetMesh), MeshError> {
    let section = mesh_section(profile, h)?;
    let nodes = section.nodes.len() * (z_layers + 1);
    if nodes > MAX_NODES_3D {
        return Err(MeshError(format!(
            "the 3D fold would have {nodes} nodes, more than {MAX_NODES_3D}; use a larger \
             mesh size or element length along z"
        )));
    }
    let tets = extrude(&section, length, z_layers);
    Ok((section, tets))
}

/// The 3D fold on its own mesh with the polyp tied to it: the medial faces
/// under the footprint subdivided so that the sub-spacing is at most the
/// matched mesh's footprint spacing in x and in z.
fn tied_fold(
    profile: &LayerProfile,
    h: f64,
    length: f64,
    z_layers: usize,
    pm: &PolypMeshing,
    x_spacing: f64,
) -> Result<(TriMesh, TetMesh), MeshError> {
    let (section, mut mesh) = plain_fold(profile, h, length, z_layers)?;
    if !pm.attach {
        return Ok((section, mesh));
    }
    let placed = pm.placed;
    let z_spacing = pm.z_refinement().spacing;
    let (b, a) = (placed.polyp.b, placed.polyp.a);
    let touches = |x: [f64; 2], z: [f64; 2]| {
        x[1] >= placed.x0 - b
            && x[0] <= placed.x0 + b
            && z[1] >= placed.z0 - a
            && z[0] <= placed.z0 + a
    };
    // The faces under the footprint, and their largest x and z extents (they set n).
    let mut faces = Vec::new();
    let mut extent = [0.0f64; 2];
    for f in super::polyp_mesh::wetted_faces(&mesh) {
        let p = f.map(|i| mesh.nodes[i]);
        let span = |c: usize| {
            let v = [p[0][c], p[1][c], p[2][c]];
            let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            [lo, hi]
        };
        let (xr, zr) = (span(0), span(2));
        if touches(xr, zr) {
            extent = [extent[0].max(xr[1] - xr[0]), extent[1].max(zr[1] - zr[0])];
            faces.push(f);
        }
    }
    let n = (extent[0] / x_spacing)
        .max(extent[1] / z_spacing)
        .ceil()
        .max(1.0) as usize;
    let layers = pm.layers(x_spacing.min(z_spacing).min(h));
    let bound = mesh.nodes.len() + faces.len() * (n + 1) * (n + 2) / 2 * (layers + 1);
    if bound > MAX_NODES_3D {
        return Err(MeshError(format!(
            "the tied polyp could add {bound} nodes (each of {} faces subdivided {n} × {n}), \
             more than {MAX_NODES_3D}; use fewer polyp intervals",
            faces.len()
        )));
    }
    attach_polyp_3d_tied(&mut mesh, &faces, |x, z| placed.height(x, z), n, layers);
    Ok((section, mesh))
}
