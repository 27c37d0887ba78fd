//! The glottis between the two folds: its coronal slices, the channel of each
//! slice (gap between the two medial surfaces) and the flow through all slices
//! in parallel between the common sub- and supraglottal pressures.

mod channel;
mod slices;

pub use channel::{glottal_gap, mirrored_gap};
pub use slices::Slices;

use crate::flow::{solve_flow, solve_flow_with, FlowParams, FlowSolution, Inertia};

/// The air's inertia in every slice (`flow::Inertia`): each slice's flow [m³/s]
/// (at the step's start, or as it is) and the step [s] (None: the flow as it is).
#[derive(Debug, Clone, Copy)]
pub struct SliceInertia<'a> {
    pub q: &'a [f64],
    pub dt: Option<f64>,
}

impl SliceInertia<'_> {
    fn of(&self, j: usize) -> Inertia {
        match self.dt {
            Some(dt) => Inertia::Step {
                q_prev: self.q[j],
                dt,
            },
            None => Inertia::At { q: self.q[j] },
        }
    }
}

/// The flow of every slice and what the outputs report of them.
#[derive(Debug, Clone, Default)]
pub struct GlottalFlow {
    /// One solution per slice, each for its own width.
    pub slices: Vec<FlowSolution>,
    /// Total volume flow Σ q_j [m³/s].
    pub q: f64,
    /// Glottal area seen from above, Σ w_j max(0, h_min,j) [m²].
    pub area: f64,
    /// Smallest gap of all slices [m] (negative where the folds overlap).
    pub gap_min: f64,
    /// Separation (or closure) point of the mid-length slice [m].
    pub x_sep: f64,
    /// Every slice closed: no flow.
    pub closed: bool,
    /// The closed slices' share of the width, Σ w_j (closed) / Σ w_j [-]; 1 when `closed`.
    pub closed_fraction: f64,
    /// The pressures below and above the glottis the flow was solved for [Pa].
    pub p_sub: f64,
    pub p_supra: f64,
}

/// Work buffers of the channel geometry, reused every step.
#[derive(Debug, Clone, Default)]
pub struct ChannelBuffers {
    /// Flow stations x [m], ascending.
    pub xs: Vec<f64>,
    /// The gap between the folds at each station [m].
    pub hs: Vec<f64>,
    /// Work buffers of `glottal_gap`.
    best: Vec<f64>,
    runs: Vec<(usize, usize, bool)>,
}

/// Solves each slice's flow for its channel (`channels[j]` = stations and gaps)
/// between `p_sub` and `p_supra` [Pa] into `out`, whose per-slice solutions are
/// reused (no allocation in the time loop); a slice is closed where its gap ≤ `h_closed`.
/// With `inertia`, each slice's air column is stepped from its flow at the step's start.
#[allow(clippy::too_many_arguments)]
pub fn solve_glottis(
    params: &FlowParams,
    slices: &Slices,
    channels: &[ChannelBuffers],
    p_sub: f64,
    p_supra: f64,
    h_closed: f64,
    inertia: Option<SliceInertia>,
    out: &mut GlottalFlow,
) {
    out.slices
        .resize_with(channels.len(), FlowSolution::default);
    let (mut q, mut area, mut gap_min) = (0.0, 0.0, f64::INFINITY);
    let (mut closed_width, mut width) = (0.0, 0.0);
    for (j, (ch, sol)) in channels.iter().zip(out.slices.iter_mut()).enumerate() {
        let p = FlowParams {
            length: slices.width[j],
            ..*params
        };
        let air = inertia.map(|i| i.of(j));
        solve_flow_with(&p, &ch.xs, &ch.hs, p_sub, p_supra, h_closed, air, sol);
        q += sol.q;
        area += slices.width[j] * sol.h_min.max(0.0);
        gap_min = gap_min.min(sol.h_min);
        width += slices.width[j];
        if sol.closed {
            closed_width += slices.width[j];
        }
    }
    out.q = q;
    out.area = area;
    out.gap_min = gap_min;
    out.x_sep = out.slices[slices.middle()].x_sep;
    out.closed = out.slices.iter().all(|s| s.closed);
    out.closed_fraction = closed_width / width;
    out.p_sub = p_sub;
    out.p_supra = p_supra;
}

/// The characteristic impedances ρc/A of the two tube sections that meet the
/// glottis [Pa·s/m³] (wave ports, COUPLING.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PortImpedances {
    pub z_sub: f64,
    pub z_supra: f64,
}

