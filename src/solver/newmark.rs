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
/// Factorizations kept for distinct step sizes (the nominal Δt and one other).
const CACHE_SIZE: usize = 2;
/// Relative tolerance within which a step size counts as the cached one.
const DT_MATCH: f64 = 1e-9;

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
#[derive(Debug, Clone, PartialEq)]
pub struct NewmarkState {
    pub u: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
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
        let symbolic = SparseCholesky::analyse(&k).map_err(NewmarkError::Factor)?;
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
        })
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
        if let Some((cached, f)) = self
            .cache
            .iter()
            .find(|(c, _)| (c - dt).abs() <= DT_MATCH * dt)
        {
            return Ok((*cached, f.clone()));
        }
        let (c0, c1) = (1.0 / (BETA * dt * dt), GAMMA / (BETA * dt));
        let Rayleigh { alpha, beta } = self.damping;
        let khat = SymMatrix::combine(&[(1.0 + c1 * beta, &self.k), (c0 + c1 * alpha, &self.m)]);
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
        let n = self.n();
        let mf =
            SparseCholesky::factor(self.symbolic.clone(), &self.m).map_err(NewmarkError::Factor)?;
        let mut a = f0.to_vec();
        mf.solve_in_place(&mut a, &mut self.work);
        Ok(NewmarkState {
            u: vec![0.0; n],
            v: vec![0.0; n],
            a,
        })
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
        assert_eq!(states.len(), forces.len());
        let (dt, factor) = self.factor_for(dt)?;
        let (b, g) = (BETA, GAMMA);
        let c0 = 1.0 / (b * dt * dt);
        let c1 = g / (b * dt);
        let c2 = 1.0 / (b * dt);
        let c3 = 1.0 / (2.0 * b) - 1.0;
        let c4 = g / b - 1.0;
        let c5 = dt * (g / (2.0 * b) - 1.0);
        let Rayleigh { alpha, beta } = self.damping;
        let (n, cols) = (self.n(), states.len());
        self.rhs.resize(n * cols, 0.0);
        // F̂ = F + M (c0 u + c2 v + c3 a) + C (c1 u + c4 v + c5 a), with C = αM + βK:
        // F̂ = F + M [(c0 u + c2 v + c3 a) + α w] + K [β w],  w = c1 u + c4 v + c5 a.
        for (c, (s, f)) in states.iter().zip(forces).enumerate() {
            let rhs = &mut self.rhs[c * n..(c + 1) * n];
            rhs.copy_from_slice(f);
            for i in 0..n {
                let w = c1 * s.u[i] + c4 * s.v[i] + c5 * s.a[i];
                self.tmp_m[i] = c0 * s.u[i] + c2 * s.v[i] + c3 * s.a[i] + alpha * w;
                self.tmp_k[i] = beta * w;
            }
            self.m.mul_add_pair(&self.tmp_m, &self.k, &self.tmp_k, rhs);
        }
        if cols == 1 {
            factor.solve_in_place(&mut self.rhs, &mut self.work);
        } else {
            if self.work_many.as_ref().is_none_or(|(k, _)| *k != cols) {
                self.work_many = Some((cols, factor.workspace_for(cols)));
            }
            let (_, work) = self.work_many.as_mut().expect("just made");
            factor.solve_columns_in_place(&mut self.rhs, cols, work);
        }
        for (c, s) in states.iter_mut().enumerate() {
            let u_next = &self.rhs[c * n..(c + 1) * n];
            for (i, &u_new) in u_next.iter().enumerate() {
                let a_new = c0 * (u_new - s.u[i]) - c2 * s.v[i] - c3 * s.a[i]; // eq. 2.36
                s.v[i] += dt * ((1.0 - g) * s.a[i] + g * a_new); // eq. 2.33
                s.a[i] = a_new;
                s.u[i] = u_new;
            }
        }
        Ok(())
    }

    /// Kinetic ½ q̇ᵀ M q̇ and strain ½ qᵀ K q energies [J].
    pub fn energies(&self, s: &NewmarkState) -> (f64, f64) {
        (
            0.5 * self.m.quadratic_form(&s.v),
            0.5 * self.k.quadratic_form(&s.u),
        )
    }
}
