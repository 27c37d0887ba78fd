//! Fold–fold contact as a penalty pressure per unit area, p_c = k_c · overlap,
//! solved implicitly inside each time step (Newmark with the contact force at
//! t + Δt), so that its result converges with the mesh and the step.
//!
//! Contact acts on the medial nodes, one pair (left node k, right node k) at a
//! time, normal to the midline (y). For node pair k the gap of slice j is
//! g_k + e_jk + s_j Δ_k, with g_k the rest gap, e_jk ≥ 0 the slice's own addition
//! to it (a 2D polyp that is lower away from its centre; zero without), s_j the
//! slice's shape value and
//! Δ_k = v_L,k + v_R,k the sum of the lateral generalized displacements. The
//! generalized force pushing each fold laterally,
//!
//!   F_k(Δ_k) = k_c a_k Σ_j w_j s_j max(0, −(g_k + e_jk + s_j Δ_k)),
//!
//! (a_k the node's tributary length in x, w_j the slice width) is convex and
//! decreasing in Δ_k. Inside a step, Δ = Δ* + G F, where Δ* comes from the step
//! without contact and G = G_L + G_R is the sum of the two folds' medial
//! flexibilities C K̂⁻¹ Cᵀ. F = φ(Δ* + G F) is solved by a semismooth Newton
//! iteration on the nodes in contact. Only G is needed from a fold, so any fold
//! model (full or reduced) that supplies its flexibility can use this contact.
//!
//! Optionally the contact is damped (`damping` ξ > 0), as an impact is in the law
//! of Hunt & Crossley 1975 (and as Ishizaka & Flanagan 1972 raise the damping of
//! their masses in collision): the pressure of slice j is p = max(0, k_c δ (1 + ξ δ̇))
//! while the folds overlap by δ > 0, so the rebound of a collision loses energy,
//! the force still starts from zero at first touch (no jump), and the folds never
//! pull each other. For a collision at speed v₀ the coefficient of restitution is
//! e ≈ 1 − (2/3) ξ v₀ (Hunt & Crossley; Lankarani & Nikravesh 1990 for ξ v₀ ≪ 1).
//! Inside a step δ̇ follows Newmark's trapezoidal rule from the step's start,
//! Δ̇ = (2/Δt)(Δ − Δ_n) − Δ̇_n (`ContactRate`).

use nalgebra::{DMatrix, DVector};
use std::fmt;

/// The penalty law of every medial node pair.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactLaw {
    /// Penalty stiffness per unit area k_c [Pa/m].
    pub stiffness: f64,
    /// Rest gap g_k of each node pair [m].
    pub rest_gap: Vec<f64>,
    /// Tributary x-length a_k of each node pair [m].
    pub tributary: Vec<f64>,
    /// Slice widths w_j [m] and shape values s_j [-].
    pub widths: Vec<f64>,
    pub shapes: Vec<f64>,
    /// The rest gap each slice adds to g_k [m], e_jk at `j * n + k`; empty: none
    /// (every slice sees g_k).
    pub slice_gap: Vec<f64>,
    /// Hunt–Crossley damping ξ [s/m]: p = k_c δ (1 + ξ δ̇); 0: undamped.
    pub damping: f64,
}

/// The contact coordinates at the start of a step and the step's Newmark factor,
/// for the damped law: Δ_n [m], Δ̇_n [m/s] and 2/Δt [1/s].
#[derive(Debug, Clone, Copy)]
pub struct ContactRate<'a> {
    pub delta: &'a [f64],
    pub rate: &'a [f64],
    pub two_over_dt: f64,
}

impl ContactRate<'_> {
    /// Δ̇_k at the step's end for Δ_k = `delta` (trapezoidal rule).
    fn rate_at(&self, k: usize, delta: f64) -> f64 {
        self.two_over_dt * (delta - self.delta[k]) - self.rate[k]
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum ContactError {
    /// The Newton iteration did not converge.
    NoConvergence { iterations: usize, residual: f64 },
}

impl fmt::Display for ContactError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ContactError::NoConvergence {
                iterations,
                residual,
            } => write!(
                f,
                "the contact iteration did not converge in {iterations} iterations (residual {residual:.3e} N)"
            ),
        }
    }
}
impl std::error::Error for ContactError {}

/// Residual [N] below which the contact forces count as converged whatever their
/// size: 1e-15 N, twelve orders below the forces of phonation (mN to N).
const FORCE_FLOOR: f64 = 1e-15;
/// Newton iterations before giving up.
const MAX_ITERATIONS: usize = 60;

impl ContactLaw {
    pub fn n(&self) -> usize {
        self.rest_gap.len()
    }

