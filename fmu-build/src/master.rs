//! A co-simulation master over the packaged Vehicle.fmu and Track.fmu: the split pair run
//! through the FMI C interface, as a third-party master would, with a choice of coupling
//! schemes, plus the monolithic VehicleTrack.fmu driven the same way for comparison.
//!
//! fmi-rs 0.3.4's `FMU2<CS>` wraps neither `fmi2SetRealInputDerivatives` nor
//! `fmi2GetRealOutputDerivatives` and keeps its component handle private, so the recommended
//! scheme cannot be driven through it. [`CsFmu`] therefore uses fmi-rs's `FMU2Builder` to unpack
//! the archive and parse the model description, fmi-rs's C logger proxy for the variadic logger,
//! and calls the co-simulation functions of the shared library itself.

use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::Path;

use fmi_rs::fmi2::builder::FMU2Builder;
use fmi_rs::fmi2::types::{
    fmi2CallbackFunctions, fmi2Component, fmi2ComponentEnvironment, fmi2Status, fmi2String,
    fmi2Type,
};
use fmi_rs::model_description::fmi2::{Causality, ModelDescription, VariableType};
use libloading::Library;
use railvti::fmus::parameters::{start_values, StartValue};
use railvti::model::params::Parameters;

use crate::simulate::Recording;

use crate::strong::{self, IterationStats, IterativeMemory, TreadInput};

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

/// An FMU state (`fmi2FMUstate`) of one [`CsFmu`], from [`CsFmu::get_state`]. It must go back
/// to the instance that made it, through [`CsFmu::free_state`]: the FMU owns the memory, so a
/// state that is only dropped leaks.
pub struct FmuState {
    pointer: *mut c_void,
    owner: String,
}

/// A co-simulation instance of a packaged FMU, with input and output derivatives.
pub struct CsFmu {
    /// Keeps the unpacked archive alive and holds the parsed model description.
    pub builder: FMU2Builder,
    name: String,
    component: fmi2Component,
    free_instance: FreeInstance,
    setup_experiment: SetupExperiment,
    enter_initialization: NoArgument,
    exit_initialization: NoArgument,
    terminate: NoArgument,
    get_real: GetReal,
    set_real: SetReal,
    set_integer: SetInteger,
    set_input_derivatives: SetRealInputDerivatives,
    get_output_derivatives: GetRealOutputDerivatives,
    do_step: DoStep,
    get_fmu_state: GetFmuState,
    set_fmu_state: SetFmuState,
    free_fmu_state: GetFmuState,
    get_directional_derivative: GetDirectionalDerivative,
    /// Declared last: the library is unloaded only after the instance is freed.
    _library: Library,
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

/// `file://` URI of a directory, percent-escaping what is not unreserved or a slash.
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for byte in path.to_string_lossy().bytes() {
        if byte.is_ascii_alphanumeric() || b"/-._~".contains(&byte) {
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
            .join("binaries")
            .join("linux64")
            .join(format!("{identifier}.so"));
        // SAFETY: loading the FMU's binary runs no initialisers beyond the Rust runtime's.
        let library =
            unsafe { Library::new(&binary) }.map_err(|e| format!("{}: {e}", binary.display()))?;
        let instantiate: Instantiate = symbol(&library, "fmi2Instantiate")?;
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
        Ok(CsFmu {
            name: name.to_owned(),
            component,
            free_instance: symbol(&library, "fmi2FreeInstance")?,
            setup_experiment: symbol(&library, "fmi2SetupExperiment")?,
            enter_initialization: symbol(&library, "fmi2EnterInitializationMode")?,
            exit_initialization: symbol(&library, "fmi2ExitInitializationMode")?,
            terminate: symbol(&library, "fmi2Terminate")?,
            get_real: symbol(&library, "fmi2GetReal")?,
            set_real: symbol(&library, "fmi2SetReal")?,
            set_integer: symbol(&library, "fmi2SetInteger")?,
            set_input_derivatives: symbol(&library, "fmi2SetRealInputDerivatives")?,
            get_output_derivatives: symbol(&library, "fmi2GetRealOutputDerivatives")?,
            do_step: symbol(&library, "fmi2DoStep")?,
            get_fmu_state: symbol(&library, "fmi2GetFMUstate")?,
            set_fmu_state: symbol(&library, "fmi2SetFMUstate")?,
            free_fmu_state: symbol(&library, "fmi2FreeFMUstate")?,
            get_directional_derivative: symbol(&library, "fmi2GetDirectionalDerivative")?,
            builder,
            _library: library,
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
                    let status = unsafe { (self.set_integer)(self.component, &vr, 1, v) };
                    check(status, &format!("fmi2SetInteger({name})"), &self.name)?;
                }
            }
        }
        Ok(())
    }

