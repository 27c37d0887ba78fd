//! Messages to the importer through its logger callback, never to stderr: the
//! host's componentEnvironment is passed back, and a NULL logger is a no-op.

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, Status};
use std::ffi::CString;

/// Log categories declared in modelDescription.xml.
pub const CATEGORIES: [&str; 3] = ["logStatusError", "logStatusWarning", "logCalls"];

pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    /// fmi2SetDebugLogging: debug on, and which categories.
    debug: bool,
    enabled: [bool; 3],
}

fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NULs removed")
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        name: &str,
        debug: bool,
    ) -> Self {
        Self {
            callback,
            environment,
            instance_name: to_cstring(name),
            debug,
            enabled: [true; 3],
        }
    }

    /// fmi2SetDebugLogging; an empty list selects all categories.
    pub fn set_debug(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        let mut enabled = [categories.is_empty(); 3];
        for c in categories {
            let k = CATEGORIES.iter().position(|k| k == c).ok_or_else(|| {
                format!(
                    "log category \"{c}\" is not one of {}",
                    CATEGORIES.join(", ")
                )
            })?;
            enabled[k] = true;
        }
        self.debug = on;
        self.enabled = enabled;
        Ok(())
    }

    fn emit(&self, status: Status, category: &str, message: &str) {
        let Some(log) = self.callback else { return };
        let (cat, msg) = (to_cstring(category), to_cstring(message));
        // SAFETY: the importer gave us this callback and environment; every
        // string is a valid NUL-terminated C string alive for the call.
        unsafe {
            log(
                self.environment,
                self.instance_name.as_ptr(),
                status as i32,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }

    /// Errors and warnings are always reported.
    pub fn error(&self, status: Status, message: &str) {
        let (k, category) = if status >= Status::Error {
            (0, CATEGORIES[0])
        } else {
            (1, CATEGORIES[1])
        };
        if !self.debug || self.enabled[k] {
            self.emit(status, category, message);
        }
    }

    /// Debug trace of calls, only when debug logging is on for "logCalls".
    pub fn call(&self, message: impl FnOnce() -> String) {
        if self.debug && self.enabled[2] {
            self.emit(Status::Ok, CATEGORIES[2], &message());
        }
    }
}