    /// The rest gap of node pair k in slice j (of `widths`), g_k + e_jk [m].
    pub fn slice_rest_gap(&self, j: usize, k: usize) -> f64 {
        if self.slice_gap.is_empty() {
            self.rest_gap[k]
        } else {
            self.rest_gap[k] + self.slice_gap[j * self.n() + k]
        }
    }

    /// F_k(Δ) [N] and dF_k/dΔ [N/m] of node pair k, the folds at rest relative to
    /// each other (the elastic penalty alone: `damped_force` with Δ̇ = 0).
    pub fn force(&self, k: usize, delta: f64) -> (f64, f64) {
        self.damped_force(k, delta, 0.0, 0.0)
    }

    /// F_k [N] and dF_k/dΔ [N/m] of node pair k with the damping, at Δ and its
    /// rate Δ̇ = `rate`, whose derivative in Δ is `rate_slope` (2/Δt in a step).
    pub fn damped_force(&self, k: usize, delta: f64, rate: f64, rate_slope: f64) -> (f64, f64) {
        let xi = self.damping;
        let (mut f, mut df) = (0.0, 0.0);
        for (j, (&w, &s)) in self.widths.iter().zip(&self.shapes).enumerate() {
            let overlap = -(self.slice_rest_gap(j, k) + s * delta);
            // δ̇ = −s Δ̇: the overlap grows as the folds approach.
            let factor = 1.0 - xi * s * rate;
            if overlap > 0.0 && factor > 0.0 {
                f += w * s * overlap * factor;
                // d(δ (1 + ξ δ̇))/dΔ = −s (1 + ξ δ̇) − δ ξ s dΔ̇/dΔ.
                df -= w * s * s * (factor + overlap * xi * rate_slope);
            }
        }
        let c = self.stiffness * self.tributary[k];
        (c * f, c * df)
    }

    /// The physical contact force k_c Σ_k a_k Σ_j w_j overlap (1 + ξ δ̇) [N] at the
    /// gaps Δ and, with damping, their rates Δ̇ (`rate`; None: at rest, the
    /// elastic penalty).
    pub fn total_force(&self, delta: &[f64], rate: Option<&[f64]>) -> f64 {
        let mut total = 0.0;
        for (k, &d) in delta.iter().enumerate() {
            let r = rate.map_or(0.0, |r| r[k]);
            for (j, (w, s)) in self.widths.iter().zip(&self.shapes).enumerate() {
                let overlap = -(self.slice_rest_gap(j, k) + s * d);
                let factor = 1.0 - self.damping * s * r;
                if overlap > 0.0 && factor > 0.0 {
                    total += self.tributary[k] * w * overlap * factor;
                }
            }
        }
        self.stiffness * total
    }

    /// Whether any node pair touches (has a contact force) at the gaps Δ.
    pub fn touching(&self, delta: &[f64]) -> bool {
        (0..self.n()).any(|k| self.force(k, delta[k]).1 != 0.0)
    }

    /// Solves F = φ(Δ* + G F) for the contact forces [N] of all node pairs; also
    /// returns the final Δ [m]. `g` is the summed flexibility [m/N].
    pub fn solve(
        &self,
        delta_star: &[f64],
        g: &DMatrix<f64>,
    ) -> Result<(Vec<f64>, Vec<f64>), ContactError> {
        self.solve_damped(delta_star, g, None)
    }

