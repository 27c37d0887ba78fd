//! The pair of folds coupled through the glottal flow and their contact: the
//! model's physics in one type. Each fold has its own materials, so the pair may
//! be asymmetric; both share one mesh (node k of the left fold faces node k of
//! the right). Coupling is staggered: the flow forces for the step to t + Δt
//! come from the geometry at t and the inputs held over the step; contact is
//! implicit (solved at t + Δt inside the step).

use super::fold::{Fold, FoldSpec, Response};
use super::large_strain::SettleError;
use super::medial_cache::MedialCache;
use super::params::{Parameters, LEFT, RIGHT};
use super::reduction::BasisKind;
use crate::contact::{ContactLaw, ContactRate};
use crate::flow::FlowParams;
use crate::geometry::LayerProfile;
use crate::glottis::{
    glottal_gap, mirrored_gap, resolve_port_pressures, solve_glottis, ChannelBuffers, GlottalFlow,
    PortImpedances, SliceInertia, Slices,
};
use crate::input_file::resolve;
use crate::solver::{all_finite, same_bits, CholeskyError, NewmarkError, NewmarkState, Rayleigh};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A slice counts as closed where its gap is ≤ 0 (penalty contact lets the
/// folds overlap slightly, so the gap itself says when they touch).
pub const CLOSED_GAP: f64 = 0.0;

/// Smallest communication step accepted [s].
pub const MIN_STEP: f64 = 1e-12;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Subglottal pressure [Pa].
    pub p_sub: f64,
    /// Supraglottal pressure [Pa].
    pub p_supra: f64,
    /// Waves arriving from the trachea and from the tract [Pa] (wave ports).
    pub wave_sub_in: f64,
    pub wave_supra_in: f64,
}

impl Inputs {
    /// Pressure-port inputs only.
    pub fn pressures(p_sub: f64, p_supra: f64) -> Self {
        Self {
            p_sub,
            p_supra,
            wave_sub_in: 0.0,
            wave_supra_in: 0.0,
        }
    }
}

/// One coronal slice's flow (`VocalFoldPair::slice_flows`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliceFlow {
    /// z of the slice's centre [m]; a mirror-symmetric section's slice stands for
    /// z and L − z (the lower one given) and has both widths.
    pub z: f64,
    /// The z-width the slice stands for [m]. A 2D section's widths sum to the
    /// fold length; a 3D fold's slices are its interior node planes, each
    /// reaching half-way to its neighbours (the fixed end planes have none).
    pub width: f64,
    /// Its smallest gap between the folds [m] (negative: they overlap).
    pub h_min: f64,
    /// Its volume flow [m³/s]; the slices' sum is the output Q.
    pub q: f64,
    /// Closed (the gap reaches zero somewhere along the channel; no flow).
    pub closed: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Outputs {
    /// Flow rate [m³/s].
    pub q: f64,
    /// Glottal area seen from above [m²].
    pub a_min: f64,
    /// Minimum gap [m].
    pub gap_min: f64,
    /// Separation position [m].
    pub x_sep: f64,
    /// Probe displacement (u_x, u_y) per fold [m], u_y positive lateral.
    pub probe: [[f64; 2]; 2],
    pub n_contact: i32,
    pub closed: bool,
    /// Total contact force [N].
    pub contact_force: f64,
    /// Fraction of the glottis length closed: Σ w_j over the closed slices / Σ w_j [-].
    pub closed_fraction: f64,
    /// Waves leaving the glottis toward the trachea and the tract [Pa].
    pub wave_sub_out: f64,
    pub wave_supra_out: f64,
    /// The pressures that load the folds below and above the glottis [Pa].
    pub p_sub: f64,
    pub p_supra: f64,
}

/// Everything that evolves in time: the whole integrator history.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct PairState {
    /// Model time [s].
    pub time: f64,
    pub folds: [NewmarkState; 2],
    /// The air's flow in each slice [m³/s] with `glottal_inertance` (a state
    /// then); empty without (the quasi-steady flow follows the geometry).
    pub flows: Vec<f64>,
}

/// By hand, so that `clone_from` reuses the vectors (`NewmarkState`).
impl Clone for PairState {
    fn clone(&self) -> Self {
        Self {
            time: self.time,
            folds: self.folds.clone(),
            flows: self.flows.clone(),
        }
    }

    fn clone_from(&mut self, other: &Self) {
        self.time = other.time;
        self.flows.clone_from(&other.flows);
        let [a, b] = &mut self.folds;
        a.clone_from(&other.folds[0]);
        b.clone_from(&other.folds[1]);
    }
}

/// Most block Gauss–Seidel sweeps between contact and the large-strain force in
/// one step (each: a settle and a contact solve).
const CONTACT_SWEEPS: usize = 6;

/// Halvings of a step whose large-strain Newton does not converge before the
/// failure is returned (down to Δt/8).
const LARGE_STRAIN_SPLITS: u32 = 3;

#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// The set-up or a call's argument is invalid; nothing was changed.
    Parameter(String),
    /// A numerical failure a smaller step may cure (the state is the last good one).
    Numerical(String),
    /// The model left its range of validity (a blow-up): it cannot go on from
    /// the last good state with any step.
    Diverged(String),
    /// The communication step cannot be integrated (not finite, negative, or
    /// below `MIN_STEP`); nothing was changed.
    InvalidStep(String),
    /// The step asks for more work than one call may do (`max_internal_steps`):
    /// not taken; smaller communication steps will be.
    StepTooLong(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parameter(m) => write!(f, "invalid model set-up: {m}"),
            ModelError::Numerical(m) => write!(f, "numerical failure: {m}"),
            ModelError::Diverged(m) => write!(f, "the model left its range: {m}"),
            ModelError::InvalidStep(m) => write!(f, "invalid communication step: {m}"),
            ModelError::StepTooLong(m) => write!(f, "step not taken: {m}"),
        }
    }
}
impl std::error::Error for ModelError {}

