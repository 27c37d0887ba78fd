//! Newmark time integration of M q̈ + C q̇ + K q = F(t) (thesis §2.5.1, eqs.
//! 2.33–2.39) with β = 1/4, γ = 1/2 (average acceleration: unconditionally
//! stable, second order, energy-conserving without damping) and Rayleigh
//! damping C = α M + β_R K.
//!
//! K̂ = K + c₀ M + c₁ C depends on Δt only, so its factorization is cached and
//! keyed by the Δt it was computed from; a new Δt gets a new factor.

use super::{CholeskyError, SparseCholesky};
use crate::assembly::SymMatrix;
use faer::dyn_stack::MemBuffer;
use faer::sparse::linalg::cholesky::SymbolicCholesky;
use std::fmt;
use std::sync::Arc;

pub const BETA: f64 = 0.25;
pub const GAMMA: f64 = 0.5;
/// Factorizations kept for distinct step sizes (the nominal Δt and the halves a
/// large-strain step may be split into).
pub(crate) const CACHE_SIZE: usize = 4;
/// Relative tolerance within which a step size counts as the cached one.
pub(crate) const DT_MATCH: f64 = 1e-9;

/// Rayleigh damping C = alpha M + beta K.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rayleigh {
    /// Mass-proportional coefficient [1/s].
    pub alpha: f64,
    /// Stiffness-proportional coefficient [s].
    pub beta: f64,
}

impl Rayleigh {
    pub const NONE: Rayleigh = Rayleigh {
        alpha: 0.0,
        beta: 0.0,
    };
    /// Damping ratio at angular frequency ω: ζ = α/(2ω) + β ω/2.
    pub fn ratio_at(&self, omega: f64) -> f64 {
        self.alpha / (2.0 * omega) + self.beta * omega / 2.0
    }
}

/// Displacement, velocity and acceleration of the free DOFs: the whole
/// integrator history (Newmark is a one-step method).
#[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NewmarkState {
    pub u: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
}

/// By hand, so that `clone_from` copies into the vectors it has (the derived one
/// allocates anew: a working copy of the state is made at every `advance`).
impl Clone for NewmarkState {
    fn clone(&self) -> Self {
        Self {
            u: self.u.clone(),
            v: self.v.clone(),
            a: self.a.clone(),
        }
    }

    fn clone_from(&mut self, other: &Self) {
        self.u.clone_from(&other.u);
        self.v.clone_from(&other.v);
        self.a.clone_from(&other.a);
    }
}

/// Two states equal bit for bit (`same_bits` of u, v and a).
fn same_state(a: &NewmarkState, b: &NewmarkState) -> bool {
    super::same_bits(&a.u, &b.u) && super::same_bits(&a.v, &b.v) && super::same_bits(&a.a, &b.a)
}

#[derive(Debug, Clone, PartialEq)]
pub enum NewmarkError {
    BadStep(f64),
    Factor(CholeskyError),
}

impl fmt::Display for NewmarkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NewmarkError::BadStep(dt) => {
                write!(f, "time step Δt = {dt} s; it must be finite and > 0")
            }
            NewmarkError::Factor(e) => write!(f, "effective stiffness K̂: {e}"),
        }
    }
}
impl std::error::Error for NewmarkError {}

/// The Newmark constants of a step Δt (thesis eqs. 2.33–2.39).
pub(crate) struct Coefficients {
    pub c0: f64,
    pub c1: f64,
    pub c2: f64,
    pub c3: f64,
    pub c4: f64,
    pub c5: f64,
}

impl Coefficients {
    pub fn new(dt: f64) -> Self {
        let (b, g) = (BETA, GAMMA);
        Self {
            c0: 1.0 / (b * dt * dt),
            c1: g / (b * dt),
            c2: 1.0 / (b * dt),
            c3: 1.0 / (2.0 * b) - 1.0,
            c4: g / b - 1.0,
            c5: dt * (g / (2.0 * b) - 1.0),
        }
    }

