//! The C entry points of FMI 2.0 Co-Simulation (§2.1 common functions, §4.2 co-simulation
//! functions), exported with their plain names. One binary serves every FMU of its registry:
//! `fmi2Instantiate`, exported by `export_fmus!` with the registry of the crate using this
//! layer, picks the adapter by GUID (`instantiate` here).
//!
//! Every function on an instance is declared through `fmi_function!`, which wraps its body in
//! `call`: the handle is checked, the call is checked against the state table of §4.2.4 (its
//! `Call` token, spelled as the function, gives its allowed states and the name its messages
//! carry), panics are caught (no unwinding into C) and every refusal is logged and returned as
//! `fmi2Error`. Each body checks its pointers and hands safe slices to `Instance`, which checks
//! every argument before it changes anything: a refused call changes nothing.
//!
//! The safety contract of each function is the one the FMI 2.0 standard places on the
//! importer: pointers are either NULL or valid for the stated number of elements, and one
//! instance is not used from two threads at once.
// The C boundary: the one module of the layer where unsafe code is allowed.
#![allow(non_snake_case, clippy::missing_safety_doc, unsafe_code)]

use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::types::{
    fmi2Boolean, fmi2Byte, fmi2Component, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status,
    fmi2String, fmi2ValueReference,
};

use super::instance::Instance;
use super::logging::{send, CallbackFunctions, LogCategory, Logger};
use super::machine::{Call, State, StatusKind};
use super::registry::Registry;
use super::state::FmuState;
use super::state::Snapshot;
use super::value_types::{Boolean, Integer, Real, Text, VariableType};

/// `fmi2CoSimulation` in `fmi2Type`; taken as a plain C int so that any value is legal.
const FMI2_CO_SIMULATION: i32 = 1;

fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_owned()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "unknown panic".to_owned()
    }
}

/// Runs `body` on the instance behind `c` after the state check, turning `Err` into a logged
/// `fmi2Error` and a panic into a logged `fmi2Error` with the instance in the error state.
fn call<F>(c: fmi2Component, function: Call, body: F) -> fmi2Status
where
    F: FnOnce(&mut Instance) -> Result<fmi2Status, String>,
{
    let instance_ptr = c.cast::<Instance>();
    // SAFETY: `c` is NULL or a pointer returned by fmi2Instantiate and not yet freed.
    match unsafe { instance_ptr.as_ref() } {
        Some(instance) if instance.is_valid() => {}
        _ => return fmi2Status::Error,
    }
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: checked above; the importer does not share one instance between threads.
        let instance = unsafe { &mut *instance_ptr };
        function.check(instance.state())?;
        body(instance)
    }));
    // SAFETY: as above; the closure's borrow has ended.
    let instance = unsafe { &mut *instance_ptr };
    match outcome {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            instance
                .logger
                .error(&format!("{}: {message}", function.name()));
            fmi2Status::Error
        }
        Err(payload) => {
            instance.set_state(State::Error);
            let message = format!(
                "{}: internal error: {}",
                function.name(),
                panic_message(&*payload)
            );
            let _ = catch_unwind(AssertUnwindSafe(|| instance.logger.error(&message)));
            fmi2Status::Error
        }
    }
}

/// Declares one exported FMI function on an instance: `#[no_mangle] pub unsafe extern "C"`,
/// its body run by `call` under the `Call` token of the same name (its allowed states, the
/// name in its log messages). The body sees the checked instance as `|instance|` and returns
/// `Result<fmi2Status, String>`.
macro_rules! fmi_function {
    (
        $(#[$attribute:meta])*
        fn $name:ident($component:ident: fmi2Component $(, $argument:ident: $type:ty)* $(,)?)
        |$instance:ident| $body:block
    ) => {
        $(#[$attribute])*
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            $component: fmi2Component $(, $argument: $type)*
        ) -> fmi2Status {
            call($component, Call::$name, |$instance: &mut Instance| $body)
        }
    };
}

/// Whether a C array of `count` elements at `pointer` can be taken as a slice (`Ok(false)`:
/// empty, the pointer is not looked at; NULL is fine only then).
fn array_present<T>(pointer: *const T, count: usize, what: &str) -> Result<bool, String> {
    if count == 0 {
        return Ok(false);
    }
    if pointer.is_null() {
        return Err(format!("{what} is NULL but nvr = {count}"));
    }
    if count > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(format!("nvr = {count} is too large"));
    }
    Ok(true)
}

