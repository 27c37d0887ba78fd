//! `vocalfold simulate`: the model stepped exactly as an FMI master steps the
//! FMU (equal communication steps, inputs held over each), written as CSV.

use super::CliResult;
use crate::model::Simulation;
use crate::model_description::{Causality, VarType, VARIABLES};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::Write;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct SimulateArgs {
    /// End time [s].
    #[arg(long, default_value_t = 0.3, allow_negative_numbers = true)]
    pub stop_time: f64,
    /// Communication step (output interval) [s].
    #[arg(long, default_value_t = 1e-4, allow_negative_numbers = true)]
    pub step: f64,
    /// Subglottal pressure [Pa].
    #[arg(long, default_value_t = 800.0, allow_negative_numbers = true)]
    pub p_sub: f64,
    /// A slow start instead of a step [s]: p_sub rises linearly from 0 to `--p-sub`
    /// over this time (set at the start of each communication step, as a master's
    /// input) and is held after it.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub p_sub_ramp: Option<f64>,
    /// Any variable as NAME=VALUE (e.g. rayleigh_beta=2e-4, cover.E_p=1500); repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Output CSV.
    #[arg(long, default_value = "results/simulate.csv")]
    pub out: PathBuf,
    /// Also write each coronal slice's smallest gap and flow at every output time to
    /// this CSV (long format: time [s], slice, z [m], width [m], h_min [m], q [m³/s],
    /// closed): where along the fold the glottis closes.
    #[arg(long, value_name = "CSV")]
    pub slices_out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// A CSV writer, its folder made first.
fn create_csv(path: &std::path::Path) -> std::io::Result<std::io::BufWriter<std::fs::File>> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    Ok(std::io::BufWriter::new(std::fs::File::create(path)?))
}

/// One output time's rows of `--slices-out`.
fn slice_rows(sim: &mut Simulation, csv: &mut dyn Write) -> CliResult {
    let t = sim.time();
    for (j, s) in sim.slice_flows()?.iter().enumerate() {
        writeln!(
            csv,
            "{t:.17e},{j},{:.17e},{:.17e},{:.17e},{:.17e},{}",
            s.z, s.width, s.h_min, s.q, s.closed as i32
        )?;
    }
    Ok(())
}

/// A Boolean as FMI writes it: `true`/`false` (or `1`/`0`); anything else is refused.
pub fn parse_bool(value: &str) -> Result<bool, String> {
    match value {
        "true" | "1" => Ok(true),
        "false" | "0" => Ok(false),
        other => Err(format!("\"{other}\" is not a Boolean; write true or false")),
    }
}

/// The largest number of rows `simulate` writes (stop time / step) [-].
pub const MAX_ROWS: f64 = 1e7;

/// Checks `--stop-time` and `--step` before any work: finite, positive, and at
/// most `MAX_ROWS` communication steps.
pub fn check_times(stop_time: f64, step: f64) -> Result<(), String> {
    if !(stop_time.is_finite() && stop_time > 0.0) {
        return Err(format!(
            "--stop-time {stop_time}: it must be a finite time > 0 s"
        ));
    }
    if !(step.is_finite() && step > 0.0) {
        return Err(format!("--step {step}: it must be a finite time > 0 s"));
    }
    if step < crate::model::pair::MIN_STEP {
        return Err(format!(
            "--step {step:e}: below {:e} s, the smallest step the integrator resolves",
            crate::model::pair::MIN_STEP
        ));
    }
    let rows = stop_time / step;
    if rows > MAX_ROWS {
        return Err(format!(
            "--stop-time {stop_time:e} / --step {step:e} is {rows:.3e} rows, more than {MAX_ROWS:e}; \
             use a larger --step or a shorter --stop-time"
        ));
    }
    Ok(())
}