    /// The weights of K̂ = (1 + c₁β) K + (c₀ + c₁α) M for Rayleigh damping (α, β).
    pub fn khat_weights(&self, damping: Rayleigh) -> (f64, f64) {
        let Rayleigh { alpha, beta } = damping;
        (1.0 + self.c1 * beta, self.c0 + self.c1 * alpha)
    }
}

/// The second half of a Newmark step for states whose u_{n+1} are the columns
/// of `predicted` (one per state, n each): eqs. 2.36 (acceleration) and 2.33
/// (velocity). Shared by the full-order and the reduced integrator.
pub(crate) fn finish_states(
    predicted: &[f64],
    n: usize,
    states: &mut [&mut NewmarkState],
    dt: f64,
) {
    let c = Coefficients::new(dt);
    for (s, u_next) in states.iter_mut().zip(predicted.chunks_exact(n)) {
        for (i, &u_new) in u_next.iter().enumerate() {
            let a_new = c.c0 * (u_new - s.u[i]) - c.c2 * s.v[i] - c.c3 * s.a[i]; // eq. 2.36
            s.v[i] += dt * ((1.0 - GAMMA) * s.a[i] + GAMMA * a_new); // eq. 2.33
            s.a[i] = a_new;
            s.u[i] = u_new;
        }
    }
}

/// A⁻¹ e_i for each equation in `eqs`, stacked column-major (n × m).
fn solve_unit_columns(factor: &SparseCholesky, n: usize, eqs: &[usize]) -> Vec<f64> {
    let mut cols = vec![0.0; n * eqs.len()];
    for (c, &e) in eqs.iter().enumerate() {
        cols[c * n + e] = 1.0;
    }
    if !eqs.is_empty() {
        let mut work = factor.workspace_for(eqs.len());
        factor.solve_columns_in_place(&mut cols, eqs.len(), &mut work);
    }
    cols
}

pub struct Newmark {
    k: Arc<SymMatrix>,
    m: Arc<SymMatrix>,
    damping: Rayleigh,
    symbolic: Arc<SymbolicCholesky<usize>>,
    cache: Vec<(f64, Arc<SparseCholesky>)>,
    work: MemBuffer,
    /// Right-hand sides, one column per system stepped together.
    rhs: Vec<f64>,
    /// Work buffer of multi-column solves and its column count.
    work_many: Option<(usize, MemBuffer)>,
    tmp_m: Vec<f64>,
    tmp_k: Vec<f64>,
    /// Number of systems of the last `predict_many`.
    predicted_cols: usize,
    /// The factor of K, for static solves.
    static_factor: Option<Arc<SparseCholesky>>,
    /// The fill-reducing ordering offered to the analysis (`with_ordering`).
    ordering: Option<Arc<[usize]>>,
}

impl Clone for Newmark {
    fn clone(&self) -> Self {
        Self {
            k: self.k.clone(),
            m: self.m.clone(),
            damping: self.damping,
            symbolic: self.symbolic.clone(),
            cache: self.cache.clone(),
            work: MemBuffer::new(
                self.symbolic
                    .solve_in_place_scratch::<f64>(1, faer::Par::Seq),
            ),
            rhs: self.rhs.clone(),
            work_many: None,
            tmp_m: self.tmp_m.clone(),
            tmp_k: self.tmp_k.clone(),
            predicted_cols: 0,
            static_factor: self.static_factor.clone(),
            ordering: self.ordering.clone(),
        }
    }
}

impl Newmark {
    /// K and M must share one pattern.
    pub fn new(
        k: Arc<SymMatrix>,
        m: Arc<SymMatrix>,
        damping: Rayleigh,
    ) -> Result<Self, NewmarkError> {
        Self::with_ordering(k, m, damping, None)
    }

