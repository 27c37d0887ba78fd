//! Phonation onset by linear stability (Zhang, Neubauer & Berry 2007, JASA
//! 122:2279: eigenvalues of the aeroelastic system about its static state).
//!
//! The quasi-steady flow makes the nodal forces a function F(u) of the
//! geometry alone. About the static equilibrium K u₀ = F(u₀) (+ contact), small
//! motions obey M ü + C u̇ + (K − J) u = 0 with J = ∂F/∂u, the aerodynamic
//! stiffness (flow, fibre-stress growth and the contact of the adducted folds).
//! Projected on the lowest N structural modes, or on a reduced fold's basis
//! (Φᵀ M Φ = I, Φᵀ K Φ = Ω² either way) this is η̈ + (aI + bΩ²) η̇ + (Ω² − ΦᵀJΦ) η = 0, whose 2N
//! eigenvalues λ say which motion grows (Re λ > 0) and at what frequency
//! (Im λ / 2π). The analysis is for a symmetric pair moving symmetrically
//! (u_R = u_L), the motion that the symmetric time-domain model follows.

use super::pair::{Inputs, ModelError, PairState, VocalFoldPair};
use super::params::LEFT;
use super::reduction::{BasisKind, ReducedBasis};
use crate::solver::{bounded_eigen, lowest_modes, Modes, Newmark, NewmarkState};
use nalgebra::{DMatrix, DVector};

/// The basis the aeroelastic system is projected on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StabilityBasis {
    /// The lowest structural modes of K φ = ω² M φ.
    Modes(usize),
    /// A reduced fold's basis of this many modes of this kind (`ReducedBasis`).
    Reduced(usize, BasisKind),
}

/// One eigenvalue of the linearized aeroelastic system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroelasticMode {
    /// Oscillation frequency Im λ / 2π [Hz].
    pub frequency: f64,
    /// Growth rate Re λ [1/s] (> 0: unstable, the folds self-oscillate).
    pub growth: f64,
}

/// The static state and the eigenvalues about it.
#[derive(Debug, Clone)]
pub struct Stability {
    pub state: PairState,
    /// Static flow [m³/s] and smallest gap [m].
    pub q: f64,
    pub gap_min: f64,
    /// Oscillatory eigenvalues (Im λ > 0), largest growth first.
    pub modes: Vec<AeroelasticMode>,
    /// The load's Jacobian on the basis, ΦᵀJΦ [1/s² per unit modal mass]: entry
    /// (a, b) is the generalized force on basis vector a per unit motion along b
    /// (flow, fibre-stress growth and contact). Its off-diagonal pairs say whether
    /// two modes can flutter together: a product J_ab J_ba < 0 (a non-conservative
    /// coupling) lets the flow merge their frequencies and split their damping
    /// (Zhang, Neubauer & Berry 2007); a product > 0 pushes them apart.
    pub aero: DMatrix<f64>,
    /// The basis vectors' own frequencies √λ / 2π [Hz], in the order of `aero`.
    pub basis_hz: Vec<f64>,
}

impl Stability {
    /// The least stable oscillatory eigenvalue.
    pub fn leading(&self) -> AeroelasticMode {
        self.modes[0]
    }
}

fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::Numerical(e.to_string())
}

impl VocalFoldPair {
    /// The left fold's full-order integrator: the analysis works on K and M.
    fn left_full_mut(&mut self) -> Result<&mut Newmark, ModelError> {
        self.folds[LEFT].full_integrator().ok_or_else(|| {
            ModelError::Parameter(
                "the static and stability analysis needs the full-order fold (reduction = 0)"
                    .into(),
            )
        })
    }

    /// The left fold's nodal forces for a symmetric displacement u (both folds).
    fn symmetric_forces(&mut self, u: &[f64], inputs: &Inputs) -> Vec<f64> {
        let n = u.len();
        let st = |u: &[f64]| NewmarkState {
            u: u.to_vec(),
            v: vec![0.0; n],
            a: vec![0.0; n],
        };
        let s = PairState {
            time: 0.0,
            folds: [st(u), st(u)],
            flows: Vec::new(),
        };
        self.forces_at(&s, inputs)[LEFT].clone()
    }

    /// The left fold's total static load for a symmetric displacement: flow,
    /// fibre-stress growth and the contact of the mirrored folds.
    fn symmetric_load(&mut self, u: &[f64], inputs: &Inputs) -> Vec<f64> {
        let mut f = self.symmetric_forces(u, inputs);
        let law = self.contact_law();
        let mut v = vec![0.0; law.n()];
        self.folds[LEFT].contact_coordinates(u, &mut v);
        let fc: Vec<f64> = (0..v.len())
            .map(|k| self.contact_law().force(k, 2.0 * v[k]).0)
            .collect();
        self.folds[LEFT].add_contact_forces(&fc, &mut f);
        f
    }

