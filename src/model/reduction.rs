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
//! the fold already has. Further fixed load shapes (the faces' pressures,
//! `face_pressures`) add their static responses the same way, in place of as
//! many of the highest modes, so that the basis keeps its size. The basis is
//! then diagonalised (M-orthonormal, Ψᵀ K Ψ = diag λ) so that each coordinate
//! steps on its own.

use super::basis_cache;
use super::fold::MAX_DENSE_ENTRIES;
use crate::assembly::SymMatrix;
use crate::solver::{bounded_eigen, lowest_modes, lowest_modes_ordered, Newmark};
use nalgebra::{DMatrix, SymmetricEigen};
use std::path::Path;

/// Relative size below which an M-eigenvalue of the added vectors counts as
/// dependence (a static response already in the span): its direction is dropped.
const DEPENDENCE: f64 = 1e-10;

/// The symmetric eigendecomposition of `m` (bounded: `solver::bounded_eigen`), its
/// failure named for the matrix `what`.
fn bounded_eigen(
    m: DMatrix<f64>,
    what: &str,
) -> Result<SymmetricEigen<f64, nalgebra::Dyn>, String> {
    bounded_eigen::symmetric_eigen(m).map_err(|e| format!("reduced fold, {what}: {e}"))
}

#[derive(Debug, Clone)]
pub struct ReducedBasis {
    /// Ψ (n × N): M-orthonormal, Ψᵀ K Ψ = diag(λ), λ ascending.
    pub psi: DMatrix<f64>,
    /// λ = ω² of each coordinate [rad²/s²].
    pub lambda: Vec<f64>,
    /// Rows of Ψ at the medial (U, V) equations, node-major (2m × N).
    pub medial: DMatrix<f64>,
    /// Its transpose Ψ_mᵀ (N × 2m), stored for the generalized load Ψ_mᵀ f_m: a
    /// product by rows of a column-major matrix is a dot product per column,
    /// slower at these sizes than the column sweep of `dense::mul`.
    pub medial_t: DMatrix<f64>,
    /// Its V rows, where contact acts (m × N).
    pub contact: DMatrix<f64>,
    /// rᵢ: the largest medial displacement of basis vector i per unit
    /// coordinate [m/(m·kg^½)] (1 where it has none): the scale of Model
    /// Exchange's states.
    pub reach: Vec<f64>,
    /// Free-vibration modes kept, and static vectors added.
    pub n_modes: usize,
    pub n_static: usize,
}

/// Which vibration modes the basis keeps beside the medial static responses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BasisKind {
    /// The free fold's lowest modes (modal truncation augmentation).
    Augmented,
    /// The lowest modes of the fold with its medial DOFs held (Craig & Bampton
    /// 1968, "Coupling of substructures for dynamic analyses", AIAA J. 6(7)): with
    /// the static responses (the constraint modes' span) the medial surface moves
    /// as the full fold's would under any medial load, and the interior modes
    /// describe what moves behind it.
    CraigBampton,
}