fn numerical(e: impl fmt::Display) -> ModelError {
    ModelError::Numerical(e.to_string())
}

/// A step's factorization failure, naming the DOF of a non-positive pivot.
fn factor_failure(fold: &Fold, e: NewmarkError) -> ModelError {
    if let NewmarkError::Factor(CholeskyError::NotPositiveDefinite { equation: Some(eq) }) = &e {
        if *eq < fold.n_dofs() {
            return ModelError::Numerical(format!("{e}: {}", fold.describe_equation(*eq)));
        }
    }
    numerical(e)
}

pub struct VocalFoldPair {
    pub folds: [Fold; 2],
    pub profile: LayerProfile,
    pub slices: Slices,
    flow: FlowParams,
    contact: ContactLaw,
    /// Each fold's lateral shift from the profile, so that the rest gap is `rest_gap` [m].
    y_shift: f64,
    dt_max: f64,
    /// Segment loads continuous across separation (`FlowSolution::segment_pressure`)
    /// instead of the midpoint pressure.
    smooth_separation: bool,
    /// Most internal steps one `advance` may take.
    max_steps: u64,
    blowup_limit: f64,
    /// Deformed medial surface of each fold in each slice (filled by `flow`).
    surfaces: [Vec<Vec<[f64; 2]>>; 2],
    /// Each fold's lateral lift of its medial points in each slice [m]: a 2D
    /// polyp's height falling off along z (`Fold::polyp_lift`); empty without.
    lift: [Vec<Vec<f64>>; 2],
    channels: Vec<ChannelBuffers>,
    /// The flow of the last geometry `flow` solved (its buffers reused).
    glottal: GlottalFlow,
    /// Medial (U, V) displacements of each fold, node-major, at the state last
    /// asked for (`flow`, the contact coordinates, the blow-up check, the probe).
    medial: [MedialCache; 2],
    /// Medial nodal forces of the flow, node-major, and each fold's generalized load.
    medial_forces: [Vec<f64>; 2],
    forces: [Vec<f64>; 2],
    /// Contact coordinates of each fold and their sum Δ = v_L + v_R.
    coords: [Vec<f64>; 2],
    /// The contact pairs of the mid-length slice, its shape value and its index
    /// among the contact law's slices (what `n_contact` counts).
    mid_contact: (std::ops::Range<usize>, f64, usize),
    delta: Vec<f64>,
    /// (G_L + G_R) for the Δt it was summed for (the responses are cached per Δt).
    summed_flexibility: Option<(f64, DMatrix<f64>)>,
    /// Both folds have the same matrices: step them together on the left's factor.
    shared: bool,
    /// Wave ports: the impedances of the tubes at the glottis.
    ports: Option<PortImpedances>,
    /// The glottal air's inertia (`glottal_inertance`): the slices' flows are states.
    inertance: bool,
    /// The slices' flows at the end of the step being taken (committed when it succeeds).
    next_flows: Vec<f64>,
    /// Contact damping: Δ and Δ̇ of the contact coordinates at the step's start
    /// (Δ̇ also of the state the outputs or Model Exchange ask for).
    delta_start: Vec<f64>,
    rate_start: Vec<f64>,
    /// The geometry predicted at t + Δt whose loads drive the step (only u is used).
    predicted: PairState,
    /// `advance`'s working copy of the state (its vectors kept between calls).
    working: PairState,
}

/// The medial displacements of fold `side` at `u` (`MedialCache`); the right fold
/// of a symmetric pair (`shared`) at the left's u to the bit takes the left's.
fn medial_of<'a>(
    medial: &'a mut [MedialCache; 2],
    folds: &[Fold; 2],
    shared: bool,
    side: usize,
    u: &[f64],
) -> &'a [f64] {
    if side == RIGHT && shared && medial[LEFT].holds(u) {
        let [l, r] = medial;
        r.copy_from(l);
        return r.last();
    }
    medial[side].at(&folds[side], u)
}

/// The contact coordinates (each medial node's V, where contact acts) from the
/// medial (U, V) displacements `d`, node-major.
fn contact_of_medial(d: &[f64], out: &mut [f64]) {
    for (o, uv) in out.iter_mut().zip(d.chunks_exact(2)) {
        *o = uv[1];
    }
}

fn empty_state() -> PairState {
    let empty = || NewmarkState {
        u: Vec::new(),
        v: Vec::new(),
        a: Vec::new(),
    };
    PairState {
        time: 0.0,
        folds: [empty(), empty()],
        flows: Vec::new(),
    }
}

/// How the flow of a geometry treats the air (`VocalFoldPair::flow_of`).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Air {
    /// Quasi-steady, or with `glottal_inertance` the state's flows as they are.
    AsIs,
    /// With `glottal_inertance`: a step of Δt [s] from the state's flows.
    Step(f64),
}

/// Reads the profile named by the parameter, relative paths from `base`.
pub fn load_profile(file: &str, base: Option<&Path>) -> Result<LayerProfile, ModelError> {
    if file.is_empty() {
        return Ok(LayerProfile::default_profile());
    }
    LayerProfile::from_file(&resolve(file, base)).map_err(|e| ModelError::Parameter(e.to_string()))
}