/// A C array of `count` elements the importer passes in, as a slice.
unsafe fn input_slice<'a, T>(
    pointer: *const T,
    count: usize,
    what: &str,
) -> Result<&'a [T], String> {
    if !array_present(pointer, count, what)? {
        return Ok(&[]);
    }
    // SAFETY: the importer guarantees `count` valid elements (see the module doc).
    Ok(unsafe { std::slice::from_raw_parts(pointer, count) })
}

/// A C array of `count` elements the importer passes for the FMU to fill, as a slice.
unsafe fn output_slice<'a, T>(
    pointer: *mut T,
    count: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if !array_present(pointer, count, what)? {
        return Ok(&mut []);
    }
    // SAFETY: as for `input_slice`.
    Ok(unsafe { std::slice::from_raw_parts_mut(pointer, count) })
}

unsafe fn c_text(text: *const c_char) -> Option<String> {
    // SAFETY: NULL or a NUL-terminated string (FMI 2.0 §2.1.2).
    unsafe { text.as_ref() }.map(|_| {
        unsafe { CStr::from_ptr(text) }
            .to_string_lossy()
            .into_owned()
    })
}

// ---- §2.1.4 inquire platform and version -----------------------------------------------------

/// FMI 2.0 §2.1.4: the types platform of `fmi2TypesPlatform.h`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// FMI 2.0 §2.1.4: the version of the standard these functions implement.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

fmi_function! {
    /// FMI 2.0 §2.1.5: logging on or off, for every category or for the named ones
    /// (`Logger::set_debug_logging`); an unknown name is refused and changes nothing.
    fn fmi2SetDebugLogging(
        c: fmi2Component,
        loggingOn: fmi2Boolean,
        nCategories: usize,
        categories: *const fmi2String,
    ) |instance| {
        let pointers = unsafe { input_slice(categories, nCategories, "categories") }?;
        let mut names = Vec::with_capacity(pointers.len());
        for (position, pointer) in pointers.iter().enumerate() {
            let name = unsafe { c_text(*pointer) }
                .ok_or_else(|| format!("categories[{position}] is NULL"))?;
            names.push(name);
        }
        instance.logger.set_debug_logging(loggingOn != 0, &names)?;
        Ok(fmi2Status::Ok)
    }
}

// ---- §2.1.5 creation and destruction --------------------------------------------------------

/// Exports `fmi2Instantiate` over the adapters that `$adapters` (a path to a
/// `fn() -> &'static [&'static dyn FmuAdapter]`) returns and, with `factory = $factory` (a
/// `registry::ResourceFactory`), the models built from an FMU's resources; every other FMI
/// function works on the instance it is given and is exported by `fmi::exports`. In the style
/// of rust-fmi's `export_fmu!`: the FMUs come in from the crate that uses this layer.
#[macro_export]
macro_rules! export_fmus {
    ($adapters:path) => {
        $crate::export_fmus!(@registry $crate::fmi::registry::Registry::new($adapters));
    };
    ($adapters:path, factory = $factory:path) => {
        $crate::export_fmus!(
            @registry $crate::fmi::registry::Registry::with_factory($adapters, $factory)
        );
    };
    (@registry $registry:expr) => {
        /// FMI 2.0 §2.1.5 `fmi2Instantiate` (see `fmi::exports::instantiate`).
        ///
        /// # Safety
        /// The importer's contract of FMI 2.0: NULL or valid NUL-terminated strings, a NULL or
        /// valid callback structure.
        #[no_mangle]
        #[allow(non_snake_case, unsafe_code)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: $crate::fmi::types::fmi2String,
            fmuType: i32,
            fmuGUID: $crate::fmi::types::fmi2String,
            fmuResourceLocation: $crate::fmi::types::fmi2String,
            functions: *const $crate::fmi::logging::CallbackFunctions,
            visible: $crate::fmi::types::fmi2Boolean,
            loggingOn: $crate::fmi::types::fmi2Boolean,
        ) -> $crate::fmi::types::fmi2Component {
            static REGISTRY: $crate::fmi::registry::Registry = $registry;
            // SAFETY: the caller's contract, passed on unchanged.
            unsafe {
                $crate::fmi::exports::instantiate(
                    &REGISTRY,
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }
        }
    };
}

