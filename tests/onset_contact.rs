//! The linear stability of the default, adducted pair (rest gap −0.12 mm: the folds
//! touch at the static state) against the nonlinear time-domain model.
//!
//! The linearization must carry the penalty contact's stiffness: without it the
//! contacting medial nodes are free in the eigenproblem and the static state comes
//! out unstable (a cover flutter near 190 Hz) from about 170 Pa, where the folds in
//! time rest up to 700 Pa. In a basis that holds the medial static responses (a
//! reduced fold's), the contact's stiffness is represented exactly.

mod common;

use vocalfold::model::onset::StabilityBasis;
use vocalfold::model::reduction::BasisKind;
use vocalfold::model::{Inputs, Parameters, VocalFoldPair};

const BASIS: StabilityBasis = StabilityBasis::Reduced(160, BasisKind::CraigBampton);

/// Peak-to-peak of the right probe's lateral displacement [m] over the last 50 ms
/// of a full-order run of `stop` s from rest at `p_sub` (default parameters).
fn late_swing(p_sub: f64, stop: f64) -> f64 {
    let u = common::right_probe_trace(&[], |_| p_sub, stop);
    common::peak_to_peak(&u[u.len() - (0.05 / common::PROBE_STEP) as usize..])
}

#[test]
fn the_adducted_pair_is_linearly_stable_where_it_rests_in_time() {
    let mut pair = VocalFoldPair::new(&Parameters::default(), None).unwrap();
    for p_sub in [400.0, 600.0] {
        let s = pair
            .stability_in(&Inputs::pressures(p_sub, 0.0), BASIS, None)
            .unwrap();
        // Contact acts at the static state (the smallest gap is the overlap of
        // touching slices), so the test is of the contact's stiffness.
        assert!(
            s.gap_min < 0.0,
            "{p_sub} Pa: the folds should touch at rest"
        );
        let lead = s.leading();
        assert!(
            lead.growth < 0.0,
            "{p_sub} Pa: leading eigenvalue {:.1} Hz grows at {:.2}/s",
            lead.frequency,
            lead.growth
        );
    }
    // The time-domain model started from rest: the start-up transient dies away
    // (sub-micrometre swing after 0.3 s; phonation swings by about a millimetre).
    let swing = late_swing(600.0, 0.3);
    assert!(
        swing < 1e-6,
        "the folds at 600 Pa still swing by {swing:.2e} m"
    );
}

#[test]
fn the_linear_onset_of_the_adducted_pair_lies_in_its_pressure_window() {
    // A growing eigenvalue exists below 1 kPa (the linear onset, about 790 Pa in
    // this basis and 795 Pa on 400 modes), above the 700 Pa where the folds rest
    // when started from rest there.
    let mut pair = VocalFoldPair::new(&Parameters::default(), None).unwrap();
    let growth = |pair: &mut VocalFoldPair, p: f64| {
        pair.stability_in(&Inputs::pressures(p, 0.0), BASIS, None)
            .unwrap()
            .leading()
            .growth
    };
    assert!(growth(&mut pair, 700.0) < 0.0);
    assert!(growth(&mut pair, 1000.0) > 0.0);
}

#[test]
fn from_a_slow_start_the_linear_mode_grows_at_its_predicted_rate_and_frequency() {
    // A second method for the eigenvalue with the contact's stiffness: p_sub ramped
    // from 0 to 800 Pa over 0.1 s keeps the full-order folds near their static state,
    // and the motion that grows out of it is the leading linear mode (147.9 Hz,
    // +3.4/s in this basis), until at about 0.1 mm the large cycle takes over (after
    // 1.3 s: README, Hysteresis).
    let p_sub = 800.0;
    let mut pair = VocalFoldPair::new(&Parameters::default(), None).unwrap();
    let lead = pair
        .stability_in(&Inputs::pressures(p_sub, 0.0), BASIS, None)
        .unwrap()
        .leading();
    assert!(
        lead.growth > 1.0,
        "the static state should be unstable: {lead:?}"
    );
    let h = common::PROBE_STEP;
    let y = common::right_probe_trace(&[], |t| p_sub * (t / 0.1).min(1.0), 1.1);
    let n = y.len();
    // Peak-to-peak over 0.1 s windows ending at 0.6 and 1.1 s: their ratio is e^{0.5 g}.
    let w = (0.1 / h) as usize;
    let swing = |end: usize| common::peak_to_peak(&y[end - w..end]);
    let (a1, a2) = (swing((0.6 / h) as usize), swing(n));
    let growth = (a2 / a1).ln() / 0.5;
    // The frequency from the upward crossings of the last window's mean.
    let freq = common::crossing_frequency(&y[n - w..], h);
    eprintln!(
        "linear {:.1} Hz, {:+.2}/s; time domain {freq:.1} Hz, {growth:+.2}/s (swing {a1:.2e} → {a2:.2e} m)",
        lead.frequency, lead.growth
    );
    assert!(
        a2 < 2e-4,
        "the motion should still be small (linear): {a2} m"
    );
    assert!(
        (freq / lead.frequency - 1.0).abs() < 0.01,
        "{freq} vs {}",
        lead.frequency
    );
    assert!(
        (growth / lead.growth - 1.0).abs() < 0.25,
        "{growth} vs {}",
        lead.growth
    );
}

#[test]
fn the_onset_analysis_refuses_the_terms_its_linearization_lacks() {
    // Contact damping adds velocity terms, the glottal air's inertia flow states:
    // neither is in the quasi-static linearization, so both are refused by name.
    for (name, set) in [
        (
            "contact_damping",
            (|p: &mut Parameters| p.contact_damping = 1.0) as fn(&mut Parameters),
        ),
        ("glottal_inertance", |p: &mut Parameters| {
            p.glottal_inertance = true
        }),
    ] {
        let mut p = Parameters::default();
        set(&mut p);
        let mut pair = VocalFoldPair::new(&p, None).unwrap();
        let e = pair
            .static_equilibrium(&Inputs::pressures(300.0, 0.0), None)
            .unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
}