impl VocalFoldPair {
    /// Builds both folds; `resource_dir` resolves a relative `profile_file`.
    pub fn new(p: &Parameters, resource_dir: Option<&Path>) -> Result<Self, ModelError> {
        p.validate().map_err(|e| ModelError::Parameter(e.0))?;
        let profile = load_profile(&p.profile_file, resource_dir)?;
        let damping = Rayleigh {
            alpha: p.rayleigh_alpha,
            beta: p.rayleigh_beta,
        };
        let length = p.posture_length();
        // Both sections are meshed with the columns of the polyp's footprint,
        // so that their medial nodes face each other.
        if let (Some(a), Some(b)) = (p.polyp_of(LEFT), p.polyp_of(RIGHT)) {
            if (a.b, a.x_offset) != (b.b, b.x_offset) {
                return Err(ModelError::Parameter(
                    "polyps on both folds must share B and x_offset (the 2D sections share their columns)"
                        .into(),
                ));
            }
        }
        if let (Some(a), Some(b), 3) = (p.polyp_of(LEFT), p.polyp_of(RIGHT), p.model_dim) {
            // The 3D folds' node planes are refined over each polyp's footprint.
            if (a.a, a.shift) != (b.a, b.shift) {
                return Err(ModelError::Parameter(
                    "with model_dim = 3, polyps on both folds must also share A and c (their \
                     node planes face each other)"
                        .into(),
                ));
            }
        }
        let meshing_polyp = p.polyp_of(LEFT).or(p.polyp_of(RIGHT));
        let cache = (!p.cache_dir.is_empty()).then(|| PathBuf::from(&p.cache_dir));
        let build = |side: usize| {
            Fold::build(&FoldSpec {
                profile: &profile,
                mesh_size: p.mesh_size,
                materials: p.region_materials(side),
                polyp: meshing_polyp.map(|mp| (p.polyp_of(side).unwrap_or(mp), p.polyp_on[side])),
                fibre: [0, 1, 2].map(|l| p.fibre_stress(side, l)),
                elongation: p.elongation,
                length,
                dim: p.dim(),
                ap: p.ap(),
                z_size: p.z_size,
                damping,
                dynamic_tension: p.dynamic_tension,
                reduced_modes: match p.reduction {
                    1 => Some((p.n_modes as usize, BasisKind::Augmented)),
                    2 => Some((p.n_modes as usize, BasisKind::CraigBampton)),
                    _ => None,
                },
                large_strain: p.large_deformation.then_some(p.strain_stiffening),
                interface_size: p.interface_size,
                basis_cache: cache.as_deref(),
                face_pressures: p.face_pressures,
            })
            .map_err(ModelError::Parameter)
        };
        // A symmetric pair has one set of matrices: build once, step both folds
        // with one two-column solve.
        let shared = p.stiffness_factor[LEFT] == p.stiffness_factor[RIGHT]
            && p.polyp_of(LEFT) == p.polyp_of(RIGHT);
        let left = build(LEFT)?;
        let right = if shared { left.clone() } else { build(RIGHT)? };
        let folds = [left, right];
        // Node k of one fold faces node k of the other (same columns); the rest
        // gap between them is the sum of their half-gaps.
        let rest = folds[LEFT].medial_rest();
        let other = folds[RIGHT].medial_rest();
        if other.len() != rest.len()
            || rest.iter().zip(other).any(|(a, b)| a[0] != b[0])
            || folds[LEFT].levels() != folds[RIGHT].levels()
        {
            return Err(ModelError::Parameter(
                "the two folds' medial surfaces do not face node for node (polyps on both folds \
                 must share B and x_offset)"
                    .into(),
            ));
        }
        let pair_gap: Vec<f64> = rest.iter().zip(other).map(|(a, b)| a[1] + b[1]).collect();
        // The posture (rest_gap at the closest approach) is the healthy folds'
        // adduction: a polyp does not push the folds apart, it stands in the gap.
        let min_gap = rest
            .iter()
            .map(|q| 2.0 * profile.medial(q[0]))
            .fold(f64::INFINITY, f64::min);
        let y_shift = 0.5 * (p.rest_gap - min_gap);
        let n = rest.len();
        // A section through a polyp off mid-length differs at z and L − z: its
        // slices are not merged in mirror pairs.
        let slices = if folds.iter().any(|f| f.has_section_polyp()) {
            Slices::sine_each(length, p.n_slices as usize)
        } else {
            folds[LEFT].slices(p.n_slices as usize)
        };
        let n_slices = slices.len();
        let lift = [0, 1].map(|i| folds[i].polyp_lift(&slices));
        // A section's slices all see the same points, scaled by their shape
        // values (the law sums over the slices); a 3D plane's points are its own,
        // each standing for its plane's width and moving with shape 1.
        let planes = folds[LEFT].is_3d();
        let (distinct, widths, shapes) = if planes {
            (n_slices, vec![1.0], vec![1.0])
        } else {
            (1, slices.width.clone(), slices.shape.clone())
        };
        // Each medial point's tributary x-length within its slice (× its plane's width).
        let mut tributary = vec![0.0; n];
        for j in 0..distinct {
            let r = folds[LEFT].slice_points(j);
            let width = if planes { slices.width[j] } else { 1.0 };
            for k in r.clone() {
                let lo = if k > r.start {
                    rest[k][0] - rest[k - 1][0]
                } else {
                    0.0
                };
                let hi = if k + 1 < r.end {
                    rest[k + 1][0] - rest[k][0]
                } else {
                    0.0
                };
                tributary[k] = 0.5 * (lo + hi) * width;
            }
        }
        // The gap each slice adds to the section's: both folds' lifts.
        let slice_gap = if lift.iter().all(|l| l.is_empty()) {
            Vec::new()
        } else {
            (0..n_slices)
                .flat_map(|j| {
                    let lift = &lift;
                    (0..n).map(move |k| {
                        lift.iter()
                            .map(|l| l.get(j).map_or(0.0, |row| row[k]))
                            .sum::<f64>()
                    })
                })
                .collect()
        };
        let contact = ContactLaw {
            stiffness: p.contact_stiffness,
            rest_gap: pair_gap.iter().map(|g| g + 2.0 * y_shift).collect(),
            tributary,
            widths,
            shapes,
            slice_gap,
            damping: p.contact_damping,
        };
        let forces = [0, 1].map(|i| vec![0.0; folds[i].n_coordinates()]);
        let mid = slices.middle();
        let mid_contact = (
            folds[LEFT].slice_points(mid),
            slices.shape[mid],
            if planes { 0 } else { mid },
        );
        Ok(Self {
            flow: FlowParams {
                rho: p.rho_air,
                mu: p.mu_air,
                alpha_vc: p.alpha_vc,
                gamma_sep: p.gamma_sep,
                viscous: p.viscous_loss,
                length,
            },
            contact,
            y_shift,
            dt_max: p.dt,
            max_steps: p.max_internal_steps as u64,
            smooth_separation: p.smooth_separation,
            blowup_limit: 0.5 * profile.depth,
            profile,
            channels: vec![ChannelBuffers::default(); slices.len()],
            glottal: GlottalFlow::default(),
            slices,
            folds,
            surfaces: [0, 1].map(|_| vec![Vec::new(); n_slices]),
            lift,
            medial: Default::default(),
            medial_forces: [vec![0.0; 2 * n], vec![0.0; 2 * n]],
            forces,
            coords: [vec![0.0; n], vec![0.0; n]],
            mid_contact,
            delta: vec![0.0; n],
            summed_flexibility: None,
            shared,
            ports: p.wave_ports.then(|| PortImpedances {
                z_sub: p.rho_air * p.c_air / p.a_sub,
                z_supra: p.rho_air * p.c_air / p.a_supra,
            }),
            predicted: empty_state(),
            working: empty_state(),
            inertance: p.glottal_inertance,
            next_flows: Vec::new(),
            delta_start: vec![0.0; n],
            rate_start: vec![0.0; n],
        })
    }