    /// The static equilibrium K u = F(u) of a symmetric pair under `inputs`
    /// (F: flow, fibre-stress growth and contact), by Newton's method from
    /// `guess` (or the rest state). F depends on the medial nodes only, so its
    /// Jacobian J = E J_m Eᵀ lives on the 2m medial DOFs (finite differences)
    /// and (K − J) δ = r is solved with K's factor and a 2m × 2m system.
    pub fn static_equilibrium(
        &mut self,
        inputs: &Inputs,
        guess: Option<&PairState>,
    ) -> Result<PairState, ModelError> {
        if !self.shares_matrices() {
            return Err(ModelError::Parameter(
                "the static and stability analysis is for a symmetric pair".into(),
            ));
        }
        if self.folds[LEFT].has_large_strain() {
            // Its Jacobian lives on the medial DOFs only; the large-strain force
            // acts on every DOF.
            return Err(ModelError::Parameter(
                "the onset analysis linearizes the linear section: set large_deformation = false"
                    .into(),
            ));
        }
        if self.contact_law().damping > 0.0 {
            // Its linearization has no velocity terms in the contact.
            return Err(ModelError::Parameter(
                "the onset analysis linearizes the undamped contact: set contact_damping = 0"
                    .into(),
            ));
        }
        if self.has_glottal_inertance() {
            // Its linearization is of the quasi-steady flow (the air's flow is no state there).
            return Err(ModelError::Parameter(
                "the onset analysis linearizes the quasi-steady flow: set glottal_inertance = false"
                    .into(),
            ));
        }
        let n = self.folds[LEFT].n_dofs();
        let mut u = match guess {
            Some(g) => g.folds[LEFT].u.clone(),
            None => self.initial_state(inputs, 0.0)?.folds[LEFT].u.clone(),
        };
        let eqs = self.folds[LEFT].medial_equations();
        let m2 = eqs.len();
        // K⁻¹ E (n × 2m) and G_m = Eᵀ K⁻¹ E.
        let cols = self.left_full_mut()?.static_columns(&eqs).map_err(err)?;
        let gm = DMatrix::from_fn(m2, m2, |i, j| cols[j * n + eqs[i]]);
        let scale = self.profile.thickness;
        // The residual F(u) − K u, from a load F(u) already evaluated.
        let residual = |pair: &Self, u: &[f64], mut load: Vec<f64>| {
            if let Some(nm) = pair.folds[LEFT].full_newmark() {
                nm.stiffness().mul_add(u, -1.0, &mut load);
            }
            load
        };
        let norm = |r: &[f64]| r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let load = self.symmetric_load(&u, inputs);
        let f_scale = norm(&load).max(1e-12);
        let mut r = residual(self, &u, load);
        for _ in 0..50 {
            if norm(&r) < 1e-10 * f_scale {
                let st = NewmarkState {
                    u: u.clone(),
                    v: vec![0.0; n],
                    a: vec![0.0; n],
                };
                return Ok(PairState {
                    time: 0.0,
                    folds: [st.clone(), st],
                    flows: Vec::new(),
                });
            }
            // J_m by central differences on the medial DOFs.
            let h = 1e-8 * scale;
            let mut jm = DMatrix::<f64>::zeros(m2, m2);
            for (c, &e) in eqs.iter().enumerate() {
                let mut up = u.clone();
                up[e] += h;
                let fp = self.symmetric_load(&up, inputs);
                up[e] -= 2.0 * h;
                let fm = self.symmetric_load(&up, inputs);
                for (row, &ei) in eqs.iter().enumerate() {
                    jm[(row, c)] = (fp[ei] - fm[ei]) / (2.0 * h);
                }
            }
            // δ = K⁻¹(r + E y), (I − J_m G_m) y = J_m Eᵀ K⁻¹ r.
            let kr = self.left_full_mut()?.static_solve(&r).map_err(err)?;
            let ekr = DVector::from_fn(m2, |i, _| kr[eqs[i]]);
            let lhs = DMatrix::<f64>::identity(m2, m2) - &jm * &gm;
            let y = lhs
                .lu()
                .solve(&(&jm * ekr))
                .ok_or_else(|| err("singular static Jacobian (a divergence: the folds buckle)"))?;
            let mut delta = kr;
            for (c, yc) in y.iter().enumerate() {
                let col = &cols[c * n..(c + 1) * n];
                for (d, x) in delta.iter_mut().zip(col) {
                    *d += yc * x;
                }
            }
            // Backtracking on the residual.
            let mut t = 1.0;
            loop {
                let trial: Vec<f64> = u.iter().zip(&delta).map(|(a, d)| a + t * d).collect();
                let load = self.symmetric_load(&trial, inputs);
                let rt = residual(self, &trial, load);
                if norm(&rt) < norm(&r) || t < 1e-3 {
                    u = trial;
                    r = rt;
                    break;
                }
                t *= 0.5;
            }
            if u.iter()
                .any(|v| !v.is_finite() || v.abs() > self.profile.depth)
            {
                break;
            }
        }
        Err(ModelError::Numerical(format!(
            "no static equilibrium at p_sub = {} Pa (the flow forces overcome the fold's stiffness)",
            inputs.p_sub
        )))
    }

