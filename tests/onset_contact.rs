//! The linear stability of the default, adducted pair (rest gap −0.12 mm: the folds
//! touch at the static state) against the nonlinear time-domain model.
//!
//! The linearization must carry the penalty contact's stiffness: without it the
//! contacting medial nodes are free in the eigenproblem and the static state comes
//! out unstable (a cover flutter near 190 Hz) from about 170 Pa, where the folds in
//! time rest up to 700 Pa. In a basis that holds the medial static responses (a
//! reduced fold's), the contact's stiffness is represented exactly.

use vocalfold::model::onset::StabilityBasis;
use vocalfold::model::reduction::BasisKind;
use vocalfold::model::{Inputs, Parameters, Simulation, VocalFoldPair};
use vocalfold::model_description::vr;

const BASIS: StabilityBasis = StabilityBasis::Reduced(160, BasisKind::CraigBampton);

/// Peak-to-peak of the right probe's lateral displacement [m] over the last 50 ms
/// of a full-order run of `stop` s from rest at `p_sub` (default parameters).
fn late_swing(p_sub: f64, stop: f64) -> f64 {
    let mut sim = Simulation::new(None);
    sim.set_real(vr::P_SUB, p_sub).unwrap();
    sim.initialize().unwrap();
    let h = 1.0 / 44100.0;
    let n = (stop / h) as usize;
    let w = (0.05 / h) as usize;
    let mut late = Vec::with_capacity(w);
    for k in 0..n {
        sim.do_step(h).unwrap();
        if k >= n - w {
            late.push(sim.get_real(vr::RIGHT_PROBE_UY).unwrap());
        }
    }
    let hi = late.iter().fold(f64::NEG_INFINITY, |m, v| m.max(*v));
    let lo = late.iter().fold(f64::INFINITY, |m, v| m.min(*v));
    hi - lo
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
