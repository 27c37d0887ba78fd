//! `vocalfold bench`: the cost of one internal step at a given mesh, with the
//! share of its parts measured in the same process (timings are noisy; ratios
//! between parts of one run are what to compare).

use super::CliResult;
use crate::model::{Inputs, Simulation};
use crate::model_description::vr;
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
pub struct BenchArgs {
    /// Simulated time to step [s] (after 0.02 s of warm-up).
    #[arg(long, default_value_t = 0.1)]
    pub duration: f64,
    /// Any variable as NAME=VALUE; repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// JSON report.
    #[arg(long, default_value = "results/bench.json")]
    pub out: PathBuf,
}

pub fn bench(a: &BenchArgs) -> CliResult {
    let mut sim = Simulation::new(None);
    super::apply_settings(&mut sim, &a.set)?;
    sim.initialize()?;
    let dt = sim.params.dt;
    sim.do_step(0.02)?; // warm-up: into the limit cycle, factor cached
    let steps = (a.duration / dt).round().max(1.0) as usize;
    let t = Instant::now();
    for _ in 0..steps {
        sim.do_step(dt)?;
    }
    let per_step = t.elapsed().as_secs_f64() / steps as f64;

    // Parts of a step, timed alone on the same state: the flow, and (full-order
    // fold) one fold's K̂ solve and matrix products, or (reduced fold) its loads.
    let inputs = Inputs::pressures(sim.get_real(vr::P_SUB)?, sim.get_real(vr::P_SUPRA)?);
    let state = sim.state().expect("initialized").clone();
    let mut pair = crate::model::VocalFoldPair::new(&sim.params, None)?;
    let reps = 2000;
    let t = Instant::now();
    for _ in 0..reps {
        std::hint::black_box(pair.flow(&state, &inputs));
    }
    let flow = t.elapsed().as_secs_f64() / reps as f64;
    let t = Instant::now();
    for _ in 0..reps {
        std::hint::black_box(pair.forces_at(&state, &inputs));
    }
    let flow_and_loads = t.elapsed().as_secs_f64() / reps as f64;
    let dofs = sim.n_dofs().unwrap_or(0);
    let rtf = (1.0 / 44100.0) / per_step;
    let mut report = serde_json::json!({
        "dofs_total": dofs,
        "dofs_per_fold": pair.folds[0].n_dofs(),
        "coordinates_per_fold": pair.folds[0].n_coordinates(),
        "reduced": pair.folds[0].reduced_basis().is_some(),
        "dt_s": dt,
        "steps_timed": steps,
        "us_per_step": per_step * 1e6,
        "real_time_factor_44k1": rtf,
        "us_per_flow_solve": flow * 1e6,
        "us_per_flow_and_generalized_loads": flow_and_loads * 1e6,
        "share_of_step_in_flow": flow / per_step,
        "share_of_step_in_flow_and_loads": flow_and_loads / per_step,
        "symmetric_pair_one_two_column_solve": pair.shares_matrices(),
    });
    if let Some(full) = pair.folds[0].full_integrator() {
        let (_, factor) = full.factor_for(dt)?;
        let mut work = factor.workspace();
        let mut rhs = state.folds[0].u.clone();
        let t = Instant::now();
        for _ in 0..reps {
            factor.solve_in_place(&mut rhs, &mut work);
            std::hint::black_box(&mut rhs);
        }
        let solve = t.elapsed().as_secs_f64() / reps as f64;
        // Both folds' right-hand sides in one two-column solve (a symmetric pair shares its factor).
        let mut two = [state.folds[0].u.clone(), state.folds[1].u.clone()].concat();
        let mut work2 = factor.workspace_for(2);
        let t = Instant::now();
        for _ in 0..reps {
            factor.solve_columns_in_place(&mut two, 2, &mut work2);
            std::hint::black_box(&mut two);
        }
        let solve_two = t.elapsed().as_secs_f64() / reps as f64;
        let mut y = vec![0.0; rhs.len()];
        let t = Instant::now();
        for _ in 0..reps {
            full.stiffness().mul_add(&state.folds[0].v, 1.0, &mut y);
            std::hint::black_box(&mut y);
        }
        let matvec = t.elapsed().as_secs_f64() / reps as f64;
        let nnz_k = full.stiffness().values().len();
        let shared = pair.shares_matrices();
        let extra = serde_json::json!({
            "nnz_K_per_fold": nnz_k,
            "nnz_L_per_fold": factor.nnz_l(),
            "us_per_cholesky_solve_one_fold": solve * 1e6,
            "us_per_two_column_solve_both_folds": solve_two * 1e6,
            "us_per_fused_M_K_matvec_one_fold": matvec * 1e6,
            "share_of_step_in_solves": if shared { solve_two } else { 2.0 * solve } / per_step,
            "share_of_step_in_matvecs": 2.0 * matvec / per_step,
        });
        report
            .as_object_mut()
            .expect("object")
            .extend(extra.as_object().expect("object").clone());
    }
    if let Some(dir) = a.out.parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(&a.out, serde_json::to_string_pretty(&report)?)?;
    println!("{}", serde_json::to_string_pretty(&report)?);
    Ok(())
}