/// The pressures at the glottis for the waves arriving from below (`f_s`) and
/// above (`b`) [Pa]: the flow of all slices solved together with both port
/// impedances, (ρ/2) q_j²/A_S,j² + R_v,j q_j = ΔP, Q = Σ q_j,
/// ΔP = 2 (f_s − b) − (Z_s + Z_e) Q, closure and reversed flow included (COUPLING.md).
/// Returns (p_sub, p_supra) = (2 f_s − Z_s Q, 2 b + Z_e Q). Each slice's law is
/// solved into `scratch` (its buffers reused; `solve_glottis` then overwrites it
/// with the flow at the resolved pressures).
#[allow(clippy::too_many_arguments)]
pub fn resolve_port_pressures(
    params: &FlowParams,
    slices: &Slices,
    channels: &[ChannelBuffers],
    ports: &PortImpedances,
    f_s: f64,
    b: f64,
    h_closed: f64,
    inertia: Option<SliceInertia>,
    scratch: &mut GlottalFlow,
) -> (f64, f64) {
    let drive = 2.0 * (f_s - b);
    let z = ports.z_sub + ports.z_supra;
    if let Some(inertia) = inertia {
        let q = match inertia.dt {
            Some(dt) => port_flow_inertial(
                params, slices, channels, z, drive, h_closed, inertia.q, dt, scratch,
            ),
            // The flow as it is: Q does not depend on the pressures (a closed
            // slice has none).
            None => {
                solve_glottis(
                    params,
                    slices,
                    channels,
                    0.0,
                    0.0,
                    h_closed,
                    Some(inertia),
                    scratch,
                );
                scratch.q
            }
        };
        return (2.0 * f_s - ports.z_sub * q, 2.0 * b + ports.z_supra * q);
    }
    // Each slice's law in the direction of the drive (it cannot reverse: Q has the sign of ΔP).
    let dir: f64 = if drive >= 0.0 { 1.0 } else { -1.0 };
    scratch
        .slices
        .resize_with(channels.len(), FlowSolution::default);
    for (j, (ch, sol)) in channels.iter().zip(scratch.slices.iter_mut()).enumerate() {
        let p = FlowParams {
            length: slices.width[j],
            ..*params
        };
        solve_flow(
            &p,
            &ch.xs,
            &ch.hs,
            dir.max(0.0),
            (-dir).max(0.0),
            h_closed,
            sol,
        );
    }
    let laws = &scratch.slices;
    // g(d) = d + Z Q(d) − |drive| = 0 for d = |ΔP| ∈ [0, |drive|]: increasing, Newton
    // from the bracket's top, kept inside the bracket.
    let target = drive.abs();
    let q_of = |d: f64| -> (f64, f64) {
        laws.iter().fold((0.0, 0.0), |(q, dq), sol| {
            let (k, r) = (sol.k, sol.r_v);
            if !k.is_finite() || d <= 0.0 {
                return (q, dq);
            }
            let root = (r * r + 4.0 * k * d).sqrt();
            (q + crate::flow::flow_for(k, r, d), dq + 1.0 / root)
        })
    };
    let d = port_root(q_of, z, target, (0.0, target), target, target.max(1e-9));
    let q = dir * q_of(d).0;
    (2.0 * f_s - ports.z_sub * q, 2.0 * b + ports.z_supra * q)
}

/// The total flow Q of `resolve_port_pressures` with the air's inertia: ΔP = drive − Z Q,
/// each slice's column stepped by backward Euler from its flow at the step's start
/// (`flow::solve_flow_with`) in the direction it moves, q_j(ΔP) = σ_j q⁺(σ_j ΔP +
/// I_j |q_j,prev|/Δt) with the positive root q⁺ of k q² + (R_v + I/Δt) q = ·; Q(ΔP) is
/// increasing, so ΔP + Z Q(ΔP) = drive has one root, bracketed and found by Newton.
#[allow(clippy::too_many_arguments)]
fn port_flow_inertial(
    params: &FlowParams,
    slices: &Slices,
    channels: &[ChannelBuffers],
    z: f64,
    drive: f64,
    h_closed: f64,
    q_prev: &[f64],
    dt: f64,
    scratch: &mut GlottalFlow,
) -> f64 {
    scratch
        .slices
        .resize_with(channels.len(), FlowSolution::default);
    // Each slice's law in its own direction σ_j (`FlowSolution::direction`): that of its
    // column, or of the drive where the air is at rest.
    let (up, down) = if drive >= 0.0 { (1.0, 0.0) } else { (0.0, 1.0) };
    for (j, (ch, sol)) in channels.iter().zip(scratch.slices.iter_mut()).enumerate() {
        let p = FlowParams {
            length: slices.width[j],
            ..*params
        };
        let step = Inertia::Step {
            q_prev: q_prev[j],
            dt,
        };
        solve_flow_with(&p, &ch.xs, &ch.hs, up, down, h_closed, Some(step), sol);
    }
    let laws = &scratch.slices;
    let q_of = |dp: f64| -> (f64, f64) {
        laws.iter()
            .zip(q_prev)
            .filter(|(sol, _)| sol.k.is_finite())
            .fold((0.0, 0.0), |(q, dq), (sol, &q_prev)| {
                let (dir, k, c) = (sol.direction(), sol.k, sol.i_sep / dt);
                let (r, push) = (sol.r_v + c, c * (dir * q_prev).max(0.0));
                let rhs = dir * dp + push;
                if rhs <= 0.0 {
                    return (q, dq);
                }
                let root = (r * r + 4.0 * k * rhs).sqrt();
                (q + dir * crate::flow::flow_for(k, r, rhs), dq + 1.0 / root)
            })
    };
    let g = |dp: f64| dp + z * q_of(dp).0 - drive;
    // A bracket [lo, hi] with g(lo) ≤ 0 ≤ g(hi), widened from the drive.
    let scale = drive.abs().max(1.0);
    let (mut lo, mut hi) = (drive.min(0.0) - scale, drive.max(0.0) + scale);
    // (g → −∞ and +∞ at the ends: every slice's flow is bounded on one side.)
    for _ in 0..64 {
        if g(lo) <= 0.0 {
            break;
        }
        lo -= 2.0 * (hi - lo);
    }
    for _ in 0..64 {
        if g(hi) >= 0.0 {
            break;
        }
        hi += 2.0 * (hi - lo);
    }
    q_of(port_root(q_of, z, drive, (lo, hi), 0.5 * (lo + hi), scale)).0
}

