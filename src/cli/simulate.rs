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
    #[arg(long, default_value_t = 0.3)]
    pub stop_time: f64,
    /// Communication step (output interval) [s].
    #[arg(long, default_value_t = 1e-4)]
    pub step: f64,
    /// Subglottal pressure [Pa].
    #[arg(long, default_value_t = 800.0)]
    pub p_sub: f64,
    /// Any variable as NAME=VALUE (e.g. rayleigh_beta=2e-4, cover.E_p=1500); repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Output CSV.
    #[arg(long, default_value = "results/simulate.csv")]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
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
            VarType::Boolean => sim.set_boolean(v.vr, matches!(value, "true" | "1")),
            VarType::String => sim.set_string(v.vr, value),
        }
        .map_err(|e| bad(&e))?;
    }
    Ok(())
}

pub fn simulate(a: &SimulateArgs) -> CliResult {
    let mut sim = Simulation::new(None);
    sim.set_real(crate::model_description::vr::P_SUB, a.p_sub)?;
    apply_settings(&mut sim, &a.set)?;
    if !(a.step > 0.0 && a.stop_time > 0.0) {
        return Err("--step and --stop-time must be > 0".into());
    }
    sim.initialize()?;
    let outputs: Vec<_> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    if let Some(dir) = a.out.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let mut csv = std::io::BufWriter::new(std::fs::File::create(&a.out)?);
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
    let t0 = sim.time();
    for k in 0..n {
        // The same communication points an FMI master computes: t0 + k·h.
        let t = t0 + k as f64 * a.step;
        let h = (t0 + (k + 1) as f64 * a.step).min(a.stop_time) - t;
        sim.do_step(h)?;
        row(&mut sim, &mut csv)?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    csv.flush()?;
    if !a.quiet {
        println!(
            "{} DOFs, wrote {}",
            sim.n_dofs().unwrap_or(0),
            a.out.display()
        );
    }
    Ok(())
}
