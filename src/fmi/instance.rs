//! One FMU instance: its place in the state machine of `machine` (FMI 2.0 §4.2.4), the
//! argument checks and the value store. Everything here is safe Rust; the C boundary is in
//! `exports`.
//!
//! This file holds the instance, its variable checks, its life cycle (§2.1.6) and its FMU
//! states (§2.1.8); `access` gets and sets values (§2.1.7, over the types of `value_types`), `cosimulation` steps it and
//! answers for its derivatives and status (§2.1.9, §4.2).

mod access;
mod cosimulation;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::adapter::{FmuAdapter, Simulation};
use super::description::FmuDescription;
use super::logging::Logger;
use super::machine::State;
use super::state::Snapshot;
use super::types::{fmi2Status, fmi2ValueReference};
use super::uri::file_uri_to_path;
use super::values::Values;
use super::variables::{Causality, Variability, Variable};

const INSTANCE_MAGIC: u64 = 0x7261_696c_7674_6931;

pub struct Instance {
    magic: u64,
    /// The model's GUID, computed once (FMU states carry and check it).
    guid: String,
    /// The model; its description is the variable table of this instance.
    adapter: Arc<dyn FmuAdapter>,
    pub logger: Logger,
    state: State,
    values: Values,
    start_values: Values,
    /// 1st and 2nd derivative of each Real input, indexed like the variable table.
    input_derivatives: Vec<[f64; 2]>,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    simulation: Option<Box<dyn Simulation>>,
}

impl Instance {
    /// The path of the FMU's unpacked `resources` folder from `resource_location`, the
    /// host's `fmuResourceLocation` (a `file:` URI, FMI 2.0 §2.1.5); a missing or unusable one
    /// is logged and gives none.
    pub fn resource_dir(logger: &Logger, resource_location: Option<&str>) -> Option<PathBuf> {
        match resource_location.map(file_uri_to_path) {
            None => {
                logger.event("fmi2Instantiate: no fmuResourceLocation given");
                None
            }
            Some(Ok(path)) => Some(path),
            Some(Err(message)) => {
                logger.warning(&format!(
                    "fmi2Instantiate: fmuResourceLocation ignored: {message}"
                ));
                None
            }
        }
    }

    /// A new instance of `adapter`'s model in state instantiated (FMI 2.0 §2.1.5), its
    /// resources in `resource_dir` (`Instance::resource_dir`).
    pub fn new(
        adapter: Arc<dyn FmuAdapter>,
        guid: &str,
        logger: Logger,
        resource_dir: Option<PathBuf>,
    ) -> Instance {
        let description = adapter.description();
        logger.event(&format!(
            "fmi2Instantiate: instance of {} created",
            description.model_name
        ));
        let mut start_values = Values::new(description);
        start_values.set_resource_dir(resource_dir);
        Instance {
            magic: INSTANCE_MAGIC,
            guid: guid.to_owned(),
            adapter,
            logger,
            state: State::Instantiated,
            values: start_values.clone(),
            input_derivatives: vec![[0.0; 2]; start_values.len()],
            start_values,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            simulation: None,
        }
    }