/// The root d of g(d) = d + Z Q(d) − `target` in the bracket (lo, hi), g increasing,
/// from `start`: Newton with dg/dd = 1 + Z dQ/dd (`q_of` gives Q and dQ/dd), kept
/// inside the bracket by bisection, to |g| ≤ 1e-12 `scale` or a bracket of 1e-14 `scale`.
fn port_root(
    q_of: impl Fn(f64) -> (f64, f64),
    z: f64,
    target: f64,
    bracket: (f64, f64),
    start: f64,
    scale: f64,
) -> f64 {
    let ((mut lo, mut hi), mut d) = (bracket, start);
    for _ in 0..100 {
        let (q, dq) = q_of(d);
        let g = d + z * q - target;
        if g > 0.0 {
            hi = d;
        } else {
            lo = d;
        }
        if g.abs() <= 1e-12 * scale || hi - lo <= 1e-14 * scale {
            break;
        }
        let newton = d - g / (1.0 + z * dq);
        d = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> FlowParams {
        FlowParams {
            rho: 1.2,
            mu: 1.8e-5,
            alpha_vc: 1.2,
            gamma_sep: 1.2,
            viscous: true,
            length: 0.014,
        }
    }

    /// Two slices, a convergent–divergent channel each, the second narrower.
    fn two_channels() -> (Slices, Vec<ChannelBuffers>) {
        let slices = Slices::sine(0.014, 4);
        let channels = [1.0, 0.6]
            .iter()
            .map(|&scale| {
                let xs: Vec<f64> = (0..=30).map(|i| i as f64 * 1.5e-4).collect();
                let hs = xs
                    .iter()
                    .map(|&x| scale * (1e-4 + 200.0 * (x - 3e-3).powi(2)))
                    .collect();
                ChannelBuffers {
                    xs,
                    hs,
                    ..Default::default()
                }
            })
            .collect();
        (slices, channels)
    }

    #[test]
    fn wave_ports_with_the_air_s_inertia_resolve_pressures_the_slices_agree_with() {
        // The port solve's Q must be the slices' own flow at the pressures it returns
        // (a second evaluation of every slice's law), for columns at rest, moving
        // with the drive and moving against it.
        let (slices, channels) = two_channels();
        let ports = PortImpedances {
            z_sub: 1.2 * 350.0 / 2.5e-4,
            z_supra: 1.2 * 350.0 / 3e-4,
        };
        let dt = 1.0 / 44100.0;
        for (f_s, b, q_prev) in [
            (400.0, 0.0, [0.0, 0.0]),
            (400.0, 50.0, [1e-4, 4e-5]),
            (20.0, 200.0, [2e-4, 5e-5]),
            (-300.0, 0.0, [-5e-5, 0.0]),
        ] {
            let inertia = SliceInertia {
                q: &q_prev,
                dt: Some(dt),
            };
            let mut scratch = GlottalFlow::default();
            let (p_sub, p_supra) = resolve_port_pressures(
                &params(),
                &slices,
                &channels,
                &ports,
                f_s,
                b,
                0.0,
                Some(inertia),
                &mut scratch,
            );
            let q_ports = (2.0 * f_s - p_sub) / ports.z_sub;
            assert!(((2.0 * b + ports.z_supra * q_ports) - p_supra).abs() < 1e-9);
            let mut flow = GlottalFlow::default();
            solve_glottis(
                &params(),
                &slices,
                &channels,
                p_sub,
                p_supra,
                0.0,
                Some(inertia),
                &mut flow,
            );
            assert!(
                (flow.q - q_ports).abs() <= 1e-9 * q_ports.abs().max(1e-6),
                "f_s {f_s}, b {b}: slices {} vs ports {q_ports}",
                flow.q
            );
        }
    }
}