/// `fmi2Instantiate` over the FMUs of `registry` (exported by `export_fmus!`, which hands the
/// registry in): every refusal is logged and returns NULL, a panic too.
///
/// # Safety
/// As `fmi2Instantiate`: NULL or valid NUL-terminated strings and callback structure.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    registry: &Registry,
    instance_name: fmi2String,
    fmu_type: i32,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let created = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NULL or valid during this call; the members are copied (§2.1.5).
        let functions = unsafe { functions.as_ref() }?;
        let (callback, environment) = (functions.logger, functions.component_environment);
        // The logger gets the host's instance name back byte for byte, also when it is not
        // UTF-8: hosts tell their instances' messages apart by it.
        // SAFETY: NULL or a NUL-terminated string (FMI 2.0 §2.1.2).
        let c_name: CString = unsafe { instance_name.as_ref() }
            .map(|_| unsafe { CStr::from_ptr(instance_name) }.to_owned())
            .unwrap_or_default();
        let refuse = |message: &str| {
            let message = format!("fmi2Instantiate: {message}");
            let (status, category) = (fmi2Status::Error, LogCategory::StatusError);
            send(callback, environment, &c_name, status, category, &message);
            None
        };
        if c_name.as_bytes().is_empty() {
            return refuse("instanceName is NULL or empty");
        }
        if fmu_type != FMI2_CO_SIMULATION {
            return refuse(&format!(
                "fmuType {fmu_type} is not fmi2CoSimulation: these FMUs support co-simulation only"
            ));
        }
        let Some(guid) = (unsafe { c_text(guid) }) else {
            return refuse("fmuGUID is NULL");
        };
        let logger = Logger::new(callback, environment, &c_name, logging_on != 0);
        let resource_location = unsafe { c_text(resource_location) };
        let resource_dir = Instance::resource_dir(&logger, resource_location.as_deref());
        let found = match registry.find(&guid, resource_dir.as_deref()) {
            Ok(found) => found,
            Err(message) => return refuse(&message),
        };
        let instance = Instance::new(found.adapter, &found.guid, logger, resource_dir);
        Some(Box::into_raw(Box::new(instance)).cast())
    }));
    created.ok().flatten().unwrap_or(ptr::null_mut())
}

/// FMI 2.0 §2.1.5: frees the instance; NULL (or a handle already freed, as far as it can be
/// told) is ignored.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let instance_ptr = c.cast::<Instance>();
    // SAFETY: NULL or an instance from fmi2Instantiate not freed yet.
    match unsafe { instance_ptr.as_ref() } {
        Some(instance) if instance.is_valid() => {}
        _ => return,
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: created by Box::into_raw in fmi2Instantiate.
        let mut instance = unsafe { Box::from_raw(instance_ptr) };
        instance.logger.event("fmi2FreeInstance");
        instance.invalidate();
        drop(instance);
    }));
}

// ---- §2.1.6 initialization, termination, resetting ------------------------------------------

