//! One FMU instance in safe Rust: the state machine's current state, the
//! logger, and the simulation it drives. Exported functions convert pointers to
//! slices and call these methods; errors come back as messages.

use super::logger::Logger;
use super::model::{FmuModel, StepError};
use super::serialized_state::{self, Envelope};
use super::state_machine::{Call, State};
use super::types::Status;
use std::any::Any;
use std::collections::HashSet;
use std::ffi::CString;

pub type CallResult = Result<Status, CallError>;

/// A failed call: an error (the instance goes to Error), or a discarded step
/// that kept the last good state (the instance goes to StepFailed; a master can
/// roll back with fmi2SetFMUstate and retry, unless `terminated`).
#[derive(Debug, Clone, PartialEq)]
pub enum CallError {
    Error(String),
    Discard { message: String, terminated: bool },
}

impl From<String> for CallError {
    fn from(m: String) -> Self {
        CallError::Error(m)
    }
}

impl From<&str> for CallError {
    fn from(m: &str) -> Self {
        CallError::Error(m.to_string())
    }
}

/// What fmi2GetFMUstate saves: the simulation and the instance's own clock.
pub struct SavedState {
    snapshot: Box<dyn Any + Send>,
    state: State,
    stop_time: Option<f64>,
}

pub struct Instance {
    pub name: String,
    /// The GUID of the FMU this instance is (serialized states carry it).
    guid: &'static str,
    /// Model Exchange (the host integrates) rather than Co-Simulation.
    pub model_exchange: bool,
    pub logger: Logger,
    pub state: State,
    sim: Box<dyn FmuModel>,
    stop_time: Option<f64>,
    /// Backing store of strings handed out by fmi2GetString (valid until the next call).
    strings: Vec<CString>,
    /// Addresses of the FMU states this instance made and has not freed.
    saved: HashSet<usize>,
    /// The last discarded step asked the master to end the simulation (fmi2Terminated).
    pub terminate_requested: bool,
}

