//! The fold-air interface held coarser than the mesh (`interface_size`): the
//! medial nodes between two interface nodes are tied to them (linear in x), so
//! flow, loads and contact act on the interface nodes only. Checked against
//! answers that do not come from the tie condensation:
//! - the tied fold's static flexibility at its interface equals the one of the
//!   untied fold with the same ties imposed by Lagrange multipliers on its own
//!   flexibility (a second method);
//! - a reduced fold's basis (one static vector per interface DOF) keeps its size
//!   as the mesh refines under a fixed interface, and grows without it;
//! - the run on such a fold that found the contact iteration's missing force floor
//!   goes through (it fails at step 4128 without the floor).

use nalgebra::{DMatrix, DVector};
use vocalfold::model::fold::interface_nodes;
use vocalfold::model::{Simulation, VocalFoldPair};
use vocalfold::model_description::vr;

const DEFAULT_MESH: f64 = 3e-4;
const FINE_MESH: f64 = 1.5e-4;

fn params(mesh: f64, interface: f64, reduction: i32) -> vocalfold::model::Parameters {
    let mut sim = Simulation::new(None);
    sim.set_real(vr::MESH_SIZE, mesh).unwrap();
    sim.set_real(vr::INTERFACE_SIZE, interface).unwrap();
    sim.set_integer(vr::REDUCTION, reduction).unwrap();
    sim.params.clone()
}

#[test]
fn the_tied_flexibility_is_the_untied_one_with_the_ties_as_constraints() {
    let mut untied = VocalFoldPair::new(&params(FINE_MESH, 0.0, 0), None).unwrap();
    let mut tied = VocalFoldPair::new(&params(FINE_MESH, DEFAULT_MESH, 0), None).unwrap();
    let fold = &mut untied.folds[0];
    let medial = fold.mesh.medial_nodes.clone();
    let xs: Vec<f64> = medial.iter().map(|&n| fold.mesh.nodes[n][0]).collect();
    let kept = interface_nodes(&xs, DEFAULT_MESH);
    assert!(
        kept.len() < medial.len(),
        "the interface is coarser than the mesh"
    );
    let loose: Vec<usize> = (0..medial.len()).filter(|i| !kept.contains(i)).collect();
    // W: each loose node's displacement from the kept ones (linear in x), built
    // here from the node positions, not from the fold's own ties.
    let mut w = DMatrix::<f64>::zeros(loose.len(), kept.len());
    for (r, &i) in loose.iter().enumerate() {
        let b = kept.iter().position(|&k| k > i).unwrap();
        let t = (xs[i] - xs[kept[b - 1]]) / (xs[kept[b]] - xs[kept[b - 1]]);
        w[(r, b - 1)] = 1.0 - t;
        w[(r, b)] = t;
    }
    // The untied fold's static flexibility over every component of the medial nodes.
    let per_node = fold.dofs.per_node();
    let eqs_of = |nodes: &[usize]| -> Vec<usize> {
        (0..per_node)
            .flat_map(|c| nodes.iter().map(move |&i| (i, c)))
            .map(|(i, c)| fold.dofs.eq(medial[i], c).unwrap())
            .collect()
    };
    let (ek, el) = (eqs_of(&kept), eqs_of(&loose));
    let all: Vec<usize> = ek.iter().chain(&el).copied().collect();
    let n = fold.n_dofs();
    let cols = fold
        .full_integrator()
        .unwrap()
        .static_columns(&all)
        .unwrap();
    let g = DMatrix::from_fn(all.len(), all.len(), |r, c| cols[c * n + all[r]]);
    let (nk, nl) = (ek.len(), el.len());
    let (gkk, gkl) = (g.view((0, 0), (nk, nk)), g.view((0, nk), (nk, nl)));
    let (glk, gll) = (g.view((nk, 0), (nl, nk)), g.view((nk, nk), (nl, nl)));
    // The same W on each component: block-diagonal over the components.
    let mut wb = DMatrix::<f64>::zeros(nl, nk);
    for c in 0..per_node {
        wb.view_mut((c * loose.len(), c * kept.len()), (loose.len(), kept.len()))
            .copy_from(&w);
    }
    // Loads f on the kept nodes, reaction λ on the loose ones and −Wᵀλ on their
    // masters; u_loose = W u_kept fixes λ: A λ = (W G_kk − G_lk) f.
    let a = gll - glk * wb.transpose() - &wb * gkl + &wb * gkk * wb.transpose();
    let lu = a.lu();
    let y_of_kept: Vec<usize> = (0..kept.len()).map(|i| kept.len() + i).collect();
    let g_tied = tied.folds[0].static_response().unwrap().flexibility;
    assert_eq!(g_tied.nrows(), kept.len());
    let scale = g_tied.abs().max();
    for (col, &j) in y_of_kept.iter().enumerate() {
        let f = DVector::from_fn(nk, |r, _| if r == j { 1.0 } else { 0.0 });
        let lambda = lu.solve(&((&wb * gkk - glk) * &f)).unwrap();
        let u = gkk * (&f - wb.transpose() * &lambda) + gkl * &lambda;
        for (row, &i) in y_of_kept.iter().enumerate() {
            let err = (u[i] - g_tied[(row, col)]).abs() / scale;
            assert!(
                err < 1e-8,
                "G[{row},{col}]: {} vs {}",
                u[i],
                g_tied[(row, col)]
            );
        }
    }
}

#[test]
fn a_reduced_basis_keeps_its_size_as_the_mesh_refines_under_a_fixed_interface() {
    let size = |mesh: f64, interface: f64| {
        VocalFoldPair::new(&params(mesh, interface, 1), None)
            .unwrap()
            .folds[0]
            .n_coordinates()
    };
    let default = size(DEFAULT_MESH, 0.0);
    assert_eq!(size(FINE_MESH, DEFAULT_MESH), default);
    assert!(
        size(FINE_MESH, 0.0) > default,
        "its own interface grows with the mesh"
    );
}

#[test]
fn large_deformation_is_refused_with_a_coarser_interface() {
    let mut sim = Simulation::new(None);
    sim.set_real(vr::MESH_SIZE, FINE_MESH).unwrap();
    sim.set_real(vr::INTERFACE_SIZE, DEFAULT_MESH).unwrap();
    sim.set_boolean(vr::LARGE_DEFORMATION, true).unwrap();
    let e = sim.initialize().unwrap_err().to_string();
    assert!(e.contains("interface_size"), "{e}");
}

#[test]
fn a_barely_touching_node_does_not_stop_the_contact_iteration() {
    // The run that found it: the reduced fold at the fine mesh with the default
    // interface, stepped as `vocalfold bench` steps (0.02 s, then one Δt at a time).
    // At t = 0.1136 s a node touches with a force of about 1e-9 N and the Newton
    // iteration crossed the penalty's kink back and forth with a residual of
    // 2.6e-18 N until it gave up; a femtonewton residual now counts as converged.
    let mut sim = Simulation::new(None);
    sim.set_real(vr::MESH_SIZE, 1.35e-4).unwrap();
    sim.set_real(vr::INTERFACE_SIZE, DEFAULT_MESH).unwrap();
    sim.set_integer(vr::REDUCTION, 1).unwrap();
    sim.initialize().unwrap();
    let dt = sim.params.dt;
    sim.do_step(0.02).unwrap();
    for k in 0..((0.1 / dt).round() as usize) {
        if let Err(e) = sim.do_step(dt) {
            panic!("step {k}: {e}");
        }
    }
}