impl ReducedBasis {
    /// The basis of the fold whose K, M are `integrator`'s, loaded at `medial_eqs`
    /// (the (U, V) equations of the medial nodes, flattened node-major) and by the
    /// fixed load shapes `loads` (each on all n equations): the `n_modes` modes of
    /// `kind` less one per load shape, the medial static responses and those of
    /// the load shapes, M-orthonormalised and diagonalised by a Rayleigh–Ritz
    /// step on their span.
    pub fn build(
        integrator: &mut Newmark,
        medial_eqs: &[usize],
        loads: &[&[f64]],
        n_modes: usize,
        kind: BasisKind,
    ) -> Result<Self, String> {
        let n = integrator.n();
        // A load shape's static response takes the place of a mode: the size stays
        // what `n_modes` says (Model Exchange declares it).
        let n_modes = n_modes.saturating_sub(loads.len());
        let width = n_modes.min(n) + medial_eqs.len() + loads.len();
        // Ψ is n × N and its build holds a few matrices of that size.
        if n.saturating_mul(width) > MAX_DENSE_ENTRIES {
            return Err(format!(
                "reduced fold: the basis would be {n} × {width} ({} M entries), more than \
                 {} M; use fewer n_modes or a coarser mesh",
                n * width / 1_000_000,
                MAX_DENSE_ENTRIES / 1_000_000
            ));
        }
        let phi = match kind {
            BasisKind::Augmented => {
                let count = n_modes.min(n);
                let modes = lowest_modes_ordered(
                    integrator.stiffness(),
                    integrator.mass(),
                    count,
                    integrator.ordering(),
                )
                .map_err(|e| format!("reduced fold, modes: {e}"))?;
                DMatrix::from_fn(n, count, |i, j| modes.vectors[j][i])
            }
            BasisKind::CraigBampton => {
                let interior: Vec<usize> = (0..n).filter(|e| !medial_eqs.contains(e)).collect();
                let count = n_modes.min(interior.len());
                let k = principal_submatrix(integrator.stiffness(), &interior);
                let m = principal_submatrix(integrator.mass(), &interior);
                let modes = lowest_modes(&k, &m, count)
                    .map_err(|e| format!("reduced fold, fixed-interface modes: {e}"))?;
                let mut phi = DMatrix::zeros(n, count);
                for (j, v) in modes.vectors.iter().enumerate() {
                    for (r, &e) in interior.iter().enumerate() {
                        phi[(e, j)] = v[r];
                    }
                }
                phi
            }
        };
        let n_modes = phi.ncols();
        // Static responses to unit loads on the medial DOFs, less their part in
        // span Φ (Gram–Schmidt in M, twice for round-off).
        let statics = integrator
            .static_columns(medial_eqs)
            .map_err(|e| format!("reduced fold, static responses: {e}"))?;
        let mut r = DMatrix::zeros(n, medial_eqs.len() + loads.len());
        r.columns_mut(0, medial_eqs.len()).copy_from_slice(&statics);
        // The size of the static responses before the modes are taken out: what
        // is left of one below DEPENDENCE of it is round-off, not a direction.
        let full_size = (0..medial_eqs.len())
            .map(|j| integrator.mass().quadratic_form(r.column(j).as_slice()))
            .fold(0.0f64, f64::max);
        // A load shape's response, whose own scale is its load's (a face's area),
        // is brought to that size first, so that the test of dependence is the same.
        for (j, f) in loads.iter().enumerate() {
            let u = integrator
                .static_solve(f)
                .map_err(|e| format!("reduced fold, static response to a load shape: {e}"))?;
            let size = integrator.mass().quadratic_form(&u);
            if !(size.is_finite() && size > 0.0) {
                return Err("reduced fold: a load shape has no static response".into());
            }
            let scale = if full_size > 0.0 {
                (full_size / size).sqrt()
            } else {
                1.0
            };
            r.set_column(
                medial_eqs.len() + j,
                &nalgebra::DVector::from_iterator(n, u.iter().map(|v| v * scale)),
            );
        }
        let m = integrator.mass();
        for _ in 0..2 {
            let mr = apply(m, &r);
            let coeff = phi.transpose() * &mr;
            r -= &phi * coeff;
        }
        // M-orthonormalise the added vectors, dropping dependent directions.
        let mr = apply(m, &r);
        let gram = symmetrize(r.transpose() * &mr);
        let eig = bounded_eigen(gram, "the added vectors' Gram matrix")?;
        let keep: Vec<usize> = (0..eig.eigenvalues.len())
            .filter(|&i| eig.eigenvalues[i] > DEPENDENCE * full_size)
            .collect();
        let whiten = DMatrix::from_fn(r.ncols(), keep.len(), |i, j| {
            eig.eigenvectors[(i, keep[j])] / eig.eigenvalues[keep[j]].sqrt()
        });
        let mut t = DMatrix::zeros(n, n_modes + keep.len());
        t.columns_mut(0, n_modes).copy_from(&phi);
        if !keep.is_empty() {
            t.columns_mut(n_modes, keep.len()).copy_from(&(&r * whiten));
        }
        // Rayleigh–Ritz on span T (M-orthonormal): Ψ = T Y with Yᵀ (Tᵀ K T) Y = diag λ.
        let kt = apply(integrator.stiffness(), &t);
        let keig = bounded_eigen(symmetrize(t.transpose() * &kt), "the reduced stiffness")?;
        let mut order: Vec<usize> = (0..keig.eigenvalues.len()).collect();
        order.sort_by(|&a, &b| keig.eigenvalues[a].total_cmp(&keig.eigenvalues[b]));
        let y = DMatrix::from_fn(order.len(), order.len(), |i, j| {
            keig.eigenvectors[(i, order[j])]
        });
        let psi = &t * y;
        let lambda: Vec<f64> = order.iter().map(|&k| keig.eigenvalues[k]).collect();
        if let Some(bad) = lambda.iter().find(|l| !(l.is_finite() && **l > 0.0)) {
            return Err(format!(
                "reduced fold: a basis eigenvalue is {bad}; K must be positive definite"
            ));
        }
        Ok(Self::from_parts(
            psi,
            lambda,
            medial_eqs,
            n_modes,
            keep.len(),
        ))
    }

