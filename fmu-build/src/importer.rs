//! An FMI 2.0 co-simulation importer for the packaged FMUs, as FMPy's `fmi2.py` is for its
//! masters: it unpacks an archive, loads its binary and calls the C interface, with input and
//! output derivatives and FMU states. The masters (`simulate` for one FMU, `master` for the
//! split pair) are built on it.
//!
//! fmi-rs 0.3.4's `FMU2<CS>` wraps neither `fmi2SetRealInputDerivatives` nor
//! `fmi2GetRealOutputDerivatives` and keeps its component handle private, so the recommended
//! scheme cannot be driven through it. [`CsFmu`] therefore uses fmi-rs's `FMU2Builder` to unpack
//! the archive and parse the model description, fmi-rs's C logger proxy for the variadic logger,
//! and calls the co-simulation functions of the shared library itself.

use std::ffi::{c_char, c_void, CStr, CString};
use std::mem::ManuallyDrop;
use std::path::Path;
use std::rc::Rc;

use fmi_rs::fmi2::builder::FMU2Builder;
use fmi_rs::fmi2::types::{
    fmi2CallbackFunctions, fmi2Component, fmi2ComponentEnvironment, fmi2Status, fmi2String,
    fmi2Type,
};
use fmi_rs::model_description::fmi2::{Causality, ModelDescription, VariableType};
use libloading::Library;
use railvti::fmus::parameters::StartValue;

unsafe extern "C" {
    /// fmi-rs's C shim (linked with fmi-rs): swaps the logger for a variadic C function that
    /// formats the message and forwards it to the non-variadic Rust logger.
    fn add_logger_proxy(functions: *mut fmi2CallbackFunctions);
}

/// Prints warnings and errors of an FMU on stderr; the master has no other log.
unsafe extern "C" fn print_logger(
    _environment: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    if status == fmi2Status::Ok {
        return;
    }
    let text = |p: fmi2String| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings valid for this call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    eprintln!(
        "[{}] {status:?} {}: {}",
        text(instance),
        text(category),
        text(message)
    );
}

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    i32,
    i32,
) -> fmi2Component;
type FreeInstance = unsafe extern "C" fn(fmi2Component);
type SetupExperiment = unsafe extern "C" fn(fmi2Component, i32, f64, f64, i32, f64) -> i32;
type NoArgument = unsafe extern "C" fn(fmi2Component) -> i32;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> i32;
type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> i32;
type SetInteger = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32) -> i32;
type SetRealInputDerivatives =
    unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32, *const f64) -> i32;
type GetRealOutputDerivatives =
    unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32, *mut f64) -> i32;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, i32) -> i32;
type GetFmuState = unsafe extern "C" fn(fmi2Component, *mut *mut c_void) -> i32;
type SetFmuState = unsafe extern "C" fn(fmi2Component, *mut c_void) -> i32;
type GetDirectionalDerivative = unsafe extern "C" fn(
    fmi2Component,
    *const u32,
    usize,
    *const u32,
    usize,
    *const f64,
    *mut f64,
) -> i32;

/// The instance itself: its component and the library that serves it, shared by the
/// [`CsFmu`] and every [`FmuState`] it made, so that a state is always freed before the
/// instance and the instance before its library is unloaded.
struct Component {
    pointer: fmi2Component,
    free_instance: FreeInstance,
    free_fmu_state: GetFmuState,
    /// Declared last: the library is unloaded only after the instance is freed.
    _library: Library,
}

impl Drop for Component {
    fn drop(&mut self) {
        // SAFETY: the component came from fmi2Instantiate of this library and is freed once.
        unsafe { (self.free_instance)(self.pointer) };
    }
}

/// An FMU state (`fmi2FMUstate`) of one [`CsFmu`], from [`CsFmu::get_state`]. It frees itself
/// when dropped (`fmi2FreeFMUstate`); [`CsFmu::free_state`] frees it at once and reports the
/// status.
pub struct FmuState {
    pointer: *mut c_void,
    component: Rc<Component>,
}

impl FmuState {
    /// The pointer, handed back to the FMU (which then owns it again): not freed here.
    fn into_pointer(self) -> *mut c_void {
        ManuallyDrop::new(self).pointer
    }
}

impl Drop for FmuState {
    fn drop(&mut self) {
        let mut pointer = self.pointer;
        // SAFETY: a state the component made and that is freed only here, while the
        // component is alive (this state holds it).
        let _ = unsafe { (self.component.free_fmu_state)(self.component.pointer, &mut pointer) };
    }
}

