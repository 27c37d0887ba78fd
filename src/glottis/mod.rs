//! The glottis between the two folds: its coronal slices, the channel of each
//! slice (gap between the two medial surfaces) and the flow through all slices
//! in parallel between the common sub- and supraglottal pressures.

mod channel;
mod slices;

pub use channel::{glottal_gap, mirrored_gap};
pub use slices::Slices;

use crate::flow::{solve_flow, FlowParams, FlowSolution};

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
pub fn solve_glottis(
    params: &FlowParams,
    slices: &Slices,
    channels: &[ChannelBuffers],
    p_sub: f64,
    p_supra: f64,
    h_closed: f64,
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
        solve_flow(&p, &ch.xs, &ch.hs, p_sub, p_supra, h_closed, sol);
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
    scratch: &mut GlottalFlow,
) -> (f64, f64) {
    let drive = 2.0 * (f_s - b);
    let z = ports.z_sub + ports.z_supra;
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
    let (mut lo, mut hi) = (0.0, target);
    let mut d = target;
    for _ in 0..100 {
        let (q, dq) = q_of(d);
        let g = d + z * q - target;
        if g > 0.0 {
            hi = d;
        } else {
            lo = d;
        }
        if g.abs() <= 1e-12 * target.max(1e-9) || hi - lo <= 1e-14 * target.max(1e-9) {
            break;
        }
        let newton = d - g / (1.0 + z * dq);
        d = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
    }
    let q = dir * q_of(d).0;
    (2.0 * f_s - ports.z_sub * q, 2.0 * b + ports.z_supra * q)
}