/// Tolerance for comparing communication points [s].
fn time_eps(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

impl Instance {
    pub fn new(name: &str, guid: &'static str, logger: Logger, sim: Box<dyn FmuModel>) -> Self {
        Self {
            name: name.to_string(),
            guid,
            model_exchange: false,
            logger,
            state: State::Instantiated,
            sim,
            stop_time: None,
            strings: Vec::new(),
            saved: HashSet::new(),
            terminate_requested: false,
        }
    }

    /// Checks that `call` is legal now; the message names the function and state.
    pub fn check(&self, call: Call, function: &str) -> Result<(), String> {
        if call.is_allowed_in(self.state) {
            Ok(())
        } else {
            Err(format!(
                "{function}: Illegal call sequence: not allowed in state {:?}",
                self.state
            ))
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        if !start.is_finite() {
            return Err(format!("startTime = {start} must be finite").into());
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(
                    format!("stopTime = {stop} must be finite and ≥ startTime = {start}").into(),
                );
            }
        }
        self.sim.set_start_time(start);
        self.stop_time = stop;
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = State::InitializationMode;
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        let line = self.sim.initialize()?;
        if self.model_exchange {
            self.sim.check_model_exchange()?;
            self.state = State::EventMode;
        } else {
            self.state = State::StepComplete;
        }
        self.logger.call(|| line.clone());
        let warnings = self.sim.warnings();
        for w in &warnings {
            self.logger.error(Status::Warning, w);
        }
        Ok(if warnings.is_empty() {
            Status::Ok
        } else {
            Status::Warning
        })
    }

    pub fn enter_event_mode(&mut self) -> CallResult {
        self.state = State::EventMode;
        Ok(Status::Ok)
    }

    /// The model has no discrete states or time events: one event iteration ends at once.
    pub fn new_discrete_states(&mut self, info: &mut super::types::fmi2EventInfo) -> CallResult {
        info.new_discrete_states_needed = 0;
        info.terminate_simulation = 0;
        info.nominals_of_continuous_states_changed = 0;
        info.values_of_continuous_states_changed = 0;
        info.next_event_time_defined = 0;
        info.next_event_time = 0.0;
        Ok(Status::Ok)
    }

    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.state = State::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    pub fn set_time(&mut self, t: f64) -> CallResult {
        self.sim.set_time(t)?;
        Ok(Status::Ok)
    }

    pub fn continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        self.sim.continuous_states(x)?;
        Ok(Status::Ok)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        self.sim.set_continuous_states(x)?;
        Ok(Status::Ok)
    }

    pub fn derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        self.sim.derivatives(dx)?;
        Ok(Status::Ok)
    }

    pub fn nominals(&mut self, x: &mut [f64]) -> CallResult {
        self.sim.nominals(x)?;
        Ok(Status::Ok)
    }

    pub fn terminate(&mut self) -> CallResult {
        self.state = State::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> CallResult {
        self.sim.reset();
        self.terminate_requested = false;
        self.stop_time = None;
        self.state = State::Instantiated;
        Ok(Status::Ok)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let now = self.sim.time();
        if !(t.is_finite() && (t - now).abs() <= time_eps(now)) {
            return Err(format!("expected currentCommunicationPoint = {now} but was {t}").into());
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communicationStepSize = {h} must be finite and > 0").into());
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + time_eps(stop) {
                return Err(format!("the step to {} s passes stopTime = {stop} s", t + h).into());
            }
        }
        // Step from the model's own time so that rounding in t cannot accumulate.
        // Written only on an error (a `format!` costs about as much as a fast step).
        let kept = || format!("; the state at t = {now} s is kept");
        match self.sim.do_step(h) {
            Ok(()) => Ok(Status::Ok),
            Err(StepError::Invalid(m)) => {
                Err(CallError::Error(format!("from t = {now} s: {m}{}", kept())))
            }
            Err(StepError::Recoverable(m)) => Err(CallError::Discard {
                message: format!("from t = {now} s: {m}{}; roll back (fmi2SetFMUstate) and retry with a smaller step", kept()),
                terminated: false,
            }),
            Err(StepError::Final(m)) => Err(CallError::Discard {
                message: format!("from t = {now} s: {m}{}; the simulation cannot go on (fmi2Terminated)", kept()),
                terminated: true,
            }),
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.sim.time()
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> CallResult {
        for (v, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.sim.get_real(*v)?;
        }
        Ok(Status::Ok)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        for (v, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.sim.get_integer(*v)?;
        }
        Ok(Status::Ok)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        for (v, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.sim.get_boolean(*v)? as i32;
        }
        Ok(Status::Ok)
    }

    /// The strings stay alive in `self.strings` until the next call.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const libc::c_char>, String> {
        self.strings.clear();
        for v in vrs {
            let s = self.sim.get_string(*v)?;
            self.strings
                .push(CString::new(s).map_err(|_| "string contains NUL".to_string())?);
        }
        Ok(self.strings.iter().map(|s| s.as_ptr()).collect())
    }

    /// Applies all values or none: a rejected value leaves the instance as it was.
    fn set_all<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        set: impl Fn(&mut dyn FmuModel, u32, T) -> Result<(), String>,
    ) -> CallResult {
        let before = self.sim.snapshot();
        for (v, x) in vrs.iter().zip(values) {
            if let Err(e) = set(self.sim.as_mut(), *v, *x) {
                let _ = self.sim.restore(before.as_ref());
                return Err(e.into());
            }
        }
        Ok(Status::Ok)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.set_all(vrs, values, |s, v, x| s.set_real(v, x))
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set_all(vrs, values, |s, v, x| s.set_integer(v, x))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set_all(vrs, values, |s, v, b| s.set_boolean(v, b != 0))
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> CallResult {
        let before = self.sim.snapshot();
        for (v, x) in vrs.iter().zip(values) {
            if let Err(e) = self.sim.set_string(*v, x) {
                let _ = self.sim.restore(before.as_ref());
                return Err(e.into());
            }
        }
        Ok(Status::Ok)
    }

    pub fn get_fmu_state(&mut self) -> Box<SavedState> {
        let saved = Box::new(SavedState {
            snapshot: self.sim.snapshot(),
            state: self.state,
            stop_time: self.stop_time,
        });
        self.saved.insert(&*saved as *const SavedState as usize);
        saved
    }

    /// Whether `ptr` is a live state made by this instance.
    pub fn owns(&self, ptr: *const SavedState) -> bool {
        self.saved.contains(&(ptr as usize))
    }

    pub fn set_fmu_state(&mut self, saved: &SavedState) -> CallResult {
        self.sim.restore(saved.snapshot.as_ref())?;
        self.state = saved.state;
        self.terminate_requested = false;
        self.stop_time = saved.stop_time;
        Ok(Status::Ok)
    }

    /// The bytes of a state this instance made (fmi2SerializeFMUstate).
    pub fn serialize_state(&self, saved: &SavedState) -> Result<Vec<u8>, String> {
        let model = self.sim.snapshot_bytes(saved.snapshot.as_ref())?;
        Ok(serialized_state::write(&Envelope {
            guid: self.guid,
            model_exchange: self.model_exchange,
            state: saved.state,
            stop_time: saved.stop_time,
            model: &model,
        }))
    }

    /// A new state of this instance from bytes (fmi2DeSerializeFMUstate). Whether
    /// its integrator history fits the model is checked when it is set.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<Box<SavedState>, String> {
        let e = serialized_state::read(bytes, self.guid, self.model_exchange)?;
        let saved = Box::new(SavedState {
            snapshot: self.sim.snapshot_from_bytes(e.model)?,
            state: e.state,
            stop_time: e.stop_time,
        });
        self.saved.insert(&*saved as *const SavedState as usize);
        Ok(saved)
    }

    pub fn forget(&mut self, ptr: *const SavedState) {
        self.saved.remove(&(ptr as usize));
    }
}

impl Drop for Instance {
    /// FMU states the master did not free die with their instance.
    fn drop(&mut self) {
        for ptr in self.saved.drain() {
            // SAFETY: every address in `saved` came from Box::into_raw in
            // fmi2GetFMUstate and is removed from the set when freed.
            drop(unsafe { Box::from_raw(ptr as *mut SavedState) });
        }
    }
}