    /// The basis of `build` with a cache (`basis_cache`): loaded from `dir` when
    /// it holds this fold's basis, else built and stored there. The second value
    /// says what happened to the cache, for the log (None without one).
    pub fn build_cached(
        integrator: &mut Newmark,
        medial_eqs: &[usize],
        loads: &[&[f64]],
        n_modes: usize,
        kind: BasisKind,
        dir: Option<&Path>,
    ) -> Result<(Self, Option<basis_cache::CacheNote>), String> {
        let Some(dir) = dir else {
            return Ok((
                Self::build(integrator, medial_eqs, loads, n_modes, kind)?,
                None,
            ));
        };
        let key = basis_cache::key(
            integrator.stiffness(),
            integrator.mass(),
            medial_eqs,
            loads,
            n_modes,
            kind,
        );
        let ignored = match basis_cache::load(dir, &key, integrator.n()) {
            Ok(Some(s)) => {
                let note = basis_cache::CacheNote {
                    message: format!(
                        "reduced basis loaded from {}",
                        basis_cache::path(dir, &key).display()
                    ),
                    warning: false,
                };
                let basis = Self::from_parts(s.psi, s.lambda, medial_eqs, s.n_modes, s.n_static);
                return Ok((basis, Some(note)));
            }
            Ok(None) => None,
            Err(why) => Some(why),
        };
        let basis = Self::build(integrator, medial_eqs, loads, n_modes, kind)?;
        let stored = basis_cache::store(
            dir,
            &key,
            &basis.psi,
            &basis.lambda,
            basis.n_modes,
            basis.n_static,
        );
        let (mut message, mut warning) = match stored {
            Ok(file) => (
                format!("reduced basis built and stored in {}", file.display()),
                false,
            ),
            Err(e) => (
                format!("reduced basis built; it could not be stored ({e})"),
                true,
            ),
        };
        if let Some(why) = ignored {
            message = format!("cached basis ignored ({why}); {message}");
            warning = true;
        }
        Ok((basis, Some(basis_cache::CacheNote { message, warning })))
    }

    /// The basis Ψ, λ on a fold loaded at `medial_eqs`, with the rows and scales
    /// the step reads.
    fn from_parts(
        psi: DMatrix<f64>,
        lambda: Vec<f64>,
        medial_eqs: &[usize],
        n_modes: usize,
        n_static: usize,
    ) -> Self {
        let count = lambda.len();
        let medial = DMatrix::from_fn(medial_eqs.len(), count, |i, j| psi[(medial_eqs[i], j)]);
        let contact = DMatrix::from_fn(medial_eqs.len() / 2, count, |k, j| medial[(2 * k + 1, j)]);
        let reach = (0..count)
            .map(|j| {
                let r = medial.column(j).iter().fold(0.0f64, |m, v| m.max(v.abs()));
                if r > 0.0 {
                    r
                } else {
                    1.0
                }
            })
            .collect();
        Self {
            psi,
            lambda,
            medial_t: medial.transpose(),
            medial,
            contact,
            reach,
            n_modes,
            n_static,
        }
    }

    /// Number of reduced coordinates N.
    pub fn size(&self) -> usize {
        self.lambda.len()
    }
}

/// A restricted to the equations `keep` (in that order).
fn principal_submatrix(a: &SymMatrix, keep: &[usize]) -> SymMatrix {
    let mut new = vec![usize::MAX; a.n()];
    for (k, &e) in keep.iter().enumerate() {
        new[e] = k;
    }
    let sym = a.mat.symbolic();
    let (ptr, rows, vals) = (sym.col_ptr(), sym.row_idx(), a.mat.val());
    let mut triplets = Vec::new();
    for j in 0..a.n() {
        for k in ptr[j]..ptr[j + 1] {
            let (r, c) = (new[rows[k]], new[j]);
            if r != usize::MAX && c != usize::MAX {
                triplets.push(faer::sparse::Triplet::new(r, c, vals[k]));
            }
        }
    }
    SymMatrix {
        mat: faer::sparse::SparseColMat::try_new_from_triplets(keep.len(), keep.len(), &triplets)
            .expect("indices in range"),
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
