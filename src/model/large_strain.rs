//! Large deformation of the section in its own (coronal) plane.
//!
//! The section's linear stiffness K stays as it is (the anterior–posterior Ritz
//! terms, the fibre prestress and its growth included); this module adds the
//! difference between the large-strain in-plane law (`material::InPlaneLaw`,
//! total Lagrangian: F = I + ∇u in the x–y plane) and the linear law's own in-plane
//! energy, as a force:
//!
//!   ΔΠ(u) = ∫₀ᴸ Σ_e A_e [ψ(I + f(z) H_e) − ψ_lin(f(z) H_e)] dz,   f_corr = ∂ΔΠ/∂u,
//!
//! with H_e the constant in-plane displacement gradient of triangle e at
//! mid-length and f(z) = sin(πz/L) the section's z-function of u_x and u_y. The
//! two laws agree to second order in H, so ΔΠ is third order: at small amplitude
//! the fold is the linear one (test), at finite strain it is the large-strain one
//! in the coronal plane. The z-integral is ∫₀ᴸ g(sin(πz/L)) dz =
//! (L/2) Σ wᵢ g(sin θᵢ) with Gauss–Legendre points on θ ∈ [0, π/2] (the integrand
//! is symmetric about mid-length).
//!
//! The force is implicit in the Newmark step (`settle`): the step is first solved
//! with the force of the geometry predicted at t + Δt (the one the flow loads come
//! from), then, if the force at the new u_{n+1} differs from it by more than
//! `ACCEPT` of its size, Newton's method solves K̂ (u − u₀) + f(u) − f(u*) = 0,
//! each Newton system (K̂ + ∂f/∂u) δ = −g by conjugate gradients preconditioned
//! with the step's own factor of K̂ and Jacobian-free products (finite differences
//! of f). An explicit force alone is unstable where the law has stiffened to about
//! 50 times its small-strain tangent (a stiff element's frequency passes 2/Δt):
//! at 1,400–2,000 Pa it turned elements inside out within milliseconds at the
//! audio-rate Δt, and not at Δt/4.

use crate::assembly::{DofMap, RegionMaterials};
use crate::element::tri3::strain_displacement;
use crate::material::InPlaneLaw;
use crate::mesh::TriMesh;
use nalgebra::Matrix2;

/// Gauss–Legendre points and weights on [−1, 1] (4 points: exact to degree 7).
const GAUSS: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

#[derive(Debug, Clone)]
struct Element {
    /// (U, V) equations of the three nodes (None: a fixed DOF).
    eqs: [Option<usize>; 6],
    /// ∂N_i/∂x and ∂N_i/∂y.
    grad: [[f64; 2]; 3],
    area: f64,
    law: usize,
}

/// The large-strain correction of one section.
#[derive(Debug, Clone)]
pub struct InPlaneLargeStrain {
    elements: Vec<Element>,
    laws: Vec<InPlaneLaw>,
    /// (f(z), weight) of the z-points, the weights including L/2 [m].
    points: [(f64, f64); 4],
}

/// Where the correction cannot be evaluated: an element turned inside out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inverted {
    pub element: usize,
}

impl InPlaneLargeStrain {
    /// For the section `mesh` with DOF map `dofs` (U, V the first two DOFs of a
    /// node), the regions' linear materials, fold length L [m] and the
    /// stiffening constant b [-] of every region.
    pub fn new(
        mesh: &TriMesh,
        dofs: &DofMap,
        materials: &RegionMaterials,
        length: f64,
        b: f64,
    ) -> Self {
        let laws = materials
            .iter()
            .map(|m| InPlaneLaw::from_plane_strain(&m.plane_strain(), b))
            .collect();
        let elements = mesh
            .triangles
            .iter()
            .zip(&mesh.layers)
            .map(|(tri, &layer)| {
                // ∂N_i/∂x and ∂N_i/∂y are the entries of the triangle's B.
                let (b, area) = strain_displacement(&tri.map(|n| mesh.nodes[n]));
                let grad = [0, 1, 2].map(|i| [b[(0, 2 * i)], b[(1, 2 * i + 1)]]);
                let mut eqs = [None; 6];
                for (i, &n) in tri.iter().enumerate() {
                    eqs[2 * i] = dofs.eq(n, 0);
                    eqs[2 * i + 1] = dofs.eq(n, 1);
                }
                Element {
                    eqs,
                    grad,
                    area: area.abs(),
                    law: layer as usize,
                }
            })
            .collect();
        let points = GAUSS.map(|(xi, w)| {
            let theta = std::f64::consts::FRAC_PI_4 * (1.0 + xi);
            (theta.sin(), 0.5 * length * w)
        });
        Self {
            elements,
            laws,
            points,
        }
    }