    /// Whether the slices' flows are states (`glottal_inertance`).
    pub fn has_glottal_inertance(&self) -> bool {
        self.inertance
    }

    /// Whether both folds share one set of matrices (a symmetric pair).
    pub fn shares_matrices(&self) -> bool {
        self.shared
    }

    pub fn n_dofs(&self) -> usize {
        self.folds.iter().map(|f| f.n_dofs()).sum()
    }

    /// The contact law of the medial node pairs.
    pub fn contact_law(&self) -> &ContactLaw {
        &self.contact
    }

    /// Each coronal slice's flow for the geometry of `s` and the given inputs:
    /// where it is, its smallest gap and its flow (`SliceFlow`; a diagnostic of
    /// where the glottis closes along the fold).
    pub fn slice_flows(&mut self, s: &PairState, inputs: &Inputs) -> Vec<SliceFlow> {
        self.flow(s, inputs);
        self.glottal
            .slices
            .iter()
            .zip(self.slices.z.iter().zip(&self.slices.width))
            .map(|(sol, (&z, &width))| SliceFlow {
                z,
                width,
                h_min: sol.h_min,
                q: sol.q,
                closed: sol.closed,
            })
            .collect()
    }

    /// The flow for the geometry of `s` and the given inputs (channels of every slice).
    /// With `glottal_inertance` the slices carry the state's flows (a slice closed
    /// in this geometry none).
    pub fn flow(&mut self, s: &PairState, inputs: &Inputs) -> &GlottalFlow {
        let mirrored = self.mirrored(&s.folds[LEFT].u, &s.folds[RIGHT].u);
        self.flow_of(s, inputs, mirrored, Air::AsIs)
    }

    /// `flow`, told whether the folds of `s` are mirrored (`mirrored`), which its
    /// caller has found already, and how to treat the air (`air`).
    fn flow_of(
        &mut self,
        s: &PairState,
        inputs: &Inputs,
        mirrored: bool,
        air: Air,
    ) -> &GlottalFlow {
        let inertia = self.inertance.then(|| SliceInertia {
            q: &s.flows,
            dt: match air {
                Air::AsIs => None,
                Air::Step(dt) => Some(dt),
            },
        });
        // A mirrored right fold (u the left's to the bit) takes the left's.
        for side in [LEFT, RIGHT] {
            medial_of(
                &mut self.medial,
                &self.folds,
                self.shared,
                side,
                &s.folds[side].u,
            );
        }
        // Mirror-symmetric folds (one fold's matrices and mesh, u equal to the bit)
        // have one surface: the right's is not made (`compute_forces` reads only
        // the left's then).
        let sides: &[usize] = if mirrored { &[LEFT] } else { &[LEFT, RIGHT] };
        for j in 0..self.slices.len() {
            let sj = self.slices.shape[j];
            for &side in sides {
                self.folds[side].medial_at(
                    self.medial[side].last(),
                    j,
                    sj,
                    self.y_shift,
                    &mut self.surfaces[side][j],
                );
                if let Some(lift) = self.lift[side].get(j) {
                    for (point, l) in self.surfaces[side][j].iter_mut().zip(lift) {
                        point[1] += l;
                    }
                }
            }
            let ch = &mut self.channels[j];
            if mirrored {
                mirrored_gap(&self.surfaces[LEFT][j], ch);
            } else {
                glottal_gap(&self.surfaces[LEFT][j], &self.surfaces[RIGHT][j], ch);
            }
        }
        let (p_sub, p_supra) = match &self.ports {
            Some(ports) => resolve_port_pressures(
                &self.flow,
                &self.slices,
                &self.channels,
                ports,
                inputs.wave_sub_in,
                inputs.wave_supra_in,
                CLOSED_GAP,
                inertia,
                &mut self.glottal,
            ),
            None => (inputs.p_sub, inputs.p_supra),
        };
        solve_glottis(
            &self.flow,
            &self.slices,
            &self.channels,
            p_sub,
            p_supra,
            CLOSED_GAP,
            inertia,
            &mut self.glottal,
        );
        &self.glottal
    }

