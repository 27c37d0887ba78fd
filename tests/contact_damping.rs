//! Contact damping in the pair (`contact_damping`, Hunt & Crossley 1975): the
//! explicit contact forces Model Exchange takes from the state grow with the rate
//! at which the folds close and fall with the rate at which they part, and are
//! the undamped ones at rest.

use vocalfold::model::{Inputs, Parameters, VocalFoldPair};

#[test]
fn the_explicit_contact_force_follows_the_closing_rate() {
    let p = Parameters {
        contact_damping: 5.0,
        ..Default::default()
    };
    let mut pair = VocalFoldPair::new(&p, None).unwrap();
    let mut undamped = VocalFoldPair::new(&Parameters::default(), None).unwrap();
    assert_eq!(Parameters::default().contact_damping, 0.0);
    // The adducted rest state (rest gap −0.12 mm): the folds press on each other.
    let mut s = pair
        .initial_state(&Inputs::pressures(0.0, 0.0), 0.0)
        .unwrap();
    let at_rest: f64 = pair.contact_forces_at(&s).iter().sum();
    let elastic: f64 = undamped.contact_forces_at(&s).iter().sum();
    assert!(at_rest > 0.0, "the folds should touch at rest");
    assert!(
        (at_rest - elastic).abs() <= 1e-12 * elastic,
        "{at_rest} vs {elastic}"
    );
    let lateral: Vec<usize> = pair.folds[0]
        .medial_equations()
        .iter()
        .skip(1)
        .step_by(2)
        .copied()
        .collect();
    let mut with_rate = |pair: &mut VocalFoldPair, v_y: f64| {
        for fold in &mut s.folds {
            fold.v.iter_mut().for_each(|v| *v = 0.0);
            for &e in &lateral {
                fold.v[e] = v_y;
            }
        }
        pair.contact_forces_at(&s).iter().sum::<f64>()
    };
    // Closing or parting at 0.05 m/s each (Δ̇ = ∓0.1 m/s, ξ |δ̇| = 0.5 s_j < 1, so
    // no slice's pressure is clipped): the force is k_c δ (1 + ξ δ̇), linear in the
    // rate, so the two differ from the force at rest by equal and opposite amounts.
    let closing = with_rate(&mut pair, -0.05);
    let parting = with_rate(&mut pair, 0.05);
    assert!(
        closing > at_rest * (1.0 + 1e-3),
        "closing {closing} vs at rest {at_rest}"
    );
    assert!(
        parting < at_rest * (1.0 - 1e-3),
        "parting {parting} vs at rest {at_rest}"
    );
    let asymmetry = closing + parting - 2.0 * at_rest;
    assert!(asymmetry.abs() <= 1e-12 * at_rest, "{asymmetry:e}");
}
