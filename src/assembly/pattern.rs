//! The sparsity pattern of symmetric global matrices, built once from the
//! element connectivity with faer's `try_new_from_indices` (which returns the
//! argsort), then refilled for each matrix with `new_from_argsort` (duplicates
//! summed). All matrices of one mesh share this pattern, so linear combinations
//! such as K̂ = a K + b M are combinations of value arrays.

use super::DofMap;
use faer::sparse::{Argsort, Pair, SparseColMat, SymbolicSparseColMat};
use nalgebra::SMatrix;

/// A symmetric sparse matrix stored in full (both triangles) on a shared pattern.
#[derive(Debug, Clone)]
pub struct SymMatrix {
    pub mat: SparseColMat<usize, f64>,
}

impl SymMatrix {
    pub fn n(&self) -> usize {
        self.mat.nrows()
    }
    pub fn values(&self) -> &[f64] {
        self.mat.val()
    }
    /// y ← y + s A x.
    pub fn mul_add(&self, x: &[f64], s: f64, y: &mut [f64]) {
        let sym = self.mat.symbolic();
        let (ptr, rows, vals) = (sym.col_ptr(), sym.row_idx(), self.mat.val());
        for j in 0..self.n() {
            let xj = s * x[j];
            for k in ptr[j]..ptr[j + 1] {
                y[rows[k]] += vals[k] * xj;
            }
        }
    }
    /// out ← out + A x + B y for B on the same pattern: one pass over the
    /// shared indices (the Newmark right-hand side needs M·x + K·y every step).
    pub fn mul_add_pair(&self, x: &[f64], other: &SymMatrix, y: &[f64], out: &mut [f64]) {
        let sym = self.mat.symbolic();
        let (ptr, rows) = (sym.col_ptr(), sym.row_idx());
        let (va, vb) = (self.mat.val(), other.mat.val());
        assert_eq!(va.len(), vb.len(), "matrices must share one pattern");
        for j in 0..self.n() {
            let (xj, yj) = (x[j], y[j]);
            for k in ptr[j]..ptr[j + 1] {
                out[rows[k]] += va[k] * xj + vb[k] * yj;
            }
        }
    }

    /// xᵀ A x.
    pub fn quadratic_form(&self, x: &[f64]) -> f64 {
        let mut y = vec![0.0; self.n()];
        self.mul_add(x, 1.0, &mut y);
        x.iter().zip(&y).map(|(a, b)| a * b).sum()
    }
    /// Σ cᵢ Aᵢ for matrices on the same pattern.
    pub fn combine(terms: &[(f64, &SymMatrix)]) -> SymMatrix {
        let first = terms[0].1;
        let mut vals = vec![0.0; first.values().len()];
        for (c, m) in terms {
            assert_eq!(
                m.values().len(),
                vals.len(),
                "matrices must share one pattern"
            );
            for (v, x) in vals.iter_mut().zip(m.values()) {
                *v += c * x;
            }
        }
        let sym = first.mat.symbolic().to_owned().expect("pattern copy");
        SymMatrix {
            mat: SparseColMat::new(sym, vals),
        }
    }
}

/// The pattern of one mesh's global matrices.
pub struct SparsePattern {
    n: usize,
    symbolic: SymbolicSparseColMat<usize>,
    argsort: Argsort<usize>,
    /// Number of (row, col) entries each element contributes, in scatter order.
    n_entries: usize,
}

impl SparsePattern {
    /// Builds the pattern from each element's equation numbers (None = fixed).
    pub fn new<const N: usize>(dofs: &DofMap, elements: &[[Option<usize>; N]]) -> Self {
        let mut idx = Vec::with_capacity(elements.len() * N * N);
        for eqs in elements {
            for r in eqs.iter().flatten() {
                for c in eqs.iter().flatten() {
                    idx.push(Pair::new(*r, *c));
                }
            }
        }
        let n = dofs.n_free();
        let (symbolic, argsort) =
            SymbolicSparseColMat::try_new_from_indices(n, n, &idx).expect("indices are in range");
        Self {
            n,
            symbolic,
            argsort,
            n_entries: idx.len(),
        }
    }

    pub fn n(&self) -> usize {
        self.n
    }
    pub fn nnz(&self) -> usize {
        self.symbolic.compute_nnz()
    }

    /// Sums the element matrices into the pattern; `elements` must be the same
    /// equation lists, in the same order, as given to `new`.
    pub fn assemble<const N: usize>(
        &self,
        elements: &[[Option<usize>; N]],
        mut element_matrix: impl FnMut(usize) -> SMatrix<f64, N, N>,
    ) -> SymMatrix {
        let mut vals = Vec::with_capacity(self.n_entries);
        for (e, eqs) in elements.iter().enumerate() {
            let ke = element_matrix(e);
            for (r, er) in eqs.iter().enumerate() {
                if er.is_none() {
                    continue;
                }
                for (c, ec) in eqs.iter().enumerate() {
                    if ec.is_some() {
                        vals.push(ke[(r, c)]);
                    }
                }
            }
        }
        assert_eq!(
            vals.len(),
            self.n_entries,
            "element list differs from the pattern's"
        );
        let mat = SparseColMat::new_from_argsort(self.symbolic.clone(), &self.argsort, &vals)
            .expect("values match the pattern");
        SymMatrix { mat }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duplicates_are_summed_and_fixed_dofs_dropped() {
        // Three 1-DOF "elements" on nodes (0,1), (1,2), (1,2) with node 0 fixed.
        let dofs = DofMap::new(3, 1, &[0]);
        let elems: Vec<[Option<usize>; 2]> = [[0, 1], [1, 2], [1, 2]]
            .iter()
            .map(|n| dofs.element_eqs::<2>(n))
            .collect();
        let pat = SparsePattern::new(&dofs, &elems);
        let k = pat.assemble(&elems, |_| SMatrix::<f64, 2, 2>::new(1.0, -1.0, -1.0, 1.0));
        assert_eq!(pat.n(), 2);
        let dense = k.mat.to_dense();
        // Node 1 gets 1 (first element) + 1 + 1; coupling (1,2) gets −2.
        assert_eq!(dense[(0, 0)], 3.0);
        assert_eq!(dense[(0, 1)], -2.0);
        assert_eq!(dense[(1, 1)], 2.0);
    }

    #[test]
    fn fused_product_equals_two_products() {
        let dofs = DofMap::new(4, 1, &[]);
        let elems: Vec<[Option<usize>; 2]> = [[0, 1], [1, 2], [2, 3]]
            .iter()
            .map(|n| dofs.element_eqs::<2>(n))
            .collect();
        let pat = SparsePattern::new(&dofs, &elems);
        let a = pat.assemble(&elems, |e| {
            SMatrix::<f64, 2, 2>::new(2.0, -1.0, -1.0, 2.0 + e as f64)
        });
        let b = pat.assemble(&elems, |e| {
            SMatrix::<f64, 2, 2>::new(1.0, 0.5, 0.5, 1.0) * (e + 1) as f64
        });
        let (x, y) = ([1.0, -2.0, 0.5, 3.0], [0.3, 0.1, -1.0, 2.0]);
        let mut fused = vec![0.0; 4];
        a.mul_add_pair(&x, &b, &y, &mut fused);
        let mut two = vec![0.0; 4];
        a.mul_add(&x, 1.0, &mut two);
        b.mul_add(&y, 1.0, &mut two);
        for (f, t) in fused.iter().zip(&two) {
            assert!((f - t).abs() < 1e-14);
        }
    }
}