    /// Whether the element is valid at mid-length, s = 1, where the flow, contact
    /// and outputs see the section (the Gauss points stop at s = 0.994).
    fn valid_at_mid_length(h: &Matrix2<f64>) -> bool {
        (Matrix2::identity() + h).determinant() > 0.0
    }

    fn gradient(e: &Element, u: &[f64]) -> Matrix2<f64> {
        let mut h = Matrix2::zeros();
        for i in 0..3 {
            for c in 0..2 {
                if let Some(q) = e.eqs[2 * i + c] {
                    h[(c, 0)] += u[q] * e.grad[i][0];
                    h[(c, 1)] += u[q] * e.grad[i][1];
                }
            }
        }
        h
    }

    /// The largest entry of any element's in-plane displacement gradient at u.
    fn largest_gradient(&self, u: &[f64]) -> f64 {
        self.elements.iter().fold(0.0f64, |m, e| {
            Self::gradient(e, u).iter().fold(m, |m, h| m.max(h.abs()))
        })
    }

    /// ΔΠ(u) [J], the energy the correction derives from (for tests and checks).
    pub fn energy(&self, u: &[f64]) -> Result<f64, Inverted> {
        let mut sum = 0.0;
        for (k, e) in self.elements.iter().enumerate() {
            let h = Self::gradient(e, u);
            if !Self::valid_at_mid_length(&h) {
                return Err(Inverted { element: k });
            }
            let law = &self.laws[e.law];
            for &(s, w) in &self.points {
                let hs = h * s;
                let psi = law
                    .energy(&(Matrix2::identity() + hs))
                    .ok_or(Inverted { element: k })?;
                sum += e.area * w * (psi - law.linear_energy(&hs));
            }
        }
        Ok(sum)
    }

    /// f(u) = ∂ΔΠ/∂u, the correction's internal force, into `out` (overwritten).
    pub fn force(&self, u: &[f64], out: &mut [f64]) -> Result<(), Inverted> {
        out.fill(0.0);
        for (k, e) in self.elements.iter().enumerate() {
            let h = Self::gradient(e, u);
            if h.iter().all(|&x| x == 0.0) {
                continue;
            }
            if !Self::valid_at_mid_length(&h) {
                return Err(Inverted { element: k });
            }
            let law = &self.laws[e.law];
            let mut dp = Matrix2::zeros();
            for &(s, w) in &self.points {
                let hs = h * s;
                let p = law
                    .stress(&(Matrix2::identity() + hs))
                    .ok_or(Inverted { element: k })?;
                dp += (p - law.linear_stress(&hs)) * (s * w);
            }
            dp *= e.area;
            for i in 0..3 {
                for c in 0..2 {
                    if let Some(q) = e.eqs[2 * i + c] {
                        out[q] += dp[(c, 0)] * e.grad[i][0] + dp[(c, 1)] * e.grad[i][1];
                    }
                }
            }
        }
        Ok(())
    }
}

/// The Newmark step's effective stiffness, as the Newton iteration needs it.
pub trait StepOperator {
    /// out = K̂ x.
    fn apply(&self, x: &[f64], out: &mut [f64]);
    /// b ← K̂⁻¹ b.
    fn solve(&mut self, b: &mut [f64]);
}

