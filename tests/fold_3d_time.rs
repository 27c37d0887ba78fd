//! The 3D fold in time (model_dim = 3) against answers that do not come from
//! the code under test:
//! - a complete reduced basis is the full-order 3D fold in other coordinates,
//!   so a run with every mode repeats the full-order run to round-off (the
//!   node planes' flow, pressure loads and contact are the same code for both,
//!   but the dynamics are two independent paths: the sparse Newmark solve and
//!   the diagonal modal step);
//! - the basis contains K⁻¹ Cᵀ, so its static flexibility of every medial
//!   contact DOF equals K's own (the full-order factor);
//! - the pressure loads of the node planes integrate the pressure: at rest, with
//!   the glottis held open and no flow (p_sub = p_supra), a uniform pressure p on
//!   both sides loads each fold with Σ f_y = p × the wetted area (the medial
//!   surface's y-projection Σ_j w_j × its x-extent is 0 for a closed outline, so
//!   the check is the x-projection: Σ f_x = −p Σ_j w_j (y_sup − y_inf)).

mod common;

use vocalfold::model::{Inputs, Simulation, VocalFoldPair};
use vocalfold::model_description::vr;

/// A coarse 3D fold (dense eigen-solver path, every mode affordable).
const COARSE_MESH: f64 = 1.2e-3;
const COARSE_Z: f64 = 3.5e-3;

fn sim_3d(reduction: i32, n_modes: i32) -> Simulation {
    let mut sim = Simulation::new(None);
    sim.set_integer(vr::MODEL_DIM, 3).unwrap();
    sim.set_real(vr::MESH_SIZE, COARSE_MESH).unwrap();
    sim.set_real(vr::Z_SIZE, COARSE_Z).unwrap();
    sim.set_integer(vr::REDUCTION, reduction).unwrap();
    sim.set_integer(vr::N_MODES, n_modes).unwrap();
    sim
}

fn run(reduction: i32, n_modes: i32, t: f64, h: f64) -> Vec<[f64; 4]> {
    // Pressed harder than the default and driven softer, so that the folds
    // part and touch again inside the run (contact is in the comparison).
    let mut sim = sim_3d(reduction, n_modes);
    sim.set_real(vr::REST_GAP, -4e-4).unwrap();
    sim.set_real(vr::P_SUB, 400.0).unwrap();
    sim.initialize().unwrap();
    common::record(&mut sim, t, h)
}

#[test]
fn a_complete_3d_basis_repeats_the_full_order_3d_run() {
    let pair = VocalFoldPair::new(&sim_3d(0, 1).params, None).unwrap();
    let n = pair.folds[0].n_dofs();
    assert!(pair.folds[0].is_3d());
    assert!(
        n <= vocalfold::solver::DENSE_LIMIT,
        "{n} DOFs: coarsen the test mesh"
    );
    assert!(pair.slices.len() >= 3, "several node planes carry the flow");
    let full = run(0, 1, 0.02, 1e-4);
    for reduction in [1, 2] {
        common::same_run(&full, &run(reduction, n as i32, 0.02, 1e-4), true);
    }
}

#[test]
fn the_reduced_3d_static_flexibility_of_the_medial_surface_is_exact() {
    let mut full = VocalFoldPair::new(&sim_3d(0, 1).params, None).unwrap();
    let mut red = VocalFoldPair::new(&sim_3d(1, 10).params, None).unwrap();
    let g_full = full.folds[0].static_response().unwrap().flexibility;
    let g_red = red.folds[0].static_response().unwrap().flexibility;
    assert_eq!(g_full.nrows(), full.contact_law().n());
    let err = (&g_full - &g_red).abs().max() / g_full.abs().max();
    assert!(err < 1e-8, "relative error {err:e}");
}

#[test]
fn the_node_planes_pressure_loads_integrate_the_pressure() {
    // A wide rest gap (no contact) and p_sub = p_supra = p: no flow, the
    // pressure p everywhere in the channel.
    let p = 500.0;
    let mut sim = sim_3d(0, 1);
    sim.set_real(vr::REST_GAP, 1e-3).unwrap();
    let mut pair = VocalFoldPair::new(&sim.params, None).unwrap();
    let s = pair.initial_state(&Inputs::pressures(p, p), 0.0).unwrap();
    let u0 = vec![0.0; s.folds[0].u.len()];
    let rest = vocalfold::model::PairState {
        time: 0.0,
        folds: [0, 1].map(|_| vocalfold::solver::NewmarkState {
            u: u0.clone(),
            v: u0.clone(),
            a: u0.clone(),
        }),
    };
    let forces = pair.forces_at(&rest, &Inputs::pressures(p, p)).clone();
    let fold = &pair.folds[0];
    let eqs = fold.medial_equations();
    let (mut fx, mut fy) = (0.0, 0.0);
    for e in eqs.chunks_exact(2) {
        fx += forces[0][e[0]];
        fy += forces[0][e[1]];
    }
    // Independent: the medial outline of each plane, inferior (first) to
    // superior (last) point, times the plane's width.
    let pts = fold.medial_rest();
    let mut expect_x = 0.0;
    let mut expect_y = 0.0;
    for j in 0..pair.slices.len() {
        let r = fold.slice_points(j);
        let (a, b) = (pts[r.start], pts[r.end - 1]);
        // Inward normal (−dy, dx) per unit length, integrated along the surface.
        expect_x += -p * pair.slices.width[j] * (b[1] - a[1]);
        expect_y += p * pair.slices.width[j] * (b[0] - a[0]);
    }
    assert!(expect_y > 0.0);
    assert!(
        (fy - expect_y).abs() <= 1e-12 * expect_y,
        "{fy} vs {expect_y}"
    );
    assert!(
        (fx - expect_x).abs() <= 1e-12 * expect_y,
        "{fx} vs {expect_x}"
    );
}