    /// As `new`, offering the Cholesky analysis a fill-reducing ordering of the
    /// equations (`order[new] = old`: a 3D fold's nested dissection), taken if
    /// it fills less than AMD; kept for the fold's other factors of K
    /// (`ordering`).
    pub fn with_ordering(
        k: Arc<SymMatrix>,
        m: Arc<SymMatrix>,
        damping: Rayleigh,
        ordering: Option<Vec<usize>>,
    ) -> Result<Self, NewmarkError> {
        let symbolic =
            SparseCholesky::analyse_with(&k, ordering.as_deref()).map_err(NewmarkError::Factor)?;
        let n = k.n();
        let work = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, faer::Par::Seq));
        Ok(Self {
            k,
            m,
            damping,
            symbolic,
            cache: Vec::new(),
            work,
            rhs: vec![0.0; n],
            work_many: None,
            tmp_m: vec![0.0; n],
            tmp_k: vec![0.0; n],
            predicted_cols: 0,
            static_factor: None,
            ordering: ordering.map(Arc::from),
        })
    }

    /// The ordering offered to the analysis, if any (`with_ordering`).
    pub fn ordering(&self) -> Option<&[usize]> {
        self.ordering.as_deref()
    }

    pub fn n(&self) -> usize {
        self.k.n()
    }
    pub fn stiffness(&self) -> &SymMatrix {
        &self.k
    }
    pub fn mass(&self) -> &SymMatrix {
        &self.m
    }

    /// The factor of K̂(Δt) and the Δt it was computed for. A cached factor is
    /// reused when Δt matches its own to 1e-9 relative (masters compute the same
    /// step as t_{k+1} − t_k with different rounding each time); the step then
    /// uses the cached Δt throughout, so factor and coefficients agree.
    pub fn factor_for(&mut self, dt: f64) -> Result<(f64, Arc<SparseCholesky>), NewmarkError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(NewmarkError::BadStep(dt));
        }
        if let Some(hit) = self
            .cache
            .iter()
            .position(|(c, _)| (c - dt).abs() <= DT_MATCH * dt)
        {
            // Least recently used last: the nominal Δt stays while split steps come and go.
            let entry = self.cache.remove(hit);
            self.cache.insert(0, entry.clone());
            return Ok(entry);
        }
        let (wk, wm) = Coefficients::new(dt).khat_weights(self.damping);
        let khat = SymMatrix::combine(&[(wk, &self.k), (wm, &self.m)]);
        let f = Arc::new(
            SparseCholesky::factor(self.symbolic.clone(), &khat).map_err(NewmarkError::Factor)?,
        );
        if self.cache.len() == CACHE_SIZE {
            self.cache.remove(CACHE_SIZE - 1);
        }
        self.cache.insert(0, (dt, f.clone()));
        Ok((dt, f))
    }

    /// The state at rest under load F₀: q₀ = q̇₀ = 0, M q̈₀ = F₀ (thesis eq. 2.50).
    pub fn initial_state(&mut self, f0: &[f64]) -> Result<NewmarkState, NewmarkError> {
        self.initial_state_at(vec![0.0; self.n()], f0)
    }

    /// At displacement u₀ with q̇₀ = 0 under load F₀: M q̈₀ = F₀ − K u₀.
    pub fn initial_state_at(
        &mut self,
        u: Vec<f64>,
        f0: &[f64],
    ) -> Result<NewmarkState, NewmarkError> {
        let n = self.n();
        let mf =
            SparseCholesky::factor(self.symbolic.clone(), &self.m).map_err(NewmarkError::Factor)?;
        let mut a = f0.to_vec();
        self.k.mul_add(&u, -1.0, &mut a);
        mf.solve_in_place(&mut a, &mut self.work);
        Ok(NewmarkState {
            u,
            v: vec![0.0; n],
            a,
        })
    }

    /// The Rayleigh damping.
    pub fn damping(&self) -> Rayleigh {
        self.damping
    }

    /// K's factor, made at the first static solve and kept.
    fn static_factor(&mut self) -> Result<Arc<SparseCholesky>, NewmarkError> {
        if let Some(f) = &self.static_factor {
            return Ok(f.clone());
        }
        let f = Arc::new(
            SparseCholesky::factor(self.symbolic.clone(), &self.k).map_err(NewmarkError::Factor)?,
        );
        self.static_factor = Some(f.clone());
        Ok(f)
    }

    /// Solves K u = f (static).
    pub fn static_solve(&mut self, f: &[f64]) -> Result<Vec<f64>, NewmarkError> {
        let factor = self.static_factor()?;
        let mut u = f.to_vec();
        factor.solve_in_place(&mut u, &mut self.work);
        Ok(u)
    }

    /// The static columns K⁻¹ e_i for the equations `eqs` (n × m, column-major).
    pub fn static_columns(&mut self, eqs: &[usize]) -> Result<Vec<f64>, NewmarkError> {
        let factor = self.static_factor()?;
        Ok(solve_unit_columns(&factor, self.n(), eqs))
    }

    /// Advances `s` by Δt under the load `f_next` = F(t + Δt).
    pub fn step(
        &mut self,
        s: &mut NewmarkState,
        f_next: &[f64],
        dt: f64,
    ) -> Result<(), NewmarkError> {
        self.step_many(&mut [s], &[f_next], dt)
    }

    /// Advances several systems with this K, M and damping (a symmetric pair of
    /// folds) by one Δt, each under its own load: one multi-column solve reads the
    /// factor once for all of them.
    pub fn step_many(
        &mut self,
        states: &mut [&mut NewmarkState],
        forces: &[&[f64]],
        dt: f64,
    ) -> Result<(), NewmarkError> {
        let refs: Vec<&NewmarkState> = states.iter().map(|s| &**s).collect();
        let dt = self.predict_many(&refs, forces, dt)?;
        self.finish_many(states, dt);
        Ok(())
    }

    /// The first half of a step: u_{n+1} of each system under its load, left in
    /// `predicted(c)` for a constraint (contact) to correct before
    /// `finish_many`. Returns the Δt actually used (the cached one, see `factor_for`).
    pub fn predict_many(
        &mut self,
        states: &[&NewmarkState],
        forces: &[&[f64]],
        dt: f64,
    ) -> Result<f64, NewmarkError> {
        assert_eq!(states.len(), forces.len());
        let (dt, factor) = self.factor_for(dt)?;
        let c = Coefficients::new(dt);
        let Rayleigh { alpha, beta } = self.damping;
        let (n, cols) = (self.n(), states.len());
        self.rhs.resize(n * cols, 0.0);
        // Two equal systems (a symmetric pair in mirror-symmetric motion): the first
        // is solved and copied, which is the system stepped alone to the bit (and,
        // where the factor solves its columns alike, the second column's solution
        // too; a supernodal factor's two-column solve may round otherwise, and costs
        // about 1.7× the one-column solve on the 3D fold).
        let twins =
            cols == 2 && same_state(states[0], states[1]) && super::same_bits(forces[0], forces[1]);
        let solved = if twins { 1 } else { cols };
        // F̂ = F + M (c0 u + c2 v + c3 a) + C (c1 u + c4 v + c5 a), with C = αM + βK:
        // F̂ = F + M [(c0 u + c2 v + c3 a) + α w] + K [β w],  w = c1 u + c4 v + c5 a.
        // The vectors of every system first (tmp_m, tmp_k: one column each), then the
        // products: a symmetric pair's two in one pass over the pattern.
        self.tmp_m.resize(n * cols, 0.0);
        self.tmp_k.resize(n * cols, 0.0);
        for (col, (s, f)) in states.iter().zip(forces).enumerate().take(solved) {
            self.rhs[col * n..(col + 1) * n].copy_from_slice(f);
            let tm = &mut self.tmp_m[col * n..(col + 1) * n];
            let tk = &mut self.tmp_k[col * n..(col + 1) * n];
            for i in 0..n {
                let w = c.c1 * s.u[i] + c.c4 * s.v[i] + c.c5 * s.a[i];
                tm[i] = c.c0 * s.u[i] + c.c2 * s.v[i] + c.c3 * s.a[i] + alpha * w;
                tk[i] = beta * w;
            }
        }
        if solved == 2 {
            let (r0, r1) = self.rhs.split_at_mut(n);
            let (m0, m1) = self.tmp_m.split_at(n);
            let (k0, k1) = self.tmp_k.split_at(n);
            self.m
                .mul_add_pair_two([m0, m1], &self.k, [k0, k1], [r0, r1]);
        } else {
            for col in 0..solved {
                let r = col * n..(col + 1) * n;
                let rhs = &mut self.rhs[r.clone()];
                self.m
                    .mul_add_pair(&self.tmp_m[r.clone()], &self.k, &self.tmp_k[r], rhs);
            }
        }
        if solved == 1 {
            factor.solve_in_place(&mut self.rhs[..n], &mut self.work);
            if twins {
                let (first, second) = self.rhs.split_at_mut(n);
                second.copy_from_slice(first);
            }
        } else {
            if self.work_many.as_ref().is_none_or(|(k, _)| *k != cols) {
                self.work_many = Some((cols, factor.workspace_for(cols)));
            }
            let (_, work) = self.work_many.as_mut().expect("just made");
            factor.solve_columns_in_place(&mut self.rhs, cols, work);
        }
        self.predicted_cols = cols;
        Ok(dt)
    }

    /// u_{n+1} of system `col` after `predict_many`.
    pub fn predicted(&self, col: usize) -> &[f64] {
        let n = self.n();
        &self.rhs[col * n..(col + 1) * n]
    }

    /// Mutable u_{n+1} of system `col`, for a constraint's correction.
    pub fn predicted_mut(&mut self, col: usize) -> &mut [f64] {
        let n = self.n();
        &mut self.rhs[col * n..(col + 1) * n]
    }

    /// The second half of a step: velocities and accelerations from the
    /// (corrected) u_{n+1}, eqs. 2.33 and 2.36; `dt` as returned by `predict_many`.
    pub fn finish_many(&mut self, states: &mut [&mut NewmarkState], dt: f64) {
        assert_eq!(
            states.len(),
            self.predicted_cols,
            "finish the systems predicted"
        );
        finish_states(&self.rhs, self.n(), states, dt);
    }

    /// out = K̂(Δt) x, the step's effective stiffness (1 + c₁β) K + (c₀ + c₁α) M.
    pub fn khat_mul(&self, dt: f64, x: &[f64], out: &mut [f64]) {
        let (wk, wm) = Coefficients::new(dt).khat_weights(self.damping);
        out.fill(0.0);
        self.k.mul_add(x, wk, out);
        self.m.mul_add(x, wm, out);
    }

    /// b ← K̂(Δt)⁻¹ b (one column); returns the Δt used (see `factor_for`).
    pub fn solve_khat(&mut self, dt: f64, b: &mut [f64]) -> Result<f64, NewmarkError> {
        let (dt, factor) = self.factor_for(dt)?;
        factor.solve_in_place(b, &mut self.work);
        Ok(dt)
    }

    /// The columns K̂(Δt)⁻¹ e_i for the equations `eqs` (n × m, column-major): how
    /// u_{n+1} answers a unit force on each, for constraints solved in the step.
    pub fn response_columns(
        &mut self,
        dt: f64,
        eqs: &[usize],
    ) -> Result<(f64, Vec<f64>), NewmarkError> {
        let (dt, factor) = self.factor_for(dt)?;
        Ok((dt, solve_unit_columns(&factor, self.n(), eqs)))
    }

    /// Kinetic ½ q̇ᵀ M q̇ and strain ½ qᵀ K q energies [J].
    pub fn energies(&self, s: &NewmarkState) -> (f64, f64) {
        (
            0.5 * self.m.quadratic_form(&s.v),
            0.5 * self.k.quadratic_form(&s.u),
        )
    }
}
