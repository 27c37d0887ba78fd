//! `vocalfold onset`: the linear stability of the symmetric pair about its
//! static state (see `model::onset`): eigenvalues at one pressure, or the
//! onset pressure where the first one crosses into growth.

use super::CliResult;
use crate::model::onset::StabilityBasis;
use crate::model::reduction::BasisKind;
use crate::model::{Inputs, Simulation, VocalFoldPair};

#[derive(clap::Args)]
pub struct OnsetArgs {
    /// Subglottal pressure [Pa] of the single analysis.
    #[arg(long, default_value_t = 800.0)]
    pub p_sub: f64,
    /// Structural modes kept in the projection.
    #[arg(long, default_value_t = 40)]
    pub modes: usize,
    /// The projection basis: `modes` (the lowest structural modes), or a reduced
    /// fold's, `augmented` or `craig-bampton` (those modes plus the medial static
    /// responses, in which the contact's stiffness is exact; README, Reduced folds).
    #[arg(long, default_value = "modes", value_parser = ["modes", "augmented", "craig-bampton"])]
    pub basis: String,
    /// Eigenvalues printed.
    #[arg(long, default_value_t = 6)]
    pub show: usize,
    /// Instead: the onset pressure, by bisection on the leading growth rate
    /// between 20 Pa and this pressure [Pa].
    #[arg(long, value_name = "P_MAX")]
    pub find_onset: Option<f64>,
    /// Any parameter as NAME=VALUE; repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Print one JSON line instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn onset(a: &OnsetArgs) -> CliResult {
    let mut sim = Simulation::new(None);
    super::apply_settings(&mut sim, &a.set)?;
    let mut pair = VocalFoldPair::new(&sim.params, None)?;
    let basis = match a.basis.as_str() {
        "augmented" => StabilityBasis::Reduced(a.modes, BasisKind::Augmented),
        "craig-bampton" => StabilityBasis::Reduced(a.modes, BasisKind::CraigBampton),
        _ => StabilityBasis::Modes(a.modes),
    };
    let at = |pair: &mut VocalFoldPair, p: f64| {
        pair.stability_in(&Inputs::pressures(p, 0.0), basis, None)
    };
    if let Some(p_max) = a.find_onset {
        // March up in pressure (each static state from the last), then bisect.
        let mut prev: Option<(f64, crate::model::PairState)> = None;
        let mut p = 25.0;
        let mut found = None;
        let mut reason = format!("no onset up to {p_max} Pa");
        while p <= p_max {
            let guess = prev.as_ref().map(|(_, s)| s);
            match pair.stability_in(&Inputs::pressures(p, 0.0), basis, guess) {
                Ok(s) if s.leading().growth > 0.0 => {
                    found = Some((prev.as_ref().map_or(0.0, |x| x.0), p, s.leading()));
                    break;
                }
                Ok(s) => prev = Some((p, s.state)),
                Err(e) => {
                    reason = format!("no onset below {p} Pa: {e}");
                    break;
                }
            }
            p += 25.0;
        }
        match found {
            Some((lo, hi, m)) => {
                let (mut lo, mut hi, mut m) = (lo, hi, m);
                while hi - lo > 2.0 {
                    let mid = 0.5 * (lo + hi);
                    let guess = prev.as_ref().map(|(_, s)| s);
                    match pair.stability_in(&Inputs::pressures(mid, 0.0), basis, guess) {
                        Ok(s) if s.leading().growth > 0.0 => {
                            hi = mid;
                            m = s.leading();
                        }
                        _ => lo = mid,
                    }
                }
                if a.json {
                    println!(
                        "{}",
                        serde_json::json!({"onset_pressure_pa": hi, "frequency_hz": m.frequency})
                    );
                } else {
                    println!("onset at {hi:.0} Pa, {:.1} Hz", m.frequency);
                }
            }
            None => {
                if a.json {
                    println!(
                        "{}",
                        serde_json::json!({"onset_pressure_pa": null, "reason": reason})
                    );
                } else {
                    println!("{reason}");
                }
            }
        }
        return Ok(());
    }
    let s = at(&mut pair, a.p_sub)?;
    if a.json {
        let modes: Vec<_> = s
            .modes
            .iter()
            .take(a.show)
            .map(|m| serde_json::json!({"f": m.frequency, "growth": m.growth}))
            .collect();
        println!(
            "{}",
            serde_json::json!({"p_sub": a.p_sub, "q": s.q, "gap_min": s.gap_min, "modes": modes})
        );
        return Ok(());
    }
    println!(
        "static state at {} Pa: Q = {:.1} cm³/s, smallest gap {:.3} mm",
        a.p_sub,
        s.q * 1e6,
        s.gap_min * 1e3
    );
    println!("frequency [Hz]  growth rate [1/s]");
    for m in s.modes.iter().take(a.show) {
        println!("{:14.1}  {:+14.2}", m.frequency, m.growth);
    }
    Ok(())
}
