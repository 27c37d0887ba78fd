//! Quasi-steady Bernoulli flow through the glottis (thesis chapter 3), with the
//! corrections of ../shared/reference/PARAMETERS.md ("pitfalls"):
//!
//! * flow rate, lungs (stagnant, P_up) to the separation point (P_down):
//!   P_up − P_down = (ρ/2) Q²/A_S² + R_v Q, i.e. Q = A_S √(2ΔP/ρ) (eq. 3.6) when the
//!   viscous resistance R_v is off, and the loss included consistently when on;
//! * separation where the *interpolated* area first reaches γ_S A_min downstream
//!   of the minimum (eq. 3.7), at the exit if it never does;
//! * intraglottal pressure marched from P_up (eq. 3.11 in pressure form):
//!   p(s) = P_up − α (ρ Q²/2)(1/A(s)² − 1/A₀²) − Q R_v(s₀→s),
//!   and P_down downstream of separation;
//! * Poiseuille loss of a slit of length l_g (Ishizaka & Flanagan 1972):
//!   dp/ds = 12 μ Q / (l_g h³), integrated exactly for a gap h linear in s;
//! * a closed glottis (gap ≤ h_closed somewhere): Q = 0, P_up up to the closure,
//!   P_down after it;
//! * a reversed pressure difference: the same problem solved from the superior
//!   end, Q < 0.
//!
//! Areas are A = l_g h with l_g the fold length and h the gap between the folds.
//!
//! Optionally (`solve_flow_with`) the air in the attached channel has mass:
//! the unsteady Bernoulli equation along the channel adds ρ ∂u/∂t, so that
//!   P_up − P_down = I dQ/dt + (ρ/2) Q²/A_S² + R_v Q,  I = ρ ∫ ds/A from the
//! inlet to the separation point (the glottal inertance of Ishizaka & Flanagan
//! 1972, eq. 2, over the channel's own shape), and the pressure march loses
//! ρ (dQ/dt) ∫ ds/A as well. Q is then a state, stepped by backward Euler
//! (`solve_flow_with`).

/// Constants of the flow model, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlowParams {
    /// Air density ρ [kg/m³].
    pub rho: f64,
    /// Air dynamic viscosity μ [Pa·s].
    pub mu: f64,
    /// Vena-contracta loss factor α [-] (thesis: 1.25).
    pub alpha_vc: f64,
    /// Separation area ratio γ_S = A_S/A_min [-].
    pub gamma_sep: f64,
    /// Include the Poiseuille loss.
    pub viscous: bool,
    /// Glottal (fold) length l_g [m].
    pub length: f64,
}

/// The flow state for one glottal geometry.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FlowSolution {
    /// Volume flow rate, positive inferior → superior [m³/s].
    pub q: f64,
    /// The channel's law (ρ/2A_S²) q² + R_v q = ΔP in the direction solved:
    /// k = ρ/(2 A_S²) [kg/m⁷] and R_v [Pa·s/m³] (k = ∞ when closed).
    pub k: f64,
    pub r_v: f64,
    /// Minimum area [m²].
    pub a_min: f64,
    /// Minimum gap [m].
    pub h_min: f64,
    /// x of the minimum area [m].
    pub x_min: f64,
    /// x of flow separation [m] (of the closure when closed).
    pub x_sep: f64,
    /// Whether the glottis is closed.
    pub closed: bool,
    /// +1 for flow toward +x, −1 for reversed flow.
    dir: f64,
    /// Stations in the streamwise coordinate s = dir·x, ascending, and their gaps.
    s: Vec<f64>,
    h: Vec<f64>,
    /// ∫ 12 μ /(l_g h³) ds from s₀ to each station [Pa·s/m³], up to the far end
    /// of the segment where the flow separates (0 past it: never read).
    resistance: Vec<f64>,
    s_sep: f64,
    p_up: f64,
    p_down: f64,
    /// α ρ Q²/2 [Pa·m⁴] and 1/A₀² [1/m⁴].
    bernoulli: f64,
    inv_a0_sq: f64,
    length: f64,
    mu: f64,
    viscous: bool,
    /// With inertia: ρ ∫ ds/A from s₀ to each station [kg/m⁴] (as `resistance`),
    /// ρ/l_g, the inertance I to separation [kg/m⁴] and d|Q|/dt over the step in
    /// the direction solved [m³/s²]; I and dQ/dt are 0 without inertia.
    inertance: Vec<f64>,
    rho_over_l: f64,
    pub i_sep: f64,
    q_dot: f64,
}

