//! A simulation run: parameters, inputs, the pair of folds and its state, with
//! get/set by value reference. Both the FMI layer and the command-line program
//! drive the model through this type, so their results are the same by
//! construction.

use super::basis_cache::CacheNote;
use super::pair::{Inputs, ModelError, Outputs, PairState, SliceFlow, VocalFoldPair};
use super::params::{ParamError, Parameters, LEFT, RIGHT};
use crate::model_description::{find, vr, VarType};
use std::path::PathBuf;

/// Largest |pressure| accepted as an input [Pa] (lung pressures stay below ~10 kPa).
pub const MAX_ABS_PRESSURE: f64 = 1e5;

pub(super) struct Run {
    pub(super) pair: VocalFoldPair,
    pub(super) state: PairState,
    pub(super) outputs: Outputs,
    /// The state or inputs changed since `outputs` were computed (Model Exchange).
    pub(super) stale: bool,
}

/// Everything needed to put a simulation back where it was (FMU state).
#[derive(Clone)]
pub struct Snapshot {
    pub(super) params: Parameters,
    pub(super) inputs: Inputs,
    pub(super) start_time: f64,
    pub(super) initialized: bool,
    pub(super) state: Option<(PairState, Outputs)>,
}

pub struct Simulation {
    pub params: Parameters,
    pub inputs: Inputs,
    resource_dir: Option<PathBuf>,
    start_time: f64,
    initialized: bool,
    pub(super) run: Option<Run>,
    /// Driven by a host integrator (Model Exchange): the reduced fold, whatever `reduction` says.
    pub(super) model_exchange: bool,
}

impl Simulation {
    /// Default parameters and inputs (modelDescription.xml start values).
    pub fn new(resource_dir: Option<PathBuf>) -> Self {
        let mut sim = Self {
            params: Parameters::default(),
            inputs: Inputs::pressures(0.0, 0.0),
            resource_dir,
            start_time: 0.0,
            initialized: false,
            run: None,
            model_exchange: false,
        };
        sim.reset();
        sim
    }

    /// Back to the state after construction.
    pub fn reset(&mut self) {
        let start = |r| {
            find(r, VarType::Real)
                .and_then(|v| v.start)
                .map_or(0.0, |s| s.parse().unwrap_or(0.0))
        };
        self.params = Parameters::default();
        self.inputs = Inputs {
            p_sub: start(vr::P_SUB),
            p_supra: start(vr::P_SUPRA),
            wave_sub_in: start(vr::WAVE_SUB_IN),
            wave_supra_in: start(vr::WAVE_SUPRA_IN),
        };
        self.initialized = false;
        self.run = None;
    }

    pub fn set_start_time(&mut self, t0: f64) {
        self.start_time = t0;
        if !self.initialized {
            self.run = None;
        }
    }

    pub fn time(&self) -> f64 {
        self.run.as_ref().map_or(self.start_time, |r| r.state.time)
    }

    pub fn is_initialized(&self) -> bool {
        self.initialized
    }

    /// Number of free DOFs (both folds), once built.
    pub fn n_dofs(&self) -> Option<usize> {
        self.run.as_ref().map(|r| r.pair.n_dofs())
    }

    pub fn pair(&self) -> Option<&VocalFoldPair> {
        self.run.as_ref().map(|r| &r.pair)
    }

    pub fn state(&self) -> Option<&PairState> {
        self.run.as_ref().map(|r| &r.state)
    }

    /// The pair at rest at `start_time` under `inputs`, and its outputs.
    fn new_run(
        params: &Parameters,
        inputs: &Inputs,
        start_time: f64,
        resource_dir: Option<&std::path::Path>,
    ) -> Result<Run, ModelError> {
        let mut pair = VocalFoldPair::new(params, resource_dir)?;
        let state = pair.initial_state(inputs, start_time)?;
        let outputs = pair.outputs(&state, inputs);
        Ok(Run {
            pair,
            state,
            outputs,
            stale: false,
        })
    }

    pub(super) fn build(&mut self) -> Result<&mut Run, ModelError> {
        if self.run.is_none() {
            self.run = Some(Self::new_run(
                &self.run_params(),
                &self.inputs,
                self.start_time,
                self.resource_dir.as_deref(),
            )?);
        }
        Ok(self.run.as_mut().expect("just built"))
    }

    /// Builds the model at rest under the current inputs (fmi2ExitInitializationMode).
    pub fn initialize(&mut self) -> Result<(), ModelError> {
        // The rest state depends on the inputs at the start: rebuild it with the final ones.
        if let Some(run) = &mut self.run {
            run.state = run.pair.initial_state(&self.inputs, self.start_time)?;
            run.outputs = run.pair.outputs(&run.state, &self.inputs);
        }
        self.build()?;
        self.initialized = true;
        Ok(())
    }

    /// What the reduced-basis cache did when the folds were built (`cache_dir`):
    /// one line per basis built or loaded; empty without a cache or a model.
    pub fn basis_notes(&self) -> Vec<CacheNote> {
        let mut notes: Vec<CacheNote> = self
            .run
            .iter()
            .flat_map(|r| r.pair.folds.iter().filter_map(|f| f.basis_note()))
            .cloned()
            .collect();
        // A symmetric pair's folds share one basis and its note.
        notes.dedup();
        notes
    }

