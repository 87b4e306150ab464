//! The C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h` (FMI 2.0 §2.1.2, §2.1.3).
//!
//! They mirror fmi-rs's `fmi2::types` (a test checks that they agree). The binary does not
//! link fmi-rs: its `#[no_mangle]` logger helpers would otherwise be exported from every FMU.
#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_void};

pub type fmi2Real = f64;
pub type fmi2Integer = i32;
/// A C `int`, not a Rust `bool`.
pub type fmi2Boolean = i32;
pub type fmi2String = *const c_char;
pub type fmi2Byte = u8;
pub type fmi2ValueReference = u32;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2Component = *mut c_void;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Status`. Only ever returned to C, never read from it (an out-of-range value read
/// into a Rust enum would be undefined behaviour; enums coming in are taken as `i32`).
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi2Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}
