//! One vocal fold: its mesh, free-DOF numbering, global matrices and Newmark
//! integrator, plus what the flow needs (the medial surface) and gives (forces).

use crate::assembly::{tri_matrices, DofMap};
use crate::geometry::LayerProfile;
use crate::material::TransverselyIsotropic;
use crate::mesh::{mesh_section, TriMesh};
use crate::solver::{Newmark, NewmarkError, NewmarkState, Rayleigh};
use std::sync::Arc;

/// What a fold is built from.
#[derive(Debug, Clone)]
pub struct FoldSpec<'a> {
    pub profile: &'a LayerProfile,
    /// Element size at the medial surface [m].
    pub mesh_size: f64,
    /// Cover, ligament, body.
    pub materials: [TransverselyIsotropic; 3],
    /// Plane-strain thickness = fold length L [m].
    pub length: f64,
    /// Include G_z (π/L)² ∫NᵀN dA (Alipour et al. 2000).
    pub ap_term: bool,
    pub damping: Rayleigh,
}

#[derive(Clone)]
pub struct Fold {
    pub mesh: TriMesh,
    pub dofs: DofMap,
    pub integrator: Newmark,
    /// Reference (x, y) of the medial nodes, inferior → superior.
    medial_ref: Vec<[f64; 2]>,
    /// (x, y) equations of the medial nodes.
    medial_eqs: Vec<[usize; 2]>,
    medial_y0: Vec<f64>,
    medial_eq_y: Vec<usize>,
    probe_eqs: [usize; 2],
    length: f64,
}

impl Fold {
    pub fn build(spec: &FoldSpec) -> Result<Self, String> {
        for m in &spec.materials {
            m.check()?;
        }
        let mesh = mesh_section(spec.profile, spec.mesh_size).map_err(|e| e.to_string())?;
        let dofs = DofMap::new(mesh.nodes.len(), 2, &mesh.fixed_nodes);
        let (k, m) = tri_matrices(&mesh, &dofs, &spec.materials, spec.length, spec.ap_term);
        let integrator =
            Newmark::new(Arc::new(k), Arc::new(m), spec.damping).map_err(|e| e.to_string())?;
        let free = |n: usize, c: usize| {
            dofs.eq(n, c)
                .ok_or("a medial node is fixed; the mesh is degenerate".to_string())
        };
        let medial_eqs = mesh
            .medial_nodes
            .iter()
            .map(|&n| Ok([free(n, 0)?, free(n, 1)?]))
            .collect::<Result<Vec<_>, String>>()?;
        let medial_ref: Vec<[f64; 2]> = mesh.medial_nodes.iter().map(|&n| mesh.nodes[n]).collect();
        let probe_eqs = [free(mesh.probe_node, 0)?, free(mesh.probe_node, 1)?];
        Ok(Self {
            medial_y0: medial_ref.iter().map(|p| p[1]).collect(),
            medial_eq_y: medial_eqs.iter().map(|e| e[1]).collect(),
            medial_ref,
            medial_eqs,
            probe_eqs,
            length: spec.length,
            mesh,
            dofs,
            integrator,
        })
    }

    pub fn n_dofs(&self) -> usize {
        self.dofs.n_free()
    }

    /// Current positions of the medial nodes, inferior → superior [m].
    pub fn medial_surface(&self, s: &NewmarkState, out: &mut Vec<[f64; 2]>) {
        out.clear();
        out.extend(
            self.medial_ref
                .iter()
                .zip(&self.medial_eqs)
                .map(|(p, e)| [p[0] + s.u[e[0]], p[1] + s.u[e[1]]]),
        );
    }

    /// Reference y and y-equations of the medial nodes, for the contact line.
    pub fn medial_y(&self) -> (&[f64], &[usize]) {
        (&self.medial_y0, &self.medial_eq_y)
    }

    /// Probe displacement (u_x, u_y) [m].
    pub fn probe(&self, s: &NewmarkState) -> [f64; 2] {
        [s.u[self.probe_eqs[0]], s.u[self.probe_eqs[1]]]
    }

    /// Nodal forces of the pressure p(x) on the wetted medial segments (thesis
    /// eq. 3.12): p × segment length × fold length, normal to the segment, half
    /// to each end node. `surface` is from `medial_surface`.
    pub fn pressure_forces(
        &self,
        surface: &[[f64; 2]],
        pressure: impl Fn(f64) -> f64,
        f: &mut [f64],
    ) {
        f.fill(0.0);
        for k in 0..surface.len() - 1 {
            let (a, b) = (surface[k], surface[k + 1]);
            let p = pressure(0.5 * (a[0] + b[0]));
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            // The fold lies at larger y; pressure pushes along the inward normal (−dy, dx)/|ab|.
            let (fx, fy) = (-0.5 * p * self.length * dy, 0.5 * p * self.length * dx);
            for e in [self.medial_eqs[k], self.medial_eqs[k + 1]] {
                f[e[0]] += fx;
                f[e[1]] += fy;
            }
        }
    }

    /// Advances one step under `f_next`.
    pub fn step(
        &mut self,
        s: &mut NewmarkState,
        f_next: &[f64],
        dt: f64,
    ) -> Result<(), NewmarkError> {
        self.integrator.step(s, f_next, dt)
    }
}