    /// Fills `self.forces` from the flow and the fibre-stress growth at the state `s`
    /// (the air as `air` says).
    fn compute_forces(&mut self, s: &PairState, inputs: &Inputs, air: Air) {
        // A symmetric pair in mirror-symmetric motion: the right fold's load is the left's.
        let mirrored = self.mirrored(&s.folds[LEFT].u, &s.folds[RIGHT].u);
        // `flow` leaves the medial surfaces of `s` in `self.surfaces`.
        self.flow_of(s, inputs, mirrored, air);
        let smooth = self.smooth_separation;
        for side in if mirrored {
            &[LEFT][..]
        } else {
            &[LEFT, RIGHT][..]
        } {
            let side = *side;
            let fm = &mut self.medial_forces[side];
            fm.fill(0.0);
            let fold = &self.folds[side];
            for (j, sj) in self.glottal.slices.iter().enumerate() {
                // The segment midpoints run along the surface: each search starts
                // where the last one ended.
                let mut hint = 0;
                let r = fold.slice_points(j);
                fold.add_pressure_forces(
                    &self.surfaces[side][j],
                    |xa, xb| {
                        if smooth {
                            sj.segment_pressure(xa, xb, &mut hint)
                        } else {
                            sj.pressure_near(0.5 * (xa + xb), &mut hint)
                        }
                    },
                    self.slices.width[j] * self.slices.shape[j],
                    &mut fm[2 * r.start..2 * r.end],
                );
            }
        }
        let [f0, f1] = &mut self.forces;
        let (u, medial) = (
            [&s.folds[LEFT].u[..], &s.folds[RIGHT].u[..]],
            [
                &self.medial_forces[LEFT][..],
                &self.medial_forces[RIGHT][..],
            ],
        );
        // The faces' dead load (`face_pressures`) on the section's shape: ∫ φ dz = Σ w_j s_j.
        let weight: f64 = self
            .slices
            .width
            .iter()
            .zip(&self.slices.shape)
            .map(|(w, s)| w * s)
            .sum();
        let (p_sub, p_supra) = (self.glottal.p_sub, self.glottal.p_supra);
        if mirrored {
            self.folds[LEFT].generalized_forces(u[0], medial[0], f0);
            self.folds[LEFT].add_face_pressures(p_sub, p_supra, weight, f0);
            f1.clone_from(f0);
            let [l, r] = &mut self.folds;
            r.copy_load_state(l);
        } else {
            self.folds[LEFT].generalized_forces(u[0], medial[0], f0);
            self.folds[RIGHT].generalized_forces(u[1], medial[1], f1);
            self.folds[LEFT].add_face_pressures(p_sub, p_supra, weight, f0);
            self.folds[RIGHT].add_face_pressures(p_sub, p_supra, weight, f1);
        }
    }

    /// The nodal forces of both folds (flow and fibre-stress growth) at the state `s`.
    pub fn forces_at(&mut self, s: &PairState, inputs: &Inputs) -> &[Vec<f64>; 2] {
        self.compute_forces(s, inputs, Air::AsIs);
        &self.forces
    }

    /// Contact coordinates Δ = v_L + v_R of the medial node pairs for u of both
    /// folds, into `self.delta`.
    fn gap_coordinates(&mut self, u: [&[f64]; 2]) {
        for side in [LEFT, RIGHT] {
            let d = medial_of(&mut self.medial, &self.folds, self.shared, side, u[side]);
            contact_of_medial(d, &mut self.coords[side]);
        }
        self.sum_coordinates();
    }

    /// Whether the two folds' coordinates `u_left`, `u_right` are the same to the bit
    /// in a symmetric pair (one set of matrices): the mirror-symmetric motion of a
    /// symmetric pair under symmetric loads, where every product of the right fold
    /// would repeat the left's exactly, so it is copied instead.
    fn mirrored(&self, u_left: &[f64], u_right: &[f64]) -> bool {
        self.shared && same_bits(u_left, u_right)
    }

    /// Δ = v_L + v_R of the coordinates in `self.coords`, into `self.delta`.
    fn sum_coordinates(&mut self) {
        for ((d, a), b) in self
            .delta
            .iter_mut()
            .zip(&self.coords[LEFT])
            .zip(&self.coords[RIGHT])
        {
            *d = a + b;
        }
    }

    /// The contact force of every medial node pair at the state `s`, from the gaps
    /// (and with damping their rates) as they are (explicit; Model Exchange, where
    /// the host integrates) [N].
    pub fn contact_forces_at(&mut self, s: &PairState) -> Vec<f64> {
        let damped = self.contact_rates(s);
        self.gap_coordinates([&s.folds[LEFT].u, &s.folds[RIGHT].u]);
        (0..self.contact.n())
            .map(|k| {
                let rate = if damped { self.rate_start[k] } else { 0.0 };
                self.contact.damped_force(k, self.delta[k], rate, 0.0).0
            })
            .collect()
    }

    /// With contact damping, Δ̇ = v̇_L + v̇_R of the contact coordinates of `s`'s
    /// velocities into `rate_start`; whether it did (false without damping). Uses
    /// `delta` as scratch: the caller makes its Δ after.
    fn contact_rates(&mut self, s: &PairState) -> bool {
        if self.contact.damping <= 0.0 {
            return false;
        }
        for side in [LEFT, RIGHT] {
            self.folds[side].contact_coordinates(&s.folds[side].v, &mut self.coords[side]);
        }
        self.sum_coordinates();
        self.rate_start.copy_from_slice(&self.delta);
        true
    }

    /// Keeps `summed_flexibility` = G_L + G_R of the responses `r` for `dt`
    /// (summed once per Δt, as the responses are made once per Δt).
    fn sum_flexibility(&mut self, dt: f64, r: &[Arc<Response>; 2]) {
        if self
            .summed_flexibility
            .as_ref()
            .is_none_or(|(at, _)| *at != dt)
        {
            self.summed_flexibility = Some((dt, &r[LEFT].flexibility + &r[RIGHT].flexibility));
        }
    }