    /// `solve` with the damping over a step (`rate`; None or `damping` = 0: undamped).
    pub fn solve_damped(
        &self,
        delta_star: &[f64],
        g: &DMatrix<f64>,
        rate: Option<ContactRate>,
    ) -> Result<(Vec<f64>, Vec<f64>), ContactError> {
        let rate = rate.filter(|_| self.damping > 0.0);
        let n = self.n();
        let mut f = vec![0.0; n];
        let mut delta = delta_star.to_vec();
        // Quick exit: no pair in contact without contact forces.
        if !self.touching(&delta) {
            return Ok((f, delta));
        }
        let mut residual = f64::INFINITY;
        // Work arrays of the Newton iteration, refilled in each.
        let (mut phi, mut dphi, mut r, mut step) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut active = Vec::with_capacity(n);
        for _ in 0..MAX_ITERATIONS {
            for k in 0..n {
                (phi[k], dphi[k]) = match &rate {
                    None => self.force(k, delta[k]),
                    Some(c) => {
                        self.damped_force(k, delta[k], c.rate_at(k, delta[k]), c.two_over_dt)
                    }
                };
                r[k] = f[k] - phi[k];
            }
            let scale = phi.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-12);
            residual = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            // Relative to the largest force, or below a femtonewton (FORCE_FLOOR):
            // a node that barely touches (force ~1e-9 N) can otherwise cross the
            // penalty's kink back and forth with a residual of 1e-18 N.
            if residual <= 1e-10 * scale || residual <= FORCE_FLOOR {
                return Ok((f, delta));
            }
            // Nodes out of contact (dφ = 0) get δ_k = −r_k (their force goes to
            // φ_k = 0); the rest solve (I − D G_AA) δ_A = −r_A + D_A G_AN δ_N.
            active.clear();
            active.extend((0..n).filter(|&k| dphi[k] != 0.0));
            for (s, v) in step.iter_mut().zip(&r) {
                *s = -v;
            }
            if !active.is_empty() {
                let m = active.len();
                let mut jac = DMatrix::<f64>::zeros(m, m);
                let mut rhs = DVector::<f64>::zeros(m);
                for (a, &i) in active.iter().enumerate() {
                    let mut coupled = 0.0;
                    for k in (0..n).filter(|k| dphi[*k] == 0.0) {
                        coupled += g[(i, k)] * step[k];
                    }
                    rhs[a] = -r[i] + dphi[i] * coupled;
                    for (b, &j) in active.iter().enumerate() {
                        jac[(a, b)] = if a == b { 1.0 } else { 0.0 } - dphi[i] * g[(i, j)];
                    }
                }
                let sol = jac.lu().solve(&rhs).ok_or(ContactError::NoConvergence {
                    iterations: 0,
                    residual,
                })?;
                for (a, &i) in active.iter().enumerate() {
                    step[i] = sol[a];
                }
            }
            for k in 0..n {
                f[k] += step[k];
            }
            for k in 0..n {
                delta[k] = delta_star[k] + (0..n).map(|j| g[(k, j)] * f[j]).sum::<f64>();
            }
        }
        Err(ContactError::NoConvergence {
            iterations: MAX_ITERATIONS,
            residual,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law(n: usize) -> ContactLaw {
        ContactLaw {
            stiffness: 1e8,
            rest_gap: vec![0.0; n],
            tributary: vec![1e-4; n],
            widths: vec![0.014],
            shapes: vec![1.0],
            slice_gap: Vec::new(),
            damping: 0.0,
        }
    }

    #[test]
    fn one_node_against_a_spring_has_the_closed_form_force() {
        // A node driven to Δ* = −20 µm through a spring of flexibility g: the penalty
        // k = k_c a w gives F = k · 20 µm / (1 + k g).
        let l = law(1);
        let g = DMatrix::from_element(1, 1, 2e-3);
        let (f, delta) = l.solve(&[-20e-6], &g).unwrap();
        let k = 1e8 * 1e-4 * 0.014;
        let expected = k * 20e-6 / (1.0 + k * 2e-3);
        assert!((f[0] - expected).abs() < 1e-12 * expected);
        assert!((delta[0] + 20e-6 - 2e-3 * expected).abs() < 1e-15);
    }

    #[test]
    fn separated_nodes_get_no_force_and_coupled_nodes_release_each_other() {
        let l = law(2);
        // Node 0 pushed into contact, node 1 apart; the coupling pulls 1 further apart.
        let g = DMatrix::from_row_slice(2, 2, &[2e-3, 1e-3, 1e-3, 2e-3]);
        let (f, delta) = l.solve(&[-10e-6, 5e-6], &g).unwrap();
        assert!(f[0] > 0.0 && f[1] == 0.0);
        assert!(delta[1] > 5e-6);
        // Both pushed in, but node 1 only a little: node 0's force lifts it off.
        let (f, delta) = l.solve(&[-10e-6, -1e-9], &g).unwrap();
        assert!(f[0] > 0.0);
        assert_eq!(f[1], 0.0);
        assert!(delta[1] >= 0.0);
    }

    #[test]
    fn a_slice_with_its_own_rest_gap_adds_only_its_own_overlap() {
        // Two slices; slice 0 sees the node 30 µm further apart (a 2D polyp lower
        // there): at Δ = −50 µm only slice 1 overlaps (by 40 µm), slice 0 by 10 µm.
        let mut l = ContactLaw {
            stiffness: 2e8,
            rest_gap: vec![1e-5],
            tributary: vec![3e-4],
            widths: vec![0.004, 0.003],
            shapes: vec![1.0, 1.0],
            slice_gap: vec![3e-5, 0.0],
            damping: 0.0,
        };
        let (f, df) = l.force(0, -5e-5);
        let expected = 2e8 * 3e-4 * (0.004 * 1e-5 + 0.003 * 4e-5);
        assert!((f - expected).abs() < 1e-12 * expected);
        assert!((df + 2e8 * 3e-4 * (0.004 + 0.003)).abs() < 1e-6);
        assert!((l.total_force(&[-5e-5], None) - expected).abs() < 1e-12 * expected);
        // Lifted past the overlap: that slice carries nothing.
        l.slice_gap[0] = 5e-5;
        let (f, _) = l.force(0, -5e-5);
        assert!((f - 2e8 * 3e-4 * 0.003 * 4e-5).abs() < 1e-12 * f);
        assert_eq!(l.slice_rest_gap(1, 0), 1e-5);
    }

    #[test]
    fn the_force_over_slices_is_the_integral_of_the_overlap() {
        // A sine-shaped overlap: slices at the quarter points with s = 0.5, 1.
        let l = ContactLaw {
            stiffness: 2e8,
            rest_gap: vec![1e-5],
            tributary: vec![3e-4],
            widths: vec![0.004, 0.003],
            shapes: vec![0.5, 1.0],
            slice_gap: Vec::new(),
            damping: 0.0,
        };
        let delta = -5e-5; // overlaps 1.5e-5 at s = 0.5, 4e-5 at s = 1
        let (f, df) = l.force(0, delta);
        let expected = 2e8 * 3e-4 * (0.004 * 0.5 * 1.5e-5 + 0.003 * 1.0 * 4e-5);
        assert!((f - expected).abs() < 1e-12 * expected);
        assert!((df + 2e8 * 3e-4 * (0.004 * 0.25 + 0.003)).abs() < 1e-6);
        assert_eq!(l.force(0, 0.0), (0.0, 0.0));
    }

    /// A mass m [kg] at speed v0 [m/s] (toward the other fold) into one node pair
    /// of spring k = k_c a w: its rebound speed over v0 (the restitution), stepped by
    /// Newmark with the damped contact solved implicitly in each step, as the pair
    /// steps it (Δ = Δ* + G F, G = Δt²/(4m) for a free mass).
    fn newmark_restitution(xi: f64, v0: f64, m: f64, dt: f64) -> f64 {
        let l = ContactLaw {
            damping: xi,
            ..law(1)
        };
        let g = DMatrix::from_element(1, 1, dt * dt / (4.0 * m));
        let (mut d, mut v, mut a) = (0.0, -v0, 0.0);
        for _ in 0..100_000 {
            let star = d + dt * v + 0.25 * dt * dt * a;
            let rate = ContactRate {
                delta: &[d],
                rate: &[v],
                two_over_dt: 2.0 / dt,
            };
            let (f, next) = l.solve_damped(&[star], &g, Some(rate)).unwrap();
            let a_next = f[0] / m;
            v += 0.5 * dt * (a + a_next);
            (d, a) = (next[0], a_next);
            if d > 0.0 && v > 0.0 {
                return v / v0;
            }
        }
        panic!("no rebound");
    }

    /// The same collision by RK4 on m δ̈ = −k δ (1 + ξ δ̇) at a fine step (a second method).
    fn rk4_restitution(xi: f64, v0: f64, m: f64, k: f64) -> f64 {
        let rhs = |x: f64, u: f64| {
            let p = if x > 0.0 {
                (k * x * (1.0 + xi * u)).max(0.0)
            } else {
                0.0
            };
            -p / m
        };
        let h = 1e-9;
        let (mut x, mut u) = (0.0, v0);
        loop {
            let (k1x, k1u) = (u, rhs(x, u));
            let (k2x, k2u) = (u + 0.5 * h * k1u, rhs(x + 0.5 * h * k1x, u + 0.5 * h * k1u));
            let (k3x, k3u) = (u + 0.5 * h * k2u, rhs(x + 0.5 * h * k2x, u + 0.5 * h * k2u));
            let (k4x, k4u) = (u + h * k3u, rhs(x + h * k3x, u + h * k3u));
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            u += h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
            if x <= 0.0 && u < 0.0 {
                return -u / v0;
            }
        }
    }

    #[test]
    fn a_damped_collision_rebounds_with_the_hunt_crossley_restitution() {
        // k = 1e8 · 1e-4 · 0.014 = 140 N/m on 1e-5 kg: a contact of π√(m/k) = 0.84 ms.
        let (m, k, v0) = (1e-5, 1e8 * 1e-4 * 0.014, 0.3);
        for xi in [0.1, 1.0] {
            let e = newmark_restitution(xi, v0, m, 1e-7);
            let reference = rk4_restitution(xi, v0, m, k);
            assert!(
                (e - reference).abs() < 1e-4,
                "ξ = {xi}: Newmark {e}, RK4 {reference}"
            );
            if xi * v0 < 0.05 {
                // Hunt & Crossley's small-damping result, e ≈ 1 − (2/3) ξ v0.
                let first_order = 1.0 - 2.0 / 3.0 * xi * v0;
                assert!(
                    (e - first_order).abs() < 2.0 * (xi * v0).powi(2),
                    "ξ = {xi}: {e} vs {first_order}"
                );
            }
            assert!(e < 1.0 && e > 0.0);
        }
        // Undamped, the penalty spring gives the speed back.
        assert!((newmark_restitution(0.0, v0, m, 1e-7) - 1.0).abs() < 1e-6);
    }
}