/// The air's inertia (`solve_flow_with`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Inertia {
    /// A step of Δt = `dt` [s] from the flow `q_prev` [m³/s] at its start.
    Step { q_prev: f64, dt: f64 },
    /// The flow `q` [m³/s] as it is (a state): dQ/dt from the channel's law,
    /// I dQ/dt = ΔP − (ρ/2) Q|Q|/A_S² − R_v Q.
    At { q: f64 },
}

impl Inertia {
    /// The flow the air already has [m³/s].
    fn moving(&self) -> f64 {
        match *self {
            Inertia::Step { q_prev, .. } => q_prev,
            Inertia::At { q } => q,
        }
    }
}

/// ∫ ds / h over [0, Δs] for h linear from h_a to h_b.
fn inv_integral(ds: f64, ha: f64, hb: f64) -> f64 {
    if (ha - hb).abs() <= 1e-9 * ha.max(hb) {
        ds * 2.0 / (ha + hb)
    } else {
        ds * (ha / hb).ln() / (ha - hb)
    }
}

/// ∫ ds / h³ over [0, Δs] for h linear from h_a to h_b.
fn inv_cube_integral(ds: f64, ha: f64, hb: f64) -> f64 {
    ds * (ha + hb) / (2.0 * ha * ha * hb * hb)
}

impl FlowSolution {
    /// Locates s: the index i of the segment [s_i, s_{i+1}] and the gap there.
    /// The search starts from `hint` (the last segment found) and walks: the
    /// same i as a bisection of the ascending s (the last s_i ≤ s, at most n − 2),
    /// in O(1) for the ascending points a pressure load asks for.
    fn locate(&self, s: f64, hint: &mut usize) -> (usize, f64) {
        let n = self.s.len();
        let s = s.clamp(self.s[0], self.s[n - 1]);
        let mut i = (*hint).min(n - 2);
        while i > 0 && self.s[i] > s {
            i -= 1;
        }
        while i + 2 < n && self.s[i + 1] <= s {
            i += 1;
        }
        *hint = i;
        let t = (s - self.s[i]) / (self.s[i + 1] - self.s[i]);
        (i, self.h[i] + t * (self.h[i + 1] - self.h[i]))
    }

    /// The direction the channel was solved in: +1 toward +x, −1 reversed (that of
    /// the pressure difference, or with the air's inertia that of its flow).
    pub fn direction(&self) -> f64 {
        self.dir
    }

    /// Static pressure [Pa] at x on the medial surface.
    pub fn pressure_at(&self, x: f64) -> f64 {
        self.pressure_near(x, &mut 0)
    }

    /// `pressure_at(x)`, its search started from `hint` and left there for the
    /// next x (a walk along the surface costs O(1) a point).
    pub fn pressure_near(&self, x: f64, hint: &mut usize) -> f64 {
        let s = self.dir * x;
        if self.s.len() < 2 {
            return self.p_up;
        }
        if s > self.s_sep {
            return self.p_down;
        }
        if self.closed {
            return self.p_up;
        }
        let (i, h) = self.locate(s, hint);
        let a = self.length * h;
        let mut p = self.p_up - self.bernoulli * (1.0 / (a * a) - self.inv_a0_sq);
        if self.viscous {
            let r = self.resistance[i]
                + 12.0 * self.mu / self.length
                    * inv_cube_integral(s.max(self.s[0]) - self.s[i], self.h[i], h);
            p -= self.q.abs() * r;
        }
        if self.q_dot != 0.0 {
            let l = self.inertance[i]
                + self.rho_over_l * inv_integral(s.max(self.s[0]) - self.s[i], self.h[i], h);
            p -= self.q_dot * l;
        }
        p
    }

