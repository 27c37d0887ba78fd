//! The lowest modes of a problem near one already solved: the same M, a K
//! changed a little (the polyp's stiffness α_P on the same mesh, the four
//! levels of a factorial study), without a factor of its own.
//!
//! Generalized Davidson (Davidson 1975; Morgan & Scott 1986; Saad, Numerical
//! Methods for Large Eigenvalue Problems, 2nd ed. 2011, §11.2) in the
//! M-inner product: the search space starts from the Ritz vectors of every
//! problem solved so far (the first one's modes, then each nearby problem's:
//! a space that follows the change of K, so that a later level of a sweep
//! starts closer), the Rayleigh–Ritz pairs of the new K are taken from it, and
//! each pair that has not passed the backward-error test of the Lanczos solver
//! (the same test and tolerance) adds its residual r = K x − θ M x passed
//! through the old factor, (K_old − σM)⁻¹ r, all of them in one block solve.
//! With the old factor standing for the new operator this is inverse iteration
//! on a space that already holds the answer to first order in the change of K:
//! a few block solves with the old factor instead of a new factorization and a
//! new Krylov space. (Measured at 41 k DOFs, the study's polyp levels α_P 3 →
//! 4, 2, 5: 6–11 block solves and 0.5–1.2 s a level, against 2.8–3.3 s for a
//! factor and a Lanczos run; starting from the whole Krylov space of the first
//! problem, or adding the residuals of further Ritz pairs as guards, was
//! slower.)
//!
//! What it assumes: the change moves no eigenvalue past the old space's
//! wanted ones, so that the lowest Ritz values of the space are the lowest
//! modes (a change that did would be missed, as by any projection); the CLI
//! solves the first level of a sweep directly and the tests compare with that.

use super::modal::{backward_error_of_residual, dot, norm_1, KeptLanczos, TOLERANCE};
use super::{ModalError, Modes};
use crate::assembly::SymMatrix;
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

/// Most vectors the search space may grow to.
const MAX_SPACE: usize = 400;

/// A block of vectors, n entries each, one after the other (column-major).
struct Block {
    n: usize,
    data: Vec<f64>,
}

impl Block {
    fn new(n: usize, data: Vec<f64>) -> Self {
        Self { n, data }
    }
    fn cols(&self) -> usize {
        self.data.len() / self.n.max(1)
    }
    fn col(&self, i: usize) -> &[f64] {
        &self.data[i * self.n..(i + 1) * self.n]
    }
    fn mat(&self) -> MatRef<'_, f64> {
        MatRef::from_column_major_slice(&self.data, self.n, self.cols())
    }
    fn mat_mut(&mut self) -> MatMut<'_, f64> {
        let c = self.cols();
        MatMut::from_column_major_slice_mut(&mut self.data, self.n, c)
    }
    /// A times each column.
    fn times(&self, a: &SymMatrix) -> Block {
        let mut out = vec![0.0; self.data.len()];
        for (x, y) in self
            .data
            .chunks_exact(self.n)
            .zip(out.chunks_exact_mut(self.n))
        {
            a.mul_add(x, 1.0, y);
        }
        Block::new(self.n, out)
    }
    /// self · c (c: cols × k).
    fn times_small(&self, c: MatRef<'_, f64>) -> Block {
        let mut out = Block::new(self.n, vec![0.0; self.n * c.ncols()]);
        matmul(out.mat_mut(), Accum::Replace, self.mat(), c, 1.0, Par::Seq);
        out
    }
}

/// selfᵀ · b, the small matrix of the blocks' inner products.
fn inner(a: &Block, b: &Block) -> Mat<f64> {
    let mut c = Mat::zeros(a.cols(), b.cols());
    matmul(
        c.as_mut(),
        Accum::Replace,
        a.mat().transpose(),
        b.mat(),
        1.0,
        Par::Seq,
    );
    c
}

/// The M-orthonormal search space V with M V and K V.
struct Space {
    v: Block,
    mv: Block,
    kv: Block,
    /// H = Vᵀ K V, symmetrised, grown with the space.
    h: Mat<f64>,
}

impl Space {
    fn new(n: usize) -> Self {
        Self {
            v: Block::new(n, Vec::new()),
            mv: Block::new(n, Vec::new()),
            kv: Block::new(n, Vec::new()),
            h: Mat::zeros(0, 0),
        }
    }

    /// Adds the part of `t` (with M t = `mt`) M-orthogonal to the space
    /// (`m_orthogonalised`); returns how many columns were added.
    fn extend(&mut self, k: &SymMatrix, t: Block, mt: Block) -> usize {
        let (t, nmt) = m_orthogonalised(&self.v, &self.mv, t, mt);
        let nmt = nmt.data;
        let added = t.cols();
        if added == 0 {
            return 0;
        }
        let kt = t.times(k);
        // H grows by the new columns: [H, B; Bᵀ, D], B = Vᵀ K T, D = Tᵀ K T.
        let (s, c) = (self.v.cols(), added);
        let mut h = Mat::zeros(s + c, s + c);
        h.as_mut()
            .submatrix_mut(0, 0, s, s)
            .copy_from(self.h.as_ref());
        // K is symmetric: B once, mirrored; D averaged with its transpose.
        let (b, d) = (inner(&self.v, &kt), inner(&t, &kt));
        for i in 0..s {
            for j in 0..c {
                h[(i, s + j)] = b[(i, j)];
                h[(s + j, i)] = b[(i, j)];
            }
        }
        for i in 0..c {
            for j in 0..c {
                h[(s + i, s + j)] = 0.5 * (d[(i, j)] + d[(j, i)]);
            }
        }
        self.h = h;
        self.v.data.extend(t.data);
        self.mv.data.extend(nmt);
        self.kv.data.extend(kt.data);
        added
    }
}

