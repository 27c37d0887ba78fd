//! A 2D pair with a polyp in time. The section is cut through the polyp's centre
//! z₀ and carries its height there; each coronal slice of the flow and the contact
//! must see the half ellipsoid's own height at its z, not that ridge along the
//! whole fold (which the other fold could not take up: the thesis's default
//! polyp, 1.5 mm high, blew the pair up within 1.3 ms).

use vocalfold::glottis::Slices;
use vocalfold::model::{Inputs, Parameters, Simulation, VocalFoldPair};
use vocalfold::model_description::vr;

/// The half ellipsoid's height at its footprint's centre line x = x₀, at z [m]:
/// C √(1 − ((z − z₀)/A)²), zero past |z − z₀| ≥ A (PARAMETERS.md's polyp).
fn ellipsoid_height_at_centre_line(a: f64, c: f64, z0: f64, z: f64) -> f64 {
    let s = 1.0 - ((z - z0) / a).powi(2);
    if s > 0.0 {
        c * s.sqrt()
    } else {
        0.0
    }
}

#[test]
fn each_slice_sees_the_half_ellipsoid_at_its_own_z() {
    // Open folds (no contact at rest, so the state at rest is u = 0), a polyp
    // 0.3 mm high, 3 mm long, 2 mm wide, 2 mm toward the anterior wall.
    let (rest_gap, a, b, c, shift) = (5e-4, 1.5e-3, 1e-3, 3e-4, 2e-3);
    let mut p = Parameters::default();
    p.set_real(vr::REST_GAP, rest_gap).unwrap();
    p.set_bool(vr::LEFT_POLYP, true).unwrap();
    for (r, v) in [
        (vr::LEFT_POLYP_A, a),
        (vr::LEFT_POLYP_B, b),
        (vr::LEFT_POLYP_C, c),
        (vr::LEFT_POLYP_C_LOWER, shift),
    ] {
        p.set_real(r, v).unwrap();
    }
    let length = p.posture_length();
    let n = p.n_slices as usize;
    let mut pair = VocalFoldPair::new(&p, None).unwrap();
    let inputs = Inputs::pressures(0.0, 0.0);
    let rest = pair.initial_state(&inputs, 0.0).unwrap();
    let flow = pair.flow(&rest, &inputs);
    // Every slice its own (the polyp is off the middle): slice j at (j + ½) L/n.
    assert_eq!(flow.slices.len(), n);
    let z = Slices::sine_each(length, n).z;
    let z0 = 0.5 * length - shift;
    let mut on_the_polyp = 0;
    for (j, sol) in flow.slices.iter().enumerate() {
        // The healthy gap is `rest_gap` all along the flat medial strip, and the
        // polyp (x₀ ± B inside the strip) is highest on its centre line.
        let expected = rest_gap - ellipsoid_height_at_centre_line(a, c, z0, z[j]);
        assert!(
            (sol.h_min - expected).abs() < 1e-12,
            "slice {j} at z = {:.3} mm: smallest gap {:e} m, the ellipsoid's {expected:e} m",
            1e3 * z[j],
            sol.h_min
        );
        on_the_polyp += usize::from(expected < rest_gap);
    }
    // The polyp spans 2A = 3 mm of the 15.4 mm fold: 3 of its 16 slices (1 mm each).
    assert!((2..=4).contains(&on_the_polyp), "{on_the_polyp} slices");
}

#[test]
fn the_thesis_default_polyp_co_simulates_in_2d() {
    // A = B = C = 1.5 mm on the left fold, adducted folds, 800 Pa: the section's
    // ridge started with the folds overlapping by 1.1 mm and blew up at 1.3 ms.
    let mut sim = Simulation::new(None);
    sim.set_boolean(vr::LEFT_POLYP, true).unwrap();
    sim.set_real(vr::P_SUB, 800.0).unwrap();
    sim.initialize().unwrap();
    let h = 1e-4;
    let mut largest_overlap = 0.0f64;
    for _ in 0..1000 {
        sim.do_step(h).unwrap();
        largest_overlap = largest_overlap.max(-sim.get_real(vr::GAP_MIN).unwrap());
        assert!(sim.get_real(vr::Q).unwrap().is_finite());
    }
    // The polyp props the folds apart where it stands; the penalty's overlap stays
    // a fraction of its height (the contact holds it), not the height itself.
    assert!(
        largest_overlap < 0.15 * 1.5e-3,
        "overlap {largest_overlap:e} m"
    );
}
