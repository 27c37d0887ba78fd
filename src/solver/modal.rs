//! Natural frequencies and mode shapes from K φ = ω² M φ (thesis eq. 2.8),
//! symmetric generalized, lowest modes first, φ normalised so that φᵀ M φ = 1.
//!
//! * `lanczos_modes`: shift-invert Lanczos in the M-inner product on faer's
//!   sparse Cholesky of K − σM, with full reorthogonalisation; the Krylov space
//!   grows until every wanted Ritz pair has a small residual.
//! * `dense_modes`: M = L Lᵀ (dense Cholesky), the standard problem
//!   L⁻¹ K L⁻ᵀ y = λ y (faer's self-adjoint eigendecomposition), φ = L⁻ᵀ y:
//!   for small problems and as the cross-check of the sparse path.

use super::tridiagonal::{dense_tridiagonal, tridiagonal_eigen};
use super::{CholeskyError, SparseCholesky};
use crate::assembly::SymMatrix;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, Par, Side};
use std::fmt;

/// Eigenpairs, ascending: λ = ω² [rad²/s²] and M-normalised vectors.
#[derive(Debug, Clone)]
pub struct Modes {
    pub eigenvalues: Vec<f64>,
    pub vectors: Vec<Vec<f64>>,
}

impl Modes {
    /// f = √λ / 2π [Hz] (0 for λ ≤ 0: rigid-body modes).
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.eigenvalues
            .iter()
            .map(|&l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect()
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum ModalError {
    /// More modes asked than the problem has.
    TooManyModes {
        asked: usize,
        n: usize,
    },
    Factor(CholeskyError),
    Dense(String),
    /// The Krylov space reached its limit before the residuals fell below tolerance.
    NotConverged {
        modes: usize,
        krylov: usize,
        worst_backward_error: f64,
    },
}

impl fmt::Display for ModalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModalError::TooManyModes { asked, n } => write!(f, "{asked} modes asked of a problem with {n} DOFs"),
            ModalError::Factor(e) => write!(f, "K − σM: {e}"),
            ModalError::Dense(m) => write!(f, "dense eigensolver: {m}"),
            ModalError::NotConverged { modes, krylov, worst_backward_error } => write!(
                f,
                "Lanczos did not converge for {modes} modes with a Krylov space of {krylov}: worst backward error {worst_backward_error:e}"
            ),
        }
    }
}
impl std::error::Error for ModalError {}

pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Largest absolute column sum ‖A‖₁.
pub(super) fn norm_1(a: &SymMatrix) -> f64 {
    let sym = a.mat.symbolic();
    let (ptr, vals) = (sym.col_ptr(), a.values());
    (0..a.n())
        .map(|j| {
            vals[ptr[j]..ptr[j + 1]]
                .iter()
                .map(|v| v.abs())
                .sum::<f64>()
        })
        .fold(0.0, f64::max)
}

/// Normwise backward error of an eigenpair, ‖K φ − λ M φ‖₁ / ((‖K‖₁ + |λ| ‖M‖₁) ‖φ‖₁):
/// the relative perturbation of K and M for which (λ, φ) is exact. Unlike
/// ‖Kφ − λMφ‖/‖Kφ‖ it does not grow with the condition number of K (a
/// slender beam's axial/bending stiffness ratio).
pub fn backward_error(k: &SymMatrix, m: &SymMatrix, lambda: f64, phi: &[f64]) -> f64 {
    backward_error_normed(k, m, [norm_1(k), norm_1(m)], lambda, phi)
}

/// As `backward_error`, with ‖K‖₁ and ‖M‖₁ given (computed once for many pairs).
pub(super) fn backward_error_normed(
    k: &SymMatrix,
    m: &SymMatrix,
    norms: [f64; 2],
    lambda: f64,
    phi: &[f64],
) -> f64 {
    let (mut kp, mut mp) = (vec![0.0; phi.len()], vec![0.0; phi.len()]);
    k.mul_add(phi, 1.0, &mut kp);
    m.mul_add(phi, 1.0, &mut mp);
    let r: Vec<f64> = kp.iter().zip(&mp).map(|(a, b)| a - lambda * b).collect();
    backward_error_of_residual(norms, lambda, phi, &r)
}

/// The backward error of (λ, φ) from its residual r = K φ − λ M φ.
pub(super) fn backward_error_of_residual(
    [norm_k, norm_m]: [f64; 2],
    lambda: f64,
    phi: &[f64],
    r: &[f64],
) -> f64 {
    let r: f64 = r.iter().map(|v| v.abs()).sum();
    let x: f64 = phi.iter().map(|v| v.abs()).sum();
    r / ((norm_k + lambda.abs() * norm_m) * x).max(f64::MIN_POSITIVE)
}

