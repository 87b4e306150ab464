//! The co-simulation side of an instance: directional derivatives (FMI 2.0 §2.1.9), input and
//! output derivatives (§4.2.1), the communication step (§4.2.2) and the slave status (§4.2.3).

use super::Instance;
use crate::fmi::adapter::Simulation;
use crate::fmi::logging::LogCategory;
use crate::fmi::machine::{State, StatusKind};
use crate::fmi::types::{fmi2Boolean, fmi2False, fmi2Status, fmi2True, fmi2ValueReference};
use crate::fmi::values::Inputs;
use crate::fmi::variables::Causality;

/// How far a communication point may be from the FMU's time and still be the same instant
/// (round-off of the master's `t + h` sums).
fn time_tolerance(time: f64) -> f64 {
    1e-9 * time.abs().max(1.0)
}

impl Instance {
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

    // ---- §4.2.1 input and output derivatives -----------------------------------------------

    /// Stored for the next communication step only: they describe the input around the
    /// current communication point, and are cleared once that step is done.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[fmi2ValueReference],
        orders: &[i32],
        values: &[f64],
    ) -> Result<fmi2Status, String> {
        if !self.description().can_interpolate_inputs {
            return Err(format!(
                "not supported by {} (canInterpolateInputs=\"false\")",
                self.description().model_name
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
        let max_order = self.description().max_output_derivative_order;
        if max_order == 0 {
            return Err(format!(
                "not supported by {} (maxOutputDerivativeOrder=\"0\")",
                self.description().model_name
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
                for (index, variable) in self.adapter.description().variables.iter().enumerate() {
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
                        LogCategory::StatusWarning,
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
            LogCategory::StatusWarning,
            &format!(
                "{function}: status kind {kind:?} is not available (fmi2DoStep is synchronous)"
            ),
        );
        Ok(fmi2Status::Discard)
    }

    pub fn get_status(&self, kind: StatusKind) -> Result<fmi2Status, String> {
        self.discard("fmi2GetStatus", kind)
    }

    /// `out` (one element) is written only when the status is available.
    pub fn get_real_status(&self, kind: StatusKind, out: &mut [f64]) -> Result<fmi2Status, String> {
        match kind {
            StatusKind::LastSuccessfulTime => {
                out.iter_mut().for_each(|slot| *slot = self.time);
                Ok(fmi2Status::Ok)
            }
            other => self.discard("fmi2GetRealStatus", other),
        }
    }

    pub fn get_integer_status(&self, kind: StatusKind) -> Result<fmi2Status, String> {
        self.discard("fmi2GetIntegerStatus", kind)
    }

    /// `out` (one element) is written only when the status is available.
    pub fn get_boolean_status(
        &self,
        kind: StatusKind,
        out: &mut [fmi2Boolean],
    ) -> Result<fmi2Status, String> {
        match kind {
            // True after a step stopped at the end of the model's domain (fmi2Discard): the
            // only way into stepFailed. The master must then stop (FMI 2.0 §4.2.3).
            StatusKind::Terminated => {
                let terminated = if self.state == State::StepFailed {
                    fmi2True
                } else {
                    fmi2False
                };
                out.iter_mut().for_each(|slot| *slot = terminated);
                Ok(fmi2Status::Ok)
            }
            other => self.discard("fmi2GetBooleanStatus", other),
        }
    }

    pub fn get_string_status(&self, kind: StatusKind) -> Result<fmi2Status, String> {
        self.discard("fmi2GetStringStatus", kind)
    }
}