/// Accept the step's first solution when the force at it is within this
/// fraction of the force it was solved with. An explicit force that has become
/// unstable grows past it within a step or two, and Newton then restores the
/// implicit solution; below it, the explicit force is accurate: against Newton
/// in every step (0.3 s at 800 and 1,000 Pa, b = 0), 0.02 and 0.1 moved F0 by
/// < 0.01 %, mean flow < 0.2 %, AC flow < 0.3 %, MFDR < 0.1 % and the closed
/// quotient by < 0.006, and cost 3× less (README, Large deformation).
pub const ACCEPT: f64 = 0.05;
/// Newton's tolerance on the residual, relative to the force.
const TOLERANCE: f64 = 1e-6;
/// Below this largest in-plane displacement gradient the correction is not
/// solved for: it is third order in the energy, so at most about this fraction
/// of the linear stress, and the force cannot be resolved to `TOLERANCE` of
/// itself there (the law's stress at I + H carries roundoff of about ε E, so f's
/// relative error is ε / |H|²: 2e-8 at 1e-4, but 1e-2 at a fold barely moved,
/// where Newton stalled: a coupled run whose lungs' pressure rises from zero,
/// |u| 5e-14 m in its third step).
const RESOLVED_STRAIN: f64 = 1e-4;
const MAX_NEWTON: usize = 30;
const MAX_CG: usize = 80;

/// Why `settle` failed.
#[derive(Debug, Clone, PartialEq)]
pub enum SettleError {
    /// The iteration did not find the step's solution (a smaller step may).
    NoConvergence(String),
    /// The state the step starts from has an element turned inside out.
    InvalidState,
}

impl std::fmt::Display for SettleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SettleError::NoConvergence(m) => {
                write!(f, "the large-strain step did not converge: {m}")
            }
            SettleError::InvalidState => {
                f.write_str("the state the step starts from has an element turned inside out")
            }
        }
    }
}

