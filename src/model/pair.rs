//! The pair of folds coupled through the glottal flow: the model's physics in
//! one type. Each fold has its own mesh and materials, so the pair may be
//! asymmetric. Coupling is staggered: the flow and forces for the step to
//! t + Δt come from the geometry at t and the inputs held over the step.

use super::fold::{Fold, FoldSpec};
use super::glottis::glottal_gap;
use super::params::{Parameters, LEFT, RIGHT};
use crate::contact::ContactLine;
use crate::flow::{solve_flow, FlowParams, FlowSolution};
use crate::geometry::LayerProfile;
use crate::solver::{NewmarkState, Rayleigh};
use std::fmt;
use std::path::Path;

/// The glottis counts as closed when its gap is within this factor of the
/// separation of the two contact lines (the kinematic line keeps the area > 0).
pub const CLOSURE_FACTOR: f64 = 1.1;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Subglottal pressure [Pa].
    pub p_sub: f64,
    /// Supraglottal pressure [Pa].
    pub p_supra: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// Flow rate [m³/s].
    pub q: f64,
    /// Minimum area [m²].
    pub a_min: f64,
    /// Minimum gap [m].
    pub gap_min: f64,
    /// Separation position [m].
    pub x_sep: f64,
    /// Probe displacement (u_x, u_y) per fold [m], u_y positive lateral.
    pub probe: [[f64; 2]; 2],
    pub n_contact: i32,
    pub closed: bool,
}

/// Everything that evolves in time: the whole integrator history.
#[derive(Debug, Clone, PartialEq)]
pub struct PairState {
    /// Model time [s].
    pub time: f64,
    pub folds: [NewmarkState; 2],
    pub n_contact: [usize; 2],
}

#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    Parameter(String),
    Numerical(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parameter(m) => write!(f, "invalid model set-up: {m}"),
            ModelError::Numerical(m) => write!(f, "numerical failure: {m}"),
        }
    }
}
impl std::error::Error for ModelError {}

pub struct VocalFoldPair {
    pub folds: [Fold; 2],
    pub profile: LayerProfile,
    flow: FlowParams,
    contact: ContactLine,
    dt_max: f64,
    h_closed: f64,
    blowup_limit: f64,
    surfaces: [Vec<[f64; 2]>; 2],
    xs: Vec<f64>,
    hs: Vec<f64>,
    forces: [Vec<f64>; 2],
    /// Both folds have the same matrices: step them together on the left's factor.
    shared: bool,
}

/// Reads the profile named by the parameter, relative paths from `base`.
pub fn load_profile(file: &str, base: Option<&Path>) -> Result<LayerProfile, ModelError> {
    if file.is_empty() {
        return Ok(LayerProfile::default_profile());
    }
    let path = Path::new(file);
    let path = match base {
        Some(b) if path.is_relative() => b.join(path),
        _ => path.to_path_buf(),
    };
    LayerProfile::from_file(&path).map_err(|e| ModelError::Parameter(e.to_string()))
}

impl VocalFoldPair {
    /// Builds both folds; `resource_dir` resolves a relative `profile_file`.
    pub fn new(p: &Parameters, resource_dir: Option<&Path>) -> Result<Self, ModelError> {
        p.validate().map_err(|e| ModelError::Parameter(e.0))?;
        let profile = load_profile(&p.profile_file, resource_dir)?;
        let rest_half_gap = (0..=400)
            .map(|k| profile.medial(profile.thickness * k as f64 / 400.0))
            .fold(f64::INFINITY, f64::min);
        if p.contact_offset >= rest_half_gap {
            return Err(ModelError::Parameter(format!(
                "contact_offset = {} m must be smaller than the rest half-gap of the profile, {rest_half_gap:.3e} m",
                p.contact_offset
            )));
        }
        let damping = Rayleigh {
            alpha: p.rayleigh_alpha,
            beta: p.rayleigh_beta,
        };
        let build = |side: usize| {
            Fold::build(&FoldSpec {
                profile: &profile,
                mesh_size: p.mesh_size,
                materials: [0, 1, 2].map(|l| p.material(side, l)),
                length: p.fold_length,
                ap_term: p.ap_term,
                damping,
            })
            .map_err(ModelError::Parameter)
        };
        // A symmetric pair has one set of matrices: build once, step both folds
        // with one two-column solve.
        let shared = p.stiffness_factor[LEFT] == p.stiffness_factor[RIGHT];
        let left = build(LEFT)?;
        let right = if shared { left.clone() } else { build(RIGHT)? };
        let folds = [left, right];
        let forces = [vec![0.0; folds[0].n_dofs()], vec![0.0; folds[1].n_dofs()]];
        Ok(Self {
            flow: FlowParams {
                rho: p.rho_air,
                mu: p.mu_air,
                alpha_vc: p.alpha_vc,
                gamma_sep: p.gamma_sep,
                viscous: p.viscous_loss,
                length: p.fold_length,
            },
            contact: ContactLine {
                y_c: p.contact_offset,
            },
            dt_max: p.dt,
            h_closed: CLOSURE_FACTOR * 2.0 * p.contact_offset,
            blowup_limit: 0.5 * profile.depth,
            profile,
            folds,
            surfaces: [Vec::new(), Vec::new()],
            xs: Vec::new(),
            hs: Vec::new(),
            forces,
            shared,
        })
    }

    /// Whether both folds share one set of matrices (a symmetric pair).
    pub fn shares_matrices(&self) -> bool {
        self.shared
    }