    pub fn setup_experiment(&self, stop: f64) -> Result<(), String> {
        // SAFETY: plain values.
        let status = unsafe { (self.setup_experiment)(self.component, 0, 0.0, 0.0, 1, stop) };
        check(status, "fmi2SetupExperiment", &self.name)
    }

    pub fn enter_initialization(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.enter_initialization)(self.component) };
        check(status, "fmi2EnterInitializationMode", &self.name)
    }

    pub fn exit_initialization(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.exit_initialization)(self.component) };
        check(status, "fmi2ExitInitializationMode", &self.name)
    }

    pub fn get_reals(&self, vrs: &[u32]) -> Result<Vec<f64>, String> {
        let mut values = vec![0.0; vrs.len()];
        // SAFETY: both buffers hold vrs.len() elements.
        let status = unsafe {
            (self.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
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
        let status =
            unsafe { (self.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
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
                self.component,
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
                self.component,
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
        let status = unsafe { (self.do_step)(self.component, time, step, i32::from(!rollback)) };
        check(status, &format!("fmi2DoStep at t = {time}"), &self.name)
    }

    /// `fmi2GetFMUstate`: a copy of the instance's state, written into `reuse` if given (the
    /// FMU then overwrites that state instead of allocating a new one).
    pub fn get_state(&self, reuse: Option<FmuState>) -> Result<FmuState, String> {
        let mut pointer = match reuse {
            Some(state) => {
                self.check_owner(&state)?;
                state.pointer
            }
            None => std::ptr::null_mut(),
        };
        // SAFETY: `pointer` is NULL or a state this instance made.
        let status = unsafe { (self.get_fmu_state)(self.component, &mut pointer) };
        check(status, "fmi2GetFMUstate", &self.name)?;
        if pointer.is_null() {
            return Err(format!("{}: fmi2GetFMUstate gave no state", self.name));
        }
        Ok(FmuState {
            pointer,
            owner: self.name.clone(),
        })
    }

    /// `fmi2SetFMUstate`: the instance continues from `state` (which stays valid).
    pub fn set_state(&self, state: &FmuState) -> Result<(), String> {
        self.check_owner(state)?;
        // SAFETY: a state this instance made and has not freed.
        let status = unsafe { (self.set_fmu_state)(self.component, state.pointer) };
        check(status, "fmi2SetFMUstate", &self.name)
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_state(&self, state: FmuState) -> Result<(), String> {
        self.check_owner(&state)?;
        let mut pointer = state.pointer;
        // SAFETY: a state this instance made; it is consumed here, so it is freed once.
        let status = unsafe { (self.free_fmu_state)(self.component, &mut pointer) };
        check(status, "fmi2FreeFMUstate", &self.name)
    }

    fn check_owner(&self, state: &FmuState) -> Result<(), String> {
        if state.owner == self.name {
            Ok(())
        } else {
            Err(format!(
                "{}: an FMU state of {} cannot be used here",
                self.name, state.owner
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
                self.component,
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
        let status = unsafe { (self.terminate)(self.component) };
        check(status, "fmi2Terminate", &self.name)
    }
}

impl Drop for CsFmu {
    fn drop(&mut self) {
        // SAFETY: the component came from fmi2Instantiate of this library and is freed once.
        unsafe { (self.free_instance)(self.component) };
    }
}

/// How the two FMUs exchange their coupling variables at a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// Gauss–Seidel, vehicle first: the vehicle gets the contact force with the track's force
    /// rate, the track gets the vehicle's tread interpolated between its old and new values.
    Recommended,
    /// Gauss–Seidel with held values: vehicle with the old force, track with the new tread.
    GaussSeidel,
    /// Both step from the old exchanged values, held.
    Jacobi,
    /// Strong coupling: each step is repeated from saved FMU states until the contact forces
    /// and treads at its end agree (quasi-Newton on the end forces; the force input on the
    /// quadratic through the last three exchanges, the tread input on the quadratic through
    /// its start and end values with the vehicle's end tread rate as slope; see [`strong`]).
    Iterative,
    /// [`Scheme::Iterative`] with Track's tread input also on the quadratic through the
    /// previous, current and new treads (instead of the vehicle's end tread rate as slope):
    /// the literal three-point scheme, kept for comparison.
    IterativeThreePoint,
}

impl Scheme {
    pub const ALL: [Scheme; 5] = [
        Scheme::Recommended,
        Scheme::GaussSeidel,
        Scheme::Jacobi,
        Scheme::Iterative,
        Scheme::IterativeThreePoint,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Scheme::Recommended => "recommended",
            Scheme::GaussSeidel => "gauss-seidel",
            Scheme::Jacobi => "jacobi",
            Scheme::Iterative => "iterative",
            Scheme::IterativeThreePoint => "iterative-three-point",
        }
    }

    pub fn from_name(name: &str) -> Option<Scheme> {
        Scheme::ALL
            .into_iter()
            .find(|s| s.name().eq_ignore_ascii_case(name))
    }
}

/// The speed input: `v(t) = initial + acceleration · t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedProfile {
    pub initial: f64,
    pub acceleration: f64,
}

impl SpeedProfile {
    pub fn constant(speed: f64) -> SpeedProfile {
        SpeedProfile {
            initial: speed,
            acceleration: 0.0,
        }
    }

    pub fn at(&self, time: f64) -> f64 {
        self.initial + self.acceleration * time
    }
}

/// Everything a run needs besides the FMUs.
#[derive(Debug, Clone)]
pub struct RunSettings {
    pub params: Parameters,
    pub stop: f64,
    pub step: f64,
    pub speed: SpeedProfile,
    /// Constant added to every tread displacement passed to Track, from initialization on:
    /// Track takes its datum at initialization, so a shifted vehicle datum must not matter.
    pub tread_offset: f64,
}

impl RunSettings {
    pub fn new(params: &Parameters, stop: f64, step: f64) -> RunSettings {
        RunSettings {
            params: params.clone(),
            stop,
            step,
            speed: SpeedProfile::constant(params.speed),
            tread_offset: 0.0,
        }
    }

    fn start_values(&self) -> Vec<(String, StartValue)> {
        let mut params = self.params.clone();
        params.speed = self.speed.initial;
        start_values(&params)
    }

    fn step_count(&self) -> usize {
        (self.stop / self.step).round().max(1.0) as usize
    }

    /// Start time and length of communication step `n`, the last one ending at `stop`.
    fn step_at(&self, n: usize) -> (f64, f64) {
        let time = n as f64 * self.step;
        let h = if n + 1 == self.step_count() {
            self.stop - time
        } else {
            self.step
        };
        (time, h)
    }
}

/// The outputs of VehicleTrack.fmu, in its order, so both kinds of run record the same columns.
pub const RECORDED: [&str; 20] = [
    "wheel[1].contactForce",
    "wheel[1].bearingForce",
    "wheel[1].displacement",
    "wheel[1].railDisplacement",
    "wheel[1].flatDepth",
    "wheel[1].position",
    "wheel[2].contactForce",
    "wheel[2].bearingForce",
    "wheel[2].displacement",
    "wheel[2].railDisplacement",
    "wheel[2].flatDepth",
    "wheel[2].position",
    "carBody.displacement",
    "bogie.displacement",
    "bogie.pitch",
    "monitor.padForce",
    "monitor.ballastForce",
    "monitor.railDisplacement",
    "monitor.sleeperDisplacement",
    "monitor.ballastDisplacement",
];

fn wheel_names(field: &str) -> Vec<String> {
    (1..=2).map(|j| format!("wheel[{j}].{field}")).collect()
}

/// Runs VehicleTrack.fmu at `fmu` with the speed input (and its rate) set at every step.
pub fn run_monolithic(fmu: &Path, settings: &RunSettings) -> Result<Recording, String> {
    let instance = CsFmu::load(fmu, "vehicleTrack")?;
    instance.setup_experiment(settings.stop)?;
    instance.set_start_values(&settings.start_values())?;
    instance.enter_initialization()?;
    instance.exit_initialization()?;
    let names: Vec<String> = RECORDED.iter().map(|s| s.to_string()).collect();
    let vrs = instance.vrs(&names)?;
    let speed = [instance.vr("speed")?];
    let mut recording = Recording {
        names,
        times: vec![0.0],
        rows: vec![instance.get_reals(&vrs)?],
    };
    for n in 0..settings.step_count() {
        let (time, h) = settings.step_at(n);
        instance.set_reals(&speed, &[settings.speed.at(time)])?;
        instance.set_input_derivatives(&speed, 1, &[settings.speed.acceleration])?;
        instance.do_step(time, h)?;
        recording.times.push(time + h);
        recording.rows.push(instance.get_reals(&vrs)?);
    }
    instance.terminate()?;
    Ok(recording)
}

/// The split pair, initialized and coupled, ready to step.
pub struct SplitPair {
    pub vehicle: CsFmu,
    pub track: CsFmu,
    pub(crate) vehicle_contact: Vec<u32>,
    pub(crate) vehicle_tread: Vec<u32>,
    pub(crate) vehicle_position: Vec<u32>,
    pub(crate) vehicle_speed: [u32; 1],
    pub(crate) track_tread: Vec<u32>,
    pub(crate) track_position: Vec<u32>,
    pub(crate) track_speed: [u32; 1],
    pub(crate) track_contact: Vec<u32>,
    /// The vehicle's static wheel loads (N): the scale of the iterative scheme's tolerance.
    pub(crate) static_loads: [f64; 2],
    /// What the iterative scheme keeps between steps (saved states, the last exchange, the
    /// vehicle's compliance). Behind a RefCell so that `step` takes `&self` for every scheme.
    pub(crate) iterative: RefCell<IterativeMemory>,
    /// For each recorded name: true if Track gives it, and its value reference there.
    recorded: Vec<(bool, u32)>,
    /// Added to each recorded column: Vehicle.fmu measures its displacements from its own
    /// static equilibrium with the wheels at rest at zero, VehicleTrack.fmu from the unloaded
    /// track (MODEL.md). The recording uses the latter, so both kinds of run compare directly.
    datum: Vec<f64>,
    pub(crate) tread_offset: f64,
}

impl SplitPair {
    /// Loads and initializes both FMUs: Vehicle first (its static equilibrium gives the static
    /// loads and the initial tread and positions), then Track with those as its inputs.
    pub fn new(
        vehicle_fmu: &Path,
        track_fmu: &Path,
        settings: &RunSettings,
    ) -> Result<SplitPair, String> {
        let vehicle = CsFmu::load(vehicle_fmu, "vehicle")?;
        let track = CsFmu::load(track_fmu, "track")?;
        let values = settings.start_values();
        let vehicle_contact = vehicle.vrs(&wheel_names("contactForce"))?;
        let vehicle_tread = vehicle.vrs(&wheel_names("treadDisplacement"))?;
        let vehicle_position = vehicle.vrs(&wheel_names("position"))?;
        let track_tread = track.vrs(&wheel_names("treadDisplacement"))?;
        let track_position = track.vrs(&wheel_names("position"))?;
        let track_contact = track.vrs(&wheel_names("contactForce"))?;
        let track_outputs = track.names(Causality::Output);
        let mut recorded = Vec::new();
        for name in RECORDED {
            let from_track = track_outputs.iter().any(|n| n == name);
            let vr = if from_track {
                track.vr(name)?
            } else {
                vehicle.vr(name)?
            };
            recorded.push((from_track, vr));
        }

        // The vehicle first: its static equilibrium gives the static loads Track needs.
        vehicle.setup_experiment(settings.stop)?;
        vehicle.set_start_values(&values)?;
        vehicle.enter_initialization()?;
        vehicle.exit_initialization()?;
        let loads = vehicle.get_reals(&vehicle.vrs(&wheel_names("staticLoad"))?)?;
        let tread = vehicle.get_reals(&vehicle_tread)?;
        let positions = vehicle.get_reals(&vehicle_position)?;

        track.setup_experiment(settings.stop)?;
        track.set_start_values(&values)?;
        track.set_reals(&track.vrs(&wheel_names("staticLoad"))?, &loads)?;
        // The tread values at ExitInitializationMode are Track's datum.
        let offset = settings.tread_offset;
        track.set_reals(&track_tread, &[tread[0] + offset, tread[1] + offset])?;
        track.set_reals(&track_position, &positions)?;
        let track_speed = [track.vr("speed")?];
        track.set_reals(&track_speed, &[settings.speed.initial])?;
        track.enter_initialization()?;
        track.exit_initialization()?;
        let forces = track.get_reals(&track_contact)?;
        vehicle.set_reals(&vehicle_contact, &forces)?;

        // Absolute static wheel centre: rail under the wheel + Hertz compression + flat depth.
        let rail = track.get_reals(&track.vrs(&wheel_names("railDisplacement"))?)?;
        let depth = vehicle.get_reals(&vehicle.vrs(&wheel_names("flatDepth"))?)?;
        let hertz = settings.params.contact.hertz_coefficient;
        let wheel: Vec<f64> = (0..2)
            .map(|j| rail[j] + (forces[j].max(0.0) / hertz).powf(2.0 / 3.0) + depth[j])
            .collect();
        // Lifting the wheel supports by wheel[j] moves the bogie and car body rigidly, with no
        // change of any suspension force (the vehicle is linear).
        let (lf, lr) = (
            settings.params.vehicle.front_wheel_distance,
            settings.params.vehicle.rear_wheel_distance,
        );
        let bogie = (lr * wheel[0] + lf * wheel[1]) / (lf + lr);
        let datum = RECORDED
            .iter()
            .map(|name| match *name {
                "wheel[1].displacement" => wheel[0],
                "wheel[2].displacement" => wheel[1],
                "bogie.displacement" | "carBody.displacement" => bogie,
                "bogie.pitch" => (wheel[0] - wheel[1]) / (lf + lr),
                _ => 0.0,
            })
            .collect();

        Ok(SplitPair {
            vehicle_speed: [vehicle.vr("speed")?],
            vehicle,
            track,
            vehicle_contact,
            vehicle_tread,
            vehicle_position,
            track_tread,
            track_position,
            track_speed,
            track_contact,
            recorded,
            datum,
            tread_offset: offset,
            static_loads: [loads[0], loads[1]],
            iterative: RefCell::new(IterativeMemory::default()),
        })
    }

    /// The recorded outputs at the current communication point.
    pub fn outputs(&self) -> Result<Vec<f64>, String> {
        let pick = |from_track: bool| -> Vec<u32> {
            self.recorded
                .iter()
                .filter(|r| r.0 == from_track)
                .map(|r| r.1)
                .collect()
        };
        let from_track = self.track.get_reals(&pick(true))?;
        let from_vehicle = self.vehicle.get_reals(&pick(false))?;
        let (mut t, mut v) = (from_track.into_iter(), from_vehicle.into_iter());
        self.recorded
            .iter()
            .zip(&self.datum)
            .map(|(r, datum)| {
                let value = if r.0 { t.next() } else { v.next() };
                value
                    .map(|x| x + datum)
                    .ok_or_else(|| "recorded output missing".to_owned())
            })
            .collect()
    }

    pub(crate) fn shifted(&self, tread: &[f64]) -> Vec<f64> {
        tread.iter().map(|u| u + self.tread_offset).collect()
    }

    /// One communication step `[time, time + h]` with `speed` (value at `time`, rate).
    pub fn step(&self, scheme: Scheme, time: f64, h: f64, speed: (f64, f64)) -> Result<(), String> {
        match scheme {
            Scheme::Iterative => return strong::step(self, TreadInput::EndSlope, time, h, speed),
            Scheme::IterativeThreePoint => {
                return strong::step(self, TreadInput::ThreePoint, time, h, speed)
            }
            _ => {}
        }
        for (fmu, vr) in [
            (&self.vehicle, &self.vehicle_speed),
            (&self.track, &self.track_speed),
        ] {
            fmu.set_reals(vr, &[speed.0])?;
            fmu.set_input_derivatives(vr, 1, &[speed.1])?;
        }
        let old_tread = self.vehicle.get_reals(&self.vehicle_tread)?;
        let old_position = self.vehicle.get_reals(&self.vehicle_position)?;
        // Vehicle's contact inputs already hold Track's forces for this point.
        if scheme == Scheme::Recommended {
            let rates = self.track.output_rates(&self.track_contact)?;
            self.vehicle
                .set_input_derivatives(&self.vehicle_contact, 1, &rates)?;
        }
        match scheme {
            Scheme::Recommended | Scheme::GaussSeidel => {
                self.vehicle.do_step(time, h)?;
                let new_tread = self.vehicle.get_reals(&self.vehicle_tread)?;
                if scheme == Scheme::Recommended {
                    // Starts at the old tread, ends at the new one.
                    self.track
                        .set_reals(&self.track_tread, &self.shifted(&old_tread))?;
                    let slope: Vec<f64> =
                        (0..2).map(|j| (new_tread[j] - old_tread[j]) / h).collect();
                    self.track
                        .set_input_derivatives(&self.track_tread, 1, &slope)?;
                } else {
                    self.track
                        .set_reals(&self.track_tread, &self.shifted(&new_tread))?;
                }
                // Positions are the kinematic start of the step; Track advances them with speed.
                self.track.set_reals(&self.track_position, &old_position)?;
                self.track.do_step(time, h)?;
            }
            Scheme::Jacobi => {
                // Track's inputs hold the old tread and positions since the last exchange.
                self.vehicle.do_step(time, h)?;
                self.track.do_step(time, h)?;
            }
            // Handled by strong::step at the top.
            Scheme::Iterative | Scheme::IterativeThreePoint => {
                return Err("the iterative scheme has its own step".into())
            }
        }
        // Exchange at the new point: Track's contact force reacts to the new tread at once.
        let new_tread = self.vehicle.get_reals(&self.vehicle_tread)?;
        let new_position = self.vehicle.get_reals(&self.vehicle_position)?;
        self.track
            .set_reals(&self.track_tread, &self.shifted(&new_tread))?;
        self.track.set_reals(&self.track_position, &new_position)?;
        let forces = self.track.get_reals(&self.track_contact)?;
        self.vehicle.set_reals(&self.vehicle_contact, &forces)
    }

    /// Fixed-point iterations of every iterative step so far.
    pub fn iteration_stats(&self) -> Option<IterationStats> {
        IterationStats::of(&self.iterative.borrow().iterations)
    }

    pub fn terminate(&self) -> Result<(), String> {
        self.vehicle.terminate()?;
        self.track.terminate()
    }
}

impl Drop for SplitPair {
    fn drop(&mut self) {
        // The saved states belong to the instances, which are freed after this.
        let memory = self.iterative.get_mut();
        if let Some(state) = memory.vehicle_state.take() {
            let _ = self.vehicle.free_state(state);
        }
        if let Some(state) = memory.track_state.take() {
            let _ = self.track.free_state(state);
        }
    }
}

/// Runs the split pair from the FMUs in `fmu_dir` (Vehicle.fmu, Track.fmu) with `scheme`.
pub fn run_split(
    fmu_dir: &Path,
    settings: &RunSettings,
    scheme: Scheme,
) -> Result<Recording, String> {
    run_split_counted(fmu_dir, settings, scheme).map(|(recording, _)| recording)
}

/// [`run_split`] plus the fixed-point iterations per step (iterative scheme only).
pub fn run_split_counted(
    fmu_dir: &Path,
    settings: &RunSettings,
    scheme: Scheme,
) -> Result<(Recording, Option<IterationStats>), String> {
    let pair = SplitPair::new(
        &fmu_dir.join("Vehicle.fmu"),
        &fmu_dir.join("Track.fmu"),
        settings,
    )?;
    let mut recording = Recording {
        names: RECORDED.iter().map(|s| s.to_string()).collect(),
        times: vec![0.0],
        rows: vec![pair.outputs()?],
    };
    for n in 0..settings.step_count() {
        let (time, h) = settings.step_at(n);
        pair.step(
            scheme,
            time,
            h,
            (settings.speed.at(time), settings.speed.acceleration),
        )?;
        recording.times.push(time + h);
        recording.rows.push(pair.outputs()?);
    }
    pair.terminate()?;
    Ok((recording, pair.iteration_stats()))
}

/// Relative peak error and RMS error (relative to the reference peak) of `name`.
pub fn compare(run: &Recording, reference: &Recording, name: &str) -> Result<(f64, f64), String> {
    let a = run.column(name).ok_or(format!("{name} not recorded"))?;
    let b = reference
        .column(name)
        .ok_or(format!("{name} not recorded"))?;
    if a.len() != b.len() || a.is_empty() {
        return Err(format!("{name}: runs of different length"));
    }
    let peak = |v: &[f64]| v.iter().copied().fold(f64::MIN, f64::max);
    let reference_peak = peak(&b);
    let rms = (a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
    Ok((
        (peak(&a) - reference_peak).abs() / reference_peak,
        rms / reference_peak,
    ))
}

/// The convergence table: each of `schemes` at 312, 156, 78, 39 µs against VehicleTrack.fmu at
/// the same communication step, front contact force, with the fixed-point iterations per step
/// of the iterative scheme.
pub fn convergence(
    fmu_dir: &Path,
    params: &Parameters,
    stop: f64,
    schemes: &[Scheme],
) -> Result<String, String> {
    let mut text = String::from(
        "| scheme | step (us) | peak P1 split (kN) | peak P1 mono (kN) | peak error | RMS error / peak | iterations mean / max |\n\
         |---|---:|---:|---:|---:|---:|---:|\n",
    );
    let steps = [312e-6, 156e-6, 78e-6, 39e-6];
    let mut references = Vec::new();
    for &step in &steps {
        let settings = RunSettings::new(params, stop, step);
        references.push(run_monolithic(
            &fmu_dir.join("VehicleTrack.fmu"),
            &settings,
        )?);
    }
    let peak = |r: &Recording| {
        r.column("wheel[1].contactForce")
            .unwrap_or_default()
            .into_iter()
            .fold(f64::MIN, f64::max)
    };
    for &scheme in schemes {
        for (&step, reference) in steps.iter().zip(&references) {
            let settings = RunSettings::new(params, stop, step);
            let (run, stats) = run_split_counted(fmu_dir, &settings, scheme)?;
            let (peak_error, rms) = compare(&run, reference, "wheel[1].contactForce")?;
            let iterations = stats
                .map(|s| format!("{:.2} / {}", s.mean, s.max))
                .unwrap_or_else(|| "–".to_owned());
            text.push_str(&format!(
                "| {} | {:.0} | {:.3} | {:.3} | {:.3e} | {:.3e} | {iterations} |\n",
                scheme.name(),
                step * 1e6,
                peak(&run) * 1e-3,
                peak(reference) * 1e-3,
                peak_error,
                rms
            ));
        }
    }
    Ok(text)
}
