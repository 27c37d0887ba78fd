//! The thesis's polyp trends (Greiss 2015, ch. 4; PARAMETERS.md), on the 3D
//! fold at the modal study's default mesh, each frequency shift measured
//! against the healthy fold meshed for the same footprint (so that the shift is
//! the polyp's and not the refinement's).

use vocalfold::geometry::{LayerProfile, Polyp};
use vocalfold::mesh::{PolypJoint, DEFAULT_POLYP_INTERVALS};
use vocalfold::modal::{fold_modes, ApModel, Dim, ModalPolyp, ModalSpec};
use vocalfold::model::{Parameters, LEFT};

/// ω₁..ω₄ [Hz] of the fold with `polyp` (attached or, `healthy`, only meshed for).
fn frequencies(polyp: Polyp, healthy: bool) -> Vec<f64> {
    let mut p = Parameters::default();
    p.polyp[LEFT] = polyp;
    let spec = ModalSpec {
        dim: Dim::Three,
        section_size: 4.5e-4,
        z_size: 1.0e-3,
        materials: p.region_materials(LEFT),
        length: p.posture_length(),
        ap: ApModel::None,
        prestress: p.prestress(LEFT),
        polyp: Some(ModalPolyp {
            polyp,
            intervals: DEFAULT_POLYP_INTERVALS,
            attach: !healthy,
            joint: PolypJoint::Matched,
        }),
    };
    fold_modes(&LayerProfile::default_profile(), &spec, 4)
        .unwrap()
        .modes
        .frequencies_hz()
}

#[test]
fn polyp_mass_stiffness_and_position_move_the_frequencies_as_the_thesis_found() {
    let base = Polyp {
        a: 1.5e-3,
        b: 1.0e-3,
        c: 1.5e-3,
        shift: 0.0,
        x_offset: 0.0,
        alpha: 2.0,
        nu: 0.3,
        rho: 1030.0,
    };
    let healthy = frequencies(base, true);
    let soft = frequencies(base, false);
    let stiff = frequencies(Polyp { alpha: 5.0, ..base }, false);
    let heavy = frequencies(
        Polyp {
            rho: 2060.0,
            ..base
        },
        false,
    );
    let walled = Polyp {
        shift: 3.5e-3,
        ..base
    };
    let near_wall = frequencies(walled, false);
    let healthy_near_wall = frequencies(walled, true);
    println!(
        "healthy {healthy:?}\nα=2 {soft:?}\nα=5 {stiff:?}\nρ×2 {heavy:?}\nc=3.5 mm {near_wall:?}"
    );
    for k in 0..4 {
        // More polyp mass lowers every frequency: the polyp against none, and
        // twice its density against once.
        assert!(
            soft[k] < healthy[k],
            "mode {}: {} vs healthy {}",
            k + 1,
            soft[k],
            healthy[k]
        );
        assert!(
            heavy[k] < soft[k],
            "mode {}: heavier {} vs {}",
            k + 1,
            heavy[k],
            soft[k]
        );
        // More stiffness raises them, slightly: by less than the mass step lowers them.
        let up = stiff[k] - soft[k];
        assert!(up > 0.0, "mode {}: α 2 → 5 moved it by {up} Hz", k + 1);
        assert!(
            up < 0.1 * (soft[k] - heavy[k]),
            "mode {}: stiffness {up} Hz",
            k + 1
        );
    }
    // Moving the polyp toward a fixed wall raises the fundamental (its shift
    // against the healthy fold shrinks) ...
    let shift_mid = soft[0] - healthy[0];
    let shift_wall = near_wall[0] - healthy_near_wall[0];
    assert!(
        shift_wall > shift_mid,
        "Δω₁ {shift_wall} near the wall vs {shift_mid} at mid-length"
    );
    // ... and mass outweighs position.
    assert!((soft[0] - heavy[0]).abs() > (shift_wall - shift_mid).abs());
}
