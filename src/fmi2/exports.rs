//! The 44 exported fmi2* functions. Each one is a few lines: NULL checks, the
//! state-machine check, pointers to slices, then a call into `Instance` inside
//! `catch_unwind`, so that no panic crosses the C boundary.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::instance::{CallError, CallResult, Instance, SavedState};
use super::logger::Logger;
use super::model::registry;
use super::state_machine::{Call, State};
use super::types::*;
use super::uri::resource_dir;
use libc::{c_char, c_int, size_t};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

const ERROR: fmi2Status = Status::Error as fmi2Status;

/// A C string as &str; NULL is `None`.
unsafe fn opt_str<'a>(s: fmi2String) -> Option<&'a str> {
    // SAFETY: `s` is NULL (handled) or a NUL-terminated string from the importer, valid for this call.
    unsafe {
        if s.is_null() {
            None
        } else {
            CStr::from_ptr(s).to_str().ok()
        }
    }
}

/// A C array as a slice; NULL is accepted only for n = 0.
unsafe fn slice<'a, T>(p: *const T, n: size_t, what: &str) -> Result<&'a [T], String> {
    // SAFETY: `p` is NULL only with n = 0 (checked) or points to n elements the importer owns for this call.
    unsafe {
        if n == 0 {
            Ok(&[])
        } else if p.is_null() {
            Err(format!("{what} is NULL but n = {n}"))
        } else {
            Ok(std::slice::from_raw_parts(p, n))
        }
    }
}

/// A C array of n strings as owned Strings; a NULL or non-UTF-8 entry is an error
/// that names `what`.
unsafe fn strings(p: *const fmi2String, n: size_t, what: &str) -> Result<Vec<String>, String> {
    // SAFETY: as `slice`, and each entry as `opt_str`.
    unsafe {
        slice(p, n, what)?
            .iter()
            .map(|&s| {
                opt_str(s)
                    .map(str::to_string)
                    .ok_or(format!("a {what} entry is NULL or not UTF-8"))
            })
            .collect()
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: size_t, what: &str) -> Result<&'a mut [T], String> {
    // SAFETY: `p` is NULL only with n = 0 (checked) or points to n writable elements the importer owns for this call.
    unsafe {
        if n == 0 {
            Ok(&mut [])
        } else if p.is_null() {
            Err(format!("{what} is NULL but n = {n}"))
        } else {
            Ok(std::slice::from_raw_parts_mut(p, n))
        }
    }
}

thread_local! {
    /// True while this thread runs inside an FMI call's catch_unwind.
    static IN_FMI_CALL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// catch_unwind that keeps a caught panic quiet: the FMU speaks only through the
/// logger, so the default hook's stderr message is suppressed inside FMI calls
/// (a hook installed once per process; panics elsewhere in the host still reach
/// the hook that was there before).
fn catch_quietly<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    static INSTALL: std::sync::Once = std::sync::Once::new();
    INSTALL.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !IN_FMI_CALL.with(|c| c.get()) {
                previous(info);
            }
        }));
    });
    let outer = IN_FMI_CALL.with(|c| c.replace(true));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_FMI_CALL.with(|c| c.set(outer));
    r
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The one wrapper of every instance function: NULL instance, call order,
/// panics, and the status → state rule (an error moves the instance to Error).
unsafe fn guard(
    c: fmi2Component,
    call: Call,
    function: &str,
    f: impl FnOnce(&mut Instance) -> CallResult,
) -> fmi2Status {
    // SAFETY: `c` is NULL (handled) or an instance fmi2Instantiate returned and the importer has not freed.
    unsafe {
        let Some(inst) = (c as *mut Instance).as_mut() else {
            return ERROR;
        };
        if let Err(m) = inst.check(call, function) {
            inst.logger.error(Status::Error, &m);
            return ERROR;
        }
        inst.logger.call(|| function.to_string());
        match catch_quietly(|| f(&mut *inst)) {
            Ok(Ok(status)) => status as fmi2Status,
            Ok(Err(CallError::Error(m))) => {
                inst.logger
                    .error(Status::Error, &format!("{function}: {m}"));
                inst.state = State::Error;
                ERROR
            }
            Ok(Err(CallError::Discard {
                message,
                terminated,
            })) => {
                inst.logger
                    .error(Status::Discard, &format!("{function}: {message}"));
                inst.state = State::StepFailed;
                inst.terminate_requested = terminated;
                Status::Discard as fmi2Status
            }
            Err(p) => {
                inst.state = State::Fatal;
                inst.logger.error(
                    Status::Fatal,
                    &format!("{function}: internal error (panic): {}", panic_message(&*p)),
                );
                Status::Fatal as fmi2Status
            }
        }
    }
}

