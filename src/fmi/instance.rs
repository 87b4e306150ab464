//! One FMU instance: its place in the state machine of `machine` (FMI 2.0 §4.2.4), the
//! argument checks and the value store. Everything here is safe Rust; the C boundary is in
//! `exports`.

use std::path::{Path, PathBuf};

use super::types::{fmi2Boolean, fmi2False, fmi2Status, fmi2True, fmi2ValueReference};

use super::adapter::{FmuAdapter, Simulation};
use super::description::FmuDescription;
use super::logging::Logger;
use super::machine::{State, StatusKind};
use super::state::Snapshot;
use super::values::{Inputs, Value, Values};
use super::variables::{Causality, Variability, Variable};

const INSTANCE_MAGIC: u64 = 0x7261_696c_7674_6931;

pub struct Instance {
    magic: u64,
    description: &'static FmuDescription,
    /// The model's GUID, computed once (FMU states carry and check it).
    guid: String,
    adapter: &'static dyn FmuAdapter,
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

fn time_tolerance(time: f64) -> f64 {
    1e-9 * time.abs().max(1.0)
}

impl Instance {
    pub fn new(
        adapter: &'static dyn FmuAdapter,
        guid: &str,
        logger: Logger,
        resource_dir: Option<PathBuf>,
    ) -> Instance {
        let description = adapter.description();
        let mut start_values = Values::new(description);
        start_values.set_resource_dir(resource_dir);
        Instance {
            magic: INSTANCE_MAGIC,
            description,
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

    pub fn model_name(&self) -> &str {
        &self.description.model_name
    }

    pub fn model_identifier(&self) -> &'static str {
        self.description.model_identifier
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    fn variable(&self, vr: fmi2ValueReference) -> Result<(usize, &'static Variable), String> {
        let index = vr as usize;
        self.description
            .variables
            .get(index)
            .map(|variable| (index, variable))
            .ok_or_else(|| format!("unknown value reference {vr}"))
    }

    fn typed_variable(
        &self,
        vr: fmi2ValueReference,
        type_name: &str,
    ) -> Result<(usize, &'static Variable), String> {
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
        let decoded = super::state::deserialize(bytes, &self.guid, self.description)?;
        let mut values = self.start_values.clone();
        for (index, value) in decoded.values.iter().enumerate() {
            match value {
                Value::Real(value) => values.set_real_at(index, *value)?,
                Value::Integer(value) => values.set_integer_at(index, *value)?,
                Value::Boolean(value) => values.set_boolean_at(index, *value)?,
            }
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

    // ---- §2.1.9 directional derivatives ------------------------------------------------------

    /// `fmi2GetDirectionalDerivative` for co-simulation (§2.1.9, §4.2.1): unknowns are outputs
    /// or calculated parameters, knowns are inputs, all Real;
    /// `out[i] = Σ_j ∂unknown_i/∂known_j · seed[j]` at the current state and inputs. In
    /// initializationMode the derivatives are those of the simulation the current values
    /// would start. `out` is written only when every argument is valid.
    pub fn directional_derivative(
        &self,
        unknowns: &[fmi2ValueReference],
        knowns: &[fmi2ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<fmi2Status, String> {
        let mut unknown_indices = Vec::with_capacity(unknowns.len());
        for vr in unknowns {
            let (index, variable) = self.typed_variable(*vr, "Real")?;
            if !matches!(
                variable.causality,
                Causality::Output | Causality::CalculatedParameter
            ) {
                return Err(format!(
                    "{} (value reference {vr}) is a {}: unknowns must be outputs or calculated parameters",
                    variable.name,
                    variable.causality.as_str()
                ));
            }
            unknown_indices.push(index);
        }
        let mut known_indices = Vec::with_capacity(knowns.len());
        for (vr, value) in knowns.iter().zip(seed) {
            let (index, variable) = self.typed_variable(*vr, "Real")?;
            if variable.causality != Causality::Input {
                return Err(format!(
                    "{} (value reference {vr}) is a {}: knowns must be inputs",
                    variable.name,
                    variable.causality.as_str()
                ));
            }
            if !value.is_finite() {
                return Err(format!(
                    "dvKnown for {} (value reference {vr}) is {value}, not finite",
                    variable.name
                ));
            }
            known_indices.push((index, *value));
        }
        let temporary;
        let simulation: &dyn Simulation = match (&self.simulation, self.state) {
            (Some(simulation), _) => simulation.as_ref(),
            (None, State::InitializationMode) => {
                temporary = self
                    .adapter
                    .initialize(&self.values, self.start_time)
                    .map_err(|message| format!("the current values are refused: {message}"))?;
                temporary.as_ref()
            }
            (None, state) => {
                return Err(format!(
                    "no simulation is running in state {} (initialization failed)",
                    state.name()
                ))
            }
        };
        let mut result = Vec::with_capacity(unknown_indices.len());
        for &unknown in &unknown_indices {
            let mut sum = 0.0;
            for &(known, value) in &known_indices {
                sum += simulation.partial_derivative(&self.values, unknown, known)? * value;
            }
            result.push(sum);
        }
        for (slot, value) in out.iter_mut().zip(result) {
            *slot = value;
        }
        Ok(fmi2Status::Ok)
    }

    // ---- §2.1.7 Get/Set ------------------------------------------------------------------

    pub fn get_real(
        &self,
        vrs: &[fmi2ValueReference],
        out: &mut [f64],
    ) -> Result<fmi2Status, String> {
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let (index, _) = self.typed_variable(*vr, "Real")?;
            *slot = self.values.real_at(index)?;
        }
        Ok(fmi2Status::Ok)
    }

    pub fn get_integer(
        &self,
        vrs: &[fmi2ValueReference],
        out: &mut [i32],
    ) -> Result<fmi2Status, String> {
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let (index, _) = self.typed_variable(*vr, "Integer")?;
            *slot = self.values.integer_at(index)?;
        }
        Ok(fmi2Status::Ok)
    }

    pub fn get_boolean(
        &self,
        vrs: &[fmi2ValueReference],
        out: &mut [fmi2Boolean],
    ) -> Result<fmi2Status, String> {
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let (index, _) = self.typed_variable(*vr, "Boolean")?;
            *slot = if self.values.boolean_at(index)? {
                fmi2True
            } else {
                fmi2False
            };
        }
        Ok(fmi2Status::Ok)
    }

    /// FMI 2.0 §2.1.2: any non-zero `fmi2Boolean` is true. All values are checked before any
    /// is stored, so a refused call changes nothing.
    pub fn set_boolean(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[fmi2Boolean],
    ) -> Result<fmi2Status, String> {
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let (index, variable) = self.typed_variable(*vr, "Boolean")?;
            self.check_settable(*vr, variable)?;
            checked.push((index, *value != fmi2False));
        }
        for (index, value) in checked {
            self.values.set_boolean_at(index, value)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// There are no String variables: every value reference is unknown.
    pub fn check_no_such_variables(
        &self,
        vrs: &[fmi2ValueReference],
        type_name: &str,
    ) -> Result<fmi2Status, String> {
        match vrs.first() {
            Some(vr) => self.typed_variable(*vr, type_name).map(|_| fmi2Status::Ok),
            None => Ok(fmi2Status::Ok),
        }
    }

    /// All values are checked before any is stored, so a refused call changes nothing.
    pub fn set_real(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[f64],
    ) -> Result<fmi2Status, String> {
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let (index, variable) = self.typed_variable(*vr, "Real")?;
            self.check_settable(*vr, variable)?;
            variable.check_real(*vr, *value)?;
            checked.push((index, *value));
        }
        let mut input_changed = false;
        for (index, value) in checked {
            self.values.set_real_at(index, value)?;
            input_changed |= self
                .adapter
                .description()
                .variables
                .get(index)
                .is_some_and(|v| v.causality == Causality::Input);
        }
        // Outputs with direct feedthrough react to new inputs at once (FMI 2.0 §4.2.2): read
        // after this call, they must already reflect them.
        if input_changed {
            if let Some(simulation) = &self.simulation {
                simulation.write_outputs(&mut self.values);
            }
        }
        Ok(fmi2Status::Ok)
    }

    pub fn set_integer(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[i32],
    ) -> Result<fmi2Status, String> {
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let (index, variable) = self.typed_variable(*vr, "Integer")?;
            self.check_settable(*vr, variable)?;
            variable.check_integer(*vr, *value)?;
            checked.push((index, *value));
        }
        for (index, value) in checked {
            self.values.set_integer_at(index, value)?;
        }
        Ok(fmi2Status::Ok)
    }

    // ---- §4.2.1 input and output derivatives -----------------------------------------------

    /// Stored for the next communication step only: they describe the input around the
    /// current communication point, and are cleared once that step is done.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[fmi2ValueReference],
        orders: &[i32],
        values: &[f64],
    ) -> Result<fmi2Status, String> {
        if !self.description.can_interpolate_inputs {
            return Err(format!(
                "not supported by {} (canInterpolateInputs=\"false\")",
                self.description.model_name
            ));
        }
        let mut checked = Vec::with_capacity(vrs.len());
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let (index, variable) = self.typed_variable(*vr, "Real")?;
            if variable.causality != Causality::Input {
                return Err(format!(
                    "{} (value reference {vr}) is not an input",
                    variable.name
                ));
            }
            if !(1..=2).contains(order) {
                return Err(format!(
                    "{} (value reference {vr}): derivative order {order} is not 1 or 2",
                    variable.name
                ));
            }
            if !value.is_finite() {
                return Err(format!(
                    "{} (value reference {vr}): derivative {value} is not finite",
                    variable.name
                ));
            }
            checked.push((index, *order, *value));
        }
        for (index, order, value) in checked {
            let slot = usize::try_from(order - 1).unwrap_or(0);
            if let Some(slot) = self
                .input_derivatives
                .get_mut(index)
                .and_then(|d| d.get_mut(slot))
            {
                *slot = value;
            }
        }
        Ok(fmi2Status::Ok)
    }