    /// Eigenvalues of the aeroelastic system about the static state, on the
    /// lowest `n_modes` structural modes.
    pub fn stability(
        &mut self,
        inputs: &Inputs,
        n_modes: usize,
        guess: Option<&PairState>,
    ) -> Result<Stability, ModelError> {
        self.stability_in(inputs, StabilityBasis::Modes(n_modes), guess)
    }

    /// `stability` projected on the basis `basis`: the lowest structural modes, or a
    /// reduced fold's basis (modes and the medial static responses, in which the
    /// penalty contact's stiffness is represented exactly; modes alone need
    /// hundreds to converge with it).
    pub fn stability_in(
        &mut self,
        inputs: &Inputs,
        basis: StabilityBasis,
        guess: Option<&PairState>,
    ) -> Result<Stability, ModelError> {
        let s = self.static_equilibrium(inputs, guess)?;
        let eqs = self.folds[LEFT].medial_equations();
        let nm = self.left_full_mut()?;
        let damping = nm.damping();
        let modes = match basis {
            StabilityBasis::Modes(n_modes) => {
                lowest_modes(nm.stiffness(), nm.mass(), n_modes).map_err(err)?
            }
            StabilityBasis::Reduced(n_modes, kind) => {
                let b = ReducedBasis::build(nm, &eqs, &[], n_modes, kind).map_err(err)?;
                Modes {
                    vectors: (0..b.size())
                        .map(|j| b.psi.column(j).iter().copied().collect())
                        .collect(),
                    eigenvalues: b.lambda.clone(),
                }
            }
        };
        let nm = modes.eigenvalues.len();
        let u0 = s.folds[LEFT].u.clone();
        // The load's Jacobian includes the contact's: at the static state the
        // adducted folds touch (the rest gap is negative), and without the penalty's
        // stiffness the contacting medial nodes are free (a spurious flutter of the
        // cover from 170 Pa at the default, where the folds in time rest to 700 Pa).
        let f0 = self.symmetric_load(&u0, inputs);
        // J Φ by finite differences along each mode (forces depend on the medial nodes only).
        let h = 1e-7 * self.profile.thickness;
        let mut jphi = DMatrix::<f64>::zeros(nm, nm);
        for (b, phi_b) in modes.vectors.iter().enumerate() {
            let amp = phi_b.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let eps = h / amp;
            let up: Vec<f64> = u0.iter().zip(phi_b).map(|(u, p)| u + eps * p).collect();
            let fp = self.symmetric_load(&up, inputs);
            for (a, phi_a) in modes.vectors.iter().enumerate() {
                jphi[(a, b)] = phi_a
                    .iter()
                    .zip(fp.iter().zip(&f0))
                    .map(|(p, (x, y))| p * (x - y) / eps)
                    .sum();
            }
        }
        let mut a = DMatrix::<f64>::zeros(2 * nm, 2 * nm);
        for i in 0..nm {
            a[(i, nm + i)] = 1.0;
            let w2 = modes.eigenvalues[i];
            a[(nm + i, nm + i)] = -(damping.alpha + damping.beta * w2);
            for j in 0..nm {
                let kij = if i == j { w2 } else { 0.0 } - jphi[(i, j)];
                a[(nm + i, j)] = -kij;
            }
        }
        // Bounded: a NaN in the forces must fail here, not hang the analysis.
        let eigenvalues = bounded_eigen::complex_eigenvalues(a).map_err(|e| {
            err(format!(
                "the aeroelastic eigenvalues at p_sub = {} Pa: {e}",
                inputs.p_sub
            ))
        })?;
        let mut out: Vec<AeroelasticMode> = eigenvalues
            .iter()
            .filter(|l| l.im > 0.0)
            .map(|l| AeroelasticMode {
                frequency: l.im / (2.0 * std::f64::consts::PI),
                growth: l.re,
            })
            .collect();
        out.sort_by(|x, y| y.growth.total_cmp(&x.growth));
        let out_flow = self.flow(&s, inputs);
        Ok(Stability {
            q: out_flow.q,
            gap_min: out_flow.gap_min,
            state: s,
            modes: out,
            aero: jphi,
            basis_hz: modes
                .eigenvalues
                .iter()
                .map(|l| l.sqrt() / (2.0 * std::f64::consts::PI))
                .collect(),
        })
    }
}