/// Lowest `count` modes by dense generalized eigendecomposition.
pub fn dense_modes(k: &SymMatrix, m: &SymMatrix, count: usize) -> Result<Modes, ModalError> {
    let n = k.n();
    if count > n {
        return Err(ModalError::TooManyModes { asked: count, n });
    }
    let (kd, md) = (k.mat.to_dense(), m.mat.to_dense());
    let llt = md
        .llt(Side::Lower)
        .map_err(|e| ModalError::Dense(format!("M is not positive definite: {e:?}")))?;
    let l = llt.L();
    // C = L⁻¹ K L⁻ᵀ = L⁻¹ (L⁻¹ K)ᵀ since K is symmetric.
    let mut x = kd.clone();
    solve_lower_triangular_in_place(l, x.as_mut(), Par::Seq);
    let mut c: Mat<f64> = x.transpose().to_owned();
    solve_lower_triangular_in_place(l, c.as_mut(), Par::Seq);
    let c = Mat::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
    let evd = c
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| ModalError::Dense(format!("{e:?}")))?;
    let (s, u) = (evd.S().column_vector(), evd.U());
    let mut y = u.subcols(0, count).to_owned();
    solve_upper_triangular_in_place(l.transpose(), y.as_mut(), Par::Seq);
    Ok(Modes {
        eigenvalues: (0..count).map(|i| s[i]).collect(),
        vectors: (0..count)
            .map(|j| (0..n).map(|i| y[(i, j)]).collect())
            .collect(),
    })
}

/// Backward error below which a Ritz pair counts as converged.
pub(super) const TOLERANCE: f64 = 1e-12;
/// Largest Krylov space tried, or three times the modes asked if larger (a
/// reduced 3D basis of 400 modes needs more than 800: the 3D fold's spectrum
/// is dense, its 160th mode at 580 Hz).
const MAX_KRYLOV: usize = 800;
/// Most entries of the Krylov basis (the vectors q and M q are kept, 8 bytes
/// each: 5·10⁷ are 800 MB together): the space is cut there on a big fold.
const MAX_KRYLOV_ENTRIES: usize = 50_000_000;
/// And never beyond this many vectors (each convergence check is a dense
/// eigenproblem of the space's size).
const MAX_KRYLOV_ABSOLUTE: usize = 3_000;

/// Lowest `count` modes above the shift σ [rad²/s²] (σ < 0 when K is singular)
/// by shift-invert Lanczos.
pub fn lanczos_modes(
    k: &SymMatrix,
    m: &SymMatrix,
    count: usize,
    shift: f64,
) -> Result<Modes, ModalError> {
    lanczos_modes_ordered(k, m, count, shift, None)
}

/// As `lanczos_modes`, offering the Cholesky analysis a candidate ordering.
pub fn lanczos_modes_ordered(
    k: &SymMatrix,
    m: &SymMatrix,
    count: usize,
    shift: f64,
    ordering: Option<&[usize]>,
) -> Result<Modes, ModalError> {
    lanczos_modes_kept(k, m, count, shift, ordering).map(|kept| kept.modes)
}

/// A shift-invert Lanczos solution kept with what made it, the factor of
/// K − σM, for nearby problems: the same M and a K changed a little (a polyp's
/// stiffness on the same mesh), solved from it without a factor of their own
/// (`nearby_modes`, which keeps each problem's Ritz vectors here for the next).
pub struct KeptLanczos {
    pub modes: Modes,
    pub(super) factor: SparseCholesky,
    /// The Ritz vectors of every problem solved from it so far, newest first
    /// (n entries a vector, one after the other): the start of the next one's
    /// space; and M times them.
    pub(super) kept_pairs: Vec<f64>,
    pub(super) kept_m_pairs: Vec<f64>,
}