/// A co-simulation instance of a packaged FMU, with input and output derivatives.
pub struct CsFmu {
    /// Keeps the unpacked archive alive and holds the parsed model description.
    pub builder: FMU2Builder,
    name: String,
    component: Rc<Component>,
    setup_experiment: SetupExperiment,
    enter_initialization: NoArgument,
    exit_initialization: NoArgument,
    terminate: NoArgument,
    get_real: GetReal,
    set_real: SetReal,
    set_integer: SetInteger,
    /// `fmi2SetBoolean` has the signature of `fmi2SetInteger` (`fmi2Boolean` is an `int`).
    set_boolean: SetInteger,
    set_input_derivatives: SetRealInputDerivatives,
    get_output_derivatives: GetRealOutputDerivatives,
    do_step: DoStep,
    get_fmu_state: GetFmuState,
    set_fmu_state: SetFmuState,
    get_directional_derivative: GetDirectionalDerivative,
}

fn check(status: i32, call: &str, name: &str) -> Result<(), String> {
    match status {
        0 | 1 => Ok(()),
        2 => Err(format!("{name}: {call} returned fmi2Discard")),
        3 => Err(format!("{name}: {call} returned fmi2Error")),
        4 => Err(format!("{name}: {call} returned fmi2Fatal")),
        other => Err(format!("{name}: {call} returned status {other}")),
    }
}

fn symbol<T: Copy>(library: &Library, name: &str) -> Result<T, String> {
    // SAFETY: the types above are the FMI 2.0 signatures of these functions.
    unsafe { library.get::<T>(name.as_bytes()) }
        .map(|s| *s)
        .map_err(|e| format!("{name}: {e}"))
}

/// `file://` URI of a directory, percent-escaping what is not unreserved, a slash or a colon.
fn file_uri(path: &Path) -> String {
    // Windows paths in the URI's form (RFC 8089 E.2): `C:\dir` → `/C:/dir`, and a UNC path
    // `\\server\share` → `////server/share`.
    let text = path.to_string_lossy();
    let text = if cfg!(windows) {
        format!("/{}", text.replace('\\', "/"))
    } else {
        text.into_owned()
    };
    let mut uri = String::from("file://");
    for byte in text.bytes() {
        if byte.is_ascii_alphanumeric() || b"/-._~:".contains(&byte) {
            uri.push(byte as char);
        } else {
            uri.push_str(&format!("%{byte:02X}"));
        }
    }
    uri
}