fn unsupported(what: &str) -> CallResult {
    Err(CallError::Error(format!(
        "{what} is not supported by this FMU (see modelDescription.xml)"
    )))
}

// ---------------------------------------------------------------- common ---

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    on: fmi2Boolean,
    n: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::SetDebugLogging, "fmi2SetDebugLogging", |inst| {
            let cats = strings(categories, n, "categories")?;
            inst.logger.set_debug(on != FMI2_FALSE, &cats)?;
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        let result = catch_quietly(|| {
            let callbacks = functions.as_ref().copied();
            let (log_cb, env) = callbacks.map_or((None, std::ptr::null_mut()), |f| {
                (f.logger, f.component_environment)
            });
            let name = opt_str(instance_name).unwrap_or("");
            let logger = Logger::new(log_cb, env, name, logging_on != FMI2_FALSE);
            let fail = |m: String| {
                logger.error(Status::Error, &format!("fmi2Instantiate: {m}"));
                std::ptr::null_mut()
            };
            if instance_name.is_null() {
                return fail("instanceName is NULL".into());
            }
            if fmu_type != FMI2_CO_SIMULATION && fmu_type != FMI2_MODEL_EXCHANGE {
                return fail(format!(
                    "fmuType = {fmu_type}: expected Model Exchange (0) or Co-Simulation (1)"
                ));
            }
            let models = registry();
            let model = match opt_str(guid).and_then(|g| models.iter().find(|m| m.guid == g)) {
                Some(m) => m,
                None => {
                    let got = opt_str(guid).map_or("NULL".to_string(), |g| format!("\"{g}\""));
                    let known: Vec<String> = models
                        .iter()
                        .map(|m| format!("{} \"{}\"", m.model_name, m.guid))
                        .collect();
                    return fail(format!(
                        "expected the GUID of one of this library's FMUs ({}; modelDescription.xml) but was {got}",
                        known.join(", ")
                    ));
                }
            };
            let resources = match opt_str(resource_location) {
                None => None,
                Some(uri) => match resource_dir(uri) {
                    Ok(dir) => Some(dir),
                    Err(m) => {
                        logger.error(
                            Status::Warning,
                            &format!("fmi2Instantiate: {m}; resources will not be found"),
                        );
                        None
                    }
                },
            };
            let mut sim = (model.make)(resources);
            let me = fmu_type == FMI2_MODEL_EXCHANGE;
            if me {
                if let Err(m) = sim.use_model_exchange() {
                    return fail(format!("{} as Model Exchange: {m}", model.model_name));
                }
            }
            let mut inst = Instance::new(name, model.guid, logger, sim);
            inst.model_exchange = me;
            Box::into_raw(Box::new(inst)) as fmi2Component
        });
        result.unwrap_or(std::ptr::null_mut())
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        if c.is_null() {
            return;
        }
        let _ = catch_quietly(|| {
            drop(Box::from_raw(c as *mut Instance));
        });
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::SetupExperiment, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(start, (stop_defined != FMI2_FALSE).then_some(stop))
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(
            c,
            Call::EnterInitializationMode,
            "fmi2EnterInitializationMode",
            |inst| inst.enter_initialization_mode(),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(
            c,
            Call::ExitInitializationMode,
            "fmi2ExitInitializationMode",
            |inst| inst.exit_initialization_mode(),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe { guard(c, Call::Terminate, "fmi2Terminate", |inst| inst.terminate()) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe { guard(c, Call::Reset, "fmi2Reset", |inst| inst.reset()) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Get, "fmi2GetReal", |inst| {
            inst.get_real(slice(vr, n, "vr")?, slice_mut(value, n, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Get, "fmi2GetInteger", |inst| {
            inst.get_integer(slice(vr, n, "vr")?, slice_mut(value, n, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Get, "fmi2GetBoolean", |inst| {
            inst.get_boolean(slice(vr, n, "vr")?, slice_mut(value, n, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Get, "fmi2GetString", |inst| {
            let vrs = slice(vr, n, "vr")?;
            let out = slice_mut(value, n, "value")?;
            for (o, p) in out.iter_mut().zip(inst.get_string(vrs)?) {
                *o = p;
            }
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Set, "fmi2SetReal", |inst| {
            inst.set_real(slice(vr, n, "vr")?, slice(value, n, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Set, "fmi2SetInteger", |inst| {
            inst.set_integer(slice(vr, n, "vr")?, slice(value, n, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Set, "fmi2SetBoolean", |inst| {
            inst.set_boolean(slice(vr, n, "vr")?, slice(value, n, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Set, "fmi2SetString", |inst| {
            let values = strings(value, n, "value")?;
            inst.set_string(slice(vr, n, "vr")?, &values)
        })
    }
}

/// The live state `state` of `inst`, or an error naming the function's argument.
unsafe fn owned_state<'a>(inst: &Instance, state: fmi2FMUstate) -> Result<&'a SavedState, String> {
    let saved = state as *const SavedState;
    if saved.is_null() || !inst.owns(saved) {
        return Err("the FMUstate is NULL, freed, or not made by this instance".into());
    }
    // SAFETY: `saved` is a live SavedState this instance made (checked above).
    Ok(unsafe { &*saved })
}

/// Puts a new state of `inst` into the master's slot `out`. A state this
/// instance made earlier in that slot is overwritten (freed), as the standard allows.
unsafe fn hand_out(inst: &mut Instance, out: &mut fmi2FMUstate, saved: Box<SavedState>) {
    let existing = *out as *mut SavedState;
    if !existing.is_null() && inst.owns(existing) {
        inst.forget(existing);
        // SAFETY: `existing` is a live state this instance made with Box::into_raw.
        drop(unsafe { Box::from_raw(existing) });
    }
    *out = Box::into_raw(saved) as fmi2FMUstate;
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::FmuState, "fmi2GetFMUstate", |inst| {
            let out = state.as_mut().ok_or("FMUstate pointer is NULL")?;
            let saved = inst.get_fmu_state();
            hand_out(inst, out, saved);
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::FmuState, "fmi2SetFMUstate", |inst| {
            let saved = owned_state(inst, state)?;
            inst.set_fmu_state(saved)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::FmuState, "fmi2FreeFMUstate", |inst| {
            let Some(slot) = state.as_mut() else {
                return Ok(Status::Ok);
            };
            let saved = *slot as *mut SavedState;
            if saved.is_null() {
                return Ok(Status::Ok);
            }
            if !inst.owns(saved) {
                return Err(
                    "the FMUstate was not made by this instance or is already freed".into(),
                );
            }
            inst.forget(saved);
            drop(Box::from_raw(saved));
            *slot = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `owned_state` accepts only live states of this instance, and `size` is checked for NULL.
    unsafe {
        guard(c, Call::FmuState, "fmi2SerializedFMUstateSize", |inst| {
            let out = size.as_mut().ok_or("size pointer is NULL")?;
            *out = inst.serialize_state(owned_state(inst, state)?)?.len();
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `owned_state` accepts only live states of this instance, and `slice_mut` rejects a NULL buffer.
    unsafe {
        guard(c, Call::FmuState, "fmi2SerializeFMUstate", |inst| {
            let data = inst.serialize_state(owned_state(inst, state)?)?;
            if size < data.len() {
                return Err(format!(
                    "the buffer has {size} bytes; the state needs {} (fmi2SerializedFMUstateSize)",
                    data.len()
                )
                .into());
            }
            let out = slice_mut(bytes, data.len(), "serializedState")?;
            for (o, b) in out.iter_mut().zip(&data) {
                *o = *b as fmi2Byte;
            }
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice` rejects a NULL buffer, `state` is checked for NULL and only written.
    unsafe {
        guard(c, Call::FmuState, "fmi2DeSerializeFMUstate", |inst| {
            let out = state.as_mut().ok_or("FMUstate pointer is NULL")?;
            let data = slice(bytes, size, "serializedState")?;
            let data: Vec<u8> = data.iter().map(|&b| b as u8).collect();
            // *FMUstate is an output here (only fmi2GetFMUstate may reuse the slot's state).
            *out = Box::into_raw(inst.deserialize_state(&data)?) as fmi2FMUstate;
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: size_t,
    _known: *const fmi2ValueReference,
    _n_known: size_t,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(
            c,
            Call::DirectionalDerivative,
            "fmi2GetDirectionalDerivative",
            |_| unsupported("fmi2GetDirectionalDerivative"),
        )
    }
}

// -------------------------------------------------------- model exchange ---

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; no other argument.
    unsafe {
        guard(c, Call::EnterEventMode, "fmi2EnterEventMode", |inst| {
            inst.enter_event_mode()
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; `info` is checked for NULL and points to the importer's fmi2EventInfo.
    unsafe {
        guard(
            c,
            Call::NewDiscreteStates,
            "fmi2NewDiscreteStates",
            |inst| {
                let info = info.as_mut().ok_or("fmi2EventInfo pointer is NULL")?;
                inst.new_discrete_states(info)
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; no other argument.
    unsafe {
        guard(
            c,
            Call::EnterContinuousTimeMode,
            "fmi2EnterContinuousTimeMode",
            |inst| inst.enter_continuous_time_mode(),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; the two output pointers are checked for NULL.
    unsafe {
        guard(
            c,
            Call::CompletedIntegratorStep,
            "fmi2CompletedIntegratorStep",
            |_| {
                let enter = enter_event
                    .as_mut()
                    .ok_or("enterEventMode pointer is NULL")?;
                let stop = terminate
                    .as_mut()
                    .ok_or("terminateSimulation pointer is NULL")?;
                // No state events and nothing to stop for: the host just goes on.
                *enter = FMI2_FALSE;
                *stop = FMI2_FALSE;
                Ok(Status::Ok)
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; `time` is a value.
    unsafe { guard(c, Call::SetTime, "fmi2SetTime", |inst| inst.set_time(time)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: size_t,
) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; `slice` rejects a NULL array with nx > 0.
    unsafe {
        guard(
            c,
            Call::SetContinuousStates,
            "fmi2SetContinuousStates",
            |inst| inst.set_continuous_states(slice(x, nx, "x")?),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    dx: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; `slice_mut` rejects a NULL array with nx > 0.
    unsafe {
        guard(c, Call::GetContinuous, "fmi2GetDerivatives", |inst| {
            inst.derivatives(slice_mut(dx, nx, "derivatives")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _z: *mut fmi2Real,
    nz: size_t,
) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; `_z` is not read (the model has no event indicators).
    unsafe {
        guard(c, Call::GetContinuous, "fmi2GetEventIndicators", |_| {
            if nz != 0 {
                return Err(format!("ni = {nz}; this FMU has no event indicators").into());
            }
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; `slice_mut` rejects a NULL array with nx > 0.
    unsafe {
        guard(c, Call::GetContinuous, "fmi2GetContinuousStates", |inst| {
            inst.continuous_states(slice_mut(x, nx, "x")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    // SAFETY: guard rejects a NULL instance; `slice_mut` rejects a NULL array with nx > 0.
    unsafe {
        guard(
            c,
            Call::GetNominals,
            "fmi2GetNominalsOfContinuousStates",
            |inst| inst.nominals(slice_mut(x, nx, "x_nominal")?),
        )
    }
}

// ---------------------------------------------------------- co-simulation ---

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: size_t,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(
            c,
            Call::SetRealInputDerivatives,
            "fmi2SetRealInputDerivatives",
            |_| unsupported("input derivatives (canInterpolateInputs=false)"),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: size_t,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(
            c,
            Call::GetRealOutputDerivatives,
            "fmi2GetRealOutputDerivatives",
            |_| unsupported("output derivatives (maxOutputDerivativeOrder=0)"),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe { guard(c, Call::DoStep, "fmi2DoStep", |inst| inst.do_step(t, h)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::CancelStep, "fmi2CancelStep", |_| {
            unsupported("asynchronous steps (canRunAsynchronuously=false)")
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _kind: c_int,
    _value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Status, "fmi2GetStatus", |_| {
            unsupported("fmi2GetStatus (steps are never asynchronous)")
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Status, "fmi2GetRealStatus", |inst| {
            let out = value.as_mut().ok_or("value is NULL")?;
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return Err(format!("status kind {kind} has no Real value; expected fmi2LastSuccessfulTime ({FMI2_LAST_SUCCESSFUL_TIME})").into());
            }
            *out = inst.last_successful_time();
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _kind: c_int,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Status, "fmi2GetIntegerStatus", |_| {
            unsupported("fmi2GetIntegerStatus (no Integer status kinds exist)")
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Status, "fmi2GetBooleanStatus", |inst| {
            let out = value.as_mut().ok_or("value is NULL")?;
            if kind != FMI2_TERMINATED {
                return Err(format!("status kind {kind} has no Boolean value; expected fmi2Terminated ({FMI2_TERMINATED})").into());
            }
            *out = (inst.state == State::Terminated || inst.terminate_requested) as fmi2Boolean;
            Ok(Status::Ok)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _kind: c_int,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the importer passes the instance, arrays and strings of the FMI 2.0 C API; guard rejects a NULL instance, `slice`/`opt_str` reject NULL arrays and strings, and the instance pointer is one fmi2Instantiate made.
    unsafe {
        guard(c, Call::Status, "fmi2GetStringStatus", |_| {
            unsupported("fmi2GetStringStatus (no pending asynchronous step)")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CHILD: &str = "VOCALFOLD_PANIC_CHILD";

    /// Run by `a_caught_panic_is_not_printed` in a child process (its own stderr
    /// and panic hook); ignored in a normal run.
    #[test]
    #[ignore = "a child of a_caught_panic_is_not_printed"]
    fn panics_inside_and_outside_an_fmi_call() {
        assert_eq!(std::env::var(CHILD).as_deref(), Ok("1"));
        let caught = catch_quietly(|| panic!("MARKER-INSIDE-FMI-CALL"));
        assert_eq!(
            panic_message(&*caught.unwrap_err()),
            "MARKER-INSIDE-FMI-CALL"
        );
        // The host's own panics still reach the hook that was there before.
        let outside = std::thread::spawn(|| panic!("MARKER-OUTSIDE")).join();
        assert!(outside.is_err());
    }

    #[test]
    fn a_caught_panic_is_not_printed() {
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "fmi2::exports::tests::panics_inside_and_outside_an_fmi_call",
                "--exact",
                "--ignored",
                "--nocapture",
                "--test-threads=1",
            ])
            .env(CHILD, "1")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "child failed:\n{stdout}\n{stderr}");
        assert!(
            stdout.contains("1 passed"),
            "the child test did not run:\n{stdout}"
        );
        assert!(
            !stderr.contains("MARKER-INSIDE-FMI-CALL"),
            "printed:\n{stderr}"
        );
        assert!(
            stderr.contains("MARKER-OUTSIDE"),
            "the host's hook was lost:\n{stderr}"
        );
    }
}