/// As `lanczos_modes_ordered`, keeping the factor.
pub fn lanczos_modes_kept(
    k: &SymMatrix,
    m: &SymMatrix,
    count: usize,
    shift: f64,
    ordering: Option<&[usize]>,
) -> Result<KeptLanczos, ModalError> {
    let n = k.n();
    if count > n {
        return Err(ModalError::TooManyModes { asked: count, n });
    }
    let shifted = if shift == 0.0 {
        k.clone()
    } else {
        SymMatrix::combine(&[(1.0, k), (-shift, m)])
    };
    let factor = SparseCholesky::factor(
        match ordering {
            Some(order) => SparseCholesky::analyse_candidate(&shifted, order),
            None => SparseCholesky::analyse_with(&shifted, None),
        }
        .map_err(ModalError::Factor)?,
        &shifted,
    )
    .map_err(ModalError::Factor)?;
    let mut work = factor.workspace();
    let modes = lanczos_grow(k, m, &factor, &mut work, count, shift)?;
    let kept_pairs: Vec<f64> = modes.vectors.concat();
    let kept_m_pairs: Vec<f64> = modes
        .vectors
        .iter()
        .flat_map(|x| {
            let mut y = vec![0.0; n];
            m.mul_add(x, 1.0, &mut y);
            y
        })
        .collect();
    Ok(KeptLanczos {
        modes,
        factor,
        kept_pairs,
        kept_m_pairs,
    })
}

/// Steps between convergence checks of the growing Krylov space: every second
/// step for a few modes (a 3D fold's four: each check is a small tridiagonal
/// eigenproblem, each step a solve with the big factor), every tenth for many
/// (a reduced basis of 160: the check's O(s³) grows).
fn check_every(count: usize) -> usize {
    (count / 4).clamp(2, 10)
}

/// Ritz pairs (λ, vector) of the wanted `count` modes from the tridiagonal
/// T = tridiag(β, α, β) and the basis `q` (the Krylov vectors one after the
/// other, column-major n × s), with the Lanczos residual estimate
/// |β_last s_last,i| / |θ_i| of each. The test needs only the eigenvalues of T
/// and their eigenvectors' last components (`tridiagonal_eigen`, O(s²)); the
/// vectors, when asked, from a dense eigendecomposition of T and one product Q S.
fn ritz(
    alpha: &[f64],
    beta: &[f64],
    q: &[f64],
    count: usize,
    shift: f64,
    with_vectors: bool,
) -> (Vec<f64>, Vec<Vec<f64>>, f64) {
    let s = alpha.len();
    let b_last = if beta.len() >= s { beta[s - 1] } else { 0.0 };
    // θ, the last row of T's eigenvector matrix, and (with vectors) all of it.
    let (theta, last_row, u) = if with_vectors {
        // nalgebra's QR iteration: its eigenvectors of the clustered small θ
        // (the highest of 400 3D modes) are accurate enough for a backward
        // error of 1e-12; faer's divide-and-conquer ones were not (4e-11).
        let t = dense_tridiagonal(alpha, &beta[..s - 1]);
        let eig = t.symmetric_eigen();
        let theta: Vec<f64> = eig.eigenvalues.iter().copied().collect();
        let last_row = (0..s).map(|i| eig.eigenvectors[(s - 1, i)]).collect();
        (theta, last_row, Some(eig.eigenvectors))
    } else {
        let (theta, mut z) = tridiagonal_eigen(alpha, &beta[..s - 1], &[s - 1])
            .expect("QL converges on a symmetric tridiagonal");
        (theta, z.swap_remove(0), None)
    };
    let mut order: Vec<usize> = (0..s).collect();
    order.sort_by(|&a, &b| theta[b].total_cmp(&theta[a])); // largest θ first
    let wanted: Vec<usize> = order.into_iter().take(count).collect();
    let estimate = wanted
        .iter()
        .map(|&i| (b_last * last_row[i]).abs() / theta[i].abs())
        .fold(0.0f64, f64::max);
    let lambdas = wanted.iter().map(|&i| shift + 1.0 / theta[i]).collect();
    let vectors = match u {
        Some(u) => {
            let n = q.len() / s.max(1);
            // x_i = Σ_c u_ci q_c, summed in the order of c as before (the same
            // vectors to the bit), a block of rows at a time so that the block
            // of every q_c stays in cache across all wanted i.
            let mut x = vec![vec![0.0; n]; wanted.len()];
            const ROWS: usize = 128;
            for r0 in (0..n).step_by(ROWS) {
                let r1 = (r0 + ROWS).min(n);
                for (xi, &i) in x.iter_mut().zip(&wanted) {
                    let xb = &mut xi[r0..r1];
                    for (c, qc) in q.chunks_exact(n).enumerate().take(s) {
                        let sc = u[(c, i)];
                        xb.iter_mut()
                            .zip(&qc[r0..r1])
                            .for_each(|(xv, qv)| *xv += sc * qv);
                    }
                }
            }
            x
        }
        None => Vec::new(),
    };
    (lambdas, vectors, estimate)
}