    /// The responses of both folds for `dt` (one, shared, for a symmetric pair).
    fn responses(&mut self, dt: Option<f64>) -> Result<[Arc<Response>; 2], ModelError> {
        let get = |f: &mut Fold| match dt {
            Some(dt) => f.response(dt).map_err(numerical),
            None => f.static_response().map(Arc::new).map_err(numerical),
        };
        let left = get(&mut self.folds[LEFT])?;
        let right = if self.shared {
            left.clone()
        } else {
            get(&mut self.folds[RIGHT])?
        };
        Ok([left, right])
    }

    /// At rest at `t0` under the inputs: the folds pressed together as far as the
    /// rest gap says (static contact equilibrium K u₀ = Cᵀ F), q̇ = 0, M q̈ = F₀ − K u₀.
    pub fn initial_state(&mut self, inputs: &Inputs, t0: f64) -> Result<PairState, ModelError> {
        let n = [self.folds[0].n_coordinates(), self.folds[1].n_coordinates()];
        let zero = |n: usize| NewmarkState {
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
        };
        // The air starts at rest (with `glottal_inertance`; the quasi-steady
        // flow follows the geometry at once).
        let flows = if self.inertance {
            vec![0.0; self.slices.len()]
        } else {
            Vec::new()
        };
        let mut s = PairState {
            time: t0,
            folds: [zero(n[0]), zero(n[1])],
            flows,
        };
        let mut contact = vec![0.0; self.contact.n()];
        if (0..self.contact.n()).any(|k| self.contact.rest_gap[k] < 0.0) {
            let r = self.responses(None)?;
            let g = &r[LEFT].flexibility + &r[RIGHT].flexibility;
            let delta0 = vec![0.0; self.contact.n()];
            contact = self.contact.solve(&delta0, &g).map_err(numerical)?.0;
            for side in [LEFT, RIGHT] {
                r[side].apply(&contact, &mut s.folds[side].u);
            }
        }
        self.compute_forces(&s, inputs, Air::AsIs);
        for side in [LEFT, RIGHT] {
            let mut f = self.forces[side].clone();
            self.folds[side].add_contact_forces(&contact, &mut f);
            let u = std::mem::take(&mut s.folds[side].u);
            s.folds[side] = self.folds[side]
                .initial_state_at(u, &f)
                .map_err(numerical)?;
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
            return Err(ModelError::InvalidStep(format!(
                "{h} s; it must be finite and ≥ 0"
            )));
        }
        if h == 0.0 {
            return Ok(());
        }
        if h < MIN_STEP {
            return Err(ModelError::InvalidStep(format!(
                "{h:e} s is below {MIN_STEP:e} s, the smallest step the Newmark integrator \
                 resolves (K + 4M/Δt² loses K below it)"
            )));
        }
        // The work of one call is bounded: refused before any of it is done.
        let steps = (h / self.dt_max * (1.0 - 1e-12)).ceil().max(1.0);
        if steps > self.max_steps as f64 {
            return Err(ModelError::StepTooLong(format!(
                "the communication step {h} s needs {steps:.3e} internal steps of at most dt = {:e} s, \
                 more than max_internal_steps = {}; take smaller communication steps or raise max_internal_steps",
                self.dt_max, self.max_steps
            )));
        }
        let n = steps as usize;
        let dt = h / n as f64;
        let t_end = s.time + h;
        // The working copy reuses the vectors of the last call's (no allocation).
        let mut next = std::mem::replace(&mut self.working, empty_state());
        next.clone_from(s);
        for k in 0..n {
            self.step_or_split(&mut next, inputs, dt, 0)?;
            next.time = if k + 1 == n {
                t_end
            } else {
                s.time + (k + 1) as f64 * dt
            };
            self.check_bounded(&next)?;
        }
        std::mem::swap(s, &mut next);
        self.working = next;
        Ok(())
    }

    /// One step; where a large-strain fold's Newton fails (a numerical failure),
    /// the step is taken as two halves from the same state instead, down to
    /// Δt/2^LARGE_STRAIN_SPLITS: the geometry predicted for a shorter step lies
    /// nearer its solution. `s` may be left part-way on an error (`advance`
    /// commits only a finished call).
    fn step_or_split(
        &mut self,
        s: &mut PairState,
        inputs: &Inputs,
        dt: f64,
        depth: u32,
    ) -> Result<(), ModelError> {
        match self.step(s, inputs, dt) {
            Err(ModelError::Numerical(_))
                if depth < LARGE_STRAIN_SPLITS
                    && self.folds.iter().any(|f| f.has_large_strain()) =>
            {
                let start = s.time;
                self.step_or_split(s, inputs, 0.5 * dt, depth + 1)?;
                s.time = start + 0.5 * dt;
                // A first half out of range is a blow-up (terminated), not a
                // failure to retry.
                self.check_bounded(s)?;
                let second = self.step_or_split(s, inputs, 0.5 * dt, depth + 1);
                s.time = start;
                second
            }
            other => other,
        }
    }

