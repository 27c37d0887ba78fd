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
    /// Structural modes kept in the projection (the reduced bases add the medial
    /// static responses; 160 is where the default's onset has converged).
    #[arg(long, default_value_t = 160)]
    pub modes: usize,
    /// The projection basis: a reduced fold's, `craig-bampton` or `augmented` (the
    /// modes plus the medial static responses, in which the contact's stiffness is
    /// exact; README, Onset analysis), or `modes` (the lowest structural modes
    /// alone, which converge slowly where the folds touch).
    #[arg(long, default_value = "craig-bampton", value_parser = ["modes", "augmented", "craig-bampton"])]
    pub basis: String,
    /// Eigenvalues printed.
    #[arg(long, default_value_t = 6)]
    pub show: usize,
    /// Instead: the onset pressure, by bisection on the leading growth rate
    /// between 20 Pa and this pressure [Pa].
    #[arg(long, value_name = "P_MAX")]
    pub find_onset: Option<f64>,
    /// With --find-onset: the same march in a basis of this many modes (same
    /// kind), and whether the two onsets agree (5 % in pressure, 2 % in
    /// frequency). A root of a truncated basis can be spurious (README, Onset
    /// analysis: one set's 869 Hz onset at 160 modes moved to 1,063 Hz at 240,
    /// where the folds in time rest).
    #[arg(long, value_name = "N")]
    pub check_modes: Option<usize>,
    /// Any parameter as NAME=VALUE; repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Also the flow's coupling of the first N basis vectors: the Jacobian of the
    /// load on them (ΦᵀJΦ, the N × N block; with `--basis modes` the structural
    /// modes). Two modes whose off-diagonal entries have opposite signs can flutter
    /// together (README, Calibration: "Why the flow did not drive the fundamental").
    #[arg(long, value_name = "N")]
    pub coupling: Option<usize>,
    /// Print one JSON line instead of a table.
    #[arg(long)]
    pub json: bool,
}

fn basis_of(kind: &str, modes: usize) -> StabilityBasis {
    match kind {
        "augmented" => StabilityBasis::Reduced(modes, BasisKind::Augmented),
        "craig-bampton" => StabilityBasis::Reduced(modes, BasisKind::CraigBampton),
        _ => StabilityBasis::Modes(modes),
    }
}

/// The onset pressure [Pa] and its mode's frequency [Hz], or why there is none
/// up to `p_max`: march up in 25 Pa steps (each static state from the last: with
/// contact the static state depends on the path), then bisect to 2 Pa.
fn march_to_onset(
    pair: &mut VocalFoldPair,
    basis: StabilityBasis,
    p_max: f64,
) -> Result<(f64, f64), String> {
    let mut prev: Option<(f64, crate::model::PairState)> = None;
    let mut p = 25.0;
    while p <= p_max {
        let guess = prev.as_ref().map(|(_, s)| s);
        match pair.stability_in(&Inputs::pressures(p, 0.0), basis, guess) {
            Ok(s) if s.leading().growth > 0.0 => {
                let (mut lo, mut hi, mut m) = (prev.as_ref().map_or(0.0, |x| x.0), p, s.leading());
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
                return Ok((hi, m.frequency));
            }
            Ok(s) => prev = Some((p, s.state)),
            Err(e) => return Err(format!("no onset below {p} Pa: {e}")),
        }
        p += 25.0;
    }
    Err(format!("no onset up to {p_max} Pa"))
}

/// Whether two onsets agree: within 5 % in pressure and 2 % in frequency.
pub fn onsets_agree(a: (f64, f64), b: (f64, f64)) -> bool {
    (a.0 - b.0).abs() <= 0.05 * b.0 && (a.1 - b.1).abs() <= 0.02 * b.1
}

pub fn onset(a: &OnsetArgs) -> CliResult {
    let mut sim = Simulation::new(None);
    super::apply_settings(&mut sim, &a.set)?;
    let mut pair = VocalFoldPair::new(&sim.params, None)?;
    let basis = basis_of(&a.basis, a.modes);
    if let Some(p_max) = a.find_onset {
        let found = march_to_onset(&mut pair, basis, p_max);
        let check = a
            .check_modes
            .map(|n| (n, march_to_onset(&mut pair, basis_of(&a.basis, n), p_max)));
        let agree = check.as_ref().map(|(_, c)| match (&found, c) {
            (Ok(x), Ok(y)) => onsets_agree(*x, *y),
            (Err(_), Err(_)) => true,
            _ => false,
        });
        if a.json {
            let one = |r: &Result<(f64, f64), String>| match r {
                Ok((p, f)) => serde_json::json!({"onset_pressure_pa": p, "frequency_hz": f}),
                Err(reason) => serde_json::json!({"onset_pressure_pa": null, "reason": reason}),
            };
            let mut out = one(&found);
            if let Some((n, c)) = &check {
                out["check"] = one(c);
                out["check"]["modes"] = serde_json::json!(n);
                out["agree"] = serde_json::json!(agree);
            }
            println!("{out}");
        } else {
            let say = |r: &Result<(f64, f64), String>| match r {
                Ok((p, f)) => format!("onset at {p:.0} Pa, {f:.1} Hz"),
                Err(reason) => reason.clone(),
            };
            println!("{} ({} modes)", say(&found), a.modes);
            if let Some((n, c)) = &check {
                let verdict = if agree == Some(true) {
                    "agree"
                } else {
                    "DISAGREE: the onset is not converged in the basis"
                };
                println!("{} ({n} modes): {verdict}", say(c));
            }
        }
        return Ok(());
    }
    let s = pair.stability_in(&Inputs::pressures(a.p_sub, 0.0), basis, None)?;
    if a.json {
        let modes: Vec<_> = s
            .modes
            .iter()
            .take(a.show)
            .map(|m| serde_json::json!({"f": m.frequency, "growth": m.growth}))
            .collect();
        let mut out =
            serde_json::json!({"p_sub": a.p_sub, "q": s.q, "gap_min": s.gap_min, "modes": modes});
        if let Some(n) = a.coupling {
            let n = n.min(s.basis_hz.len());
            out["basis_hz"] = serde_json::json!(s.basis_hz[..n]);
            out["coupling"] = serde_json::json!((0..n)
                .map(|i| (0..n).map(|j| s.aero[(i, j)]).collect::<Vec<_>>())
                .collect::<Vec<_>>());
        }
        println!("{out}");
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
    if let Some(n) = a.coupling {
        let n = n.min(s.basis_hz.len());
        println!("the flow's coupling ΦᵀJΦ [1/s²], row a = force on basis vector a, column b = motion along b:");
        for i in 0..n {
            let row: Vec<String> = (0..n)
                .map(|j| format!("{:+10.3e}", s.aero[(i, j)]))
                .collect();
            println!("{:7.1} Hz  {}", s.basis_hz[i], row.join(" "));
        }
    }
    Ok(())
}