    pub fn get_real_output_derivatives(
        &self,
        vrs: &[fmi2ValueReference],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<fmi2Status, String> {
        let max_order = self.description.max_output_derivative_order;
        if max_order == 0 {
            return Err(format!(
                "not supported by {} (maxOutputDerivativeOrder=\"0\")",
                self.description.model_name
            ));
        }
        let simulation = self
            .simulation
            .as_ref()
            .ok_or_else(|| "no simulation has been initialized".to_owned())?;
        for ((vr, order), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
            let (index, variable) = self.typed_variable(*vr, "Real")?;
            if variable.causality != Causality::Output {
                return Err(format!(
                    "{} (value reference {vr}) is not an output",
                    variable.name
                ));
            }
            if *order < 1 || u32::try_from(*order).map_or(true, |o| o > max_order) {
                return Err(format!(
                    "{} (value reference {vr}): derivative order {order} is not in 1..={max_order}",
                    variable.name
                ));
            }
            *slot = simulation
                .output_derivative(index, *order)
                .map_err(|message| format!("{}: {message}", variable.name))?;
        }
        Ok(fmi2Status::Ok)
    }

    // ---- §4.2.2 DoStep ----------------------------------------------------------------------

    pub fn do_step(&mut self, current: f64, step: f64) -> Result<fmi2Status, String> {
        if !(step.is_finite() && step > 0.0) {
            return Err(format!(
                "communicationStepSize {step} must be finite and > 0"
            ));
        }
        if !current.is_finite() || (current - self.time).abs() > time_tolerance(self.time) {
            return Err(format!(
                "currentCommunicationPoint {current} differs from the FMU's time {}",
                self.time
            ));
        }
        let end = current + step;
        if let Some(stop) = self.stop_time {
            if end > stop + time_tolerance(stop) {
                return Err(format!(
                    "a step from {current} by {step} ends at {end}, past the stop time {stop}"
                ));
            }
        }
        let Some(simulation) = self.simulation.as_mut() else {
            return Err("no simulation has been initialized".to_owned());
        };
        let inputs = Inputs::new(&self.values, &self.input_derivatives);
        match simulation.do_step(&inputs, current, step) {
            Ok(()) => {
                let stop = simulation.domain_end();
                let reached = stop.as_ref().map_or(step, |stop| stop.time - current);
                // FMI.md "Inputs across a step": the inputs as the FMU used them where the
                // step ended, so that outputs read now do not depend on the step size.
                for (index, variable) in self.description.variables.iter().enumerate() {
                    let [first, second] = self.input_derivatives[index];
                    if variable.causality == Causality::Input && (first != 0.0 || second != 0.0) {
                        if let Ok(value) = self.values.real_at(index) {
                            let end = value + reached * (first + 0.5 * reached * second);
                            if end.is_finite() {
                                let _ = self.values.set_real_at(index, end);
                            }
                        }
                    }
                }
                simulation.write_step_end_inputs(&mut self.values);
                simulation.write_outputs(&mut self.values);
                self.input_derivatives
                    .iter_mut()
                    .for_each(|d| *d = [0.0; 2]);
                if let Some(stop) = stop {
                    // FMI 2.0 §4.2.2/§4.2.3: a partial step is fmi2Discard; the instance is in
                    // stepFailed, where the master reads fmi2Terminated (true) and
                    // fmi2LastSuccessfulTime, the outputs at that time, and terminates.
                    self.time = stop.time;
                    self.state = State::StepFailed;
                    self.logger.log(
                        fmi2Status::Discard,
                        super::logging::LogCategory::StatusWarning,
                        &format!(
                            "the step from t = {current} by {step} stopped at t = {}: {}; the \
                             results up to that time are valid and the simulation cannot go on",
                            stop.time, stop.reason
                        ),
                    );
                    return Ok(fmi2Status::Discard);
                }
                self.time = end;
                Ok(fmi2Status::Ok)
            }
            Err(message) => {
                self.state = State::Error;
                Err(format!(
                    "the step from t = {current} by {step} failed: {message}"
                ))
            }
        }
    }

    // ---- §4.2.3 status ----------------------------------------------------------------------

    fn discard(&self, function: &str, kind: StatusKind) -> Result<fmi2Status, String> {
        self.logger.log(
            fmi2Status::Discard,
            super::logging::LogCategory::StatusWarning,
            &format!(
                "{function}: status kind {kind:?} is not available (fmi2DoStep is synchronous)"
            ),
        );
        Ok(fmi2Status::Discard)
    }

    pub fn get_status(&self, kind: StatusKind) -> Result<fmi2Status, String> {
        self.discard("fmi2GetStatus", kind)
    }

    pub fn get_real_status(&self, kind: StatusKind, out: &mut f64) -> Result<fmi2Status, String> {
        match kind {
            StatusKind::LastSuccessfulTime => {
                *out = self.time;
                Ok(fmi2Status::Ok)
            }
            other => self.discard("fmi2GetRealStatus", other),
        }
    }

    pub fn get_integer_status(&self, kind: StatusKind) -> Result<fmi2Status, String> {
        self.discard("fmi2GetIntegerStatus", kind)
    }

    pub fn get_boolean_status(
        &self,
        kind: StatusKind,
        out: &mut fmi2Boolean,
    ) -> Result<fmi2Status, String> {
        match kind {
            // True after a step stopped at the end of the model's domain (fmi2Discard): the
            // only way into stepFailed. The master must then stop (FMI 2.0 §4.2.3).
            StatusKind::Terminated => {
                *out = if self.state == State::StepFailed {
                    fmi2True
                } else {
                    fmi2False
                };
                Ok(fmi2Status::Ok)
            }
            other => self.discard("fmi2GetBooleanStatus", other),
        }
    }

    pub fn get_string_status(&self, kind: StatusKind) -> Result<fmi2Status, String> {
        self.discard("fmi2GetStringStatus", kind)
    }
}