    /// The mean pressure [Pa] on the medial segment from x = `xa` to `xb`, continuous
    /// as the separation point (or the closure) crosses it: the pressure of the part
    /// upstream of separation, at that part's midpoint, weighted by its share of the
    /// segment, and P_down over the rest. A segment that separation does not cross
    /// gets `pressure_near` at its midpoint, as the midpoint rule does; the midpoint
    /// rule alone jumps by P − P_down where separation passes a segment's midpoint,
    /// a jump in the right-hand side a host integrator must step across (Model
    /// Exchange).
    pub fn segment_pressure(&self, xa: f64, xb: f64, hint: &mut usize) -> f64 {
        let (sa, sb) = (self.dir * xa, self.dir * xb);
        let (lo, hi) = (sa.min(sb), sa.max(sb));
        if self.s.len() < 2 || hi <= self.s_sep || hi <= lo {
            return self.pressure_near(0.5 * (xa + xb), hint);
        }
        if lo >= self.s_sep {
            return self.p_down;
        }
        let upstream = (self.s_sep - lo) / (hi - lo);
        let middle = self.dir * 0.5 * (lo + self.s_sep);
        upstream * self.pressure_near(middle, hint) + (1.0 - upstream) * self.p_down
    }
}

/// The positive root q of k q² + R q = ΔP for ΔP > 0 (0 otherwise), in the
/// cancellation-free form 2ΔP / (R + √(R² + 4kΔP)); its derivative dq/dΔP is
/// 1/√(R² + 4kΔP).
pub fn flow_for(k: f64, r: f64, dp: f64) -> f64 {
    if dp > 0.0 && k.is_finite() {
        2.0 * dp / (r + (r * r + 4.0 * k * dp).sqrt())
    } else {
        0.0
    }
}

/// Solves the flow for gaps `h` [m] at stations `x` [m] (ascending, at least 2),
/// `h_closed` [m] the gap at or below which the glottis counts as closed.
/// The solution goes into `out`, whose vectors are reused (no allocation in the
/// time loop).
pub fn solve_flow(
    params: &FlowParams,
    x: &[f64],
    h: &[f64],
    p_sub: f64,
    p_supra: f64,
    h_closed: f64,
    out: &mut FlowSolution,
) {
    solve_flow_with(params, x, h, p_sub, p_supra, h_closed, None, out)
}