/// What `settle` did: Newton iterations and conjugate-gradient iterations in all.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SettleStats {
    pub newton: usize,
    pub cg: usize,
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl InPlaneLargeStrain {
    /// Makes the correction implicit in a Newmark step. On entry `u` is the
    /// step's solution u₀ = K̂⁻¹ (F̂ − f(u*)) with `f_star` = f(u*); on return it
    /// solves K̂ u + f(u) = F̂, i.e. g(u) = K̂ (u − u₀) + f(u) − f(u*) = 0, and
    /// `f_star` holds f(u) (so that a later correction of u by other forces, as
    /// contact's, can be settled the same way).
    pub fn settle(
        &self,
        op: &mut impl StepOperator,
        u: &mut [f64],
        u_prev: &[f64],
        f_star: &mut [f64],
    ) -> Result<SettleStats, SettleError> {
        if !u.iter().all(|v| v.is_finite()) {
            return Err(SettleError::NoConvergence(
                "the step's first solution is not finite".into(),
            ));
        }
        let mut f = vec![0.0; u.len()];
        let (stats, solved) = self.settle_with(op, u, u_prev, f_star, &mut f)?;
        // Accepted as it was, u₀ solved K̂u + f(u*) = F̂: f(u*) stays the force
        // its equation carries. Otherwise u solves K̂u + f(u) = F̂.
        if solved {
            f_star.copy_from_slice(&f);
        }
        Ok(stats)
    }

    /// `settle` without the bookkeeping of f(u*): leaves f(u) in `f` and says
    /// whether u solves the implicit equation (false: the first solution was
    /// accepted as it was).
    fn settle_with(
        &self,
        op: &mut impl StepOperator,
        u: &mut [f64],
        u_prev: &[f64],
        f_star: &[f64],
        f: &mut [f64],
    ) -> Result<(SettleStats, bool), SettleError> {
        if self.largest_gradient(u) < RESOLVED_STRAIN {
            return Ok((SettleStats::default(), false));
        }
        let n = u.len();
        let inverted = |e: Inverted| {
            SettleError::NoConvergence(format!("element {} turned inside out", e.element))
        };
        let u0 = u.to_vec();
        let (mut du, mut trial) = (vec![0.0; n], vec![0.0; n]);
        let (mut r, mut z, mut p, mut ap, mut tmp) = (
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
        );
        let mut stats = SettleStats::default();
        let mut g = vec![0.0; n];
        if self.force(u, f).is_ok() {
            for i in 0..n {
                g[i] = f[i] - f_star[i];
            }
            if norm(&g) <= ACCEPT * norm(f_star).max(norm(f)) {
                return Ok((stats, false));
            }
        } else {
            // The first solution folds an element over: start from the way back
            // to the last state (valid, so some point of it is).
            let mut theta = 0.5;
            loop {
                for i in 0..n {
                    u[i] = u_prev[i] + theta * (u0[i] - u_prev[i]);
                }
                if self.force(u, f).is_ok() {
                    break;
                }
                if theta == 0.0 {
                    return Err(SettleError::InvalidState);
                }
                // Halve toward the anchor, and at last take the anchor itself.
                theta = if theta < 1e-6 { 0.0 } else { 0.5 * theta };
            }
            for i in 0..n {
                du[i] = u[i] - u0[i];
            }
            op.apply(&du, &mut g);
            for i in 0..n {
                g[i] += f[i] - f_star[i];
            }
        }
        let scale = norm(f_star).max(norm(f)).max(1e-300);
        let mut delta = vec![0.0; n];
        let mut g_norm = norm(&g);
        while g_norm > TOLERANCE * scale {
            if stats.newton == MAX_NEWTON {
                return Err(SettleError::NoConvergence(format!(
                    "the large-strain Newton iteration did not converge in {MAX_NEWTON} iterations \
                     (residual {:.2e} of the force)",
                    g_norm / scale
                )));
            }
            stats.newton += 1;
            // (K̂ + J) δ = −g by preconditioned conjugate gradients, J p by a
            // forward difference of f about u.
            let u_scale = u.iter().fold(1e-6f64, |m, v| m.max(v.abs()));
            delta.fill(0.0);
            for (ri, gi) in r.iter_mut().zip(&g) {
                *ri = -gi;
            }
            z.copy_from_slice(&r);
            op.solve(&mut z);
            p.copy_from_slice(&z);
            let mut rz = dot(&r, &z);
            for _ in 0..MAX_CG {
                stats.cg += 1;
                let p_max = p.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                if p_max == 0.0 {
                    break;
                }
                // A probe that folds an element over is retried shorter.
                let mut eps = 1e-7 * u_scale / p_max;
                let mut probe = 0;
                loop {
                    for ((t, ui), pi) in trial.iter_mut().zip(u.iter()).zip(&p) {
                        *t = ui + eps * pi;
                    }
                    match self.force(&trial, &mut tmp) {
                        Ok(()) => break,
                        Err(e) if probe == 8 => return Err(inverted(e)),
                        Err(_) => {
                            eps *= 0.125;
                            probe += 1;
                        }
                    }
                }
                op.apply(&p, &mut ap);
                for ((a, t), fi) in ap.iter_mut().zip(&tmp).zip(f.iter()) {
                    *a += (t - fi) / eps;
                }
                let pap = dot(&p, &ap);
                if pap <= 0.0 {
                    break; // not positive along p: keep what was found
                }
                let alpha = rz / pap;
                for i in 0..n {
                    delta[i] += alpha * p[i];
                    r[i] -= alpha * ap[i];
                }
                if norm(&r) <= 1e-3 * g_norm {
                    break;
                }
                z.copy_from_slice(&r);
                op.solve(&mut z);
                let rz_new = dot(&r, &z);
                let beta = rz_new / rz;
                rz = rz_new;
                for i in 0..n {
                    p[i] = z[i] + beta * p[i];
                }
            }
            if delta.iter().all(|&d| d == 0.0) {
                delta.copy_from_slice(&z); // the preconditioned residual at least
            }
            // Backtrack until the residual falls (and no element is inverted).
            let mut step = 1.0;
            loop {
                for i in 0..n {
                    trial[i] = u0[i] + du[i] + step * delta[i];
                }
                let ok = self.force(&trial, &mut tmp).is_ok();
                if ok {
                    for i in 0..n {
                        r[i] = du[i] + step * delta[i];
                    }
                    op.apply(&r, &mut ap);
                    for i in 0..n {
                        ap[i] += tmp[i] - f_star[i];
                    }
                    let trial_norm = norm(&ap);
                    if trial_norm.is_finite() && (trial_norm < g_norm || step < 1e-3) {
                        du.copy_from_slice(&r);
                        u.copy_from_slice(&trial);
                        f.copy_from_slice(&tmp);
                        g.copy_from_slice(&ap);
                        g_norm = trial_norm;
                        break;
                    }
                }
                if step < 1e-3 {
                    return Err(SettleError::NoConvergence(
                        "no Newton step keeps every element valid and finite".into(),
                    ));
                }
                step *= 0.5;
            }
        }
        Ok((stats, true))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::LayerProfile;
    use crate::mesh::mesh_section;

    fn section(b: f64) -> (InPlaneLargeStrain, usize) {
        let (ls, n, _) = section_with_field(b, 0.0);
        (ls, n)
    }

    /// The section, its DOF count and a smooth field of amplitude `a` [m]
    /// (zero at the fixed lateral face, largest at the medial surface).
    fn section_with_field(b: f64, a: f64) -> (InPlaneLargeStrain, usize, Vec<f64>) {
        let profile = LayerProfile::default_profile();
        let mesh = mesh_section(&profile, 1.0e-3).unwrap();
        let dofs = DofMap::new(mesh.nodes.len(), 3, &mesh.fixed_nodes);
        let m = crate::material::test_material();
        let materials = [m; crate::mesh::Layer::COUNT];
        let n = dofs.n_free();
        let mut u = vec![0.0; n];
        for (node, p) in mesh.nodes.iter().enumerate() {
            let depth = (profile.depth - p[1]) / profile.depth;
            let arc = std::f64::consts::PI * p[0] / profile.thickness;
            for (c, value) in [(0, 0.5 * arc.cos()), (1, arc.sin())] {
                if let Some(q) = dofs.eq(node, c) {
                    u[q] = a * depth * depth * value;
                }
            }
        }
        (
            InPlaneLargeStrain::new(&mesh, &dofs, &materials, 0.0154, b),
            n,
            u,
        )
    }

    fn field(n: usize, amplitude: f64) -> Vec<f64> {
        (0..n)
            .map(|i| amplitude * ((i as f64) * 0.37).sin() * (1.0 + (i % 3) as f64))
            .collect()
    }

    #[test]
    fn the_force_is_the_gradient_of_the_energy() {
        let (ls, n) = section(3.0);
        // Displacements of 0.1 mm on 1 mm elements: strains of order 0.1-0.3.
        let u = field(n, 1e-4);
        let mut f = vec![0.0; n];
        ls.force(&u, &mut f).unwrap();
        let scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(scale > 0.0);
        for i in (0..n).step_by(7) {
            let h = 1e-9;
            let (mut up, mut dn) = (u.clone(), u.clone());
            up[i] += h;
            dn[i] -= h;
            let grad = (ls.energy(&up).unwrap() - ls.energy(&dn).unwrap()) / (2.0 * h);
            assert!(
                (f[i] - grad).abs() < 1e-6 * scale,
                "{i}: {} vs {}",
                f[i],
                grad
            );
        }
    }

    #[test]
    fn the_correction_is_second_order_at_small_amplitude() {
        // The laws agree to second order in H, so the force is O(u²): halving u
        // quarters it, and it is negligible next to the linear forces K u ~ u.
        let (ls, n) = section(3.0);
        let norm = |a: f64| {
            let mut f = vec![0.0; n];
            ls.force(&field(n, a), &mut f).unwrap();
            f.iter().map(|x| x * x).sum::<f64>().sqrt()
        };
        let (f1, f2) = (norm(2e-7), norm(1e-7));
        let ratio = f1 / f2;
        assert!((ratio - 4.0).abs() < 0.05, "ratio {ratio}");
    }

    #[test]
    fn an_inverted_element_is_reported() {
        let (ls, n) = section(0.0);
        let mut f = vec![0.0; n];
        // 5 mm displacements on 1 mm elements fold some of them over.
        assert!(ls.force(&field(n, 5e-3), &mut f).is_err());
    }

    /// K̂ = d I: the mass term 4M/Δt² of a Newmark step, which dominates K̂
    /// (about 6e4 N/m for a node of a 1 mm mesh at Δt = 1/44100 s: 8 mg).
    struct Diagonal(f64);
    impl StepOperator for Diagonal {
        fn apply(&self, x: &[f64], out: &mut [f64]) {
            for (o, v) in out.iter_mut().zip(x) {
                *o = self.0 * v;
            }
        }
        fn solve(&mut self, b: &mut [f64]) {
            b.iter_mut().for_each(|v| *v /= self.0);
        }
    }

    fn residual(ls: &InPlaneLargeStrain, d: f64, u: &[f64], u0: &[f64]) -> (f64, f64) {
        let mut f = vec![0.0; u.len()];
        ls.force(u, &mut f).unwrap();
        let g: Vec<f64> = (0..u.len()).map(|i| d * (u[i] - u0[i]) + f[i]).collect();
        (norm(&g), norm(&f))
    }

    #[test]
    fn settle_solves_the_implicit_step() {
        // K̂ (u − u₀) + f(u) − f(u*) = 0 with f(u*) = 0 (a prediction that carried
        // no force): from strains of order one, Newton–CG reaches the residual
        // tolerance, where the first solution's residual is the whole force.
        // 2 mm at the medial surface of a 9 mm deep section: strains of 0.3-0.5.
        let (ls, n, u0) = section_with_field(3.0, 2e-3);
        let d = 6e4;
        let (g0, f0) = residual(&ls, d, &u0, &u0);
        assert!((g0 - f0).abs() < 1e-12 * f0 && f0 > 0.0);
        let mut u = u0.clone();
        let stats = ls
            .settle(&mut Diagonal(d), &mut u, &vec![0.0; n], &mut vec![0.0; n])
            .unwrap();
        let (g, f) = residual(&ls, d, &u, &u0);
        assert!(stats.newton >= 1 && g <= 1e-5 * f, "{stats:?}: {g} of {f}");
    }

    #[test]
    fn settle_accepts_a_fold_barely_moved_as_its_first_solution() {
        // 1e-13 m at the medial surface (a coupled run's third step at 44.1 kHz
        // while the lungs' pressure rises from zero): the correction is far below
        // the linear stress, and below its own roundoff (in that coupled run
        // Newton stalled at 7e-3 of the force: test_large_deformation.py); the
        // first solution stands.
        let (ls, n, u0) = section_with_field(3.0, 1e-13);
        let mut u = u0.clone();
        let stats = ls
            .settle(&mut Diagonal(6e4), &mut u, &vec![0.0; n], &mut vec![0.0; n])
            .unwrap();
        assert_eq!((stats.newton, &u), (0, &u0));
        // At 1e-4 of the fold depth the correction is solved for as before.
        let (ls, n, u0) = section_with_field(3.0, 1e-6);
        let mut u = u0.clone();
        let stats = ls
            .settle(&mut Diagonal(6e4), &mut u, &vec![0.0; n], &mut vec![0.0; n])
            .unwrap();
        assert!(stats.newton >= 1, "{stats:?}");
    }

    #[test]
    fn settle_recovers_from_a_first_solution_that_folds_elements_over() {
        // A smooth 1 mm field and one node pushed 2 mm on (1 mm elements).
        let (ls, n, mut u0) = section_with_field(0.0, 1e-3);
        u0[n / 2] += 2e-3;
        let mut f = vec![0.0; n];
        assert!(
            ls.force(&u0, &mut f).is_err(),
            "the first solution is inverted"
        );
        let mut u = u0.clone();
        let d = 6e4;
        ls.settle(&mut Diagonal(d), &mut u, &vec![0.0; n], &mut vec![0.0; n])
            .unwrap();
        let (g, f) = residual(&ls, d, &u, &u0);
        assert!(g <= 1e-5 * f, "{g} of {f}");
    }
}