fmi_function! {
    /// FMI 2.0 §2.1.6: start and stop time (the tolerance is not used: the schemes have fixed
    /// steps).
    fn fmi2SetupExperiment(
        c: fmi2Component,
        _toleranceDefined: fmi2Boolean,
        _tolerance: fmi2Real,
        startTime: fmi2Real,
        stopTimeDefined: fmi2Boolean,
        stopTime: fmi2Real,
    ) |instance| {
        instance.setup_experiment(startTime, (stopTimeDefined != 0).then_some(stopTime))
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.6: parameters and inputs may still be set, outputs read their start values.
    fn fmi2EnterInitializationMode(c: fmi2Component) |instance| {
        instance.enter_initialization_mode()
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.6: builds the simulation from every value
    /// (`Instance::exit_initialization_mode`).
    fn fmi2ExitInitializationMode(c: fmi2Component) |instance| {
        instance.exit_initialization_mode()
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.6: the end of the run; values stay readable.
    fn fmi2Terminate(c: fmi2Component) |instance| {
        instance.terminate()
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.6: back to instantiated with the start values.
    fn fmi2Reset(c: fmi2Component) |instance| {
        instance.reset()
    }
}

// ---- §2.1.7 getting and setting variable values ---------------------------------------------

/// FMI 2.0 §2.1.7 `fmi2Get<T>` and `fmi2Set<T>` for each `VariableType`: one body for the
/// four types (`Instance::get`, `Instance::set`).
macro_rules! get_set_functions {
    ($($get:ident, $set:ident: $type:ty;)*) => {$(
        fmi_function! {
            /// FMI 2.0 §2.1.7: the values of the `nvr` variables `vr` into `value`, written only
            /// when every value reference names a variable of this type (`Instance::get`).
            fn $get(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut <$type as VariableType>::C,
            ) |instance| {
                let vrs = unsafe { input_slice(vr, nvr, "vr") }?;
                let out = unsafe { output_slice(value, nvr, "value") }?;
                instance.get::<$type>(vrs, out)
            }
        }

        fmi_function! {
            /// FMI 2.0 §2.1.7: sets the `nvr` variables `vr` (each of this type, settable in
            /// this state by §4.2.4, its value within bounds) to `value`, all or none
            /// (`Instance::set`).
            fn $set(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const <$type as VariableType>::C,
            ) |instance| {
                let vrs = unsafe { input_slice(vr, nvr, "vr") }?;
                let values = unsafe { input_slice(value, nvr, "value") }?;
                instance.set::<$type>(vrs, values)
            }
        }
    )*};
}

get_set_functions! {
    fmi2GetReal, fmi2SetReal: Real;
    fmi2GetInteger, fmi2SetInteger: Integer;
    fmi2GetBoolean, fmi2SetBoolean: Boolean;
    fmi2GetString, fmi2SetString: Text;
}

// ---- §2.1.8 FMU state ------------------------------------------------------------------------

/// The `FmuState` behind `state`, after checking that it is one and of this instance's model
/// (see `super::state` for what cannot be detected).
unsafe fn fmu_state<'a>(
    instance: &Instance,
    state: fmi2FMUstate,
) -> Result<&'a mut FmuState, String> {
    // SAFETY: NULL or a pointer from fmi2GetFMUstate / fmi2DeSerializeFMUstate not yet freed
    // (FMI 2.0 §2.1.8); `check` refuses one of another model.
    let Some(object) = (unsafe { state.cast::<FmuState>().as_mut() }) else {
        return Err("FMUstate is NULL".to_owned());
    };
    object.check(instance.guid(), instance.model_identifier())?;
    Ok(object)
}

/// Stores `snapshot` in `*FMUstate`: in the object already there (overwritten, §2.1.8) or,
/// when `*FMUstate` is NULL, in a new one.
unsafe fn store_fmu_state(
    instance: &Instance,
    target: *mut fmi2FMUstate,
    snapshot: Snapshot,
) -> Result<fmi2Status, String> {
    // SAFETY: NULL or a valid location for one fmi2FMUstate.
    let Some(slot) = (unsafe { target.as_mut() }) else {
        return Err("FMUstate is NULL".to_owned());
    };
    if slot.is_null() {
        let object = FmuState::new(instance.guid(), instance.model_identifier(), snapshot);
        *slot = Box::into_raw(Box::new(object)).cast();
    } else {
        let object = unsafe { fmu_state(instance, *slot) }?;
        object.snapshot = snapshot;
    }
    Ok(fmi2Status::Ok)
}

fmi_function! {
    /// FMI 2.0 §2.1.8: a copy of everything that changes, in `*FMUstate` (a new state when it
    /// is NULL, else the one there, overwritten).
    fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) |instance| {
        let snapshot = instance.snapshot();
        unsafe { store_fmu_state(instance, FMUstate, snapshot) }
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.8: the instance continues as the one the state was taken from; the state
    /// stays usable.
    fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) |instance| {
        let object = unsafe { fmu_state(instance, FMUstate) }?;
        instance.restore(&object.snapshot)
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.8: frees the state and sets `*FMUstate` to NULL; a NULL `FMUstate` or
    /// `*FMUstate` is ignored.
    fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) |instance| {
        // SAFETY: NULL or a valid location for one fmi2FMUstate.
        let Some(slot) = (unsafe { FMUstate.as_mut() }) else {
            return Ok(fmi2Status::Ok);
        };
        if slot.is_null() {
            return Ok(fmi2Status::Ok);
        }
        let object = unsafe { fmu_state(instance, *slot) }?;
        object.invalidate();
        // SAFETY: checked above; created by Box::into_raw in store_fmu_state or
        // fmi2DeSerializeFMUstate.
        drop(unsafe { Box::from_raw(ptr::from_mut(object)) });
        *slot = ptr::null_mut();
        Ok(fmi2Status::Ok)
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.8: the length of the state's bytes (the format in `super::state`).
    fn fmi2SerializedFMUstateSize(
        c: fmi2Component,
        FMUstate: fmi2FMUstate,
        size: *mut usize,
    ) |instance| {
        let object = unsafe { fmu_state(instance, FMUstate) }?;
        let out = unsafe { output_slice(size, 1, "size") }?;
        let bytes = instance.serialize_snapshot(&object.snapshot);
        if let Some(slot) = out.first_mut() {
            *slot = bytes.len();
        }
        Ok(fmi2Status::Ok)
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.8: the state's bytes into `serializedState`, which holds exactly
    /// `fmi2SerializedFMUstateSize` of them.
    fn fmi2SerializeFMUstate(
        c: fmi2Component,
        FMUstate: fmi2FMUstate,
        serializedState: *mut fmi2Byte,
        size: usize,
    ) |instance| {
        let object = unsafe { fmu_state(instance, FMUstate) }?;
        let bytes = instance.serialize_snapshot(&object.snapshot);
        if size != bytes.len() {
            return Err(format!(
                "size is {size}, but the serialized state has {} bytes (fmi2SerializedFMUstateSize)",
                bytes.len()
            ));
        }
        let out = unsafe { output_slice(serializedState, size, "serializedState") }?;
        out.copy_from_slice(&bytes);
        Ok(fmi2Status::Ok)
    }
}

fmi_function! {
    /// FMI 2.0 §2.1.8: a state from bytes of `fmi2SerializeFMUstate`, every field checked
    /// (`Instance::snapshot_from_bytes`) before `*FMUstate` is written.
    fn fmi2DeSerializeFMUstate(
        c: fmi2Component,
        serializedState: *const fmi2Byte,
        size: usize,
        FMUstate: *mut fmi2FMUstate,
    ) |instance| {
        if FMUstate.is_null() {
            return Err("FMUstate is NULL".to_owned());
        }
        if serializedState.is_null() {
            return Err("serializedState is NULL".to_owned());
        }
        let bytes = unsafe { input_slice(serializedState, size, "serializedState") }?;
        let snapshot = instance
            .snapshot_from_bytes(bytes)
            .map_err(|message| format!("serialized state refused: {message}"))?;
        unsafe { store_fmu_state(instance, FMUstate, snapshot) }
    }
}

// ---- §2.1.9 directional derivatives ------------------------------------------------------------

fmi_function! {
    /// FMI 2.0 §2.1.9: `dvUnknown = J · dvKnown` for outputs over inputs
    /// (`Instance::directional_derivative`).
    fn fmi2GetDirectionalDerivative(
        c: fmi2Component,
        vUnknown_ref: *const fmi2ValueReference,
        nUnknown: usize,
        vKnown_ref: *const fmi2ValueReference,
        nKnown: usize,
        dvKnown: *const fmi2Real,
        dvUnknown: *mut fmi2Real,
    ) |instance| {
        let unknowns = unsafe { input_slice(vUnknown_ref, nUnknown, "vUnknown_ref") }?;
        let knowns = unsafe { input_slice(vKnown_ref, nKnown, "vKnown_ref") }?;
        let seed = unsafe { input_slice(dvKnown, nKnown, "dvKnown") }?;
        let out = unsafe { output_slice(dvUnknown, nUnknown, "dvUnknown") }?;
        instance.directional_derivative(unknowns, knowns, seed, out)
    }
}

// ---- §4.2.1 transfer of input/output values and parameters ----------------------------------

fmi_function! {
    /// FMI 2.0 §4.2.1: 1st or 2nd derivatives of Real inputs for the next step.
    fn fmi2SetRealInputDerivatives(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *const fmi2Real,
    ) |instance| {
        let vrs = unsafe { input_slice(vr, nvr, "vr") }?;
        let orders = unsafe { input_slice(order, nvr, "order") }?;
        let values = unsafe { input_slice(value, nvr, "value") }?;
        instance.set_real_input_derivatives(vrs, orders, values)
    }
}

fmi_function! {
    /// FMI 2.0 §4.2.1: derivatives of Real outputs up to `maxOutputDerivativeOrder`.
    fn fmi2GetRealOutputDerivatives(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *mut fmi2Real,
    ) |instance| {
        let vrs = unsafe { input_slice(vr, nvr, "vr") }?;
        let orders = unsafe { input_slice(order, nvr, "order") }?;
        let out = unsafe { output_slice(value, nvr, "value") }?;
        instance.get_real_output_derivatives(vrs, orders, out)
    }
}

// ---- §4.2.2 computation ---------------------------------------------------------------------

fmi_function! {
    /// FMI 2.0 §4.2.2: integrates from `currentCommunicationPoint` (the FMU's time) exactly to
    /// `currentCommunicationPoint + communicationStepSize` (`Instance::do_step`).
    fn fmi2DoStep(
        c: fmi2Component,
        currentCommunicationPoint: fmi2Real,
        communicationStepSize: fmi2Real,
        _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    ) |instance| {
        instance.do_step(currentCommunicationPoint, communicationStepSize)
    }
}

fmi_function! {
    /// FMI 2.0 §4.2.2: allowed in stepInProgress only, which is never entered (`fmi2DoStep` is
    /// synchronous): `Call::check` refuses it and says why.
    fn fmi2CancelStep(c: fmi2Component) |_instance| {
        Ok(fmi2Status::Ok)
    }
}

// ---- §4.2.3 retrieving the slave status -----------------------------------------------------

fmi_function! {
    /// FMI 2.0 §4.2.3: no status of this kind is available (`fmi2Discard`).
    fn fmi2GetStatus(c: fmi2Component, s: i32, value: *mut fmi2Status) |instance| {
        let kind = StatusKind::from_c(s)?;
        unsafe { output_slice(value, 1, "value") }?;
        instance.get_status(kind)
    }
}

fmi_function! {
    /// FMI 2.0 §4.2.3: `fmi2LastSuccessfulTime`, the time the last step reached.
    fn fmi2GetRealStatus(c: fmi2Component, s: i32, value: *mut fmi2Real) |instance| {
        let kind = StatusKind::from_c(s)?;
        let out = unsafe { output_slice(value, 1, "value") }?;
        instance.get_real_status(kind, out)
    }
}

fmi_function! {
    /// FMI 2.0 §4.2.3: no Integer status is available (`fmi2Discard`).
    fn fmi2GetIntegerStatus(c: fmi2Component, s: i32, value: *mut fmi2Integer) |instance| {
        let kind = StatusKind::from_c(s)?;
        unsafe { output_slice(value, 1, "value") }?;
        instance.get_integer_status(kind)
    }
}

fmi_function! {
    /// FMI 2.0 §4.2.3: `fmi2Terminated`, true once a step stopped at the end of the model's
    /// domain.
    fn fmi2GetBooleanStatus(c: fmi2Component, s: i32, value: *mut fmi2Boolean) |instance| {
        let kind = StatusKind::from_c(s)?;
        let out = unsafe { output_slice(value, 1, "value") }?;
        instance.get_boolean_status(kind, out)
    }
}

fmi_function! {
    /// FMI 2.0 §4.2.3: no String status is available (`fmi2Discard`).
    fn fmi2GetStringStatus(c: fmi2Component, s: i32, value: *mut fmi2String) |instance| {
        let kind = StatusKind::from_c(s)?;
        unsafe { output_slice(value, 1, "value") }?;
        instance.get_string_status(kind)
    }
}