/// Lanczos with full reorthogonalisation, the Krylov space grown (never
/// restarted) until the wanted Ritz pairs pass the backward-error test.
fn lanczos_grow(
    k: &SymMatrix,
    m: &SymMatrix,
    factor: &SparseCholesky,
    work: &mut faer::dyn_stack::MemBuffer,
    count: usize,
    shift: f64,
) -> Result<Modes, ModalError> {
    let n = k.n();
    let limit = n
        .min(MAX_KRYLOV.max(3 * count))
        .min(MAX_KRYLOV_ENTRIES / n.max(1))
        .clamp(1, MAX_KRYLOV_ABSOLUTE);
    let m_times = |x: &[f64]| {
        let mut y = vec![0.0; n];
        m.mul_add(x, 1.0, &mut y);
        y
    };
    // A deterministic start vector (an LCG), passed once through the operator so
    // that it lies in the range of (K − σM)⁻¹ M.
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut v: Vec<f64> = (0..n)
        .map(|_| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    let mut mv = m_times(&v);
    factor.solve_in_place(&mut mv, work);
    v = mv;
    let mut mv = m_times(&v);
    let norm = dot(&v, &mv).sqrt();
    v.iter_mut().for_each(|x| *x /= norm);
    mv.iter_mut().for_each(|x| *x /= norm);

    // The basis q_0, q_1, … and M q_0, M q_1, … one after the other (n each).
    let (mut q, mut mq) = (v, mv);
    let (mut alpha, mut beta) = (Vec::<f64>::new(), Vec::<f64>::new());
    let mut worst = f64::INFINITY;
    let norms = [norm_1(k), norm_1(m)];
    loop {
        let j = alpha.len();
        let mq_j = &mq[j * n..(j + 1) * n];
        let mut w = mq_j.to_vec();
        factor.solve_in_place(&mut w, work);
        let a = dot(&w, mq_j);
        alpha.push(a);
        // Full reorthogonalisation against the whole basis, twice ("twice is enough");
        // it also removes the α q_j and β q_{j−1} components of the three-term recurrence.
        for _ in 0..2 {
            for (qi, mqi) in q.chunks_exact(n).zip(mq.chunks_exact(n)) {
                let c = dot(&w, mqi);
                w.iter_mut().zip(qi).for_each(|(x, y)| *x -= c * y);
            }
        }
        let mw = m_times(&w);
        let b = dot(&w, &mw).max(0.0).sqrt();
        let invariant = b <= 1e-14 * a.abs();
        let size = alpha.len();
        // Beyond the old limit the checks thin out geometrically (every size/8
        // steps); they did so when each cost a dense O(size³) eigensolve, and
        // stay so (now O(size²)) because the Krylov size a basis stops at
        // decides its vectors to the bit, and with them every reduced run.
        let every = if size > MAX_KRYLOV {
            check_every(count).max(size / 8)
        } else {
            check_every(count)
        };
        if size >= count && (size % every == 0 || invariant || size == limit) {
            if !invariant {
                beta.push(b);
            }
            let (_, _, estimate) = ritz(&alpha, &beta, &q, count, shift, false);
            if estimate < 1e-3 * TOLERANCE.sqrt() || invariant || size == limit {
                let (lambdas, vectors, _) = ritz(&alpha, &beta, &q, count, shift, true);
                worst = lambdas
                    .iter()
                    .zip(&vectors)
                    .map(|(&l, x)| backward_error_normed(k, m, norms, l, x))
                    .fold(0.0, f64::max);
                if worst <= TOLERANCE {
                    return Ok(Modes {
                        eigenvalues: lambdas,
                        vectors,
                    });
                }
            }
            if !invariant {
                beta.pop();
            }
        }
        if invariant || size == limit {
            return Err(ModalError::NotConverged {
                modes: count,
                krylov: size,
                worst_backward_error: worst,
            });
        }
        beta.push(b);
        q.extend(w.iter().map(|x| x / b));
        mq.extend(mw.iter().map(|x| x / b));
    }
}

/// The lowest `count` modes: dense up to `DENSE_LIMIT` DOFs, Lanczos above.
pub fn lowest_modes(k: &SymMatrix, m: &SymMatrix, count: usize) -> Result<Modes, ModalError> {
    lowest_modes_ordered(k, m, count, None)
}

/// As `lowest_modes`, offering the sparse path a candidate ordering.
pub fn lowest_modes_ordered(
    k: &SymMatrix,
    m: &SymMatrix,
    count: usize,
    ordering: Option<&[usize]>,
) -> Result<Modes, ModalError> {
    if k.n() <= DENSE_LIMIT {
        dense_modes(k, m, count)
    } else {
        lanczos_modes_ordered(k, m, count, 0.0, ordering)
    }
}

/// Problems up to this many DOFs use the dense path.
pub const DENSE_LIMIT: usize = 600;