impl CsFmu {
    /// Unpacks `path` and instantiates its co-simulation interface as `name`.
    pub fn load(path: &Path, name: &str) -> Result<CsFmu, String> {
        if !path.is_file() {
            return Err(format!(
                "{} is missing: run `cargo run --release -p fmu-build -- package` first",
                path.display()
            ));
        }
        let builder = FMU2Builder::new(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let md = &builder.model_description;
        let identifier = md
            .coSimulation
            .as_ref()
            .map(|cs| cs.modelIdentifier.clone())
            .ok_or(format!("{}: no CoSimulation interface", path.display()))?;
        let binary = builder
            .unzipdir
            .path()
            .join(crate::package::host_platform().binary(&identifier));
        // SAFETY: loading the FMU's binary runs no initialisers beyond the Rust runtime's.
        let library =
            unsafe { Library::new(&binary) }.map_err(|e| format!("{}: {e}", binary.display()))?;
        let instantiate: Instantiate = symbol(&library, "fmi2Instantiate")?;
        // Resolved before the instance exists, so that it can always be freed.
        let free_instance: FreeInstance = symbol(&library, "fmi2FreeInstance")?;
        let free_fmu_state: GetFmuState = symbol(&library, "fmi2FreeFMUstate")?;
        let instance_name = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(md.guid.clone()).map_err(|e| e.to_string())?;
        let resources = CString::new(file_uri(&builder.unzipdir.path().join("resources")))
            .map_err(|e| e.to_string())?;
        let mut callbacks = fmi2CallbackFunctions {
            logger: print_logger,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        // SAFETY: the proxy only replaces the logger field.
        unsafe { add_logger_proxy(&mut callbacks) };
        // SAFETY: all strings are NUL-terminated and outlive the call; the FMU copies the
        // callback struct (FMI 2.0 2.1.5).
        let component = unsafe {
            instantiate(
                instance_name.as_ptr() as *const c_char,
                fmi2Type::CoSimulation,
                guid.as_ptr(),
                resources.as_ptr(),
                &callbacks,
                0,
                0,
            )
        };
        if component.is_null() {
            return Err(format!("{}: fmi2Instantiate returned NULL", path.display()));
        }
        let component = Rc::new(Component {
            pointer: component,
            free_instance,
            free_fmu_state,
            _library: library,
        });
        let library = &component._library;
        Ok(CsFmu {
            name: name.to_owned(),
            setup_experiment: symbol(library, "fmi2SetupExperiment")?,
            enter_initialization: symbol(library, "fmi2EnterInitializationMode")?,
            exit_initialization: symbol(library, "fmi2ExitInitializationMode")?,
            terminate: symbol(library, "fmi2Terminate")?,
            get_real: symbol(library, "fmi2GetReal")?,
            set_real: symbol(library, "fmi2SetReal")?,
            set_integer: symbol(library, "fmi2SetInteger")?,
            set_boolean: symbol(library, "fmi2SetBoolean")?,
            set_input_derivatives: symbol(library, "fmi2SetRealInputDerivatives")?,
            get_output_derivatives: symbol(library, "fmi2GetRealOutputDerivatives")?,
            do_step: symbol(library, "fmi2DoStep")?,
            get_fmu_state: symbol(library, "fmi2GetFMUstate")?,
            set_fmu_state: symbol(library, "fmi2SetFMUstate")?,
            get_directional_derivative: symbol(library, "fmi2GetDirectionalDerivative")?,
            component: Rc::clone(&component),
            builder,
        })
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.builder.model_description
    }

    pub fn has(&self, name: &str) -> bool {
        self.model_description().variable_by_name(name).is_ok()
    }

    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.model_description()
            .variable_by_name(name)
            .map(|v| v.valueReference)
            .map_err(|e| format!("{}: {name}: {e}", self.name))
    }

    pub fn vrs(&self, names: &[String]) -> Result<Vec<u32>, String> {
        names.iter().map(|n| self.vr(n)).collect()
    }

    /// Names of the Real variables of `causality`, in model-description order.
    pub fn names(&self, causality: Causality) -> Vec<String> {
        self.model_description()
            .modelVariables
            .iter()
            .filter(|v| v.causality == causality)
            .filter(|v| matches!(v.variableType, VariableType::Real { .. }))
            .map(|v| v.name.clone())
            .collect()
    }

    /// Sets every start value whose name the FMU has.
    pub fn set_start_values(&self, values: &[(String, StartValue)]) -> Result<(), String> {
        for (name, value) in values {
            if !self.has(name) {
                continue;
            }
            let vr = self.vr(name)?;
            match value {
                StartValue::Real(v) => self.set_reals(&[vr], &[*v])?,
                StartValue::Integer(v) => {
                    // SAFETY: one value reference, one value.
                    let status = unsafe { (self.set_integer)(self.component.pointer, &vr, 1, v) };
                    check(status, &format!("fmi2SetInteger({name})"), &self.name)?;
                }
                StartValue::Boolean(v) => {
                    let value = i32::from(*v);
                    // SAFETY: one value reference, one value.
                    let status =
                        unsafe { (self.set_boolean)(self.component.pointer, &vr, 1, &value) };
                    check(status, &format!("fmi2SetBoolean({name})"), &self.name)?;
                }
            }
        }
        Ok(())
    }

    pub fn setup_experiment(&self, stop: f64) -> Result<(), String> {
        // SAFETY: plain values.
        let status =
            unsafe { (self.setup_experiment)(self.component.pointer, 0, 0.0, 0.0, 1, stop) };
        check(status, "fmi2SetupExperiment", &self.name)
    }

    pub fn enter_initialization(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.enter_initialization)(self.component.pointer) };
        check(status, "fmi2EnterInitializationMode", &self.name)
    }

    pub fn exit_initialization(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.exit_initialization)(self.component.pointer) };
        check(status, "fmi2ExitInitializationMode", &self.name)
    }

    /// `fmi2SetupExperiment` (start 0, stop `stop`), the start values the FMU has, and
    /// initialization.
    pub fn initialize(&self, stop: f64, values: &[(String, StartValue)]) -> Result<(), String> {
        self.setup_experiment(stop)?;
        self.set_start_values(values)?;
        self.enter_initialization()?;
        self.exit_initialization()
    }

    /// Names and value references of every Real output, in model-description order.
    pub fn outputs(&self) -> Vec<(String, u32)> {
        self.model_description()
            .modelVariables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .filter(|v| matches!(v.variableType, VariableType::Real { .. }))
            .map(|v| (v.name.clone(), v.valueReference))
            .collect()
    }

    pub fn get_reals(&self, vrs: &[u32]) -> Result<Vec<f64>, String> {
        let mut values = vec![0.0; vrs.len()];
        // SAFETY: both buffers hold vrs.len() elements.
        let status = unsafe {
            (self.get_real)(
                self.component.pointer,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        check(status, "fmi2GetReal", &self.name)?;
        Ok(values)
    }

    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        if vrs.len() != values.len() {
            return Err(format!(
                "{}: fmi2SetReal with mismatched lengths",
                self.name
            ));
        }
        // SAFETY: both buffers hold vrs.len() elements.
        let status = unsafe {
            (self.set_real)(
                self.component.pointer,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
            )
        };
        check(status, "fmi2SetReal", &self.name)
    }

    /// Sets the `order`-th time derivative of the inputs `vrs` for the next step.
    pub fn set_input_derivatives(
        &self,
        vrs: &[u32],
        order: i32,
        values: &[f64],
    ) -> Result<(), String> {
        if vrs.len() != values.len() {
            return Err(format!(
                "{}: derivatives with mismatched lengths",
                self.name
            ));
        }
        let orders = vec![order; vrs.len()];
        // SAFETY: all buffers hold vrs.len() elements.
        let status = unsafe {
            (self.set_input_derivatives)(
                self.component.pointer,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        };
        check(status, "fmi2SetRealInputDerivatives", &self.name)
    }

    /// First time derivatives of the outputs `vrs` at the current communication point.
    pub fn output_rates(&self, vrs: &[u32]) -> Result<Vec<f64>, String> {
        let orders = vec![1; vrs.len()];
        let mut values = vec![0.0; vrs.len()];
        // SAFETY: all buffers hold vrs.len() elements.
        let status = unsafe {
            (self.get_output_derivatives)(
                self.component.pointer,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_mut_ptr(),
            )
        };
        check(status, "fmi2GetRealOutputDerivatives", &self.name)?;
        Ok(values)
    }

    pub fn do_step(&self, time: f64, step: f64) -> Result<(), String> {
        self.do_step_with_rollback(time, step, false)
    }

    /// `fmi2DoStep` telling the FMU whether the master may still restore a state from before
    /// `time + step` (`noSetFMUStatePriorToCurrentPoint` = `!rollback`, FMI 2.0 §4.2.2).
    pub fn do_step_with_rollback(
        &self,
        time: f64,
        step: f64,
        rollback: bool,
    ) -> Result<(), String> {
        // SAFETY: plain values.
        let status =
            unsafe { (self.do_step)(self.component.pointer, time, step, i32::from(!rollback)) };
        check(status, &format!("fmi2DoStep at t = {time}"), &self.name)
    }

    /// `fmi2GetFMUstate`: a copy of the instance's state, written into `reuse` if given (the
    /// FMU then overwrites that state instead of allocating a new one).
    pub fn get_state(&self, reuse: Option<FmuState>) -> Result<FmuState, String> {
        let mut pointer = match reuse {
            Some(state) => {
                self.check_owner(&state)?;
                state.into_pointer()
            }
            None => std::ptr::null_mut(),
        };
        // SAFETY: `pointer` is NULL or a state this instance made.
        let status = unsafe { (self.get_fmu_state)(self.component.pointer, &mut pointer) };
        // Whatever the status, a state the FMU holds is owned (and freed) from here.
        let state = (!pointer.is_null()).then(|| FmuState {
            pointer,
            component: Rc::clone(&self.component),
        });
        check(status, "fmi2GetFMUstate", &self.name)?;
        state.ok_or_else(|| format!("{}: fmi2GetFMUstate gave no state", self.name))
    }

    /// `fmi2SetFMUstate`: the instance continues from `state` (which stays valid).
    pub fn set_state(&self, state: &FmuState) -> Result<(), String> {
        self.check_owner(state)?;
        // SAFETY: a state this instance made and has not freed.
        let status = unsafe { (self.set_fmu_state)(self.component.pointer, state.pointer) };
        check(status, "fmi2SetFMUstate", &self.name)
    }

    /// `fmi2FreeFMUstate` now, with its status (dropping the state frees it too, silently).
    pub fn free_state(&self, state: FmuState) -> Result<(), String> {
        self.check_owner(&state)?;
        let mut pointer = state.into_pointer();
        // SAFETY: a state this instance made; it is consumed here, so it is freed once.
        let status =
            unsafe { (self.component.free_fmu_state)(self.component.pointer, &mut pointer) };
        check(status, "fmi2FreeFMUstate", &self.name)
    }

    fn check_owner(&self, state: &FmuState) -> Result<(), String> {
        if Rc::ptr_eq(&state.component, &self.component) {
            Ok(())
        } else {
            Err(format!(
                "{}: an FMU state of another instance cannot be used here",
                self.name
            ))
        }
    }

    /// `fmi2GetDirectionalDerivative`: `Σ_k ∂unknown_i/∂known_k · seed_k` for every unknown,
    /// at the current state and inputs.
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, String> {
        if knowns.len() != seed.len() {
            return Err(format!(
                "{}: directional derivative with mismatched lengths",
                self.name
            ));
        }
        let mut values = vec![0.0; unknowns.len()];
        // SAFETY: every buffer holds as many elements as its length argument says.
        let status = unsafe {
            (self.get_directional_derivative)(
                self.component.pointer,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                values.as_mut_ptr(),
            )
        };
        check(status, "fmi2GetDirectionalDerivative", &self.name)?;
        Ok(values)
    }

    pub fn terminate(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.terminate)(self.component.pointer) };
        check(status, "fmi2Terminate", &self.name)
    }
}
