//! Log categories (FMI 2.0 §2.2.4 `<LogCategories>`) and the host's logger callback
//! (§2.1.5 `fmi2CallbackLogger`).

use std::ffi::{c_char, c_void, CStr, CString};

use super::types::fmi2Status;

/// `fmi2CallbackLogger`. It is a C variadic taking a printf format: messages are always
/// passed as the argument of a `"%s"` format, never as the format itself (a `%` in a
/// message would otherwise read arguments that were never passed).
pub type LoggerCallback = unsafe extern "C" fn(
    component_environment: *mut c_void,
    instance_name: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// `fmi2CallbackFunctions` (FMI 2.0 §2.1.5), read through this view because every member
/// may be NULL: a non-nullable Rust fn pointer holding NULL would be undefined behaviour.
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerCallback>,
    pub allocate_memory: Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(obj: *mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(env: *mut c_void, status: fmi2Status)>,
    pub component_environment: *mut c_void,
}

/// The log categories every railvti FMU declares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogCategory {
    /// Lifecycle of the instance: instantiation, initialization, steps, reset.
    Events,
    /// Messages that come with `fmi2Warning` or `fmi2Discard`.
    StatusWarning,
    /// Messages that come with `fmi2Error` or `fmi2Fatal`; logged even with logging off.
    StatusError,
}

/// Name and description of every category, in the order of `<LogCategories>`. `logAll` is a
/// switch for all the others, not a category messages are sent in.
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    (
        "logEvents",
        "Instance lifecycle: instantiation, initialization, steps, reset",
    ),
    (
        "logStatusWarning",
        "Messages with status fmi2Warning or fmi2Discard",
    ),
    (
        "logStatusError",
        "Messages with status fmi2Error or fmi2Fatal (always logged)",
    ),
    ("logAll", "Switches every category on or off"),
];

impl LogCategory {
    fn c_name(self) -> &'static CStr {
        match self {
            LogCategory::Events => c"logEvents",
            LogCategory::StatusWarning => c"logStatusWarning",
            LogCategory::StatusError => c"logStatusError",
        }
    }

    fn slot(self) -> usize {
        match self {
            LogCategory::Events => 0,
            LogCategory::StatusWarning => 1,
            LogCategory::StatusError => 2,
        }
    }
}

/// Replaces interior NULs so that any message can become a C string.
pub fn to_c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

/// The logger state of one instance: the copied callback and which categories are on.
pub struct Logger {
    callback: Option<LoggerCallback>,
    environment: *mut c_void,
    instance_name: CString,
    enabled: [bool; 3],
}

// SAFETY: the environment pointer is only handed back to the host's logger, which FMI 2.0
// requires to be callable for this instance from whichever thread uses the instance.
#[allow(unsafe_code)] // the C boundary: the host's environment pointer
unsafe impl Send for Logger {}

impl Logger {
    pub fn new(
        callback: Option<LoggerCallback>,
        environment: *mut c_void,
        instance_name: &CStr,
        logging_on: bool,
    ) -> Logger {
        Logger {
            callback,
            environment,
            instance_name: instance_name.to_owned(),
            enabled: [logging_on; 3],
        }
    }

    /// `fmi2SetDebugLogging` (FMI 2.0 §2.1.5): with no categories every category is switched,
    /// otherwise only the named ones (`logAll` switches all). Unknown names are refused
    /// before anything is changed.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[String],
    ) -> Result<(), String> {
        let mut slots = Vec::new();
        for name in categories {
            match name.as_str() {
                "logEvents" => slots.push(0),
                "logStatusWarning" => slots.push(1),
                "logStatusError" => slots.push(2),
                "logAll" => slots.extend([0, 1, 2]),
                other => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(name, _)| *name).collect();
                    return Err(format!(
                        "unknown log category \"{other}\" (known: {})",
                        known.join(", ")
                    ));
                }
            }
        }
        if categories.is_empty() {
            self.enabled = [logging_on; 3];
        } else {
            for slot in slots {
                if let Some(flag) = self.enabled.get_mut(slot) {
                    *flag = logging_on;
                }
            }
        }
        Ok(())
    }

    pub fn is_enabled(&self, category: LogCategory) -> bool {
        category == LogCategory::StatusError
            || self.enabled.get(category.slot()).copied().unwrap_or(false)
    }

    pub fn log(&self, status: fmi2Status, category: LogCategory, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        send(
            self.callback,
            self.environment,
            &self.instance_name,
            status,
            category,
            message,
        );
    }

    pub fn error(&self, message: &str) {
        self.log(fmi2Status::Error, LogCategory::StatusError, message);
    }

    pub fn warning(&self, message: &str) {
        self.log(fmi2Status::Warning, LogCategory::StatusWarning, message);
    }

    pub fn event(&self, message: &str) {
        self.log(fmi2Status::Ok, LogCategory::Events, message);
    }
}

/// Calls the host's logger, if any, with `"%s"` as the format.
pub(crate) fn send(
    callback: Option<LoggerCallback>,
    environment: *mut c_void,
    instance_name: &CStr,
    status: fmi2Status,
    category: LogCategory,
    message: &str,
) {
    if let Some(callback) = callback {
        let message = to_c_string(message);
        // SAFETY: every pointer is a valid NUL-terminated string that outlives the call, and
        // the single variadic argument matches the "%s" format.
        #[allow(unsafe_code)] // the C boundary: the host's logger
        unsafe {
            callback(
                environment,
                instance_name.as_ptr(),
                status,
                category.c_name().as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}
