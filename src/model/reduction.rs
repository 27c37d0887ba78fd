//! The reduced basis of one fold: modal truncation augmentation (Dickens,
//! Nakagawa & Wittbrodt 1997, "A critique of mode acceleration and modal
//! truncation augmentation methods for structural response analysis",
//! Computers & Structures 62(6)). The `n_modes` lowest modes of K φ = ω² M φ
//! are kept and, for every medial (x, y) DOF where the flow and contact load the
//! fold, the part of its static response K⁻¹ eⱼ that those modes miss is added.
//! The span then contains K⁻¹ Cᵀ for every medial load: the reduced fold's static
//! answer to pressure and contact is exact, which plain truncation is not (the
//! medial surface comes out too stiff and closure, an impact, lives in high
//! modes). It is the span a Craig–Bampton basis with the medial DOFs as
//! interface would give up to its fixed-interface modes, built from the solvers
//! the fold already has. The basis is then diagonalised (M-orthonormal,
//! Ψᵀ K Ψ = diag λ) so that each coordinate steps on its own.

use crate::assembly::SymMatrix;
use crate::solver::{lowest_modes, Newmark};
use nalgebra::{DMatrix, SymmetricEigen};

/// Relative size below which an M-eigenvalue of the added vectors counts as
/// dependence (a static response already in the span): its direction is dropped.
const DEPENDENCE: f64 = 1e-10;

#[derive(Debug, Clone)]
pub struct ReducedBasis {
    /// Ψ (n × N): M-orthonormal, Ψᵀ K Ψ = diag(λ), λ ascending.
    pub psi: DMatrix<f64>,
    /// λ = ω² of each coordinate [rad²/s²].
    pub lambda: Vec<f64>,
    /// Rows of Ψ at the medial (U, V) equations, node-major (2m × N).
    pub medial: DMatrix<f64>,
    /// Free-vibration modes kept, and static vectors added.
    pub n_modes: usize,
    pub n_static: usize,
}

impl ReducedBasis {
    /// The basis of the fold whose K, M are `integrator`'s, loaded at `medial_eqs`
    /// (the (U, V) equations of the medial nodes, flattened node-major).
    pub fn build(
        integrator: &mut Newmark,
        medial_eqs: &[usize],
        n_modes: usize,
    ) -> Result<Self, String> {
        let n = integrator.n();
        let n_modes = n_modes.min(n);
        let modes = lowest_modes(integrator.stiffness(), integrator.mass(), n_modes)
            .map_err(|e| format!("reduced fold, modes: {e}"))?;
        let phi = DMatrix::from_fn(n, n_modes, |i, j| modes.vectors[j][i]);
        // Static responses to unit loads on the medial DOFs, less their modal part
        // Φ Φᵀ M r (M-orthogonal to the kept modes, hence also K-orthogonal).
        let statics = integrator
            .static_columns(medial_eqs)
            .map_err(|e| format!("reduced fold, static responses: {e}"))?;
        let mut r = DMatrix::from_column_slice(n, medial_eqs.len(), &statics);
        let m = integrator.mass();
        // The size of the static responses before the modes are taken out: what
        // is left of one below DEPENDENCE of it is round-off, not a direction.
        let full_size = (0..r.ncols())
            .map(|j| m.quadratic_form(r.column(j).as_slice()))
            .fold(0.0f64, f64::max);
        for _ in 0..2 {
            // Twice: classical Gram–Schmidt against Φ, repeated for round-off.
            let mr = apply(m, &r);
            let coeff = phi.transpose() * &mr;
            r -= &phi * coeff;
        }
        // M-orthonormalise the added vectors, dropping dependent directions.
        let mr = apply(m, &r);
        let gram = symmetrize(r.transpose() * &mr);
        let eig = SymmetricEigen::new(gram);
        let keep: Vec<usize> = (0..eig.eigenvalues.len())
            .filter(|&i| eig.eigenvalues[i] > DEPENDENCE * full_size)
            .collect();
        let whiten = DMatrix::from_fn(medial_eqs.len(), keep.len(), |i, j| {
            eig.eigenvectors[(i, keep[j])] / eig.eigenvalues[keep[j]].sqrt()
        });
        let mut columns: Vec<(f64, Vec<f64>)> = (0..n_modes)
            .map(|j| {
                (
                    modes.eigenvalues[j],
                    phi.column(j).iter().cloned().collect(),
                )
            })
            .collect();
        if !keep.is_empty() {
            // Diagonalise K on the added vectors (none are left if the modes span everything).
            let q = &r * whiten;
            let kq = apply(integrator.stiffness(), &q);
            let keig = SymmetricEigen::new(symmetrize(q.transpose() * &kq));
            let added = &q * &keig.eigenvectors;
            columns.extend((0..added.ncols()).map(|j| {
                (
                    keig.eigenvalues[j],
                    added.column(j).iter().cloned().collect(),
                )
            }));
        }
        columns.sort_by(|a, b| a.0.total_cmp(&b.0));
        let count = columns.len();
        let psi = DMatrix::from_fn(n, count, |i, j| columns[j].1[i]);
        let lambda: Vec<f64> = columns.iter().map(|c| c.0).collect();
        if let Some(bad) = lambda.iter().find(|l| !(l.is_finite() && **l > 0.0)) {
            return Err(format!(
                "reduced fold: a basis eigenvalue is {bad}; K must be positive definite"
            ));
        }
        let medial = DMatrix::from_fn(medial_eqs.len(), count, |i, j| psi[(medial_eqs[i], j)]);
        Ok(Self {
            psi,
            lambda,
            medial,
            n_modes,
            n_static: keep.len(),
        })
    }

    /// Number of reduced coordinates N.
    pub fn size(&self) -> usize {
        self.lambda.len()
    }
}

/// A X for a sparse symmetric A and a dense X.
fn apply(a: &SymMatrix, x: &DMatrix<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(x.nrows(), x.ncols());
    for j in 0..x.ncols() {
        let col: Vec<f64> = x.column(j).iter().cloned().collect();
        let mut y = vec![0.0; x.nrows()];
        a.mul_add(&col, 1.0, &mut y);
        out.set_column(j, &nalgebra::DVector::from_vec(y));
    }
    out
}

fn symmetrize(a: DMatrix<f64>) -> DMatrix<f64> {
    (&a + a.transpose()) * 0.5
}
