//! Cantilever beam (the thesis's §2.7.2 verification, here with its own numbers):
//! a steel bar L = 1 m long with a b × h = 10 mm × 20 mm section (L/h = 50: slender
//! enough for Euler–Bernoulli, whose shear and rotary-inertia corrections are
//! < 0.5 % for the third mode), E = 200 GPa, ν = 0.3, ρ = 7800 kg/m³, clamped at
//! z = 0, meshed with the project's extruded linear tetrahedra.
//!
//!   y ↑   ┌────────────────────────────────────────┐  h
//!         ╞ clamped                           free │
//!         └────────────────────────────────────────┘ → z
//!         q(z) = F₀ (1 − z/L) along −y
//!
//! Checks, against closed forms:
//! * bending in y: ω_n = (β_n L)² √(EI/(ρAL⁴)), β_n L = 1.8751, 4.6941, 7.8548,
//!   I = b h³/12, within 2 %, and converging from above as the mesh is refined
//!   (linear tetrahedra lock in bending: 2 % takes 16 elements through h, 204k DOFs);
//! * tip deflection under q(z): δ = F₀ L⁴/(30 E I) within 2 %, from the static
//!   solve and as the mean of a damped Newmark run.
use std::sync::Arc;
use vocalfold::assembly::{tet_matrices, DofMap, FoldMatrices, SymMatrix};
use vocalfold::material::TransverselyIsotropic;
use vocalfold::mesh::{extrude, rectangle, TetMesh};
use vocalfold::solver::{lanczos_modes, Newmark, NewmarkState, Rayleigh, SparseCholesky};

const L: f64 = 1.0;
const B: f64 = 0.01;
const H: f64 = 0.02;
const E: f64 = 200e9;
const RHO: f64 = 7800.0;
const F0: f64 = 1000.0; // N/m at the root

fn i_y() -> f64 {
    B * H.powi(3) / 12.0
}

struct Beam {
    mesh: TetMesh,
    dofs: DofMap,
    k: SymMatrix,
    m: SymMatrix,
}

fn beam(nx: usize, ny: usize, nz: usize) -> Beam {
    let mesh = extrude(&rectangle(B, H, nx, ny), L, nz);
    let clamped: Vec<usize> = (0..mesh.per_level).collect();
    let dofs = DofMap::new(mesh.nodes.len(), 3, &clamped);
    let steel = TransverselyIsotropic::isotropic(E, 0.3, RHO);
    let FoldMatrices { k, m, .. } = tet_matrices(&mesh, &dofs, &[steel; 4]);
    Beam { mesh, dofs, k, m }
}

/// Lowest three bending frequencies in y [Hz]: modes whose y-motion dominates.
fn y_bending_frequencies(b: &Beam) -> Vec<f64> {
    let modes = lanczos_modes(&b.k, &b.m, 12, 0.0).unwrap();
    let f = modes.frequencies_hz();
    let mut out = vec![];
    for (i, v) in modes.vectors.iter().enumerate() {
        let full = b.dofs.expand(v);
        let energy = |c: usize| full.iter().skip(c).step_by(3).map(|x| x * x).sum::<f64>();
        if energy(1) > 10.0 * (energy(0) + energy(2)) {
            out.push(f[i]);
        }
    }
    out.truncate(3);
    out
}

fn exact_frequencies() -> [f64; 3] {
    let a = B * H;
    [1.8751, 4.6941, 7.8548].map(|bl: f64| {
        bl * bl * (E * i_y() / (RHO * a * L.powi(4))).sqrt() / (2.0 * std::f64::consts::PI)
    })
}

