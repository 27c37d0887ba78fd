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
//!   the glottis held open and no flow (p_sub = p_supra), a uniform pressure p
//!   loads each plane's medial nodes with p w_j ∫ n ds, the plane's width times
//!   the outline's end-to-end vector turned inward, plane by plane (planes of
//!   different widths, refined over a polyp);
//! - a 3D mesh too big for memory is refused before it is built.

mod common;

use vocalfold::model::{Inputs, PairState, Simulation, VocalFoldPair};
use vocalfold::model_description::vr;
use vocalfold::solver::NewmarkState;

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
    // pressure p everywhere in the channel. A polyp on the left fold refines the
    // planes over its footprint, so their widths differ and a load sent to the
    // wrong plane would show.
    let p = 500.0;
    let mut sim = sim_3d(0, 1);
    sim.set_real(vr::REST_GAP, 1e-3).unwrap();
    sim.set_boolean(vr::LEFT_POLYP, true).unwrap();
    let mut pair = VocalFoldPair::new(&sim.params, None).unwrap();
    let w = pair.slices.width.clone();
    assert!(
        w.iter().any(|x| (x - w[0]).abs() > 1e-6 * w[0]),
        "the planes should have different widths: {w:?}"
    );
    // Each fold its own DOFs (the left one carries the polyp's nodes).
    let rest = PairState {
        time: 0.0,
        folds: [0, 1].map(|side| {
            let zero = vec![0.0; pair.folds[side].n_dofs()];
            NewmarkState {
                u: zero.clone(),
                v: zero.clone(),
                a: zero,
            }
        }),
        flows: Vec::new(),
    };
    let forces = pair.forces_at(&rest, &Inputs::pressures(p, p)).clone();
    let fold = &pair.folds[0];
    let eqs = fold.medial_equations();
    let pts = fold.medial_rest();
    for (j, &wj) in w.iter().enumerate() {
        // Independent: the plane's medial outline from its inferior (first) to
        // its superior (last) point, times the plane's width: the integral of
        // p along the inward normal (−dy, dx).
        let r = fold.slice_points(j);
        let (a, b) = (pts[r.start], pts[r.end - 1]);
        let expect = [-p * wj * (b[1] - a[1]), p * wj * (b[0] - a[0])];
        let mut got = [0.0; 2];
        for k in r {
            got[0] += forces[0][eqs[2 * k]];
            got[1] += forces[0][eqs[2 * k + 1]];
        }
        assert!(expect[1] > 0.0);
        for c in 0..2 {
            assert!(
                (got[c] - expect[c]).abs() <= 1e-12 * expect[1],
                "plane {j}, component {c}: {} vs {}",
                got[c],
                expect[c]
            );
        }
    }
}

#[test]
fn a_3d_fold_too_big_for_memory_is_refused_before_it_is_built() {
    // 0.1 mm × 0.1 mm: about 270,000 nodes; its factor would need tens of GiB.
    let mut sim = sim_3d(0, 1);
    sim.set_real(vr::MESH_SIZE, 1e-4).unwrap();
    sim.set_real(vr::Z_SIZE, 1e-4).unwrap();
    let e = sim.initialize().unwrap_err().to_string();
    assert!(e.contains("DOFs") || e.contains("nodes"), "{e}");
}

#[test]
fn polyps_on_both_3d_folds_must_share_their_planes() {
    // The planes are refined over each polyp's footprint: polyps at different c
    // would put left node k and right node k at different z.
    let mut sim = sim_3d(1, 10);
    sim.set_boolean(vr::LEFT_POLYP, true).unwrap();
    sim.set_boolean(vr::RIGHT_POLYP, true).unwrap();
    sim.set_real(vr::RIGHT_POLYP_C_LOWER, 2e-3).unwrap();
    let e = sim.initialize().unwrap_err().to_string();
    assert!(e.contains("share A and c"), "{e}");
}
