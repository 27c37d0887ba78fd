//! The contract between the FMI layer and a model: one trait, safe Rust only.
//! The shared library serves several FMUs; `instantiate` picks the model whose
//! modelDescription GUID the importer passed.

use std::any::Any;
use std::path::PathBuf;

/// Why a step failed. The model is left in its last good state in every case.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The request was invalid (a step size that cannot be integrated); fmi2Error.
    Invalid(String),
    /// A smaller step may succeed (a numerical failure, or more work than one
    /// call may do); fmi2Discard, not terminated.
    Recoverable(String),
    /// The model cannot go on (it left its range); fmi2Discard, terminated.
    Final(String),
}

impl From<crate::model::ModelError> for StepError {
    fn from(e: crate::model::ModelError) -> Self {
        use crate::model::ModelError;
        let m = e.to_string();
        match e {
            ModelError::Parameter(_) | ModelError::InvalidStep(_) => StepError::Invalid(m),
            ModelError::Numerical(_) | ModelError::StepTooLong(_) => StepError::Recoverable(m),
            ModelError::Diverged(_) => StepError::Final(m),
        }
    }
}

/// What an FMU model does for the FMI layer. Errors are messages that say what
/// was expected; a failed call leaves the model as it was.
pub trait FmuModel {
    fn set_start_time(&mut self, t0: f64);
    /// Model time [s].
    fn time(&self) -> f64;
    /// Back to the state after construction.
    fn reset(&mut self);
    /// Builds the model for the current parameters and inputs; returns a line for the log.
    fn initialize(&mut self) -> Result<String, String>;
    /// Warnings of the last `initialize` that did not stop it (a cache that could
    /// not be read or written), for the log.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }
    fn is_initialized(&self) -> bool;
    /// Advances by `h` seconds; on error the state is the one before the call.
    fn do_step(&mut self, h: f64) -> Result<(), StepError>;
    fn get_real(&mut self, vr: u32) -> Result<f64, String>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    fn get_integer(&mut self, vr: u32) -> Result<i32, String>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String>;
    fn get_string(&mut self, vr: u32) -> Result<String, String>;
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String>;
    /// Everything needed to put the model back where it is (FMU state).
    fn snapshot(&self) -> Box<dyn Any + Send>;
    fn restore(&mut self, snapshot: &(dyn Any + Send)) -> Result<(), String>;
    /// Model Exchange: the host integrates the model (set before initialization).
    fn use_model_exchange(&mut self) -> Result<(), String> {
        Err("this FMU supports Co-Simulation only (modelDescription.xml)".into())
    }
    /// Checks, at fmi2ExitInitializationMode, what Model Exchange needs.
    fn check_model_exchange(&mut self) -> Result<(), String> {
        Err(ME_ONLY.into())
    }
    fn set_time(&mut self, _t: f64) -> Result<(), String> {
        Err(ME_ONLY.into())
    }
    fn continuous_states(&mut self, _x: &mut [f64]) -> Result<(), String> {
        Err(ME_ONLY.into())
    }
    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), String> {
        Err(ME_ONLY.into())
    }
    fn derivatives(&mut self, _dx: &mut [f64]) -> Result<(), String> {
        Err(ME_ONLY.into())
    }
    fn nominals(&mut self, _x: &mut [f64]) -> Result<(), String> {
        Err(ME_ONLY.into())
    }
    /// A snapshot as bytes (fmi2SerializeFMUstate), for models that can.
    fn snapshot_bytes(&self, _snapshot: &(dyn Any + Send)) -> Result<Vec<u8>, String> {
        Err("serializing the FMU state is not supported by this FMU (canSerializeFMUstate)".into())
    }
    /// A snapshot from what `snapshot_bytes` wrote; restored with `restore`.
    fn snapshot_from_bytes(&self, _bytes: &[u8]) -> Result<Box<dyn Any + Send>, String> {
        Err("serializing the FMU state is not supported by this FMU (canSerializeFMUstate)".into())
    }
}

const ME_ONLY: &str = "a Model Exchange call on a model without Model Exchange";

/// A model this library can instantiate.
pub struct Registered {
    pub guid: &'static str,
    pub model_name: &'static str,
    pub make: fn(Option<PathBuf>) -> Box<dyn FmuModel>,
}