/// Applies NAME=VALUE settings by the variable table of modelDescription.xml.
pub fn apply_settings(sim: &mut Simulation, settings: &[String]) -> Result<(), String> {
    for s in settings {
        let (name, value) = s
            .split_once('=')
            .ok_or_else(|| format!("--set {s}: expected NAME=VALUE"))?;
        let v = crate::model_description::by_name(name.trim())
            .ok_or_else(|| format!("--set {s}: no variable named {name}"))?;
        let value = value.trim();
        let bad = |e: &dyn std::fmt::Display| format!("--set {s}: {e}");
        match v.ty {
            VarType::Real => sim.set_real(v.vr, value.parse::<f64>().map_err(|e| bad(&e))?),
            VarType::Integer => sim.set_integer(v.vr, value.parse::<i32>().map_err(|e| bad(&e))?),
            VarType::Boolean => sim.set_boolean(v.vr, parse_bool(value).map_err(|e| bad(&e))?),
            VarType::String => sim.set_string(v.vr, value),
        }
        .map_err(|e| bad(&e))?;
    }
    Ok(())
}

pub fn simulate(a: &SimulateArgs) -> CliResult {
    check_times(a.stop_time, a.step)?;
    if let Some(ramp) = a.p_sub_ramp {
        if !(ramp.is_finite() && ramp > 0.0) {
            return Err(format!("--p-sub-ramp {ramp}: it must be a finite time > 0 s").into());
        }
    }
    // p_sub [Pa] at time t [s]: the step, or the slow start.
    let p_sub_at = |t: f64| match a.p_sub_ramp {
        Some(ramp) => a.p_sub * (t / ramp).clamp(0.0, 1.0),
        None => a.p_sub,
    };
    let mut sim = Simulation::new(None);
    sim.set_real(crate::model_description::vr::P_SUB, p_sub_at(0.0))?;
    apply_settings(&mut sim, &a.set)?;
    sim.initialize()?;
    if !a.quiet {
        for note in sim.basis_notes() {
            eprintln!("{}", note.message);
        }
    }
    let outputs: Vec<_> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let mut csv = create_csv(&a.out)?;
    let mut slices_csv = match &a.slices_out {
        Some(path) => {
            let mut f = create_csv(path)?;
            writeln!(f, "time,slice,z,width,h_min,q,closed")?;
            Some(f)
        }
        None => None,
    };
    write!(csv, "time")?;
    for v in &outputs {
        write!(csv, ",{}", v.name)?;
    }
    writeln!(csv)?;
    let n = (a.stop_time / a.step - 1e-9).ceil() as u64;
    let bar = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(n)
    };
    bar.set_style(ProgressStyle::with_template(
        "{bar:40} {pos}/{len} steps, {elapsed} elapsed, eta {eta}",
    )?);
    let row = |sim: &mut Simulation, csv: &mut dyn Write| -> CliResult {
        write!(csv, "{:.17e}", sim.time())?;
        for v in &outputs {
            match v.ty {
                VarType::Real => write!(csv, ",{:.17e}", sim.get_real(v.vr)?)?,
                VarType::Integer => write!(csv, ",{}", sim.get_integer(v.vr)?)?,
                VarType::Boolean => write!(csv, ",{}", sim.get_boolean(v.vr)? as i32)?,
                VarType::String => write!(csv, ",{}", sim.get_string(v.vr)?)?,
            }
        }
        writeln!(csv)?;
        Ok(())
    };
    row(&mut sim, &mut csv)?;
    if let Some(f) = &mut slices_csv {
        slice_rows(&mut sim, f)?;
    }
    let t0 = sim.time();
    for k in 0..n {
        // The same communication points an FMI master computes: t0 + k·h.
        let t = t0 + k as f64 * a.step;
        let h = (t0 + (k + 1) as f64 * a.step).min(a.stop_time) - t;
        if a.p_sub_ramp.is_some() {
            sim.set_real(crate::model_description::vr::P_SUB, p_sub_at(t))?;
        }
        sim.do_step(h)?;
        row(&mut sim, &mut csv)?;
        if let Some(f) = &mut slices_csv {
            slice_rows(&mut sim, f)?;
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    csv.flush()?;
    if let Some(f) = &mut slices_csv {
        f.flush()?;
    }
    if !a.quiet {
        println!(
            "{} DOFs, wrote {}",
            sim.n_dofs().unwrap_or(0),
            a.out.display()
        );
    }
    Ok(())
}