    /// One Newmark step of both folds with implicit contact.
    fn step(&mut self, s: &mut PairState, inputs: &Inputs, dt: f64) -> Result<(), ModelError> {
        // The loads of the step to t + Δt come from the geometry predicted at t + Δt
        // to second order, u* = u + Δt v + Δt²/2 a, not from the geometry at t: the
        // load lagged by one step made the staggered scheme first order (the mean
        // flow moved 5 % per halving of Δt); with u* it is second order and its
        // measures move < 0.2 % from Δt to Δt/8 (README, Verification).
        let predicted = &mut self.predicted;
        for (p, f) in predicted.folds.iter_mut().zip(&s.folds) {
            p.u.clear();
            p.u.extend(
                f.u.iter()
                    .zip(&f.v)
                    .zip(&f.a)
                    .map(|((u, v), a)| u + dt * v + 0.5 * dt * dt * a),
            );
        }
        predicted.flows.clone_from(&s.flows);
        let predicted = std::mem::replace(&mut self.predicted, empty_state());
        self.compute_forces(&predicted, inputs, Air::Step(dt));
        self.predicted = predicted;
        // The air's flows at t + Δt: those the step's loads were made with (kept
        // until the step succeeds: a failed one leaves `s` as it was, to retry).
        if self.inertance {
            self.next_flows.clear();
            self.next_flows
                .extend(self.glottal.slices.iter().map(|sol| sol.q));
        }
        let [left, right] = &s.folds;
        let dt_used = if self.shared {
            let forces: [&[f64]; 2] = [&self.forces[LEFT], &self.forces[RIGHT]];
            let fold = &mut self.folds[LEFT];
            match fold.predict_many(&[left, right], &forces, dt) {
                Ok(dt) => dt,
                Err(e) => return Err(factor_failure(fold, e)),
            }
        } else {
            let mut used = dt;
            for (side, st) in [(LEFT, left), (RIGHT, right)] {
                let fold = &mut self.folds[side];
                used = match fold.predict_many(&[st], &[&self.forces[side]], dt) {
                    Ok(dt) => dt,
                    Err(e) => return Err(factor_failure(fold, e)),
                };
            }
            used
        };
        // The large-strain force at u_{n+1} (implicit), before contact.
        let large_strain = self.folds.iter().any(|f| f.has_large_strain());
        if large_strain {
            let starts = [&s.folds[LEFT].u[..], &s.folds[RIGHT].u[..]];
            self.settle_large_strain(starts, s.time, dt_used)?;
        }
        // Contact at t + Δt: Δ = Δ* + (G_L + G_R) F.
        let damped = self.contact_rates(s);
        if damped {
            self.gap_coordinates([&s.folds[LEFT].u, &s.folds[RIGHT].u]);
            self.delta_start.copy_from_slice(&self.delta);
        }
        self.gaps_of_predicted();
        if self.contact.touching(&self.delta) {
            let r = self.responses(Some(dt_used))?;
            self.sum_flexibility(dt_used, &r);
            let solve = |pair: &Self, delta_star: &[f64]| {
                let g = &pair.summed_flexibility.as_ref().expect("summed").1;
                let rate = damped.then(|| ContactRate {
                    delta: &pair.delta_start,
                    rate: &pair.rate_start,
                    two_over_dt: 2.0 / dt_used,
                });
                pair.contact
                    .solve_damped(delta_star, g, rate)
                    .map(|(f, _)| f)
                    .map_err(|e| ModelError::Numerical(format!("at t = {:.6} s: {e}", s.time)))
            };
            let mut applied = solve(self, &self.delta)?;
            // The settled u before contact: valid, what a settle falls back toward.
            let mut anchors = if large_strain {
                [0, 1].map(|c| self.predicted_column(c).to_vec())
            } else {
                [Vec::new(), Vec::new()]
            };
            self.apply_contact(&r, &applied);
            // With large strain, contact (solved with the linear flexibility) and
            // the large-strain force are made consistent by block Gauss–Seidel
            // sweeps: settle with the contact forces held, re-solve contact from
            // the settled gaps, until the forces change by < 0.1 %.
            if large_strain {
                for sweep in 1..=CONTACT_SWEEPS {
                    self.settle_large_strain([&anchors[0], &anchors[1]], s.time, dt_used)?;
                    for (c, a) in anchors.iter_mut().enumerate() {
                        a.copy_from_slice(self.predicted_column(c));
                    }
                    if sweep == CONTACT_SWEEPS {
                        break;
                    }
                    self.gaps_of_predicted();
                    let g = &self.summed_flexibility.as_ref().expect("summed").1;
                    let held = DVector::from_column_slice(&applied);
                    let delta_star: Vec<f64> = (DVector::from_column_slice(&self.delta) - g * held)
                        .iter()
                        .copied()
                        .collect();
                    let next = solve(self, &delta_star)?;
                    let increment: Vec<f64> =
                        next.iter().zip(&applied).map(|(a, b)| a - b).collect();
                    let change = increment.iter().fold(0.0f64, |m, d| m.max(d.abs()));
                    let size = next.iter().fold(0.0f64, |m, a| m.max(a.abs()));
                    applied = next;
                    if change <= 1e-3 * size {
                        break;
                    }
                    self.apply_contact(&r, &increment);
                }
            }
        }
        let [left, right] = &mut s.folds;
        if self.shared {
            self.folds[LEFT].finish_many(&mut [left, right], dt_used);
        } else {
            self.folds[LEFT].finish_many(&mut [left], dt_used);
            self.folds[RIGHT].finish_many(&mut [right], dt_used);
        }
        if self.inertance {
            std::mem::swap(&mut s.flows, &mut self.next_flows);
        }
        Ok(())
    }

    /// Where each side's u_{n+1} is predicted: (side, the fold whose integrator
    /// holds it, its column). A symmetric pair steps both sides as two columns of
    /// the left fold's integrator.
    fn systems(&self) -> [(usize, usize, usize); 2] {
        if self.shared {
            [(LEFT, LEFT, 0), (RIGHT, LEFT, 1)]
        } else {
            [(LEFT, LEFT, 0), (RIGHT, RIGHT, 0)]
        }
    }

    /// Contact coordinates Δ of the predicted u_{n+1} of both folds, into `self.delta`.
    fn gaps_of_predicted(&mut self) {
        for (side, fold, col) in self.systems() {
            let u = self.folds[fold].predicted(col);
            let d = medial_of(&mut self.medial, &self.folds, self.shared, side, u);
            contact_of_medial(d, &mut self.coords[side]);
        }
        self.sum_coordinates();
    }

    /// The predicted u_{n+1} of the left (0) or right (1) fold.
    fn predicted_column(&self, side: usize) -> &[f64] {
        let (_, fold, col) = self.systems()[side];
        self.folds[fold].predicted(col)
    }