    /// Advances by `h` seconds; on error the state is the one before the call.
    pub fn do_step(&mut self, h: f64) -> Result<(), ModelError> {
        let inputs = self.inputs;
        let run = self
            .run
            .as_mut()
            .filter(|_| self.initialized)
            .ok_or_else(|| ModelError::Parameter("the model is not initialized".into()))?;
        run.pair.advance(&mut run.state, &inputs, h)?;
        run.outputs = run.pair.outputs(&run.state, &inputs);
        // They are the outputs of this state and these inputs: an input set before
        // the step (what a master does every step) no longer makes them stale, and
        // the reads after the step do not solve the flow again.
        run.stale = false;
        Ok(())
    }

    /// Each coronal slice's flow at the current state and inputs (a diagnostic;
    /// the outputs are unchanged by it).
    pub fn slice_flows(&mut self) -> Result<Vec<SliceFlow>, ModelError> {
        let inputs = self.inputs;
        let run = self.build()?;
        Ok(run.pair.slice_flows(&run.state, &inputs))
    }

    pub fn outputs(&mut self) -> Result<Outputs, ModelError> {
        let inputs = self.inputs;
        let run = self.build()?;
        if run.stale {
            run.outputs = run.pair.outputs(&run.state, &inputs);
            run.stale = false;
        }
        Ok(run.outputs)
    }

    /// The parameters the pair is built from: the user's, with the reduced fold
    /// under Model Exchange.
    fn run_params(&self) -> Parameters {
        self.with_interface(&self.params)
    }

    fn with_interface(&self, p: &Parameters) -> Parameters {
        let mut p = p.clone();
        if self.model_exchange && p.reduction == 0 {
            p.reduction = 1;
        }
        p
    }

    fn check_configurable(&self, what: &str) -> Result<(), String> {
        if self.initialized {
            return Err(format!(
                "{what} is a fixed parameter; it cannot change after initialization"
            ));
        }
        Ok(())
    }

    /// Sets parameter `r` of type `ty` through `set`: before initialization only,
    /// and the model is rebuilt at the next use.
    fn set_parameter(
        &mut self,
        r: u32,
        ty: VarType,
        set: impl FnOnce(&mut Parameters) -> Result<(), ParamError>,
    ) -> Result<(), String> {
        self.check_configurable(find(r, ty).map_or("?", |v| v.name))?;
        set(&mut self.params).map_err(|e| e.0)?;
        self.run = None;
        Ok(())
    }

    pub fn set_real(&mut self, r: u32, value: f64) -> Result<(), String> {
        match r {
            vr::P_SUB | vr::P_SUPRA | vr::WAVE_SUB_IN | vr::WAVE_SUPRA_IN => {
                let var = find(r, VarType::Real).expect("an input of the table");
                var.check_range(value)
                    .map_err(|e| format!("{e} Pa (an input pressure)"))?;
                match r {
                    vr::P_SUB => self.inputs.p_sub = value,
                    vr::P_SUPRA => self.inputs.p_supra = value,
                    vr::WAVE_SUB_IN => self.inputs.wave_sub_in = value,
                    _ => self.inputs.wave_supra_in = value,
                }
                if !self.initialized {
                    self.run = None;
                } else if let Some(run) = &mut self.run {
                    run.stale = true;
                }
                Ok(())
            }
            _ if self.params.get_real(r).is_some() => {
                self.set_parameter(r, VarType::Real, |p| p.set_real(r, value))
            }
            _ => Err(format!(
                "value reference {r} is not a settable Real variable"
            )),
        }
    }

    pub fn get_real(&mut self, r: u32) -> Result<f64, String> {
        match r {
            vr::P_SUB => return Ok(self.inputs.p_sub),
            vr::P_SUPRA => return Ok(self.inputs.p_supra),
            vr::WAVE_SUB_IN => return Ok(self.inputs.wave_sub_in),
            vr::WAVE_SUPRA_IN => return Ok(self.inputs.wave_supra_in),
            _ => {}
        }
        if let Some(v) = self.params.get_real(r) {
            return Ok(v);
        }
        let o = self.outputs().map_err(|e| e.to_string())?;
        Ok(match r {
            vr::Q => o.q,
            vr::A_MIN => o.a_min,
            vr::GAP_MIN => o.gap_min,
            vr::X_SEP => o.x_sep,
            vr::LEFT_PROBE_UX => o.probe[LEFT][0],
            vr::LEFT_PROBE_UY => o.probe[LEFT][1],
            vr::RIGHT_PROBE_UX => o.probe[RIGHT][0],
            vr::RIGHT_PROBE_UY => o.probe[RIGHT][1],
            vr::CONTACT_FORCE => o.contact_force,
            vr::CLOSED_FRACTION => o.closed_fraction,
            vr::WAVE_SUB_OUT => o.wave_sub_out,
            vr::WAVE_SUPRA_OUT => o.wave_supra_out,
            vr::P_SUB_GLOTTIS => o.p_sub,
            vr::P_SUPRA_GLOTTIS => o.p_supra,
            // The Model Exchange states and derivatives: looked up only for the
            // value references that are no output (outputs are read every step).
            _ => match self.exchange_real(r) {
                Some(v) => return v.map_err(|e| e.to_string()),
                None => return Err(format!("value reference {r} is not a Real variable")),
            },
        })
    }