    pub fn n_dofs(&self) -> usize {
        self.folds.iter().map(|f| f.n_dofs()).sum()
    }

    /// The flow for the geometry of `s` and the given inputs.
    pub fn flow(&mut self, s: &PairState, inputs: &Inputs) -> FlowSolution {
        for side in [LEFT, RIGHT] {
            self.folds[side].medial_surface(&s.folds[side], &mut self.surfaces[side]);
        }
        glottal_gap(
            &self.surfaces[LEFT],
            &self.surfaces[RIGHT],
            &mut self.xs,
            &mut self.hs,
        );
        solve_flow(
            &self.flow,
            &self.xs,
            &self.hs,
            inputs.p_sub,
            inputs.p_supra,
            self.h_closed,
        )
    }

    /// Fills `self.forces` from the flow for the geometry of `s`.
    fn compute_forces(&mut self, s: &PairState, inputs: &Inputs) -> FlowSolution {
        let sol = self.flow(s, inputs);
        for side in [LEFT, RIGHT] {
            self.folds[side].pressure_forces(
                &self.surfaces[side],
                |x| sol.pressure_at(x),
                &mut self.forces[side],
            );
        }
        sol
    }

    /// At rest at `t0` under the inputs: q = q̇ = 0, M q̈ = F₀.
    pub fn initial_state(&mut self, inputs: &Inputs, t0: f64) -> Result<PairState, ModelError> {
        let n = [self.folds[0].n_dofs(), self.folds[1].n_dofs()];
        let zero = |n: usize| NewmarkState {
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
        };
        let mut s = PairState {
            time: t0,
            folds: [zero(n[0]), zero(n[1])],
            n_contact: [0, 0],
        };
        self.compute_forces(&s, inputs);
        for side in [LEFT, RIGHT] {
            s.folds[side] = self.folds[side]
                .integrator
                .initial_state(&self.forces[side])
                .map_err(|e| ModelError::Numerical(e.to_string()))?;
        }
        Ok(s)
    }

    /// Advances `s` by `h` seconds in equal internal steps no larger than `dt`.
    /// On error `s` is left unchanged.
    pub fn advance(
        &mut self,
        s: &mut PairState,
        inputs: &Inputs,
        h: f64,
    ) -> Result<(), ModelError> {
        if !(h.is_finite() && h >= 0.0) {
            return Err(ModelError::Numerical(format!(
                "communication step {h} s must be finite and ≥ 0"
            )));
        }
        if h == 0.0 {
            return Ok(());
        }
        let n = (h / self.dt_max * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        let t_end = s.time + h;
        let mut next = s.clone();
        for k in 0..n {
            self.compute_forces(&next, inputs);
            let numerical = |e: crate::solver::NewmarkError| ModelError::Numerical(e.to_string());
            if self.shared {
                let [left, right] = &mut next.folds;
                let forces: [&[f64]; 2] = [&self.forces[LEFT], &self.forces[RIGHT]];
                self.folds[LEFT]
                    .integrator
                    .step_many(&mut [left, right], &forces, dt)
                    .map_err(numerical)?;
            } else {
                for side in [LEFT, RIGHT] {
                    self.folds[side]
                        .step(&mut next.folds[side], &self.forces[side], dt)
                        .map_err(numerical)?;
                }
            }
            for side in [LEFT, RIGHT] {
                let (y0, eq_y) = self.folds[side].medial_y();
                next.n_contact[side] = self.contact.enforce(y0, eq_y, &mut next.folds[side]);
            }
            next.time = if k + 1 == n {
                t_end
            } else {
                s.time + (k + 1) as f64 * dt
            };
            self.check_bounded(&next)?;
        }
        *s = next;
        Ok(())
    }

    fn check_bounded(&self, s: &PairState) -> Result<(), ModelError> {
        for (side, name) in [(LEFT, "left"), (RIGHT, "right")] {
            let st = &s.folds[side];
            let finite = st.u.iter().chain(&st.v).chain(&st.a).all(|v| v.is_finite());
            let (eq, umax) = st.u.iter().enumerate().fold((0, 0.0f64), |(i, m), (k, v)| {
                if v.abs() > m {
                    (k, v.abs())
                } else {
                    (i, m)
                }
            });
            if !finite || umax > self.blowup_limit {
                let fold = &self.folds[side];
                let (node, comp) = fold.dofs.dof_of(eq);
                let [x, y] = fold.mesh.nodes[node];
                return Err(ModelError::Numerical(format!(
                    "the {name} fold blew up at t = {:.6} s: max |u| = {umax:.3e} m (limit {:.3e} m, half the fold depth) \
                     in u_{} of node {node} at (x, y) = ({x:.3e}, {y:.3e}) m{}",
                    s.time,
                    self.blowup_limit,
                    ["x", "y"][comp],
                    if finite { "" } else { "; the state is not finite" }
                )));
            }
        }
        Ok(())
    }

    pub fn outputs(&mut self, s: &PairState, inputs: &Inputs) -> Outputs {
        let sol = self.flow(s, inputs);
        Outputs {
            q: sol.q,
            a_min: sol.a_min,
            gap_min: sol.h_min,
            x_sep: sol.x_sep,
            probe: [
                self.folds[LEFT].probe(&s.folds[LEFT]),
                self.folds[RIGHT].probe(&s.folds[RIGHT]),
            ],
            n_contact: (s.n_contact[0] + s.n_contact[1]) as i32,
            closed: sol.closed,
        }
    }
}