/// The models of this library, one per FMU.
pub fn registry() -> [Registered; 3] {
    use crate::acoustics::airway::{AirwayKind, AirwaySim};
    use crate::model_description::{self as md, lungs, vocal_tract};
    [
        Registered {
            guid: md::GUID,
            model_name: md::MODEL_NAME,
            make: |dir| Box::new(crate::model::Simulation::new(dir)),
        },
        Registered {
            guid: vocal_tract::GUID,
            model_name: vocal_tract::MODEL_NAME,
            make: |dir| Box::new(AirwaySim::new(AirwayKind::Tract, dir)),
        },
        Registered {
            guid: lungs::GUID,
            model_name: lungs::MODEL_NAME,
            make: |dir| Box::new(AirwaySim::new(AirwayKind::Lungs, dir)),
        },
    ]
}

/// VocalFold: the simulation run of the pair of folds.
impl FmuModel for crate::model::Simulation {
    fn set_start_time(&mut self, t0: f64) {
        crate::model::Simulation::set_start_time(self, t0)
    }
    fn time(&self) -> f64 {
        crate::model::Simulation::time(self)
    }
    fn reset(&mut self) {
        crate::model::Simulation::reset(self)
    }
    fn initialize(&mut self) -> Result<String, String> {
        crate::model::Simulation::initialize(self).map_err(|e| e.to_string())?;
        let mut line = format!("initialized with {} free DOFs", self.n_dofs().unwrap_or(0));
        for note in self.basis_notes() {
            line += &format!("; {}", note.message);
        }
        Ok(line)
    }
    fn warnings(&self) -> Vec<String> {
        // The cache's notes that say it failed (it never fails the run).
        self.basis_notes()
            .into_iter()
            .filter(|n| n.warning)
            .map(|n| n.message)
            .collect()
    }
    fn is_initialized(&self) -> bool {
        crate::model::Simulation::is_initialized(self)
    }
    fn do_step(&mut self, h: f64) -> Result<(), StepError> {
        crate::model::Simulation::do_step(self, h).map_err(StepError::from)
    }
    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        crate::model::Simulation::get_real(self, vr)
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        crate::model::Simulation::set_real(self, vr, value)
    }
    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        crate::model::Simulation::get_integer(self, vr)
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        crate::model::Simulation::set_integer(self, vr, value)
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        crate::model::Simulation::get_boolean(self, vr)
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        crate::model::Simulation::set_boolean(self, vr, value)
    }
    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        crate::model::Simulation::get_string(self, vr)
    }
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        crate::model::Simulation::set_string(self, vr, value)
    }
    fn snapshot(&self) -> Box<dyn Any + Send> {
        Box::new(crate::model::Simulation::snapshot(self))
    }
    fn restore(&mut self, snapshot: &(dyn Any + Send)) -> Result<(), String> {
        let s = snapshot
            .downcast_ref::<crate::model::Snapshot>()
            .ok_or("the FMU state is not one of this model's")?;
        crate::model::Simulation::restore(self, s).map_err(|e| e.to_string())
    }
    fn use_model_exchange(&mut self) -> Result<(), String> {
        self.set_model_exchange();
        Ok(())
    }
    fn check_model_exchange(&mut self) -> Result<(), String> {
        self.check_exchange().map_err(|e| e.to_string())
    }
    fn set_time(&mut self, t: f64) -> Result<(), String> {
        self.set_exchange_time(t).map_err(|e| e.to_string())
    }
    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        crate::model::Simulation::continuous_states(self, x).map_err(|e| e.to_string())
    }
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        crate::model::Simulation::set_continuous_states(self, x).map_err(|e| e.to_string())
    }
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        crate::model::Simulation::derivatives(self, dx).map_err(|e| e.to_string())
    }
    fn nominals(&mut self, x: &mut [f64]) -> Result<(), String> {
        crate::model::Simulation::nominals(self, x).map_err(|e| e.to_string())
    }
    fn snapshot_bytes(&self, snapshot: &(dyn Any + Send)) -> Result<Vec<u8>, String> {
        let s = snapshot
            .downcast_ref::<crate::model::Snapshot>()
            .ok_or("the FMU state is not one of this model's")?;
        Ok(s.to_bytes())
    }
    fn snapshot_from_bytes(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, String> {
        Ok(Box::new(crate::model::Snapshot::from_bytes(bytes)?))
    }
}