    /// u_{n+1} ← u_{n+1} + B F for the contact forces F of both folds.
    fn apply_contact(&mut self, r: &[Arc<Response>; 2], f: &[f64]) {
        for (_, fold, col) in self.systems() {
            r[fold].apply(f, self.folds[fold].predicted_mut(col));
        }
    }

    /// The large-strain force made implicit in the step predicted for each fold
    /// that carries it (`Fold::settle_large_strain`), `anchors` the valid
    /// displacements of the folds to fall back toward.
    fn settle_large_strain(
        &mut self,
        anchors: [&[f64]; 2],
        time: f64,
        dt: f64,
    ) -> Result<(), ModelError> {
        for (side, fold, col) in self.systems() {
            if !self.folds[side].has_large_strain() {
                continue;
            }
            let mut f_star = self.folds[side].take_large_strain_force();
            let settled = self.folds[fold].settle_large_strain(col, anchors[side], &mut f_star, dt);
            self.folds[side].restore_large_strain_force(f_star);
            if let Err(e) = settled {
                let message = format!(
                    "the {} fold in the step to t = {:.6} s: {e}",
                    ["left", "right"][side],
                    time + dt
                );
                // A failed iteration may succeed with a smaller step; a state
                // with an element inside out cannot go on.
                return Err(match e {
                    SettleError::NoConvergence(_) => ModelError::Numerical(message),
                    SettleError::InvalidState => ModelError::Diverged(message),
                });
            }
        }
        Ok(())
    }

    /// Whether `s` is a state of this pair: the integrator history of each fold
    /// has its DOF count and every value is finite (a state read from bytes).
    pub fn check_state(&self, s: &PairState) -> Result<(), ModelError> {
        if !s.time.is_finite() {
            return Err(ModelError::Parameter(format!(
                "the state's time {} s is not finite",
                s.time
            )));
        }
        for (side, name) in [(LEFT, "left"), (RIGHT, "right")] {
            let (st, n) = (&s.folds[side], self.folds[side].n_coordinates());
            for (what, v) in [("u", &st.u), ("v", &st.v), ("a", &st.a)] {
                if v.len() != n {
                    return Err(ModelError::Parameter(format!(
                        "the state's {name} {what} has {} values; this model's {name} fold has {n} DOFs",
                        v.len()
                    )));
                }
                if !v.iter().all(|x| x.is_finite()) {
                    return Err(ModelError::Parameter(format!(
                        "the state's {name} {what} is not finite"
                    )));
                }
            }
        }
        let slices = if self.inertance { self.slices.len() } else { 0 };
        if s.flows.len() != slices {
            return Err(ModelError::Parameter(format!(
                "the state has {} slice flows; this model has {slices} (glottal_inertance = {})",
                s.flows.len(),
                self.inertance
            )));
        }
        if !s.flows.iter().all(|x| x.is_finite()) {
            return Err(ModelError::Parameter(
                "the state's slice flows are not finite".into(),
            ));
        }
        Ok(())
    }

    fn check_bounded(&mut self, s: &PairState) -> Result<(), ModelError> {
        // The right fold of a mirror-symmetric pair passes or fails with the left.
        let [l, r] = &s.folds;
        let twins = self.mirrored(&l.u, &r.u) && same_bits(&l.v, &r.v) && same_bits(&l.a, &r.a);
        let sides: &[(usize, &str)] = if twins {
            &[(LEFT, "left")]
        } else {
            &[(LEFT, "left"), (RIGHT, "right")]
        };
        for &(side, name) in sides {
            let st = &s.folds[side];
            let finite = all_finite(&st.u) && all_finite(&st.v) && all_finite(&st.a);
            let medial = medial_of(&mut self.medial, &self.folds, self.shared, side, &st.u);
            let (umax, eq) = self.folds[side].max_displacement(&st.u, medial);
            if !finite || umax > self.blowup_limit {
                return Err(ModelError::Diverged(format!(
                    "the {name} fold blew up at t = {:.6} s: max |u| = {umax:.3e} m (limit {:.3e} m, half the fold depth) \
                     in {}{}",
                    s.time,
                    self.blowup_limit,
                    self.folds[side].describe_equation(eq),
                    if finite { "" } else { "; the state is not finite" }
                )));
            }
        }
        Ok(())
    }

    pub fn outputs(&mut self, s: &PairState, inputs: &Inputs) -> Outputs {
        self.flow(s, inputs);
        let damped = self.contact_rates(s);
        self.gap_coordinates([&s.folds[LEFT].u, &s.folds[RIGHT].u]);
        let contact_force = self
            .contact
            .total_force(&self.delta, damped.then_some(&self.rate_start[..]));
        let sol = &self.glottal;
        let (mid_pairs, mid, j) = self.mid_contact.clone();
        let n_contact = mid_pairs
            .filter(|&k| self.contact.slice_rest_gap(j, k) + mid * self.delta[k] < 0.0)
            .count();
        Outputs {
            q: sol.q,
            a_min: sol.area,
            gap_min: sol.gap_min,
            x_sep: sol.x_sep,
            // `flow` left the medial displacements of `s` in `self.medial`.
            probe: [LEFT, RIGHT].map(|side| self.folds[side].probe(self.medial[side].last())),
            n_contact: 2 * n_contact as i32,
            closed: sol.closed,
            contact_force,
            closed_fraction: sol.closed_fraction,
            wave_sub_out: match &self.ports {
                Some(z) => inputs.wave_sub_in - z.z_sub * sol.q,
                None => inputs.wave_sub_in,
            },
            wave_supra_out: match &self.ports {
                Some(z) => inputs.wave_supra_in + z.z_supra * sol.q,
                None => inputs.wave_supra_in,
            },
            p_sub: sol.p_sub,
            p_supra: sol.p_supra,
        }
    }
}
