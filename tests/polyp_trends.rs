//! The thesis's polyp trends (Greiss 2015, ch. 4; PARAMETERS.md), on the 3D
//! fold at the modal study's default mesh, each frequency shift measured
//! against the healthy fold meshed for the same footprint (so that the shift is
//! the polyp's and not the refinement's).

use vocalfold::geometry::{LayerProfile, Polyp};
use vocalfold::mesh::{PolypJoint, DEFAULT_POLYP_INTERVALS};
use vocalfold::modal::{fold_modes, fold_modes_polyp_alphas, ApModel, Dim, ModalPolyp, ModalSpec};
use vocalfold::model::{Parameters, LEFT};
use vocalfold::solver::backward_error;

/// The 3D fold with `polyp` (attached or, `healthy`, only meshed for) at
/// section size `h` and element length `z` [m], `intervals` across the footprint.
fn spec_with(polyp: Polyp, healthy: bool, h: f64, z: f64, intervals: usize) -> ModalSpec {
    let mut p = Parameters::default();
    p.polyp[LEFT] = polyp;
    ModalSpec {
        dim: Dim::Three,
        section_size: h,
        z_size: z,
        materials: p.region_materials(LEFT),
        length: p.posture_length(),
        ap: ApModel::None,
        prestress: p.prestress(LEFT),
        polyp: Some(ModalPolyp {
            polyp,
            intervals,
            attach: !healthy,
            joint: PolypJoint::Matched,
        }),
    }
}

/// ω₁..ω₄ [Hz] of the fold with `polyp` at the modal study's default mesh.
fn frequencies(polyp: Polyp, healthy: bool) -> Vec<f64> {
    let spec = spec_with(polyp, healthy, 4.5e-4, 1.0e-3, DEFAULT_POLYP_INTERVALS);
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

#[test]
fn a_stiffness_sweep_from_one_factor_gives_the_direct_solutions() {
    // The factorial's four α_P levels on one mesh: the first solved by
    // Lanczos, the others by Davidson from its factor (nearby_modes), with
    // K(α) from the polyp's unit stiffness. Against a direct solve of each level (its own
    // assembly, factor and Lanczos): two methods, each to a backward error of
    // 1e-12, so their eigenvalues agree far below any shift a study reports.
    // A coarse mesh keeps the test short; the order is the study's.
    let polyp = Polyp::new(1.5e-3, 1.5e-3, 2.5e-3, 0.0);
    let spec = spec_with(polyp, false, 8e-4, 2.0e-3, 8);
    let profile = LayerProfile::default_profile();
    let alphas = [3.0, 4.0, 2.0, 5.0];
    let sweep = fold_modes_polyp_alphas(&profile, &spec, 4, &alphas).unwrap();
    assert_eq!(sweep.len(), alphas.len());
    let mut shifts = Vec::new();
    for (&alpha, level) in alphas.iter().zip(&sweep) {
        let direct_spec = spec_with(Polyp { alpha, ..polyp }, false, 8e-4, 2.0e-3, 8);
        let direct = fold_modes(&profile, &direct_spec, 4).unwrap();
        for (i, (&ls, &ld)) in level
            .modes
            .eigenvalues
            .iter()
            .zip(&direct.modes.eigenvalues)
            .enumerate()
        {
            assert!(
                ((ls - ld) / ld).abs() < 1e-9,
                "α_P = {alpha}, mode {}: sweep λ = {ls}, direct λ = {ld}",
                i + 1
            );
        }
        // The sweep's own pairs pass the solver's backward-error test on K(α)
        // assembled directly (so the swept K(α) is that K).
        for (&l, x) in level.modes.eigenvalues.iter().zip(&level.modes.vectors) {
            let e = backward_error(&direct.k, &direct.m, l, x);
            assert!(
                e < 1e-11,
                "α_P = {alpha}: backward error {e:e} on the direct K"
            );
        }
        shifts.push(direct.modes.eigenvalues[0]);
    }
    // The levels differ by more than the agreement above (the test can fail).
    assert!(
        ((shifts[3] - shifts[2]) / shifts[2]).abs() > 1e-6,
        "{shifts:?}"
    );
}

#[test]
fn a_stiffness_sweep_refuses_a_bad_level_before_any_work() {
    let spec = spec_with(
        Polyp::new(1.5e-3, 1.5e-3, 1.5e-3, 0.0),
        false,
        8e-4,
        2.0e-3,
        8,
    );
    let profile = LayerProfile::default_profile();
    for bad in [f64::NAN, -1.0, 0.0, f64::INFINITY] {
        let e = fold_modes_polyp_alphas(&profile, &spec, 4, &[3.0, bad])
            .err()
            .unwrap_or_else(|| panic!("α_P = {bad} was accepted"));
        assert!(e.contains("must be > 0"), "{e}");
    }
    let healthy = spec_with(
        Polyp::new(1.5e-3, 1.5e-3, 1.5e-3, 0.0),
        true,
        8e-4,
        2.0e-3,
        8,
    );
    assert!(fold_modes_polyp_alphas(&profile, &healthy, 4, &[3.0, 4.0]).is_err());
}
