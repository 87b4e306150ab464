//! What an FMU provides to this layer: an adapter that declares the variables and builds the
//! running model, and the running model itself.

use super::description::FmuDescription;
use super::values::{Inputs, Values};

/// One FMU = one adapter.
pub trait FmuAdapter: Send + Sync + 'static {
    /// The interface, built once (e.g. in a `std::sync::OnceLock` inside the adapter).
    fn description(&self) -> &FmuDescription;

    /// Called in `fmi2ExitInitializationMode` with the value of every variable (parameters set
    /// by the host, inputs, start values). `Err(message)` → `fmi2Error`; the message, which
    /// names the offending variable, is logged and the instance goes to the error state.
    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String>;

    /// The files the packager writes into the FMU's `resources/` folder, by name: what the
    /// model is built from when it is not compiled into the binary (read back at
    /// instantiation by a `registry::ResourceFactory`). Default: none.
    fn resources(&self) -> Vec<(String, Vec<u8>)> {
        Vec::new()
    }
}

/// Where and why a step stopped short because the model cannot go on (not an error: the
/// results up to `time` are valid).
#[derive(Debug, Clone, PartialEq)]
pub struct DomainEnd {
    /// FMU time the step reached (between the step's start and its end).
    pub time: f64,
    pub reason: String,
}

/// The running model of one instance.
pub trait Simulation: Send {
    /// Advance from `time` to `time + step`. `inputs` gives the current input values (and
    /// tunable parameters) and, when the host set them with `fmi2SetRealInputDerivatives`,
    /// their 1st/2nd derivatives at `time` (0 otherwise). `Err` → `fmi2Error`, error state.
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String>;

    /// Asked after every successful `do_step`: `Some` when the model's domain ended inside
    /// that step (e.g. a wheel reached the end of a finite rail), so the step stopped short at
    /// `DomainEnd::time`. The instance then returns `fmi2Discard`, reports that time as
    /// `fmi2LastSuccessfulTime` and `fmi2Terminated` = true (FMI 2.0 §4.2.3; FMI.md "When a
    /// run cannot go on"). `None`, the default, means the step reached its end.
    fn domain_end(&self) -> Option<DomainEnd> {
        None
    }

    /// After a successful step, before `write_outputs`: the inputs as the model used them at
    /// the point the step reached (FMI.md "Inputs across a step": a direct-feedthrough output
    /// read right after `fmi2DoStep` is evaluated with them). The instance has already set each
    /// Real input to its value extrapolated with the derivatives the host gave
    /// (`u + u̇h + ½üh²`, held when it gave none); a model that moves an input otherwise (e.g.
    /// wheel positions integrated from `speed`) writes its own value here. Default: nothing.
    fn write_step_end_inputs(&self, values: &mut Values) {
        let _ = values;
    }

    /// Write the current outputs and calculated parameters into `values`.
    fn write_outputs(&self, values: &mut Values);

    /// `fmi2GetRealOutputDerivatives` for the output at `index` (value reference) and
    /// `order` (1..=maxOutputDerivativeOrder, checked by the caller).
    fn output_derivative(&self, index: usize, order: i32) -> Result<f64, String> {
        let _ = (index, order);
        Err("output derivatives are not supported".to_owned())
    }

    /// A copy of the running model (`fmi2GetFMUstate`).
    fn clone_box(&self) -> Box<dyn Simulation>;

    /// Everything that changes while the model runs, as numbers (for
    /// `fmi2SerializeFMUstate`). Parameters are not part of it: deserialization rebuilds the
    /// simulation with `FmuAdapter::initialize` from the serialized values first, then calls
    /// `restore_dynamic_state`.
    fn dynamic_state(&self) -> Vec<f64>;

    /// Restores what `dynamic_state` returned, so that the run continues bit-identically;
    /// `Err` (and nothing changed) on a wrong length or a non-finite value.
    fn restore_dynamic_state(&mut self, state: &[f64]) -> Result<(), String>;

    /// `∂output/∂input` at the current state, with the inputs at their values in `values`
    /// (`fmi2GetDirectionalDerivative`; value references as indices). The default, 0, is right
    /// for every output that does not react to the input in the same instant.
    fn partial_derivative(
        &self,
        values: &Values,
        output: usize,
        input: usize,
    ) -> Result<f64, String> {
        let _ = (values, output, input);
        Ok(0.0)
    }
}