/// The part of `t` (with M t = `mt`) M-orthogonal to the M-orthonormal `v`
/// (M v = `mv`), M-orthonormalised, and M times it: block classical
/// Gram–Schmidt twice ("twice is enough", Giraud et al. 2005), then column by
/// column within the block; columns with nothing left are dropped.
fn m_orthogonalised(v: &Block, mv: &Block, mut t: Block, mut mt: Block) -> (Block, Block) {
    let n = t.n;
    if v.cols() > 0 {
        for _ in 0..2 {
            let c = inner(mv, &t);
            matmul(t.mat_mut(), Accum::Add, v.mat(), c.as_ref(), -1.0, Par::Seq);
            matmul(
                mt.mat_mut(),
                Accum::Add,
                mv.mat(),
                c.as_ref(),
                -1.0,
                Par::Seq,
            );
        }
    }
    let (mut nt, mut nmt) = (Vec::new(), Vec::new());
    for j in 0..t.cols() {
        let (mut x, mut mx) = (t.col(j).to_vec(), mt.col(j).to_vec());
        let size = dot(&x, &mx).max(0.0).sqrt();
        for _ in 0..2 {
            for (q, mq) in nt.chunks_exact(n).zip(nmt.chunks_exact(n)) {
                let c = dot(&x, mq);
                x.iter_mut()
                    .zip(q)
                    .for_each(|(a, b): (&mut f64, &f64)| *a -= c * b);
                mx.iter_mut()
                    .zip(mq)
                    .for_each(|(a, b): (&mut f64, &f64)| *a -= c * b);
            }
        }
        let norm = dot(&x, &mx).max(0.0).sqrt();
        // Against the column's size after the block projection: the rest of
        // the block already held this direction to round-off.
        if norm.is_nan() || norm <= 1e-10 * size {
            continue;
        }
        nt.extend(x.iter().map(|a| a / norm));
        nmt.extend(mx.iter().map(|a| a / norm));
    }
    (Block::new(n, nt), Block::new(n, nmt))
}

/// The lowest `count` modes of (K, M), from `near`, the kept Lanczos solution of
/// (K_near, M) with K_near close to K; `near` keeps this problem's Ritz vectors
/// for the next one. Errors if the space reaches `MAX_SPACE` before every
/// pair's backward error is below the Lanczos tolerance.
pub fn nearby_modes(
    k: &SymMatrix,
    m: &SymMatrix,
    count: usize,
    near: &mut KeptLanczos,
) -> Result<Modes, ModalError> {
    let n = k.n();
    if count > n || count == 0 {
        return Err(ModalError::TooManyModes { asked: count, n });
    }
    let norms = [norm_1(k), norm_1(m)];
    let mut space = Space::new(n);
    // The space starts as the kept Ritz vectors, M-orthonormalised by `extend`.
    let start = Block::new(n, near.kept_pairs.clone());
    let m_start = Block::new(n, near.kept_m_pairs.clone());
    space.extend(k, start, m_start);
    loop {
        let s = space.v.cols();
        let eig = nalgebra::DMatrix::from_fn(s, s, |i, j| space.h[(i, j)]).symmetric_eigen();
        let mut order: Vec<usize> = (0..s).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let pairs: Vec<usize> = order.into_iter().take(count).collect();
        let theta: Vec<f64> = pairs.iter().map(|&i| eig.eigenvalues[i]).collect();
        let y = Mat::from_fn(s, pairs.len(), |r, c| eig.eigenvectors[(r, pairs[c])]);
        let x = space.v.times_small(y.as_ref());
        let (kx, mx) = (
            space.kv.times_small(y.as_ref()),
            space.mv.times_small(y.as_ref()),
        );
        let mut residuals = Vec::new();
        let mut worst = if s < count { f64::INFINITY } else { 0.0f64 };
        for (j, &th) in theta.iter().enumerate() {
            let r: Vec<f64> = kx
                .col(j)
                .iter()
                .zip(mx.col(j))
                .map(|(a, b)| a - th * b)
                .collect();
            let error = backward_error_of_residual(norms, th, x.col(j), &r);
            // A NaN (a K with NaN entries) never passes and is kept as the worst.
            let error = if error.is_nan() { f64::INFINITY } else { error };
            worst = worst.max(error);
            if error > TOLERANCE {
                residuals.extend(r);
            }
        }
        if worst <= TOLERANCE {
            let modes = Modes {
                eigenvalues: theta,
                vectors: (0..count).map(|j| x.col(j).to_vec()).collect(),
            };
            // The next problem starts from these pairs and the earlier problems'.
            near.kept_pairs.splice(0..0, x.data.iter().copied());
            near.kept_m_pairs.splice(0..0, mx.data.iter().copied());
            return Ok(modes);
        }
        let mut t = Block::new(n, residuals);
        let columns = t.cols();
        if s + columns > MAX_SPACE.min(n) {
            return Err(ModalError::NotConverged {
                modes: count,
                krylov: s,
                worst_backward_error: worst,
            });
        }
        let mut work = near.factor.workspace_for(columns);
        near.factor
            .solve_columns_in_place(&mut t.data, columns, &mut work);
        let mt = t.times(m);
        if space.extend(k, t, mt) == 0 {
            // Nothing new to add: the space cannot improve the pairs.
            return Err(ModalError::NotConverged {
                modes: count,
                krylov: s,
                worst_backward_error: worst,
            });
        }
    }
}
