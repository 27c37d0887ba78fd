//! Sparse Cholesky (LLᵀ) on faer's low-level API: the symbolic analysis (AMD
//! ordering, elimination tree) once per pattern, shared through an `Arc`; the
//! numeric factor per matrix; solves with a work buffer allocated once.

use crate::assembly::SymMatrix;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, LltRef, SymbolicCholesky, SymmetricOrdering,
};
use faer::{Conj, MatMut, Par, Side};
use std::fmt;
use std::sync::Arc;

#[derive(Debug, Clone, PartialEq)]
pub enum CholeskyError {
    /// The matrix is not positive definite (a pivot ≤ 0).
    NotPositiveDefinite,
    /// faer could not allocate or analyse the pattern.
    Generic(String),
}

impl fmt::Display for CholeskyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CholeskyError::NotPositiveDefinite => write!(f, "the matrix is not positive definite"),
            CholeskyError::Generic(m) => write!(f, "sparse Cholesky failed: {m}"),
        }
    }
}
impl std::error::Error for CholeskyError {}

/// A numeric factorization A = L Lᵀ, immutable once made.
pub struct SparseCholesky {
    symbolic: Arc<SymbolicCholesky<usize>>,
    l_values: Vec<f64>,
}

impl fmt::Debug for SparseCholesky {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "SparseCholesky {{ n: {}, nnz(L): {} }}",
            self.symbolic.nrows(),
            self.l_values.len()
        )
    }
}

impl SparseCholesky {
    /// The symbolic analysis of `a`'s pattern (lower triangle is read), with the
    /// fill-reducing ordering that gives the smaller factor: AMD, or the natural
    /// order of the equations. AMD wins on the 2D sections; on extruded meshes,
    /// numbered level by level along z, the natural order is a band of two
    /// levels and gives about half AMD's fill (measured on the cantilever beam).
    pub fn analyse(a: &SymMatrix) -> Result<Arc<SymbolicCholesky<usize>>, CholeskyError> {
        Self::analyse_with(a, None)
    }

    /// As `analyse`, with a further candidate ordering (`order[new] = old`, e.g.
    /// nested dissection from the mesh geometry); the least fill wins.
    pub fn analyse_with(
        a: &SymMatrix,
        candidate: Option<&[usize]>,
    ) -> Result<Arc<SymbolicCholesky<usize>>, CholeskyError> {
        let analyse = |ord| {
            factorize_symbolic_cholesky(a.mat.symbolic(), Side::Lower, ord, Default::default())
                .map_err(|e| CholeskyError::Generic(format!("{e:?}")))
        };
        let mut best = analyse(SymmetricOrdering::Amd)?;
        let natural = analyse(SymmetricOrdering::Identity)?;
        if natural.len_val() < best.len_val() {
            best = natural;
        }
        if let Some(fwd) = candidate {
            if fwd.len() != a.n() {
                return Err(CholeskyError::Generic(format!(
                    "ordering of length {} for n = {}",
                    fwd.len(),
                    a.n()
                )));
            }
            let mut inv = vec![0usize; fwd.len()];
            for (new, &old) in fwd.iter().enumerate() {
                inv[old] = new;
            }
            let perm = faer::perm::PermRef::new_checked(fwd, &inv, fwd.len());
            let custom = analyse(SymmetricOrdering::Custom(perm))?;
            if custom.len_val() < best.len_val() {
                best = custom;
            }
        }
        Ok(Arc::new(best))
    }

    /// Factors `a`, which must have the pattern `symbolic` was made from.
    pub fn factor(
        symbolic: Arc<SymbolicCholesky<usize>>,
        a: &SymMatrix,
    ) -> Result<Self, CholeskyError> {
        let mut l_values = vec![0.0; symbolic.len_val()];
        let par = Par::Seq;
        let mut buf = MemBuffer::try_new(
            symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()),
        )
        .map_err(|e| CholeskyError::Generic(format!("{e:?}")))?;
        symbolic
            .factorize_numeric_llt::<f64>(
                &mut l_values,
                a.mat.as_ref(),
                Side::Lower,
                LltRegularization::default(),
                par,
                MemStack::new(&mut buf),
                Default::default(),
            )
            .map_err(|_| CholeskyError::NotPositiveDefinite)?;
        Ok(Self { symbolic, l_values })
    }

    /// Number of stored entries of L.
    pub fn nnz_l(&self) -> usize {
        self.l_values.len()
    }

    /// Work buffer for `solve_in_place` with one right-hand side.
    pub fn workspace(&self) -> MemBuffer {
        self.workspace_for(1)
    }

    /// Work buffer for `solve_columns_in_place` with `columns` right-hand sides.
    pub fn workspace_for(&self, columns: usize) -> MemBuffer {
        MemBuffer::new(
            self.symbolic
                .solve_in_place_scratch::<f64>(columns, Par::Seq),
        )
    }

    /// Solves A x = b in place; `work` comes from `workspace()`.
    pub fn solve_in_place(&self, b: &mut [f64], work: &mut MemBuffer) {
        self.solve_columns_in_place(b, 1, work);
    }

    /// Solves A X = B in place for `columns` right-hand sides stored one after
    /// the other in `b`; `work` comes from `workspace_for(columns)`.
    pub fn solve_columns_in_place(&self, b: &mut [f64], columns: usize, work: &mut MemBuffer) {
        let n = self.symbolic.nrows();
        let rhs = MatMut::from_column_major_slice_mut(b, n, columns);
        LltRef::new(&self.symbolic, &self.l_values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            Par::Seq,
            MemStack::new(work),
        );
    }
}
