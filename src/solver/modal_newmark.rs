//! Newmark (β = 1/4, γ = 1/2) on a diagonalised reduced model: in an
//! M-orthonormal basis Ψ with Ψᵀ K Ψ = diag(λ), Rayleigh damping stays
//! diagonal (α + β_R λᵢ) and every coordinate is its own oscillator
//! q̈ᵢ + (α + β_R λᵢ) q̇ᵢ + λᵢ qᵢ = gᵢ. The coefficients are `Newmark`'s, so
//! the step is the Galerkin projection of the full-order step onto span Ψ:
//! with a complete basis it is the full-order step in other coordinates.
//! K̂ is diagonal; its "factor" is 1/k̂ᵢ, cached per Δt as `Newmark` caches its factor.

use super::newmark::{
    finish_states, Coefficients, NewmarkError, NewmarkState, Rayleigh, BETA, CACHE_SIZE, DT_MATCH,
    GAMMA,
};
use std::sync::Arc;

#[derive(Debug, Clone)]
pub struct ModalNewmark {
    /// λᵢ = ωᵢ² [rad²/s²].
    lambda: Arc<Vec<f64>>,
    damping: Rayleigh,
    /// (Δt, 1/k̂ᵢ) for the step sizes last used.
    cache: Vec<(f64, Arc<Vec<f64>>)>,
    /// u_{n+1} of each system of the last `predict_many`, one column each.
    predicted: Vec<f64>,
    predicted_cols: usize,
}

impl ModalNewmark {
    pub fn new(lambda: Arc<Vec<f64>>, damping: Rayleigh) -> Self {
        Self {
            lambda,
            damping,
            cache: Vec::new(),
            predicted: Vec::new(),
            predicted_cols: 0,
        }
    }

    pub fn n(&self) -> usize {
        self.lambda.len()
    }

    /// 1/k̂ᵢ(Δt) and the Δt they are for (a cached Δt within 1e-9 is reused, as in `Newmark`).
    pub fn factor_for(&mut self, dt: f64) -> Result<(f64, Arc<Vec<f64>>), NewmarkError> {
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
        let inv: Vec<f64> = self
            .lambda
            .iter()
            .map(|&l| 1.0 / ((1.0 + c1 * beta) * l + c0 + c1 * alpha))
            .collect();
        let inv = Arc::new(inv);
        if self.cache.len() == CACHE_SIZE {
            self.cache.remove(CACHE_SIZE - 1);
        }
        self.cache.insert(0, (dt, inv.clone()));
        Ok((dt, inv))
    }

    /// At coordinates q₀ with q̇₀ = 0 under the load g₀: q̈₀ = g₀ − λ q₀.
    pub fn initial_state_at(&self, u: Vec<f64>, g0: &[f64]) -> NewmarkState {
        let a = g0
            .iter()
            .zip(&u)
            .zip(self.lambda.iter())
            .map(|((g, q), l)| g - l * q)
            .collect();
        NewmarkState {
            v: vec![0.0; u.len()],
            u,
            a,
        }
    }

    /// u_{n+1} of each system under its (generalized) load, as `Newmark::predict_many`.
    pub fn predict_many(
        &mut self,
        states: &[&NewmarkState],
        forces: &[&[f64]],
        dt: f64,
    ) -> Result<f64, NewmarkError> {
        assert_eq!(states.len(), forces.len());
        let (dt, inv) = self.factor_for(dt)?;
        let c = Coefficients::new(dt);
        let Rayleigh { alpha, beta } = self.damping;
        let n = self.n();
        self.predicted.resize(n * states.len(), 0.0);
        for (col, (s, f)) in states.iter().zip(forces).enumerate() {
            let out = &mut self.predicted[col * n..(col + 1) * n];
            for i in 0..n {
                // F̂ = F + M[(c0 u + c2 v + c3 a) + α w] + K[β w], w = c1 u + c4 v + c5 a (M = I, K = λ).
                let w = c.c1 * s.u[i] + c.c4 * s.v[i] + c.c5 * s.a[i];
                let rhs = f[i]
                    + (c.c0 * s.u[i] + c.c2 * s.v[i] + c.c3 * s.a[i] + alpha * w)
                    + self.lambda[i] * (beta * w);
                out[i] = rhs * inv[i];
            }
        }
        self.predicted_cols = states.len();
        Ok(dt)
    }

    pub fn predicted(&self, col: usize) -> &[f64] {
        let n = self.n();
        &self.predicted[col * n..(col + 1) * n]
    }

    pub fn predicted_mut(&mut self, col: usize) -> &mut [f64] {
        let n = self.n();
        &mut self.predicted[col * n..(col + 1) * n]
    }

    /// Velocities and accelerations from the (corrected) u_{n+1}, as `Newmark::finish_many`.
    pub fn finish_many(&mut self, states: &mut [&mut NewmarkState], dt: f64) {
        assert_eq!(
            states.len(),
            self.predicted_cols,
            "finish the systems predicted"
        );
        finish_states(&self.predicted, self.n(), states, dt);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_damped_oscillator_decays_at_its_exact_rate_and_period_within_newmark_error() {
        // One coordinate, ω = 2π·100 Hz, ζ = βω/2 = 0.05: the trapezoidal rule's
        // period error is (ωΔt)²/12 and it adds no numerical damping.
        let omega = 2.0 * std::f64::consts::PI * 100.0;
        let beta = 0.1 / omega;
        let mut nm =
            ModalNewmark::new(Arc::new(vec![omega * omega]), Rayleigh { alpha: 0.0, beta });
        let mut s = nm.initial_state_at(vec![1.0], &[0.0]);
        let dt = 1e-5;
        let (mut t, mut peaks, mut last) = (0.0, Vec::new(), (1.0f64, 1.0f64));
        for _ in 0..20000 {
            nm.predict_many(&[&s], &[&[0.0]], dt).unwrap();
            nm.finish_many(&mut [&mut s], dt);
            t += dt;
            if last.1 > last.0 && last.1 > s.u[0] {
                peaks.push((t - dt, last.1));
            }
            last = (last.1, s.u[0]);
        }
        let zeta = 0.05;
        let period = peaks[5].0 - peaks[4].0;
        let damped = 2.0 * std::f64::consts::PI / (omega * (1.0f64 - zeta * zeta).sqrt());
        assert!((period / damped - 1.0).abs() < 2e-3, "{period} vs {damped}");
        let decrement = (peaks[4].1 / peaks[5].1).ln();
        let exact = 2.0 * std::f64::consts::PI * zeta / (1.0f64 - zeta * zeta).sqrt();
        assert!(
            (decrement / exact - 1.0).abs() < 1e-2,
            "{decrement} vs {exact}"
        );
    }
}