/// `solve_flow` with the air's inertia (module doc; None: quasi-steady, the same). `Inertia::Step`:
/// I (Q − Q_prev)/Δt + (ρ/2) Q²/A_S² + R_v Q = P_up − P_down by backward Euler,
/// in closed form; where the pressures would reverse the moving column within
/// the step, it stops (Q = 0) and the next step starts it the other way.
/// `Inertia::At`: Q as given and dQ/dt from the same law. The channel is solved
/// in the direction the air already moves (that of the pressure difference when
/// it is at rest). A closed channel stops the column (Q = 0).
#[allow(clippy::too_many_arguments)]
pub fn solve_flow_with(
    params: &FlowParams,
    x: &[f64],
    h: &[f64],
    p_sub: f64,
    p_supra: f64,
    h_closed: f64,
    inertia: Option<Inertia>,
    out: &mut FlowSolution,
) {
    debug_assert_eq!(x.len(), h.len());
    let forward = match inertia {
        Some(i) if i.moving() != 0.0 => i.moving() > 0.0,
        _ => p_sub >= p_supra,
    };
    let dir = if forward { 1.0 } else { -1.0 };
    let (p_up, p_down) = if forward {
        (p_sub, p_supra)
    } else {
        (p_supra, p_sub)
    };
    // The work vectors of the last solution are reused: no allocation a step.
    let mut s = std::mem::take(&mut out.s);
    let mut hs = std::mem::take(&mut out.h);
    let mut resistance = std::mem::take(&mut out.resistance);
    let mut inertance = std::mem::take(&mut out.inertance);
    inertance.clear();
    s.clear();
    s.extend(x.iter().map(|&v| dir * v));
    hs.clear();
    hs.extend_from_slice(h);
    if !forward {
        s.reverse();
        hs.reverse();
    }
    let n = s.len();
    resistance.clear();
    resistance.resize(n, 0.0);
    let l = params.length;
    *out = FlowSolution {
        q: 0.0,
        k: f64::INFINITY,
        r_v: 0.0,
        a_min: 0.0,
        h_min: 0.0,
        x_min: 0.0,
        x_sep: 0.0,
        closed: true,
        dir,
        s,
        h: hs,
        resistance,
        s_sep: f64::INFINITY,
        p_up,
        p_down,
        bernoulli: 0.0,
        inv_a0_sq: 0.0,
        length: l,
        mu: params.mu,
        viscous: params.viscous,
        inertance,
        rho_over_l: params.rho / l,
        i_sep: 0.0,
        q_dot: 0.0,
    };
    let sol = out;
    if n < 2 {
        return;
    }
    let (s, hs) = (&sol.s, &sol.h);
    let i_min = (0..n)
        .min_by(|&a, &b| hs[a].total_cmp(&hs[b]))
        .expect("n ≥ 2");
    sol.h_min = hs[i_min];
    sol.a_min = l * hs[i_min];
    sol.x_min = dir * s[i_min];

    if let Some(i_c) = (0..n).find(|&i| hs[i] <= h_closed) {
        sol.s_sep = s[i_c];
        sol.x_sep = dir * s[i_c];
        return;
    }
    sol.closed = false;
    // Upstream of the minimum the air follows the narrowest passage met so far: where
    // a wall recedes (a local recess of the convergent part), the stream does not
    // expand into it but passes over it, so the pressure there is the stream's.
    // The gap of the pressure march is therefore the running minimum from the inlet.
    // Without it a recess raises its own pressure toward P_up (less velocity in a
    // wider passage), which pushes it further out: a local divergence of the soft
    // medial surface that no mesh refinement cures.
    for i in 1..=i_min {
        sol.h[i] = sol.h[i].min(sol.h[i - 1]);
    }
    let (s, hs) = (&sol.s, &sol.h);

    // Separation: where the interpolated gap first reaches γ_S h_min past the minimum.
    let h_target = params.gamma_sep * sol.h_min;
    let (mut s_sep, mut h_sep) = (s[n - 1], hs[n - 1]);
    // Stations past the separation segment's far end are never read for a
    // resistance (their pressure is P_down): `wetted` is how many are.
    let mut wetted = n;
    for j in i_min..n - 1 {
        if hs[j + 1] >= h_target {
            // γ_S = 1 reaches the target at the minimum itself, where a flat
            // stretch (hs[j + 1] = hs[j]) would make the interpolation 0/0:
            // the flow separates at the narrowest station.
            let t = if hs[j] >= h_target {
                0.0
            } else {
                ((h_target - hs[j]) / (hs[j + 1] - hs[j])).clamp(0.0, 1.0)
            };
            s_sep = s[j] + t * (s[j + 1] - s[j]);
            h_sep = h_target;
            wetted = j + 2;
            break;
        }
    }
    sol.s_sep = s_sep;
    sol.x_sep = dir * s_sep;

    let visc = 12.0 * params.mu / l;
    // The resistance along the wetted channel, where the Poiseuille loss is on
    // (only `pressure_near` with `viscous` reads it, upstream of separation).
    if params.viscous {
        for i in 1..wetted {
            sol.resistance[i] =
                sol.resistance[i - 1] + visc * inv_cube_integral(s[i] - s[i - 1], hs[i - 1], hs[i]);
        }
    }
    let r_v = if params.viscous {
        let (i, h_at) = sol.locate(s_sep, &mut 0);
        sol.resistance[i] + visc * inv_cube_integral(s_sep - sol.s[i], sol.h[i], h_at)
    } else {
        0.0
    };
    // (ρ/2) Q²/A_S² + R_v Q = ΔP, solved in the cancellation-free form.
    let dp = p_up - p_down;
    let a_s = l * h_sep;
    let k = 0.5 * params.rho / (a_s * a_s);
    let q = match inertia {
        None => flow_for(k, r_v, dp),
        Some(inertia) => {
            // ρ ∫ ds/A along the wetted channel (the gaps the march uses), to separation.
            let rho_l = params.rho / l;
            sol.inertance.resize(n, 0.0);
            for i in 1..wetted {
                sol.inertance[i] =
                    sol.inertance[i - 1] + rho_l * inv_integral(s[i] - s[i - 1], hs[i - 1], hs[i]);
            }
            let (i, h_at) = sol.locate(s_sep, &mut 0);
            let i_sep = sol.inertance[i] + rho_l * inv_integral(s_sep - sol.s[i], sol.h[i], h_at);
            sol.i_sep = i_sep;
            // The flow the air has, in the direction solved (≥ 0 by its choice).
            let moving = (dir * inertia.moving()).max(0.0);
            match inertia {
                Inertia::Step { dt, .. } => {
                    let q = flow_for(k, r_v + i_sep / dt, dp + i_sep * moving / dt);
                    sol.q_dot = (q - moving) / dt;
                    q
                }
                Inertia::At { .. } => {
                    // (No air column where the channel separates at its inlet.)
                    if i_sep > 0.0 {
                        sol.q_dot = (dp - k * moving * moving - r_v * moving) / i_sep;
                    }
                    moving
                }
            }
        }
    };
    sol.k = k;
    sol.r_v = r_v;
    sol.q = dir * q;
    sol.bernoulli = params.alpha_vc * 0.5 * params.rho * q * q;
    let a0 = l * sol.h[0];
    sol.inv_a0_sq = 1.0 / (a0 * a0);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solved(
        p: &FlowParams,
        x: &[f64],
        h: &[f64],
        p_sub: f64,
        p_supra: f64,
        h_closed: f64,
    ) -> FlowSolution {
        let mut sol = FlowSolution::default();
        solve_flow(p, x, h, p_sub, p_supra, h_closed, &mut sol);
        sol
    }

    fn params(viscous: bool) -> FlowParams {
        FlowParams {
            rho: 1.2,
            mu: 1.8e-5,
            alpha_vc: 1.25,
            gamma_sep: 1.2,
            viscous,
            length: 0.014,
        }
    }

    /// A convergent–divergent channel: gap 0.8 mm → 0.1 mm at x = 3 mm → 0.5 mm at 4.5 mm.
    fn channel() -> (Vec<f64>, Vec<f64>) {
        let x: Vec<f64> = (0..=45).map(|i| i as f64 * 1e-4).collect();
        let h = x
            .iter()
            .map(|&x| {
                if x <= 3e-3 {
                    8e-4 - 7e-4 * x / 3e-3
                } else {
                    1e-4 + 4e-4 * (x - 3e-3) / 1.5e-3
                }
            })
            .collect();
        (x, h)
    }

    #[test]
    fn inviscid_flow_matches_the_closed_form() {
        let (x, h) = channel();
        let p = params(false);
        let (p_sub, p_supra) = (800.0, 0.0);
        let sol = solved(&p, &x, &h, p_sub, p_supra, 1e-6);
        let a_min = p.length * 1e-4;
        let a_s = p.gamma_sep * a_min;
        let q = a_s * (2.0 * (p_sub - p_supra) / p.rho).sqrt();
        assert!((sol.q - q).abs() < 1e-12 * q);
        assert!((sol.a_min - a_min).abs() < 1e-15);
        // Separation where h = 1.2e-4 on the divergent line: x = 3e-3 + 0.2e-4/4e-4·1.5e-3.
        assert!((sol.x_sep - (3e-3 + 0.05 * 1.5e-3)).abs() < 1e-12);
        let a0 = p.length * 8e-4;
        for &xi in &[0.0, 1e-3, 2.05e-3, 3e-3] {
            let hx = 8e-4 - 7e-4 * xi / 3e-3; // on the convergent line
            let a = p.length * hx;
            let expected =
                p_sub - p.alpha_vc * 0.5 * p.rho * q * q * (1.0 / (a * a) - 1.0 / (a0 * a0));
            assert!(
                (sol.pressure_at(xi) - expected).abs() < 1e-9 * p_sub,
                "x = {xi}"
            );
        }
        assert_eq!(sol.pressure_at(4e-3), p_supra);
    }

    #[test]
    fn separation_at_the_minimum_of_a_flat_strip_is_finite() {
        // γ_S = 1 (its declared lower bound): the jet leaves at the narrowest
        // station. The channel converges to a flat strip of gap 0.1 mm from x = 2 to
        // 3 mm and diverges after it; the interpolation toward γ_S h_min met 0/0 on
        // the strip and gave Q = NaN.
        let x: Vec<f64> = (0..=45).map(|i| i as f64 * 1e-4).collect();
        let h: Vec<f64> = (0..=45i32)
            .map(|i| 1e-4 + 2e-5 * f64::from((20 - i).max(0) + (i - 30).max(0)))
            .collect();
        let p = FlowParams {
            gamma_sep: 1.0,
            ..params(false)
        };
        let sol = solved(&p, &x, &h, 800.0, 0.0, 1e-6);
        let q = p.length * 1e-4 * (2.0 * 800.0 / p.rho).sqrt();
        assert!((sol.q - q).abs() < 1e-12 * q, "Q = {}", sol.q);
        // The first station of the strip, where the gap first reaches h_min.
        assert!((sol.x_sep - 2e-3).abs() < 1e-12, "x_sep = {}", sol.x_sep);
    }

    #[test]
    fn viscous_flow_in_a_uniform_slit_matches_poiseuille_with_exit_loss() {
        // Uniform gap: the area never grows, separation is at the exit, A_S = A.
        let h0 = 2e-4;
        let x: Vec<f64> = (0..=10).map(|i| i as f64 * 3e-4).collect();
        let h = vec![h0; x.len()];
        let p = params(true);
        let dp = 500.0;
        let sol = solved(&p, &x, &h, dp, 0.0, 1e-6);
        let len = 3e-3;
        let r = 12.0 * p.mu * len / (p.length * h0.powi(3));
        let k = 0.5 * p.rho / (p.length * h0).powi(2);
        let q = (-r + (r * r + 4.0 * k * dp).sqrt()) / (2.0 * k);
        assert!((sol.q - q).abs() < 1e-12 * q);
        // Pressure falls linearly by the Poiseuille drop (no area change).
        for &xi in &[0.0, 1.2e-3, 2.9e-3] {
            let expected = dp - q * 12.0 * p.mu * xi / (p.length * h0.powi(3));
            assert!((sol.pressure_at(xi) - expected).abs() < 1e-9 * dp);
        }
    }

    #[test]
    fn reversed_pressure_gives_the_mirrored_flow() {
        let (x, h) = channel();
        let p = params(true);
        let fwd = solved(&p, &x, &h, 600.0, 100.0, 1e-6);
        // Mirror the channel about its mid-point and swap the pressures.
        let xm: Vec<f64> = x.iter().rev().map(|&v| 4.5e-3 - v).collect();
        let hm: Vec<f64> = h.iter().rev().copied().collect();
        let rev = solved(&p, &xm, &hm, 100.0, 600.0, 1e-6);
        assert!((rev.q + fwd.q).abs() < 1e-12 * fwd.q.abs());
        for &xi in &[0.0, 1e-3, 2.5e-3, 4.4e-3] {
            assert!((rev.pressure_at(4.5e-3 - xi) - fwd.pressure_at(xi)).abs() < 1e-9);
        }
    }

    #[test]
    fn closed_glottis_has_no_flow_and_piecewise_pressure() {
        let (x, mut h) = channel();
        h[30] = 1e-6; // closed at x = 3 mm
        let sol = solved(&params(true), &x, &h, 800.0, 0.0, 2e-6);
        assert!(sol.closed);
        assert_eq!(sol.q, 0.0);
        assert_eq!(sol.pressure_at(1e-3), 800.0);
        assert_eq!(sol.pressure_at(4e-3), 0.0);
    }

    /// Segment loads off the separation point are the midpoint rule's (bit for bit)
    /// or P_down; the segment separation crosses is split at it; and as separation
    /// sweeps across nodes and midpoints the summed load moves continuously, where
    /// the midpoint rule jumps by (P − P_down) Δx at every midpoint.
    #[test]
    fn segment_loads_are_continuous_as_separation_crosses_a_segment() {
        let p = params(true);
        let (x, h0) = channel();
        // Diverging part h = h_min + k (x − 3 mm): separation (h = 1.2 h_min) at
        // 3 mm + 0.2 h_min / k, swept from 3.02 to 3.18 mm across the node at 3.1 mm.
        let geometry = |x_sep: f64| -> Vec<f64> {
            let k = 0.2e-4 / (x_sep - 3e-3);
            x.iter()
                .zip(&h0)
                .map(|(&xi, &hi)| {
                    if xi <= 3e-3 {
                        hi
                    } else {
                        1e-4 + k * (xi - 3e-3)
                    }
                })
                .collect()
        };
        let load = |sol: &FlowSolution, smooth: bool| -> f64 {
            let mut hint = 0;
            x.windows(2)
                .map(|w| {
                    let pr = if smooth {
                        sol.segment_pressure(w[0], w[1], &mut hint)
                    } else {
                        sol.pressure_near(0.5 * (w[0] + w[1]), &mut hint)
                    };
                    pr * (w[1] - w[0])
                })
                .sum()
        };
        let (mut smooth, mut midpoint) = (Vec::new(), Vec::new());
        for i in 0..=200 {
            let target = 3.02e-3 + 0.16e-3 * i as f64 / 200.0;
            let sol = solved(&p, &x, &geometry(target), 800.0, 0.0, 1e-6);
            assert!(
                (sol.x_sep - target).abs() < 1e-9,
                "{} vs {target}",
                sol.x_sep
            );
            // The split segment by its definition; the others as the midpoint rule.
            let mut hint = 0;
            for w in x.windows(2) {
                let got = sol.segment_pressure(w[0], w[1], &mut hint);
                let mid = sol.pressure_at(0.5 * (w[0] + w[1]));
                if w[1] <= sol.x_sep {
                    assert_eq!(got, mid);
                } else if w[0] >= sol.x_sep {
                    assert_eq!(got, sol.p_down);
                } else {
                    let f = (sol.x_sep - w[0]) / (w[1] - w[0]);
                    let want =
                        f * sol.pressure_at(0.5 * (w[0] + sol.x_sep)) + (1.0 - f) * sol.p_down;
                    assert!((got - want).abs() < 1e-9 * want.abs().max(1.0));
                }
            }
            smooth.push(load(&sol, true));
            midpoint.push(load(&sol, false));
        }
        let largest_step = |v: &[f64]| {
            v.windows(2)
                .map(|w| (w[1] - w[0]).abs())
                .fold(0.0, f64::max)
        };
        let (s, m) = (largest_step(&smooth), largest_step(&midpoint));
        // A 0.8 µm step of separation moves the split load by about (P − P_down) ·
        // 0.8 µm; the midpoint rule's jump is (P − P_down) · 0.1 mm.
        assert!(
            m > 20.0 * s,
            "midpoint jump {m} against the split's largest step {s}"
        );
        assert!(s < 2e-3, "{s} Pa·m in one step");
    }

    #[test]
    fn equal_pressures_give_no_flow() {
        let (x, h) = channel();
        let sol = solved(&params(true), &x, &h, 300.0, 300.0, 1e-6);
        assert_eq!(sol.q, 0.0);
        assert_eq!(sol.pressure_at(2e-3), 300.0);
    }

    /// A uniform slit of gap `h` and depth 3 mm (stations every 0.1 mm).
    fn slit(h: f64) -> (Vec<f64>, Vec<f64>) {
        let x: Vec<f64> = (0..=30).map(|i| i as f64 * 1e-4).collect();
        let hs = vec![h; x.len()];
        (x, hs)
    }

    /// Steps the inviscid slit's air from rest under ΔP with Δt, to `t_end`.
    fn start_up(dt: f64, t_end: f64, dp: f64) -> f64 {
        let p = params(false);
        let (x, h) = slit(2e-4);
        let mut q = 0.0;
        let mut sol = FlowSolution::default();
        for _ in 0..(t_end / dt).round() as usize {
            let inertia = Inertia::Step { q_prev: q, dt };
            solve_flow_with(&p, &x, &h, dp, 0.0, 0.0, Some(inertia), &mut sol);
            q = sol.q;
        }
        q
    }

    #[test]
    fn the_air_of_a_rigid_slit_starts_up_as_the_analytic_solution() {
        // I dQ/dt = ΔP − k Q² from rest: Q = Q∞ tanh(t/τ), Q∞ = √(ΔP/k),
        // τ = I/√(kΔP); I = ρ T/A, k = ρ/(2A²) for the slit (separation at its exit).
        let p = params(false);
        let (a, depth, dp) = (p.length * 2e-4, 3e-3, 800.0);
        let (i, k) = (p.rho * depth / a, 0.5 * p.rho / (a * a));
        let (q_inf, tau) = ((dp / k).sqrt(), i / (k * dp).sqrt());
        let exact = q_inf * (1.0f64).tanh();
        let mut errors = Vec::new();
        for n in [100.0, 200.0, 400.0] {
            let q = start_up(tau / n, tau, dp);
            errors.push((q - exact).abs() / exact);
        }
        assert!(errors[0] < 0.01, "Δt = τ/100: error {:e}", errors[0]);
        // Backward Euler: first order (the error halves with Δt).
        for w in errors.windows(2) {
            let rate = w[0] / w[1];
            assert!(
                (rate - 2.0).abs() < 0.1,
                "order: error ratio {rate} ({errors:?})"
            );
        }
        // Long after the start, the quasi-steady flow.
        let late = start_up(tau / 20.0, 20.0 * tau, dp);
        assert!((late / q_inf - 1.0).abs() < 1e-9, "{late} vs {q_inf}");
    }

    #[test]
    fn the_inertial_pressure_march_ends_at_the_downstream_pressure() {
        // α = 1 and no viscosity: the march gives P_up − p(s_sep) = ρQ²/2 (1/A_S² − 1/A₀²)
        // + I dQ/dt, and the step's law P_up − P_down = ρQ²/(2A_S²) + I dQ/dt, so
        // p(s_sep) − P_down = ρQ²/(2A₀²), whatever the air's acceleration.
        let p = FlowParams {
            alpha_vc: 1.0,
            ..params(false)
        };
        let (x, h) = channel();
        let dt = 2e-5;
        let solved = |inertia| {
            let mut sol = FlowSolution::default();
            solve_flow_with(&p, &x, &h, 800.0, 100.0, 0.0, Some(inertia), &mut sol);
            sol
        };
        for q_prev in [0.0, 1e-4, 3e-4] {
            let sol = solved(Inertia::Step { q_prev, dt });
            assert!(sol.i_sep > 0.0 && !sol.closed);
            let a0 = p.length * h[0];
            let expected = 100.0 + 0.5 * p.rho * sol.q * sol.q / (a0 * a0);
            let got = sol.pressure_at(sol.x_sep);
            assert!(
                (got - expected).abs() < 1e-9 * 800.0,
                "Q_prev {q_prev}: {got} vs {expected}"
            );
            // The same flow as a state: its dQ/dt is the step's (the law is the same).
            let at = solved(Inertia::At { q: sol.q });
            let q_dot = (sol.q - q_prev) / dt;
            assert!(
                (at.q_dot - q_dot).abs() < 1e-9 * q_dot.abs().max(1.0),
                "{} vs {q_dot}",
                at.q_dot
            );
            assert_eq!(at.q, sol.q);
        }
    }

    #[test]
    fn a_closed_channel_stops_the_air_and_a_moving_column_keeps_its_direction() {
        let p = params(true);
        let (x, mut h) = channel();
        let mut sol = FlowSolution::default();
        // The column moves up against a pressure that has just reversed: it slows, not reverses.
        let step = Inertia::Step {
            q_prev: 2e-4,
            dt: 2e-5,
        };
        solve_flow_with(&p, &x, &h, 100.0, 300.0, 0.0, Some(step), &mut sol);
        assert!(sol.q > 0.0 && sol.q < 2e-4, "{}", sol.q);
        h[20] = -1e-5;
        solve_flow_with(&p, &x, &h, 800.0, 0.0, 0.0, Some(step), &mut sol);
        assert!(sol.closed && sol.q == 0.0);
    }
}