    pub fn get_integer(&mut self, r: u32) -> Result<i32, String> {
        if let Some(v) = self.params.get_integer(r) {
            return Ok(v);
        }
        match r {
            vr::N_CONTACT => Ok(self.outputs().map_err(|e| e.to_string())?.n_contact),
            _ => Err(format!("value reference {r} is not an Integer variable")),
        }
    }

    pub fn set_integer(&mut self, r: u32, value: i32) -> Result<(), String> {
        if self.params.get_integer(r).is_none() {
            return Err(format!(
                "value reference {r} is not a settable Integer variable"
            ));
        }
        self.set_parameter(r, VarType::Integer, |p| p.set_integer(r, value))
    }

    pub fn get_boolean(&mut self, r: u32) -> Result<bool, String> {
        if let Some(b) = self.params.get_bool(r) {
            return Ok(b);
        }
        match r {
            vr::CLOSED => Ok(self.outputs().map_err(|e| e.to_string())?.closed),
            _ => Err(format!("value reference {r} is not a Boolean variable")),
        }
    }

    pub fn set_boolean(&mut self, r: u32, value: bool) -> Result<(), String> {
        if self.params.get_bool(r).is_none() {
            return Err(format!(
                "value reference {r} is not a settable Boolean variable"
            ));
        }
        self.set_parameter(r, VarType::Boolean, |p| p.set_bool(r, value))
    }

    pub fn get_string(&self, r: u32) -> Result<String, String> {
        self.params
            .get_string(r)
            .map(str::to_string)
            .ok_or_else(|| format!("value reference {r} is not a String variable"))
    }

    pub fn set_string(&mut self, r: u32, value: &str) -> Result<(), String> {
        if self.params.get_string(r).is_none() {
            return Err(format!(
                "value reference {r} is not a settable String variable"
            ));
        }
        self.set_parameter(r, VarType::String, |p| p.set_string(r, value))
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            params: self.params.clone(),
            inputs: self.inputs,
            start_time: self.start_time,
            initialized: self.initialized,
            state: self.run.as_ref().map(|r| (r.state.clone(), r.outputs)),
        }
    }

    /// Restores a snapshot of this simulation, rebuilding the folds if its
    /// parameters differ from the current ones. All or nothing: if the snapshot's
    /// model cannot be built or its state is not one of that model's (a state
    /// read from bytes), the simulation is left as it was.
    pub fn restore(&mut self, snap: &Snapshot) -> Result<(), ModelError> {
        let same_model = snap.params == self.params;
        let run = match &snap.state {
            None => None,
            Some((state, outputs)) => {
                let kept = if same_model { self.run.take() } else { None };
                let mut run = match kept {
                    Some(run) => run,
                    None => Self::new_run(
                        &self.with_interface(&snap.params),
                        &snap.inputs,
                        snap.start_time,
                        self.resource_dir.as_deref(),
                    )?,
                };
                if let Err(e) = run.pair.check_state(state) {
                    if same_model {
                        self.run = Some(run);
                    }
                    return Err(e);
                }
                run.state = state.clone();
                run.outputs = *outputs;
                // The saved outputs may predate an input set before the save:
                // recompute them from the state and inputs on the next read.
                run.stale = true;
                Some(run)
            }
        };
        self.params = snap.params.clone();
        self.inputs = snap.inputs;
        self.start_time = snap.start_time;
        self.initialized = snap.initialized;
        self.run = run;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_after_an_input_leaves_its_outputs_fresh() {
        // A master sets the inputs before every fmi2DoStep. The step's outputs are
        // those of its state and inputs, so the reads after it must take them as
        // they are (they were solved again: a third flow solve a step), and they
        // must be what a fresh computation gives; an input set after the step
        // makes them stale again (the flow answers p_sub at once).
        let mut sim = Simulation::new(None);
        sim.initialize().unwrap();
        let dt = sim.params.dt;
        for _ in 0..40 {
            sim.set_real(vr::P_SUB, 800.0).unwrap();
            sim.do_step(dt).unwrap();
        }
        let inputs = sim.inputs;
        let run = sim.run.as_mut().unwrap();
        assert!(!run.stale, "the step's own outputs count as stale");
        let fresh = run.pair.outputs(&run.state, &inputs);
        assert_eq!(fresh, run.outputs);
        let q = sim.get_real(vr::Q).unwrap();
        assert_eq!(q, fresh.q);
        sim.set_real(vr::P_SUB, 900.0).unwrap();
        assert!(sim.run.as_ref().unwrap().stale);
        assert!(
            sim.get_real(vr::Q).unwrap() > q,
            "the flow answers the new p_sub"
        );
    }
}