#[test]
fn bending_frequencies_within_2_percent_and_converging_from_above() {
    let exact = exact_frequencies();
    let series: Vec<Vec<f64>> = [(1, 4, 200), (2, 8, 400), (4, 16, 800)]
        .iter()
        .map(|&(nx, ny, nz)| y_bending_frequencies(&beam(nx, ny, nz)))
        .collect();
    for (n, ex) in exact.iter().enumerate() {
        let fs: Vec<f64> = series.iter().map(|s| s[n]).collect();
        eprintln!("mode {}: exact {ex:.3} Hz, FE {fs:.3?}", n + 1);
        assert!(
            fs.windows(2).all(|w| w[1] < w[0]),
            "mode {} does not decrease: {fs:?}",
            n + 1
        );
        assert!(
            fs.iter().all(|f| f > ex),
            "mode {} is below the exact value",
            n + 1
        );
        assert!(
            (fs[2] - ex).abs() < 0.02 * ex,
            "mode {}: {} vs {ex}",
            n + 1,
            fs[2]
        );
    }
}

/// Nodal forces of q(z) = F₀(1 − z/L) along −y as a body load, element by element.
fn load(b: &Beam) -> Vec<f64> {
    let mut f = vec![0.0; b.dofs.n_free()];
    let area = B * H;
    for t in &b.mesh.tets {
        let p = t.map(|n| b.mesh.nodes[n]);
        let v = vocalfold::mesh::signed_volume(&p).abs();
        let zc = p.iter().map(|q| q[2]).sum::<f64>() / 4.0;
        let per_node = -F0 * (1.0 - zc / L) / area * v / 4.0;
        for &n in t {
            if let Some(e) = b.dofs.eq(n, 1) {
                f[e] += per_node;
            }
        }
    }
    f
}

fn tip_deflection(b: &Beam, u: &[f64]) -> f64 {
    let top = b.mesh.levels - 1;
    let tip: Vec<usize> = (0..b.mesh.per_level)
        .map(|n| b.mesh.node_at(top, n))
        .collect();
    tip.iter()
        .map(|&n| u[b.dofs.eq(n, 1).unwrap()])
        .sum::<f64>()
        / tip.len() as f64
}

#[test]
fn tip_deflection_static_and_as_the_mean_of_a_damped_newmark_run() {
    let b = beam(4, 16, 800);
    let exact = -F0 * L.powi(4) / (30.0 * E * i_y());
    let f = load(&b);
    let mut u = f.clone();
    let factor = SparseCholesky::factor(SparseCholesky::analyse(&b.k).unwrap(), &b.k).unwrap();
    factor.solve_in_place(&mut u, &mut factor.workspace());
    let static_tip = tip_deflection(&b, &u);
    eprintln!("tip deflection: exact {exact:.6e} m, static FE {static_tip:.6e} m");
    assert!((static_tip - exact).abs() < 0.02 * exact.abs());

    // Step load at t = 0 from rest, mass-proportional damping ζ₁ = 0.1 at the first mode.
    let w1 = 2.0 * std::f64::consts::PI * exact_frequencies()[0];
    let period = 2.0 * std::f64::consts::PI / w1;
    let dt = period / 20.0; // the thesis's Δt = T/20
    let mut nm = Newmark::new(
        Arc::new(b.k.clone()),
        Arc::new(b.m.clone()),
        Rayleigh {
            alpha: 2.0 * 0.1 * w1,
            beta: 0.0,
        },
    )
    .unwrap();
    let mut s: NewmarkState = nm.initial_state(&f).unwrap();
    let steps = (8.0 * period / dt).round() as usize;
    let mut tips = Vec::with_capacity(steps);
    for _ in 0..steps {
        nm.step(&mut s, &f, dt).unwrap();
        tips.push(tip_deflection(&b, &s.u));
    }
    // Mean over the last four periods (a whole number of periods of the first mode).
    let last = &tips[tips.len() - 80..];
    let mean = last.iter().sum::<f64>() / last.len() as f64;
    let peak = tips.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    eprintln!("dynamic: peak {peak:.6e} m (≈ 2× static for a step load), mean of last 4 periods {mean:.6e} m");
    assert!(peak > 1.5 * exact.abs(), "a step load overshoots");
    assert!((mean - exact).abs() < 0.02 * exact.abs());
}