    /// Whether this looks like a live instance (guards against stale or foreign handles).
    pub fn is_valid(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    pub fn invalidate(&mut self) {
        self.magic = 0;
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn set_state(&mut self, state: State) {
        self.state = state;
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The interface of this instance's model.
    pub fn description(&self) -> &FmuDescription {
        self.adapter.description()
    }

    pub fn model_name(&self) -> &str {
        &self.description().model_name
    }

    pub fn model_identifier(&self) -> &str {
        &self.description().model_identifier
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    fn variable(&self, vr: fmi2ValueReference) -> Result<(usize, &Variable), String> {
        let index = vr as usize;
        self.description()
            .variables
            .get(index)
            .map(|variable| (index, variable))
            .ok_or_else(|| format!("unknown value reference {vr}"))
    }

    fn typed_variable(
        &self,
        vr: fmi2ValueReference,
        type_name: &str,
    ) -> Result<(usize, &Variable), String> {
        match self.variable(vr) {
            Ok((index, variable)) if variable.kind.access_type() == type_name => {
                Ok((index, variable))
            }
            Ok((_, variable)) => Err(format!(
                "value reference {vr} ({}) is a {}, not a {type_name}",
                variable.name,
                variable.kind.type_name()
            )),
            // No String variables exist, so those calls only see this branch.
            Err(_) => Err(format!("unknown {type_name} value reference {vr}")),
        }
    }

    /// FMI 2.0 §4.2.4 conditions (1), (3), (6) on which variables may be set in which state.
    fn check_settable(&self, vr: fmi2ValueReference, variable: &Variable) -> Result<(), String> {
        let state = self.state;
        let allowed = match variable.causality {
            Causality::Output | Causality::CalculatedParameter => {
                return Err(format!(
                    "{} (value reference {vr}) is a {} and cannot be set",
                    variable.name,
                    variable.causality.as_str()
                ))
            }
            Causality::Parameter => match variable.variability {
                Variability::Tunable => matches!(
                    state,
                    State::Instantiated | State::InitializationMode | State::StepComplete
                ),
                _ => matches!(state, State::Instantiated | State::InitializationMode),
            },
            Causality::Input => matches!(
                state,
                State::Instantiated | State::InitializationMode | State::StepComplete
            ),
        };
        if allowed {
            Ok(())
        } else {
            Err(format!(
                "{} (value reference {vr}, {} {}) cannot be set in state {}",
                variable.name,
                variable.variability.as_str(),
                variable.causality.as_str(),
                state.name()
            ))
        }
    }

    // ---- §2.1.6 SetupExperiment, initialization, termination, reset -----------------------

    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<fmi2Status, String> {
        if !start_time.is_finite() {
            return Err(format!("startTime {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return Err(format!(
                    "stopTime {stop} must be finite and not before startTime {start_time}"
                ));
            }
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        Ok(fmi2Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        self.state = State::InitializationMode;
        self.logger.event("entered initialization mode");
        Ok(fmi2Status::Ok)
    }

    /// Builds the simulation from every value and publishes its outputs and calculated
    /// parameters, so that they are readable right after this call. Before it (in
    /// initializationMode) outputs read as their start value, 0 where none is declared.
    pub fn exit_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        match self.adapter.initialize(&self.values, self.start_time) {
            Ok(simulation) => {
                simulation.write_outputs(&mut self.values);
                self.simulation = Some(simulation);
                self.time = self.start_time;
                self.state = State::StepComplete;
                self.logger
                    .event(&format!("initialized at t = {}", self.start_time));
                Ok(fmi2Status::Ok)
            }
            Err(message) => {
                self.state = State::Error;
                Err(format!("initialization failed: {message}"))
            }
        }
    }

    pub fn terminate(&mut self) -> Result<fmi2Status, String> {
        self.state = State::Terminated;
        self.logger
            .event(&format!("terminated at t = {}", self.time));
        Ok(fmi2Status::Ok)
    }

    /// §2.1.6 fmi2Reset: back to instantiated with the start values (logging settings kept).
    pub fn reset(&mut self) -> Result<fmi2Status, String> {
        self.values = self.start_values.clone();
        self.input_derivatives
            .iter_mut()
            .for_each(|d| *d = [0.0; 2]);
        self.simulation = None;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.state = State::Instantiated;
        self.logger.event("reset");
        Ok(fmi2Status::Ok)
    }

    // ---- §2.1.8 FMU state ------------------------------------------------------------------

    /// A deep copy of everything that changes (`fmi2GetFMUstate`).
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            values: self.values.clone(),
            input_derivatives: self.input_derivatives.clone(),
            simulation: self.simulation.as_ref().map(|s| s.clone_box()),
        }
    }

    /// `fmi2SetFMUstate`: the instance continues exactly as the one the snapshot was taken
    /// from. The snapshot stays usable (§2.1.8: a state may be set any number of times). The
    /// resource directory and the logging settings remain this instance's own.
    pub fn restore(&mut self, snapshot: &Snapshot) -> Result<fmi2Status, String> {
        if snapshot.values.len() != self.values.len()
            || snapshot.input_derivatives.len() != self.input_derivatives.len()
        {
            return Err("the FMUstate does not fit this model's variable table".to_owned());
        }
        let copy = snapshot.duplicate();
        let resource_dir = self.values.resource_dir().map(Path::to_path_buf);
        self.state = copy.state;
        self.time = copy.time;
        self.start_time = copy.start_time;
        self.stop_time = copy.stop_time;
        self.values = copy.values;
        self.values.set_resource_dir(resource_dir);
        self.input_derivatives = copy.input_derivatives;
        self.simulation = copy.simulation;
        self.logger.event(&format!(
            "FMU state set: {} at t = {}",
            self.state.name(),
            self.time
        ));
        Ok(fmi2Status::Ok)
    }

    /// `fmi2SerializeFMUstate`: the bytes of `snapshot` (format in `super::state`).
    pub fn serialize_snapshot(&self, snapshot: &Snapshot) -> Vec<u8> {
        let dynamic = snapshot.simulation.as_ref().map(|s| s.dynamic_state());
        super::state::serialize(&self.guid, snapshot, dynamic.as_deref())
    }

    /// `fmi2DeSerializeFMUstate`: checks the bytes (see `super::state::deserialize`), then
    /// rebuilds the simulation with `FmuAdapter::initialize` from the saved values and start
    /// time (which validates the parameters) and restores its dynamic state. Nothing of the
    /// instance changes, whatever the outcome.
    pub fn snapshot_from_bytes(&self, bytes: &[u8]) -> Result<Snapshot, String> {
        let decoded = super::state::deserialize(bytes, &self.guid, self.description())?;
        let mut values = self.start_values.clone();
        for (index, value) in decoded.values.iter().enumerate() {
            values.set_at(index, *value)?;
        }
        let simulation = match &decoded.dynamic_state {
            None => None,
            Some(dynamic) => {
                let mut simulation = self
                    .adapter
                    .initialize(&values, decoded.start_time)
                    .map_err(|message| format!("the saved values are refused: {message}"))?;
                simulation
                    .restore_dynamic_state(dynamic)
                    .map_err(|message| format!("the saved dynamic state is refused: {message}"))?;
                Some(simulation)
            }
        };
        Ok(Snapshot {
            state: decoded.state,
            time: decoded.time,
            start_time: decoded.start_time,
            stop_time: decoded.stop_time,
            values,
            input_derivatives: decoded.input_derivatives,
            simulation,
        })
    }
}
